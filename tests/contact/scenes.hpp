// Exact contact scenes for the contact tests. Element ids of the extrude()-built models
// (tests/kernel/test_models.hpp), for a profile of n points p_0..p_{n-1} (CCW):
//   v_i = (p_i, z0), v_{n+i} = (p_i, z1); f0 bottom cap, f1 top cap, f_{2+i} the wall from
//   p_i to p_{i+1}; edges sorted by (lower, higher) vertex id.
// For a box (extrude of (x0,y0),(x1,y0),(x1,y1),(x0,y1)):
//   f0 z=z0 (−z), f1 z=z1 (+z), f2 y=y0 (−y), f3 x=x1 (+x), f4 y=y1 (+y), f5 x=x0 (−x);
//   e0 v0-v1, e1 v0-v3, e2 v0-v4, e3 v1-v2, e4 v1-v5, e5 v2-v3, e6 v2-v6, e7 v3-v7,
//   e8 v4-v5, e9 v4-v7, e10 v5-v6, e11 v6-v7.
#pragma once

#include "../kernel/test_models.hpp"

namespace cstate::test {

/// The cube [−2,2]³ with the open octant (0,2]³ removed: a concave corner at the origin.
/// Faces: f0 z=−2, f1 x=−2, f2 y=−2, f3 z=2 (L), f4 x=2 (L), f5 y=2 (L), and the notch
/// faces f6 z=0 (+z), f7 x=0 (+x), f8 y=0 (+y). v7 = (0,0,0) is concave (three concave
/// edges). 14 vertices, 21 edges.
inline Mesh corner_notch() {
  Mesh m;
  m.points = {{-2, -2, -2}, {2, -2, -2}, {2, 2, -2}, {-2, 2, -2}, {-2, -2, 2}, {2, -2, 2}, {-2, 2, 2},
              {0, 0, 0},    {2, 0, 0},   {0, 2, 0},   {0, 0, 2},   {2, 2, 0},   {2, 0, 2},   {0, 2, 2}};
  m.faces = {{0, 3, 2, 1},         {0, 4, 6, 3},       {0, 1, 5, 4}, {4, 5, 12, 10, 13, 6},
             {1, 2, 11, 8, 12, 5}, {3, 6, 13, 9, 11, 2}, {7, 8, 11, 9}, {7, 9, 13, 10},
             {7, 10, 12, 8}};
  return m;
}

/// A block [−6,6] × [−2,2] × [0,4] with a V-groove along z whose floor edge is the line
/// x = y = 0: profile (−6,−2),(6,−2),(6,2),(2s,2),(0,0),(−2s,2),(−6,2) for half-width
/// factor s (s = 2: sides of slope 1/2, a 127° groove; s = 1: slope 1, a 90° groove).
/// f5 is the groove side from (2s,2) to (0,0), f6 the side from (0,0) to (−2s,2); the
/// groove edge is v4-v11 (concave).
inline Mesh v_groove(int s) {
  return extrude({{-6, -2}, {6, -2}, {6, 2}, {2 * s, 2}, {0, 0}, {-2 * s, 2}, {-6, 2}}, 0, 4);
}

/// A square prism with the diamond profile (0,0),(1,1),(0,2),(−1,1) over z in [z0, z1]:
/// its lowest edge v0-v4 (e2) runs along z through x = y = 0, with faces of slope ±1.
inline Mesh diamond_prism(Rational z0, Rational z1) { return extrude({{0, 0}, {1, 1}, {0, 2}, {-1, 1}}, z0, z1); }

/// A U-shaped block: profile (0,0),(3,0),(3,2),(2,2),(2,1),(1,1),(1,2),(0,2) over z in
/// [0,3]: a slot 1 wide (x in [1,2]) and 1 deep (y in [1,2]). Slot walls: f5 x=2 (−x),
/// f6 floor y=1 (+y), f7 x=1 (+x).
inline Mesh u_slot() { return extrude({{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, 0, 3); }

/// A tetrahedron with vertices v0..v3 = the given points (any orientation; faces are
/// oriented outward by the sign of the volume).
inline Mesh tetrahedron(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3) {
  Mesh m;
  m.points = {p0, p1, p2, p3};
  if (sgn(det(p1 - p0, p2 - p0, p3 - p0)) > 0)
    m.faces = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  else
    m.faces = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {0, 2, 3}};
  return m;
}

/// A square pyramid with apex v0 = (0,0,0) and base (±1, 4, ±1): a sharp convex vertex
/// pointing along −y.
inline Mesh spike() {
  Mesh m;
  m.points = {{0, 0, 0}, {-1, 4, -1}, {1, 4, -1}, {1, 4, 1}, {-1, 4, 1}};
  m.faces = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}, {1, 4, 3, 2}};
  return m;
}

}  // namespace cstate::test

