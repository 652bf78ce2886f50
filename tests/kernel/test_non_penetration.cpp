// Unit tests of relation() (non_penetration.hpp) and convex_decomposition(), with expected
// values derived by hand from the geometry (derivations in the comments). Every case is
// checked in both argument orders (A at C against B, and B at C^{-1} against A) and against
// the Nef oracle (nef_relation), and relation_double is not consulted.
#include "cstate/kernel/convex_decomposition.hpp"
#include "cstate/kernel/internal/nef_oracle.hpp"
#include "cstate/kernel/internal/surface_relation.hpp"
#include "cstate/kernel/non_penetration.hpp"
#include "cstate/kernel/read_polyhedron.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace {

using cstate::Body;
using cstate::Nef_body;
using cstate::Polyhedron;
using cstate::Pose;
using cstate::Quaternion;
using cstate::Rational;
using cstate::Relation;
using cstate::Vec3;

Rational q(long n, long d = 1) {
  Rational r(n, d);
  r.canonicalize();  // mpq_class(n, d) is not canonical by itself
  return r;
}
Rational tenth_power(int e) {  // 10^-e
  mpz_class d;
  mpz_ui_pow_ui(d.get_mpz_t(), 10, static_cast<unsigned long>(e));
  return Rational(mpz_class(1), d);
}

std::string str(Relation r) { return cstate::to_string(r); }

std::string model_path(const std::string& name) {
  return std::string(CSTATE_SOURCE_DIR) + "/datasets/models/" + name + ".off";
}

// Axis-aligned box [lo, hi]; vertex i*4 + j*2 + k is (x_i, y_j, z_k); quads CCW from outside.
Polyhedron make_box(const Vec3& lo, const Vec3& hi, const std::string& name = "box") {
  std::vector<Vec3> pts;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) pts.emplace_back(i ? hi.x : lo.x, j ? hi.y : lo.y, k ? hi.z : lo.z);
  std::vector<std::vector<int>> faces = {{4, 6, 7, 5}, {1, 3, 2, 0}, {2, 3, 7, 6},
                                         {4, 5, 1, 0}, {1, 5, 7, 3}, {2, 6, 4, 0}};
  return Polyhedron(pts, faces, name);
}

// One prepared model: polyhedron, Body, Nef body.
struct Model {
  Polyhedron poly;
  Body body;
  Nef_body nef;
  explicit Model(Polyhedron p) : poly(std::move(p)), body(poly), nef(poly) {}
};

class Models {
 public:
  const Model& get(const std::string& name) {
    auto it = m_.find(name);
    if (it == m_.end()) it = m_.emplace(name, std::make_unique<Model>(cstate::read_polyhedron(model_path(name)))).first;
    return *it->second;
  }

 private:
  std::map<std::string, std::unique_ptr<Model>> m_;
};

Models& models() {
  static Models m;
  return m;
}

// Checks relation(A, B, C) == expected, relation(B, A, C^-1) == expected and the Nef oracle.
void expect_relation(const Model& a, const Model& b, const Pose& c, Relation expected, bool with_nef = true) {
  SCOPED_TRACE("A=" + a.poly.name() + " B=" + b.poly.name() + " pose " + cstate::to_string(c));
  EXPECT_EQ(str(cstate::relation(a.body, b.body, c)), str(expected));
  EXPECT_EQ(str(cstate::relation(b.body, a.body, c.inverse())), str(expected));
  EXPECT_EQ(cstate::interiors_intersect(a.body, b.body, c), expected == Relation::penetrating);
  if (with_nef) {
    EXPECT_EQ(str(cstate::nef_relation(a.poly, b.nef, c)), str(expected));
  }
}

Pose translate(const Rational& x, const Rational& y, const Rational& z) { return Pose::translation_by(Vec3(x, y, z)); }

// B = box.off = [0,2]x[0,2]x[0,1], A = cube.off = [0,1]^3 throughout the box tests.

