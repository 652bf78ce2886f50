// cstate/kernel/polynomial.hpp — univariate integer polynomials and their real roots, exactly.
//
// The certifier of motion paths (DESIGN.md §8) decides signs of univariate polynomials in the
// path parameter σ. This header gives it:
//   - Polynomial: c0 + c1 x + ... + cd x^d over Z, with exact gcd, square-free part, division;
//   - Real_root: a real algebraic number (a rational, or the unique root of a square-free
//     primitive integer polynomial in an open rational interval), exact comparisons and signs;
//   - real_roots / first_root / has_root: exact real root isolation on an open interval.
//
// Method (polynomial.cpp):
//   - Isolation: (lo, hi) is mapped onto (0, 1) by an integer substitution x = (α + β t)/γ,
//     then Descartes' rule of signs with bisection (Vincent–Collins–Akritas: Taylor shifts by
//     1 and scalings by 2 on integer coefficients, no mpq in the loop) isolates the roots of
//     the square-free part, left to right (first_root stops at the first).
//   - Rational roots are found exactly: a bisection point that is a root is kept as that
//     rational; for the others, the roots of the polynomial modulo small primes are counted
//     (no root mod q proves that no rational root exists) and, when that does not settle it,
//     those roots are Hensel-lifted and rationally reconstructed (every rational root u/v has
//     v | lc, u | c0, so a precision 2(|c0| + 1)|lc| finds all), each candidate checked exactly.
//   - Filters (CGAL::Interval_nt under directed rounding, inside the .cpp): has_root runs
//     interval Horner on [lo, hi], then the signs at the ends (opposite: a root), made exact
//     when the interval cannot tell — a root at an end is then divided out, with its
//     multiplicity, of the next test — then Descartes' rule on interval coefficients of the
//     mapped polynomial; the exact bisection runs only when none of that is certain.
//     sign_at(g, r) runs interval Horner of g on r's interval, bisects r a few times, then
//     decides zero by a gcd and refines until g has no root in r's interval.
//     Polynomial::sign_at itself is filtered by interval Horner at the point.
//   - Coprimality (square-freeness, sign_at's zero test) is first tested modulo a 61-bit prime
//     (degree 0 there proves coprime over Q); the exact primitive-PRS gcd runs only otherwise.
//
// Conventions: "in (lo, hi)" is the OPEN interval — a root at an endpoint is not in it. The
// zero polynomial has degree -1. Errors: Precondition_error with a message naming the routine.
#pragma once

#include "cstate/kernel/number.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace cstate {

/// A polynomial c0 + c1 x + ... + cd x^d over Z (leading coefficient nonzero; the zero
/// polynomial has degree -1 and no coefficients).
class Polynomial {
 public:
  /// The zero polynomial.
  Polynomial() = default;
  /// c[i] is the coefficient of x^i; leading zeros are trimmed.
  explicit Polynomial(std::vector<Integer> c);
  static Polynomial constant(const Integer& c);
  /// c x^degree (the zero polynomial when c == 0). Precondition: degree >= 0.
  static Polynomial monomial(const Integer& c, int degree);
  /// The polynomial den(r)·x − num(r), primitive with positive leading coefficient, whose root is r.
  static Polynomial linear_with_root(const Rational& r);

  int degree() const { return static_cast<int>(c_.size()) - 1; }
  bool is_zero() const { return c_.empty(); }
  const std::vector<Integer>& coefficients() const { return c_; }
  /// The coefficient of x^i; 0 outside [0, degree].
  Integer coefficient(int i) const;
  /// The leading coefficient (0 for the zero polynomial).
  Integer leading_coefficient() const;

  Polynomial& operator+=(const Polynomial& o);
  Polynomial& operator-=(const Polynomial& o);
  Polynomial& operator*=(const Polynomial& o);
  friend Polynomial operator+(Polynomial a, const Polynomial& b) { return a += b; }
  friend Polynomial operator-(Polynomial a, const Polynomial& b) { return a -= b; }
  friend Polynomial operator*(const Polynomial& a, const Polynomial& b);
  friend Polynomial operator-(Polynomial a);
  friend Polynomial operator*(const Integer& k, Polynomial a);
  friend bool operator==(const Polynomial& a, const Polynomial& b) { return a.c_ == b.c_; }

  Polynomial derivative() const;
  /// The gcd of the coefficients (>= 0; 0 for the zero polynomial).
  Integer content() const;
  /// Divided by the content, leading coefficient > 0 (zero stays zero).
  Polynomial primitive_part() const;

  /// The sign of p(x), exact: an interval Horner filter, else homogeneous Horner evaluation
  /// of b^d p(a/b) over Z (x = a/b, b > 0).
  int sign_at(const Rational& x) const;
  Rational value_at(const Rational& x) const;
  /// The sign of p on (x, x + ε) for all small ε > 0 (the first nonzero derivative at x);
  /// 0 only for the zero polynomial.
  int sign_right_of(const Rational& x) const;
  /// The sign of p on (x − ε, x) for all small ε > 0; 0 only for the zero polynomial.
  int sign_left_of(const Rational& x) const;
  /// "3*x^2 - 2*x + 1", "x^2 - 2", "-x", "0".
  std::string to_string() const;

