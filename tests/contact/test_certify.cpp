// Exact certification of paths (certify.hpp) on scenes whose answers are derived by hand.
//
// The scene: A = the unit cube [0,1]³, B = the table [−5,5]² × [−1,0] (top face z = 0).
// At the identity pose the cube's bottom face z = 0 lies on the table: f-f.
#include "cstate/contact/certify.hpp"

#include "constraint_scenes.hpp"
#include "cstate/contact/detect.hpp"
#include "cstate/contact/path.hpp"

#include <gtest/gtest.h>

#include <random>

namespace cstate::test {
namespace {

using ct::edge_between;
using ct::face_with;
using ct::vertex_at;

struct Table_scene {
  Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube");
  Polyhedron table = make(box(-5, -5, -1, 5, 5, 0), "table");
  int bottom = face_with(cube, Vec3(0, 0, -1), 0);   // cube face z = 0
  int side_x1 = face_with(cube, Vec3(1, 0, 0), 1);   // cube face x = 1
  int side_y0 = face_with(cube, Vec3(0, -1, 0), 0);  // cube face y = 0
  int edge_x1 = edge_between(cube, Vec3(1, 0, 0), Vec3(1, 1, 0));  // bottom edge x = 1
  int vertex_100 = vertex_at(cube, Vec3(1, 0, 0));
  int top = face_with(table, Vec3(0, 0, 1), 0);       // table face z = 0
  int table_edge_x5 = edge_between(table, Vec3(5, -5, 0), Vec3(5, 5, 0));

