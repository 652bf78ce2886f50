// Neighbouring relaxation and CF-compliant connection (relax.hpp) on scenes whose answers
// are derived by hand. Every path a test receives is certified again here.
#include "cstate/contact/relax.hpp"

#include "constraint_scenes.hpp"
#include "cstate/contact/certify.hpp"
#include "cstate/contact/constraints.hpp"
#include "cstate/contact/neighbours.hpp"

#include <gtest/gtest.h>

#include <random>

namespace cstate::test {
namespace {

using ct::edge_between;
using ct::face_with;
using ct::vertex_at;

// Checks a found relaxation: the path certifies, starts at `from`, ends in `target`.
void expect_found(const Contact_body& A, const Contact_body& B, const Pose& from, const Contact_formation& target,
                  const Relax_result& r) {
  ASSERT_EQ(r.status, Relax_status::found) << to_string(target) << ": " << r.reason;
  EXPECT_EQ(r.path.start, from);
  EXPECT_EQ(r.reached_cf, target);
  EXPECT_EQ(segment_start_poses(r.path).back(), r.reached);
  const Detect_result d = detect(A, B, r.reached);
  if (target.empty()) EXPECT_EQ(d.status, Detect_status::separated);
  else EXPECT_EQ(d.cf, target);
  const Certify_result c = certify(A, B, r.path);
  EXPECT_TRUE(c.certified) << (c.violation ? c.violation->message : "");
  ASSERT_FALSE(r.path.segments.empty());
  EXPECT_EQ(r.path.segments.back().final_cf(), target);
}

// The unit cube flat in the middle of the table [−5,5]² × [−1,0]: CF f-f(bottom, top). Its
// LCN CFs (16 + none): e-f of each of the 4 bottom edges and v-f of each of the 4 bottom
// vertices (reachable by tilting from the pose itself); f-e of the bottom face with each of
// the 4 table top edges and f-v with each of the 4 table top corners (the table's edges and
// corners are 4.5 or more away from the cube: only after sliding to them — a
// reconfiguration within f-f — can the cube tip over an edge or a corner); none (lift).
TEST(Relax, EveryLcnOfACubeFlatInTheMiddleOfATable) {
  const Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube"), table = make(box(-5, -5, -1, 5, 5, 0), "table");
  const Contact_body A(cube), B(table);
  const Pose flat;
  const Contact_formation cf({{Pc_type::f_f, face_with(cube, Vec3(0, 0, -1), 0), face_with(table, Vec3(0, 0, 1), 0)}});
  ASSERT_EQ(detect(A, B, flat).cf, cf);
  auto lcns = lcn_cfs(cube, table, cf);
  lcns.push_back(Contact_formation());
  ASSERT_EQ(lcns.size(), 17u);
  int reconfigured = 0;
  for (const auto& target : lcns) {
    const Relax_result r = relax(A, B, flat, target);
    expect_found(A, B, flat, target, r);
    const Pc_type t = target.empty() ? Pc_type::v_f : target.pcs()[0].type;
    const bool needs_slide = !target.empty() && (t == Pc_type::f_e || t == Pc_type::f_v);
    EXPECT_EQ(r.reconfigured, needs_slide) << to_string(target);
    if (needs_slide) {
      ++reconfigured;
      // Reconfiguration segments keep f-f throughout.
      for (std::size_t k = 0; k + 1 < r.path.segments.size(); ++k) EXPECT_EQ(r.path.segments[k].cf, cf);
    }
  }
  EXPECT_EQ(reconfigured, 8);
}

// Tilting: from e-f (the cube on its bottom edge x = 1 at tan(θ/2) = 1/2, pose q = (2,0,1,0),
// t = (2/5,0,4/5)) to v-f of the vertex (1,0,0), by rotating about the horizontal line
// through the vertex (certify tests derive why that keeps v-f).
TEST(Relax, EdgeFaceToVertexFace) {
  const Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube"), table = make(box(-5, -5, -1, 5, 5, 0), "table");
  const Contact_body A(cube), B(table);
  const Pose tilted(Quaternion(2, 0, 1, 0), Vec3(Rational(2, 5), 0, Rational(4, 5)));
  const int top = face_with(table, Vec3(0, 0, 1), 0);
  ASSERT_EQ(detect(A, B, tilted).cf,
            Contact_formation({{Pc_type::e_f, edge_between(cube, Vec3(1, 0, 0), Vec3(1, 1, 0)), top}}));
  for (const Vec3& v : {Vec3(1, 0, 0), Vec3(1, 1, 0)}) {
    const Contact_formation target({{Pc_type::v_f, vertex_at(cube, v), top}});
    const auto r = relax(A, B, tilted, target);
    expect_found(A, B, tilted, target, r);
    EXPECT_FALSE(r.reconfigured);
  }
}

// Sliding: the cube on its vertex (1,0,0) (tilted up from flat) reaches v-e with the table
// edge x = 5 by sliding the vertex across the table: one segment in v-f on (0, S) that
// ends with the vertex on the edge (v-e at S) — the boundary of v-f's region.
TEST(Relax, VertexFaceToVertexEdgeNeedsASlide) {
  const Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube"), table = make(box(-5, -5, -1, 5, 5, 0), "table");
  const Contact_body A(cube), B(table);
  const Pose flat;
  const int top = face_with(table, Vec3(0, 0, 1), 0);
  const Contact_formation vf({{Pc_type::v_f, vertex_at(cube, Vec3(1, 0, 0)), top}});
  const auto up = relax(A, B, flat, vf);
  ASSERT_EQ(up.status, Relax_status::found);
  const Contact_formation ve({{Pc_type::v_e, vertex_at(cube, Vec3(1, 0, 0)), edge_between(table, Vec3(5, -5, 0), Vec3(5, 5, 0))}});
  ASSERT_TRUE(is_lcn_cf(cube, table, ve, vf));
  const auto r = relax(A, B, up.reached, ve);
  expect_found(A, B, up.reached, ve, r);
  ASSERT_EQ(r.path.segments.size(), 1u);
  EXPECT_EQ(r.path.segments[0].cf, vf);
  EXPECT_EQ(r.path.segments[0].final_cf(), ve);
}

// A cube edge lying along a table edge, the cube hanging off the table's side: q = (2, 1, −1,
// −2) (|q|² = 10) maps the cube's edge (0,1,0)–(1,1,0) onto x = −5, z = 0, y from −2/3 to
// −5/3, inside the table's edge (−5, ±5, 0): e-e-touch. In the cross-section (x, z) about
// that line the table fills the directions from (0, −1) to (1, 0) (its side and top faces),
// and the cube, whose faces there have the world normals (3/5, 0, 4/5) and (4/5, 0, −3/5),
// the directions from (−4, 3) through (−1, 0) to (−3, −4). A turn about a line through one
// end of the cube's edge, across the edge, that swings the other end towards (−1, 0)
// moves the cube's wedge into the gap between the two: each end alone stays on the table
// edge (v-e), found from the pose itself. The table edge's ends (−5, ±5, 0) are not on the
// cube's edge: e-v with either needs a slide along the edge first (reconfigured), then
// the same turn about the table's vertex. (The search's witnesses for e-e-touch are the
// overlap's ends that must leave; a witness at the kept end had rate zero on every motion
// and made every one of these four not found.)
TEST(Relax, AnEdgeAlongATableEdgeTiltsOffAboutEitherEnd) {
  const Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube"), table = make(box(-5, -5, -1, 5, 5, 0), "table");
  const Contact_body A(cube), B(table);
  const Pose hanging(Quaternion(2, 1, -1, -2), Vec3(Rational(-28, 5), Rational(-2, 3), Rational(-4, 5)));
  const int ec = edge_between(cube, Vec3(0, 1, 0), Vec3(1, 1, 0));
  const int et = edge_between(table, Vec3(-5, -5, 0), Vec3(-5, 5, 0));
  ASSERT_EQ(hanging.apply(Vec3(0, 1, 0)), Vec3(-5, Rational(-2, 3), 0));
  ASSERT_EQ(hanging.apply(Vec3(1, 1, 0)), Vec3(-5, Rational(-5, 3), 0));
  const Contact_formation touch({{Pc_type::e_e_touch, ec, et}});
  ASSERT_EQ(detect(A, B, hanging).cf, touch);
  for (const Vec3& v : {Vec3(0, 1, 0), Vec3(1, 1, 0)}) {
    const Contact_formation target({{Pc_type::v_e, vertex_at(cube, v), et}});
    ASSERT_TRUE(is_lcn_cf(cube, table, target, touch));
    const auto r = relax(A, B, hanging, target);
    expect_found(A, B, hanging, target, r);
    EXPECT_FALSE(r.reconfigured) << to_string(target);
  }
  for (const Vec3& v : {Vec3(-5, -5, 0), Vec3(-5, 5, 0)}) {
    const Contact_formation target({{Pc_type::e_v, ec, vertex_at(table, v)}});
    ASSERT_TRUE(is_lcn_cf(cube, table, target, touch));
    const auto r = relax(A, B, hanging, target);
    expect_found(A, B, hanging, target, r);
    EXPECT_TRUE(r.reconfigured) << to_string(target);
  }
}

// The cube on its edge x = 0, z = 0 (y from 0 to 1) on the table top, tilted by q = (2, 0,
// −1, 0): e-f. Its LCN e-v with a table corner c starts, by continuity, at a pose where the
// edge lies on the top through c with part of it over the top's interior (e-f just before).
// A line in the top's plane through a corner that runs along y runs along a table edge, so
// the edge must first turn about the table's normal; the four corners are all reached
// (reconfigured), whatever the sense each needs. (The turns' budget once ran out before
// the last sense was tried: two of the four were not found.)
TEST(Relax, AnEdgeOnATableReachesEachCornerAfterATurn) {
  const Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube"), table = make(box(-5, -5, -1, 5, 5, 0), "table");
  const Contact_body A(cube), B(table);
  const Pose tilted(Quaternion(2, 0, -1, 0), Vec3());
  const int ec = edge_between(cube, Vec3(0, 0, 0), Vec3(0, 1, 0));
  const Contact_formation ef({{Pc_type::e_f, ec, face_with(table, Vec3(0, 0, 1), 0)}});
  ASSERT_EQ(detect(A, B, tilted).cf, ef);
  for (const Vec3& c : {Vec3(-5, -5, 0), Vec3(-5, 5, 0), Vec3(5, -5, 0), Vec3(5, 5, 0)}) {
    const Contact_formation target({{Pc_type::e_v, ec, vertex_at(table, c)}});
    ASSERT_TRUE(is_lcn_cf(cube, table, target, ef));
    const auto r = relax(A, B, tilted, target);
    expect_found(A, B, tilted, target, r);
    EXPECT_TRUE(r.reconfigured) << to_string(target);
    ASSERT_FALSE(r.path.segments.empty());
    const Vec3& axis = r.path.segments[0].axis;  // the turn about the table's normal comes first
    EXPECT_TRUE(sgn(axis.x) == 0 && sgn(axis.y) == 0 && sgn(axis.z) != 0) << to_string(target);
  }
}

// The unit box A = [0,1]³ in the concave corner of ct::corner_block(): three f-f (DOF 0, the
// region is one pose). Dropping any one, two or all three contacts is a translation away
// from those walls (7 targets, found). Keeping two f-f fixes the orientation and, with any
// contact of the third face's elements (e-f, f-e, v-f, f-v, ...), the translation too
// (Jacobian rank 6): proved infeasible.
TEST(Relax, EveryRelaxationOfABoxInACorner) {
  const Polyhedron box1 = make(box(0, 0, 0, 1, 1, 1), "box"), corner = make(ct::corner_block(), "corner");
  const Contact_body A(box1), B(corner);
  const Pose home;
  const Detect_result d = detect(A, B, home);
  ASSERT_EQ(d.cf.size(), 3u);
  ASSERT_EQ(dof(box1, corner, d.cf, home), 0);
  const auto& pcs = d.cf.pcs();
  int found = 0;
  for (unsigned mask = 0; mask < 7; ++mask) {  // the subsets kept (not all three)
    std::vector<Principal_contact> keep;
    for (unsigned i = 0; i < 3; ++i)
      if (mask & (1u << i)) keep.push_back(pcs[i]);
    const Contact_formation target(keep);
    const auto r = relax(A, B, home, target);
    expect_found(A, B, home, target, r);
    EXPECT_EQ(r.path.segments.size(), 1u);
    EXPECT_TRUE(r.path.segments[0].axis.is_zero()) << "a translation";
    ++found;
  }
  EXPECT_EQ(found, 7);
  // Two f-f kept and the third face relaxed to one of its edges against the same wall.
  for (std::size_t i = 0; i < 3; ++i) {
    std::vector<Principal_contact> keep;
    for (std::size_t j = 0; j < 3; ++j)
      if (j != i) keep.push_back(pcs[j]);
    const int fa = pcs[i].a, fb = pcs[i].b;
    const int ea = box1.face(fa).edges[0];
    keep.push_back({Pc_type::e_f, ea, fb});
    const Contact_formation target(keep);
    ASSERT_TRUE(is_lcn_cf(box1, corner, target, d.cf));
    const auto r = relax(A, B, home, target);
    EXPECT_EQ(r.status, Relax_status::proved_infeasible) << to_string(target) << ": " << r.reason;
  }
  // One f-f kept and a second face relaxed to the edge it shares with the first, against
  // the second face's wall: e.g. the face x = 0 on the wall x = 0 and the vertical edge
  // x = y = 0 on the wall y = 0. The kept f-f allows only turns about the wall's normal x,
  // and every such turn tilts the vertical edge out of y = 0: the target's orientation
  // equalities fix the rotation, so a motion into it is a translation t. The f-f keeps
  // t_x = 0 and the edge t_y = 0, so t = (0, 0, s); the vertex (1, 0, 1) of the face y = 0
  // lies in the open wall y = 0 and the target does not keep it, and its gap (0, 1, 0)·t = 0
  // stays 0 for every such t: it would stay touching. (DOF 1 and the first-order cone
  // {s ≥ 0} prove nothing here; the fixed rotation does.) The orientation filter says it
  // first and shorter: at that one rotation the edge's other face (y = 0 for the vertical
  // edge) is parallel to the wall y = 0 with opposite normals, so the edge inside the wall
  // brings that face onto it (f-f). 3 × 2 ordered pairs of faces.
  int blocked = 0;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      if (i == j) continue;
      const auto& ei = box1.face(pcs[i].a).edges;
      const auto& ej = box1.face(pcs[j].a).edges;
      int shared = -1;
      for (int e : ei)
        if (std::find(ej.begin(), ej.end(), e) != ej.end()) shared = e;
      ASSERT_GE(shared, 0);
      const Contact_formation target(std::vector<Principal_contact>{pcs[i], {Pc_type::e_f, shared, pcs[j].b}});
      ASSERT_TRUE(is_lcn_cf(box1, corner, target, d.cf));
      EXPECT_EQ(dof(box1, corner, target, home), 1) << to_string(target);
      EXPECT_TRUE(orientation_fixed(box1, corner, target, home)) << to_string(target);
      const auto r = relax(A, B, home, target);
      EXPECT_EQ(r.status, Relax_status::proved_infeasible) << to_string(target) << ": " << r.reason;
      EXPECT_TRUE(r.reason.find("fix the rotation") != std::string::npos ||
                  r.reason.find("have rank 3 there") != std::string::npos)
          << r.reason;
      ++blocked;
    }
  EXPECT_EQ(blocked, 6);
  // A deterministic sample of the corner's LCN CFs: every answer is consistent (found ⇒
  // certified and reached; proved_infeasible ⇒ DOF 0 of the target, a convexity conflict,
  // or the first-order argument: a box held in a 90° corner by its bottom face cannot turn
  // about the floor's normal while touching both walls — one wall's contacts would go into
  // the wall at first order, whichever the sense — or the orientation filter).
  const auto all = lcn_cfs(box1, corner, d.cf);
  ASSERT_EQ(all.size(), 5830u);
  std::mt19937 rng(3);
  for (int k = 0; k < 25; ++k) {
    const auto& target = all[rng() % all.size()];
    const auto r = relax(A, B, home, target);
    if (r.status == Relax_status::found) {
      expect_found(A, B, home, target, r);
    } else if (r.status == Relax_status::proved_infeasible) {
      bool conflict = false;
      for (const auto& pc : target.pcs()) conflict = conflict || !convexity_allows(box1, corner, pc);
      const bool first_order = r.reason.find("every first-order motion") != std::string::npos;
      const bool translation = r.reason.find("fix the rotation") != std::string::npos &&
                               orientation_fixed(box1, corner, target, home);
      const bool orientation = orientation_conflict(box1, corner, target, home.rotation(), true).has_value();
      bool heights = false;  // a new PC's elements at heights the three f-f keep apart (height_conflict)
      for (const auto& pc : target.pcs())
        if (!heights && !d.cf.contains(pc))
          if (auto why = height_conflict(box1, corner, d.cf, pc)) heights = *why == r.reason;
      EXPECT_TRUE(conflict || heights || first_order || translation || orientation || dof(box1, corner, target, home) == 0)
          << to_string(target) << ": " << r.reason;
    }
  }
}

// Targets out of the search's reach (Relax_options::skip_out_of_reach, fixed_turn_conflict).
// From the box's one-pose region in the corner every transition of families A–C turns about
// one fixed axis from the identity. For e-f(edge (1,0,0)–(1,1,0), floor) + v-f((0,1,0),
// wall x) the keeping axes are +y and +z, and along each (and at the identity) a PC keeps a
// larger contact (test_constraints.cpp, FixedTurnConflict, case 1): without compound turns,
// not found and no search run. It is next to the seed through a turn about a moving axis:
// q = (1, −yz, y, z) with y, z > 0 (test_gcr.cpp derives it) is exactly the compound turn
// (1, σλ e_z) ⊗ (1, σμ e_y) = (1, −σ²λμ, σμ, σλ) — about the edge's own direction, then
// about the floor's normal, which keeps the edge flush — and relax finds it so (family D),
// one certified segment with both axes. Over all 5,830 LCN CFs: every target answered
// out of reach is not found by the search either (the same answer with the option off);
// the targets with an e-f or f-e PC are searched with compound turns only (the reason says
// why) and get the same status and path as the whole search; and the others' answers do not
// depend on the option (a sample).
TEST(Relax, TargetsOutOfTheSearchsReachAreNotFoundByItEither) {
  const Polyhedron box1 = make(box(0, 0, 0, 1, 1, 1), "box"), corner = make(ct::corner_block(), "corner");
  const Contact_body A(box1), B(corner);
  const Relax_start start(A, B, Pose());
  const int floor = face_with(corner, Vec3(0, 0, 1), 0), wall_x = face_with(corner, Vec3(1, 0, 0), 0);
  const Contact_formation moving({{Pc_type::e_f, edge_between(box1, Vec3(1, 0, 0), Vec3(1, 1, 0)), floor},
                                  {Pc_type::v_f, vertex_at(box1, Vec3(0, 1, 0)), wall_x}});
  ASSERT_TRUE(is_lcn_cf(box1, corner, moving, start.cf()));
  {
    const Relax_result r = relax(start, moving);
    expect_found(A, B, start.pose(), moving, r);
    ASSERT_EQ(r.path.segments.size(), 1u);
    const Path_segment& seg = r.path.segments[0];
    // The turn about the floor's normal outside, about the edge's direction (y) inside.
    EXPECT_TRUE(sgn(seg.axis.x) == 0 && sgn(seg.axis.y) == 0 && sgn(seg.axis.z) != 0) << to_string(seg.axis);
    EXPECT_TRUE(sgn(seg.inner_axis.x) == 0 && sgn(seg.inner_axis.y) != 0 && sgn(seg.inner_axis.z) == 0)
        << to_string(seg.inner_axis);
    const Quaternion q = r.reached.rotation();  // (1, −yz, y, z) up to scale: w·x = −y·z, y·z > 0
    EXPECT_EQ(q.w() * q.x(), -q.y() * q.z());
    EXPECT_GT(sgn(q.y() * q.z() * q.w() * q.w()), 0);
  }
  Relax_options fixed_only;
  fixed_only.compound_turns = false;
  const Relax_result r = relax(start, moving, fixed_only);
  EXPECT_EQ(r.status, Relax_status::not_found);
  EXPECT_TRUE(r.out_of_reach);
  EXPECT_NE(r.reason.find("turn about a fixed axis"), std::string::npos) << r.reason;
  Relax_options searching = fixed_only;
  searching.skip_out_of_reach = false;
  const Relax_result sr = relax(start, moving, searching);
  EXPECT_EQ(sr.status, Relax_status::not_found) << sr.reason;
  EXPECT_FALSE(sr.out_of_reach);
  EXPECT_GT(sr.stats.candidates + sr.stats.reconfigurations_tried, 0u);
  Relax_options whole;
  whole.skip_out_of_reach = false;
  int out = 0, compound_only = 0, compared = 0;
  const auto all = lcn_cfs(box1, corner, start.cf());
  for (std::size_t i = 0; i < all.size(); ++i) {
    // Without compound turns: out of reach means not found by the whole search too.
    const Relax_result c = relax(start, all[i], fixed_only);
    if (c.out_of_reach) {
      ++out;
      ASSERT_EQ(c.status, Relax_status::not_found);
      const Relax_result b = relax(start, all[i], searching);
      EXPECT_EQ(b.status, Relax_status::not_found) << to_string(all[i]) << ": " << c.reason;
    }
    // With them: a search by compound turns only answers as the whole search does.
    const Relax_result a = relax(start, all[i]);
    const bool only_compound = a.reason.find("no certified compound turn") != std::string::npos ||
                               (c.out_of_reach && a.status == Relax_status::found);
    EXPECT_FALSE(a.out_of_reach && c.status == Relax_status::found) << to_string(all[i]);
    if (!only_compound && !a.out_of_reach && i % 29 != 0) continue;
    const Relax_result b = relax(start, all[i], whole);
    EXPECT_EQ(a.status, b.status) << to_string(all[i]) << ": " << a.reason << " / " << b.reason;
    if (a.status == Relax_status::found && b.status == Relax_status::found) {
      EXPECT_EQ(a.path.segments.size(), b.path.segments.size()) << to_string(all[i]);
    }
    if (only_compound) {
      ++compound_only;
    } else if (!a.out_of_reach) {
      ++compared;
      EXPECT_EQ(a.reason, b.reason) << to_string(all[i]);
    }
  }
  EXPECT_GT(out, 400);  // 501 when written (before compound turns; the same without them)
  EXPECT_GT(compound_only, 400);
  EXPECT_GT(compared, 50);
}

// A transition segment whose certification fails at σ_v > 0 is shortened below σ_v and
// accepted without certifying it again: the failed run's cells already show the claim on
// (0, σ_v) (relax.cpp, shorten_until_certified). The answers must be the ones the search
// gives when it does certify the shorter segment again: the same status, reason and path,
// for every LCN CF of the box in the corner and of the cube tipped on an edge of the
// table (where tilting transitions run into the table and are shortened).
TEST(Relax, ShortenedSegmentsNeedNoSecondCertification) {
  Relax_options again;
  again.recertify_shortenings = true;
  std::uint64_t by_implication = 0, recertified = 0;
  auto compare_all = [&](const Polyhedron& pa, const Polyhedron& pb, const Pose& pose) {
    const Contact_body A(pa), B(pb);
    const Relax_start start(A, B, pose);
    auto targets = lcn_cfs(pa, pb, start.cf());
    targets.push_back(Contact_formation());
    for (const auto& target : targets) {
      const Relax_result a = relax(start, target), b = relax(start, target, again);
      ASSERT_EQ(a.status, b.status) << to_string(target);
      EXPECT_EQ(a.reason, b.reason) << to_string(target);
      EXPECT_EQ(b.stats.shortened_by_implication, 0u);
      by_implication += a.stats.shortened_by_implication;
      recertified += b.stats.certifications - a.stats.certifications;
      if (a.status != Relax_status::found) continue;
      EXPECT_EQ(a.path.start, b.path.start);
      ASSERT_EQ(a.path.segments.size(), b.path.segments.size()) << to_string(target);
      for (std::size_t k = 0; k < a.path.segments.size(); ++k) {
        const Path_segment &x = a.path.segments[k], &y = b.path.segments[k];
        EXPECT_EQ(x.axis, y.axis);
        EXPECT_EQ(x.length, y.length) << to_string(target);
        EXPECT_EQ(x.t, y.t);
        EXPECT_EQ(x.cf, y.cf);
        EXPECT_EQ(x.final_cf(), y.final_cf());
      }
      expect_found(A, B, pose, target, a);
    }
  };
  const Polyhedron box1 = make(box(0, 0, 0, 1, 1, 1), "box"), corner = make(ct::corner_block(), "corner");
  compare_all(box1, corner, Pose());
  const Polyhedron table = make(box(-5, -5, -1, 5, 5, 0), "table");
  // On the bottom edge x = 1 at tan(θ/2) = 1/2 (EdgeFaceToVertexFace's pose).
  compare_all(box1, table, Pose(Quaternion(2, 0, 1, 0), Vec3(Rational(2, 5), 0, Rational(4, 5))));
  EXPECT_GT(by_implication, 10u);  // 19 when written
  EXPECT_EQ(recertified, by_implication);  // one certify() call saved per shortening
}

TEST(Relax, BadInputIsRefusedWithAMessage) {
  const Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube"), table = make(box(-5, -5, -1, 5, 5, 0), "table");
  const Contact_body A(cube), B(table);
  const Contact_formation ef({{Pc_type::e_f, edge_between(cube, Vec3(1, 0, 0), Vec3(1, 1, 0)), face_with(table, Vec3(0, 0, 1), 0)}});
  try {
    relax(A, B, Pose(Quaternion(), Vec3(0, 0, 1)), ef);
    FAIL() << "separated start accepted";
  } catch (const Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("separated"), std::string::npos) << e.what();
  }
  // From e-f, f-f is an MCN (more constrained), not an LCN.
  const Pose tilted(Quaternion(2, 0, 1, 0), Vec3(Rational(2, 5), 0, Rational(4, 5)));
  const Contact_formation ff({{Pc_type::f_f, face_with(cube, Vec3(0, 0, -1), 0), face_with(table, Vec3(0, 0, 1), 0)}});
  try {
    relax(A, B, tilted, ff);
    FAIL() << "an MCN target accepted";
  } catch (const Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("is not an LCN CF"), std::string::npos) << e.what();
  }
}

