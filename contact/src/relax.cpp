// Neighbouring relaxation and CF-compliant connection (relax.hpp; contact/README.md,
// "Relaxation"). Every path returned has been certified; doubles take no part.
#include "cstate/contact/relax.hpp"

#include "cstate/contact/constraints.hpp"
#include "cstate/contact/internal/coeffs.hpp"
#include "cstate/kernel/internal/integer_scaling.hpp"
#include "cstate/contact/internal/detect_internal.hpp"
#include "cstate/contact/internal/linear.hpp"
#include "cstate/contact/neighbours.hpp"
#include "cstate/contact/sampling.hpp"
#include "cstate/contact/validity.hpp"
#include "cstate/kernel/error.hpp"

#include <CGAL/FPU.h>
#include <CGAL/Gmpz.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <map>
#include <functional>
#include <mutex>
#include <optional>
#include <random>
#include <utility>

namespace cstate {
namespace {

using internal::Coeffs;

// ---- small exact helpers -------------------------------------------------------------------

Quaternion unit_step(const Vec3& a, const Rational& s) {
  return Quaternion::from_rationals(Rational(1), s * a.x, s * a.y, s * a.z);
}

// ---- frame covariance ------------------------------------------------------------------------
//
// The search proposes motions; exact certification decides them. For its answers not to
// depend on the frame the scene is given in, every proposal is covariant: moving the whole
// scene by a rigid motion g moves every proposed path by g, exactly. So the search uses only
// vectors whose length is geometric (edge vectors, face area vectors, differences of points,
// their cross products and orthogonal projections), scales them by a length that is a
// function of their exact squared length alone (`near_unit`), and orders candidates by
// element ids. It never uses primitive integer directions (their length depends on the
// coordinates), world axes, coordinate pivots (Gauss–Jordan's free coordinates) or sorted
// coordinates. Every LP it solves then has the same numbers in every frame.

// A dyadic rational within 2^-7 (relative) of sqrt(q), q > 0, that depends on q alone:
// floor(sqrt(q·4^k)) / 2^k with k chosen from q's bit lengths so that q·4^k ≈ 2^16.
Rational length_scale(const Rational& q) {
  const long e = static_cast<long>(mpz_sizeinbase(q.get_num_mpz_t(), 2)) -
                 static_cast<long>(mpz_sizeinbase(q.get_den_mpz_t(), 2));
  const long k = (16 - e) / 2;
  Integer n = q.get_num(), d = q.get_den();
  if (k >= 0) mpz_mul_2exp(n.get_mpz_t(), n.get_mpz_t(), static_cast<mp_bitcnt_t>(2 * k));
  else mpz_mul_2exp(d.get_mpz_t(), d.get_mpz_t(), static_cast<mp_bitcnt_t>(-2 * k));
  Integer m = n / d;
  mpz_sqrt(m.get_mpz_t(), m.get_mpz_t());
  Rational r(m);
  if (k >= 0) mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(k));
  else mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(-k));
  return r;
}

// v scaled to nearly unit length by a factor that depends on |v|² only (covariant).
Vec3 near_unit(const Vec3& v) {
  if (v.is_zero()) return v;
  return v / length_scale(dot(v, v));
}

// Near-unit outward normals of the faces, from their area vectors (Newell's sum over the
// outer loop, CCW about the outward normal), and near-unit edge vectors: unlike the primitive
// integer normals, their lengths do not depend on the frame. Computed when first asked for
// (a scene is made per relax start and per connect; bodies may have thousands of faces).
class Unit_vectors {
 public:
  explicit Unit_vectors(const Polyhedron& p) : p_(p), normals_(p.faces().size()), edges_(p.edges().size()) {}
  const Vec3& normal(int f) const {
    auto& n = normals_[static_cast<std::size_t>(f)];
    if (!n) {
      const Face& face = p_.face(f);
      const auto& loop = face.loops.front();
      const Vec3& o = p_.vertex(loop.front()).point;
      Vec3 area;
      for (std::size_t i = 1; i + 1 < loop.size(); ++i)
        area += cross(p_.vertex(loop[i]).point - o, p_.vertex(loop[i + 1]).point - o);
      if (sgn(dot(area, face.normal)) <= 0) throw Internal_error("relax: a face's outer loop is not CCW about its normal");
      n = near_unit(area);
    }
    return *n;
  }
  const Vec3& edge(int e) const {
    auto& d = edges_[static_cast<std::size_t>(e)];
    if (!d) d = near_unit(p_.edge_direction(e));
    return *d;
  }

 private:
  const Polyhedron& p_;
  mutable std::vector<std::optional<Vec3>> normals_, edges_;
};

bool contains_line(const std::vector<Vec3>& v, const Vec3& d) {
  return std::any_of(v.begin(), v.end(), [&](const Vec3& x) { return parallel(x, d); });
}
// Appends near_unit(d) unless d is zero or parallel to a direction already there.
void add_direction(std::vector<Vec3>& v, const Vec3& d) {
  if (!d.is_zero() && !contains_line(v, d)) v.push_back(near_unit(d));
}

// Whether element r of p lies in the closure of element of (r itself or a boundary element).
bool in_closure(const Polyhedron& p, const Element_ref& r, const Element_ref& of) {
  if (r == of) return true;
  const auto bd = p.boundary(of);
  return std::find(bd.begin(), bd.end(), r) != bd.end();
}

// ---- contacts that must break, with their first-order separation rates ----------------------

// A contact point p of the pose with a direction g from B towards A there: the contact
// breaks at first order when the velocity V of A's material point at p has g·V > 0.
struct Witness {
  Vec3 point;
  Vec3 normal;
};

struct Scene {
  const Contact_body& A;
  const Contact_body& B;
  const Polyhedron& pa;
  const Polyhedron& pb;
  std::vector<Vec3> interiors_a, interiors_b;  // face interior points, body frames
  Unit_vectors units_a, units_b;               // near-unit face normals and edges, body frames
  Scene(const Contact_body& a, const Contact_body& b)
      : A(a), B(b), pa(a.polyhedron()), pb(b.polyhedron()), interiors_a(internal::face_interior_points(pa)),
        interiors_b(internal::face_interior_points(pb)), units_a(pa), units_b(pb) {}
  const Vec3& normal_b(int f) const { return units_b.normal(f); }
  // (|R v| = |v| exactly, so R near_unit(v) = near_unit(R v).)
  Vec3 normal_a(int f, const Pose& pose) const { return pose.apply_to_vector(units_a.normal(f)); }
  // The translation sets of CFs at rotations (translations_at): a relaxation asks for the
  // same ones many times (every reconfiguration move keeps the rotation; every target from
  // one start shares the start CF's), and so do the relaxations from one start. Guarded, as
  // a Relax_start may be shared.
  using Translation_key = std::pair<Contact_formation, std::array<Integer, 4>>;
  mutable std::mutex translations_mutex;
  mutable std::map<Translation_key, std::optional<Translation_set>> translations;
  // Their PCs' rows (pc_translation_rows), kept too: the hypotheses of one start are made of
  // few PCs, asked at the same few rotations (the pose's and its reconfiguration turns').
  using Rows_key = std::pair<Principal_contact, std::array<Integer, 4>>;
  mutable std::map<Rows_key, Pc_translation_rows> pc_rows;
  // The touching pairs at one pose (the start of the relaxations), computed once.
  std::optional<Pose> cached_pose;
  std::vector<Principal_contact> cached_touching;
  std::vector<Principal_contact> touching(const Pose& pose) const {
    if (cached_pose && *cached_pose == pose) return cached_touching;
    return internal::touching_pairs(A, B, pose);
  }
};

// Sum of the outward normals of the faces incident to r (r itself when a face): a direction
// in the interior of the normal cone of a convex element.
// (Near-unit normals: covariant, see above.)
Vec3 normal_sum(const Polyhedron& p, const Unit_vectors& units, const Element_ref& r) {
  Vec3 s;
  for (int f : p.incident_faces(r)) s += units.normal(f);
  return s;
}

// The touching element pairs of the pose that no PC of `target` keeps (a pair is kept when
// its elements lie in the closures of one target PC's elements), as witnesses.
// The witness points of a touching pair of collinear edges (e-e-touch) that a relaxation
// into `target` breaks. The overlap of the two edges ends at a vertex of A's edge or of B's
// (or both). When a PC of the target is the contact at one end itself (its elements are the
// elements there: the vertex, or the edge the end lies inside — v-e, e-v, v-v), that end
// stays in contact, with rate zero along every motion that keeps the target, so a witness
// there would make every motion's LP fail (a cube edge lying along a table edge that tilts
// off it about one end); the witnesses are then the other end. Otherwise one point of the
// overlap's lines, A's edge source, as for the other degenerate pairs. Proposals only (the
// LP's rows; the motion is certified).
std::vector<Vec3> e_e_touch_witness_points(const Scene& s, const Pose& pose, const Principal_contact& pc,
                                           const Contact_formation& target) {
  const Edge& ea = s.pa.edge(pc.a);
  const Edge& eb = s.pb.edge(pc.b);
  const Vec3 pB = s.pb.edge_source(pc.b), uB = s.pb.edge_direction(pc.b);
  const Rational uu = dot(uB, uB);
  // Positions along B's edge (0 at its source, 1 at its target) of A's two vertices.
  std::array<Rational, 2> qa;
  for (std::size_t i = 0; i < 2; ++i) qa[i] = dot(pose.apply(s.pa.vertex(ea.vertices[i]).point) - pB, uB) / uu;
  const std::size_t lo_a = qa[0] <= qa[1] ? 0 : 1, hi_a = 1 - lo_a;
  const Element_ref ra = pc.a_ref(), rb = pc.b_ref();
  struct End {
    Rational q;
    Element_ref xa, xb;  // the elements of A and B at this end
    bool kept = false;
  };
  auto end_at = [&](const Rational& q) {
    End e{q, ra, rb};
    for (std::size_t i = 0; i < 2; ++i)
      if (qa[i] == q) e.xa = Element_ref{Element_kind::vertex, ea.vertices[i]};
    if (sgn(q) == 0) e.xb = Element_ref{Element_kind::vertex, eb.vertices[0]};
    if (q == 1) e.xb = Element_ref{Element_kind::vertex, eb.vertices[1]};
    e.kept = std::any_of(target.pcs().begin(), target.pcs().end(),
                         [&](const Principal_contact& k) { return k.a_ref() == e.xa && k.b_ref() == e.xb; });
    return e;
  };
  const std::array<End, 2> ends{end_at(std::max(Rational(0), qa[lo_a])), end_at(std::min(Rational(1), qa[hi_a]))};
  if (!ends[0].kept && !ends[1].kept) return {pose.apply(s.pa.edge_source(pc.a))};
  std::vector<Vec3> out;
  for (const End& e : ends)
    if (!e.kept) out.push_back(pB + e.q * uB);
  return out;
}

// `per_face`: every vertex of A that touches B gets one witness per face of B around its
// contact (the faces whose closures hold the B element it touches) that no PC of the target
// keeps it on — a PC keeps it on face F when its A element's closure holds the vertex and
// its B element lies in F's closure and holds the touched element in its own. So a vertex
// at a concave edge or corner of B separates from each wall it must leave (the sum of the
// normals of the degenerate pairs below lets it go into one wall while it leaves another),
// and a vertex that a target PC keeps on one wall only still leaves the other (a box edge
// along the corner's floor edge, kept on the floor, leaving the wall). The witnesses of
// families D and E and of family C's second pass.
std::vector<Witness> breaking_witnesses(const Scene& s, const Pose& pose, const Contact_formation& target,
                                        bool exact_only = false, bool per_face = false) {
  std::vector<Witness> out;
  const auto touching = s.touching(pose);
  for (const auto& pc : touching) {
    const Element_ref ra = pc.a_ref(), rb = pc.b_ref();
    if (per_face && ra.kind == Element_kind::vertex) {
      const Vec3 p = pose.apply(s.pa.vertex(ra.index).point);
      for (int f : s.pb.incident_faces(rb)) {
        const Element_ref F{Element_kind::face, f};
        const bool on_f = std::any_of(target.pcs().begin(), target.pcs().end(), [&](const Principal_contact& k) {
          return in_closure(s.pa, ra, k.a_ref()) && in_closure(s.pb, k.b_ref(), F) && in_closure(s.pb, rb, k.b_ref());
        });
        if (!on_f) out.push_back({p, s.normal_b(f)});
      }
      continue;
    }
    const bool kept = std::any_of(target.pcs().begin(), target.pcs().end(), [&](const Principal_contact& k) {
      return in_closure(s.pa, ra, k.a_ref()) && in_closure(s.pb, rb, k.b_ref());
    });
    if (kept) continue;
    switch (pc.type) {
      case Pc_type::v_f:
        out.push_back({pose.apply(s.pa.vertex(pc.a).point), s.normal_b(pc.b)});
        break;
      case Pc_type::f_v:
        out.push_back({s.pb.vertex(pc.b).point, -s.normal_a(pc.a, pose)});
        break;
      case Pc_type::e_e_cross: {
        // The crossing point c = pB + s uB on A's line; g = ±(R uA × uB) towards A's side.
        const Vec3 pA = pose.apply(s.pa.edge_source(pc.a)), uA = pose.apply_to_vector(s.pa.edge_direction(pc.a));
        const Vec3 pB = s.pb.edge_source(pc.b), uB = s.pb.edge_direction(pc.b);
        Vec3 g = cross(uA, uB);
        const Rational gg = dot(g, g);
        // Solve pA + r uA = pB + q uB: q = ((pA − pB) × uA)·g / ((uB × uA)·g).
        const Rational q = dot(cross(pA - pB, uA), g) / dot(cross(uB, uA), g);
        const Vec3 c = pB + q * uB;
        const Edge& e = s.pa.edge(pc.a);
        const Vec3 m = pose.apply(s.interiors_a[static_cast<std::size_t>(e.face_left)]) +
                       pose.apply(s.interiors_a[static_cast<std::size_t>(e.face_right)]);
        const int side = sgn(dot(g, m - Rational(2) * c));
        if (side == 0 || sgn(gg) == 0) break;
        out.push_back({c, near_unit(side > 0 ? g : -g)});
        break;
      }
      case Pc_type::e_f: case Pc_type::f_e: case Pc_type::f_f:
        break;  // their extreme points are touching pairs of their own (v-f, f-v, e-e, ...)
      case Pc_type::v_e: case Pc_type::v_v: case Pc_type::e_v: case Pc_type::e_e_touch: {
        if (exact_only) break;  // their directions are a heuristic, not a first-order condition
        // Degenerate: leave B's convex element along the interior of its normal cone (and
        // away from A's).
        const Vec3 g = near_unit(normal_sum(s.pb, s.units_b, rb) - pose.apply_to_vector(normal_sum(s.pa, s.units_a, ra)));
        if (g.is_zero()) break;
        if (pc.type != Pc_type::e_e_touch) {
          out.push_back({ra.kind == Element_kind::vertex ? pose.apply(s.pa.vertex(ra.index).point) : s.pb.vertex(rb.index).point, g});
          break;
        }
        for (const Vec3& p : e_e_touch_witness_points(s, pose, pc, target)) out.push_back({p, g});
        break;
      }
    }
  }
  return out;
}

// ---- the exact LP: maximize the smallest separation rate --------------------------------------

using Program = CGAL::Quadratic_program<CGAL::Gmpz>;
using Solution = CGAL::Quadratic_program_solution<CGAL::Gmpzf>;

CGAL::Gmpz gz(const Integer& z) { return CGAL::Gmpz(z.get_mpz_t()); }
Rational to_rational(const CGAL::Gmpzf& f) {
  Rational r{Integer(f.man())};
  if (f.exp() >= 0) mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(f.exp()));
  else mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(-f.exp()));
  return r;
}
Rational to_rational(const CGAL::Quotient<CGAL::Gmpzf>& q) { return to_rational(q.numerator()) / to_rational(q.denominator()); }

// max δ s.t. r_i·x ≥ δ, |x_j| ≤ 1, δ ≤ 1, for the rows r_i rounded at one common scale:
// every entry to the nearest multiple of 2^-e, e chosen from the largest |entry| so that it
// becomes about 2^24. Returns (x, δ) at an optimum of that LP (exact) when its optimum is
// positive; otherwise a δ ≤ 0 (then x is not an optimum: the callers drop the candidate). A
// proposal only (the motion it picks is certified afterwards): the exact rows have long
// numerators and denominators (near-unit vectors), on which CGAL's exact solver is slow, and
// rounding them is a function of their exact values alone, so the proposal stays covariant.
// Most of these LPs have optimum ≤ 0, and nearly all of those show it in two rows, decided
// before any solver runs: a rounded row that is zero (r·x = 0 ≥ δ for every x), or two rows
// r_i = −λ r_k with λ > 0 (δ ≤ min(r_k·x, −λ r_k·x) ≤ 0) — found by sorting the rows'
// primitive parts (the integer row divided by the gcd of its entries).
std::pair<std::vector<Rational>, Rational> max_min_rate(const std::vector<std::vector<Rational>>& rows, std::size_t n) {
  // Variables x_0..x_{n-1}, δ = x_n. Constraint i: round(2^e r_i)·x − 2^e δ ≥ 0.
  Program lp(CGAL::LARGER, true, -1, true, 1);
  const int d = static_cast<int>(n);
  lp.set_l(d, false);
  lp.set_u(d, true, 1);
  long top = LONG_MIN;  // ≈ log2 of the largest |entry| (bit lengths: a function of the value)
  for (const auto& r : rows)
    for (const auto& x : r)
      if (sgn(x) != 0)
        top = std::max(top, static_cast<long>(mpz_sizeinbase(x.get_num_mpz_t(), 2)) -
                                static_cast<long>(mpz_sizeinbase(x.get_den_mpz_t(), 2)));
  if (top == LONG_MIN) top = 0;
  const long e = 24 - top;
  auto scaled = [e](const Rational& x) {  // round(x · 2^e), halves up
    Rational y = x;
    if (e >= 0) mpq_mul_2exp(y.get_mpq_t(), y.get_mpq_t(), static_cast<mp_bitcnt_t>(e));
    else mpq_div_2exp(y.get_mpq_t(), y.get_mpq_t(), static_cast<mp_bitcnt_t>(-e));
    y += Rational(1, 2);
    Integer z;
    mpz_fdiv_q(z.get_mpz_t(), y.get_num_mpz_t(), y.get_den_mpz_t());
    return z;
  };
  std::vector<std::vector<Integer>> R(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < n; ++j) R[i].push_back(scaled(rows[i][j]));
  {
    std::vector<std::vector<Integer>> prim;
    for (const auto& r : R) {
      Integer g = 0;
      for (const auto& v : r) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), v.get_mpz_t());
      if (sgn(g) == 0) return {std::vector<Rational>(n), Rational(0)};  // a zero row
      std::vector<Integer> p;
      for (const auto& v : r) p.push_back(v / g);
      prim.push_back(std::move(p));
    }
    std::sort(prim.begin(), prim.end());
    for (const auto& p : prim) {
      std::vector<Integer> m;
      for (const auto& v : p) m.push_back(-v);
      if (std::binary_search(prim.begin(), prim.end(), m)) return {std::vector<Rational>(n), Rational(0)};
    }
  }
  const Integer unit = scaled(Rational(1));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t j = 0; j < n; ++j) lp.set_a(static_cast<int>(j), static_cast<int>(i), gz(R[i][j]));
    lp.set_a(d, static_cast<int>(i), gz(Integer(-unit)));
    lp.set_b(static_cast<int>(i), CGAL::Gmpz(0));
  }
  lp.set_c(d, CGAL::Gmpz(-1));
  const Solution sol = CGAL::solve_linear_program(lp, CGAL::Gmpzf());
  if (!sol.is_optimal()) throw Internal_error("relax: the rate LP is not optimal (it is bounded and feasible)");
  std::vector<Rational> x;
  for (auto it = sol.variable_values_begin(); it != sol.variable_values_end(); ++it) x.push_back(to_rational(*it));
  const Rational delta = x.at(n);
  x.resize(n);
  return {x, delta};
}

