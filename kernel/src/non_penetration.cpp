// non_penetration.cpp — exact relation (separated / touching / penetrating) of two bodies
// (DESIGN.md §5).
//
// Guarantee: relation() is exact. Every answer is decided by a filter stage that proves its
// answer (certified doubles with a rigorous error bound, derived in
// proofs/relation-double-filter.md, or outward-rounded intervals) or by exact integer
// arithmetic over common denominators (doubles below 2^53, checked 128-bit integers, GMP). No tolerance
// takes part in any decision: the error bounds only decide when a float answer is certain.
//
// Method. (This file is the convex-piece method; relation() hands a pair to the surface
// method, surface_relation.cpp, when either body uses it — Body::Impl::decide.)
//  * Body: the convex pieces of the body (convex_decomposition, once, in its own frame, on
//    the first query: Body construction itself is cheap); per piece one Side<T> per number
//    type (below), magnitudes for the certified stage, and a box; a Box_tree over the pieces.
//  * Query (pose C of A): dual traversal of both box trees (A's boxes moved by C and widened
//    by the stage's rigorous error); a pair whose boxes are disjoint is separated.
//    Each surviving piece pair gets the separating-axis test over the candidate axes: the
//    face normals of both pieces and the nonzero cross products of one edge direction of
//    each. For convex polytopes P, Q these contain every facet normal of P − Q, hence
//      P ∩ Q = ∅                   iff some candidate axis separates strictly,
//      int P ∩ int Q = ∅           iff some candidate axis separates weakly
//    (projection ranges [a0, a1], [b0, b1]: strictly a1 < b0 or b1 < a0, weakly with ≤).
//    So a pair is penetrating iff no axis weakly separates, separated iff some axis
//    strictly separates, touching otherwise. The body relation is penetrating if some pair
//    penetrates, separated if every pair is separated, touching otherwise. (Interiors of
//    the bodies meet iff the interiors of some piece pair meet: the pieces are finitely many
//    closed sets covering each body.)
//  * The test is written ONCE (eval_axis, run_axes) over a number-type policy:
//     Certified_double  real coordinates in doubles, a static forward error bound per axis;
//     Interval_policy   CGAL::Interval_nt<false> on the integers below;
//     Exact<Int128>     checked 128-bit integers (throws on overflow);
//     Exact<Integer>    GMP mpz;
//     Plain_double      real coordinates in doubles, trusted (internal::relation_double,
//                       benchmarks only, NOT exact).
//    The integer stages share one scaling (move_side): den = |q|², M = den R, Dt = lcm of the
//    denominators of t, T = Dt t; a vertex X / DA of A's piece moves to V / LA with
//      V = Dt M X + den DA T,   LA = den DA Dt;
//    B's vertices are Y / DB. Axes, positive multiples of the real ones: A's face normal
//    n -> M n, B's n_B, edge pair (M e_A) × e_B. A range a / LA and a B range b / DB compare as
//    a DB and b LA. On A's own axis M n, A's range is (Dt den (n·X) + DA (M n)·T) / (DA Dt)
//    (MᵀM = den² I), so it comes from the piece's own range of n·X.
//  * Stages, each answering only when certain, each on the axes the previous one left open:
//     1. certified doubles over the whole traversal (when all inputs are in the certified
//        range; otherwise the traversal and the pairs run in intervals, stage 3's arithmetic);
//     2. exact integers: in plain doubles when a static bit bound (exact_in_doubles)
//        proves every intermediate an integer below 2^53 (the common case); else checked
//        Int128 when every integer of the pair and the pose has at most 62 bits (an
//        overflow of an intermediate throws and passes the pair on);
//     3. intervals (CGAL::Interval_nt<false>) on the integers: integers of at most 53 bits
//        are point intervals and every sum and product that stays below 2^53 is exact, so
//        the equal projections of touching features give equal point intervals and a tie is
//        proven without GMP; larger numbers are merely enclosed;
//     4. exact mpz.
//    A pair proven penetrating ends the query at once. Relation_stats counts the work.
#include "cstate/kernel/non_penetration.hpp"

#include "cstate/kernel/convex_decomposition.hpp"
#include "cstate/kernel/error.hpp"
#include "cstate/kernel/internal/box_tree.hpp"
#include "cstate/kernel/internal/int128.hpp"
#include "cstate/kernel/internal/integer_scaling.hpp"
#include "cstate/kernel/internal/relation_builds.hpp"
#include "cstate/kernel/internal/surface_relation.hpp"

#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/gmpxx.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <exception>
#include <mutex>
#include <numeric>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

