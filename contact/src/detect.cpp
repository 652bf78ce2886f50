// Exact contact detection (see detect.hpp and contact/README.md for the rules).
//
// Pipeline: relation() (exact non-penetration) → element boxes of A at the pose against a box
// tree over B's elements → per candidate pair the incidence test of its element kinds
// (internal/world.hpp), evaluated exactly on checked 128-bit integers when the query fits
// (GMP on an overflow), or else with intervals and, when a sign is uncertain, on GMP
// integers → principal rule → concave rule → principal rule.
#include "cstate/contact/detect.hpp"

#include "cstate/contact/internal/detect_internal.hpp"
#include "cstate/contact/internal/rules.hpp"
#include "cstate/contact/internal/world.hpp"
#include "cstate/kernel/internal/box_tree.hpp"
#include "cstate/kernel/error.hpp"
#include "cstate/kernel/internal/relation_builds.hpp"

#include <CGAL/FPU.h>
#include <CGAL/gmpxx.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>
#include <type_traits>
#include <unordered_map>
#include <utility>

namespace cstate {
namespace internal {

std::vector<Vec3> face_interior_points(const Polyhedron& p) {
  std::vector<Vec3> out(p.faces().size());
  std::vector<char> done(p.faces().size(), 0);
  const auto& tri = p.triangles();
  const auto& tf = p.triangle_input_face();
  const auto& pts = p.input_points();
  for (std::size_t t = 0; t < tri.size(); ++t) {
    const int f = p.input_face_to_face()[static_cast<std::size_t>(tf[t])];
    if (done[static_cast<std::size_t>(f)]) continue;
    done[static_cast<std::size_t>(f)] = 1;
    const auto& T = tri[t];
    out[static_cast<std::size_t>(f)] =
        (pts[static_cast<std::size_t>(T[0])] + pts[static_cast<std::size_t>(T[1])] + pts[static_cast<std::size_t>(T[2])]) /
        Rational(3);
  }
  return out;
}

int projection_axis(double nx, double ny, double nz) {
  const double ax = std::abs(nx), ay = std::abs(ny), az = std::abs(nz);
  if (ax >= ay && ax >= az) return 0;
  return ay >= az ? 1 : 2;
}

namespace {

P3<Integer> scaled(const Vec3& p, const Integer& L) {
  const auto c = scaled_to_integer(p, L);
  return {c[0], c[1], c[2]};
}

}  // namespace

Body_integers body_integers(const Polyhedron& p, const std::vector<Vec3>& interiors) {
  Body_integers bi;
  std::vector<Vec3> pts;
  for (const auto& v : p.vertices()) pts.push_back(v.point);
  bi.L = lcm_of_denominators(pts);
  for (const auto& x : interiors) lcm_into(bi.L, x);
  for (const auto& x : pts) bi.vertices.push_back(scaled(x, bi.L));
  for (const auto& x : interiors) bi.interiors.push_back(scaled(x, bi.L));
  for (const auto& f : p.faces()) bi.normals.push_back(scaled(f.normal, Integer(1)));
  return bi;
}

}  // namespace internal

namespace {

using Access = internal::Contact_body_access;
using internal::Interval;
using internal::P3;
using internal::World;
using internal::Elem;
using internal::element_list;
using internal::touch;
using internal::formation;

std::size_t ix(int i) { return static_cast<std::size_t>(i); }

// The bit length of |x| (0 for 0): |x| < 2^bit_length(x).
int bit_length(const internal::Int128& x) {
  const internal::uint128_t m = x.v < 0 ? -static_cast<internal::uint128_t>(x.v) : static_cast<internal::uint128_t>(x.v);
  const auto hi = static_cast<std::uint64_t>(m >> 64), lo = static_cast<std::uint64_t>(m);
  if (hi) return 128 - __builtin_clzll(hi);
  return lo ? 64 - __builtin_clzll(lo) : 0;
}

using Box = internal::Box3;
using internal::Box_tree;
using internal::join;

double lo_of(const Interval& x) { return x.inf(); }
double hi_of(const Interval& x) { return x.sup(); }
double lo_of(double x) { return x; }
double hi_of(double x) { return x; }

// Boxes of every element (vertices, then edges, then faces) of a world whose coordinates
// are scaled by D (real coordinate = value / D).
template <class T>
void element_boxes(const Polyhedron& p, const World<T>& w, const T& D, std::vector<Box>& out) {
  out.clear();
  auto of_vertex = [&](int v) {
    Box b;
    const P3<T>& q = w.vertex(v);
    for (int k = 0; k < 3; ++k) {
      const T x = q[k] / D;
      b.lo[k] = lo_of(x);
      b.hi[k] = hi_of(x);
    }
    return b;
  };
  for (std::size_t v = 0; v < p.vertices().size(); ++v) out.push_back(of_vertex(static_cast<int>(v)));
  for (const auto& e : p.edges()) out.push_back(join(out[ix(e.vertices[0])], out[ix(e.vertices[1])]));
  for (const auto& f : p.faces()) {
    Box b = out[ix(f.loops[0][0])];
    for (int v : f.loops[0]) b = join(b, out[ix(v)]);
    out.push_back(b);
  }
}

}  // namespace

struct Contact_body::Impl {
  Body body;
  internal::Body_integers integers;
  internal::Body_coords<Interval> intervals;
  internal::Body_coords<double> doubles;
  std::optional<internal::Body_coords<internal::Int128>> small;  // when every integer has <= 62 bits
  int small_bits = 0;  // the largest bit length of |x| over small's vertex and interior coordinates
  std::vector<Elem> elems;
  Box_tree tree;  // element boxes in the body frame
  std::vector<char> convex_faces;  // per face: one loop, no turn against the outward normal

