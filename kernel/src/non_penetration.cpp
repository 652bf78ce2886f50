// non_penetration.cpp — exact relation (separated / touching / penetrating) of two bodies
// (DESIGN.md §5).
//
// Guarantee: relation() is exact. Every answer is decided by a filter stage that proves its
// answer (certified doubles with a rigorous error bound, or outward-rounded intervals) or by
// integer arithmetic (GMP mpz over common denominators). No tolerance takes part in any
// decision: the error bounds only decide when a float answer is certain.
// internal::relation_double() runs the same filter code as stage 1 below (Filter<double>,
// real coordinates R x + t with R = M / |q|^2) on plain doubles and trusts it: it is NOT
// exact and exists for benchmarks only. (Stage 2 uses its own integer-scaled code,
// Int_filter; the double instantiation of Filter is untouched by it.)
//
// Method.
//  * Body: the convex pieces of the body (convex_decomposition, once, in its own frame);
//    per piece its vertices scaled to integers over one common denominator, its face
//    normals and edge directions (coprime integers), their interval and double images,
//    the range of each own face normal over the piece, and a box; a static BVH over the
//    piece boxes.
//  * Query (pose C of A): dual BVH traversal; a node or piece box of A is moved by C and
//    widened by the filter stage's rigorous error (slack or outward rounding); a pair whose
//    boxes are strictly disjoint is separated.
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
//  * Filters, in three stages, each answering only when certain:
//     1. certified doubles: the whole traversal and every axis in double arithmetic with a
//        static forward error bound (γ_32 · magnitude, see kErr); settles strict separation
//        and clear overlap; used when all inputs lie in a safe range (no overflow/underflow);
//     2. intervals (CGAL::Interval_nt<false> under Protect_FPU_rounding) for the pairs that
//        stage 1 left open, evaluated on INTEGERS: the same quantities as the exact stage
//        (integer vertices over a common denominator per piece, integer axes M n_A, n_B,
//        (M e_A) × e_B, cross-multiplied by the positive denominators; see Int_filter).
//        Integers of at most 53 bits convert to point intervals, and every sum and product
//        of such point intervals whose value stays below 2^53 in magnitude is exact, so when
//        the numbers are small the projections of touching features come out as equal point
//        intervals and the tie is certain (weak separation proven without the exact stage).
//        Larger numbers give rounded (still rigorous) intervals and the exact stage decides;
//        correctness never depends on the size;
//     3. exact integers (GMP mpz over common denominators) for the axes still open.
//    A pair proven penetrating ends the query at once; exact work starts only after all
//    pairs have been filtered. Exact data of A's moved pieces are made lazily, once per piece
//    per query. Relation_stats counts pairs, axis evaluations and the exact ones.
#include "cstate/kernel/non_penetration.hpp"

#include "cstate/kernel/error.hpp"

#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/gmpxx.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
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

using Interval = CGAL::Interval_nt<false>;  // requires rounding towards +inf (guard below)

// The input range in which the certified double stage's error model holds (no overflow,
// no underflow). These bounds decide only which filter stage may run, never an answer:
// inputs outside the range skip stage 1 and go to the interval and exact stages.
constexpr double kCertifiedRangeMin = 1e-30;
constexpr double kCertifiedRangeMax = 1e30;
template <class NT>
using V3 = std::array<NT, 3>;
using IV3 = std::array<Integer, 3>;

// ---- number-type helpers shared by the double and the interval instantiation ----------

inline bool sure(bool b) { return b; }
inline bool sure(CGAL::Uncertain<bool> b) { return b.inf(); }
inline bool sure_not(bool b) { return !b; }
inline bool sure_not(CGAL::Uncertain<bool> b) { return !b.sup(); }

inline double nt_min(double a, double b) { return a < b ? a : b; }
inline double nt_max(double a, double b) { return a < b ? b : a; }
inline Interval nt_min(const Interval& a, const Interval& b) {
  return Interval(std::min(a.inf(), b.inf()), std::min(a.sup(), b.sup()));
}
inline Interval nt_max(const Interval& a, const Interval& b) {
  return Interval(std::max(a.inf(), b.inf()), std::max(a.sup(), b.sup()));
}
inline double lower(double a) { return a; }
inline double upper(double a) { return a; }
inline double lower(const Interval& a) { return a.inf(); }
inline double upper(const Interval& a) { return a.sup(); }
inline double nt_abs(double a) { return std::fabs(a); }
inline Interval nt_abs(const Interval& a) { return CGAL::abs(a); }
inline bool certainly_zero(double a) { return a == 0.0; }
inline bool certainly_zero(const Interval& a) { return a.inf() == 0.0 && a.sup() == 0.0; }
inline bool maybe_zero(double a) { return a == 0.0; }
inline bool maybe_zero(const Interval& a) { return a.inf() <= 0.0 && a.sup() >= 0.0; }

