// Exact contact detection on hand-built scenes. Element ids are listed in scenes.hpp; each
// expected CF is derived in the comment above its check.
#include "cstate/contact/detect.hpp"
#include "cstate/contact/validity.hpp"
#include "cstate/kernel/error.hpp"
#include "scenes.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace cstate;
namespace T = cstate::test;

namespace {

Rational frac(long n, long d) { return Rational(n) / d; }

struct Scene {
  const char* name;
  T::Mesh a, b;
  Pose pose;
  const char* cf;  // expected CF text, or "separated" / "penetrating"
};

Detect_result run(const T::Mesh& a, const T::Mesh& b, const Pose& pose) {
  Contact_body A(T::make(a, "A")), B(T::make(b, "B"));
  return detect(A, B, pose);
}

std::string describe(const Detect_result& r) {
  if (r.status != Detect_status::contact) return to_string(r.status);
  return to_string(r.cf);
}

Pose rot(int w, int x, int y, int z, Vec3 t = Vec3()) { return Pose(Quaternion(w, x, y, z), std::move(t)); }

const T::Mesh unit = T::box(0, 0, 0, 1, 1, 1);
const T::Mesh table = T::box(-10, -10, -1, 10, 10, 0);
const T::Mesh diamond_xy = T::extrude({{1, 0}, {0, 1}, {-1, 0}, {0, -1}}, -5, 5);

std::vector<Scene> scenes() {
  return {
      // Block on a table: A's bottom f0 (z = 0, −z) lies on the table top f1 (z = 0, +z);
      // its edges and vertices also touch f1 but are boundary elements of f0: dominated.
      {"block on table", unit, table, Pose(), "f-f(f0,f1)"},
      // Tilted on an edge: q = (2,1,0,0) turns about +x by θ with cos θ = 3/5, sin θ = 4/5.
      // e0 = v0-v1 lies on the x-axis (fixed); v3 (0,1,0) → (0,3/5,4/5), v4 (0,0,1) →
      // (0,−4/5,3/5): every other vertex is above z = 0. Only e0 touches the table top.
      {"block tilted on an edge", unit, table, rot(2, 1, 0, 0), "e-f(e0,f1)"},
      // On a vertex: q = (6,3,2,−1) (|q|² = 50) maps v1 (1,0,0) to (4/5, 0, −3/5), the unique
      // lowest vertex (next lowest v5 at z = −3/25); t = (0,0,3/5) puts it at (4/5,0,0).
      {"block on a vertex", unit, table, rot(6, 3, 2, -1, Vec3(0, 0, frac(3, 5))), "v-f(v1,f1)"},
      // In a corner: the unit cube at the origin of the notched cube: bottom f0 on the notch
      // floor f6 (z = 0), wall f2 (y = 0) on f8, wall f5 (x = 0) on f7.
      {"block in a corner", unit, T::corner_notch(), Pose(), "f-f(f0,f6) + f-f(f2,f8) + f-f(f5,f7)"},
      // Edge in a 127° V-groove: the diamond's lowest edge e2 (x = y = 0, z in [1,3]) lies along
      // the concave groove edge v4-v11; its faces (slope 1) stay above the groove sides (slope
      // 1/2). The e-e-touch pair has a concave edge of B: by the concave rule it is the two
      // e-f PCs with the groove faces f5 and f6.
      {"edge in a V-groove", T::diamond_prism(1, 3), T::v_groove(2), Pose(), "e-f(e2,f5) + e-f(e2,f6)"},
      // Flush in a 90° groove: the diamond's lower faces f2 (normal (1,−1,0)) and f5 (normal
      // (−1,−1,0)) lie on the groove sides f5 (normal (−1,1,0)) and f6 (normal (1,1,0)); the
      // edge-in-groove pair is dominated by these f-f contacts (principal rule first).
      {"flush in a 90-degree groove", T::diamond_prism(1, 3), T::v_groove(1), Pose(), "f-f(f2,f5) + f-f(f5,f6)"},
      // Peg in a hole: the peg [1,2]² × [0,3] in the plate's hole [1,2]² × [0,1]; its walls
      // y=1 (f2), x=2 (f3), y=2 (f4), x=1 (f5) lie on the hole walls f3 (y=1), f5 (x=2),
      // f7 (y=2), f9 (x=1) (inner wall k is face 3 + 2k).
      {"peg in a hole", T::box(1, 1, 0, 2, 2, 3), T::plate_with_hole(), Pose(),
       "f-f(f2,f3) + f-f(f3,f5) + f-f(f4,f7) + f-f(f5,f9)"},
      // Lid over the hole: a box [1,2]² × [1,2] whose bottom covers the hole opening exactly;
      // its open bottom face does not meet the plate's top face (the hole), but its bottom
      // edges lie along the four hole rim edges e20 (12-13), e21 (12-15), e22 (13-14), e23 (14-15).
      {"lid over the hole", T::box(1, 1, 1, 2, 2, 2), T::plate_with_hole(), Pose(),
       "e-e-touch(e0,e20) + e-e-touch(e1,e21) + e-e-touch(e3,e22) + e-e-touch(e5,e23)"},
      // Tight fit in a slot: [1,2] × [1,3] × [1,2] in the slot x in [1,2] above the floor y = 1.
      {"tight fit in a slot", T::box(1, 1, 1, 2, 3, 2), T::u_slot(), Pose(), "f-f(f2,f6) + f-f(f3,f5) + f-f(f5,f7)"},
      // 1/10^9 too wide: penetrates the wall x = 1.
      {"too wide for the slot", T::box(1 - frac(1, 1000000000), 1, 1, 2, 3, 2), T::u_slot(), Pose(), "penetrating"},
      // Coincident vertices: the unit cube moved by (1,1,1) meets the other only at (1,1,1):
      // A's v0 = B's v6.
      {"vertex on vertex", unit, unit, Pose::translation_by(Vec3(1, 1, 1)), "v-v(v0,v6)"},
      // The same turned about the diagonal (1,1,1) through A's v0 (q = (2,1,1,1)): A's corner
      // cone keeps its angle with (1,1,1), so it stays in x + y + z > 3 away from the apex.
      {"vertex on vertex, turned", unit, unit, rot(2, 1, 1, 1, Vec3(1, 1, 1)), "v-v(v0,v6)"},
      // Collinear edges: moved by (1,1,0), A's edge e2 (v0-v4) runs along B's edge e6 (v2-v6)
      // at x = y = 1; the faces x = 1 (and y = 1) meet only along that line (zero area).
      {"edge along edge", unit, unit, Pose::translation_by(Vec3(1, 1, 0)), "e-e-touch(e2,e6)"},
      // Turned about z by θ (cos 3/5, sin 4/5, q = (2,0,0,1)): A's wedge spans 53°..143°
      // around the common line, B's 180°..270°: still only the edges touch.
      {"edge along edge, turned", unit, unit, rot(2, 0, 0, 1, Vec3(1, 1, 0)), "e-e-touch(e2,e6)"},
      // Vertex on an edge: q = (1,1,−1,0) puts every other vertex of A in z − y > 0 (from v0),
      // and t = (1,0,1) puts v0 at the middle of B's top-front edge e8 (v4 (0,0,1) - v5 (2,0,1)),
      // where B lies in z − y ≤ 1: a separating plane touching B along e8.
      {"vertex on an edge", unit, T::box(0, 0, 0, 2, 2, 1), rot(1, 1, -1, 0, Vec3(1, 0, 1)), "v-e(v0,e8)"},
      // Crossing edges: diamond prisms (profile (1,0),(0,1),(−1,0),(0,−1)); B's top ridge e4
      // (v1-v5, x = 0, y = 1, along z); A turned by q = (1,0,1,0) ((x,y,z) → (z,y,−x)) and
      // moved by (0,2,0): its bottom ridge e7 (v3-v7) runs along x at y = 1, z = 0.
      {"crossing edges", diamond_xy, diamond_xy, rot(1, 0, 1, 0, Vec3(0, 2, 0)), "e-e-cross(e7,e4)"},
      // Crossing edges, second scene: the block tilted on its edge e0 (as in "block tilted
      // on an edge": e0 from (0,0,0) to (1,0,0), the rest of A in z > 0) across the ridge of
      // a tetrahedron whose edge e0 = v0-v1 from (1/2,−1,0) to (1/2,1,0) is its only part in
      // z = 0 (v2, v3 at z = −2). A ∩ B is the crossing point (1/2,0,0), inside both edges.
      {"tilted block across a ridge", unit,
       T::tetrahedron(Vec3(frac(1, 2), -1, 0), Vec3(frac(1, 2), 1, 0), Vec3(-1, 0, -2), Vec3(2, 0, -2)), rot(2, 1, 0, 0),
       "e-e-cross(e0,e0)"},
      // Concave rule, convex vertex on a concave edge: the spike's apex v0 at (0,0,2) on the
      // groove edge; its cone (±1,4,±1) stays above the sides y = |x|/2: v-f with f5 and f6.
      {"vertex in a V-groove", T::spike(), T::v_groove(2), Pose::translation_by(Vec3(0, 0, 2)),
       "v-f(v0,f5) + v-f(v0,f6)"},
      // Concave rule, convex vertex at a concave vertex: a tetrahedron with apex v0 at the
      // notch corner v7 = (0,0,0) and the other vertices inside the open octant: v-f with the
      // three faces of v7 (f6, f7, f8).
      {"vertex in a concave corner", T::tetrahedron(Vec3(0, 0, 0), Vec3(1, 1, 4), Vec3(4, 1, 1), Vec3(1, 4, 1)),
       T::corner_notch(), Pose(), "v-f(v0,f6) + v-f(v0,f7) + v-f(v0,f8)"},
      // Concave rule, nothing qualifies: the tetrahedron's edge e0 = (0,0,2)-(2,2,0) passes
      // through the L-block's saddle vertex v9 = (1,1,1) and no face plane at v9 contains it
      // (it leaves through the notch on one side and above the top on the other): kept as e-v.
      {"edge through a saddle vertex",
       T::tetrahedron(Vec3(0, 0, 2), Vec3(2, 2, 0), Vec3(2, 2, 2), Vec3(2, 3, 3)), T::l_block(), Pose(), "e-v(e0,v9)"},
      // Concave rule, convex vertex at a saddle vertex: the tetrahedron's apex v0 at the
      // L-block's v9 = (1,1,1) (top end of the concave edge v3-v9; faces f1 top z = 1, f4
      // y = 1, f5 x = 1), its other vertices in x > 1, y > 1 (the notch of the L), so every
      // other point of A has x > 1 and y > 1 and lies outside B: A ∩ B = {v9}, the only
      // touching pair is v-v(v0,v9). v9 is a saddle vertex and each of its face planes
      // passes through the point: v-f with f1, f4 and f5.
      {"convex vertex at a saddle vertex",
       T::tetrahedron(Vec3(1, 1, 1), Vec3(2, 3, 2), Vec3(3, 2, 2), Vec3(3, 3, 4)), T::l_block(), Pose(),
       "v-f(v0,f1) + v-f(v0,f4) + v-f(v0,f5)"},
      // The same from above at the notched box's saddle vertex v8 = (4,4,4) (five faces f1,
      // f4, f5, f6, f7; scenes.hpp): the apex v0 at v8, the other vertices above z = 4, where
      // B is not: A ∩ B = {v8}, v-v(v0,v8), which the concave rule turns into v-f with all
      // five faces.
      {"convex vertex on a saddle vertex from above",
       T::tetrahedron(Vec3(4, 4, 4), Vec3(3, 5, 5), Vec3(5, 3, 5), Vec3(5, 5, 6)), T::notched_box(), Pose(),
       "v-f(v0,f1) + v-f(v0,f4) + v-f(v0,f5) + v-f(v0,f6) + v-f(v0,f7)"},
      // Concave rule, a face plane contains the edge: the tetrahedron's e0 = v0-v1 from
      // (3,5,4) to (5,3,4) lies in the notched box's top plane z = 4 and passes through the
      // saddle vertex v8 = (4,4,4) at its midpoint; v2, v3 are above z = 4. A ∩ B lies in
      // z = 4, where A is e0 and B the top square [0,4]²: e0's points (4+s, 4−s) are in the
      // square only for s = 0, so A ∩ B = {v8} and the only touching pair is e-v(e0,v8). Of
      // v8's faces only f1 (z = 4) has a plane containing e0 (f4 x = 4, f5 y = 4 and the notch
      // planes x − z/2 = 2, y − z/2 = 2 meet e0 only at v8): e-f(e0,f1).
      {"edge through a saddle vertex in its face plane",
       T::tetrahedron(Vec3(3, 5, 4), Vec3(5, 3, 4), Vec3(4, 4, 6), Vec3(5, 5, 5)), T::notched_box(), Pose(),
       "e-f(e0,f1)"},
      // Separated by 1/10^9 above the table.
      {"just above the table", unit, table, Pose::translation_by(Vec3(0, 0, frac(1, 1000000000))), "separated"},
  };
}

Pose random_motion(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> d(-9, 9), n(-40, 40), den(1, 7);
  for (;;) {
    int w = d(rng), x = d(rng), y = d(rng), z = d(rng);
    if (w || x || y || z)
      return Pose(Quaternion(w, x, y, z), Vec3(frac(n(rng), den(rng)), frac(n(rng), den(rng)), frac(n(rng), den(rng))));
  }
}

T::Mesh moved(const T::Mesh& m, const Pose& g) {
  T::Mesh out = m;
  for (auto& p : out.points) p = g.apply(p);
  return out;
}

}  // namespace