// The edges of element r: an edge itself, a face's bounding edges, a vertex's edges.
std::vector<int> edges_of(const Polyhedron& p, const Element_ref& r) {
  switch (r.kind) {
    case Element_kind::vertex: return p.vertex(r.index).edges;
    case Element_kind::edge: return {r.index};
    case Element_kind::face: return p.face(r.index).edges;
  }
  return {};
}

// Covariant vectors for bases (world frame = B's frame, near-unit), in PC order: for each PC
// of the CFs, the normals of the faces incident to B's element, then B's element's edges.
// They span the space for any element (a vertex's edges do; an edge and its faces' normals
// do; a face's normal and edges do), and they do not depend on A's pose. Parallel ones are
// not removed (covariant_basis skips dependent vectors anyway).
std::vector<Vec3> basis_vectors(const Scene& s, std::initializer_list<const Contact_formation*> cfs) {
  std::vector<Vec3> out;
  for (const Contact_formation* cf : cfs)
    for (const auto& pc : cf->pcs()) {
      for (int f : s.pb.incident_faces(pc.b_ref())) out.push_back(s.normal_b(f));
      for (int e : edges_of(s.pb, pc.b_ref())) out.push_back(s.units_b.edge(e));
    }
  return out;
}

// The component of d in the span of `dirs` (exact orthogonal projection).
Vec3 project(const Vec3& d, const std::vector<Vec3>& dirs) {
  if (dirs.empty()) return Vec3();
  const std::size_t m = dirs.size();
  // Solve G c = b with G = DᵀD, b = Dᵀ d (Gauss–Jordan over Q; G is positive definite).
  std::vector<std::vector<Rational>> G(m, std::vector<Rational>(m + 1));
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = 0; j < m; ++j) G[i][j] = dot(dirs[i], dirs[j]);
    G[i][m] = dot(dirs[i], d);
  }
  for (std::size_t c = 0; c < m; ++c) {
    std::size_t piv = c;
    while (sgn(G[piv][c]) == 0) ++piv;
    std::swap(G[piv], G[c]);
    for (std::size_t r = 0; r < m; ++r) {
      if (r == c || sgn(G[r][c]) == 0) continue;
      const Rational f = G[r][c] / G[c][c];
      for (std::size_t k = c; k <= m; ++k) G[r][k] -= f * G[c][k];
    }
  }
  Vec3 out;
  for (std::size_t i = 0; i < m; ++i) out += (G[i][m] / G[i][i]) * dirs[i];
  return out;
}



// Some x with a_i·x = b_i for all i (exact), or none when inconsistent.
std::optional<Vec3> solve_any(const std::vector<std::pair<Vec3, Rational>>& eqs) {
  std::vector<std::array<Rational, 4>> m;
  for (const auto& [a, b] : eqs) m.push_back({a.x, a.y, a.z, b});
  const std::vector<int> pivots = internal::reduce_rows(m, 3);
  for (std::size_t i = pivots.size(); i < m.size(); ++i)
    if (sgn(m[i][3]) != 0) return std::nullopt;
  Vec3 x;  // the free coordinates 0
  for (std::size_t i = 0; i < pivots.size(); ++i) x[pivots[i]] = m[i][3];
  return x;
}

// The keeping axes K of cf (keeping_axes: primitive, sorted by coordinates) as covariant
// vectors, in PC order: the near-unit face normals and edges of each PC's elements (B's
// normals, A's normals, B's edge, A's edge) parallel to one. Every keeping axis is one of
// these (keeping_axes takes them from the PCs' elements), so the last loop adds nothing (a
// safeguard).
std::vector<Vec3> covariant_axes(const Scene& s, const Pose& pose, const Contact_formation& cf, const Keeping_axes& K) {
  std::vector<Vec3> out;
  auto offer = [&](const Vec3& v) {
    if (out.size() < K.directions.size() && contains_line(K.directions, v) && !contains_line(out, v)) out.push_back(v);
  };
  for (const auto& pc : cf.pcs()) {
    for (int f : s.pb.incident_faces(pc.b_ref())) offer(s.normal_b(f));
    for (int f : s.pa.incident_faces(pc.a_ref())) offer(s.normal_a(f, pose));
    if (pc.b_ref().kind == Element_kind::edge) offer(s.units_b.edge(pc.b));
    if (pc.a_ref().kind == Element_kind::edge) offer(pose.apply_to_vector(s.units_a.edge(pc.a)));
  }
  for (const Vec3& k : K.directions) add_direction(out, k);
  return out;
}

// A covariant basis of span(dirs): the projections onto it of the covariant vectors `cands`,
// in order, each kept when independent of those before, near-unit. (dirs itself, a basis
// from Gauss–Jordan over the world's coordinates, depends on the frame.) When cands do not
// span the space (not expected: basis_vectors do), dirs is returned as it is.
// Whether p (nonzero) is independent of the vectors of `basis` (at most two, independent).
bool extends(const std::vector<Vec3>& basis, const Vec3& p) {
  return basis.empty() || (basis.size() == 1 ? !parallel(basis[0], p) : sgn(dot(cross(basis[0], basis[1]), p)) != 0);
}

std::vector<Vec3> covariant_basis(const std::vector<Vec3>& dirs, const std::vector<Vec3>& cands) {
  std::vector<Vec3> out;
  for (const Vec3& c : cands) {
    if (out.size() == dirs.size()) break;
    const Vec3 p = dirs.size() == 3 ? c : project(c, dirs);
    if (!p.is_zero() && extends(out, p)) out.push_back(near_unit(p));
  }
  return out.size() == dirs.size() ? out : dirs;
}

// The point x of the affine set (point + span(directions)) with F0ᵀ(x − t0) = 0, F0 a basis
// of a space of the same dimension that is not orthogonal to the set's: a choice that does
// not depend on which point and basis of the set Gauss–Jordan returned. None when the
// dimensions differ or F0 is degenerate against the set.
std::optional<Vec3> point_across(const Translation_set& set, const std::vector<Vec3>& F0, const Vec3& t0) {
  const std::size_t m = set.directions.size();
  if (m != F0.size()) return std::nullopt;
  if (m == 0) return set.point;
  // (F0ᵀ F) c = F0ᵀ (t0 − point); the coefficients in columns 0..m−1, the right side in 3.
  std::vector<std::array<Rational, 4>> M(m);
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = 0; j < m; ++j) M[i][j] = dot(F0[i], set.directions[j]);
    M[i][3] = dot(F0[i], t0 - set.point);
  }
  const std::vector<int> piv = internal::reduce_rows(M, static_cast<int>(m));
  if (piv.size() != m) return std::nullopt;
  Vec3 x = set.point;
  for (std::size_t i = 0; i < m; ++i) x += M[i][3] * set.directions[static_cast<std::size_t>(piv[i])];
  return x;
}

// ---- candidate transition segments ---------------------------------------------------------

// Family A: rotation about direction k (through A's origin) with the translation solved
// from target's equalities at every σ, plus a free velocity w in their null space.
// t_p(σ) is the solution of the equalities with free·(t_p − t0) = 0 (point_across, for
// a covariant basis `free` of their null space at σ = 0): N_p(σ) = (1 + σ²|k|²) t_p(σ) is
// quadratic when the equalities' coefficients do not change under the rotation; it is
// interpolated at σ = 0, 1, 2 and checked at σ = 3.
struct Solved_family {
  std::array<Coeffs, 3> Np;     // coefficients per coordinate: quadratic (axis k); degree 4 for family D
  std::vector<Vec3> free;       // covariant null-space basis of the equalities (at σ = 0)
  // The translation's rate at σ = 0 (the σ coefficients of the numerators).
  Vec3 rate() const {
    return Vec3(Np[0].size() > 1 ? Np[0][1] : 0, Np[1].size() > 1 ? Np[1][1] : 0, Np[2].size() > 1 ? Np[2][1] : 0);
  }
};

// The first-order translation rate τ that keeps the equalities of Jacobian J (rows (j_ω, j_v))
// under the angular velocity ω about A's origin t0: j_ω·ω + j_v·(τ − ω × t0) = 0, taken
// across the freedom (free·τ = 0: unique, covariant). None when no τ keeps them.
std::optional<Vec3> keeping_rate(const std::vector<std::array<Vec3, 2>>& J, const Vec3& omega, const Vec3& t0,
                                 const std::vector<Vec3>& free) {
  std::vector<std::pair<Vec3, Rational>> eqs;
  for (const auto& [jw, jv] : J) eqs.emplace_back(jv, -dot(jw, omega) + dot(jv, cross(omega, t0)));
  for (const auto& fd : free) eqs.emplace_back(fd, Rational(0));
  return solve_any(eqs);
}

std::optional<Translation_set> translations_at(const Scene& s, const Contact_formation& cf, const Quaternion& q) {
  if (cf.empty()) return Translation_set{Vec3(), {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)}};
  Scene::Translation_key key{cf, {q.w(), q.x(), q.y(), q.z()}};
  {
    const std::lock_guard<std::mutex> lock(s.translations_mutex);
    if (const auto it = s.translations.find(key); it != s.translations.end()) return it->second;
  }
  std::vector<const Pc_translation_rows*> rows;
  {
    const std::lock_guard<std::mutex> lock(s.translations_mutex);
    for (const auto& pc : cf.pcs()) {
      Scene::Rows_key k{pc, key.second};
      auto it = s.pc_rows.find(k);
      if (it == s.pc_rows.end()) it = s.pc_rows.emplace(std::move(k), pc_translation_rows(s.pa, s.pb, pc, q)).first;
      rows.push_back(&it->second);  // std::map: stable while the Scene lives
      if (it->second.status != Translations_status::ok) break;
    }
  }
  const Cf_translations t = solve_translations(cf, rows);
  std::optional<Translation_set> out;
  if (t.status == Translations_status::ok) out = t.set;
  const std::lock_guard<std::mutex> lock(s.translations_mutex);
  s.translations.emplace(std::move(key), out);
  return out;
}

// `cands`: covariant vectors for the basis (basis_vectors); `at_pose`: the translation set
// at the pose's own rotation (σ = 0), when already known.
std::optional<Solved_family> solved_family(const Scene& s, const Contact_formation& cf, const Pose& pose, const Vec3& k,
                                           const std::vector<Vec3>& cands,
                                           const std::optional<Translation_set>& at_pose = std::nullopt) {
  Solved_family f;
  std::array<Vec3, 4> pts;
  for (int i = 0; i < 4; ++i) {
    if (k.is_zero() && i > 0) {  // no rotation: the same set at every σ
      pts[static_cast<std::size_t>(i)] = pts[0];
      continue;
    }
    const Quaternion q = k.is_zero() ? pose.rotation() : unit_step(k, Rational(i)) * pose.rotation();
    auto set = i == 0 && at_pose ? at_pose : translations_at(s, cf, q);
    if (!set) return std::nullopt;
    if (i == 0) f.free = covariant_basis(set->directions, cands);
    const auto x = point_across(*set, f.free, pose.translation());
    if (!x) return std::nullopt;
    pts[static_cast<std::size_t>(i)] = *x * (1 + Rational(i * i) * dot(k, k));
  }
  for (int c = 0; c < 3; ++c) {
    // Through (0, y0), (1, y1), (2, y2): y = y0 + (−3y0/2 + 2y1 − y2/2)σ + (y0/2 − y1 + y2/2)σ².
    const Rational y0 = pts[0][c], y1 = pts[1][c], y2 = pts[2][c];
    Coeffs q{y0, -Rational(3, 2) * y0 + 2 * y1 - y2 / 2, y0 / 2 - y1 + y2 / 2};
    if (q[0] + 3 * q[1] + 9 * q[2] != pts[3][c]) return std::nullopt;  // not quadratic: coefficients vary
    f.Np[static_cast<std::size_t>(c)] = std::move(q);
  }
  return f;
}

// The segment of family A for a = λ k and free velocity w.
Path_segment family_a_segment(const Pose& pose, const Vec3& k, const Solved_family& f, const Rational& lambda,
                              const Vec3& w, const Rational& S, const Contact_formation& target) {
  Path_segment seg;
  seg.axis = lambda * k;
  seg.length = S;
  const Rational L2 = lambda * lambda * dot(k, k);
  for (int c = 0; c < 3; ++c) {
    const auto& q = f.Np[static_cast<std::size_t>(c)];
    const Rational cc = pose.translation()[c] - q[0];
    // N_p(λσ) + (1 + L2 σ²)(cc + σ w).
    Coeffs n{q[0] + cc, lambda * q[1] + w[c], lambda * lambda * q[2] + L2 * cc, L2 * w[c]};
    while (n.size() > 1 && sgn(n.back()) == 0) n.pop_back();
    seg.t[static_cast<std::size_t>(c)] = std::move(n);
  }
  seg.cf = target;
  return seg;
}

// The polynomial of degree < n through (i, y_i), i = 0, ..., n − 1 (Newton's divided
// differences on the nodes 0, 1, ..., expanded to coefficients). Exact.
Coeffs through_integers(const std::vector<Rational>& y) {
  const std::size_t n = y.size();
  std::vector<Rational> d = y;
  for (std::size_t k = 1; k < n; ++k)
    for (std::size_t i = n - 1; i >= k; --i) d[i] = (d[i] - d[i - 1]) / Rational(static_cast<long>(k));
  // p = d0 + d1 σ + d2 σ(σ − 1) + ...: Horner from the top, multiplying by (σ − j).
  Coeffs c{d[n - 1]};
  for (std::size_t j = n - 1; j-- > 0;) {
    Coeffs next(c.size() + 1, Rational(0));
    for (std::size_t i = 0; i < c.size(); ++i) {
      next[i + 1] += c[i];
      next[i] -= Rational(static_cast<long>(j)) * c[i];
    }
    next[0] += d[j];
    c = std::move(next);
  }
  while (c.size() > 1 && sgn(c.back()) == 0) c.pop_back();
  return c;
}

Rational eval_at(const Coeffs& c, const Rational& x) {
  Rational v = 0;
  for (std::size_t i = c.size(); i-- > 0;) v = v * x + c[i];
  return v;
}

// Family D: a compound turn q(σ) = (1, σa) ⊗ (1, σb) ⊗ q₀ (path.hpp) with the translation
// solved from the target's equalities at every σ, plus a free velocity w. For an edge of A
// on a face of B (e-f), the rotations keeping the edge parallel to the face are R = R(n_B, φ)
// R(u_A, ψ) R₀ (a turn about the edge's own direction keeps it; one about the face's normal
// keeps it parallel): a surface through R₀ that holds no turn about a fixed axis but these
// two, and compound turns with a ∥ n_B, b ∥ u_A sweep it. For a face of A on an edge of B
// (f-e) likewise with a ∥ u_B, b ∥ n_A. When the constraint rows do not turn (B's normals),
// D(σ) t(σ) is a polynomial of degree at most 4 (D = (1 + σ²|a|²)(1 + σ²|b|²)): interpolated
// at σ = 0, ..., 4 and checked at σ = 5 and 6 (a Solved_family of degree 4; its `free` is
// the caller's).

Quaternion compound_step(const Vec3& a, const Vec3& b, const Rational& s, const Quaternion& q0) {
  Quaternion q = q0;
  if (!b.is_zero()) q = unit_step(b, s) * q;
  if (!a.is_zero()) q = unit_step(a, s) * q;
  return q;
}

Rational compound_den(const Vec3& a, const Vec3& b, const Rational& s) {
  return (1 + s * s * dot(a, a)) * (1 + s * s * dot(b, b));
}

// A rational in (w − S/2^k, w] ∩ (0, S] for the first bad σ = w of a segment of length S:
// w itself when rational (S when w ≤ 0), else the largest multiple of S/2^k below it (k = 10, 20, ... 60,
// the first that gives one). A function of w's value, not of its isolating interval (which
// depends on the polynomial, and so on the frame). None when w is below S/2^60.
std::optional<Rational> dyadic_below(Real_root w, const Rational& S) {
  if (w.is_rational()) return sgn(w.rational()) > 0 ? std::min(w.rational(), S) : S;
  if (compare(w, S) >= 0) return S;
  for (int k = 10; k <= 60; k += 10) {
    Rational grid = S;
    mpq_div_2exp(grid.get_mpq_t(), grid.get_mpq_t(), static_cast<mp_bitcnt_t>(k));
    w.refine_until_width_below(grid);
    if (w.is_rational()) return w.rational();
    Integer m = sgn(w.lo()) > 0 ? Integer(w.lo() / grid) : Integer(0);  // floor: lo ≥ 0 here
    if (compare(w, Rational(m + 1) * grid) > 0) m += 1;                   // (lo, hi) holds one grid point at most
    if (compare(w, Rational(m) * grid) <= 0) m -= 1;
    if (sgn(m) > 0) return Rational(m) * grid;
  }
  return std::nullopt;
}

