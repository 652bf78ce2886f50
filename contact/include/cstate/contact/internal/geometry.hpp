// cstate/contact/internal/geometry.hpp — element-pair incidence tests written once over a
// scalar type T and evaluated three ways (CGAL's filtered-predicate pattern):
//   T = CGAL::Interval_nt<false>  the filter: every sign is certain or the call throws
//                                 CGAL::Uncertain_conversion_exception;
//   T = Integer                   the exact answer, on integer coordinates over a common
//                                 denominator (see world.hpp; the code is division-free);
//   T = double                    the benchmark-only double build (not exact).
// Internal to contact/. Points are in the world (B) frame.
#pragma once

#include "cstate/kernel/internal/int128.hpp"
#include "cstate/kernel/number.hpp"

#include <CGAL/gmpxx.h>  // CGAL traits of mpq_class before any use
#include <CGAL/Interval_nt.h>
#include <CGAL/Uncertain.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <type_traits>
#include <vector>

namespace cstate::internal {

using Interval = CGAL::Interval_nt<false>;

// Int128 (checked 128-bit integers) lives in the kernel: cstate/kernel/internal/int128.hpp.
inline double approx(const Int128& x) { return static_cast<double>(x.v); }
inline double approx(const Integer& x) { return x.get_d(); }
inline double approx(const Interval& x) { return CGAL::to_double(x); }
inline double approx(double x) { return x; }

inline int sign_of(const Int128& x) { return (x.v > 0) - (x.v < 0); }
inline int sign_of(const Rational& x) { return sgn(x); }
inline int sign_of(const Integer& x) { return sgn(x); }
inline int sign_of(double x) { return (x > 0) - (x < 0); }
/// Deferred mode of the interval filter (as Sigma_range_point's, sigma.hpp): while an
/// Interval_deferral lives on this thread, an uncertain sign_of answers 0 and marks the
/// deferral instead of throwing, and the caller discards the whole test's answer when it is
/// marked (the answer is kept only when every sign asked was certain: the same answer as in
/// throwing mode). Detect's filter asks it for every touching pair, whose zero tests
/// intervals never decide: an exception each was a tenth of a growth's time.
class Interval_deferral {
 public:
  Interval_deferral() : prev_(current()) { current() = this; }
  ~Interval_deferral() { current() = prev_; }
  Interval_deferral(const Interval_deferral&) = delete;
  Interval_deferral& operator=(const Interval_deferral&) = delete;
  bool uncertain() const { return uncertain_; }
  /// The innermost deferral of this thread, or null.
  static Interval_deferral* active() { return current(); }
  void mark() { uncertain_ = true; }