TEST(Detect, HandDerivedScenes) {
  for (const auto& s : scenes()) {
    EXPECT_EQ(describe(run(s.a, s.b, s.pose)), s.cf) << s.name;
  }
}

TEST(Detect, EveryPcTypeInTwoScenes) {
  // Tally the PC types of each scene together with its mirror (A and B swapped, pose
  // inverted: v-f there is f-v here) as ONE scene: each of the ten types must appear in at
  // least two different scenes.
  std::map<Pc_type, std::set<std::string>> seen;
  for (const auto& s : scenes()) {
    auto r = run(s.a, s.b, s.pose);
    auto m = run(s.b, s.a, s.pose.inverse());
    for (const auto& pc : r.cf.pcs()) seen[pc.type].insert(s.name);
    for (const auto& pc : m.cf.pcs()) seen[pc.type].insert(s.name);
  }
  for (Pc_type t : all_pc_types) {
    std::string names;
    for (const auto& n : seen[t]) names += " '" + n + "'";
    EXPECT_GE(seen[t].size(), 2u) << to_string(t) << " only in" << names;
  }
}

TEST(Detect, SwappingRolesMirrorsTheCf) {
  // detect(B, A, pose⁻¹) must be the mirror of detect(A, B, pose): every PC's type mirrored
  // (f-e ↔ e-f, v-f ↔ f-v, v-e ↔ e-v) and its elements swapped.
  for (const auto& s : scenes()) {
    auto r = run(s.a, s.b, s.pose);
    auto m = run(s.b, s.a, s.pose.inverse());
    EXPECT_EQ(r.status, m.status) << s.name;
    EXPECT_EQ(mirrored(r.cf), m.cf) << s.name << ": " << to_string(r.cf) << " vs " << to_string(m.cf);
  }
}