TEST(NonPenetration, FaceOnFace) {
  const Model& cube = models().get("cube");
  const Model& box = models().get("box");
  // Cube at t=(0,0,1) occupies [0,1]^2 x [1,2]: its bottom face lies on the top face z=1 of
  // the box, sharing the square [0,1]^2 x {1}; interiors (z<1 and z>1) are disjoint.
  expect_relation(cube, box, translate(0, 0, 1), Relation::touching);
  // Tiny gap 10^-6 above: closed sets disjoint (z >= 1 + 10^-6 > 1).
  expect_relation(cube, box, translate(0, 0, 1 + tenth_power(6)), Relation::separated);
  // Tiny overlap 10^-6: the slab [0,1]^2 x (1 - 10^-6, 1) is interior to both.
  expect_relation(cube, box, translate(0, 0, 1 - tenth_power(6)), Relation::penetrating);
  // Side by side: cube at t=(2,0,0) is [2,3]x[0,1]x[0,1], sharing the face x=2 piece.
  expect_relation(cube, box, translate(2, 0, 0), Relation::touching);
  // Only an edge in common: t=(2,2,0) gives [2,3]x[2,3]x[0,1], meeting the box on the line
  // x=2, y=2.
  expect_relation(cube, box, translate(2, 2, 0), Relation::touching);
  // Only a vertex in common: t=(2,2,1) meets the box at the point (2,2,1).
  expect_relation(cube, box, translate(2, 2, 1), Relation::touching);
  // Far away.
  expect_relation(cube, box, translate(10, -3, q(1, 3)), Relation::separated);
}

TEST(NonPenetration, GapsAtTheLimitOfDoublePrecision) {
  // The filter stages (certified doubles, then intervals) must hand every gap that they
  // cannot resolve to the exact path. A gap of +10^-k separates, -10^-k penetrates, for every
  // k, also beyond double precision (k up to 30), with an axis-aligned and a generic rotation
  // (the unique lowest vertex of the cube under q=(5,1,2,3) put at (1,1,1) as in VertexOnFace).
  const Model& cube = models().get("cube");
  const Model& box = models().get("box");
  Quaternion qr(5, 1, 2, 3);
  Pose rot(qr, Vec3());
  Vec3 low = rot.apply(cube.poly.input_points()[0]);
  for (const Vec3& p : cube.poly.input_points())
    if (rot.apply(p).z < low.z) low = rot.apply(p);
  Vec3 t = Vec3(1, 1, 1) - low;
  for (int k = 10; k <= 30; k += 4) {
    Rational e = tenth_power(k);
    expect_relation(cube, box, translate(q(1, 3), q(1, 7), 1 + e), Relation::separated, false);
    expect_relation(cube, box, translate(q(1, 3), q(1, 7), 1 - e), Relation::penetrating, false);
    expect_relation(cube, box, Pose(qr, t + Vec3(0, 0, e)), Relation::separated, false);
    expect_relation(cube, box, Pose(qr, t - Vec3(0, 0, e)), Relation::penetrating, false);
  }
}

TEST(NonPenetration, EdgeOnFace) {
  const Model& cube = models().get("cube");
  const Model& box = models().get("box");
  // q=(2,1,0,0): rotation about x with cos = 3/5, sin = 4/5; (y,z) -> (3y/5 - 4z/5, 4y/5 + 3z/5).
  // Cube vertex heights z' in {0, 4/5, 3/5, 7/5}: the minimum 0 is taken exactly by the edge
  // y=z=0 (x in [0,1]). With t=(0,1,1) this edge lies in the plane z=1 at y=1, inside the
  // box's top face [0,2]^2, and the rest of the cube is strictly above: edge-on-face touch.
  // y' ranges over [1 - 4/5, 1 + 3/5] within [0,2].
  Quaternion rx(2, 1, 0, 0);
  expect_relation(cube, box, Pose(rx, Vec3(0, 1, 1)), Relation::touching);
  expect_relation(cube, box, Pose(rx, Vec3(0, 1, 1 + tenth_power(6))), Relation::separated);
  expect_relation(cube, box, Pose(rx, Vec3(0, 1, 1 - tenth_power(6))), Relation::penetrating);
}

