// Univariate integer polynomials and exact real root isolation (see polynomial.hpp for the
// method). Hot loops run on mpz only (homogeneous forms over a common denominator); doubles
// appear only inside CGAL::Interval_nt filters that answer when certain.
#include "cstate/kernel/polynomial.hpp"

#include "cstate/kernel/error.hpp"

#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <utility>

namespace cstate {

Polynomial_stats& polynomial_stats() {
  thread_local Polynomial_stats s;
  return s;
}

// ---------------------------------------------------------------------------------------------
// Polynomial
// ---------------------------------------------------------------------------------------------

Polynomial::Polynomial(std::vector<Integer> c) : c_(std::move(c)) { trim(); }

void Polynomial::trim() {
  while (!c_.empty() && sgn(c_.back()) == 0) c_.pop_back();
}

Polynomial Polynomial::constant(const Integer& c) { return Polynomial(std::vector<Integer>{c}); }

Polynomial Polynomial::monomial(const Integer& c, int degree) {
  if (degree < 0) throw Precondition_error("Polynomial::monomial: negative degree " + std::to_string(degree));
  if (sgn(c) == 0) return Polynomial();
  std::vector<Integer> v(static_cast<std::size_t>(degree) + 1);
  v.back() = c;
  return Polynomial(std::move(v));
}

Polynomial Polynomial::linear_with_root(const Rational& r) {
  return Polynomial(std::vector<Integer>{-r.get_num(), r.get_den()});
}

Integer Polynomial::coefficient(int i) const {
  if (i < 0 || i > degree()) return 0;
  return c_[static_cast<std::size_t>(i)];
}

Integer Polynomial::leading_coefficient() const { return c_.empty() ? Integer(0) : c_.back(); }

Polynomial& Polynomial::operator+=(const Polynomial& o) {
  if (o.c_.size() > c_.size()) c_.resize(o.c_.size());
  for (std::size_t i = 0; i < o.c_.size(); ++i) c_[i] += o.c_[i];
  trim();
  return *this;
}

Polynomial& Polynomial::operator-=(const Polynomial& o) {
  if (o.c_.size() > c_.size()) c_.resize(o.c_.size());
  for (std::size_t i = 0; i < o.c_.size(); ++i) c_[i] -= o.c_[i];
  trim();
  return *this;
}

Polynomial operator*(const Polynomial& a, const Polynomial& b) {
  if (a.is_zero() || b.is_zero()) return Polynomial();
  std::vector<Integer> r(a.c_.size() + b.c_.size() - 1);
  for (std::size_t i = 0; i < a.c_.size(); ++i) {
    if (sgn(a.c_[i]) == 0) continue;
    for (std::size_t j = 0; j < b.c_.size(); ++j)
      mpz_addmul(r[i + j].get_mpz_t(), a.c_[i].get_mpz_t(), b.c_[j].get_mpz_t());
  }
  return Polynomial(std::move(r));
}

Polynomial& Polynomial::operator*=(const Polynomial& o) { return *this = *this * o; }

Polynomial operator-(Polynomial a) {
  for (auto& x : a.c_) x = -x;
  return a;
}

Polynomial operator*(const Integer& k, Polynomial a) {
  if (sgn(k) == 0) return Polynomial();
  for (auto& x : a.c_) x *= k;
  return a;
}

Polynomial Polynomial::derivative() const {
  if (c_.size() <= 1) return Polynomial();
  std::vector<Integer> r(c_.size() - 1);
  for (std::size_t i = 1; i < c_.size(); ++i) r[i - 1] = c_[i] * static_cast<unsigned long>(i);
  return Polynomial(std::move(r));
}

Integer Polynomial::content() const {
  Integer g = 0;
  for (const auto& x : c_) {
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), x.get_mpz_t());
    if (g == 1) break;
  }
  return g;
}

Polynomial Polynomial::primitive_part() const {
  if (is_zero()) return Polynomial();
  Integer g = content();
  if (sgn(c_.back()) < 0) g = -g;
  if (g == 1) return *this;
  Polynomial r = *this;
  for (auto& x : r.c_) mpz_divexact(x.get_mpz_t(), x.get_mpz_t(), g.get_mpz_t());
  return r;
}

namespace {

// b^d p(a/b) for b > 0, by homogeneous Horner (same sign as p(a/b)).
Integer homogeneous_value(const std::vector<Integer>& c, const Integer& a, const Integer& b) {
  if (c.empty()) return 0;
  Integer r = c.back();
  if (b == 1) {
    for (std::size_t i = c.size() - 1; i-- > 0;) {
      r *= a;
      r += c[i];
    }
    return r;
  }
  Integer bp = 1;
  for (std::size_t i = c.size() - 1; i-- > 0;) {
    bp *= b;
    r *= a;
    mpz_addmul(r.get_mpz_t(), c[i].get_mpz_t(), bp.get_mpz_t());
  }
  return r;
}

}  // namespace

namespace {
int filter_sign_at(const Polynomial& p, const Rational& x);  // interval Horner, 0 if not certain
// The exact sign without a filter (where a filter has just failed).
int exact_sign_at(const Polynomial& p, const Rational& x) {
  return sgn(homogeneous_value(p.coefficients(), x.get_num(), x.get_den()));
}
}  // namespace

int Polynomial::sign_at(const Rational& x) const {
  if (c_.size() >= 2)
    if (int s = filter_sign_at(*this, x)) return s;
  return sgn(homogeneous_value(c_, x.get_num(), x.get_den()));
}

Rational Polynomial::value_at(const Rational& x) const {
  if (is_zero()) return 0;
  Rational r(homogeneous_value(c_, x.get_num(), x.get_den()));
  Integer den;
  mpz_pow_ui(den.get_mpz_t(), x.get_den_mpz_t(), static_cast<unsigned long>(degree()));
  r /= den;
  return r;
}

int Polynomial::sign_right_of(const Rational& x) const {
  Polynomial q = *this;
  while (!q.is_zero()) {
    if (int s = q.sign_at(x)) return s;
    q = q.derivative();
  }
  return 0;
}

int Polynomial::sign_left_of(const Rational& x) const {
  Polynomial q = *this;
  int flip = 1;
  while (!q.is_zero()) {
    if (int s = q.sign_at(x)) return flip * s;
    q = q.derivative();
    flip = -flip;
  }
  return 0;
}