TEST(Detect, SaddleVertexScenesWithRolesSwapped) {
  // The saddle-vertex scenes with B moved against A (pose⁻¹): the concave rule now applies
  // to A's saddle vertex, giving f-v / f-e with A's faces (ids as in the scenes above).
  const T::Mesh apex = T::tetrahedron(Vec3(1, 1, 1), Vec3(2, 3, 2), Vec3(3, 2, 2), Vec3(3, 3, 4));
  EXPECT_EQ(describe(run(T::l_block(), apex, Pose())), "f-v(f1,v0) + f-v(f4,v0) + f-v(f5,v0)");
  const T::Mesh edge = T::tetrahedron(Vec3(3, 5, 4), Vec3(5, 3, 4), Vec3(4, 4, 6), Vec3(5, 5, 5));
  EXPECT_EQ(describe(run(T::notched_box(), edge, Pose())), "f-e(f1,e0)");
  // The notched box lowered by 1/10^9 leaves the edge (at z = 4) above its top: separated.
  EXPECT_EQ(describe(run(T::notched_box(), edge, Pose::translation_by(Vec3(0, 0, -frac(1, 1000000000))))), "separated");
}

TEST(Detect, InvariantUnderRandomRigidMotionsOfTheScene) {
  // Moving the whole scene by g (B's points mapped by g, A's pose composed with g) changes
  // no incidence: the CF is the hand-derived one of the scene. 30 motions per scene; the
  // test has power only if the motions really turn the scene, so the motions with a
  // rotation other than the identity are counted (random_motion draws q in [−9,9]⁴: the
  // identity, q = (w,0,0,0), comes once in about 7000 draws).
  std::mt19937_64 rng(20261213);
  std::size_t rotated = 0;
  for (const auto& s : scenes()) {
    Contact_body A(T::make(s.a, "A"));
    for (int k = 0; k < 30; ++k) {
      const Pose g = random_motion(rng);
      Contact_body B(T::make(moved(s.b, g), "gB"));
      EXPECT_EQ(describe(detect(A, B, g.compose(s.pose))), s.cf) << s.name << " under " << to_string(g);
      if (!g.rotation().is_identity()) ++rotated;
    }
  }
  EXPECT_GE(rotated, 500u);
}

