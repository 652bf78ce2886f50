// Property test of the self-intersection check of Polyhedron validation against an
// independent one: CGAL Polygon_mesh_processing::does_self_intersect on a Surface_mesh over
// Epeck (its own box search and its own handling of triangles sharing an edge or a vertex;
// nothing in common with kernel/src/self_intersection.cpp but the kernel's predicates).
//
// The meshes: an octahedron whose faces are subdivided twice (128 triangles, 66 vertices,
// closed, consistently oriented outward), every vertex moved by a random displacement on a
// grid of 1/2. Small displacements keep the surface embedded, larger ones fold triangles
// through each other; the coarse grid makes exact touching (a vertex on another triangle,
// coplanar neighbours) happen too. For every mesh: cstate rejects it with "intersect each other"
// iff PMP finds a self-intersection.
#include "cstate/kernel/error.hpp"
#include "cstate/kernel/polyhedron.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <map>
#include <random>

namespace {

using cstate::Rational;
using cstate::Vec3;

struct Soup {
  std::vector<Vec3> points;
  std::vector<std::vector<int>> faces;
};

// Octahedron (±1, 0, 0), (0, ±1, 0), (0, 0, ±1), faces CCW seen from outside, each
// triangle split into 4 at its edge midpoints, `levels` times.
Soup subdivided_octahedron(int levels) {
  Soup s;
  s.points = {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)};
  // (x, y, z) octant faces: for signs sx, sy, sz the face (X, Y, Z) is CCW from outside when
  // sx·sy·sz > 0, else (X, Z, Y).
  const int X[2] = {0, 1}, Y[2] = {2, 3}, Z[2] = {4, 5};
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < 2; ++c) {
        const bool positive = ((a + b + c) % 2) == 0;
        if (positive)
          s.faces.push_back({X[a], Y[b], Z[c]});
        else
          s.faces.push_back({X[a], Z[c], Y[b]});
      }
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto m = [&](int i, int j) {
      auto key = std::make_pair(std::min(i, j), std::max(i, j));
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      const Vec3 p = (s.points[static_cast<std::size_t>(i)] + s.points[static_cast<std::size_t>(j)]) / Rational(2);
      s.points.push_back(p);
      return mid[key] = static_cast<int>(s.points.size()) - 1;
    };
    std::vector<std::vector<int>> next;
    for (const auto& f : s.faces) {
      const int a = f[0], b = f[1], c = f[2];
      const int ab = m(a, b), bc = m(b, c), ca = m(c, a);
      next.push_back({a, ab, ca});
      next.push_back({ab, b, bc});
      next.push_back({ca, bc, c});
      next.push_back({ab, bc, ca});
    }
    s.faces = std::move(next);
  }
  return s;
}

bool pmp_self_intersects(const Soup& s) {
  using K = CGAL::Exact_predicates_exact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<K::Point_3>;
  Mesh mesh;
  std::vector<Mesh::Vertex_index> v;
  for (const auto& p : s.points) v.push_back(mesh.add_vertex(K::Point_3(K::FT(p.x), K::FT(p.y), K::FT(p.z))));
  for (const auto& f : s.faces) {
    auto fi = mesh.add_face(v[static_cast<std::size_t>(f[0])], v[static_cast<std::size_t>(f[1])],
                            v[static_cast<std::size_t>(f[2])]);
    EXPECT_NE(fi, Mesh::null_face());
  }
  return CGAL::Polygon_mesh_processing::does_self_intersect(mesh);
}

}  // namespace

TEST(SelfIntersectionProperty, AgreesWithPolygonMeshProcessing) {
  const Soup base = subdivided_octahedron(2);
  ASSERT_EQ(base.faces.size(), 128u);
  ASSERT_EQ(base.points.size(), 66u);
  std::mt19937_64 rng(606);
  int intersecting = 0, embedded = 0, other = 0;
  for (int round = 0; round < 800; ++round) {
    // Every vertex (the octahedron scaled by 4: integer coordinates in [-4, 4]) moves by a
    // random multiple of 1/2 in [-spread/2, spread/2] per coordinate; the spread grows with
    // the round (0 .. 4), from embedded surfaces to folded ones. Small half-integers give
    // exact touching and coplanar configurations too.
    const int spread = round / 160;
    std::uniform_int_distribution<int> d(-spread, spread);
    Soup s = base;
    for (auto& p : s.points) p = p * Rational(4) + Vec3(Rational(d(rng)) / 2, Rational(d(rng)) / 2, Rational(d(rng)) / 2);
    bool cstate_intersects = false;
    try {
      cstate::Polyhedron poly(s.points, s.faces, "oct");
      (void)poly;
    } catch (const cstate::Input_error& e) {
      const std::string what = e.what();
      // A triangle made degenerate (three collinear points) or two vertices moved onto one
      // point are refused before the self-intersection step: no verdict to compare.
      if (what.find("has zero area") != std::string::npos || what.find("have the same coordinates") != std::string::npos) {
        ++other;
        continue;
      }
      cstate_intersects = what.find("intersect each other (self-intersection)") != std::string::npos;
      // Otherwise only "oriented inward" can follow the self-intersection step.
      if (!cstate_intersects) {
        EXPECT_NE(what.find("oriented inward"), std::string::npos) << what;
      }
    }
    const bool pmp = pmp_self_intersects(s);
    EXPECT_EQ(cstate_intersects, pmp) << "round " << round;
    (pmp ? intersecting : embedded) += 1;
  }
  // Both outcomes occur (the test can tell a wrong answer either way).
  EXPECT_GT(intersecting, 100);
  EXPECT_GT(embedded, 100);
  RecordProperty("intersecting", intersecting);
  RecordProperty("embedded", embedded);
  RecordProperty("other_rejections", other);
}
