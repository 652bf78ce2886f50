// cstate/contact/internal/sigma.hpp — a scalar type for the element-pair tests of
// rules.hpp along a path segment: an integer polynomial in the segment parameter σ whose
// sign is taken at one point of the segment — a rational σ or a real algebraic σ (a root of
// another polynomial) — set by the innermost Sigma_point in scope. Every sign asked is the
// sign of a univariate polynomial over Z, decided exactly (kernel/polynomial.hpp); every
// non-constant polynomial whose sign is asked can be recorded, which gives the decision
// path of the test at that point (certify.cpp: the test answers the same on every σ where
// none of them changes sign). Internal to contact/.
#pragma once

#include "cstate/kernel/error.hpp"
#include "cstate/kernel/internal/int128.hpp"
#include "cstate/kernel/number.hpp"
#include "cstate/kernel/polynomial.hpp"

#include <CGAL/gmpxx.h>  // CGAL traits of mpz_class before any use
#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Uncertain.h>

#include <algorithm>
#include <array>
#include <optional>
#include <utility>
#include <vector>

namespace cstate::internal {

/// Sigma's values are polynomials over Z. Small ones (every coefficient within checked
/// 128-bit integers, degree below `small_capacity`) are held in a fixed array and combined
/// with overflow-checked 128-bit arithmetic (no allocation); an operation that would
/// overflow, or any operand held as a GMP Polynomial, gives a GMP Polynomial. Either way the
/// value is the same integer polynomial (every operation is exact), so every sign is the
/// same; polynomial() gives it as a Polynomial (built once for a small value). The small
/// representation can be switched off per thread (`Sigma::small_enabled() = false`, tests:
/// the GMP-only path).
__extension__ using u128 = unsigned __int128;

class Sigma {
 public:
  using i128 = internal::int128_t;
  static constexpr int small_capacity = 17;  // degree <= 16
  static bool& small_enabled() {
    static thread_local bool on = true;
    return on;
  }

  Sigma() : small_(small_enabled()) {}
  Sigma(int c) : small_(small_enabled()) {  // NOLINT: literals in the tests
    if (small_) {
      n_ = c == 0 ? 0 : 1;
      c_[0] = c;
    } else {
      p_ = Polynomial::constant(Integer(c));
    }
  }
  explicit Sigma(const Integer& c) {
    if (small_enabled()) {
      if (auto v = internal::to_int128(c, 125)) {
        small_ = true;
        n_ = v->v == 0 ? 0 : 1;
        c_[0] = v->v;
        return;
      }
    }
    p_ = Polynomial::constant(c);
  }
  explicit Sigma(Polynomial p) {
    const auto& c = p.coefficients();
    if (small_enabled() && static_cast<int>(c.size()) <= small_capacity) {
      bool fits = true;
      for (std::size_t i = 0; i < c.size() && fits; ++i) {
        if (auto v = internal::to_int128(c[i], 125)) c_[i] = v->v;
        else fits = false;
      }
      if (fits) {
        small_ = true;
        n_ = static_cast<int>(c.size());
        cached_ = true;
      }
    }
    p_ = std::move(p);
  }
  Sigma(const Sigma& o) : small_(o.small_), n_(o.n_) {
    if (small_) std::copy(o.c_, o.c_ + n_, c_);
    else p_ = o.p_;
  }
  Sigma(Sigma&& o) noexcept : p_(std::move(o.p_)), small_(o.small_), cached_(o.cached_), n_(o.n_) {
    if (small_) std::copy(o.c_, o.c_ + n_, c_);
  }
  Sigma& operator=(const Sigma& o) {
    if (this == &o) return *this;
    small_ = o.small_;
    n_ = o.n_;
    cached_ = false;
    if (small_) std::copy(o.c_, o.c_ + n_, c_);
    else p_ = o.p_;
    return *this;
  }
  Sigma& operator=(Sigma&& o) noexcept {
    if (this == &o) return *this;
    small_ = o.small_;
    n_ = o.n_;
    cached_ = o.cached_;
    p_ = std::move(o.p_);
    if (small_) std::copy(o.c_, o.c_ + n_, c_);
    return *this;
  }
  ~Sigma() = default;