TEST(Detect, StatsCountTheStages) {
  // Both bodies are taken to integers over one common denominator per query. For the block
  // on a vertex (|q|² = 50, t with denominator 5) they are small: every candidate pair is
  // decided exactly on checked 128-bit integers, no interval filter and no GMP.
  // Counts by hand: A touches the table only at v1 = (4/5,0,0), inside the top face f1; the
  // next lowest vertex v5 is at z = 12/25, and A stays within |x|, |y| ≤ 2, far from the
  // table's sides (x, y = ±10). The element boxes that reach z = 0 are those of v1's star
  // (v1, its 3 edges, its 3 faces), and the only table element they meet is f1: 7
  // candidate pairs, of which one touches (v-f(v1,f1): v1 is in no open edge or face of A
  // that could touch f1 too — its edges and faces rise from v1).
  Contact_body A(T::make(unit)), B(T::make(table));
  Detect_stats st;
  EXPECT_EQ(to_string(detect(A, B, rot(6, 3, 2, -1, Vec3(0, 0, frac(3, 5))), &st).cf), "v-f(v1,f1)");
  EXPECT_EQ(st.calls, 1u);
  EXPECT_EQ(st.candidate_pairs, 7u);
  EXPECT_EQ(st.touching_pairs, 1u);
  EXPECT_EQ(st.int128_tests, st.candidate_pairs);
  EXPECT_EQ(st.exact_tests, 0u);
  EXPECT_EQ(st.gmp_tests, 0u);
  // Slid along x by 1/3^40: the denominator alone has 64 bits, more than the 128-bit stage
  // takes (62-bit inputs). The interval filter runs; 3^40 is odd, so no double holds the
  // products exactly, the zero of v1's height stays uncertain and GMP decides it. The same
  // 7 candidates; of them only the vertex–face pair (v1, f1) needs that zero: each edge and
  // face of v1's star also has a vertex at height ≥ 12/25, a certain "not in the plane" that
  // decides its pair in intervals. So exactly one pair, of kinds (vertex, face), goes to GMP.
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 3, 40);
  Detect_stats st2;
  EXPECT_EQ(to_string(detect(A, B, rot(6, 3, 2, -1, Vec3(Rational(1) / Rational(p), 0, frac(3, 5))), &st2).cf),
            "v-f(v1,f1)");
  EXPECT_EQ(st2.int128_tests, 0u);
  EXPECT_EQ(st2.candidate_pairs, 7u);
  EXPECT_EQ(st2.touching_pairs, 1u);
  EXPECT_GT(st2.exact_tests, 0u);
  EXPECT_EQ(st2.exact_tests, 1u);
  EXPECT_EQ(st2.gmp_tests, st2.exact_tests);
  EXPECT_EQ(st2.gmp_tests, 1u);
  const int vertex_face = 3 * static_cast<int>(Element_kind::vertex) + static_cast<int>(Element_kind::face);
  for (int k = 0; k < 9; ++k) EXPECT_EQ(st2.exact_by_kinds[k], k == vertex_face ? 1u : 0u) << k;
}