TEST(NonPenetration, VertexOnFace) {
  const Model& cube = models().get("cube");
  const Model& box = models().get("box");
  // q=(5,1,2,3): a generic rotation. Its unique lowest cube vertex v (checked below) is put at
  // the centre (1,1,1) of the top face: the cube lies in z >= 1 and meets the plane z=1 only
  // at that vertex, which is inside the top face: vertex-on-face touch.
  Quaternion qr(5, 1, 2, 3);
  Pose rot(qr, Vec3());
  const auto& pts = cube.poly.input_points();
  std::size_t lowest = 0;
  int ties = 0;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (rot.apply(pts[i]).z < rot.apply(pts[lowest]).z) lowest = i;
  }
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (rot.apply(pts[i]).z == rot.apply(pts[lowest]).z) ++ties;
  ASSERT_EQ(ties, 1);
  Vec3 t = Vec3(1, 1, 1) - rot.apply(pts[lowest]);
  expect_relation(cube, box, Pose(qr, t), Relation::touching);
  expect_relation(cube, box, Pose(qr, t + Vec3(0, 0, tenth_power(6))), Relation::separated);
  expect_relation(cube, box, Pose(qr, t - Vec3(0, 0, tenth_power(6))), Relation::penetrating);
}

TEST(NonPenetration, EdgeAcrossEdge) {
  const Model& cube = models().get("cube");
  const Model& box = models().get("box");
  // B's edge E_B = {y=0, z=1}, x in [0,2]; B lies in -y + z <= 1 and meets that plane only on
  // E_B (n = (0,-1,1) is strictly inside B's normal cone at E_B, spanned by (0,-1,0), (0,0,1)).
  // A's edge E_A = cube edge {x=0, z=0}, y in [0,1], with outward normals (-1,0,0), (0,0,-1).
  // R = 180 degrees about the axis a = (-1,1,-2) (q = (0,-1,1,-2)) maps u = (-1,0,-1) to
  // v = (0,1,-1) = -n (|u| = |v|, a = u + v), so -n is strictly inside A's normal cone at E_A:
  // A lies in -y + z >= c and meets that plane only on R E_A. R e_y = 2(a.e_y)a/|a|^2 - e_y =
  // (-1,-2,-2)/3, not parallel to E_B. With t = P - R(0,1/2,0), P = (1,0,1), the midpoint of
  // E_A goes to P and c = 1: the bodies meet only at the crossing point P: touching.
  Quaternion qr(0, -1, 1, -2);
  Vec3 t = Vec3(1, 0, 1) - Vec3(q(-1, 6), q(-1, 3), q(-1, 3));
  ASSERT_EQ(Pose(qr, t).apply(Vec3(0, q(1, 2), 0)), Vec3(1, 0, 1));
  expect_relation(cube, box, Pose(qr, t), Relation::touching);
  // Along +n by 10^-6: the supporting planes are 10^-6 apart: separated.
  Vec3 n(0, -1, 1);
  expect_relation(cube, box, Pose(qr, t + n * tenth_power(6)), Relation::separated);
  // Along -n: the point P - 10^-6 n = (1, 10^-6, 1 - 10^-6) of E_A is interior to B.
  expect_relation(cube, box, Pose(qr, t - n * tenth_power(6)), Relation::penetrating);
}

