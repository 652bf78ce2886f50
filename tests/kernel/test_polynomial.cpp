// Univariate integer polynomials and exact real roots (polynomial.hpp). Expected values are
// derived by hand in the comments; the random tests build polynomials from known factors so
// that the roots are known exactly.
#include "cstate/kernel/error.hpp"
#include "cstate/kernel/polynomial.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

using cstate::compare;
using cstate::first_root;
using cstate::has_root;
using cstate::Integer;
using cstate::multiplicity;
using cstate::Polynomial;
using cstate::Precondition_error;
using cstate::Rational;
using cstate::Real_root;
using cstate::real_roots;

namespace {

Polynomial P(std::initializer_list<long> c) {
  std::vector<Integer> v;
  for (long x : c) v.emplace_back(x);
  return Polynomial(std::move(v));
}

Rational Q(long n, long d = 1) {
  Rational r(n, d);
  r.canonicalize();
  return r;
}

// b x - a: the root a/b.
Polynomial linear(const Rational& r) { return Polynomial::linear_with_root(r); }

Polynomial power(const Polynomial& p, int k) {
  Polynomial r = Polynomial::constant(1);
  for (int i = 0; i < k; ++i) r *= p;
  return r;
}

// The message of the Precondition_error that f throws ("" if none).
template <class F>
std::string precondition_message(F f) {
  try {
    f();
  } catch (const Precondition_error& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

// ------------------------------------------------------------------------------------------
// Polynomial arithmetic
// ------------------------------------------------------------------------------------------

TEST(Polynomial, ConstructionTrimsAndReportsDegree) {
  EXPECT_EQ(Polynomial().degree(), -1);
  EXPECT_TRUE(Polynomial().is_zero());
  EXPECT_EQ(P({0, 0, 0}).degree(), -1);
  const Polynomial p = P({1, -2, 3, 0, 0});  // 3x^2 - 2x + 1
  EXPECT_EQ(p.degree(), 2);
  EXPECT_EQ(p.coefficient(1), -2);
  EXPECT_EQ(p.coefficient(7), 0);
  EXPECT_EQ(p.coefficient(-1), 0);
  EXPECT_EQ(Polynomial::monomial(5, 3), P({0, 0, 0, 5}));
  EXPECT_TRUE(Polynomial::monomial(0, 3).is_zero());
  EXPECT_EQ(Polynomial::constant(4).degree(), 0);
  EXPECT_TRUE(contains(precondition_message([] { Polynomial::monomial(1, -1); }), "negative degree"));
}

TEST(Polynomial, ToString) {
  EXPECT_EQ(P({1, -2, 3}).to_string(), "3*x^2 - 2*x + 1");
  EXPECT_EQ(P({-2, 0, 1}).to_string(), "x^2 - 2");
  EXPECT_EQ(P({0, -1}).to_string(), "-x");
  EXPECT_EQ(P({5}).to_string(), "5");
  EXPECT_EQ(Polynomial().to_string(), "0");
  EXPECT_EQ(P({0, 0, -4, 1}).to_string(), "x^3 - 4*x^2");
}

TEST(Polynomial, Arithmetic) {
  const Polynomial a = P({1, 1});   // x + 1
  const Polynomial b = P({-1, 1});  // x - 1
  EXPECT_EQ(a * b, P({-1, 0, 1}));  // x^2 - 1
  EXPECT_EQ(a + b, P({0, 2}));
  EXPECT_EQ(a - a, Polynomial());   // cancels to zero, trimmed
  EXPECT_EQ(-a, P({-1, -1}));
  EXPECT_EQ(Integer(3) * a, P({3, 3}));
  EXPECT_EQ(Integer(0) * a, Polynomial());
  Polynomial c = a;
  c *= b;
  c -= P({0, 0, 1});
  EXPECT_EQ(c, P({-1}));
  EXPECT_EQ(P({1, 2, 3, 4}).derivative(), P({2, 6, 12}));
  EXPECT_TRUE(P({7}).derivative().is_zero());
}

TEST(Polynomial, ContentAndPrimitivePart) {
  EXPECT_EQ(P({6, -4, 2}).content(), 2);
  EXPECT_EQ(P({-6, 4, -2}).primitive_part(), P({3, -2, 1}));  // leading coefficient made positive
  EXPECT_EQ(Polynomial().content(), 0);
  EXPECT_TRUE(Polynomial().primitive_part().is_zero());
  EXPECT_EQ(P({-5}).primitive_part(), P({1}));
}

TEST(Polynomial, ExactEvaluation) {
  const Polynomial p = P({-2, 0, 1});  // x^2 - 2
  EXPECT_EQ(p.sign_at(Q(7, 5)), -1);   // 49/25 < 2
  EXPECT_EQ(p.sign_at(Q(3, 2)), 1);    // 9/4 > 2
  EXPECT_EQ(p.value_at(Q(3, 2)), Q(1, 4));
  EXPECT_EQ(P({-1, 3}).sign_at(Q(1, 3)), 0);
  EXPECT_EQ(P({-1, 3}).value_at(Q(-1, 3)), Q(-2));
  EXPECT_EQ(Polynomial().sign_at(Q(1)), 0);
  EXPECT_EQ(P({4}).value_at(Q(9, 7)), Q(4));
  // 3^200 x - 1 at 1/3^200 is exactly 0; at 1/3^200 + 1/10^200 it is positive.
  Integer t;
  mpz_ui_pow_ui(t.get_mpz_t(), 3, 200);
  Polynomial big(std::vector<Integer>{Integer(-1), t});
  Rational r(Integer(1), t);
  EXPECT_EQ(big.sign_at(r), 0);
  Integer ten;
  mpz_ui_pow_ui(ten.get_mpz_t(), 10, 200);
  EXPECT_EQ(big.sign_at(r + Rational(Integer(1), ten)), 1);
}

TEST(Polynomial, OneSidedSigns) {
  const Polynomial sq = power(P({-1, 1}), 2);  // (x-1)^2: + on both sides of 1
  EXPECT_EQ(sq.sign_right_of(Q(1)), 1);
  EXPECT_EQ(sq.sign_left_of(Q(1)), 1);
  const Polynomial cube = power(P({-1, 1}), 3);  // (x-1)^3: - left, + right
  EXPECT_EQ(cube.sign_right_of(Q(1)), 1);
  EXPECT_EQ(cube.sign_left_of(Q(1)), -1);
  const Polynomial neg = -P({-1, 1});  // 1 - x
  EXPECT_EQ(neg.sign_right_of(Q(1)), -1);
  EXPECT_EQ(neg.sign_left_of(Q(1)), 1);
  EXPECT_EQ(P({-2, 0, 1}).sign_right_of(Q(0)), -1);  // away from a root: the sign there
  EXPECT_EQ(Polynomial().sign_right_of(Q(0)), 0);
}

TEST(Polynomial, GcdSquareFreePartAndQuotient) {
  const Polynomial a = P({-1, 1}), b = P({1, 1}), c = P({-2, 0, 1});  // x-1, x+1, x^2-2
  // gcd((x-1)^2 (x+1), 6 (x-1)(x^2-2)) = x - 1 (primitive, positive leading coefficient).
  EXPECT_EQ(cstate::gcd(power(a, 2) * b, Integer(6) * a * c), a);
  EXPECT_EQ(cstate::gcd(-Integer(4) * c, Polynomial()), c);
  EXPECT_TRUE(cstate::gcd(Polynomial(), Polynomial()).is_zero());
  EXPECT_EQ(cstate::gcd(a, b), P({1}));
  EXPECT_EQ(cstate::gcd(power(c, 3) * b, power(c, 2) * a), power(c, 2));
  // square_free_part(2 (x-1)^3 (x^2-2)^2) = (x-1)(x^2-2).
  EXPECT_EQ(cstate::square_free_part(Integer(2) * power(a, 3) * power(c, 2)), a * c);
  EXPECT_EQ(cstate::square_free_part(P({-3})), P({1}));
  // (6x^2 - 12) / (x^2 - 2) = 6; (x^2 - 1) / (x + 1) = x - 1.
  EXPECT_EQ(cstate::exact_quotient(Integer(6) * c, c), P({6}));
  EXPECT_EQ(cstate::exact_quotient(a * b, b), a);
  EXPECT_TRUE(contains(precondition_message([&] { cstate::exact_quotient(c, a); }), "does not divide"));
  // x + 1 over 2x + 2 is 1/2: divides over Q but not with an integer quotient.
  EXPECT_TRUE(contains(precondition_message([&] { cstate::exact_quotient(b, Integer(2) * b); }), "integer quotient"));
  EXPECT_TRUE(contains(precondition_message([&] { cstate::exact_quotient(b, Polynomial()); }), "zero polynomial"));
}

// ------------------------------------------------------------------------------------------
// Real roots
// ------------------------------------------------------------------------------------------

TEST(RealRoots, SqrtTwo) {
  // x^2 - 2 on (0, 2): the one root √2 ≈ 1.41421, irrational; 7/5 < √2 < 3/2 since
  // 49/25 < 2 < 9/4.
  auto roots = real_roots(P({-2, 0, 1}), Q(0), Q(2));
  ASSERT_EQ(roots.size(), 1u);
  Real_root& r = roots[0];
  EXPECT_FALSE(r.is_rational());
  EXPECT_EQ(r.polynomial(), P({-2, 0, 1}));
  EXPECT_EQ(compare(r, Q(7, 5)), 1);
  EXPECT_EQ(compare(r, Q(3, 2)), -1);
  EXPECT_EQ(compare(r, Q(141421, 100000)), 1);
  EXPECT_EQ(compare(r, Q(141422, 100000)), -1);
  EXPECT_NEAR(r.to_double(), 1.41421356, 1e-3);
  r.refine_until_width_below(Q(1, 1000000));
  EXPECT_LT(r.hi() - r.lo(), Q(1, 1000000));
  EXPECT_NEAR(r.to_double(), 1.41421356237, 1e-6);
  EXPECT_TRUE(contains(r.to_string(), "root of x^2 - 2 in ("));
  EXPECT_TRUE(contains(precondition_message([&] { (void)r.rational(); }), "not known to be rational"));
  // On (-2, 0) the root is -√2; on (0, 1) there is none.
  auto neg = real_roots(P({-2, 0, 1}), Q(-2), Q(0));
  ASSERT_EQ(neg.size(), 1u);
  EXPECT_EQ(compare(neg[0], Q(-7, 5)), -1);
  EXPECT_TRUE(real_roots(P({-2, 0, 1}), Q(0), Q(1)).empty());
  EXPECT_FALSE(has_root(P({-2, 0, 1}), Q(0), Q(1)));
  EXPECT_TRUE(has_root(P({-2, 0, 1}), Q(0), Q(2)));
  EXPECT_TRUE(has_root(P({-2, 0, 1}), Q(7, 5), Q(3, 2)));
  EXPECT_FALSE(has_root(P({-2, 0, 1}), Q(3, 2), Q(2)));
}

TEST(RealRoots, DoubleRationalRoot) {
  // (3x - 1)^2 = 9x^2 - 6x + 1: one distinct root, 1/3, found exactly, of multiplicity 2.
  // No sign change: only Descartes/the square-free part can see it.
  const Polynomial p = power(P({-1, 3}), 2);
  auto roots = real_roots(p, Q(0), Q(1));
  ASSERT_EQ(roots.size(), 1u);
  ASSERT_TRUE(roots[0].is_rational());
  EXPECT_EQ(roots[0].rational(), Q(1, 3));
  EXPECT_EQ(roots[0].to_string(), "1/3");
  EXPECT_EQ(roots[0].polynomial(), P({-1, 3}));
  EXPECT_EQ(multiplicity(p, roots[0]), 2);
  EXPECT_EQ(multiplicity(p * P({-1, 3}), roots[0]), 3);
  EXPECT_EQ(multiplicity(P({-2, 0, 1}), roots[0]), 0);
  EXPECT_TRUE(has_root(p, Q(0), Q(1)));
  EXPECT_TRUE(has_root(p, Q(1, 4), Q(1, 2)));
  EXPECT_FALSE(has_root(p, Q(0), Q(1, 3)));  // the root is the end: not in the open interval
  EXPECT_FALSE(has_root(p, Q(1, 3), Q(1)));
  auto f = first_root(p, Q(-5), Q(5));
  ASSERT_TRUE(f.has_value());
  EXPECT_TRUE(f->is_rational());
  EXPECT_EQ(f->rational(), Q(1, 3));
}

TEST(RealRoots, RootsAtTheEndsAreExcluded) {
  // x^2 - 1 has roots ±1: none in (-1, 1), only 1 in (-1, 2), only -1 in (-2, 1).
  const Polynomial p = P({-1, 0, 1});
  EXPECT_TRUE(real_roots(p, Q(-1), Q(1)).empty());
  EXPECT_FALSE(has_root(p, Q(-1), Q(1)));
  EXPECT_FALSE(first_root(p, Q(-1), Q(1)).has_value());
  auto r = real_roots(p, Q(-1), Q(2));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].rational(), Q(1));
  r = real_roots(p, Q(-2), Q(1));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].rational(), Q(-1));
  // (x - 1)(x^2 - 2) on (1, 3/2): 1 is an end, √2 inside; the isolating interval of √2 must
  // not end at 1, which is a root of the input (its defining polynomial is x^2 - 2).
  auto s = real_roots(P({-1, 1}) * P({-2, 0, 1}), Q(1), Q(3, 2));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_FALSE(s[0].is_rational());
  EXPECT_EQ(s[0].polynomial(), P({-2, 0, 1}));
  EXPECT_EQ(compare(s[0], Q(7, 5)), 1);
  // A root at a bisection point (the midpoint 1/2 of (0, 1)) is found exactly.
  auto m = real_roots(P({-1, 2}) * P({-2, 0, 1}), Q(0), Q(1));
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].rational(), Q(1, 2));
}