  /// The value as a GMP polynomial.
  const Polynomial& polynomial() const {
    if (small_ && !cached_) {
      std::vector<Integer> c(static_cast<std::size_t>(n_));
      for (int i = 0; i < n_; ++i) c[static_cast<std::size_t>(i)] = to_integer(c_[i]);
      p_ = Polynomial(std::move(c));
      cached_ = true;
    }
    return p_;
  }
  bool is_small() const { return small_; }
  int degree() const { return small_ ? n_ - 1 : p_.degree(); }
  /// The sign of the constant term (meaningful for degree() <= 0).
  int constant_sign() const {
    if (small_) return n_ == 0 ? 0 : (c_[0] > 0) - (c_[0] < 0);
    return p_.degree() < 0 ? 0 : sgn(p_.coefficients()[0]);
  }
  /// A double near the value at x (proposals only).
  double approx_at(double x) const {
    if (!small_) {
      double v = 0;
      const auto& c = p_.coefficients();
      for (auto it = c.rbegin(); it != c.rend(); ++it) v = v * x + it->get_d();
      return v;
    }
    double v = 0;
    for (int i = n_ - 1; i >= 0; --i) v = v * x + static_cast<double>(c_[i]);
    return v;
  }

  /// An enclosure of p(σ) / σ^k over σ ∈ s, with σ^k the highest power of σ dividing p
  /// (p ≠ 0): where it excludes 0, p has no root in s ∖ {0}. The caller holds
  /// CGAL::Protect_FPU_rounding<true>.
  CGAL::Interval_nt<false> range_off_zero(const CGAL::Interval_nt<false>& s) const {
    using I = CGAL::Interval_nt<false>;
    I v(0);
    if (small_) {
      int low = 0;
      while (low < n_ && c_[low] == 0) ++low;
      for (int i = n_ - 1; i >= low; --i) {
        const i128 c = c_[i];
        const bool exact = c < (static_cast<i128>(1) << 53) && c > -(static_cast<i128>(1) << 53);
        v = v * s + (exact ? I(static_cast<double>(c)) : I(CGAL::to_interval(to_integer(c))));
      }
      return v;
    }
    const auto& c = p_.coefficients();
    std::size_t low = 0;
    while (low < c.size() && sgn(c[low]) == 0) ++low;
    for (std::size_t i = c.size(); i-- > low;) v = v * s + I(CGAL::to_interval(c[i]));
    return v;
  }

  Sigma& operator+=(const Sigma& o) { return add(o, false); }
  Sigma& operator-=(const Sigma& o) { return add(o, true); }
  friend Sigma operator+(Sigma a, const Sigma& b) { return a += b; }
  friend Sigma operator-(Sigma a, const Sigma& b) { return a -= b; }
  friend Sigma operator*(const Sigma& a, const Sigma& b) {
    if (a.small_ && b.small_) {
      Sigma r;
      r.small_ = true;
      if (a.n_ == 0 || b.n_ == 0) {
        r.n_ = 0;
        return r;
      }
      const int n = a.n_ + b.n_ - 1;
      if (n <= small_capacity) {
        bool ok = true;
        for (int k = 0; k < n; ++k) r.c_[k] = 0;
        for (int i = 0; i < a.n_ && ok; ++i)
          for (int j = 0; j < b.n_; ++j) {
            i128 m;
            if (__builtin_mul_overflow(a.c_[i], b.c_[j], &m) || __builtin_add_overflow(r.c_[i + j], m, &r.c_[i + j])) {
              ok = false;
              break;
            }
          }
        if (ok) {
          r.n_ = n;  // the leading product is nonzero (no overflow)
          return r;
        }
      }
    }
    return big(a.polynomial() * b.polynomial());
  }
  friend Sigma operator-(Sigma a) {
    if (a.small_) {
      const i128 lowest = static_cast<i128>(static_cast<u128>(1) << 127);
      bool ok = true;
      for (int i = 0; i < a.n_; ++i)
        if (a.c_[i] == lowest) ok = false;
      if (ok) {
        for (int i = 0; i < a.n_; ++i) a.c_[i] = -a.c_[i];
        a.cached_ = false;
        return a;
      }
      return big(-a.polynomial());
    }
    return big(-std::move(a.p_));
  }

