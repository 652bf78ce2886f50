// Property tests of detect(): the filtered path (box tree + interval filter + exact
// fallback) finds exactly the touching pairs of a brute-force exact evaluation of every
// element pair, on random rational poses built to touch; and the CF is unchanged when the
// whole scene is moved by a rational rigid motion (B's points mapped by g, pose g∘C).
// The brute force runs the same incidence predicates as the filtered path, so it checks the
// broad phase and the filter stages, not the predicates; test_detect_independent.cpp checks
// the classification itself against exact LPs that share no predicate with contact/.
#include "cstate/contact/detect.hpp"
#include "cstate/contact/internal/detect_internal.hpp"
#include "contact_poses.hpp"
#include "scenes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

using namespace cstate;
namespace T = cstate::test;

namespace {

Rational frac(long n, long d) { return Rational(n) / d; }

Quaternion random_quaternion(std::mt19937_64& g, int range) {
  std::uniform_int_distribution<int> c(-range, range);
  for (;;) {
    int w = c(g), x = c(g), y = c(g), z = c(g);
    if (w || x || y || z) return Quaternion(w, x, y, z);
  }
}

// Contact poses: a random rotation (often one of the 24 axis-aligned ones, so faces lie
// flush), then a translation putting a chosen element point of A exactly on a chosen point
// of B: A's lowest vertex along a face normal of B into that face plane at a point of the
// face's outer loop, or a vertex / edge point of A onto a vertex / edge point of B.
Pose contact_pose(const Polyhedron& a, const Polyhedron& b, std::mt19937_64& g) {
  static const int axis_aligned[][4] = {{1, 0, 0, 0}, {1, 0, 0, 1}, {0, 0, 0, 1}, {1, 0, 0, -1}, {1, 1, 0, 0},
                                        {0, 1, 0, 0}, {1, -1, 0, 0}, {1, 0, 1, 0}, {0, 0, 1, 0}, {1, 0, -1, 0},
                                        {1, 1, 1, 1}, {1, -1, -1, 1}, {0, 1, 1, 0}, {0, 1, 0, 1}};
  // One time in four the rotation has components up to ±3000: the moved integers then may
  // exceed the 128-bit stage, and intervals with GMP decide.
  Quaternion q = g() % 2 ? random_quaternion(g, g() % 2 ? 3000 : 4)
                         : [&] {
                             const int* c = axis_aligned[g() % std::size(axis_aligned)];
                             return Quaternion(c[0], c[1], c[2], c[3]);
                           }();
  return T::contact_pose_at(a, b, q, g);
}

struct Pair {
  const char* name;
  T::Mesh a, b;
};

std::vector<Pair> pairs() {
  return {{"cube/box", T::box(0, 0, 0, 1, 1, 1), T::box(0, 0, 0, 2, 2, 1)},
          {"L/L", T::l_block(), T::l_block()},
          {"cube/slot", T::box(0, 0, 0, 1, 1, 1), T::u_slot()},
          {"cube/plate", T::box(0, 0, 0, 1, 1, 1), T::plate_with_hole()},
          {"diamond/groove", T::diamond_prism(0, 2), T::v_groove(1)},
          {"spike/corner", T::spike(), T::corner_notch()}};
}

}  // namespace