 private:
  void trim();
  std::vector<Integer> c_;
};

/// The gcd over Q, as a primitive integer polynomial with positive leading coefficient;
/// gcd(0, 0) = 0, gcd(p, 0) = primitive_part(p). Primitive PRS, after a modular coprimality test.
Polynomial gcd(const Polynomial& a, const Polynomial& b);
/// p / gcd(p, p'), primitive with positive leading coefficient: the product of the distinct
/// irreducible factors of p. A nonzero constant gives 1; the zero polynomial gives 0.
Polynomial square_free_part(const Polynomial& p);
/// q with p = q · d exactly and q over Z. Throws Precondition_error if d is zero or does not
/// divide p with an integer quotient (for a primitive d, dividing over Q is the same thing).
Polynomial exact_quotient(const Polynomial& p, const Polynomial& d);

/// A real algebraic number: a rational, or the unique real root of a square-free primitive
/// integer polynomial inside an open interval (lo, hi) with rational ends that contains no
/// other root of it (and none at lo or hi). Copies share the defining polynomial.
class Real_root {
 public:
  explicit Real_root(Rational r);
  /// Precondition (checked, Precondition_error): lo < hi, p square-free, p(lo) ≠ 0 ≠ p(hi),
  /// exactly one root of p in (lo, hi). p is stored as its primitive part. If the root is a
  /// rational (a bisection point, found by refine()), the number becomes rational.
  Real_root(Polynomial p, Rational lo, Rational hi);

  bool is_rational() const { return rational_; }
  /// Precondition is_rational() (Precondition_error otherwise).
  const Rational& rational() const;
  /// The defining square-free polynomial (den·x − num for a rational).
  const Polynomial& polynomial() const { return *poly_; }
  /// The isolating interval; lo == hi == r for rationals.
  const Rational& lo() const { return lo_; }
  const Rational& hi() const { return hi_; }
  /// Halves the interval (no-op for a rational); becomes rational if the midpoint is the root.
  void refine();
  /// Refines until hi − lo < w (w > 0; a rational is already there).
  void refine_until_width_below(const Rational& w);
  /// An approximation, for proposals and printing only (never for decisions).
  double to_double() const;
  /// "3/2" or "root of x^2 - 2 in (1, 3/2)".
  std::string to_string() const;

 private:
  Real_root(std::shared_ptr<const Polynomial> p, Rational lo, Rational hi, int sign_lo);
  // The interval shrinks to (lo, m) or (m, hi), given the sign of polynomial() at m inside.
  void shrink_to(const Rational& m, int sign_at_m);
  void make_rational(const Rational& r);
  friend int compare(Real_root& a, const Rational& b);
  friend struct Real_root_access;

  std::shared_ptr<const Polynomial> poly_;
  Rational lo_, hi_;
  int sign_lo_ = 0;  // the sign of polynomial() at lo_ (nonzero for an irrational root)
  bool rational_ = false;
};

/// -1, 0 or 1 as a < b, a == b, a > b; exact (refines a as needed, at most one evaluation).
int compare(Real_root& a, const Rational& b);
/// Exact (gcd test for equality, refinement until the intervals are disjoint otherwise).
int compare(Real_root& a, Real_root& b);
/// The sign of g at r, exact: an interval filter on r's interval first; zero is decided by
/// gcd(g, polynomial of r) having r as a root; otherwise r is refined until g has no root
/// in its interval. Refines r.
int sign_at(const Polynomial& g, Real_root& r);
/// The multiplicity of r as a root of p (0 if not a root). Precondition: p nonzero.
int multiplicity(const Polynomial& p, Real_root& r);

/// The distinct real roots of p in the OPEN interval (lo, hi), increasing, each isolated;
/// rational roots are returned as rationals (is_rational()), the others are irrational.
/// Preconditions (Precondition_error): p nonzero, lo < hi.
std::vector<Real_root> real_roots(const Polynomial& p, const Rational& lo, const Rational& hi);
/// The smallest root of p in (lo, hi), if any (stops after isolating it); the same number as
/// real_roots(p, lo, hi).front(), rational when it is rational. Same preconditions.
std::optional<Real_root> first_root(const Polynomial& p, const Rational& lo, const Rational& hi);
/// true iff p has a root in the OPEN interval (lo, hi). An interval-arithmetic filter first;
/// exact Descartes bisection only when it is not certain. Same preconditions.
bool has_root(const Polynomial& p, const Rational& lo, const Rational& hi);

/// Counters of how often the exact paths run (for benchmarks and tests), per thread: the
/// calling thread's counters, never reset by the library.
struct Polynomial_stats {
  long has_root_calls = 0;
  long has_root_exact = 0;      // has_root calls that needed exact arithmetic (an end sign or more)
  long has_root_descartes = 0;  // of those, the ones that ran exact Descartes bisection
  long sign_at_calls = 0;
  long sign_at_exact = 0;      // sign_at(g, r) calls that needed more than the first filter
  long gcd_exact = 0;          // exact PRS gcds (the modular test did not prove coprimality)
};
Polynomial_stats& polynomial_stats();

}  // namespace cstate
