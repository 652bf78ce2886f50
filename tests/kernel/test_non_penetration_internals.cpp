// Unit tests of the kernel's internal helpers behind relation() (and shared with contact/):
// Box_tree (internal/box_tree.hpp), lcm_of_denominators / scaled_to_integer
// (internal/integer_scaling.hpp), Int128 (internal/int128.hpp). Expected values by hand or
// by brute force over all pairs.
#include "cstate/kernel/internal/box_tree.hpp"
#include "cstate/kernel/internal/int128.hpp"
#include "cstate/kernel/internal/integer_scaling.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace {

using cstate::Integer;
using cstate::Rational;
using cstate::Vec3;
using cstate::internal::Box3;
using cstate::internal::Box_tree;
using cstate::internal::Int128;

Box3 box(double x0, double y0, double z0, double x1, double y1, double z1) {
  Box3 b;
  b.lo = {x0, y0, z0};
  b.hi = {x1, y1, z1};
  return b;
}

std::vector<Box3> random_boxes(std::mt19937_64& g, int n) {
  std::uniform_int_distribution<int> c(0, 40), s(0, 6);
  std::vector<Box3> out;
  for (int i = 0; i < n; ++i) {
    const double x = c(g), y = c(g), z = c(g);
    out.push_back(box(x, y, z, x + s(g), y + s(g), z + s(g)));  // integers: touching is exact
  }
  return out;
}

// Closed boxes: sharing a face, an edge or a corner counts as meeting; a gap of any size
// does not. [0,1]³ and [1,2]×[0,1]×[0,1] share the face x = 1; [1,2]³ shares the corner
// (1,1,1); [1+2^-40, 2]×[0,1]² is apart by 2^-40.
TEST(BoxTree, OverlapIsClosed) {
  const Box3 unit = box(0, 0, 0, 1, 1, 1);
  EXPECT_TRUE(cstate::internal::overlap(unit, box(1, 0, 0, 2, 1, 1)));
  EXPECT_TRUE(cstate::internal::overlap(unit, box(1, 1, 1, 2, 2, 2)));
  EXPECT_FALSE(cstate::internal::overlap(unit, box(1 + 0x1p-40, 0, 0, 2, 1, 1)));
  EXPECT_FALSE(cstate::internal::overlap(unit, box(0, 0, -2, 1, 1, -0x1p-40)));
}

// query() returns exactly the items whose boxes meet the query box (brute force), for
// several leaf sizes, and nothing on an empty tree.
TEST(BoxTree, QueryEqualsBruteForce) {
  std::mt19937_64 g(42);
  const std::vector<Box3> boxes = random_boxes(g, 300);
  EXPECT_EQ(Box_tree().size(), 0u);
  int calls = 0;
  Box_tree().query(box(0, 0, 0, 1, 1, 1), [&](int) { ++calls; });
  EXPECT_EQ(calls, 0);
  for (int leaf : {1, 2, 4, 16}) {
    const Box_tree tree(boxes, leaf);
    for (const Box3& q : random_boxes(g, 50)) {
      std::vector<int> got, want;
      tree.query(q, [&](int i) { got.push_back(i); });
      for (int i = 0; i < static_cast<int>(boxes.size()); ++i)
        if (cstate::internal::overlap(boxes[static_cast<std::size_t>(i)], q)) want.push_back(i);
      std::sort(got.begin(), got.end());
      EXPECT_EQ(got, want) << "leaf size " << leaf;
    }
  }
}

// for_each_pair() with an identity "move" returns exactly the meeting pairs (each once);
// with a move that shifts A's boxes by +100 in x (node and item boxes alike) it returns
// the pairs of the shifted boxes; returning true from f stops it at once.
TEST(BoxTree, DualTraversalEqualsBruteForce) {
  std::mt19937_64 g(7);
  const std::vector<Box3> a = random_boxes(g, 120), b = random_boxes(g, 90);
  const Box_tree ta(a, 2), tb(b, 2);
  for (double shift : {0.0, 100.0, 20.0}) {
    auto moved = [&](Box3 x) {
      x.lo[0] += shift;
      x.hi[0] += shift;
      return x;
    };
    std::vector<Box3> node_boxes;
    for (const auto& n : ta.nodes()) node_boxes.push_back(moved(n.box));
    std::vector<Box3> item_boxes;
    for (const Box3& x : a) item_boxes.push_back(moved(x));
    std::vector<std::pair<int, int>> stack, got, want;
    const bool stopped = Box_tree::for_each_pair(
        ta, tb, [&](int n) -> const Box3& { return node_boxes[static_cast<std::size_t>(n)]; },
        [&](int i) -> const Box3& { return item_boxes[static_cast<std::size_t>(i)]; },
        [&](int i, int j) {
          got.emplace_back(i, j);
          return false;
        },
        stack);
    EXPECT_FALSE(stopped);
    for (int i = 0; i < static_cast<int>(a.size()); ++i)
      for (int j = 0; j < static_cast<int>(b.size()); ++j)
        if (cstate::internal::overlap(item_boxes[static_cast<std::size_t>(i)], b[static_cast<std::size_t>(j)]))
          want.emplace_back(i, j);
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, want) << "shift " << shift;
    if (shift == 0.0) {
      EXPECT_FALSE(want.empty());
    }
    if (shift == 100.0) {
      EXPECT_TRUE(want.empty());  // x in [100, 146] against x in [0, 46]
    }
    if (!want.empty()) {
      int calls = 0;
      EXPECT_TRUE(Box_tree::for_each_pair(
          ta, tb, [&](int n) -> const Box3& { return node_boxes[static_cast<std::size_t>(n)]; },
          [&](int i) -> const Box3& { return item_boxes[static_cast<std::size_t>(i)]; },
          [&](int, int) { return ++calls == 1; }, stack));
      EXPECT_EQ(calls, 1);
    }
  }
}

