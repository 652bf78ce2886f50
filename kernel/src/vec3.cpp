#include "cstate/kernel/vec3.hpp"

#include "cstate/kernel/internal/integer_scaling.hpp"

namespace cstate {

Vec3 primitive_direction(const Vec3& v) {
  if (v.is_zero()) return v;
  // Common denominator, then divide by the gcd of the numerators.
  const Integer l = internal::lcm_of_denominators(v);
  Integer c[3];
  Integer g = 0;
  for (int i = 0; i < 3; ++i) {
    c[i] = internal::scaled_to_integer(v[i], l);
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), c[i].get_mpz_t());
  }
  return {Rational(c[0] / g), Rational(c[1] / g), Rational(c[2] / g)};
}

Vec3 line_direction(const Vec3& v) {
  Vec3 p = primitive_direction(v);
  const int s = sgn(p.x) != 0 ? sgn(p.x) : (sgn(p.y) != 0 ? sgn(p.y) : sgn(p.z));
  return s < 0 ? -p : p;
}

std::string to_string(const Vec3& v) { return to_string(v.x) + "," + to_string(v.y) + "," + to_string(v.z); }

}  // namespace cstate