 private:
  static Sigma big(Polynomial p) {
    Sigma r;
    r.small_ = false;
    r.n_ = 0;
    r.p_ = std::move(p);
    return r;
  }
  Sigma& add(const Sigma& o, bool subtract) {
    if (small_ && o.small_) {
      const int n = std::max(n_, o.n_);
      i128 t[small_capacity];
      bool ok = true;
      for (int i = 0; i < n; ++i) {
        const i128 x = i < n_ ? c_[i] : 0, y = i < o.n_ ? o.c_[i] : 0;
        if (subtract ? __builtin_sub_overflow(x, y, &t[i]) : __builtin_add_overflow(x, y, &t[i])) {
          ok = false;
          break;
        }
      }
      if (ok) {
        int m = n;
        while (m > 0 && t[m - 1] == 0) --m;
        std::copy(t, t + m, c_);
        n_ = m;
        cached_ = false;
        return *this;
      }
    }
    if (&o == this) {  // x ± x: on a copy (the in-place update below reads o while writing)
      const Sigma copy(o);
      return add(copy, subtract);
    }
    // In place on the GMP polynomial (a small value gets its polynomial built first): no copy
    // of this value's coefficients.
    if (small_) {
      polynomial();
      small_ = false;
      n_ = 0;
    }
    cached_ = false;
    if (subtract) p_ -= o.polynomial();
    else p_ += o.polynomial();
    return *this;
  }
  static Integer to_integer(i128 v) {
    const bool neg = v < 0;
    u128 u = neg ? static_cast<u128>(0) - static_cast<u128>(v)
                              : static_cast<u128>(v);
    const unsigned long long limbs[2] = {static_cast<unsigned long long>(u), static_cast<unsigned long long>(u >> 64)};
    Integer z;
    mpz_import(z.get_mpz_t(), 2, -1, sizeof(unsigned long long), 0, 0, limbs);
    if (neg) mpz_neg(z.get_mpz_t(), z.get_mpz_t());
    return z;
  }

  mutable Polynomial p_;  // the value when !small_; a cache of it when small_ && cached_
  bool small_ = false;
  mutable bool cached_ = false;
  int n_ = 0;  // small: coefficients c_[0..n_), c_[n_-1] != 0
  i128 c_[small_capacity];
};

/// Where Sigma signs are taken: a rational σ or a real algebraic one; optionally records
/// every non-constant polynomial whose sign is asked. Scoped: constructing one makes it
/// current for this thread until it is destroyed (they nest).
class Sigma_point {
 public:
  Sigma_point(const Rational& at, std::vector<Polynomial>* record) : rational_(at), record_(record), prev_(current()) {
    approx_ = at.get_d();
    current() = this;
  }
  Sigma_point(Real_root& at, std::vector<Polynomial>* record) : root_(&at), record_(record), prev_(current()) {
    approx_ = at.to_double();
    current() = this;
  }
  ~Sigma_point() { current() = prev_; }
  Sigma_point(const Sigma_point&) = delete;
  Sigma_point& operator=(const Sigma_point&) = delete;

  int sign(const Polynomial& p) {
    if (p.degree() <= 0) return sgn(p.coefficient(0));
    if (record_) record_->push_back(p);
    return root_ ? sign_at(p, *root_) : p.sign_at(rational_);
  }
  double approx(const Polynomial& p) const {
    double v = 0;
    const auto& c = p.coefficients();
    for (auto it = c.rbegin(); it != c.rend(); ++it) v = v * approx_ + it->get_d();
    return v;
  }
  double approx_value() const { return approx_; }
  static Sigma_point& get() {
    if (!current()) throw Internal_error("Sigma sign asked outside a Sigma_point");
    return *current();
  }

 private:
  static Sigma_point*& current() {
    static thread_local Sigma_point* p = nullptr;
    return p;
  }
  Rational rational_;
  Real_root* root_ = nullptr;
  std::vector<Polynomial>* record_ = nullptr;
  Sigma_point* prev_ = nullptr;
  double approx_ = 0;
};

inline int sign_of(const Sigma& x) {
  Sigma_point& at = Sigma_point::get();
  if (x.degree() <= 0) return x.constant_sign();  // constants are not recorded
  return at.sign(x.polynomial());
}
inline std::optional<int> try_sign(const Sigma& x) { return sign_of(x); }
/// A double near the value at the current point: proposals only (projection axes).
inline double approx(const Sigma& x) { return x.approx_at(Sigma_point::get().approx_value()); }

}  // namespace cstate::internal

