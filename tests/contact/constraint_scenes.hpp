// Meshes, element look-ups and rigid motions for the constraint and neighbour tests
// (test_constraints.cpp, test_neighbours.cpp). Namespace cstate::test::ct, so that it can be
// included together with scenes.hpp.
#pragma once

#include "../kernel/test_models.hpp"
#include "cstate/kernel/error.hpp"
#include "cstate/kernel/polyhedron.hpp"
#include "cstate/kernel/pose.hpp"

#include <algorithm>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace cstate::test::ct {

/// Newell normal (twice the vector area) of a loop of points.
inline Vec3 loop_normal(const std::vector<Vec3>& pts, const std::vector<int>& loop) {
  Vec3 n;
  for (std::size_t i = 0; i < loop.size(); ++i)
    n += cross(pts[static_cast<std::size_t>(loop[i])], pts[static_cast<std::size_t>(loop[(i + 1) % loop.size()])]);
  return n;
}

/// The loop reversed when its Newell normal points against `outward`.
inline std::vector<int> oriented_loop(const std::vector<Vec3>& pts, std::vector<int> loop, const Vec3& outward) {
  if (sgn(dot(loop_normal(pts, loop), outward)) < 0) std::reverse(loop.begin(), loop.end());
  return loop;
}

/// A convex polytope from its points and face loops (any orientation): each loop is turned
/// to face away from the centroid of the points.
inline Mesh convex_mesh(std::vector<Vec3> pts, const std::vector<std::vector<int>>& loops) {
  Vec3 c;
  for (const auto& p : pts) c += p;
  c = c / Rational(static_cast<long>(pts.size()));
  Mesh m;
  m.points = pts;
  for (const auto& l : loops) m.faces.push_back(oriented_loop(pts, l, pts[static_cast<std::size_t>(l[0])] - c));
  return m;
}

/// The tetrahedron of the e-e-cross scene: its edge P0P1 = (1/2, s, −s), s ∈ [−1, 1], crosses
/// the x-axis at (1/2, 0, 0); every point of it satisfies y + z ≤ 0, with equality only on
/// P0P1 (P2 = (3/2,−1,−1), P3 = (−1/2,−1,−1)).
inline Mesh cross_tetrahedron() {
  const Rational h = Rational(1) / 2;
  return convex_mesh({Vec3(h, -1, 1), Vec3(h, 1, -1), Vec3(3 * h, -1, -1), Vec3(-h, -1, -1)},
                     {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}});
}

/// The cube [−1,2]³ with the corner cube (0,2]³ removed: a concave corner at the origin whose
/// three inner faces x = 0, y = 0, z = 0 (outward normals +x, +y, +z, each the square
/// [0,2]² with 4 edges and 4 vertices) hold a unit box A = [0,1]³ in three f-f contacts.
inline Mesh corner_block() {
  Mesh m;
  m.points = {Vec3(-1, -1, -1), Vec3(2, -1, -1), Vec3(2, 2, -1), Vec3(-1, 2, -1), Vec3(-1, -1, 2),
              Vec3(2, -1, 2),   Vec3(-1, 2, 2),  Vec3(0, 0, 0),  Vec3(2, 0, 0),   Vec3(0, 2, 0),
              Vec3(0, 0, 2),    Vec3(2, 2, 0),   Vec3(2, 0, 2),  Vec3(0, 2, 2)};
  const std::vector<std::pair<std::vector<int>, Vec3>> faces = {
      {{0, 1, 2, 3}, Vec3(0, 0, -1)},        {{0, 1, 5, 4}, Vec3(0, -1, 0)},
      {{0, 3, 6, 4}, Vec3(-1, 0, 0)},        {{1, 2, 11, 8, 12, 5}, Vec3(1, 0, 0)},
      {{3, 2, 11, 9, 13, 6}, Vec3(0, 1, 0)}, {{4, 5, 12, 10, 13, 6}, Vec3(0, 0, 1)},
      {{7, 9, 13, 10}, Vec3(1, 0, 0)},       {{7, 8, 12, 10}, Vec3(0, 1, 0)},
      {{7, 8, 11, 9}, Vec3(0, 0, 1)}};
  for (const auto& [loop, n] : faces) m.faces.push_back(oriented_loop(m.points, loop, n));
  return m;
}

