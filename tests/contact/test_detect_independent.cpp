// An independent check of detect() on convex pairs: the CF of touching convex bodies is the
// single PC (smallest face of A containing A ∩ B, smallest face of B containing A ∩ B),
// which lp_classifier.hpp computes with exact LPs and no predicate of contact/. The poses
// are exact first contacts of drops along rational directions (see first_contact below).
#include "cstate/contact/detect.hpp"
#include "lp_classifier.hpp"
#include "scenes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <optional>
#include <random>

using namespace cstate;
namespace T = cstate::test;

namespace {

Rational frac(long n, long d) { return Rational(n) / d; }

// The 24 rotations of the cube as integer quaternions: the identity; 90° about each axis
// ((1,±1,0,0) ...); 180° about each axis; 180° about the six face diagonals ((0,1,±1,0) ...);
// 120° about the four body diagonals ((1,±1,±1,±1)).
const int cube_rotations[24][4] = {
    {1, 0, 0, 0},  {1, 1, 0, 0},  {1, -1, 0, 0}, {1, 0, 1, 0},  {1, 0, -1, 0}, {1, 0, 0, 1},
    {1, 0, 0, -1}, {0, 1, 0, 0},  {0, 0, 1, 0},  {0, 0, 0, 1},  {0, 1, 1, 0},  {0, 1, -1, 0},
    {0, 1, 0, 1},  {0, 1, 0, -1}, {0, 0, 1, 1},  {0, 0, 1, -1}, {1, 1, 1, 1},  {1, 1, 1, -1},
    {1, 1, -1, 1}, {1, 1, -1, -1}, {1, -1, 1, 1}, {1, -1, 1, -1}, {1, -1, -1, 1}, {1, -1, -1, -1}};

// The first contact of a drop: A at rotation q and translation t(s) = aim + s·d for s ≤ 0,
// where at s = 0 the bodies share a point (aim puts a point of A on a point of B), so they are
// not separated there. For convex A and B the set of s where they meet is a closed interval
// [s*, s**] ∋ 0: on s ≤ 0, "not separated" holds exactly from s* on, and s* is the first
// contact. s* is the parameter at which a facet inequality of the configuration obstacle
// B ⊕ (−A) becomes tight (one that is violated just before s*, so its rate along d is not
// zero); those facets come from a vertex of A on a face plane of B, a vertex of B on a face
// plane of A, or an edge line of A meeting an edge line of B — each a linear equation in s:
//   vertex v of A, face (n, c) of B:  n·(R v + aim + s d) = c;
//   vertex w of B, face (n, c) of A:  (R n)·(w − aim − s d) = c;
//   edges p + λu (A, moved) and w + μv (B): (p + s d − w)·(u × v) = 0.
// Sorted, the candidates s ≤ 0 (and 0 itself) are searched by bisection for the first that
// is not separated; returns its pose, or nothing if the bodies are separated at s = 0.
std::optional<Pose> first_contact(const Body& A, const Body& B, const Quaternion& q, const Vec3& aim, const Vec3& d,
                                  Relation* at_contact) {
  const Polyhedron &pa = A.polyhedron(), &pb = B.polyhedron();
  const Pose rot(q, Vec3());
  std::vector<Rational> cand{Rational(0)};
  auto add = [&](const Rational& num, const Rational& den) {
    if (sgn(den) == 0) return;
    Rational s = num / den;
    if (sgn(s) <= 0) cand.push_back(std::move(s));
  };
  std::vector<Vec3> va;  // A's vertices, rotated and moved by aim
  for (const auto& v : pa.vertices()) va.push_back(rot.apply(v.point) + aim);
  for (const auto& v : va)
    for (const auto& f : pb.faces()) add(f.offset - dot(f.normal, v), dot(f.normal, d));
  for (const auto& f : pa.faces()) {
    const Vec3 n = rot.apply_to_vector(f.normal);
    for (const auto& w : pb.vertices()) add(dot(n, w.point - aim) - f.offset, dot(n, d));
  }
  for (std::size_t i = 0; i < pa.edges().size(); ++i) {
    const Edge& ea = pa.edges()[i];
    const Vec3& p = va[static_cast<std::size_t>(ea.vertices[0])];
    const Vec3 u = va[static_cast<std::size_t>(ea.vertices[1])] - p;
    for (std::size_t j = 0; j < pb.edges().size(); ++j) {
      const Vec3& w = pb.edge_source(static_cast<int>(j));
      const Vec3 m = cross(u, pb.edge_direction(static_cast<int>(j)));
      add(dot(w - p, m), dot(d, m));
    }
  }
  std::sort(cand.begin(), cand.end());
  cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
  auto pose_at = [&](const Rational& s) { return Pose(q, aim + s * d); };
  if (relation(A, B, pose_at(cand.back())) == Relation::separated) return std::nullopt;
  std::size_t lo = 0, hi = cand.size() - 1;  // invariant: cand[hi] not separated
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (relation(A, B, pose_at(cand[mid])) == Relation::separated)
      lo = mid + 1;
    else
      hi = mid;
  }
  const Pose pose = pose_at(cand[hi]);
  *at_contact = relation(A, B, pose);
  return pose;
}