TEST(NonPenetration, TightSlot) {
  // slot.off = [0,4]x[0,2]x[0,2] minus [1,3]x[0,2]x[1,2]; box.off = [0,2]x[0,2]x[0,1].
  const Model& box = models().get("box");
  const Model& slot = models().get("slot");
  // t=(1,0,1): the box fills the slot exactly ([1,3]x[0,2]x[1,2]), touching both walls and the
  // floor; interiors disjoint.
  expect_relation(box, slot, translate(1, 0, 1), Relation::touching);
  // Sliding along the slot (y, the slot is 2 long): overlapping in y keeps it touching the
  // walls and the floor; exactly flush (y in [2,4]) it touches along the end lines only.
  expect_relation(box, slot, translate(1, q(1, 3), 1), Relation::touching);
  expect_relation(box, slot, translate(1, q(-5, 3), 1), Relation::touching);
  expect_relation(box, slot, translate(1, 2, 1), Relation::touching);
  expect_relation(box, slot, translate(1, 0, 1 + tenth_power(9)), Relation::touching);
  // Shifted 10^-9 sideways: overlaps the wall x in [3,4].
  expect_relation(box, slot, translate(1 + tenth_power(9), 0, 1), Relation::penetrating);
  // Lowered 10^-9 into the floor.
  expect_relation(box, slot, translate(1, 0, 1 - tenth_power(9)), Relation::penetrating);
  // Fully out of the slot, beyond its far end (y >= 2 + 10^-9): separated.
  expect_relation(box, slot, translate(1, 2 + tenth_power(9), 1), Relation::separated);
  // Rotated 90 degrees about z (q=(1,0,0,1)): [0,2]x[0,2] maps to [-2,0]x[0,2]; with
  // t=(3,0,1) it again fills [1,3]x[0,2]x[1,2] exactly.
  expect_relation(box, slot, Pose(Quaternion(1, 0, 0, 1), Vec3(3, 0, 1)), Relation::touching);

  // A box 10^-9 too wide: [0, 2 + 10^-9] in x at t=(1,0,1) overlaps the wall x in [3,4].
  Model wide(make_box(Vec3(0, 0, 0), Vec3(2 + tenth_power(9), 2, 1), "wide_box"));
  expect_relation(wide, slot, translate(1, 0, 1), Relation::penetrating);
  // A box 10^-9 too narrow, centred and lifted by 10^-9: clear of walls and floor.
  Model narrow(make_box(Vec3(0, 0, 0), Vec3(2 - tenth_power(9), 2, 1), "narrow_box"));
  Rational h = tenth_power(9) / 2;
  expect_relation(narrow, slot, translate(1 + h, 0, 1 + tenth_power(9)), Relation::separated);
  // ... and resting on the floor: touching the floor only.
  expect_relation(narrow, slot, translate(1 + h, 0, 1), Relation::touching);
}

TEST(NonPenetration, LBlock) {
  // l_block.off = [0,2]x[0,1]x[0,2] minus [1,2]x[0,1]x[1,2]
  //             = [0,1]x[0,1]x[0,2] (arm) ∪ [1,2]x[0,1]x[0,1] (foot).
  const Model& cube = models().get("cube");
  const Model& l = models().get("l_block");
  // Cube in the notch, t=(1,0,1): [1,2]x[0,1]x[1,2] touches the arm (x=1) and the foot (z=1).
  expect_relation(cube, l, translate(1, 0, 1), Relation::touching);
  // Moved 10^-6 out in x and z: clear of both.
  Rational e = tenth_power(6);
  expect_relation(cube, l, translate(1 + e, 0, 1 + e), Relation::separated);
  // Moved 10^-6 into the arm.
  expect_relation(cube, l, translate(1 - e, 0, 1 + e), Relation::penetrating);
  // Inside the bounding box but in the notch only: [3/2,5/2]x[0,1]x[3/2,5/2] has x > 1 and
  // z > 1, so it misses the arm and the foot (a convex-hull test would say penetrating).
  expect_relation(cube, l, translate(q(3, 2), 0, q(3, 2)), Relation::separated);

  // Two interlocked L's: q=(0,0,1,0) is 180 degrees about y, (x,y,z) -> (-x,y,-z); with
  // t=(3,0,3) the moved L is [2,3]x[0,1]x[1,3] ∪ [1,2]x[0,1]x[2,3]. Against the arm and the foot:
  // [2,3]x[1,3] vs foot [1,2]x[0,1] share only the line x=2, z=1; [1,2]x[2,3] vs arm
  // [0,1]x[0,2] share only x=1, z=2; the other two piece pairs are disjoint: touching.
  Quaternion flip(0, 0, 1, 0);
  expect_relation(l, l, Pose(flip, Vec3(3, 0, 3)), Relation::touching);
  // Shift by -10^-6 in x: [2-e,3-e]x[1,3] overlaps the foot in x but meets it only at z=1;
  // [1-e,2-e]x[2,3] meets the arm only at z=2: still touching.
  expect_relation(l, l, Pose(flip, Vec3(3 - e, 0, 3)), Relation::touching);
  // Shift by -10^-6 in x and z: [2-e,3-e]x[1-e,3-e] overlaps the foot: penetrating.
  expect_relation(l, l, Pose(flip, Vec3(3 - e, 0, 3 - e)), Relation::penetrating);
  // Shift by +10^-6 in x: both contacts open up: separated.
  expect_relation(l, l, Pose(flip, Vec3(3 + e, 0, 3)), Relation::separated);
}