TEST(DetectProperty, FilteredPairsEqualBruteForceExact) {
  std::mt19937_64 g(77);
  for (const auto& pr : pairs()) {
    Contact_body A(T::make(pr.a, "A")), B(T::make(pr.b, "B"));
    int contacts = 0, checked = 0, expansions = 0;
    std::uint64_t by128 = 0, by_intervals = 0;
    for (int k = 0; k < 1500; ++k) {
      const Pose pose = contact_pose(A.polyhedron(), B.polyhedron(), g);
      if (relation(A.body(), B.body(), pose) != Relation::touching) continue;
      ++checked;
      Detect_stats st;
      auto fast = internal::touching_pairs(A, B, pose, &st);
      by128 += st.int128_tests;
      by_intervals += st.candidate_pairs - st.int128_tests;
      auto slow = internal::touching_pairs_exhaustive(A, B, pose);
      ASSERT_EQ(Contact_formation(fast), Contact_formation(slow)) << pr.name << " at " << to_string(pose);
      const Detect_result r = detect(A, B, pose);
      ASSERT_EQ(r.status, Detect_status::contact);
      // Every PC of the CF is a touching pair of the brute force, or comes from one by the
      // concave rule: a non-degenerate PC that keeps one element of a degenerate touching
      // pair and replaces the other, non-convex, element by one of its incident faces.
      ASSERT_FALSE(r.cf.empty()) << pr.name << " at " << to_string(pose);
      for (const auto& pc : r.cf.pcs()) {
        const bool touching = std::find(slow.begin(), slow.end(), pc) != slow.end();
        const bool expanded = std::any_of(slow.begin(), slow.end(), [&](const Principal_contact& t) {
          if (!is_degenerate(t.type) || is_degenerate(pc.type)) return false;
          auto faces_of = [](const Polyhedron& p, const Element_ref& r) { return p.incident_faces(r); };
          auto has = [](const std::vector<int>& v, int f) { return std::find(v.begin(), v.end(), f) != v.end(); };
          const bool b_side = pc.a_ref() == t.a_ref() && pc.b_ref().kind == Element_kind::face &&
                              !B.polyhedron().is_convex(t.b_ref()) && has(faces_of(B.polyhedron(), t.b_ref()), pc.b);
          const bool a_side = pc.b_ref() == t.b_ref() && pc.a_ref().kind == Element_kind::face &&
                              !A.polyhedron().is_convex(t.a_ref()) && has(faces_of(A.polyhedron(), t.a_ref()), pc.a);
          return b_side || a_side;
        });
        ASSERT_TRUE(touching || expanded) << to_string(pc) << " in " << to_string(r.cf) << ", " << pr.name << " at "
                                          << to_string(pose);
        expansions += touching ? 0 : 1;
      }
      // Convex bodies that touch meet in one convex set S, and the only principal pair is
      // (smallest face of A containing S, smallest face of B containing S): one PC.
      if (A.polyhedron().is_convex() && B.polyhedron().is_convex()) {
        ASSERT_EQ(r.cf.size(), 1u) << to_string(r.cf) << ", " << pr.name << " at " << to_string(pose);
      }
      contacts += r.cf.size() > 1 ? 1 : 0;
    }
    EXPECT_GE(checked, 500) << pr.name;  // the generator must mostly produce contacts
    EXPECT_GT(by128, 0u) << pr.name;         // both stages are exercised: 128-bit for small
    EXPECT_GT(by_intervals, 0u) << pr.name;  // numbers, intervals + GMP for large rotations
    RecordProperty(std::string(pr.name) + " touching poses", checked);
    RecordProperty(std::string(pr.name) + " multi-PC CFs", contacts);
    RecordProperty(std::string(pr.name) + " concave-rule PCs", expansions);
  }
}

TEST(DetectProperty, CfInvariantUnderRigidMotionsOfTheScene) {
  // 25 contact poses per pair, each compared under 4 motions of the whole scene. The
  // comparison has power only if the poses differ: each pair's 25 poses must give at least
  // 5 different CFs (a generator stuck on one contact would not), and the motions must turn
  // the scene (random_quaternion(7) is the identity once in about 3000 draws).
  std::mt19937_64 g(91);
  int rotated = 0;
  for (const auto& pr : pairs()) {
    Contact_body A(T::make(pr.a, "A")), B(T::make(pr.b, "B"));
    std::vector<std::pair<Pose, Detect_result>> cases;
    std::set<Contact_formation> distinct;
    while (cases.size() < 25) {
      const Pose pose = contact_pose(A.polyhedron(), B.polyhedron(), g);
      Detect_result r = detect(A, B, pose);
      if (r.status == Detect_status::contact) {
        distinct.insert(r.cf);
        cases.emplace_back(pose, r);
      }
    }
    EXPECT_GE(distinct.size(), 5u) << pr.name;
    for (int m = 0; m < 4; ++m) {
      std::uniform_int_distribution<int> c(-30, 30), d(1, 11);
      const Pose gm(random_quaternion(g, 7), Vec3(frac(c(g), d(g)), frac(c(g), d(g)), frac(c(g), d(g))));
      if (!gm.rotation().is_identity()) ++rotated;
      T::Mesh moved = pr.b;
      for (auto& p : moved.points) p = gm.apply(p);
      Contact_body gB(T::make(moved, "gB"));
      for (const auto& [pose, r] : cases) {
        const Detect_result s = detect(A, gB, gm.compose(pose));
        ASSERT_EQ(s.status, r.status) << pr.name;
        ASSERT_EQ(to_string(s.cf), to_string(r.cf)) << pr.name << " at " << to_string(pose) << " moved by " << to_string(gm);
      }
    }
  }
  EXPECT_GE(rotated, 20);
}