  explicit Impl(const Polyhedron& p) : body(p) {
    const Polyhedron& q = body.polyhedron();
    integers = internal::body_integers(q, internal::face_interior_points(q));
    doubles = internal::convert<double>(integers);
    try {
      small = internal::convert<internal::Int128>(integers);
      for (const auto* list : {&small->vertices, &small->interiors})
        for (const auto& x : *list)
          for (int k = 0; k < 3; ++k) small_bits = std::max(small_bits, bit_length(x[k]));
    } catch (const CGAL::Uncertain_conversion_exception&) {
      small.reset();  // too large for the 128-bit stage: GMP only
    }
    elems = element_list(q);
    // A face is convex when it has no hole and its outer loop (counter-clockwise about the
    // outward normal) never turns clockwise: (b − a) × (c − b) · n ≥ 0 at every corner b.
    convex_faces.assign(q.faces().size(), 1);
    for (std::size_t f = 0; f < q.faces().size(); ++f) {
      const auto& loops = q.faces()[f].loops;
      if (loops.size() != 1) {
        convex_faces[f] = 0;
        continue;
      }
      const auto& L = loops[0];
      const auto& n = integers.normals[f];
      for (std::size_t i = 0; i < L.size() && convex_faces[f]; ++i) {
        const auto& a = integers.vertices[static_cast<std::size_t>(L[(i + L.size() - 1) % L.size()])];
        const auto& b = integers.vertices[static_cast<std::size_t>(L[i])];
        const auto& c = integers.vertices[static_cast<std::size_t>(L[(i + 1) % L.size()])];
        if (sgn(internal::dot(internal::cross(b - a, c - b), n)) < 0) convex_faces[f] = 0;
      }
    }
    internal::Placement identity;
    for (std::size_t r = 0; r < 3; ++r) {
      for (std::size_t c = 0; c < 3; ++c) identity.Mi[r][c] = identity.Mn[r][c] = Integer(r == c ? 1 : 0);
      identity.Ti[r] = 0;
    }
    identity.s = 1;
    std::vector<Box> boxes;
    {
      CGAL::Protect_FPU_rounding<true> guard;
      intervals = internal::convert<Interval>(integers);
      World<Interval> w;
      internal::place_world(q, intervals, internal::convert<Interval>(identity), w);
      element_boxes(q, w, internal::from_integer<Interval>(integers.L), boxes);
    }
    tree = Box_tree(std::move(boxes));
  }
};

Contact_body::Contact_body(const Polyhedron& p) : impl_(std::make_unique<Impl>(p)) {}
Contact_body::~Contact_body() = default;
Contact_body::Contact_body(Contact_body&&) noexcept = default;
Contact_body& Contact_body::operator=(Contact_body&&) noexcept = default;
const Polyhedron& Contact_body::polyhedron() const { return impl_->body.polyhedron(); }
const Body& Contact_body::body() const { return impl_->body; }
namespace internal {
const Body_integers& Contact_body_access::integers(const Contact_body& b) { return b.impl_->integers; }
const Box_tree& Contact_body_access::element_tree(const Contact_body& b) { return b.impl_->tree; }
const std::vector<char>& Contact_body_access::convex_faces(const Contact_body& b) { return b.impl_->convex_faces; }
}  // namespace internal

const char* to_string(Detect_status s) {
  switch (s) {
    case Detect_status::separated: return "separated";
    case Detect_status::penetrating: return "penetrating";
    case Detect_status::contact: return "contact";
  }
  return "?";
}

namespace {

// Per-thread scratch reused across calls (no allocation in steady state).
struct Scratch {
  World<Interval> wa, wb;
  World<double> da, db;
  std::vector<Box> boxes;
};

using internal::Int128;
using internal::int128_t;

// A body's elements in the 128-bit frame of one query, placed on first use (a query reads
// only the elements of its candidate pairs); storage and validity stamps are reused across
// queries, so a query allocates nothing in steady state.
class Lazy_world_128 {
 public:
  // x_bits: the largest bit length of the body's coordinates (Impl::small_bits).
  void reset(const Polyhedron& p, const internal::Body_coords<Int128>& bi, const internal::Placement_t<Int128>& pl,
             int x_bits) {
    p_ = &p;
    bi_ = &bi;
    pl_ = pl;
    // Unchecked placement when a bound proves that nothing overflows: with |Mi| < 2^bm,
    // |x| < 2^bx, |Ti| < 2^bt, |s| < 2^bs and K = max(bm + bx, bt), every partial sum of a
    // row Mi x + Ti has |.| < 3 · 2^K + 2^K = 2^(K+2), and the placed coordinate s (Mi x + Ti)
    // |.| < 2^(K+2+bs); so K + 2 + bs <= 127 keeps every value inside int128 (and bm, bx <= 63
    // make each Mi x product one 64 × 64 → 128-bit multiply).
    int bm = 0, bt = 0;
    for (std::size_t r = 0; r < 3; ++r) {
      for (std::size_t c = 0; c < 3; ++c) bm = std::max(bm, bit_length(pl.Mi[r][c]));
      bt = std::max(bt, bit_length(pl.Ti[r]));
    }
    const int K = std::max(bm + x_bits, bt);
    fast_ = bm <= 63 && x_bits <= 63 && K + 2 + bit_length(pl.s) <= 127;
    if (v_.size() != bi.vertices.size() || f_.size() != bi.normals.size()) {
      v_.assign(bi.vertices.size(), {});
      vs_.assign(bi.vertices.size(), 0u);
      f_.clear();
      f_.resize(bi.normals.size());
      fs_.assign(bi.normals.size(), 0u);
      pl_planes_.assign(bi.normals.size(), {});
      ps_.assign(bi.normals.size(), 0u);
      gen_ = 0;
    }
    if (++gen_ == 0) {  // wrapped: clear every stamp
      std::fill(vs_.begin(), vs_.end(), 0u);
      std::fill(fs_.begin(), fs_.end(), 0u);
      std::fill(ps_.begin(), ps_.end(), 0u);
      gen_ = 1;
    }
  }
  const P3<Int128>& vertex(int i) const {
    const std::size_t k = static_cast<std::size_t>(i);
    if (vs_[k] != gen_) {
      v_[k] = place(bi_->vertices[k]);  // throws on overflow
      vs_[k] = gen_;
    }
    return v_[k];
  }
  // The plane n · x = d of face i alone (no projected loops; rules.hpp has_face_plane).
  struct Plane {
    P3<Int128> n;
    Int128 d;
  };
  const Plane& face_plane(int i) const {
    const std::size_t k = static_cast<std::size_t>(i);
    if (ps_[k] != gen_) {
      if (fs_[k] == gen_) {
        pl_planes_[k] = {f_[k].n, f_[k].d};
      } else {
        const P3<Int128> n = internal::place_normal<Int128>(pl_, bi_->normals[k]);
        pl_planes_[k] = {n, internal::dot(n, vertex(p_->faces()[k].loops[0][0]))};
      }
      ps_[k] = gen_;
    }
    return pl_planes_[k];
  }
  const internal::Face_geom<Int128>& face(int i) const {
    const std::size_t k = static_cast<std::size_t>(i);
    if (fs_[k] != gen_) {
      internal::fill_face_geom(f_[k], *p_, i, *this, internal::place_normal<Int128>(pl_, bi_->normals[k]),
                               place(bi_->interiors[k]));
      fs_[k] = gen_;
    }
    return f_[k];
  }