TEST(RealRoots, ProductOfQuadraticsAndALinearFactor) {
  // (x^2 - 2)(x^2 - 3)(2x - 1) on (-2, 2): -√3 < -√2 < 1/2 < √2 < √3 (√3 ≈ 1.732 < 2).
  const Polynomial p = P({-2, 0, 1}) * P({-3, 0, 1}) * P({-1, 2});
  auto r = real_roots(p, Q(-2), Q(2));
  ASSERT_EQ(r.size(), 5u);
  EXPECT_FALSE(r[0].is_rational());
  EXPECT_FALSE(r[1].is_rational());
  ASSERT_TRUE(r[2].is_rational());
  EXPECT_EQ(r[2].rational(), Q(1, 2));
  EXPECT_FALSE(r[3].is_rational());
  EXPECT_FALSE(r[4].is_rational());
  for (std::size_t i = 0; i + 1 < r.size(); ++i) {
    EXPECT_EQ(compare(r[i], r[i + 1]), -1) << i;
    EXPECT_EQ(compare(r[i + 1], r[i]), 1) << i;
  }
  // √2 vs √3 between two irrational roots, and each against itself (a copy): equal.
  Real_root sqrt2 = r[3], sqrt3 = r[4];
  EXPECT_EQ(compare(sqrt2, sqrt3), -1);
  Real_root copy = r[4];
  EXPECT_EQ(compare(copy, sqrt3), 0);
  // √3: 1.732 < √3 < 1.733 (2.999824 < 3 < 3.003289).
  EXPECT_EQ(compare(r[4], Q(1732, 1000)), 1);
  EXPECT_EQ(compare(r[4], Q(1733, 1000)), -1);
  // sign of x^2 - 2 at √3 is 3 - 2 > 0; at -√3 also; at -√2 zero; at 1/2 it is -7/4.
  const Polynomial g = P({-2, 0, 1});
  EXPECT_EQ(cstate::sign_at(g, r[4]), 1);
  EXPECT_EQ(cstate::sign_at(g, r[0]), 1);
  EXPECT_EQ(cstate::sign_at(g, r[1]), 0);
  EXPECT_EQ(cstate::sign_at(g, r[2]), -1);
  EXPECT_EQ(multiplicity(p, r[1]), 1);
  EXPECT_EQ(multiplicity(p * g, r[1]), 2);
  EXPECT_EQ(multiplicity(p * g, r[0]), 1);
}