// Two paths are the same path: the same start, CFs and segment data, exactly.
void expect_same_path(const Contact_path& p, const Contact_path& q) {
  EXPECT_EQ(p.start, q.start);
  EXPECT_EQ(p.start_cf, q.start_cf);
  ASSERT_EQ(p.segments.size(), q.segments.size());
  for (std::size_t i = 0; i < p.segments.size(); ++i) {
    const Path_segment &a = p.segments[i], &b = q.segments[i];
    EXPECT_EQ(a.axis, b.axis) << "segment " << i;
    EXPECT_EQ(a.length, b.length) << "segment " << i;
    EXPECT_EQ(a.inner_axis, b.inner_axis) << "segment " << i;
    EXPECT_EQ(a.t, b.t) << "segment " << i;
    EXPECT_EQ(a.t_den, b.t_den) << "segment " << i;
    EXPECT_EQ(a.cf, b.cf) << "segment " << i;
    EXPECT_EQ(a.end_cf, b.end_cf) << "segment " << i;
    EXPECT_EQ(a.reversed, b.reversed) << "segment " << i;
  }
}

TEST(Relax, TheSameAnswersUnderRandomRigidMotions) {
  // Moving the scene by g (B's points by g, the start pose to g ∘ pose) keeps every answer,
  // and the motions found are the original ones moved by g, exactly: relax proposes only
  // covariant motions (contact/README.md, "Frame covariance"). So does connect: the two
  // poses of the flat cube of TwoPosesOfOneFaceContact (a quarter turn and a half turn
  // about the table normal, the latter in two steps whose sense comes from B's element).
  const Mesh table_mesh = box(-5, -5, -1, 5, 5, 0);
  const Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube");
  const Contact_body A(cube);
  const Polyhedron table = make(table_mesh, "table");
  const Contact_body B(table);
  const Contact_formation cf({{Pc_type::f_f, face_with(cube, Vec3(0, 0, -1), 0), face_with(table, Vec3(0, 0, 1), 0)}});
  auto targets = lcn_cfs(cube, table, cf);
  targets.push_back(Contact_formation());
  std::vector<Relax_result> original;
  for (std::size_t i = 0; i < targets.size(); i += 3) original.push_back(relax(A, B, Pose(), targets[i]));
  const Pose p1(Quaternion(1, 0, 0, 1), Vec3(2, -1, 0)), p2(Quaternion(0, 0, 0, 1), Vec3(1, 1, 0));
  const auto c1 = connect(A, B, Pose(), p1), c2 = connect(A, B, Pose(), p2);
  ASSERT_TRUE(c1.found && c2.found);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 3; ++trial) {
    const Pose g = ct::random_motion(rng);
    SCOPED_TRACE("g = " + to_string(g));
    const Contact_body Bg(make(ct::moved(table_mesh, g), "table"));
    for (std::size_t i = 0, k = 0; i < targets.size(); i += 3, ++k) {
      const auto r = relax(A, Bg, g, targets[i]);
      expect_found(A, Bg, g, targets[i], r);
      ASSERT_EQ(original[k].status, Relax_status::found);
      expect_same_path(r.path, moved(original[k].path, g));
    }
    const auto m1 = connect(A, Bg, g, g.compose(p1)), m2 = connect(A, Bg, g, g.compose(p2));
    ASSERT_TRUE(m1.found && m2.found);
    expect_same_path(m1.path, moved(c1.path, g));
    expect_same_path(m2.path, moved(c2.path, g));
  }
}