TEST(Detect, MemoAnswersRepeatedPosesAndNothingElse) {
  // The unit cube over the table (top face z = 0): at the identity its bottom face z = 0 lies
  // on the top face (f-f); lifted by 1 it is separated; sunk by 1/2 it penetrates. With a
  // memo for (A, B), each pose is decided once: the second call is a hit with the same
  // answer. A call with stats, or with other bodies, is decided as without a memo.
  Contact_body A(T::make(unit)), B(T::make(table)), B2(T::make(table));
  const std::vector<Pose> poses{Pose(), Pose(Quaternion(), Vec3(0, 0, 1)), Pose(Quaternion(), Vec3(0, 0, frac(-1, 2)))};
  std::vector<std::string> plain;
  for (const auto& p : poses) plain.push_back(describe(detect(A, B, p)));
  EXPECT_EQ(plain[0].substr(0, 3), "f-f");
  EXPECT_EQ(plain[1], "separated");
  EXPECT_EQ(plain[2], "penetrating");
  {
    const Detect_memo memo(A, B);
    for (int round = 0; round < 2; ++round)
      for (std::size_t i = 0; i < poses.size(); ++i) EXPECT_EQ(describe(detect(A, B, poses[i])), plain[i]);
    EXPECT_EQ(memo.misses(), 3u);
    EXPECT_EQ(memo.hits(), 3u);
    // The same pose built another way (equal exact numbers) is the same key.
    EXPECT_EQ(describe(detect(A, B, Pose(Quaternion(2, 0, 0, 0), Vec3(0, 0, frac(2, 2))))), plain[1]);
    EXPECT_EQ(memo.hits(), 4u);
    Detect_stats st;
    EXPECT_EQ(describe(detect(A, B, poses[0], &st)), plain[0]);
    EXPECT_EQ(st.calls, 1u);
    EXPECT_EQ(describe(detect(A, B2, poses[0])), plain[0]);
    EXPECT_EQ(memo.hits() + memo.misses(), 7u);  // neither went through the memo
    {
      // Nested: the inner memo is the one used; its capacity 2 makes it start over at the
      // third pose, so the first pose is a miss again.
      const Detect_memo inner(A, B, 2);
      for (const auto& p : poses) detect(A, B, p);
      detect(A, B, poses[0]);
      EXPECT_EQ(inner.misses(), 4u);
      EXPECT_EQ(inner.hits(), 0u);
      EXPECT_EQ(memo.hits() + memo.misses(), 7u);
    }
    detect(A, B, poses[2]);
    EXPECT_EQ(memo.hits(), 5u);
  }
}