// Whether the material point of A at world point p (at `pose`) moves along g, off the
// contact, on the forward segment `seg` from `pose`: the first nonzero Taylor coefficient at
// σ = 0 of f(σ) = g·(D(σ) x(σ)) − D(σ) g·p is positive (D > 0, so f has the sign of
// g·(x(σ) − p)). D(σ) x(σ) = M(Q(σ)) X / |q₀|² + N(σ), Q = (1, σa) ⊗ (1, σb) ⊗ q₀ and X
// the point in A's frame. Exact: a decision on the candidate's own curve (the certifier
// decides the path; this only picks the senses of a compound turn's two turns).
bool compound_leaves(const Pose& pose, const Path_segment& seg, const Witness& wv) {
  if (!seg.t_den.empty()) throw Internal_error("compound_leaves: a segment with a translation denominator");
  using Q4 = std::array<Coeffs, 4>;
  using internal::add;
  using internal::mul;
  using internal::scaled;
  using internal::sub;
  auto qmul = [&](const Q4& p, const Q4& q) {  // Hamilton product of polynomial quaternions
    Q4 r;
    r[0] = sub(sub(sub(mul(p[0], q[0]), mul(p[1], q[1])), mul(p[2], q[2])), mul(p[3], q[3]));
    r[1] = sub(add(add(mul(p[0], q[1]), mul(p[1], q[0])), mul(p[2], q[3])), mul(p[3], q[2]));
    r[2] = add(add(sub(mul(p[0], q[2]), mul(p[1], q[3])), mul(p[2], q[0])), mul(p[3], q[1]));
    r[3] = add(sub(add(mul(p[0], q[3]), mul(p[1], q[2])), mul(p[2], q[1])), mul(p[3], q[0]));
    return r;
  };
  auto turn = [](const Vec3& k) { return Q4{Coeffs{1}, Coeffs{0, k.x}, Coeffs{0, k.y}, Coeffs{0, k.z}}; };
  const Quaternion& q0 = pose.rotation();
  const Q4 base{Coeffs{Rational(q0.w())}, Coeffs{Rational(q0.x())}, Coeffs{Rational(q0.y())}, Coeffs{Rational(q0.z())}};
  const Q4 Q = qmul(qmul(turn(seg.axis), turn(seg.inner_axis)), base);
  const Coeffs &w = Q[0], &x = Q[1], &y = Q[2], &z = Q[3];
  // M(Q) rows dotted with g: Σ_i g_i M_ij, then with X.
  const Vec3 X = pose.inverse().apply(wv.point);
  const Rational n2 = Rational(q0.norm2());
  std::array<std::array<Coeffs, 3>, 3> M;
  M[0][0] = sub(add(mul(w, w), mul(x, x)), add(mul(y, y), mul(z, z)));
  M[0][1] = scaled(sub(mul(x, y), mul(w, z)), 2);
  M[0][2] = scaled(add(mul(x, z), mul(w, y)), 2);
  M[1][0] = scaled(add(mul(x, y), mul(w, z)), 2);
  M[1][1] = sub(add(mul(w, w), mul(y, y)), add(mul(x, x), mul(z, z)));
  M[1][2] = scaled(sub(mul(y, z), mul(w, x)), 2);
  M[2][0] = scaled(sub(mul(x, z), mul(w, y)), 2);
  M[2][1] = scaled(add(mul(y, z), mul(w, x)), 2);
  M[2][2] = sub(add(mul(w, w), mul(z, z)), add(mul(x, x), mul(y, y)));
  Coeffs f{0};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) f = add(std::move(f), scaled(M[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)], wv.normal[i] * X[j] / n2));
    f = add(std::move(f), scaled(seg.t[static_cast<std::size_t>(i)], wv.normal[i]));
  }
  const Rational a2 = dot(seg.axis, seg.axis), b2 = dot(seg.inner_axis, seg.inner_axis);
  f = add(std::move(f), scaled(Coeffs{1, 0, a2 + b2, 0, a2 * b2}, -dot(wv.normal, wv.point)));
  for (const auto& c : f)
    if (sgn(c) != 0) return sgn(c) > 0;
  return false;  // g·x(σ) stays g·p: the point stays in the plane of its contact
}

// ---- coupled motions: the translation solved along a turn ---------------------------------
//
// Along a turn R(σ) = R(1, σk) R_from, σ ∈ [0, 1], the CF's equalities are linear in the
// translation t, with coefficients that turn with the body (a crossing of edges: the normal
// of the two lines' plane). Written over Q(σ) = 1 + σ²|k|² and R̃(σ) = M(σ) R_from (M the
// numerator of R(1, σk), so R(σ) = R̃(σ)/Q(σ)), each position equality is a row
// a(σ)·t = b(σ)/Q(σ) with a and b polynomials, and each orientation equality a polynomial
// that must vanish identically along the turn.
struct Coupled_rows {
  std::vector<std::pair<internal::Coeffs3, Coeffs>> rows;
  std::vector<Coeffs> orientation;
};

Coupled_rows coupled_rows(const Scene& s, const Contact_formation& cf, const Pose& from, const Vec3& k) {
  using internal::Coeffs3;
  using internal::constant;
  namespace ci = internal;
  const internal::Coeffs33 M = internal::rotation_numerator(k);
  const Coeffs Q = internal::trimmed({1, 0, dot(k, k)});
  // R̃X for a vector X of A's frame.
  auto turned = [&](const Vec3& X) { return internal::apply(M, from.apply_to_vector(X)); };
  Coupled_rows out;
  auto row = [&](Coeffs3 a, Coeffs b) { out.rows.emplace_back(std::move(a), std::move(b)); };
  // "p(σ)/Q + t on the line through the origin with direction u": two rows v·t = −v·p/Q
  // for v = n and v = u × n, n ⊥ u nonzero (a normal of a face through the edge, turned
  // with its body: covariant, and never dependent along the turn).
  auto line_rows = [&](const Coeffs3& p, const Coeffs3& u, const Coeffs3& n) {
    for (const Coeffs3& v : {n, ci::cross(u, n)}) row(v, ci::scaled(ci::dot(v, p), Rational(-1)));
  };
  auto zero3 = [&](const Coeffs3& v) {
    for (const auto& c : v) out.orientation.push_back(c);
  };
  for (const auto& pc : cf.pcs()) {
    const Polyhedron &pa = s.pa, &pb = s.pb;
    switch (pc.type) {
      case Pc_type::v_f:
      case Pc_type::e_f:
      case Pc_type::f_f: {
        // n·(R̃X/Q + t) = c for a point X of A's element; e-f: n·R̃u = 0; f-f: R̃n_A × n = 0.
        const Face& f = pb.face(pc.b);
        const Vec3 X = pc.type == Pc_type::v_f   ? pa.vertex(pc.a).point
                       : pc.type == Pc_type::e_f ? pa.edge_source(pc.a)
                                                 : pa.vertex(pa.face(pc.a).vertices[0]).point;
        row(constant(f.normal), ci::sub(ci::scaled(Q, f.offset), ci::dot(constant(f.normal), turned(X))));
        if (pc.type == Pc_type::e_f) out.orientation.push_back(ci::dot(constant(f.normal), turned(pa.edge_direction(pc.a))));
        if (pc.type == Pc_type::f_f) zero3(ci::cross(turned(pa.face(pc.a).normal), constant(f.normal)));
        break;
      }
      case Pc_type::f_v:
      case Pc_type::f_e: {
        // A point w of B's element on A's face plane: (R̃n_A)·t = (R̃n_A)·w − c_A Q; f-e:
        // (R̃n_A)·u_B = 0.
        const Face& f = pa.face(pc.a);
        const Coeffs3 n = turned(f.normal);
        const Vec3 w = pc.type == Pc_type::f_v ? pb.vertex(pc.b).point : pb.edge_source(pc.b);
        row(n, ci::mul(Q, ci::sub(ci::dot(n, constant(w)), ci::scaled(Q, f.offset))));
        if (pc.type == Pc_type::f_e) out.orientation.push_back(ci::dot(n, constant(pb.edge_direction(pc.b))));
        break;
      }
      case Pc_type::e_e_cross: {
        // m·(R̃a0/Q + t − b0) = 0, m = R̃u_A × u_B: m·t = (Q m·b0 − m·R̃a0)/Q.
        const Coeffs3 m = ci::cross(turned(pa.edge_direction(pc.a)), constant(pb.edge_direction(pc.b)));
        row(m, ci::sub(ci::mul(Q, ci::dot(m, constant(pb.edge_source(pc.b)))), ci::dot(m, turned(pa.edge_source(pc.a)))));
        break;
      }
      case Pc_type::v_e:
      case Pc_type::e_e_touch: {
        // R̃X/Q + t − b0 ∥ u_B (line_rows, p = R̃X − Q b0); e-e-touch: R̃u_A × u_B = 0.
        const Vec3 X = pc.type == Pc_type::v_e ? pa.vertex(pc.a).point : pa.edge_source(pc.a);
        const Coeffs3 u = constant(pb.edge_direction(pc.b));
        line_rows(ci::sub(turned(X), ci::scaled(constant(pb.edge_source(pc.b)), Q)), u,
                  constant(pb.face(pb.incident_faces(pc.b_ref()).front()).normal));
        if (pc.type == Pc_type::e_e_touch) zero3(ci::cross(turned(pa.edge_direction(pc.a)), u));
        break;
      }
      case Pc_type::e_v: {
        // R̃a0/Q + t − w ∥ m = R̃u_A (line_rows, p = R̃a0 − Q w).
        const Coeffs3 m = turned(pa.edge_direction(pc.a));
        line_rows(ci::sub(turned(pa.edge_source(pc.a)), ci::scaled(constant(pb.vertex(pc.b).point), Q)), m,
                  turned(pa.face(pa.incident_faces(pc.a_ref()).front()).normal));
        break;
      }
      case Pc_type::v_v: {
        const Coeffs3 c = ci::sub(ci::scaled(constant(pb.vertex(pc.b).point), Q), turned(pa.vertex(pc.a).point));
        for (int i = 0; i < 3; ++i) {
          Vec3 e;
          e[i] = 1;
          row(constant(e), c[static_cast<std::size_t>(i)]);
        }
        break;
      }
    }
  }
  return out;
}

Vec3 value_at_zero(const internal::Coeffs3& a) { return Vec3(a[0][0], a[1][0], a[2][0]); }

// The bits of the motion from p to q in A's frame, p⁻¹ ∘ q (its quaternion's integers, its
// translation's numerators and denominators): the same in every frame of the scene (moving
// the scene by g composes both poses with g, which cancels), and what the coupled turns
// between them are made of beyond the poses themselves.
std::size_t relative_bits(const Pose& p, const Pose& q) {
  const Pose r = p.inverse().compose(q);
  std::size_t bits = 0;
  for (const Integer& c : {r.rotation().w(), r.rotation().x(), r.rotation().y(), r.rotation().z()})
    bits += mpz_sizeinbase(c.get_mpz_t(), 2);
  for (int i = 0; i < 3; ++i) {
    const Rational& x = r.translation()[i];
    bits += mpz_sizeinbase(x.get_num_mpz_t(), 2) + mpz_sizeinbase(x.get_den_mpz_t(), 2);
  }
  return bits;
}

// Coefficients over Q times the lcm of their denominators: a polynomial over Z.
Polynomial integer_poly(const Coeffs& c) {
  const Integer L = internal::lcm_of_denominators(c);
  std::vector<Integer> z;
  for (const auto& x : c) z.push_back(internal::scaled_to_integer(x, L));
  return Polynomial(std::move(z));
}
Coeffs rational_coeffs(const Polynomial& p) {
  Coeffs c;
  for (const auto& x : p.coefficients()) c.push_back(Rational(x));
  return internal::trimmed(std::move(c));
}

// The translation along the turn (1, σk) ⊗ q_from that keeps every equality of cf: the least
// correction of the guess t_g (a polynomial, t_g(0) = t_from), t = N/(Q E) with E(0) = 1 and
// E positive on [0, 1] — or none (an orientation equality broken, the rows inconsistent or
// turning dependent).
struct Coupled_translation {
  internal::Coeffs3 N;
  Coeffs E;  // {1}: no denominator beyond Q
};
std::optional<Coupled_translation> coupled_translation(const Scene& s, const Contact_formation& cf, const Pose& from,
                                                       const Vec3& k, const internal::Coeffs3& tg) {
  namespace ci = internal;
  using ci::Coeffs3;
  const Coupled_rows cr = coupled_rows(s, cf, from, k);
  for (const auto& o : cr.orientation)
    if (!ci::is_zero(o)) return std::nullopt;  // the turn breaks an orientation equality
  // Rows independent at σ = 0, in the CF's order (a choice that does not depend on the frame).
  std::vector<std::size_t> chosen;
  std::vector<Vec3> basis;
  for (std::size_t i = 0; i < cr.rows.size() && chosen.size() < 3; ++i) {
    const Vec3 a0 = value_at_zero(cr.rows[i].first);
    if (a0.is_zero() || !(basis.size() < 3 && extends(basis, a0))) continue;
    basis.push_back(a0);
    chosen.push_back(i);
  }
  if (chosen.empty()) return std::nullopt;
  const Coeffs Q = ci::trimmed({1, 0, dot(k, k)});
  std::array<Coeffs, 3> N;
  Coeffs E;
  const auto& R = cr.rows;
  if (chosen.size() == 3) {
    // Cramer: t = Σ_i (b_i/Q) c_i / det, c_0 = a_1 × a_2, c_1 = a_2 × a_0, c_2 = a_0 × a_1.
    const Coeffs3 &a0 = R[chosen[0]].first, &a1 = R[chosen[1]].first, &a2 = R[chosen[2]].first;
    const std::array<Coeffs3, 3> c{ci::cross(a1, a2), ci::cross(a2, a0), ci::cross(a0, a1)};
    E = ci::dot(a0, c[0]);
    Coeffs3 n{Coeffs{0}, Coeffs{0}, Coeffs{0}};
    for (std::size_t i = 0; i < 3; ++i) n = ci::add(n, ci::scaled(c[i], R[chosen[i]].second));
    N = n;
  } else {
    // t = t_g + Σ_ij a_i adj_ij (b_j/Q − a_j·t_g)/G (the least correction of the straight
    // guess t_g = t_from + σ (t_to − t_from)), G the Gram determinant of the chosen rows.
    const std::size_t r = chosen.size();
    std::vector<Coeffs> rho(r);
    for (std::size_t j = 0; j < r; ++j)
      rho[j] = ci::sub(R[chosen[j]].second, ci::mul(Q, ci::dot(R[chosen[j]].first, tg)));
    std::vector<std::vector<Coeffs>> adj(r, std::vector<Coeffs>(r));
    if (r == 1) {
      E = ci::dot(R[chosen[0]].first, R[chosen[0]].first);
      adj[0][0] = Coeffs{1};
    } else {
      const Coeffs g00 = ci::dot(R[chosen[0]].first, R[chosen[0]].first);
      const Coeffs g01 = ci::dot(R[chosen[0]].first, R[chosen[1]].first);
      const Coeffs g11 = ci::dot(R[chosen[1]].first, R[chosen[1]].first);
      E = ci::sub(ci::mul(g00, g11), ci::mul(g01, g01));
      adj[0][0] = g11;
      adj[1][1] = g00;
      adj[0][1] = adj[1][0] = ci::scaled(g01, Rational(-1));
    }
    Coeffs3 n = ci::scaled(tg, ci::mul(Q, E));
    for (std::size_t i = 0; i < r; ++i) {
      Coeffs w{0};
      for (std::size_t j = 0; j < r; ++j) w = ci::add(w, ci::mul(adj[i][j], rho[j]));
      n = ci::add(n, ci::scaled(R[chosen[i]].first, w));
    }
    N = n;
  }
  if (ci::is_zero(E)) return std::nullopt;
  // Every row (the dependent ones too) holds identically: a·N = b E.
  for (const auto& [a, b] : R)
    if (!ci::is_zero(ci::sub(ci::dot(a, N), ci::mul(b, E)))) return std::nullopt;
  // A common factor of E and N divided out (the lowest degrees).
  Polynomial g = integer_poly(E);
  for (const auto& n : N) g = gcd(g, integer_poly(n));
  if (g.degree() > 0) {
    // integer_poly(x) = L x over Z, and g (primitive) divides it over Z (Gauss): x/g =
    // (L x / g)/L.
    auto divided = [&](const Coeffs& x) {
      const Integer L = internal::lcm_of_denominators(x);
      const Polynomial px = integer_poly(x);
      return px.is_zero() ? Coeffs{0} : ci::scaled(rational_coeffs(exact_quotient(px, g)), Rational(1) / Rational(L));
    };
    E = divided(E);
    for (auto& n : N) n = divided(n);
  }
  // E(0) = 1: the scale of the rows (B's normals are scaled to coprime integers in every
  // frame) drops out, so the moved scene writes the moved curve with the same coefficients.
  if (sgn(E[0]) == 0) return std::nullopt;  // E must be positive on [0, 1]
  {
    const Rational e0 = E[0];
    E = ci::scaled(E, 1 / e0);
    for (auto& n : N) n = ci::scaled(n, 1 / e0);
  }
  if (E.size() > 1 && !positive_on(E, Rational(1))) return std::nullopt;  // the chosen rows turn dependent on the way
  return Coupled_translation{N, E};
}

Path_segment coupled_path_segment(const Vec3& k, Coupled_translation ct, const Contact_formation& cf) {
  Path_segment seg;
  seg.axis = k;
  seg.length = 1;
  seg.t = std::move(ct.N);
  if (ct.E.size() > 1) seg.t_den = std::move(ct.E);
  seg.cf = cf;
  return seg;
}

// One turn from `from`'s rotation to `to`'s (axis v/w of q_to ⊗ q_from⁻¹ = (w, v)) with the
// translation of coupled_translation from the straight guess t_from + σ(t_to − t_from): it
// ends at `to` when both poses are in cf (checked).
std::optional<Path_segment> coupled_segment(const Scene& s, const Contact_formation& cf, const Pose& from,
                                            const Pose& to) {
  const Quaternion rel = to.rotation() * from.rotation().conjugate();
  if (sgn(rel.w()) == 0) return std::nullopt;  // a half turn: not one step of this family
  const Vec3 k = rel.is_identity() ? Vec3() : Vec3(Rational(rel.x()), Rational(rel.y()), Rational(rel.z())) / Rational(rel.w());
  const Vec3 t0 = from.translation(), d = to.translation() - from.translation();
  const internal::Coeffs3 tg{internal::trimmed({t0.x, d.x}), internal::trimmed({t0.y, d.y}), internal::trimmed({t0.z, d.z})};
  auto ct = coupled_translation(s, cf, from, k, tg);
  if (!ct) return std::nullopt;
  Path_segment seg = coupled_path_segment(k, std::move(*ct), cf);
  if (traversal_end(from, seg) != to || traversal_start(from, seg) != from) return std::nullopt;
  return seg;
}


// ---- the search ----------------------------------------------------------------------------

struct Search {
  const Scene& s;
  const Relax_options& opt;
  Relax_stats& st;
  /// Only compound turns (family D): no turn about a fixed axis from the rotations the
  /// transitions start at holds the target (fixed_turn_conflict), so families A–C and the
  /// slide to the boundary would fail wherever they are tried.
  bool only_compound = false;

