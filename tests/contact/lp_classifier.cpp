// tests/contact/lp_classifier.cpp — see lp_classifier.hpp for the method.
#include "lp_classifier.hpp"

#include <CGAL/Gmpz.h>
#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <string>

namespace cstate::test {

namespace {

using Program = CGAL::Quadratic_program<CGAL::Gmpz>;
using Solution = CGAL::Quadratic_program_solution<CGAL::Gmpzf>;

CGAL::Gmpz gz(const Integer& z) { return CGAL::Gmpz(z.get_mpz_t()); }

// The exact value m · 2^e of a Gmpzf.
Rational to_rational(const CGAL::Gmpzf& f) {
  Rational r{Integer(f.man())};
  if (f.exp() >= 0)
    mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(f.exp()));
  else
    mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(-f.exp()));
  return r;
}

Rational to_rational(const CGAL::Quotient<CGAL::Gmpzf>& q) { return to_rational(q.numerator()) / to_rational(q.denominator()); }

// lcm of the denominators of v's components: v · lcm is an integer vector.
Integer denominator_lcm(const Vec3& v) {
  Integer l = 1;
  for (int i = 0; i < 3; ++i) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), v[i].get_den_mpz_t());
  return l;
}

// M v for the integer rotation numerator M and an integer vector v.
std::vector<Integer> times(const Rotation_matrix& R, const std::vector<Integer>& v) {
  std::vector<Integer> out(3);
  for (std::size_t r = 0; r < 3; ++r) out[r] = R.m[r][0] * v[0] + R.m[r][1] * v[1] + R.m[r][2] * v[2];
  return out;
}

std::vector<Integer> integer_vector(const Vec3& v) {
  const Integer l = denominator_lcm(v);
  std::vector<Integer> out(3);
  for (int i = 0; i < 3; ++i) {
    Rational s = v[i] * l;
    out[static_cast<std::size_t>(i)] = s.get_num();
  }
  return out;
}

Rational dot(const std::vector<Integer>& n, const Vec3& x) { return n[0] * x.x + n[1] * x.y + n[2] * x.z; }

// The program "rows hold" over three free variables (x, y, z), plus `extra` free variables.
Program base_program(const std::vector<Lp_pair::Row>& rows) {
  Program lp(CGAL::SMALLER, false, 0, false, 0);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (int j = 0; j < 3; ++j) lp.set_a(j, static_cast<int>(i), gz(rows[i].n[static_cast<std::size_t>(j)]));
    lp.set_b(static_cast<int>(i), gz(rows[i].d));
  }
  return lp;
}

// min c·x + c0 over the rows, exactly. The program must outlive every read of its solution
// (the solution refers to the program's data), so the value is read here.
Rational minimum(const std::vector<Lp_pair::Row>& rows, const std::vector<Integer>& c, const Integer& c0) {
  Program lp = base_program(rows);
  for (int j = 0; j < 3; ++j) lp.set_c(j, gz(c[static_cast<std::size_t>(j)]));
  lp.set_c0(gz(c0));
  const Solution s = CGAL::solve_linear_program(lp, CGAL::Gmpzf());
  if (!s.is_optimal()) throw std::logic_error("LP over A ∩ B is not optimal (empty or unbounded)");
  return to_rational(s.objective_value());
}

}  // namespace

Lp_pair::Lp_pair(const Polyhedron& a, const Polyhedron& b, const Pose& pose_of_a) : a_(a), b_(b), pose_(pose_of_a) {
  if (!a.is_convex() || !b.is_convex()) throw std::logic_error("Lp_pair needs convex bodies");
  const Rotation_matrix& R = pose_.matrix();
  const Vec3& t = pose_.translation();
  for (const Face& f : a.faces()) {
    // (R n)·x ≤ d + (R n)·t with R n = N / den, times den: N·x ≤ den d + N·t.
    const std::vector<Integer> N = times(R, integer_vector(f.normal));
    const Rational r = Rational(R.den) * f.offset + dot(N, t);
    const Integer L = r.get_den();
    rows_.push_back({{N[0] * L, N[1] * L, N[2] * L}, r.get_num()});
  }
  for (const Face& f : b.faces()) {
    const std::vector<Integer> N = integer_vector(f.normal);
    const Integer L = f.offset.get_den();
    rows_.push_back({{N[0] * L, N[1] * L, N[2] * L}, f.offset.get_num()});
  }
}

