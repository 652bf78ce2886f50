#include "cstate/kernel/scaling.hpp"

#include "cstate/kernel/error.hpp"

namespace cstate {

Integer lcm(const Integer& a, const Integer& b) {
  Integer l;
  mpz_lcm(l.get_mpz_t(), a.get_mpz_t(), b.get_mpz_t());
  return l;
}

namespace {
void fold(Integer& l, const Rational& r) {
  if (r.get_den() != 1) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), r.get_den_mpz_t());
}
}  // namespace

Integer lcm_of_denominators(std::initializer_list<const Rational*> values) {
  Integer l = 1;
  for (const Rational* r : values) fold(l, *r);
  return l;
}

Integer lcm_of_denominators(const Vec3& v) { return lcm_of_denominators({&v.x, &v.y, &v.z}); }

Integer lcm_of_denominators(const std::vector<Vec3>& points) {
  Integer l = 1;
  for (const auto& p : points)
    for (int k = 0; k < 3; ++k) fold(l, p[k]);
  return l;
}

Integer scaled_numerator(const Rational& r, const Integer& L) {
  if (r.get_den() == 1) return r.get_num() * L;
  if (!mpz_divisible_p(L.get_mpz_t(), r.get_den_mpz_t()))
    throw Precondition_error("scaled_numerator: the scale is no multiple of the denominator of " + to_string(r));
  return r.get_num() * (L / r.get_den());
}

}  // namespace cstate