  // Certifies the one-segment path from pose with claim `target`, shortening S at the
  // first violation. Returns the certified segment.
  //
  // One certification decides a shortening too. certify() reports the FIRST violation in
  // the order of traversal, at σ_v > 0 (the cases below give up otherwise), from the exact
  // cells of the whole curve on [0, S]: every cell before it — the open cells and the
  // instants between them — has the claimed state. So on (0, σ_v) the state is the claim
  // (for an open cell that is wrong, σ_v is its left end, an instant that is right). A
  // forward segment of length S' < σ_v is the same curve on [0, S'] (its numerators and
  // axis do not involve S), with the claim on (0, S') and, when the end CF is the open
  // one, at S' too: it certifies. The certifier would only recompute those cells.
  std::optional<Path_segment> shorten_until_certified(const Pose& pose, const Contact_formation& start_cf,
                                                      Path_segment seg) {
    // A probe first: the claimed CF at σ = S / 2^max_shortenings (detect() at one pose, far
    // cheaper than certify()). When it is wrong there, the first violation lies below it,
    // where the shortenings below cannot reach either: the candidate is given up.
    {
      Rational probe = seg.length;
      mpq_div_2exp(probe.get_mpq_t(), probe.get_mpq_t(), static_cast<mp_bitcnt_t>(std::max(opt.max_shortenings, 0)));
      const Detect_result d = detect(s.A, s.B, curve_from(pose, seg).at(probe));
      if (d.status != Detect_status::contact && !(d.status == Detect_status::separated && seg.cf.empty())) return std::nullopt;
      if (d.status == Detect_status::contact && d.cf != seg.cf) return std::nullopt;
    }
    for (int i = 0; i <= opt.max_shortenings; ++i) {
      Contact_path p;
      p.start = pose;
      p.start_cf = start_cf;
      p.segments.push_back(seg);
      ++st.certifications;
      const Certify_result r = certify(s.A, s.B, p, &st.certify);
      if (r.certified) return seg;
      const Path_violation& v = *r.violation;
      if (v.kind == Violation_kind::discontinuity || v.kind == Violation_kind::wrong_start_cf) return std::nullopt;
      // Wrong on the open cell right after σ = 0: every shorter piece of the same curve
      // starts with that cell, so shortening cannot help.
      if (!v.instant && v.where.is_rational() && sgn(v.where.rational()) == 0) return std::nullopt;
      // Shorter than the first bad σ (which is > 0): half of it, or half of S.
      const auto below = dyadic_below(v.where, seg.length);
      if (!below) return std::nullopt;
      seg.length = std::min(seg.length / 2, *below / 2);
      // Family A segments are parameterized in σ directly: S is all that changes.
      if (i < opt.max_shortenings && !opt.recertify_shortenings && !seg.reversed && seg.final_cf() == seg.cf) {
        ++st.shortened_by_implication;
        return seg;
      }
    }
    return std::nullopt;
  }

  std::vector<Vec3> candidate_directions(const Pose& pose, const Contact_formation& target) {
    const Keeping_axes K = target.empty() ? Keeping_axes{true, {}} : keeping_axes(s.pa, s.pb, target, pose);
    if (!K.any) return covariant_axes(s, pose, target, K);
    std::vector<Vec3> d;
    for (const auto& pc : target.pcs()) {
      for (int f : s.pb.incident_faces(pc.b_ref())) add_direction(d, s.normal_b(f));
      for (int f : s.pa.incident_faces(pc.a_ref())) add_direction(d, s.normal_a(f, pose));
      if (pc.a_ref().kind == Element_kind::edge) add_direction(d, pose.apply_to_vector(s.pa.edge_direction(pc.a)));
      if (pc.b_ref().kind == Element_kind::edge) add_direction(d, s.pb.edge_direction(pc.b));
    }
    // Directions made of the elements only (no world axes): the candidates, and so the
    // answers, do not depend on the frame the scene is given in. Beyond the elements' own
    // normals and edges, the axes across each pair of them.
    const std::size_t own = d.size();
    for (std::size_t i = 0; i < own; ++i)
      for (std::size_t j = i + 1; j < own; ++j) add_direction(d, cross(d[i], d[j]));
    return d;
  }

  // Family A: for the translation (k = 0) and each keeping direction, the LP picks λ and w.
  // `coupled`: only the turns whose solved family is no quadratic, with the coupled
  // translation (the last family tried); otherwise only the others.
  std::optional<Path_segment> family_a(const Pose& pose, const Contact_formation& cf_i, const Contact_formation& target,
                                       const std::vector<Witness>& breaking, const std::vector<Vec3>& axes,
                                       bool coupled = false) {
    if (breaking.empty()) return std::nullopt;  // every candidate's LP has no row to separate
    std::vector<Vec3> dirs{Vec3()};
    for (const auto& k : axes) dirs.push_back(k);
    const auto at_pose = translations_at(s, target, pose.rotation());
    if (!at_pose) return std::nullopt;  // target's equalities have no solution at this rotation
    const std::vector<Vec3> cands = basis_vectors(s, {&target, &cf_i});
    const std::vector<Vec3> free = covariant_basis(at_pose->directions, cands);
    // The first-order translation rate τ that keeps target's equalities along the rotation
    // (1, σk): each row (j_ω, j_v) of target's Jacobian needs j_ω·2k + j_v·(τ − 2k × t0) = 0.
    // The LP runs on it; only a direction whose LP separates gets its exact family (three
    // more translation sets), and the free velocity is corrected by the family's own τ (the
    // two differ by a null-space vector).
    std::vector<std::array<Vec3, 2>> J;
    for (const auto& pc : target.pcs())
      for (const auto& row : jacobian_rows(s.pa, s.pb, pc, pose)) J.push_back(row);
    int tried = 0;
    for (const Vec3& k : dirs) {
      if (tried++ >= opt.max_candidates) break;
      const bool rot = !k.is_zero();
      // The coupled pass takes the turns whose solved family is no quadratic (the others
      // had their try in the first pass).
      if (coupled && (!rot || solved_family(s, target, pose, k, cands, at_pose))) continue;
      Vec3 tau;
      if (rot) {
        const auto t = keeping_rate(J, Rational(2) * k, pose.translation(), free);
        if (!t) continue;  // no first-order translation keeps the equalities along this turn
        tau = *t;
      }
      // Variables: λ (when rot), μ_j for free[j]. Rate of witness i:
      //   g·(λ (2k × (p − t0) + τ) + Σ μ_j free_j).
      const std::size_t n = (rot ? 1 : 0) + free.size();
      if (n == 0) continue;
      std::vector<std::vector<Rational>> rows;
      for (const auto& wv : breaking) {
        std::vector<Rational> r;
        if (rot) r.push_back(dot(wv.normal, Rational(2) * cross(k, wv.point - pose.translation()) + tau));
        for (const auto& fd : free) r.push_back(dot(wv.normal, fd));
        rows.push_back(std::move(r));
      }
      ++st.lps;
      const auto [x, delta] = max_min_rate(rows, n);
      if (sgn(delta) <= 0) continue;
      const auto fam = coupled ? std::nullopt : solved_family(s, target, pose, k, cands, at_pose);
      if (!coupled && !fam) continue;  // the coupled pass's candidate
      const Rational lambda = rot ? x[0] : Rational(0);
      Vec3 w;
      for (std::size_t j = 0; j < free.size(); ++j) w += x[(rot ? 1 : 0) + j] * free[j];
      if (!fam) {
        // The target's equalities turn with the body (their solution along the turn is no
        // quadratic): the coupled translation instead, the least correction of the straight
        // guess t0 + σ(λτ + w), whose rate keeps the equalities at first order — so the
        // corrected curve has that rate at σ = 0, and the LP's witnesses leave.
        if (!rot) continue;
        const Vec3 t0 = pose.translation(), u = lambda * tau + w;
        const internal::Coeffs3 tg{internal::trimmed({t0.x, u.x}), internal::trimmed({t0.y, u.y}),
                                   internal::trimmed({t0.z, u.z})};
        auto ct = coupled_translation(s, target, pose, lambda * k, tg);
        if (!ct) continue;
        ++st.candidates;
        if (auto seg = shorten_until_certified(pose, cf_i, coupled_path_segment(lambda * k, std::move(*ct), target)))
          return seg;
        continue;
      }
      if (rot) {
        w += lambda * (tau - fam->rate());
      }
      ++st.candidates;
      if (auto seg = shorten_until_certified(pose, cf_i, family_a_segment(pose, k, *fam, lambda, w, Rational(1), target)))
        return seg;
    }
    return std::nullopt;
  }

  // Family B: rotations about lines through the kept contacts (a vertex, an edge's line).
  std::optional<Path_segment> family_b(const Pose& pose, const Contact_formation& cf_i, const Contact_formation& target,
                                       const std::vector<Witness>& breaking, const std::vector<Vec3>& dirs) {
    std::vector<std::pair<Vec3, Vec3>> lines;  // (point, direction)
    auto through_point = [&](const Vec3& p, const std::vector<Vec3>& extra) {
      for (const auto& k : dirs) lines.emplace_back(p, k);
      for (const auto& k : extra) lines.emplace_back(p, k);
    };
    for (const auto& pc : target.pcs()) {
      const Element_ref ra = pc.a_ref(), rb = pc.b_ref();
      if (ra.kind == Element_kind::edge)
        lines.emplace_back(pose.apply(s.pa.edge_source(pc.a)), near_unit(pose.apply_to_vector(s.pa.edge_direction(pc.a))));
      if (rb.kind == Element_kind::edge) lines.emplace_back(s.pb.edge_source(pc.b), near_unit(s.pb.edge_direction(pc.b)));
      if (ra.kind == Element_kind::vertex) {
        // Through the vertex: in-plane directions perpendicular to its edges and to the
        // directions to its faces' interiors (lift everything else off the plane).
        const Vec3 p = pose.apply(s.pa.vertex(pc.a).point);
        std::vector<Vec3> extra;
        for (int f : s.pb.incident_faces(rb)) {
          const Vec3& nb = s.normal_b(f);
          for (int e : s.pa.vertex(pc.a).edges) add_direction(extra, cross(nb, pose.apply_to_vector(s.pa.edge_direction(e))));
          for (int fa : s.pa.vertex(pc.a).faces)
            add_direction(extra, cross(nb, pose.apply(s.interiors_a[static_cast<std::size_t>(fa)]) - p));
        }
        through_point(p, extra);
      }
      if (rb.kind == Element_kind::vertex) {
        const Vec3& p = s.pb.vertex(pc.b).point;
        std::vector<Vec3> extra;
        for (int fa : s.pa.incident_faces(ra)) {
          const Vec3 na = s.normal_a(fa, pose);
          for (int e : s.pb.vertex(pc.b).edges) add_direction(extra, cross(na, s.pb.edge_direction(e)));
          for (int fb : s.pb.vertex(pc.b).faces)
            add_direction(extra, cross(na, s.interiors_b[static_cast<std::size_t>(fb)] - p));
        }
        through_point(p, extra);
      }
    }
    // The first-order rate g · (k × (x − p)) of each breaking witness (x, g), filtered: in
    // intervals when certain (witnesses converted once), exactly otherwise (a zero: the
    // line through the witness, or in its plane).
    using I = CGAL::Interval_nt<false>;
    using I3 = std::array<I, 3>;
    auto to_iv = [](const Vec3& v) {
      return I3{I(CGAL::to_interval(v.x)), I(CGAL::to_interval(v.y)), I(CGAL::to_interval(v.z))};
    };
    std::vector<std::pair<I3, I3>> witness_iv;
    {
      CGAL::Protect_FPU_rounding<true> guard;
      for (const auto& wv : breaking) witness_iv.emplace_back(to_iv(wv.point), to_iv(wv.normal));
    }
    auto rate_sign = [&](std::size_t i, const I3& p, const I3& k, const Vec3& pe, const Vec3& ke) {
      {
        CGAL::Protect_FPU_rounding<true> guard;
        const auto& [x, g] = witness_iv[i];
        const I d0 = x[0] - p[0], d1 = x[1] - p[1], d2 = x[2] - p[2];
        const I v = g[0] * (k[1] * d2 - k[2] * d1) + g[1] * (k[2] * d0 - k[0] * d2) + g[2] * (k[0] * d1 - k[1] * d0);
        if (v.inf() > 0) return 1;
        if (v.sup() < 0) return -1;
      }
      return sgn(dot(breaking[i].normal, cross(ke, breaking[i].point - pe)));
    };
    int tried = 0;
    for (const auto& [p, k] : lines) {
      if (tried++ >= opt.max_candidates) break;
      int sign = 0;
      bool ok = !breaking.empty();
      I3 p_iv, k_iv;
      {
        CGAL::Protect_FPU_rounding<true> guard;
        p_iv = to_iv(p);
        k_iv = to_iv(k);
      }
      for (std::size_t i = 0; i < breaking.size(); ++i) {
        const Witness& wv = breaking[i];
        const int r = rate_sign(i, p_iv, k_iv, p, k);
        if (r == 0) {
          // No first-order rate: the point moves on a circle about the line, and its signed
          // distance along g is (1 − cos θ)(−g·d⊥) (d⊥ the part of d across the line): it
          // leaves at second order, for either sense, iff g·d⊥ < 0.
          const Vec3 d = wv.point - p;
          const Vec3 across = d - (dot(d, k) / dot(k, k)) * k;
          if (sgn(dot(wv.normal, across)) < 0) continue;
          ok = false;
          break;
        }
        if (sign != 0 && r != sign) {
          ok = false;
          break;
        }
        sign = r;
      }
      if (!ok) continue;
      ++st.candidates;
      const Vec3 a = sign >= 0 ? k : -k;
      if (auto seg = shorten_until_certified(pose, cf_i, rotation_segment(pose, p, a, Rational(1), target, target)))
        return seg;
    }
    return std::nullopt;
  }

  // Family C: the axis chosen by the LP. When no PC of the target has an orientation
  // equality (every axis keeps them: vertices on faces, crossing edges, ...), a relaxation
  // may need a turn about an axis that no element gives — a box in a corner lifting off
  // each wall to one vertex turns about a diagonal. The LP picks the angular velocity too:
  // ω = Σ a_j b_j over a covariant basis b of R³ (the first independent element vectors),
  // the translation rate τ(ω) keeping the target's equalities (across the freedom, linear
  // in ω) plus Σ μ_j f_j, maximizing the smallest separation rate. Its answer is a proposal
  // (rounded rows, like family A's): the turn about k = ω/2 gets its exact family and is
  // certified.
  std::optional<Path_segment> family_c(const Pose& pose, const Contact_formation& cf_i, const Contact_formation& target,
                                       const std::vector<Witness>& breaking) {
    if (breaking.empty() || target.empty()) return std::nullopt;
    if (!keeping_axes(s.pa, s.pb, target, pose).any) return std::nullopt;
    const auto at_pose = translations_at(s, target, pose.rotation());
    if (!at_pose) return std::nullopt;
    const std::vector<Vec3> cands = basis_vectors(s, {&target, &cf_i});
    const std::vector<Vec3> free = covariant_basis(at_pose->directions, cands);
    std::vector<Vec3> all = cands;
    for (const auto& pc : target.pcs())
      for (int f : s.pa.incident_faces(pc.a_ref())) all.push_back(s.normal_a(f, pose));
    std::vector<Vec3> b;  // the first three independent ones, near unit
    for (const Vec3& c : all)
      if (b.size() < 3 && !c.is_zero() && extends(b, c)) b.push_back(near_unit(c));
    if (b.size() != 3) return std::nullopt;  // the elements span less than R³
    std::vector<std::array<Vec3, 2>> J;
    for (const auto& pc : target.pcs())
      for (const auto& row : jacobian_rows(s.pa, s.pb, pc, pose)) J.push_back(row);
    std::array<Vec3, 3> tau;  // τ(b_j); τ(ω) is linear in ω
    for (std::size_t j = 0; j < 3; ++j) {
      const auto t = keeping_rate(J, b[j], pose.translation(), free);
      if (!t) return std::nullopt;
      tau[j] = *t;
    }
    const std::size_t n = 3 + free.size();
    std::vector<std::vector<Rational>> rows;
    for (const auto& wv : breaking) {
      std::vector<Rational> r;
      for (std::size_t j = 0; j < 3; ++j) r.push_back(dot(wv.normal, cross(b[j], wv.point - pose.translation()) + tau[j]));
      for (const auto& fd : free) r.push_back(dot(wv.normal, fd));
      rows.push_back(std::move(r));
    }
    ++st.lps;
    const auto [x, delta] = max_min_rate(rows, n);
    if (sgn(delta) <= 0) return std::nullopt;
    Vec3 omega, rate;
    for (std::size_t j = 0; j < 3; ++j) {
      omega += x[j] * b[j];
      rate += x[j] * tau[j];
    }
    for (std::size_t j = 0; j < free.size(); ++j) rate += x[3 + j] * free[j];
    if (omega.is_zero()) return std::nullopt;  // a translation: family A's first candidate
    const Vec3 k = omega / Rational(2);          // the turn (1, σk) has angular velocity 2k at σ = 0
    const auto fam = solved_family(s, target, pose, k, cands, at_pose);
    if (!fam) return std::nullopt;
    ++st.candidates;
    return shorten_until_certified(pose, cf_i, family_a_segment(pose, k, *fam, Rational(1), rate - fam->rate(), Rational(1), target));
  }

  // What families D and E share about a target at a pose: its translation set at the pose's
  // rotation, the covariant candidate vectors and basis of its freedom, its Jacobian rows.
  struct Target_setup {
    std::optional<Translation_set> at_pose;
    std::vector<Vec3> cands, free;
    std::vector<std::array<Vec3, 2>> J;
  };
  std::optional<Target_setup> target_setup(const Pose& pose, const Contact_formation& cf_i,
                                           const Contact_formation& target) const {
    Target_setup t;
    t.at_pose = translations_at(s, target, pose.rotation());
    if (!t.at_pose) return std::nullopt;
    t.cands = basis_vectors(s, {&target, &cf_i});
    t.free = covariant_basis(t.at_pose->directions, t.cands);
    for (const auto& pc : target.pcs())
      for (const auto& row : jacobian_rows(s.pa, s.pb, pc, pose)) t.J.push_back(row);
    return t;
  }
  // Whether a turn with angular velocity ∥ k breaks one of the orientation equalities (the
  // rows with no translation part) at first order: no translation rate keeps it then.
  static bool breaks_orientation(const std::vector<std::array<Vec3, 2>>& J, const Vec3& k) {
    return std::any_of(J.begin(), J.end(),
                       [&](const std::array<Vec3, 2>& row) { return row[1].is_zero() && sgn(dot(row[0], k)) != 0; });
  }