Quaternion random_quaternion(std::mt19937_64& g, int range) {
  std::uniform_int_distribution<int> c(-range, range);
  for (;;) {
    int w = c(g), x = c(g), y = c(g), z = c(g);
    if (w || x || y || z) return Quaternion(w, x, y, z);
  }
}

// A point of an element of p (in p's frame): a vertex; a point k/4 along an edge (k = 1..3);
// the vertex average of a face (interior: the faces of a convex body are convex).
Vec3 element_point(const Polyhedron& p, std::mt19937_64& g) {
  auto pick = [&](std::size_t n) { return static_cast<int>(std::uniform_int_distribution<std::size_t>(0, n - 1)(g)); };
  switch (g() % 3) {
    case 0: return p.vertex(pick(p.vertices().size())).point;
    case 1: {
      const int e = pick(p.edges().size());
      return p.edge_source(e) + frac(static_cast<long>(1 + g() % 3), 4) * p.edge_direction(e);
    }
    default: {
      const Face& f = p.faces()[static_cast<std::size_t>(pick(p.faces().size()))];
      Vec3 c;
      for (int v : f.vertices) c += p.vertex(v).point;
      return c / Rational(static_cast<long>(f.vertices.size()));
    }
  }
}

struct Pair {
  const char* name;
  T::Mesh a, b;
};

// Six convex pairs. Which PC types they can give (the counts are recorded by the test):
//  * cube/box, wedge/box, hex prism/wedge: with a cube rotation (flat faces stay axis-aligned
//    or, for the wedge's slanted face, keep their edges on axes) the drops land flush: f-f,
//    f-e, e-f, e-e-touch (parallel edges along a common line); generic rotations give v-f,
//    f-v and e-e-cross, and the drops aimed vertex-to-vertex or edge-to-vertex give v-v, v-e,
//    e-v when the direction makes that pair the first contact.
//  * tetra/tetra, octahedron/box, octahedron/tetra: sharp vertices, so the aimed v-v, v-e, e-v
//    and v-f contacts; with cube rotations the octahedron's faces (normals (±1,±1,±1)) meet
//    the regular tetrahedron's faces (normals (±1,±1,±1) too) flush, and their edges (along
//    (1,±1,0) and the like) lie along each other. The octahedron never lies flush on the box,
//    whatever the rotation (derived at the end of the test).
std::vector<Pair> pairs() {
  const Vec3 o(0, 0, 0);
  return {{"cube/box", T::box(0, 0, 0, 1, 1, 1), T::box(0, 0, 0, 3, 2, 1)},
          {"wedge/box", T::wedge(2, 1, 1), T::box(0, 0, 0, 2, 2, 2)},
          {"hex prism/wedge", T::hexagonal_prism(1), T::wedge(3, 2, 2)},
          {"tetra/tetra", T::tetrahedron(o, Vec3(2, 0, 0), Vec3(0, 2, 0), Vec3(0, 0, 2)),
           T::tetrahedron(o, Vec3(1, 1, 0), Vec3(1, 0, 1), Vec3(0, 1, 1))},
          {"octahedron/box", T::octahedron(1), T::box(-1, -1, -1, 1, 1, 1)},
          {"octahedron/tetra", T::octahedron(2), T::tetrahedron(o, Vec3(2, 2, 0), Vec3(2, 0, 2), Vec3(0, 2, 2))}};
}

}  // namespace