// connect: two poses of the flat cube on the table (a translation and a quarter turn about
// the table normal apart: (1,0,0,1) is 90° about z) are joined by one certified segment.
TEST(Connect, TwoPosesOfOneFaceContact) {
  const Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube"), table = make(box(-5, -5, -1, 5, 5, 0), "table");
  const Contact_body A(cube), B(table);
  const Pose p0, p1(Quaternion(1, 0, 0, 1), Vec3(2, -1, 0));
  const auto r = connect(A, B, p0, p1);
  ASSERT_TRUE(r.found) << r.reason;
  EXPECT_EQ(segment_start_poses(r.path).back(), p1);
  EXPECT_TRUE(certify(A, B, r.path).certified);
  // A half turn about z (w = 0) takes two rotation steps.
  const Pose p2(Quaternion(0, 0, 0, 1), Vec3(1, 1, 0));
  const auto r2 = connect(A, B, p0, p2);
  ASSERT_TRUE(r2.found) << r2.reason;
  EXPECT_EQ(r2.path.segments.size(), 2u);
  EXPECT_EQ(segment_start_poses(r2.path).back(), p2);
}

TEST(Connect, TheStraightLineOverAHoleIsNotFound) {
  // A cube of side 1/2 on the plate [0,3]² × [0,1] with the hole [1,2]²: at y ∈ [5/4, 7/4],
  // sliding from x ∈ [1/4, 3/4] to x ∈ [9/4, 11/4] passes x ∈ [1, 3/2] where its whole
  // bottom is over the hole (separated): the straight line leaves f-f. Without waypoints
  // that is connect's answer, with the violation as the reason.
  const Polyhedron small = make(box(0, 0, 0, Rational(1, 2), Rational(1, 2), Rational(1, 2)), "small");
  const Polyhedron plate = make(plate_with_hole(), "plate");
  const Contact_body A(small), B(plate);
  const Pose p0(Quaternion(), Vec3(Rational(1, 4), Rational(5, 4), 1)), p1(Quaternion(), Vec3(Rational(9, 4), Rational(5, 4), 1));
  ASSERT_EQ(detect(A, B, p0).cf, detect(A, B, p1).cf);
  Connect_options straight;
  straight.waypoints = false;
  const auto r = connect(A, B, p0, p1, straight);
  EXPECT_FALSE(r.found);
  EXPECT_NE(r.reason.find("leaves the CF"), std::string::npos) << r.reason;
  // With waypoints (the default) connect slides both ends within f-f to one point of the
  // plate's top face (both ends have the same rotation, so the anchors meet and nothing
  // turns) and back: two straight slides through a point of the face. The plate's frame
  // [0,3]² minus the hole is a ring 1 wide, so from y ∈ [5/4,7/4] at the left the ring's
  // corners are reachable without crossing the hole; the answer is a certified detour of
  // two or three segments, from p0 to p1, never over the hole.
  const auto d = connect(A, B, p0, p1);
  ASSERT_TRUE(d.found) << d.reason;
  EXPECT_GE(d.path.segments.size(), 2u);
  EXPECT_LE(d.path.segments.size(), 3u);
  EXPECT_EQ(d.path.start, p0);
  EXPECT_EQ(segment_start_poses(d.path).back(), p1);
  for (const auto& seg : d.path.segments) EXPECT_TRUE(seg.axis.is_zero()) << "a slide, not a turn";
  EXPECT_TRUE(certify(A, B, d.path).certified);
  // Poses in different CFs are refused.
  EXPECT_THROW(connect(A, B, p0, Pose(Quaternion(), Vec3(0, 0, 5))), Input_error);
}