namespace cstate::internal {

/// The filter of Sigma: a polynomial in σ with interval coefficients (at most 24), whose sign
/// is the sign of its range over the σ-interval of the innermost Sigma_range_point — certain
/// only when the range excludes zero (or every coefficient is exactly zero); otherwise the
/// sign throws CGAL::Uncertain_conversion_exception and the caller runs the exact Sigma
/// path. A sign that is certain on the interval is the sign at every σ in it. The caller
/// holds CGAL::Protect_FPU_rounding<true>.
class Sigma_range {
 public:
  using I = CGAL::Interval_nt<false>;
  static constexpr int capacity = 24;
  Sigma_range() = default;
  Sigma_range(int c) : n_(c == 0 ? 0 : 1) { c_[0] = I(c); }  // NOLINT: literals in the tests
  // Copies move the n_ coefficients in use only (the rest of c_ is never read): the filter's
  // temporaries are small polynomials in a 24-slot array.
  Sigma_range(const Sigma_range& o) : n_(o.n_) { std::copy_n(o.c_.begin(), n_, c_.begin()); }
  Sigma_range& operator=(const Sigma_range& o) {
    n_ = o.n_;
    std::copy_n(o.c_.begin(), n_, c_.begin());
    return *this;
  }
  /// The constant c (an enclosure of it when it has more than 53 bits).
  static Sigma_range constant(const Integer& c) {
    Sigma_range r;
    if (sgn(c) != 0) {
      r.n_ = 1;
      r.c_[0] = I(CGAL::to_interval(c));
    }
    return r;
  }
  explicit Sigma_range(const Polynomial& p) : n_(p.degree() + 1) {
    if (n_ > capacity) throw CGAL::Uncertain_conversion_exception("Sigma_range: degree too high");
    for (int i = 0; i < n_; ++i) c_[static_cast<std::size_t>(i)] = I(CGAL::to_interval(p.coefficients()[static_cast<std::size_t>(i)]));
  }
  int size() const { return n_; }
  const I& operator[](int i) const { return c_[static_cast<std::size_t>(i)]; }

  Sigma_range& operator+=(const Sigma_range& o) {
    for (int i = 0; i < o.n_; ++i) c_[static_cast<std::size_t>(i)] = (i < n_ ? c_[static_cast<std::size_t>(i)] : I(0)) + o[i];
    if (o.n_ > n_) n_ = o.n_;
    return *this;
  }
  Sigma_range& operator-=(const Sigma_range& o) {
    for (int i = 0; i < o.n_; ++i) c_[static_cast<std::size_t>(i)] = (i < n_ ? c_[static_cast<std::size_t>(i)] : I(0)) - o[i];
    if (o.n_ > n_) n_ = o.n_;
    return *this;
  }
  friend Sigma_range operator+(Sigma_range a, const Sigma_range& b) { return a += b; }
  friend Sigma_range operator-(Sigma_range a, const Sigma_range& b) { return a -= b; }
  friend Sigma_range operator-(Sigma_range a) {
    for (int i = 0; i < a.n_; ++i) a.c_[static_cast<std::size_t>(i)] = -a[i];
    return a;
  }
  friend Sigma_range operator*(const Sigma_range& a, const Sigma_range& b) {
    Sigma_range r;
    if (a.n_ == 0 || b.n_ == 0) return r;
    r.n_ = a.n_ + b.n_ - 1;
    if (r.n_ > capacity) throw CGAL::Uncertain_conversion_exception("Sigma_range: degree too high");
    std::fill_n(r.c_.begin(), r.n_, I(0));
    for (int i = 0; i < a.n_; ++i)
      for (int j = 0; j < b.n_; ++j) r.c_[static_cast<std::size_t>(i + j)] += a[i] * b[j];
    return r;
  }