TEST(RealRoots, SignAtIrrationalRoots) {
  // r = √2 as the root of x^4 - 4x^2 + 4 = (x^2 - 2)^2 in (1, 2); its defining polynomial is
  // the square-free part x^2 - 2.
  auto rs = real_roots(P({4, 0, -4, 0, 1}), Q(1), Q(2));
  ASSERT_EQ(rs.size(), 1u);
  Real_root r = rs[0];
  EXPECT_EQ(r.polynomial(), P({-2, 0, 1}));
  EXPECT_EQ(cstate::sign_at(P({-2, 0, 1}), r), 0);         // g = p's factor
  EXPECT_EQ(cstate::sign_at(P({-4, 0, 2}), r), 0);         // 2(x^2 - 2)
  EXPECT_EQ(cstate::sign_at(P({-4, 0, 0, 0, 1}), r), 0);   // x^4 - 4 = (x^2 - 2)(x^2 + 2)
  EXPECT_EQ(cstate::sign_at(P({-1, 1}), r), 1);            // √2 - 1 > 0
  EXPECT_EQ(cstate::sign_at(P({-8, 0, 1}), r), -1);        // 2 - 8 < 0
  EXPECT_EQ(cstate::sign_at(P({-2, 0, 1}) * P({-5, 1}), r), 0);
  EXPECT_EQ(cstate::sign_at(P({3}), r), 1);
  EXPECT_EQ(cstate::sign_at(Polynomial(), r), 0);
  // g = 10^40 (x^3 - 2x) - 1: x^3 - 2x = x(x^2 - 2) vanishes at √2, so g(√2) = -1 < 0, but g
  // has a root within ~10^-40 of √2: no double filter can tell, the refinement must.
  Integer e40;
  mpz_ui_pow_ui(e40.get_mpz_t(), 10, 40);
  const Polynomial g = e40 * P({0, -2, 0, 1}) - P({1});
  const long exact_before = cstate::polynomial_stats().sign_at_exact;
  EXPECT_EQ(cstate::sign_at(g, r), -1);
  EXPECT_EQ(cstate::polynomial_stats().sign_at_exact, exact_before + 1);  // the filter could not
  EXPECT_EQ(cstate::sign_at(g + P({2}), r), 1);
  // √2 given by a user interval on x^4 - 4 = (x^2-2)(x^2+2) equals √2 of x^2 - 2.
  Real_root u(P({-4, 0, 0, 0, 1}), Q(1), Q(2));
  EXPECT_EQ(compare(u, r), 0);
  EXPECT_EQ(compare(r, u), 0);
  // And differs from the root of x^2 - 2 - 10^-40 (scaled: 10^40 x^2 - 2·10^40 - 1), which
  // is larger by ~3.5·10^-41.
  Real_root v(e40 * P({-2, 0, 1}) - P({1}), Q(1), Q(2));
  EXPECT_EQ(compare(u, v), -1);
  EXPECT_EQ(compare(v, r), 1);
  EXPECT_EQ(cstate::sign_at(P({-2, 0, 1}), v), 1);
}

TEST(RealRoots, RefineDiscoversARationalRoot) {
  // (2x - 1)(x^2 - 3) in (0, 1): the only root is 1/2 ((x^2 - 3) < 0 on (0, 1)). As a user
  // interval (1/4, 1) the first bisection point is 5/8, then 7/16...: refine() does not land on
  // 1/2 from (1/4, 1). From (0, 1) the first midpoint is the root.
  Real_root r(P({-1, 2}) * P({-3, 0, 1}), Q(0), Q(1));
  EXPECT_FALSE(r.is_rational());
  r.refine();
  ASSERT_TRUE(r.is_rational());
  EXPECT_EQ(r.rational(), Q(1, 2));
  EXPECT_EQ(r.polynomial(), P({-1, 2}));
  EXPECT_EQ(compare(r, Q(1, 2)), 0);
  // compare() against the rational root itself also discovers it.
  Real_root s(P({-1, 2}) * P({-3, 0, 1}), Q(1, 4), Q(1));
  EXPECT_EQ(compare(s, Q(1, 2)), 0);
  EXPECT_TRUE(s.is_rational());
}

