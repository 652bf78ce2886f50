// cstate/contact/internal/coeffs.hpp — polynomials in a path's parameter σ over Q, as
// coefficient vectors (c[j] the coefficient of σ^j), and vectors and matrices of them: the
// exact algebra of path.cpp's segments and of the motions relax.cpp proposes. Every
// operation is exact; a result's trailing zero coefficients are dropped (the zero polynomial
// is {0}). Internal to contact/.
#pragma once

#include "cstate/kernel/number.hpp"
#include "cstate/kernel/vec3.hpp"

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace cstate::internal {

using Coeffs = std::vector<Rational>;
using Coeffs3 = std::array<Coeffs, 3>;
using Coeffs33 = std::array<Coeffs3, 3>;  // [row][column]

/// Drops trailing zero coefficients, keeping at least one.
inline Coeffs trimmed(Coeffs a) {
  while (a.size() > 1 && sgn(a.back()) == 0) a.pop_back();
  if (a.empty()) a.push_back(Rational(0));
  return a;
}
inline bool is_zero(const Coeffs& a) {
  for (const auto& x : a)
    if (sgn(x) != 0) return false;
  return true;
}
inline Rational eval(const Coeffs& c, const Rational& s) {
  Rational v = 0;
  for (auto it = c.rbegin(); it != c.rend(); ++it) v = v * s + *it;
  return v;
}
inline Coeffs add(Coeffs a, const Coeffs& b) {
  if (a.size() < b.size()) a.resize(b.size(), Rational(0));
  for (std::size_t i = 0; i < b.size(); ++i) a[i] += b[i];
  return trimmed(std::move(a));
}
inline Coeffs sub(Coeffs a, const Coeffs& b) {
  if (a.size() < b.size()) a.resize(b.size(), Rational(0));
  for (std::size_t i = 0; i < b.size(); ++i) a[i] -= b[i];
  return trimmed(std::move(a));
}
inline Coeffs mul(const Coeffs& a, const Coeffs& b) {
  if (a.empty() || b.empty()) return {Rational(0)};
  Coeffs c(a.size() + b.size() - 1, Rational(0));
  for (std::size_t i = 0; i < a.size(); ++i)
    if (sgn(a[i]) != 0)
      for (std::size_t j = 0; j < b.size(); ++j) c[i + j] += a[i] * b[j];
  return trimmed(std::move(c));
}
inline Coeffs scaled(Coeffs a, const Rational& s) {
  for (auto& x : a) x *= s;
  return trimmed(std::move(a));
}

inline Coeffs3 constant(const Vec3& v) { return {Coeffs{v.x}, Coeffs{v.y}, Coeffs{v.z}}; }
inline Coeffs3 add(const Coeffs3& a, const Coeffs3& b) { return {add(a[0], b[0]), add(a[1], b[1]), add(a[2], b[2])}; }
inline Coeffs3 sub(const Coeffs3& a, const Coeffs3& b) { return {sub(a[0], b[0]), sub(a[1], b[1]), sub(a[2], b[2])}; }
inline Coeffs3 scaled(const Coeffs3& a, const Coeffs& s) { return {mul(a[0], s), mul(a[1], s), mul(a[2], s)}; }
inline Coeffs dot(const Coeffs3& a, const Coeffs3& b) {
  return add(add(mul(a[0], b[0]), mul(a[1], b[1])), mul(a[2], b[2]));
}
inline Coeffs3 cross(const Coeffs3& a, const Coeffs3& b) {
  return {sub(mul(a[1], b[2]), mul(a[2], b[1])), sub(mul(a[2], b[0]), mul(a[0], b[2])),
          sub(mul(a[0], b[1]), mul(a[1], b[0]))};
}
/// M v for a matrix of polynomials and a constant vector.
inline Coeffs3 apply(const Coeffs33& M, const Vec3& v) {
  Coeffs3 out;
  for (std::size_t i = 0; i < 3; ++i) {
    Coeffs c{0};
    for (std::size_t j = 0; j < 3; ++j) c = add(std::move(c), scaled(M[i][j], v[static_cast<int>(j)]));
    out[i] = std::move(c);
  }
  return out;
}

/// The numerator matrix M(σ) of the rotation of the quaternion (1, σa): R(1, σa) =
/// M(σ) / (1 + σ²|a|²), each entry of degree at most 2.
inline Coeffs33 rotation_numerator(const Vec3& a) {
  const Rational &x = a.x, &y = a.y, &z = a.z;
  Coeffs33 m;
  m[0][0] = trimmed({1, 0, x * x - y * y - z * z});
  m[0][1] = trimmed({0, -2 * z, 2 * x * y});
  m[0][2] = trimmed({0, 2 * y, 2 * x * z});
  m[1][0] = trimmed({0, 2 * z, 2 * x * y});
  m[1][1] = trimmed({1, 0, -x * x + y * y - z * z});
  m[1][2] = trimmed({0, -2 * x, 2 * y * z});
  m[2][0] = trimmed({0, -2 * y, 2 * x * z});
  m[2][1] = trimmed({0, 2 * x, 2 * y * z});
  m[2][2] = trimmed({1, 0, -x * x - y * y + z * z});
  return m;
}

}  // namespace cstate::internal