TEST(DetectIndependent, LpClassifierAgreesWithDetectOnFirstContactDrops) {
  std::mt19937_64 g(20261215);
  std::map<Pc_type, int> by_type;
  std::map<std::string, std::map<Pc_type, int>> by_pair_type;
  int poses = 0;
  std::size_t lps = 0;
  for (const auto& pr : pairs()) {
    const Polyhedron pa = T::make(pr.a, "A"), pb = T::make(pr.b, "B");
    ASSERT_TRUE(pa.is_convex() && pb.is_convex()) << pr.name;
    Contact_body A(pa), B(pb);
    int pair_poses = 0;
    for (int k = 0; k < 250; ++k) {
      // Rotation: a cube rotation half of the time (flush contacts), else a random integer
      // quaternion (generic). Direction: an axis half of the time, else small integers.
      const int mode = static_cast<int>(g() % 4);
      Quaternion q;
      if (mode < 2) {
        const int* c = cube_rotations[g() % 24];
        q = Quaternion(c[0], c[1], c[2], c[3]);
      } else {
        q = random_quaternion(g, mode == 2 ? 3 : 12);
      }
      Vec3 d;
      if (g() % 2) {
        d[static_cast<int>(g() % 3)] = g() % 2 ? 1 : -1;
      } else {
        std::uniform_int_distribution<int> c(-3, 3);
        while (d.is_zero()) d = Vec3(c(g), c(g), c(g));
      }
      const Pose rot(q, Vec3());
      const Vec3 aim = element_point(pb, g) - rot.apply(element_point(pa, g));
      Relation rel = Relation::separated;
      const std::optional<Pose> pose = first_contact(A.body(), B.body(), q, aim, d, &rel);
      ASSERT_TRUE(pose.has_value()) << pr.name << ": separated at s = 0, where the aimed points coincide";
      // The first contact of convex bodies along a line is a touching pose (shown above).
      ASSERT_EQ(rel, Relation::touching) << pr.name << " at " << to_string(*pose);
      T::Lp_pair lp(pa, pb, *pose);
      ASSERT_EQ(lp.relation(), Relation::touching) << pr.name << " at " << to_string(*pose);
      const Principal_contact pc = lp.principal_contact();
      lps += lp.lp_count();
      const Detect_result r = detect(A, B, *pose);
      ASSERT_EQ(r.status, Detect_status::contact) << pr.name << " at " << to_string(*pose);
      ASSERT_EQ(to_string(r.cf), to_string(Contact_formation({pc}))) << pr.name << " at " << to_string(*pose);
      // The roles swapped (B placed by the inverse pose against A): the mirrored PC.
      const Detect_result m = detect(B, A, pose->inverse());
      ASSERT_EQ(to_string(m.cf), to_string(Contact_formation({{mirrored(pc.type), pc.b, pc.a}})))
          << pr.name << " swapped, at " << to_string(*pose);
      ++by_type[pc.type];
      ++by_pair_type[pr.name][pc.type];
      ++pair_poses;
    }
    poses += pair_poses;
    RecordProperty(std::string(pr.name) + " poses", pair_poses);
  }
  EXPECT_GE(poses, 1000);
  // Octahedron (A) against box (B): no rational rotation R makes R(±1,±1,±1) (A's face
  // normals, length √3) parallel to an axis (B's normals and edges): R maps rational vectors
  // to rational vectors of the same length, and √3 is irrational. Nor can it put a box edge
  // in an octahedron face plane (R(1,1,1) with a zero component: 3 is no sum of two rational
  // squares), nor make an octahedron edge R(1,−1,0) (length √2) parallel to an axis. So
  // f-f, f-e and e-e-touch never occur for that pair; e-f can ((1,−1,0) ↦ (0,1,1)).
  for (Pc_type t : {Pc_type::f_f, Pc_type::f_e, Pc_type::e_e_touch})
    EXPECT_EQ(by_pair_type["octahedron/box"][t], 0) << to_string(t);
  for (const auto& [name, m] : by_pair_type)
    for (const auto& [t, c] : m) RecordProperty(name + " " + to_string(t), c);
  RecordProperty("LPs", static_cast<int>(lps));
  for (Pc_type t : all_pc_types) {
    // Every type is hit; with this seed each at least 64 times (recorded), asserted >= 25.
    RecordProperty(to_string(t), by_type[t]);
    EXPECT_GE(by_type[t], 25) << to_string(t);
  }
}

