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
#include <iterator>
#include <map>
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

// Q(σ) = (La, σA) ⊗ q_base with a = A / La; R(σ) = M(Q)/|Q|², |Q|² = (La² + σ²|A|²)|q_base|²;
// t(σ) = N(σ)/(1 + σ²|a|²) = La² Nint(σ) / (Ln (La² + σ²|A|²)). With W = L_A Ln |Q|²:
//   A: s = L_B, Mi = Ln M(Q), Ti = L_A |q_base|² La² Nint, Mn = M(Q);
//   B: s = W,   Mi = I,       Ti = 0,                      Mn = I;     D = W L_B.
Sigma_frame frame_of(const Segment_curve& c, const internal::Body_integers& ia, const internal::Body_integers& ib) {
  const Quaternion& q = c.base;
  const Integer La = lcm_of_denominators(c.axis);
  const auto A = scaled_to_integer(c.axis, La);
  // Q = (La, σA)(w, v) = (La w − σ A·v, La v + σ (w A + A × v)).
  const Integer w = q.w();
  const std::array<Integer, 3> v{q.x(), q.y(), q.z()};
  const Integer Adotv = A[0] * v[0] + A[1] * v[1] + A[2] * v[2];
  const std::array<Integer, 3> Axv{A[1] * v[2] - A[2] * v[1], A[2] * v[0] - A[0] * v[2], A[0] * v[1] - A[1] * v[0]};
  const Sigma Qw = poly({La * w, -Adotv});
  std::array<Sigma, 3> Qv;
  for (std::size_t i = 0; i < 3; ++i) Qv[i] = poly({La * v[i], w * A[i] + Axv[i]});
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

  Integer Ln = 1;
  for (const auto& n : c.t)
    for (const auto& x : n) lcm_into(Ln, x);
  const Integer scaleT = ia.L * q.norm2() * La * La;
  Sigma_frame f;
  for (std::size_t r = 0; r < 3; ++r) {
    std::vector<Integer> nr;
    for (const auto& x : c.t[r]) nr.push_back(Integer(Rational(x * Ln)) * scaleT);
    f.a.Ti[r] = poly(std::move(nr));
    for (std::size_t k = 0; k < 3; ++k) {
      f.a.Mn[r][k] = M[r][k];
      f.a.Mi[r][k] = konst(Ln) * M[r][k];
      f.b.Mn[r][k] = f.b.Mi[r][k] = Sigma(r == k ? 1 : 0);
    }
    f.b.Ti[r] = Sigma(0);
  }
  const Sigma Wp = konst(ia.L * Ln) * Q2;
  f.a.s = konst(ib.L);
  f.b.s = Wp;
  f.D = Wp * konst(ib.L);
  return f;
}

// A body's elements in the segment frame: vertex and face-interior polynomials are kept for
// the whole segment; face geometry (which holds a projection axis chosen where it was built)
// is rebuilt at every evaluation point (epoch).
class Sigma_world {
 public:
  Sigma_world(const Polyhedron& p, const internal::Body_integers& bi, internal::Placement_t<Sigma> pl)
      : p_(&p), bi_(&bi), pl_(std::move(pl)), v_(bi.vertices.size()), interior_(bi.normals.size()),
        normal_(bi.normals.size()), f_(bi.normals.size()), f_epoch_(bi.normals.size(), 0) {}
  const P3<Sigma>& vertex(int i) const {
    auto& slot = v_[ix(i)];
    if (!slot) slot = internal::place_point<Sigma>(pl_, lift(bi_->vertices[ix(i)]));
    return *slot;
  }
  const Face_geom<Sigma>& face(int i) const {
    if (f_epoch_[ix(i)] != epoch_) {
      if (!interior_[ix(i)]) {
        interior_[ix(i)] = internal::place_point<Sigma>(pl_, lift(bi_->interiors[ix(i)]));
        normal_[ix(i)] = internal::place_normal<Sigma>(pl_, lift(bi_->normals[ix(i)]));
      }
      internal::fill_face_geom(f_[ix(i)], *p_, i, *this, *normal_[ix(i)], *interior_[ix(i)]);
      f_epoch_[ix(i)] = epoch_;
    }
    return f_[ix(i)];
  }
  /// A new evaluation point: face geometry is rebuilt on next use.
  void next_epoch() { ++epoch_; }

 private:
  static P3<Sigma> lift(const P3<Integer>& x) { return {konst(x.x), konst(x.y), konst(x.z)}; }
  const Polyhedron* p_;
  const internal::Body_integers* bi_;
  internal::Placement_t<Sigma> pl_;
  mutable std::vector<std::optional<P3<Sigma>>> v_;
  mutable std::vector<std::optional<P3<Sigma>>> interior_, normal_;
  mutable std::vector<Face_geom<Sigma>> f_;
  mutable std::vector<unsigned> f_epoch_;
  unsigned epoch_ = 1;
};

