// cstate/kernel/scaling.hpp — rationals as integers over a common denominator, the one
// mechanism every exact hot path uses before it evaluates signs on integers.
//
//   L = lcm_of_denominators(values)      every value · L is an integer
//   scaled_numerator(r, L) = r · L       exact, L a multiple of r's denominator
#pragma once

#include "cstate/kernel/number.hpp"
#include "cstate/kernel/vec3.hpp"

#include <initializer_list>
#include <vector>

namespace cstate {

/// lcm(a, b) ≥ 0 (GMP mpz_lcm).
Integer lcm(const Integer& a, const Integer& b);

/// The lcm of the denominators (1 when every value is an integer).
Integer lcm_of_denominators(std::initializer_list<const Rational*> values);
Integer lcm_of_denominators(const Vec3& v);
Integer lcm_of_denominators(const std::vector<Vec3>& points);

/// r · L as an integer. Precondition: L is a multiple of r's denominator (checked:
/// Precondition_error otherwise).
Integer scaled_numerator(const Rational& r, const Integer& L);

}  // namespace cstate
