// Tests of contact/constraints.hpp: the equalities of every PC type, their Jacobian rows, the
// exact DOF of CFs, and the rotation axes that keep a CF's orientation equalities.
//
// A is the unit box [0,1]³ (test::box) unless said otherwise; the scenes place it exactly.
// Rotations used (quaternion (w,x,y,z), R = M/|q|², DESIGN.md §3):
//   Q_X = (2,1,0,0): about +x, cos θ = 3/5, sin θ = 4/5: R e_y = (0,3/5,4/5), R e_z = (0,−4/5,3/5).
//   Q_Y = (2,0,1,0): about +y, cos θ = 3/5, sin θ = 4/5: x' = (3x + 4z)/5, z' = (−4x + 3z)/5.
//   Q_G = (3,1,−1,1), |q|² = 12: the third row of M is (2(xz−wy), 2(yz+wx), w²−x²−y²+z²)
//         = (8, 4, 8), so z' = (2x + y + 2z)/3 > 0 for every box point but the origin: the
//         box stands on its vertex v0 = (0,0,0).
#include "cstate/contact/constraints.hpp"
#include "cstate/kernel/error.hpp"
#include "constraint_scenes.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <random>
#include <set>

namespace cstate {
namespace {

using test::box;
using test::ct::edge_between;
using test::ct::face_with;
using test::make;
using test::Mesh;
using test::ct::vertex_at;

const Vec3 origin(0, 0, 0);
const Rational half = Rational(1) / 2;

Pose rotation(int w, int x, int y, int z) { return Pose(Quaternion(w, x, y, z), Vec3()); }

struct Scene {
  std::string name;
  Mesh ma, mb;
  Polyhedron a, b;
  Pose pose;
  Contact_formation cf;
  int dof;
};

using Cf_builder = std::function<std::vector<Principal_contact>(const Polyhedron&, const Polyhedron&)>;

Scene make_scene(std::string name, Mesh ma, Mesh mb, Pose pose, const Cf_builder& cf, int dof) {
  Polyhedron a = make(ma, "A"), b = make(mb, "B");
  Contact_formation c(cf(a, b));
  return Scene{std::move(name), std::move(ma), std::move(mb), std::move(a), std::move(b), std::move(pose), c, dof};
}

/// The same scene with A and B exchanged: B' = A at its file coordinates, A' = B placed by
/// pose⁻¹ (so the relative placement is the same), every PC mirrored. The DOF is a property
/// of the relative motion and does not change.
Scene mirror(const Scene& s) {
  return Scene{s.name + " (mirrored)", s.mb, s.ma, s.b, s.a, s.pose.inverse(), mirrored(s.cf), s.dof};
}

Mesh unit_box() { return box(0, 0, 0, 1, 1, 1); }
Mesh table() { return box(-2, -2, -1, 3, 3, 0); }  // top face z = 0, normal +z

// Expected DOFs, derived by hand:
//  * box on table, f-f: planar sliding (v_x, v_y) + rotation about the normal (ω_z) = 3.
//  * box in the corner, three f-f with normals x, y, z: each f-f fixes its normal's
//    translation and the two rotations about axes in its plane; together all six = 0.
//  * box tilted on its edge (Q_X), e-f: the edge along x lies on z = 0: translations along x
//    and y, rotation about z, rotation about the edge itself = 4.
//  * box on its vertex (Q_G), v-f: one equality = 5.
//  * vertex on vertex, v-v: only the three rotations about the common point = 3.
//  * vertex on edge, v-e: two equalities = 4.
//  * crossing edges, e-e-cross: one equality = 5.
//  * touching edges, e-e-touch: sliding along and rotating about the common line = 2.
//  * box in the V-groove, two e-f with parallel edges along z: sliding along z and the planar
//    rocking of a segment whose ends stay on two lines (3 planar DOF − 2) = 2.
//  * box on the floor against the wall, two f-f (normals y and x): sliding along z = 1.
//  * box on the floor (f-f, normal y) turned by Q_Y so that its vertical edge x = z = 0 lies
//    on the wall x = 0 (e-f): f-f fixes v_y, ω_x, ω_z; the e-f rows at (0,0,0) and (0,1,0)
//    against e_x are (0, e_x) and ((0,0,−1), e_x), adding v_x: rank 4, DOF 2 (sliding along
//    z, rotating about the edge's line).
std::vector<Scene> base_scenes() {
  std::vector<Scene> s;
  s.push_back(make_scene("box on table (f-f)", unit_box(), table(), Pose(),
                         [](const Polyhedron& a, const Polyhedron& b) {
                           return std::vector<Principal_contact>{
                               {Pc_type::f_f, face_with(a, Vec3(0, 0, -1), 0), face_with(b, Vec3(0, 0, 1), 0)}};
                         },
                         3));
  s.push_back(make_scene("box in a corner (3 f-f)", unit_box(), test::ct::corner_block(), Pose(),
                         [](const Polyhedron& a, const Polyhedron& b) {
                           std::vector<Principal_contact> pcs;
                           for (int k = 0; k < 3; ++k) {
                             Vec3 n;
                             n[k] = 1;
                             pcs.push_back({Pc_type::f_f, face_with(a, -n, 0), face_with(b, n, 0)});
                           }
                           return pcs;
                         },
                         0));
  s.push_back(make_scene("box tilted on an edge (e-f)", unit_box(), table(), rotation(2, 1, 0, 0),
                         [](const Polyhedron& a, const Polyhedron& b) {
                           return std::vector<Principal_contact>{
                               {Pc_type::e_f, edge_between(a, origin, Vec3(1, 0, 0)), face_with(b, Vec3(0, 0, 1), 0)}};
                         },
                         4));
  s.push_back(make_scene("box on a vertex (v-f)", unit_box(), table(), rotation(3, 1, -1, 1),
                         [](const Polyhedron& a, const Polyhedron& b) {
                           return std::vector<Principal_contact>{
                               {Pc_type::v_f, vertex_at(a, origin), face_with(b, Vec3(0, 0, 1), 0)}};
                         },
                         5));
  s.push_back(make_scene("vertex on vertex (v-v)", unit_box(), box(-2, -2, -2, 0, 0, 0), rotation(3, 1, -1, 1),
                         [](const Polyhedron& a, const Polyhedron& b) {
                           return std::vector<Principal_contact>{{Pc_type::v_v, vertex_at(a, origin), vertex_at(b, origin)}};
                         },
                         3));
  s.push_back(make_scene("vertex on edge (v-e)", unit_box(), box(-2, -2, -2, 2, 0, 0), rotation(3, 1, -1, 1),
                         [](const Polyhedron& a, const Polyhedron& b) {
                           return std::vector<Principal_contact>{
                               {Pc_type::v_e, vertex_at(a, origin), edge_between(b, Vec3(-2, 0, 0), Vec3(2, 0, 0))}};
                         },
                         4));
  s.push_back(make_scene("crossing edges (e-e-cross)", unit_box(), test::ct::cross_tetrahedron(), Pose(),
                         [](const Polyhedron& a, const Polyhedron& b) {
                           return std::vector<Principal_contact>{
                               {Pc_type::e_e_cross, edge_between(a, origin, Vec3(1, 0, 0)),
                                edge_between(b, Vec3(half, -1, 1), Vec3(half, 1, -1))}};
                         },
                         5));
  s.push_back(make_scene("touching edges (e-e-touch)", unit_box(), box(-2, -2, -2, 3, 0, 0), Pose(),
                         [](const Polyhedron& a, const Polyhedron& b) {
                           return std::vector<Principal_contact>{
                               {Pc_type::e_e_touch, edge_between(a, origin, Vec3(1, 0, 0)),
                                edge_between(b, Vec3(-2, 0, 0), Vec3(3, 0, 0))}};
                         },
                         2));
  s.push_back(make_scene("box in a V-groove (2 e-f)", unit_box(), test::ct::groove_block(), Pose(),
                         [](const Polyhedron& a, const Polyhedron& b) {
                           return std::vector<Principal_contact>{
                               {Pc_type::e_f, edge_between(a, origin, Vec3(0, 0, 1)), face_with(b, Vec3(1, 1, 0), 0)},
                               {Pc_type::e_f, edge_between(a, Vec3(1, 0, 0), Vec3(1, 0, 1)),
                                face_with(b, Vec3(-1, 1, 0), -1)}};
                         },
                         2));
  s.push_back(make_scene("box on floor against wall (2 f-f)", unit_box(), test::ct::l_prism(), Pose(),
                         [](const Polyhedron& a, const Polyhedron& b) {
                           return std::vector<Principal_contact>{
                               {Pc_type::f_f, face_with(a, Vec3(0, -1, 0), 0), face_with(b, Vec3(0, 1, 0), 0)},
                               {Pc_type::f_f, face_with(a, Vec3(-1, 0, 0), 0), face_with(b, Vec3(1, 0, 0), 0)}};
                         },
                         1));
  s.push_back(make_scene("turned box on floor, edge on wall (f-f + e-f)", unit_box(), test::ct::l_prism(),
                         rotation(2, 0, 1, 0),
                         [](const Polyhedron& a, const Polyhedron& b) {
                           return std::vector<Principal_contact>{
                               {Pc_type::f_f, face_with(a, Vec3(0, -1, 0), 0), face_with(b, Vec3(0, 1, 0), 0)},
                               {Pc_type::e_f, edge_between(a, origin, Vec3(0, 1, 0)), face_with(b, Vec3(1, 0, 0), 0)}};
                         },
                         2));
  return s;
}

std::vector<Scene> all_scenes() {
  std::vector<Scene> s = base_scenes();
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n; ++i) s.push_back(mirror(s[i]));
  return s;
}

Pose shifted(const Pose& p, const Vec3& d) { return Pose(p.rotation(), p.translation() + d); }

const Rational tiny = Rational(1) / Integer("1000000000");

// Equality counts per type (constraints.hpp): (orientation, translational).
std::pair<std::size_t, std::size_t> expected_counts(Pc_type t) {
  switch (t) {
    case Pc_type::f_f: return {2, 1};
    case Pc_type::f_e:
    case Pc_type::e_f: return {1, 1};
    case Pc_type::f_v:
    case Pc_type::v_f:
    case Pc_type::e_e_cross: return {0, 1};
    case Pc_type::e_v:
    case Pc_type::v_e: return {0, 2};
    case Pc_type::v_v: return {0, 3};
    case Pc_type::e_e_touch: return {2, 2};
  }
  return {0, 0};
}

TEST(Constraints, DofOfScenesAndTheirMirrors) {
  for (const auto& s : all_scenes()) EXPECT_EQ(dof(s.a, s.b, s.cf, s.pose), s.dof) << s.name;
}

TEST(Constraints, EveryTypeIsCoveredWithItsEqualityCounts) {
  std::set<Pc_type> seen;
  for (const auto& s : all_scenes())
    for (const auto& pc : s.cf.pcs()) {
      seen.insert(pc.type);
      const auto eq = equalities(s.a, s.b, pc, s.pose);
      const auto [no, nt] = expected_counts(pc.type);
      EXPECT_EQ(eq.orientation.size(), no) << s.name << " " << to_string(pc);
      EXPECT_EQ(eq.translational.size(), nt) << s.name << " " << to_string(pc);
    }
  EXPECT_EQ(seen.size(), 10u);
}

TEST(Constraints, EqualitiesHoldAtTheExactPoses) {
  for (const auto& s : all_scenes())
    for (const auto& pc : s.cf.pcs()) EXPECT_TRUE(equalities_hold(s.a, s.b, pc, s.pose)) << s.name << " " << to_string(pc);
}

// Shifting t by δ·(1,2,3), δ = 10⁻⁹, breaks a translational equality of every PC of every
// scene: (1,2,3) is not tangent to any of them — it has a nonzero component along every
// contact normal used (z, (1,1,0), (−1,1,0), x, y, (0,2,2), and in the mirrored scenes
// (0,4,3), (0,−2,−2), ...), and it is parallel to none of the contact lines (x, (2,−2,−1)).
// (The first version of this test used (1,1,1), which is tangent to the V-groove's face
// (−1,1,0)·x = −1: the test rightly failed.)
TEST(Constraints, EqualitiesFailAtShiftedPoses) {
  for (const auto& s : all_scenes()) {
    const Pose p = shifted(s.pose, Vec3(tiny, 2 * tiny, 3 * tiny));
    for (const auto& pc : s.cf.pcs()) EXPECT_FALSE(equalities_hold(s.a, s.b, pc, p)) << s.name << " " << to_string(pc);
  }
}

// A tiny rotation G (quaternion (10⁹, 1, 2, 3), about the generic axis (1,2,3)) applied in the
// world breaks the orientation equalities of every PC that has some.
TEST(Constraints, OrientationEqualitiesFailAtRotatedPoses) {
  const Pose g(Quaternion(Integer("1000000000"), 1, 2, 3), Vec3());
  for (const auto& s : all_scenes()) {
    const Pose p = g.compose(s.pose);
    for (const auto& pc : s.cf.pcs()) {
      const auto eq = equalities(s.a, s.b, pc, p);
      if (eq.orientation.empty()) continue;
      bool all = true;
      for (const auto& o : eq.orientation) all = all && sgn(dot(p.apply_to_vector(o.a_vector), o.b_vector)) == 0;
      EXPECT_FALSE(all) << s.name << " " << to_string(pc);
      EXPECT_FALSE(equalities_hold(s.a, s.b, pc, p)) << s.name << " " << to_string(pc);
    }
  }
}

// Table with its top at z = 1/2, box lowered onto it: A's bottom face f (normal (0,0,−1)) on
// B's top g (normal (0,0,1), offset 1/2). Orientation: (R n_A)·y_i = 0 with n_A = (0,0,−1)
// and y_1, y_2 ⊥ (0,0,1); translational: n_B·t = d_B − n_B·(R p_A) = 1/2 − 0 (every vertex
// of f has z = 0).
TEST(Constraints, FaceFaceEqualityValues) {
  const Polyhedron a = make(unit_box()), b = make(box(-2, -2, -1, 3, 3, half));
  const Principal_contact pc{Pc_type::f_f, face_with(a, Vec3(0, 0, -1), 0), face_with(b, Vec3(0, 0, 1), half)};
  const Pose pose = Pose::translation_by(Vec3(Rational(1) / 3, Rational(1) / 4, half));
  const auto eq = equalities(a, b, pc, pose);
  ASSERT_EQ(eq.orientation.size(), 2u);
  for (const auto& o : eq.orientation) {
    EXPECT_EQ(o.a_vector, Vec3(0, 0, -1));
    EXPECT_EQ(dot(o.b_vector, Vec3(0, 0, 1)), 0);
    EXPECT_FALSE(o.b_vector.is_zero());
  }
  EXPECT_FALSE(parallel(eq.orientation[0].b_vector, eq.orientation[1].b_vector));
  ASSERT_EQ(eq.translational.size(), 1u);
  EXPECT_EQ(eq.translational[0].coefficient, Vec3(0, 0, 1));
  EXPECT_EQ(eq.translational[0].rhs, half);
  EXPECT_TRUE(equalities_hold(a, b, pc, pose));
  // Keeping axes of an f-f: ∥ n_B only.
  const auto k = keeping_axes(a, b, Contact_formation({pc}), pose);
  EXPECT_FALSE(k.any);
  EXPECT_EQ(k.directions, std::vector<Vec3>{Vec3(0, 0, 1)});
}

// v-f and its mirror f-v with the box on its vertex (Q_G) on the table top z = 1/2,
// t = (1/3, 1/4, 1/2):
//  v-f: coefficient n_B = (0,0,1), rhs = d_B − n_B·(R v_A) = 1/2 − 0 = 1/2 (v_A = origin).
//  f-v (A' = table, B' = box, pose' = pose⁻¹ with R' = Rᵀ, t' = −Rᵀ t): m = Rᵀ (0,0,1) =
//  the third row of R = (8,4,8)/12 = (2/3,1/3,2/3); rhs = m·v_B − d_A = 0 − 1/2 = −1/2; and
//  m·t' = −(Rᵀe_z)·(Rᵀt) = −t_z = −1/2 indeed.
TEST(Constraints, VertexFaceAndFaceVertexEqualityValues) {
  const Polyhedron a = make(unit_box()), b = make(box(-2, -2, -1, 3, 3, half));
  const Pose pose(Quaternion(3, 1, -1, 1), Vec3(Rational(1) / 3, Rational(1) / 4, half));
  const Principal_contact vf{Pc_type::v_f, vertex_at(a, origin), face_with(b, Vec3(0, 0, 1), half)};
  auto eq = equalities(a, b, vf, pose);
  ASSERT_EQ(eq.translational.size(), 1u);
  EXPECT_EQ(eq.translational[0].coefficient, Vec3(0, 0, 1));
  EXPECT_EQ(eq.translational[0].rhs, half);
  EXPECT_TRUE(equalities_hold(a, b, vf, pose));

  const Principal_contact fv{Pc_type::f_v, vf.b, vf.a};
  eq = equalities(b, a, fv, pose.inverse());
  ASSERT_EQ(eq.translational.size(), 1u);
  EXPECT_EQ(eq.translational[0].coefficient, Vec3(Rational(2) / 3, Rational(1) / 3, Rational(2) / 3));
  EXPECT_EQ(eq.translational[0].rhs, -half);
  EXPECT_TRUE(equalities_hold(b, a, fv, pose.inverse()));
  // Jacobian rows: v-f at the world point p = R·0 + t = t = (1/3,1/4,1/2):
  // (p × n, n) with p × (0,0,1) = (p_y, −p_x, 0) = (1/4, −1/3, 0); f-v with q = B''s vertex at
  // the origin of its frame: (m × q, −m) = (0, −m).
  EXPECT_EQ(jacobian_rows(a, b, vf, pose),
            (std::vector<std::array<Vec3, 2>>{{Vec3(Rational(1) / 4, -Rational(1) / 3, 0), Vec3(0, 0, 1)}}));
  EXPECT_EQ(jacobian_rows(b, a, fv, pose.inverse()),
            (std::vector<std::array<Vec3, 2>>{
                {Vec3(), Vec3(-Rational(2) / 3, -Rational(1) / 3, -Rational(2) / 3)}}));
}

// e-e-cross of the crossing scene: u_A = (1,0,0), p_A = origin; B's edge from
// P0 = (1/2,−1,1) to P1 = (1/2,1,−1): u_B = (0,2,−2). n = u_A × u_B = (0,2,2);
// rhs = n·(p_B − R p_A) = (0,2,2)·(1/2,−1,1) = 0. Crossing point c = (1/2,0,0):
// row (c × n, n) = ((0,−1,1), (0,2,2)).
TEST(Constraints, EdgeEdgeCrossValues) {
  const Scene s = base_scenes()[6];
  ASSERT_EQ(s.cf.pcs()[0].type, Pc_type::e_e_cross);
  const auto& pc = s.cf.pcs()[0];
  const auto eq = equalities(s.a, s.b, pc, s.pose);
  ASSERT_EQ(eq.translational.size(), 1u);
  EXPECT_EQ(eq.translational[0].coefficient, Vec3(0, 2, 2));
  EXPECT_EQ(eq.translational[0].rhs, 0);
  EXPECT_EQ(jacobian_rows(s.a, s.b, pc, s.pose), (std::vector<std::array<Vec3, 2>>{{Vec3(0, -1, 1), Vec3(0, 2, 2)}}));
}

// The rows are the exact rates of the equality functions, also away from a valid pose.
// Rotating the pose in the world by G(s) from the quaternion (1, s·k) gives
// G(s) = M(s)/(1 + s²|k|²) with M(s) = I + 2s[k]× + O(s²), i.e. the twist ω = 2k. The
// equality functions g below are bilinear in R, so P(s) = g(s)(1 + s²|k|²)² is a polynomial
// of degree ≤ 4 and the five-point stencil P'(0) = (8(P(h) − P(−h)) − (P(2h) − P(−2h)))/(12h)
// is exact; g'(0) = P'(0) since the factor has zero slope and value 1 at s = 0. Translations
// t + s e_j make g affine in s.
Rational rate_about(const std::function<Rational(const Pose&)>& g, const Pose& pose, const Vec3& k) {
  auto p = [&](const Rational& s) -> Rational {  // not auto: gmpxx expression templates would dangle
    const Rational den = 1 + s * s * dot(k, k);
    return g(Pose::rotation_about_axis(Vec3(), k, s).compose(pose)) * den * den;
  };
  const Rational h = 1;
  return (8 * (p(h) - p(-h)) - (p(2 * h) - p(-2 * h))) / (12 * h) / 2;  // per unit ω along k
}

void expect_row_is_gradient(const std::function<Rational(const Pose&)>& g, const Pose& pose,
                            const std::array<Vec3, 2>& row, const std::string& what) {
  for (int j = 0; j < 3; ++j) {
    Vec3 e;
    e[j] = 1;
    EXPECT_EQ(rate_about(g, pose, e), row[0][j]) << what << " ω" << j;
    EXPECT_EQ(g(shifted(pose, e)) - g(pose), row[1][j]) << what << " v" << j;
  }
}

TEST(Constraints, RowsAreExactGradientsAwayFromValidPoses) {
  const Scene s = base_scenes()[6];  // crossing edges; move A off the valid pose
  const Pose pose(Quaternion(5, 1, -2, 3), Vec3(Rational(1) / 7, -Rational(2) / 3, Rational(5) / 4));
  const auto& pc = s.cf.pcs()[0];
  auto g_cross = [&](const Pose& p) -> Rational {
    return det(p.apply_to_vector(s.a.edge_direction(pc.a)), s.b.edge_direction(pc.b),
               p.apply(s.a.edge_source(pc.a)) - s.b.edge_source(pc.b));
  };
  EXPECT_NE(g_cross(pose), 0);  // really off the GeoPC
  expect_row_is_gradient(g_cross, pose, jacobian_rows(s.a, s.b, pc, pose).at(0), "e-e-cross");

  const Polyhedron a = make(unit_box()), b = make(table());
  const Principal_contact vf{Pc_type::v_f, vertex_at(a, Vec3(1, 1, 1)), face_with(b, Vec3(0, 0, 1), 0)};
  auto g_vf = [&](const Pose& p) -> Rational {
    const Face& f = b.face(vf.b);
    return dot(f.normal, p.apply(a.vertex(vf.a).point)) - f.offset;
  };
  expect_row_is_gradient(g_vf, pose, jacobian_rows(a, b, vf, pose).at(0), "v-f");

  const Principal_contact fv{Pc_type::f_v, face_with(b, Vec3(0, 0, 1), 0), vertex_at(a, Vec3(1, 0, 1))};
  auto g_fv = [&](const Pose& p) -> Rational {  // A' = table, B' = box: (R n_A)·(q − t) − d_A
    const Face& f = b.face(fv.a);
    return dot(p.apply_to_vector(f.normal), a.vertex(fv.b).point - p.translation()) - f.offset;
  };
  expect_row_is_gradient(g_fv, pose, jacobian_rows(b, a, fv, pose).at(0), "f-v");
}

TEST(Constraints, ExactRank) {
  using Rows = std::vector<std::array<Vec3, 2>>;
  EXPECT_EQ(exact_rank({}), 0);
  Rows unit;
  for (int k = 0; k < 6; ++k) {
    std::array<Vec3, 2> r;
    r[static_cast<std::size_t>(k / 3)][k % 3] = 1;
    unit.push_back(r);
  }
  EXPECT_EQ(exact_rank(unit), 6);
  // (1,2,3 | 4,5,6), twice that, and their sum: rank 1; plus a zero row.
  const std::array<Vec3, 2> r{Vec3(1, 2, 3), Vec3(4, 5, 6)};
  EXPECT_EQ(exact_rank(Rows{r, {2 * r[0], 2 * r[1]}, {3 * r[0], 3 * r[1]}, {Vec3(), Vec3()}}), 1);
  // A dependency that only an exact computation sees: third = first/3 + second·10⁻⁹.
  const std::array<Vec3, 2> s{Vec3(0, 1, 0), Vec3(7, 0, 1)};
  const std::array<Vec3, 2> t{r[0] / 3 + s[0] * tiny, r[1] / 3 + s[1] * tiny};
  EXPECT_EQ(exact_rank(Rows{r, s, t}), 2);
  EXPECT_EQ(exact_rank(Rows{r, s, {t[0] + Vec3(tiny * tiny, 0, 0), t[1]}}), 3);
  EXPECT_EQ(dof(make(unit_box()), make(table()), Contact_formation(), Pose()), 6);
}

TEST(Constraints, KeepingAxes) {
  const auto scenes = base_scenes();
  auto axes = [&](std::size_t i) { return keeping_axes(scenes[i].a, scenes[i].b, scenes[i].cf, scenes[i].pose); };
  // f-f on the table: ∥ n_B = (0,0,1).
  EXPECT_EQ(axes(0).directions, std::vector<Vec3>{Vec3(0, 0, 1)});
  EXPECT_FALSE(axes(0).any);
  // Three f-f with normals x, y, z: no common axis.
  EXPECT_TRUE(axes(1).directions.empty());
  EXPECT_FALSE(axes(1).any);
  // e-f tilted: ∥ n_B = (0,0,1) or ∥ R u_A = (1,0,0) (Q_X fixes the x-axis); sorted.
  EXPECT_EQ(axes(2).directions, (std::vector<Vec3>{Vec3(0, 0, 1), Vec3(1, 0, 0)}));
  // v-f, v-v, v-e, e-e-cross: no orientation equality, every axis keeps them.
  for (std::size_t i : {3u, 4u, 5u, 6u}) {
    EXPECT_TRUE(axes(i).any) << scenes[i].name;
    EXPECT_TRUE(axes(i).directions.empty());
  }
  // e-e-touch: ∥ u_B = (5,0,0) → (1,0,0).
  EXPECT_EQ(axes(7).directions, std::vector<Vec3>{Vec3(1, 0, 0)});
  // V-groove: {(1,1,0), (0,0,1)} ∩ {(−1,1,0) → (1,−1,0), (0,0,1)} = {(0,0,1)}: the rocking axis.
  EXPECT_EQ(axes(8).directions, std::vector<Vec3>{Vec3(0, 0, 1)});
  // Floor and wall f-f: {(0,1,0)} ∩ {(1,0,0)} = ∅.
  EXPECT_TRUE(axes(9).directions.empty());
  EXPECT_FALSE(axes(9).any);
  // f-f on the floor ∩ e-f on the wall: {(0,1,0)} ∩ {(1,0,0), R u_A = (0,1,0)} = {(0,1,0)}.
  EXPECT_EQ(axes(10).directions, std::vector<Vec3>{Vec3(0, 1, 0)});
  // Mirrored tilted e-f is an f-e: A' = table, B' = box at pose⁻¹ (R' = Rᵀ):
  // R' n_A' = Rᵀ(0,0,1) = third row of R = (0,4/5,3/5) → (0,4,3); u_B' = (1,0,0).
  const Scene m = mirror(scenes[2]);
  EXPECT_EQ(keeping_axes(m.a, m.b, m.cf, m.pose).directions, (std::vector<Vec3>{Vec3(0, 4, 3), Vec3(1, 0, 0)}));
  // Mirrored f-f: n_B' = A's bottom normal (0,0,−1), sign-normalized to (0,0,1).
  const Scene mf = mirror(scenes[0]);
  EXPECT_EQ(keeping_axes(mf.a, mf.b, mf.cf, mf.pose).directions, std::vector<Vec3>{Vec3(0, 0, 1)});
}

/// true iff every orientation equality of every PC of the CF holds at the pose.
bool orientation_kept(const Scene& s, const Pose& p) {
  for (const auto& pc : s.cf.pcs())
    for (const auto& o : equalities(s.a, s.b, pc, p).orientation)
      if (sgn(dot(p.apply_to_vector(o.a_vector), o.b_vector)) != 0) return false;
  return true;
}

// A finite rotation about a keeping axis (through any point; here the point (1/3,2,−1) and
// the parameter s = 2/7) keeps the orientation equalities exactly; a rotation about an axis
// that is not keeping breaks them.
TEST(Constraints, KeepingAxesKeepOrientationEqualities) {
  const Vec3 through(Rational(1) / 3, 2, -1);
  const Rational s = Rational(2) / 7;
  for (const auto& sc : base_scenes()) {
    const auto k = keeping_axes(sc.a, sc.b, sc.cf, sc.pose);
    for (const auto& d : k.directions)
      EXPECT_TRUE(orientation_kept(sc, Pose::rotation_about_axis(through, d, s).compose(sc.pose))) << sc.name;
    if (k.any) continue;
    const Vec3 generic(1, 2, 3);  // parallel to none of the keeping axes above
    EXPECT_FALSE(orientation_kept(sc, Pose::rotation_about_axis(through, generic, s).compose(sc.pose))) << sc.name;
  }
}

TEST(Constraints, Errors) {
  const Scene s = base_scenes()[7];  // touching edges: parallel, so not an e-e-cross
  const Principal_contact bad{Pc_type::e_e_cross, s.cf.pcs()[0].a, s.cf.pcs()[0].b};
  EXPECT_THROW(equalities(s.a, s.b, bad, s.pose), Precondition_error);
  EXPECT_THROW(jacobian_rows(s.a, s.b, bad, s.pose), Precondition_error);
  EXPECT_FALSE(equalities_hold(s.a, s.b, bad, s.pose));
  const Principal_contact missing{Pc_type::v_f, 99, 0};
  EXPECT_THROW(equalities(s.a, s.b, missing, s.pose), Input_error);
  EXPECT_THROW(jacobian_rows(s.a, s.b, missing, s.pose), Input_error);
  EXPECT_THROW(equalities_hold(s.a, s.b, missing, s.pose), Input_error);
  EXPECT_THROW(dof(s.a, s.b, Contact_formation({missing}), s.pose), Input_error);
  EXPECT_THROW(keeping_axes(s.a, s.b, Contact_formation({{Pc_type::f_f, 0, 99}}), s.pose), Input_error);
}

// Orientation compatibility (orientation_conflict). A = the unit box [0,1]³ at the identity
// in corner_block (its inner faces: the wall x = 0, outward +x; the wall y = 0, +y; the floor
// z = 0, +z), so every box face named below lies on its wall; box faces: x0 (normal −x),
// y0 (−y), z0 (−z).
//  1. f-f(x0, wall x) + v-f((0,0,1), wall y): f-f keeps every rotation on the circle of turns
//     about +x; the box edge (0,0,1)–(1,0,1) along +x stays along +x, parallel to the wall
//     y = 0, so the vertex inside that wall brings the edge into it (e-f): a conflict, with
//     or without a fixed region rotation.
//  2. f-f(z0, floor) + e-f(edge (0,0,0)–(0,0,1), wall x): turns about +z keep the vertical
//     edge vertical but turn both of its faces (normals −x, −y) off the axis: no conflict (the
//     box turns about that edge off the wall).
//  3. f-f(z0, floor) + e-f(edge (0,0,1)–(0,1,1), wall x): that edge's face x0 stays
//     opposite the wall only if the rotation stays the identity — true when the region's
//     rotation is fixed (the state floor + wall x slides along y) and the hypothesis's
//     orientation equalities have rank 3 there (f-f's 2 and e-f's (R y)·x = 0: rank 3): a
//     conflict (f-f(x0, wall x)); with a free region rotation, only the floor's circle
//     (about +z), which turns x0: none.
//  4. f-f(z0, floor) + f-f(x0, wall x) + v-f((1,0,1), wall y): two f-f with independent
//     normals fix the rotation globally; the vertex's edges along +x and +z stay parallel to
//     the wall y = 0 (e-f): a conflict even without a fixed region rotation.
//  5. f-f(z0, floor) + f-v(x0, corner vertex (0,2,0)): turns about +z keep x0 vertical, and
//     B's vertical edge (0,2,0)–(0,2,2) at that vertex stays parallel to x0's plane
//     (R(−x)·z = 0 for every turn about z): a conflict (f-e).
//  6. f-f(z0, floor) + e-v(edge (0,0,0)–(0,0,1), vertex (0,2,0)): the box edge stays vertical,
//     along B's edge (0,2,0)–(0,2,2) at that vertex: the vertex inside the box edge makes the
//     two overlap (e-e-touch).
//  7. f-f(z0, floor) + v-e((1,1,0), edge (0,2,0)–(0,2,2)): the box edge (1,1,0)–(1,1,1) at the
//     vertex stays vertical, along B's edge (e-e-touch).
//  8. f-f(z0, floor) + e-e-cross(edge (1,0,0)–(1,1,0), edge (2,0,0)–(2,2,0)): the box's bottom
//     face at its edge stays in the floor's plane, which holds B's edge: crossing the box edge,
//     B's edge enters the bottom face (f-e).
//  9. f-f(x0, wall x) + e-e-cross(edge (0,0,0)–(1,0,0), B's edge (0,0,0)–(2,0,0)), asked with a
//     fixed region rotation: the two edges are parallel at the identity (an e-e-cross has no
//     orientation equality, and its translational one is not defined there — not asked);
//     turns about +x keep the plane of the box face y0 (normal −y) at that edge parallel to
//     B's edge: a conflict (f-e).
// Each answer is the same after a random rational rigid motion of the whole scene.
TEST(Constraints, OrientationConflict) {
  const test::Mesh ma = box(0, 0, 0, 1, 1, 1), mb = test::ct::corner_block();
  const Polyhedron a = make(ma, "box"), b = make(mb, "corner");
  const int x0 = face_with(a, Vec3(-1, 0, 0), 0), z0 = face_with(a, Vec3(0, 0, -1), 0);
  const int wall_x = face_with(b, Vec3(1, 0, 0), 0), wall_y = face_with(b, Vec3(0, 1, 0), 0),
            floor = face_with(b, Vec3(0, 0, 1), 0);
  using T = Pc_type;
  const Principal_contact ff_x{T::f_f, x0, wall_x}, ff_z{T::f_f, z0, floor};
  const int up_edge = edge_between(a, Vec3(0, 0, 0), Vec3(0, 0, 1));
  const int x_edge = edge_between(a, Vec3(0, 0, 1), Vec3(1, 0, 1));
  const int y_edge = edge_between(a, Vec3(0, 0, 1), Vec3(0, 1, 1));
  const int b_up = edge_between(b, Vec3(0, 2, 0), Vec3(0, 2, 2));
  struct Case {
    Contact_formation h;
    bool fixed;
    bool conflict;
    std::string names;  // the element the reason must name
  };
  const std::vector<Case> cases = {
      {Contact_formation({ff_x, {T::v_f, vertex_at(a, Vec3(0, 0, 1)), wall_y}}), false, true, to_string(Element_ref{Element_kind::edge, x_edge})},
      {Contact_formation({ff_x, {T::v_f, vertex_at(a, Vec3(0, 0, 1)), wall_y}}), true, true, to_string(Element_ref{Element_kind::edge, x_edge})},
      {Contact_formation({ff_z, {T::e_f, up_edge, wall_x}}), false, false, ""},
      {Contact_formation({ff_z, {T::e_f, up_edge, wall_x}}), true, false, ""},
      {Contact_formation({ff_z, {T::e_f, y_edge, wall_x}}), true, true, to_string(Element_ref{Element_kind::face, x0})},
      {Contact_formation({ff_z, {T::e_f, y_edge, wall_x}}), false, false, ""},
      {Contact_formation({ff_z, ff_x, {T::v_f, vertex_at(a, Vec3(1, 0, 1)), wall_y}}), false, true, "fix the rotation"},
      {Contact_formation({ff_z, {T::f_v, x0, vertex_at(b, Vec3(0, 2, 0))}}), false, true, to_string(Element_ref{Element_kind::edge, b_up})},
      {Contact_formation({ff_z, {T::e_v, up_edge, vertex_at(b, Vec3(0, 2, 0))}}), false, true, to_string(Element_ref{Element_kind::edge, b_up})},
      {Contact_formation({ff_z, {T::v_e, vertex_at(a, Vec3(1, 1, 0)), b_up}}), false, true,
       to_string(Element_ref{Element_kind::edge, edge_between(a, Vec3(1, 1, 0), Vec3(1, 1, 1))})},
      {Contact_formation({ff_z, {T::e_e_cross, edge_between(a, Vec3(1, 0, 0), Vec3(1, 1, 0)), edge_between(b, Vec3(2, 0, 0), Vec3(2, 2, 0))}}),
       false, true, "(f-e)"},
      {Contact_formation({ff_x, {T::e_e_cross, edge_between(a, Vec3(0, 0, 0), Vec3(1, 0, 0)), edge_between(b, Vec3(0, 0, 0), Vec3(2, 0, 0))}}),
       true, true, "(f-e)"},
  };
  for (const auto& c : cases) {
    const auto why = orientation_conflict(a, b, c.h, Quaternion(), c.fixed);
    ASSERT_EQ(why.has_value(), c.conflict) << to_string(c.h) << " fixed " << c.fixed << ": " << why.value_or("");
    if (why) {
      EXPECT_NE(why->find(c.names), std::string::npos) << *why;
    }
  }
  std::mt19937 rng(20261217);
  for (int i = 0; i < 20; ++i) {
    const Pose g = test::ct::random_motion(rng);
    const Polyhedron bm = make(test::ct::moved(mb, g), "B moved");
    for (const auto& c : cases)
      ASSERT_EQ(orientation_conflict(a, bm, c.h, g.rotation(), c.fixed).has_value(), c.conflict)
          << to_string(c.h) << " g=" << to_string(g);
  }
}

// The motions that turn about one fixed axis (fixed_turn_conflict), in the scene above (the
// unit box at the identity in corner_block). A turn about k keeps an orientation equality
// (R x)·m = 0 that holds at the identity exactly when k ∥ x or k ∥ m; a translation keeps the
// identity.
//  1. e-f(edge (1,0,0)–(1,1,0), floor) + v-f((0,1,0), wall x): keeping axes +y (the edge) and
//     +z (the floor's normal). At the identity and along turns about +z the bottom face z0 at
//     the edge stays flat on the floor (f-f); along turns about +y the box edge
//     (0,0,0)–(0,1,0) at the vertex stays along +y, parallel to the wall x = 0 (e-f): no
//     such motion holds the CF. Yet it is a contact state next to the box's seed pose in
//     the corner (tests/graph/test_gcr.cpp: q = (1, x, y, z) with x = −yz, y, z > 0 small
//     makes r_32 = 0, r_31 < 0 and r_12 < 0: the floor gets that edge, wall x that vertex),
//     reached by a turn about a moving axis.
//  2. e-f(edge (1,0,0)–(1,1,0), floor) alone: along turns about +y both faces at the edge
//     (normals −z and +x) turn: nothing (the box tips over that edge).
//  3. v-f((1,1,0), floor): no orientation equality, every axis keeps it: nothing.
//  4. f-f(z0, floor) + e-f(edge (0,0,0)–(0,0,1), wall x): keeping axis +z only; at the
//     identity the face x0 at the edge lies flat on the wall, but along turns about +z both
//     faces at the vertical edge turn (orientation case 2): nothing.
//  5. f-f(z0, floor) + e-f(edge (0,0,1)–(0,1,1), wall x): the floor keeps +z, the edge +x or
//     +y: no common axis, so only translations — and at the identity the face x0 at that
//     edge lies flat on the wall (f-f): a conflict.
//  6. f-f(z0, wall x): the face's normal −z is not opposite +x at the identity (an
//     orientation equality fails there): nothing.
// Each answer is the same after a random rational rigid motion of the whole scene.
TEST(Constraints, FixedTurnConflict) {
  const test::Mesh ma = box(0, 0, 0, 1, 1, 1), mb = test::ct::corner_block();
  const Polyhedron a = make(ma, "box"), b = make(mb, "corner");
  const int x0 = face_with(a, Vec3(-1, 0, 0), 0), z0 = face_with(a, Vec3(0, 0, -1), 0);
  const int wall_x = face_with(b, Vec3(1, 0, 0), 0), floor = face_with(b, Vec3(0, 0, 1), 0);
  using T = Pc_type;
  const Principal_contact ff_z{T::f_f, z0, floor};
  const int far_edge = edge_between(a, Vec3(1, 0, 0), Vec3(1, 1, 0));
  const Principal_contact tip{T::e_f, far_edge, floor};
  struct Case {
    Contact_formation h;
    bool conflict;
    std::vector<std::string> names;  // what the reason must name
  };
  const std::vector<Case> cases = {
      {Contact_formation({tip, {T::v_f, vertex_at(a, Vec3(0, 1, 0)), wall_x}}), true,
       {to_string(Element_ref{Element_kind::face, z0}), to_string(Element_ref{Element_kind::edge, edge_between(a, Vec3(0, 0, 0), Vec3(0, 1, 0))})}},
      {Contact_formation({tip}), false, {}},
      {Contact_formation({{T::v_f, vertex_at(a, Vec3(1, 1, 0)), floor}}), false, {}},
      {Contact_formation({ff_z, {T::e_f, edge_between(a, Vec3(0, 0, 0), Vec3(0, 0, 1)), wall_x}}), false, {}},
      {Contact_formation({ff_z, {T::e_f, edge_between(a, Vec3(0, 0, 1), Vec3(0, 1, 1)), wall_x}}), true,
       {to_string(Element_ref{Element_kind::face, x0}), "a translation keeps the rotation"}},
      {Contact_formation({{T::f_f, z0, wall_x}}), false, {}},
  };
  for (const auto& c : cases) {
    const auto why = fixed_turn_conflict(a, b, c.h, Quaternion());
    ASSERT_EQ(why.has_value(), c.conflict) << to_string(c.h) << ": " << why.value_or("");
    for (const auto& n : c.names) EXPECT_NE(why->find(n), std::string::npos) << n << " in " << *why;
  }
  std::mt19937 rng(20261218);
  for (int i = 0; i < 20; ++i) {
    const Pose g = test::ct::random_motion(rng);
    const Polyhedron bm = make(test::ct::moved(mb, g), "B moved");
    for (const auto& c : cases)
      ASSERT_EQ(fixed_turn_conflict(a, bm, c.h, g.rotation()).has_value(), c.conflict)
          << to_string(c.h) << " g=" << to_string(g);
  }
}

// The same scene moved as a whole by a random rational rigid motion g (B's mesh points mapped
// by g and the polyhedron rebuilt — element ids depend only on the input order and stay the
// same; A's pose becomes g∘pose) has the same DOF, its equalities still hold, and still fail
// at the moved shifted pose g∘(pose + δ(1,2,3)).
TEST(Constraints, InvariantUnderRigidMotions) {
  std::mt19937 rng(20240611);
  const auto scenes = all_scenes();
  const int motions = 200;
  for (int i = 0; i < motions; ++i) {
    const Pose g = test::ct::random_motion(rng);
    for (const auto& s : scenes) {
      const Polyhedron b = make(test::ct::moved(s.mb, g), "B moved");
      ASSERT_EQ(b.faces().size(), s.b.faces().size());
      const Pose pose = g.compose(s.pose);
      ASSERT_EQ(dof(s.a, b, s.cf, pose), s.dof) << s.name << " g=" << to_string(g);
      const Pose off = g.compose(shifted(s.pose, Vec3(tiny, 2 * tiny, 3 * tiny)));
      for (const auto& pc : s.cf.pcs()) {
        ASSERT_TRUE(equalities_hold(s.a, b, pc, pose)) << s.name << " " << to_string(pc) << " g=" << to_string(g);
        ASSERT_FALSE(equalities_hold(s.a, b, pc, off)) << s.name << " " << to_string(pc) << " g=" << to_string(g);
      }
      // The keeping axes turn with the scene: g's rotation of each original direction.
      const auto k0 = keeping_axes(s.a, s.b, s.cf, s.pose), k1 = keeping_axes(s.a, b, s.cf, pose);
      ASSERT_EQ(k0.any, k1.any);
      ASSERT_EQ(k0.directions.size(), k1.directions.size()) << s.name;
      for (const auto& d : k0.directions) {
        const Vec3 gd = g.apply_to_vector(d);
        bool found = false;
        for (const auto& e : k1.directions) found = found || parallel(gd, e);
        ASSERT_TRUE(found) << s.name;
      }
    }
  }
}

}  // namespace
}  // namespace cstate