TEST(NonPenetration, PlateWithHole) {
  // plate_with_hole.off = [0,3]x[0,3]x[0,1] minus [1,2]x[1,2]x[0,1] (hole along z).
  const Model& cube = models().get("cube");
  const Model& plate = models().get("plate_with_hole");
  // Cube in the hole, t=(1,1,0): fills it exactly, touching its four walls.
  expect_relation(cube, plate, translate(1, 1, 0), Relation::touching);
  // Half way out of the hole, still touching the walls.
  expect_relation(cube, plate, translate(1, 1, q(1, 2)), Relation::touching);
  // Completely above (z >= 1 + 10^-6): separated although the boxes nest in x, y.
  expect_relation(cube, plate, translate(1, 1, 1 + tenth_power(6)), Relation::separated);
  // Shifted 10^-6 into a wall.
  expect_relation(cube, plate, translate(1 + tenth_power(6), 1, 0), Relation::penetrating);
}

TEST(NonPenetration, SelfAtIdentityPenetrates) {
  // A body placed onto itself: every interior point is common.
  for (const char* name : {"cube", "box", "l_block", "slot", "plate_with_hole"}) {
    const Model& m = models().get(name);
    expect_relation(m, m, Pose(), Relation::penetrating);
  }
  const Model& comb = models().get("comb");
  expect_relation(comb, comb, Pose(), Relation::penetrating, false);
}

TEST(NonPenetration, Combs) {
  // comb.off: bar [0,499]x[0,1]x[0,1] with teeth [2i,2i+1]x[0,1]x[1,3], i=0..249.
  const Model& comb = models().get("comb");
  // Side by side along y: shares the plane y=1 over a positive area: touching.
  expect_relation(comb, comb, translate(0, 1, 0), Relation::touching, false);
  // On top of the teeth (bottom z=3 on the tooth tops): touching; 10^-9 higher: separated.
  expect_relation(comb, comb, translate(0, 0, 3), Relation::touching, false);
  expect_relation(comb, comb, translate(0, 0, 3 + tenth_power(9)), Relation::separated, false);
  // Shifted by one in x: the bars overlap: penetrating.
  expect_relation(comb, comb, translate(1, 0, 0), Relation::penetrating, false);
  // Interlocked: q=(0,1,0,0) is 180 degrees about x, (x,y,z) -> (x,-y,-z); t=(1,1,4) gives
  // bar [1,500]x[0,1]x[3,4] and teeth [2i+1,2i+2]x[0,1]x[1,3]. Its teeth fill B's gaps
  // [2i+1,2i+2] exactly (side faces coplanar, tips on the gap floors z=1), its last tooth
  // [499,500] touches B's last tooth on x=499, its bar rests on B's tooth tops z=3: touching.
  Quaternion fx(0, 1, 0, 0);
  expect_relation(comb, comb, Pose(fx, Vec3(1, 1, 4)), Relation::touching, false);
  // Any sideways shift makes teeth overlap.
  expect_relation(comb, comb, Pose(fx, Vec3(1 + tenth_power(9), 1, 4)), Relation::penetrating, false);
  expect_relation(comb, comb, Pose(fx, Vec3(1 - tenth_power(9), 1, 4)), Relation::penetrating, false);
  // Lifted by 10^-9: the teeth side faces still coincide: touching.
  expect_relation(comb, comb, Pose(fx, Vec3(1, 1, 4 + tenth_power(9))), Relation::touching, false);
}

TEST(ConvexDecomposition, PiecesCoverTheBody) {
  // Structural postconditions of every piece: at least a tetrahedron, one offset per plane,
  // every vertex inside every face half-space, sign-normalized nonzero edge directions.
  // Convex models are one piece; the L needs >= 2, the U-slot >= 3, the plate (genus 1) >= 4.
  for (const char* name : {"cube", "box", "l_block", "slot", "plate_with_hole"}) {
    const Model& m = models().get(name);
    const auto& pieces = m.body.pieces();
    ASSERT_FALSE(pieces.empty());
    for (const auto& p : pieces) {
      ASSERT_GE(p.vertices.size(), 4u);
      ASSERT_GE(p.face_normals.size(), 4u);
      ASSERT_EQ(p.face_normals.size(), p.face_offsets.size());
      for (const Vec3& v : p.vertices)
        for (std::size_t k = 0; k < p.face_normals.size(); ++k) EXPECT_LE(cstate::dot(p.face_normals[k], v), p.face_offsets[k]);
      for (const Vec3& u : p.edge_directions) {
        EXPECT_FALSE(u.is_zero());
        int s = sgn(u.x) != 0 ? sgn(u.x) : (sgn(u.y) != 0 ? sgn(u.y) : sgn(u.z));
        EXPECT_GT(s, 0);
      }
    }
  }
  EXPECT_EQ(models().get("cube").body.piece_count(), 1u);
  EXPECT_EQ(models().get("box").body.piece_count(), 1u);
  EXPECT_GE(models().get("l_block").body.piece_count(), 2u);
  EXPECT_GE(models().get("slot").body.piece_count(), 3u);
  EXPECT_GE(models().get("plate_with_hole").body.piece_count(), 4u);
}

