// The deferred mode of the interval filter of certify (internal/sigma.hpp): on many random
// integer polynomials and intervals, a sign answered without a mark is the sign the throwing
// mode answers, and it is the exact sign at every tested rational of the interval; the
// deferred mode marks exactly when the throwing mode throws (certify keeps a filter answer
// only when unmarked, so it keeps the answers of the throwing mode).
#include "cstate/contact/internal/geometry.hpp"
#include "cstate/contact/internal/sigma.hpp"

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

}  // namespace
}  // namespace cstate::test