// ---- intervals over [0, S] --------------------------------------------------------------

Interval range(const Polynomial& p, const Interval& s) {
  Interval v(0);
  const auto& c = p.coefficients();
  for (auto it = c.rbegin(); it != c.rend(); ++it) v = v * s + Interval(CGAL::to_interval(*it));
  return v;
}

using Box = internal::Box3;

// Boxes of A's elements (vertices, edges, faces, the order of element_list) enclosing every
// position over σ in [0, S].
std::vector<Box> swept_boxes(const Polyhedron& pa, const Sigma_world& wa, const Sigma& D, const Rational& S) {
  CGAL::Protect_FPU_rounding<true> guard;
  const Interval s(0, CGAL::to_interval(S).second);
  const Interval d = range(D.polynomial(), s);
  if (!(d.inf() > 0)) throw Internal_error("certify: the segment's denominator is not positive on [0, S]");
  std::vector<Box> out;
  for (std::size_t v = 0; v < pa.vertices().size(); ++v) {
    const auto& q = wa.vertex(static_cast<int>(v));
    Box b;
    for (int k = 0; k < 3; ++k) {
      const Interval x = range(q[k].polynomial(), s) / d;
      b.lo[ix(k)] = x.inf();
      b.hi[ix(k)] = x.sup();
    }
    out.push_back(b);
  }
  for (const auto& e : pa.edges()) out.push_back(internal::join(out[ix(e.vertices[0])], out[ix(e.vertices[1])]));
  for (const auto& f : pa.faces()) {
    Box b = out[ix(f.loops[0][0])];
    for (int v : f.loops[0]) b = internal::join(b, out[ix(v)]);
    out.push_back(b);
  }
  return out;
}

// ---- polynomials and their roots ----------------------------------------------------------

// Distinct polynomials (primitive part, up to sign) with their roots in (0, S), computed once.
class Root_cache {
 public:
  explicit Root_cache(Rational S) : S_(std::move(S)) {}
  const std::vector<Real_root>& roots(const Polynomial& p, Certify_stats& st) {
    Polynomial key = p.primitive_part();
    auto it = cache_.find(key.coefficients());
    if (it != cache_.end()) return it->second;
    ++st.polynomials;
    std::vector<Real_root> r;
    if (has_root(key, Rational(0), S_)) r = real_roots(key, Rational(0), S_);
    if (!r.empty()) ++st.polynomials_with_roots;
    return cache_.emplace(key.coefficients(), std::move(r)).first->second;
  }

 private:
  Rational S_;
  std::map<std::vector<Integer>, std::vector<Real_root>> cache_;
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

class Segment_analysis {
 public:
  Segment_analysis(const Contact_body& a, const Contact_body& b, const Segment_curve& c, Certify_stats& st)
      : A_(a), B_(b), curve_(c), st_(st), cache_(c.length) {
    frame_ = frame_of(c, Access::integers(a), Access::integers(b));
    wa_.emplace(a.polyhedron(), Access::integers(a), frame_.a);
    wb_.emplace(b.polyhedron(), Access::integers(b), frame_.b);
    const auto boxes = swept_boxes(a.polyhedron(), *wa_, frame_.D, c.length);
    const auto ea = internal::element_list(a.polyhedron());
    const auto eb = internal::element_list(b.polyhedron());
    const auto& tree = Access::element_tree(b);
    for (std::size_t i = 0; i < ea.size(); ++i)
      tree.query(boxes[i], [&](int j) { pairs_.emplace_back(ea[i], eb[ix(j)]); });
    st_.candidate_pairs += pairs_.size();
  }

