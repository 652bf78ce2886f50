// Tests of contact/sampling.hpp: the exact translation set of a CF at a rotation, rational
// rotations meeting a PC's orientation equalities (and the proof that none exists), seeded
// sampling from nothing and near a pose.
//
// Scenes (ids as in tests/contact/scenes.hpp; looked up by coordinates with face_with /
// edge_between / vertex_at): A is the unit cube [0,1]³ unless said otherwise, the table is
// the box [−2,3]² × [−1,0] with its top z = 0 (normal +z).
// Rotations (quaternion (w,x,y,z), R = M/|q|², DESIGN.md §3):
//   Q_X = (2,1,0,0): about +x, cos θ = 3/5: R e_x = e_x, R e_z = (0,−4/5,3/5).
//   Q_Y = (2,0,1,0): about +y: R e_x = (3/5, 0, −4/5).
//   Q_G = (3,1,−1,1), |q|² = 12: z' = (2x + y + 2z)/3, the cube stands on v0 = (0,0,0).
#include "cstate/contact/constraints.hpp"
#include "cstate/contact/detect.hpp"
#include "cstate/contact/neighbours.hpp"
#include "cstate/contact/sampling.hpp"
#include "cstate/contact/validity.hpp"
#include "cstate/kernel/error.hpp"
#include "constraint_scenes.hpp"
#include "scenes.hpp"

#include <gtest/gtest.h>

#include <array>
#include <functional>
#include <map>
#include <random>
#include <set>

