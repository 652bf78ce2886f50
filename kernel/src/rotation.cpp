// Exact rotations from integer quaternions: R(q) = M(q) / |q|^2 (DESIGN.md §3).
#include "cstate/kernel/rotation.hpp"

#include "cstate/kernel/error.hpp"
#include "cstate/kernel/internal/integer_scaling.hpp"

namespace cstate {

Quaternion::Quaternion() : c_{Integer(1), Integer(0), Integer(0), Integer(0)} {}

Quaternion::Quaternion(Integer w, Integer x, Integer y, Integer z)
    : c_{std::move(w), std::move(x), std::move(y), std::move(z)} {
  canonicalize();
}

Quaternion Quaternion::from_rationals(const Rational& w, const Rational& x, const Rational& y,
                                      const Rational& z) {
  const Rational* r[4] = {&w, &x, &y, &z};
  Integer l = 1;
  for (const Rational* p : r) internal::lcm_into(l, *p);
  Integer c[4];
  for (int i = 0; i < 4; ++i) c[i] = internal::scaled_to_integer(*r[i], l);
  return Quaternion(c[0], c[1], c[2], c[3]);
}

void Quaternion::canonicalize() {
  Integer g = 0;
  for (auto& c : c_) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), c.get_mpz_t());
  if (g == 0) throw Input_error("the zero quaternion is not a rotation");
  int first_sign = 0;
  for (auto& c : c_)
    if (sgn(c) != 0) {
      first_sign = sgn(c);
      break;
    }
  if (first_sign < 0) g = -g;
  if (g != 1)
    for (auto& c : c_) mpz_divexact(c.get_mpz_t(), c.get_mpz_t(), g.get_mpz_t());
}

Integer Quaternion::norm2() const { return c_[0] * c_[0] + c_[1] * c_[1] + c_[2] * c_[2] + c_[3] * c_[3]; }

Quaternion operator*(const Quaternion& p, const Quaternion& q) {
  const Integer &a1 = p.w(), &b1 = p.x(), &c1 = p.y(), &d1 = p.z();
  const Integer &a2 = q.w(), &b2 = q.x(), &c2 = q.y(), &d2 = q.z();
  return Quaternion(a1 * a2 - b1 * b2 - c1 * c2 - d1 * d2, a1 * b2 + b1 * a2 + c1 * d2 - d1 * c2,
                    a1 * c2 - b1 * d2 + c1 * a2 + d1 * b2, a1 * d2 + b1 * c2 - c1 * b2 + d1 * a2);
}

Quaternion Quaternion::conjugate() const { return Quaternion(c_[0], -c_[1], -c_[2], -c_[3]); }

bool Quaternion::is_identity() const { return c_[0] == 1 && sgn(c_[1]) == 0 && sgn(c_[2]) == 0 && sgn(c_[3]) == 0; }

Rotation_matrix::Rotation_matrix(const Quaternion& q) {
  const Integer &w = q.w(), &x = q.x(), &y = q.y(), &z = q.z();
  Integer ww = w * w, xx = x * x, yy = y * y, zz = z * z;
  m[0] = {Integer(ww + xx - yy - zz), Integer(2 * (x * y - w * z)), Integer(2 * (x * z + w * y))};
  m[1] = {Integer(2 * (x * y + w * z)), Integer(ww - xx + yy - zz), Integer(2 * (y * z - w * x))};
  m[2] = {Integer(2 * (x * z - w * y)), Integer(2 * (y * z + w * x)), Integer(ww - xx - yy + zz)};
  den = ww + xx + yy + zz;
}

namespace {

// M v / den (or Mᵀ v / den) over one common denominator: v = (X, Y, Z) / L with integers, so
// each entry is an integer dot product over den · L, canonicalized once (one gcd per entry,
// instead of one per rational product and sum).
template <bool Transpose>
Vec3 apply_matrix(const std::array<std::array<Integer, 3>, 3>& m, const Integer& den, const Vec3& v) {
  Integer L = v.x.get_den();
  if (v.y.get_den() != L || v.z.get_den() != L) {
    L = 1;
    internal::lcm_into(L, v);
  }
  Integer X[3];
  const Rational* c[3] = {&v.x, &v.y, &v.z};
  for (int j = 0; j < 3; ++j) {
    if (c[j]->get_den() == L) X[j] = c[j]->get_num();
    else X[j] = internal::scaled_to_integer(*c[j], L);
  }
  const Integer D = den * L;
  Vec3 r;
  Integer s;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& e = [&](std::size_t j) -> const Integer& { return Transpose ? m[j][i] : m[i][j]; };
    mpz_mul(s.get_mpz_t(), e(0).get_mpz_t(), X[0].get_mpz_t());
    mpz_addmul(s.get_mpz_t(), e(1).get_mpz_t(), X[1].get_mpz_t());
    mpz_addmul(s.get_mpz_t(), e(2).get_mpz_t(), X[2].get_mpz_t());
    Rational& out = r[static_cast<int>(i)];
    mpz_set(out.get_num_mpz_t(), s.get_mpz_t());
    mpz_set(out.get_den_mpz_t(), D.get_mpz_t());
    out.canonicalize();
  }
  return r;
}

}  // namespace

Vec3 Rotation_matrix::apply(const Vec3& v) const { return apply_matrix<false>(m, den, v); }

Vec3 Rotation_matrix::apply_transpose(const Vec3& v) const { return apply_matrix<true>(m, den, v); }

Rational Rotation_matrix::entry(int i, int j) const {
  Rational r(m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)], den);
  r.canonicalize();
  return r;
}

}  // namespace cstate