// connect for one PC: the cube's bottom face (z = 0 in its frame, outward normal −z) resting
// on the table's corner vertex v = (5, 5, 0), tilted about the horizontal axis (−1, 1, 0).
// With q = (k, −1, 1, 0) the face normal R(−z) points down and towards the table's inside
// (−, −, −) for k = 4 and k = 3, so every table vertex x has n·(x − v) ≥ 0 with equality
// at v only: the table lies on the far side of the face plane, which it touches at v, and v
// is inside the face (the material points (1/2, 1/2, 0) and (1/4, 1/2, 0)): f-v at both
// poses, and at every pose between them turned about the same axis with the contact point
// moving linearly across the face. The former planner (the translation solved from the
// equalities along the rotation) refused it: the face plane turns with the rotation.
TEST(Connect, OneVertexOnATurningFace) {
  const Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube"), table = make(box(-5, -5, -1, 5, 5, 0), "table");
  const Contact_body A(cube), B(table);
  const Vec3 v(5, 5, 0);
  auto on_vertex = [&](const Quaternion& q, const Vec3& x) {
    const Pose r(q, Vec3());
    return Pose(q, v - r.apply(x));
  };
  const Pose p0 = on_vertex(Quaternion(4, -1, 1, 0), Vec3(Rational(1, 2), Rational(1, 2), 0));
  const Pose p1 = on_vertex(Quaternion(3, -1, 1, 0), Vec3(Rational(1, 4), Rational(1, 2), 0));
  const Contact_formation fv({{Pc_type::f_v, face_with(cube, Vec3(0, 0, -1), 0), vertex_at(table, v)}});
  ASSERT_EQ(detect(A, B, p0).cf, fv);
  ASSERT_EQ(detect(A, B, p1).cf, fv);
  const auto r = connect(A, B, p0, p1);
  ASSERT_TRUE(r.found) << r.reason;
  EXPECT_EQ(r.path.segments.size(), 1u);  // one turn about (−1, 1, 0), the anchor moving
  EXPECT_EQ(segment_start_poses(r.path).back(), p1);
  EXPECT_TRUE(certify(A, B, r.path).certified);
}

