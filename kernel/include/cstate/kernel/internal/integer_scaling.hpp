// cstate/kernel/internal/integer_scaling.hpp — rationals to integers over one common
// denominator (the step before every division-free exact or integer-filtered predicate).
//
//   Integer L = lcm_of_denominators(values);     // values: Rationals or Vec3s
//   Integer X = scaled_to_integer(x, L);          // x · L, exact (L a multiple of den(x))
//
// Internal (kernel and contact/).
#pragma once

#include "cstate/kernel/number.hpp"
#include "cstate/kernel/vec3.hpp"

#include <array>
#include <type_traits>

namespace cstate::internal {

/// Folds the denominator of r into the running lcm L (L > 0).
inline void lcm_into(Integer& L, const Rational& r) {
  if (r.get_den() != 1) mpz_lcm(L.get_mpz_t(), L.get_mpz_t(), r.get_den_mpz_t());
}
inline void lcm_into(Integer& L, const Vec3& v) {
  lcm_into(L, v.x);
  lcm_into(L, v.y);
  lcm_into(L, v.z);
}

/// The least common multiple of the denominators of every value in `range` (Rationals or
/// Vec3s); 1 for an empty range. Positive.
template <class Range>
Integer lcm_of_denominators(const Range& range) {
  Integer L = 1;
  for (const auto& x : range) lcm_into(L, x);
  return L;
}

/// The lcm of the denominators of one vector's coordinates.
inline Integer lcm_of_denominators(const Vec3& v) {
  Integer L = 1;
  lcm_into(L, v);
  return L;
}

/// r · L as an integer. Precondition: den(r) divides L.
inline Integer scaled_to_integer(const Rational& r, const Integer& L) {
  Integer out;
  mpz_divexact(out.get_mpz_t(), L.get_mpz_t(), r.get_den_mpz_t());
  out *= r.get_num();
  return out;
}
inline std::array<Integer, 3> scaled_to_integer(const Vec3& v, const Integer& L) {
  return {scaled_to_integer(v.x, L), scaled_to_integer(v.y, L), scaled_to_integer(v.z, L)};
}

}  // namespace cstate::internal
