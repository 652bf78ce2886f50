// Exact certification of paths (certify.hpp; method: contact/README.md "Certification",
// argument: proofs/path-certification.md).
//
// Per segment: A's and B's elements as integer polynomials in σ over one common denominator
// (the query frame of detect.cpp with polynomial entries); swept boxes over [0, S] give the
// candidate element pairs; the cells of (0, S) are found by evaluating the detection rules
// (rules.hpp, T = Sigma) at a rational sample of a gap, recording every polynomial whose sign
// the rules asked, and splitting the gap at those polynomials' roots inside it, until every
// gap's recorded polynomials have no root inside it. The state of a gap is then the state at
// its sample; the state at a breakpoint is decided at the breakpoint itself (rational: detect;
// irrational: the rules with signs at the algebraic number).
#include "cstate/contact/certify.hpp"

#include "cstate/contact/internal/detect_internal.hpp"
#include "cstate/contact/internal/rules.hpp"
#include "cstate/contact/internal/sigma.hpp"
#include "cstate/kernel/error.hpp"
#include "cstate/kernel/internal/box_tree.hpp"
#include "cstate/kernel/internal/integer_scaling.hpp"

#include <CGAL/FPU.h>
#include <CGAL/gmpxx.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <climits>
#include <cmath>
#include <iterator>
#include <map>
#include <memory>
#include <numeric>
#include <sstream>

namespace cstate {
namespace {

using internal::Elem;
using internal::Face_geom;
using internal::P3;
using internal::Sigma;
using internal::Sigma_point;
using Interval = CGAL::Interval_nt<false>;
using Access = internal::Contact_body_access;
using internal::lcm_into;
using internal::lcm_of_denominators;
using internal::scaled_to_integer;

std::size_t ix(int i) { return static_cast<std::size_t>(i); }

Sigma poly(std::vector<Integer> c) { return Sigma(Polynomial(std::move(c))); }
Sigma konst(const Integer& c) { return Sigma(c); }

// ---- the segment's frame ------------------------------------------------------------------

// World point · D(σ) = s · (Mi X + Ti), normals ∝ Mn n, all entries polynomials in σ.
struct Sigma_frame {
  internal::Placement_t<Sigma> a, b;
  Sigma D;
};

// Q(σ) = (La, σA) ⊗ (Lb, σB) ⊗ q_base with a = A / La, b = B / Lb (b = 0: Lb = 1, B = 0);
// R(σ) = M(Q)/|Q|², |Q|² = (La² + σ²|A|²)(Lb² + σ²|B|²)|q_base|²; t(σ) = N(σ)/D(σ) =
// La² Lb² Nint(σ) / (Ln (La² + σ²|A|²)(Lb² + σ²|B|²)). With W = L_A Ln |Q|²:
//   A: s = L_B, Mi = Ln M(Q), Ti = L_A |q_base|² La² Lb² Nint, Mn = M(Q);
//   B: s = W,   Mi = I,       Ti = 0,                          Mn = I;     D = W L_B.
Sigma_frame frame_of(const Segment_curve& c, const internal::Body_integers& ia, const internal::Body_integers& ib) {
  const Quaternion& q = c.base;
  const Integer La = lcm_of_denominators(c.axis);
  const auto A = scaled_to_integer(c.axis, La);
  const Integer w = q.w();
  const std::array<Integer, 3> v{q.x(), q.y(), q.z()};
  Sigma Qw;
  std::array<Sigma, 3> Qv;
  Integer Lb = 1;
  if (c.inner_axis.is_zero()) {
    // Q = (La, σA)(w, v) = (La w − σ A·v, La v + σ (w A + A × v)).
    const Integer Adotv = A[0] * v[0] + A[1] * v[1] + A[2] * v[2];
    const std::array<Integer, 3> Axv{A[1] * v[2] - A[2] * v[1], A[2] * v[0] - A[0] * v[2], A[0] * v[1] - A[1] * v[0]};
    Qw = poly({La * w, -Adotv});
    for (std::size_t i = 0; i < 3; ++i) Qv[i] = poly({La * v[i], w * A[i] + Axv[i]});
  } else {
    // P = (La, σA)(Lb, σB) = (La Lb − σ² A·B, σ (La B + Lb A) + σ² A × B), then Q = P (w, v)
    // = (P_w w − P_v·v, P_w v + w P_v + P_v × v), all polynomials in σ.
    Lb = lcm_of_denominators(c.inner_axis);
    const auto B = scaled_to_integer(c.inner_axis, Lb);
    const std::array<Integer, 3> AxB{A[1] * B[2] - A[2] * B[1], A[2] * B[0] - A[0] * B[2], A[0] * B[1] - A[1] * B[0]};
    const Sigma Pw = poly({La * Lb, Integer(0), -(A[0] * B[0] + A[1] * B[1] + A[2] * B[2])});
    std::array<Sigma, 3> Pv;
    for (std::size_t i = 0; i < 3; ++i) Pv[i] = poly({Integer(0), La * B[i] + Lb * A[i], AxB[i]});
    const Sigma sw = konst(w);
    std::array<Sigma, 3> sv{konst(v[0]), konst(v[1]), konst(v[2])};
    Qw = Pw * sw - (Pv[0] * sv[0] + Pv[1] * sv[1] + Pv[2] * sv[2]);
    for (std::size_t i = 0; i < 3; ++i) {
      const std::size_t j = (i + 1) % 3, k = (i + 2) % 3;
      Qv[i] = Pw * sv[i] + sw * Pv[i] + (Pv[j] * sv[k] - Pv[k] * sv[j]);
    }
  }
  const Sigma &W0 = Qw, &X = Qv[0], &Y = Qv[1], &Z = Qv[2];
  std::array<std::array<Sigma, 3>, 3> M;
  const Sigma two(2);
  M[0][0] = W0 * W0 + X * X - Y * Y - Z * Z;
  M[0][1] = two * (X * Y - W0 * Z);
  M[0][2] = two * (X * Z + W0 * Y);
  M[1][0] = two * (X * Y + W0 * Z);
  M[1][1] = W0 * W0 - X * X + Y * Y - Z * Z;
  M[1][2] = two * (Y * Z - W0 * X);
  M[2][0] = two * (X * Z - W0 * Y);
  M[2][1] = two * (Y * Z + W0 * X);
  M[2][2] = W0 * W0 - X * X - Y * Y + Z * Z;
  const Sigma Q2 = W0 * W0 + X * X + Y * Y + Z * Z;

  // A translation denominator E (path.hpp; positive on [0, S], checked by curve_from):
  // t = N / (D E) = L_E N / (D E_int), E_int = L_E E over Z. Every world point is then
  // multiplied by E_int as well: A's Mi by E_int, B's s by E_int (and the common D).
  Integer Le = 1;
  for (const auto& x : c.t_den) lcm_into(Le, x);
  Integer Ln = 1;
  for (const auto& n : c.t)
    for (const auto& x : n) lcm_into(Ln, Rational(x * Le));
  const Integer scaleT = ia.L * q.norm2() * La * La * Lb * Lb;
  std::optional<Sigma> E;
  if (!c.t_den.empty()) {
    std::vector<Integer> e;
    for (const auto& x : c.t_den) e.push_back(Integer(Rational(x * Le)));
    E = poly(std::move(e));
  }
  Sigma_frame f;
  for (std::size_t r = 0; r < 3; ++r) {
    std::vector<Integer> nr;
    for (const auto& x : c.t[r]) nr.push_back(Integer(Rational(x * Le * Ln)) * scaleT);
    f.a.Ti[r] = poly(std::move(nr));
    for (std::size_t k = 0; k < 3; ++k) {
      f.a.Mn[r][k] = M[r][k];
      f.a.Mi[r][k] = E ? konst(Ln) * M[r][k] * *E : konst(Ln) * M[r][k];
      f.b.Mn[r][k] = f.b.Mi[r][k] = Sigma(r == k ? 1 : 0);
    }
    f.b.Ti[r] = Sigma(0);
  }
  const Sigma Wp = E ? konst(ia.L * Ln) * Q2 * *E : konst(ia.L * Ln) * Q2;
  f.a.s = konst(ib.L);
  f.b.s = Wp;
  f.D = Wp * konst(ib.L);
  return f;
}

// A slot allocated on first use: a body's element slots cost a pointer each until used
// (Sigma and Sigma_range hold their coefficients inline; a 200-face body's slots would
// otherwise be a megabyte of fresh memory per segment).
template <class X>
class Slot {
 public:
  explicit operator bool() const { return p_ != nullptr; }
  X& operator*() const { return *p_; }
  Slot& operator=(X x) {
    if (p_) *p_ = std::move(x);
    else p_ = std::make_unique<X>(std::move(x));
    return *this;
  }
  X& emplace() {
    p_ = std::make_unique<X>();
    return *p_;
  }

 private:
  std::unique_ptr<X> p_;
};

// A body's elements in the segment frame, over T = Sigma (exact) or Sigma_range (filter):
// vertex and face-interior polynomials are kept for the whole segment; face geometry (which
// holds a projection axis chosen where it was built) is rebuilt at every evaluation point
// (epoch).
template <class T>
class Poly_world {
 public:
  Poly_world(const Polyhedron& p, const internal::Body_integers& bi, internal::Placement_t<T> pl)
      : p_(&p), bi_(&bi), pl_(std::move(pl)), v_(bi.vertices.size()), interior_(bi.normals.size()),
        normal_(bi.normals.size()), f_(bi.normals.size()), f_epoch_(bi.normals.size(), 0),
        f_built_(bi.normals.size(), 0) {}
  const P3<T>& vertex(int i) const {
    auto& slot = v_[ix(i)];
    if (!slot) slot = internal::place_point<T>(pl_, lift(bi_->vertices[ix(i)]));
    return *slot;
  }
  const Face_geom<T>& face(int i) const {
    if (f_epoch_[ix(i)] != epoch_) {
      if (!interior_[ix(i)]) {
        interior_[ix(i)] = internal::place_point<T>(pl_, lift(bi_->interiors[ix(i)]));
        normal_[ix(i)] = internal::place_normal<T>(pl_, lift(bi_->normals[ix(i)]));
      }
      if (!f_[ix(i)]) f_[ix(i)].emplace();
      Face_geom<T>& g = *f_[ix(i)];
      if (!f_built_[ix(i)]) {
        internal::fill_face_geom(g, *p_, i, *this, *normal_[ix(i)], *interior_[ix(i)]);
        f_built_[ix(i)] = 1;
      } else {
        // n, d and interior do not depend on the point; the projection axis is chosen again
        // (the same signs fill_face_geom asks, in the same order) and the projected loops
        // are rebuilt only when it differs.
        const int drop = internal::nonzero_axis(g.n);
        if (drop != g.drop) {
          const Face& F = p_->faces()[ix(i)];
          g.drop = drop;
          for (std::size_t k = 0; k < F.loops.size(); ++k) {
            auto& l = g.loops[k];
            l.clear();
            for (int v : F.loops[k]) l.push_back(internal::project(vertex(v), drop));
          }
        }
      }
      f_epoch_[ix(i)] = epoch_;
    }
    return *f_[ix(i)];
  }
  /// A new evaluation point: face geometry is rebuilt on next use.
  void next_epoch() { ++epoch_; }
  /// The placed interior point of face i (strictly inside it).
  const P3<T>& interior(int i) const {
    normal(i);
    return *interior_[ix(i)];
  }
  /// The placed normal of face i (independent of σ's value).
  const P3<T>& normal(int i) const {
    if (!normal_[ix(i)]) {
      interior_[ix(i)] = internal::place_point<T>(pl_, lift(bi_->interiors[ix(i)]));
      normal_[ix(i)] = internal::place_normal<T>(pl_, lift(bi_->normals[ix(i)]));
    }
    return *normal_[ix(i)];
  }

