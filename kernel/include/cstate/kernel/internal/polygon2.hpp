// cstate/kernel/internal/polygon2.hpp — exact 2-D polygon predicates on a face's projection.
//
// A planar polygon in 3-D is handled in the coordinate plane that drops the dominant axis k
// of its normal n (|n_k| maximal), keeping the two others in cyclic order (k+1, k+2) and
// swapping them when n_k < 0, so that counter-clockwise about n stays counter-clockwise in
// 2-D. Orientation signs are filtered (interval arithmetic, answer only when certain) and
// exact otherwise. Internal: not part of the public API. (Point location in faces is
// contact's internal/geometry.hpp, written over the scalar type of its stages.)
#pragma once

#include "cstate/kernel/vec3.hpp"

#include <array>
#include <vector>

namespace cstate::internal {

struct Point2 {
  Rational u, v;
  double lo_u, hi_u, lo_v, hi_v;  // an enclosing box of (u, v) in doubles (filter only)
};

/// The projection chosen for a plane with (nonzero) normal n.
struct Projection {
  int drop = 2;        // dominant axis of n
  bool swap = false;   // n[drop] < 0
  explicit Projection(const Vec3& n);
  Point2 operator()(const Vec3& p) const;
};

/// Sign of the orientation of (a, b, c): +1 counter-clockwise, 0 collinear, −1 clockwise.
int orient2(const Point2& a, const Point2& b, const Point2& c);

/// Twice the signed area of a closed polygon (exact).
Rational signed_area2(const std::vector<Point2>& loop);

/// true iff the closed polygon is simple: no two non-adjacent edges meet, adjacent edges
/// meet only at their shared vertex (no fold-back), no repeated points.
bool is_simple(const std::vector<Point2>& loop);

/// Triangulation of a simple polygon with positive signed area (collinear vertices allowed):
/// ear clipping, or CGAL's constrained triangulation for large faces and when no ear is
/// left. Returns triangles as index triples into the loop, each CCW with positive area.
std::vector<std::array<int, 3>> triangulate(const std::vector<Point2>& loop);

/// true iff p lies on the closed segment [a, b].
bool on_segment(const Point2& a, const Point2& b, const Point2& p);

/// true iff the closed segments [a, b] and [c, d] have a common point.
bool segments_intersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

}  // namespace cstate::internal