// Conversions (called with the default rounding mode, outside the interval guard).
template <class NT>
NT from_rational(const Rational& r);
template <>
double from_rational<double>(const Rational& r) { return r.get_d(); }
template <class NT>
inline NT dot3(const V3<NT>& a, const V3<NT>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <class NT>
inline V3<NT> cross3(const V3<NT>& a, const V3<NT>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// ---- per-body data ----------------------------------------------------------------------

struct Box {
  std::array<double, 3> lo{}, hi{};
};

inline bool strictly_disjoint(const Box& a, const Box& b) {
  for (int i = 0; i < 3; ++i)
    if (a.hi[static_cast<std::size_t>(i)] < b.lo[static_cast<std::size_t>(i)] ||
        b.hi[static_cast<std::size_t>(i)] < a.lo[static_cast<std::size_t>(i)])
      return true;
  return false;
}

// A box as centre and half extents in NT; for intervals, every point of the box is c + d
// with |d_i| <= h_i for some c in the centre interval and h in the half-extent interval.
template <class NT>
struct Center_box {
  V3<NT> center, half;
};

template <class NT>
struct Float_piece {
  std::vector<V3<NT>> vertices;
  std::vector<V3<NT>> normals;
  std::vector<NT> own_min, own_max;  // range of normals[k] · x over the vertices
  std::vector<V3<NT>> edges;
};

struct Exact_piece {
  std::vector<IV3> vertices;  // den * vertex, integers
  Integer den;                // > 0
  std::vector<IV3> normals;
  std::vector<IV3> edges;
};

// The integers of Exact_piece as intervals for stage 2 (Int_filter): point intervals when
// an integer has at most 53 bits, enclosures otherwise.
struct Int_piece {
  std::vector<V3<Interval>> vertices;      // X = den * vertex
  std::vector<V3<Interval>> normals, edges;
  std::vector<Interval> own_min, own_max;  // range of normals[k] · X over the vertices
  Interval den;
  bool ok = true;  // every input integer has at most kIntBits bits (see Int_filter)
};

// Stage 2 bound on the bits of each input integer: the deepest stage-2 expression is a
// product of 7 such integers with a few additions (< 2^(7 * 128 + 16)), so no interval
// bound overflows to infinity (and no NaN can appear). Larger data go to the exact stage.
constexpr std::size_t kIntBits = 128;

inline Interval int_interval(const Integer& z) {
  if (mpz_sizeinbase(z.get_mpz_t(), 2) <= 53) return Interval(z.get_d());  // exact
  return Interval(CGAL::to_interval(z));
}
inline bool small_int(const Integer& z) { return mpz_sizeinbase(z.get_mpz_t(), 2) <= kIntBits; }
inline V3<Interval> int_interval(const IV3& v) { return {int_interval(v[0]), int_interval(v[1]), int_interval(v[2])}; }
inline bool small_int(const IV3& v) { return small_int(v[0]) && small_int(v[1]) && small_int(v[2]); }

// Magnitude bounds for the certified double stage (upper bounds, exact values rounded up).
struct Magnitudes {
  double x = 0;                  // max |coordinate| over the vertices
  std::vector<double> normal1;   // ||n||_1 per face normal
  std::vector<double> edge1;     // ||e||_1 per edge direction
  bool ok = true;                // all data in the safe double range (no overflow/underflow)
};

struct Piece_data {
  Exact_piece exact;
  Float_piece<double> fd;
  Int_piece ii;
  Magnitudes mag;
  Box box;  // own frame, outward rounded
  Center_box<double> cb_d;
  Center_box<Interval> cb_i;
};

struct Bvh_node {
  Box box;
  Center_box<double> cb_d;
  Center_box<Interval> cb_i;
  double size = 0;  // sum of extents (descent heuristic)
  int left = -1, right = -1;
  int begin = 0, end = 0;  // range in Body::Impl::order (leaves)
  bool leaf() const { return left < 0; }
};

template <class NT>
const Float_piece<NT>& float_piece(const Piece_data& p);
template <>
const Float_piece<double>& float_piece<double>(const Piece_data& p) { return p.fd; }
template <class NT>
const Center_box<NT>& center_box(const Piece_data& p);
template <>
const Center_box<double>& center_box<double>(const Piece_data& p) { return p.cb_d; }
template <>
const Center_box<Interval>& center_box<Interval>(const Piece_data& p) { return p.cb_i; }
template <class NT>
const Center_box<NT>& center_box(const Bvh_node& p);
template <>
const Center_box<double>& center_box<double>(const Bvh_node& p) { return p.cb_d; }
template <>
const Center_box<Interval>& center_box<Interval>(const Bvh_node& p) { return p.cb_i; }

IV3 to_integer_vec(const Vec3& v) {
  for (int i = 0; i < 3; ++i)
    if (v[i].get_den() != 1) throw Precondition_error("convex piece normal or edge direction is not integral");
  return {v.x.get_num(), v.y.get_num(), v.z.get_num()};
}

void make_center_boxes(const Box& b, Center_box<double>& d, Center_box<Interval>& iv) {
  for (std::size_t i = 0; i < 3; ++i) {
    d.center[i] = 0.5 * (b.lo[i] + b.hi[i]);
    d.half[i] = 0.5 * (b.hi[i] - b.lo[i]);
  }
  CGAL::Protect_FPU_rounding<true> guard;
  for (std::size_t i = 0; i < 3; ++i) {
    Interval lo(b.lo[i]), hi(b.hi[i]);
    iv.center[i] = (lo + hi) * Interval(0.5);
    iv.half[i] = (hi - lo) * Interval(0.5);
  }
}

Piece_data make_piece_data(const Convex_piece& piece) {
  Piece_data d;
  if (piece.vertices.empty() || piece.face_normals.size() != piece.face_offsets.size())
    throw Precondition_error("malformed convex piece");
  // Exact: common denominator of the vertex coordinates.
  Exact_piece& e = d.exact;
  e.den = 1;
  for (const Vec3& v : piece.vertices)
    for (int i = 0; i < 3; ++i) mpz_lcm(e.den.get_mpz_t(), e.den.get_mpz_t(), v[i].get_den_mpz_t());
  for (const Vec3& v : piece.vertices) {
    IV3 x;
    for (int i = 0; i < 3; ++i) x[static_cast<std::size_t>(i)] = v[i].get_num() * (e.den / v[i].get_den());
    e.vertices.push_back(std::move(x));
  }
  for (const Vec3& n : piece.face_normals) e.normals.push_back(to_integer_vec(n));
  for (const Vec3& u : piece.edge_directions) e.edges.push_back(to_integer_vec(u));

  auto fill = [&](auto& f, auto tag) {
    using NT = decltype(tag);
    for (const Vec3& v : piece.vertices)
      f.vertices.push_back({from_rational<NT>(v.x), from_rational<NT>(v.y), from_rational<NT>(v.z)});
    for (const Vec3& n : piece.face_normals) {
      f.normals.push_back({from_rational<NT>(n.x), from_rational<NT>(n.y), from_rational<NT>(n.z)});
      Rational mn = dot(n, piece.vertices[0]), mx = mn;
      for (const Vec3& v : piece.vertices) {
        Rational p = dot(n, v);
        if (p < mn) mn = p;
        if (p > mx) mx = p;
      }
      f.own_min.push_back(from_rational<NT>(mn));
      f.own_max.push_back(from_rational<NT>(mx));
    }
    for (const Vec3& u : piece.edge_directions)
      f.edges.push_back({from_rational<NT>(u.x), from_rational<NT>(u.y), from_rational<NT>(u.z)});
  };
  fill(d.fd, double());
  // Stage 2 integers.
  Int_piece& ii = d.ii;
  ii.den = int_interval(e.den);
  ii.ok = small_int(e.den);
  for (const IV3& x : e.vertices) {
    ii.vertices.push_back(int_interval(x));
    ii.ok = ii.ok && small_int(x);
  }
  {
    Integer p, mn, mx;
    for (const IV3& n : e.normals) {
      ii.normals.push_back(int_interval(n));
      ii.ok = ii.ok && small_int(n);
      for (std::size_t v = 0; v < e.vertices.size(); ++v) {
        p = n[0] * e.vertices[v][0] + n[1] * e.vertices[v][1] + n[2] * e.vertices[v][2];
        if (v == 0 || p < mn) mn = p;
        if (v == 0 || p > mx) mx = p;
      }
      ii.own_min.push_back(int_interval(mn));
      ii.own_max.push_back(int_interval(mx));
    }
  }
  for (const IV3& u : e.edges) {
    ii.edges.push_back(int_interval(u));
    ii.ok = ii.ok && small_int(u);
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
    const auto b0 = CGAL::to_interval(piece.vertices[0][i]);
    d.box.lo[k] = b0.first;
    d.box.hi[k] = b0.second;
    for (const Vec3& v : piece.vertices) {
      const auto b = CGAL::to_interval(v[i]);
      d.box.lo[k] = std::min(d.box.lo[k], b.first);
      d.box.hi[k] = std::max(d.box.hi[k], b.second);
    }
  }
  make_center_boxes(d.box, d.cb_d, d.cb_i);
  return d;
}

}  // namespace

struct Body::Impl {
  Polyhedron poly;
  std::vector<Convex_piece> pieces;
  std::vector<Piece_data> data;
  std::vector<Bvh_node> nodes;  // nodes[0] is the root
  std::vector<int> order;       // piece ids in leaf order
  bool double_safe = true;      // every piece in the range of the certified double stage

  explicit Impl(const Polyhedron& p) : poly(p) {}

  int build(int begin, int end) {
    Bvh_node node;
    node.begin = begin;
    node.end = end;
    node.box = data[static_cast<std::size_t>(order[static_cast<std::size_t>(begin)])].box;
    for (int k = begin; k < end; ++k) {
      const Box& b = data[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])].box;
      for (std::size_t i = 0; i < 3; ++i) {
        node.box.lo[i] = std::min(node.box.lo[i], b.lo[i]);
        node.box.hi[i] = std::max(node.box.hi[i], b.hi[i]);
      }
    }
    make_center_boxes(node.box, node.cb_d, node.cb_i);
    for (std::size_t i = 0; i < 3; ++i) node.size += node.box.hi[i] - node.box.lo[i];
    int id = static_cast<int>(nodes.size());
    nodes.push_back(node);
    if (end - begin <= 2) return id;
    // Median split on the longest axis of the box centres.
    std::array<double, 3> clo{}, chi{};
    clo.fill(INFINITY);
    chi.fill(-INFINITY);
    auto centre = [&](int piece, std::size_t i) {
      const Box& b = data[static_cast<std::size_t>(piece)].box;
      return 0.5 * (b.lo[i] + b.hi[i]);
    };
    for (int k = begin; k < end; ++k)
      for (std::size_t i = 0; i < 3; ++i) {
        clo[i] = std::min(clo[i], centre(order[static_cast<std::size_t>(k)], i));
        chi[i] = std::max(chi[i], centre(order[static_cast<std::size_t>(k)], i));
      }
    std::size_t axis = 0;
    for (std::size_t i = 1; i < 3; ++i)
      if (chi[i] - clo[i] > chi[axis] - clo[axis]) axis = i;
    int mid = begin + (end - begin) / 2;
    std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                     [&](int x, int y) { return centre(x, axis) < centre(y, axis); });
    int l = build(begin, mid);
    int r = build(mid, end);
    nodes[static_cast<std::size_t>(id)].left = l;
    nodes[static_cast<std::size_t>(id)].right = r;
    return id;
  }
};