namespace cstate {
namespace {

using test::box;
using test::make;
using test::Mesh;
using test::ct::edge_between;
using test::ct::face_with;
using test::ct::vertex_at;

Mesh unit_cube() { return box(0, 0, 0, 1, 1, 1); }
Mesh table() { return box(-2, -2, -1, 3, 3, 0); }
const Vec3 origin(0, 0, 0);

Contact_formation one(Pc_type t, int a, int b) { return Contact_formation({{t, a, b}}); }

/// Every check a sample must pass: detect gives exactly cf (satisfies), each PC's equalities
/// hold and it is valid, and t lies in cf_translations at the sample's rotation.
void expect_sample_ok(const Contact_body& a, const Contact_body& b, const Contact_formation& cf, const Pose& p,
                      const std::string& what) {
  const Detect_result r = detect(a, b, p);
  ASSERT_EQ(r.status, Detect_status::contact) << what << " " << to_string(p);
  EXPECT_EQ(r.cf, cf) << what << " " << to_string(p) << " gives " << to_string(r.cf);
  EXPECT_TRUE(satisfies(a, b, cf, p)) << what;
  for (const auto& pc : cf.pcs()) {
    EXPECT_TRUE(equalities_hold(a.polyhedron(), b.polyhedron(), pc, p)) << what << " " << to_string(pc);
    EXPECT_TRUE(is_valid(a, b, pc, p)) << what << " " << to_string(pc);
  }
  const Cf_translations ct = cf_translations(a.polyhedron(), b.polyhedron(), cf, p.rotation());
  ASSERT_EQ(ct.status, Translations_status::ok) << what << " " << ct.reason;
  EXPECT_TRUE(ct.set.contains(p.translation())) << what;
}

// --- cf_translations ----------------------------------------------------------------------

// Hand derivations (t = (x, y, z)):
//  * v-f, cube on v0 at Q_G against the top z = 0: R v0 = 0, so the one equality is z = 0:
//    dimension 2, directions spanning {z = 0}.
//  * e-f, the edge v0–(1,0,0) at Q_X: R e_x = e_x ⊥ e_z (the orientation equality holds);
//    translational: e_z·(R p + t) = 0 with p = 0: z = 0, dimension 2. At Q_Y,
//    (R e_x)·e_z = −4/5 ≠ 0: orientation_fails.
//  * f-f, bottom (normal −z) on top at the identity: R n_A = −n_B; z = 0: dimension 2. At
//    Q_X, R(0,0,−1) = (0,4/5,−3/5) is not parallel to e_z: orientation_fails.
//  * v-v, v0 on B's vertex (0,0,0) of the box [−2,0]³: t = vB − R vA = 0, dimension 0.
TEST(CfTranslations, DimensionsOfOnePcCfs) {
  const Polyhedron a = make(unit_cube(), "cube"), b = make(table(), "table");
  const int top = face_with(b, Vec3(0, 0, 1), 0);
  const Quaternion qg(3, 1, -1, 1), qx(2, 1, 0, 0), qy(2, 0, 1, 0);

  auto vf = cf_translations(a, b, one(Pc_type::v_f, vertex_at(a, origin), top), qg);
  ASSERT_EQ(vf.status, Translations_status::ok);
  EXPECT_EQ(vf.set.dimension(), 2);
  EXPECT_EQ(vf.set.point.z, 0);
  for (const auto& d : vf.set.directions) EXPECT_EQ(d.z, 0);
  EXPECT_TRUE(vf.set.contains(Vec3(Rational(7) / 3, -5, 0)));
  EXPECT_FALSE(vf.set.contains(Vec3(0, 0, Rational(1) / 1000)));

  const Contact_formation ef = one(Pc_type::e_f, edge_between(a, origin, Vec3(1, 0, 0)), top);
  auto e1 = cf_translations(a, b, ef, qx);
  ASSERT_EQ(e1.status, Translations_status::ok);
  EXPECT_EQ(e1.set.dimension(), 2);
  EXPECT_TRUE(e1.set.contains(Vec3(1, 2, 0)));
  EXPECT_EQ(cf_translations(a, b, ef, qy).status, Translations_status::orientation_fails);

  const Contact_formation ff = one(Pc_type::f_f, face_with(a, Vec3(0, 0, -1), 0), top);
  auto f1 = cf_translations(a, b, ff, Quaternion());
  ASSERT_EQ(f1.status, Translations_status::ok);
  EXPECT_EQ(f1.set.dimension(), 2);
  EXPECT_TRUE(f1.set.contains(Vec3(Rational(1) / 3, Rational(-1) / 7, 0)));
  EXPECT_EQ(cf_translations(a, b, ff, qx).status, Translations_status::orientation_fails);
  // The same faces with equal normals (A's top +z against B's top): not opposite.
  EXPECT_EQ(cf_translations(a, b, one(Pc_type::f_f, face_with(a, Vec3(0, 0, 1), 1), top), Quaternion()).status,
            Translations_status::orientation_fails);

  const Polyhedron corner_box = make(box(-2, -2, -2, 0, 0, 0), "B");
  auto vv = cf_translations(a, corner_box, one(Pc_type::v_v, vertex_at(a, origin), vertex_at(corner_box, origin)), qg);
  ASSERT_EQ(vv.status, Translations_status::ok);
  EXPECT_EQ(vv.set.dimension(), 0);
  EXPECT_EQ(vv.set.point, Vec3(0, 0, 0));
  // v-v of A's vertex (1,1,1) at Q_G: R(1,1,1) = (M (1,1,1))/12 with M's rows (w²+x²−y²−z²,
  // 2(xy−wz), 2(xz+wy)) = (8, −8, −4), (2(xy+wz), w²−x²+y²−z², 2(yz−wx)) = (4, 8, −8),
  // (8, 4, 8): R(1,1,1) = (−4, 4, 20)/12 = (−1/3, 1/3, 5/3); t = −R(1,1,1).
  auto vv2 = cf_translations(a, corner_box, one(Pc_type::v_v, vertex_at(a, Vec3(1, 1, 1)), vertex_at(corner_box, origin)), qg);
  ASSERT_EQ(vv2.status, Translations_status::ok);
  EXPECT_EQ(vv2.set.point, Vec3(Rational(1) / 3, Rational(-1) / 3, Rational(-5) / 3));
}

// Two f-f of the box on the floor y = 0 against the wall x = 0 (l_prism): x = 0 and y = 0,
// one free direction (0,0,1). Three f-f in the corner block: x = y = z = 0, dimension 0.
// Two v-f of the same vertex v0 against the table's top (z = 0) and its bottom (normal −z,
// −z = 1): z = 0 and z = −1, inconsistent.
TEST(CfTranslations, MultiPcDimensionsAndInconsistency) {
  const Polyhedron a = make(unit_cube(), "cube");
  const Polyhedron wall = make(test::ct::l_prism(), "L");
  const Contact_formation two({{Pc_type::f_f, face_with(a, Vec3(0, -1, 0), 0), face_with(wall, Vec3(0, 1, 0), 0)},
                               {Pc_type::f_f, face_with(a, Vec3(-1, 0, 0), 0), face_with(wall, Vec3(1, 0, 0), 0)}});
  auto t2 = cf_translations(a, wall, two, Quaternion());
  ASSERT_EQ(t2.status, Translations_status::ok);
  ASSERT_EQ(t2.set.dimension(), 1);
  EXPECT_TRUE(parallel(t2.set.directions[0], Vec3(0, 0, 1)));
  EXPECT_EQ(t2.set.point.x, 0);
  EXPECT_EQ(t2.set.point.y, 0);

  const Polyhedron corner = make(test::ct::corner_block(), "corner");
  std::vector<Principal_contact> pcs;
  for (int k = 0; k < 3; ++k) {
    Vec3 n;
    n[k] = 1;
    pcs.push_back({Pc_type::f_f, face_with(a, -n, 0), face_with(corner, n, 0)});
  }
  auto t3 = cf_translations(a, corner, Contact_formation(pcs), Quaternion());
  ASSERT_EQ(t3.status, Translations_status::ok);
  EXPECT_EQ(t3.set.dimension(), 0);
  EXPECT_EQ(t3.set.point, Vec3(0, 0, 0));

  const Polyhedron b = make(table(), "table");
  const Contact_formation bad({{Pc_type::v_f, vertex_at(a, origin), face_with(b, Vec3(0, 0, 1), 0)},
                               {Pc_type::v_f, vertex_at(a, origin), face_with(b, Vec3(0, 0, -1), 1)}});
  auto ti = cf_translations(a, b, bad, Quaternion(3, 1, -1, 1));
  EXPECT_EQ(ti.status, Translations_status::inconsistent) << ti.reason;
}

// The PC-by-PC pieces (pc_translation_rows, solve_translations) give cf_translations' sets,
// also when one PC's rows are shared by several CFs (as relax keeps them per start). The
// floor-and-wall pair above: the floor's f-f row is y = 0 (one row per point of A's face, all
// the same plane), the wall's x = 0; stacked, the line (0, 0, s). The wall's rows alone: the
// plane x = 0. At Q_X (a turn about x with cos = 3/5, sin = 4/5) the floor's face normal
// R(0,−1,0) = (0,−3/5,−4/5) is no longer parallel to (0,1,0): that f-f's orientation equality
// fails first, and the stacked answer says so with that PC's reason, as cf_translations does.
TEST(CfTranslations, PcByPcRowsStackToTheSameSets) {
  const Polyhedron a = make(unit_cube(), "cube");
  const Polyhedron wall = make(test::ct::l_prism(), "L");
  const Principal_contact floor{Pc_type::f_f, face_with(a, Vec3(0, -1, 0), 0), face_with(wall, Vec3(0, 1, 0), 0)};
  const Principal_contact side{Pc_type::f_f, face_with(a, Vec3(-1, 0, 0), 0), face_with(wall, Vec3(1, 0, 0), 0)};
  const Pc_translation_rows rf = pc_translation_rows(a, wall, floor, Quaternion());
  const Pc_translation_rows rs = pc_translation_rows(a, wall, side, Quaternion());
  ASSERT_EQ(rf.status, Translations_status::ok);
  ASSERT_EQ(rs.status, Translations_status::ok);
  for (const auto& r : rf.rows) EXPECT_TRUE(parallel(r.coefficient, Vec3(0, 1, 0)));
  const Contact_formation both({floor, side}), alone({side});
  for (const auto& cf : {both, alone}) {
    std::vector<const Pc_translation_rows*> rows;
    for (const auto& pc : cf.pcs()) rows.push_back(pc == floor ? &rf : &rs);
    const Cf_translations x = solve_translations(cf, rows), y = cf_translations(a, wall, cf, Quaternion());
    ASSERT_EQ(x.status, Translations_status::ok);
    ASSERT_EQ(y.status, Translations_status::ok);
    EXPECT_EQ(x.set.point, y.set.point);
    EXPECT_EQ(x.set.directions, y.set.directions);
  }
  EXPECT_EQ(solve_translations(alone, {&rs}).set.dimension(), 2);
  EXPECT_EQ(solve_translations(both, {&rf, &rs}).set.dimension(), 1);

  const Quaternion qx(2, 1, 0, 0);
  const Pc_translation_rows bad = pc_translation_rows(a, wall, floor, qx);
  EXPECT_EQ(bad.status, Translations_status::orientation_fails);
  EXPECT_NE(bad.reason.find("an orientation equality fails"), std::string::npos) << bad.reason;
  const Cf_translations y = cf_translations(a, wall, both, qx);
  const Cf_translations x = solve_translations(both, {&bad});
  EXPECT_EQ(x.status, Translations_status::orientation_fails);
  EXPECT_EQ(x.reason, y.reason);
}

// --- orientation families -----------------------------------------------------------------

/// Checks that R(q) meets the orientation equalities of pc (exactly).
bool meets_orientation(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc, const Quaternion& q) {
  const Pose p(q, Vec3());
  const auto eq = equalities(a, b, pc, p);
  for (const auto& o : eq.orientation)
    if (sgn(dot(p.apply_to_vector(o.a_vector), o.b_vector)) != 0) return false;
  if (pc.type == Pc_type::f_f) return sgn(dot(p.apply_to_vector(a.face(pc.a).normal), b.face(pc.b).normal)) < 0;
  return true;
}

// Hand derivations:
//  * f-f of the wedge(1,1,1)'s slanted face (profile (0,0),(1,0),(0,1): the face from (1,0)
//    to (0,1), outward normal (1,1,0)) against the table's top (0,0,1), or against the
//    bottom (0,0,−1) of a box: |n_A|²|n_B|² = 2, not a square — |R n_A| = √2 can never be a
//    rational multiple of n_B: needs_algebraic_numbers. The wedge(3,4,2)'s slanted face has
//    normal (4,3,0), |n| = 5: found.
//  * e-f of the cube's edge along x (u = (1,0,0)) against a face with normal (1,1,1) (the
//    tetrahedron (0,0,0),(1,0,0),(0,1,0),(0,0,1)): a rational w ⊥ (1,1,1) with |w|² = 1.
//    With y1 = (1,1,1) × e_x = (0,1,−1), A = 2, N = 3: x² + 3y² = 2z². Mod 3, x² ≡ 2z² forces
//    3 | x and 3 | z, then 3 | y: infinite descent, no solution — needs_algebraic_numbers.
//  * The same edge against the wedge(1,1,1)'s slanted face (normal (1,1,0)): w = (0,0,±1)
//    works: found.
//  * f-e of the cube's bottom (n = (0,0,−1)) against the tetrahedron's edge (0,0,0)–(1,1,1)
//    (u_B = (1,1,1)): the same Legendre equation with the roles exchanged: needs algebraic.
//  * e-e-touch of the cube's x-edge against the wedge(1,1,1)'s slanted edge (−1,1,0):
//    |u|²|v|² = 2, needs algebraic; against the wedge(3,4,2)'s (−3,4,0): 25, found (2 bases).
TEST(OrientationFamily, RationalOrProvedIrrational) {
  const Polyhedron cube = make(unit_cube(), "cube"), tab = make(table(), "table");
  const Polyhedron w11 = make(test::wedge(1, 1, 1), "wedge11"), w34 = make(test::wedge(3, 4, 2), "wedge34");
  const Polyhedron tet = make(test::tetrahedron(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)), "tet");
  const Polyhedron upper = make(box(-2, -2, 2, 3, 3, 3), "upper");
  const int top = face_with(tab, Vec3(0, 0, 1), 0);
  const int slant11 = face_with(w11, Vec3(1, 1, 0), 1);
  const int slant34 = face_with(w34, Vec3(4, 3, 0), 12);
  const int cube_x = edge_between(cube, origin, Vec3(1, 0, 0));

