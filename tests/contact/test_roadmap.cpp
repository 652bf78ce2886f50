// The CF-compliant roadmap (roadmap.hpp) on scenes whose answers are derived by hand. Every
// path a test receives is certified again here.
#include "cstate/contact/roadmap.hpp"

#include "constraint_scenes.hpp"
#include "cstate/contact/certify.hpp"
#include "cstate/contact/io/json.hpp"
#include "cstate/contact/relax.hpp"
#include "cstate/kernel/error.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <string>

namespace cstate::test {
namespace {

using ct::edge_between;
using ct::face_with;

// The figures of a run (printed for the closing note; not asserted).
void print(const char* what, const Roadmap_stats& s) {
  std::cout << "[roadmap] " << what << ": " << s.samples << " samples (" << s.sample_calls << " sampling calls), "
            << s.edges_tried << " edges tried, " << s.edges_certified << " certified, " << s.components
            << " components, " << s.certify.segments << " segments certified\n";
}

// A found path: certified again, from `from` to `to`, every segment claiming `cf`.
void expect_joins(const Contact_body& A, const Contact_body& B, const Pose& from, const Pose& to,
                  const Contact_formation& cf, const Contact_path& path) {
  EXPECT_EQ(path.start, from);
  EXPECT_EQ(path.start_cf, cf);
  EXPECT_EQ(segment_start_poses(path).back(), to);
  for (const auto& s : path.segments) {
    EXPECT_EQ(s.cf, cf);
    EXPECT_EQ(s.final_cf(), cf);
  }
  const Certify_result c = certify(A, B, path);
  EXPECT_TRUE(c.certified) << (c.violation ? c.violation->message : "");
}

// The small cube [0,1/2]³ on plate_with_hole() (the plate [0,3]² × [0,1], the hole (1,2)²):
// at translation (x, y, 1) and no rotation its bottom square [x, x+1/2] × [y, y+1/2] lies on
// the plate's top face (z = 1); the CF is f-f(bottom, top) exactly when the square meets the
// top face — [0,3]² minus the open hole — in positive area (an edge or vertex of the top
// face under A's bottom is dominated by the f-f: principal rule), i.e. unless the square
// lies in the closed hole [1,2]², i.e. unless (x, y) ∈ [1, 3/2]² (or it leaves [0,3]²).
struct Hole_scene {
  Polyhedron small = make(box(0, 0, 0, Rational(1, 2), Rational(1, 2), Rational(1, 2)), "small");
  Polyhedron plate = make(plate_with_hole(), "plate");
  Contact_body A{small}, B{plate};
  Contact_formation ff{{{Pc_type::f_f, face_with(small, Vec3(0, 0, -1), 0), face_with(plate, Vec3(0, 0, 1), 1)}}};
  static Pose at(Rational x, Rational y) { return Pose(Quaternion(), Vec3(std::move(x), std::move(y), 1)); }
  // The two poses of Connect.TheStraightLineOverAHoleIsNotFound: the straight line y = 5/4
  // passes x ∈ [1, 3/2], where the square is in the hole (separated).
  Pose p0 = at(Rational(1, 4), Rational(5, 4)), p1 = at(Rational(9, 4), Rational(5, 4));
};

// The unit cube on the table [−5,5]² × [−1,0]: f-f(bottom, top). From (−3,−3,0) unrotated to
// (3,2,0) after a quarter turn about z (q = (1,0,0,1)). connect()'s straight line (relax.hpp):
// for f-f the translation set at every rotation is {t_z = 0} (particular solution 0), so the
// body origin — the cube corner (0,0,0) — moves on the straight segment between the two
// translations while the cube turns about it; the segment lies in [−3,3]² and every point of
// the bottom square is within √2 of that corner, so the square stays inside [−3−√2, 3+√2]²,
// strictly inside the table top: f-f throughout. One segment (w = 1 ≠ 0), no samples.
TEST(Roadmap, TheStraightLineServesAFlatCubeOnATable) {
  const Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube"), table = make(box(-5, -5, -1, 5, 5, 0), "table");
  const Contact_body A(cube), B(table);
  const Contact_formation ff({{Pc_type::f_f, face_with(cube, Vec3(0, 0, -1), 0), face_with(table, Vec3(0, 0, 1), 0)}});
  const Pose p0(Quaternion(), Vec3(-3, -3, 0)), p1(Quaternion(1, 0, 0, 1), Vec3(3, 2, 0));
  ASSERT_EQ(detect(A, B, p0).cf, ff);
  ASSERT_EQ(detect(A, B, p1).cf, ff);
  const Roadmap_result r = plan_in_cf(A, B, p0, p1);
  ASSERT_EQ(r.status, Roadmap_status::found) << r.reason;
  EXPECT_TRUE(r.stats.straight_line);
  EXPECT_EQ(r.stats.samples, 0u);
  EXPECT_EQ(r.stats.edges_tried, 1u);
  EXPECT_EQ(r.stats.edges_certified, 1u);
  EXPECT_EQ(r.stats.components, 1u);
  EXPECT_EQ(r.path.segments.size(), 1u);
  expect_joins(A, B, p0, p1, ff, r.path);
  // And back: the same planner from p1 to p0.
  const Roadmap_result back = plan_in_cf(A, B, p1, p0);
  ASSERT_EQ(back.status, Roadmap_status::found) << back.reason;
  expect_joins(A, B, p1, p0, ff, back.path);
}

// Across the hole. A detour exists (derived with the rule above): the corner path
// (1/4,5/4) → (1/4,1/4) → (9/4,1/4) → (9/4,5/4) keeps x = 1/4 < 1 on the first leg, y = 1/4 < 1
// on the second, x = 9/4 > 3/2 on the third: never in [1,3/2]², so connect() certifies each
// leg (checked first). The roadmap's local planner (connect without waypoints: its samples
// are the detours) cannot join p0 and p1 directly; the roadmap must find some certified way
// round.
TEST(Roadmap, FindsAWayAroundTheHole) {
  const Hole_scene s;
  ASSERT_EQ(detect(s.A, s.B, s.p0).cf, s.ff);
  ASSERT_EQ(detect(s.A, s.B, s.p1).cf, s.ff);
  Connect_options local;
  local.waypoints = false;
  ASSERT_FALSE(connect(s.A, s.B, s.p0, s.p1, local).found);
  const Pose w1 = Hole_scene::at(Rational(1, 4), Rational(1, 4)), w2 = Hole_scene::at(Rational(9, 4), Rational(1, 4));
  EXPECT_TRUE(connect(s.A, s.B, s.p0, w1).found);
  EXPECT_TRUE(connect(s.A, s.B, w1, w2).found);
  EXPECT_TRUE(connect(s.A, s.B, w2, s.p1).found);

  const Roadmap_result r = plan_in_cf(s.A, s.B, s.p0, s.p1);
  print("hole p0 -> p1", r.stats);
  ASSERT_EQ(r.status, Roadmap_status::found) << r.reason;
  EXPECT_FALSE(r.stats.straight_line);
  EXPECT_GT(r.stats.samples, 0u);
  EXPECT_GE(r.stats.edges_certified, 2u);  // at least one node between from and to
  EXPECT_LE(r.stats.edges_tried, Roadmap_options{}.max_edge_attempts);
  EXPECT_LE(r.stats.samples, Roadmap_options{}.max_samples);
  EXPECT_GE(r.path.segments.size(), 2u);
  // The last edge enters p1, which is older than every sample: the roadmap keeps an edge in
  // the direction connect() built it (older node to newer), so this one is used reversed.
  EXPECT_TRUE(r.path.segments.back().reversed);
  expect_joins(s.A, s.B, s.p0, s.p1, s.ff, r.path);
  // The reverse query is answered too.
  const Roadmap_result back = plan_in_cf(s.A, s.B, s.p1, s.p0);
  print("hole p1 -> p0", back.stats);
  ASSERT_EQ(back.status, Roadmap_status::found) << back.reason;
  expect_joins(s.A, s.B, s.p1, s.p0, s.ff, back.path);
}

// The same seed gives the same path, bit for bit (its cstate-path/1 text) and the same stats.
TEST(Roadmap, IsDeterministicForASeed) {
  const Hole_scene s;
  Roadmap_options o;
  o.seed = 7;
  const Roadmap_result r1 = plan_in_cf(s.A, s.B, s.p0, s.p1, o), r2 = plan_in_cf(s.A, s.B, s.p0, s.p1, o);
  print("hole, seed 7", r1.stats);
  ASSERT_EQ(r1.status, Roadmap_status::found) << r1.reason;
  ASSERT_EQ(r2.status, Roadmap_status::found) << r2.reason;
  EXPECT_EQ(to_json(r1.path).dump(), to_json(r2.path).dump());
  EXPECT_EQ(r1.stats.samples, r2.stats.samples);
  EXPECT_EQ(r1.stats.edges_tried, r2.stats.edges_tried);
  EXPECT_EQ(r1.stats.edges_certified, r2.stats.edges_certified);
  expect_joins(s.A, s.B, s.p0, s.p1, s.ff, r1.path);
}

// Budgets: one edge attempt is the straight line only (it fails: see above); no samples
// leaves the roadmap {p0, p1} with the failed straight line and nothing else to try; an edge
// budget of 0 tries nothing. Each ends not_found_within_budget, saying which budget.
TEST(Roadmap, BudgetExhaustionIsReportedAsNotFound) {
  const Hole_scene s;
  Roadmap_options one_edge;
  one_edge.max_edge_attempts = 1;
  const Roadmap_result r1 = plan_in_cf(s.A, s.B, s.p0, s.p1, one_edge);
  EXPECT_EQ(r1.status, Roadmap_status::not_found_within_budget);
  EXPECT_EQ(r1.stats.edges_tried, 1u);
  EXPECT_EQ(r1.stats.edges_certified, 0u);
  EXPECT_NE(r1.reason.find("edge budget"), std::string::npos) << r1.reason;
  EXPECT_NE(r1.reason.find("not joined within budget"), std::string::npos) << r1.reason;
  EXPECT_TRUE(r1.path.segments.empty());

  Roadmap_options no_samples;
  no_samples.max_samples = 0;
  const Roadmap_result r2 = plan_in_cf(s.A, s.B, s.p0, s.p1, no_samples);
  EXPECT_EQ(r2.status, Roadmap_status::not_found_within_budget);
  EXPECT_EQ(r2.stats.samples, 0u);
  EXPECT_EQ(r2.stats.edges_tried, 1u);  // the failed pair is not tried twice
  EXPECT_EQ(r2.stats.components, 2u);
  EXPECT_NE(r2.reason.find("sample budget"), std::string::npos) << r2.reason;

  Roadmap_options nothing;
  nothing.max_edge_attempts = 0;
  const Roadmap_result r3 = plan_in_cf(s.A, s.B, s.p0, s.p1, nothing);
  EXPECT_EQ(r3.status, Roadmap_status::not_found_within_budget);
  EXPECT_EQ(r3.stats.edges_tried, 0u);
  EXPECT_NE(r3.reason.find("edge budget is 0"), std::string::npos) << r3.reason;
}

// Poses in different CFs (flat f-f and tilted onto the bottom edge x = 1, e-f: q = (2,0,1,0),
// t = (2/5,0,4/5), see test_relax.cpp), or not in contact, are refused naming both states.
TEST(Roadmap, PosesOfDifferentCfsAreRefused) {
  const Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube"), table = make(box(-5, -5, -1, 5, 5, 0), "table");
  const Contact_body A(cube), B(table);
  const Pose flat, tilted(Quaternion(2, 0, 1, 0), Vec3(Rational(2, 5), 0, Rational(4, 5)));
  const std::string ff = to_string(detect(A, B, flat).cf), ef = to_string(detect(A, B, tilted).cf);
  ASSERT_NE(ff, ef);
  try {
    plan_in_cf(A, B, flat, tilted);
    FAIL() << "two CFs accepted";
  } catch (const Input_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(ff), std::string::npos) << m;
    EXPECT_NE(m.find(ef), std::string::npos) << m;
  }
  try {
    plan_in_cf(A, B, Pose(Quaternion(), Vec3(0, 0, 1)), Pose(Quaternion(), Vec3(1, 0, 1)));
    FAIL() << "separated poses accepted";
  } catch (const Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("separated"), std::string::npos) << e.what();
  }
  EXPECT_THROW(cf_regions(A, B, detect(A, B, flat).cf, {flat, tilted}), Input_error);
  EXPECT_THROW(cf_regions(A, B, Contact_formation(), {flat}), Precondition_error);
}

