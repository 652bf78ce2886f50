// cstate/kernel/rotation.hpp — exact rotations from integer quaternions (DESIGN.md §3).
//
// A nonzero integer quaternion q = (w, x, y, z) gives the rotation R(q) = M(q) / |q|^2 with
//   M(q) = [[w²+x²−y²−z², 2(xy−wz),     2(xz+wy)    ],
//           [2(xy+wz),     w²−x²+y²−z², 2(yz−wx)    ],
//           [2(xz−wy),     2(yz+wx),     w²−x²−y²+z²]]
// which is exactly orthogonal with determinant 1. q and λq (λ ≠ 0) give the same rotation;
// the canonical representative is primitive (gcd of the components 1) with its first nonzero
// component positive.
#pragma once

#include "cstate/kernel/number.hpp"
#include "cstate/kernel/vec3.hpp"

#include <array>
#include <string>

namespace cstate {

/// A nonzero integer quaternion, kept canonical (primitive, first nonzero component > 0).
class Quaternion {
 public:
  /// The identity rotation (1, 0, 0, 0).
  Quaternion();
  /// Canonicalizes (w, x, y, z). Throws Input_error if all four are zero.
  Quaternion(Integer w, Integer x, Integer y, Integer z);
  /// From rational components: scales to integers, then canonicalizes. Throws Input_error
  /// if all four are zero.
  static Quaternion from_rationals(const Rational& w, const Rational& x, const Rational& y,
                                   const Rational& z);

  const Integer& w() const { return c_[0]; }
  const Integer& x() const { return c_[1]; }
  const Integer& y() const { return c_[2]; }
  const Integer& z() const { return c_[3]; }
  const Integer& operator[](int i) const { return c_[static_cast<std::size_t>(i)]; }

  /// |q|^2 = w² + x² + y² + z² (the denominator of R(q)).
  Integer norm2() const;

  /// Hamilton product, canonicalized: R(p * q) = R(p) R(q).
  friend Quaternion operator*(const Quaternion& p, const Quaternion& q);
  /// Conjugate (w, −x, −y, −z): R(conjugate(q)) = R(q)^T = R(q)^{-1}.
  Quaternion conjugate() const;

  /// Canonical quaternions are equal iff they give the same rotation.
  friend bool operator==(const Quaternion& a, const Quaternion& b) { return a.c_ == b.c_; }
  friend bool operator!=(const Quaternion& a, const Quaternion& b) { return !(a == b); }

  bool is_identity() const;

 private:
  void canonicalize();
  std::array<Integer, 4> c_;
};

/// The integer numerator matrix M(q) and the denominator |q|^2 of R(q), so that
/// R(q) x = (M x) / den. Rows are M[0], M[1], M[2].
struct Rotation_matrix {
  std::array<std::array<Integer, 3>, 3> m;
  Integer den;

  explicit Rotation_matrix(const Quaternion& q);

  /// R x, exact.
  Vec3 apply(const Vec3& v) const;
  /// R^T x = R^{-1} x, exact.
  Vec3 apply_transpose(const Vec3& v) const;
  /// Entry (i, j) of R as a rational.
  Rational entry(int i, int j) const;
};

}  // namespace cstate