// lcm(den(1/6), den(3/4), den(5), den(-7/10)) = lcm(6, 4, 1, 10) = 60; scaled by 60:
// 10, 45, 300, -42. Over Vec3s: (1/2, 1/3, 0), (2/9, 1, -1/4) -> lcm(2, 3, 9, 4) = 36.
TEST(IntegerScaling, LcmAndScale) {
  const std::vector<Rational> r = {Rational(1) / 6, Rational(3) / 4, Rational(5), Rational(-7) / 10};
  const Integer L = cstate::internal::lcm_of_denominators(r);
  EXPECT_EQ(L, 60);
  EXPECT_EQ(cstate::internal::scaled_to_integer(r[0], L), 10);
  EXPECT_EQ(cstate::internal::scaled_to_integer(r[1], L), 45);
  EXPECT_EQ(cstate::internal::scaled_to_integer(r[2], L), 300);
  EXPECT_EQ(cstate::internal::scaled_to_integer(r[3], L), -42);
  const std::vector<Vec3> v = {Vec3(Rational(1) / 2, Rational(1) / 3, 0), Vec3(Rational(2) / 9, 1, Rational(-1) / 4)};
  const Integer M = cstate::internal::lcm_of_denominators(v);
  EXPECT_EQ(M, 36);
  const auto s = cstate::internal::scaled_to_integer(v[1], M);
  EXPECT_EQ(s[0], 8);
  EXPECT_EQ(s[1], 36);
  EXPECT_EQ(s[2], -9);
  EXPECT_EQ(cstate::internal::lcm_of_denominators(std::vector<Rational>{}), 1);
}

// to_int128 converts up to the requested bits (2^62 − 1 fits 62 bits, 2^62 does not; with
// 100 bits, ±(2^99 + 12345) round-trips through products: (2^99 + 12345) · 2 − 2^100 = 24690),
// and arithmetic past 2^127 throws CGAL::Uncertain_conversion_exception.
TEST(Int128, ConversionAndOverflow) {
  const Integer two62 = Integer(1) << 62;
  ASSERT_TRUE(cstate::internal::to_int128(two62 - 1).has_value());
  EXPECT_FALSE(cstate::internal::to_int128(two62).has_value());
  EXPECT_FALSE(cstate::internal::to_int128(-two62).has_value());
  const Integer big = (Integer(1) << 99) + 12345;
  const auto x = cstate::internal::to_int128(big, 100);
  const auto y = cstate::internal::to_int128(-big, 100);
  const auto p100 = cstate::internal::to_int128(Integer(1) << 100, 101);
  ASSERT_TRUE(x && y && p100);
  EXPECT_TRUE(*x * Int128(2) - *p100 == Int128(24690));
  EXPECT_TRUE(*y + *x == Int128(0));
  EXPECT_THROW((void)(*p100 * *p100), CGAL::Uncertain_conversion_exception);            // 2^200
  // 126 bits: 2^125 + 2^64 + 7 survives (its high limb does not fit a long), and so does its
  // negative; 2^126 is refused.
  const Integer b126 = (Integer(1) << 125) + (Integer(1) << 64) + 7;
  const auto z = cstate::internal::to_int128(b126, 126), nz = cstate::internal::to_int128(-b126, 126);
  ASSERT_TRUE(z && nz);
  EXPECT_TRUE(*z + *nz == Int128(0));
  EXPECT_TRUE(z->v == (static_cast<cstate::internal::int128_t>(1) << 125) + (static_cast<cstate::internal::int128_t>(1) << 64) + 7);
  EXPECT_FALSE(cstate::internal::to_int128(Integer(1) << 126, 126).has_value());
  const Int128 max = Int128::raw(~(static_cast<cstate::internal::int128_t>(1) << 127));  // 2^127 − 1
  EXPECT_THROW((void)(max + Int128(1)), CGAL::Uncertain_conversion_exception);
  EXPECT_THROW((void)(-max - Int128(2)), CGAL::Uncertain_conversion_exception);
}

// The product's two paths: factors within 64 bits (one 64 × 64 → 128-bit multiply, which
// cannot overflow: |a b| <= 2^126) and wider ones (checked). By hand, with i = int128:
//   (2^63 − 1)(2^63 − 1) = 2^126 − 2^64 + 1;  (−2^63)(−2^63) = 2^126;  (−2^63)(2^63 − 1) = −2^126 + 2^63;
//   2^63 is one bit past int64: 2^63 · 2^63 = 2^126 (checked path, fits); 2^63 · 2^64 = 2^127 overflows;
//   (2^64 + 3)(−5) = −5·2^64 − 15 (one wide factor).
TEST(Int128, ProductsOnBothSidesOfTheSixtyFourBitPath) {
  using cstate::internal::int128_t;
  const int128_t one = 1;
  const Int128 m = Int128::raw((one << 63) - 1), lo = Int128::raw(-(one << 63)), w = Int128::raw(one << 63);
  EXPECT_TRUE((m * m).v == (one << 126) - (one << 64) + 1);
  EXPECT_TRUE((lo * lo).v == (one << 126));
  EXPECT_TRUE((lo * m).v == -(one << 126) + (one << 63));
  EXPECT_TRUE((w * w).v == (one << 126));
  EXPECT_THROW((void)(w * Int128::raw(one << 64)), CGAL::Uncertain_conversion_exception);
  EXPECT_TRUE((Int128::raw((one << 64) + 3) * Int128(-5)).v == -5 * (one << 64) - 15);
  EXPECT_TRUE((Int128(-7) * Int128(6)).v == -42);
}

}  // namespace
