// Adversarial test of detect()'s staged pair tests (box tree, checked 128-bit integers with
// lazily placed elements, intervals, GMP): exact contact poses moved by tiny offsets
// 0, ±2^-40, ±2^-44, …, ±2^-60 along a face normal of B, an edge direction of B and a random
// rational direction. At every pose that does not penetrate, the touching pairs of the staged
// path equal the GMP-only brute force (internal::touching_pairs_exhaustive, every element
// pair); and detect() agrees with relation(). Rotations are small (the 128-bit stage runs)
// or large (intervals and GMP run).
#include "cstate/contact/detect.hpp"
#include "cstate/contact/internal/detect_internal.hpp"
#include "contact_poses.hpp"
#include "scenes.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace cstate;
namespace T = cstate::test;

namespace {

Rational frac(long n, long d) { return Rational(n) / d; }
Rational pow2(int k) {  // 2^-k
  Rational r(1);
  for (int i = 0; i < k; ++i) r /= 2;
  return r;
}

Quaternion random_quaternion(std::mt19937_64& g, int range) {
  std::uniform_int_distribution<int> c(-range, range);
  for (;;) {
    int w = c(g), x = c(g), y = c(g), z = c(g);
    if (w || x || y || z) return Quaternion(w, x, y, z);
  }
}


struct Pair {
  const char* name;
  T::Mesh a, b;
};

}  // namespace

TEST(DetectAdversarial, NearContactsEqualGmpBruteForce) {
  const std::vector<Pair> pairs = {{"cube/box", T::box(0, 0, 0, 1, 1, 1), T::box(0, 0, 0, 2, 2, 1)},
                                   {"L/L", T::l_block(), T::l_block()},
                                   {"cube/slot", T::box(0, 0, 0, 1, 1, 1), T::u_slot()},
                                   {"diamond/groove", T::diamond_prism(0, 2), T::v_groove(1)}};
  std::mt19937_64 g(2026);
  std::uint64_t checked = 0, touching = 0, separated = 0, by128 = 0, by_intervals = 0;
  for (const auto& pr : pairs) {
    Contact_body A(T::make(pr.a, "A")), B(T::make(pr.b, "B"));
    const Polyhedron& pb = B.polyhedron();
    for (int k = 0; k < 40; ++k) {
      const Quaternion q = k % 4 == 3 ? random_quaternion(g, 3000) : random_quaternion(g, k % 2 ? 6 : 1);
      const Pose base = T::contact_pose_at(A.polyhedron(), pb, q, g);
      const auto& f = pb.faces()[g() % pb.faces().size()];
      const int e = static_cast<int>(g() % pb.edges().size());
      const Vec3 dirs[] = {f.normal, pb.edge_target(e) - pb.edge_source(e),
                           Vec3(frac(static_cast<long>(g() % 7) - 3, 1), frac(static_cast<long>(g() % 7) - 3, 1), 1)};
      for (const Vec3& d : dirs)
        for (int ex = 40; ex <= 60; ex += 4)
          for (int s : {-1, 0, 1}) {
            if (s == 0 && ex != 40) continue;
            const Pose pose(q, base.translation() + (Rational(s) * pow2(ex)) * d);
            const Relation rel = relation(A.body(), B.body(), pose);
            const Detect_result r = detect(A, B, pose);
            ++checked;
            if (rel == Relation::penetrating) {
              ASSERT_EQ(r.status, Detect_status::penetrating) << pr.name << " at " << to_string(pose);
              continue;
            }
            Detect_stats st;
            const auto fast = internal::touching_pairs(A, B, pose, &st);
            by128 += st.int128_tests;
            by_intervals += st.candidate_pairs - st.int128_tests;
            const auto slow = internal::touching_pairs_exhaustive(A, B, pose);
            ASSERT_EQ(Contact_formation(fast), Contact_formation(slow)) << pr.name << " at " << to_string(pose);
            if (rel == Relation::separated) {
              ++separated;
              ASSERT_EQ(r.status, Detect_status::separated);
              ASSERT_TRUE(slow.empty()) << pr.name << " at " << to_string(pose);
            } else {
              ++touching;
              ASSERT_EQ(r.status, Detect_status::contact);
              ASSERT_FALSE(slow.empty()) << pr.name << " at " << to_string(pose);
            }
          }
    }
  }
  EXPECT_GE(touching, 200u);
  EXPECT_GE(separated, 200u);
  EXPECT_GT(by128, 0u);
  EXPECT_GT(by_intervals, 0u);
  RecordProperty("poses", static_cast<int>(checked));
  RecordProperty("touching", static_cast<int>(touching));
  RecordProperty("separated", static_cast<int>(separated));
}

