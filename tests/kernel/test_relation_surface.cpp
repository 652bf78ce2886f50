// Unit tests of the surface method of relation() (internal/surface_relation.hpp,
// proofs/relation-surface.md): scenes whose answers are derived by hand from the geometry
// (the derivations are in the comments), each checked with the surface method forced on
// both bodies, in both argument orders, and against the convex-piece method; plus the
// automatic choice of the method and the laziness of Body.
#include "cstate/kernel/internal/nef_oracle.hpp"
#include "cstate/kernel/internal/surface_relation.hpp"
#include "cstate/kernel/non_penetration.hpp"
#include "cstate/kernel/read_polyhedron.hpp"

#include "test_models.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <unistd.h>
#include <utility>
#include <vector>

namespace {

using cstate::Body;
using cstate::Polyhedron;
using cstate::Pose;
using cstate::Quaternion;
using cstate::Rational;
using cstate::Relation;
using cstate::Vec3;
using cstate::internal::Relation_method;
namespace t = cstate::test;

std::string str(Relation r) { return cstate::to_string(r); }

Rational q(long n, long d = 1) { return Rational(n) / d; }
Rational tiny() { return Rational(1) / Rational(cstate::Integer("1000000000000")); }  // 10^-12

// A (placed by c) against B, by the surface method both ways and by the convex pieces.
void expect_relation(const Polyhedron& a, const Polyhedron& b, const Pose& c, Relation expected, const std::string& what) {
  const Body sa = cstate::internal::make_body(a, Relation_method::surface);
  const Body sb = cstate::internal::make_body(b, Relation_method::surface);
  const Body pa = cstate::internal::make_body(a, Relation_method::convex_pieces);
  const Body pb = cstate::internal::make_body(b, Relation_method::convex_pieces);
  cstate::Relation_stats stats;
  EXPECT_EQ(str(cstate::relation(sa, sb, c, &stats)), str(expected)) << what;
  EXPECT_EQ(stats.surface_queries, 1u) << what;
  EXPECT_EQ(str(cstate::relation(sb, sa, c.inverse())), str(expected)) << what << " (swapped)";
  EXPECT_EQ(str(cstate::relation(pa, pb, c)), str(expected)) << what << " (convex pieces)";
}

// The lowest vertex (least z) of a polyhedron moved by the rotation r, and whether it is the
// only one at that height.
std::pair<Vec3, bool> lowest(const Polyhedron& p, const Pose& r) {
  Vec3 low = r.apply(p.vertex(0).point);
  int count = 0;
  for (const auto& v : p.vertices()) {
    const Vec3 x = r.apply(v.point);
    if (x.z < low.z) {
      low = x;
      count = 1;
    } else if (x.z == low.z) {
      ++count;
    }
  }
  return {low, count == 1};
}

const Polyhedron& cube() {
  static const Polyhedron p = t::make(t::box(0, 0, 0, 1, 1, 1), "cube");
  return p;
}
const Polyhedron& slab() {  // [0,2] x [0,2] x [0,1]
  static const Polyhedron p = t::make(t::box(0, 0, 0, 2, 2, 1), "slab");
  return p;
}

// Cube on the slab's top face z = 1: the cube lies in z >= 1 + dz, the slab in z <= 1.
TEST(SurfaceRelation, CubeOnSlabFaceEdgeVertex) {
  // Face on face inside the top (opposite normals): touching; lifted: separated; sunk:
  // the bottom of the cube is inside the slab: penetrating.
  expect_relation(cube(), slab(), Pose::translation_by(Vec3(q(1, 2), q(1, 2), 1)), Relation::touching, "face on face");
  expect_relation(cube(), slab(), Pose::translation_by(Vec3(q(1, 2), q(1, 2), 1 + tiny())), Relation::separated, "lifted");
  expect_relation(cube(), slab(), Pose::translation_by(Vec3(q(1, 2), q(1, 2), 1 - tiny())), Relation::penetrating, "sunk");
  // Side by side, sharing the plane x = 2 over a rectangle: touching; pushed in: penetrating.
  expect_relation(cube(), slab(), Pose::translation_by(Vec3(2, q(1, 2), 0)), Relation::touching, "side faces");
  expect_relation(cube(), slab(), Pose::translation_by(Vec3(2 - tiny(), q(1, 2), 0)), Relation::penetrating, "side pushed");
  // The cube [2,3] x [1,2] x [1,2] meets the slab only along the segment x = 2, z = 1,
  // y in [1, 2] (edge on edge, parallel); [2,3]^2 x [1,2] only at the corner (2, 2, 1).
  expect_relation(cube(), slab(), Pose::translation_by(Vec3(2, 1, 1)), Relation::touching, "edge on edge");
  expect_relation(cube(), slab(), Pose::translation_by(Vec3(2, 2, 1)), Relation::touching, "vertex on vertex");
  expect_relation(cube(), slab(), Pose::translation_by(Vec3(2, 2, 1 + tiny())), Relation::separated, "vertex lifted");
}

// The cube turned about x by the rational rotation q = (2, 1, 0, 0) (cos θ = 3/5,
// sin θ = 4/5): its edges along x stay horizontal, so it rests on its lowest edge — an edge
// on a face, whose two endpoints have a fan ray in the plane. Then turned generically by
// q = (5, 2, 1, 3): its lowest vertex is unique and rests alone on the face (a convex vertex
// whose fan rays all point up). Dropped exactly, the cube lies in z >= 1 and meets z = 1:
// touching; 10^-12 lower it penetrates, higher it is separated.
TEST(SurfaceRelation, TurnedCubeOnEdgeAndOnVertex) {
  for (const Quaternion& r : {Quaternion(2, 1, 0, 0), Quaternion(5, 2, 1, 3)}) {
    const Pose rot(r, Vec3());
    const auto [low, unique] = lowest(cube(), rot);
    const bool on_vertex = r.y() != 0;
    EXPECT_EQ(unique, on_vertex);
    const Vec3 t = Vec3(1, 1, 1) - Vec3(low.x, low.y, low.z);  // the lowest point onto (1, 1, 1)
    const std::string what = on_vertex ? "on a vertex" : "on an edge";
    expect_relation(cube(), slab(), Pose(r, t), Relation::touching, what);
    expect_relation(cube(), slab(), Pose(r, t + Vec3(0, 0, tiny())), Relation::separated, what + ", lifted");
    expect_relation(cube(), slab(), Pose(r, t - Vec3(0, 0, tiny())), Relation::penetrating, what + ", sunk");
  }
}

// The L-block (profile (0,0),(2,0),(2,1),(1,1),(1,2),(0,2), z in [0,1]) has the notch
// [1,2] x [1,2] x [0,1] outside it, bounded by a concave edge x = y = 1 whose endpoints are
// saddle vertices. B ∩ {x >= 1, y >= 1} lies in the notch walls, so a cube inside
// {x >= 1, y >= 1} never penetrates B; it touches when it meets the walls or the L's top.
TEST(SurfaceRelation, CubeInTheNotchOfTheL) {
  const Polyhedron l = t::make(t::l_block(), "l_block");
  // Half way down the notch: faces x = 1 and y = 1 of the cube on the notch walls (opposite
  // normals), its vertical edge along the concave edge, the saddle vertex (1,1,1) on it.
  expect_relation(cube(), l, Pose::translation_by(Vec3(1, 1, q(1, 2))), Relation::touching, "in the notch");
  // Sitting on top of the notch: it meets the L only along the two top edges of the walls.
  expect_relation(cube(), l, Pose::translation_by(Vec3(1, 1, 1)), Relation::touching, "on the notch");
  // Moved 10^-12 towards -x: its part x < 1 with y in [1, 2], z in [1/2, 1] is in the L's arm.
  expect_relation(cube(), l, Pose::translation_by(Vec3(1 - tiny(), 1, q(1, 2))), Relation::penetrating, "into the wall");
  // Moved 10^-12 away from both walls: disjoint.
  expect_relation(cube(), l, Pose::translation_by(Vec3(1 + tiny(), 1 + tiny(), q(1, 2))), Relation::separated, "free");
  // Turned about z by q = (2, 0, 0, 1) (cos θ = 3/5, sin θ = 4/5) about its own vertical
  // edge placed on the concave edge: the cube's right-angle wedge spans directions θ to
  // θ + 90° ≈ 53°..143° while the free wedge of the notch spans 0°..90°, so the cube enters
  // the L's arm (x < 1): penetrating — a convex edge against a concave edge, not aligned.
  expect_relation(cube(), l, Pose(Quaternion(2, 0, 0, 1), Vec3(1, 1, q(1, 2))), Relation::penetrating, "turned in the corner");
}

// Boundaries disjoint: decided by ray parity. The cube scaled to [1/4, 3/4]^3 lies inside
// the slab (penetrating); turned by any rotation about its centre (1, 1, 1/2) it stays
// inside (its half diagonal √3/4 < 1/2, the distance to the slab's faces). In the hole
// [1,2]^2 of the plate with a hole, [5/4, 7/4]^2 x [1/4, 3/4] touches nothing: separated.
TEST(SurfaceRelation, ContainedOrInTheHole) {
  const Polyhedron small = t::make(t::box(-q(1, 4), -q(1, 4), -q(1, 4), q(1, 4), q(1, 4), q(1, 4)), "small");
  expect_relation(small, slab(), Pose::translation_by(Vec3(1, 1, q(1, 2))), Relation::penetrating, "inside");
  expect_relation(small, slab(), Pose(Quaternion(3, -1, 2, 5), Vec3(1, 1, q(1, 2))), Relation::penetrating, "inside, turned");
  expect_relation(slab(), small, Pose::translation_by(Vec3(-1, -1, -q(1, 2))), Relation::penetrating, "contains");
  const Polyhedron plate = t::make(t::plate_with_hole(), "plate");
  expect_relation(small, plate, Pose::translation_by(Vec3(q(3, 2), q(3, 2), q(1, 2))), Relation::separated, "in the hole");
  // Far away, and the slab moved onto itself (every face coincides with equal normals).
  expect_relation(small, plate, Pose::translation_by(Vec3(10, 10, 10)), Relation::separated, "far");
  expect_relation(slab(), slab(), Pose(), Relation::penetrating, "itself");
}

// A comb of n teeth as a prism: bar [0, 2n−1] x [0,1] (in x, y) with teeth [2i, 2i+1] x [1,3],
// z in [0,1]; every gap between teeth has two concave edges: 2 (n − 1) of them.
Polyhedron comb(int n) {
  std::vector<std::pair<Rational, Rational>> poly{{0, 0}, {2 * n - 1, 0}};
  for (int i = n - 1; i >= 0; --i) {
    poly.emplace_back(2 * i + 1, 1);
    poly.emplace_back(2 * i + 1, 3);
    poly.emplace_back(2 * i, 3);
    poly.emplace_back(2 * i, 1);
  }
  poly.erase(poly.begin() + 2);  // (2n − 1, 1) and (0, 1) lie inside the straight end walls
  poly.pop_back();
  return t::make(t::extrude(poly, 0, 1), "comb" + std::to_string(n));
}

// The automatic choice: convex bodies and small non-convex ones use the convex pieces; a
// non-convex body with at least kSurfaceMinConcaveEdges concave edges uses the surface
// method and never computes pieces (Body stays lazy; pieces only when asked).
TEST(SurfaceRelation, AutomaticChoice) {
  const Body box(slab());
  EXPECT_EQ(cstate::internal::resolved_method(box), Relation_method::convex_pieces);
  const Body l(t::make(t::l_block(), "l_block"));
  EXPECT_EQ(cstate::internal::resolved_method(l), Relation_method::convex_pieces);
  const int teeth = static_cast<int>(cstate::internal::kSurfaceMinConcaveEdges / 2) + 2;
  const Polyhedron big = comb(teeth);
  ASSERT_GE(big.concave_edge_count(), cstate::internal::kSurfaceMinConcaveEdges);
  ASSERT_LT(big.faces().size(), cstate::internal::kSurfaceMinFaces);
  const Body a(big), b(big);
  // The second comb shifted by one tooth pitch along x: the bars overlap over x in
  // [2, 2n − 1]: penetrating. Shifted by 3 along y: its bar (y in [3, 4]) rests on the first's
  // tooth tips (y = 3), the first lies in y <= 3, the second in y >= 3: touching. Shifted by
  // (1, 2): its bar y in [2, 3], x in [1, 2n] crosses the first's tooth [2, 3] x [1, 3]:
  // penetrating. Stacked along z (z = 1 shared): touching; 10^-12 higher: separated.
  cstate::Relation_stats stats;
  EXPECT_EQ(str(cstate::relation(a, b, Pose::translation_by(Vec3(2, 0, 0)), &stats)), str(Relation::penetrating));
  EXPECT_EQ(str(cstate::relation(a, b, Pose::translation_by(Vec3(0, 3, 0)), &stats)), str(Relation::touching));
  EXPECT_EQ(str(cstate::relation(a, b, Pose::translation_by(Vec3(1, 2, 0)), &stats)), str(Relation::penetrating));
  EXPECT_EQ(str(cstate::relation(a, b, Pose::translation_by(Vec3(0, 0, 1)), &stats)), str(Relation::touching));
  EXPECT_EQ(str(cstate::relation(a, b, Pose::translation_by(Vec3(0, 0, 1 + tiny())), &stats)), str(Relation::separated));
  EXPECT_EQ(stats.surface_queries, 5u);
  EXPECT_EQ(cstate::internal::resolved_method(a), Relation_method::surface);
  EXPECT_FALSE(a.pieces_ready());
  EXPECT_FALSE(b.pieces_ready());
}

// Combs interlocked: the second comb turned by 180° about z (q = (0, 0, 0, 1): x → −x,
// y → −y) and translated by (2n, 4): its bar is [1, 2n] x [3, 4], its teeth
// [2n − 2i − 1, 2n − 2i] x [1, 3]: the first's gaps [2j + 1, 2j + 2] x [1, 3] (j = n − i − 1)
// and, for i = 0, the strip [2n − 1, 2n] beside the first's end wall. The first comb's teeth
// [2j, 2j + 1] x [1, 3] and bar [0, 2n − 1] x [0, 1] share only faces with it (tooth sides,
// tooth tips against the bar, teeth bottoms on the bar): touching. Moved 10^-12 along x, a
// tooth enters the next tooth: penetrating. Lifted 10^-12 along y, the tooth sides still
// coincide: touching; lifted by 2 + 10^-12, the teeth tips y = 3 of the first lie below
// the second's teeth bottoms 3 + 10^-12: separated.
TEST(SurfaceRelation, InterlockedCombs) {
  const int n = 6;
  const Polyhedron c = comb(n);
  const Pose lock(Quaternion(0, 0, 0, 1), Vec3(2 * n, 4, 0));
  expect_relation(c, c, lock, Relation::touching, "interlocked");
  expect_relation(c, c, Pose(Quaternion(0, 0, 0, 1), Vec3(2 * n + tiny(), 4, 0)), Relation::penetrating, "shifted");
  expect_relation(c, c, Pose(Quaternion(0, 0, 0, 1), Vec3(2 * n, 4 + tiny(), 0)), Relation::touching, "lifted");
  expect_relation(c, c, Pose(Quaternion(0, 0, 0, 1), Vec3(2 * n, 6 + tiny(), 0)), Relation::separated, "lifted out");
}

// Concurrent first queries on the same surface bodies prepare the surface data once and give
// the answers of a sequential run (per-thread scratch, call_once preparation).
TEST(SurfaceRelation, ConcurrentQueries) {
  const Polyhedron l = t::make(t::l_block(), "l_block");
  std::vector<Pose> poses;
  for (int k = 0; k < 64; ++k)
    poses.emplace_back(Quaternion(1 + k % 3, k % 5 - 2, k % 2, 1), Vec3(q(k % 7, 3) - 1, q(k % 5, 2) - 1, q(k % 3, 4)));
  std::vector<Relation> expected;
  {
    const Body a = cstate::internal::make_body(l, Relation_method::surface);
    for (const Pose& c : poses) expected.push_back(cstate::relation(a, a, c));
  }
  const Body a = cstate::internal::make_body(l, Relation_method::surface);
  const Body b = cstate::internal::make_body(l, Relation_method::surface);
  std::vector<std::vector<Relation>> got(4);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < got.size(); ++i)
    threads.emplace_back([&, i] {
      for (const Pose& c : poses) got[i].push_back(cstate::relation(a, b, c));
    });
  for (auto& th : threads) th.join();
  for (const auto& g : got) EXPECT_EQ(g, expected);
}