// Family A's coupled turns (relax.hpp, Relax_options::coupled_turns). The cube at
// t = (0, 0, 1), [0,1]² × [1,2], stands in the corner block's vertical dihedral: its face
// x = 0 flat on the wall x = 0 and its face y = 0 on the wall y = 0 (f-f + f-f), its top
// flush with both walls' convex rims at z = 2, which run along the cube faces' own
// boundaries. The target f-e (the cube's face x = 0 on the rim {x = 0, z = 2}) needs the rim
// across the open face, so the cube must rise over the rim while it tilts off the wall
// about it, and leave the other wall. Keeping the f-e equality (R n_A)·(w − t) = c_A — a row
// that turns with the body — along a turn gives a translation that is no quadratic over
// 1 + σ²|k|², which none of the other families writes: not found without coupled turns
// (the graphs before them had no such edge from this state). With them: found (after a
// reconfiguration within the dihedral), one of its segments with a translation
// denominator, certified, and the moved path under a random rigid motion. From the cube
// flat on the wall alone at t = (0, 1, 1), flush with the rim z = 2 (and y = 2), the same
// target is found either way: without coupled turns after a reconfiguration (a slide over
// the rim, then the tilt about it), with them by one coupled turn from the pose itself.
TEST(Relax, ACoupledTurnTiltsTheCubeOverTheRimItRisesOnto) {
  const Mesh corner_mesh = ct::corner_block();
  const Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube"), corner = make(corner_mesh, "corner");
  const Contact_body A(cube), B(corner);
  const int side_x = face_with(cube, Vec3(-1, 0, 0), 0), side_y = face_with(cube, Vec3(0, -1, 0), 0);
  const int wall_x = face_with(corner, Vec3(1, 0, 0), 0), wall_y = face_with(corner, Vec3(0, 1, 0), 0);
  const Contact_formation target({{Pc_type::f_e, side_x, edge_between(corner, Vec3(0, 0, 2), Vec3(0, 2, 2))}});
  Relax_options plain;
  plain.coupled_turns = false;
  const Pose dihedral(Quaternion(), Vec3(0, 0, 1));
  ASSERT_EQ(detect(A, B, dihedral).cf, Contact_formation({{Pc_type::f_f, side_x, wall_x}, {Pc_type::f_f, side_y, wall_y}}));
  const Relax_result r = relax(A, B, dihedral, target);
  expect_found(A, B, dihedral, target, r);
  EXPECT_TRUE(std::any_of(r.path.segments.begin(), r.path.segments.end(),
                          [](const Path_segment& seg) { return seg.t_den.size() > 1; }));
  EXPECT_EQ(relax(A, B, dihedral, target, plain).status, Relax_status::not_found);
  std::mt19937 rng(13);
  const Pose g = ct::random_motion(rng);
  const Contact_body Bg(make(ct::moved(corner_mesh, g), "corner"));
  const Relax_result m = relax(A, Bg, g.compose(dihedral), target);
  expect_found(A, Bg, g.compose(dihedral), target, m);
  expect_same_path(m.path, moved(r.path, g));
  const Pose flat(Quaternion(), Vec3(0, 1, 1));
  ASSERT_EQ(detect(A, B, flat).cf, Contact_formation({{Pc_type::f_f, side_x, wall_x}}));
  const Relax_result one = relax(A, B, flat, target), two = relax(A, B, flat, target, plain);
  expect_found(A, B, flat, target, one);
  expect_found(A, B, flat, target, two);
  ASSERT_EQ(one.path.segments.size(), 1u);
  EXPECT_GT(one.path.segments[0].t_den.size(), 1u);
  EXPECT_EQ(two.path.segments.size(), 2u);
}

