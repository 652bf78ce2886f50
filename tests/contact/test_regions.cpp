// Region invariants (contact/regions.hpp): the crossing sense of e-e-cross, the sense of e-e-touch.
#include "cstate/contact/regions.hpp"

#include "constraint_scenes.hpp"
#include "cstate/contact/detect.hpp"
#include "cstate/contact/relax.hpp"
#include "cstate/contact/sampling.hpp"

#include <gtest/gtest.h>

namespace cstate::test {
namespace {

using ct::edge_between;
using ct::face_with;

// The unit cube and the table [−5,5]² × [−1,0]; the table's top edge x = 5 runs along y
// between the top face (normal (0,0,1)) and the side x = 5 (normal (1,0,0)): g_B =
// (|n₂|² − n₁·n₂) n₁ + (|n₁|² − n₁·n₂) n₂ = (1, 0, 1) — the sense is the sign of
// (R u_A × u_B)·(1,0,1). Exact samples of e-e-cross(cube bottom edge along x, that table
// edge) come in both senses (the cube's edge crosses the table's from the left or from the
// right, seen along the contact normal); two samples of opposite sense are never joined by
// connect() (a certified CF-compliant path would contradict the invariant), and each
// sample's sense is ±1 (B's edge is convex) and equals the sign computed here by hand.
TEST(Regions, CrossingSensesSplitAnEdgeEdgeCf) {
  const Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube"), table = make(box(-5, -5, -1, 5, 5, 0), "table");
  const Contact_body A(cube), B(table);
  const int ea = edge_between(cube, Vec3(0, 0, 0), Vec3(1, 0, 0));
  const int eb = edge_between(table, Vec3(5, -5, 0), Vec3(5, 5, 0));
  const Principal_contact pc{Pc_type::e_e_cross, ea, eb};
  const Contact_formation cf({pc});
  Sample_options so;
  so.count = 24;
  so.seed = 7;
  const Sample_result r = sample_cf(A, B, cf, so);
  ASSERT_EQ(r.status, Sample_status::found) << r.reason;
  std::vector<Pose> plus, minus;
  for (const auto& p : r.samples) {
    ASSERT_EQ(detect(A, B, p).cf, cf);
    const int s = crossing_sense(cube, table, pc, p);
    const Vec3 c = cross(p.apply_to_vector(cube.edge_direction(ea)), table.edge_direction(eb));
    EXPECT_EQ(s, sgn(dot(c, Vec3(1, 0, 1))));
    ASSERT_NE(s, 0);
    (s > 0 ? plus : minus).push_back(p);
    EXPECT_EQ(region_signature(cube, table, cf, p), std::vector<int>{s});
  }
  ASSERT_FALSE(plus.empty());
  ASSERT_FALSE(minus.empty());
  for (std::size_t i = 0; i < std::min<std::size_t>(3, std::min(plus.size(), minus.size())); ++i) {
    EXPECT_TRUE(proved_different_regions(cube, table, cf, plus[i], minus[i]).has_value());
    EXPECT_FALSE(connect(A, B, plus[i], minus[i]).found) << "a path between opposite senses";
  }
  if (plus.size() > 1) {
    EXPECT_FALSE(proved_different_regions(cube, table, cf, plus[0], plus[1]).has_value());
  }
  // Other PC types carry no sense.
  EXPECT_EQ(crossing_sense(cube, table, {Pc_type::f_f, face_with(cube, Vec3(0, 0, -1), 0), face_with(table, Vec3(0, 0, 1), 0)},
                           Pose()),
            0);
}

// The cube's bottom edge (0,0,0)–(1,0,0), u_A = (1,0,0), along the table's top edge x = −5,
// u_B = (0,10,0) (from (−5,−5,0) to (−5,5,0)). Two poses of e-e-touch found by the cube's
// growth: q = (2,1,1,2) (|q|² = 10) and q = (2,1,−1,−2), with R u_A = (w²+x²−y²−z², 2(xy+wz),
// 2(xz−wy))/|q|²: (4+1−1−4, 2(1+4), 2(2−2))/10 = (0,1,0) and (0, 2(−1−4), 2(−2+2))/10 =
// (0,−1,0). So (R u_A)·u_B = 10 and −10: the edges run the same way at one pose and opposite
// ways at the other; the two are a half turn about z apart, and no rotation that keeps the
// edges parallel turns one into the other, so connect() cannot join them.
TEST(Regions, ParallelEdgesRunTheSameWayOrOppositeWays) {
  const Polyhedron cube = make(box(0, 0, 0, 1, 1, 1), "cube"), table = make(box(-5, -5, -1, 5, 5, 0), "table");
  const Contact_body A(cube), B(table);
  const int ea = edge_between(cube, Vec3(0, 0, 0), Vec3(1, 0, 0));
  const int eb = edge_between(table, Vec3(-5, -5, 0), Vec3(-5, 5, 0));
  const Principal_contact pc{Pc_type::e_e_touch, ea, eb};
  const Contact_formation cf({pc});
  const Pose same = parse_pose("q=2,1,1,2 t=-5,0,0"), opposite = parse_pose("q=2,1,-1,-2 t=-5,-1/3,0");
  ASSERT_EQ(detect(A, B, same).cf, cf);
  ASSERT_EQ(detect(A, B, opposite).cf, cf);
  const int sign_b = sgn(table.edge_direction(eb).y);  // the table's edge may run either way
  EXPECT_EQ(parallel_sense(cube, table, pc, same), sign_b);
  EXPECT_EQ(parallel_sense(cube, table, pc, opposite), -sign_b);
  EXPECT_EQ(region_signature(cube, table, cf, same), std::vector<int>{sign_b});
  const auto why = proved_different_regions(cube, table, cf, same, opposite);
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("opposite ways"), std::string::npos) << *why;
  EXPECT_FALSE(connect(A, B, same, opposite).found);
  // Poses of one sense: nothing proved (a slide along the edge joins them).
  EXPECT_FALSE(proved_different_regions(cube, table, cf, same, parse_pose("q=2,1,1,2 t=-5,1,0")).has_value());
  EXPECT_EQ(parallel_sense(cube, table, {Pc_type::e_e_cross, ea, eb}, same), 0);
}

}  // namespace
}  // namespace cstate::test