  Contact_formation cf(std::vector<Principal_contact> pcs) const { return Contact_formation(std::move(pcs)); }
  Contact_formation flat() const { return cf({{Pc_type::f_f, bottom, top}}); }
  Contact_formation on_edge() const { return cf({{Pc_type::e_f, edge_x1, top}}); }
  Contact_formation on_vertex() const { return cf({{Pc_type::v_f, vertex_100, top}}); }
};

Certify_result run(const Polyhedron& a, const Polyhedron& b, const Contact_path& p) {
  const Contact_body A(a), B(b);
  return certify(A, B, p);
}

// Path p fails, in B and moved by g in Bg (B moved by g) alike, first by a new contact at an
// irrational instant: the root of `root_of` in (lo, hi), where the pairs' statuses give `found`.
void expect_new_contact_at_root(const Contact_body& A, const Contact_body& B, const Contact_body& Bg, const Pose& g,
                                const Contact_path& p, const Polynomial& root_of, const Rational& lo,
                                const Rational& hi, const Contact_formation& found) {
  for (const bool move : {false, true}) {
    const Certify_result d = move ? certify(A, Bg, moved(p, g)) : certify(A, B, p);
    ASSERT_FALSE(d.certified) << move;
    EXPECT_EQ(d.violation->kind, Violation_kind::new_contact) << move;
    EXPECT_TRUE(d.violation->instant) << move;
    Real_root w = d.violation->where;
    EXPECT_FALSE(w.is_rational()) << move;
    EXPECT_EQ(sign_at(root_of, w), 0) << move;
    EXPECT_EQ(compare(w, lo), 1) << move;
    EXPECT_EQ(compare(w, hi), -1) << move;
    EXPECT_EQ(d.violation->found.cf, found) << move;
  }
}

// Rotation of the flat cube about its bottom edge x = 1, z = 0 (axis +y through (1,0,0)):
// tan(θ/2) = σ, so the cube tilts up on that edge (e-f) for σ in (0, 1) and its face x = 1
// lands on the table at σ = 1 (θ = 90°: R_y(90°)·(1,0,0) = (0,0,−1)).
Contact_path tilt(const Table_scene& s, const Rational& S, const Contact_formation& claim,
                  std::optional<Contact_formation> end = std::nullopt) {
  Contact_path p;
  p.start = Pose();
  p.start_cf = s.flat();
  p.segments.push_back(rotation_segment(p.start, Vec3(1, 0, 0), Vec3(0, 1, 0), S, claim, std::move(end)));
  return p;
}

TEST(Certify, TiltAboutABottomEdgeCertifiesBelowAQuarterTurn) {
  const Table_scene s;
  for (const Rational& S : {Rational(1, 2), Rational(9, 10), Rational(999, 1000)}) {
    const auto r = run(s.cube, s.table, tilt(s, S, s.on_edge()));
    EXPECT_TRUE(r.certified) << S << ": " << (r.violation ? r.violation->message : "");
  }
}

TEST(Certify, TiltRejectedAtAQuarterTurnWhereTheSideFaceLands) {
  const Table_scene s;
  const auto r = run(s.cube, s.table, tilt(s, Rational(1), s.on_edge()));
  ASSERT_FALSE(r.certified);
  const Path_violation& v = *r.violation;
  EXPECT_EQ(v.kind, Violation_kind::wrong_end_cf);
  EXPECT_TRUE(v.instant);
  ASSERT_TRUE(v.where.is_rational());
  EXPECT_EQ(v.where.rational(), 1);
  EXPECT_EQ(v.found.cf, s.cf({{Pc_type::f_f, s.side_x1, s.top}}));
  // Claiming the f-f of the side face at the end certifies.
  EXPECT_TRUE(run(s.cube, s.table, tilt(s, Rational(1), s.on_edge(), s.cf({{Pc_type::f_f, s.side_x1, s.top}}))).certified);
}

TEST(Certify, TiltPastAQuarterTurnFindsTheLandingInsideTheSegment) {
  const Table_scene s;
  const auto r = run(s.cube, s.table, tilt(s, Rational(2), s.on_edge()));
  ASSERT_FALSE(r.certified);
  const Path_violation& v = *r.violation;
  EXPECT_EQ(v.kind, Violation_kind::new_contact);
  EXPECT_TRUE(v.instant);
  ASSERT_TRUE(v.where.is_rational());
  EXPECT_EQ(v.where.rational(), 1);
  ASSERT_EQ(v.gained.size(), 1u);
  EXPECT_EQ(v.gained[0], (Principal_contact{Pc_type::f_f, s.side_x1, s.top}));

  // Events: f-f at 0, e-f on (0, 1), f-f of the side at 1, then the cube rotates into the
  // table (beyond 90° the face x = 1 turns below z = 0): penetrating on (1, 2].
  const Contact_body A(s.cube), B(s.table);
  const auto ev = path_events(A, B, tilt(s, Rational(2), s.on_edge()));
  ASSERT_EQ(ev.size(), 4u);
  EXPECT_EQ(ev[0].state.cf, s.flat());
  EXPECT_TRUE(ev[0].instant);
  EXPECT_EQ(ev[1].state.cf, s.on_edge());
  EXPECT_FALSE(ev[1].instant);
  EXPECT_EQ(ev[2].state.cf, s.cf({{Pc_type::f_f, s.side_x1, s.top}}));
  EXPECT_TRUE(ev[2].instant);
  EXPECT_EQ(ev[3].state.status, Detect_status::penetrating);
  ASSERT_TRUE(ev[3].to.is_rational());
  EXPECT_EQ(ev[3].to.rational(), 2);
}

// The e-f pose of the tilt at σ = 1/2: q = (1, 0, 1/2, 0) ∼ (2, 0, 1, 0), |q|² = 5, and
// t = N(1/2)/(1 + 1/4) with N(σ) = (2σ², 0, 2σ): t = (2/5, 0, 4/5). The cube vertex (1,0,0)
// stays at the world point (1,0,0) (R·(1,0,0) = (3/5, 0, −4/5)).
Pose tilted() { return Pose(Quaternion(2, 0, 1, 0), Vec3(Rational(2, 5), 0, Rational(4, 5))); }

TEST(Certify, EdgeFaceToVertexFaceByRotatingAboutTheHorizontalThroughTheVertex) {
  // Rotation about +x through (1,0,0): world height z' = y sin φ + z cos φ relative to the
  // axis. Every cube point has y ≥ 0 and z ≥ 0 after the tilt, so z' > 0 for φ in (0, 90°)
  // except at the one point with y = z = 0: the vertex (1,0,0). v-f for σ in (0, 1).
  const Table_scene s;
  Contact_path p;
  p.start = tilted();
  p.start_cf = s.on_edge();
  p.segments.push_back(rotation_segment(p.start, Vec3(1, 0, 0), Vec3(1, 0, 0), Rational(1, 2), s.on_vertex()));
  const auto r = run(s.cube, s.table, p);
  EXPECT_TRUE(r.certified) << (r.violation ? r.violation->message : "");
  // At σ = 1 (φ = 90°) the cube face y = 0 lands: z' = y ≥ 0 with equality on that face.
  p.segments[0] = rotation_segment(p.start, Vec3(1, 0, 0), Vec3(1, 0, 0), Rational(1), s.on_vertex());
  const auto r1 = run(s.cube, s.table, p);
  ASSERT_FALSE(r1.certified);
  EXPECT_EQ(r1.violation->kind, Violation_kind::wrong_end_cf);
  EXPECT_EQ(r1.violation->found.cf, s.cf({{Pc_type::f_f, s.side_y0, s.top}}));
}

TEST(Certify, VertexFaceSlidesToVertexEdgeAtTheTableEdge) {
  // From the v-f pose (tilt at σ = 1/2, then the x-rotation at σ = 1/2), the vertex sits at
  // the world point (1,0,0) and every other cube point is above z = 0. Translating by
  // σ·(1,0,0) keeps v-f until the vertex reaches the table edge x = 5 at σ = 4: v-e there.
  const Table_scene s;
  Contact_path p;
  p.start = tilted();
  p.start_cf = s.on_edge();
  p.segments.push_back(rotation_segment(p.start, Vec3(1, 0, 0), Vec3(1, 0, 0), Rational(1, 2), s.on_vertex()));
  const Pose vf = traversal_end(p.start, p.segments[0]);
  ASSERT_EQ(vf.apply(Vec3(1, 0, 0)), Vec3(1, 0, 0));
  p.segments.push_back(translation_segment(vf, Vec3(1, 0, 0), Rational(4), s.on_vertex(),
                                           s.cf({{Pc_type::v_e, s.vertex_100, s.table_edge_x5}})));
  const auto r = run(s.cube, s.table, p);
  EXPECT_TRUE(r.certified) << (r.violation ? r.violation->message : "");
  // Claiming v-f at the end is wrong: the exact end is v-e.
  p.segments[1].end_cf.reset();
  const auto r2 = run(s.cube, s.table, p);
  ASSERT_FALSE(r2.certified);
  EXPECT_EQ(r2.violation->segment, 1u);
  EXPECT_EQ(r2.violation->kind, Violation_kind::wrong_end_cf);
}

// A translation t(σ) = (0, 0, z(σ)) of the cube (a = 0, N = t): the cube's bottom is at height
// z(σ); it touches the table exactly where z = 0 and penetrates where z < 0.
Contact_path vertical(std::vector<Rational> z, const Rational& S, const Contact_formation& claim) {
  Contact_path p;
  Path_segment seg;
  seg.length = S;
  seg.t = {std::vector<Rational>{0}, std::vector<Rational>{0}, z};
  seg.cf = claim;
  p.start = Pose(Quaternion(), Vec3(0, 0, z[0]));
  p.start_cf = {};
  p.segments.push_back(seg);
  return p;
}

TEST(Certify, NewContactMidSegment) {
  // z(σ) = 1 − 2σ: the bottom reaches the table at σ = 1/2 exactly.
  const Table_scene s;
  const auto r = run(s.cube, s.table, vertical({1, -2}, Rational(1), {}));
  ASSERT_FALSE(r.certified);
  EXPECT_EQ(r.violation->kind, Violation_kind::new_contact);
  EXPECT_TRUE(r.violation->instant);
  ASSERT_TRUE(r.violation->where.is_rational());
  EXPECT_EQ(r.violation->where.rational(), Rational(1, 2));
  EXPECT_EQ(r.violation->found.cf, s.flat());
}

TEST(Certify, GrazingTouchAtADoubleRoot) {
  // z(σ) = (σ − 1/2)² = 1/4 − σ + σ²: positive except at σ = 1/2 (a double root), where the
  // cube touches the table for one instant. Separated claimed on (0, 1): rejected there.
  const Table_scene s;
  const auto r = run(s.cube, s.table, vertical({Rational(1, 4), -1, 1}, Rational(1), {}));
  ASSERT_FALSE(r.certified);
  EXPECT_EQ(r.violation->kind, Violation_kind::new_contact);
  EXPECT_TRUE(r.violation->instant);
  ASSERT_TRUE(r.violation->where.is_rational());
  EXPECT_EQ(r.violation->where.rational(), Rational(1, 2));
  EXPECT_EQ(r.violation->found.cf, s.flat());
  // Before and after the instant the cube is separated: the events are separated, the
  // touch, separated again.
  const Contact_body A(s.cube), B(s.table);
  const auto ev = path_events(A, B, vertical({Rational(1, 4), -1, 1}, Rational(1), {}));
  ASSERT_EQ(ev.size(), 3u);
  EXPECT_EQ(ev[0].state.status, Detect_status::separated);
  EXPECT_TRUE(ev[1].instant);
  EXPECT_EQ(ev[1].state.cf, s.flat());
  EXPECT_EQ(ev[2].state.status, Detect_status::separated);
}

TEST(Certify, GrazingTouchAtAnIrrationalInstant) {
  // z(σ) = (σ² − 1/2)² = 1/4 − σ² + σ⁴ vanishes only at σ = 1/√2 ≈ 0.70711 in (0, 1): an
  // irrational instant, decided as a root of 2σ² − 1 with the signs of the rules taken there.
  const Table_scene s;
  const auto r = run(s.cube, s.table, vertical({Rational(1, 4), 0, -1, 0, 1}, Rational(1), {}));
  ASSERT_FALSE(r.certified);
  const Path_violation& v = *r.violation;
  EXPECT_EQ(v.kind, Violation_kind::new_contact);
  EXPECT_TRUE(v.instant);
  EXPECT_FALSE(v.where.is_rational());
  Real_root w = v.where;
  EXPECT_GT(compare(w, Rational(7071, 10000)), 0);
  EXPECT_LT(compare(w, Rational(7072, 10000)), 0);
  EXPECT_EQ(sign_at(Polynomial({Integer(-1), Integer(0), Integer(2)}), w), 0);  // 2σ² − 1 = 0
  EXPECT_EQ(v.found.cf, s.flat());
}

TEST(Certify, DipIntoPenetrationBetweenSeparatedSamples) {
  // z(σ) = (σ − 1/2)² − 1/100: z(0) = z(1) = 6/25 > 0 (both ends separated), z < 0 on
  // (2/5, 3/5). The first bad σ is the touch at 2/5, then penetration.
  const Table_scene s;
  const std::vector<Rational> z{Rational(1, 4) - Rational(1, 100), -1, 1};
  const auto r = run(s.cube, s.table, vertical(z, Rational(1), {}));
  ASSERT_FALSE(r.certified);
  EXPECT_EQ(r.violation->kind, Violation_kind::new_contact);
  ASSERT_TRUE(r.violation->where.is_rational());
  EXPECT_EQ(r.violation->where.rational(), Rational(2, 5));
  const Contact_body A(s.cube), B(s.table);
  const auto ev = path_events(A, B, vertical(z, Rational(1), {}));
  ASSERT_EQ(ev.size(), 5u);
  EXPECT_EQ(ev[2].state.status, Detect_status::penetrating);
  ASSERT_TRUE(ev[2].from.is_rational() && ev[2].to.is_rational());
  EXPECT_EQ(ev[2].from.rational(), Rational(2, 5));
  EXPECT_EQ(ev[2].to.rational(), Rational(3, 5));
}

TEST(Certify, DiscontinuousPathIsRejected) {
  // The segment's numerator starts at height 2, the start pose is at height 1.
  const Table_scene s;
  Contact_path p = vertical({2, 1}, Rational(1), {});
  p.start = Pose(Quaternion(), Vec3(0, 0, 1));
  const auto r = run(s.cube, s.table, p);
  ASSERT_FALSE(r.certified);
  EXPECT_EQ(r.violation->kind, Violation_kind::discontinuity);
  EXPECT_EQ(r.violation->segment, 0u);
}

TEST(Certify, WrongStartCf) {
  const Table_scene s;
  Contact_path p = tilt(s, Rational(1, 2), s.on_edge());
  p.start_cf = s.on_edge();  // the identity pose is f-f
  const auto r = run(s.cube, s.table, p);
  ASSERT_FALSE(r.certified);
  EXPECT_EQ(r.violation->kind, Violation_kind::wrong_start_cf);
}

TEST(Certify, SlidingOffTheTableLosesTheFaceContact) {
  // Translating the flat cube by σ·(1,0,0): its bottom [σ, σ+1] overlaps the table top
  // (x ≤ 5) in positive area for σ < 5; at σ = 5 only the bottom edge x = 5 of the cube lies
  // on the table edge (e-e-touch), and beyond it the cube is beside the table (separated).
  const Table_scene s;
  Contact_path p;
  p.start_cf = s.flat();
  p.segments.push_back(translation_segment(p.start, Vec3(1, 0, 0), Rational(6), s.flat()));
  const auto r = run(s.cube, s.table, p);
  ASSERT_FALSE(r.certified);
  EXPECT_EQ(r.violation->kind, Violation_kind::new_contact);
  ASSERT_TRUE(r.violation->where.is_rational());
  EXPECT_EQ(r.violation->where.rational(), 5);
  const int cube_edge = edge_between(s.cube, Vec3(0, 0, 0), Vec3(0, 1, 0));
  EXPECT_EQ(r.violation->found.cf, s.cf({{Pc_type::e_e_touch, cube_edge, s.table_edge_x5}}));
  EXPECT_EQ(r.violation->lost, std::vector<Principal_contact>{(Principal_contact{Pc_type::f_f, s.bottom, s.top})});
}

TEST(Certify, ReversedRelaxationIsAMakingContactMotion) {
  // The tilt up to σ = 1/2, reversed: from the e-f pose back down to f-f.
  const Table_scene s;
  const Contact_path up = tilt(s, Rational(1, 2), s.on_edge());
  const Contact_path down = reversed(up);
  EXPECT_EQ(down.start, tilted());
  EXPECT_EQ(down.start_cf, s.on_edge());
  ASSERT_EQ(down.segments.size(), 1u);
  EXPECT_TRUE(down.segments[0].reversed);
  EXPECT_EQ(down.segments[0].final_cf(), s.flat());
  EXPECT_EQ(traversal_end(down.start, down.segments[0]), Pose());
  const auto r = run(s.cube, s.table, down);
  EXPECT_TRUE(r.certified) << (r.violation ? r.violation->message : "");
  // Reversing twice gives the path back.
  const Contact_path again = reversed(down);
  EXPECT_EQ(again.start, up.start);
  EXPECT_FALSE(again.segments[0].reversed);
  EXPECT_TRUE(run(s.cube, s.table, again).certified);
}

TEST(Certify, ASwingWellClearOfTheTableHasNoCandidatePairs) {
  // The cube at t = (−1/2, −1/2, 1/2) (bottom face at z = 1/2, centred on the z axis) swung
  // about the line through p = (0, 0, 9/2) along y, tan(θ/2) = σ for σ ∈ [0, S]. Its points
  // farthest from that line are the bottom corners, at distance √(1/4 + 16) = √65/2 < 4.032,
  // so no point of A comes below z = 9/2 − √65/2 > 0.468 at any angle: A stays clear of
  // the table (top z = 0), and boxes that enclose the motion within 0.468 meet nothing of
  // B. Over the whole of [0, S] at once, Horner's enclosure of numerator over denominator
  // is loose enough to reach the table (S = 1: the quarter turn); per piece of [0, S] the
  // boxes are tight, so no element pair is a candidate and the segment is separated
  // without any pair test.
  const Table_scene s;
  const Contact_body A(s.cube), B(s.table);
  for (const Rational& S : {Rational(1, 4), Rational(1)}) {
    Contact_path p;
    p.start = Pose(Quaternion(), Vec3(Rational(-1, 2), Rational(-1, 2), Rational(1, 2)));
    p.start_cf = Contact_formation();
    p.segments.push_back(rotation_segment(p.start, Vec3(0, 0, Rational(9, 2)), Vec3(0, 1, 0), S, Contact_formation()));
    Certify_stats st;
    EXPECT_TRUE(certify(A, B, p, &st).certified) << "S = " << to_string(S);
    EXPECT_EQ(st.candidate_pairs, 0u) << "S = " << to_string(S);
    EXPECT_EQ(st.exact_pair_tests, 0u) << "S = " << to_string(S);
  }
}

TEST(Certify, PairsDominatedByAKeptContactAreSkippedAndKeptContactsNeedNoExactTest) {
  // The flat cube slid by (1/4, 0, 0) on the table: f-f(bottom, top) all along. The swept
  // boxes of A that reach the table's plane z = 0 are those of the bottom face, its 4 edges
  // and 4 vertices, the 4 side faces and the 4 vertical edges; of B's elements only the top
  // face is near (its edges and sides are at |x|, |y| = 5): 17 candidate pairs. The f-f pair
  // is decided touching on all of [0, S]; the 8 pairs of the bottom face's edges and
  // vertices with the top face are dominated by it (principal rule) and skipped; the side
  // faces and vertical edges are decided (not touching) as before. The f-f pair keeps every
  // corner of the bottom face in z = 0 exactly (its plane values are the zero polynomial) and
  // its interior point, in [0, 5/4] x [0, 1], strictly inside the convex top face [-5, 5]^2
  // on every piece: touching all along, proved by intervals; the side faces (normals
  // perpendicular to the top's) and the vertical edges (upper ends at z = 1) are decided by
  // the filter — no pair needs the exact polynomial test. (A translation by small integers
  // and quarters gives exact interval coefficients, so the pair filter alone could decide
  // the f-f pair here; the tilt below is the case that needs the proofs.)
  const Table_scene s;
  const Contact_body A(s.cube), B(s.table);
  Contact_path p{Pose(), s.flat(), {}};
  p.segments.push_back(translation_segment(p.start, Vec3(Rational(1, 4), 0, 0), Rational(1), s.flat()));
  Certify_stats st;
  EXPECT_TRUE(certify(A, B, p, &st).certified);
  EXPECT_EQ(st.candidate_pairs, 17u);
  EXPECT_EQ(st.dominated_pairs, 8u);
  EXPECT_EQ(st.exact_pair_tests, 0u);
  EXPECT_EQ(st.pairs_by_filter, 9u);
  EXPECT_EQ(st.pairs_exact, 0u);
  // Tilted up on its edge x = 1 instead, no contact is kept on (0, S) by a face: the f-f pair
  // breaks at σ = 0, so nothing it dominates is skipped — but the kept e-f(edge x = 1, top)
  // dominates the pairs of that edge's two vertices with the top face. That e-f is proved
  // kept (both ends in z = 0 exactly, its midpoint strictly inside the top face); every other
  // pair of the bottom face's elements with the top has a corner that lifts — a plane value
  // σ·q(σ) with q nonzero on [0, S] — so it touches nowhere in (0, S), without an exact test
  // either (the full timelines of 7428bed asked 6).
  Certify_stats st2;
  EXPECT_TRUE(certify(A, B, tilt(s, Rational(1, 2), s.on_edge()), &st2).certified);
  EXPECT_EQ(st2.dominated_pairs, 2u);
  EXPECT_EQ(st2.exact_pair_tests, 0u);
  EXPECT_EQ(st2.candidate_pairs, 17u);
  EXPECT_EQ(st2.pairs_by_filter, 9u);
  EXPECT_EQ(st2.pairs_exact, 6u);
}

TEST(Certify, PairsThroughAKeptPointContactAreDecidedByTheirIdentities) {
  // The cube stands on its vertex v0 = (0,0,0), placed at c = (1/3, 1/3, 0), on the corner c
  // of the table [-5,1/3]² × [-1,0] (a corner whose coordinates no double holds; the
  // certifier's integer frame does): rotated by q = (3,1,−1,1) (|q|² = 12), R e_x = (2,1,2)/3,
  // R e_y = (−2,2,1)/3, R e_z = (−1,−2,2)/3, so z' = (2x + y + 2z)/3 > 0 for every other
  // cube point and only v-v(v0, corner) touches. It turns about the vertical line through the
  // contact, tan(θ/2) = σ, σ ∈ [0, 1/4] (θ up to 28.07°): v0 stays at the corner and every
  // point keeps its height, so the CF is v-v all along. The pairs through the contact point
  // stay incident: v0 with the corner's faces and edges, the corner with the faces and edges
  // at v0 (a vertex at a corner of the face, at an end of the edge: never in the open
  // element); the cube's edges at v0 with the table's edges at the corner (lines through the
  // shared point: touching needs them parallel, never on this turn — the cube edges rise
  // 2/3, 1/3, 2/3 per unit length, the table's edges are horizontal or point down). None of
  // them needs an exact test (on turns about the generic axes the identity checks build, the
  // same pairs needed full timelines before the touch polynomials of incident points; this
  // scene's coefficients are simple enough for the interval filter as well, so it checks
  // the answer and the count, not the speed-up). What is left are two instants: the
  // edge along R e_z, whose horizontal part turns from 243.4° past 270° at θ = 26.57°, then
  // lies in the plane x = 1/3 of the table's side (its one end at the side's corner, the rest
  // above it), and at the same instant the cube's face z = 0 (outward normal −R e_z, its
  // horizontal part past 90°) holds the table's edge along −x in its plane: both "not
  // touching", each proved by one edge plane of a face, without the full exact test. At that
  // instant (R e_z)_x = (2 sin θ − cos θ)/3 = 0, tan θ = 1/2:
  //  * R e_z = (0, −√5/3, 2/3): the cube's edge runs from c in the side's plane up and
  //    along −y; the side (z <= 0) has its top edge on z = 0, and the plane through that
  //    edge perpendicular to the side (z = 0) has the edge's far end (z = 2/3) outside and
  //    its near end, c, exactly on it;
  //  * R e_x = (1/√5, 4/(3√5), 2/3), R e_y = (−2/√5, 2/(3√5), 1/3), and −x = α R e_x + β R e_y
  //    with α = −1/√5 < 0, β = 2/√5: the table's edge leaves c behind the cube face's edge
  //    along R e_y (whose inner side is +R e_x), the far end outside that edge's plane, c on it.
  // Each end at c is exactly on the plane. Here the scene's integers are small, so the
  // filter computes that sign as an exact zero and decides both instants: no exact pair test.
  const Rational third(1, 3);
  const Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube"), table = make(box(-5, -5, -1, third, third, 0), "table");
  const Contact_body A(cube), B(table);
  const Vec3 c(third, third, 0);
  const Pose stand(Quaternion(3, 1, -1, 1), c);
  const Contact_formation vv({{Pc_type::v_v, vertex_at(cube, Vec3(0, 0, 0)), vertex_at(table, c)}});
  ASSERT_EQ(detect(A, B, stand).cf, vv);
  Contact_path p{stand, vv, {}};
  p.segments.push_back(rotation_segment(stand, c, Vec3(0, 0, 1), Rational(1, 4), vv, vv));
  Certify_stats st;
  const Certify_result r = certify(A, B, p, &st);
  EXPECT_TRUE(r.certified) << (r.violation ? r.violation->message : "");
  EXPECT_EQ(st.exact_pair_tests, 0u);
  // Moved by a rigid motion of 30-bit quaternion components and large denominators, the
  // polynomials' coefficients exceed what a double holds: the filter no longer sees the zero
  // at c, and the two instants take one exact sign each.
  const Pose g(Quaternion(982451653, 32452843, -15485863, 7), Vec3(Rational(1, 1000003), Rational(-7, 999983), third));
  const Contact_body Bg(make(ct::moved(box(-5, -5, -1, third, third, 0), g), "table"));
  Certify_stats sg;
  const Certify_result rg = certify(A, Bg, moved(p, g), &sg);
  EXPECT_TRUE(rg.certified) << (rg.violation ? rg.violation->message : "");
  EXPECT_EQ(sg.exact_pair_tests, 0u);
  EXPECT_EQ(sg.separating_sign_tests, 2u);
  // A touch through the contact point is not dismissed. Turn instead about the horizontal
  // line through c along a = (2, −1, 0) (tan(θ/2) = σ|a| = σ√5): the cube edge E along
  // R e_z = (−1, −2, 2)/3 is perpendicular to a and descends (a × R e_z has z = −5/3). A
  // cube point α R e_x + β R e_y + γ R e_z at height z0 = (2α + β + 2γ)/3 with h = its
  // horizontal part along (−1, −2)/√5, h = (−4α − 2β + 5γ)/(3√5), reaches z = 0 at
  // tan θ = z0/h, and z0/h − 2/√5 = (18α + 9β)/(3√5·√5 h) >= 0: E first, all of it at once, at
  // tan θ* = 2/√5, i.e. tan(θ*/2) = (3 − √5)/2, σ* = (3√5 − 5)/10 ≈ 0.1708, the root of
  // 5σ² + 5σ − 1 in (0, 1/4). E then runs from c along (−1, −2)/√5, strictly inside the
  // top face's corner: e-f(E, top), which bounds v-v. E's end at c lies exactly on both of
  // the corner's edge planes and its far end strictly inside them, so no edge plane
  // separates, and the in-plane test finds the open edge in the open face.
  const int edge_z = edge_between(cube, Vec3(0, 0, 0), Vec3(0, 0, 1));
  const Contact_formation e_on_top({{Pc_type::e_f, edge_z, face_with(table, Vec3(0, 0, 1), 0)}});
  Contact_path tip{stand, vv, {}};
  tip.segments.push_back(rotation_segment(stand, c, Vec3(2, -1, 0), Rational(1, 4), vv, vv));
  expect_new_contact_at_root(A, B, Bg, g, tip, Polynomial({Integer(-1), Integer(5), Integer(5)}), Rational(17, 100),
                             Rational(18, 100), e_on_top);
}

TEST(Certify, ATiltOverTheRimLandsAgainstTheSide) {
  // The cube flat on the table with t = (13/3, −2/3, 0): x ∈ [13/3, 16/3], over the rim
  // x = 5 by 1/3 (f-f(bottom, top); the rim edge crosses the bottom face, dominated). It
  // turns about the rim line (x = 5, z = 0, along +y), tan(θ/2) = σ, σ ∈ [0, 1] (θ up to
  // 90°). Relative to the rim a cube point (dx, dz) goes to (dx cos θ + dz sin θ,
  // −dx sin θ + dz cos θ): the bottom face (dz = 0, dx ∈ [−2/3, 1/3]) keeps its points with
  // dx = 0 on the rim and turns about it — f-e(bottom, rim) on (0, 1) — and at θ = 90° lies
  // in the side's plane x = 5 with z ∈ [−1/3, 2/3]: f-f(bottom, side x = 5), the rim on it
  // dominated. Two pairs are decided only because a corner of one element stays certainly off
  // the other's face plane on all of [0, 1] while another corner is exactly in it at an end
  // (every other test of the filter meets that zero):
  //  * the cube's face x = 1 (dx = 1/3) against the side: the corners dz = 1 are at
  //    x − 5 = (1/3) cos θ + sin θ >= 1/3, the corners dz = 0 at (1/3) cos θ, zero at θ = 90°;
  //  * the cube's face x = 0 (dx = −2/3) against the top: the corners dz = 1 are at
  //    z = (2/3) sin θ + cos θ >= 2/3, the corners dz = 0 at (2/3) sin θ, zero at θ = 0.
  // Turned on to σ = 2 (θ up to 126.87°), the cube goes on into the table: the claim f-e on
  // (0, 2) fails at the instant σ = 1 where the face lands. The same answers under rigid
  // motions of the scene, where no such zero is exact in the intervals.
  const Table_scene s;
  const Contact_body A(s.cube), B(s.table);
  const int side_x5 = face_with(s.table, Vec3(1, 0, 0), 5);
  const Contact_formation over({{Pc_type::f_e, s.bottom, s.table_edge_x5}});
  const Contact_formation against({{Pc_type::f_f, s.bottom, side_x5}});
  auto turn = [&](const Rational& S) {
    Contact_path p{Pose(Quaternion(), Vec3(Rational(13, 3), Rational(-2, 3), 0)), s.flat(), {}};
    p.segments.push_back(rotation_segment(p.start, Vec3(5, 0, 0), Vec3(0, 1, 0), S, over, against));
    return p;
  };
  Certify_stats st;
  const Certify_result r = certify(A, B, turn(Rational(1)), &st);
  EXPECT_TRUE(r.certified) << (r.violation ? r.violation->message : "");
  EXPECT_EQ(st.pairs_by_filter + st.pairs_exact + st.dominated_pairs, st.candidate_pairs);
  const Certify_result past = certify(A, B, turn(Rational(2)));
  ASSERT_FALSE(past.certified);
  EXPECT_EQ(past.violation->kind, Violation_kind::new_contact);
  EXPECT_TRUE(past.violation->instant);
  Real_root w = past.violation->where;
  EXPECT_EQ(compare(w, Rational(1)), 0);
  EXPECT_EQ(past.violation->found.cf, against);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 3; ++trial) {
    const Pose g = ct::random_motion(rng);
    const Contact_body Bg(make(ct::moved(box(-5, -5, -1, 5, 5, 0), g), "table"));
    EXPECT_TRUE(certify(A, Bg, moved(turn(Rational(1)), g)).certified) << to_string(g);
    const Certify_result pg = certify(A, Bg, moved(turn(Rational(2)), g));
    ASSERT_FALSE(pg.certified) << to_string(g);
    Real_root wg = pg.violation->where;
    EXPECT_EQ(compare(wg, Rational(1)), 0) << to_string(g);
    EXPECT_EQ(pg.violation->found.cf, against) << to_string(g);
  }
}

TEST(Certify, ElementsInTheFacePlaneOutsideANonConvexFaceNeedNoExactTest) {
  // The unit cube drops through the notch of the L-prism (ct::l_prism: the L (−1,−1), (3,−1),
  // (3,0), (0,0), (0,3), (−1,3) extruded over z ∈ [−1, 2]; the notch x, y > 0 is empty at every
  // height): footprint [1,2]², bottom at z = 5/2 − 2σ, σ ∈ [0, 1]. Nothing ever touches (the
  // footprint is 1 from the notch's walls x = 0 and y = 0), so the claim "separated" holds.
  // The L's top face z = 2 is not convex; its plane holds the cube's bottom at σ = 1/4 and its
  // top at σ = 3/4: at each instant 4 vertices, 4 edges and 1 face lie in that plane, 18 pair
  // tests whose plane value is exactly zero — a sign the filter's full test cannot certify
  // once the coefficients outgrow doubles (and no edge plane of a convex face separates). A
  // vertex's touch polynomial is its own plane value, and an edge's two ends have plane
  // values equal up to a constant (the edge is parallel to the plane): at their roots the
  // element lies in the plane by construction, and only its place in the L's loop is asked —
  // outside, 1 from the boundary, which the filter decides. The two faces take the exact
  // test: 2. (In the scene as given, with small integers, the filter may see some of those
  // zeros exactly: at most 2 there.)
  const Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube");
  Contact_path p;
  p.start = Pose(Quaternion(), Vec3(1, 1, Rational(5, 2)));
  Path_segment seg;
  seg.length = 1;
  seg.t = {std::vector<Rational>{1}, std::vector<Rational>{1}, std::vector<Rational>{Rational(5, 2), -2}};
  p.segments.push_back(seg);
  const Contact_body A(cube), B(make(ct::l_prism(), "L"));
  Certify_stats st;
  const Certify_result r = certify(A, B, p, &st);
  EXPECT_TRUE(r.certified) << (r.violation ? r.violation->message : "");
  EXPECT_LE(st.exact_pair_tests, 2u);
  const Pose g(Quaternion(982451653, 32452843, -15485863, 7), Vec3(Rational(1, 1000003), Rational(-7, 999983), Rational(1, 3)));
  const Contact_body Bg(make(ct::moved(ct::l_prism(), g), "L"));
  Certify_stats sg;
  const Certify_result rg = certify(A, Bg, moved(p, g), &sg);
  EXPECT_TRUE(rg.certified) << (rg.violation ? rg.violation->message : "");
  EXPECT_EQ(sg.exact_pair_tests, 2u);
  // Inside the face, the same test says touching: the cube turned by q = (3, 1, −1, 1) (its
  // vertex v0 = 0 lowest: z' = (2x + y + 2z)/3 > 0 elsewhere on it) drops with v0 at
  // (−1/2, 3/2, 5/2 − σ), over the L's arm x ∈ (−1, 0). v0 reaches the top face at σ = 1/2,
  // strictly inside it, first of all the cube: "separated" fails there, by a new v-f(v0, top)
  // at that instant, in the scene as given and moved alike.
  Contact_path drop;
  drop.start = Pose(Quaternion(3, 1, -1, 1), Vec3(Rational(-1, 2), Rational(3, 2), Rational(5, 2)));
  Path_segment down;
  down.length = 1;
  down.t = {std::vector<Rational>{Rational(-1, 2)}, std::vector<Rational>{Rational(3, 2)},
            std::vector<Rational>{Rational(5, 2), -1}};
  drop.segments.push_back(down);
  const Polyhedron lp = make(ct::l_prism(), "L");
  const Contact_formation landed({{Pc_type::v_f, vertex_at(cube, Vec3(0, 0, 0)), face_with(lp, Vec3(0, 0, 1), 2)}});
  for (const bool move : {false, true}) {
    const Certify_result d = move ? certify(A, Bg, moved(drop, g)) : certify(A, B, drop);
    ASSERT_FALSE(d.certified) << move;
    EXPECT_EQ(d.violation->kind, Violation_kind::new_contact) << move;
    EXPECT_TRUE(d.violation->instant) << move;
    ASSERT_TRUE(d.violation->where.is_rational()) << move;
    EXPECT_EQ(d.violation->where.rational(), Rational(1, 2)) << move;
    EXPECT_EQ(d.violation->found.cf, landed) << move;
  }
  // At an irrational instant, where the state comes from the pairs' statuses (an instant at
  // a rational σ is decided by detect): the cube from [1,2] × [−1/2,1/2] × [5/2,7/2] turns
  // about the line y = 1, z = 3 along +x, tan(θ/2) = σ. A point at (dy, dz) from the axis
  // goes to height 3 + dy sin θ + dz cos θ; the cube has dy ∈ [−3/2, −1/2], dz ∈ [−1/2, 1/2],
  // so its lowest line is the bottom edge E at y = −1/2 (dy = −3/2, dz = −1/2), which
  // reaches z = 2 when 3 sin θ + cos θ = 2: 3σ² − 6σ + 1 = 0, σ* = 1 − √6/3 ≈ 0.1835, at
  // y = 1 − (3/2) cos θ + (1/2) sin θ ≈ −0.224, strictly inside the L's arm (−1 < y < 0,
  // x ∈ [1, 2] ⊂ (−1, 3)). So "separated" fails first there, by e-f(E, top) (E's ends touch
  // too, as v-f, dropped by the principal rule): the edge's and its ends' statuses at σ* come
  // from their place in the L's loop, the plane condition holding by construction.
  const int bottom_y = edge_between(cube, Vec3(0, 0, 0), Vec3(1, 0, 0));
  const Pose hang(Quaternion(), Vec3(1, Rational(-1, 2), Rational(5, 2)));
  Contact_path turn{hang, {}, {}};
  turn.segments.push_back(rotation_segment(hang, Vec3(0, 1, 3), Vec3(1, 0, 0), Rational(1, 2), {}));
  const Contact_formation edge_landed({{Pc_type::e_f, bottom_y, face_with(lp, Vec3(0, 0, 1), 2)}});
  expect_new_contact_at_root(A, B, Bg, g, turn, Polynomial({Integer(1), Integer(-6), Integer(3)}), Rational(18, 100),
                             Rational(19, 100), edge_landed);
}

// A compound turn (path.hpp): q(σ) = (1, σ e_z) ⊗ (1, −σ e_y), t = 0. The inner turn about
// −y through the origin lifts the flat cube about its bottom edge x = 0 (from (0,0,0) to
// (0,1,0), fixed by it): R_y(−ψ)(1,0,0) = (cos ψ, 0, sin ψ), tan(ψ/2) = σ; the outer turn
// about +z keeps every height, so the edge stays on the table top (it turns about the
// vertical through the origin, tan(φ/2) = σ, well inside [−5, 5]²) and the rest of the cube
// stays above it while ψ < 90°: e-f on (0, 1). At σ = 1 (ψ = 90°) the face x = 0 lands:
// R_y(−90°)(−1, 0, 0) = (0, 0, −1), f-f. q(1/2) = (1, 0, 0, 1/2) ⊗ (1, 0, −1/2, 0) =
// (1, 1/4, −1/2, 1/2) ∝ (4, 1, −2, 2); q(1) = (1, 0, 0, 1) ⊗ (1, 0, −1, 0) = (1, 1, −1, 1).
// Past σ = 1 the face turns below the table top.
TEST(Certify, ACompoundTurnKeepsAnEdgeOnTheTableWhileTheCubeTurnsAboutTheNormal) {
  const Table_scene s;
  const int edge_x0 = edge_between(s.cube, Vec3(0, 0, 0), Vec3(0, 1, 0));
  const int side_x0 = face_with(s.cube, Vec3(-1, 0, 0), 0);
  const Contact_formation on_edge = s.cf({{Pc_type::e_f, edge_x0, s.top}});
  const Contact_formation landed = s.cf({{Pc_type::f_f, side_x0, s.top}});
  auto compound = [&](const Rational& S, const Contact_formation& claim, std::optional<Contact_formation> end) {
    Contact_path p;
    p.start = Pose();
    p.start_cf = s.flat();
    Path_segment seg;
    seg.axis = Vec3(0, 0, 1);
    seg.inner_axis = Vec3(0, -1, 0);
    seg.length = S;
    seg.t = {std::vector<Rational>{0}, std::vector<Rational>{0}, std::vector<Rational>{0}};
    seg.cf = claim;
    seg.end_cf = std::move(end);
    p.segments.push_back(std::move(seg));
    return p;
  };
  const Contact_path half = compound(Rational(1, 2), on_edge, std::nullopt);
  EXPECT_EQ(traversal_end(half.start, half.segments[0]), Pose(Quaternion(4, 1, -2, 2), Vec3()));
  const auto r = run(s.cube, s.table, half);
  EXPECT_TRUE(r.certified) << (r.violation ? r.violation->message : "");
  const Contact_path land = compound(Rational(1), on_edge, landed);
  EXPECT_EQ(traversal_end(land.start, land.segments[0]), Pose(Quaternion(1, 1, -1, 1), Vec3()));
  const auto l = run(s.cube, s.table, land);
  EXPECT_TRUE(l.certified) << (l.violation ? l.violation->message : "");
  // Reversed: the making-contact motion back to the flat cube, exact.
  const Contact_path back = reversed(land);
  EXPECT_EQ(traversal_end(back.start, back.segments[0]), Pose());
  EXPECT_TRUE(run(s.cube, s.table, back).certified);
  // Past the landing: the first violation is at σ = 1 exactly.
  const auto past = run(s.cube, s.table, compound(Rational(3, 2), on_edge, std::nullopt));
  ASSERT_FALSE(past.certified);
  ASSERT_TRUE(past.violation->where.is_rational());
  EXPECT_EQ(past.violation->where.rational(), Rational(1)) << past.violation->message;
  // Under rational rigid motions of the whole scene: the same answers (moved() turns both axes).
  std::mt19937 rng(11);
  const Contact_body A(s.cube);
  for (int trial = 0; trial < 2; ++trial) {
    const Pose g = ct::random_motion(rng);
    const Contact_body Bg(make(ct::moved(box(-5, -5, -1, 5, 5, 0), g), "table"));
    EXPECT_TRUE(certify(A, Bg, moved(half, g)).certified) << to_string(g);
    EXPECT_TRUE(certify(A, Bg, moved(land, g)).certified) << to_string(g);
    const auto mp = certify(A, Bg, moved(compound(Rational(3, 2), on_edge, std::nullopt), g));
    ASSERT_FALSE(mp.certified);
    Real_root w = mp.violation->where;
    EXPECT_EQ(compare(w, Rational(1)), 0);
    EXPECT_EQ(segment_start_poses(moved(land, g)).back(), g.compose(segment_start_poses(land).back()));
  }
}

// A translation denominator (path.hpp): t(σ) = N(σ)/E(σ). The cube lowered onto the table
// along z(σ) = (1 − σ)/(1 + σ) — N_z = 1 − σ, E = 1 + σ — is above the table (z > 0) on
// [0, 1), lands flat at σ = 1 (z = 0: f-f) and would sink below it after: on [0, 2] the
// first violation is the new contact at σ = 1 exactly; on [0, 1] with the landing claimed
// at the end it certifies, and so does its reverse (the lift). The same tilt as
// TiltAboutABottomEdgeCertifiesBelowAQuarterTurn written with its numerators and a
// denominator both multiplied by E = 1 + σ + σ² (positive everywhere) is the same curve:
// the same verdicts, past the quarter turn the violation at the same σ. Under rational rigid
// motions of the scene (moved() multiplies the shift by D·E), the same answers.
TEST(Certify, ATranslationDenominatorIsTheSameCurveExactly) {
  const Table_scene s;
  auto lowered = [&](const Rational& S, std::optional<Contact_formation> end) {
    Contact_path p = vertical({1, -1}, S, {});
    p.segments[0].t_den = {1, 1};
    p.segments[0].end_cf = std::move(end);
    return p;
  };
  EXPECT_EQ(curve_from(Pose(Quaternion(), Vec3(0, 0, 1)), lowered(2, std::nullopt).segments[0]).at(Rational(1, 2)),
            Pose(Quaternion(), Vec3(0, 0, Rational(1, 3))));
  const auto past = run(s.cube, s.table, lowered(2, std::nullopt));
  ASSERT_FALSE(past.certified);
  EXPECT_EQ(past.violation->kind, Violation_kind::new_contact) << past.violation->message;
  ASSERT_TRUE(past.violation->where.is_rational());
  EXPECT_EQ(past.violation->where.rational(), Rational(1));
  const Contact_path land = lowered(1, s.flat());
  EXPECT_TRUE(run(s.cube, s.table, land).certified);
  EXPECT_TRUE(run(s.cube, s.table, reversed(land)).certified);
  // The tilt with a redundant factor E.
  auto with_factor = [](Contact_path p) {
    const std::vector<Rational> E{1, 1, 1};
    for (auto& seg : p.segments) {
      for (auto& n : seg.t) {
        std::vector<Rational> m(n.size() + 2, Rational(0));
        for (std::size_t i = 0; i < n.size(); ++i)
          for (std::size_t j = 0; j < 3; ++j) m[i + j] += n[i] * E[j];
        n = m;
      }
      seg.t_den = E;
    }
    return p;
  };
  for (const Rational& S : {Rational(1, 2), Rational(2)}) {
    const Contact_path plain = tilt(s, S, s.on_edge()), factored = with_factor(plain);
    EXPECT_EQ(segment_start_poses(plain), segment_start_poses(factored));
    const auto a = run(s.cube, s.table, plain), b = run(s.cube, s.table, factored);
    EXPECT_EQ(a.certified, b.certified) << S;
    if (!a.certified && !b.certified) {
      Real_root wa = a.violation->where, wb = b.violation->where;
      EXPECT_EQ(compare(wa, wb), 0);
      EXPECT_EQ(a.violation->kind, b.violation->kind);
    }
  }
  std::mt19937 rng(3);
  const Contact_body A(s.cube);
  for (int trial = 0; trial < 2; ++trial) {
    const Pose g = ct::random_motion(rng);
    const Contact_body Bg(make(ct::moved(box(-5, -5, -1, 5, 5, 0), g), "table"));
    EXPECT_TRUE(certify(A, Bg, moved(land, g)).certified) << to_string(g);
    const auto mp = certify(A, Bg, moved(lowered(2, std::nullopt), g));
    ASSERT_FALSE(mp.certified);
    Real_root w = mp.violation->where;
    EXPECT_EQ(compare(w, Rational(1)), 0);
    EXPECT_EQ(segment_start_poses(moved(land, g)).back(), g.compose(segment_start_poses(land).back()));
  }
  // A denominator with a root in [0, S] is refused: E = 1 − σ on [0, 2].
  Contact_path bad = lowered(2, std::nullopt);
  bad.segments[0].t_den = {1, -1};
  EXPECT_THROW(certify(A, Contact_body(s.table), bad), Input_error);
}

TEST(Certify, ScenesUnderRandomRigidMotionsGiveTheSameAnswers) {
  // Moving the whole scene by a rational rigid motion g (B's points by g, every pose p by
  // g ∘ p) changes no incidence: the verdict, the violation kind and σ are the same.
  const Table_scene s;
  const std::vector<Contact_path> paths{tilt(s, Rational(1, 2), s.on_edge()), tilt(s, Rational(2), s.on_edge()),
                                        vertical({Rational(1, 4), -1, 1}, Rational(1), {}),
                                        vertical({Rational(1, 4), 0, -1, 0, 1}, Rational(1), {}),
                                        reversed(tilt(s, Rational(1, 2), s.on_edge()))};
  std::mt19937 rng(7);
  const Contact_body A(s.cube), B(s.table);
  std::vector<Certify_result> base;
  for (const auto& p : paths) base.push_back(certify(A, B, p));
  for (int trial = 0; trial < 3; ++trial) {
    const Pose g = ct::random_motion(rng);
    const Contact_body Bg(make(ct::moved(box(-5, -5, -1, 5, 5, 0), g), "table"));
    for (std::size_t i = 0; i < paths.size(); ++i) {
      const Certify_result r = certify(A, Bg, moved(paths[i], g));
      ASSERT_EQ(r.certified, base[i].certified) << "path " << i << " motion " << to_string(g);
      if (!r.certified) {
        EXPECT_EQ(r.violation->kind, base[i].violation->kind);
        Real_root w = r.violation->where, w0 = base[i].violation->where;
        EXPECT_EQ(compare(w, w0), 0);
        EXPECT_EQ(r.violation->found, base[i].violation->found);
      }
    }
  }
}

}  // namespace
}  // namespace cstate::test
