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
#include "cstate/kernel/number.hpp"
#include "cstate/kernel/polynomial.hpp"

#include <optional>
#include <utility>
#include <vector>

namespace cstate::internal {

class Sigma {
 public:
  Sigma() = default;
  Sigma(int c) : p_(Polynomial::constant(Integer(c))) {}  // NOLINT: literals in the tests
  explicit Sigma(const Integer& c) : p_(Polynomial::constant(c)) {}
  explicit Sigma(Polynomial p) : p_(std::move(p)) {}
  const Polynomial& polynomial() const { return p_; }

  Sigma& operator+=(const Sigma& o) { p_ += o.p_; return *this; }
  Sigma& operator-=(const Sigma& o) { p_ -= o.p_; return *this; }
  friend Sigma operator+(Sigma a, const Sigma& b) { return a += b; }
  friend Sigma operator-(Sigma a, const Sigma& b) { return a -= b; }
  friend Sigma operator*(const Sigma& a, const Sigma& b) { return Sigma(a.p_ * b.p_); }
  friend Sigma operator-(Sigma a) { return Sigma(-std::move(a.p_)); }

 private:
  Polynomial p_;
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

inline int sign_of(const Sigma& x) { return Sigma_point::get().sign(x.polynomial()); }
inline std::optional<int> try_sign(const Sigma& x) { return sign_of(x); }
/// A double near the value at the current point: proposals only (projection axes).
inline double approx(const Sigma& x) { return Sigma_point::get().approx(x.polynomial()); }

}  // namespace cstate::internal