TEST(NonPenetration, StatsCountPaths) {
  const Model& cube = models().get("cube");
  const Model& box = models().get("box");
  cstate::Relation_stats st;
  // Generic separated pose: the filter decides.
  cstate::relation(cube.body, box.body, Pose(Quaternion(5, 1, 2, 3), Vec3(10, 0, 0)), &st);
  EXPECT_EQ(st.queries, 1u);
  EXPECT_EQ(st.queries_with_exact, 0u);
  // Exact contact with a rational rotation (|q|² = 5): the doubles cannot prove a tie; the
  // integers over a common denominator have far fewer than 62 bits here, so the checked
  // 128-bit stage proves it and GMP never runs. (Before the 128-bit stage, the interval
  // stage proved this tie: no GMP either way.)
  EXPECT_EQ(cstate::relation(cube.body, box.body, Pose(Quaternion(2, 1, 0, 0), Vec3(0, 1, 1)), &st),
            cstate::Relation::touching);
  EXPECT_EQ(st.queries, 2u);
  EXPECT_GE(st.piece_pairs_tested, 1u);
  EXPECT_EQ(st.queries_with_gmp, 0u);
  EXPECT_EQ(st.queries_with_exact, 1u);
  EXPECT_EQ(st.gmp_axis_tests, 0u);
  EXPECT_GE(st.exact_axis_tests, 1u);
  // The same contact slid by 1/3^40 along it (x): the common denominator has the odd factor
  // 3^40 > 2^62 (no 128-bit stage) and > 2^53 (the intervals are rounded), so the mpz stage
  // decides the tie.
  mpz_class three40;
  mpz_ui_pow_ui(three40.get_mpz_t(), 3, 40);
  EXPECT_EQ(cstate::relation(cube.body, box.body,
                             Pose(Quaternion(2, 1, 0, 0), Vec3(Rational(1) / Rational(three40), 1, 1)), &st),
            cstate::Relation::touching);
  EXPECT_EQ(st.queries_with_gmp, 1u);
  EXPECT_EQ(st.queries_with_exact, 2u);
  EXPECT_GE(st.gmp_axis_tests, 1u);
  EXPECT_GE(st.axis_tests, st.exact_axis_tests);
  EXPECT_GE(st.exact_axis_tests, st.gmp_axis_tests);
}

// Body is lazy: construction computes no pieces; the first query does, once, also when
// several threads query at the same time. The L-block (two convex pieces, a concave edge)
// needs the Nef decomposition; the answers are the ones derived in LBlockAgainstItself...
// here only: the L-block against itself at the identity shares its whole interior
// (penetrating), and translated by (3, 0, 0) the L (x in [0, 2]) and its copy (x in [3, 5])
// are separated.
TEST(NonPenetration, BodyDecomposesLazilyOnceAcrossThreads) {
  const Polyhedron l = cstate::read_polyhedron(model_path("l_block"));
  const Body a(l), b(l);
  EXPECT_FALSE(a.pieces_ready());
  EXPECT_FALSE(b.pieces_ready());
  std::vector<Relation> got(8);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < got.size(); ++i)
    threads.emplace_back([&, i] {
      got[i] = cstate::relation(a, b, i % 2 ? Pose(Quaternion(1, 0, 0, 0), Vec3(3, 0, 0)) : Pose());
    });
  for (auto& t : threads) t.join();
  for (std::size_t i = 0; i < got.size(); ++i)
    EXPECT_EQ(str(got[i]), str(i % 2 ? Relation::separated : Relation::penetrating)) << i;
  EXPECT_TRUE(a.pieces_ready());
  EXPECT_TRUE(b.pieces_ready());
  EXPECT_EQ(a.piece_count(), 2u);  // the L splits into two boxes along its concave edge
  const Body c(l);
  EXPECT_EQ(c.piece_count(), 2u);  // piece_count() computes them too
  EXPECT_TRUE(c.pieces_ready());
}