// Poses whose numbers are beyond double range: the interval stage cannot even place the
// faces (every component of a rotated normal is an infinite interval, so no projection axis
// is certainly nonzero); detect falls back to the exact test for every pair instead of
// failing (it reported "internal error: Undecidable conversion" before). The unit cube turned
// about x by q = (10^400, 1, 0, 0) — an angle of 2·10^-400 — lifts its edge y = 1 by
// sin θ > 0 and keeps the edge y = 0, z = 0 (along x) on the table top z = 0: every other
// point is above the plane, so the CF is that edge on the top face.
TEST(DetectAdversarial, NumbersBeyondDoubleRangeAreDecidedExactly) {
  const Polyhedron cube = T::make(T::box(0, 0, 0, 1, 1, 1), "cube"), table = T::make(T::box(-5, -5, -1, 5, 5, 0), "table");
  const Contact_body A(cube), B(table);
  Integer w;
  mpz_ui_pow_ui(w.get_mpz_t(), 10, 400);
  const Pose pose(Quaternion(w, Integer(1), Integer(0), Integer(0)), Vec3());
  const Detect_result d = detect(A, B, pose);
  ASSERT_EQ(d.status, Detect_status::contact);
  int edge = -1, top = -1;
  for (std::size_t e = 0; e < cube.edges().size(); ++e)
    if (cube.edge_source(static_cast<int>(e)).y == 0 && cube.edge_source(static_cast<int>(e)).z == 0 &&
        cube.edge_target(static_cast<int>(e)).y == 0 && cube.edge_target(static_cast<int>(e)).z == 0)
      edge = static_cast<int>(e);
  for (std::size_t f = 0; f < table.faces().size(); ++f)
    if (table.face(static_cast<int>(f)).normal == Vec3(0, 0, 1)) top = static_cast<int>(f);
  EXPECT_EQ(d.cf, Contact_formation({{Pc_type::e_f, edge, top}}));
}

// The bit bound of the unchecked 128-bit placement (detect.cpp, Lazy_world_128): exact
// contact poses with translations offset by 2^-k for every k from 1 to 60 and rotations from
// small to large quaternions, so the frame's integers grow one bit at a time across the
// bound (unchecked placement below it, checked above, GMP after an overflow). The touching
// pairs equal the GMP-only brute force at every pose.
TEST(DetectAdversarial, PlacementBitBoundIsCrossedOneBitAtATime) {
  const std::vector<Pair> pairs = {{"cube/box", T::box(0, 0, 0, 1, 1, 1), T::box(0, 0, 0, 2, 2, 1)},
                                   {"diamond/groove", T::diamond_prism(0, 2), T::v_groove(1)}};
  std::mt19937_64 g(777);
  // mixed: queries where some pairs were decided on 128 bits and then one overflowed, after
  // which the rest of the query skips that stage (intervals, then GMP; detect.cpp).
  std::uint64_t checked = 0, by128 = 0, gmp = 0, mixed = 0;
  for (const auto& pr : pairs) {
    Contact_body A(T::make(pr.a, "A")), B(T::make(pr.b, "B"));
    const Polyhedron& pb = B.polyhedron();
    for (int range : {1, 6, 100, 3000, 100000}) {
      const Quaternion q = random_quaternion(g, range);
      const Pose base = T::contact_pose_at(A.polyhedron(), pb, q, g);
      const auto& f = pb.faces()[g() % pb.faces().size()];
      for (int ex = 1; ex <= 60; ++ex)
        for (int s : {-1, 1}) {
          const Pose pose(q, base.translation() + (Rational(s) * pow2(ex)) * f.normal);
          if (relation(A.body(), B.body(), pose) == Relation::penetrating) continue;
          Detect_stats st;
          const auto fast = internal::touching_pairs(A, B, pose, &st);
          by128 += st.int128_tests;
          gmp += st.gmp_tests;
          if (st.int128_tests > 0 && st.int128_tests < st.candidate_pairs) ++mixed;
          ASSERT_EQ(Contact_formation(fast), Contact_formation(internal::touching_pairs_exhaustive(A, B, pose)))
              << pr.name << " at " << to_string(pose);
          ++checked;
        }
    }
  }
  EXPECT_GE(checked, 200u);
  EXPECT_GT(by128, 0u);
  EXPECT_GT(gmp, 0u);
  EXPECT_GT(mixed, 0u);
}