/// The L prism of the wall scenes: profile (−1,−1),(3,−1),(3,0),(0,0),(0,3),(−1,3) over
/// z ∈ [−1, 2]: a floor y = 0 (normal +y, x ∈ [0,3]) and a wall x = 0 (normal +x, y ∈ [0,3])
/// meeting in the concave edge x = y = 0.
inline Mesh l_prism() { return extrude({{-1, -1}, {3, -1}, {3, 0}, {0, 0}, {0, 3}, {-1, 3}}, -1, 2); }

/// The V-groove block: profile (−2,−3),(3,−3),(3,2),(1/2,−1/2),(−2,2) over z ∈ [−2, 3]; the
/// groove faces are x + y = 0 (normal (1,1,0)) and y − x = −1 (normal (−1,1,0)), meeting at
/// x = 1/2, y = −1/2. The unit box rests on them with its edges x = y = 0 and x = 1, y = 0.
inline Mesh groove_block() {
  const Rational h = Rational(1) / 2;
  return extrude({{-2, -3}, {3, -3}, {3, 2}, {h, -h}, {-2, 2}}, -2, 3);
}

/// The mesh with every point moved by g.
inline Mesh moved(const Mesh& m, const Pose& g) {
  Mesh out = m;
  for (auto& p : out.points) p = g.apply(p);
  return out;
}

// --- element look-ups by coordinates (in the model's own frame) ---------------------------

inline int vertex_at(const Polyhedron& p, const Vec3& x) {
  for (std::size_t i = 0; i < p.vertices().size(); ++i)
    if (p.vertices()[i].point == x) return static_cast<int>(i);
  throw Precondition_error("no vertex at " + to_string(x));
}

inline int edge_between(const Polyhedron& p, const Vec3& x, const Vec3& y) {
  for (std::size_t i = 0; i < p.edges().size(); ++i) {
    const Vec3& s = p.edge_source(static_cast<int>(i));
    const Vec3& t = p.edge_target(static_cast<int>(i));
    if ((s == x && t == y) || (s == y && t == x)) return static_cast<int>(i);
  }
  throw Precondition_error("no edge " + to_string(x) + " -- " + to_string(y));
}

/// The face with outward normal in the sense of n and plane n·x = offset_along_n.
inline int face_with(const Polyhedron& p, const Vec3& n, const Rational& offset_along_n) {
  for (std::size_t i = 0; i < p.faces().size(); ++i) {
    const Face& f = p.faces()[i];
    if (!parallel(f.normal, n) || sgn(dot(f.normal, n)) <= 0) continue;
    // f.normal = λ n with λ > 0; the plane is n·x = offset / λ.
    const Rational lambda = dot(f.normal, n) / dot(n, n);
    if (f.offset / lambda == offset_along_n) return static_cast<int>(i);
  }
  throw Precondition_error("no face with normal " + to_string(n));
}

// --- random rational rigid motions ----------------------------------------------------------

/// A rational rigid motion: a random integer quaternion with components in [−4, 4] and a
/// translation with components p/q, |p| ≤ 20, 1 ≤ q ≤ 7.
inline Pose random_motion(std::mt19937& rng) {
  std::uniform_int_distribution<int> qd(-4, 4), num(-20, 20), den(1, 7);
  for (;;) {
    int w = qd(rng), x = qd(rng), y = qd(rng), z = qd(rng);
    if (w == 0 && x == 0 && y == 0 && z == 0) continue;
    Vec3 t(Rational(num(rng)) / den(rng), Rational(num(rng)) / den(rng), Rational(num(rng)) / den(rng));
    return Pose(Quaternion(w, x, y, z), t);
  }
}

}  // namespace cstate::test::ct