Body::Body(const Polyhedron& p) : impl_(std::make_unique<Impl>(p)) {
  impl_->pieces = convex_decomposition(impl_->poly);
  if (impl_->pieces.empty()) throw Precondition_error("body '" + p.name() + "' has no convex pieces");
  for (const Convex_piece& piece : impl_->pieces) impl_->data.push_back(make_piece_data(piece));
  impl_->order.resize(impl_->pieces.size());
  for (std::size_t i = 0; i < impl_->order.size(); ++i) impl_->order[i] = static_cast<int>(i);
  impl_->build(0, static_cast<int>(impl_->order.size()));
  for (const Piece_data& d : impl_->data) impl_->double_safe = impl_->double_safe && d.mag.ok;
}
Body::~Body() = default;
Body::Body(Body&&) noexcept = default;
Body& Body::operator=(Body&&) noexcept = default;

const Polyhedron& Body::polyhedron() const { return impl_->poly; }
std::size_t Body::piece_count() const { return impl_->pieces.size(); }
const std::vector<Convex_piece>& Body::pieces() const { return impl_->pieces; }

namespace {

// ---- the filter (shared by the interval and the double instantiation) ------------------

enum class Verdict : std::uint8_t { separated, touching, penetrating, unknown };
enum class Axis_verdict : std::uint8_t { strict, weak, overlap, unknown };

// kind 0: face normal i of A's piece; 1: face normal i of B's piece; 2: A edge i × B edge j.
struct Axis_ref {
  std::uint8_t kind;
  std::uint32_t i, j;
};

struct Pending_pair {
  int a, b;           // piece ids
  bool weak;          // some axis was already proven to separate weakly
  std::size_t first;  // range in the axis list
  std::size_t last;
};

template <class NT>
inline Axis_verdict classify(const NT& a0, const NT& a1, const NT& b0, const NT& b1) {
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

template <class NT>
inline void project(const std::vector<V3<NT>>& pts, const V3<NT>& u, NT& mn, NT& mx) {
  mn = dot3(u, pts[0]);
  mx = mn;
  for (std::size_t k = 1; k < pts.size(); ++k) {
    NT p = dot3(u, pts[k]);
    mn = nt_min(mn, p);
    mx = nt_max(mx, p);
  }
}

template <class NT>
struct Moved_piece {
  std::vector<V3<NT>> vertices, normals, edges;
  std::vector<NT> shift;  // (R n) · t
  Box box;
};

template <class NT>
struct Filter_scratch {
  std::vector<Moved_piece<NT>> moved;
  std::vector<char> moved_ready, box_ready, node_ready;
  std::vector<Box> node_box;
  std::vector<std::pair<int, int>> stack;
  std::vector<Axis_ref> axes;
  std::vector<Pending_pair> pending;
};

// The certified double stage. Every computed projection p̃ is a +,−,× expression of depth
// k <= 32 in inputs converted with relative error <= 2u (u = 2^-53; truncation counts as two
// rounding factors), so |p̃ − p| <= γ_32 · p̄ (Higham, Accuracy and Stability, §3.1), where p̄
// is the same expression on absolute values, bounded from the magnitudes: |R_ij| <= 1,
// |x_j| <= X, |t_c| <= T, integer normals and edges by their 1-norms. kErr = 64u covers γ_32
// with a factor of 2 for the rounding of the bound itself and of the final subtraction.
constexpr double kErr = 64.0 * 0x1p-53;
// Part of the rigorous error bound of stage 1 (not a tolerance): an absolute term for
// underflow. In the certified range (nonzero inputs and |t_c| in [kCertifiedRangeMin,
// kCertifiedRangeMax], |q|^2 < kCertifiedRangeMax) no intermediate result comes near the
// subnormal range, so 2^-664 over-covers it.
constexpr double kTiny = 0x1p-664;

template <class NT>
inline Axis_verdict classify_certified(const NT& a0, const NT& a1, const NT& b0, const NT& b1, double e) {
  if (b0 - a1 > e || a0 - b1 > e) return Axis_verdict::strict;
  if (a1 - b0 > e && b1 - a0 > e) return Axis_verdict::overlap;
  return Axis_verdict::unknown;
}

struct Int_filter;
Verdict int_test_pair(Int_filter& f, int pa, int pb);

// NT = Interval: rigorous interval filter; its traversal boxes come from R = M / |q|^2 and t
// as intervals, its piece pairs are tested on integers by Int_filter (stage 2).
// NT = double, certified: doubles with the error bound above (never proves equality, so
// exact ties go on to the interval stage).
// NT = double, not certified: plain doubles (relation_double, not exact).
template <class NT, bool certified = false>
struct Filter {
  const Body::Impl& a;
  const Body::Impl& b;
  std::array<V3<NT>, 3> r;  // rotation rows
  V3<NT> t;
  Filter_scratch<NT>& s;
  Relation_stats& stats;
  double t_mag = 0;  // certified: max |t_c| (upper bound)
  bool touching = false;
  Int_filter* ints = nullptr;  // NT = Interval: the stage-2 pair test

  Axis_verdict judge(const NT& a0, const NT& a1, const NT& b0, const NT& b1, double mag) const {
    if constexpr (certified) return classify_certified(a0, a1, b0, b1, kErr * mag + kTiny);
    else return classify(a0, a1, b0, b1);
  }

  V3<NT> rotate(const V3<NT>& v) const { return {dot3(r[0], v), dot3(r[1], v), dot3(r[2], v)}; }

  Box moved_box(const Center_box<NT>& cb) const {
    Box out;
    V3<NT> c = rotate(cb.center);
    for (std::size_t i = 0; i < 3; ++i) {
      NT c_i = c[i] + t[i];
      NT h_i = nt_abs(r[i][0]) * cb.half[0] + nt_abs(r[i][1]) * cb.half[1] + nt_abs(r[i][2]) * cb.half[2];
      out.lo[i] = lower(c_i - h_i);
      out.hi[i] = upper(c_i + h_i);
    }
    if constexpr (certified) {
      // The same error model as the axes: the box coordinates are +,−,× expressions of the
      // centre and half extents (themselves rounded from the exact box) of small depth.
      double mc = 0;
      for (std::size_t i = 0; i < 3; ++i) mc = std::max(mc, std::fabs(cb.center[i]) + std::fabs(cb.half[i]));
      const double slack = kErr * (4 * mc + t_mag) + kTiny;
      for (std::size_t i = 0; i < 3; ++i) {
        out.lo[i] -= slack;
        out.hi[i] += slack;
      }
    }
    return out;
  }

  const Box& node_box(int n) {
    auto k = static_cast<std::size_t>(n);
    if (!s.node_ready[k]) {
      s.node_box[k] = moved_box(center_box<NT>(a.nodes[k]));
      s.node_ready[k] = 1;
    }
    return s.node_box[k];
  }
  const Box& piece_box(int p) {
    auto k = static_cast<std::size_t>(p);
    if (!s.box_ready[k]) {
      s.moved[k].box = moved_box(center_box<NT>(a.data[k]));
      s.box_ready[k] = 1;
    }
    return s.moved[k].box;
  }
  const Moved_piece<NT>& moved(int p) {
    auto k = static_cast<std::size_t>(p);
    Moved_piece<NT>& m = s.moved[k];
    if (!s.moved_ready[k]) {
      const Float_piece<NT>& f = float_piece<NT>(a.data[k]);
      m.vertices.resize(f.vertices.size());
      for (std::size_t i = 0; i < f.vertices.size(); ++i) {
        V3<NT> x = rotate(f.vertices[i]);
        m.vertices[i] = {x[0] + t[0], x[1] + t[1], x[2] + t[2]};
      }
      m.normals.resize(f.normals.size());
      m.shift.resize(f.normals.size());
      for (std::size_t i = 0; i < f.normals.size(); ++i) {
        m.normals[i] = rotate(f.normals[i]);
        m.shift[i] = dot3(m.normals[i], t);
      }
      m.edges.resize(f.edges.size());
      for (std::size_t i = 0; i < f.edges.size(); ++i) m.edges[i] = rotate(f.edges[i]);
      s.moved_ready[k] = 1;
    }
    return m;
  }

  // Separating-axis test of A's piece pa (moved) against B's piece pb. The interval
  // instantiation delegates to the integer-scaled Int_filter; the double instantiations
  // (stage 1, relation_double) run test_pair_float.
  Verdict test_pair(int pa, int pb) {
    if constexpr (std::is_same_v<NT, Interval>) return int_test_pair(*ints, pa, pb);
    else return test_pair_float(pa, pb);
  }

  Verdict test_pair_float(int pa, int pb) {
    ++stats.piece_pairs_tested;
    const Float_piece<NT>& fa = float_piece<NT>(a.data[static_cast<std::size_t>(pa)]);
    const Float_piece<NT>& fb = float_piece<NT>(b.data[static_cast<std::size_t>(pb)]);
    const Moved_piece<NT>& ma = moved(pa);
    const Magnitudes& ga = a.data[static_cast<std::size_t>(pa)].mag;
    const Magnitudes& gb = b.data[static_cast<std::size_t>(pb)].mag;
    const double xa = 2 * ga.x + t_mag;  // bound on the magnitude of moved A coordinates
    const std::size_t first = s.axes.size();
    bool weak = false;
    NT a0, a1, b0, b1;
    auto settle = [&](Axis_verdict v, std::uint8_t kind, std::size_t i, std::size_t j) {
      ++stats.axis_tests;
      if (v == Axis_verdict::weak) weak = true;
      else if (v == Axis_verdict::unknown)
        s.axes.push_back({kind, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)});
      return v == Axis_verdict::strict;
    };
    for (std::size_t k = 0; k < ma.normals.size(); ++k) {
      a0 = fa.own_min[k] + ma.shift[k];
      a1 = fa.own_max[k] + ma.shift[k];
      project(fb.vertices, ma.normals[k], b0, b1);
      // magnitudes: own range <= |n|_1 X_A, shift <= 2|n|_1 T, B side <= 2|n|_1 X_B
      const double m = certified ? ga.normal1[k] * (ga.x + 2 * t_mag + 2 * gb.x) : 0.0;
      if (settle(judge(a0, a1, b0, b1, m), 0, k, 0)) {
        s.axes.resize(first);
        return Verdict::separated;
      }
    }
    for (std::size_t k = 0; k < fb.normals.size(); ++k) {
      project(ma.vertices, fb.normals[k], a0, a1);
      const double m = certified ? gb.normal1[k] * (xa + gb.x) : 0.0;
      if (settle(judge(a0, a1, fb.own_min[k], fb.own_max[k], m), 1, k, 0)) {
        s.axes.resize(first);
        return Verdict::separated;
      }
    }
    for (std::size_t i = 0; i < ma.edges.size(); ++i) {
      for (std::size_t j = 0; j < fb.edges.size(); ++j) {
        V3<NT> u = cross3(ma.edges[i], fb.edges[j]);
        if constexpr (!certified) {
          // A computed zero proves nothing in the certified stage: there a (near) zero axis
          // simply stays unknown (every difference is within the error bound).
          if (certainly_zero(u[0]) && certainly_zero(u[1]) && certainly_zero(u[2])) continue;  // parallel
          if (maybe_zero(u[0]) && maybe_zero(u[1]) && maybe_zero(u[2])) {
            settle(Axis_verdict::unknown, 2, i, j);
            continue;
          }
        }
        project(ma.vertices, u, a0, a1);
        project(fb.vertices, u, b0, b1);
        const double m = certified ? 2 * ga.edge1[i] * gb.edge1[j] * (xa + gb.x) : 0.0;
        if (settle(judge(a0, a1, b0, b1, m), 2, i, j)) {
          s.axes.resize(first);
          return Verdict::separated;
        }
      }
    }
    if (s.axes.size() > first) {
      s.pending.push_back({pa, pb, weak, first, s.axes.size()});
      return Verdict::unknown;
    }
    return weak ? Verdict::touching : Verdict::penetrating;
  }

  // Leaf-pair work; returns true when a pair is proven penetrating.
  bool leaves(const Bvh_node& na, const Bvh_node& nb) {
    for (int ka = na.begin; ka < na.end; ++ka) {
      int pa = a.order[static_cast<std::size_t>(ka)];
      const Box& ba = piece_box(pa);
      for (int kb = nb.begin; kb < nb.end; ++kb) {
        int pb = b.order[static_cast<std::size_t>(kb)];
        if (strictly_disjoint(ba, b.data[static_cast<std::size_t>(pb)].box)) continue;
        Verdict v = test_pair(pa, pb);
        if (v == Verdict::penetrating) return true;
        if (v == Verdict::touching) touching = true;
      }
    }
    return false;
  }

  // Returns penetrating, or touching/separated with s.pending holding the undecided pairs.
  Verdict run() {
    s.stack.clear();
    s.stack.emplace_back(0, 0);
    while (!s.stack.empty()) {
      auto [ia, ib] = s.stack.back();
      s.stack.pop_back();
      const Bvh_node& na = a.nodes[static_cast<std::size_t>(ia)];
      const Bvh_node& nb = b.nodes[static_cast<std::size_t>(ib)];
      if (strictly_disjoint(node_box(ia), nb.box)) continue;
      if (na.leaf() && nb.leaf()) {
        if (leaves(na, nb)) return Verdict::penetrating;
      } else if (nb.leaf() || (!na.leaf() && na.size >= nb.size)) {
        s.stack.emplace_back(na.right, ib);
        s.stack.emplace_back(na.left, ib);
      } else {
        s.stack.emplace_back(ia, nb.right);
        s.stack.emplace_back(ia, nb.left);
      }
    }
    return touching ? Verdict::touching : Verdict::separated;
  }
};

template <class NT>
void reset(Filter_scratch<NT>& s, const Body::Impl& a) {
  const std::size_t np = a.pieces.size();
  if (s.moved.size() < np) s.moved.resize(np);
  s.moved_ready.assign(np, 0);
  s.box_ready.assign(np, 0);
  s.node_ready.assign(a.nodes.size(), 0);
  s.node_box.resize(a.nodes.size());
  s.axes.clear();
  s.pending.clear();
}

// ---- the exact path -------------------------------------------------------------------

struct Exact_moved {
  std::vector<IV3> vertices;  // numerators over den
  Integer den;
  std::vector<IV3> normals;  // M n
  std::vector<IV3> edges;    // M e
};

inline void dot_into(Integer& out, const IV3& u, const IV3& x) {
  mpz_mul(out.get_mpz_t(), u[0].get_mpz_t(), x[0].get_mpz_t());
  mpz_addmul(out.get_mpz_t(), u[1].get_mpz_t(), x[1].get_mpz_t());
  mpz_addmul(out.get_mpz_t(), u[2].get_mpz_t(), x[2].get_mpz_t());
}

struct Exact_path {
  const Body::Impl& a;
  const Body::Impl& b;
  const Pose& pose;
  Relation_stats& stats;
  Integer t_den;  // common denominator of t
  IV3 t_num;      // t_den * t
  std::vector<Exact_moved> moved;
  std::vector<char> ready;
  Integer tmp, p, mn_a, mx_a, mn_b, mx_b, l1, r1;

