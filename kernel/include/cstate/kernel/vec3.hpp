// cstate/kernel/vec3.hpp — exact 3-vectors and points over the rationals.
#pragma once

#include "cstate/kernel/number.hpp"

#include <array>
#include <string>

namespace cstate {

/// A point or a vector of Q^3. Plain value type; all operations exact.
struct Vec3 {
  Rational x, y, z;

  Vec3() : x(0), y(0), z(0) {}
  Vec3(Rational x_, Rational y_, Rational z_) : x(std::move(x_)), y(std::move(y_)), z(std::move(z_)) {}

  const Rational& operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  Rational& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }

  friend bool operator==(const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
  friend bool operator!=(const Vec3& a, const Vec3& b) { return !(a == b); }
  /// Lexicographic order (x, then y, then z); used for canonical sorting only.
  friend bool operator<(const Vec3& a, const Vec3& b) {
    if (a.x != b.x) return a.x < b.x;
    if (a.y != b.y) return a.y < b.y;
    return a.z < b.z;
  }
  friend Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
  friend Vec3 operator*(const Rational& s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
  friend Vec3 operator*(const Vec3& a, const Rational& s) { return s * a; }
  friend Vec3 operator/(const Vec3& a, const Rational& s) { return {a.x / s, a.y / s, a.z / s}; }
  Vec3& operator+=(const Vec3& b) { x += b.x; y += b.y; z += b.z; return *this; }
  Vec3& operator-=(const Vec3& b) { x -= b.x; y -= b.y; z -= b.z; return *this; }

  bool is_zero() const { return sgn(x) == 0 && sgn(y) == 0 && sgn(z) == 0; }
};

inline Rational dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
/// det(a, b, c) = a · (b × c).
inline Rational det(const Vec3& a, const Vec3& b, const Vec3& c) { return dot(a, cross(b, c)); }

/// Sign (-1, 0, +1) of the orientation of (a, b, c, d): sign of det(b - a, c - a, d - a).
inline int orientation(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return sgn(det(b - a, c - a, d - a));
}

/// true iff a and b are parallel (cross product zero; a zero vector is parallel to all).
inline bool parallel(const Vec3& a, const Vec3& b) { return cross(a, b).is_zero(); }

/// The same direction scaled to coprime integers (positive multiple). Zero stays zero.
Vec3 primitive_direction(const Vec3& v);

/// The representative of v's parallel class (the line, either sense): coprime integers with
/// the first nonzero component positive. Zero stays zero.
Vec3 line_direction(const Vec3& v);

/// "x,y,z" with exact numbers (see to_string(Rational)).
std::string to_string(const Vec3& v);

}  // namespace cstate