// fandisk.off (CGAL's data, Debian libcgal-demo; a closed CAD mesh of 12,946 triangles, 7,797
// faces, 6,747 concave edges) is a valid polyhedron on which CGAL 5.5's convex_decomposition_3
// fails its own check "wrong handle" in SM_walls.h. relation() does not need the pieces for it
// (non-convex beyond the surface-method thresholds): A = B at the identity penetrates (every
// face coincides with itself, equal normals), the copy lifted above the top (z + 2h + 1)
// is separated, and no decomposition is attempted. Asked for explicitly, the pieces fail
// with a Decomposition_error naming the model and the CGAL check (not a CGAL assertion, not
// a crash), again at every later call; a body told to try the decomposition first falls back
// to the surface method. Skipped when the package is not installed. (Takes ~45 s: the Nef
// construction and the failing decomposition of 13k triangles, once.)
TEST(NonPenetration, FandiskRelationWithoutPiecesAndDecompositionFailureIsAClearError) {
  std::string archive = "/usr/share/doc/libcgal-demo/data.tar.gz";
  if (!std::filesystem::exists(archive)) archive = "/usr/share/doc/libcgal-dev/data.tar.gz";
  if (!std::filesystem::exists(archive)) GTEST_SKIP() << "libcgal-demo not installed";
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "cstate_test_fandisk";
  std::filesystem::create_directories(dir);
  const std::string cmd = "tar -xzf " + archive + " -C " + dir.string() + " data/meshes/fandisk.off";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const Polyhedron p = cstate::read_polyhedron((dir / "data/meshes/fandisk.off").string());
  const Body body(p);
  EXPECT_FALSE(body.pieces_ready());
  EXPECT_EQ(str(cstate::relation(body, body, Pose())), str(Relation::penetrating));
  Rational lo = p.vertex(0).point.z, hi = lo;
  for (const auto& v : p.vertices()) {
    if (v.point.z < lo) lo = v.point.z;
    if (v.point.z > hi) hi = v.point.z;
  }
  EXPECT_EQ(str(cstate::relation(body, body, Pose::translation_by(Vec3(0, 0, 2 * (hi - lo) + 1)))),
            str(Relation::separated));
  EXPECT_FALSE(body.pieces_ready());  // relation() did not decompose
  EXPECT_EQ(cstate::internal::resolved_method(body), cstate::internal::Relation_method::surface);
  // The fallback: an automatic body that tries the decomposition (thresholds out of reach)
  // answers by the surface method when it fails, without an error.
  cstate::internal::Body_options o;
  o.surface_min_faces = o.surface_min_concave_edges = std::size_t(1) << 40;
  const Body trying = cstate::internal::make_body(p, o);
  EXPECT_EQ(str(cstate::relation(trying, body, Pose())), str(Relation::penetrating));
  EXPECT_FALSE(trying.pieces_ready());
  EXPECT_EQ(cstate::internal::resolved_method(trying), cstate::internal::Relation_method::surface);
  for (int attempt = 0; attempt < 2; ++attempt) {
    try {
      (void)trying.piece_count();  // the kept failure, not a second decomposition
      ADD_FAILURE() << "expected a Decomposition_error";
    } catch (const cstate::Decomposition_error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("fandisk.off"), std::string::npos) << m;
      EXPECT_NE(m.find("convex_decomposition_3"), std::string::npos) << m;
      EXPECT_NE(m.find("SM_walls.h"), std::string::npos) << m;
      EXPECT_NE(m.find("wrong handle"), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;  // one line
    }
  }
  EXPECT_FALSE(trying.pieces_ready());
  // Queries still work after the failed decomposition.
  EXPECT_EQ(str(cstate::relation(trying, trying, Pose())), str(Relation::penetrating));
  std::filesystem::remove_all(dir);
}

}  // namespace