// connect for a CF whose equality turns with the body: the cube leaning over the outer rim
// of the corner block [−1,2]³ ∖ (0,2]³. At both poses (found by the corner graph's growth)
// the cube's vertex (0,1,0) lies on the floor's far edge {y = 2, z = 0} — at x = 8909372/21615925
// and x = 815104/2540343 (v-e) — and its edge from (0,0,1) to (0,1,1), whose ends lie at
// x ≈ 0.05 and x ≈ −0.22 (−0.42), crosses the wall's outer vertical edge {x = 0, y = 2}
// at a height z ≈ 1.2 inside (0, 2) (e-e-cross); every other vertex is at y > 2 or x, z > 0
// away from the block. The e-e-cross equality is m·(t + R a0 − b0) = 0 with m = R u_A × u_B,
// which turns with R: along a turn (1, σk) the translation solved from it and the v-e rows
// is a rational function N(σ)/((1 + σ²|k|²) E(σ)), E of positive degree, which the former
// straight line in the CF's parameterization could not write ("their coefficients change
// with it"). The coupled turn writes it with a translation denominator: one segment from p0
// to p1, certified. Moving the scene by g gives the moved path exactly (every choice in it
// is covariant: the rows in the CF's order, the least correction of the straight guess).
TEST(Connect, ACoupledTurnOverTheRimOfTheCorner) {
  const Mesh corner_mesh = ct::corner_block();
  const Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube"), corner = make(corner_mesh, "corner");
  const Contact_body A(cube), B(corner);
  const Pose p0(Quaternion(8910, -3737, -2660, 2766), Vec3(Rational(14791228, 21615925), Rational(7, 5), Rational(16261692, 21615925)));
  const Pose p1(Quaternion(7993, -3698, -2844, 4494), Vec3(Rational(50861716, 63508575), Rational(41, 25), Rational(4, 5)));
  const Contact_formation cf({{Pc_type::v_e, vertex_at(cube, Vec3(0, 1, 0)), edge_between(corner, Vec3(0, 2, 0), Vec3(2, 2, 0))},
                              {Pc_type::e_e_cross, edge_between(cube, Vec3(0, 0, 1), Vec3(0, 1, 1)),
                               edge_between(corner, Vec3(0, 2, 0), Vec3(0, 2, 2))}});
  ASSERT_EQ(detect(A, B, p0).cf, cf) << to_string(detect(A, B, p0).cf);
  ASSERT_EQ(detect(A, B, p1).cf, cf);
  const auto r = connect(A, B, p0, p1);
  ASSERT_TRUE(r.found) << r.reason;
  ASSERT_EQ(r.path.segments.size(), 1u);
  const Path_segment& seg = r.path.segments[0];
  EXPECT_GT(seg.t_den.size(), 1u) << "a translation denominator of positive degree";
  EXPECT_TRUE(positive_on(seg.t_den, seg.length));
  EXPECT_EQ(segment_start_poses(r.path).back(), p1);
  EXPECT_EQ(detect(A, B, curve_from(p0, seg).at(Rational(1, 2))).cf, cf);
  EXPECT_TRUE(certify(A, B, r.path).certified);
  // The other way: the same curve backwards (the turn's axis negated, the same line).
  const auto back = connect(A, B, p1, p0);
  ASSERT_TRUE(back.found) << back.reason;
  EXPECT_TRUE(certify(A, B, back.path).certified);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 3; ++trial) {
    const Pose g = ct::random_motion(rng);
    SCOPED_TRACE("g = " + to_string(g));
    const Contact_body Bg(make(ct::moved(corner_mesh, g), "corner"));
    const auto m = connect(A, Bg, g.compose(p0), g.compose(p1));
    ASSERT_TRUE(m.found) << m.reason;
    expect_same_path(m.path, moved(r.path, g));
  }
}

// connect through a turned waypoint (several PCs). Two poses of the cube against the corner
// block, found by the demo's growth, with two vertices in contact: (0,1,1) on the wall
// x = 0 and (1,1,0) on the floor z = 0, both just short of the far rims at y = 2 at the
// first pose — (0, 2 − ε, 1) and (1, 2 − ε, 0), ε ≈ 3·10⁻⁸ — and further in at the second
// (y ≈ 1.92 and 1.31). Every other vertex is at x, z > 0. The rows of v-f + v-f are
// constant, so along the single turn between the two rotations the translation is the
// straight line's; half way the vertex on the wall has left it. Two coupled turns through
// the rotation half way along the single turn, tilted off its arc about a covariant
// direction and rounded in A's frame, keep both vertices on their faces: found, certified,
// ending exactly at the first pose; with the waypoints' budget at zero bits, not found. The
// moved scene gives the moved path (the waypoint's bits and rounding are taken in A's
// frame, the same in every frame of the scene).
TEST(Connect, TwoCoupledTurnsThroughATurnedWaypoint) {
  const Mesh corner_mesh = ct::corner_block();
  const Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube"), corner = make(corner_mesh, "corner");
  const Contact_body A(cube), B(corner);
  const Pose near_rim(Quaternion(1073741775, -536870912, 0, 536870912),
                      Vec3(Rational(Integer("1729382204296921088"), Integer("1729382151683574113")), 1,
                           Rational(Integer("1729382204296921088"), Integer("1729382151683574113"))));
  const Pose inside(Quaternion(3619798609, -1556496222, 103578512, 299649141),
                    Vec3(Rational(Integer("1337358508620382027"), Integer("7813070287334390095")), Rational(1319, 2560),
                         Rational(Integer("6444501756714432116"), Integer("7813070287334390095"))));
  const Contact_formation cf({{Pc_type::v_f, vertex_at(cube, Vec3(0, 1, 1)), face_with(corner, Vec3(1, 0, 0), 0)},
                              {Pc_type::v_f, vertex_at(cube, Vec3(1, 1, 0)), face_with(corner, Vec3(0, 0, 1), 0)}});
  ASSERT_EQ(detect(A, B, near_rim).cf, cf) << to_string(detect(A, B, near_rim).cf);
  ASSERT_EQ(detect(A, B, inside).cf, cf);
  const auto r = connect(A, B, inside, near_rim);
  ASSERT_TRUE(r.found) << r.reason;
  ASSERT_EQ(r.path.segments.size(), 2u);
  EXPECT_EQ(segment_start_poses(r.path).back(), near_rim);
  EXPECT_EQ(detect(A, B, segment_start_poses(r.path)[1]).cf, cf);
  EXPECT_TRUE(certify(A, B, r.path).certified);
  Connect_options none;
  none.max_waypoint_bits = 0;
  const auto n = connect(A, B, inside, near_rim, none);
  EXPECT_FALSE(n.found);
  EXPECT_NE(n.reason.find("leave"), std::string::npos) << n.reason;
  std::mt19937 rng(17);
  const Pose g = ct::random_motion(rng);
  const Contact_body Bg(make(ct::moved(corner_mesh, g), "corner"));
  const auto m = connect(A, Bg, g.compose(inside), g.compose(near_rim));
  ASSERT_TRUE(m.found) << m.reason;
  expect_same_path(m.path, moved(r.path, g));
}

// connect()'s midpoint probe changes no answer, only the certifications spent. The cube
// turned about z by q = (w, 0, 0, 1) — tan(θ/2) = 1/w, so (cos θ, sin θ) = ((w²−1), 2w)/(w²+1):
// (3/5, 4/5), (4/5, 3/5), (15/17, 8/17) for w = 2, 3, 4 — sends its corner (0, 1) to
// (−sin θ, cos θ); moved by t = (sin θ, 1/2, 0) it stands on the corner's floor with its
// vertical edge over (0, 1) on the wall x = 0 (at y = cos θ + 1/2 < 2) and its lowest y at
// 1/2 (the corner (0, 0)); its largest x and y, cos θ + sin θ and that + 1/2, stay below 2:
// f-f + e-f at each. Between every two of them, both ways, connect with and without the
// probe: the same answer and path; never more certifications with it, and fewer in all.
TEST(Connect, MidpointProbeChangesNoAnswer) {
  const Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube"), corner = make(ct::corner_block(), "corner");
  const Contact_body A(cube), B(corner);
  std::vector<Pose> poses;
  for (int w : {2, 3, 4}) {
    Rational sin_t(2 * w, w * w + 1);
    sin_t.canonicalize();
    poses.emplace_back(Quaternion(w, 0, 0, 1), Vec3(sin_t, Rational(1, 2), 0));
  }
  const Contact_formation cf = detect(A, B, poses[0]).cf;
  ASSERT_EQ(cf.size(), 2u) << to_string(cf);
  for (const auto& p : poses) ASSERT_EQ(detect(A, B, p).cf, cf) << to_string(p);
  Connect_options off;
  off.midpoint_probe = false;
  std::uint64_t with = 0, without = 0;
  for (const auto& p : poses)
    for (const auto& q : poses) {
      if (p == q) continue;
      const Connect_result r1 = connect(A, B, p, q), r0 = connect(A, B, p, q, off);
      EXPECT_EQ(r1.found, r0.found) << to_string(p) << " -> " << to_string(q);
      EXPECT_EQ(r1.path.segments.size(), r0.path.segments.size());
      if (r1.found && r0.found) {
        EXPECT_EQ(segment_start_poses(r1.path), segment_start_poses(r0.path));
        EXPECT_TRUE(certify(A, B, r1.path).certified);
      }
      EXPECT_LE(r1.stats.calls, r0.stats.calls);
      with += r1.stats.calls;
      without += r0.stats.calls;
    }
  // The anchored path of one PC, keeping a contact point of it, does not keep the other
  // PC's contact: it has another CF half way, and the probe skips its certification.
  EXPECT_LT(with, without);
}