  Exact_path(const Body::Impl& a_, const Body::Impl& b_, const Pose& pose_, Relation_stats& st)
      : a(a_), b(b_), pose(pose_), stats(st), moved(a_.pieces.size()), ready(a_.pieces.size(), 0) {
    const Vec3& t = pose.translation();
    t_den = 1;
    for (int i = 0; i < 3; ++i) mpz_lcm(t_den.get_mpz_t(), t_den.get_mpz_t(), t[i].get_den_mpz_t());
    for (int i = 0; i < 3; ++i) t_num[static_cast<std::size_t>(i)] = t[i].get_num() * (t_den / t[i].get_den());
  }

  IV3 mat(const IV3& v) const {
    const auto& m = pose.matrix().m;
    IV3 out;
    for (std::size_t i = 0; i < 3; ++i) dot_into(out[i], m[i], v);
    return out;
  }

  const Exact_moved& get(int pa) {
    auto k = static_cast<std::size_t>(pa);
    if (!ready[k]) {
      const Exact_piece& e = a.data[k].exact;
      Exact_moved& m = moved[k];
      // x' = (M X) / (D den) + T / Dt = (Dt M X + D den T) / (D den Dt)
      Integer dd = e.den * pose.matrix().den;
      m.den = dd * t_den;
      m.vertices.resize(e.vertices.size());
      IV3 shift;
      for (std::size_t i = 0; i < 3; ++i) shift[i] = dd * t_num[i];
      for (std::size_t v = 0; v < e.vertices.size(); ++v) {
        IV3 x = mat(e.vertices[v]);
        for (std::size_t i = 0; i < 3; ++i) {
          mpz_mul(m.vertices[v][i].get_mpz_t(), x[i].get_mpz_t(), t_den.get_mpz_t());
          mpz_add(m.vertices[v][i].get_mpz_t(), m.vertices[v][i].get_mpz_t(), shift[i].get_mpz_t());
        }
      }
      m.normals.clear();
      for (const IV3& n : e.normals) m.normals.push_back(mat(n));
      m.edges.clear();
      for (const IV3& u : e.edges) m.edges.push_back(mat(u));
      ready[k] = 1;
    }
    return moved[k];
  }