  std::vector<Path_cell> cells() {
    struct Gap {
      Real_root lo, hi;
    };
    std::vector<Path_cell> done;  // open cells and rational instants found along the way
    std::vector<Gap> todo{{Real_root(Rational(0)), Real_root(curve_.length)}};
    std::vector<Real_root> breaks;
    while (!todo.empty()) {
      Gap g = std::move(todo.back());
      todo.pop_back();
      const Rational s = rational_between(g.lo, g.hi);
      std::vector<Polynomial> asked;
      const Path_state state = at_rational(s, &asked);
      // The roots, inside the gap, of every polynomial the rules asked.
      std::vector<Real_root> inside;
      for (const auto& p : asked)
        for (const Real_root& r0 : cache_.roots(p, st_)) {
          Real_root r = r0;
          if (compare(r, g.lo) > 0 && compare(r, g.hi) < 0) insert_sorted(inside, std::move(r));
        }
      if (inside.empty()) {
        done.push_back(open_cell(g.lo, g.hi, state));
        continue;
      }
      // Split at the roots: the sub-gap holding the sample keeps its state (its recorded
      // polynomials have no root in it); the others are analysed again. A sample that is a
      // root is an instant whose state is the one just found.
      std::vector<Real_root> ends{g.lo};
      for (auto& r : inside) ends.push_back(r);
      ends.push_back(g.hi);
      for (std::size_t k = 1; k + 1 < ends.size(); ++k) insert_sorted(breaks, ends[k]);
      for (std::size_t k = 0; k + 1 < ends.size(); ++k) {
        Real_root lo = ends[k], hi = ends[k + 1];
        if (compare(lo, s) < 0 && compare(hi, s) > 0) done.push_back(open_cell(lo, hi, state));
        else todo.push_back({std::move(lo), std::move(hi)});
        if (k + 1 < ends.size() - 1 && compare(ends[k + 1], s) == 0) done.push_back(instant(ends[k + 1], state));
      }
    }
    // Instants: the ends of the segment and every breakpoint not yet decided.
    done.push_back(instant(Real_root(Rational(0)), at_rational(Rational(0), nullptr)));
    done.push_back(instant(Real_root(curve_.length), at_rational(curve_.length, nullptr)));
    st_.roots += breaks.size();
    std::sort(done.begin(), done.end(), [](Path_cell& x, Path_cell& y) { return before(x, y); });
    for (auto& r : breaks) {
      const bool have = std::any_of(done.begin(), done.end(), [&](Path_cell& c) { return c.instant && compare(c.from, r) == 0; });
      if (have) continue;
      Path_cell cell = instant(r, Path_state{});
      cell.state = at_breakpoint(r, done);
      done.push_back(std::move(cell));
      std::sort(done.begin(), done.end(), [](Path_cell& x, Path_cell& y) { return before(x, y); });
    }
    st_.cells += done.size();
    return done;
  }

  /// The state at a rational σ: detect at the exact pose, cross-checked by the rules over
  /// Sigma (which record the polynomials asked when `asked` is given).
  Path_state at_rational(const Rational& s, std::vector<Polynomial>* asked) {
    const Pose pose = curve_.at(s);
    const Detect_result d = detect(A_, B_, pose);
    Sigma_point at(s, asked);
    const auto pcs = rules();
    Path_state st{d.status, d.cf};
    if (d.status == Detect_status::contact && Contact_formation(pcs) != d.cf)
      throw Internal_error("certify: the rules along the segment and detect disagree at pose " + to_string(pose));
    if (d.status == Detect_status::separated && !pcs.empty())
      throw Internal_error("certify: separated at pose " + to_string(pose) + " but element pairs touch");
    return st;
  }

 private:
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

  // The touching pairs and PCs at the current Sigma_point.
  std::vector<Principal_contact> rules() {
    wa_->next_epoch();
    wb_->next_epoch();
    const Polyhedron& pa = A_.polyhedron();
    const Polyhedron& pb = B_.polyhedron();
    std::vector<Principal_contact> touching;
    for (const auto& [e, f] : pairs_)
      if (auto t = internal::touch<Sigma>(pa, *wa_, e, pb, *wb_, f)) touching.push_back({*t, e.index, f.index});
    std::sort(touching.begin(), touching.end());
    return internal::principal_contacts<Sigma>(
        pa, [&]() -> const Sigma_world& { return *wa_; }, pb, [&]() -> const Sigma_world& { return *wb_; }, touching);
  }

  // The state at a breakpoint r: rational — detect; irrational — the rules with signs at r,
  // and the relation from a neighbouring open cell (penetration is open in σ: an instant
  // next to a cell that does not penetrate does not penetrate; between two penetrating cells
  // it is reported as penetrating, see certify.hpp).
  Path_state at_breakpoint(Real_root& r, std::vector<Path_cell>& cells) {
    if (r.is_rational()) return at_rational(r.rational(), nullptr);
    ++st_.algebraic_instants;
    bool neighbour_free = false;
    for (auto& c : cells)
      if (!c.instant && (compare(c.to, r) == 0 || compare(c.from, r) == 0) &&
          c.state.status != Detect_status::penetrating)
        neighbour_free = true;
    if (!neighbour_free) return Path_state{Detect_status::penetrating, {}};
    Sigma_point at(r, nullptr);
    auto pcs = rules();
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
  std::vector<std::pair<Elem, Elem>> pairs_;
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