// The filters before a motion search. The cube at the identity on the table [−5,5]² × [−1,0]:
//  * orientation_fixed: f-f alone leaves the turn about the table normal (rank 2); the floor
//    and a wall of a corner fix it (rank 3), as do three faces.
//  * elements_can_meet at the identity rotation: the bottom face meets the top face (t = 0)
//    and the top face's edge x = 5 (t = (9/2, 0, 0)), both at once too; the edge x = 5 of
//    the bottom face z = −1 needs t_z = −1, the top face t_z = 0: not together.
TEST(RelaxFilters, FixedOrientationAndElementsThatCanMeet) {
  const Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube"), table = make(box(-5, -5, -1, 5, 5, 0), "table");
  const int bottom = face_with(cube, Vec3(0, 0, -1), 0), top = face_with(table, Vec3(0, 0, 1), 0);
  const int side = face_with(cube, Vec3(-1, 0, 0), 0);
  const Principal_contact ff{Pc_type::f_f, bottom, top};
  EXPECT_FALSE(orientation_fixed(cube, table, Contact_formation({ff}), Pose()));
  const int top_edge = edge_between(table, Vec3(5, -5, 0), Vec3(5, 5, 0));
  const int low_edge = edge_between(table, Vec3(5, -5, -1), Vec3(5, 5, -1));
  const Principal_contact fe_top{Pc_type::f_e, bottom, top_edge}, fe_low{Pc_type::f_e, bottom, low_edge};
  EXPECT_TRUE(elements_can_meet(cube, table, {ff}, Quaternion()));
  EXPECT_TRUE(elements_can_meet(cube, table, {fe_top}, Quaternion()));
  EXPECT_TRUE(elements_can_meet(cube, table, {ff, fe_top}, Quaternion()));
  EXPECT_TRUE(elements_can_meet(cube, table, {fe_low}, Quaternion()));
  EXPECT_FALSE(elements_can_meet(cube, table, {ff, fe_low}, Quaternion()));
  // The corner block of the scenes: floor z = 0 and walls x = 0, y = 0 hold the cube at the identity.
  const Polyhedron corner = make(ct::corner_block(), "corner");
  const int floor = face_with(corner, Vec3(0, 0, 1), 0), wall = face_with(corner, Vec3(1, 0, 0), 0);
  const Contact_formation two({{Pc_type::f_f, bottom, floor}, {Pc_type::f_f, side, wall}});
  ASSERT_EQ(detect(Contact_body(cube), Contact_body(corner), Pose(Quaternion(), Vec3(0, Rational(1, 2), 0))).cf, two);
  EXPECT_TRUE(orientation_fixed(cube, corner, two, Pose()));
  // elements_meet_range on the line t = s·(1, 0, 0) (the cube sliding along x on the top):
  // its bottom [s, s+1] meets the top face [−5, 5] for s ∈ [−6, 5], the edge x = 5 for
  // s ∈ [4, 5], the edge x = −5 for s ∈ [−6, −5]; the two edges' ranges do not meet.
  const int far_edge = edge_between(table, Vec3(-5, -5, 0), Vec3(-5, 5, 0));
  const Principal_contact fe_far{Pc_type::f_e, bottom, far_edge};
  auto range = [&](std::vector<Principal_contact> pcs) {
    return elements_meet_range(cube, table, pcs, Quaternion(), Vec3(), Vec3(1, 0, 0));
  };
  const Meet_range r_ff = range({ff}), r_top = range({ff, fe_top}), r_far = range({ff, fe_far});
  ASSERT_TRUE(r_ff.feasible && r_ff.lo && r_ff.hi);
  EXPECT_EQ(*r_ff.lo, -6);
  EXPECT_EQ(*r_ff.hi, 5);
  ASSERT_TRUE(r_top.feasible && r_top.lo && r_top.hi);
  EXPECT_EQ(*r_top.lo, 4);
  EXPECT_EQ(*r_top.hi, 5);
  ASSERT_TRUE(r_far.feasible && r_far.lo && r_far.hi);
  EXPECT_EQ(*r_far.lo, -6);
  EXPECT_EQ(*r_far.hi, -5);
  EXPECT_FALSE(elements_can_meet(cube, table, {ff, fe_top, fe_far}, Quaternion()));  // the joint answer agrees
  EXPECT_FALSE(range({fe_low}).feasible);  // the edge at z = −1: never on the line z = 0
}

// height_conflict with a kept point or line in a plane: every point of the other body is no
// farther from the plane than from the kept point (line), a distance that does not change.
//  * The cube's vertex (0,0,0) on the corner block's floor z = 0 (v-f): the cube's vertex
//    (0,0,1) is 1 from it, the top face's vertices 1, √2, √2, √3, the far vertex (1,1,1) √3.
//    The block's top face z = 2 and its top edge (0,0,2)–(2,0,2) are at height 2 > √3: none
//    of those reaches them. The wall x = 0 spans heights [0, 2]: no conflict. Below the
//    floor, the block's bottom face z = −1: the vertex (0,0,1) reaches exactly depth 1 (a
//    half turn about the kept vertex), so nothing is claimed; the kept vertex itself (0 from
//    it) cannot.
//  * The cube's bottom edge (0,0,0)–(1,0,0) on the floor (e-f): the vertex (0,1,1) is √2
//    from that line, below the top face's height 2.
//  * B's point in A's plane (f-v, f-e): the bar [0,1]² × [0,3] with its bottom face z = 0
//    (normal −z, plane −z = 0) on the table [−5,5]² × [−1,0]'s corner vertex (5,5,0), or on
//    its top edge x = 5: the table's lower vertex (5,5,−1) is 1 from both, so it stays within
//    1 of the bar's bottom plane, while the bar's top face lies 3 behind it: apart. The
//    bar's vertex (0,0,1), 1 behind it, is exactly within reach: nothing claimed.
TEST(RelaxFilters, DistancesKeptByAPointOrLineInAPlane) {
  const Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube");
  const Polyhedron corner = make(ct::corner_block(), "corner");
  const int floor = face_with(corner, Vec3(0, 0, 1), 0), block_top = face_with(corner, Vec3(0, 0, 1), 2);
  const int block_bottom = face_with(corner, Vec3(0, 0, -1), 1), wall = face_with(corner, Vec3(1, 0, 0), 0);
  const int top_edge = edge_between(corner, Vec3(0, 0, 2), Vec3(2, 0, 2));
  const int origin = vertex_at(cube, Vec3(0, 0, 0)), up = vertex_at(cube, Vec3(0, 0, 1)), far = vertex_at(cube, Vec3(1, 1, 1));
  const int cube_top = face_with(cube, Vec3(0, 0, 1), 1);
  const Contact_formation on_vertex({{Pc_type::v_f, origin, floor}});
  const auto v = height_conflict(cube, corner, on_vertex, {Pc_type::v_f, up, block_top});
  ASSERT_TRUE(v);
  EXPECT_NE(v->find("farther from that plane than 1 "), std::string::npos) << *v;
  EXPECT_TRUE(height_conflict(cube, corner, on_vertex, {Pc_type::f_f, cube_top, block_top}));
  const auto e = height_conflict(cube, corner, on_vertex, {Pc_type::v_e, far, top_edge});
  ASSERT_TRUE(e);
  EXPECT_NE(e->find("√(3)"), std::string::npos) << *e;
  EXPECT_FALSE(height_conflict(cube, corner, on_vertex, {Pc_type::v_f, far, wall}));
  EXPECT_FALSE(height_conflict(cube, corner, on_vertex, {Pc_type::v_f, up, block_bottom}));
  EXPECT_TRUE(height_conflict(cube, corner, on_vertex, {Pc_type::v_f, origin, block_bottom}));
  const Contact_formation on_edge({{Pc_type::e_f, edge_between(cube, Vec3(0, 0, 0), Vec3(1, 0, 0)), floor}});
  EXPECT_TRUE(height_conflict(cube, corner, on_edge, {Pc_type::v_f, vertex_at(cube, Vec3(0, 1, 1)), block_top}));
  EXPECT_FALSE(height_conflict(cube, corner, on_edge, {Pc_type::v_f, vertex_at(cube, Vec3(0, 1, 1)), wall}));

  const Polyhedron bar = make(box(0, 0, 0, 1, 1, 3), "bar"), table = make(box(-5, -5, -1, 5, 5, 0), "table");
  const int lower = vertex_at(table, Vec3(5, 5, -1));
  auto held = [&](const Polyhedron& p) {
    const int bottom = face_with(p, Vec3(0, 0, -1), 0);
    return std::vector<Contact_formation>{
        Contact_formation({{Pc_type::f_v, bottom, vertex_at(table, Vec3(5, 5, 0))}}),
        Contact_formation({{Pc_type::f_e, bottom, edge_between(table, Vec3(5, -5, 0), Vec3(5, 5, 0))}})};
  };
  for (const Contact_formation& cf : held(bar)) {
    EXPECT_TRUE(height_conflict(bar, table, cf, {Pc_type::f_v, face_with(bar, Vec3(0, 0, 1), 3), lower})) << to_string(cf);
    // The vertical edge reaches from the plane to 3 behind it: within reach.
    EXPECT_FALSE(height_conflict(bar, table, cf, {Pc_type::e_v, edge_between(bar, Vec3(0, 0, 0), Vec3(0, 0, 3)), lower}))
        << to_string(cf);
  }
  for (const Contact_formation& cf : held(cube))  // the cube's top vertex, 1 behind the plane: exactly within reach
    EXPECT_FALSE(height_conflict(cube, table, cf, {Pc_type::v_v, up, lower})) << to_string(cf);
}