  void range(const std::vector<IV3>& pts, const IV3& u, Integer& mn, Integer& mx) {
    dot_into(mn, u, pts[0]);
    mx = mn;
    for (std::size_t k = 1; k < pts.size(); ++k) {
      dot_into(p, u, pts[k]);
      if (p < mn) mn = p;
      else if (p > mx) mx = p;
    }
  }

  Axis_verdict axis(const Exact_moved& ma, const Exact_piece& eb, const Axis_ref& ax) {
    ++stats.exact_axis_tests;
    ++stats.axis_tests;
    IV3 u;
    switch (ax.kind) {
      case 0: u = ma.normals[ax.i]; break;
      case 1: u = eb.normals[ax.i]; break;
      default: {
        const IV3& e = ma.edges[ax.i];
        const IV3& f = eb.edges[ax.j];
        u = {e[1] * f[2] - e[2] * f[1], e[2] * f[0] - e[0] * f[2], e[0] * f[1] - e[1] * f[0]};
        if (sgn(u[0]) == 0 && sgn(u[1]) == 0 && sgn(u[2]) == 0) return Axis_verdict::overlap;  // not an axis
      }
    }
    range(ma.vertices, u, mn_a, mx_a);  // over ma.den
    range(eb.vertices, u, mn_b, mx_b);  // over eb.den
    // Compare a1/La with b0/Lb and b1/Lb with a0/La (denominators positive).
    mpz_mul(l1.get_mpz_t(), mx_a.get_mpz_t(), eb.den.get_mpz_t());
    mpz_mul(r1.get_mpz_t(), mn_b.get_mpz_t(), ma.den.get_mpz_t());
    int c1 = cmp(l1, r1);  // sign(a1 - b0)
    if (c1 < 0) return Axis_verdict::strict;
    mpz_mul(l1.get_mpz_t(), mx_b.get_mpz_t(), ma.den.get_mpz_t());
    mpz_mul(r1.get_mpz_t(), mn_a.get_mpz_t(), eb.den.get_mpz_t());
    int c2 = cmp(l1, r1);  // sign(b1 - a0)
    if (c2 < 0) return Axis_verdict::strict;
    if (c1 == 0 || c2 == 0) return Axis_verdict::weak;
    return Axis_verdict::overlap;
  }