namespace cstate {

const char* to_string(Relation r) {
  switch (r) {
    case Relation::separated: return "separated";
    case Relation::touching: return "touching";
    case Relation::penetrating: return "penetrating";
  }
  return "unknown";
}

namespace {

using internal::Box3;
using internal::Box_tree;
using internal::Int128;
using Interval = CGAL::Interval_nt<false>;  // requires rounding towards +inf (guard below)

// The input range in which the certified double stage's error model holds (no overflow,
// no underflow). These bounds decide only which filter stage may run, never an answer:
// inputs outside the range skip stage 1 and go to the interval and exact stages.
constexpr double kCertifiedRangeMin = 1e-30;  // a filter gate (which stage runs), not a tolerance
constexpr double kCertifiedRangeMax = 1e30;

template <class T>
using V3 = std::array<T, 3>;
using IV3 = V3<Integer>;

std::size_t ix(int i) { return static_cast<std::size_t>(i); }

// ---- arithmetic written once over T ----------------------------------------------------

template <class T>
[[gnu::always_inline]] inline T dot3(const V3<T>& a, const V3<T>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <class T>
[[gnu::always_inline]] inline V3<T> cross3(const V3<T>& a, const V3<T>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
// out = a · b (mpz without temporaries).
template <class T>
[[gnu::always_inline]] inline void dot_into(T& out, const V3<T>& a, const V3<T>& b) {
  out = dot3(a, b);
}
inline void dot_into(Integer& out, const IV3& u, const IV3& x) {
  mpz_mul(out.get_mpz_t(), u[0].get_mpz_t(), x[0].get_mpz_t());
  mpz_addmul(out.get_mpz_t(), u[1].get_mpz_t(), x[1].get_mpz_t());
  mpz_addmul(out.get_mpz_t(), u[2].get_mpz_t(), x[2].get_mpz_t());
}
inline IV3 cross3(const IV3& e, const IV3& f) {
  return {Integer(e[1] * f[2] - e[2] * f[1]), Integer(e[2] * f[0] - e[0] * f[2]), Integer(e[0] * f[1] - e[1] * f[0])};
}

inline double nt_min(double a, double b) { return a < b ? a : b; }
inline double nt_max(double a, double b) { return a < b ? b : a; }
inline Interval nt_min(const Interval& a, const Interval& b) {
  return Interval(std::min(a.inf(), b.inf()), std::min(a.sup(), b.sup()));
}
inline Interval nt_max(const Interval& a, const Interval& b) {
  return Interval(std::max(a.inf(), b.inf()), std::max(a.sup(), b.sup()));
}
inline Int128 nt_min(const Int128& a, const Int128& b) { return b < a ? b : a; }
inline Int128 nt_max(const Int128& a, const Int128& b) { return a < b ? b : a; }
inline void min_max_into(Integer& mn, Integer& mx, const Integer& p) {
  if (p < mn) mn = p;
  else if (p > mx) mx = p;
}
template <class T>
[[gnu::always_inline]] inline void min_max_into(T& mn, T& mx, const T& p) {
  mn = nt_min(mn, p);
  mx = nt_max(mx, p);
}

// Range [mn, mx] of u · x over the points. (Inlined: it is the inner loop of every stage.)
#define CSTATE_INLINE [[gnu::always_inline]] inline
template <class T>
CSTATE_INLINE void project(const std::vector<V3<T>>& pts, const V3<T>& u, T& mn, T& mx, T& tmp) {
  dot_into(mn, u, pts[0]);
  mx = mn;
  for (std::size_t k = 1; k < pts.size(); ++k) {
    dot_into(tmp, u, pts[k]);
    min_max_into(mn, mx, tmp);
  }
}

// ---- per-piece data, one Side per number type -------------------------------------------

// A convex piece in number type T: vertices over `den`, axes (face normals, edge
// directions), and the piece's own range on each of its face normals, over `own_den`.
// Real-coordinate sides (double) have den = own_den = 1.
template <class T>
struct Side {
  std::vector<V3<T>> vertices, normals, edges;
  std::vector<T> own_min, own_max;
  T den = T(1), own_den = T(1);
};

template <class U, class T, class F>
Side<U> convert_side(const Side<T>& s, F&& f) {
  Side<U> out;
  auto v3 = [&](const V3<T>& v) { return V3<U>{f(v[0]), f(v[1]), f(v[2])}; };
  for (const auto& v : s.vertices) out.vertices.push_back(v3(v));
  for (const auto& v : s.normals) out.normals.push_back(v3(v));
  for (const auto& v : s.edges) out.edges.push_back(v3(v));
  for (const auto& x : s.own_min) out.own_min.push_back(f(x));
  for (const auto& x : s.own_max) out.own_max.push_back(f(x));
  out.den = f(s.den);
  out.own_den = f(s.own_den);
  return out;
}

// Interval-stage bound on the bits of each input integer: the deepest interval expression is a
// product of 7 such integers with a few additions (< 2^(7 * 128 + 16)), so no interval
// bound overflows to infinity (and no NaN can appear). Larger data go to the exact stage.
constexpr std::size_t kIntBits = 128;
inline bool small_int(const Integer& z) { return mpz_sizeinbase(z.get_mpz_t(), 2) <= kIntBits; }
// An integer as an interval: a point interval when it has at most 53 bits.
inline Interval int_interval(const Integer& z) {
  if (mpz_sizeinbase(z.get_mpz_t(), 2) <= 53) return Interval(z.get_d());
  return Interval(CGAL::to_interval(z));
}

// Magnitude bounds for the certified double stage (upper bounds, exact values rounded up).
struct Magnitudes {
  double x = 0;                  // max |coordinate| over the vertices
  std::vector<double> normal1;   // ||n||_1 per face normal
  std::vector<double> edge1;     // ||e||_1 per edge direction
  bool ok = true;                // all data in the certified range (no overflow/underflow)
};

// A box as centre and half extents; for intervals, every point of the box is c + d with
// |d_i| <= h_i for some c in the centre interval and h in the half-extent interval.
template <class T>
struct Center_box {
  V3<T> center, half;
};
struct Center_boxes {
  Center_box<double> d;
  Center_box<Interval> i;
};
Center_boxes center_boxes(const Box3& b) {
  Center_boxes out;
  for (std::size_t i = 0; i < 3; ++i) {
    out.d.center[i] = 0.5 * (b.lo[i] + b.hi[i]);
    out.d.half[i] = 0.5 * (b.hi[i] - b.lo[i]);
  }
  CGAL::Protect_FPU_rounding<true> guard;
  for (std::size_t i = 0; i < 3; ++i) {
    Interval lo(b.lo[i]), hi(b.hi[i]);
    out.i.center[i] = (lo + hi) * Interval(0.5);
    out.i.half[i] = (hi - lo) * Interval(0.5);
  }
  return out;
}

// Bit lengths (upper bounds of log2 |value| + 1) of a piece's integers: max |X_j|, den,
// max ‖n‖₁, max ‖e‖₁, max |own range bound|. They bound every intermediate of the integer
// evaluation (see exact_in_doubles).
struct Bits {
  int x = 0, den = 0, n = 0, e = 0, own = 0;
  void join(const Bits& o) {
    x = std::max(x, o.x);
    den = std::max(den, o.den);
    n = std::max(n, o.n);
    e = std::max(e, o.e);
    own = std::max(own, o.own);
  }
};
int bits(const Integer& z) { return sgn(z) == 0 ? 0 : static_cast<int>(mpz_sizeinbase(z.get_mpz_t(), 2)); }
int bits(std::int64_t z) {
  const auto a = static_cast<std::uint64_t>(z < 0 ? -z : z);
  return a == 0 ? 0 : 64 - __builtin_clzll(a);
}

struct Piece_data {
  Side<Integer> z;                   // den = lcm of the vertex denominators, own_den = den
  Bits bits;                         // of z
  std::optional<Side<double>> d53;   // z in doubles, when every integer has at most 53 bits
  std::optional<Side<Int128>> i128;  // when every integer has at most 62 bits
  Side<Interval> iv;                 // the integers as intervals
  bool iv_ok = true;                 // every integer has at most kIntBits bits
  Side<double> real;                 // real coordinates, rounded to nearest
  Magnitudes mag;
  Box3 box;                          // own frame, outward rounded
  Center_boxes cb;
};

IV3 integral(const Vec3& v) {
  for (int i = 0; i < 3; ++i)
    if (v[i].get_den() != 1) throw Internal_error("convex piece normal or edge direction is not integral");
  return {v.x.get_num(), v.y.get_num(), v.z.get_num()};
}

Piece_data make_piece_data(const Convex_piece& piece) {
  if (piece.vertices.empty() || piece.face_normals.size() != piece.face_offsets.size())
    throw Internal_error("malformed convex piece");
  Piece_data d;
  // Exact integers: vertices over the lcm of their denominators.
  Side<Integer>& z = d.z;
  z.den = internal::lcm_of_denominators(piece.vertices);
  z.own_den = z.den;
  for (const Vec3& v : piece.vertices) z.vertices.push_back(internal::scaled_to_integer(v, z.den));
  for (const Vec3& n : piece.face_normals) z.normals.push_back(integral(n));
  for (const Vec3& u : piece.edge_directions) z.edges.push_back(integral(u));
  Integer p;
  for (const IV3& n : z.normals) {
    Integer mn, mx;
    project(z.vertices, n, mn, mx, p);
    z.own_min.push_back(mn);
    z.own_max.push_back(mx);
  }
  // Int128 and interval images of the same integers.
  bool fits = true;
  d.i128 = convert_side<Int128>(z, [&](const Integer& x) {
    auto r = internal::to_int128(x);
    fits = fits && r.has_value();
    return r.value_or(Int128(0));
  });
  if (!fits) d.i128.reset();
  bool fits53 = true;
  d.d53 = convert_side<double>(z, [&](const Integer& x) {
    fits53 = fits53 && bits(x) <= 53;
    return x.get_d();
  });
  if (!fits53) d.d53.reset();
  d.bits.den = bits(z.den);
  for (const IV3& v : z.vertices)
    for (const Integer& c : v) d.bits.x = std::max(d.bits.x, bits(c));
  auto l1_bits = [](const IV3& v) { return bits(Integer(abs(v[0]) + abs(v[1]) + abs(v[2]))); };
  for (const IV3& n : z.normals) d.bits.n = std::max(d.bits.n, l1_bits(n));
  for (const IV3& u : z.edges) d.bits.e = std::max(d.bits.e, l1_bits(u));
  for (std::size_t k = 0; k < z.own_min.size(); ++k)
    d.bits.own = std::max({d.bits.own, bits(z.own_min[k]), bits(z.own_max[k])});
  d.iv = convert_side<Interval>(z, [&](const Integer& x) {
    d.iv_ok = d.iv_ok && small_int(x);
    return int_interval(x);
  });
  // Real coordinates (rounded to nearest; the certified stage's error model covers it).
  auto real = [](const Rational& r) { return r.get_d(); };
  for (const Vec3& v : piece.vertices) d.real.vertices.push_back({real(v.x), real(v.y), real(v.z)});
  for (const Vec3& n : piece.face_normals) d.real.normals.push_back({real(n.x), real(n.y), real(n.z)});
  for (const Vec3& u : piece.edge_directions) d.real.edges.push_back({real(u.x), real(u.y), real(u.z)});
  for (std::size_t k = 0; k < z.normals.size(); ++k) {
    d.real.own_min.push_back(real(Rational(z.own_min[k]) / z.den));
    d.real.own_max.push_back(real(Rational(z.own_max[k]) / z.den));
  }
  // Magnitudes, and whether every input is in the range where the error model of the
  // certified double stage holds (conversion relative error <= 2u, no overflow/underflow).
  auto up = [](const Rational& r) { return CGAL::to_interval(abs(r)).second; };
  auto in_range = [](const Rational& r) {
    if (sgn(r) == 0) return true;
    double v = std::fabs(r.get_d());
    return v > kCertifiedRangeMin && v < kCertifiedRangeMax;
  };
  for (const Vec3& v : piece.vertices)
    for (int i = 0; i < 3; ++i) {
      d.mag.x = std::max(d.mag.x, up(v[i]));
      d.mag.ok = d.mag.ok && in_range(v[i]);
    }
  auto l1 = [&](const Vec3& n) {
    Rational s = abs(n.x) + abs(n.y) + abs(n.z);
    d.mag.ok = d.mag.ok && s < Rational(1L << 40);  // integers: exact doubles, small products
    return up(s);
  };
  for (const Vec3& n : piece.face_normals) d.mag.normal1.push_back(l1(n));
  for (const Vec3& u : piece.edge_directions) d.mag.edge1.push_back(l1(u));
  // Box, outward rounded (from the enclosing intervals).
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    d.box.lo[k] = CGAL::to_interval(piece.vertices[0][i]).first;
    d.box.hi[k] = CGAL::to_interval(piece.vertices[0][i]).second;
    for (const Vec3& v : piece.vertices) {
      const auto b = CGAL::to_interval(v[i]);
      d.box.lo[k] = std::min(d.box.lo[k], b.first);
      d.box.hi[k] = std::max(d.box.hi[k], b.second);
    }
  }
  d.cb = center_boxes(d.box);
  return d;
}

// The convex pieces of a body and what the queries need of them.
struct Prepared {
  std::vector<Convex_piece> pieces;
  std::vector<Piece_data> data;
  Box_tree tree;                       // over the piece boxes, leaves of 2
  std::vector<Center_boxes> node_cb;   // per tree node
  bool double_safe = true;             // every piece in the range of the certified stage
  bool all_d53 = true;                 // every piece has its d53 side
  Bits bits;                           // joined over the pieces
};

Prepared prepare(const Polyhedron& poly) {
  Prepared pr;
  pr.pieces = convex_decomposition(poly);
  if (pr.pieces.empty()) throw Internal_error("body '" + poly.name() + "' has no convex pieces");
  std::vector<Box3> boxes;
  for (const Convex_piece& piece : pr.pieces) {
    pr.data.push_back(make_piece_data(piece));
    boxes.push_back(pr.data.back().box);
    pr.double_safe = pr.double_safe && pr.data.back().mag.ok;
    pr.all_d53 = pr.all_d53 && pr.data.back().d53.has_value();
    pr.bits.join(pr.data.back().bits);
  }
  pr.tree = Box_tree(std::move(boxes), 2);
  for (const auto& n : pr.tree.nodes()) pr.node_cb.push_back(center_boxes(n.box));
  return pr;
}

}  // namespace

// The pieces are computed on first need, once (std::call_once); a failure is kept and
// thrown again to every later caller. The surface data likewise (it cannot fail on a valid
// polyhedron).
struct Body::Impl {
  Polyhedron poly;
  internal::Body_options options;
  std::once_flag once;
  std::exception_ptr failure;
  std::atomic<bool> ready{false};  // set after a successful preparation
  Prepared prepared;
  std::once_flag surface_once;
  std::shared_ptr<const internal::Surface> surface_data;

