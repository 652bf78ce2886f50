// The deferred mode of the interval filter of certify (internal/sigma.hpp): on many random
// integer polynomials and intervals, a sign answered without a mark is the sign the throwing
// mode answers, and it is the exact sign at every tested rational of the interval; the
// deferred mode marks exactly when the throwing mode throws (certify keeps a filter answer
// only when unmarked, so it keeps the answers of the throwing mode).
#include "cstate/contact/internal/geometry.hpp"
#include "cstate/contact/internal/sigma.hpp"
#include "cstate/contact/internal/world.hpp"

#include <gtest/gtest.h>

#include <random>

namespace cstate::test {
namespace {

using internal::Sigma_range;
using internal::Sigma_range_point;
using I = CGAL::Interval_nt<false>;

Polynomial random_poly(std::mt19937_64& g, int max_degree) {
  std::uniform_int_distribution<int> deg(0, max_degree), coef(-6, 6), big(0, 9);
  std::vector<Integer> c(static_cast<std::size_t>(deg(g) + 1));
  for (auto& x : c) {
    x = coef(g);
    if (big(g) == 0) x *= Integer("123456789012345678901");  // beyond 53 bits: enclosed
  }
  return Polynomial(std::move(c));
}

TEST(SigmaRange, DeferredModeMarksExactlyWhenTheThrowingModeThrows) {
  std::mt19937_64 g(20261216);
  int certain = 0, marked = 0;
  for (int it = 0; it < 4000; ++it) {
    // p = a·b − c: products of interval polynomials as the rules form them.
    const Polynomial a = random_poly(g, 3), b = random_poly(g, 3), c = random_poly(g, 5);
    const Polynomial p = a * b - c;
    std::uniform_int_distribution<int> num(0, 16);
    int l = num(g), h = num(g);
    if (l > h) std::swap(l, h);
    if (l == h) ++h;
    const Rational lo(l, 16), hi(h, 16);
    CGAL::Protect_FPU_rounding<true> guard;
    const Sigma_range r = Sigma_range(a) * Sigma_range(b) - Sigma_range(c);
    const I s(CGAL::to_interval(lo).first, CGAL::to_interval(hi).second);
    std::optional<int> thrown;
    bool threw = false;
    {
      Sigma_range_point at(s, 0.5 * (l + h) / 16);
      try {
        thrown = internal::sign_of(r);
      } catch (const CGAL::Uncertain_conversion_exception&) {
        threw = true;
      }
      EXPECT_EQ(internal::try_sign(r).has_value(), !threw);
    }
    Sigma_range_point at(s, 0.5 * (l + h) / 16, true);
    const int d = internal::sign_of(r);
    const std::optional<int> t = internal::try_sign(r);
    ASSERT_EQ(at.uncertain(), threw) << p.to_string();
    EXPECT_EQ(t.has_value(), !threw);
    if (threw) {
      EXPECT_EQ(d, 0);
      ++marked;
      continue;
    }
    ++certain;
    EXPECT_EQ(d, *thrown);
    EXPECT_EQ(t, thrown);
    for (int k = l; k <= h; ++k) EXPECT_EQ(p.sign_at(Rational(k, 16)), d) << p.to_string() << " at " << k << "/16";
  }
  EXPECT_GT(certain, 500);
  EXPECT_GT(marked, 500);
}

TEST(SigmaRange, UncertainComparisonsAreFalseBothWays) {
  // less() on uncertain values answers false both ways (so sorting stays well-defined).
  CGAL::Protect_FPU_rounding<true> guard;
  const Sigma_range x(Polynomial({Integer(-1), Integer(2)}));  // 2σ − 1, changes sign at 1/2
  const Sigma_range zero(0);
  Sigma_range_point at(I(0, 1), 0.5, true);
  EXPECT_FALSE(internal::less(x, zero));
  EXPECT_FALSE(internal::less(zero, x));
  EXPECT_FALSE(internal::less(x, x));
  EXPECT_TRUE(at.uncertain());
}

// The element tests stop once a deferred run has met an uncertain sign (world.hpp,
// filter_gave_up): its answer is dropped anyway. The unit square z = 0 (normal +z, corners
// (0,0), (1,0), (1,1), (0,1) after dropping z) against the vertex (1/2, 1/2, σ − 1/2):
//  - σ ∈ [3/4, 1]: the vertex is above the plane (z ≥ 1/4), certainly: not in the face;
//  - the vertex (1/2, 1/2, 0) instead (z identically 0; the filter proves a zero only from
//    zero coefficients): inside the square, in the face, certainly;
//  - σ ∈ [0, 1]: z changes sign, the plane test is uncertain: marked, and the test stops
//    there (it answers false; on with z taken as 0 it would have located the point inside,
//    true — either answer is dropped). A throwing run throws at that sign instead.
TEST(SigmaRange, ElementTestsStopOnceADeferredRunIsUncertain) {
  CGAL::Protect_FPU_rounding<true> guard;
  using P3 = internal::P3<Sigma_range>;
  using P2 = internal::P2<Sigma_range>;
  internal::Face_geom<Sigma_range> g;
  g.n = P3{Sigma_range(0), Sigma_range(0), Sigma_range(1)};
  g.d = Sigma_range(0);
  g.drop = 2;
  g.loops = {{P2{Sigma_range(0), Sigma_range(0)}, P2{Sigma_range(2), Sigma_range(0)}, P2{Sigma_range(2), Sigma_range(2)},
              P2{Sigma_range(0), Sigma_range(2)}}};
  // Coordinates doubled (the square [0, 2]², the vertex (1, 1, 2σ − 1)): integers throughout.
  const P3 v{Sigma_range(1), Sigma_range(1), Sigma_range(Polynomial({Integer(-1), Integer(2)}))};
  {
    Sigma_range_point at(I(0.75, 1), 0.875, true);
    EXPECT_FALSE(internal::vertex_face(v, g));
    EXPECT_FALSE(at.uncertain());
    EXPECT_FALSE(internal::filter_gave_up(static_cast<const Sigma_range*>(nullptr)));
  }
  {
    // The vertex (1, 1, 0) stays in the plane (an exactly zero polynomial): certainly in.
    Sigma_range_point at(I(0, 1), 0.5, true);
    EXPECT_TRUE(internal::vertex_face(P3{Sigma_range(1), Sigma_range(1), Sigma_range(0)}, g));
    EXPECT_FALSE(at.uncertain());
  }
  {
    Sigma_range_point at(I(0, 1), 0.5, true);
    EXPECT_FALSE(internal::vertex_face(v, g));
    EXPECT_TRUE(at.uncertain());
    EXPECT_TRUE(internal::filter_gave_up(static_cast<const Sigma_range*>(nullptr)));
  }
  {
    Sigma_range_point at(I(0, 1), 0.5);
    EXPECT_THROW(internal::vertex_face(v, g), CGAL::Uncertain_conversion_exception);
    EXPECT_FALSE(internal::filter_gave_up(static_cast<const Sigma_range*>(nullptr)));
  }
  // Exact scalars never stop.
  EXPECT_FALSE(internal::filter_gave_up(static_cast<const Integer*>(nullptr)));
}

}  // namespace
}  // namespace cstate::test