 private:
  P3<Int128> place(const P3<Int128>& x) const {
    if (!fast_) return internal::place_point<Int128>(pl_, x);
    auto c = [&](std::size_t r) {
      const auto m = [&](std::size_t k, const Int128& xk) {
        return static_cast<int128_t>(static_cast<std::int64_t>(pl_.Mi[r][k].v)) * static_cast<std::int64_t>(xk.v);
      };
      return Int128::raw(pl_.s.v * (m(0, x.x) + m(1, x.y) + m(2, x.z) + pl_.Ti[r].v));
    };
    return {c(0), c(1), c(2)};
  }
  const Polyhedron* p_ = nullptr;
  const internal::Body_coords<Int128>* bi_ = nullptr;
  internal::Placement_t<Int128> pl_;
  bool fast_ = false;
  std::uint32_t gen_ = 0;
  mutable std::vector<P3<Int128>> v_;
  mutable std::vector<internal::Face_geom<Int128>> f_;
  mutable std::vector<Plane> pl_planes_;
  mutable std::vector<std::uint32_t> vs_, fs_, ps_;
};

struct Scratch128 {
  Lazy_world_128 a, b;
};
Scratch128& scratch128() {
  static thread_local Scratch128 s;
  return s;
}

// Boxes of A's elements from the 128-bit world: real coordinate x = v / D. The doubles of v
// and D and their quotient are each within one ulp (relative 2^-52, in any rounding mode;
// no overflow or underflow at these magnitudes), so x lies within 3 · 2^-52 |x̃| of the
// computed x̃; widening by 2^-48 |x̃| covers that and the rounding of the widening itself.
// The boxes only filter candidate pairs, never decide a contact.
// When v and D lie within ±2^63 (the usual case) they convert through int64 (one rounding
// each, no 128-bit conversion call) and x̃ = ṽ · (1/D̃) rounds twice more: 4 roundings in
// all, relative error < 4 · 2^-53 (1 + 2^-50) < 2^-50, which the widening by 2^-48 |x̃|
// covers with its own rounding.
template <class W>
void element_boxes_128(const Polyhedron& p, const W& w, const internal::Int128& D,
                       std::vector<Box>& out) {
  const double d = static_cast<double>(D.v);
  constexpr internal::int128_t lim = static_cast<internal::int128_t>(1) << 63;
  const bool d64 = D.v < lim && D.v > -lim;
  const double inv = d64 ? 1.0 / static_cast<double>(static_cast<std::int64_t>(D.v)) : 0.0;
  out.resize(p.vertices().size() + p.edges().size() + p.faces().size());
  for (std::size_t v = 0; v < p.vertices().size(); ++v) {
    Box& b = out[v];
    const auto& q = w.vertex(static_cast<int>(v));
    for (int k = 0; k < 3; ++k) {
      const internal::int128_t c = q[k].v;
      const double x = d64 && c < lim && c > -lim ? static_cast<double>(static_cast<std::int64_t>(c)) * inv
                                                  : static_cast<double>(c) / d;
      const double r = std::abs(x) * 0x1p-48;
      b.lo[static_cast<std::size_t>(k)] = x - r;
      b.hi[static_cast<std::size_t>(k)] = x + r;
    }
  }
  out.resize(p.vertices().size());
  for (const auto& e : p.edges()) out.push_back(join(out[ix(e.vertices[0])], out[ix(e.vertices[1])]));
  for (const auto& f : p.faces()) {
    Box b = out[ix(f.loops[0][0])];
    for (int v : f.loops[0]) b = join(b, out[ix(v)]);
    out.push_back(b);
  }
}
Scratch& scratch() {
  static thread_local Scratch s;
  return s;
}

// The exact worlds of one query (integers over the common denominator), built on first
// use: most queries never leave the 128-bit stage or the interval filter.
class Exact_pair {
 public:
  Exact_pair(const Contact_body& A, const Contact_body& B, const Pose& pose) : A_(A), B_(B), pose_(pose) {}
  Exact_pair(const Exact_pair&) = delete;
  const internal::Exact_world& a() const { return get().a; }
  const internal::Exact_world& b() const { return get().b; }