  Impl(const Polyhedron& p, const internal::Body_options& o) : poly(p), options(o) {}
  const Prepared& get() {
    std::call_once(once, [this] {
      try {
        prepared = prepare(poly);
        ready.store(true, std::memory_order_release);
      } catch (...) {
        failure = std::current_exception();
      }
    });
    if (failure) std::rethrow_exception(failure);
    return prepared;
  }
  const internal::Surface& surface() {
    std::call_once(surface_once, [this] { surface_data = internal::make_surface(poly); });
    return *surface_data;
  }
  // Whether relation() uses the convex pieces (automatic: convex, or small and decomposable),
  // decided once.
  std::once_flag choice_once;
  bool choice = true;
  bool uses_pieces() {
    std::call_once(choice_once, [this] { choice = decide(); });
    return choice;
  }
  bool decide() {
    using M = internal::Relation_method;
    if (options.method == M::convex_pieces) return true;
    if (options.method == M::surface) return false;
    if (poly.is_convex()) return true;
    if (poly.faces().size() >= options.surface_min_faces ||
        poly.concave_edge_count() >= options.surface_min_concave_edges)
      return false;
    try {
      get();
      return true;
    } catch (const Decomposition_error&) {
      return false;  // the surface method needs no decomposition
    }
  }
};

Body::Body(const Polyhedron& p) : impl_(std::make_unique<Impl>(p, internal::Body_options{})) {}
Body::~Body() = default;
Body::Body(Body&&) noexcept = default;
Body& Body::operator=(Body&&) noexcept = default;

const Polyhedron& Body::polyhedron() const { return impl_->poly; }
std::size_t Body::piece_count() const { return impl_->get().pieces.size(); }
const std::vector<Convex_piece>& Body::pieces() const { return impl_->get().pieces; }
void Body::prepare_pieces() const { impl_->get(); }
bool Body::pieces_ready() const { return impl_->ready.load(std::memory_order_acquire); }

namespace {

// ---- the separating-axis test, written once ---------------------------------------------

enum class Verdict : std::uint8_t { separated, touching, penetrating, unknown };
enum class Axis_verdict : std::uint8_t { strict, weak, overlap, unknown };
enum class Zero : std::uint8_t { no, maybe, yes };

// kind 0: face normal i of A's piece; 1: face normal i of B's piece; 2: A edge i × B edge j.
struct Axis_ref {
  std::uint8_t kind;
  std::uint32_t i, j;
};

// A piece pair with axes still open, and the open axes of all such pairs.
struct Pending_pair {
  int a, b;           // piece ids
  bool weak;          // some axis was already proven to separate weakly
  std::size_t first;  // range in Open::axes
  std::size_t last;
};
struct Open {
  std::vector<Axis_ref> axes;
  std::vector<Pending_pair> pairs;
  void clear() {
    axes.clear();
    pairs.clear();
  }
};

inline bool sure(bool b) { return b; }
inline bool sure(CGAL::Uncertain<bool> b) { return b.inf(); }
inline bool sure_not(bool b) { return !b; }
inline bool sure_not(CGAL::Uncertain<bool> b) { return !b.sup(); }

// Ranges [a0, a1] and [b0, b1] (comparisons exact, or Uncertain for intervals).
template <class T>
inline Axis_verdict classify(const T& a0, const T& a1, const T& b0, const T& b1) {
  auto s1 = a1 < b0;
  auto s2 = b1 < a0;
  if (sure(s1) || sure(s2)) return Axis_verdict::strict;
  auto w1 = a1 <= b0;
  auto w2 = b1 <= a0;
  if (sure_not(w1) && sure_not(w2)) return Axis_verdict::overlap;
  // a1 <= b0 and not a1 < b0 proven: a1 == b0 (then b1 < a0 is impossible).
  if ((sure(w1) && sure_not(s1)) || (sure(w2) && sure_not(s2))) return Axis_verdict::weak;
  return Axis_verdict::unknown;
}

// One axis of A's (moved) piece against B's piece. The ranges are a / da and b / db with
// da, db > 0; the policy compares them (and knows da = db = 1 for real coordinates).
// Registers of eval_axis: locals for machine number types (so that the compiler keeps them
// in registers), the policy's preallocated members for mpz (no allocation per axis).
template <class P, class T = typename P::T>
struct Registers {
  T a0, a1, b0, b1, tmp;
  explicit Registers(P&) {}
};
template <class P>
struct Registers<P, Integer> {
  Integer &a0, &a1, &b0, &b1, &tmp;
  explicit Registers(P& p) : a0(p.a0), a1(p.a1), b0(p.b0), b1(p.b1), tmp(p.tmp) {}
};

template <class P, class T = typename P::T>
CSTATE_INLINE Axis_verdict eval_axis(P& p, const Side<T>& A, const Side<T>& B, const Axis_ref& ax) {
  Registers<P> r(p);
  switch (ax.kind) {
    case 0:
      project(B.vertices, A.normals[ax.i], r.b0, r.b1, r.tmp);
      return p.judge(ax, A.own_min[ax.i], A.own_max[ax.i], A.own_den, r.b0, r.b1, B.den);
    case 1:
      project(A.vertices, B.normals[ax.i], r.a0, r.a1, r.tmp);
      return p.judge(ax, r.a0, r.a1, A.den, B.own_min[ax.i], B.own_max[ax.i], B.own_den);
    default: {
      const V3<T> u = cross3(A.edges[ax.i], B.edges[ax.j]);
      switch (p.zero(u)) {
        case Zero::yes: return Axis_verdict::overlap;  // parallel edges: not an axis
        case Zero::maybe: return Axis_verdict::unknown;
        case Zero::no: break;
      }
      project(A.vertices, u, r.a0, r.a1, r.tmp);
      project(B.vertices, u, r.b0, r.b1, r.tmp);
      return p.judge(ax, r.a0, r.a1, A.den, r.b0, r.b1, B.den);
    }
  }
}

// The axes of a pair, as generated by `axes(visit)` (visit returns true to stop), decided
// by policy P. Open axes go to `open`; returns separated / touching / penetrating, or
// unknown with the pair recorded in open.pairs.
template <class P, class T, class Axes>
Verdict run_axes(P& p, const Side<T>& A, const Side<T>& B, int pa, int pb, bool weak, Axes&& axes, Open& open,
                 std::uint64_t& counter) {
  const std::size_t first = open.axes.size();
  bool separated = false;
  axes([&](const Axis_ref& ax) {
    ++counter;
    switch (eval_axis(p, A, B, ax)) {
      case Axis_verdict::strict: separated = true; return true;
      case Axis_verdict::weak: weak = true; break;
      case Axis_verdict::unknown: open.axes.push_back(ax); break;
      case Axis_verdict::overlap: break;
    }
    return false;
  });
  if (separated) {
    open.axes.resize(first);
    return Verdict::separated;
  }
  if (open.axes.size() > first) {
    open.pairs.push_back({pa, pb, weak, first, open.axes.size()});
    return Verdict::unknown;
  }
  return weak ? Verdict::touching : Verdict::penetrating;
}

// Every candidate axis of a pair: A's normals, B's normals, A edge × B edge.
struct All_axes {
  std::size_t na, nb, ea, eb;
  template <class V>
  void operator()(V&& visit) const {
    for (std::uint32_t k = 0; k < na; ++k)
      if (visit(Axis_ref{0, k, 0})) return;
    for (std::uint32_t k = 0; k < nb; ++k)
      if (visit(Axis_ref{1, k, 0})) return;
    for (std::uint32_t i = 0; i < ea; ++i)
      for (std::uint32_t j = 0; j < eb; ++j)
        if (visit(Axis_ref{2, i, j})) return;
  }
};
template <class T>
All_axes all_axes(const Side<T>& A, const Side<T>& B) {
  return {A.normals.size(), B.normals.size(), A.edges.size(), B.edges.size()};
}
// The axes a previous stage left open for a pair.
struct Listed_axes {
  const Axis_ref* begin;
  const Axis_ref* end;
  template <class V>
  void operator()(V&& visit) const {
    for (const Axis_ref* a = begin; a != end; ++a)
      if (visit(*a)) return;
  }
};

// ---- the policies -----------------------------------------------------------------------

// The certified double stage: see proofs/relation-double-filter.md. Every computed
// projection p̃ is a +,−,× expression of depth k <= 32 in inputs converted with relative
// error <= 2u (u = 2^-53), so |p̃ − p| <= γ_32 · p̄ (Higham, Accuracy and Stability, §3.1),
// where p̄ is the same expression on absolute values, bounded from the magnitudes:
// |R_ij| <= 1, |x_j| <= X, |t_c| <= T, integer normals and edges by their 1-norms.
// kErr = 64u covers γ_32 with a factor of 2 for the rounding of the bound itself and of the
// final subtraction.
constexpr double kErr = 64.0 * 0x1p-53;
// Part of the rigorous error bound (not a tolerance): an absolute term for underflow. In
// the certified range no intermediate result comes near the subnormal range, so 2^-664
// over-covers it.
constexpr double kTiny = 0x1p-664;

struct Certified_double {
  using T = double;
  const Magnitudes* ga = nullptr;  // A's piece
  const Magnitudes* gb = nullptr;  // B's piece
  double t_mag = 0;                // max |t_c| (upper bound)