TEST(DetectIndependent, LpClassifierOnHandDerivedPoses) {
  // The classifier itself checked on poses derived by hand: the unit cube [0,1]³ against
  // the box [0,3] × [0,2] × [0,1] (element ids in scenes.hpp).
  const Polyhedron a = T::make(T::box(0, 0, 0, 1, 1, 1)), b = T::make(T::box(0, 0, 0, 3, 2, 1));
  auto pc = [&](const Polyhedron& x, const Polyhedron& y, const Pose& p) {
    return to_string(T::Lp_pair(x, y, p).principal_contact());
  };
  // Moved by (1, 1/2, 1): A's bottom f0 (now z = 1) inside B's top f1.
  EXPECT_EQ(pc(a, b, Pose::translation_by(Vec3(1, frac(1, 2), 1))), "f-f(f0,f1)");
  // Moved by (5/2, 0, 1): A's bottom [5/2, 7/2] × [0, 1] overlaps B's top [0, 3] × [0, 2] in
  // [5/2, 3] × [0, 1], positive area: still f-f, though A ∩ B reaches B's edge x = 3.
  EXPECT_EQ(pc(a, b, Pose::translation_by(Vec3(frac(5, 2), 0, 1))), "f-f(f0,f1)");
  // Moved by (3, 0, 1): A's bottom meets B's top only along x = 3, y in [0, 1]: A's edge e1
  // (v0-v3, x = 0, z = 0, along y) on B's top f1, inside B's edge e10 (v5-v6, x = 3, z = 1) —
  // the segment y in [0, 1] of that edge; A's face f5 (x = 0) touches B's face f3 (x = 3) in
  // the same segment. Smallest faces: A's e1 (tight: f0 and f5), B's e10 (f1 and f3); the
  // segment has positive length along the edges: e-e-touch.
  EXPECT_EQ(pc(a, b, Pose::translation_by(Vec3(3, 0, 1))), "e-e-touch(e1,e10)");
  // Moved by (3, 2, 0): A's edge e2 (v0-v4, x = y = 0) along B's edge e6 (v2-v6, x = 3, y = 2).
  EXPECT_EQ(pc(a, b, Pose::translation_by(Vec3(3, 2, 0))), "e-e-touch(e2,e6)");
  // Moved by (3, 2, 1): only A's v0 (0,0,0) at B's v6 (3,2,1).
  EXPECT_EQ(pc(a, b, Pose::translation_by(Vec3(3, 2, 1))), "v-v(v0,v6)");
  // The scenes of test_detect.cpp with their derivations there: the cube tilted on its edge
  // e0 on the table top f1; the cube on its vertex v1; crossing ridges of two diamond prisms.
  const Polyhedron table = T::make(T::box(-10, -10, -1, 10, 10, 0));
  EXPECT_EQ(pc(a, table, Pose(Quaternion(2, 1, 0, 0), Vec3())), "e-f(e0,f1)");
  EXPECT_EQ(pc(a, table, Pose(Quaternion(6, 3, 2, -1), Vec3(0, 0, frac(3, 5)))), "v-f(v1,f1)");
  EXPECT_EQ(pc(table, a, Pose(Quaternion(6, 3, 2, -1), Vec3(0, 0, frac(3, 5))).inverse()), "f-v(f1,v1)");
  EXPECT_EQ(pc(table, a, Pose(Quaternion(2, 1, 0, 0), Vec3()).inverse()), "f-e(f1,e0)");
  // The cube's v0 at the middle of the top-front edge e8 of [0,2] × [0,2] × [0,1] (scene
  // "vertex on an edge" of test_detect.cpp), and the same with the roles swapped.
  const Polyhedron flat = T::make(T::box(0, 0, 0, 2, 2, 1));
  const Pose on_edge(Quaternion(1, 1, -1, 0), Vec3(1, 0, 1));
  EXPECT_EQ(pc(a, flat, on_edge), "v-e(v0,e8)");
  EXPECT_EQ(pc(flat, a, on_edge.inverse()), "e-v(e8,v0)");
  const Polyhedron diamond = T::make(T::extrude({{1, 0}, {0, 1}, {-1, 0}, {0, -1}}, -5, 5));
  EXPECT_EQ(pc(diamond, diamond, Pose(Quaternion(1, 0, 1, 0), Vec3(0, 2, 0))), "e-e-cross(e7,e4)");
  // Relations: up by 1/10^9 separated, down by 1/10^9 penetrating, on top touching.
  const Rational eps = frac(1, 1000000000);
  EXPECT_EQ(T::Lp_pair(a, b, Pose::translation_by(Vec3(0, 0, 1 + eps))).relation(), Relation::separated);
  EXPECT_EQ(T::Lp_pair(a, b, Pose::translation_by(Vec3(0, 0, 1 - eps))).relation(), Relation::penetrating);
  EXPECT_EQ(T::Lp_pair(a, b, Pose::translation_by(Vec3(0, 0, 1))).relation(), Relation::touching);
  // A non-convex body is refused.
  EXPECT_THROW(T::Lp_pair(T::make(T::l_block()), b, Pose()), std::logic_error);
}