  Verdict pair(const Pending_pair& pp, const std::vector<Axis_ref>& axes) {
    const Exact_moved& ma = get(pp.a);
    const Exact_piece& eb = b.data[static_cast<std::size_t>(pp.b)].exact;
    bool weak = pp.weak;
    for (std::size_t k = pp.first; k < pp.last; ++k) {
      Axis_verdict v = axis(ma, eb, axes[k]);
      if (v == Axis_verdict::strict) return Verdict::separated;
      if (v == Axis_verdict::weak) weak = true;
    }
    return weak ? Verdict::touching : Verdict::penetrating;
  }
};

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

// All axes of a piece pair, for the (astronomically rare) poses whose numbers overflow
// doubles: every pair is then decided exactly.
void all_axes(const Body::Impl& a, const Body::Impl& b, int pa, int pb, std::vector<Axis_ref>& axes,
              std::vector<Pending_pair>& pending) {
  const Exact_piece& ea = a.data[static_cast<std::size_t>(pa)].exact;
  const Exact_piece& eb = b.data[static_cast<std::size_t>(pb)].exact;
  std::size_t first = axes.size();
  for (std::uint32_t k = 0; k < ea.normals.size(); ++k) axes.push_back({0, k, 0});
  for (std::uint32_t k = 0; k < eb.normals.size(); ++k) axes.push_back({1, k, 0});
  for (std::uint32_t i = 0; i < ea.edges.size(); ++i)
    for (std::uint32_t j = 0; j < eb.edges.size(); ++j) axes.push_back({2, i, j});
  pending.push_back({pa, pb, false, first, axes.size()});
}

// ---- stage 2: intervals on integers ----------------------------------------------------
//
// The pose in integers: den = |q|^2, M = den R (Rotation_matrix::m), Dt = lcm of the
// denominators of t, T = Dt t. A vertex of A's piece, integer X over the piece's
// denominator DA, moves to
//   R X / DA + t = V / LA,   V = Dt M X + den DA T,   LA = den DA Dt;
// a vertex of B's piece is Y / DB. Axes, positive multiples of the real ones (enough for
// the comparisons): A's face normal n -> M n (= den R n); B's n_B; edge pair
// (M e_A) × e_B (= den (R e_A) × e_B). A projection a / LA and a B projection b / DB compare
// as a DB and b LA (LA, DB > 0). On the axis M n of A's own normal n,
//   (M n) · V / LA = (Dt den (n · X) + DA (M n) · T) / (DA Dt)     (MᵀM = den² I),
// so A's range there is its own range of n · X, over L0 = DA Dt.
// All of these are integers: as point intervals (inputs of at most 53 bits) every sum and
// product whose value stays below 2^53 is exact, so equal projections give equal point
// intervals and a tie (weak separation) is proven; larger values are merely enclosed and
// the exact stage decides what the enclosures leave open. The same formulas as the exact
// stage (Exact_path), evaluated in Interval_nt<false>: it runs under Protect_FPU_rounding.
struct Int_frame {
  std::array<V3<Interval>, 3> m;
  Interval den, dt;
  V3<Interval> T;
  bool ok = true;  // every integer has at most kIntBits bits
};

Int_frame int_frame(const Pose& pose) {
  const Rotation_matrix& R = pose.matrix();
  const Vec3& t = pose.translation();
  Int_frame f;
  Integer dt = 1;
  for (int k = 0; k < 3; ++k)
    if (t[k].get_den() != 1) mpz_lcm(dt.get_mpz_t(), dt.get_mpz_t(), t[k].get_den_mpz_t());
  f.dt = int_interval(dt);
  f.den = int_interval(R.den);
  f.ok = small_int(dt) && small_int(R.den);
  Integer T;
  for (std::size_t i = 0; i < 3; ++i) {
    f.m[i] = int_interval(R.m[i]);
    f.ok = f.ok && small_int(R.m[i]);
    const Rational& c = t[static_cast<int>(i)];
    mpz_divexact(T.get_mpz_t(), dt.get_mpz_t(), c.get_den_mpz_t());
    T *= c.get_num();
    f.T[i] = int_interval(T);
    f.ok = f.ok && small_int(T);
  }
  return f;
}

struct Int_moved {
  std::vector<V3<Interval>> vertices;      // V, over la
  std::vector<V3<Interval>> normals;       // M n
  std::vector<Interval> own_min, own_max;  // A's range on M n, over l0
  std::vector<V3<Interval>> edges;         // M e
  Interval la, l0;                         // den DA Dt, DA Dt
};

struct Int_scratch {
  std::vector<Int_moved> moved;
  std::vector<char> ready;
  void reset(std::size_t np) {
    if (moved.size() < np) moved.resize(np);
    ready.assign(np, 0);
  }
};

struct Int_filter {
  const Body::Impl& a;
  const Body::Impl& b;
  const Int_frame& f;
  Int_scratch& is;
  Filter_scratch<Interval>& s;  // receives the open axes and pairs
  Relation_stats& stats;