  static Zero zero(const V3<double>&) { return Zero::no; }  // a computed zero proves nothing
  Axis_verdict judge(const Axis_ref& ax, double x0, double x1, double, double y0, double y1, double) const {
    // Magnitude of the exact projections (see the proof): moved A coordinates <= 2X_A + T.
    const double xa = 2 * ga->x + t_mag;
    double m;
    switch (ax.kind) {
      case 0: m = ga->normal1[ax.i] * (ga->x + 2 * t_mag + 2 * gb->x); break;
      case 1: m = gb->normal1[ax.i] * (xa + gb->x); break;
      default: m = 2 * ga->edge1[ax.i] * gb->edge1[ax.j] * (xa + gb->x);
    }
    const double e = kErr * m + kTiny;
    if (y0 - x1 > e || x0 - y1 > e) return Axis_verdict::strict;
    if (x1 - y0 > e && y1 - x0 > e) return Axis_verdict::overlap;
    return Axis_verdict::unknown;
  }
};

// Plain doubles (internal::relation_double): trusted, NOT exact.
struct Plain_double {
  using T = double;
  static Zero zero(const V3<double>& u) { return u[0] == 0 && u[1] == 0 && u[2] == 0 ? Zero::yes : Zero::no; }
  static Axis_verdict judge(const Axis_ref&, double x0, double x1, double, double y0, double y1, double) {
    return classify(x0, x1, y0, y1);
  }
};

// Intervals on the integers (runs under Protect_FPU_rounding).
struct Interval_policy {
  using T = Interval;
  static Zero zero(const V3<Interval>& u) {
    auto is0 = [](const Interval& x) { return x.inf() == 0.0 && x.sup() == 0.0; };
    auto may0 = [](const Interval& x) { return x.inf() <= 0.0 && x.sup() >= 0.0; };
    if (is0(u[0]) && is0(u[1]) && is0(u[2])) return Zero::yes;
    if (may0(u[0]) && may0(u[1]) && may0(u[2])) return Zero::maybe;
    return Zero::no;
  }
  static Axis_verdict judge(const Axis_ref&, const Interval& x0, const Interval& x1, const Interval& da,
                            const Interval& y0, const Interval& y1, const Interval& db) {
    return classify(x0 * db, x1 * db, y0 * da, y1 * da);
  }
};

// Exact integers (Int128, checked, or GMP).
template <class I>
struct Exact {
  using T = I;
  static Zero zero(const V3<I>& u) {
    return u[0] == I(0) && u[1] == I(0) && u[2] == I(0) ? Zero::yes : Zero::no;
  }
  static Axis_verdict judge(const Axis_ref&, const I& x0, const I& x1, const I& da, const I& y0, const I& y1,
                            const I& db) {
    const I l1 = x1 * db, r1 = y0 * da;  // sign(a1 - b0)
    if (l1 < r1) return Axis_verdict::strict;
    const I l2 = y1 * da, r2 = x0 * db;  // sign(b1 - a0)
    if (l2 < r2) return Axis_verdict::strict;
    if (l1 == r1 || l2 == r2) return Axis_verdict::weak;
    return Axis_verdict::overlap;
  }
};
template <>
struct Exact<Integer> {
  using T = Integer;
  Integer a0, a1, b0, b1, tmp, l, r;
  static Zero zero(const IV3& u) { return sgn(u[0]) == 0 && sgn(u[1]) == 0 && sgn(u[2]) == 0 ? Zero::yes : Zero::no; }
  Axis_verdict judge(const Axis_ref&, const Integer& x0, const Integer& x1, const Integer& da, const Integer& y0,
                     const Integer& y1, const Integer& db) {
    mpz_mul(l.get_mpz_t(), x1.get_mpz_t(), db.get_mpz_t());
    mpz_mul(r.get_mpz_t(), y0.get_mpz_t(), da.get_mpz_t());
    const int c1 = cmp(l, r);  // sign(a1 - b0)
    if (c1 < 0) return Axis_verdict::strict;
    mpz_mul(l.get_mpz_t(), y1.get_mpz_t(), da.get_mpz_t());
    mpz_mul(r.get_mpz_t(), x0.get_mpz_t(), db.get_mpz_t());
    const int c2 = cmp(l, r);  // sign(b1 - a0)
    if (c2 < 0) return Axis_verdict::strict;
    if (c1 == 0 || c2 == 0) return Axis_verdict::weak;
    return Axis_verdict::overlap;
  }
};

// ---- moving A's pieces --------------------------------------------------------------------

// The pose in integers (see the top of the file): M = den R, den = |q|², Dt, T = Dt t.
template <class T>
struct Int_frame {
  std::array<V3<T>, 3> m;
  T den, dt;
  V3<T> t;
};

template <class T>
V3<T> mat(const Int_frame<T>& f, const V3<T>& v) {
  return {dot3(f.m[0], v), dot3(f.m[1], v), dot3(f.m[2], v)};
}

// A's piece moved by the integer frame: V = Dt M X + den DA T over LA = den DA Dt; A's own
// ranges on M n: Dt den (n·X) + DA (M n)·T over DA Dt.
template <class T>
void move_side(const Side<T>& e, const Int_frame<T>& f, Side<T>& m) {
  const T dd = f.den * e.den;
  m.own_den = e.den * f.dt;
  m.den = f.den * m.own_den;
  const V3<T> shift{dd * f.t[0], dd * f.t[1], dd * f.t[2]};
  m.vertices.resize(e.vertices.size());
  for (std::size_t v = 0; v < e.vertices.size(); ++v) {
    const V3<T> x = mat(f, e.vertices[v]);
    for (std::size_t i = 0; i < 3; ++i) m.vertices[v][i] = f.dt * x[i] + shift[i];
  }
  const T dtden = f.dt * f.den;
  m.normals.resize(e.normals.size());
  m.own_min.resize(e.normals.size());
  m.own_max.resize(e.normals.size());
  for (std::size_t i = 0; i < e.normals.size(); ++i) {
    m.normals[i] = mat(f, e.normals[i]);
    const T sh = e.den * dot3(m.normals[i], f.t);
    m.own_min[i] = dtden * e.own_min[i] + sh;
    m.own_max[i] = dtden * e.own_max[i] + sh;
  }
  m.edges.resize(e.edges.size());
  for (std::size_t i = 0; i < e.edges.size(); ++i) m.edges[i] = mat(f, e.edges[i]);
}

// A's piece moved in real coordinates (double stages): R x + t, R n, own range + (R n)·t.
struct Real_frame {
  std::array<V3<double>, 3> r;
  V3<double> t;
};
V3<double> rotate(const Real_frame& f, const V3<double>& v) { return {dot3(f.r[0], v), dot3(f.r[1], v), dot3(f.r[2], v)}; }
void move_side(const Side<double>& e, const Real_frame& f, Side<double>& m) {
  m.vertices.resize(e.vertices.size());
  for (std::size_t v = 0; v < e.vertices.size(); ++v) {
    const V3<double> x = rotate(f, e.vertices[v]);
    m.vertices[v] = {x[0] + f.t[0], x[1] + f.t[1], x[2] + f.t[2]};
  }
  m.normals.resize(e.normals.size());
  m.own_min.resize(e.normals.size());
  m.own_max.resize(e.normals.size());
  for (std::size_t i = 0; i < e.normals.size(); ++i) {
    m.normals[i] = rotate(f, e.normals[i]);
    const double sh = dot3(m.normals[i], f.t);
    m.own_min[i] = e.own_min[i] + sh;
    m.own_max[i] = e.own_max[i] + sh;
  }
  m.edges.resize(e.edges.size());
  for (std::size_t i = 0; i < e.edges.size(); ++i) m.edges[i] = rotate(f, e.edges[i]);
}

// Lazily moved pieces of A, per query.
template <class T>
struct Moved {
  std::vector<Side<T>> sides;
  std::vector<char> ready;
  void reset(std::size_t n) {
    if (sides.size() < n) sides.resize(n);
    ready.assign(n, 0);
  }
  template <class Own, class Frame>
  const Side<T>& get(int p, const Own& own, const Frame& f) {
    const auto k = ix(p);
    if (!ready[k]) {
      move_side(own, f, sides[k]);
      ready[k] = 1;
    }
    return sides[k];
  }
};

// Side of a piece in T.
template <class T>
const Side<T>& side(const Piece_data& d) {
  if constexpr (std::is_same_v<T, double>) return d.real;
  else if constexpr (std::is_same_v<T, Interval>) return d.iv;
  else if constexpr (std::is_same_v<T, Int128>) return *d.i128;
  else return d.z;
}

// ---- the broad phase: moved boxes of A's tree nodes and pieces --------------------------

// NT = double (with `slack` the certified stage's error, 0 for plain doubles) or Interval.
template <class NT>
struct Box_mover {
  std::array<V3<NT>, 3> r;
  V3<NT> t;
  double t_mag = 0;
  bool certified = false;

