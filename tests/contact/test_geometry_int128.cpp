// The 128-bit fast paths of internal/geometry.hpp against the GMP evaluation and against a
// reference copy of the plain per-edge algorithms (as they were before the fast paths):
//  * orient2 / Line_side on Int128 without overflow checks when every coordinate lies within
//    ±2^62: exactly collinear and off-by-one triples at and around that bound (expected signs
//    from the construction: c = a + k (b − a) is on the line, c + (0, 1) is on the side of
//    sign(b.u − a.u)), and random ones; beyond the bound the checked code must still answer or
//    throw (then GMP decides), never answer wrongly;
//  * locate: edges skipped when both ends lie strictly on one side of q, and the per-vertex
//    side by one floor division of q.v by q.w (q homogeneous, q.w > 0): points on vertices, on
//    edges, at v = a vertex's v exactly (remainder 0), one unit above and below (remainder
//    ±1), negative coordinates (floor of negatives), against a square whose answers follow
//    from the geometry and against random non-convex loops compared with the reference;
//  * boundary_hits: each vertex's side computed once, edges beyond the segment's bounding box
//    skipped, compared with the reference (every edge, every sign);
//  * both walks on the loops' 64-bit copies (Compact_loops), at and beyond its ±2^62 bound.
#include "cstate/contact/internal/geometry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