 private:
  struct Worlds {
    internal::Query_frame frame;
    internal::Exact_world a, b;
    Worlds(const Contact_body& A, const Contact_body& B, const Pose& pose)
        : frame(internal::query_frame(Access::integers(A), Access::integers(B), pose)),
          a(A.polyhedron(), Access::integers(A), frame.a),
          b(B.polyhedron(), Access::integers(B), frame.b) {}
  };
  const Worlds& get() const {
    if (!w_) w_ = std::make_unique<Worlds>(A_, B_, pose_);
    return *w_;
  }
  const Contact_body& A_;
  const Contact_body& B_;
  const Pose& pose_;
  mutable std::unique_ptr<Worlds> w_;
};

// The 128-bit worlds of A and B at the pose, when every integer fits (62-bit inputs).
bool place_128(const Contact_body& A, const Contact_body& B, const Pose& pose, Scratch& sc) {
  if (!Access::impl(A).small || !Access::impl(B).small) return false;
  try {
    const auto f = internal::query_frame_in<internal::Int128>(Access::integers(A), Access::integers(B), pose);
    Scratch128& z = scratch128();
    z.a.reset(A.polyhedron(), *Access::impl(A).small, f.a, Access::impl(A).small_bits);
    z.b.reset(B.polyhedron(), *Access::impl(B).small, f.b, Access::impl(B).small_bits);
    element_boxes_128(A.polyhedron(), z.a, f.D, sc.boxes);  // places every vertex of A
    return true;
  } catch (const CGAL::Uncertain_conversion_exception&) {  // a number too large
    return false;
  }
}

// Touching pairs. When the query's integers fit, candidate pairs are decided exactly on
// checked 128-bit integers until one overflows; from then on, and when they do not fit,
// intervals filter first and the pairs they leave open are decided on GMP integers.
std::vector<Principal_contact> touching_filtered(const Contact_body& A, const Contact_body& B, const Pose& ex_pose,
                                                 const Exact_pair& ex, Detect_stats* st, bool* used128 = nullptr) {
  const Polyhedron& pa = A.polyhedron();
  const Polyhedron& pb = B.polyhedron();
  Scratch& sc = scratch();
  bool use128 = place_128(A, B, ex_pose, sc);
  if (used128) *used128 = use128;
  // Whether the interval world could be built: a face whose normal has no component
  // certainly nonzero in intervals (huge coordinates) has no projection axis there; then
  // every pair goes to the exact test (the boxes need only the vertices, placed first).
  // Built up front without the 128-bit stage, or at the first 128-bit overflow: the pairs
  // after it skip that stage (a query whose coordinates overflow one test usually
  // overflows many, and each overflow is a thrown exception).
  bool intervals_ok = true;
  auto place_intervals = [&](bool boxes) {
    CGAL::Protect_FPU_rounding<true> guard;
    const auto f = internal::query_frame_in<Interval>(Access::integers(A), Access::integers(B), ex_pose);
    try {
      internal::place_world(pa, Access::impl(A).intervals, f.a, sc.wa);
    } catch (const CGAL::Uncertain_conversion_exception&) {
      intervals_ok = false;
    }
    try {
      internal::place_world(pb, Access::impl(B).intervals, f.b, sc.wb);
    } catch (const CGAL::Uncertain_conversion_exception&) {
      intervals_ok = false;
    }
    if (boxes) element_boxes(pa, sc.wa, f.D, sc.boxes);
  };
  if (!use128) place_intervals(true);
  std::vector<Principal_contact> out;
  std::uint64_t candidates = 0, open = 0, by128 = 0, gmp = 0;
  const auto& elems_a = Access::impl(A).elems;
  const auto& elems_b = Access::impl(B).elems;
  for (std::size_t i = 0; i < elems_a.size(); ++i) {
    const Elem e = elems_a[i];
    Access::impl(B).tree.query(sc.boxes[i], [&](int j) {
      const Elem f = elems_b[ix(j)];
      ++candidates;
      std::optional<Pc_type> t;
      bool decided = false;
      try {
        if (use128) {
          try {
            t = touch<internal::Int128>(pa, scratch128().a, e, pb, scratch128().b, f);
            ++by128;
            decided = true;
          } catch (const CGAL::Uncertain_conversion_exception&) {  // 128-bit overflow
            use128 = false;
            if (used128) *used128 = false;
            place_intervals(false);  // the boxes stay the 128-bit ones
          }
        }
        if (!decided && !use128 && intervals_ok) {
          CGAL::Protect_FPU_rounding<true> guard;
          internal::Interval_deferral defer;  // an uncertain sign marks instead of throwing
          try {
            t = touch<Interval>(pa, sc.wa, e, pb, sc.wb, f);
            decided = !defer.uncertain();
          } catch (const Internal_error&) {
            // A consequence of an uncertain sign answered 0: not an error of the query.
            if (!defer.uncertain()) throw;
          }
        }
      } catch (const CGAL::Uncertain_conversion_exception&) {  // 128-bit overflow or uncertain interval
      }
      if (!decided) {
        if (!use128) ++open;
        if (st) ++st->exact_by_kinds[3 * static_cast<int>(e.kind) + static_cast<int>(f.kind)];
        ++gmp;
        t = touch<Integer>(pa, ex.a(), e, pb, ex.b(), f);
      }
      if (t) out.push_back({*t, e.index, f.index});
    });
  }
  if (st) {
    st->candidate_pairs += candidates;
    st->exact_tests += open;
    st->int128_tests += by128;
    st->gmp_tests += gmp;
    st->touching_pairs += out.size();
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The result for a relation other than touching (no CF to compute), or nothing.
std::optional<Detect_result> without_contact(Relation r) {
  if (r == Relation::separated) return Detect_result{Detect_status::separated, {}};
  if (r == Relation::penetrating) return Detect_result{Detect_status::penetrating, {}};
  return std::nullopt;
}

}  // namespace

// ---- Detect_memo ------------------------------------------------------------------------

namespace {

// A hash of an exact pose: its quaternion's integers and its translation's numerators and
// denominators, limb by limb (equal poses have equal canonical integers, so equal hashes).
void mix(std::size_t& h, std::size_t v) { h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2); }
void mix_mpz(std::size_t& h, const mpz_t z) {
  const int n = z->_mp_size;
  mix(h, static_cast<std::size_t>(n));
  const std::size_t len = static_cast<std::size_t>(n < 0 ? -n : n);
  for (std::size_t i = 0; i < len; ++i) mix(h, static_cast<std::size_t>(z->_mp_d[i]));
}
struct Pose_hash {
  std::size_t operator()(const Pose& p) const {
    std::size_t h = 0;
    for (int i = 0; i < 4; ++i) mix_mpz(h, p.rotation()[i].get_mpz_t());
    for (int i = 0; i < 3; ++i) {
      mix_mpz(h, p.translation()[i].get_num_mpz_t());
      mix_mpz(h, p.translation()[i].get_den_mpz_t());
    }
    return h;
  }
};

struct Pose_pc_hash {
  std::size_t operator()(const std::pair<Pose, Principal_contact>& k) const {
    std::size_t h = Pose_hash()(k.first);
    for (int v : {static_cast<int>(k.second.type), k.second.a, k.second.b}) mix(h, static_cast<std::size_t>(v));
    return h;
  }
};

Detect_memo::Impl*& current_memo() {
  static thread_local Detect_memo::Impl* m = nullptr;
  return m;
}

Detect_result detect_now(const Contact_body& a, const Contact_body& b, const Pose& pose_of_a, Detect_stats* stats);

}  // namespace

struct Detect_memo::Impl {
  const Contact_body* a;
  const Contact_body* b;
  std::size_t capacity;
  Impl* prev;
  std::unordered_map<Pose, Detect_result, Pose_hash> known;
  std::unordered_map<std::pair<Pose, Principal_contact>, bool, Pose_pc_hash> valid;  // is_valid()
  std::unordered_map<Pose, std::vector<Principal_contact>, Pose_hash> touching;       // touching_pairs()
  std::uint64_t hits = 0, misses = 0;
};

Detect_memo::Detect_memo(const Contact_body& a, const Contact_body& b, std::size_t capacity)
    : impl_(std::make_unique<Impl>(Impl{&a, &b, std::max<std::size_t>(capacity, 1), current_memo(), {}, {}, {}, 0, 0})) {
  current_memo() = impl_.get();
}
Detect_memo::~Detect_memo() { current_memo() = impl_->prev; }
std::uint64_t Detect_memo::hits() const { return impl_->hits; }
std::uint64_t Detect_memo::misses() const { return impl_->misses; }

Detect_result detect(const Contact_body& a, const Contact_body& b, const Pose& pose_of_a, Detect_stats* stats) {
  Detect_memo::Impl* m = current_memo();
  if (stats || !m || m->a != &a || m->b != &b) return detect_now(a, b, pose_of_a, stats);
  if (auto it = m->known.find(pose_of_a); it != m->known.end()) {
    ++m->hits;
    return it->second;
  }
  ++m->misses;
  Detect_result r = detect_now(a, b, pose_of_a, nullptr);
  if (m->known.size() >= m->capacity) m->known.clear();
  m->known.emplace(pose_of_a, r);
  return r;
}

namespace {

Detect_result detect_now(const Contact_body& a, const Contact_body& b, const Pose& pose_of_a, Detect_stats* stats) {
  if (stats) ++stats->calls;
  if (auto r = without_contact(relation(a.body(), b.body(), pose_of_a))) return *r;
  const Exact_pair ex(a, b, pose_of_a);
  bool used128 = false;
  const auto pairs = touching_filtered(a, b, pose_of_a, ex, stats, &used128);
  if (used128) {  // the rules' few plane tests on the same lazy 128-bit worlds; GMP on an overflow
    try {
      return formation<Int128>(
          a.polyhedron(), [&]() -> const Lazy_world_128& { return scratch128().a; }, b.polyhedron(),
          [&]() -> const Lazy_world_128& { return scratch128().b; }, pairs, pose_of_a);
    } catch (const CGAL::Uncertain_conversion_exception&) {
    }
  }
  return formation<Integer>(
      a.polyhedron(), [&]() -> const internal::Exact_world& { return ex.a(); }, b.polyhedron(),
      [&]() -> const internal::Exact_world& { return ex.b(); }, pairs, pose_of_a);
}

}  // namespace

namespace internal {

bool memoized_valid(const Contact_body& a, const Contact_body& b, const Principal_contact& pc, const Pose& pose_of_a,
                    bool (*compute)(const Contact_body&, const Contact_body&, const Principal_contact&, const Pose&)) {
  Detect_memo::Impl* m = current_memo();
  if (!m || m->a != &a || m->b != &b) return compute(a, b, pc, pose_of_a);
  std::pair<Pose, Principal_contact> key(pose_of_a, pc);
  if (auto it = m->valid.find(key); it != m->valid.end()) return it->second;
  const bool v = compute(a, b, pc, pose_of_a);
  if (m->valid.size() >= m->capacity) m->valid.clear();
  m->valid.emplace(std::move(key), v);
  return v;
}

std::vector<Principal_contact> touching_pairs(const Contact_body& a, const Contact_body& b, const Pose& pose_of_a,
                                              Detect_stats* stats) {
  Detect_memo::Impl* m = current_memo();
  if (stats || !m || m->a != &a || m->b != &b) {
    const Exact_pair ex(a, b, pose_of_a);
    return touching_filtered(a, b, pose_of_a, ex, stats);
  }
  if (auto it = m->touching.find(pose_of_a); it != m->touching.end()) return it->second;
  const Exact_pair ex(a, b, pose_of_a);
  std::vector<Principal_contact> out = touching_filtered(a, b, pose_of_a, ex, nullptr);
  if (m->touching.size() >= m->capacity) m->touching.clear();
  m->touching.emplace(pose_of_a, out);
  return out;
}

std::vector<Principal_contact> touching_pairs_exhaustive(const Contact_body& a, const Contact_body& b,
                                                         const Pose& pose_of_a) {
  const Exact_pair ex(a, b, pose_of_a);
  std::vector<Principal_contact> out;
  for (const Elem e : Access::impl(a).elems)
    for (const Elem f : Access::impl(b).elems)
      if (auto t = touch<Integer>(a.polyhedron(), ex.a(), e, b.polyhedron(), ex.b(), f)) out.push_back({*t, e.index, f.index});
  std::sort(out.begin(), out.end());
  return out;
}

Detect_result detect_double(const Contact_body& a, const Contact_body& b, const Pose& pose_of_a) {
  if (auto r = without_contact(relation_double(a.body(), b.body(), pose_of_a))) return *r;
  const Polyhedron& pa = a.polyhedron();
  const Polyhedron& pb = b.polyhedron();
  Scratch& sc = scratch();
  const Query_frame frame = query_frame(Access::integers(a), Access::integers(b), pose_of_a);
  place_world(pa, Access::impl(a).doubles, convert<double>(frame.a), sc.da);
  place_world(pb, Access::impl(b).doubles, convert<double>(frame.b), sc.db);
  element_boxes(pa, sc.da, from_integer<double>(frame.D), sc.boxes);
  std::vector<Principal_contact> pairs;
  for (std::size_t i = 0; i < Access::impl(a).elems.size(); ++i) {
    const Elem e = Access::impl(a).elems[i];
    Access::impl(b).tree.query(sc.boxes[i], [&](int j) {
      const Elem f = Access::impl(b).elems[ix(j)];
      if (auto t = touch<double>(pa, sc.da, e, pb, sc.db, f)) pairs.push_back({*t, e.index, f.index});
    });
  }
  std::sort(pairs.begin(), pairs.end());
  return formation<double>(
      pa, [&]() -> const World<double>& { return sc.da; }, pb, [&]() -> const World<double>& { return sc.db; }, pairs,
      pose_of_a);
}

}  // namespace internal
}  // namespace cstate