// relax() answers proved_infeasible, with height_conflict's reason, for every target (that
// the convexity filter lets through) whose new PC height_conflict rules out. The cube turned about z
// by q = (2, 0, 0, 1) and moved by (4/5, 1/2, 0) stands on the corner's floor with its
// vertical edge over (0, 1) on the wall x = 0 (tests/graph/test_gcr.cpp derives it): its
// points stay at heights [0, 1] above the floor, the walls' top edges are at height 2.
TEST(RelaxFilters, RelaxProvesTheKeptContactHeights) {
  const Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube"), corner = make(ct::corner_block(), "corner");
  const Contact_body A(cube), B(corner);
  const Relax_start start(A, B, Pose(Quaternion(2, 0, 0, 1), Vec3(Rational(4, 5), Rational(1, 2), 0)));
  ASSERT_EQ(start.cf().size(), 2u);
  std::size_t by_height = 0;
  for (const auto& target : lcn_cfs(cube, corner, start.cf())) {
    std::optional<std::string> why;
    for (const auto& pc : target.pcs())
      if (!why && !start.cf().contains(pc)) why = height_conflict(cube, corner, start.cf(), pc);
    bool convex = true;  // the convexity filter answers first
    for (const auto& pc : target.pcs()) convex = convex && !convexity_conflict(cube, corner, pc);
    if (!why || !convex) continue;
    ++by_height;
    const Relax_result r = relax(start, target);
    EXPECT_EQ(r.status, Relax_status::proved_infeasible) << to_string(target);
    EXPECT_EQ(r.reason, *why) << to_string(target);
  }
  EXPECT_GT(by_height, 0u);
}

// height_conflict: a kept f-f fixes each point's height above B's face plane.
//  * The unit cube on the corner block's floor z = 0 (its bottom face, normal −z, on the
//    floor, normal +z): a cube point (x, y, z) is at height (0 − (−z))/1 = z, so the cube's
//    elements lie at heights in [0, 1]. The block's top face z = 2 and its top edge
//    (0,0,2)–(2,0,2) are at height 2: the cube's top vertex (0,0,1) (height 1) and every
//    cube element are below them. The wall x = 0 spans heights [0, 2] and the concave edge
//    (0,0,0)–(2,0,0) height 0: they overlap the cube's [0, 1] (the vertical edge at x = y = 0
//    reaches height 0). The block's outer bottom face z = −1 is at height −1, below the
//    cube's bottom vertex (0,0,0) at height 0. A CF without an f-f fixes no height.
//  * A floor with an irrational unit normal: B is the profile (2,−2), (−2,2), (0,4), (−4,4),
//    (−4,−4) over z ∈ [0, 1]; its face from (2,−2) to (−2,2) is the plane x + y = 0 with
//    normal (1, 1, 0), and the wall beyond its end rises to the vertex (0, 4, 0) at height
//    4/√2 = 2√2 above it. A = [0, L] × [0, 1]², its face x = 0 (normal −x) on that floor:
//    A's point (x, y, z) is at height x. The far vertex (L, 0, 0) is below 2√2 for L = 14/5
//    (L² = 196/25 < 8) and above it for L = 17/6 (L² = 289/36 > 8); the edge along x spans
//    [0, L], which holds 2√2 for L = 17/6 only.
TEST(RelaxFilters, HeightsKeptByAFaceOnAFace) {
  const Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube");
  const Polyhedron corner = make(ct::corner_block(), "corner");
  const int bottom = face_with(cube, Vec3(0, 0, -1), 0), floor = face_with(corner, Vec3(0, 0, 1), 0);
  const Contact_formation on_floor({{Pc_type::f_f, bottom, floor}});
  const int top_vertex = vertex_at(cube, Vec3(0, 0, 1)), low_vertex = vertex_at(cube, Vec3(0, 0, 0));
  const int vertical = edge_between(cube, Vec3(0, 0, 0), Vec3(0, 0, 1));
  const int block_top = face_with(corner, Vec3(0, 0, 1), 2), block_bottom = face_with(corner, Vec3(0, 0, -1), 1);
  const int top_edge = edge_between(corner, Vec3(0, 0, 2), Vec3(2, 0, 2));
  const int wall = face_with(corner, Vec3(1, 0, 0), 0), concave = edge_between(corner, Vec3(0, 0, 0), Vec3(2, 0, 0));
  const auto below_top = height_conflict(cube, corner, on_floor, {Pc_type::v_f, top_vertex, block_top});
  ASSERT_TRUE(below_top);
  EXPECT_NE(below_top->find("below"), std::string::npos) << *below_top;
  EXPECT_NE(below_top->find(to_string(Principal_contact{Pc_type::f_f, bottom, floor})), std::string::npos) << *below_top;
  EXPECT_TRUE(height_conflict(cube, corner, on_floor, {Pc_type::v_e, top_vertex, top_edge}));
  EXPECT_TRUE(height_conflict(cube, corner, on_floor, {Pc_type::f_f, face_with(cube, Vec3(0, 0, 1), 1), block_top}));
  EXPECT_FALSE(height_conflict(cube, corner, on_floor, {Pc_type::v_f, top_vertex, wall}));
  EXPECT_FALSE(height_conflict(cube, corner, on_floor, {Pc_type::e_e_touch, vertical, concave}));
  const auto above_bottom = height_conflict(cube, corner, on_floor, {Pc_type::v_f, low_vertex, block_bottom});
  ASSERT_TRUE(above_bottom);
  EXPECT_NE(above_bottom->find("above"), std::string::npos) << *above_bottom;
  const Contact_formation edge_on_wall({{Pc_type::e_e_touch, vertical, concave}});  // no point or plane kept
  EXPECT_FALSE(height_conflict(cube, corner, edge_on_wall, {Pc_type::v_f, top_vertex, block_top}));

  const Polyhedron slope = make(extrude({{2, -2}, {-2, 2}, {0, 4}, {-4, 4}, {-4, -4}}, 0, 1), "slope");
  const int slant = face_with(slope, Vec3(1, 1, 0), 0), peak = vertex_at(slope, Vec3(0, 4, 0));
  for (const auto& [L, far_side] : {std::pair<Rational, const char*>{Rational(14, 5), "below"}, {Rational(17, 6), "above"}}) {
    const Polyhedron bar = make(box(0, 0, 0, L, 1, 1), "bar");
    const Contact_formation on_slant({{Pc_type::f_f, face_with(bar, Vec3(-1, 0, 0), 0), slant}});
    const auto v = height_conflict(bar, slope, on_slant, {Pc_type::v_v, vertex_at(bar, Vec3(L, 0, 0)), peak});
    ASSERT_TRUE(v) << to_string(L);
    EXPECT_NE(v->find(far_side), std::string::npos) << *v;
    const int along = edge_between(bar, Vec3(0, 0, 0), Vec3(L, 0, 0));
    EXPECT_EQ(height_conflict(bar, slope, on_slant, {Pc_type::e_v, along, peak}).has_value(), L == Rational(14, 5));
  }
}

}  // namespace
}  // namespace cstate::test
