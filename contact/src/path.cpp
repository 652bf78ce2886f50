// Motion paths (see path.hpp): exact evaluation of segments, reversal, builders.
#include "cstate/contact/path.hpp"

#include "cstate/contact/internal/coeffs.hpp"
#include "cstate/kernel/internal/integer_scaling.hpp"
#include "cstate/kernel/error.hpp"
#include "cstate/kernel/polynomial.hpp"

#include <algorithm>
#include <utility>

namespace cstate {
namespace {

using internal::add;
using internal::Coeffs;
using internal::eval;
using internal::mul;
using internal::rotation_numerator;
using internal::scaled;
using internal::trimmed;

}  // namespace

bool positive_on(const std::vector<Rational>& e, const Rational& S) {
  // E scaled to integers (a positive factor keeps every sign): positive at 0 and at S, and
  // no root in (0, S) — kernel/polynomial.hpp's exact isolation.
  const Integer L = internal::lcm_of_denominators(e);
  std::vector<Integer> c;
  for (const auto& x : e) c.push_back(internal::scaled_to_integer(x, L));
  const Polynomial p(std::move(c));
  if (p.is_zero() || p.sign_at(Rational(0)) <= 0 || p.sign_at(S) <= 0) return false;
  return p.degree() <= 0 || !has_root(p, Rational(0), S);
}

namespace {

// (1, s a) as a quaternion.
Quaternion unit_step(const Vec3& a, const Rational& s) {
  return Quaternion::from_rationals(Rational(1), s * a.x, s * a.y, s * a.z);
}

void check_segment(const Path_segment& seg) {
  if (sgn(seg.length) <= 0) throw Input_error("segment length S must be > 0, got " + to_string(seg.length));
  for (const auto& c : seg.t)
    if (c.empty()) throw Input_error("segment translation numerator has no coefficients");
  if (!seg.t_den.empty() && !positive_on(seg.t_den, seg.length))
    throw Input_error("segment translation denominator E(σ) must be positive on [0, " + to_string(seg.length) + "]");
}

}  // namespace

Pose Segment_curve::at(const Rational& sigma) const {
  Quaternion q = base;
  if (!inner_axis.is_zero()) q = unit_step(inner_axis, sigma) * q;
  if (!axis.is_zero()) q = unit_step(axis, sigma) * q;
  const Rational s2 = sigma * sigma;
  Rational den = (1 + s2 * dot(axis, axis)) * (1 + s2 * dot(inner_axis, inner_axis));
  if (!t_den.empty()) den *= eval(t_den, sigma);
  return Pose(q, Vec3(eval(t[0], sigma) / den, eval(t[1], sigma) / den, eval(t[2], sigma) / den));
}

Segment_curve curve_from(const Pose& from, const Path_segment& seg) {
  check_segment(seg);
  Segment_curve c;
  c.axis = seg.axis;
  c.inner_axis = seg.inner_axis;
  c.t = seg.t;
  c.t_den = seg.t_den;
  c.length = seg.length;
  c.reversed = seg.reversed;
  c.base = from.rotation();
  if (seg.reversed) {  // ((1, Sa) ⊗ (1, Sb))⁻¹ ∝ (1, −Sb) ⊗ (1, −Sa)
    if (!seg.axis.is_zero()) c.base = unit_step(seg.axis, -seg.length) * c.base;
    if (!seg.inner_axis.is_zero()) c.base = unit_step(seg.inner_axis, -seg.length) * c.base;
  }
  return c;
}

Pose traversal_start(const Pose& from, const Path_segment& seg) {
  const Segment_curve c = curve_from(from, seg);
  return c.at(c.start_parameter());
}

Pose traversal_end(const Pose& from, const Path_segment& seg) {
  const Segment_curve c = curve_from(from, seg);
  return c.at(c.end_parameter());
}

std::vector<Pose> segment_start_poses(const Contact_path& path) {
  std::vector<Pose> out{path.start};
  for (const auto& seg : path.segments) out.push_back(traversal_end(out.back(), seg));
  return out;
}

Contact_path reversed(const Contact_path& path) {
  const std::vector<Pose> poses = segment_start_poses(path);
  Contact_path r;
  r.start = poses.back();
  r.start_cf = path.segments.empty() ? path.start_cf : path.segments.back().final_cf();
  for (std::size_t k = path.segments.size(); k-- > 0;) {
    Path_segment s = path.segments[k];
    s.reversed = !s.reversed;
    s.end_cf = k == 0 ? path.start_cf : path.segments[k - 1].final_cf();
    if (*s.end_cf == s.cf) s.end_cf.reset();
    r.segments.push_back(std::move(s));
  }
  return r;
}

Contact_path moved(const Contact_path& path, const Pose& g) {
  Contact_path out = path;
  out.start = g.compose(path.start);
  for (auto& seg : out.segments) {
    const Vec3 a = seg.axis, b = seg.inner_axis;
    seg.axis = g.apply_to_vector(a);
    seg.inner_axis = g.apply_to_vector(b);
    Coeffs den = trimmed(Coeffs{1, 0, dot(a, a) + dot(b, b), 0, dot(a, a) * dot(b, b)});
    if (!seg.t_den.empty()) den = trimmed(mul(den, seg.t_den));
    std::array<Coeffs, 3> n;
    for (int i = 0; i < 3; ++i) {
      Coeffs c{0};
      for (int j = 0; j < 3; ++j)
        c = add(std::move(c), scaled(seg.t[static_cast<std::size_t>(j)], g.matrix().entry(i, j)));
      c = add(std::move(c), scaled(den, g.translation()[i]));
      n[static_cast<std::size_t>(i)] = trimmed(std::move(c));
    }
    seg.t = std::move(n);
  }
  return out;
}

Path_segment anchored_segment(const Pose& from, const Vec3& c, const Vec3& a, const Vec3& w, const Vec3& d,
                              const Rational& S, Contact_formation cf, std::optional<Contact_formation> end_cf) {
  if (sgn(S) <= 0) throw Input_error("segment length S must be > 0, got " + to_string(S));
  const auto M = rotation_numerator(a);
  const Vec3 r = c - from.translation();
  const Coeffs den{1, 0, dot(a, a)};
  Path_segment seg;
  seg.axis = a;
  seg.length = S;
  for (int i = 0; i < 3; ++i) {
    Coeffs n = mul(den, Coeffs{c[i], d[i]});
    for (int j = 0; j < 3; ++j)
      n = add(std::move(n), mul(M[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)], Coeffs{-r[j], -w[j]}));
    seg.t[static_cast<std::size_t>(i)] = trimmed(std::move(n));
  }
  seg.cf = std::move(cf);
  if (end_cf && *end_cf != seg.cf) seg.end_cf = std::move(end_cf);
  return seg;
}