  static double lower(double a) { return a; }
  static double upper(double a) { return a; }
  static double lower(const Interval& a) { return a.inf(); }
  static double upper(const Interval& a) { return a.sup(); }
  static double nt_abs(double a) { return std::fabs(a); }
  static Interval nt_abs(const Interval& a) { return CGAL::abs(a); }

  Box3 operator()(const Center_box<NT>& cb) const {
    Box3 out;
    for (std::size_t i = 0; i < 3; ++i) {
      const NT c_i = dot3(r[i], cb.center) + t[i];
      const NT h_i = nt_abs(r[i][0]) * cb.half[0] + nt_abs(r[i][1]) * cb.half[1] + nt_abs(r[i][2]) * cb.half[2];
      out.lo[i] = lower(c_i - h_i);
      out.hi[i] = upper(c_i + h_i);
    }
    if constexpr (std::is_same_v<NT, double>) {
      if (certified) {
        // The same error model as the axes: the box coordinates are +,−,× expressions of
        // the centre and half extents (themselves rounded from the exact box) of small depth.
        double mc = 0;
        for (std::size_t i = 0; i < 3; ++i) mc = std::max(mc, std::fabs(cb.center[i]) + std::fabs(cb.half[i]));
        const double slack = kErr * (4 * mc + t_mag) + kTiny;
        for (std::size_t i = 0; i < 3; ++i) {
          out.lo[i] -= slack;
          out.hi[i] += slack;
        }
      }
    }
    return out;
  }
};

template <class NT>
const Center_box<NT>& cbox(const Center_boxes& c) {
  if constexpr (std::is_same_v<NT, double>) return c.d;
  else return c.i;
}

struct Box_cache {
  std::vector<Box3> node, piece;
  std::vector<char> node_ready, piece_ready;
  std::vector<std::pair<int, int>> stack;
  void reset(std::size_t nodes, std::size_t pieces) {
    node.resize(nodes);
    piece.resize(pieces);
    node_ready.assign(nodes, 0);
    piece_ready.assign(pieces, 0);
  }
};

// Traverses both trees; f(pa, pb) for each surviving piece pair, returning true to stop.
template <class NT, class F>
bool broad_phase(const Prepared& a, const Prepared& b, const Box_mover<NT>& mover, Box_cache& c, F&& f) {
  c.reset(a.tree.nodes().size(), a.pieces.size());
  auto node_box = [&](int n) -> const Box3& {
    if (!c.node_ready[ix(n)]) {
      c.node[ix(n)] = mover(cbox<NT>(a.node_cb[ix(n)]));
      c.node_ready[ix(n)] = 1;
    }
    return c.node[ix(n)];
  };
  auto piece_box = [&](int p) -> const Box3& {
    if (!c.piece_ready[ix(p)]) {
      c.piece[ix(p)] = mover(cbox<NT>(a.data[ix(p)].cb));
      c.piece_ready[ix(p)] = 1;
    }
    return c.piece[ix(p)];
  };
  return Box_tree::for_each_pair(a.tree, b.tree, node_box, piece_box, f, c.stack);
}

// ---- frames from the pose ---------------------------------------------------------------

struct Pose_integers {
  Integer dt;  // lcm of the denominators of t
  IV3 t;       // dt * t
};
Pose_integers pose_integers(const Pose& pose) {
  Pose_integers p;
  const Vec3& t = pose.translation();
  p.dt = internal::lcm_of_denominators(std::array<Rational, 3>{t.x, t.y, t.z});
  p.t = internal::scaled_to_integer(t, p.dt);
  return p;
}

template <class T, class F>
Int_frame<T> int_frame(const Pose& pose, const Pose_integers& pi, F&& conv) {
  Int_frame<T> f;
  const Rotation_matrix& R = pose.matrix();
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) f.m[i][j] = conv(R.m[i][j]);
  f.den = conv(R.den);
  f.dt = conv(pi.dt);
  for (std::size_t i = 0; i < 3; ++i) f.t[i] = conv(pi.t[i]);
  return f;
}

// The same integers when every one has at most 62 bits (the common case), without GMP
// arithmetic: M, den from the rotation, Dt by a 64-bit lcm, T = Dt t.
struct Small_pose {
  std::array<std::array<std::int64_t, 3>, 3> m;
  std::int64_t den, dt;
  std::array<std::int64_t, 3> t;
  std::array<std::int64_t, 3> t_num, t_den;  // t_c = t_num_c / t_den_c in lowest terms
  bool t53 = false;                           // every t_num_c, t_den_c has |.| < 2^53
};
constexpr std::int64_t kSmall = std::int64_t(1) << 62;
// z in (−2^62, 2^62), read from its one limb (GMP's public limb interface).
bool small64(const Integer& z, std::int64_t& out) {
  static_assert(sizeof(mp_limb_t) == 8, "64-bit limbs");
  const mpz_srcptr p = z.get_mpz_t();
  const int sign = mpz_sgn(p);
  if (sign == 0) {
    out = 0;
    return true;
  }
  if (mpz_size(p) > 1) return false;
  const mp_limb_t l = mpz_getlimbn(p, 0);
  if (l >= static_cast<mp_limb_t>(kSmall)) return false;
  out = sign > 0 ? static_cast<std::int64_t>(l) : -static_cast<std::int64_t>(l);
  return true;
}
std::optional<Small_pose> small_pose(const Pose& pose) {
  Small_pose sp;
  const Rotation_matrix& R = pose.matrix();
  if (!small64(R.den, sp.den)) return std::nullopt;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      if (!small64(R.m[i][j], sp.m[i][j])) return std::nullopt;
  std::array<std::int64_t, 3>& num = sp.t_num;
  std::array<std::int64_t, 3>& den = sp.t_den;
  sp.dt = 1;
  for (std::size_t i = 0; i < 3; ++i) {
    const Rational& c = pose.translation()[static_cast<int>(i)];
    if (!small64(c.get_num(), num[i]) || !small64(c.get_den(), den[i])) return std::nullopt;
    const std::int64_t g = std::gcd(sp.dt, den[i]);
    if (__builtin_mul_overflow(sp.dt / g, den[i], &sp.dt) || sp.dt >= kSmall) return std::nullopt;
  }
  for (std::size_t i = 0; i < 3; ++i)
    if (__builtin_mul_overflow(sp.dt / den[i], num[i], &sp.t[i]) || sp.t[i] >= kSmall || sp.t[i] <= -kSmall)
      return std::nullopt;
  constexpr std::int64_t k53 = std::int64_t(1) << 53;
  sp.t53 = true;
  for (std::size_t i = 0; i < 3; ++i) sp.t53 = sp.t53 && num[i] < k53 && num[i] > -k53 && den[i] < k53;
  return sp;
}
template <class T, class F>
Int_frame<T> int_frame(const Small_pose& sp, F&& conv) {
  Int_frame<T> f;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) f.m[i][j] = conv(sp.m[i][j]);
  f.den = conv(sp.den);
  f.dt = conv(sp.dt);
  for (std::size_t i = 0; i < 3; ++i) f.t[i] = conv(sp.t[i]);
  return f;
}
// Whether every intermediate of the integer evaluation (move_side, eval_axis, Exact::judge)
// for pieces of A and B with these bit lengths, at this pose, has magnitude < 2^53, so that
// plain double arithmetic on the integers is exact (every value an integer representable in
// a double: no rounding happens). Bits add under ×, and a sum of k terms gains ceil(log2 k):
//   (M X)_i        <= max|M| · 3 max|X|            bM + bX + 2
//   V              = Dt M X + den DA T             max(bdt + bMX, bden + bDA + bT) + 1
//   (M n)_i        <= max|M| ‖n‖₁                  bM + bN        (M e likewise)
//   la, l0         = den DA Dt, DA Dt
//   A's own range  = Dt den own + DA (M n)·T       max(bdt + bden + bOwn, bDA + bMn + bT + 2) + 1
//   u = (M e_A) × e_B, |u_i| <= 2 max|M e_A| ‖e_B‖₁   bM + bE_A + bE_B + 1
//   projections    a · b over 3 terms              sum + 2; the judge multiplies by a denominator.
bool exact_in_doubles(const Bits& A, const Bits& B, const Small_pose& sp) {
  int bM = 0, bT = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    bT = std::max(bT, bits(sp.t[i]));
    for (std::size_t j = 0; j < 3; ++j) bM = std::max(bM, bits(sp.m[i][j]));
  }
  const int bden = bits(sp.den), bdt = bits(sp.dt);
  const int bMX = bM + A.x + 2;
  const int bV = std::max(bdt + bMX, bden + A.den + bT) + 1;
  const int bMn = bM + A.n, bMe = bM + A.e;
  const int bLa = bden + A.den + bdt, bL0 = A.den + bdt;
  const int bOwnA = std::max(bdt + bden + A.own, A.den + bMn + bT + 2) + 1;
  const int bu = bMe + B.e + 1;
  const int worst = std::max({
      bV, bOwnA, bLa, bu,
      bOwnA + B.den, bMn + B.x + 2 + bL0,        // kind 0: A's own axis
      B.n + bV + 2 + B.den, B.own + bLa,         // kind 1: B's face normal
      bu + bV + 2 + B.den, bu + B.x + 2 + bLa,   // kind 2: edge × edge
  });
  return worst <= 53;
}