TEST(RealRoots, WilkinsonSevenths) {
  // ∏_{k=1..12} (7x - k): the twelve rational roots k/7, all in (0, 2), increasing.
  Polynomial p = Polynomial::constant(1);
  for (long k = 1; k <= 12; ++k) p *= P({-k, 7});
  auto r = real_roots(p, Q(0), Q(2));
  ASSERT_EQ(r.size(), 12u);
  for (long k = 1; k <= 12; ++k) {
    ASSERT_TRUE(r[k - 1].is_rational()) << k;
    EXPECT_EQ(r[k - 1].rational(), Q(k, 7));
  }
  // (1/7, 12/7) open: k = 2..11, ten roots; (1/7, 2/7): none.
  EXPECT_EQ(real_roots(p, Q(1, 7), Q(12, 7)).size(), 10u);
  EXPECT_FALSE(has_root(p, Q(1, 7), Q(2, 7)));
  EXPECT_TRUE(has_root(p, Q(1, 7), Q(3, 7)));
  auto f = first_root(p, Q(3, 14), Q(2));  // 3/14 is between 1/7 and 2/7: the first is 2/7
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->rational(), Q(2, 7));
  // Perturbed by +1 the roots are no longer rational and stay 12 in number? Not derivable by
  // hand; instead: p · (x^2 - 2) adds √2 ≈ 1.414 between 9/7 ≈ 1.286 and 10/7 ≈ 1.429.
  auto w = real_roots(p * P({-2, 0, 1}), Q(0), Q(2));
  ASSERT_EQ(w.size(), 13u);
  EXPECT_FALSE(w[9].is_rational());
  EXPECT_EQ(compare(w[9], Q(99, 70)), -1);  // 99/70 ≈ 1.41428 > √2 (9801/4900 > 2)
  EXPECT_EQ(w[10].rational(), Q(10, 7));
}

TEST(RealRoots, MignotteCloseRoots) {
  // f = x^8 - 2(100x - 1)^2. On (-1, 1): f < 0 for x < 0 (x^8 < 1 < 2(100x-1)^2) and f > 0
  // only where |100x - 1| < x^4/√2, a window of width ~1.4e-10 around 1/100 where f(1/100) =
  // 10^-16 > 0; f(0) = -2, f(1) < 0. So exactly two roots, one on each side of 1/100, about
  // 1.4e-10 apart. Both irrational (f is monic: rational roots divide 2, and ±1, ±2 are not roots).
  Polynomial ax1 = P({-1, 100});
  Polynomial f = Polynomial::monomial(1, 8) - Integer(2) * ax1 * ax1;
  auto r = real_roots(f, Q(-1), Q(1));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_FALSE(r[0].is_rational());
  EXPECT_FALSE(r[1].is_rational());
  EXPECT_EQ(compare(r[0], Q(1, 100)), -1);
  EXPECT_EQ(compare(r[1], Q(1, 100)), 1);
  EXPECT_EQ(compare(r[0], r[1]), -1);
  // 1/100 ± 10^-9 lie outside the window.
  EXPECT_EQ(compare(r[0], Q(1, 100) - Q(1, 1000000000)), 1);
  EXPECT_EQ(compare(r[1], Q(1, 100) + Q(1, 1000000000)), -1);
  EXPECT_TRUE(has_root(f, Q(1, 100), Q(1)));
  EXPECT_TRUE(has_root(f, Q(-1), Q(1, 100)));
  // Harder: x^12 - 2(10^6 x - 1)^2, roots ~ 10^-42 apart around 10^-6.
  Polynomial bx1 = Polynomial(std::vector<Integer>{Integer(-1), Integer(1000000)});
  Polynomial g = Polynomial::monomial(1, 12) - Integer(2) * bx1 * bx1;
  auto s = real_roots(g, Q(0), Q(1));
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(compare(s[0], Q(1, 1000000)), -1);
  EXPECT_EQ(compare(s[1], Q(1, 1000000)), 1);
  EXPECT_EQ(compare(s[0], s[1]), -1);
  // The sign of g' at each: + at the smaller (g rises through 0), - at the larger.
  EXPECT_EQ(cstate::sign_at(g.derivative(), s[0]), 1);
  EXPECT_EQ(cstate::sign_at(g.derivative(), s[1]), -1);
}

TEST(RealRoots, PolynomialWithRootsModEveryPrime) {
  // x^4 - 10x^2 + 1 (roots ±√2 ± √3) has a root modulo every prime but no rational root:
  // the modular count cannot prove irrationality, Hensel lifting plus reconstruction does.
  // √3 - √2 ≈ 0.31784 and √2 + √3 ≈ 3.14626; times (3x - 1) adds 1/3 ≈ 0.3333 between them.
  const Polynomial p = P({1, 0, -10, 0, 1}) * P({-1, 3});
  auto r = real_roots(p, Q(0), Q(4));
  ASSERT_EQ(r.size(), 3u);
  EXPECT_FALSE(r[0].is_rational());
  EXPECT_EQ(compare(r[0], Q(3178, 10000)), 1);
  EXPECT_EQ(compare(r[0], Q(3179, 10000)), -1);
  ASSERT_TRUE(r[1].is_rational());
  EXPECT_EQ(r[1].rational(), Q(1, 3));
  EXPECT_FALSE(r[2].is_rational());
  EXPECT_EQ(compare(r[2], Q(3146, 1000)), 1);
  EXPECT_EQ(compare(r[2], Q(3147, 1000)), -1);
}

TEST(RealRoots, LargeCoefficientsAndRationalRoots) {
  // (b x - a) with 120-bit a, b times (x^2 - 5) times 2^300: the root a/b is found as that
  // rational (by Hensel lifting: not a bisection point), √5 stays irrational.
  std::mt19937_64 gen(7);
  for (int trial = 0; trial < 20; ++trial) {
    Integer a = 1, b = 1;
    for (int i = 0; i < 2; ++i) {
      a = (a << 60) + Integer(static_cast<unsigned long>(gen() >> 4));
      b = (b << 60) + Integer(static_cast<unsigned long>(gen() >> 4));
    }
    Rational root(a, b << 1);  // in (0, 1): a < 2b
    root.canonicalize();
    Integer scale = Integer(1) << 300;
    const Polynomial p = scale * linear(root) * P({-5, 0, 1});
    auto r = real_roots(p, Q(0), Q(3));
    ASSERT_EQ(r.size(), 2u);
    ASSERT_TRUE(r[0].is_rational()) << trial;
    EXPECT_EQ(r[0].rational(), root);
    EXPECT_FALSE(r[1].is_rational());
    EXPECT_EQ(compare(r[1], Q(2236, 1000)), 1);  // √5 ≈ 2.23607
    EXPECT_EQ(compare(r[1], Q(2237, 1000)), -1);
    EXPECT_TRUE(has_root(p, Q(0), Q(1)));
    EXPECT_EQ(cstate::sign_at(p, r[1]), 0);
  }
}