  auto check_found = [&](const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc, std::size_t bases) {
    const Orientation_family f = orientation_family(a, b, pc);
    ASSERT_EQ(f.status, Rotation_status::found) << to_string(pc) << " " << f.reason;
    ASSERT_EQ(f.bases.size(), bases) << to_string(pc);
    // Every base, spun by a few rational parameters about both axes, meets the equalities.
    for (const auto& base : f.bases)
      for (int s1 = -2; s1 <= 2; ++s1)
        for (int s2 = -1; s2 <= 1; ++s2) {
          Quaternion q = base;
          if (!f.world_axis.is_zero() && s1 != 0)
            q = Quaternion::from_rationals(3, s1 * f.world_axis.x, s1 * f.world_axis.y, s1 * f.world_axis.z) * q;
          if (!f.body_axis.is_zero() && s2 != 0)
            q = q * Quaternion::from_rationals(5, s2 * f.body_axis.x, s2 * f.body_axis.y, s2 * f.body_axis.z);
          EXPECT_TRUE(meets_orientation(a, b, pc, q)) << to_string(pc) << " s1=" << s1 << " s2=" << s2;
        }
  };
  auto check_irrational = [&](const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc) {
    const Orientation_family f = orientation_family(a, b, pc);
    EXPECT_EQ(f.status, Rotation_status::needs_algebraic_numbers) << to_string(pc);
    EXPECT_TRUE(f.bases.empty());
    EXPECT_FALSE(f.reason.empty());
  };