// Regions: p0, p2 = (1/4, 1) and p1 on the hole plate. p0 → p2 keeps x = 1/4 (joined by the
// straight line). p2 → p1: the corner passes (1/4 + 2σ, 1 + σ/4); at σ = 1/2 it is at
// (5/4, 9/8) ∈ [1,3/2]²: in the hole; p0 → p1 too (y = 5/4). So without samples p1 is "not
// joined within budget" (label 1) — not a different region: with samples the roadmap joins
// all three (the detour above), with certified joins from p0.
TEST(Roadmap, CfRegionsLabelsWhatItJoined) {
  const Hole_scene s;
  const Pose p2 = Hole_scene::at(Rational(1, 4), Rational(1));
  ASSERT_EQ(detect(s.A, s.B, p2).cf, s.ff);
  const std::vector<Pose> poses{s.p0, p2, s.p1};
  Roadmap_options none;
  none.max_samples = 0;
  const Cf_regions_result r0 = cf_regions(s.A, s.B, s.ff, poses, none);
  EXPECT_EQ(r0.label, (std::vector<std::size_t>{0, 0, 1}));
  EXPECT_EQ(r0.labels, 2u);
  EXPECT_EQ(r0.stats.edges_tried, 3u);
  EXPECT_EQ(r0.stats.edges_certified, 1u);
  ASSERT_TRUE(r0.joins[1].has_value());
  expect_joins(s.A, s.B, s.p0, p2, s.ff, *r0.joins[1]);
  EXPECT_FALSE(r0.joins[0].has_value());
  EXPECT_FALSE(r0.joins[2].has_value());

  const Cf_regions_result r = cf_regions(s.A, s.B, s.ff, poses);
  print("cf_regions", r.stats);
  EXPECT_EQ(r.label, (std::vector<std::size_t>{0, 0, 0}));
  EXPECT_EQ(r.labels, 1u);
  EXPECT_GT(r.stats.samples, 0u);
  for (std::size_t i = 1; i < poses.size(); ++i) {
    ASSERT_TRUE(r.joins[i].has_value()) << i;
    expect_joins(s.A, s.B, s.p0, poses[i], s.ff, *r.joins[i]);
  }
}

}  // namespace
}  // namespace cstate::test