namespace {

// A random product of known factors: distinct rational roots n/d, pairs ±√m (m not a square),
// an (x^2 + 1) without real roots, some factors squared; the known real roots are returned.
struct Known {
  Polynomial p;
  std::vector<Rational> rational;  // distinct
  std::vector<long> sqrt_of;       // ±√m are roots, m > 0 not a square, distinct
  std::vector<int> mult_rational;
};

Known random_product(std::mt19937_64& gen) {
  Known k;
  k.p = Polynomial::constant(std::uniform_int_distribution<long>(1, 9)(gen));
  const int nlin = std::uniform_int_distribution<int>(0, 5)(gen);
  for (int i = 0; i < nlin; ++i) {
    Rational r = Q(std::uniform_int_distribution<long>(-30, 30)(gen), std::uniform_int_distribution<long>(1, 12)(gen));
    if (std::find(k.rational.begin(), k.rational.end(), r) != k.rational.end()) continue;
    const int m = std::uniform_int_distribution<int>(1, 4)(gen) == 1 ? 2 : 1;
    k.rational.push_back(r);
    k.mult_rational.push_back(m);
    k.p *= power(linear(r), m);
  }
  const long nonsquares[] = {2, 3, 5, 6, 7, 10, 11, 13, 14, 15};
  const int nq = std::uniform_int_distribution<int>(0, 3)(gen);
  for (int i = 0; i < nq; ++i) {
    long m = nonsquares[std::uniform_int_distribution<int>(0, 9)(gen)];
    if (std::find(k.sqrt_of.begin(), k.sqrt_of.end(), m) != k.sqrt_of.end()) continue;
    k.sqrt_of.push_back(m);
    k.p *= P({-m, 0, 1});
  }
  if (std::uniform_int_distribution<int>(0, 2)(gen) == 0) k.p *= P({1, 0, 1});
  return k;
}

// Does the irrational root r equal s·√m (s = ±1)?  lo, hi of the same sign as s and
// lo^2 < m < hi^2 (in the right order) pins it down, since r's interval holds one root only
// and the other known roots differ.
bool is_signed_sqrt(const Real_root& r, long m, int s) {
  if (s > 0) return r.lo() >= 0 && r.lo() * r.lo() < m && m < r.hi() * r.hi();
  return r.hi() <= 0 && r.hi() * r.hi() < m && m < r.lo() * r.lo();
}

}  // namespace

TEST(RealRoots, RandomProductsOfKnownFactors) {
  std::mt19937_64 gen(20261216);
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Known k = random_product(gen);
    if (k.p.degree() < 1) continue;
    const Rational lo = Q(std::uniform_int_distribution<long>(-40, 0)(gen), std::uniform_int_distribution<long>(1, 5)(gen));
    const Rational hi = lo + Q(std::uniform_int_distribution<long>(1, 60)(gen), std::uniform_int_distribution<long>(1, 5)(gen));
    // Expected: the known roots strictly inside (lo, hi), increasing (compared via doubles of
    // exact values is not allowed; order rationals exactly, √m by squares).
    struct Expected {
      bool rational;
      Rational value;  // for rationals
      long m = 0;
      int s = 0;
      int mult = 1;
      double approx;
    };
    std::vector<Expected> ex;
    for (std::size_t i = 0; i < k.rational.size(); ++i)
      if (lo < k.rational[i] && k.rational[i] < hi)
        ex.push_back({true, k.rational[i], 0, 0, k.mult_rational[i], k.rational[i].get_d()});
    for (long m : k.sqrt_of)
      for (int s : {-1, 1}) {
        // s√m in (lo, hi), exactly: compare squares on the right side of 0.
        auto less = [&](const Rational& x, int sign) {  // x < sign·√m ?
          if (sign > 0) return x < 0 || x * x < m;
          return x < 0 && x * x > m;
        };
        const bool above_lo = less(lo, s);
        const bool below_hi = !less(hi, s) && !(hi * hi == m);
        if (above_lo && below_hi) ex.push_back({false, 0, m, s, 1, s * std::sqrt(double(m))});
      }
    std::sort(ex.begin(), ex.end(), [](const Expected& a, const Expected& b) { return a.approx < b.approx; });
    auto r = real_roots(k.p, lo, hi);
    ASSERT_EQ(r.size(), ex.size()) << k.p.to_string() << " on (" << lo.get_str() << ", " << hi.get_str() << ")";
    for (std::size_t i = 0; i < r.size(); ++i) {
      ASSERT_EQ(r[i].is_rational(), ex[i].rational) << k.p.to_string() << " root " << i;
      if (ex[i].rational) {
        EXPECT_EQ(r[i].rational(), ex[i].value);
      } else {
        // Refine until its interval excludes every other known root, then check it is s√m.
        r[i].refine_until_width_below(Q(1, 1000));
        EXPECT_TRUE(is_signed_sqrt(r[i], ex[i].m, ex[i].s)) << k.p.to_string() << " root " << r[i].to_string();
      }
      EXPECT_EQ(multiplicity(k.p, r[i]), ex[i].mult);
      if (i + 1 < r.size()) {
        EXPECT_EQ(compare(r[i], r[i + 1]), -1);
      }
    }
    EXPECT_EQ(has_root(k.p, lo, hi), !ex.empty());
    auto f = first_root(k.p, lo, hi);
    ASSERT_EQ(f.has_value(), !ex.empty());
    if (f) {
      EXPECT_EQ(compare(*f, r[0]), 0);
    }
    ++checked;
  }
  EXPECT_GT(checked, 250);
}