  check_irrational(w11, tab, {Pc_type::f_f, slant11, top});
  check_irrational(w11, upper, {Pc_type::f_f, slant11, face_with(upper, Vec3(0, 0, -1), -2)});
  check_found(w34, tab, {Pc_type::f_f, slant34, top}, 1);
  check_found(cube, tab, {Pc_type::f_f, face_with(cube, Vec3(0, 0, 1), 1), top}, 1);  // a half turn
  check_irrational(cube, tet, {Pc_type::e_f, cube_x, face_with(tet, Vec3(1, 1, 1), 1)});
  check_found(cube, w11, {Pc_type::e_f, cube_x, slant11}, 1);
  // Not |n| alone decides: the wedge(1,1,1)'s slanted edge u = (−1,1,0) (|u|² = 2) against
  // the same face (1,1,1) gives x² + 3y² = 4z² (M = cA = 2·2), solved by (1,1,1): found
  // (e.g. w = (1,−1,0) ⊥ (1,1,1), |w|² = 2).
  check_found(w11, tet, {Pc_type::e_f, edge_between(w11, Vec3(1, 0, 0), Vec3(0, 1, 0)), face_with(tet, Vec3(1, 1, 1), 1)}, 1);
  check_found(cube, tab, {Pc_type::e_f, cube_x, top}, 1);
}

TEST(OrientationFamily, FaceEdgeAndTouchingEdges) {
  const Polyhedron cube = make(unit_cube(), "cube");
  const Polyhedron w11 = make(test::wedge(1, 1, 1), "wedge11"), w34 = make(test::wedge(3, 4, 2), "wedge34");
  // A tetrahedron with the edge (0,0,0)–(1,1,1): vertices (0,0,0), (1,1,1), (1,0,0), (0,1,0).
  const Polyhedron tet = make(test::tetrahedron(Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(1, 0, 0), Vec3(0, 1, 0)), "tet");
  const int bottom = face_with(cube, Vec3(0, 0, -1), 0);
  const int cube_x = edge_between(cube, origin, Vec3(1, 0, 0));
  {
    const Orientation_family f = orientation_family(cube, tet, {Pc_type::f_e, bottom, edge_between(tet, origin, Vec3(1, 1, 1))});
    EXPECT_EQ(f.status, Rotation_status::needs_algebraic_numbers) << f.reason;
  }
  {
    // f-e against the tetrahedron's edge (1,0,0)–(0,1,0), u_B = (−1,1,0): w = (0,0,±1) ⊥ u_B.
    const Principal_contact pc{Pc_type::f_e, bottom, edge_between(tet, Vec3(1, 0, 0), Vec3(0, 1, 0))};
    const Orientation_family f = orientation_family(cube, tet, pc);
    ASSERT_EQ(f.status, Rotation_status::found) << f.reason;
    EXPECT_TRUE(meets_orientation(cube, tet, pc, f.bases[0]));
  }
  {
    const Orientation_family f =
        orientation_family(cube, w11, {Pc_type::e_e_touch, cube_x, edge_between(w11, Vec3(1, 0, 0), Vec3(0, 1, 0))});
    EXPECT_EQ(f.status, Rotation_status::needs_algebraic_numbers) << f.reason;
  }
  {
    const Principal_contact pc{Pc_type::e_e_touch, cube_x, edge_between(w34, Vec3(3, 0, 0), Vec3(0, 4, 0))};
    const Orientation_family f = orientation_family(cube, w34, pc);
    ASSERT_EQ(f.status, Rotation_status::found) << f.reason;
    ASSERT_EQ(f.bases.size(), 2u);
    for (const auto& q : f.bases) EXPECT_TRUE(meets_orientation(cube, w34, pc, q));
    // The two senses: R u_A = +(1/5)(−3,4,0) and −(1/5)(−3,4,0).
    const Vec3 r0 = Pose(f.bases[0], Vec3()).apply_to_vector(Vec3(1, 0, 0));
    const Vec3 r1 = Pose(f.bases[1], Vec3()).apply_to_vector(Vec3(1, 0, 0));
    EXPECT_EQ(r0, -r1);
    EXPECT_EQ(dot(r0, r0), 1);
  }
  // Types without orientation equalities: every rotation.
  const Orientation_family any = orientation_family(cube, w34, {Pc_type::v_f, 0, 0});
  EXPECT_TRUE(any.any);
  EXPECT_EQ(any.status, Rotation_status::found);
}

// --- sampling from nothing ----------------------------------------------------------------

/// Every PC of the pair whose elements exist and that convexity_allows, by type.
std::map<Pc_type, std::vector<Principal_contact>> admitted_pcs(const Polyhedron& a, const Polyhedron& b) {
  auto count = [](const Polyhedron& p, Element_kind k) {
    return static_cast<int>(k == Element_kind::vertex ? p.vertices().size()
                                                      : (k == Element_kind::edge ? p.edges().size() : p.faces().size()));
  };
  std::map<Pc_type, std::vector<Principal_contact>> out;
  for (Pc_type t : all_pc_types)
    for (int i = 0; i < count(a, a_kind(t)); ++i)
      for (int j = 0; j < count(b, b_kind(t)); ++j) {
        const Principal_contact pc{t, i, j};
        if (convexity_allows(a, b, pc)) out[t].push_back(pc);
      }
  return out;
}

struct Pair_case {
  std::string name;
  Mesh a, b;
  bool every_pc;  ///< every admitted PC must be sampled (convex pairs), else one per type
};

// Convex pairs: for two convex bodies every admitted PC has a pose (the elements' normal
// cones can be made to face each other, and a body on the outer side of a supporting plane
// of the other does not penetrate it), so sample_cf must find each. The wedge is
// wedge(3,4,2) — all its face normals and edge directions have rational lengths (the slanted
// face (4,3,0), its edges (−3,4,0)), so no PC needs algebraic numbers against the table.
// The L-block (non-convex, concave edge and saddle vertices) against the table: one PC per
// type must be found (some PCs of the notch only have poses in a small region).
std::vector<Pair_case> pair_cases() {
  return {{"cube/table", unit_cube(), table(), true},
          {"table/cube", table(), unit_cube(), true},
          {"wedge/table", test::wedge(3, 4, 2), table(), true},
          {"cube/wedge", unit_cube(), test::wedge(3, 4, 2), true},
          {"L-block/table", test::l_block(), table(), false},
          {"cube/L-block", unit_cube(), test::l_block(), false}};
}

TEST(SampleCf, EveryOnePcTypeOfEachPairIsSampledFromNothing) {
  for (const auto& pcase : pair_cases()) {
    const Contact_body a(make(pcase.a, "A")), b(make(pcase.b, "B"));
    const auto admitted = admitted_pcs(a.polyhedron(), b.polyhedron());
    std::set<Pc_type> found_types;
    std::size_t tried = 0, found = 0;
    for (const auto& [type, pcs] : admitted) {
      for (const auto& pc : pcs) {
        Sample_options o;
        o.seed = 7 + tried;
        o.count = 2;
        o.max_attempts = pcase.every_pc ? 400 : 1500;
        const Contact_formation cf({pc});
        const Sample_result r = sample_cf(a, b, cf, o);
        ++tried;
        EXPECT_NE(r.status, Sample_status::needs_algebraic_numbers) << pcase.name << " " << to_string(pc) << r.reason;
        for (const auto& p : r.samples) expect_sample_ok(a, b, cf, p, pcase.name + " " + to_string(pc));
        if (r.status == Sample_status::found) {
          ++found;
          found_types.insert(type);
          EXPECT_EQ(r.samples.size(), 2u);
          EXPECT_NE(r.samples[0], r.samples[1]);
        } else if (pcase.every_pc) {
          ADD_FAILURE() << pcase.name << " " << to_string(pc) << ": " << to_string(r.status) << " " << r.reason
                        << " (separated " << r.stats.rejected_separated << ", penetrating "
                        << r.stats.rejected_penetrating << ", other " << r.stats.rejected_other_cf << ")";
        }
        if (!pcase.every_pc && r.status == Sample_status::found) break;  // one per type
      }
    }
    // Each pair admits all ten types (convex edges and vertices exist on both sides).
    EXPECT_EQ(admitted.size(), 10u) << pcase.name;
    EXPECT_EQ(found_types.size(), admitted.size()) << pcase.name << ": " << found << " of " << tried << " PCs";
  }
}

// The wedge(1,1,1)'s slanted face (normal (1,1,0)) flat on the table needs R n_A = −√2 e_z:
// irrational (see OrientationFamily above); sample_cf says so and returns nothing.
TEST(SampleCf, IrrationalFaceFaceReportsNeedsAlgebraicNumbers) {
  const Contact_body a(make(test::wedge(1, 1, 1), "wedge")), b(make(table(), "table"));
  const Contact_formation cf = one(Pc_type::f_f, face_with(a.polyhedron(), Vec3(1, 1, 0), 1),
                                   face_with(b.polyhedron(), Vec3(0, 0, 1), 0));
  const Sample_result r = sample_cf(a, b, cf);
  EXPECT_EQ(r.status, Sample_status::needs_algebraic_numbers);
  EXPECT_TRUE(r.samples.empty());
  EXPECT_NE(r.reason.find("irrational"), std::string::npos) << r.reason;
  // The wedge's other faces are fine: its bottom (normal −z) on the table.
  const Sample_result ok = sample_cf(a, b, one(Pc_type::f_f, face_with(a.polyhedron(), Vec3(0, 0, -1), 0),
                                               face_with(b.polyhedron(), Vec3(0, 0, 1), 0)));
  EXPECT_EQ(ok.status, Sample_status::found);
}

// The L-block's concave edge (x = 1, z = 1 along y) cannot lie on a face (its tangent cone is
// a reflex wedge): proved_infeasible, from neighbours.hpp's convexity filter.
TEST(SampleCf, ConvexityConflictIsProvedInfeasible) {
  const Contact_body a(make(test::l_block(), "L")), b(make(table(), "table"));
  const Polyhedron& pa = a.polyhedron();
  int concave = -1;
  for (std::size_t i = 0; i < pa.edges().size(); ++i)
    if (!pa.edge(static_cast<int>(i)).convex) concave = static_cast<int>(i);
  ASSERT_GE(concave, 0);
  const Sample_result r = sample_cf(a, b, one(Pc_type::e_f, concave, face_with(b.polyhedron(), Vec3(0, 0, 1), 0)));
  EXPECT_EQ(r.status, Sample_status::proved_infeasible) << r.reason;
}

// Spread: the samples of one PC of cube/table differ in rotation and in translation.
// v-f of v0 on the top: many distinct rotations (any rotation with v0 lowest) and contact
// points all over the 5 × 5 top (both signs of x − 1/2 and y − 1/2 seen).
TEST(SampleCf, SamplesSpreadOverRotationsAndTranslations) {
  const Contact_body a(make(unit_cube(), "cube")), b(make(table(), "table"));
  const Contact_formation cf = one(Pc_type::v_f, vertex_at(a.polyhedron(), origin), face_with(b.polyhedron(), Vec3(0, 0, 1), 0));
  Sample_options o;
  o.count = 64;
  const Sample_result r = sample_cf(a, b, cf, o);
  ASSERT_EQ(r.status, Sample_status::found) << r.reason;
  std::set<std::string> rotations;
  int left = 0, right = 0;
  for (const auto& p : r.samples) {
    rotations.insert(to_string(Pose(p.rotation(), Vec3())));
    (p.translation().x < Rational(1) / 2 ? left : right)++;
    EXPECT_EQ(p.translation().z, 0);  // R v0 = 0: the vertex is at t, on the plane z = 0
  }
  EXPECT_GT(rotations.size(), 48u);
  EXPECT_GT(left, 8);
  EXPECT_GT(right, 8);
}

// Multi-PC from nothing: the box on the floor against the wall (2 f-f) has samples (its
// rotation fixed to one of the rational quarter turns about the floor normal, sliding along
// z); the box in the corner (3 f-f) has exactly one pose: identity and t = 0, so a second
// sample is never found.
TEST(SampleCf, MultiPcFromNothing) {
  const Contact_body a(make(unit_cube(), "cube"));
  const Polyhedron& pa = a.polyhedron();
  {
    const Contact_body b(make(test::ct::l_prism(), "L"));
    const Contact_formation cf({{Pc_type::f_f, face_with(pa, Vec3(0, -1, 0), 0), face_with(b.polyhedron(), Vec3(0, 1, 0), 0)},
                                {Pc_type::f_f, face_with(pa, Vec3(-1, 0, 0), 0), face_with(b.polyhedron(), Vec3(1, 0, 0), 0)}});
    Sample_options o;
    o.count = 4;
    const Sample_result r = sample_cf(a, b, cf, o);
    ASSERT_EQ(r.status, Sample_status::found) << r.reason;
    for (const auto& p : r.samples) {
      expect_sample_ok(a, b, cf, p, "floor+wall");
      EXPECT_TRUE(p.rotation().is_identity());  // A's faces −y, −x must face +y, +x: R = I
    }
  }
  {
    // The cube on the floor (f-f, normal y) with its vertical edge x = z = 0 (along y) on the
    // wall x = 0 (e-f): R must turn A's −y face onto the floor, so R is a rotation about y,
    // which keeps the edge along y ⊥ the wall normal: every such R meets both orientation
    // sets; the edge is the cube's extreme line toward −x only for angles strictly between
    // 0 and 90°, so the samples have rotations (w, 0, y, 0) with w, y ≠ 0, t_y = 0.
    const Contact_body b(make(test::ct::l_prism(), "L"));
    const Contact_formation cf({{Pc_type::f_f, face_with(pa, Vec3(0, -1, 0), 0), face_with(b.polyhedron(), Vec3(0, 1, 0), 0)},
                                {Pc_type::e_f, edge_between(pa, origin, Vec3(0, 1, 0)), face_with(b.polyhedron(), Vec3(1, 0, 0), 0)}});
    Sample_options o;
    o.count = 6;
    const Sample_result r = sample_cf(a, b, cf, o);
    ASSERT_EQ(r.status, Sample_status::found) << r.reason;
    std::set<std::string> rotations;
    for (const auto& p : r.samples) {
      expect_sample_ok(a, b, cf, p, "floor + edge on wall");
      EXPECT_EQ(sgn(p.rotation().x()), 0);
      EXPECT_EQ(sgn(p.rotation().z()), 0);
      EXPECT_NE(sgn(p.rotation().y()), 0);
      EXPECT_EQ(p.translation().y, 0);
      rotations.insert(to_string(Pose(p.rotation(), Vec3())));
    }
    EXPECT_GT(rotations.size(), 1u);
  }
  {
    const Contact_body b(make(test::ct::corner_block(), "corner"));
    std::vector<Principal_contact> pcs;
    for (int k = 0; k < 3; ++k) {
      Vec3 n;
      n[k] = 1;
      pcs.push_back({Pc_type::f_f, face_with(pa, -n, 0), face_with(b.polyhedron(), n, 0)});
    }
    const Contact_formation cf(pcs);
    Sample_options o;
    o.count = 2;
    o.max_attempts = 300;
    const Sample_result r = sample_cf(a, b, cf, o);
    EXPECT_EQ(r.status, Sample_status::not_found_within_budget);
    ASSERT_EQ(r.samples.size(), 1u);
    EXPECT_EQ(r.samples[0], Pose());
  }
}

TEST(SampleCf, DeterministicForASeed) {
  const Contact_body a(make(unit_cube(), "cube")), b(make(test::wedge(3, 4, 2), "wedge"));
  const Polyhedron& pa = a.polyhedron();
  const Polyhedron& pb = b.polyhedron();
  const std::vector<Contact_formation> cfs = {
      one(Pc_type::e_f, edge_between(pa, origin, Vec3(1, 0, 0)), face_with(pb, Vec3(4, 3, 0), 12)),
      one(Pc_type::e_e_cross, edge_between(pa, origin, Vec3(0, 0, 1)), edge_between(pb, Vec3(3, 0, 0), Vec3(0, 4, 0)))};
  for (const auto& cf : cfs) {
    Sample_options o;
    o.seed = 42;
    o.count = 8;
    const Sample_result r1 = sample_cf(a, b, cf, o), r2 = sample_cf(a, b, cf, o);
    ASSERT_EQ(r1.status, Sample_status::found) << to_string(cf) << " " << r1.reason;
    ASSERT_EQ(r1.samples.size(), r2.samples.size());
    for (std::size_t i = 0; i < r1.samples.size(); ++i) EXPECT_EQ(to_string(r1.samples[i]), to_string(r2.samples[i]));
    EXPECT_EQ(r1.stats.attempts, r2.stats.attempts);
    o.seed = 43;
    const Sample_result r3 = sample_cf(a, b, cf, o);
    EXPECT_NE(to_string(r1.samples[0]), to_string(r3.samples[0]));
  }
}

// The whole scene under a random rational rigid motion G: B' = G(B) and A's pose G∘P. The
// element ids do not change (moved() keeps the input order), so every sample P of (A, B)
// gives the same CF as G∘P against B'; and sampling directly in the moved scene (normals no
// longer axis-aligned, still of rational length) verifies too.
TEST(SampleCf, SamplesSurviveRandomRigidMotionsOfTheScene) {
  const Mesh mb = test::wedge(3, 4, 2);
  const Contact_body a(make(unit_cube(), "cube")), b(make(mb, "wedge"));
  std::mt19937 rng(11);
  const auto admitted = admitted_pcs(a.polyhedron(), b.polyhedron());
  for (int trial = 0; trial < 4; ++trial) {
    const Pose g = test::ct::random_motion(rng);
    const Contact_body bm(make(test::ct::moved(mb, g), "wedge moved"));
    for (const auto& [type, pcs] : admitted) {
      const Contact_formation cf({pcs[static_cast<std::size_t>(trial) % pcs.size()]});
      Sample_options o;
      o.seed = 100 + static_cast<std::uint64_t>(trial);
      o.count = 2;
      const Sample_result r = sample_cf(a, b, cf, o);
      ASSERT_EQ(r.status, Sample_status::found) << to_string(cf) << " " << r.reason;
      for (const auto& p : r.samples) expect_sample_ok(a, bm, cf, g.compose(p), "moved " + to_string(cf));
      const Sample_result rm = sample_cf(a, bm, cf, o);
      EXPECT_EQ(rm.status, Sample_status::found) << "in the moved scene " << to_string(cf) << " " << rm.reason;
      for (const auto& p : rm.samples) expect_sample_ok(a, bm, cf, p, "sampled moved " + to_string(cf));
    }
  }
}

// --- sampling near a pose -----------------------------------------------------------------

/// Replays the steps of a near-sampling result from the start and checks that they give
/// the samples exactly; for rotations marked equalities_kept_along, the CF's equalities hold
/// at intermediate parameters too (s/3 and 5s/7, not among the solved ones).
void expect_steps_replay(const Contact_body& a, const Contact_body& b, const Contact_formation& cf, const Pose& from,
                         const Sample_result& r) {
  ASSERT_EQ(r.steps.size(), r.samples.size());
  for (std::size_t i = 0; i < r.steps.size(); ++i) {
    const Sample_step& s = r.steps[i];
    ASSERT_LT(s.parent, static_cast<long>(i));
    const Pose& parent = s.parent < 0 ? from : r.samples[static_cast<std::size_t>(s.parent)];
    Pose p = parent;
    if (!s.axis.is_zero()) {
      p = Pose::rotation_about_axis(s.point, s.axis, s.parameter).compose(parent);
      if (s.equalities_kept_along)
        for (const Rational& f : std::array<Rational, 2>{Rational(1) / 3, Rational(5) / 7}) {
          const Pose mid = Pose::rotation_about_axis(s.point, s.axis, s.parameter * f).compose(parent);
          for (const auto& pc : cf.pcs())
            EXPECT_TRUE(equalities_hold(a.polyhedron(), b.polyhedron(), pc, mid)) << "step " << i << " " << to_string(pc);
        }
    }
    p = Pose(p.rotation(), p.translation() + s.translation);
    EXPECT_EQ(p, r.samples[i]) << "step " << i;
  }
}

// The cube flat on the table (f-f, identity pose): the keeping axis is the table normal
// e_z, so every sample's rotation is about z (quaternion (w,0,0,z)), its bottom stays at
// z = 0 (t_z = 0), and the samples are distinct and spread (several rotations, translations
// on both sides of the start).
TEST(SampleCfNear, FlatBoxKeepsFaceFaceAndSpreads) {
  const Contact_body a(make(unit_cube(), "cube")), b(make(table(), "table"));
  const Contact_formation cf =
      one(Pc_type::f_f, face_with(a.polyhedron(), Vec3(0, 0, -1), 0), face_with(b.polyhedron(), Vec3(0, 0, 1), 0));
  const Pose from;
  Sample_options o;
  o.count = 40;
  const Sample_result r = sample_cf_near(a, b, cf, from, o);
  ASSERT_EQ(r.status, Sample_status::found) << r.reason;
  std::set<std::string> distinct, rotations;
  int west = 0, east = 0;
  for (const auto& p : r.samples) {
    expect_sample_ok(a, b, cf, p, "near f-f");
    EXPECT_EQ(sgn(p.rotation().x()), 0);
    EXPECT_EQ(sgn(p.rotation().y()), 0);
    EXPECT_EQ(p.translation().z, 0);
    distinct.insert(to_string(p));
    rotations.insert(to_string(Pose(p.rotation(), Vec3())));
    (p.translation().x < 0 ? west : east)++;
  }
  EXPECT_EQ(distinct.size(), r.samples.size());
  EXPECT_EQ(distinct.count(to_string(from)), 0u);
  EXPECT_GT(rotations.size(), 10u);
  EXPECT_GT(west, 0);
  EXPECT_GT(east, 0);
  // Both kinds of move occur: rotations about e_z (axis (0,0,1)) and slides in the plane.
  int rotations_steps = 0, slides = 0;
  for (const auto& s : r.steps) {
    if (!s.axis.is_zero()) {
      ++rotations_steps;
      EXPECT_EQ(s.axis, Vec3(0, 0, 1));
    }
    if (!s.translation.is_zero()) {
      ++slides;
      EXPECT_EQ(s.translation.z, 0);
    }
  }
  EXPECT_GT(rotations_steps, 5);
  EXPECT_GT(slides, 5);
  expect_steps_replay(a, b, cf, from, r);
}

// The 3 f-f corner: no common keeping axis (x, y and z are pairwise non-parallel) and the
// translations are the single point 0 (CfTranslations above): isolated, only the start.
TEST(SampleCfNear, CornerHasNoFreedom) {
  const Contact_body a(make(unit_cube(), "cube")), b(make(test::ct::corner_block(), "corner"));
  std::vector<Principal_contact> pcs;
  for (int k = 0; k < 3; ++k) {
    Vec3 n;
    n[k] = 1;
    pcs.push_back({Pc_type::f_f, face_with(a.polyhedron(), -n, 0), face_with(b.polyhedron(), n, 0)});
  }
  const Contact_formation cf(pcs);
  const Keeping_axes ka = keeping_axes(a.polyhedron(), b.polyhedron(), cf, Pose());
  EXPECT_FALSE(ka.any);
  EXPECT_TRUE(ka.directions.empty());
  const Sample_result r = sample_cf_near(a, b, cf, Pose());
  EXPECT_EQ(r.status, Sample_status::isolated) << r.reason;
  ASSERT_EQ(r.samples.size(), 1u);
  EXPECT_EQ(r.samples[0], Pose());
}

// More near-sampling scenes: the box on the floor against the wall (2 f-f: only sliding
// along z, no keeping axis), the cube on its vertex (v-f: any axis through the vertex or
// parallel to the normal), the cube tilted on its edge (e-f at Q_X: axes z and the edge x),
// and the box in the V-groove (2 e-f: the common axis z; with endpoint rotations allowed
// the rocking motion appears as rotations about z whose intermediate poses leave the CF's
// equalities, and they are marked so).
TEST(SampleCfNear, OtherScenesKeepTheirCf) {
  const Polyhedron cube = make(unit_cube(), "cube");
  const Contact_body a(cube);
  struct Near_case {
    std::string name;
    Mesh b;
    Pose from;
    std::function<Contact_formation(const Polyhedron&)> cf;
  };
  const std::vector<Near_case> cases = {
      {"floor+wall", test::ct::l_prism(), Pose(),
       [&](const Polyhedron& b) {
         return Contact_formation({{Pc_type::f_f, face_with(cube, Vec3(0, -1, 0), 0), face_with(b, Vec3(0, 1, 0), 0)},
                                   {Pc_type::f_f, face_with(cube, Vec3(-1, 0, 0), 0), face_with(b, Vec3(1, 0, 0), 0)}});
       }},
      {"vertex", table(), Pose(Quaternion(3, 1, -1, 1), Vec3()),
       [&](const Polyhedron& b) { return one(Pc_type::v_f, vertex_at(cube, origin), face_with(b, Vec3(0, 0, 1), 0)); }},
      {"edge", table(), Pose(Quaternion(2, 1, 0, 0), Vec3()),
       [&](const Polyhedron& b) {
         return one(Pc_type::e_f, edge_between(cube, origin, Vec3(1, 0, 0)), face_with(b, Vec3(0, 0, 1), 0));
       }},
      {"groove", test::ct::groove_block(), Pose(),
       [&](const Polyhedron& b) {
         return Contact_formation({{Pc_type::e_f, edge_between(cube, origin, Vec3(0, 0, 1)), face_with(b, Vec3(1, 1, 0), 0)},
                                   {Pc_type::e_f, edge_between(cube, Vec3(1, 0, 0), Vec3(1, 0, 1)),
                                    face_with(b, Vec3(-1, 1, 0), -1)}});
       }}};
  for (const auto& c : cases) {
    const Contact_body b(make(c.b, "B"));
    const Contact_formation cf = c.cf(b.polyhedron());
    ASSERT_TRUE(satisfies(a, b, cf, c.from)) << c.name;
    for (bool along : {true, false}) {
      Sample_options o;
      o.count = 12;
      o.keep_equalities_along = along;
      const Sample_result r = sample_cf_near(a, b, cf, c.from, o);
      ASSERT_EQ(r.status, Sample_status::found) << c.name << " " << r.reason;
      for (const auto& p : r.samples) expect_sample_ok(a, b, cf, p, c.name);
      expect_steps_replay(a, b, cf, c.from, r);
      std::set<std::string> distinct;
      for (const auto& p : r.samples) distinct.insert(to_string(p));
      EXPECT_EQ(distinct.size(), r.samples.size()) << c.name;
      if (along) {
        for (const auto& s : r.steps) EXPECT_TRUE(s.equalities_kept_along) << c.name;
      }
      if (c.name == "groove") {
        // Along: no line along z keeps both e-f (the rocking needs a moving centre), so
        // only slides along z. Endpoint rotations: the rocking appears, marked.
        std::size_t rocking = 0;
        for (const auto& s : r.steps) {
          if (along) {
            EXPECT_TRUE(s.axis.is_zero()) << c.name;
          }
          rocking += !s.axis.is_zero() && !s.equalities_kept_along;
        }
        if (!along) {
          EXPECT_GT(rocking, 0u);
        }
      }
      if (c.name == "floor+wall") {
        for (const auto& p : r.samples) EXPECT_TRUE(p.rotation().is_identity());
      }
    }
  }
}

TEST(SampleCfNear, DeterministicAndRejectsAStartOutsideTheCf) {
  const Contact_body a(make(unit_cube(), "cube")), b(make(table(), "table"));
  const Contact_formation cf =
      one(Pc_type::f_f, face_with(a.polyhedron(), Vec3(0, 0, -1), 0), face_with(b.polyhedron(), Vec3(0, 0, 1), 0));
  Sample_options o;
  o.count = 10;
  const Sample_result r1 = sample_cf_near(a, b, cf, Pose(), o), r2 = sample_cf_near(a, b, cf, Pose(), o);
  ASSERT_EQ(r1.samples.size(), r2.samples.size());
  for (std::size_t i = 0; i < r1.samples.size(); ++i) EXPECT_EQ(to_string(r1.samples[i]), to_string(r2.samples[i]));
  EXPECT_THROW(sample_cf_near(a, b, cf, Pose::translation_by(Vec3(0, 0, 1)), o), Precondition_error);
}

}  // namespace
}  // namespace cstate