  // Family D (see compound_step): for each e-f and f-e PC of the target, the LP picks the
  // rates λ, μ of the two turns (angular velocity 2(λa + μb) at σ = 0) and the free
  // velocity, as in families A and C; the compound turn about (λa, μb) gets its exact family
  // and is certified.
  std::optional<Path_segment> family_d(const Pose& pose, const Contact_formation& cf_i, const Contact_formation& target,
                                       const std::function<const std::vector<Witness>&()>& witnesses) {
    if (target.empty()) return std::nullopt;
    std::vector<std::pair<Vec3, Vec3>> pairs;  // (a, b), near unit
    for (const auto& pc : target.pcs()) {
      Vec3 a, b;
      if (pc.type == Pc_type::e_f) {
        a = s.normal_b(pc.b);
        b = pose.apply_to_vector(s.pa.edge_direction(pc.a));
      } else if (pc.type == Pc_type::f_e) {
        a = s.pb.edge_direction(pc.b);
        b = s.normal_a(pc.a, pose);
      } else {
        continue;
      }
      if (parallel(a, b)) continue;
      pairs.emplace_back(near_unit(a), near_unit(b));
    }
    if (pairs.empty()) return std::nullopt;
    const auto setup = target_setup(pose, cf_i, target);
    if (!setup) return std::nullopt;
    const auto& [at_pose, cands, free, J] = *setup;
    const Vec3 t0 = pose.translation();
    for (const auto& [a, b] : pairs) {
      if (breaks_orientation(J, a) || breaks_orientation(J, b)) continue;
      const auto ta = keeping_rate(J, Rational(2) * a, t0, free), tb = keeping_rate(J, Rational(2) * b, t0, free);
      if (!ta || !tb) continue;
      const std::vector<Witness>& breaking = witnesses();
      if (breaking.empty()) return std::nullopt;
      const std::size_t n = 2 + free.size();
      // A witness whose row is zero has no first-order rate on any motion of the family (a
      // face's edge that both turns keep level with a wall, one vertex of it kept on the
      // wall: the other stays level at first order). It leaves, or not, at second order:
      // such ties are checked on each candidate's exact curve (compound_leaves), and the
      // LP takes the other witnesses.
      std::vector<std::vector<Rational>> rows;
      std::vector<const Witness*> ties;
      for (const auto& wv : breaking) {
        std::vector<Rational> r{dot(wv.normal, Rational(2) * cross(a, wv.point - t0) + *ta),
                                dot(wv.normal, Rational(2) * cross(b, wv.point - t0) + *tb)};
        for (const auto& fd : free) r.push_back(dot(wv.normal, fd));
        if (std::any_of(r.begin(), r.end(), [](const Rational& x) { return sgn(x) != 0; })) rows.push_back(std::move(r));
        else ties.push_back(&wv);
      }
      if (rows.empty()) continue;
      // The LP over all senses first; when a tie does not leave on its optimum, the LP again
      // in each quadrant of (λ, μ) (rows ±λ ≥ δ, ±μ ≥ δ): the second order of a tie depends
      // on the senses of the two turns (4λμ g·(a × (b × d)) and the like).
      std::vector<std::array<int, 2>> quadrants{{0, 0}};
      if (!ties.empty()) quadrants.insert(quadrants.end(), {{1, 1}, {1, -1}, {-1, 1}, {-1, -1}});
      std::array<int, 2> tried_signs{0, 0};
      for (const auto& [sl, sm] : quadrants) {
        if (sl != 0 && sl == tried_signs[0] && sm == tried_signs[1]) continue;  // the first LP's quadrant
        std::vector<std::vector<Rational>> lp_rows = rows;
        if (sl != 0) {
          std::vector<Rational> rl(n, Rational(0)), rm(n, Rational(0));
          rl[0] = sl;
          rm[1] = sm;
          lp_rows.push_back(std::move(rl));
          lp_rows.push_back(std::move(rm));
        }
        ++st.lps;
        const auto [x, delta] = max_min_rate(lp_rows, n);
        if (sgn(delta) <= 0) continue;
        const Vec3 A = x[0] * a, B = x[1] * b;
        if (A.is_zero() || B.is_zero()) continue;  // a turn about one fixed axis: family A's
        if (sl == 0) tried_signs = {sgn(x[0]), sgn(x[1])};
        auto seg = compound_segment(pose, target, at_pose, free, A, B, x[0] * *ta + x[1] * *tb, x, 2);
        if (!seg) break;  // no exact family (the constraint rows turn): none in any quadrant
        bool leave = true;
        for (const Witness* wv : ties) leave = leave && compound_leaves(pose, *seg, *wv);
        if (!leave) continue;
        ++st.candidates;
        if (auto out = shorten_until_certified(pose, cf_i, std::move(*seg))) return out;
        if (sl == 0) break;  // the LP's own candidate failed certification: no retry
      }
    }
    return std::nullopt;
  }

  // Family E: turns about the bisectors of two of B's faces at the target's contacts (the
  // sum and the difference of their unit normals: (1, ±1, 0) for two walls of a corner), with
  // the translation solved as in family A. A turn about (1, 1, 0) off three walls puts one
  // vertex on each wall, but on the walls x and y it keeps a face's edge level at first order
  // (its two vertices tie): the one that must leave does so at second order only, so the
  // first-order LP of families A and C, which asks every witness to leave at a positive
  // rate, cannot propose it. Here a witness whose row is zero is checked on the candidate's
  // own curve instead (compound_leaves), as in family D.
  std::optional<Path_segment> family_e(const Pose& pose, const Contact_formation& cf_i, const Contact_formation& target,
                                       const std::function<const std::vector<Witness>&()>& witnesses) {
    if (target.empty()) return std::nullopt;
    std::vector<Vec3> normals;
    for (const auto& pc : target.pcs())
      for (int f : s.pb.incident_faces(pc.b_ref())) add_direction(normals, near_unit(s.normal_b(f)));
    std::vector<Vec3> axes;
    for (std::size_t i = 0; i < normals.size(); ++i)
      for (std::size_t j = i + 1; j < normals.size(); ++j) {
        add_direction(axes, normals[i] + normals[j]);
        add_direction(axes, normals[i] - normals[j]);
      }
    if (axes.empty()) return std::nullopt;
    const auto setup = target_setup(pose, cf_i, target);
    if (!setup) return std::nullopt;
    const auto& [at_pose, cands, free, J] = *setup;
    const Vec3 t0 = pose.translation();
    for (const Vec3& k : axes) {
      if (k.is_zero()) continue;
      if (breaks_orientation(J, k)) continue;
      const auto tau = keeping_rate(J, Rational(2) * k, t0, free);
      if (!tau) continue;
      const std::vector<Witness>& breaking = witnesses();
      if (breaking.empty()) return std::nullopt;
      std::vector<std::vector<Rational>> rows;
      std::vector<const Witness*> ties;
      for (const auto& wv : breaking) {
        std::vector<Rational> r{dot(wv.normal, Rational(2) * cross(k, wv.point - t0) + *tau)};
        for (const auto& fd : free) r.push_back(dot(wv.normal, fd));
        if (std::any_of(r.begin(), r.end(), [](const Rational& x) { return sgn(x) != 0; })) rows.push_back(std::move(r));
        else ties.push_back(&wv);
      }
      if (ties.empty() || rows.empty()) continue;  // no tie: families A and C had this LP
      ++st.lps;
      const auto [x, delta] = max_min_rate(rows, 1 + free.size());
      if (sgn(delta) <= 0 || sgn(x[0]) == 0) continue;
      const auto fam = solved_family(s, target, pose, k, cands, at_pose);
      if (!fam) continue;
      Vec3 w;
      for (std::size_t j = 0; j < free.size(); ++j) w += x[1 + j] * free[j];
      w += x[0] * (*tau - fam->rate());
      Path_segment seg = family_a_segment(pose, k, *fam, x[0], w, Rational(1), target);
      bool leave = true;
      for (const Witness* wv : ties) leave = leave && compound_leaves(pose, seg, *wv);
      if (!leave) continue;
      ++st.candidates;
      if (auto out = shorten_until_certified(pose, cf_i, std::move(seg))) return out;
    }
    return std::nullopt;
  }

  // The compound turn about (A, B) from `pose` with the translation solved from the target's
  // equalities (across the freedom `free`) and the first-order translation rate `rate0` +
  // Σ x[off + j] free_j. None when D(σ) t(σ) is not a polynomial of degree at most 4.
  std::optional<Path_segment> compound_segment(const Pose& pose, const Contact_formation& target,
                                               const std::optional<Translation_set>& at_pose, const std::vector<Vec3>& free,
                                               const Vec3& A, const Vec3& B, const Vec3& rate0,
                                               const std::vector<Rational>& x, std::size_t off) {
    const Vec3 t0 = pose.translation();
    // The exact family: the translation set at σ = 0, ..., 6, across the freedom.
    Solved_family fam;
    std::array<std::vector<Rational>, 3> ys;
    for (int i = 0; i <= 6; ++i) {
      const Rational si(i);
      const auto set = i == 0 ? at_pose : translations_at(s, target, compound_step(A, B, si, pose.rotation()));
      if (!set) return std::nullopt;
      const auto xi = point_across(*set, free, t0);
      if (!xi) return std::nullopt;
      const Vec3 y = *xi * compound_den(A, B, si);
      for (int c = 0; c < 3; ++c) ys[static_cast<std::size_t>(c)].push_back(y[c]);
    }
    for (std::size_t c = 0; c < 3; ++c) {
      const std::vector<Rational> first(ys[c].begin(), ys[c].begin() + 5);
      fam.Np[c] = through_integers(first);
      if (eval_at(fam.Np[c], Rational(5)) != ys[c][5] || eval_at(fam.Np[c], Rational(6)) != ys[c][6]) return std::nullopt;
    }
    Vec3 rate = rate0;
    for (std::size_t j = 0; j < free.size(); ++j) rate += x[off + j] * free[j];
    const Vec3 w = rate - fam.rate();
    // N(σ) = N_p(σ) + D(σ)(cc + σ w), cc = t₀ − N_p(0) (zero when the pose keeps the
    // target's equalities).
    const Rational a2 = dot(A, A), b2 = dot(B, B);
    const Coeffs D{1, 0, a2 + b2, 0, a2 * b2};
    Path_segment seg;
    seg.axis = A;
    seg.inner_axis = B;
    seg.length = 1;
    seg.cf = target;
    for (int c = 0; c < 3; ++c) {
      const Coeffs& np = fam.Np[static_cast<std::size_t>(c)];
      const Rational cc = t0[c] - np[0];
      Coeffs nn(6, Rational(0));
      for (std::size_t i = 0; i < np.size(); ++i) nn[i] += np[i];
      for (std::size_t i = 0; i < D.size(); ++i) {
        nn[i] += D[i] * cc;
        nn[i + 1] += D[i] * w[c];
      }
      while (nn.size() > 1 && sgn(nn.back()) == 0) nn.pop_back();
      seg.t[static_cast<std::size_t>(c)] = std::move(nn);
    }
    return seg;
  }

  std::optional<Path_segment> transition(const Pose& pose, const Contact_formation& cf_i, const Contact_formation& target) {
    // A transition with CF_j on all of (0, S] needs CF_j's element pairs to meet (closed) at
    // its start, by continuity; when one does not, only reaching the boundary can work here.
    const bool adjacent = std::all_of(target.pcs().begin(), target.pcs().end(),
                                      [&](const Principal_contact& pc) { return is_valid(s.A, s.B, pc, pose); });
    std::vector<Witness> breaking;
    // Families D and E's witnesses, made when one of them gets to its LP.
    std::optional<std::vector<Witness>> per_face;
    const std::function<const std::vector<Witness>&()> witnesses = [&]() -> const std::vector<Witness>& {
      if (!per_face) per_face = breaking_witnesses(s, pose, target, false, true);
      return *per_face;
    };
    if (only_compound) {
      if (!adjacent) return std::nullopt;
      return family_d(pose, cf_i, target, witnesses);
    }
    std::vector<Vec3> axes;
    if (adjacent) {
      breaking = breaking_witnesses(s, pose, target);
      axes = candidate_directions(pose, target);
      if (auto seg = family_a(pose, cf_i, target, breaking, axes)) return seg;
      if (auto seg = family_b(pose, cf_i, target, breaking, axes)) return seg;
      if (auto seg = family_c(pose, cf_i, target, breaking)) return seg;
    }
    if (auto seg = reach(pose, cf_i, target)) return seg;
    if (!adjacent) return std::nullopt;
    if (opt.compound_turns)
      if (auto seg = family_d(pose, cf_i, target, witnesses)) return seg;
    if (opt.second_order_turns) {
      if (auto seg = family_e(pose, cf_i, target, witnesses)) return seg;
      // Family C again on the per-face witnesses: a vertex at a concave corner of B that a
      // target PC keeps on one wall (its pair counts as kept) must still leave the others.
      if (!witnesses().empty())
        if (auto seg = family_c(pose, cf_i, target, witnesses())) return seg;
    }
    // Last, family A's coupled turns (the target's equalities turning with the body): after
    // every other family, so that a transition the others find keeps its simpler motion
    // (and its end pose, which later searches start from).
    if (opt.coupled_turns) return family_a(pose, cf_i, target, breaking, axes, true);
    return std::nullopt;
  }

  // Reaching the boundary of CF_i's region where CF_j holds (v-f to v-e: the vertex slides
  // onto the face's edge): a translation, within CF_i's equalities, to the nearest
  // translation at which the equalities of CF_i and CF_j all hold; CF_i on (0, S), CF_j at S.
  std::optional<Path_segment> reach(const Pose& pose, const Contact_formation& cf_i, const Contact_formation& target) {
    if (target.empty()) return std::nullopt;
    std::vector<Principal_contact> both = cf_i.pcs();
    both.insert(both.end(), target.pcs().begin(), target.pcs().end());
    const auto set = translations_at(s, Contact_formation(both), pose.rotation());
    if (!set) return std::nullopt;
    const Vec3 there = set->point + project(pose.translation() - set->point, set->directions);
    if (there == pose.translation()) return std::nullopt;
    // Necessary, and far cheaper than certify(): target at the end, CF_i half way.
    {
      const Detect_result end = detect(s.A, s.B, Pose(pose.rotation(), there));
      if (end.status != Detect_status::contact || end.cf != target) return std::nullopt;
      const Detect_result mid = detect(s.A, s.B, Pose(pose.rotation(), (pose.translation() + there) / Rational(2)));
      if (mid.status != Detect_status::contact || mid.cf != cf_i) return std::nullopt;
    }
    ++st.candidates;
    Contact_path p;
    p.start = pose;
    p.start_cf = cf_i;
    p.segments.push_back(translation_segment(pose, there - pose.translation(), Rational(1), cf_i, target));
    ++st.certifications;
    if (!certify(s.A, s.B, p, &st.certify).certified) return std::nullopt;
    return p.segments.back();
  }
};

// A point of element r of p (body frame): the vertex, the edge's midpoint, a face interior point.
Vec3 representative(const Polyhedron& p, const std::vector<Vec3>& interiors, const Element_ref& r) {
  switch (r.kind) {
    case Element_kind::vertex: return p.vertex(r.index).point;
    case Element_kind::edge: return (p.edge_source(r.index) + p.edge_target(r.index)) / Rational(2);
    case Element_kind::face: return interiors[static_cast<std::size_t>(r.index)];
  }
  return Vec3();
}

// A basis of the null space of rows (6 columns), exact (Gauss–Jordan over Q).
std::vector<std::array<Rational, 6>> null_space(std::vector<std::array<Rational, 6>> m) {
  const std::vector<int> pivot_col = internal::reduce_rows(m, 6);
  std::vector<std::array<Rational, 6>> basis;
  for (int free = 0; free < 6; ++free) {
    if (std::find(pivot_col.begin(), pivot_col.end(), free) != pivot_col.end()) continue;
    std::array<Rational, 6> v{};
    v[static_cast<std::size_t>(free)] = 1;
    for (std::size_t i = 0; i < pivot_col.size(); ++i) v[static_cast<std::size_t>(pivot_col[i])] = -m[i][static_cast<std::size_t>(free)];
    basis.push_back(v);
  }
  return basis;
}

// max c·μ s.t. rows·μ ≥ 0, |μ_j| ≤ 1 (exact); > 0 iff some μ in the cone has c·μ > 0.
Rational max_in_cone(const std::vector<std::vector<Rational>>& rows, const std::vector<Rational>& c) {
  const std::size_t n = c.size();
  Program lp(CGAL::LARGER, true, -1, true, 1);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    Integer L = 1;
    for (const auto& x : rows[i]) mpz_lcm(L.get_mpz_t(), L.get_mpz_t(), x.get_den_mpz_t());
    for (std::size_t j = 0; j < n; ++j) lp.set_a(static_cast<int>(j), static_cast<int>(i), gz(Integer(Rational(rows[i][j] * L))));
    lp.set_b(static_cast<int>(i), CGAL::Gmpz(0));
  }
  Integer L = 1;
  for (const auto& x : c) mpz_lcm(L.get_mpz_t(), L.get_mpz_t(), x.get_den_mpz_t());
  for (std::size_t j = 0; j < n; ++j) lp.set_c(static_cast<int>(j), gz(Integer(Rational(-c[j] * L))));
  const Solution sol = CGAL::solve_linear_program(lp, CGAL::Gmpzf());
  if (!sol.is_optimal()) throw Internal_error("relax: the cone LP is not optimal (it is bounded and feasible)");
  return -to_rational(sol.objective_value()) / L;
}

// Whether the cone {ξ ∈ ker J(target) : g_i·V_i(ξ) ≥ 0 for every exact breaking witness} is
// {0} (V_i(ξ) = ω × p_i + v for the world twist ξ = (ω, v)).
bool first_order_blocked(const Scene& s, const Pose& pose, const Contact_formation& target, Relax_stats& st) {
  std::vector<std::array<Rational, 6>> J;
  for (const auto& pc : target.pcs())
    for (const auto& row : jacobian_rows(s.pa, s.pb, pc, pose))
      J.push_back({row[0].x, row[0].y, row[0].z, row[1].x, row[1].y, row[1].z});
  const auto Z = null_space(J);
  if (Z.empty()) return true;
  // Exact witnesses only: v-f, f-v, e-e-cross touching pairs that target does not keep.
  const std::vector<Witness> ws = breaking_witnesses(s, pose, target, true);
  std::vector<std::vector<Rational>> rows;
  for (const auto& w : ws) {
    if (w.normal.is_zero()) continue;
    const Vec3 pg = cross(w.point, w.normal);  // (p × g)·ω + g·v
    std::vector<Rational> r;
    for (const auto& z : Z) r.push_back(pg.x * z[0] + pg.y * z[1] + pg.z * z[2] + w.normal.x * z[3] + w.normal.y * z[4] + w.normal.z * z[5]);
    rows.push_back(std::move(r));
  }
  // A nonzero member of the cone shows it at once: ±e_j when every row's j-th entry has
  // that sign or is 0 (no row: every direction). Else the LPs decide.
  for (std::size_t j = 0; j < Z.size(); ++j) {
    bool up = true, down = true;
    for (const auto& r : rows) {
      const int g = sgn(r[j]);
      up = up && g >= 0;
      down = down && g <= 0;
    }
    if (up || down) return false;
  }
  for (std::size_t j = 0; j < Z.size(); ++j)
    for (int sense : {1, -1}) {
      std::vector<Rational> c(Z.size(), Rational(0));
      c[j] = sense;
      ++st.lps;
      if (sgn(max_in_cone(rows, c)) > 0) return false;
    }
  return true;
}