  V3<Interval> mat(const V3<Interval>& v) const { return {dot3(f.m[0], v), dot3(f.m[1], v), dot3(f.m[2], v)}; }

  const Int_moved& moved(int p) {
    auto k = static_cast<std::size_t>(p);
    Int_moved& m = is.moved[k];
    if (!is.ready[k]) {
      const Int_piece& e = a.data[k].ii;
      const Interval dd = f.den * e.den;
      m.l0 = e.den * f.dt;
      m.la = f.den * m.l0;
      const V3<Interval> shift{dd * f.T[0], dd * f.T[1], dd * f.T[2]};
      m.vertices.resize(e.vertices.size());
      for (std::size_t v = 0; v < e.vertices.size(); ++v) {
        const V3<Interval> x = mat(e.vertices[v]);
        m.vertices[v] = {f.dt * x[0] + shift[0], f.dt * x[1] + shift[1], f.dt * x[2] + shift[2]};
      }
      const Interval dtden = f.dt * f.den;
      m.normals.resize(e.normals.size());
      m.own_min.resize(e.normals.size());
      m.own_max.resize(e.normals.size());
      for (std::size_t i = 0; i < e.normals.size(); ++i) {
        m.normals[i] = mat(e.normals[i]);
        const Interval sh = e.den * dot3(m.normals[i], f.T);
        m.own_min[i] = dtden * e.own_min[i] + sh;
        m.own_max[i] = dtden * e.own_max[i] + sh;
      }
      m.edges.resize(e.edges.size());
      for (std::size_t i = 0; i < e.edges.size(); ++i) m.edges[i] = mat(e.edges[i]);
      is.ready[k] = 1;
    }
    return m;
  }

  Verdict test_pair(int pa, int pb) {
    ++stats.piece_pairs_tested;
    const Int_piece& ea = a.data[static_cast<std::size_t>(pa)].ii;
    const Int_piece& eb = b.data[static_cast<std::size_t>(pb)].ii;
    if (!(f.ok && ea.ok && eb.ok)) {  // numbers too large for safe intervals: exact
      all_axes(a, b, pa, pb, s.axes, s.pending);
      return Verdict::unknown;
    }
    const Int_moved& ma = moved(pa);
    const std::size_t first = s.axes.size();
    bool weak = false;
    Interval a0, a1, b0, b1;
    // a / la against b / DB.
    auto judge = [&](const Interval& la) { return classify(a0 * eb.den, a1 * eb.den, b0 * la, b1 * la); };
    auto settle = [&](Axis_verdict v, std::uint8_t kind, std::size_t i, std::size_t j) {
      ++stats.axis_tests;
      if (v == Axis_verdict::weak) weak = true;
      else if (v == Axis_verdict::unknown)
        s.axes.push_back({kind, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)});
      return v == Axis_verdict::strict;
    };
    for (std::size_t k = 0; k < ma.normals.size(); ++k) {
      a0 = ma.own_min[k];
      a1 = ma.own_max[k];
      project(eb.vertices, ma.normals[k], b0, b1);
      if (settle(judge(ma.l0), 0, k, 0)) {
        s.axes.resize(first);
        return Verdict::separated;
      }
    }
    for (std::size_t k = 0; k < eb.normals.size(); ++k) {
      project(ma.vertices, eb.normals[k], a0, a1);
      b0 = eb.own_min[k];
      b1 = eb.own_max[k];
      if (settle(judge(ma.la), 1, k, 0)) {
        s.axes.resize(first);
        return Verdict::separated;
      }
    }
    for (std::size_t i = 0; i < ma.edges.size(); ++i) {
      for (std::size_t j = 0; j < eb.edges.size(); ++j) {
        const V3<Interval> u = cross3(ma.edges[i], eb.edges[j]);
        if (certainly_zero(u[0]) && certainly_zero(u[1]) && certainly_zero(u[2])) continue;  // parallel
        if (maybe_zero(u[0]) && maybe_zero(u[1]) && maybe_zero(u[2])) {
          settle(Axis_verdict::unknown, 2, i, j);
          continue;
        }
        project(ma.vertices, u, a0, a1);
        project(eb.vertices, u, b0, b1);
        if (settle(judge(ma.la), 2, i, j)) {
          s.axes.resize(first);
          return Verdict::separated;
        }
      }
    }
    if (s.axes.size() > first) {
      s.pending.push_back({pa, pb, weak, first, s.axes.size()});
      return Verdict::unknown;
    }
    return weak ? Verdict::touching : Verdict::penetrating;
  }
};