 private:
  static T one(const Integer& x) {
    if constexpr (std::is_same_v<T, Sigma>) return konst(x);
    else return T::constant(x);
  }
  static P3<T> lift(const P3<Integer>& x) { return {one(x.x), one(x.y), one(x.z)}; }
  const Polyhedron* p_;
  const internal::Body_integers* bi_;
  internal::Placement_t<T> pl_;
  mutable std::vector<Slot<P3<T>>> v_;
  mutable std::vector<Slot<P3<T>>> interior_, normal_;
  mutable std::vector<Slot<Face_geom<T>>> f_;
  mutable std::vector<unsigned> f_epoch_;
  mutable std::vector<char> f_built_;  // f_[i] holds n, d, interior and loops for some axis
  unsigned epoch_ = 1;
};
// Narrows the isolating interval of an algebraic r to about 2^-40 (relative) around a double
// estimate, so that the interval filters at r see r rather than its first isolating interval
// (often all of (0, 1)). Doubles only propose the two cut points: bisection of r's polynomial
// in double precision (coefficients scaled by their largest power of two). compare() then
// decides each cut exactly, with one sign of the polynomial, and keeps r the same number;
// a bad estimate only narrows less.
void narrow(Real_root& r) {
  if (r.is_rational()) return;
  const auto& c = r.polynomial().coefficients();
  long top = LONG_MIN;
  std::vector<std::pair<double, long>> parts;
  parts.reserve(c.size());
  for (const auto& x : c) {
    long e = 0;
    const double m = mpz_get_d_2exp(&e, x.get_mpz_t());
    parts.emplace_back(m, e);
    if (m != 0) top = std::max(top, e);
  }
  if (top == LONG_MIN) return;
  std::vector<double> d;
  d.reserve(parts.size());
  for (const auto& [m, e] : parts) d.push_back(m == 0 ? 0.0 : std::ldexp(m, static_cast<int>(std::max(e - top, -1100L))));
  auto f = [&](double x) {
    double v = 0;
    for (std::size_t i = d.size(); i-- > 0;) v = v * x + d[i];
    return v;
  };
  double lo = r.lo().get_d(), hi = r.hi().get_d();
  double flo = f(lo);
  for (int i = 0; i < 80 && lo < hi; ++i) {
    const double m = 0.5 * (lo + hi);
    if (m <= lo || m >= hi) break;
    const double fm = f(m);
    if (fm == 0) {  // a proposal only: the cuts below are placed exactly by compare()
      lo = hi = m;
      break;
    }
    if ((fm > 0) == (flo > 0)) {
      lo = m;
      flo = fm;
    } else {
      hi = m;
    }
  }
  const double x = 0.5 * (lo + hi);
  const double w = std::ldexp(std::max(1.0, std::fabs(x)), -40);
  if (!std::isfinite(x) || !std::isfinite(w)) return;
  const Rational a(x - w), b(x + w);
  if (a > r.lo() && a < r.hi()) compare(r, a);
  if (!r.is_rational() && b > r.lo() && b < r.hi()) compare(r, b);
}

using Sigma_world = Poly_world<Sigma>;
using Range_world = Poly_world<internal::Sigma_range>;

internal::Placement_t<internal::Sigma_range> to_ranges(const internal::Placement_t<Sigma>& p) {
  internal::Placement_t<internal::Sigma_range> out;
  auto r = [](const Sigma& x) { return internal::Sigma_range(x.polynomial()); };
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      out.Mi[i][j] = r(p.Mi[i][j]);
      out.Mn[i][j] = r(p.Mn[i][j]);
    }
    out.Ti[i] = r(p.Ti[i]);
  }
  out.s = r(p.s);
  return out;
}

// ---- intervals over [0, S] --------------------------------------------------------------

Interval range(const Polynomial& p, const Interval& s) {
  Interval v(0);
  const auto& c = p.coefficients();
  for (auto it = c.rbegin(); it != c.rend(); ++it) v = v * s + Interval(CGAL::to_interval(*it));
  return v;
}

using Box = internal::Box3;

// The vertex boxes come from the interval placement (Range_world: interval coefficients
// enclosing the exact ones, so Horner over a σ-interval encloses every position on it); the
// exact polynomials of a vertex are built only when a pair needs them (its exact test). A
// vertex whose interval polynomials cannot be formed (degree above Sigma_range's capacity)
// uses its exact polynomials.
Interval range(const internal::Sigma_range& p, const Interval& s) {
  Interval v(0);
  for (int i = p.size() - 1; i >= 0; --i) v = v * s + p[i];
  return v;
}

// The σ-pieces of [0, S] over which A's elements are boxed when their box over all of
// [0, S] meets something: Horner over a long interval overestimates a turning body's
// positions (numerator and denominator are bounded apart), and an overestimated box meets
// elements of B that the motion never comes near, each of which then costs an exact
// timeline. A pair is a candidate when its boxes meet on some piece (the pieces' intervals,
// rounded outwards, cover [0, S], so a pair left out never meets).
// Sixteen for a turn, eight for a translation (eight for both before): a turning body's boxes
// shrink with the pieces (on the cube/table graph 30 candidate pairs per turn instead of 38,
// 41 instead of 53 on the turns about a kept vertex contact), a translating body's hardly
// (its positions are linear in σ, their enclosures tight), and every piece costs. The graphs
// are the same either way.
constexpr int kSweptPiecesTurn = 16, kSweptPiecesTranslation = 8;

// The pieces' σ-intervals: [Sup·m/K, Sup·(m+1)/K] rounded outwards (Sup ≥ S, the upper end of
// S's double enclosure; the first starts at 0), with their midpoints.
std::vector<std::pair<Interval, double>> sigma_pieces(const Rational& S, int count) {
  CGAL::Protect_FPU_rounding<true> guard;
  const double Sup = CGAL::to_interval(S).second;
  std::vector<std::pair<Interval, double>> out;
  for (int m = 0; m < count; ++m) {
    const Interval lo = Interval(Sup) * Interval(m) / Interval(count);
    const Interval hi = Interval(Sup) * Interval(m + 1) / Interval(count);
    out.emplace_back(Interval(m == 0 ? 0.0 : lo.inf(), hi.sup()), Sup * (m + 0.5) / count);
  }
  return out;
}

// Boxes of A's elements (vertices, edges, faces, the order of element_list) enclosing every
// position over σ in [0, S] (`whole`), and per piece of [0, S] on demand (`on_pieces`).
class Swept_boxes {
 public:
  Swept_boxes(const Polyhedron& pa, const Range_world& ra, const Sigma_world& wa, const Sigma& D, const Rational& S,
              const std::vector<std::pair<Interval, double>>& pieces)
      : pa_(pa), ra_(ra), wa_(wa), D_(D.polynomial()), vertex_pieces_(pa.vertices().size()) {
    CGAL::Protect_FPU_rounding<true> guard;
    whole_s_ = Interval(0, CGAL::to_interval(S).second);
    whole_d_ = positive_range(whole_s_);
    for (const auto& [s, mid] : pieces) {
      piece_s_.push_back(s);
      piece_d_.push_back(positive_range(s));
    }
    whole_.reserve(pa.vertices().size() + pa.edges().size() + pa.faces().size());
    for (std::size_t v = 0; v < pa.vertices().size(); ++v) whole_.push_back(vertex_box(static_cast<int>(v), whole_s_, whole_d_));
    for (const auto& e : pa.edges()) whole_.push_back(internal::join(whole_[ix(e.vertices[0])], whole_[ix(e.vertices[1])]));
    for (const auto& f : pa.faces()) {
      Box b = whole_[ix(f.loops[0][0])];
      for (int v : f.loops[0]) b = internal::join(b, whole_[ix(v)]);
      whole_.push_back(b);
    }
  }
  const Box& whole(std::size_t element) const { return whole_[element]; }
  /// The element's box over σ ∈ s (s within [0, S]).
  Box over(std::size_t element, const Interval& s) const {
    const Interval d = positive_range(s);
    const std::size_t nv = pa_.vertices().size(), ne = pa_.edges().size();
    if (element < nv) return vertex_box(static_cast<int>(element), s, d);
    if (element < nv + ne) {
      const auto& e = pa_.edges()[element - nv];
      return internal::join(vertex_box(e.vertices[0], s, d), vertex_box(e.vertices[1], s, d));
    }
    const auto& loop = pa_.faces()[element - nv - ne].loops[0];
    Box b = vertex_box(loop.front(), s, d);
    for (std::size_t i = 1; i < loop.size(); ++i) b = internal::join(b, vertex_box(loop[i], s, d));
    return b;
  }
  /// The element's box on each piece.
  std::vector<Box> on_pieces(std::size_t element) {
    const std::size_t nv = pa_.vertices().size(), ne = pa_.edges().size();
    if (element < nv) return vertex(static_cast<int>(element));
    if (element < nv + ne) {
      const auto& e = pa_.edges()[element - nv];
      std::vector<Box> out = vertex(e.vertices[0]);
      const std::vector<Box>& o = vertex(e.vertices[1]);
      for (std::size_t m = 0; m < out.size(); ++m) out[m] = internal::join(out[m], o[m]);
      return out;
    }
    const auto& f = pa_.faces()[element - nv - ne];
    std::vector<Box> out = vertex(f.loops[0][0]);
    for (int v : f.loops[0]) {
      const std::vector<Box>& o = vertex(v);
      for (std::size_t m = 0; m < out.size(); ++m) out[m] = internal::join(out[m], o[m]);
    }
    return out;
  }

 private:
  // An enclosure of D over s with a positive lower end. D > 0 on [0, S] (a product of norms,
  // times a translation denominator that curve_from proved positive there), but Horner over
  // a long interval can enclose 0 when D has coefficients of both signs (a translation
  // denominator): the halves of s then, a few levels deep, their hull. When even they
  // cannot show it, the whole line (the boxes become unbounded: every pair a candidate,
  // which only costs).
  Interval positive_range(const Interval& s, int depth = 0) const {
    const Interval d = range(D_, s);
    if (d.inf() > 0) return d;
    if (depth == 8) return Interval::largest();
    const double m = 0.5 * (s.inf() + s.sup());
    const Interval lo = positive_range(Interval(s.inf(), m), depth + 1), hi = positive_range(Interval(m, s.sup()), depth + 1);
    if (!(lo.inf() > 0) || !(hi.inf() > 0)) return Interval::largest();
    return Interval(std::min(lo.inf(), hi.inf()), std::max(lo.sup(), hi.sup()));
  }
  // The vertex's box over σ ∈ s (d: the denominator's range there). The interval placement
  // (Range_world) encloses the exact coefficients, so Horner over s encloses every position;
  // a vertex whose interval polynomials cannot be formed (degree above Sigma_range's
  // capacity) uses its exact polynomials.
  Box vertex_box(int v, const Interval& s, const Interval& d) const {
    CGAL::Protect_FPU_rounding<true> guard;
    std::array<Interval, 3> x;
    try {
      const auto& q = ra_.vertex(v);
      for (int k = 0; k < 3; ++k) x[ix(k)] = range(q[k], s);
    } catch (const CGAL::Uncertain_conversion_exception&) {
      const auto& q = wa_.vertex(v);
      for (int k = 0; k < 3; ++k) x[ix(k)] = range(q[k].polynomial(), s);
    }
    Box b;
    for (int k = 0; k < 3; ++k) {
      const Interval y = x[ix(k)] / d;
      b.lo[ix(k)] = y.inf();
      b.hi[ix(k)] = y.sup();
    }
    return b;
  }
  const std::vector<Box>& vertex(int v) {
    auto& slot = vertex_pieces_[ix(v)];
    if (slot.empty())
      for (std::size_t m = 0; m < piece_s_.size(); ++m) slot.push_back(vertex_box(v, piece_s_[m], piece_d_[m]));
    return slot;
  }

  const Polyhedron& pa_;
  const Range_world& ra_;
  const Sigma_world& wa_;
  const Polynomial& D_;
  Interval whole_s_, whole_d_;
  std::vector<Interval> piece_s_, piece_d_;
  std::vector<Box> whole_;
  std::vector<std::vector<Box>> vertex_pieces_;  // per vertex, its box per piece (when asked)
};

// ---- polynomials and their roots ----------------------------------------------------------