// A target whose orientation equalities fix the rotation (orientation_fixed: rank 3, so the
// pose's R is an isolated solution of them), from a one-pose region: every motion within the
// target from the pose keeps R, so it is a translation t(σ) → 0. At fixed R each exact breaking
// witness's gap is linear in t (a vertex against an open face plane, two crossing open edges
// along their common normal): g·t > 0 separates it, g·t = 0 keeps it touching (the target
// does not keep it, so the pose is not in the target), g·t < 0 penetrates (see Witness). The
// target's translational equalities at R are linear too: t ∈ K = {t : j_v·t = 0}. So the
// target is next to the pose only if some t ∈ K has g_i·t > 0 for every witness, a strict
// homogeneous system; true here when none exists (no witness: nothing is proved).
bool translation_blocked(const Scene& s, const Pose& pose, const Contact_formation& target, Relax_stats& st) {
  if (!orientation_fixed(s.pa, s.pb, target, pose)) return false;
  const std::vector<Witness> ws = breaking_witnesses(s, pose, target, true);
  if (ws.empty()) return false;
  std::vector<std::array<Rational, 6>> J;
  for (const auto& pc : target.pcs())
    for (const auto& row : jacobian_rows(s.pa, s.pb, pc, pose)) J.push_back({row[1].x, row[1].y, row[1].z, 0, 0, 0});
  // K's basis: the null space's vectors with a zero ω part (the last three coordinates
  // are free and unconstrained here, so they come out as unit vectors of their own).
  std::vector<Vec3> Z;
  for (const auto& z : null_space(J))
    if (sgn(z[3]) == 0 && sgn(z[4]) == 0 && sgn(z[5]) == 0) Z.push_back(Vec3(z[0], z[1], z[2]));
  if (Z.empty()) return true;  // t = 0 only, where every witness still touches
  // max δ s.t. g_i·(Σ x_j z_j) − δ ≥ 0, |x_j| ≤ 1, |δ| ≤ 1: strictly feasible iff δ* > 0.
  std::vector<std::vector<Rational>> rows;
  for (const auto& w : ws) {
    std::vector<Rational> r;
    for (const auto& z : Z) r.push_back(dot(w.normal, z));
    r.push_back(Rational(-1));
    rows.push_back(std::move(r));
  }
  std::vector<Rational> c(Z.size() + 1, Rational(0));
  c.back() = 1;
  ++st.lps;
  return sgn(max_in_cone(rows, c)) <= 0;
}

}  // namespace

const char* to_string(Relax_status s) {
  switch (s) {
    case Relax_status::found: return "found";
    case Relax_status::proved_infeasible: return "proved_infeasible";
    case Relax_status::not_found: return "not_found";
  }
  return "?";
}

struct Relax_start::Impl {
  Scene s;
  Pose pose;
  Detect_result d;
  Lcn_test is_lcn;  // whether a target is an LCN CF of CF_i (every relaxation checks its own)
  int dof_i = 0;
  bool rotation_fixed = false;  // CF_i's region has one rotation (DOF 0, or orientation rank 3)
  Impl(const Contact_body& a, const Contact_body& b, const Pose& p)
      : s(a, b), pose(p), d(detect(a, b, p)), is_lcn(s.pa, s.pb, d.cf) {
    if (d.status != Detect_status::contact)
      throw Input_error("relax: A is " + std::string(to_string(d.status)) + " at pose '" + to_string(pose) +
                        "' (it must be in contact: the start of a relaxation is a contact state)");
    dof_i = cstate::dof(s.pa, s.pb, d.cf, pose);
    rotation_fixed = dof_i == 0 || orientation_fixed(s.pa, s.pb, d.cf, pose);
    s.cached_touching = internal::touching_pairs(a, b, pose);
    s.cached_pose = pose;
  }

  // The reconfiguration turns within CF_i (relax, step 3): about each keeping axis of CF_i
  // (B's normals when any axis keeps them), a quarter turn and a turn of tan(θ/2) = 1/4 each
  // way (|k| within 2^-7 of 1: near_unit), the translation solved from CF_i's equalities;
  // `keeps` when detect() gives CF_i at the end. They do not depend on the target, so every
  // relaxation from this start shares them (made at the first that needs them).
  struct Turn {
    Path_segment seg;
    Pose there;
    bool keeps = false;
  };
  const std::vector<Turn>& turns() const {
    const std::lock_guard<std::mutex> lock(turns_mutex);
    if (turns_) return *turns_;
    const Contact_formation& cf_i = d.cf;
    const Keeping_axes K = keeping_axes(s.pa, s.pb, cf_i, pose);
    std::vector<Vec3> axes;
    if (K.any)
      for (const auto& pc : cf_i.pcs())
        for (int f : s.pb.incident_faces(pc.b_ref())) add_direction(axes, s.normal_b(f));
    else
      axes = covariant_axes(s, pose, cf_i, K);
    const std::vector<Vec3> cands = basis_vectors(s, {&cf_i});
    std::vector<Turn> out;
    for (const auto& k0 : axes) {
      const auto fam = solved_family(s, cf_i, pose, k0, cands);
      if (!fam) continue;
      for (const Rational& turn : {Rational(1), Rational(-1), Rational(1, 4), Rational(-1, 4)}) {
        Turn t;
        t.seg = family_a_segment(pose, k0, *fam, turn, Vec3(), Rational(1), cf_i);
        t.there = traversal_end(pose, t.seg);
        const Detect_result dd = detect(s.A, s.B, t.there);
        t.keeps = dd.status == Detect_status::contact && dd.cf == cf_i;
        out.push_back(std::move(t));
      }
    }
    turns_ = std::move(out);
    return *turns_;
  }

 private:
  mutable std::mutex turns_mutex;
  mutable std::optional<std::vector<Turn>> turns_;
};

Relax_start::Relax_start(const Contact_body& a, const Contact_body& b, const Pose& pose)
    : impl_(std::make_shared<const Impl>(a, b, pose)) {}
const Pose& Relax_start::pose() const { return impl_->pose; }
const Contact_formation& Relax_start::cf() const { return impl_->d.cf; }
int Relax_start::dof() const { return impl_->dof_i; }

Relax_result relax(const Contact_body& a, const Contact_body& b, const Pose& pose, const Contact_formation& target,
                   const Relax_options& options) {
  return relax(Relax_start(a, b, pose), target, options);
}

Relax_result relax(const Relax_start& start, const Contact_formation& target, const Relax_options& options) {
  const Scene& s = start.impl().s;
  const Contact_body& a = s.A;
  const Contact_body& b = s.B;
  const Pose& pose = start.impl().pose;
  const int dof_i = start.impl().dof_i;
  const Contact_formation& cf_i = start.impl().d.cf;
  if (!target.empty() && !start.impl().is_lcn(target))
    throw Input_error("relax: '" + to_string(target) + "' is not an LCN CF of the CF at the pose, '" + to_string(cf_i) + "'");
  Relax_result out;
  for (const auto& pc : target.pcs())
    if (auto why = convexity_conflict(s.pa, s.pb, pc)) {
      out.status = Relax_status::proved_infeasible;
      out.reason = "the PC " + to_string(pc) + " cannot hold without penetration: " + *why;
      return out;
    }
  // Kept-contact heights (height_conflict): CF_i's PCs bound, on its whole region and its
  // closure, where the elements of a PC new in CF_j can be; a transition starts where they
  // meet.
  for (const auto& pc : target.pcs())
    if (!cf_i.contains(pc))
      if (auto why = height_conflict(s.pa, s.pb, cf_i, pc)) {
        out.status = Relax_status::proved_infeasible;
        out.reason = *why;
        return out;
      }
  // Orientation compatibility (constraints.hpp): a PC of CF_j that the rotations CF_j allows
  // next to CF_i's region keep dominated.
  if (!target.empty())
    if (auto why = orientation_conflict(s.pa, s.pb, target, pose.rotation(), start.impl().rotation_fixed)) {
      out.status = Relax_status::proved_infeasible;
      out.reason = *why;
      return out;
    }
  // An isolated start region next to an isolated target: when CF_i's equalities leave no
  // freedom (DOF 0: the Jacobian has rank 6, so the pose is an isolated solution and CF_i's
  // region is this one pose) and CF_j's equalities — which hold wherever CF_i's do, CF_j
  // relaxing CF_i — have rank 6 too, every pose of CF_j near the region satisfies them only
  // at the pose itself, whose CF is CF_i: no motion reaches CF_j from the region.
  if (!target.empty() && dof_i == 0 && dof(s.pa, s.pb, target, pose) == 0) {
    out.status = Relax_status::proved_infeasible;
    out.reason = "'" + to_string(cf_i) + "' has DOF 0 (its region is this one pose) and the equalities of '" +
                 to_string(target) + "' have rank 6 there too: their only solution near the pose is the pose itself";
    return out;
  }
  // First order from a one-pose region: every motion that keeps CF_j's equalities leaves
  // the pose along a direction ξ ≠ 0 of ker J (J: CF_j's Jacobian; the leading derivative
  // of any curve in CF_j's equality set lies there). When every such ξ makes some breaking
  // contact (a vertex in an open face, a face on a vertex, two crossing open edges) move
  // into the other body at first order (rate g·V(ξ) < 0), no motion reaches CF_j; with
  // CF_i's region being this pose (DOF 0), CF_j is not next to it at all.
  if (!target.empty() && dof_i == 0 && first_order_blocked(s, pose, target, out.stats)) {
    out.status = Relax_status::proved_infeasible;
    out.reason = "'" + to_string(cf_i) + "' has DOF 0 (its region is this one pose) and every first-order motion "
                 "keeping the equalities of '" + to_string(target) + "' drives a breaking contact into penetration";
    return out;
  }
  if (!target.empty() && dof_i == 0 && translation_blocked(s, pose, target, out.stats)) {
    out.status = Relax_status::proved_infeasible;
    out.reason = "'" + to_string(cf_i) + "' has DOF 0 (its region is this one pose) and the orientation equalities of '" +
                 to_string(target) + "' fix the rotation, so a motion into it is a translation; no translation keeping "
                 "its equalities moves every breaking contact apart (each would stay touching or penetrate)";
    return out;
  }
  // Beyond the search's motions: every transition the search proposes turns about one fixed
  // axis (translating as it likes) from the pose's rotation — from the pose, or after
  // translations within CF_i — or from the rotation at the end of one of the reconfiguration
  // turns that keep CF_i. When no such motion can hold CF_j at any of those rotations
  // (fixed_turn_conflict), the search would not find it: not found without a search (the
  // same answer), and nothing proved about CF_j.
  // Compound turns (family D) hold an e-f or f-e PC of CF_j about a moving axis: beyond
  // fixed_turn_conflict's reach, so such targets are searched.
  const bool compound = options.compound_turns && std::any_of(target.pcs().begin(), target.pcs().end(), [](const Principal_contact& pc) {
                          return pc.type == Pc_type::e_f || pc.type == Pc_type::f_e;
                        });
  bool only_compound = false;
  std::string fixed_turns_why;  // only_compound: why no turn about a fixed axis holds the target
  if (options.skip_out_of_reach && !target.empty()) {
    std::string why;
    bool out_of_reach = true;
    std::vector<Quaternion> rotations{pose.rotation()};
    for (std::size_t k = 0; k < rotations.size() && out_of_reach; ++k) {
      const auto c = fixed_turn_conflict(s.pa, s.pb, target, rotations[k]);
      if (!c) out_of_reach = false;
      else if (why.empty()) why = *c;
      if (k == 0 && out_of_reach)
        for (const auto& turn : start.impl().turns())
          if (turn.keeps && std::find(rotations.begin(), rotations.end(), turn.there.rotation()) == rotations.end())
            rotations.push_back(turn.there.rotation());
    }
    const std::string fixed = "no turn about a fixed axis from the pose's rotation" +
                              std::string(rotations.size() > 1 ? " or a reconfiguration turn's" : "") + " holds '" +
                              to_string(target) + "'";
    if (out_of_reach && compound) {
      only_compound = true;  // the search below tries compound turns only
      fixed_turns_why = fixed + " (" + why + ")";
    } else if (out_of_reach) {
      out.status = Relax_status::not_found;
      out.out_of_reach = true;
      out.reason = fixed + " (the search's motions; a turn about a moving axis may): " + why;
      return out;
    }
  }
  Search search{s, options, out.stats, only_compound};
  auto finish = [&](Contact_path path) {
    out.status = Relax_status::found;
    out.reached = segment_start_poses(path).back();
    out.reached_cf = target;
    out.path = std::move(path);
  };
  // 1. From the pose itself.
  if (auto seg = search.transition(pose, cf_i, target)) {
    Contact_path p;
    p.start = pose;
    p.start_cf = cf_i;
    p.segments.push_back(std::move(*seg));
    finish(std::move(p));
    return out;
  }
  // 2. Reconfiguration within CF_i: translations in CF_i's freedom that bring the elements of
  // a target PC that do not touch yet together (exact fractions first, then seeded random
  // ones), each certified, then the transition from there. 3. The same after a rotation
  // within CF_i about one of its keeping axes (quarter, half and smaller turns), which turns
  // parallel edges into crossing ones and back.
  std::mt19937_64 rng(options.seed);
  int tried = 0;
  // Tries translations from `from` (reached by `prefix`, a certified CF_i path from `pose`).
  auto by_translation = [&](const Pose& from, const Contact_path& prefix, bool transition_here, int budget) -> bool {
    // `prefix` is not certified yet: it is certified with the move that follows it, once a
    // transition from the end of the move has been found (failures stay cheap).
    if (transition_here && !prefix.segments.empty()) {
      if (auto seg = search.transition(from, cf_i, target)) {
        ++out.stats.certifications;
        if (certify(a, b, prefix, &out.stats.certify).certified) {
          Contact_path p = prefix;
          p.segments.push_back(std::move(*seg));
          out.reconfigured = true;
          finish(std::move(p));
          return true;
        }
        return false;  // the turn itself leaves CF_i: nothing from here
      }
    }
    const auto touching = s.touching(from);
    const auto free = translations_at(s, cf_i, from.rotation());
    std::vector<Vec3> moves;
    if (free && !free->directions.empty())
      for (const auto& pc : target.pcs()) {
        if (std::find(touching.begin(), touching.end(), pc) != touching.end()) continue;
        const Vec3 want = representative(s.pb, s.interiors_b, pc.b_ref()) -
                          from.apply(representative(s.pa, s.interiors_a, pc.a_ref()));
        const Vec3 dproj = project(want, free->directions);
        if (!dproj.is_zero()) moves.push_back(dproj);
      }
    std::vector<Rational> fractions{Rational(1), Rational(3, 4), Rational(1, 2), Rational(7, 8), Rational(5, 8),
                                    Rational(1, 4), Rational(9, 8), Rational(3, 2)};
    while (static_cast<int>(fractions.size()) < options.reconfiguration_targets)
      fractions.push_back(Rational(static_cast<long>(rng() % 4096) + 1, 2048));
    for (const auto& mv : moves)
      for (const auto& f : fractions) {
        if (budget-- <= 0) return false;
        ++tried;
        ++out.stats.reconfigurations_tried;
        const Vec3 dt = f * mv;
        const Pose there(from.rotation(), from.translation() + dt);
        const Detect_result dd = detect(a, b, there);
        if (dd.status != Detect_status::contact || dd.cf != cf_i) continue;
        // The transition from there first (its failures are cheap: probes), then the move.
        auto seg = search.transition(there, cf_i, target);
        if (!seg) continue;
        Contact_path p = prefix;
        p.segments.push_back(translation_segment(from, dt, Rational(1), cf_i));
        ++out.stats.certifications;
        if (!certify(a, b, p, &out.stats.certify).certified) continue;
        p.segments.push_back(std::move(*seg));
        out.reconfigured = true;
        finish(std::move(p));
        return true;
      }
    return false;
  };
  const Contact_path empty{pose, cf_i, {}};
  if (by_translation(pose, empty, false, options.reconfiguration_targets)) return out;
  {
    // One budget for the translations, one for the turns: each keeping turn is followed by
    // the transition from there and up to four translations while the turns' budget lasts,
    // and by two at least, so that every sense and size of turn is tried — a cube edge lying
    // on a table, to end on one table corner alone, must turn one way first, and the other
    // way for the diagonally opposite corners.
    const int budget = options.reconfiguration_targets;
    if (budget > 0)
      for (const auto& turn : start.impl().turns()) {
        ++tried;
        ++out.stats.reconfigurations_tried;
        if (!turn.keeps) continue;
        Contact_path p = empty;
        p.segments.push_back(turn.seg);
        // From the turned pose: the transition, then its translations; the turn is certified
        // with whatever follows it.
        const int left = 2 * budget - tried;
        if (by_translation(turn.there, p, true, std::max(std::min(left, 4), std::min(2, budget)))) return out;
      }
  }
  out.status = Relax_status::not_found;
  const std::string counts = " from the pose (" + std::to_string(out.stats.candidates) + " candidate motions, " +
                             std::to_string(out.stats.lps) + " LPs) nor after " +
                             std::to_string(out.stats.reconfigurations_tried) + " reconfiguration targets within '" +
                             to_string(cf_i) + "'";
  if (only_compound) out.reason = fixed_turns_why + ", and no certified compound turn reaches it" + counts;
  else out.reason = "no certified transition to '" + to_string(target) + "'" + counts;
  return out;
}