namespace {

// An independent oracle: Sturm sequences over Q (plain mpq Euclid, nothing shared with the
// Descartes code). The number of distinct roots of p in the open (lo, hi).
using Qpoly = std::vector<Rational>;

Qpoly to_q(const Polynomial& p) {
  Qpoly r;
  for (const auto& c : p.coefficients()) r.emplace_back(c);
  return r;
}

void trim_q(Qpoly& a) {
  while (!a.empty() && sgn(a.back()) == 0) a.pop_back();
}

Qpoly rem_q(Qpoly a, const Qpoly& b) {
  while (a.size() >= b.size() && !a.empty()) {
    const Rational f = a.back() / b.back();
    const std::size_t shift = a.size() - b.size();
    for (std::size_t j = 0; j < b.size(); ++j) a[j + shift] -= f * b[j];
    a.pop_back();
    trim_q(a);
  }
  return a;
}

int sign_q(const Qpoly& a, const Rational& x) {
  Rational v = 0;
  for (std::size_t i = a.size(); i-- > 0;) v = v * x + a[i];
  return sgn(v);
}

// a / (x − r) by synthetic division while r is a root (the roots of a other than r keep
// their multiplicities; roots equal to r are removed).
Qpoly deflate(Qpoly a, const Rational& r) {
  while (a.size() > 1 && sign_q(a, r) == 0) {
    Qpoly q(a.size() - 1);
    Rational carry = 0;
    for (std::size_t i = a.size(); i-- > 1;) {
      carry = carry * r + a[i];
      q[i - 1] = carry;
    }
    a = q;
  }
  return a;
}

int sturm_count(const Polynomial& p, const Rational& lo, const Rational& hi) {
  // With p(lo) ≠ 0 ≠ p(hi), V(lo) − V(hi) is the number of distinct roots in (lo, hi); roots
  // at the ends are divided out first (they are not in the open interval).
  Qpoly a = deflate(deflate(to_q(p), lo), hi), b;
  for (std::size_t i = 1; i < a.size(); ++i) b.push_back(a[i] * static_cast<long>(i));
  std::vector<Qpoly> chain{a};
  while (!b.empty()) {
    chain.push_back(b);
    Qpoly r = rem_q(chain[chain.size() - 2], b);
    for (auto& x : r) x = -x;
    b = r;
  }
  auto V = [&](const Rational& x) {
    int v = 0, last = 0;
    for (const auto& q : chain) {
      const int s = sign_q(q, x);
      if (s == 0) continue;
      if (last != 0 && s != last) ++v;
      last = s;
    }
    return v;
  };
  return V(lo) - V(hi);
}

}  // namespace

TEST(HasRoot, AgreesWithRealRootsOnRandomPolynomials) {
  // The filter must never be wrong: has_root == !real_roots.empty() on 3000 random
  // polynomials (small and 200-bit coefficients, dense and with known rational roots at
  // the interval ends or inside) and intervals.
  std::mt19937_64 gen(42);
  int with_roots = 0;
  const cstate::Polynomial_stats before = cstate::polynomial_stats();
  for (int trial = 0; trial < 3000; ++trial) {
    const int d = std::uniform_int_distribution<int>(1, 10)(gen);
    std::vector<Integer> c(static_cast<std::size_t>(d) + 1);
    const bool big = trial % 3 == 0;
    for (auto& x : c) {
      x = std::uniform_int_distribution<long>(-20, 20)(gen);
      if (big) x = (x << 200) + Integer(static_cast<unsigned long>(gen()));
    }
    if (sgn(c.back()) == 0) c.back() = 1;
    Polynomial p(std::move(c));
    Rational lo = Q(std::uniform_int_distribution<long>(-30, 30)(gen), std::uniform_int_distribution<long>(1, 8)(gen));
    Rational hi = lo + Q(std::uniform_int_distribution<long>(1, 40)(gen), std::uniform_int_distribution<long>(1, 16)(gen));
    if (trial % 5 == 1) p *= linear(lo);                       // a root at the left end
    if (trial % 5 == 2) p *= linear(hi) * linear(hi);          // a double root at the right end
    if (trial % 5 == 3) p *= linear((lo + hi) / 3 + lo * 2 / 3);  // a root inside
    if (trial % 7 == 4) p *= power(P({-1, 3}), 2);             // a double root at 1/3
    const auto r = real_roots(p, lo, hi);
    ASSERT_EQ(static_cast<int>(r.size()), sturm_count(p, lo, hi)) << p.to_string() << " on (" << lo.get_str() << ", " << hi.get_str() << ")";
    ASSERT_EQ(has_root(p, lo, hi), !r.empty()) << p.to_string() << " on (" << lo.get_str() << ", " << hi.get_str() << ")";
    for (std::size_t i = 0; i < r.size(); ++i) {
      Real_root x = r[i];
      EXPECT_EQ(compare(x, lo), 1);
      EXPECT_EQ(compare(x, hi), -1);
      EXPECT_EQ(cstate::sign_at(p, x), 0);
      if (i + 1 < r.size()) {
        Real_root y = r[i + 1];
        EXPECT_EQ(compare(x, y), -1);
      }
    }
    if (!r.empty()) ++with_roots;
  }
  EXPECT_GT(with_roots, 500);
  EXPECT_LT(with_roots, 2900);
  // Both paths ran: the filter settled most calls, the exact path the rest.
  const cstate::Polynomial_stats& after = cstate::polynomial_stats();
  const long calls = after.has_root_calls - before.has_root_calls, exact = after.has_root_exact - before.has_root_exact;
  EXPECT_EQ(calls, 3000);
  EXPECT_GT(exact, 100);
  EXPECT_LT(exact, 2000);
}

TEST(HasRoot, NarrowIntervalsNearRoots) {
  // √2 against intervals (a, b) shrinking onto it, on both sides: the exact path decides when
  // the filter cannot. 1414213562373/10^12 < √2 < 1414213562374/10^12.
  const Polynomial p = P({-2, 0, 1});
  const Integer e12("1000000000000");
  const Rational a(Integer("1414213562373"), e12), b(Integer("1414213562374"), e12);
  EXPECT_TRUE(has_root(p, a, b));
  EXPECT_FALSE(has_root(p, b, b + Rational(1, 1000000)));
  EXPECT_FALSE(has_root(p, a - Rational(1, 1000000), a));
  // (x - 1/3)^2 + 10^-30 has no real root, but is within 10^-30 of 0 at 1/3.
  Integer e30;
  mpz_ui_pow_ui(e30.get_mpz_t(), 10, 30);
  const Polynomial q = e30 * power(P({-1, 3}), 2) + Polynomial::constant(9);
  EXPECT_FALSE(has_root(q, Q(0), Q(1)));
  EXPECT_FALSE(has_root(q - Polynomial::constant(9), Q(0), Q(1, 3)));
  EXPECT_TRUE(has_root(q - Polynomial::constant(18), Q(0), Q(1, 3)));
}

TEST(BadInput, ZeroPolynomialAndEmptyIntervalsAreRefused) {
  const Polynomial zero;
  EXPECT_TRUE(contains(precondition_message([&] { real_roots(zero, Q(0), Q(1)); }), "real_roots: the zero polynomial"));
  EXPECT_TRUE(contains(precondition_message([&] { has_root(zero, Q(0), Q(1)); }), "has_root: the zero polynomial"));
  EXPECT_TRUE(contains(precondition_message([&] { first_root(zero, Q(0), Q(1)); }), "first_root: the zero polynomial"));
  EXPECT_TRUE(contains(precondition_message([&] { real_roots(P({1, 1}), Q(1), Q(1)); }), "needs lo < hi, got (1, 1)"));
  EXPECT_TRUE(contains(precondition_message([&] { has_root(P({1, 1}), Q(2), Q(1)); }), "needs lo < hi, got (2, 1)"));
  EXPECT_TRUE(real_roots(P({5}), Q(0), Q(1)).empty());  // a nonzero constant has no root
  EXPECT_FALSE(has_root(P({5}), Q(0), Q(1)));
  Real_root r(P({-2, 0, 1}), Q(1), Q(2));
  EXPECT_TRUE(contains(precondition_message([&] { multiplicity(zero, r); }), "zero polynomial"));
  EXPECT_TRUE(contains(precondition_message([&] { r.refine_until_width_below(Q(0)); }), "positive"));
}