TEST(Validity, SatisfiesAndIsValid) {
  Contact_body A(T::make(unit, "A")), B(T::make(table, "B"));
  const Pose on_edge = rot(2, 1, 0, 0);
  EXPECT_TRUE(satisfies(A, B, parse_contact_formation("e-f(e0,f1)"), on_edge));
  EXPECT_FALSE(satisfies(A, B, parse_contact_formation("f-f(f0,f1)"), on_edge));
  // e0 on the table: valid. f0 on the table is not (turned away); v0 on the table is valid
  // in the closed sense (v0 is an end of e0) though not principal.
  EXPECT_TRUE(is_valid(A, B, parse_principal_contact("e-f(e0,f1)"), on_edge));
  EXPECT_FALSE(is_valid(A, B, parse_principal_contact("f-f(f0,f1)"), on_edge));
  EXPECT_TRUE(is_valid(A, B, parse_principal_contact("v-f(v0,f1)"), on_edge));
  EXPECT_FALSE(is_valid(A, B, parse_principal_contact("v-f(v3,f1)"), on_edge));
  // Lifted by 1/10^9: nothing holds.
  const Pose lifted = rot(2, 1, 0, 0, Vec3(0, 0, frac(1, 1000000000)));
  EXPECT_FALSE(is_valid(A, B, parse_principal_contact("e-f(e0,f1)"), lifted));
  EXPECT_FALSE(satisfies(A, B, parse_contact_formation("e-f(e0,f1)"), lifted));
  // Penetrating: no CF holds.
  EXPECT_FALSE(satisfies(A, B, parse_contact_formation("f-f(f0,f1)"), Pose::translation_by(Vec3(0, 0, frac(-1, 2)))));
}

TEST(Validity, BadInputNamesTheProblem) {
  Contact_body A(T::make(unit, "box.off")), B(T::make(table, "table.off"));
  try {
    satisfies(A, B, parse_contact_formation("e-f(e99,f1)"), Pose());
    FAIL();
  } catch (const Input_error& e) {
    EXPECT_STREQ(e.what(), "model 'box.off' has no element e99 (it has 12 edges)");
  }
  try {
    is_valid(A, B, parse_principal_contact("v-f(v0,f6)"), Pose());
    FAIL();
  } catch (const Input_error& e) {
    EXPECT_STREQ(e.what(), "model 'table.off' has no element f6 (it has 6 faces)");
  }
}