namespace {

// ---- connect for one-PC CFs: a contact point kept on both elements -------------------------

// A contact point of pc at the pose: the world point and the material point of A there.
struct Anchor {
  Vec3 world, material;
};

// One point of the PC's contact (a vertex of either element, the crossing of two edges) or,
// for line and face contacts, a point that keeps the contact's line or plane: a point of A's
// element (f-f, e-f) or of B's edge (f-e, e-e-touch). Interpolating two anchors linearly, in
// A's frame and in the world, keeps it on both elements' lines or planes (they are convex).
std::optional<Anchor> anchor_of(const Scene& s, const Principal_contact& pc, const Pose& pose) {
  const Element_ref ra = pc.a_ref(), rb = pc.b_ref();
  const Pose inv = pose.inverse();
  if (ra.kind == Element_kind::vertex) {
    const Vec3 x = s.pa.vertex(ra.index).point;
    return Anchor{pose.apply(x), x};
  }
  if (rb.kind == Element_kind::vertex) {
    const Vec3& c = s.pb.vertex(rb.index).point;
    return Anchor{c, inv.apply(c)};
  }
  switch (pc.type) {
    case Pc_type::e_e_cross: {
      const Vec3 pA = pose.apply(s.pa.edge_source(pc.a)), uA = pose.apply_to_vector(s.pa.edge_direction(pc.a));
      const Vec3 pB = s.pb.edge_source(pc.b), uB = s.pb.edge_direction(pc.b);
      const Vec3 g = cross(uA, uB);
      const Rational den = dot(cross(uB, uA), g);
      if (sgn(den) == 0) return std::nullopt;
      const Vec3 c = pB + (dot(cross(pA - pB, uA), g) / den) * uB;
      return Anchor{c, inv.apply(c)};
    }
    case Pc_type::f_f: case Pc_type::e_f: {
      const Vec3 x = ra.kind == Element_kind::edge ? s.pa.edge_source(ra.index) : s.interiors_a[static_cast<std::size_t>(ra.index)];
      return Anchor{pose.apply(x), x};
    }
    case Pc_type::f_e: case Pc_type::e_e_touch: {
      const Vec3 c = s.pb.edge_source(rb.index);
      return Anchor{c, inv.apply(c)};
    }
    default: return std::nullopt;
  }
}

// The first step of a half turn about v: a quarter turn (about) about v, in the sense that
// B's element of pc orients covariantly (the quaternion's canonical sign and scale depend on
// the frame): v is turned to have a positive dot product with the first of the element's
// face normals and edges that is not orthogonal to it (they span the space).
Quaternion quarter_turn(const Scene& s, const Principal_contact& pc, Vec3 v) {
  std::vector<Vec3> orient;
  for (int f : s.pb.incident_faces(pc.b_ref())) orient.push_back(s.normal_b(f));
  const Element_ref rb = pc.b_ref();
  if (rb.kind == Element_kind::edge) orient.push_back(s.pb.edge_direction(rb.index));
  for (int e : rb.kind == Element_kind::vertex ? s.pb.vertex(rb.index).edges
                                               : (rb.kind == Element_kind::face ? s.pb.face(rb.index).edges : std::vector<int>{}))
    orient.push_back(s.pb.edge_direction(e));
  for (const Vec3& o : orient)
    if (const int d = sgn(dot(o, v)); d != 0) {
      if (d < 0) v = -v;
      break;
    }
  return unit_step(near_unit(v), Rational(1));
}

// Appends the Cayley steps from q to q2 (one step; two when the relative rotation is a half
// turn, which (1, σa) cannot reach at finite σ), each about a fixed axis.
void add_steps(const Scene& s, const Principal_contact& pc, std::vector<Quaternion>& out, const Quaternion& q,
               const Quaternion& q2) {
  const Quaternion rel = q2 * q.conjugate();
  if (rel.is_identity()) return;
  if (sgn(rel.w()) == 0) out.push_back(quarter_turn(s, pc, Vec3(Rational(rel.x()), Rational(rel.y()), Rational(rel.z()))) * q);
  out.push_back(q2);
}

// The orientations a one-PC CF's compliant rotation passes through from q0 to q1: with an
// orientation equality, first a turn about B's fixed vector that aligns A's constrained
// vector (e-f: about n_B, taking R0 u_A to R1 u_A; f-e: about u_B, taking R0 n_A to R1 n_A),
// then the rest, a turn about that aligned vector (which keeps it: e-f about R1 u_A, f-e
// about R1 n_A; f-f and e-e-touch need only this one, about n_B or u_B).
std::optional<std::vector<Quaternion>> one_pc_orientations(const Scene& s, const Principal_contact& pc, const Quaternion& q0,
                                                           const Quaternion& q1) {
  std::vector<Quaternion> steps;
  std::optional<Vec3> x_a, y_b;  // A's constrained vector; B's fixed axis of the first turn
  switch (pc.type) {
    case Pc_type::e_f: x_a = s.pa.edge_direction(pc.a); y_b = s.normal_b(pc.b); break;
    case Pc_type::f_e: x_a = s.units_a.normal(pc.a); y_b = near_unit(s.pb.edge_direction(pc.b)); break;
    case Pc_type::f_f: case Pc_type::e_e_touch: {
      const Quaternion rel = q1 * q0.conjugate();
      const Vec3 axis(Rational(rel.x()), Rational(rel.y()), Rational(rel.z()));
      const Vec3 keep = pc.type == Pc_type::f_f ? s.pb.face(pc.b).normal : s.pb.edge_direction(pc.b);
      if (!axis.is_zero() && !parallel(axis, keep)) return std::nullopt;  // other components
      add_steps(s, pc, steps, q0, q1);
      return steps;
    }
    default: add_steps(s, pc, steps, q0, q1); return steps;
  }
  const Rotation_matrix R0(q0), R1(q1);
  const Vec3 u = R0.apply(*x_a), v = R1.apply(*x_a);
  Quaternion mid = q0;
  if (!parallel(u, v) || sgn(dot(u, v)) < 0) {
    const Vec3 c = cross(u, v);
    if (c.is_zero()) {  // a half turn about B's axis: two steps
      steps.push_back(unit_step(*y_b, Rational(1)) * q0);
      mid = Quaternion::from_rationals(Rational(0), y_b->x, y_b->y, y_b->z) * q0;
    } else {
      mid = Quaternion::from_rationals(dot(u, u) + dot(u, v), c.x, c.y, c.z) * q0;
    }
    steps.push_back(mid);
  }
  add_steps(s, pc, steps, mid, q1);
  return steps;
}

// connect() for a CF of one PC: the orientation steps above, the anchor turned with A in
// all but the last step, and moved linearly (in A's frame and in the world) in the last.
std::optional<Contact_path> connect_one_pc(const Scene& s, const Principal_contact& pc, const Contact_formation& cf,
                                           const Pose& from, const Pose& to, std::string& reason) {
  const auto a0 = anchor_of(s, pc, from), a1 = anchor_of(s, pc, to);
  const auto steps = one_pc_orientations(s, pc, from.rotation(), to.rotation());
  if (!a0 || !a1 || !steps) {
    reason = "the two poses turn the CF's orientation equalities differently (no compliant rotation joins them)";
    return std::nullopt;
  }
  Contact_path p{from, cf, {}};
  Pose cur = from;
  const std::size_t n = std::max<std::size_t>(steps->size(), 1);
  for (std::size_t i = 0; i < n; ++i) {
    const bool last = i + 1 == n;
    Vec3 axis;
    if (!steps->empty()) {
      const Quaternion rel = (*steps)[i] * cur.rotation().conjugate();
      if (!rel.is_identity())
        axis = Vec3(Rational(rel.x()), Rational(rel.y()), Rational(rel.z())) / Rational(rel.w());
    }
    const Vec3 w = last ? cur.apply_to_vector(a1->material - a0->material) : Vec3();
    const Vec3 d = last ? a1->world - a0->world : Vec3();
    if (axis.is_zero() && w == d) continue;  // nothing moves in this step
    p.segments.push_back(anchored_segment(cur, a0->world, axis, w, d, Rational(1), cf));
    cur = traversal_end(cur, p.segments.back());
  }
  if (cur != to) throw Internal_error("connect: the anchored path ends at '" + to_string(cur) + "', not at '" + to_string(to) + "'");
  return p;
}


// A waypoint for connect_one_pc when the direct path meets another contact: A turned about
// the anchor so that the sum of its element's outward normals points nearly against B's
// (the middle of the PC's free orientations, where other contacts are farthest). The turn's
// angle is proposed in floating point (a rational cosine-like weight); the waypoint is used
// only when detect() confirms the CF there and both halves certify.
std::optional<Pose> turned_waypoint(const Scene& s, const Principal_contact& pc, const Pose& pose) {
  const auto anchor = anchor_of(s, pc, pose);
  if (!anchor) return std::nullopt;
  const Vec3 u = pose.apply_to_vector(normal_sum(s.pa, s.units_a, pc.a_ref())), v = -normal_sum(s.pb, s.units_b, pc.b_ref());
  const Vec3 c = cross(u, v);
  if (c.is_zero()) return std::nullopt;
  const double norms = std::sqrt(to_double(dot(u, u)) * to_double(dot(v, v)));
  if (!(norms < 1e15)) return std::nullopt;  // a proposal only: not for huge normals
  const Rational w = Rational(static_cast<long>(std::floor(norms * 64))) / 64 + dot(u, v);
  if (sgn(w) <= 0) return std::nullopt;
  const Quaternion turn = Quaternion::from_rationals(w, c.x, c.y, c.z);
  const Pose rot(turn, Vec3());
  // x ↦ T(R x + t − c) + c: the anchor stays where it is.
  const Quaternion q = turn * pose.rotation();
  return Pose(q, rot.apply(pose.translation() - anchor->world) + anchor->world);
}

// The slid waypoints of connect() for a one-PC CF: pairs of poses (from + d₀, to + d₁) where
// d_E moves the anchor of pose E, within the CF's translation set at E's rotation, to (the
// projection of) a point of B's element: its representative point (an interior point, an
// edge's midpoint), then, for each of the element's vertices in id order, the point 3/4 of
// the way from the representative to it (a corner of a wall may have the room to turn
// that the wall's middle lacks). None when B's element is a vertex (nowhere to slide).
std::optional<std::vector<std::pair<Pose, Pose>>> slid_waypoints(const Scene& s, const Principal_contact& pc,
                                                                const Contact_formation& cf, const Pose& from,
                                                                const Pose& to) {
  const Element_ref rb = pc.b_ref();
  if (rb.kind == Element_kind::vertex) return std::nullopt;
  const Vec3 centre = representative(s.pb, s.interiors_b, rb);
  std::vector<Vec3> targets{centre};
  const std::vector<int> corners =
      rb.kind == Element_kind::face ? s.pb.face(rb.index).vertices
                                    : std::vector<int>{s.pb.edge(rb.index).vertices[0], s.pb.edge(rb.index).vertices[1]};
  for (int v : corners) targets.push_back(centre + Rational(3, 4) * (s.pb.vertex(v).point - centre));
  const auto a0 = anchor_of(s, pc, from), a1 = anchor_of(s, pc, to);
  const auto t0 = translations_at(s, cf, from.rotation()), t1 = translations_at(s, cf, to.rotation());
  if (!a0 || !a1 || !t0 || !t1 || t0->directions.empty() || t1->directions.empty()) return std::nullopt;
  std::vector<std::pair<Pose, Pose>> out;
  for (const Vec3& x : targets) {
    const Vec3 d0 = project(x - a0->world, t0->directions), d1 = project(x - a1->world, t1->directions);
    if (d0.is_zero() && d1.is_zero()) continue;
    out.emplace_back(Pose(from.rotation(), from.translation() + d0), Pose(to.rotation(), to.translation() + d1));
  }
  return out;
}

}  // namespace

bool orientation_fixed(const Polyhedron& a, const Polyhedron& b, const Contact_formation& cf, const Pose& pose) {
  std::vector<std::array<Vec3, 2>> rows;
  for (const auto& pc : cf.pcs())
    for (const auto& e : equalities(a, b, pc, pose).orientation)
      rows.push_back({cross(pose.apply_to_vector(e.a_vector), e.b_vector), Vec3()});
  return exact_rank(rows) == 3;
}

namespace {
// The vertices (body frame) whose convex hull is element r: the vertex, the edge's two ends,
// the face's outer loop.
std::vector<Vec3> hull_points(const Polyhedron& p, const Element_ref& r) {
  switch (r.kind) {
    case Element_kind::vertex: return {p.vertex(r.index).point};
    case Element_kind::edge: return {p.edge_source(r.index), p.edge_target(r.index)};
    case Element_kind::face: {
      std::vector<Vec3> out;
      for (int v : p.face(r.index).loops.at(0)) out.push_back(p.vertex(v).point);
      return out;
    }
  }
  return {};
}
}  // namespace

namespace {
// The LP of elements_can_meet: variables t (free; or s on the line t0 + s·d when `line`),
// then for each PC the weights λ of A's points and μ of B's (≥ 0). Rows per PC:
// Σ λ_i R a_i + t − Σ μ_j b_j = 0 (3), Σ λ = 1, Σ μ = 1. `objective` (−1, 0, +1) minimizes
// that multiple of s.
// The answer is read while the program lives (CGAL's solution refers to it).
struct Meet_answer {
  bool infeasible = false, optimal = false;
  Rational value;  // the objective at an optimum
};
Meet_answer meet_program(const Polyhedron& a, const Polyhedron& b, const std::vector<Principal_contact>& pcs,
                         const Quaternion& rotation, const std::optional<std::pair<Vec3, Vec3>>& line, int objective) {
  const Rotation_matrix R(rotation);
  Program lp(CGAL::EQUAL, true, 0, false, 0);
  const int tvars = line ? 1 : 3;
  for (int c = 0; c < tvars; ++c) lp.set_l(c, false);
  int var = tvars, row = 0;
  auto set_row = [&](int r, const std::vector<std::pair<int, Rational>>& terms, const Rational& rhs) {
    Integer L = rhs.get_den();
    for (const auto& [j, x] : terms) mpz_lcm(L.get_mpz_t(), L.get_mpz_t(), x.get_den_mpz_t());
    for (const auto& [j, x] : terms)
      if (sgn(x) != 0) lp.set_a(j, r, gz(Integer(Rational(x * L))));
    lp.set_b(r, gz(Integer(Rational(rhs * L))));
  };
  for (const auto& pc : pcs) {
    const auto pa = hull_points(a, pc.a_ref()), pb = hull_points(b, pc.b_ref());
    const int la = var, mb = var + static_cast<int>(pa.size());
    var = mb + static_cast<int>(pb.size());
    for (int c = 0; c < 3; ++c) {
      std::vector<std::pair<int, Rational>> terms;
      Rational rhs(0);
      if (line) {
        terms.emplace_back(0, line->second[c]);
        rhs = -line->first[c];
      } else {
        terms.emplace_back(c, Rational(1));
      }
      for (std::size_t i = 0; i < pa.size(); ++i) terms.emplace_back(la + static_cast<int>(i), R.apply(pa[i])[c]);
      for (std::size_t j = 0; j < pb.size(); ++j) terms.emplace_back(mb + static_cast<int>(j), -pb[j][c]);
      set_row(row++, terms, rhs);
    }
    std::vector<std::pair<int, Rational>> sa, sb;
    for (std::size_t i = 0; i < pa.size(); ++i) sa.emplace_back(la + static_cast<int>(i), Rational(1));
    for (std::size_t j = 0; j < pb.size(); ++j) sb.emplace_back(mb + static_cast<int>(j), Rational(1));
    set_row(row++, sa, Rational(1));
    set_row(row++, sb, Rational(1));
  }
  if (objective != 0) lp.set_c(0, CGAL::Gmpz(objective));
  const Solution sol = CGAL::solve_linear_program(lp, CGAL::Gmpzf());
  Meet_answer out;
  out.infeasible = sol.is_infeasible();
  out.optimal = sol.is_optimal();
  if (out.optimal) out.value = to_rational(sol.objective_value());
  return out;
}
}  // namespace

bool elements_can_meet(const Polyhedron& a, const Polyhedron& b, const std::vector<Principal_contact>& pcs,
                       const Quaternion& rotation) {
  if (pcs.empty()) return true;
  return !meet_program(a, b, pcs, rotation, std::nullopt, 0).infeasible;
}

Meet_range elements_meet_range(const Polyhedron& a, const Polyhedron& b, const std::vector<Principal_contact>& pcs,
                               const Quaternion& rotation, const Vec3& t0, const Vec3& d) {
  Meet_range out;
  const auto line = std::make_optional(std::make_pair(t0, d));
  const Meet_answer lo = meet_program(a, b, pcs, rotation, line, 1);
  if (lo.infeasible) return out;
  out.feasible = true;
  if (lo.optimal) out.lo = lo.value;
  const Meet_answer hi = meet_program(a, b, pcs, rotation, line, -1);
  if (hi.optimal) out.hi = -hi.value;
  return out;
}

namespace {
// The vertices of element r (a face: its boundary vertices, whose convex hull holds it).
std::vector<int> element_vertices(const Polyhedron& p, const Element_ref& r) {
  switch (r.kind) {
    case Element_kind::vertex: return {r.index};
    case Element_kind::edge: return {p.edge(r.index).vertices[0], p.edge(r.index).vertices[1]};
    case Element_kind::face: return p.face(r.index).vertices;
  }
  return {};
}
// [lo, hi] of n·x − c over element r's vertices (so over its convex hull).
std::pair<Rational, Rational> plane_values(const Polyhedron& p, const Element_ref& r, const Vec3& n, const Rational& c) {
  const std::vector<int> vs = element_vertices(p, r);
  std::pair<Rational, Rational> out;
  for (std::size_t i = 0; i < vs.size(); ++i) {
    const Rational v = dot(n, p.vertex(vs[i]).point) - c;
    if (i == 0 || v < out.first) out.first = v;
    if (i == 0 || v > out.second) out.second = v;
  }
  return out;
}
// The largest squared distance of element r's points from the point o, or from the line
// o + s·u when u ≠ 0 (both convex functions: the largest is at a vertex).
Rational max_squared_distance(const Polyhedron& p, const Element_ref& r, const Vec3& o, const Vec3& u) {
  Rational out = 0;
  for (int v : element_vertices(p, r)) {
    const Vec3 d = p.vertex(v).point - o;
    Rational d2 = dot(d, d);
    if (!u.is_zero()) {
      const Rational along = dot(d, u);
      d2 -= along * along / dot(u, u);
    }
    out = std::max(out, d2);
  }
  return out;
}
// sign(p·√P − q·√Q) for P, Q ≥ 0, exactly.
int sign_of_root_difference(const Rational& p, const Rational& P, const Rational& q, const Rational& Q) {
  const int sp = sgn(p) * sgn(P), sq = sgn(q) * sgn(Q);
  if (sp != sq) return sp > sq ? 1 : -1;
  if (sp == 0) return 0;
  return sp * sgn(Rational(p * p * P - q * q * Q));
}
std::string root_text(const Rational& x2) {
  if (mpz_perfect_square_p(x2.get_num_mpz_t()) && mpz_perfect_square_p(x2.get_den_mpz_t())) {
    Integer n, d;
    mpz_sqrt(n.get_mpz_t(), x2.get_num_mpz_t());
    mpz_sqrt(d.get_mpz_t(), x2.get_den_mpz_t());
    return to_string(Rational(n, d));
  }
  return "√(" + to_string(x2) + ")";
}
// " at height h" / " at heights [l, h]" for plane values [lo, hi] of a normal with |n|² = N.
std::string heights_text(const Rational& lo, const Rational& hi, const Rational& N) {
  if (lo == hi) return " at height " + (sgn(lo) < 0 ? "−" : std::string()) + root_text(lo * lo / N);
  auto one = [&](const Rational& x) { return (sgn(x) < 0 ? "−" : std::string()) + root_text(x * x / N); };
  return " at heights [" + one(lo) + ", " + one(hi) + "]";
}
}  // namespace