// Real meshes from CGAL's data (Debian libcgal-demo; never copied into the repository),
// beyond the thresholds so relation() uses the surface method without any decomposition.
// For a rotation q of A: A's lowest vertex (least z, then x, then y) onto B's highest (the
// same mesh) gives A ⊂ {z ≥ c}, B ⊂ {z ≤ c} with a common point: touching; 10^-9 higher:
// separated; 10^-9 lower: decided by the Nef oracle (nef_relation, ~1 s per query here).
// Skipped when the package is not installed.
TEST(SurfaceRelation, CgalMeshesAgainstTheGeometryAndTheOracle) {
  std::string archive = "/usr/share/doc/libcgal-dev/data.tar.gz";
  if (!std::filesystem::exists(archive)) archive = "/usr/share/doc/libcgal-demo/data.tar.gz";
  if (!std::filesystem::exists(archive)) GTEST_SKIP() << "libcgal-demo is not installed";
  const auto dir = std::filesystem::temp_directory_path() / ("cstate_surface_cgal_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string cmd =
      "tar -xzf " + archive + " -C " + dir.string() + " data/meshes/pinion.off data/meshes/handle.off";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const Rational eps = Rational(1) / 1000000000;
  for (const char* name : {"pinion", "handle"}) {
    const Polyhedron p = cstate::read_polyhedron((dir / "data/meshes" / (std::string(name) + ".off")).string());
    const Body body(p);
    const cstate::Nef_body nef(p);
    cstate::Relation_stats stats;
    for (const Quaternion& r : {Quaternion(1, 0, 0, 0), Quaternion(3, 1, -2, 1), Quaternion(2, 0, 1, 1)}) {
      const Pose rot(r, Vec3());
      auto key = [](const Vec3& x) { return std::array<Rational, 3>{x.z, x.x, x.y}; };
      Vec3 lo = rot.apply(p.vertex(0).point), hi = p.vertex(0).point;
      for (const auto& v : p.vertices()) {
        const Vec3 x = rot.apply(v.point);
        if (key(x) < key(lo)) lo = x;
        if (key(hi) < key(v.point)) hi = v.point;
      }
      const Vec3 t = hi - lo;
      const std::string what = std::string(name) + " q=" + cstate::to_string(Pose(r, t));
      EXPECT_EQ(str(cstate::relation(body, body, Pose(r, t), &stats)), str(Relation::touching)) << what;
      EXPECT_EQ(str(cstate::relation(body, body, Pose(r, t + Vec3(0, 0, eps)), &stats)), str(Relation::separated)) << what;
      const Pose lower(r, t - Vec3(0, 0, eps));
      EXPECT_EQ(str(cstate::relation(body, body, lower, &stats)), str(cstate::nef_relation(p, nef, lower))) << what;
    }
    EXPECT_EQ(stats.surface_queries, 9u);
    EXPECT_FALSE(body.pieces_ready());
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