// Distinct polynomials (primitive part, up to sign) with their roots in (0, S), computed once.
class Root_cache {
 public:
  explicit Root_cache(Rational S) : S_(std::move(S)) {}
  const std::vector<Real_root>& roots(const Polynomial& p, Certify_stats& st) {
    // The same polynomial is asked again and again (a pair on several gaps, several pairs):
    // look it up as it is before forming its primitive part.
    auto raw = raw_.find(p.coefficients());
    if (raw != raw_.end()) return *raw->second;
    Polynomial key = p.primitive_part();
    auto it = cache_.find(key.coefficients());
    if (it == cache_.end()) {
      ++st.polynomials;
      std::vector<Real_root> r;
      if (has_root(key, Rational(0), S_)) r = real_roots(key, Rational(0), S_);
      if (!r.empty()) ++st.polynomials_with_roots;
      it = cache_.emplace(key.coefficients(), std::move(r)).first;
    }
    raw_.emplace(p.coefficients(), &it->second);  // map nodes are stable
    return it->second;
  }

 private:
  Rational S_;
  std::map<std::vector<Integer>, std::vector<Real_root>> cache_;
  std::map<std::vector<Integer>, const std::vector<Real_root>*> raw_;
};

// A rational strictly between l < h (refines them as needed): the midpoint of the
// separating ends.
Rational rational_between(Real_root& l, Real_root& h) {
  for (;;) {
    const Rational L = l.is_rational() ? l.rational() : l.hi();
    const Rational H = h.is_rational() ? h.rational() : h.lo();
    if (L < H) return (L + H) / 2;
    if (!l.is_rational()) l.refine();
    if (!h.is_rational()) h.refine();
  }
}

// ---- the analysis of one segment ---------------------------------------------------------

// Adds the wall time of its scope to `*into` when `on` (Certify_stats::time_phases).
class Phase_timer {
 public:
  Phase_timer(bool on, double* into) : into_(on ? into : nullptr) {
    if (into_) t0_ = std::chrono::steady_clock::now();
  }
  ~Phase_timer() { stop(); }
  Phase_timer(const Phase_timer&) = delete;
  Phase_timer& operator=(const Phase_timer&) = delete;
  /// Ends the scope early, adding to `into` instead (the phase became known on the way).
  void stop(double* into = nullptr) {
    if (!into_) return;
    *(into ? into : into_) += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    into_ = nullptr;
  }

 private:
  double* into_;
  std::chrono::steady_clock::time_point t0_;
};

class Segment_analysis {
 public:
  Segment_analysis(const Contact_body& a, const Contact_body& b, const Segment_curve& c, Certify_stats& st)
      : A_(a), B_(b), curve_(c), st_(st), cache_(c.length) {
    Phase_timer timer(st.time_phases, &st.seconds_setup);
    frame_ = frame_of(c, Access::integers(a), Access::integers(b));
    wa_.emplace(a.polyhedron(), Access::integers(a), frame_.a);
    wb_.emplace(b.polyhedron(), Access::integers(b), frame_.b);
    ra_.emplace(a.polyhedron(), Access::integers(a), to_ranges(frame_.a));
    rb_.emplace(b.polyhedron(), Access::integers(b), to_ranges(frame_.b));
    whole_ = enclosure(Real_root(Rational(0)), Real_root(c.length));
    whole_mid_ = Rational(c.length / 2).get_d();
    pieces_ = sigma_pieces(c.length, c.turns() ? kSweptPiecesTurn : kSweptPiecesTranslation);
    boxes_.emplace(a.polyhedron(), *ra_, *wa_, frame_.D, c.length, pieces_);
    Swept_boxes& boxes = *boxes_;
    const auto ea = internal::element_list(a.polyhedron());
    const auto eb = internal::element_list(b.polyhedron());
    const auto& tree = Access::element_tree(b);
    std::vector<int> met;
    for (std::size_t i = 0; i < ea.size(); ++i) {
      met.clear();
      tree.query(boxes.whole(i), [&](int j) { met.push_back(j); });
      if (met.empty()) continue;
      // Kept when the element's box meets the other's on some piece.
      const std::vector<Box> on = boxes.on_pieces(i);
      for (int j : met) {
        if (std::any_of(on.begin(), on.end(), [&](const Box& x) { return internal::overlap(x, tree.box(j)); })) {
          pairs_.emplace_back(ea[i], eb[ix(j)]);
          pair_boxes_.emplace_back(i, j);
        } else {
          pieces_help_ = true;
        }
      }
    }
    st_.candidate_pairs += pairs_.size();
  }