TEST(BadInput, RealRootPreconditionsAreChecked) {
  const Polynomial p = P({-2, 0, 1});
  EXPECT_TRUE(contains(precondition_message([&] { Real_root(p, Q(2), Q(1)); }), "needs lo < hi"));
  EXPECT_TRUE(contains(precondition_message([&] { Real_root(p, Q(0), Q(1)); }), "no root or more than one"));
  // x^2 - 2 at ±2 is +2 at both ends: zero or two roots.
  EXPECT_TRUE(contains(precondition_message([&] { Real_root(p, Q(-2), Q(2)); }), "no root or more than one"));
  // x^3 - x: -6 at -2, 6 at 2 (odd), but three roots -1, 0, 1.
  EXPECT_TRUE(contains(precondition_message([&] { Real_root(P({0, -1, 0, 1}), Q(-2), Q(2)); }), "more than one"));
  EXPECT_TRUE(contains(precondition_message([&] { Real_root(power(p, 2), Q(1), Q(2)); }), "not square-free"));
  EXPECT_TRUE(contains(precondition_message([&] { Real_root(P({-1, 0, 1}), Q(1), Q(2)); }), "vanishes at an end"));
  EXPECT_TRUE(contains(precondition_message([&] { Real_root(P({3}), Q(1), Q(2)); }), "degree >= 1"));
  // The message names the polynomial and the interval.
  EXPECT_TRUE(contains(precondition_message([&] { Real_root(p, Q(0), Q(1, 2)); }), "Real_root(x^2 - 2, 0, 1/2)"));
  // A valid one is stored primitive.
  Real_root r(Integer(-3) * p, Q(1), Q(2));
  EXPECT_EQ(r.polynomial(), p);
  EXPECT_EQ(Real_root(Q(3, 2)).to_string(), "3/2");
  EXPECT_EQ(Real_root(Q(3, 2)).polynomial(), P({-3, 2}));
}

TEST(RealRoots, ExtremeMagnitudesBypassTheFilterSafely) {
  // Ends beyond 2^900 (or closer to 0 than 2^-900) are not put in doubles; the exact path
  // answers. x - 2^1000 has its root 2^1000 in (0, 2^1001); 2^1000 x - 1 has 2^-1000 in (0, 1).
  const Integer big = Integer(1) << 1000;
  const Polynomial far(std::vector<Integer>{-big, Integer(1)});
  EXPECT_TRUE(has_root(far, Q(0), Rational(big * 2)));
  EXPECT_FALSE(has_root(far, Q(0), Rational(big)));  // the root is the end
  auto r = real_roots(far, Q(0), Rational(big * 2));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].rational(), Rational(big));
  const Polynomial near(std::vector<Integer>{Integer(-1), big});
  EXPECT_TRUE(has_root(near, Q(0), Q(1)));
  EXPECT_FALSE(has_root(near, Rational(Integer(1), big), Q(1)));
  auto s = real_roots(near, Q(0), Q(1));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].rational(), Rational(Integer(1), big));
  // Coefficients of 3000 bits: x^2 - 2 times 2^3000 + the same polynomial: roots unchanged.
  const Polynomial huge = (Integer(1) << 3000) * P({-2, 0, 1}) + P({-2, 0, 1});
  EXPECT_TRUE(has_root(huge, Q(1), Q(2)));
  EXPECT_FALSE(has_root(huge, Q(3, 2), Q(2)));
  auto h = real_roots(huge, Q(0), Q(2));
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(compare(h[0], Q(7, 5)), 1);
  EXPECT_EQ(h[0].polynomial(), P({-2, 0, 1}));  // primitive part
}

TEST(RealRoots, SmallCases) {
  // 2x - 1 on (0, 1): 1/2. x (x^2 - 2) on (-1/3, 1): the root 0 is no bisection point of
  // (-1/3, 1) (first midpoint 1/3, then 1/6 ...: dyadic offsets of -1/3, never 0), so it is
  // found as a rational root by the modular/Hensel step (c0 = 0: the root 0 directly).
  auto a = real_roots(P({-1, 2}), Q(0), Q(1));
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].rational(), Q(1, 2));
  auto b = real_roots(P({0, -2, 0, 1}), Q(-1, 3), Q(1));
  ASSERT_EQ(b.size(), 1u);
  ASSERT_TRUE(b[0].is_rational());
  EXPECT_EQ(b[0].rational(), Q(0));
  // (5x - 2)(x^2 - 2) on (0, 3/2): 2/5 is found exactly, √2 stays irrational.
  auto c = real_roots(P({-2, 5}) * P({-2, 0, 1}), Q(0), Q(3, 2));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].rational(), Q(2, 5));
  EXPECT_FALSE(c[1].is_rational());
  // A rational Real_root: sign_at, multiplicity and compare use the rational directly.
  Real_root h(Q(1, 2));
  EXPECT_EQ(cstate::sign_at(P({-1, 2}), h), 0);
  EXPECT_EQ(cstate::sign_at(P({-2, 0, 1}), h), -1);
  EXPECT_EQ(multiplicity(power(P({-1, 2}), 3) * P({1, 1}), h), 3);
  EXPECT_EQ(compare(h, c[1]), -1);
  EXPECT_EQ(compare(c[1], h), 1);
  Real_root h2(Q(2, 4));
  EXPECT_EQ(compare(h, h2), 0);
  // first_root when the first root is irrational: x^2 - 2 times (x - 2) on (0, 3): √2.
  auto f = first_root(P({-2, 0, 1}) * P({-2, 1}), Q(0), Q(3));
  ASSERT_TRUE(f.has_value());
  EXPECT_FALSE(f->is_rational());
  EXPECT_EQ(compare(*f, Q(3, 2)), -1);
  EXPECT_FALSE(first_root(P({-2, 0, 1}), Q(2), Q(3)).has_value());
}

