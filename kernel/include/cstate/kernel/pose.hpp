// cstate/kernel/pose.hpp — exact rigid motions (q, t) of SE(3) (DESIGN.md §3).
//
// A pose maps a point x of A's file coordinates to R(q)·x + t; B stays at its file
// coordinates. Text form (read and written):  "q=W,X,Y,Z t=X,Y,Z"  with W the scalar part;
// each number an integer, a fraction p/q or a finite decimal read exactly (0.1 is 1/10).
// The quaternion may be given with rational components; it is scaled to a canonical
// primitive integer quaternion (so the text written back may differ from the text read
// while denoting the same pose).
#pragma once

#include "cstate/kernel/number.hpp"
#include "cstate/kernel/rotation.hpp"
#include "cstate/kernel/vec3.hpp"

#include <string>
#include <string_view>

namespace cstate {

class Pose {
 public:
  /// The identity pose.
  Pose() = default;
  Pose(Quaternion q, Vec3 t);

  const Quaternion& rotation() const { return q_; }
  const Vec3& translation() const { return t_; }
  const Rotation_matrix& matrix() const { return m_; }

  /// R x + t.
  Vec3 apply(const Vec3& x) const;
  /// R x (directions, normals).
  Vec3 apply_to_vector(const Vec3& v) const;

  /// (this ∘ other)(x) = this(other(x)).
  Pose compose(const Pose& other) const;
  /// The inverse motion: inverse().apply(apply(x)) == x.
  Pose inverse() const;

  friend bool operator==(const Pose& a, const Pose& b) { return a.q_ == b.q_ && a.t_ == b.t_; }
  friend bool operator!=(const Pose& a, const Pose& b) { return !(a == b); }

  /// The translation-only pose x ↦ x + t.
  static Pose translation_by(Vec3 t);

  /// Rotation about the line through point p with direction a (nonzero) by the rational
  /// parameter s: x ↦ R(x − p) + p with R from the quaternion (1, s·a), so tan(θ/2) = s|a|
  /// (right-handed about a). Throws Input_error if a is zero.
  static Pose rotation_about_axis(const Vec3& p, const Vec3& a, const Rational& s);

  /// Total bit size of the canonical quaternion and translation (bit-growth measurement).
  std::size_t bit_size() const;

 private:
  Quaternion q_;
  Vec3 t_;
  Rotation_matrix m_{Quaternion()};
};

/// Reads "q=W,X,Y,Z t=X,Y,Z" (the two fields in this order, separated by white space).
/// Throws Input_error naming what is wrong (missing field, wrong count, bad number,
/// zero quaternion).
Pose parse_pose(std::string_view text);

/// The canonical text form "q=W,X,Y,Z t=X,Y,Z".
std::string to_string(const Pose& p);

}  // namespace cstate