std::optional<std::string> height_conflict(const Polyhedron& a, const Polyhedron& b, const Contact_formation& cf,
                                           const Principal_contact& pc) {
  const Element_ref ra = pc.a_ref(), rb = pc.b_ref();
  for (const auto& k : cf.pcs()) {
    if (k.type == Pc_type::f_f) {
      const Face& fa = a.face(k.a);
      const Face& fb = b.face(k.b);
      // Heights above fb's plane times |n_b| (B's element), and times |n_a| (A's element,
      // from its body coordinates: off_a − n_a·x).
      const auto [b_lo, b_hi] = plane_values(b, rb, fb.normal, fb.offset);
      const auto [m_lo, m_hi] = plane_values(a, ra, fa.normal, fa.offset);  // n_a·x − off_a = −height·|n_a|
      const Rational a_lo = -m_hi, a_hi = -m_lo;
      const Rational Na = dot(fa.normal, fa.normal), Nb = dot(fb.normal, fb.normal);
      // A's element lies at heights [a_lo, a_hi] / |n_a|, B's at [b_lo, b_hi] / |n_b|; apart
      // when a_hi/|n_a| < b_lo/|n_b| (a_hi·|n_b| − b_lo·|n_a| < 0) or b_hi/|n_b| < a_lo/|n_a|.
      const bool below = sign_of_root_difference(a_hi, Nb, b_lo, Na) < 0;
      const bool above = sign_of_root_difference(a_lo, Nb, b_hi, Na) > 0;
      if (!below && !above) continue;
      return "the state's " + to_string(k) + " keeps every point of A at a height above the plane of " +
             to_string(Element_ref{Element_kind::face, k.b}) + " fixed by its body coordinates, and the elements of " +
             to_string(pc) + " lie at heights that do not overlap (" + to_string(ra) + heights_text(a_lo, a_hi, Na) +
             (below ? " below " : " above ") + to_string(rb) + heights_text(b_lo, b_hi, Nb) + ")";
    }
    // A point or line of one body kept in a plane of the other (v-f, e-f: A's vertex or edge
    // line in B's face plane; f-v, f-e: B's in A's): a point x of the first body is then no
    // farther from that plane than from the kept point or line (its distance from it, r,
    // does not change with the pose), so its element, all within r_max of it, lies within
    // r_max of the plane. The other element's distances from the plane are fixed (it belongs
    // to the plane's body): apart when all of them exceed r_max on one side.
    const bool a_kept = k.type == Pc_type::v_f || k.type == Pc_type::e_f;
    const bool b_kept = k.type == Pc_type::f_v || k.type == Pc_type::f_e;
    if (!a_kept && !b_kept) continue;
    const Polyhedron& moving = a_kept ? a : b;   // the body whose point or line is kept in the plane
    const Polyhedron& planar = a_kept ? b : a;   // the body of the face
    const Element_ref kept = a_kept ? k.a_ref() : k.b_ref();
    const Face& f = planar.face(a_kept ? k.b : k.a);
    const Element_ref near = a_kept ? ra : rb, fixed = a_kept ? rb : ra;
    const Vec3 o = kept.kind == Element_kind::vertex ? moving.vertex(kept.index).point : moving.edge_source(kept.index);
    const Vec3 u = kept.kind == Element_kind::vertex ? Vec3() : moving.edge_direction(kept.index);
    const Rational r2 = max_squared_distance(moving, near, o, u);
    const auto [lo, hi] = plane_values(planar, fixed, f.normal, f.offset);
    const Rational N = dot(f.normal, f.normal);
    // lo/√N > √r2, or hi/√N < −√r2.
    const bool beyond = sign_of_root_difference(lo, Rational(1), Rational(1), N * r2) > 0;
    const bool under = sign_of_root_difference(hi, Rational(1), Rational(-1), N * r2) < 0;
    if (!beyond && !under) continue;
    return "the state's " + to_string(k) + " keeps " + to_string(kept) + " in the plane of " + to_string(Element_ref{Element_kind::face, a_kept ? k.b : k.a}) +
           ", so no point of " + to_string(near) + " gets farther from that plane than " + root_text(r2) +
           " (its largest distance from " + to_string(kept) + "), and " + to_string(fixed) + " lies" +
           heights_text(lo, hi, N) + " from it: the elements of " + to_string(pc) + " cannot meet";
  }
  return std::nullopt;
}

namespace {
// A necessary condition of certify(), one detect() per segment: the segment's claimed CF at
// its midpoint, which the claim on the open segment covers. The first violation seen, or
// nothing (then certify() decides). Most failed candidates of connect() fail here — for a
// CF of several PCs, the anchored path of one PC breaks the others' contacts half way — at a
// small part of a certification's cost; a candidate it passes is certified as before.
std::optional<std::string> midpoint_violation(const Scene& s, const Contact_path& p, bool on = true) {
  if (!on) return std::nullopt;
  Pose from = p.start;
  for (std::size_t k = 0; k < p.segments.size(); ++k) {
    const Path_segment& seg = p.segments[k];
    const Segment_curve c = curve_from(from, seg);
    const Detect_result d = detect(s.A, s.B, c.at(c.length / 2));
    const Path_state found{d.status, d.cf};
    const Path_state claimed = seg.cf.empty() ? Path_state{Detect_status::separated, {}} : Path_state{Detect_status::contact, seg.cf};
    if (found != claimed)
      return "segment " + std::to_string(k) + " at its midpoint: claimed " + to_string(claimed) + ", found " +
             to_string(found);
    from = c.at(c.end_parameter());
  }
  return std::nullopt;
}
}  // namespace

Connect_result connect(const Contact_body& a, const Contact_body& b, const Pose& from, const Pose& to,
                       const Connect_options& options) {
  const Scene s(a, b);
  const Detect_result d0 = detect(a, b, from), d1 = detect(a, b, to);
  if (d0.status != d1.status || d0.cf != d1.cf)
    throw Input_error("connect: the two poses are in different states ('" + to_string(Path_state{d0.status, d0.cf}) +
                      "' and '" + to_string(Path_state{d1.status, d1.cf}) + "')");
  Connect_result out;
  if (from == to) {
    out.found = true;
    out.path = Contact_path{from, d0.cf, {}};
    return out;
  }
  if (d0.cf.size() == 1) {
    auto p = connect_one_pc(s, d0.cf.pcs().front(), d0.cf, from, to, out.reason);
    if (!p) return out;
    if (auto why = midpoint_violation(s, *p, options.midpoint_probe)) {
      out.reason = "the path keeping a contact point of the PC on both elements leaves the CF: " + *why;
    } else {
      const Certify_result r = certify(a, b, *p, &out.stats);
      if (r.certified) {
        out.found = true;
        out.path = std::move(*p);
        return out;
      }
      out.reason = "the path keeping a contact point of the PC on both elements leaves the CF: " + r.violation->message;
    }
    if (!options.waypoints) return out;
    // Through a waypoint turned towards the middle of the PC's free orientations, made at
    // either end.
    const Principal_contact& pc = d0.cf.pcs().front();
    for (const Pose* end : {&from, &to}) {
      const auto wp = turned_waypoint(s, pc, *end);
      if (!wp) continue;
      const Detect_result dw = detect(a, b, *wp);
      if (dw.status != Detect_status::contact || dw.cf != d0.cf) continue;
      std::string why;
      auto p1 = connect_one_pc(s, pc, d0.cf, from, *wp, why);
      auto p2 = connect_one_pc(s, pc, d0.cf, *wp, to, why);
      if (!p1 || !p2) continue;
      p1->segments.insert(p1->segments.end(), p2->segments.begin(), p2->segments.end());
      if (!midpoint_violation(s, *p1, options.midpoint_probe) && certify(a, b, *p1, &out.stats).certified) {
        out.found = true;
        out.path = std::move(*p1);
        out.reason.clear();
        return out;
      }
    }
    // Through two slid waypoints: each end translated within the CF (its translation set at
    // that rotation) so that the anchor moves towards a point inside B's element (its
    // interior point, an edge's midpoint), away from the element's boundary, where other
    // contacts begin (the cube's edge on a wall, turning near the floor); the turn happens
    // there, then the slide back. All of it claims the CF and is certified as one path.
    if (const auto slid = slid_waypoints(s, pc, d0.cf, from, to)) {
      for (const auto& [w0, w1] : *slid) {
        const Detect_result e0 = detect(a, b, w0), e1 = detect(a, b, w1);
        if (e0.status != Detect_status::contact || e0.cf != d0.cf || e1.status != Detect_status::contact || e1.cf != d0.cf)
          continue;
        std::string why;
        auto mid = connect_one_pc(s, pc, d0.cf, w0, w1, why);
        if (!mid) continue;
        Contact_path p{from, d0.cf, {}};
        if (w0 != from) p.segments.push_back(translation_segment(from, w0.translation() - from.translation(), Rational(1), d0.cf));
        p.segments.insert(p.segments.end(), mid->segments.begin(), mid->segments.end());
        if (w1 != to) p.segments.push_back(translation_segment(w1, to.translation() - w1.translation(), Rational(1), d0.cf));
        if (!midpoint_violation(s, p, options.midpoint_probe) && certify(a, b, p, &out.stats).certified) {
          out.found = true;
          out.path = std::move(p);
          out.reason.clear();
          return out;
        }
      }
    }
    return out;
  }
  // Several PCs: first the anchored path of each PC in turn, claiming the whole CF (it holds
  // when the rotation keeps the other PCs' equalities too, e.g. contacts on one plane turned
  // about its normal); then the solved family below.
  if (d0.cf.size() > 1 && to.rotation() != from.rotation()) {
    for (const auto& pc : d0.cf.pcs()) {
      std::string why;
      auto p = connect_one_pc(s, pc, d0.cf, from, to, why);
      if (!p || midpoint_violation(s, *p, options.midpoint_probe)) continue;
      if (certify(a, b, *p, &out.stats).certified) {
        out.found = true;
        out.path = std::move(*p);
        return out;
      }
    }
  }
  const Contact_formation& cf = d0.cf;
  // The rotation steps to try, each list a path of turns about fixed axes: for each PC that
  // carries orientation equalities, its compliant turns (one_pc_orientations: about B's
  // fixed vector, then about the aligned one), which keep its equalities and, when it is
  // the only such PC or the others turn alike, theirs; then the single turn of
  // q_to ⊗ conj(q_from) = (w, v): (1, v/w) when w ≠ 0, else two steps. Along each turn the
  // translation is solved from the CF's equalities, plus a straight move in their freedom.
  std::vector<std::vector<Quaternion>> candidates;
  for (const auto& pc : cf.pcs())
    if (!equalities(s.pa, s.pb, pc, from).orientation.empty())
      if (auto steps = one_pc_orientations(s, pc, from.rotation(), to.rotation()); steps && !steps->empty())
        if (std::find(candidates.begin(), candidates.end(), *steps) == candidates.end()) candidates.push_back(*steps);
  {
    const Quaternion rel = to.rotation() * from.rotation().conjugate();
    std::vector<Quaternion> direct;
    if (!rel.is_identity() && sgn(rel.w()) == 0) {
      const Vec3 v(Rational(rel.x()), Rational(rel.y()), Rational(rel.z()));
      direct.push_back((cf.empty() ? unit_step(near_unit(v), Rational(1)) : quarter_turn(s, cf.pcs().front(), v)) * from.rotation());
    }
    direct.push_back(to.rotation());
    if (std::find(candidates.begin(), candidates.end(), direct) == candidates.end()) candidates.push_back(direct);
  }
  out.reason = "the CF's equalities cannot be solved along the rotation (their coefficients change with it)";
  // The pose of cf at rotation q whose translation is the point of the CF's translation set
  // across the freedom from t (point_across, a covariant basis): a step's end or a waypoint.
  auto pose_across = [&](const Quaternion& q, const Vec3& t) -> std::optional<Pose> {
    const auto set = translations_at(s, cf, q);
    if (!set) return std::nullopt;
    const auto x = point_across(*set, covariant_basis(set->directions, basis_vectors(s, {&cf})), t);
    if (!x) return std::nullopt;
    return Pose(q, *x);
  };
  // The midpoint probe, then certify(): the found path, or the violation as the reason.
  auto accept = [&](Contact_path p, const std::string& why) {
    if (auto v = midpoint_violation(s, p, options.midpoint_probe)) {
      out.reason = why + *v;
      return false;
    }
    const Certify_result r = certify(a, b, p, &out.stats);
    if (!r.certified) {
      out.reason = why + r.violation->message;
      return false;
    }
    out.found = true;
    out.reason.clear();
    out.path = std::move(p);
    return true;
  };
  for (const auto& targets : candidates) {
    Contact_path p{from, cf, {}};
    Pose cur = from;
    bool built = true;
    for (std::size_t i = 0; i < targets.size() && built; ++i) {
      const bool last = i + 1 == targets.size();
      const Quaternion relq = targets[i] * cur.rotation().conjugate();
      Vec3 k;
      if (!relq.is_identity()) k = Vec3(Rational(relq.x()), Rational(relq.y()), Rational(relq.z())) / Rational(relq.w());
      const auto fam = solved_family(s, cf, cur, k, basis_vectors(s, {&cf}));
      if (!fam || !translations_at(s, cf, targets[i])) {
        built = false;
        break;
      }
      Path_segment seg = family_a_segment(cur, k, *fam, Rational(1), Vec3(), Rational(1), cf);
      const Pose reached = traversal_end(cur, seg);
      const Vec3 e = (last ? to.translation() : reached.translation()) - reached.translation();
      // Add σ·e·(1 + σ²|k|²) to N (a straight move in the translation freedom, at unit speed).
      const Rational k2 = dot(k, k);
      for (int c = 0; c < 3; ++c) {
        auto& n = seg.t[static_cast<std::size_t>(c)];
        n.resize(std::max<std::size_t>(n.size(), 4), Rational(0));
        n[1] += e[c];
        n[3] += k2 * e[c];
        while (n.size() > 1 && sgn(n.back()) == 0) n.pop_back();
      }
      p.segments.push_back(std::move(seg));
      cur = traversal_end(cur, p.segments.back());
    }
    if (built && accept(std::move(p), "the straight-line path in the CF's parameterization leaves the CF: ")) return out;
  }
  // Coupled turns: the same rotation steps, the translation solved from all of the CF's
  // equalities along each (coupled_segment) — for the CFs whose equalities turn with the
  // body (a crossing of edges with a vertex on a face, ...), where the straight line above
  // cannot be solved. A step's end translation is the point of the CF's translation set at
  // its rotation across the freedom from the current one (point_across, covariant).
  for (const auto& targets : candidates) {
    Contact_path p{from, cf, {}};
    Pose cur = from;
    for (std::size_t i = 0; i < targets.size(); ++i) {
      std::optional<Pose> next;
      if (i + 1 == targets.size()) {
        next = to;
      } else {
        next = pose_across(targets[i], cur.translation());
      }
      std::optional<Path_segment> seg;
      if (next) seg = coupled_segment(s, cf, cur, *next);
      if (!seg) {
        p.segments.clear();
        break;
      }
      p.segments.push_back(std::move(*seg));
      cur = *next;
    }
    if (!p.segments.empty() && accept(std::move(p), "the coupled turns (the translation solved along them) leave the CF: "))
      return out;
  }
  // Through a turned waypoint: two coupled turns through the rotation half way along the
  // single turn, (1, k/2) ⊗ q_from, tilted by ±ε about covariant directions — the normal n
  // of each PC's face (B's, or A's turned) and k × n — and rounded in A's frame, with its
  // translation the point of the CF's translation set across the freedom from `from`'s. When the single turn meets
  // another contact (a vertex sliding off its face onto an edge), another rotation path can
  // pass (the translation of a CF of three point contacts is fixed by the rotation).
  {
    const Quaternion rel = to.rotation() * from.rotation().conjugate();
    if (!rel.is_identity() && sgn(rel.w()) != 0 && !cf.empty()) {
      const Vec3 k = Vec3(Rational(rel.x()), Rational(rel.y()), Rational(rel.z())) / Rational(rel.w());
      std::vector<Vec3> tilts;
      for (const auto& pc : cf.pcs()) {
        std::vector<Vec3> normals;
        for (int f : s.pb.incident_faces(pc.b_ref())) normals.push_back(s.normal_b(f));
        if (normals.empty())
          for (int f : s.pa.incident_faces(pc.a_ref())) normals.push_back(s.normal_a(f, from));
        for (const Vec3& n : normals)
          for (const Vec3& u : {n, cross(k, n)})
            if (!u.is_zero() && !parallel(u, k)) add_direction(tilts, near_unit(u));
      }
      const Rational kk = dot(k, k);
      int tried = 0;
      for (const Vec3& u : tilts) {
        for (int sense : {1, -1}) {
          if (tried++ >= 8) break;
          // A proposal (the waypoint is checked by detect() and the path certified): the
          // rotation (1, k/2 + c u) ⊗ q_from, u near unit, with the tilt c = ±|k|²/(2(|k|² + 1))
          // — about |k|/4 for the small turns of identity checks, never more than 1/2 (a
          // rational function of |k|², covariant).
          const Rational tilt = Rational(sense) * kk / (2 * (kk + 1));
          // In A's frame, rounded to multiples of 1/64: a waypoint of few bits relative to
          // `from` (the same in every frame of the scene: R_fromᵀ of covariant vectors).
          const Vec3 hw = from.inverse().apply_to_vector(k / Rational(2) + tilt * u);
          Vec3 h;
          for (int c = 0; c < 3; ++c) h[c] = Rational(Integer(static_cast<long>(std::lround(hw[c].get_d() * 64))), Integer(64));
          if (h.is_zero()) continue;
          const Quaternion qm = from.rotation() * Quaternion::from_rationals(Rational(1), h.x, h.y, h.z);
          const auto m = pose_across(qm, from.translation());
          if (!m) continue;
          const Pose& mid = *m;
          const Detect_result dm = detect(a, b, mid);
          if (dm.status != Detect_status::contact || dm.cf != cf) continue;
          auto s1 = coupled_segment(s, cf, from, mid);
          auto s2 = s1 ? coupled_segment(s, cf, mid, to) : std::nullopt;
          if (!s2 || relative_bits(from, mid) + relative_bits(mid, to) > options.max_waypoint_bits) continue;
          if (accept(Contact_path{from, cf, {std::move(*s1), std::move(*s2)}},
                     "the coupled turns through a turned waypoint leave the CF: "))
            return out;
        }
      }
    }
  }
  return out;
}

}  // namespace cstate