// An int64 of at most 62 bits as an interval (a point interval up to 53 bits).
Interval int_interval64(std::int64_t x) {
  const std::int64_t lim = std::int64_t(1) << 53;
  if (x < lim && x > -lim) return Interval(static_cast<double>(x));
  return int_interval(Integer(static_cast<long>(x)));
}

bool all_small(const Pose& pose, const Pose_integers& pi) {
  bool ok = small_int(pose.matrix().den) && small_int(pi.dt);
  for (std::size_t i = 0; i < 3; ++i) {
    ok = ok && small_int(pi.t[i]);
    for (std::size_t j = 0; j < 3; ++j) ok = ok && small_int(pose.matrix().m[i][j]);
  }
  return ok;
}

bool finite_pose(const Pose& pose) {
  const Rotation_matrix& m = pose.matrix();
  auto ok = [](const std::pair<double, double>& iv) { return std::isfinite(iv.first) && std::isfinite(iv.second); };
  if (!ok(CGAL::to_interval(m.den))) return false;
  for (const auto& row : m.m)
    for (const Integer& z : row)
      if (!ok(CGAL::to_interval(z))) return false;
  for (int i = 0; i < 3; ++i)
    if (!ok(CGAL::to_interval(pose.translation()[i]))) return false;
  return true;
}

bool safe_for_doubles(const Pose& pose) {
  if (!(pose.matrix().den.get_d() < kCertifiedRangeMax)) return false;  // then |M_ij| <= |q|^2 too
  for (int i = 0; i < 3; ++i) {
    const Rational& c = pose.translation()[i];
    if (sgn(c) == 0) continue;
    double v = std::fabs(c.get_d());
    if (!(v > kCertifiedRangeMin && v < kCertifiedRangeMax)) return false;
  }
  return true;
}

// R = M / den and t rounded to nearest (double stages).
Real_frame real_frame(const Pose& pose) {
  Real_frame f;
  const Rotation_matrix& m = pose.matrix();
  const double den = m.den.get_d();
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) f.r[i][j] = m.m[i][j].get_d() / den;
    f.t[i] = pose.translation()[static_cast<int>(i)].get_d();
  }
  return f;
}

// The same from the pose's 64-bit form (when sp.t53), without GMP's rational-to-double
// conversion: M_ij and den have |.| < 2^62 and convert with one rounding to nearest each
// (none below 2^53), t_num_c and t_den_c below 2^53 exactly, and each quotient rounds once:
// at most 3 roundings for R_ij and 1 for t_c, within the 5 and 2 of the error model
// (proofs/relation-double-filter.md), so the certified stage's bound holds as it is (and
// |t_c| <= |t̃_c| (1 + 2^-50) still). Such a pose is always in the certified range
// (|q|² < 2^62 < 10^30; a nonzero |t_c| lies in (2^-53, 2^53)): safe_for_doubles holds.
Real_frame real_frame(const Small_pose& sp) {
  Real_frame f;
  const double den = static_cast<double>(sp.den);
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) f.r[i][j] = static_cast<double>(sp.m[i][j]) / den;
    f.t[i] = static_cast<double>(sp.t_num[i]) / static_cast<double>(sp.t_den[i]);
  }
  return f;
}

// Per-thread scratch of the stages.
struct Scratch {
  Box_cache boxes;
  Moved<double> real;
  Moved<Interval> iv;
  Moved<Int128> i128;
  Moved<double> d53;
  Moved<Integer> z;
  Open open1, open2, open3;
};

// Runs stage P over the pending pairs of `in`, with A's pieces moved by `frame`. Pairs still
// open go to `out`. Returns true when a pair is proven penetrating; sets `touching`.
template <class P, class T = typename P::T, class Frame>
bool resolve(P& p, const Prepared& a, const Prepared& b, const Open& in, Open& out, Moved<T>& moved,
             const Frame& frame, bool& touching, std::uint64_t& counter) {
  for (const Pending_pair& pp : in.pairs) {
    const Side<T>& A = moved.get(pp.a, side<T>(a.data[ix(pp.a)]), frame);
    const Side<T>& B = side<T>(b.data[ix(pp.b)]);
    const Verdict v = run_axes(p, A, B, pp.a, pp.b, pp.weak, Listed_axes{in.axes.data() + pp.first, in.axes.data() + pp.last},
                               out, counter);
    if (v == Verdict::penetrating) return true;
    if (v == Verdict::touching) touching = true;
  }
  return false;
}

Listed_axes listed(const Open& o, const Pending_pair& pp) {
  return {o.axes.data() + pp.first, o.axes.data() + pp.last};
}
// Copies a pending pair with its open axes from one list to another.
void move_pair(const Open& from, const Pending_pair& pp, Open& to) {
  const std::size_t first = to.axes.size();
  to.axes.insert(to.axes.end(), from.axes.begin() + static_cast<std::ptrdiff_t>(pp.first),
                 from.axes.begin() + static_cast<std::ptrdiff_t>(pp.last));
  to.pairs.push_back({pp.a, pp.b, pp.weak, first, to.axes.size()});
}

}  // namespace

// Access to a Body's pieces for relation() (friend of Body).
struct Body_access {
  static const Prepared& get(const Body& b) { return b.impl_->get(); }
  static Body::Impl& impl(const Body& b) { return *b.impl_; }
  static Body make(const Polyhedron& p, const internal::Body_options& o) {
    Body b(p);
    b.impl_->options = o;
    return b;
  }
};