 private:
  static Interval_deferral*& current() {
    static thread_local Interval_deferral* p = nullptr;
    return p;
  }
  Interval_deferral* prev_;
  bool uncertain_ = false;
};

inline int sign_of(const Interval& x) {
  const CGAL::Uncertain<CGAL::Sign> s = CGAL::sign(x);
  if (s.is_certain()) return static_cast<int>(s.make_certain());
  if (Interval_deferral* d = Interval_deferral::active()) {
    d->mark();
    return 0;
  }
  throw CGAL::Uncertain_conversion_exception("uncertain sign");
}

/// The sign when it is certain; for an interval that straddles 0 (and is not [0,0]),
/// nothing. Lets a conjunction answer "false" from one certain part while another part is
/// still uncertain (three-valued logic, as CGAL's Uncertain<bool> operator&).
inline std::optional<int> try_sign(const Rational& x) { return sgn(x); }
inline std::optional<int> try_sign(const Int128& x) { return sign_of(x); }
inline std::optional<int> try_sign(const Integer& x) { return sgn(x); }
inline std::optional<int> try_sign(double x) { return sign_of(x); }
inline std::optional<int> try_sign(const Interval& x) {
  if (x.inf() > 0) return 1;
  if (x.sup() < 0) return -1;
  if (x.inf() == 0 && x.sup() == 0) return 0;
  return std::nullopt;
}
/// The scalar types evaluated at one point (not the path certifier's polynomials in σ, whose
/// asked signs are recorded): for these, locate and boundary_hits skip signs that cannot
/// change their answer (the same answers; certify keeps asking exactly the signs it asked).
template <class T>
inline constexpr bool pointwise_scalar_v = std::is_same_v<T, double> || std::is_same_v<T, Int128> ||
                                           std::is_same_v<T, Integer> || std::is_same_v<T, Interval> ||
                                           std::is_same_v<T, Rational>;

/// The filter's "cannot decide": the caller re-runs the whole test exactly.
[[noreturn]] inline void uncertain() { throw CGAL::Uncertain_conversion_exception("uncertain sign"); }

/// Whether an uncertain answer about values of type T may be deferred instead of thrown
/// (the path certifier's Sigma_range in deferred mode, sigma.hpp: the point is marked and the
/// whole test's answer discarded). Found by argument-dependent lookup, so a later overload
/// for a type of this namespace takes over.
template <class T>
bool defer_uncertain(const T&) { return false; }
inline bool defer_uncertain(const Interval&) {
  Interval_deferral* d = Interval_deferral::active();
  if (!d) return false;
  d->mark();
  return true;
}

/// true iff every value is zero; false as soon as one is certainly nonzero.
template <class T, class... U>
bool all_zero(const T& first, const U&... rest) {
  bool unknown = false, nonzero = false;
  auto look = [&](const T& x) {
    const auto s = try_sign(x);
    if (!s) unknown = true;
    else if (*s != 0) nonzero = true;
  };
  look(first);
  (look(rest), ...);
  if (nonzero) return false;
  if (unknown && !defer_uncertain(first)) uncertain();
  return true;  // (deferred: an answer that the caller discards)
}

template <class T>
struct P3 {
  T x, y, z;
  const T& operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
};
template <class T>
P3<T> operator-(const P3<T>& a, const P3<T>& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class T>
P3<T> operator+(const P3<T>& a, const P3<T>& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class T>
P3<T> scale(const T& s, const P3<T>& a) { return {s * a.x, s * a.y, s * a.z}; }
template <class T>
T dot(const P3<T>& a, const P3<T>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T>
P3<T> cross(const P3<T>& a, const P3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
bool is_zero(const P3<T>& a) { return all_zero(a.x, a.y, a.z); }

template <class T>
bool equal(const P3<T>& a, const P3<T>& b) { return is_zero(a - b); }

template <class T>
struct P2 {
  T u, v;
};

/// A 2-D point in homogeneous form (u/w, v/w) with w > 0: lets a test build midpoints
/// without division (so it runs on integers).
template <class T>
struct H2 {
  T u, v, w;
};
template <class T>
H2<T> lift(const P2<T>& p) { return {p.u, p.v, T(1)}; }

/// Drops axis `drop` (whose normal component must be nonzero; checked by the caller).
template <class T>
P2<T> project(const P3<T>& p, int drop) { return {p[(drop + 1) % 3], p[(drop + 2) % 3]}; }

template <class T>
int orient2(const P2<T>& a, const P2<T>& b, const P2<T>& c) {
  return sign_of(T((b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u)));
}
/// Checked 128-bit points whose six coordinates all lie strictly within ±2^62 (the usual
/// case): every difference then has |d| <= 2^63 − 2 (fits 64 bits) and each product
/// |d1 d2| < 2^126, so the determinant (|.| < 2^127) is computed exactly without overflow
/// checks. Otherwise the checked generic code runs (it throws on overflow, then GMP decides).
inline bool within_2_62(const Int128& x) {
  constexpr int128_t bound = static_cast<int128_t>(1) << 62;
  return x.v > -bound && x.v < bound;
}
inline int orient2(const P2<Int128>& a, const P2<Int128>& b, const P2<Int128>& c) {
  if (within_2_62(a.u) && within_2_62(a.v) && within_2_62(b.u) && within_2_62(b.v) && within_2_62(c.u) &&
      within_2_62(c.v)) {
    const auto d = [](const Int128& x, const Int128& y) { return static_cast<std::int64_t>(x.v - y.v); };
    const int128_t l = static_cast<int128_t>(d(b.u, a.u)) * d(c.v, a.v);
    const int128_t r = static_cast<int128_t>(d(b.v, a.v)) * d(c.u, a.u);
    return (l > r) - (l < r);
  }
  return orient2<Int128>(a, b, c);
}
/// orient2(p, q, c) for many c against one line p q (a loop's vertices).
template <class T>
struct Line_side {
  const P2<T>& p;
  const P2<T>& q;
  Line_side(const P2<T>& p_, const P2<T>& q_) : p(p_), q(q_) {}
  int operator()(const P2<T>& c) const { return orient2(p, q, c); }
};
/// Int128: p, q checked once to lie within ±2^62 (then d = q − p fits 64 bits); per c the
/// same bound makes d × (c − p) exact without overflow checks, as in orient2 above.
template <>
struct Line_side<Int128> {
  const P2<Int128>& p;
  const P2<Int128>& q;
  bool small;
  std::int64_t du = 0, dv = 0;
  Line_side(const P2<Int128>& p_, const P2<Int128>& q_)
      : p(p_), q(q_), small(within_2_62(p_.u) && within_2_62(p_.v) && within_2_62(q_.u) && within_2_62(q_.v)) {
    if (small) {
      du = static_cast<std::int64_t>(q.u.v - p.u.v);
      dv = static_cast<std::int64_t>(q.v.v - p.v.v);
    }
  }
  int operator()(const P2<Int128>& c) const {
    if (small && within_2_62(c.u) && within_2_62(c.v)) {
      const int128_t l = static_cast<int128_t>(du) * static_cast<std::int64_t>(c.v.v - p.v.v);
      const int128_t r = static_cast<int128_t>(dv) * static_cast<std::int64_t>(c.u.v - p.u.v);
      return (l > r) - (l < r);
    }
    return orient2<Int128>(p, q, c);
  }
};
/// A face's projected 128-bit loops copied as 64-bit integers, for the walks of locate and
/// boundary_hits that only compare coordinates (the exact tests still read the Int128
/// originals): half the memory per point and one-word comparisons. `valid` only when every
/// coordinate lies within ±2^62 (then each copy is the same integer) and the loops have at
/// least `min_vertices` corners in all (small faces gain nothing from a copy); else empty.
struct Compact_loops {
  static constexpr std::size_t min_vertices = 32;
  std::vector<std::vector<std::array<std::int64_t, 2>>> pts;  // pts[k][i] = (u, v) of loops[k][i]
  bool valid = false;
  void assign(const std::vector<std::vector<P2<Int128>>>& loops) {
    valid = false;
    std::size_t n = 0;
    for (const auto& l : loops) n += l.size();
    if (n < min_vertices) return;
    pts.resize(loops.size());
    for (std::size_t k = 0; k < loops.size(); ++k) {
      auto& out = pts[k];
      out.clear();
      for (const P2<Int128>& a : loops[k]) {
        if (!within_2_62(a.u) || !within_2_62(a.v)) {
          pts.clear();
          return;
        }
        out.push_back({static_cast<std::int64_t>(a.u.v), static_cast<std::int64_t>(a.v.v)});
      }
    }
    valid = true;
  }
};

/// Orientation of (a, b, q): sign of (b − a) × (q − a), computed as (b − a) × (Q − w a).
template <class T>
int orient2(const P2<T>& a, const P2<T>& b, const H2<T>& q) {
  return sign_of(T((b.u - a.u) * (q.v - q.w * a.v) - (b.v - a.v) * (q.u - q.w * a.u)));
}

template <class T>
bool less(const T& a, const T& b) { return sign_of(T(b - a)) > 0; }

/// Whether a run of the interval filter has met an uncertain sign already: in deferred mode
/// (sigma.hpp, Sigma_range_point) such a run goes on with that sign answered 0, and its answer
/// is dropped at the end, so the element tests (here and world.hpp) stop at that point
/// instead of running their region tests for nothing. Found by argument-dependent lookup
/// (sigma.hpp overloads it for Sigma_range); exact scalars never stop.
template <class T>
constexpr bool filter_gave_up(const T*) {
  return false;
}
/// filter_gave_up for the scalar type T of the calling test.
template <class T>
bool gave_up() {
  return filter_gave_up(static_cast<const T*>(nullptr));
}

/// q, known to lie on the line through a and b, on the closed segment [a, b].
template <class T>
bool on_closed_segment_of_line(const P2<T>& a, const P2<T>& b, const H2<T>& q) {
  const T du = b.u - a.u, dv = b.v - a.v;
  const T s = (q.u - q.w * a.u) * du + (q.v - q.w * a.v) * dv;  // w · (q − a)·(b − a)
  return sign_of(s) >= 0 && sign_of(T(q.w * (du * du + dv * dv) - s)) >= 0;
}

/// q on the closed segment [a, b].
template <class T>
bool on_closed_segment(const P2<T>& a, const P2<T>& b, const H2<T>& q) {
  return orient2(a, b, q) == 0 && on_closed_segment_of_line(a, b, q);
}

enum class Where { outside, boundary, inside };

/// Location of q in the region bounded by closed loops (winding number ≠ 0 is inside;
/// the orientation of the loops does not matter).
///
/// `compact` (Int128 only, optional): the loops' 64-bit copies; the walk then compares the
/// copies (when q's floor row fits 64 bits as well), with the same answers.
template <class T>
Where locate(const std::vector<std::vector<P2<T>>>& loops, const H2<T>& q, const Compact_loops* compact = nullptr) {
  if constexpr (pointwise_scalar_v<T>) {
    // An edge whose two ends lie strictly on one side of the line v = q.v neither holds q nor
    // crosses that line: it is skipped after one sign per vertex (each vertex's sign is
    // computed once and reused by the next edge). The other edges get the full tests. Needs
    // consecutive loop vertices to be distinct points (true of every face of a Polyhedron:
    // no two vertices at one point, and the projection is injective on the face plane); a
    // zero-length edge, which the plain test calls boundary for every q, would be skipped.
    //
    // The sign of q.v − q.w · a.v for 128-bit integers (q.w > 0): with q.v = f q.w + r,
    // 0 <= r < q.w (one floor division per call), q.v − q.w a.v = q.w (f − a.v) + r is
    // >= r >= 0 when a.v <= f (0 iff a.v = f and r = 0) and <= r − q.w < 0 when a.v > f.
    // Exact, and no product per vertex.
    [[maybe_unused]] int128_t f = 0, r = 0;
    [[maybe_unused]] bool by_division = false;
    if constexpr (std::is_same_v<T, Int128>) {
      if (q.w.v > 0) {
        f = q.v.v / q.w.v;
        r = q.v.v % q.w.v;
        if (r < 0) {
          f -= 1;
          r += q.w.v;
        }
        by_division = true;
      }
    }
    // The walk over every loop, given below(loop, k, i) = the sign of q.v − q.w a.v for
    // a = loop[i], loop = loops[k] (> 0 when a.v < q.v); instantiated once per way of
    // computing that sign, so that the per-vertex loop holds no dispatch.
    auto walk = [&](auto&& below) __attribute__((always_inline)) -> Where {
      int winding = 0;
      for (std::size_t k = 0; k < loops.size(); ++k) {
        const auto& loop = loops[k];
        const std::size_t n = loop.size();
        if (n == 0) continue;
        const int s0 = below(loop, k, 0);
        int sa = s0;
        for (std::size_t i = 0; i < n; ++i) {
          const std::size_t j = i + 1 == n ? 0 : i + 1;
          const int sb = j == 0 ? s0 : below(loop, k, j);
          const int s = sa;
          sa = sb;
          if ((s > 0 && sb > 0) || (s < 0 && sb < 0)) continue;
          const P2<T>& a = loop[i];
          const P2<T>& b = loop[j];
          // One orientation per edge left: zero is on the line through a b (then on the
          // segment or not: beyond it the edge neither holds q nor crosses its ray),
          // otherwise it decides the crossing.
          const int o = orient2(a, b, q);
          if (o == 0) {
            if (on_closed_segment_of_line(a, b, q)) return Where::boundary;
            continue;
          }
          const bool a_below = s >= 0;  // a.v <= q.v
          const bool b_below = sb >= 0;
          if (a_below && !b_below && o > 0) ++winding;
          if (!a_below && b_below && o < 0) --winding;
        }
      }
      return winding != 0 ? Where::inside : Where::outside;
    };
    if constexpr (std::is_same_v<T, Int128>) {
      if (by_division) {
        // The 64-bit copies when q's floor row f lies within ±2^62 as well: one-word compares.
        if (compact != nullptr && compact->valid && within_2_62(Int128::raw(f))) {
          const std::int64_t f64 = static_cast<std::int64_t>(f);
          const int at_f = r > 0 ? 1 : 0;
          return walk([&](const std::vector<P2<T>>&, std::size_t k, std::size_t i) -> int {
            const std::int64_t av = compact->pts[k][i][1];
            return av < f64 ? 1 : av > f64 ? -1 : at_f;
          });
        }
        return walk([&](const std::vector<P2<T>>& loop, std::size_t, std::size_t i) -> int {
          const int128_t av = loop[i].v.v;
          return av < f ? 1 : av > f ? -1 : (r > 0 ? 1 : 0);
        });
      }
    }
    return walk([&](const std::vector<P2<T>>& loop, std::size_t, std::size_t i) -> int {
      return sign_of(T(q.v - q.w * loop[i].v));
    });
  } else {
    int winding = 0;
    for (const auto& loop : loops) {
      const std::size_t n = loop.size();
      for (std::size_t i = 0; i < n; ++i) {
        const P2<T>& a = loop[i];
        const P2<T>& b = loop[i + 1 == n ? 0 : i + 1];
        if (on_closed_segment(a, b, q)) return Where::boundary;
        const bool a_below = sign_of(T(q.v - q.w * a.v)) >= 0;  // a.v <= q.v
        const bool b_below = sign_of(T(q.v - q.w * b.v)) >= 0;
        if (a_below && !b_below && orient2(a, b, q) > 0) ++winding;
        if (!a_below && b_below && orient2(a, b, q) < 0) --winding;
      }
    }
    return winding != 0 ? Where::inside : Where::outside;
  }
}
template <class T>
Where locate(const std::vector<std::vector<P2<T>>>& loops, const P2<T>& p, const Compact_loops* compact = nullptr) {
  return locate(loops, lift(p), compact);
}

/// A parameter num/den along a segment, den > 0.
template <class T>
struct Param {
  T num, den;
};
template <class T>
bool param_less(const Param<T>& a, const Param<T>& b) { return less(T(a.num * b.den), T(b.num * a.den)); }

/// The parameters s in (0, 1) at which the segment p + s (q − p) meets the loops' edges
/// (crossings, touching vertices, ends of collinear overlaps), sorted, duplicates removed.
/// `compact` as for locate: the box skip compares the 64-bit copies.
template <class T>
void boundary_hits(const std::vector<std::vector<P2<T>>>& loops, const P2<T>& p, const P2<T>& q,
                   std::vector<Param<T>>& ts, const Compact_loops* compact = nullptr) {
  ts.clear();
  const P2<T> d{q.u - p.u, q.v - p.v};
  const T dd = d.u * d.u + d.v * d.v;
  auto add_if_inside = [&](T num, T den) {
    if (sign_of(den) < 0) {
      num = -num;
      den = -den;
    }
    if (sign_of(num) > 0 && less(num, den)) ts.push_back({std::move(num), std::move(den)});
  };
  auto add_point = [&](const P2<T>& c) { add_if_inside(T((c.u - p.u) * d.u + (c.v - p.v) * d.v), dd); };
  // Edge c e with its ends' sides o1, o2 of the line p q: its ends on the segment, or its
  // crossing point p + s d, s = ((c − p) × (e − c)) / (d × (e − c)).
  auto edge = [&](const P2<T>& c, const P2<T>& e, int o1, int o2) {
    if (o1 == 0) add_point(c);
    if (o2 == 0) add_point(e);
    if (o1 * o2 < 0) {
      const int o3 = orient2(c, e, p), o4 = orient2(c, e, q);
      if (o3 * o4 < 0) {
        const T ex = e.u - c.u, ey = e.v - c.v;
        add_if_inside(T((c.u - p.u) * ey - (c.v - p.v) * ex), T(d.u * ey - d.v * ex));
      }
    }
  };
  // Exact pointwise scalars (and plain doubles): an edge whose two ends lie strictly beyond
  // the segment's bounding box on one side (one coordinate) can neither cross the segment
  // nor end on it, and its ends are on it only if some edge not skipped has them: skip it on
  // comparisons alone (a comb's outline of a thousand vertices against a short segment). Not
  // for intervals, whose comparisons may be uncertain.
  if constexpr (pointwise_scalar_v<T> && !std::is_same_v<T, Interval>) {
    auto lt = [](const T& a, const T& b) {
      if constexpr (std::is_same_v<T, Int128>) return a.v < b.v;
      else return a < b;
    };
    const T& ulo = lt(q.u, p.u) ? q.u : p.u;
    const T& uhi = lt(q.u, p.u) ? p.u : q.u;
    const T& vlo = lt(q.v, p.v) ? q.v : p.v;
    const T& vhi = lt(q.v, p.v) ? p.v : q.v;
    const Line_side<T> side(p, q);
    // The walk over every loop, given skip(loop, k, i, j): the edge loop[i] loop[j] (of
    // loops[k]) lies beyond the segment's box; instantiated once per way of comparing.
    auto walk = [&](auto&& skip) __attribute__((always_inline)) {
      for (std::size_t k = 0; k < loops.size(); ++k) {
        const auto& loop = loops[k];
        const std::size_t n = loop.size();
        bool have = false;  // o_prev holds the side of loop[i] (the previous edge's end)
        int o_prev = 0;
        for (std::size_t i = 0; i < n; ++i) {
          const std::size_t j = i + 1 == n ? 0 : i + 1;
          if (skip(loop, k, i, j)) {
            have = false;
            continue;
          }
          const P2<T>& c = loop[i];
          const P2<T>& e = loop[j];
          const int o1 = have ? o_prev : side(c);
          const int o2 = side(e);
          o_prev = o2;
          have = true;
          edge(c, e, o1, o2);
        }
      }
    };
    auto skip_exact = [&](const std::vector<P2<T>>& loop, std::size_t, std::size_t i, std::size_t j) {
      const P2<T>& c = loop[i];
      const P2<T>& e = loop[j];
      return (lt(c.u, ulo) && lt(e.u, ulo)) || (lt(uhi, c.u) && lt(uhi, e.u)) || (lt(c.v, vlo) && lt(e.v, vlo)) ||
             (lt(vhi, c.v) && lt(vhi, e.v));
    };
    bool walked = false;
    if constexpr (std::is_same_v<T, Int128>) {
      // 64-bit copies and p, q within ±2^62: the same skip on one-word compares.
      if (compact != nullptr && compact->valid && within_2_62(ulo) && within_2_62(uhi) && within_2_62(vlo) &&
          within_2_62(vhi)) {
        walked = true;
        const auto ulo64 = static_cast<std::int64_t>(ulo.v), uhi64 = static_cast<std::int64_t>(uhi.v);
        const auto vlo64 = static_cast<std::int64_t>(vlo.v), vhi64 = static_cast<std::int64_t>(vhi.v);
        walk([&](const std::vector<P2<T>>&, std::size_t k, std::size_t i, std::size_t j) {
          const auto& c = compact->pts[k][i];
          const auto& e = compact->pts[k][j];
          return (c[0] < ulo64 && e[0] < ulo64) || (uhi64 < c[0] && uhi64 < e[0]) || (c[1] < vlo64 && e[1] < vlo64) ||
                 (vhi64 < c[1] && vhi64 < e[1]);
        });
      }
    }
    if (!walked) walk(skip_exact);
  } else {
    for (const auto& loop : loops) {
      const std::size_t n = loop.size();
      if (n == 0) continue;
      // Pointwise scalars: each vertex's side of the line p q is computed once.
      const Line_side<T> side(p, q);
      const int first = pointwise_scalar_v<T> ? side(loop[0]) : 0;
      int o_next = first;
      for (std::size_t i = 0; i < n; ++i) {
        const P2<T>& c = loop[i];
        const P2<T>& e = loop[i + 1 == n ? 0 : i + 1];
        int o1, o2;
        if constexpr (pointwise_scalar_v<T>) {
          o1 = o_next;
          o2 = i + 1 == n ? first : side(e);
          o_next = o2;
        } else {
          o1 = orient2(p, q, c);
          o2 = orient2(p, q, e);
        }
        edge(c, e, o1, o2);
      }
    }
  }
  std::sort(ts.begin(), ts.end(), [](const Param<T>& a, const Param<T>& b) { return param_less(a, b); });
  std::size_t kept = 0;
  for (std::size_t i = 0; i < ts.size(); ++i)
    if (kept == 0 || param_less(ts[kept - 1], ts[i])) {
      if (kept != i) ts[kept] = std::move(ts[i]);
      ++kept;
    }
  ts.resize(kept);
}

/// A per-thread buffer for boundary_hits (no allocation in steady state).
template <class T>
std::vector<Param<T>>& hits_buffer() {
  static thread_local std::vector<Param<T>> buffer;
  return buffer;
}

/// The point of segment p → q halfway between parameters a and b, homogeneous:
/// m = (a.num b.den + b.num a.den) / (2 a.den b.den).
template <class T>
H2<T> midpoint(const P2<T>& p, const P2<T>& q, const Param<T>& a, const Param<T>& b) {
  const T w = T(2) * a.den * b.den, m = a.num * b.den + b.num * a.den;
  return {w * p.u + m * (q.u - p.u), w * p.v + m * (q.v - p.v), w};
}

/// true iff the open segment (p, q) meets the open region (some point strictly inside).
template <class T>
bool open_segment_meets_open_region(const std::vector<std::vector<P2<T>>>& loops, const P2<T>& p, const P2<T>& q,
                                    const Compact_loops* compact = nullptr) {
  std::vector<Param<T>>& ts = hits_buffer<T>();
  boundary_hits(loops, p, q, ts, compact);
  const Param<T> zero{T(0), T(1)}, one{T(1), T(1)};
  for (std::size_t i = 0; i <= ts.size(); ++i) {
    if (gave_up<T>()) return false;
    const Param<T>& from = i == 0 ? zero : ts[i - 1];
    const Param<T>& to = i == ts.size() ? one : ts[i];
    if (locate(loops, midpoint(p, q, from, to), compact) == Where::inside) return true;
  }
  return false;
}

/// true iff the closed segment [p, q] meets the closed region.
template <class T>
bool closed_segment_meets_closed_region(const std::vector<std::vector<P2<T>>>& loops, const P2<T>& p,
                                        const P2<T>& q) {
  if (locate(loops, p) != Where::outside || locate(loops, q) != Where::outside) return true;
  std::vector<Param<T>>& ts = hits_buffer<T>();
  boundary_hits(loops, p, q, ts);
  if (!ts.empty()) return true;
  return locate(loops, H2<T>{p.u + q.u, p.v + q.v, T(2)}) != Where::outside;
}

}  // namespace cstate::internal