  std::vector<Path_cell> cells() {
    // 1. Every candidate pair on its own: its touching status on the cells of the
    // polynomials its test asks, and the instants where it changes; plus the roots of its
    // primary incidence (vertex on face plane, edges coplanar) at which the closed elements
    // meet (where the relation may change, proofs/path-certification.md).
    // Pairs in decreasing total dimension of their elements: a pair that touches all along
    // (0, S) with one status — a PC the motion keeps — comes before every pair of the same or
    // bounding elements it dominates. Those are skipped (no timeline: taken as not touching,
    // no incidence roots): on all of (0, S) the principal rule drops them whatever their
    // status, so the CF is the same without them, and their incidence polynomials vanish
    // identically (each lies in the kept PC's plane or line), so they hold no root where the
    // relation could change (proofs/path-certification.md, §3).
    std::vector<Real_root> breaks;
    timelines_.assign(pairs_.size(), Timeline{});
    never_meet_.assign(pairs_.size(), 0);
    in_plane_at_roots_.assign(pairs_.size(), 0);
    edge_params_.assign(pairs_.size(), std::nullopt);
    std::vector<std::size_t> order(pairs_.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    auto dim = [](const Elem& e) { return static_cast<int>(e.kind); };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
      return dim(pairs_[x].first) + dim(pairs_[x].second) > dim(pairs_[y].first) + dim(pairs_[y].second);
    });
    using Key = std::pair<Element_ref, Element_ref>;
    std::vector<Key> kept;  // pairs touching on all of (0, S), sorted
    const Polyhedron& pa = A_.polyhedron();
    const Polyhedron& pb = B_.polyhedron();
    auto ref = [](const Elem& e) { return Element_ref{e.kind, e.index}; };
    for (const std::size_t k : order) {
      const Element_ref ra = ref(pairs_[k].first), rb = ref(pairs_[k].second);
      if (!kept.empty()) {
        const bool dominated = internal::any_self_or_coface(pa, ra, [&](const Element_ref& x) {
          return internal::any_self_or_coface(pb, rb, [&](const Element_ref& y) {
            return !(x == ra && y == rb) && std::binary_search(kept.begin(), kept.end(), Key(x, y));
          });
        });
        if (dominated) {
          timelines_[k].open.push_back(std::nullopt);
          ++st_.dominated_pairs;
          continue;
        }
      }
      Phase_timer timer(st_.time_phases, &st_.seconds_exact_pairs);
      bool by_filter = false;
      timelines_[k] = timeline(k, by_filter);
      if (by_filter) timer.stop(&st_.seconds_filter_pairs);
      ++(by_filter ? st_.pairs_by_filter : st_.pairs_exact);
      const Timeline& t = timelines_[k];
      for (std::size_t i = 0; i < t.points.size(); ++i)
        if (t.open[i] != t.at[i] || t.at[i] != t.open[i + 1]) insert_sorted(breaks, t.points[i]);
      incidence_roots(k, breaks);
      if (t.points.empty() && t.open.front()) kept.insert(std::upper_bound(kept.begin(), kept.end(), Key(ra, rb)), Key(ra, rb));
    }
    Phase_timer timer(st_.time_phases, &st_.seconds_cells);
    // 2. The cells between consecutive breakpoints: the state at a rational sample (detect),
    // cross-checked against the pairs' statuses; the concave rule's polynomials (a face plane
    // containing an element) split a cell where they change sign.
    std::vector<Path_cell> done;
    struct Gap {
      Real_root lo, hi;
    };
    std::vector<Gap> todo;
    {
      std::vector<Real_root> ends{Real_root(Rational(0))};
      for (auto& r : breaks) ends.push_back(r);
      ends.push_back(Real_root(curve_.length));
      for (std::size_t k = 0; k + 1 < ends.size(); ++k) todo.push_back({ends[k], ends[k + 1]});
    }
    while (!todo.empty()) {
      Gap g = std::move(todo.back());
      todo.pop_back();
      const Rational smp = rational_between(g.lo, g.hi);
      std::vector<Polynomial> asked;
      const Path_state state = at_sample(smp, &asked);
      std::vector<Real_root> inside = roots_inside(asked, g.lo, g.hi);
      if (inside.empty()) {
        done.push_back(open_cell(g.lo, g.hi, state));
        continue;
      }
      std::vector<Real_root> ends{g.lo};
      for (auto& r : inside) {
        ends.push_back(r);
        insert_sorted(breaks, r);
      }
      ends.push_back(g.hi);
      for (std::size_t k = 0; k + 1 < ends.size(); ++k) todo.push_back({ends[k], ends[k + 1]});
    }
    // 3. Instants: both ends and every breakpoint.
    done.push_back(instant(Real_root(Rational(0)), at_rational(Rational(0))));
    done.push_back(instant(Real_root(curve_.length), at_rational(curve_.length)));
    st_.roots += breaks.size();
    std::sort(done.begin(), done.end(), [](Path_cell& x, Path_cell& y) { return before(x, y); });
    std::vector<Path_cell> points;
    for (auto& r : breaks) points.push_back(instant(r, at_breakpoint(r, done)));
    done.insert(done.end(), points.begin(), points.end());
    std::sort(done.begin(), done.end(), [](Path_cell& x, Path_cell& y) { return before(x, y); });
    st_.cells += done.size();
    return done;
  }

  /// The state at a rational σ, exactly (detect at the pose).
  Path_state at_rational(const Rational& s) {
    const Detect_result d = detect(A_, B_, curve_.at(s));
    return Path_state{d.status, d.cf};
  }

 private:
  // A pair's touching status along the segment: open cells between `points` and the
  // instants at them.
  struct Timeline {
    std::vector<Real_root> points;
    std::vector<std::optional<Pc_type>> open;  // points.size() + 1
    std::vector<std::optional<Pc_type>> at;    // points.size()
  };
  std::vector<Timeline> timelines_;
  std::vector<char> never_meet_;  // per pair: separated() on all of [0, S], or a vertex off the face's plane there
  // Per pair: its touch polynomial is the plane value of a corner of the element and every
  // other corner's is zero or a constant multiple of it (a vertex; an edge with its other end
  // in the plane all along, or parallel to the plane), so at each of its roots the whole
  // element lies in the plane. An edge whose first end gives the polynomial is decided on
  // first use (in_plane_at_roots()).
  std::vector<char> in_plane_at_roots_;  // 0, 1, or `undecided`: see in_plane_at_roots()
  static constexpr char undecided = 2;
  std::map<std::array<long, 4>, Polynomial> edge_plane_polys_;  // edge_plane_poly()'s
  std::vector<std::optional<std::array<Polynomial, 5>>> edge_params_;  // per pair: edge_param_polys()
  std::vector<int> corner_ids_;  // element_corners()' answers for separated() and apart_at(), reused
  std::vector<const P3<internal::Sigma_range>*> corner_scratch_;  // separated()'s corners, reused

  // A test run on the filter over σ ∈ range (the interval worlds at a new epoch), kept only
  // when every sign it asked was certain there. Deferred mode: an uncertain sign marks the
  // point instead of throwing (sigma.hpp), and the answer is dropped when marked — the same
  // run as in throwing mode.
  template <class F>
  auto on_filter(const Interval& range, double approx_at, F&& test) -> std::optional<decltype(test())> {
    CGAL::Protect_FPU_rounding<true> guard;
    ra_->next_epoch();
    rb_->next_epoch();
    internal::Sigma_range_point rp(range, approx_at, true);
    std::optional<decltype(test())> out;
    try {
      out = test();
    } catch (const CGAL::Uncertain_conversion_exception&) {
      return std::nullopt;
    } catch (const Internal_error&) {
      // A consequence of an uncertain sign answered 0 (e.g. no certainly nonzero normal
      // component): not an error of the run itself.
      if (rp.uncertain()) return std::nullopt;
      throw;
    }
    if (rp.uncertain()) return std::nullopt;
    ++st_.filtered_pair_tests;
    return out;
  }
  // The status of pair k on the whole interval `range` when the filter decides it.
  std::optional<std::optional<Pc_type>> filtered(std::size_t k, const Interval& range, double approx_at) {
    const auto& [e, f] = pairs_[k];
    return on_filter(range, approx_at, [&] {
      return internal::touch<internal::Sigma_range>(A_.polyhedron(), *ra_, e, B_.polyhedron(), *rb_, f);
    });
  }
  // The status of pair k at the current Sigma_point, exactly.
  std::optional<Pc_type> exact(std::size_t k) {
    const auto& [e, f] = pairs_[k];
    ++st_.exact_pair_tests;
    wa_->next_epoch();
    wb_->next_epoch();
    return internal::touch<Sigma>(A_.polyhedron(), *wa_, e, B_.polyhedron(), *wb_, f);
  }
  // Whether pair k's elements are certainly apart over σ ∈ s: A's element's box there misses
  // B's element's box. Then the pair does not touch anywhere on s (touching needs a common
  // point), whatever its signs — the cheap answer at the roots of an incidence whose elements
  // are far from each other there (two edges' lines coplanar far from both edges).
  bool apart(std::size_t k, const Interval& s) {
    CGAL::Protect_FPU_rounding<true> guard;
    const auto [i, j] = pair_boxes_[k];
    if (internal::overlap(boxes_->over(i, s), Access::element_tree(B_).box(j))) return false;
    ++st_.filtered_pair_tests;
    return true;
  }
  // For A's edge a0a1 and B's edge b0b1 (interval placement): |n|² with n = da × db, and
  // the numerators t = (w × db) · n, u = (w × da) · n (w = b0 − a0) of the parameters
  // t/|n|², u/|n|² where the lines meet when they are coplanar (edge_edge's).
  // The corners of element x of p (a face: its outer loop, whose hull holds the face), in ids.
  static void element_corners(const Polyhedron& p, const Elem& x, std::vector<int>& out) {
    out.clear();
    if (x.kind == Element_kind::vertex) out.push_back(x.index);
    else if (x.kind == Element_kind::edge) out.assign(p.edge(x.index).vertices.begin(), p.edge(x.index).vertices.end());
    else out = p.face(x.index).loops[0];
  }
  template <class T>
  struct Edge_lines {
    T nn, t, u;
  };
  // Over the interval worlds (T = Sigma_range) or the exact ones (T = Sigma).
  template <class T, class W>
  Edge_lines<T> edge_lines(const W& wa, const W& wb, int ea, int eb) const {
    const Polyhedron& pa = A_.polyhedron();
    const Polyhedron& pb = B_.polyhedron();
    const auto& a0 = wa.vertex(pa.edge(ea).vertices[0]);
    const auto& a1 = wa.vertex(pa.edge(ea).vertices[1]);
    const auto& b0 = wb.vertex(pb.edge(eb).vertices[0]);
    const auto& b1 = wb.vertex(pb.edge(eb).vertices[1]);
    const P3<T> da = a1 - a0, db = b1 - b0, w = b0 - a0;
    const P3<T> n = internal::cross(da, db);
    return {internal::dot(n, n), internal::dot(internal::cross(w, db), n), internal::dot(internal::cross(w, da), n)};
  }
  Edge_lines<internal::Sigma_range> edge_lines(int ea, int eb) const {
    return edge_lines<internal::Sigma_range>(*ra_, *rb_, ea, eb);
  }
  // Whether pair k's closed elements certainly do not meet for any σ in s: their boxes miss
  // each other there (apart), or some plane certainly separates them on all of s:
  //  * a face's plane, the other element's corners strictly on one side of it;
  //  * for a convex face, the plane through one of its edges perpendicular to the face,
  //    the other element's corners strictly outside (the face lies on the inner side);
  //  * for two edges whose lines are certainly not parallel: where the lines meet (when
  //    they are coplanar) is at the parameters t = ((w × db) · n) / |n|² on A's edge and
  //    u = ((w × da) · n) / |n|² on B's (n = da × db, w = b0 − a0); one of them certainly
  //    outside [0, 1] means the closed edges never meet;
  //  * for two edges, parallel or not: a plane containing one of them with both ends of the
  //    other strictly on one side (edge_plane_separates).
  // Interval arithmetic over s (placed points are world points times the segment's
  // positive denominator, normals positive multiples of world normals, so every sign below
  // is the sign of the world expression): an answer holds on all of s; false proves
  // nothing. Unlike the pair's test, it does not ask whether the elements are in contact —
  // only whether they can meet — so it also decides pairs whose incidence (a vertex on the
  // face's plane, coplanar edge lines) changes sign far from the elements.
  bool separated(std::size_t k, const Interval& s, double mid) {
    if (apart(k, s)) return true;
    const auto& [e, f] = pairs_[k];
    using K = Element_kind;
    if (e.kind == K::vertex && f.kind != K::face) return false;
    if (f.kind == K::vertex && e.kind != K::face) return false;
    CGAL::Protect_FPU_rounding<true> guard;
    internal::Sigma_range_point rp(s, mid, true);
    using R = internal::Sigma_range;
    auto neg = [](const R& x) {
      const auto t = internal::try_sign(x);
      return t && *t < 0;
    };
    auto pos = [](const R& x) {
      const auto t = internal::try_sign(x);
      return t && *t > 0;
    };
    const Polyhedron& pa = A_.polyhedron();
    const Polyhedron& pb = B_.polyhedron();
    bool out = false;
    try {
      if (e.kind == K::edge && f.kind == K::edge) {
        const auto [nn, t, u] = edge_lines(e.index, f.index);
        out = pos(nn) && (neg(t) || pos(R(t - nn)) || neg(u) || pos(R(u - nn)));
        if (!out) out = edge_plane_separates(*ra_, pa, e.index, *rb_, pb, f.index, pos) ||
                        edge_plane_separates(*rb_, pb, f.index, *ra_, pa, e.index, pos);
      } else {
        // The corners of an element (a face: its outer loop, whose hull holds the face).
        auto corners = [&](const Polyhedron& p, const Range_world& w, const Elem& x, std::vector<const P3<R>*>& c) {
          element_corners(p, x, corner_ids_);
          c.clear();
          for (int v : corner_ids_) c.push_back(&w.vertex(v));
        };
        // Face `face` of a body (polyhedron p, world w, convexity flags) against corners q.
        auto face_separates = [&](const Polyhedron& p, const Range_world& w, const std::vector<char>& convex, int face,
                                  const std::vector<const P3<R>*>& q) {
          const auto& loop = p.face(face).loops[0];
          const P3<R>& n = w.normal(face);
          const P3<R>& c = w.vertex(loop[0]);
          bool below = true, above = true;
          for (const auto* x : q) {
            const R h = internal::dot(n, *x - c);
            below = below && neg(h);
            above = above && pos(h);
            if (!below && !above) break;
          }
          if (below || above) return true;
          // Edge planes: a convex face, and at most 64 corner tests (a many-sided face against
          // a many-cornered element costs more than the timeline it would save).
          if (!convex[ix(face)] || loop.size() * q.size() > 64) return false;
          for (std::size_t i = 0; i < loop.size(); ++i) {
            const P3<R>& u = w.vertex(loop[i]);
            const P3<R>& v = w.vertex(loop[(i + 1) % loop.size()]);
            const P3<R> m = internal::cross(n, v - u);  // towards the face's inner side
            bool outside = true;
            for (const auto* x : q)
              if (!neg(internal::dot(m, *x - u))) {
                outside = false;
                break;
              }
            if (outside) return true;
          }
          return false;
        };
        std::vector<const P3<R>*>& q = corner_scratch_;
        if (f.kind == K::face) {
          corners(pa, *ra_, e, q);
          out = face_separates(pb, *rb_, Access::convex_faces(B_), f.index, q);
        }
        if (!out && e.kind == K::face) {
          corners(pb, *rb_, f, q);
          out = face_separates(pa, *ra_, Access::convex_faces(A_), e.index, q);
        }
      }
    } catch (const CGAL::Uncertain_conversion_exception&) {
      return false;  // a degree above Sigma_range's capacity: not proved
    }
    if (out) ++st_.filtered_pair_tests;
    return out;
  }
  // Whether a plane containing edge p0p1 (world w, polyhedron p) certainly has both ends of
  // edge q0q1 (world wo, polyhedron po) strictly on one side: the plane through p0 with
  // normal m = x|d|² − d(d·x), d = p1 − p0, x = q0 − p0 (the part of x perpendicular to d).
  // m·d = 0 identically, so the closed edge p0p1 lies in the plane whatever the signs; then
  // m·x > 0 and m·(q1 − p0) > 0 put the closed edge q0q1 in the open half-space beyond it:
  // the edges never meet. Unlike the parameters of where the lines meet, this also decides
  // parallel edges apart, where |d_a × d_b|² is exactly zero (a body's edges along the axis
  // of a tilt about an edge stay parallel to that edge and to the edges parallel to it).
  template <class Pos>
  bool edge_plane_separates(const Range_world& w, const Polyhedron& p, int edge, const Range_world& wo,
                            const Polyhedron& po, int other, const Pos& pos) const {
    using R = internal::Sigma_range;
    const auto& p0 = w.vertex(p.edge(edge).vertices[0]);
    const auto& p1 = w.vertex(p.edge(edge).vertices[1]);
    const auto& q0 = wo.vertex(po.edge(other).vertices[0]);
    const auto& q1 = wo.vertex(po.edge(other).vertices[1]);
    const P3<R> d = p1 - p0, x = q0 - p0;
    const R dd = internal::dot(d, d), dx = internal::dot(d, x);
    const P3<R> m{R(x.x * dd - d.x * dx), R(x.y * dd - d.y * dx), R(x.z * dd - d.z * dx)};
    return pos(R(internal::dot(m, x))) && pos(R(internal::dot(m, q1 - p0)));
  }
  // Whether pair k certainly does not touch anywhere on s because an element that must lie
  // in a face's plane to touch (v-f, e-f, f-f and the mirrored kinds: every corner of the
  // vertex, of the edge, of A's face's outer loop) has a corner certainly off that plane.
  bool off_plane(std::size_t k, const Interval& s, double mid) {
    const auto& [e, f] = pairs_[k];
    using K = Element_kind;
    if (e.kind != K::face && f.kind != K::face) return false;
    const bool b_face = f.kind == K::face;  // the plane is B's face's (f-f too)
    const Polyhedron& pf = b_face ? B_.polyhedron() : A_.polyhedron();
    const Range_world& wf = b_face ? *rb_ : *ra_;
    const Polyhedron& po = b_face ? A_.polyhedron() : B_.polyhedron();
    const Range_world& wo = b_face ? *ra_ : *rb_;
    const Elem& x = b_face ? e : f;
    const int face = b_face ? f.index : e.index;
    CGAL::Protect_FPU_rounding<true> guard;
    internal::Sigma_range_point rp(s, mid, true);
    try {
      const P3<internal::Sigma_range>& n = wf.normal(face);
      const P3<internal::Sigma_range>& c = wf.vertex(pf.face(face).loops[0][0]);
      auto off = [&](int v) {
        const auto t = internal::try_sign(internal::Sigma_range(internal::dot(n, wo.vertex(v) - c)));
        return t && *t != 0;
      };
      bool out = false;
      if (x.kind == K::vertex) out = off(x.index);
      else if (x.kind == K::edge) out = off(po.edge(x.index).vertices[0]) || off(po.edge(x.index).vertices[1]);
      else
        for (int v : po.face(x.index).loops[0])
          if ((out = off(v))) break;
      if (out) ++st_.filtered_pair_tests;
      return out;
    } catch (const CGAL::Uncertain_conversion_exception&) {
      return false;
    }
  }
  // Whether pair k does not touch at the point r (rational or algebraic) because its open
  // elements are apart there, proved from a few signs at r: each sign by the filter over r's
  // narrowed interval, and only when that cannot tell, exactly (sign_at) on the quantity's
  // polynomial, built once per segment. For the instants where the elements come together
  // with a corner exactly on a separating plane — the turns about a point of a face's
  // boundary that a kept vertex contact makes, where the corner at that point stays on the
  // face's edge line, or two edges that keep a common end: the filter never certifies a sign
  // that is exactly zero, and the full exact test at r costs tens of such signs.
  //  * A convex face of one body and the other element (a vertex, an edge, a face's outer
  //    loop): some edge of the face whose plane perpendicular to the face has every corner of
  //    the element outside or on it (m · (x − u) <= 0, m = n × (v − u) towards the face's
  //    inner side): the element lies in the closed outer half-space, the open face in the
  //    open inner one.
  //  * Two edges, not parallel at r (|n|² > 0, n = da × db): where their lines would meet
  //    lies outside or at an end of one of them (t <= 0, t >= |n|², or the same for u; see
  //    separated()): their open segments do not meet.
  // Like separated(), a statement about the world (placed points are world points times a
  // positive denominator); unlike it, not a proof that the closed elements stay apart.
  bool apart_at(std::size_t k, Real_root& r) {
    const auto& [e, f] = pairs_[k];
    using K = Element_kind;
    using R = internal::Sigma_range;
    const Interval s = enclosure(r, r);
    const double mid = r.to_double();
    bool signed_exactly = false;  // some sign below was taken exactly
    auto exact_sign = [&](const Polynomial& p) {
      signed_exactly = true;
      return r.is_rational() ? p.sign_at(r.rational()) : sign_at(p, r);
    };
    auto count = [&]() {
      ++(signed_exactly ? st_.separating_sign_tests : st_.filtered_pair_tests);
      return true;
    };
    if (e.kind == K::edge && f.kind == K::edge) {
      // The filter's signs of |n|², t, |n|² − t, u, |n|² − u over r's interval (nothing when
      // uncertain), then exact signs where needed.
      std::array<std::optional<int>, 5> sg;
      {
        CGAL::Protect_FPU_rounding<true> guard;
        internal::Sigma_range_point rp(s, mid, true);
        try {
          const auto [nn, t, u] = edge_lines(e.index, f.index);
          sg = {internal::try_sign(nn), internal::try_sign(t), internal::try_sign(R(nn - t)), internal::try_sign(u),
                internal::try_sign(R(nn - u))};
        } catch (const CGAL::Uncertain_conversion_exception&) {
          return false;
        }
      }
      // Some parameter certainly beyond (0, 1) by the filter and the lines not parallel: done.
      const bool beyond = std::any_of(sg.begin() + 1, sg.end(), [](const auto& x) { return x && *x <= 0; });
      if (!beyond && std::none_of(sg.begin() + 1, sg.end(), [](const auto& x) { return !x; })) return false;
      const std::array<Polynomial, 5>* ex = nullptr;
      auto exact_polys = [&]() -> const std::array<Polynomial, 5>& {
        if (!ex) ex = &edge_param_polys(k);
        return *ex;
      };
      if (!sg[0]) {
        if (exact_sign(exact_polys()[0]) <= 0) return false;
      } else if (*sg[0] <= 0) {
        return false;
      }
      if (beyond) return count();
      for (std::size_t i = 1; i < 5; ++i)
        if (!sg[i] && exact_sign(exact_polys()[i]) <= 0) return count();
      return false;
    }
    if (e.kind != K::face && f.kind != K::face) return false;
    // face `face` of body `a_face ? A : B` against the corners of the other element.
    auto face_apart = [&](bool a_face, int face, const Elem& x) {
      const Contact_body& body = a_face ? A_ : B_;
      if (!Access::convex_faces(body)[ix(face)]) return false;
      const Polyhedron& pf = a_face ? A_.polyhedron() : B_.polyhedron();
      const Polyhedron& po = a_face ? B_.polyhedron() : A_.polyhedron();
      const Range_world& wf = a_face ? *ra_ : *rb_;
      const Range_world& wo = a_face ? *rb_ : *ra_;
      std::vector<int>& corners = corner_ids_;
      element_corners(po, x, corners);
      const auto& loop = pf.face(face).loops[0];
      if (loop.size() * corners.size() > 64) return false;
      // Per edge of the face: the corners whose side the filter cannot tell (none certainly
      // inside, or the edge is no candidate).
      std::vector<std::pair<std::size_t, std::vector<int>>> candidates;
      {
        CGAL::Protect_FPU_rounding<true> guard;
        internal::Sigma_range_point rp(s, mid, true);
        try {
          const P3<R>& n = wf.normal(face);
          for (std::size_t i = 0; i < loop.size(); ++i) {
            const P3<R>& u = wf.vertex(loop[i]);
            const P3<R>& v = wf.vertex(loop[(i + 1) % loop.size()]);
            const P3<R> m = internal::cross(n, v - u);
            std::vector<int> unsure;
            bool inside = false;
            for (int c : corners) {
              const auto t = internal::try_sign(R(internal::dot(m, wo.vertex(c) - u)));
              if (!t) unsure.push_back(c);
              else if (*t > 0) {
                inside = true;
                break;
              }
            }
            if (inside) continue;
            if (unsure.empty()) return true;
            candidates.emplace_back(i, std::move(unsure));
          }
        } catch (const CGAL::Uncertain_conversion_exception&) {
          return false;
        }
      }
      for (const auto& [i, unsure] : candidates)
        if (std::all_of(unsure.begin(), unsure.end(),
                        [&](int c) { return exact_sign(edge_plane_poly(a_face, face, i, c)) <= 0; }))
          return true;
      return false;
    };
    if (f.kind == K::face && face_apart(false, f.index, e)) return count();
    if (e.kind == K::face && face_apart(true, e.index, f)) return count();
    return false;
  }
  // m · (x − u) for corner c of the other body against edge i of face `face` (of A when
  // a_face), m = n × (v − u) towards the face's inner side, as an exact polynomial in σ:
  // built once per segment.
  const Polynomial& edge_plane_poly(bool a_face, int face, std::size_t i, int c) {
    const std::array<long, 4> key{a_face ? 1L : 0L, face, static_cast<long>(i), c};
    const auto it = edge_plane_polys_.find(key);
    if (it != edge_plane_polys_.end()) return it->second;
    const Polyhedron& pf = a_face ? A_.polyhedron() : B_.polyhedron();
    const Sigma_world& wf = a_face ? *wa_ : *wb_;
    const Sigma_world& wo = a_face ? *wb_ : *wa_;
    const auto& loop = pf.face(face).loops[0];
    const P3<Sigma>& u = wf.vertex(loop[i]);
    const P3<Sigma>& v = wf.vertex(loop[(i + 1) % loop.size()]);
    const Sigma h = internal::dot(internal::cross(wf.normal(face), v - u), wo.vertex(c) - u);
    return edge_plane_polys_.emplace(key, h.polynomial()).first->second;
  }
  // For edge pair k: |n|², t, |n|² − t, u, |n|² − u (edge_lines) as exact polynomials.
  const std::array<Polynomial, 5>& edge_param_polys(std::size_t k) {
    auto& slot = edge_params_[k];
    if (slot) return *slot;
    const auto& [e, f] = pairs_[k];
    const auto [nn, t, u] = edge_lines<Sigma>(*wa_, *wb_, e.index, f.index);
    slot = std::array<Polynomial, 5>{nn.polynomial(), t.polynomial(), Sigma(nn - t).polynomial(), u.polynomial(),
                                     Sigma(nn - u).polynomial()};
    return *slot;
  }
  // The status of pair k at a root r of its touch polynomial when the element lies in the
  // face's plane there by construction (in_plane_at_roots_: r is a root of a corner's plane
  // value, and every other corner's is zero or a constant multiple of it): the pair test
  // without its plane condition — the vertex's place in the face's loops, or the open edge
  // against the open face — by the filter over r's narrowed interval, when every sign is
  // certain. The full filter cannot: it asks the plane value's sign, exactly zero at r.
  std::optional<std::optional<Pc_type>> in_face_at(std::size_t k, const Real_root& r) {
    const auto& [e, f] = pairs_[k];
    using K = Element_kind;
    const bool b_face = f.kind == K::face;
    const Elem& x = b_face ? e : f;
    const int face = b_face ? f.index : e.index;
    const Polyhedron& po = b_face ? A_.polyhedron() : B_.polyhedron();
    const Range_world& wf = b_face ? *rb_ : *ra_;
    const Range_world& wo = b_face ? *ra_ : *rb_;
    return on_filter(enclosure(r, r), r.to_double(), [&]() -> std::optional<Pc_type> {
      const Face_geom<internal::Sigma_range>& g = wf.face(face);
      bool touching = false;
      if (x.kind == K::vertex) {
        touching = internal::locate(g.loops, internal::project(wo.vertex(x.index), g.drop)) == internal::Where::inside;
      } else {
        const auto& ends = po.edge(x.index).vertices;
        touching = internal::open_segment_meets_open_region(g.loops, internal::project(wo.vertex(ends[0]), g.drop),
                                                            internal::project(wo.vertex(ends[1]), g.drop));
      }
      if (!touching) return std::nullopt;
      return x.kind == K::vertex ? (b_face ? Pc_type::v_f : Pc_type::f_v) : (b_face ? Pc_type::e_f : Pc_type::f_e);
    });
  }
  // in_plane_at_roots_[k], deciding an edge's entry on first use: its touch polynomial is the
  // first end's plane value, and the whole edge is in the plane at its roots when the second
  // end's plane value is zero or a constant multiple of it (the same primitive part up to
  // sign: an edge parallel to the plane, translating) — asked only for pairs with a root
  // inside.
  bool in_plane_at_roots(std::size_t k) {
    char& flag = in_plane_at_roots_[k];
    if (flag == undecided) {
      const auto& [e, f] = pairs_[k];
      const bool b_face = f.kind == Element_kind::face;
      const Elem& x = b_face ? e : f;
      const Polyhedron& pf = b_face ? B_.polyhedron() : A_.polyhedron();
      const Sigma_world& wf = b_face ? *wb_ : *wa_;
      const Sigma_world& wo = b_face ? *wa_ : *wb_;
      const int face = b_face ? f.index : e.index;
      const auto& ends = (b_face ? A_.polyhedron() : B_.polyhedron()).edge(x.index).vertices;
      const Polynomial q0 = plane_sigma(pf, wf, face, wo.vertex(ends[0])).polynomial().primitive_part();
      const Polynomial q1 = plane_sigma(pf, wf, face, wo.vertex(ends[1])).polynomial().primitive_part();
      // The second end in the plane all along, or together with the first.
      flag = (q1.is_zero() || q0 == q1 || q0 == -q1) ? 1 : 0;
    }
    return flag == 1;
  }
  // `root_of_touch`: r is a root of the pair's touch polynomial (in_face_at may apply).
  std::optional<Pc_type> status_at_point(std::size_t k, Real_root& r, bool root_of_touch = false) {
    narrow(r);
    if (separated(k, enclosure(r, r), r.to_double())) return std::nullopt;
    if (off_plane(k, enclosure(r, r), r.to_double())) return std::nullopt;
    if (apart_at(k, r)) return std::nullopt;
    if (root_of_touch && in_plane_at_roots(k))
      if (auto t = in_face_at(k, r)) return *t;
    if (auto t = filtered(k, enclosure(r, r), r.to_double())) return *t;
    if (r.is_rational()) {
      Sigma_point at(r.rational(), nullptr);
      return exact(k);
    }
    Sigma_point at(r, nullptr);
    return exact(k);
  }

  // One status on all of (0, S), no point.
  static Timeline constant(std::optional<Pc_type> status) {
    Timeline out;
    out.open.push_back(status);
    return out;
  }
  // `by_filter`: set when the filters decided the pair on all of [0, S] at once.
  Timeline timeline(std::size_t k, bool& by_filter) {
    // Most pairs are decided by the filter on the whole segment at once (apart, or the same
    // contact all along): tried first, before any rational or algebraic end is built.
    by_filter = true;
    if (auto t = filtered(k, whole_, whole_mid_)) return constant(*t);
    if (separated(k, whole_, whole_mid_)) {
      never_meet_[k] = 1;
      return constant(std::nullopt);
    }
    // A pair with a face whose other element has a corner certainly off the face's plane on
    // all of [0, S] never touches there (touching needs every corner in the plane). The
    // filter's own test cannot say so when another corner stays exactly in the plane (a
    // side face of a body that slides or turns on the face: its bottom edge lies in it).
    // A vertex off the plane never meets the closed face either: no incidence roots.
    if (off_plane(k, whole_, whole_mid_)) {
      if (pairs_[k].first.kind == Element_kind::vertex || pairs_[k].second.kind == Element_kind::vertex)
        never_meet_[k] = 1;
      return constant(std::nullopt);
    }
    by_filter = false;
    if (auto p = touch_polynomial(k)) {
      // The pair touches only where p vanishes: at most at its roots in (0, S).
      Timeline out;
      bool none_inside = p->degree() <= 0;
      if (!none_inside) {
        // Most of these polynomials vanish at σ = 0 (a contact the segment breaks there):
        // without that root, an enclosure over [0, S] often shows no other.
        CGAL::Protect_FPU_rounding<true> guard;
        const Interval v = p->range_off_zero(whole_);
        none_inside = v.inf() > 0 || v.sup() < 0;
      }
      if (!none_inside)
        for (const Real_root& r0 : cache_.roots(p->polynomial(), st_)) {
          Real_root r = r0;
          if (compare(r, Rational(0)) <= 0 || compare(r, curve_.length) >= 0) continue;
          if (auto t = status_at_point(k, r, true)) {
            out.points.push_back(std::move(r));
            out.at.push_back(t);
          }
        }
      out.open.assign(out.points.size() + 1, std::nullopt);
      return out;
    }
    // The elements stay incident: a PC kept all along, or elements in one plane that stay
    // apart — both proved piece by piece when the intervals can.
    if (auto t = kept(k)) return constant(*t);
    if (std::all_of(pieces_.begin(), pieces_.end(), [&](const auto& pc) { return separated(k, pc.first, pc.second); })) {
      never_meet_[k] = 1;
      return constant(std::nullopt);
    }
    // Horner over the whole segment overestimates; the pieces of [0, S] (Swept_boxes) each
    // decided by the filter with one status decide the pair on [0, S] (they cover it). A
    // piece the filter cannot decide (an exact zero, a change of status) ends the attempt.
    // Tried only when the pieces' boxes dropped some pair: otherwise the whole segment's
    // enclosures were tight enough, and the pieces would not decide more.
    if (pieces_help_) {
      std::optional<std::optional<Pc_type>> all;
      bool decided = true;
      // The end pieces first: a pair touching at an end (a contact the motion makes or
      // breaks there) fails on that end's piece, and is given up after one or two tries.
      const std::size_t K = pieces_.size();
      for (std::size_t i = 0; i < K; ++i) {
        const auto& [piece, mid] = pieces_[i == 0 ? 0 : i == 1 ? K - 1 : i - 1];
        auto t = filtered(k, piece, mid);
        if (!t || (all && *all != *t)) {
          decided = false;
          break;
        }
        all = t;
      }
      if (decided && all) return constant(*all);
    }
    struct Gap {
      Real_root lo, hi;
    };
    struct Piece {
      Real_root lo, hi;
      std::optional<Pc_type> status;
    };
    std::vector<Piece> pieces;
    std::vector<Real_root> points;
    std::vector<Gap> todo{{Real_root(Rational(0)), Real_root(curve_.length)}};
    bool whole = true;  // the first gap is the whole segment, already filtered above
    while (!todo.empty()) {
      Gap g = std::move(todo.back());
      todo.pop_back();
      const Rational smp = rational_between(g.lo, g.hi);
      if (!whole && separated(k, enclosure(g.lo, g.hi), smp.get_d())) {
        pieces.push_back({g.lo, g.hi, std::nullopt});
        continue;
      }
      if (auto t = whole ? std::nullopt : filtered(k, enclosure(g.lo, g.hi), smp.get_d())) {
        pieces.push_back({g.lo, g.hi, *t});
        continue;
      }
      whole = false;
      std::vector<Polynomial> asked;
      std::optional<Pc_type> t;
      {
        Sigma_point at(smp, &asked);
        t = exact(k);
      }
      std::vector<Real_root> inside = roots_inside(asked, g.lo, g.hi);
      if (inside.empty()) {
        pieces.push_back({g.lo, g.hi, t});
        continue;
      }
      std::vector<Real_root> ends{g.lo};
      for (auto& r : inside) {
        ends.push_back(r);
        insert_sorted(points, r);
      }
      ends.push_back(g.hi);
      for (std::size_t i = 0; i + 1 < ends.size(); ++i) {
        if (compare(ends[i], smp) < 0 && compare(ends[i + 1], smp) > 0) pieces.push_back({ends[i], ends[i + 1], t});
        else todo.push_back({ends[i], ends[i + 1]});
      }
    }
    std::sort(pieces.begin(), pieces.end(), [](Piece& x, Piece& y) { return compare(x.lo, y.lo) < 0; });
    Timeline out;
    out.points = points;
    for (auto& pc : pieces) out.open.push_back(pc.status);
    for (auto& r : out.points) out.at.push_back(status_at_point(k, r));
    if (out.open.size() != out.points.size() + 1) throw Internal_error("certify: a pair's cells do not tile the segment");
    return out;
  }

  // The status of pair k at r (a point of the segment, rational or algebraic), from its
  // timeline.
  std::optional<Pc_type> status_from_timeline(std::size_t k, Real_root& r) {
    Timeline& t = timelines_[k];
    std::size_t lo = 0, hi = t.points.size();
    while (lo < hi) {
      const std::size_t mid = (lo + hi) / 2;
      const int c = compare(t.points[mid], r);
      if (c == 0) return t.at[mid];
      if (c < 0) lo = mid + 1;
      else hi = mid;
    }
    return t.open[lo];
  }

  // A polynomial that vanishes wherever pair k touches and is not identically zero (then the
  // pair touches at most at its roots), or none when every such candidate is identically
  // zero (the elements stay incident: the pair's full timeline decides). Touching needs:
  // v-f, f-v, e-f, f-e, f-f — every corner of the lower-dimensional element (of A's face's
  // outer loop, for f-f) in the face's plane (vertex_face, edge_face, face_face); e-e — coplanar lines (edge_edge);
  // v-e, e-v — the vertex on the edge's line (a component of w × d); v-v — equal points.
  // When those vanish identically, the elements can still be kept from touching by where
  // they stay incident (proofs/path-certification.md, §2): a vertex that stays at a corner of
  // the face or at an end of the edge, or on the line of an edge of a convex face, is never
  // in the open face or edge (the constant 1: never touching); two edges on coplanar lines,
  // not parallel all along, with an end of one on the other's line all along, meet only at
  // that end — outside the open edge — wherever they are not parallel, so touching needs
  // the cross product of their directions to vanish (its first nonzero component).
  std::optional<Sigma> touch_polynomial(std::size_t k) {
    const auto& [e, f] = pairs_[k];
    using K = Element_kind;
    const Polyhedron& pa = A_.polyhedron();
    const Polyhedron& pb = B_.polyhedron();
    auto nonzero = [](Sigma p) -> std::optional<Sigma> {
      if (p.degree() < 0) return std::nullopt;
      return p;
    };
    auto zero = [](const P3<Sigma>& d) { return d.x.degree() < 0 && d.y.degree() < 0 && d.z.degree() < 0; };
    auto in_plane = [&](const Polyhedron& pf, const Sigma_world& wf, int face, const std::vector<char>& convex,
                        const Polyhedron& po, const Sigma_world& wo, const Elem& x) -> std::optional<Sigma> {
      auto first_nonzero = [&](const auto& corners) -> std::optional<Sigma> {
        for (int v : corners)
          if (auto p = nonzero(plane_sigma(pf, wf, face, wo.vertex(v)))) return p;
        return std::nullopt;
      };
      if (x.kind == K::vertex) {
        if (auto p = first_nonzero(std::array<int, 1>{x.index})) {
          in_plane_at_roots_[k] = 1;
          return p;
        }
        // In the face's plane all along: never inside the open face when it stays at one of
        // its corners, or on the line of one of its edges when the face is convex.
        const P3<Sigma>& v = wo.vertex(x.index);
        for (const auto& loop : pf.face(face).loops)
          for (std::size_t i = 0; i < loop.size(); ++i) {
            const P3<Sigma>& u = wf.vertex(loop[i]);
            const P3<Sigma> d = v - u;
            if (zero(d)) return Sigma(1);
            if (convex[ix(face)] && zero(internal::cross(d, wf.vertex(loop[(i + 1) % loop.size()]) - u))) return Sigma(1);
          }
        return std::nullopt;
      }
      if (x.kind == K::edge) {
        // The first end's plane value when nonzero (whether the other end's is a multiple of
        // it is asked at the first root inside, in_plane_at_roots()); else the second end's,
        // with the first end in the plane all along.
        const auto& ends = po.edge(x.index).vertices;
        if (auto p0 = nonzero(plane_sigma(pf, wf, face, wo.vertex(ends[0])))) {
          in_plane_at_roots_[k] = undecided;
          return p0;
        }
        auto p1 = nonzero(plane_sigma(pf, wf, face, wo.vertex(ends[1])));
        if (p1) in_plane_at_roots_[k] = 1;
        return p1;
      }
      return first_nonzero(po.face(x.index).loops[0]);
    };
    auto components = [&](const P3<Sigma>& d) -> std::optional<Sigma> {
      for (int i = 0; i < 3; ++i)
        if (auto p = nonzero(d[i])) return p;
      return std::nullopt;
    };
    // A vertex on an edge's line all along: never inside the open edge when it stays at an end.
    auto on_edge_line = [&](const P3<Sigma>& p, const P3<Sigma>& q0, const P3<Sigma>& q1) -> std::optional<Sigma> {
      if (auto c = components(internal::cross(p - q0, q1 - q0))) return c;
      if (zero(p - q0) || zero(p - q1)) return Sigma(1);
      return std::nullopt;
    };
    if (f.kind == K::face) return in_plane(pb, *wb_, f.index, Access::convex_faces(B_), pa, *wa_, e);
    if (e.kind == K::face) return in_plane(pa, *wa_, e.index, Access::convex_faces(A_), pb, *wb_, f);  // f-v, f-e
    if (e.kind == K::edge && f.kind == K::edge) {
      const auto& a0 = wa_->vertex(pa.edge(e.index).vertices[0]);
      const auto& a1 = wa_->vertex(pa.edge(e.index).vertices[1]);
      const auto& b0 = wb_->vertex(pb.edge(f.index).vertices[0]);
      const auto& b1 = wb_->vertex(pb.edge(f.index).vertices[1]);
      const P3<Sigma> da = a1 - a0, db = b1 - b0;
      const P3<Sigma> n = internal::cross(da, db);
      if (auto p = nonzero(internal::dot(n, b0 - a0))) return p;
      // Coplanar lines: parallel all along (n ≡ 0) meet only where collinear.
      if (zero(n)) return components(internal::cross(b0 - a0, da));
      // Not parallel all along: where n ≠ 0 they meet in one point, an end of one edge when
      // that end stays on the other's line.
      if (zero(internal::cross(a0 - b0, db)) || zero(internal::cross(a1 - b0, db)) ||
          zero(internal::cross(b0 - a0, da)) || zero(internal::cross(b1 - a0, da)))
        return components(n);
      return std::nullopt;
    }
    if (e.kind == K::vertex && f.kind == K::vertex) return components(wa_->vertex(e.index) - wb_->vertex(f.index));
    if (e.kind == K::vertex)  // v-e
      return on_edge_line(wa_->vertex(e.index), wb_->vertex(pb.edge(f.index).vertices[0]),
                          wb_->vertex(pb.edge(f.index).vertices[1]));
    return on_edge_line(wb_->vertex(f.index), wa_->vertex(pa.edge(e.index).vertices[0]),  // e-v
                        wa_->vertex(pa.edge(e.index).vertices[1]));
  }

  // Pair k, whose elements stay incident (touch_polynomial found no candidate that is not
  // identically zero), touching with one type on all of [0, S], when intervals prove the
  // strict inequalities of its test on every piece of [0, S] (the pieces cover it):
  //  * a vertex, an edge or a face in a convex face's plane (exactly, for all σ): some
  //    witness point of it — the vertex; a point of the open edge at a fixed parameter; A's
  //    face's interior point — strictly inside every edge of the convex face (then the open
  //    element meets the open face); for f-f, A's face in B's plane (every corner of its
  //    outer loop, exactly) and the normals opposite (or B's interior point inside A's
  //    convex face);
  //  * two edges on coplanar lines that are not parallel: both meeting parameters strictly
  //    inside (0, 1) (an e-e-cross);
  //  * a vertex on an edge's line: strictly between the ends (v-e, e-v); two equal points.
  // Otherwise none (the full timeline decides).
  std::optional<Pc_type> kept(std::size_t k) {
    const auto& [e, f] = pairs_[k];
    using K = Element_kind;
    using R = internal::Sigma_range;
    const Polyhedron& pa = A_.polyhedron();
    const Polyhedron& pb = B_.polyhedron();
    if (e.kind == K::vertex && f.kind == K::vertex) return Pc_type::v_v;  // equal points for all σ
    auto pos = [](const R& x) {
      const auto t = internal::try_sign(x);
      return t && *t > 0;
    };
    // x (times a positive integer m, with the face's placed points) strictly inside convex face.
    auto inside = [&](const Polyhedron& p, const Range_world& w, int face, const P3<R>& x, const R& m) {
      const auto& loop = p.face(face).loops[0];
      const P3<R>& n = w.normal(face);
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const P3<R>& u = w.vertex(loop[i]);
        const P3<R>& v = w.vertex(loop[(i + 1) % loop.size()]);
        if (!pos(internal::dot(internal::cross(n, v - u), x - internal::scale(m, u)))) return false;
      }
      return true;
    };
    // A point of edge (p0, p1) at parameter j/4: (4 − j) p0 + j p1 = 4 x.
    auto on_edge = [](const P3<R>& p0, const P3<R>& p1, int j) {
      return internal::scale(R(4 - j), p0) + internal::scale(R(j), p1);
    };
    auto edge_in_face = [&](const Polyhedron& pf, const Range_world& wf, int face, const P3<R>& p0,
                            const P3<R>& p1) {
      for (int j : {2, 1, 3})
        if (inside(pf, wf, face, on_edge(p0, p1, j), R(4))) return true;
      // Proposed by doubles (then proved by the intervals like the others): the point of
      // the edge nearest to the face's interior point, at a parameter j / 1024 in (0, 1).
      const P3<R>& c = wf.interior(face);
      double t = 0, dd = 0;
      for (int i = 0; i < 3; ++i) {
        const double d = internal::approx(p1[i]) - internal::approx(p0[i]);
        t += d * (internal::approx(c[i]) - internal::approx(p0[i]));
        dd += d * d;
      }
      if (!(dd > 0)) return false;
      const int j = std::clamp(static_cast<int>(std::lround(1024 * t / dd)), 1, 1023);
      const P3<R> x = internal::scale(R(1024 - j), p0) + internal::scale(R(j), p1);
      return inside(pf, wf, face, x, R(1024));
    };
    std::optional<Pc_type> type;
    // The piece-independent exact parts.
    if (e.kind == K::face || f.kind == K::face) {
      const bool a_face = f.kind != K::face;  // the face is A's (f-v, f-e)
      const int face = a_face ? e.index : f.index;
      if (!Access::convex_faces(a_face ? A_ : B_)[ix(face)] && !(e.kind == K::face && f.kind == K::face)) return std::nullopt;
      if (e.kind == K::face && f.kind == K::face) {
        if (!Access::convex_faces(B_)[ix(f.index)] && !Access::convex_faces(A_)[ix(e.index)]) return std::nullopt;
        type = Pc_type::f_f;
      } else {
        const Elem& x = a_face ? f : e;
        type = x.kind == K::vertex ? (a_face ? Pc_type::f_v : Pc_type::v_f) : (a_face ? Pc_type::f_e : Pc_type::e_f);
      }
    } else if (e.kind == K::edge && f.kind == K::edge) {
      type = Pc_type::e_e_cross;
    } else {
      type = e.kind == K::vertex ? Pc_type::v_e : Pc_type::e_v;
    }
    CGAL::Protect_FPU_rounding<true> guard;
    try {
      for (const auto& [piece, mid] : pieces_) {
        internal::Sigma_range_point rp(piece, mid, true);
        bool ok = false;
        if (e.kind == K::face && f.kind == K::face) {
          ok = pos(R(-internal::dot(ra_->normal(e.index), rb_->normal(f.index))));
          if (ok) {
            ok = (Access::convex_faces(B_)[ix(f.index)] && inside(pb, *rb_, f.index, ra_->interior(e.index), R(1))) ||
                 (Access::convex_faces(A_)[ix(e.index)] && inside(pa, *ra_, e.index, rb_->interior(f.index), R(1)));
          }
        } else if (f.kind == K::face || e.kind == K::face) {
          const bool a_face = f.kind != K::face;
          const Polyhedron& pf = a_face ? pa : pb;
          const Range_world& wf = a_face ? *ra_ : *rb_;
          const Polyhedron& po = a_face ? pb : pa;
          const Range_world& wo = a_face ? *rb_ : *ra_;
          const Elem& x = a_face ? f : e;
          const int face = a_face ? e.index : f.index;
          if (x.kind == K::vertex) ok = inside(pf, wf, face, wo.vertex(x.index), R(1));
          else ok = edge_in_face(pf, wf, face, wo.vertex(po.edge(x.index).vertices[0]), wo.vertex(po.edge(x.index).vertices[1]));
        } else if (e.kind == K::edge && f.kind == K::edge) {
          const auto [nn, t, u] = edge_lines(e.index, f.index);
          ok = pos(nn) && pos(t) && pos(R(nn - t)) && pos(u) && pos(R(nn - u));
        } else {
          const bool a_vertex = e.kind == K::vertex;
          const P3<R>& p = a_vertex ? ra_->vertex(e.index) : rb_->vertex(f.index);
          const Polyhedron& pe = a_vertex ? pb : pa;
          const Range_world& we = a_vertex ? *rb_ : *ra_;
          const int edge = a_vertex ? f.index : e.index;
          const P3<R>& q0 = we.vertex(pe.edge(edge).vertices[0]);
          const P3<R>& q1 = we.vertex(pe.edge(edge).vertices[1]);
          const P3<R> d = q1 - q0;
          const R t = internal::dot(p - q0, d);
          ok = pos(t) && pos(R(internal::dot(d, d) - t));
        }
        if (!ok || rp.uncertain()) return std::nullopt;
      }
    } catch (const CGAL::Uncertain_conversion_exception&) {
      return std::nullopt;
    }
    ++st_.filtered_pair_tests;
    return type;
  }

  // Roots of pair k's primary incidence polynomial (a vertex on a face plane, two edges
  // coplanar) in (0, S) at which the closed elements meet.
  void incidence_roots(std::size_t k, std::vector<Real_root>& breaks) {
    if (never_meet_[k]) return;  // separated on all of [0, S]: the closed elements never meet
    const auto& [e, f] = pairs_[k];
    using K = Element_kind;
    const Polyhedron& pa = A_.polyhedron();
    const Polyhedron& pb = B_.polyhedron();
    Polynomial p;
    {
      // Built from vertices and placed normals only: no sign is asked, no Sigma_point needed.
      if (e.kind == K::vertex && f.kind == K::face) {
        const P3<Sigma>& v = wa_->vertex(e.index);
        p = plane_value(pb, *wb_, f.index, v);
      } else if (e.kind == K::face && f.kind == K::vertex) {
        const P3<Sigma>& v = wb_->vertex(f.index);
        p = plane_value(pa, *wa_, e.index, v);
      } else if (e.kind == K::edge && f.kind == K::edge) {
        const auto& a0 = wa_->vertex(pa.edge(e.index).vertices[0]);
        const auto& a1 = wa_->vertex(pa.edge(e.index).vertices[1]);
        const auto& b0 = wb_->vertex(pb.edge(f.index).vertices[0]);
        const auto& b1 = wb_->vertex(pb.edge(f.index).vertices[1]);
        p = internal::dot(internal::cross(a1 - a0, b1 - b0), b0 - a0).polynomial();
      } else {
        return;
      }
    }
    if (p.degree() <= 0) return;
    for (const Real_root& r0 : cache_.roots(p, st_)) {
      Real_root r = r0;
      bool meet = false;
      if (separated(k, enclosure(r, r), r.to_double())) continue;
      if (r.is_rational()) {
        Sigma_point at(r.rational(), nullptr);
        meet = closed_meet(k);
      } else {
        Sigma_point at(r, nullptr);
        meet = closed_meet(k);
      }
      if (meet) insert_sorted(breaks, std::move(r));
    }
  }
  // n · (x − corner) with n the face's placed normal: the side of x, as a polynomial.
  static Sigma plane_sigma(const Polyhedron& p, const Sigma_world& w, int face, const P3<Sigma>& x) {
    const P3<Sigma>& c = w.vertex(p.face(face).loops[0][0]);
    return internal::dot(w.normal(face), x - c);
  }
  static Polynomial plane_value(const Polyhedron& p, const Sigma_world& w, int face, const P3<Sigma>& x) {
    return plane_sigma(p, w, face, x).polynomial();
  }
  // Whether the closed elements of pair k meet at the current Sigma_point (exact).
  bool closed_meet(std::size_t k) {
    const auto& [e, f] = pairs_[k];
    using K = Element_kind;
    const Polyhedron& pa = A_.polyhedron();
    const Polyhedron& pb = B_.polyhedron();
    wa_->next_epoch();
    wb_->next_epoch();
    if (e.kind == K::vertex && f.kind == K::face) return closed_vertex_face(wa_->vertex(e.index), wb_->face(f.index));
    if (e.kind == K::face && f.kind == K::vertex) return closed_vertex_face(wb_->vertex(f.index), wa_->face(e.index));
    const auto& a0 = wa_->vertex(pa.edge(e.index).vertices[0]);
    const auto& a1 = wa_->vertex(pa.edge(e.index).vertices[1]);
    const auto& b0 = wb_->vertex(pb.edge(f.index).vertices[0]);
    const auto& b1 = wb_->vertex(pb.edge(f.index).vertices[1]);
    return closed_edge_edge(a0, a1, b0, b1);
  }
  static bool closed_vertex_face(const P3<Sigma>& p, const Face_geom<Sigma>& g) {
    if (internal::sign_of(Sigma(internal::dot(g.n, p) - g.d)) != 0) return false;
    return internal::locate(g.loops, internal::project(p, g.drop)) != internal::Where::outside;
  }
  // Closed segments [a1, a2], [b1, b2] meet (they are known to be coplanar or not).
  static bool closed_edge_edge(const P3<Sigma>& a1, const P3<Sigma>& a2, const P3<Sigma>& b1, const P3<Sigma>& b2) {
    using internal::cross;
    using internal::dot;
    using internal::less;
    const P3<Sigma> da = a2 - a1, db = b2 - b1, w = b1 - a1;
    const P3<Sigma> n = cross(da, db);
    if (internal::sign_of(Sigma(dot(n, w))) != 0) return false;
    if (internal::is_zero(n)) {
      if (!internal::is_zero(cross(w, da))) return false;
      const Sigma L = dot(da, da), t1 = dot(w, da), t2 = dot(b2 - a1, da);
      const Sigma lo = less(t1, t2) ? t1 : t2, hi = less(t1, t2) ? t2 : t1;
      return internal::sign_of(hi) >= 0 && internal::sign_of(Sigma(L - lo)) >= 0;
    }
    const Sigma nn = dot(n, n), s = dot(cross(w, db), n), r = dot(cross(w, da), n);
    return internal::sign_of(s) >= 0 && internal::sign_of(Sigma(nn - s)) >= 0 && internal::sign_of(r) >= 0 &&
           internal::sign_of(Sigma(nn - r)) >= 0;
  }

  // The state at a cell's rational sample: detect, cross-checked against the pairs'
  // timelines through the rules (which record the concave rule's polynomials in `asked`).
  Path_state at_sample(const Rational& s, std::vector<Polynomial>* asked) {
    const Pose pose = curve_.at(s);
    const Detect_result d = detect(A_, B_, pose);
    Real_root r(s);
    std::vector<Principal_contact> touching;
    for (std::size_t k = 0; k < pairs_.size(); ++k)
      if (auto t = status_from_timeline(k, r)) touching.push_back({*t, pairs_[k].first.index, pairs_[k].second.index});
    std::sort(touching.begin(), touching.end());
    Sigma_point at(s, asked);
    wa_->next_epoch();
    wb_->next_epoch();
    const auto pcs = internal::principal_contacts<Sigma>(
        A_.polyhedron(), [&]() -> const Sigma_world& { return *wa_; }, B_.polyhedron(),
        [&]() -> const Sigma_world& { return *wb_; }, touching);
    if (d.status == Detect_status::contact && Contact_formation(pcs) != d.cf)
      throw Internal_error("certify: the pairs along the segment and detect disagree at pose " + to_string(pose));
    if (d.status == Detect_status::separated && !pcs.empty())
      throw Internal_error("certify: separated at pose " + to_string(pose) + " but element pairs touch");
    return Path_state{d.status, d.cf};
  }

  // An interval of doubles holding [lo, hi] (ends rational or algebraic).
  // The distinct roots, strictly between lo and hi, of the polynomials in `asked`, sorted.
  std::vector<Real_root> roots_inside(const std::vector<Polynomial>& asked, Real_root& lo, Real_root& hi) {
    std::vector<Real_root> inside;
    for (const auto& p : asked)
      for (const Real_root& r0 : cache_.roots(p, st_)) {
        Real_root r = r0;
        if (compare(r, lo) > 0 && compare(r, hi) < 0) insert_sorted(inside, std::move(r));
      }
    return inside;
  }

  static Interval enclosure(const Real_root& lo, const Real_root& hi) {
    const double l = CGAL::to_interval(lo.is_rational() ? lo.rational() : lo.lo()).first;
    const double h = CGAL::to_interval(hi.is_rational() ? hi.rational() : hi.hi()).second;
    return Interval(l, h);
  }
  static Interval point(const Rational& s) { return Interval(CGAL::to_interval(s)); }

  static Path_cell open_cell(Real_root lo, Real_root hi, Path_state s) {
    Path_cell c;
    c.instant = false;
    c.from = std::move(lo);
    c.to = std::move(hi);
    c.state = std::move(s);
    return c;
  }
  static Path_cell instant(Real_root at, Path_state s) {
    Path_cell c;
    c.instant = true;
    c.from = at;
    c.to = std::move(at);
    c.state = std::move(s);
    return c;
  }
  // Order of cells along σ: by lower end; an instant before the open cell starting at it.
  static bool before(Path_cell& x, Path_cell& y) {
    const int c = compare(x.from, y.from);
    if (c != 0) return c < 0;
    return x.instant && !y.instant;
  }
  static void insert_sorted(std::vector<Real_root>& v, Real_root r) {
    std::size_t lo = 0, hi = v.size();
    while (lo < hi) {
      const std::size_t mid = (lo + hi) / 2;
      const int c = compare(v[mid], r);
      if (c == 0) return;
      if (c < 0) lo = mid + 1;
      else hi = mid;
    }
    v.insert(v.begin() + static_cast<std::ptrdiff_t>(lo), std::move(r));
  }

  // The state at a breakpoint r: rational — detect; irrational — the rules with signs at r,
  // and the relation from a neighbouring open cell (penetration is open in σ: an instant
  // next to a cell that does not penetrate does not penetrate; between two penetrating cells
  // it is reported as penetrating, see certify.hpp).
  Path_state at_breakpoint(Real_root& r, std::vector<Path_cell>& cells) {
    if (r.is_rational()) return at_rational(r.rational());
    ++st_.algebraic_instants;
    bool neighbour_free = false;
    for (auto& c : cells)
      if (!c.instant && (compare(c.to, r) == 0 || compare(c.from, r) == 0) &&
          c.state.status != Detect_status::penetrating)
        neighbour_free = true;
    if (!neighbour_free) return Path_state{Detect_status::penetrating, {}};
    std::vector<Principal_contact> touching;
    for (std::size_t k = 0; k < pairs_.size(); ++k)
      if (auto t = status_from_timeline(k, r)) touching.push_back({*t, pairs_[k].first.index, pairs_[k].second.index});
    std::sort(touching.begin(), touching.end());
    Sigma_point at(r, nullptr);
    wa_->next_epoch();
    wb_->next_epoch();
    auto pcs = internal::principal_contacts<Sigma>(
        A_.polyhedron(), [&]() -> const Sigma_world& { return *wa_; }, B_.polyhedron(),
        [&]() -> const Sigma_world& { return *wb_; }, touching);
    if (pcs.empty()) return Path_state{Detect_status::separated, {}};
    return Path_state{Detect_status::contact, Contact_formation(std::move(pcs))};
  }

  const Contact_body& A_;
  const Contact_body& B_;
  const Segment_curve& curve_;
  Certify_stats& st_;
  Root_cache cache_;
  Sigma_frame frame_;
  std::optional<Sigma_world> wa_, wb_;
  std::optional<Range_world> ra_, rb_;
  std::optional<Swept_boxes> boxes_;
  std::vector<std::pair<std::size_t, int>> pair_boxes_;  // per pair: A's element (element_list order), B's tree item
  std::vector<std::pair<Elem, Elem>> pairs_;
  Interval whole_;          // [0, S] in doubles
  double whole_mid_ = 0.0;  // S / 2, rounded
  std::vector<std::pair<Interval, double>> pieces_;  // the pieces of Swept_boxes, with midpoints
  bool pieces_help_ = false;  // the pieces' boxes dropped a pair the whole segment's kept
};