namespace cstate::test {

/// A triangle mesh whose triangles are oriented outward about the interior point c (each
/// triangle (p0,p1,p2) reordered so that det(p1 − p0, p2 − p0, p0 − c) > 0): for convex
/// bodies given by their triangles.
inline Mesh oriented_about(std::vector<Vec3> points, std::vector<std::vector<int>> triangles, const Vec3& c) {
  Mesh m;
  m.points = std::move(points);
  for (auto& t : triangles) {
    const Vec3 &p0 = m.points[static_cast<std::size_t>(t[0])], &p1 = m.points[static_cast<std::size_t>(t[1])],
               &p2 = m.points[static_cast<std::size_t>(t[2])];
    if (sgn(det(p1 - p0, p2 - p0, p0 - c)) < 0) std::swap(t[1], t[2]);
    m.faces.push_back(t);
  }
  return m;
}

/// The octahedron with vertices v0..v5 = (±r,0,0), (0,±r,0), (0,0,±r) in the order +x, −x,
/// +y, −y, +z, −z; 8 triangular faces (one per octant), 12 edges.
inline Mesh octahedron(int r) {
  std::vector<Vec3> p = {{r, 0, 0}, {-r, 0, 0}, {0, r, 0}, {0, -r, 0}, {0, 0, r}, {0, 0, -r}};
  std::vector<std::vector<int>> t;
  for (int x : {0, 1})
    for (int y : {2, 3})
      for (int z : {4, 5}) t.push_back({x, y, z});
  return oriented_about(std::move(p), std::move(t), Vec3());
}

/// The wedge (triangular prism) with right-triangle profile (0,0),(a,0),(0,b) over z in [0,h].
inline Mesh wedge(int a, int b, int h) { return extrude({{0, 0}, {a, 0}, {0, b}}, 0, h); }

/// The prism over the hexagon (2,0),(1,2),(−1,2),(−2,0),(−1,−2),(1,−2) over z in [0,h].
inline Mesh hexagonal_prism(int h) { return extrude({{2, 0}, {1, 2}, {-1, 2}, {-2, 0}, {-1, -2}, {1, -2}}, 0, h); }

}  // namespace cstate::test

namespace cstate::test {

/// The box [0,4]³ with a square pyramid cut from its corner (4,4,4): the pyramid has apex
/// (4,4,4) and base [2,4]² at z = 0, i.e. the open region x > 2 + z/2, y > 2 + z/2 is
/// removed. Vertices v0..v9: (0,0,0), (4,0,0), (4,2,0), (2,2,0), (2,4,0), (0,4,0), (0,0,4),
/// (4,0,4), (4,4,4), (0,4,4). Faces: f0 bottom z=0 (an L), f1 top z=4 (the full square),
/// f2 y=0, f3 x=0, f4 x=4 (below y = 2 + z/2), f5 y=4 (left of x = 2 + z/2), f6 the notch face
/// x = 2 + z/2 (triangle v3 v4 v8), f7 the notch face y = 2 + z/2 (triangle v3 v8 v2).
/// v8 = (4,4,4) is a saddle vertex: five faces (f1, f4, f5, f6, f7), four convex edges (to v7,
/// v9, v2, v4) and one concave edge v3-v8 along (1,1,2), the floor of the notch. The top
/// face f1 keeps its 90° corner at v8 and the body lies below z = 4.
inline Mesh notched_box() {
  Mesh m;
  m.points = {{0, 0, 0}, {4, 0, 0}, {4, 2, 0}, {2, 2, 0}, {2, 4, 0}, {0, 4, 0}, {0, 0, 4}, {4, 0, 4}, {4, 4, 4}, {0, 4, 4}};
  m.faces = {{0, 5, 4, 3, 2, 1}, {6, 7, 8, 9}, {0, 1, 7, 6}, {0, 6, 9, 5},
             {1, 2, 8, 7},       {4, 5, 9, 8}, {3, 4, 8},    {2, 3, 8}};
  return m;
}

}  // namespace cstate::test