Relation Lp_pair::relation() const {
  if (!relation_) {
    // max τ subject to n_i·x + τ ≤ d_i, as min −τ; the optimum is −τ*.
    Program lp = base_program(rows_);
    for (std::size_t i = 0; i < rows_.size(); ++i) lp.set_a(3, static_cast<int>(i), CGAL::Gmpz(1));
    lp.set_c(3, CGAL::Gmpz(-1));
    ++lp_count_;
    const Solution s = CGAL::solve_linear_program(lp, CGAL::Gmpzf());
    if (!s.is_optimal()) throw std::logic_error("the slack LP is not optimal (is A bounded?)");
    const int sign_tau = -static_cast<int>(s.objective_value_numerator().sign()) *
                         static_cast<int>(s.objective_value_denominator().sign());
    relation_ = sign_tau > 0 ? Relation::penetrating : (sign_tau == 0 ? Relation::touching : Relation::separated);
    auto it = s.variable_values_begin();  // read while lp is alive
    for (int j = 0; j < 3; ++j, ++it) x0_[j] = to_rational(*it);
  }
  return *relation_;
}

Principal_contact Lp_pair::principal_contact() const {
  // One point x0 of S: the optimum of the slack LP at τ* = 0 (touching), read back exactly.
  if (relation() != Relation::touching) throw std::logic_error("principal_contact: the bodies do not touch");
  const Vec3& x0 = x0_;

  // Tight rows: those through x0 whose minimum of n·x − d over S is 0.
  const std::size_t na = a_.faces().size();
  std::vector<int> tight_a, tight_b;
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    const Row& r = rows_[i];
    if (dot(r.n, x0) != Rational(r.d)) continue;  // x0 ∈ S strictly inside this half-space
    ++lp_count_;
    if (sgn(minimum(rows_, r.n, -r.d)) != 0) continue;
    if (i < na)
      tight_a.push_back(static_cast<int>(i));
    else
      tight_b.push_back(static_cast<int>(i - na));
  }

  // The smallest face of a body containing S from its tight faces.
  auto smallest_face = [](const Polyhedron& p, const std::vector<int>& tight, const char* which) -> Element_ref {
    const std::string who = std::string("principal_contact: body ") + which;
    if (tight.empty()) throw std::logic_error(who + " has no face plane containing A ∩ B");
    if (tight.size() == 1) return {Element_kind::face, tight[0]};
    if (tight.size() == 2) {
      std::vector<int> found;
      for (std::size_t e = 0; e < p.edges().size(); ++e) {
        const Edge& ed = p.edges()[e];
        if (std::min(ed.face_left, ed.face_right) == tight[0] && std::max(ed.face_left, ed.face_right) == tight[1])
          found.push_back(static_cast<int>(e));
      }
      if (found.size() != 1) throw std::logic_error(who + ": two tight faces that share no single edge");
      return {Element_kind::edge, found[0]};
    }
    std::vector<int> common = p.faces()[static_cast<std::size_t>(tight[0])].vertices;
    for (std::size_t k = 1; k < tight.size(); ++k) {
      const auto& vs = p.faces()[static_cast<std::size_t>(tight[k])].vertices;
      std::vector<int> next;
      std::set_intersection(common.begin(), common.end(), vs.begin(), vs.end(), std::back_inserter(next));
      common = std::move(next);
    }
    if (common.size() != 1) throw std::logic_error(who + ": three or more tight faces without one common vertex");
    return {Element_kind::vertex, common[0]};
  };
  const Element_ref ra = smallest_face(a_, tight_a, "A");
  const Element_ref rb = smallest_face(b_, tight_b, "B");

  bool touch = false;
  if (ra.kind == Element_kind::edge && rb.kind == Element_kind::edge) {
    // S is a point iff min u·x = −min (−u)·x, u the direction of A's edge (any positive multiple).
    const std::vector<Integer> u = times(pose_.matrix(), integer_vector(a_.edge_direction(ra.index)));
    const std::vector<Integer> mu = {-u[0], -u[1], -u[2]};
    lp_count_ += 2;
    touch = sgn(minimum(rows_, u, 0) + minimum(rows_, mu, 0)) != 0;
  }
  return {pc_type_of(ra.kind, rb.kind, touch), ra.index, rb.index};
}

}  // namespace cstate::test