Path_state claimed_state(const Contact_formation& cf) {
  return cf.empty() ? Path_state{Detect_status::separated, {}} : Path_state{Detect_status::contact, cf};
}

std::string sigma_text(const Real_root& r) { return r.to_string(); }

Path_violation make_violation(std::size_t segment, Violation_kind kind, const Path_cell& cell, const Real_root& where,
                              const Path_state& claimed, const Path_state& found) {
  Path_violation v;
  v.segment = segment;
  v.cell = cell;
  v.instant = cell.instant;
  v.where = where;
  v.claimed = claimed;
  v.found = found;
  if (kind != Violation_kind::discontinuity) {
    std::set_difference(found.cf.pcs().begin(), found.cf.pcs().end(), claimed.cf.pcs().begin(),
                        claimed.cf.pcs().end(), std::back_inserter(v.gained));
    std::set_difference(claimed.cf.pcs().begin(), claimed.cf.pcs().end(), found.cf.pcs().begin(),
                        found.cf.pcs().end(), std::back_inserter(v.lost));
  }
  if (kind == Violation_kind::new_contact || kind == Violation_kind::lost_contact) {
    if (found.status == Detect_status::penetrating) kind = Violation_kind::penetration;
    else kind = v.gained.empty() ? Violation_kind::lost_contact : Violation_kind::new_contact;
  }
  v.kind = kind;
  std::ostringstream m;
  m << "segment " << segment << ": " << to_string(kind);
  if (kind == Violation_kind::discontinuity) {
    m << " (the segment's curve does not start at the previous end pose)";
  } else {
    m << (cell.instant ? " at sigma = " : " just after sigma = ") << sigma_text(where) << ": claimed "
      << to_string(claimed) << ", found " << to_string(found);
    if (!v.gained.empty()) m << "; new " << to_string(Contact_formation(v.gained));
    if (!v.lost.empty()) m << "; lost " << to_string(Contact_formation(v.lost));
  }
  v.message = m.str();
  return v;
}

}  // namespace