 private:
  std::array<I, capacity> c_;  // c_[0..n_) in use; the rest uninitialized, never read
  int n_ = 0;
};

/// Where Sigma_range signs are taken: over the σ-interval s (approximations at `at`).
///
/// Deferred mode (`defer` true): an uncertain sign_of does not throw; it marks the point
/// (`uncertain()`) and answers 0 (so that `less` answers false: a comparison that holds
/// only when certainly true stays irreflexive and asymmetric, which std::sort needs).
/// try_sign stays three-valued (nothing when uncertain) in both modes. The caller runs the whole test and then discards its answer
/// when the point is marked — the answer is used only when every sign asked was certain, so
/// it is the same answer as in throwing mode. Other failures (degree above capacity) still
/// throw.
class Sigma_range_point {
 public:
  Sigma_range_point(CGAL::Interval_nt<false> s, double at, bool defer = false)
      : s_(s), at_(at), prev_(current()), defer_(defer) {
    current() = this;
  }
  ~Sigma_range_point() { current() = prev_; }
  Sigma_range_point(const Sigma_range_point&) = delete;
  Sigma_range_point& operator=(const Sigma_range_point&) = delete;
  static Sigma_range_point& get() {
    if (!current()) throw Internal_error("Sigma_range sign asked outside a Sigma_range_point");
    return *current();
  }
  /// Horner over the interval: an enclosure of the polynomial's values on it.
  CGAL::Interval_nt<false> range(const Sigma_range& p) const {
    CGAL::Interval_nt<false> v(0);
    for (int i = p.size() - 1; i >= 0; --i) v = v * s_ + p[i];
    return v;
  }
  double approx(const Sigma_range& p) const {
    double v = 0;
    for (int i = p.size() - 1; i >= 0; --i) v = v * at_ + CGAL::to_double(p[i]);
    return v;
  }
  /// Deferred mode: whether some sign asked since construction was uncertain.
  bool deferring() const { return defer_; }
  bool uncertain() const { return uncertain_; }
  void mark_uncertain() { uncertain_ = true; }

 private:
  static Sigma_range_point*& current() {
    static thread_local Sigma_range_point* p = nullptr;
    return p;
  }
  CGAL::Interval_nt<false> s_;
  double at_;
  Sigma_range_point* prev_;
  bool defer_ = false;
  bool uncertain_ = false;
};

// The sign when certain, nothing otherwise (in either mode).
inline std::optional<int> certain_sign(const Sigma_range& x, const Sigma_range_point& at) {
  bool zero = true;
  for (int i = 0; i < x.size(); ++i)
    if (!(x[i].inf() == 0 && x[i].sup() == 0)) {
      zero = false;
      break;
    }
  if (zero) return 0;
  const CGAL::Interval_nt<false> r = at.range(x);
  if (r.inf() > 0) return 1;
  if (r.sup() < 0) return -1;
  return std::nullopt;
}
// Three-valued in both modes (all_zero answers false from one certain nonzero part; when
// the rest is uncertain it marks the point in deferred mode and throws otherwise).
inline std::optional<int> try_sign(const Sigma_range& x) { return certain_sign(x, Sigma_range_point::get()); }
inline bool defer_uncertain(const Sigma_range&) {
  Sigma_range_point& at = Sigma_range_point::get();
  if (!at.deferring()) return false;
  at.mark_uncertain();
  return true;
}
inline int sign_of(const Sigma_range& x) {
  Sigma_range_point& at = Sigma_range_point::get();
  if (auto s = certain_sign(x, at)) return *s;
  if (!at.deferring()) throw CGAL::Uncertain_conversion_exception("Sigma_range: sign not certain on the interval");
  at.mark_uncertain();
  return 0;
}
inline double approx(const Sigma_range& x) { return Sigma_range_point::get().approx(x); }
/// For the element tests (geometry.hpp, world.hpp: filter_gave_up): a deferred run that met
/// an uncertain sign stops (its answer is dropped anyway); a throwing run never gets here
/// uncertain.
inline bool filter_gave_up(const Sigma_range*) {
  const Sigma_range_point& at = Sigma_range_point::get();
  return at.deferring() && at.uncertain();
}

}  // namespace cstate::internal