TEST(RealRoots, LinearAndQuadraticClosedFormsAgreeWithTheGeneralPath) {
  // Degrees 1 and 2 take a closed form (the rational −c0/c1; the discriminant, a perfect
  // square or not, and the vertex between the two roots). The general path (Descartes
  // bisection, rational roots by modular counts and lifting) runs on p · (x² + 1), which
  // has the same real roots, so the two answers must be the same numbers, equally rational,
  // in the same order; every irrational answer's interval must pass Real_root's checked
  // constructor (square-free, nonzero ends, one root inside). Hand cases first: x² − 2 on
  // (−2, 2) (the vertex 0 splits ±√2), on (−2, 0) (−√2 only), on (0, 2), and on (3/2, 2)
  // (none: both roots left of 3/2); 4x² − 4x + 1 = (2x − 1)² (Δ = 0: 1/2); 6x² − 5x + 1 =
  // (2x − 1)(3x − 1) (Δ = 1: 1/3, 1/2); −x² + 3 (a < 0: ±√3).
  struct Case {
    Polynomial p;
    Rational lo, hi;
    std::size_t n;
  };
  std::vector<Case> cases{{P({-2, 0, 1}), Q(-2), Q(2), 2},      {P({-2, 0, 1}), Q(-2), Q(0), 1},
                          {P({-2, 0, 1}), Q(0), Q(2), 1},       {P({-2, 0, 1}), Q(3, 2), Q(2), 0},
                          {P({1, -4, 4}), Q(0), Q(1), 1},       {P({1, -5, 6}), Q(0), Q(1), 2},
                          {P({1, -5, 6}), Q(1, 3), Q(1, 2), 0}, {P({3, 0, -1}), Q(-2), Q(2), 2},
                          {P({-3, 7}), Q(0), Q(1), 1},          {P({-3, 7}), Q(3, 7), Q(1), 0}};
  std::mt19937_64 rng(20261217);
  std::uniform_int_distribution<long> coef(-60, 60), big(-(1L << 40), 1L << 40), end(-40, 40), den(1, 9);
  for (int i = 0; i < 400; ++i) {
    const bool large = i % 4 == 3;
    auto c = [&]() { return large ? big(rng) : coef(rng); };
    long a = c();
    if (a == 0) a = 1;
    Polynomial p = i % 5 == 0 ? P({c(), a}) : P({c(), c(), a});
    if (i % 7 == 0) p = P({-3, 1}) * P({5, a % 7 == 0 ? 2 : a % 7});  // rational roots
    Rational lo = Q(end(rng), den(rng)), hi = Q(end(rng), den(rng));
    if (lo == hi) continue;
    if (hi < lo) std::swap(lo, hi);
    cases.push_back({p, lo, hi, 99});
  }
  for (auto& cs : cases) {
    const std::string what = cs.p.to_string() + " on (" + cstate::to_string(cs.lo) + ", " + cstate::to_string(cs.hi) + ")";
    auto fast = real_roots(cs.p, cs.lo, cs.hi);
    auto general = real_roots(cs.p * P({1, 0, 1}), cs.lo, cs.hi);
    if (cs.n != 99) {
      EXPECT_EQ(fast.size(), cs.n) << what;
    }
    ASSERT_EQ(fast.size(), general.size()) << what;
    for (std::size_t k = 0; k < fast.size(); ++k) {
      EXPECT_EQ(fast[k].is_rational(), general[k].is_rational()) << what;
      EXPECT_EQ(compare(fast[k], general[k]), 0) << what;
      if (!fast[k].is_rational()) {
        EXPECT_NO_THROW(Real_root(fast[k].polynomial(), fast[k].lo(), fast[k].hi())) << what;
        EXPECT_TRUE(cs.lo <= fast[k].lo() && fast[k].hi() <= cs.hi) << what;
      }
    }
    auto first = first_root(cs.p, cs.lo, cs.hi);
    ASSERT_EQ(first.has_value(), !fast.empty()) << what;
    if (first) {
      EXPECT_EQ(compare(*first, fast[0]), 0) << what;
    }
  }
}

TEST(Polynomial, FilteredSignAgreesWithExactValue) {
  // sign_at (interval filter, then exact) against the sign of value_at (mpq, no filter), at
  // random rationals and at exact roots, on polynomials that vanish or nearly vanish there:
  // p = (b x - a) q + e with e in {0, ±1} and q random with 150-bit coefficients.
  std::mt19937_64 gen(99);
  int zeros = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Rational x = Q(std::uniform_int_distribution<long>(-1000000, 1000000)(gen),
                         std::uniform_int_distribution<long>(1, 1000000)(gen));
    std::vector<Integer> c(static_cast<std::size_t>(std::uniform_int_distribution<int>(1, 8)(gen)));
    for (auto& v : c) v = (Integer(std::uniform_int_distribution<long>(-9, 9)(gen)) << 150) + Integer(static_cast<long>(gen() >> 2));
    const long e = std::uniform_int_distribution<long>(-1, 1)(gen);
    const Polynomial p = linear(x) * Polynomial(std::move(c)) + Polynomial::constant(e);
    const std::vector<Rational> points{x, Rational(x + Q(1, 1000000007)), Rational(x - Rational(1) / (Integer(1) << 80))};
    for (const Rational& at : points) {
      const int exact = sgn(p.value_at(at));
      EXPECT_EQ(p.sign_at(at), exact) << p.to_string() << " at " << at.get_str();
      if (exact == 0) ++zeros;
    }
  }
  EXPECT_GT(zeros, 300);  // p(x) = 0 whenever e = 0
}

TEST(HasRoot, MixedMagnitudesAgreeWithSturm) {
  // Coefficients c_i · 2^k_i with k_i up to 1500 bits apart: the filter scales by the largest
  // and rounds the tiny ones to [0, 2^-1000]-wide intervals; it must stay an enclosure.
  // Intervals of ends with 1..60-bit denominators. Checked against the Sturm count.
  std::mt19937_64 gen(1500);
  for (int trial = 0; trial < 400; ++trial) {
    const int d = std::uniform_int_distribution<int>(1, 7)(gen);
    std::vector<Integer> c(static_cast<std::size_t>(d) + 1);
    for (auto& x : c) {
      x = Integer(std::uniform_int_distribution<long>(-5, 5)(gen));
      x <<= std::uniform_int_distribution<int>(0, 1500)(gen);
    }
    if (sgn(c.back()) == 0) c.back() = 1;
    Polynomial p(std::move(c));
    const long den = std::uniform_int_distribution<long>(1, 1L << std::uniform_int_distribution<int>(1, 60)(gen))(gen);
    const Rational lo = Q(std::uniform_int_distribution<long>(-3 * den, 3 * den)(gen), den);
    const Rational hi = lo + Q(std::uniform_int_distribution<long>(1, 4 * den)(gen), den);
    if (trial % 4 == 1) p *= linear(lo);
    if (trial % 4 == 2) p *= linear((lo + hi) / 2 + Q(1, 1000003) * (hi - lo));
    const int n = sturm_count(p, lo, hi);
    ASSERT_EQ(has_root(p, lo, hi), n > 0) << p.to_string() << " on (" << lo.get_str() << ", " << hi.get_str() << ")";
    ASSERT_EQ(static_cast<int>(real_roots(p, lo, hi).size()), n);
  }
}
