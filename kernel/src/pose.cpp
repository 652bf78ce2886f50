// Exact rigid motions (q, t): x -> R(q) x + t.
#include "cstate/kernel/pose.hpp"

#include "cstate/kernel/error.hpp"

#include <sstream>
#include <vector>

namespace cstate {

Pose::Pose(Quaternion q, Vec3 t) : q_(std::move(q)), t_(std::move(t)), m_(q_) {
  // A rational built from (numerator, denominator) is not canonical until told so (gmpxx):
  // poses compare, hash and print by value, so each translation component is made canonical.
  for (Rational* c : {&t_.x, &t_.y, &t_.z})
    if (c->get_den() != 1) {
      if (sgn(c->get_den()) == 0) throw Input_error("pose: a translation component has denominator 0");
      c->canonicalize();
    }
}

Vec3 Pose::apply(const Vec3& x) const { return m_.apply(x) + t_; }
Vec3 Pose::apply_to_vector(const Vec3& v) const { return m_.apply(v); }

Pose Pose::compose(const Pose& o) const {
  // this(o(x)) = R1 (R2 x + t2) + t1 = (R1 R2) x + (R1 t2 + t1).
  return Pose(q_ * o.q_, m_.apply(o.t_) + t_);
}

Pose Pose::inverse() const {
  // x = R^T (y - t) = R^T y - R^T t.
  return Pose(q_.conjugate(), -m_.apply_transpose(t_));
}

Pose Pose::translation_by(Vec3 t) { return Pose(Quaternion(), std::move(t)); }

Pose Pose::rotation_about_axis(const Vec3& p, const Vec3& a, const Rational& s) {
  if (a.is_zero()) throw Input_error("rotation axis direction is the zero vector");
  Quaternion q = Quaternion::from_rationals(Rational(1), s * a.x, s * a.y, s * a.z);
  Rotation_matrix m(q);
  return Pose(q, p - m.apply(p));
}

std::size_t Pose::bit_size() const {
  std::size_t b = 0;
  for (int i = 0; i < 4; ++i) b += mpz_sizeinbase(q_[i].get_mpz_t(), 2);
  for (int i = 0; i < 3; ++i) b += cstate::bit_size(t_[i]);
  return b;
}

namespace {

std::vector<std::string> split(std::string_view s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

std::vector<Rational> parse_list(const std::string& field, const std::string& body, std::size_t n) {
  auto parts = split(body, ',');
  if (parts.size() != n)
    throw Input_error("pose field '" + field + "' needs " + std::to_string(n) + " comma-separated numbers, got " +
                      std::to_string(parts.size()));
  std::vector<Rational> out;
  for (auto& p : parts) {
    try {
      out.push_back(parse_rational(p));
    } catch (const Input_error& e) {
      throw Input_error("pose field '" + field + "': " + e.what());
    }
  }
  return out;
}

}  // namespace

Pose parse_pose(std::string_view text) {
  std::istringstream in{std::string(text)};
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  const std::string expected = " (expected \"q=W,X,Y,Z t=X,Y,Z\")";
  if (words.size() != 2) throw Input_error("pose '" + excerpt(text) + "' must have two fields" + expected);
  if (words[0].rfind("q=", 0) != 0 || words[1].rfind("t=", 0) != 0)
    throw Input_error("pose '" + excerpt(text) + "' must start with q= and then t=" + expected);
  auto q = parse_list("q", words[0].substr(2), 4);
  auto t = parse_list("t", words[1].substr(2), 3);
  if (sgn(q[0]) == 0 && sgn(q[1]) == 0 && sgn(q[2]) == 0 && sgn(q[3]) == 0)
    throw Input_error("pose quaternion q=0,0,0,0 is not a rotation");
  return Pose(Quaternion::from_rationals(q[0], q[1], q[2], q[3]), Vec3(t[0], t[1], t[2]));
}

std::string to_string(const Pose& p) {
  const auto& q = p.rotation();
  return "q=" + q.w().get_str() + "," + q.x().get_str() + "," + q.y().get_str() + "," + q.z().get_str() +
         " t=" + to_string(p.translation());
}

}  // namespace cstate