std::string to_string(const Path_state& s) {
  if (s.status == Detect_status::contact) return to_string(s.cf);
  return to_string(s.status);
}

const char* to_string(Violation_kind k) {
  switch (k) {
    case Violation_kind::discontinuity: return "discontinuity";
    case Violation_kind::wrong_start_cf: return "wrong_start_cf";
    case Violation_kind::new_contact: return "new_contact";
    case Violation_kind::lost_contact: return "lost_contact";
    case Violation_kind::penetration: return "penetration";
    case Violation_kind::wrong_end_cf: return "wrong_end_cf";
  }
  return "?";
}

std::vector<Path_cell> segment_cells(const Contact_body& a, const Contact_body& b, const Segment_curve& curve,
                                     Certify_stats* stats) {
  Certify_stats local;
  Certify_stats& st = stats ? *stats : local;
  ++st.segments;
  Segment_analysis an(a, b, curve, st);
  return an.cells();
}

Certify_result certify(const Contact_body& a, const Contact_body& b, const Contact_path& path, Certify_stats* stats) {
  Certify_stats local;
  Certify_stats& st = stats ? *stats : local;
  ++st.calls;
  const auto t0 = std::chrono::steady_clock::now();
  struct Timer {
    Certify_stats& st;
    std::chrono::steady_clock::time_point t0;
    ~Timer() { st.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); }
  } timer{st, t0};
  Certify_result out;
  {
    const Detect_result d = detect(a, b, path.start);
    const Path_state found{d.status, d.cf}, claimed = claimed_state(path.start_cf);
    if (found != claimed) {
      Path_cell c;
      c.instant = true;
      c.state = found;
      Path_violation v = make_violation(0, Violation_kind::wrong_start_cf, c, Real_root(Rational(0)), claimed, found);
      v.kind = found.status == Detect_status::penetrating ? Violation_kind::penetration : Violation_kind::wrong_start_cf;
      v.message = "start pose: claimed " + to_string(claimed) + ", found " + to_string(found);
      out.violation = std::move(v);
      return out;
    }
  }
  Pose from = path.start;
  for (std::size_t k = 0; k < path.segments.size(); ++k) {
    const Path_segment& seg = path.segments[k];
    const Segment_curve curve = curve_from(from, seg);
    if (curve.at(curve.start_parameter()) != from) {
      Path_cell c;
      c.instant = true;
      c.from = c.to = Real_root(curve.start_parameter());
      out.violation = make_violation(k, Violation_kind::discontinuity, c, c.from, {}, {});
      return out;
    }
    auto cells = segment_cells(a, b, curve, &st);
    if (seg.reversed) std::reverse(cells.begin(), cells.end());
    const Path_state claimed = claimed_state(seg.cf), claimed_end = claimed_state(seg.final_cf());
    for (std::size_t i = 1; i < cells.size(); ++i) {  // cells[0] is the start instant
      Path_cell& c = cells[i];
      const bool last = i + 1 == cells.size();
      const Path_state& want = last ? claimed_end : claimed;
      if (c.state == want) continue;
      const Real_root where = c.instant ? c.from : (seg.reversed ? c.to : c.from);
      out.violation = make_violation(k, last ? Violation_kind::wrong_end_cf : Violation_kind::new_contact, c, where,
                                     want, c.state);
      if (last && out.violation->found.status == Detect_status::penetrating)
        out.violation->kind = Violation_kind::penetration;
      return out;
    }
    from = curve.at(curve.end_parameter());
  }
  out.certified = true;
  return out;
}