std::string Polynomial::to_string() const {
  if (is_zero()) return "0";
  std::string out;
  for (int i = degree(); i >= 0; --i) {
    const Integer& c = c_[static_cast<std::size_t>(i)];
    if (sgn(c) == 0) continue;
    Integer a = abs(c);
    if (out.empty()) {
      if (sgn(c) < 0) out += "-";
    } else {
      out += sgn(c) < 0 ? " - " : " + ";
    }
    if (i == 0) {
      out += a.get_str();
      continue;
    }
    if (a != 1) {
      out += a.get_str();
      out += '*';
    }
    out += "x";
    if (i > 1) {
      out += '^';
      out += std::to_string(i);
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Modular arithmetic (coprimality proofs, rational root counting)
// ---------------------------------------------------------------------------------------------

namespace {

using u64 = std::uint64_t;
__extension__ typedef unsigned __int128 u128;

constexpr u64 mersenne61 = (u64(1) << 61) - 1;

struct Mod {
  u64 p;
  u64 mul(u64 a, u64 b) const {
    u128 x = u128(a) * b;
    if (p == mersenne61) {
      u64 r = static_cast<u64>(x & mersenne61) + static_cast<u64>(x >> 61);
      return r >= mersenne61 ? r - mersenne61 : r;
    }
    return static_cast<u64>(x % p);
  }
  u64 sub(u64 a, u64 b) const { return a >= b ? a - b : a + (p - b); }
  u64 add(u64 a, u64 b) const {
    u64 r = a + b;
    return r >= p ? r - p : r;
  }
  u64 reduce(const Integer& z) const { return mpz_fdiv_ui(z.get_mpz_t(), p); }
};

// Primes of which none is expected to divide a leading coefficient (all certainly prime:
// two Mersenne primes and the two well-known NTT primes).
constexpr u64 big_primes[] = {mersenne61, 2147483647ULL, 1000000007ULL, 998244353ULL};

std::vector<u64> reduce_poly(const std::vector<Integer>& c, const Mod& m) {
  std::vector<u64> r(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) r[i] = m.reduce(c[i]);
  return r;
}

void trim_mod(std::vector<u64>& a) {
  while (!a.empty() && a.back() == 0) a.pop_back();
}

// Degree of gcd(a, b) over F_p, by inverse-free Euclid (a, b nonzero with nonzero leading
// coefficients mod p).
int gcd_degree_mod(std::vector<u64> a, std::vector<u64> b, const Mod& m) {
  if (a.size() < b.size()) std::swap(a, b);
  while (!b.empty()) {
    while (a.size() >= b.size()) {
      const u64 la = a.back(), lb = b.back();
      const std::size_t shift = a.size() - b.size();
      for (std::size_t i = 0; i < shift; ++i) a[i] = m.mul(a[i], lb);
      for (std::size_t j = 0; j < b.size(); ++j)
        a[j + shift] = m.sub(m.mul(a[j + shift], lb), m.mul(la, b[j]));
      trim_mod(a);
      if (a.empty()) break;
    }
    std::swap(a, b);
  }
  return static_cast<int>(a.size()) - 1;
}

// true only if a and b are proved coprime over Q (some prime not dividing either leading
// coefficient gives a gcd of degree 0). false means "not proved", not "not coprime".
bool proved_coprime(const Polynomial& a, const Polynomial& b) {
  if (a.is_zero() || b.is_zero()) return false;
  if (a.degree() == 0 || b.degree() == 0) return true;
  for (u64 p : big_primes) {
    Mod m{p};
    if (m.reduce(a.coefficients().back()) == 0 || m.reduce(b.coefficients().back()) == 0) continue;
    return gcd_degree_mod(reduce_poly(a.coefficients(), m), reduce_poly(b.coefficients(), m), m) == 0;
  }
  return false;
}

// p known square-free over Q?  (modular proof, else exact)
bool proved_square_free(const Polynomial& p) { return proved_coprime(p, p.derivative()); }

// Pseudo-remainder of a by b, up to a nonzero constant factor, made primitive.
Polynomial primitive_prem(Polynomial a, const Polynomial& b) {
  const Integer& lb = b.coefficients().back();
  std::vector<Integer> r = a.coefficients();
  const std::size_t nb = b.coefficients().size();
  while (r.size() >= nb) {
    const Integer la = r.back();
    const std::size_t shift = r.size() - nb;
    for (auto& x : r) x *= lb;
    for (std::size_t j = 0; j < nb; ++j)
      mpz_submul(r[j + shift].get_mpz_t(), la.get_mpz_t(), b.coefficients()[j].get_mpz_t());
    while (!r.empty() && sgn(r.back()) == 0) r.pop_back();
  }
  return Polynomial(std::move(r)).primitive_part();
}

}  // namespace

Polynomial gcd(const Polynomial& a, const Polynomial& b) {
  if (a.is_zero()) return b.primitive_part();
  if (b.is_zero()) return a.primitive_part();
  Polynomial A = a.primitive_part(), B = b.primitive_part();
  if (A.degree() < B.degree()) std::swap(A, B);
  if (B.degree() == 0 || proved_coprime(A, B)) return Polynomial::constant(1);
  ++polynomial_stats().gcd_exact;
  while (!B.is_zero()) {
    Polynomial R = primitive_prem(A, B);
    A = std::move(B);
    B = std::move(R);
    if (B.degree() == 0) return Polynomial::constant(1);
  }
  return A.primitive_part();
}

Polynomial exact_quotient(const Polynomial& p, const Polynomial& d) {
  if (d.is_zero()) throw Precondition_error("exact_quotient: division by the zero polynomial");
  if (p.is_zero()) return Polynomial();
  auto fail = [&]() {
    return Precondition_error("exact_quotient: " + excerpt(d.to_string()) + " does not divide " +
                              excerpt(p.to_string()) + " with an integer quotient");
  };
  if (p.degree() < d.degree()) throw fail();
  std::vector<Integer> r = p.coefficients();
  const auto& dc = d.coefficients();
  const std::size_t nd = dc.size();
  const Integer& ld = dc.back();
  std::vector<Integer> q(r.size() - nd + 1);
  for (std::size_t k = q.size(); k-- > 0;) {
    Integer& top = r[k + nd - 1];
    if (sgn(top) == 0) continue;
    if (!mpz_divisible_p(top.get_mpz_t(), ld.get_mpz_t())) throw fail();
    mpz_divexact(q[k].get_mpz_t(), top.get_mpz_t(), ld.get_mpz_t());
    for (std::size_t j = 0; j < nd; ++j) mpz_submul(r[k + j].get_mpz_t(), q[k].get_mpz_t(), dc[j].get_mpz_t());
  }
  for (std::size_t j = 0; j + 1 < nd; ++j)
    if (sgn(r[j]) != 0) throw fail();
  return Polynomial(std::move(q));
}

Polynomial square_free_part(const Polynomial& p) {
  if (p.is_zero()) return Polynomial();
  if (p.degree() == 0) return Polynomial::constant(1);
  Polynomial pp = p.primitive_part();
  if (proved_square_free(pp)) return pp;
  Polynomial g = gcd(pp, pp.derivative());
  if (g.degree() == 0) return pp;
  return exact_quotient(pp, g).primitive_part();
}

// ---------------------------------------------------------------------------------------------
// Interval filters (CGAL::Interval_nt<false>: every operation under upward rounding)
// ---------------------------------------------------------------------------------------------

namespace {

using Iv = CGAL::Interval_nt<false>;

// The bits of the largest coefficient (0 for the zero polynomial).
long max_bits(const std::vector<Integer>& c) {
  long e = 0;
  for (const auto& x : c)
    if (sgn(x) != 0) e = std::max(e, static_cast<long>(mpz_sizeinbase(x.get_mpz_t(), 2)));
  return e;
}

// 2^e exactly, for -1022 <= e <= 1023 (std::ldexp is a slow library call).
double pow2(long e) {
  const std::uint64_t bits = static_cast<std::uint64_t>(e + 1023) << 52;
  double r;
  std::memcpy(&r, &bits, sizeof r);
  return r;
}

// An interval containing z · 2^-E (E >= bits of z), with exact double bounds.
Iv scaled_interval(const Integer& z, long E) {
  if (sgn(z) == 0) return Iv(0);
  long e = 0;
  const double d = mpz_get_d_2exp(&e, z.get_mpz_t());  // |d| in [0.5, 1), truncated
  const long shift = e - E;
  const double a = std::fabs(d);
  double lo, hi;
  if (shift < -1000) {
    lo = 0;
    hi = std::ldexp(1.0, -1000);
  } else {
    const double f = pow2(shift);  // a · f is exact: a has 53 bits, the result stays normal
    lo = a * f;
    hi = (a + 0x1p-53) * f;
  }
  return sgn(z) > 0 ? Iv(lo, hi) : Iv(-hi, -lo);
}

// An interval containing the integer z · 2^-e0 where (mantissa, exponent) of z: returns the
// mantissa interval and sets e to the exponent.
Iv mantissa_interval(const Integer& z, long& e) {
  if (sgn(z) == 0) {
    e = 0;
    return Iv(0);
  }
  e = static_cast<long>(mpz_sizeinbase(z.get_mpz_t(), 2));
  return scaled_interval(z, e);
}

// An interval containing r; false if r is beyond ±2^900 or too close to 0 to scale safely.
// Must run under upward rounding.
bool rational_interval(const Rational& r, Iv& out) {
  long en, ed;
  Iv n = mantissa_interval(r.get_num(), en);
  if (sgn(r) == 0) {
    out = Iv(0);
    return true;
  }
  Iv d = mantissa_interval(r.get_den(), ed);
  const long e = en - ed;
  if (e > 900 || e < -900) return false;
  Iv q = n / d;
  out = q * Iv(pow2(e));
  return true;
}

int certain_sign(const Iv& v) {
  if (v.inf() > 0) return 1;
  if (v.sup() < 0) return -1;
  return 0;
}

// The coefficients as intervals, scaled by a common power of two (the sign of the polynomial
// is unchanged).
std::vector<Iv> scaled_coefficients(const std::vector<Integer>& c) {
  const long E = max_bits(c);
  std::vector<Iv> r(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) r[i] = scaled_interval(c[i], E);
  return r;
}

Iv horner(const std::vector<Iv>& c, const Iv& x) {
  Iv v = c.back();
  for (std::size_t i = c.size() - 1; i-- > 0;) v = v * x + c[i];
  return v;
}

// true if every |x| <= 2^e_x for x in the interval ends keeps x^d finite with room to spare.
bool powers_fit(const Iv& lo, const Iv& hi, int d) {
  const double m = std::max({std::fabs(lo.inf()), std::fabs(lo.sup()), std::fabs(hi.inf()), std::fabs(hi.sup())});
  if (!(m < 0x1p900)) return false;
  int e = 0;
  std::frexp(m, &e);
  return e <= 0 || static_cast<long>(e + 2) * d < 900;
}

// Sign variations of (1 + t)^d q(1 / (1 + t)) computed in intervals: -1 if some coefficient
// is not of certain sign, otherwise the exact count. The first `skip` coefficients (those of
// t^0 .. t^(skip-1)) are known to be exactly zero (q(1) = 0 with that multiplicity) and ignored.
int interval_descartes(std::vector<Iv> a, int skip) {
  std::reverse(a.begin(), a.end());
  const std::size_t n = a.size();
  for (std::size_t i = 0; i + 1 < n; ++i)
    for (std::size_t j = n - 1; j-- > i;) a[j] = a[j] + a[j + 1];
  int var = 0, last = 0;
  for (std::size_t i = static_cast<std::size_t>(skip); i < n; ++i) {
    const int s = certain_sign(a[i]);
    if (s == 0) return -1;
    if (last != 0 && s != last) ++var;
    last = s;
  }
  return var;
}

// Descartes' rule on (lo, hi) with interval coefficients: 0 (no root in (lo, hi)), 1 (exactly
// one), -1 (not certain). p has roots of multiplicity exactly m_lo at lo and m_hi at hi
// (known exactly by the caller; 0 for none): those factors are divided out of the mapped
// polynomial exactly (as known-zero coefficients), so a root at an end does not defeat it.
// Must run under upward rounding.
int interval_descartes_on(const std::vector<Iv>& c, const Iv& L, const Iv& H, int m_lo, int m_hi) {
  // q(t) = p(lo + (hi - lo) t), by Horner over polynomials in t.
  const Iv W = H - L;
  std::vector<Iv> q{c.back()};
  for (std::size_t i = c.size() - 1; i-- > 0;) {
    q.push_back(Iv(0));
    for (std::size_t j = q.size() - 1; j >= 1; --j) q[j] = q[j] * L + q[j - 1] * W;
    q[0] = q[0] * L + c[i];
  }
  // q(t) = t^m_lo q'(t): the first m_lo coefficients are exactly zero.
  q.erase(q.begin(), q.begin() + m_lo);
  const int var = interval_descartes(std::move(q), m_hi);
  return var <= 1 ? var : -1;
}

// What has_root learnt about the ends: the exact sign of p there (when it was needed) and,
// for a root at an end, its multiplicity.
struct End_info {
  bool exact_lo = false, exact_hi = false;
  int sign_lo = 0, sign_hi = 0;
  int m_lo = 0, m_hi = 0;
};

int root_multiplicity(const Polynomial& p, const Rational& x);

// The filter of has_root: 0 (certainly no root in (lo, hi)), 1 (certainly a root in (lo, hi)),
// -1 (not certain). Interval Horner on the hull; interval signs at the ends, made exact when
// not certain (one homogeneous evaluation; a root at an end is then divided out of Descartes'
// test exactly, with its multiplicity); Descartes' rule on interval coefficients.
int filter_has_root(const Polynomial& p, const Rational& lo, const Rational& hi, End_info& ends) {
  CGAL::Protect_FPU_rounding<true> guard;
  Iv L, H;
  if (!rational_interval(lo, L) || !rational_interval(hi, H)) return -1;
  const int d = p.degree();
  if (!powers_fit(L, H, d)) return -1;
  const std::vector<Iv> c = scaled_coefficients(p.coefficients());
  // 1. Interval Horner on the hull [lo, hi].
  const Iv X(L.inf(), H.sup());
  if (certain_sign(horner(c, X)) != 0) return 0;
  // 2. Signs at the ends (exact when the interval one is not certain; integer arithmetic is
  // unaffected by the rounding mode). Opposite signs: a root inside.
  int sl = certain_sign(horner(c, L)), sh = certain_sign(horner(c, H));
  if (sl == 0) {
    sl = exact_sign_at(p, lo);
    ends.exact_lo = true;
    ends.sign_lo = sl;
    if (sl == 0) ends.m_lo = root_multiplicity(p, lo);
  }
  if (sh == 0) {
    sh = exact_sign_at(p, hi);
    ends.exact_hi = true;
    ends.sign_hi = sh;
    if (sh == 0) ends.m_hi = root_multiplicity(p, hi);
  }
  if (sl != 0 && sh != 0 && sl != sh) return 1;
  if (ends.m_lo + ends.m_hi >= d) return 0;  // p = c (x - lo)^m_lo (x - hi)^m_hi
  // 3. Descartes on (0, 1) of q(t) = p(lo + (hi - lo) t), coefficients in intervals, with the
  // roots at the ends divided out.
  return interval_descartes_on(c, L, H, ends.m_lo, ends.m_hi);
}

// The multiplicity of x as a root of p (nonzero). Precondition: p(x) = 0.
int root_multiplicity(const Polynomial& p, const Rational& x) {
  if (sgn(x) == 0) {  // the zero low coefficients
    int m = 0;
    while (sgn(p.coefficients()[static_cast<std::size_t>(m)]) == 0) ++m;
    return m;
  }
  int m = 1;  // p(x) = 0 is known
  Polynomial q = p.derivative();
  while (exact_sign_at(q, x) == 0) {
    ++m;
    q = q.derivative();
  }
  return m;
}

// The sign of g on the closed interval [lo, hi] if certain (0 otherwise).
int filter_sign_on(const Polynomial& g, const Rational& lo, const Rational& hi) {
  CGAL::Protect_FPU_rounding<true> guard;
  Iv L, H;
  if (!rational_interval(lo, L) || !rational_interval(hi, H)) return 0;
  if (!powers_fit(L, H, g.degree())) return 0;
  const std::vector<Iv> c = scaled_coefficients(g.coefficients());
  return certain_sign(horner(c, Iv(L.inf(), H.sup())));
}

// The sign of p at x if an interval Horner evaluation makes it certain (0 otherwise).
int filter_sign_at(const Polynomial& p, const Rational& x) {
  CGAL::Protect_FPU_rounding<true> guard;
  Iv X;
  if (!rational_interval(x, X)) return 0;
  if (!powers_fit(X, X, p.degree())) return 0;
  return certain_sign(horner(scaled_coefficients(p.coefficients()), X));
}

// ---------------------------------------------------------------------------------------------
// Exact Descartes machinery on (0, 1)
// ---------------------------------------------------------------------------------------------

// x = (alpha + beta t) / gamma maps t in (0, 1) onto (lo, hi); beta, gamma > 0.
struct Mobius {
  Integer alpha, beta, gamma;
  Mobius(const Rational& lo, const Rational& hi) {
    mpz_lcm(gamma.get_mpz_t(), lo.get_den_mpz_t(), hi.get_den_mpz_t());
    alpha = lo.get_num() * (gamma / lo.get_den());
    beta = hi.get_num() * (gamma / hi.get_den()) - alpha;
  }
  // x at t = c / 2^k.
  Rational at(const Integer& c, int k) const {
    Integer num = alpha;
    num <<= k;
    num += beta * c;
    Integer den = gamma;
    den <<= k;
    Rational r(num, den);
    r.canonicalize();
    return r;
  }
};

void remove_content(std::vector<Integer>& q) {
  Integer g = 0;
  for (const auto& x : q) {
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), x.get_mpz_t());
    if (g == 1) return;
  }
  if (sgn(g) == 0) return;
  for (auto& x : q) mpz_divexact(x.get_mpz_t(), x.get_mpz_t(), g.get_mpz_t());
}

// gamma^d p((alpha + beta t) / gamma), divided by its content.
std::vector<Integer> transform(const Polynomial& p, const Mobius& m) {
  const auto& c = p.coefficients();
  std::vector<Integer> q{c.back()};
  q.reserve(c.size());
  Integer gp = 1;
  for (std::size_t i = c.size() - 1; i-- > 0;) {
    gp *= m.gamma;
    q.emplace_back(0);
    for (std::size_t j = q.size() - 1; j >= 1; --j) {
      q[j] *= m.alpha;
      mpz_addmul(q[j].get_mpz_t(), q[j - 1].get_mpz_t(), m.beta.get_mpz_t());
    }
    q[0] *= m.alpha;
    mpz_addmul(q[0].get_mpz_t(), c[i].get_mpz_t(), gp.get_mpz_t());
  }
  remove_content(q);
  return q;
}

void taylor_shift_1(std::vector<Integer>& a) {
  const std::size_t n = a.size();
  for (std::size_t i = 0; i + 1 < n; ++i)
    for (std::size_t j = n - 1; j-- > i;) a[j] += a[j + 1];
}

// min(2, sign variations of (1 + t)^d q(1 / (1 + t))): Descartes' bound on the roots of q in
// (0, 1), exact when 0 or 1. Stops as soon as two variations are seen.
int descartes_0_1(const std::vector<Integer>& q) {
  std::vector<Integer> a(q.rbegin(), q.rend());
  const std::size_t n = a.size();
  int var = 0, last = 0;
  auto see = [&](const Integer& x) {
    const int s = sgn(x);
    if (s == 0) return;
    if (last != 0 && s != last) ++var;
    last = s;
  };
  for (std::size_t i = 0; i + 1 < n; ++i) {
    for (std::size_t j = n - 1; j-- > i;) a[j] += a[j + 1];
    see(a[i]);
    if (var >= 2) return 2;
  }
  if (n > 0) see(a[n - 1]);
  return std::min(var, 2);
}

void remove_power_of_two(std::vector<Integer>& q) {
  unsigned long s = ~0UL;
  for (const auto& x : q)
    if (sgn(x) != 0) s = std::min(s, static_cast<unsigned long>(mpz_scan1(x.get_mpz_t(), 0)));
  if (s == 0 || s == ~0UL) return;
  for (auto& x : q) mpz_tdiv_q_2exp(x.get_mpz_t(), x.get_mpz_t(), s);
}

struct Node {
  std::vector<Integer> q;  // the polynomial on this node's interval, mapped onto (0, 1)
  int k = 0;               // the node is (c / 2^k, (c + 1) / 2^k) in t
  Integer c = 0;
};

// One isolation result, in t: a root exactly at t = c / 2^k (exact == true), or the only root
// in the open interval (c / 2^k, (c + 1) / 2^k).
struct Isolated {
  bool exact = false;
  int k = 0;
  Integer c = 0;
};

// Descartes/VCA bisection of a square-free q on (0, 1), left to right. Stops once `limit`
// results are found (limit <= 0: all). Results are in increasing order. With max_nodes > 0
// it gives up after visiting that many nodes (*gave_up = true): the way to run it on a q that
// may not be square-free (a multiple root keeps Descartes' count >= 2 forever).
std::vector<Isolated> isolate(std::vector<Integer> q, int limit, int max_nodes = 0, bool* gave_up = nullptr) {
  std::vector<Isolated> out;
  int visited = 0;
  // The stack holds nodes and midpoint roots (in-order: left subtree, midpoint, right subtree).
  struct Item {
    bool midpoint;
    Node node;
    Isolated root;
  };
  std::vector<Item> stack;
  stack.push_back({false, Node{std::move(q), 0, 0}, {}});
  while (!stack.empty()) {
    Item it = std::move(stack.back());
    stack.pop_back();
    if (it.midpoint) {
      out.push_back(it.root);
      if (limit > 0 && static_cast<int>(out.size()) >= limit) break;
      continue;
    }
    Node& n = it.node;
    if (max_nodes > 0 && ++visited > max_nodes) {
      *gave_up = true;
      return out;
    }
    const int var = descartes_0_1(n.q);
    if (var == 0) continue;
    if (var == 1) {
      out.push_back({false, n.k, n.c});
      if (limit > 0 && static_cast<int>(out.size()) >= limit) break;
      continue;
    }
    // Bisect: left = 2^d q(t / 2), right = left(t + 1).
    const std::size_t d = n.q.size() - 1;
    std::vector<Integer> left = std::move(n.q);
    for (std::size_t i = 0; i < d; ++i) left[i] <<= (d - i);
    std::vector<Integer> right = left;
    taylor_shift_1(right);
    Item mid{true, {}, {}};
    bool has_mid = false;
    if (sgn(right[0]) == 0) {  // the midpoint is a root
      right.erase(right.begin());
      has_mid = true;
      mid.root = {true, n.k + 1, 2 * n.c + 1};
    }
    remove_power_of_two(left);
    remove_power_of_two(right);
    Node rn{std::move(right), n.k + 1, 2 * n.c + 1};
    Node ln{std::move(left), n.k + 1, 2 * n.c};
    stack.push_back({false, std::move(rn), {}});
    if (has_mid) stack.push_back(std::move(mid));
    stack.push_back({false, std::move(ln), {}});
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Rational roots: modular root counts, Hensel lifting, rational reconstruction
// ---------------------------------------------------------------------------------------------

// The odd primes below 3000 (a leading coefficient divisible by all of them has > 4000 bits).
const std::vector<unsigned>& small_primes() {
  static const std::vector<unsigned> primes = [] {
    std::vector<unsigned> r;
    std::vector<bool> composite(3000, false);
    for (unsigned i = 2; i < 3000; ++i) {
      if (composite[i]) continue;
      if (i > 2) r.push_back(i);
      for (unsigned j = i * i; j < 3000; j += i) composite[j] = true;
    }
    return r;
  }();
  return primes;
}

Integer eval_mod(const std::vector<Integer>& c, const Integer& x, const Integer& M) {
  Integer r = c.back();
  for (std::size_t i = c.size() - 1; i-- > 0;) {
    r *= x;
    r += c[i];
    mpz_mod(r.get_mpz_t(), r.get_mpz_t(), M.get_mpz_t());
  }
  mpz_mod(r.get_mpz_t(), r.get_mpz_t(), M.get_mpz_t());
  return r;
}

// s(x) and s'(x) mod M in one Horner pass.
void eval_mod_with_derivative(const std::vector<Integer>& c, const Integer& x, const Integer& M, Integer& f,
                              Integer& fp) {
  f = c.back();
  fp = 0;
  for (std::size_t i = c.size() - 1; i-- > 0;) {
    fp *= x;
    fp += f;
    mpz_mod(fp.get_mpz_t(), fp.get_mpz_t(), M.get_mpz_t());
    f *= x;
    f += c[i];
    mpz_mod(f.get_mpz_t(), f.get_mpz_t(), M.get_mpz_t());
  }
}

// All rational roots of a square-free primitive s of degree >= 1 (unordered).
std::vector<Rational> rational_roots(Polynomial s) {
  std::vector<Rational> out;
  if (sgn(s.coefficients()[0]) == 0) {  // root 0 (simple: s is square-free)
    out.emplace_back(0);
    s = Polynomial(std::vector<Integer>(s.coefficients().begin() + 1, s.coefficients().end()));
  }
  if (s.degree() <= 0) return out;
  if (s.degree() == 1) {
    Rational r(-s.coefficients()[0], s.coefficients()[1]);
    r.canonicalize();
    out.push_back(r);
    return out;
  }
  const auto& c = s.coefficients();
  const std::size_t d = c.size() - 1;
  // The usable prime (not dividing the leading coefficient, s square-free mod q so that
  // distinct rational roots have distinct residues) with the fewest roots.
  unsigned best_q = 0;
  std::vector<unsigned> best_roots;
  int usable = 0, since_better = 0;
  for (unsigned q : small_primes()) {
    std::vector<unsigned> cm(c.size());
    for (std::size_t i = 0; i < c.size(); ++i) cm[i] = static_cast<unsigned>(mpz_fdiv_ui(c[i].get_mpz_t(), q));
    if (cm.back() == 0) continue;
    std::vector<unsigned> roots;
    bool ok = true;
    for (unsigned x = 0; x < q && ok; ++x) {
      std::uint32_t v = cm[d];  // v·x + c < q² + q < 2^32: 32-bit division
      for (std::size_t i = d; i-- > 0;) v = (v * x + cm[i]) % q;
      if (v != 0) continue;
      unsigned long dv = cm[d] * d % q;  // s'(x) mod q
      for (std::size_t i = d; i-- > 1;) dv = (dv * x + cm[i] * i % q) % q;
      if (dv == 0) ok = false;  // a multiple root mod q: not usable
      else roots.push_back(x);
      if (best_q != 0 && roots.size() >= best_roots.size()) break;  // no better than the best
    }
    if (!ok) continue;
    // Stop after 12 usable primes, or 6 in a row that do not lower the count (more primes
    // only save liftings, they never change the answer). A prime costs q · deg evaluations
    // mod q, a lifting tens of microseconds: with 3 in a row, 41 % of the liftings in the
    // cube/table graph's growth found no rational root (a prime with no root came later);
    // with 6, 21 %.
    if (best_q != 0 && roots.size() >= best_roots.size()) {
      if (++usable >= 12 || ++since_better >= 6) break;
      continue;
    }
    best_q = q;
    best_roots = std::move(roots);
    since_better = 0;
    if (best_roots.empty()) return out;  // no root mod q: no rational root
    if (++usable >= 12) break;
  }
  if (best_q == 0)
    throw Precondition_error("real_roots: no usable prime below 3000 for " + excerpt(s.to_string()) +
                             " (its leading coefficient or discriminant is divisible by all of them): beyond the"
                             " supported size");
  // Every rational root u/v (v | lc, u | c0, v > 0) is u ≡ v ρ mod q^N for a lifted root ρ,
  // recovered from ρ by rational reconstruction once q^N > 2(U + 1)V. Distinct rational roots
  // have distinct ρ, so at most best_roots.size() of them exist: once that many are found, the
  // other ρ need no lifting. A root of small height is tried (and usually found) long before
  // the full precision.
  const Integer U = abs(c.front()), V = abs(c.back());
  const Integer target = 2 * (U + 1) * V;
  const std::vector<Integer> dc = s.derivative().coefficients();
  std::size_t found = 0;
  // A candidate u/v ≡ x mod M with |u| <= bound; true if it is a root (then appended).
  auto try_candidate = [&](const Integer& x, const Integer& M, const Integer& bound) -> bool {
    Integer r0 = M, r1 = x, t0 = 0, t1 = 1, qq, r2, t2;
    while (r1 > bound) {
      mpz_fdiv_qr(qq.get_mpz_t(), r2.get_mpz_t(), r0.get_mpz_t(), r1.get_mpz_t());
      t2 = t0 - qq * t1;
      r0.swap(r1);
      r1.swap(r2);
      t0.swap(t1);
      t1.swap(t2);
    }
    if (sgn(t1) == 0 || r1 > U || abs(t1) > V) return false;
    // u | c0 and v | lc for a root u/v in lowest terms: a cheap test before the exact one.
    Rational cand(r1, t1);
    cand.canonicalize();
    if (!mpz_divisible_p(c.back().get_mpz_t(), cand.get_den_mpz_t())) return false;
    if (sgn(cand) != 0 && !mpz_divisible_p(c.front().get_mpz_t(), cand.get_num_mpz_t())) return false;
    if (s.sign_at(cand) != 0) return false;
    if (std::find(out.begin(), out.end(), cand) == out.end()) {
      out.push_back(cand);
      ++found;
    }
    return true;
  };
  for (unsigned rho : best_roots) {
    if (found >= best_roots.size()) break;
    // Newton (quadratic Hensel) lifting of x and of y = 1 / s'(x): with s(x) ≡ 0 and y correct
    // mod M, x − s(x)·y is a root mod M² (s(x) is divisible by M), and y(2 − s'(x)y) the
    // inverse mod M². No modular inversion beyond the first.
    Integer x = rho, M = best_q, y, f, fp;
    {
      Integer fq = eval_mod(dc, x, M);
      if (mpz_invert(y.get_mpz_t(), fq.get_mpz_t(), M.get_mpz_t()) == 0)
        throw Internal_error("rational_roots: a simple root mod q has s' = 0");
    }
    bool done = false;
    while (M <= target) {
      M *= M;
      eval_mod_with_derivative(c, x, M, f, fp);
      x -= f * y;
      mpz_mod(x.get_mpz_t(), x.get_mpz_t(), M.get_mpz_t());
      if (M > target) break;
      // Early try, balanced bounds |u|, |v| <= sqrt(M / 2).
      if (mpz_sizeinbase(M.get_mpz_t(), 2) > 40) {
        Integer half = M / 2, bound;
        mpz_sqrt(bound.get_mpz_t(), half.get_mpz_t());
        if (try_candidate(x, M, bound)) {
          done = true;
          break;
        }
      }
      eval_mod_with_derivative(c, x, M, f, fp);
      Integer t = 2 - fp * y;
      y *= t;
      mpz_mod(y.get_mpz_t(), y.get_mpz_t(), M.get_mpz_t());
    }
    // Full precision: the first remainder r_j <= U of Euclid on (M, x), with its t_j.
    if (!done) try_candidate(x, M, U);
  }
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Real_root
// ---------------------------------------------------------------------------------------------

struct Real_root_access {
  static Real_root make(std::shared_ptr<const Polynomial> p, Rational lo, Rational hi, int sign_lo) {
    return Real_root(std::move(p), std::move(lo), std::move(hi), sign_lo);
  }
};

Real_root::Real_root(Rational r)
    : poly_(std::make_shared<const Polynomial>(Polynomial::linear_with_root(r))), lo_(r), hi_(r), rational_(true) {}

Real_root::Real_root(std::shared_ptr<const Polynomial> p, Rational lo, Rational hi, int sign_lo)
    : poly_(std::move(p)), lo_(std::move(lo)), hi_(std::move(hi)), sign_lo_(sign_lo) {}

Real_root::Real_root(Polynomial p, Rational lo, Rational hi) : lo_(std::move(lo)), hi_(std::move(hi)) {
  const std::string where = "Real_root(" + excerpt(p.to_string()) + ", " + excerpt(cstate::to_string(lo_)) + ", " +
                            excerpt(cstate::to_string(hi_)) + "): ";
  if (!(lo_ < hi_)) throw Precondition_error(where + "needs lo < hi");
  if (p.degree() < 1) throw Precondition_error(where + "the polynomial must have degree >= 1");
  Polynomial s = p.primitive_part();
  if (!proved_square_free(s) && gcd(s, s.derivative()).degree() > 0)
    throw Precondition_error(where + "the polynomial is not square-free");
  const int sl = s.sign_at(lo_), sh = s.sign_at(hi_);
  if (sl == 0 || sh == 0) throw Precondition_error(where + "the polynomial vanishes at an end of the interval");
  if (sl == sh) throw Precondition_error(where + "the interval holds no root or more than one");
  const auto found = isolate(transform(s, Mobius(lo_, hi_)), 2);
  if (found.size() != 1) throw Precondition_error(where + "the interval holds more than one root");
  sign_lo_ = sl;
  poly_ = std::make_shared<const Polynomial>(std::move(s));
}

const Rational& Real_root::rational() const {
  if (!rational_) throw Precondition_error("Real_root::rational: " + to_string() + " is not known to be rational");
  return lo_;
}

void Real_root::make_rational(const Rational& r) {
  rational_ = true;
  lo_ = r;
  hi_ = r;
  sign_lo_ = 0;
  poly_ = std::make_shared<const Polynomial>(Polynomial::linear_with_root(r));
}

void Real_root::shrink_to(const Rational& m, int sign_at_m) {
  if (sign_at_m == sign_lo_) lo_ = m;
  else hi_ = m;
}

void Real_root::refine() {
  if (rational_) return;
  Rational m = (lo_ + hi_) / 2;
  const int s = poly_->sign_at(m);
  if (s == 0) make_rational(m);
  else shrink_to(m, s);
}

void Real_root::refine_until_width_below(const Rational& w) {
  if (sgn(w) <= 0) throw Precondition_error("Real_root::refine_until_width_below: the width must be positive");
  while (!rational_ && hi_ - lo_ >= w) refine();
}

double Real_root::to_double() const {
  if (rational_) return cstate::to_double(lo_);
  return cstate::to_double(Rational((lo_ + hi_) / 2));
}

std::string Real_root::to_string() const {
  if (rational_) return cstate::to_string(lo_);
  return "root of " + poly_->to_string() + " in (" + cstate::to_string(lo_) + ", " + cstate::to_string(hi_) + ")";
}

int compare(Real_root& a, const Rational& b) {
  if (a.is_rational()) return cmp(a.rational(), b) < 0 ? -1 : (cmp(a.rational(), b) > 0 ? 1 : 0);
  if (b <= a.lo()) return 1;
  if (b >= a.hi()) return -1;
  const int s = a.polynomial().sign_at(b);
  if (s == 0) {
    a.make_rational(b);
    return 0;
  }
  const bool above = (s == a.sign_lo_);  // the root is in (b, hi)
  a.shrink_to(b, s);
  return above ? 1 : -1;
}

namespace {

// r irrational, h | r.polynomial() (so h has no root at r's ends): is r a root of h?
bool is_root_of_divisor(const Polynomial& h, const Real_root& r) {
  if (h.degree() < 1) return false;
  return h.sign_at(r.lo()) != h.sign_at(r.hi());
}

bool disjoint_compare(const Real_root& a, const Real_root& b, int& out) {
  if (a.hi() <= b.lo()) {
    out = -1;
    return true;
  }
  if (b.hi() <= a.lo()) {
    out = 1;
    return true;
  }
  return false;
}

}  // namespace

int compare(Real_root& a, Real_root& b) {
  if (a.is_rational()) return -compare(b, a.rational());
  if (b.is_rational()) return compare(a, b.rational());
  int out = 0;
  if (disjoint_compare(a, b, out)) return out;
  // Overlapping intervals: equal iff both are roots of g = gcd and g changes sign on the
  // intersection (each interval holds at most one root of g).
  Polynomial g;
  if (&a.polynomial() == &b.polynomial() || a.polynomial() == b.polynomial()) g = a.polynomial();
  else if (!proved_coprime(a.polynomial(), b.polynomial())) g = gcd(a.polynomial(), b.polynomial());
  if (g.degree() >= 1 && is_root_of_divisor(g, a) && is_root_of_divisor(g, b)) {
    const Rational& lo = a.lo() < b.lo() ? b.lo() : a.lo();
    const Rational& hi = a.hi() < b.hi() ? a.hi() : b.hi();
    if (g.sign_at(lo) != g.sign_at(hi)) return 0;
  }
  // Different numbers: refine until the intervals separate.
  for (;;) {
    if (a.hi() - a.lo() >= b.hi() - b.lo()) {
      // Split a at b's end inside it when there is one (it separates faster), else bisect.
      if (a.lo() < b.lo() && b.lo() < a.hi()) compare(a, b.lo());
      else if (a.lo() < b.hi() && b.hi() < a.hi()) compare(a, b.hi());
      else a.refine();
    } else {
      b.refine();
    }
    if (a.is_rational()) return -compare(b, a.rational());
    if (b.is_rational()) return compare(a, b.rational());
    if (disjoint_compare(a, b, out)) return out;
  }
}

namespace {

// No root of g in the open interval (lo, hi), exactly (g nonzero).
bool no_root_in(const Polynomial& g, const Rational& lo, const Rational& hi) {
  if (g.degree() <= 0) return true;
  Polynomial s = proved_square_free(g) ? g : square_free_part(g);
  if (s.degree() <= 0) return true;
  std::vector<Integer> q = transform(s, Mobius(lo, hi));
  return descartes_0_1(q) == 0 || isolate(std::move(q), 1).empty();
}

}  // namespace

int sign_at(const Polynomial& g, Real_root& r) {
  auto& st = polynomial_stats();
  ++st.sign_at_calls;
  if (g.is_zero()) return 0;
  if (r.is_rational()) return g.sign_at(r.rational());
  if (g.degree() == 0) return sgn(g.coefficients()[0]);
  if (int s = filter_sign_on(g, r.lo(), r.hi())) return s;
  ++st.sign_at_exact;
  // A few bisections first: most g are far from zero at r once r's interval is narrower.
  for (int i = 0; i < 6; ++i) {
    r.refine();
    if (r.is_rational()) return g.sign_at(r.rational());
    if (int s = filter_sign_on(g, r.lo(), r.hi())) return s;
  }
  // Zero iff r is a root of gcd(g, polynomial of r).
  if (!proved_coprime(g, r.polynomial())) {
    const Polynomial h = gcd(g, r.polynomial());
    if (is_root_of_divisor(h, r)) return 0;
  }
  // g(r) != 0: shrink r's interval until g has no root in it.
  for (int round = 0;; ++round) {
    for (int i = 0; i < 4; ++i) {
      r.refine();
      if (r.is_rational()) return g.sign_at(r.rational());
      if (int s = filter_sign_on(g, r.lo(), r.hi())) return s;
    }
    if (no_root_in(g, r.lo(), r.hi())) return g.sign_right_of(r.lo());
  }
}

int multiplicity(const Polynomial& p, Real_root& r) {
  if (p.is_zero()) throw Precondition_error("multiplicity: the zero polynomial");
  int k = 0;
  Polynomial q = p;
  while (sign_at(q, r) == 0) {
    ++k;
    q = q.derivative();
  }
  return k;
}

// ---------------------------------------------------------------------------------------------
// real_roots, first_root, has_root
// ---------------------------------------------------------------------------------------------

namespace {

void check_interval(const char* who, const Polynomial& p, const Rational& lo, const Rational& hi) {
  if (p.is_zero())
    throw Precondition_error(std::string(who) + ": the zero polynomial (every point is a root; handle it before)");
  if (!(lo < hi))
    throw Precondition_error(std::string(who) + ": needs lo < hi, got (" + excerpt(to_string(lo)) + ", " +
                             excerpt(to_string(hi)) + ")");
}

// The roots in (lo, hi) of p of degree 1 or 2, in closed form (at most `limit` from the
// left, limit <= 0: all). Degree 1: the rational −c0/c1. Degree 2, p = a x² + b x + c, with
// Δ = b² − 4ac: no real root when Δ < 0; rational roots (−b ± √Δ) / 2a when Δ is a perfect
// square (Δ = 0: the double root −b / 2a); otherwise p is irreducible over Q (square-free),
// its roots r1 < r2 are irrational and the vertex m = −b / 2a lies strictly between them, so
// (lo, min(hi, m)) isolates r1 and (max(lo, m), hi) isolates r2 whenever that root lies in
// (lo, hi): p is nonzero at both ends (rational ends, irrational roots) and each interval
// holds one root. Whether r1 > lo: lo < m and p(lo) has a's sign (lo left of both roots);
// r1 < hi: hi > m, or p(hi) has the sign opposite to a's (hi between the roots); mirrored
// for r2. No bisection: a few products and at most two signs.
std::vector<Real_root> roots_of_low_degree(const Polynomial& p, const Rational& lo, const Rational& hi, int limit) {
  const auto& c = p.coefficients();
  std::vector<Real_root> out;
  auto add = [&](Rational r) {
    r.canonicalize();
    if (lo < r && r < hi && (limit <= 0 || static_cast<int>(out.size()) < limit)) out.emplace_back(std::move(r));
  };
  if (p.degree() == 1) {
    add(Rational(-c[0], c[1]));
    return out;
  }
  const Integer &a = c[2], &b = c[1], &c0 = c[0];
  const Integer disc = b * b - 4 * a * c0;
  const int sd = sgn(disc);
  if (sd < 0) return out;
  Rational m(-b, 2 * a);
  m.canonicalize();
  if (sd == 0) {
    add(m);
    return out;
  }
  if (mpz_perfect_square_p(disc.get_mpz_t())) {
    Integer root;
    mpz_sqrt(root.get_mpz_t(), disc.get_mpz_t());
    Rational x1(-b - root, 2 * a), x2(-b + root, 2 * a);
    x1.canonicalize();
    x2.canonicalize();
    if (x2 < x1) std::swap(x1, x2);
    add(x1);
    add(x2);
    return out;
  }
  const int sa = sgn(a);
  auto shared = std::make_shared<const Polynomial>(p.primitive_part());
  const int sp = sgn(shared->coefficients()[2]);  // the stored polynomial's leading sign
  const int s_lo = p.sign_at(lo), s_hi = p.sign_at(hi);
  const bool r1_in = lo < m && s_lo == sa && (hi > m || s_hi == -sa);
  const bool r2_in = hi > m && s_hi == sa && (lo < m || s_lo == -sa);
  if (r1_in) {
    const Rational& h = hi < m ? hi : m;
    out.push_back(Real_root_access::make(shared, lo, h, s_lo * sa * sp));
  }
  if (r2_in && (limit <= 0 || static_cast<int>(out.size()) < limit)) {
    const Rational& l = lo > m ? lo : m;
    // p(l): p(lo) when l = lo, and p(m) (sign −a) at the vertex.
    const int s_l = lo > m ? s_lo : -sa;
    out.push_back(Real_root_access::make(shared, l, hi, s_l * sa * sp));
  }
  return out;
}

// The roots of p in (lo, hi), at most `limit` of them from the left (limit <= 0: all).
std::vector<Real_root> roots_in(const Polynomial& p, const Rational& lo, const Rational& hi, int limit) {
  if (p.degree() < 1) return {};
  if (p.degree() <= 2) return roots_of_low_degree(p, lo, hi, limit);
  {
    End_info ends;  // the has_root filter: most polynomials a certifier asks about have no root
    if (filter_has_root(p, lo, hi, ends) == 0) return {};
  }
  Polynomial s = square_free_part(p);
  if (s.degree() < 1) return {};
  // Roots at the ends are not in the open interval: divide them out, so that no end of an
  // isolating interval is a root of the defining polynomial.
  if (s.sign_at(lo) == 0) s = exact_quotient(s, Polynomial::linear_with_root(lo));
  if (s.degree() >= 1 && s.sign_at(hi) == 0) s = exact_quotient(s, Polynomial::linear_with_root(hi));
  if (s.degree() < 1) return {};
  const Mobius m(lo, hi);
  const std::vector<Isolated> found = isolate(transform(s, m), limit);
  if (found.empty()) return {};
  // Rational values of the bisection points that are roots; divide them out.
  std::vector<std::optional<Rational>> value(found.size());
  bool any_interval = false;
  for (std::size_t i = 0; i < found.size(); ++i) {
    if (found[i].exact) {
      value[i] = m.at(found[i].c, found[i].k);
      s = exact_quotient(s, Polynomial::linear_with_root(*value[i]));
    } else {
      any_interval = true;
    }
  }
  std::vector<std::pair<Rational, Rational>> box(found.size());
  if (any_interval && s.degree() >= 1) {
    // Which isolated roots are rational: all rational roots of s, matched to the intervals.
    const std::vector<Rational> rat = rational_roots(s);
    for (std::size_t i = 0; i < found.size(); ++i) {
      if (found[i].exact) continue;
      box[i] = {m.at(found[i].c, found[i].k), m.at(found[i].c + 1, found[i].k)};
      for (const auto& r : rat)
        if (box[i].first < r && r < box[i].second) value[i] = r;
    }
    for (const auto& r : rat) s = exact_quotient(s, Polynomial::linear_with_root(r));
  }
  std::vector<Real_root> out;
  out.reserve(found.size());
  auto shared = std::make_shared<const Polynomial>(s.primitive_part());
  for (std::size_t i = 0; i < found.size(); ++i) {
    if (value[i]) {
      out.emplace_back(*value[i]);
    } else {
      const int sl = shared->sign_at(box[i].first);
      if (sl == 0) throw Internal_error("real_roots: an isolating interval ends at a root");
      out.push_back(Real_root_access::make(shared, box[i].first, box[i].second, sl));
    }
  }
  return out;
}

}  // namespace

std::vector<Real_root> real_roots(const Polynomial& p, const Rational& lo, const Rational& hi) {
  check_interval("real_roots", p, lo, hi);
  return roots_in(p, lo, hi, 0);
}

std::optional<Real_root> first_root(const Polynomial& p, const Rational& lo, const Rational& hi) {
  check_interval("first_root", p, lo, hi);
  auto r = roots_in(p, lo, hi, 1);
  if (r.empty()) return std::nullopt;
  return std::move(r.front());
}

bool has_root(const Polynomial& p, const Rational& lo, const Rational& hi) {
  check_interval("has_root", p, lo, hi);
  auto& st = polynomial_stats();
  ++st.has_root_calls;
  if (p.degree() == 0) return false;
  End_info ends;
  const int f = filter_has_root(p, lo, hi, ends);
  if (ends.exact_lo || ends.exact_hi || f < 0) ++st.has_root_exact;
  if (f >= 0) return f == 1;
  // Exact: divide out the roots at the ends (not in the open interval), then Descartes
  // bisection on the square-free part.
  // (The filter may have stopped before looking at the ends: huge or tiny ends.)
  if (!ends.exact_lo && exact_sign_at(p, lo) == 0) ends.m_lo = root_multiplicity(p, lo);
  if (!ends.exact_hi && exact_sign_at(p, hi) == 0) ends.m_hi = root_multiplicity(p, hi);
  Polynomial q = p;
  for (int i = 0; i < ends.m_lo; ++i) q = exact_quotient(q, Polynomial::linear_with_root(lo));
  for (int i = 0; i < ends.m_hi; ++i) q = exact_quotient(q, Polynomial::linear_with_root(hi));
  if (q.degree() < 1) return false;
  const int sl = q.sign_at(lo), sh = q.sign_at(hi);
  if (sl != sh) return true;
  ++st.has_root_descartes;
  // Descartes' rule needs no square-free input to prove 0 or 1 root; only a multiple root
  // inside (or bisection points landing on one) keeps it from ending. So: a few nodes on q
  // itself first, the square-free part only if that does not settle it.
  const Mobius m(lo, hi);
  bool gave_up = false;
  const auto first = isolate(transform(q, m), 1, 24, &gave_up);
  if (!first.empty()) return true;
  if (!gave_up) return false;
  const Polynomial s = square_free_part(q);
  if (s.degree() < 1) return false;
  return !isolate(transform(s, m), 1).empty();
}

}  // namespace cstate