namespace internal {
Body make_body(const Polyhedron& p, const Body_options& options) { return Body_access::make(p, options); }
Relation_method resolved_method(const Body& b) {
  return Body_access::impl(b).uses_pieces() ? Relation_method::convex_pieces : Relation_method::surface;
}
}  // namespace internal

Relation relation(const Body& a, const Body& b, const Pose& pose_of_a, Relation_stats* stats_out) {
  auto& ia = Body_access::impl(a);
  auto& ib = Body_access::impl(b);
  if (!ia.uses_pieces() || !ib.uses_pieces())
    return internal::surface_relation(ia.poly, ia.surface(), ib.poly, ib.surface(), pose_of_a, stats_out);
  Relation_stats local;
  Relation_stats& stats = stats_out ? *stats_out : local;
  ++stats.queries;
  const Prepared& pa = ia.get();
  const Prepared& pb = ib.get();

  thread_local Scratch s;
  s.open1.clear();
  bool touching = false;
  // The pose in integers, made on first need (the double stage decides most queries):
  // in 64 bits when it fits (`small`), in GMP otherwise or for the GMP stage.
  std::optional<Pose_integers> pi_store;
  auto ints = [&]() -> const Pose_integers& {
    if (!pi_store) pi_store = pose_integers(pose_of_a);
    return *pi_store;
  };
  bool small_done = false;
  std::optional<Small_pose> small_store;
  auto small = [&]() -> const std::optional<Small_pose>& {
    if (!small_done) {
      small_store = small_pose(pose_of_a);
      small_done = true;
    }
    return small_store;
  };
  auto fits_intervals = [&] { return small().has_value() || all_small(pose_of_a, ints()); };
  auto interval_frame = [&] {
    if (small()) return int_frame<Interval>(*small(), int_interval64);
    return int_frame<Interval>(pose_of_a, ints(), int_interval);
  };
  bool interval_done = false;  // stage 1 ran in intervals on the integers (stage 3's arithmetic)
  bool exact_counted = false;  // queries_with_exact already counts this query

  // Stage 2 on one pair at once, when stage 1 leaves it open (the last pair of open1): a
  // penetrating pair with an inconclusive axis (parallel edges give a zero cross product,
  // which rounded doubles cannot prove zero) would otherwise not end the traversal, and
  // stage 1 would visit every other pair first. Exact in doubles when the bit bound allows,
  // else checked Int128 (an overflow leaves the pair open for the later stages). Only
  // the order of the work changes: each pair's verdict is the one stage 2 gives it anyway.
  enum class Eager : std::uint8_t { unset, none, d53, i128 };
  Eager eager_mode = Eager::unset;
  Int_frame<double> eager_fd;
  Int_frame<Int128> eager_f128;
  auto eager = [&]() -> Verdict {
    if (eager_mode == Eager::unset) {
      if (!small()) {
        eager_mode = Eager::none;
      } else if (pa.all_d53 && pb.all_d53 && exact_in_doubles(pa.bits, pb.bits, *small())) {
        eager_mode = Eager::d53;
        eager_fd = int_frame<double>(*small(), [](std::int64_t x) { return static_cast<double>(x); });
        s.d53.reset(pa.pieces.size());
      } else {
        eager_mode = Eager::i128;
        eager_f128 = int_frame<Int128>(*small(), [](std::int64_t x) { return Int128::raw(x); });
        s.i128.reset(pa.pieces.size());
      }
    }
    if (eager_mode == Eager::none) return Verdict::unknown;
    const Pending_pair pp = s.open1.pairs.back();
    Open& scratch = s.open2;
    scratch.clear();
    std::uint64_t count = 0;
    Verdict v = Verdict::unknown;
    if (eager_mode == Eager::d53) {
      Exact<double> pd;
      v = run_axes(pd, s.d53.get(pp.a, *pa.data[ix(pp.a)].d53, eager_fd), *pb.data[ix(pp.b)].d53, pp.a, pp.b, pp.weak,
                   listed(s.open1, pp), scratch, count);
    } else {
      if (!pa.data[ix(pp.a)].i128 || !pb.data[ix(pp.b)].i128) return Verdict::unknown;
      try {
        Exact<Int128> p128;
        v = run_axes(p128, s.i128.get(pp.a, *pa.data[ix(pp.a)].i128, eager_f128), *pb.data[ix(pp.b)].i128, pp.a, pp.b,
                     pp.weak, listed(s.open1, pp), scratch, count);
      } catch (const CGAL::Uncertain_conversion_exception&) {  // 128-bit overflow: the pair stays open
        s.i128.ready[ix(pp.a)] = 0;
        scratch.clear();
        return Verdict::unknown;
      }
    }
    if (v == Verdict::unknown || !scratch.pairs.empty()) throw Internal_error("relation(): the exact stage left an axis open");
    stats.axis_tests += count;
    stats.exact_axis_tests += count;
    if (!exact_counted) {
      ++stats.queries_with_exact;
      exact_counted = true;
    }
    s.open1.axes.resize(pp.first);  // decided: off the open list
    s.open1.pairs.pop_back();
    return v;
  };

  const bool small53 = small() && small()->t53;
  if (pa.double_safe && pb.double_safe && (small53 || safe_for_doubles(pose_of_a))) {
    // Stage 1: certified doubles over the whole traversal.
    const Real_frame rf = small53 ? real_frame(*small()) : real_frame(pose_of_a);
    Box_mover<double> mover{rf.r, rf.t, 0, true};
    for (std::size_t i = 0; i < 3; ++i)
      // get_d truncates (relative error < 2u), a quotient of exact doubles rounds to nearest
      // (< u), so |t_i| <= |t̃_i| (1 + 2u) <= this bound.
      mover.t_mag = std::max(mover.t_mag, std::fabs(rf.t[i]) * (1 + 0x1p-50));
    s.real.reset(pa.pieces.size());
    Certified_double p;
    p.t_mag = mover.t_mag;
    const bool pen = broad_phase(pa, pb, mover, s.boxes, [&](int ia, int ib) {
      ++stats.piece_pairs_tested;
      p.ga = &pa.data[ix(ia)].mag;
      p.gb = &pb.data[ix(ib)].mag;
      const Side<double>& A = s.real.get(ia, pa.data[ix(ia)].real, rf);
      const Side<double>& B = pb.data[ix(ib)].real;
      Verdict v = run_axes(p, A, B, ia, ib, false, all_axes(A, B), s.open1, stats.axis_tests);
      if (v == Verdict::unknown) v = eager();
      if (v == Verdict::touching) touching = true;
      return v == Verdict::penetrating;
    });
    if (pen) return Relation::penetrating;
  } else if (finite_pose(pose_of_a) && fits_intervals()) {
    // Stage 1 in intervals: the traversal boxes from R = M / den and t as intervals, the
    // pairs on the integers (stage 3's arithmetic; pieces too large for it go on whole).
    std::array<std::array<std::pair<double, double>, 3>, 3> me;
    std::array<std::pair<double, double>, 3> te;
    const auto de = CGAL::to_interval(pose_of_a.matrix().den);
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) me[i][j] = CGAL::to_interval(pose_of_a.matrix().m[i][j]);
      te[i] = CGAL::to_interval(pose_of_a.translation()[static_cast<int>(i)]);
    }
    const Int_frame<Interval> fr = interval_frame();
    s.iv.reset(pa.pieces.size());
    bool pen;
    {
      CGAL::Protect_FPU_rounding<true> guard;  // rounding towards +inf for Interval_nt<false>
      Box_mover<Interval> mover;
      for (std::size_t i = 0; i < 3; ++i) {
        for (std::size_t j = 0; j < 3; ++j) mover.r[i][j] = Interval(me[i][j]) / Interval(de);
        mover.t[i] = Interval(te[i]);
      }
      Interval_policy p;
      pen = broad_phase(pa, pb, mover, s.boxes, [&](int ia, int ib) {
        ++stats.piece_pairs_tested;
        const Side<Interval>& B = pb.data[ix(ib)].iv;
        if (!pa.data[ix(ia)].iv_ok || !pb.data[ix(ib)].iv_ok) {  // too large for intervals
          const Side<Integer>& za = pa.data[ix(ia)].z;
          const Side<Integer>& zb = pb.data[ix(ib)].z;
          All_axes all = all_axes(za, zb);
          const std::size_t first = s.open1.axes.size();
          all([&](const Axis_ref& ax) {
            s.open1.axes.push_back(ax);
            return false;
          });
          s.open1.pairs.push_back({ia, ib, false, first, s.open1.axes.size()});
          return false;
        }
        const Side<Interval>& A = s.iv.get(ia, pa.data[ix(ia)].iv, fr);
        const Verdict v = run_axes(p, A, B, ia, ib, false, all_axes(A, B), s.open1, stats.axis_tests);
        if (v == Verdict::touching) touching = true;
        return v == Verdict::penetrating;
      });
    }
    if (pen) return Relation::penetrating;
    interval_done = true;
  } else {
    // Numbers beyond doubles: every pair, every axis, exactly.
    for (std::size_t ia = 0; ia < pa.pieces.size(); ++ia)
      for (std::size_t ib = 0; ib < pb.pieces.size(); ++ib) {
        All_axes all = all_axes(pa.data[ia].z, pb.data[ib].z);
        const std::size_t first = s.open1.axes.size();
        all([&](const Axis_ref& ax) {
          s.open1.axes.push_back(ax);
          return false;
        });
        s.open1.pairs.push_back({static_cast<int>(ia), static_cast<int>(ib), false, first, s.open1.axes.size()});
      }
    interval_done = true;
  }
  if (s.open1.pairs.empty()) return touching ? Relation::touching : Relation::separated;

  // Stage 2: exact integers, in doubles when the bit bound allows (then it decides every
  // open axis), else in checked 128-bit integers for pairs whose integers (and the pose's)
  // have <= 62 bits (an overflow passes the pair on with its open axes).
  Open* in = &s.open1;
  Open* out = &s.open2;
  auto done = [&] { return in->pairs.empty(); };
  if (small() && pa.all_d53 && pb.all_d53 && exact_in_doubles(pa.bits, pb.bits, *small())) {
    // Stage 2 in doubles: the same integers, every intermediate below 2^53, so exact.
    out->clear();
    const Int_frame<double> fd = int_frame<double>(*small(), [](std::int64_t x) { return static_cast<double>(x); });
    s.d53.reset(pa.pieces.size());
    Exact<double> pd;
    std::uint64_t count = 0;
    bool v_pen = false;
    for (const Pending_pair& pp : in->pairs) {
      const Side<double>& A = s.d53.get(pp.a, *pa.data[ix(pp.a)].d53, fd);
      const Side<double>& B = *pb.data[ix(pp.b)].d53;
      const Verdict v = run_axes(pd, A, B, pp.a, pp.b, pp.weak, listed(*in, pp), *out, count);
      if (v == Verdict::penetrating) {
        v_pen = true;
        break;
      }
      if (v == Verdict::touching) touching = true;
    }
    stats.axis_tests += count;
    stats.exact_axis_tests += count;
    if (!exact_counted) ++stats.queries_with_exact;
    if (v_pen) return Relation::penetrating;
    if (!out->pairs.empty()) throw Internal_error("relation(): the exact stage left an axis open");
    return touching ? Relation::touching : Relation::separated;
  }
  if (small() && eager_mode != Eager::i128) {  // (eager already ran Int128 on every open pair)
    out->clear();
    const Int_frame<Int128> f128 = int_frame<Int128>(*small(), [](std::int64_t x) { return Int128::raw(x); });
    s.i128.reset(pa.pieces.size());
    Exact<Int128> p128;
    bool ran = false;
    for (const Pending_pair& pp : in->pairs) {
      if (pa.data[ix(pp.a)].i128 && pb.data[ix(pp.b)].i128) {
        const std::size_t mark_axes = out->axes.size(), mark_pairs = out->pairs.size();
        std::uint64_t count = 0;
        ran = true;
        try {
          const Side<Int128>& A = s.i128.get(pp.a, *pa.data[ix(pp.a)].i128, f128);
          const Side<Int128>& B = *pb.data[ix(pp.b)].i128;
          const Verdict v = run_axes(p128, A, B, pp.a, pp.b, pp.weak, listed(*in, pp), *out, count);
          stats.axis_tests += count;
          stats.exact_axis_tests += count;
          if (v == Verdict::penetrating) {
            if (!exact_counted) ++stats.queries_with_exact;
            return Relation::penetrating;
          }
          if (v == Verdict::touching) touching = true;
          continue;
        } catch (const CGAL::Uncertain_conversion_exception&) {
          out->axes.resize(mark_axes);  // 128-bit overflow
          out->pairs.resize(mark_pairs);
          s.i128.ready[ix(pp.a)] = 0;
        }
      }
      move_pair(*in, pp, *out);
    }
    if (ran && !exact_counted) {
      ++stats.queries_with_exact;
      exact_counted = true;
    }
    std::swap(in, out);
    if (done()) return touching ? Relation::touching : Relation::separated;
  }

  // Stage 3: intervals on the integers, on the open axes (unless stage 1 ran them).
  if (!interval_done && fits_intervals()) {
    out->clear();
    const Int_frame<Interval> fr = interval_frame();
    s.iv.reset(pa.pieces.size());
    Open& fit = s.open3;  // the pairs whose pieces are small enough for intervals
    fit.clear();
    for (const Pending_pair& pp : in->pairs)
      move_pair(*in, pp, pa.data[ix(pp.a)].iv_ok && pb.data[ix(pp.b)].iv_ok ? fit : *out);
    bool pen;
    {
      CGAL::Protect_FPU_rounding<true> guard;
      Interval_policy p;
      pen = resolve(p, pa, pb, fit, *out, s.iv, fr, touching, stats.axis_tests);
    }
    if (pen) return Relation::penetrating;
    std::swap(in, out);
    if (done()) return touching ? Relation::touching : Relation::separated;
  }

  // Stage 4: exact mpz.
  if (!exact_counted) ++stats.queries_with_exact;
  ++stats.queries_with_gmp;
  out->clear();
  const Int_frame<Integer> fz = int_frame<Integer>(pose_of_a, ints(), [](const Integer& z) { return z; });
  s.z.reset(pa.pieces.size());
  Exact<Integer> pz;
  std::uint64_t count = 0;
  const bool pen = resolve(pz, pa, pb, *in, *out, s.z, fz, touching, count);
  stats.axis_tests += count;
  stats.exact_axis_tests += count;
  stats.gmp_axis_tests += count;
  if (pen) return Relation::penetrating;
  if (!out->pairs.empty()) throw Internal_error("relation(): the exact stage left an axis open");
  return touching ? Relation::touching : Relation::separated;
}