std::vector<Path_event> path_events(const Contact_body& a, const Contact_body& b, const Contact_path& path,
                                    Certify_stats* stats) {
  Certify_stats local;
  Certify_stats& st = stats ? *stats : local;
  std::vector<Path_event> out;
  auto add = [&](std::size_t seg, const Path_cell& c, bool reversed) {
    const Real_root& first = c.instant ? c.from : (reversed ? c.to : c.from);
    const Real_root& last = c.instant ? c.from : (reversed ? c.from : c.to);
    if (!out.empty() && out.back().state == c.state) {
      out.back().to_segment = seg;
      out.back().to = last;
      out.back().instant = false;
      return;
    }
    Path_event e;
    e.state = c.state;
    e.from_segment = e.to_segment = seg;
    e.from = first;
    e.to = last;
    e.instant = c.instant;
    out.push_back(std::move(e));
  };
  {
    const Detect_result d = detect(a, b, path.start);
    Path_cell c;
    c.instant = true;
    c.state = Path_state{d.status, d.cf};
    add(0, c, false);
  }
  Pose from = path.start;
  for (std::size_t k = 0; k < path.segments.size(); ++k) {
    const Segment_curve curve = curve_from(from, path.segments[k]);
    auto cells = segment_cells(a, b, curve, &st);
    if (curve.reversed) std::reverse(cells.begin(), cells.end());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i == 0 && k == 0 && curve.at(curve.start_parameter()) == from) continue;  // the start pose, added above
      add(k, cells[i], curve.reversed);
    }
    from = curve.at(curve.end_parameter());
  }
  return out;
}

}  // namespace cstate