Path_segment screw_segment(const Pose& from, const Vec3& p, const Vec3& a, const Vec3& d, const Rational& S,
                           Contact_formation cf, std::optional<Contact_formation> end_cf) {
  if (a.is_zero()) throw Input_error("rotation axis must be nonzero");
  return anchored_segment(from, p, a, Vec3(), d, S, std::move(cf), std::move(end_cf));
}

Path_segment rotation_segment(const Pose& from, const Vec3& p, const Vec3& a, const Rational& S, Contact_formation cf,
                              std::optional<Contact_formation> end_cf) {
  return screw_segment(from, p, a, Vec3(), S, std::move(cf), std::move(end_cf));
}

Path_segment translation_segment(const Pose& from, const Vec3& d, const Rational& S, Contact_formation cf,
                                 std::optional<Contact_formation> end_cf) {
  if (sgn(S) <= 0) throw Input_error("segment length S must be > 0, got " + to_string(S));
  Path_segment seg;
  seg.length = S;
  for (int i = 0; i < 3; ++i) seg.t[static_cast<std::size_t>(i)] = trimmed(Coeffs{from.translation()[i], d[i]});
  seg.cf = std::move(cf);
  if (end_cf && *end_cf != seg.cf) seg.end_cf = std::move(end_cf);
  return seg;
}

}  // namespace cstate