namespace cstate::test {
namespace {

using internal::H2;
using internal::Int128;
using internal::int128_t;
using internal::P2;
using internal::Param;
using internal::Where;

Integer to_z(int128_t x) {
  const bool neg = x < 0;
  internal::uint128_t u = neg ? -static_cast<internal::uint128_t>(x) : static_cast<internal::uint128_t>(x);
  std::string s;
  do {
    s.insert(s.begin(), static_cast<char>('0' + static_cast<int>(u % 10)));
    u /= 10;
  } while (u != 0);
  return Integer((neg ? "-" : "") + s);
}
P2<Integer> to_z(const P2<Int128>& p) { return {to_z(p.u.v), to_z(p.v.v)}; }
H2<Integer> to_z(const H2<Int128>& p) { return {to_z(p.u.v), to_z(p.v.v), to_z(p.w.v)}; }
std::vector<std::vector<P2<Integer>>> to_z(const std::vector<std::vector<P2<Int128>>>& l) {
  std::vector<std::vector<P2<Integer>>> out;
  for (const auto& loop : l) {
    out.emplace_back();
    for (const auto& p : loop) out.back().push_back(to_z(p));
  }
  return out;
}
P2<Int128> pt(int128_t u, int128_t v) { return {Int128::raw(u), Int128::raw(v)}; }

// The reference: the plain per-edge ray-crossing test, every edge, every sign.
template <class T>
Where reference_locate(const std::vector<std::vector<P2<T>>>& loops, const H2<T>& q) {
  int winding = 0;
  for (const auto& loop : loops) {
    const std::size_t n = loop.size();
    for (std::size_t i = 0; i < n; ++i) {
      const P2<T>& a = loop[i];
      const P2<T>& b = loop[(i + 1) % n];
      if (internal::on_closed_segment(a, b, q)) return Where::boundary;
      const bool a_below = internal::sign_of(T(q.v - q.w * a.v)) >= 0;
      const bool b_below = internal::sign_of(T(q.v - q.w * b.v)) >= 0;
      if (a_below && !b_below && internal::orient2(a, b, q) > 0) ++winding;
      if (!a_below && b_below && internal::orient2(a, b, q) < 0) --winding;
    }
  }
  return winding != 0 ? Where::inside : Where::outside;
}

constexpr int128_t two62 = static_cast<int128_t>(1) << 62;

TEST(GeometryInt128, Orient2AtTheFastPathBound) {
  std::mt19937_64 g(6209);
  const int128_t edge[] = {two62 - 1, two62 - 2, two62, two62 + 1, -(two62 - 1), -two62, -(two62 + 1), 0, 1, -1};
  int fast = 0, checked = 0;
  for (int it = 0; it < 20000; ++it) {
    auto coord = [&]() -> int128_t {
      switch (g() % 3) {
        case 0: return edge[g() % 10];
        case 1: return static_cast<int128_t>(static_cast<std::int64_t>(g() >> 2)) * ((g() & 1) ? 1 : -1);
        default: return static_cast<int128_t>(g() % 2001) - 1000;
      }
    };
    const P2<Int128> a = pt(coord(), coord()), b = pt(coord(), coord());
    // c on the line a b (k = 0 or 1: a vertex), or c one unit above it.
    const int k = static_cast<int>(g() % 2);
    const int lift = static_cast<int>(g() % 3);  // 0: on the line, 1: c + (0, 1), 2: random c
    P2<Int128> c = k == 0 ? a : b;
    int expected = 0;
    if (lift == 1) {
      if (c.v.v == std::numeric_limits<int128_t>::max()) continue;
      c.v.v += 1;
      expected = (b.u.v > a.u.v) - (b.u.v < a.u.v);  // (b − a) × (0, 1) = b.u − a.u
    } else if (lift == 2) {
      c = pt(coord(), coord());
      expected = internal::orient2(to_z(a), to_z(b), to_z(c));
    }
    const bool in_bound = internal::within_2_62(a.u) && internal::within_2_62(a.v) && internal::within_2_62(b.u) &&
                          internal::within_2_62(b.v) && internal::within_2_62(c.u) && internal::within_2_62(c.v);
    ASSERT_EQ(expected, internal::orient2(to_z(a), to_z(b), to_z(c)));  // the construction is right
    try {
      ASSERT_EQ(internal::orient2(a, b, c), expected);
      ASSERT_EQ(internal::Line_side<Int128>(a, b)(c), expected);
      ++(in_bound ? fast : checked);
    } catch (const CGAL::Uncertain_conversion_exception&) {
      ASSERT_FALSE(in_bound) << "the fast path cannot overflow";
    }
  }
  EXPECT_GT(fast, 5000);
  EXPECT_GT(checked, 100);
}

TEST(GeometryInt128, LocateOnASquareWithHomogeneousPoints) {
  // Square [0, N]² (counter-clockwise); q = (u, v, w): inside iff 0 < u/w < N and
  // 0 < v/w < N, boundary iff on the closed square's edges.
  const int128_t N = 1000;
  const std::vector<std::vector<P2<Int128>>> sq{{pt(0, 0), pt(N, 0), pt(N, N), pt(0, N)}};
  const auto sqz = to_z(sq);
  const int128_t ws[] = {1, 2, 3, 7, 1000003, static_cast<int128_t>(1) << 40, (static_cast<int128_t>(1) << 62) + 5};
  const int128_t offs[] = {-1, 0, 1};
  const int128_t marks[] = {-N, -1, 0, 1, N / 2, N - 1, N, N + 1, 2 * N};
  int n = 0;
  for (int128_t w : ws)
    for (int128_t mu : marks)
      for (int128_t mv : marks)
        for (int128_t du : offs)
          for (int128_t dv : offs) {
            if (w == 1 && (du != 0 || dv != 0)) continue;
            const H2<Int128> q{Int128::raw(mu * w + du), Int128::raw(mv * w + dv), Int128::raw(w)};
            // u/w in (mu − 1, mu + 1): compare with 0 and N exactly via the integers.
            auto cmp = [&](int128_t x, int128_t bound) {  // sign of x/w − bound
              const int128_t d = x - bound * w;
              return (d > 0) - (d < 0);
            };
            const int u0 = cmp(q.u.v, 0), uN = cmp(q.u.v, N), v0 = cmp(q.v.v, 0), vN = cmp(q.v.v, N);
            Where expected;
            if (u0 > 0 && uN < 0 && v0 > 0 && vN < 0) expected = Where::inside;
            else if (u0 >= 0 && uN <= 0 && v0 >= 0 && vN <= 0) expected = Where::boundary;
            else expected = Where::outside;
            try {
              ASSERT_EQ(internal::locate(sq, q), expected) << "w " << static_cast<long long>(w) << " u " << static_cast<long long>(mu)
                                                         << "+" << static_cast<int>(du) << " v " << static_cast<long long>(mv) << "+"
                                                         << static_cast<int>(dv);
              ++n;
            } catch (const CGAL::Uncertain_conversion_exception&) {  // 128-bit overflow: GMP's turn
            }
            ASSERT_EQ(internal::locate(sqz, to_z(q)), expected);
            ASSERT_EQ(reference_locate(sqz, to_z(q)), expected);
          }
  EXPECT_GT(n, 3000);
}

// A random simple-ish loop (a star polygon around the origin with integer radii: possibly
// non-convex) and points on its vertices, on its edges' midpoints, at vertex heights.
// The reference of boundary_hits: every edge, every sign (no per-vertex reuse, no skipping
// of edges beyond the segment's bounding box), over Integer: the parameters s in (0, 1) of
// the segment's points on the boundary — the loop's vertices on the open segment and its
// edges' proper crossings — sorted, each once.
std::vector<Rational> reference_hits(const std::vector<std::vector<P2<Integer>>>& loops, const P2<Integer>& p,
                                     const P2<Integer>& q) {
  std::vector<Rational> out;
  const Integer du = q.u - p.u, dv = q.v - p.v, dd = du * du + dv * dv;
  auto add = [&](const Integer& num, const Integer& den) {
    Rational s(num, den);
    s.canonicalize();  // (den may be negative)
    if (s > 0 && s < 1 && std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
  };
  for (const auto& loop : loops)
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const P2<Integer>& c = loop[i];
      const P2<Integer>& e = loop[(i + 1) % loop.size()];
      for (const P2<Integer>* x : {&c, &e})
        if (internal::orient2(p, q, *x) == 0) add(Integer((x->u - p.u) * du + (x->v - p.v) * dv), dd);
      if (internal::orient2(p, q, c) * internal::orient2(p, q, e) < 0 &&
          internal::orient2(c, e, p) * internal::orient2(c, e, q) < 0) {
        const Integer ex = e.u - c.u, ey = e.v - c.v;
        add(Integer((c.u - p.u) * ey - (c.v - p.v) * ex), Integer(du * ey - dv * ex));
      }
    }
  std::sort(out.begin(), out.end());
  return out;
}
std::vector<Rational> as_rationals(const std::vector<Param<Integer>>& ts) {
  std::vector<Rational> out;
  for (const auto& t : ts) {
    out.push_back(Rational(t.num, t.den));
    out.back().canonicalize();
  }
  return out;
}

// Edges beyond the segment's bounding box are skipped on comparisons alone: a comb-like
// zig-zag of 200 teeth (x = 0..400, y alternating 0 and 10, closed along y = -5) against
// short segments placed at every kind of spot — crossing one tooth, ending on a vertex,
// lying along an edge, grazing a tip at y = 10, within one gap, and outside the box of the
// whole loop — compared with the reference (every edge, every sign), in Int128 and Integer.
TEST(GeometryInt128, BoundaryHitsSkipEdgesBeyondTheSegmentsBox) {
  std::vector<P2<Int128>> loop;
  for (int i = 0; i <= 200; ++i) loop.push_back(pt(2 * i, (i % 2) ? 10 : 0));
  loop.push_back(pt(400, -5));
  loop.push_back(pt(0, -5));
  const std::vector<std::vector<P2<Int128>>> loops{loop};
  const auto lz = to_z(loops);
  std::mt19937_64 g(99);
  int hits = 0, empty = 0;
  for (int k = 0; k < 2000; ++k) {
    const int128_t x0 = static_cast<int128_t>(g() % 420) - 10, y0 = static_cast<int128_t>(g() % 26) - 8;
    const int128_t dx = static_cast<int128_t>(g() % 9) - 4, dy = static_cast<int128_t>(g() % 15) - 7;
    if (dx == 0 && dy == 0) continue;
    const P2<Int128> p = pt(x0, y0), q = pt(x0 + dx, y0 + dy);
    const std::vector<Rational> ref = reference_hits(lz, to_z(p), to_z(q));
    std::vector<Param<Integer>> tz;
    internal::boundary_hits(lz, to_z(p), to_z(q), tz);
    ASSERT_EQ(as_rationals(tz), ref) << "segment (" << static_cast<long>(x0) << "," << static_cast<long>(y0) << ") + ("
                                     << static_cast<long>(dx) << "," << static_cast<long>(dy) << ")";
    std::vector<Param<Int128>> t128;
    internal::boundary_hits(loops, p, q, t128);
    std::vector<Param<Integer>> t128z;
    for (const auto& t : t128) t128z.push_back({to_z(t.num.v), to_z(t.den.v)});
    ASSERT_EQ(as_rationals(t128z), ref);
    (ref.empty() ? empty : hits) += 1;
  }
  EXPECT_GT(hits, 300);
  EXPECT_GT(empty, 300);
}

TEST(GeometryInt128, LocateAndBoundaryHitsAgreeWithTheReference) {
  std::mt19937_64 g(424242);
  int inside = 0, boundary = 0, outside = 0, hits = 0, overflows = 0;
  for (int it = 0; it < 300; ++it) {
    const int n = 3 + static_cast<int>(g() % 12);
    const int128_t scale = (g() % 2) ? 1 : (static_cast<int128_t>(1) << 20);
    std::vector<P2<Int128>> loop;
    const int dirs[8][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};
    for (int i = 0; i < n && i < 8; ++i) {
      const int128_t r = 1 + static_cast<int128_t>(g() % 9);
      const P2<Int128> c = pt(scale * r * dirs[i][0] - (g() % 3 == 0 ? 1 : 0), scale * r * dirs[i][1]);
      // Consecutive vertices distinct, as in every face of a Polyhedron (no two vertices at
      // one point; a projection along a nonzero normal component is injective on the plane).
      auto same = [](const P2<Int128>& x, const P2<Int128>& y) { return x.u.v == y.u.v && x.v.v == y.v.v; };
      if (!loop.empty() && (same(loop.back(), c) || same(loop.front(), c))) continue;
      loop.push_back(c);
    }
    if (loop.size() < 3) continue;
    const std::vector<std::vector<P2<Int128>>> loops{loop};
    const auto lz = to_z(loops);
    for (int k = 0; k < 60; ++k) {
      H2<Int128> q;
      const P2<Int128>& a = loop[g() % loop.size()];
      const P2<Int128>& b = loop[g() % loop.size()];
      const int128_t w = 1 + static_cast<int128_t>(g() % 4);
      switch (g() % 4) {
        case 0: q = {a.u, a.v, Int128(1)}; break;                                             // a vertex
        case 1: q = {Int128::raw(a.u.v + b.u.v), Int128::raw(a.v.v + b.v.v), Int128(2)}; break;  // a midpoint
        case 2: q = {Int128::raw(static_cast<int128_t>(g() % 41) - 20), Int128::raw(a.v.v * w), Int128::raw(w)}; break;
        default:
          q = {Int128::raw(static_cast<int128_t>(g() % 41) - 20), Int128::raw(a.v.v * w + ((g() & 1) ? 1 : -1)), Int128::raw(w)};
      }
      const Where ref = reference_locate(lz, to_z(q));
      try {
        ASSERT_EQ(internal::locate(loops, q), ref) << [&] {
          std::string m = "q " + to_z(q.u.v).get_str() + " " + to_z(q.v.v).get_str() + " " + to_z(q.w.v).get_str() + " loop";
          for (const auto& x : loop) m += " (" + to_z(x.u.v).get_str() + "," + to_z(x.v.v).get_str() + ")";
          return m + " z " + std::to_string(static_cast<int>(internal::locate(lz, to_z(q))));
        }();
      } catch (const CGAL::Uncertain_conversion_exception&) {  // 128-bit overflow: GMP's turn
        ++overflows;
      }
      ASSERT_EQ(internal::locate(lz, to_z(q)), ref);
      (ref == Where::inside ? inside : ref == Where::boundary ? boundary : outside)++;
    }
    // boundary_hits of segments between vertices and random points: the same parameters.
    for (int k = 0; k < 20; ++k) {
      const P2<Int128> p = (g() % 2) ? loop[g() % loop.size()] : pt(static_cast<int128_t>(g() % 41) - 20, static_cast<int128_t>(g() % 41) - 20);
      const P2<Int128> q = loop[g() % loop.size()];
      if (p.u.v == q.u.v && p.v.v == q.v.v) continue;
      std::vector<Param<Int128>> t128;
      std::vector<Param<Integer>> tz;
      internal::boundary_hits(lz, to_z(p), to_z(q), tz);
      ASSERT_EQ(as_rationals(tz), reference_hits(lz, to_z(p), to_z(q)));
      const bool meets = internal::open_segment_meets_open_region(lz, to_z(p), to_z(q));
      try {
        internal::boundary_hits(loops, p, q, t128);
        ASSERT_EQ(t128.size(), tz.size());
        for (std::size_t i = 0; i < tz.size(); ++i)
          ASSERT_EQ(to_z(t128[i].num.v) * tz[i].den, tz[i].num * to_z(t128[i].den.v));
        ASSERT_EQ(internal::open_segment_meets_open_region(loops, p, q), meets);
        hits += static_cast<int>(tz.size());
      } catch (const CGAL::Uncertain_conversion_exception&) {
        ++overflows;
      }
    }
  }
  EXPECT_GT(inside, 100);
  EXPECT_GT(boundary, 100);
  EXPECT_GT(outside, 100);
  EXPECT_GT(hits, 100);
  EXPECT_LT(overflows, 2000);
}

// The 64-bit copies (Compact_loops) that locate and boundary_hits walk: built only when the
// loops have at least 32 corners in all and every coordinate lies within ±2^62 (2^62 − 1 is
// in, 2^62 and −2^62 are out); with them, every answer equals the answer without them and
// the reference. A zig-zag of 40 teeth, shifted by an offset o (0, or just inside the bound
// so that q's floor row and the segment's box may leave ±2^62 and the walks must fall back).
TEST(GeometryInt128, CompactLoopsGiveTheSameAnswers) {
  auto zigzag = [](int128_t o, int teeth) {
    std::vector<P2<Int128>> loop;
    for (int i = 0; i <= teeth; ++i) loop.push_back(pt(o + 2 * i, o + ((i % 2) ? 10 : 0)));
    loop.push_back(pt(o + 2 * teeth, o - 5));
    loop.push_back(pt(o, o - 5));
    return std::vector<std::vector<P2<Int128>>>{loop};
  };
  internal::Compact_loops c;
  c.assign(zigzag(0, 10));  // 13 corners
  EXPECT_FALSE(c.valid);
  c.assign(zigzag(0, 40));  // 43 corners
  EXPECT_TRUE(c.valid);
  c.assign(zigzag(two62 - 1 - 80, 40));  // the largest coordinate 2^62 − 1
  EXPECT_TRUE(c.valid);
  c.assign(zigzag(two62 - 80, 40));  // 2^62
  EXPECT_FALSE(c.valid);
  c.assign(zigzag(-two62 + 5, 40));  // the smallest −2^62
  EXPECT_FALSE(c.valid);

  std::mt19937_64 g(77);
  int compared = 0, fallback = 0;
  for (const int128_t o : {static_cast<int128_t>(0), two62 - 1 - 80, -(two62 - 1 - 5)}) {
    const auto loops = zigzag(o, 40);
    internal::Compact_loops compact;
    compact.assign(loops);
    ASSERT_TRUE(compact.valid);
    const auto lz = to_z(loops);
    for (int k = 0; k < 1500; ++k) {
      const int128_t x = o + static_cast<int128_t>(g() % 100) - 10, y = o + static_cast<int128_t>(g() % 26) - 8;
      const int128_t w = 1 + static_cast<int128_t>(g() % 3);
      // q = (x, y) exactly (w = 1), or x/w, y/w ± 1/w (remainders 0 and ±1); near the bound
      // q.v/w may lie beyond ±2^62 (then the walk compares 128-bit rows).
      H2<Int128> q{Int128::raw(x), Int128::raw(y), Int128(1)};
      if (w > 1) {
        const int128_t dv = static_cast<int128_t>(g() % 3) - 1;
        try {
          q = {Int128::raw(x) * Int128::raw(w), Int128::raw(y) * Int128::raw(w) + Int128::raw(dv), Int128::raw(w)};
        } catch (const CGAL::Uncertain_conversion_exception&) {
          continue;
        }
      }
      const Where ref = reference_locate(lz, to_z(q));
      try {
        ASSERT_EQ(internal::locate(loops, q, &compact), ref);
        ASSERT_EQ(internal::locate(loops, q), ref);
        ++compared;
      } catch (const CGAL::Uncertain_conversion_exception&) {
        ++fallback;
      }
      // A short segment from (x, y): its parameters and open-region answer.
      const P2<Int128> p = pt(x, y);
      const P2<Int128> e = pt(x + static_cast<int128_t>(g() % 9) - 4, y + static_cast<int128_t>(g() % 15) - 7);
      if (p.u.v == e.u.v && p.v.v == e.v.v) continue;
      std::vector<Param<Int128>> with, without;
      try {
        internal::boundary_hits(loops, p, e, with, &compact);
        internal::boundary_hits(loops, p, e, without);
        std::vector<Param<Integer>> wz;
        for (const auto& t : with) wz.push_back({to_z(t.num.v), to_z(t.den.v)});
        ASSERT_EQ(as_rationals(wz), reference_hits(lz, to_z(p), to_z(e)));
        ASSERT_EQ(with.size(), without.size());
        const bool meets = internal::open_segment_meets_open_region(lz, to_z(p), to_z(e));
        ASSERT_EQ(internal::open_segment_meets_open_region(loops, p, e, &compact), meets);
        ++compared;
      } catch (const CGAL::Uncertain_conversion_exception&) {
        ++fallback;
      }
    }
  }
  EXPECT_GT(compared, 4000);
}

}  // namespace
// The interval filter's deferred mode (geometry.hpp, Interval_deferral): [-1, 1] has no
// certain sign, [1, 2] is positive, [0, 0] is zero. Without a deferral an uncertain sign
// throws; within one it answers 0 and marks the innermost deferral only; all_zero answers
// false from a certainly nonzero part without asking the rest, and otherwise defers.
TEST(IntervalDeferral, AnUncertainSignMarksInsteadOfThrowing) {
  using internal::Interval;
  const Interval straddle(-1, 1), pos(1, 2), zero(0);
  EXPECT_THROW(internal::sign_of(straddle), CGAL::Uncertain_conversion_exception);
  EXPECT_THROW(internal::all_zero(zero, straddle), CGAL::Uncertain_conversion_exception);
  EXPECT_FALSE(internal::all_zero(pos, straddle));
  {
    internal::Interval_deferral outer;
    EXPECT_EQ(internal::sign_of(pos), 1);
    EXPECT_EQ(internal::sign_of(zero), 0);
    EXPECT_FALSE(outer.uncertain());
    {
      internal::Interval_deferral inner;
      EXPECT_EQ(internal::sign_of(straddle), 0);
      EXPECT_TRUE(inner.uncertain());
    }
    EXPECT_FALSE(outer.uncertain());
    EXPECT_TRUE(internal::all_zero(zero, straddle));
    EXPECT_TRUE(outer.uncertain());
  }
  EXPECT_THROW(internal::sign_of(straddle), CGAL::Uncertain_conversion_exception);
}

}  // namespace cstate::test