Verdict int_test_pair(Int_filter& f, int pa, int pb) { return f.test_pair(pa, pb); }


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

// Enclosures of R = M / den and t, taken with the default rounding mode; set() runs under
// the rounding guard.
struct Pose_enclosure {
  std::array<std::array<std::pair<double, double>, 3>, 3> m;
  std::pair<double, double> den;
  std::array<std::pair<double, double>, 3> t;
  void set(Filter<Interval>& f) const {
    Interval d(den);
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) f.r[i][j] = Interval(m[i][j]) / d;
      f.t[i] = Interval(t[i]);
    }
  }
};

Pose_enclosure pose_intervals(const Pose& pose) {
  Pose_enclosure e;
  const Rotation_matrix& m = pose.matrix();
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) e.m[i][j] = CGAL::to_interval(m.m[i][j]);
  e.den = CGAL::to_interval(m.den);
  for (std::size_t i = 0; i < 3; ++i) e.t[i] = CGAL::to_interval(pose.translation()[static_cast<int>(i)]);
  return e;
}

}  // namespace

Relation relation(const Body& a, const Body& b, const Pose& pose_of_a, Relation_stats* stats_out) {
  Relation_stats local;
  Relation_stats& stats = stats_out ? *stats_out : local;
  ++stats.queries;
  const Body::Impl& ia = a.impl();
  const Body::Impl& ib = b.impl();

  thread_local Filter_scratch<double> dscratch;
  thread_local Filter_scratch<Interval> scratch;
  thread_local Int_scratch iscratch;
  scratch.axes.clear();
  scratch.pending.clear();
  bool touching = false;

  if (ia.double_safe && ib.double_safe && safe_for_doubles(pose_of_a)) {
    // Stage 1: certified doubles over the whole BVH traversal.
    reset(dscratch, ia);
    Filter<double, true> f{ia, ib, {}, {}, dscratch, stats};
    const Rotation_matrix& m = pose_of_a.matrix();
    const double den = m.den.get_d();
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) f.r[i][j] = m.m[i][j].get_d() / den;
      f.t[i] = pose_of_a.translation()[static_cast<int>(i)].get_d();
      // get_d truncates (relative error < 2u), so |t_i| <= |t̃_i| (1 + 2u) <= this bound.
      f.t_mag = std::max(f.t_mag, std::fabs(f.t[i]) * (1 + 0x1p-50));
    }
    Verdict v = f.run();
    if (v == Verdict::penetrating) return Relation::penetrating;
    touching = v == Verdict::touching;
    if (!dscratch.pending.empty()) {
      // Stage 2: the undecided pairs again, in intervals on integers.
      const Int_frame fr = int_frame(pose_of_a);
      iscratch.reset(ia.pieces.size());
      CGAL::Protect_FPU_rounding<true> guard;
      Int_filter fi{ia, ib, fr, iscratch, scratch, stats};
      for (const Pending_pair& pp : dscratch.pending) {
        Verdict w = fi.test_pair(pp.a, pp.b);
        if (w == Verdict::penetrating) return Relation::penetrating;
        if (w == Verdict::touching) touching = true;
      }
    }
  } else if (finite_pose(pose_of_a)) {
    reset(scratch, ia);
    Pose_enclosure mi = pose_intervals(pose_of_a);
    const Int_frame fr = int_frame(pose_of_a);
    iscratch.reset(ia.pieces.size());
    Verdict v;
    {
      CGAL::Protect_FPU_rounding<true> guard;  // rounding towards +inf for Interval_nt<false>
      Filter<Interval> f{ia, ib, {}, {}, scratch, stats};
      Int_filter fi{ia, ib, fr, iscratch, scratch, stats};
      f.ints = &fi;
      mi.set(f);
      v = f.run();
    }
    if (v == Verdict::penetrating) return Relation::penetrating;
    touching = v == Verdict::touching;
  } else {
    for (std::size_t pa = 0; pa < ia.pieces.size(); ++pa)
      for (std::size_t pb = 0; pb < ib.pieces.size(); ++pb)
        all_axes(ia, ib, static_cast<int>(pa), static_cast<int>(pb), scratch.axes, scratch.pending);
  }

  if (!scratch.pending.empty()) {
    ++stats.queries_with_exact;
    Exact_path ex(ia, ib, pose_of_a, stats);
    for (const Pending_pair& pp : scratch.pending) {
      Verdict v = ex.pair(pp, scratch.axes);
      if (v == Verdict::penetrating) return Relation::penetrating;
      if (v == Verdict::touching) touching = true;
    }
  }
  return touching ? Relation::touching : Relation::separated;
}

bool interiors_intersect(const Body& a, const Body& b, const Pose& pose_of_a) {
  return relation(a, b, pose_of_a) == Relation::penetrating;
}

namespace internal {

Relation relation_double(const Body& a, const Body& b, const Pose& pose_of_a) {
  Relation_stats stats;
  const Body::Impl& ia = a.impl();
  thread_local Filter_scratch<double> scratch;
  reset(scratch, ia);
  Filter<double> f{ia, b.impl(), {}, {}, scratch, stats};
  const Rotation_matrix& m = pose_of_a.matrix();
  const double den = m.den.get_d();
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) f.r[i][j] = m.m[i][j].get_d() / den;
    f.t[i] = pose_of_a.translation()[static_cast<int>(i)].get_d();
  }
  switch (f.run()) {
    case Verdict::penetrating: return Relation::penetrating;
    case Verdict::separated: return Relation::separated;
    default: return Relation::touching;  // doubles settle every axis
  }
}

}  // namespace internal

}  // namespace cstate