bool interiors_intersect(const Body& a, const Body& b, const Pose& pose_of_a) {
  return relation(a, b, pose_of_a) == Relation::penetrating;
}

namespace internal {

Relation relation_double(const Body& a, const Body& b, const Pose& pose_of_a) {
  const Prepared& pa = Body_access::get(a);
  const Prepared& pb = Body_access::get(b);
  thread_local Scratch s;
  s.open1.clear();
  const Real_frame rf = real_frame(pose_of_a);
  const Box_mover<double> mover{rf.r, rf.t, 0, false};
  s.real.reset(pa.pieces.size());
  Plain_double p;
  bool touching = false;
  std::uint64_t count = 0;
  const bool pen = broad_phase(pa, pb, mover, s.boxes, [&](int ia, int ib) {
    const Side<double>& A = s.real.get(ia, pa.data[ix(ia)].real, rf);
    const Side<double>& B = pb.data[ix(ib)].real;
    const Verdict v = run_axes(p, A, B, ia, ib, false, all_axes(A, B), s.open1, count);
    if (v == Verdict::touching) touching = true;
    return v == Verdict::penetrating;
  });
  if (pen) return Relation::penetrating;
  return touching ? Relation::touching : Relation::separated;
}

Relation relation_exact(const Body& a, const Body& b, const Pose& pose_of_a) {
  const Prepared& pa = Body_access::get(a);
  const Prepared& pb = Body_access::get(b);
  Open all, rest;
  for (std::size_t ia = 0; ia < pa.pieces.size(); ++ia)
    for (std::size_t ib = 0; ib < pb.pieces.size(); ++ib) {
      const std::size_t first = all.axes.size();
      all_axes(pa.data[ia].z, pb.data[ib].z)([&](const Axis_ref& ax) {
        all.axes.push_back(ax);
        return false;
      });
      all.pairs.push_back({static_cast<int>(ia), static_cast<int>(ib), false, first, all.axes.size()});
    }
  const Int_frame<Integer> fz = int_frame<Integer>(pose_of_a, pose_integers(pose_of_a), [](const Integer& z) { return z; });
  Moved<Integer> moved;
  moved.reset(pa.pieces.size());
  Exact<Integer> pz;
  bool touching = false;
  std::uint64_t count = 0;
  if (resolve(pz, pa, pb, all, rest, moved, fz, touching, count)) return Relation::penetrating;
  if (!rest.pairs.empty()) throw Internal_error("relation_exact(): an axis left open");
  return touching ? Relation::touching : Relation::separated;
}

}  // namespace internal

}  // namespace cstate
