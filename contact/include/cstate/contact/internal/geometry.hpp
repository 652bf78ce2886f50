// cstate/contact/internal/geometry.hpp — element-pair incidence tests written once over a
// scalar type T and evaluated three ways (CGAL's filtered-predicate pattern):
//   T = CGAL::Interval_nt<false>  the filter: every sign is certain or the call throws
//                                 CGAL::Uncertain_conversion_exception;
//   T = Rational                  the exact answer;
//   T = double                    the benchmark-only double build (not exact).
// Internal to contact/. Points are in the world (B) frame.
#pragma once

#include "cstate/kernel/number.hpp"

#include <CGAL/gmpxx.h>  // CGAL traits of mpq_class before any use
#include <CGAL/Interval_nt.h>
#include <CGAL/Uncertain.h>

#include <algorithm>
#include <vector>

namespace cstate::internal {

using Interval = CGAL::Interval_nt<false>;

inline int sign_of(const Rational& x) { return sgn(x); }
inline int sign_of(double x) { return (x > 0) - (x < 0); }
inline int sign_of(const Interval& x) { return static_cast<int>(CGAL::sign(x).make_certain()); }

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
bool is_zero(const P3<T>& a) { return sign_of(a.x) == 0 && sign_of(a.y) == 0 && sign_of(a.z) == 0; }
template <class T>
bool equal(const P3<T>& a, const P3<T>& b) { return is_zero(a - b); }

template <class T>
struct P2 {
  T u, v;
};

/// Drops axis `drop` (whose normal component must be nonzero; checked by the caller).
template <class T>
P2<T> project(const P3<T>& p, int drop) { return {p[(drop + 1) % 3], p[(drop + 2) % 3]}; }

template <class T>
int orient2(const P2<T>& a, const P2<T>& b, const P2<T>& c) {
  return sign_of((b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u));
}

template <class T>
bool less(const T& a, const T& b) { return sign_of(b - a) > 0; }

/// p on the closed segment [a, b] (p collinear and within the box of a, b).
template <class T>
bool on_closed_segment(const P2<T>& a, const P2<T>& b, const P2<T>& p) {
  if (orient2(a, b, p) != 0) return false;
  const T du = b.u - a.u, dv = b.v - a.v;
  const T s = (p.u - a.u) * du + (p.v - a.v) * dv;
  return sign_of(s) >= 0 && sign_of(du * du + dv * dv - s) >= 0;
}

enum class Where { outside, boundary, inside };

/// Location of p in the region bounded by closed loops (winding number ≠ 0 is inside;
/// orientation of the loops does not matter).
template <class T>
Where locate(const std::vector<std::vector<P2<T>>>& loops, const P2<T>& p) {
  int winding = 0;
  for (const auto& loop : loops) {
    const std::size_t n = loop.size();
    for (std::size_t i = 0; i < n; ++i) {
      const P2<T>& a = loop[i];
      const P2<T>& b = loop[(i + 1) % n];
      if (on_closed_segment(a, b, p)) return Where::boundary;
      const bool a_below = sign_of(p.v - a.v) >= 0;  // a.v <= p.v
      const bool b_below = sign_of(p.v - b.v) >= 0;
      if (a_below && !b_below && orient2(a, b, p) > 0) ++winding;
      if (!a_below && b_below && orient2(a, b, p) < 0) --winding;
    }
  }
  return winding != 0 ? Where::inside : Where::outside;
}

/// The parameters s in (0, 1) at which the segment p + s (q − p) meets the loops' edges
/// (crossings, touching vertices, ends of collinear overlaps), sorted, duplicates removed.
template <class T>
std::vector<T> boundary_hits(const std::vector<std::vector<P2<T>>>& loops, const P2<T>& p, const P2<T>& q) {
  std::vector<T> ts;
  const P2<T> d{q.u - p.u, q.v - p.v};
  const T dd = d.u * d.u + d.v * d.v;
  auto param_of = [&](const P2<T>& c) -> T { return ((c.u - p.u) * d.u + (c.v - p.v) * d.v) / dd; };
  auto add_if_inside = [&](const T& t) {
    if (sign_of(t) > 0 && sign_of(t - T(1)) < 0) ts.push_back(t);
  };
  for (const auto& loop : loops) {
    const std::size_t n = loop.size();
    for (std::size_t i = 0; i < n; ++i) {
      const P2<T>& c = loop[i];
      const P2<T>& e = loop[(i + 1) % n];
      const int o1 = orient2(p, q, c), o2 = orient2(p, q, e);
      if (o1 == 0) add_if_inside(param_of(c));
      if (o2 == 0) add_if_inside(param_of(e));
      if (o1 * o2 < 0) {
        const int o3 = orient2(c, e, p), o4 = orient2(c, e, q);
        if (o3 * o4 < 0) {
          // p + s d on line c e: s = ((c − p) × (e − c)) / (d × (e − c)).
          const T ex = e.u - c.u, ey = e.v - c.v;
          add_if_inside(((c.u - p.u) * ey - (c.v - p.v) * ex) / (d.u * ey - d.v * ex));
        }
      }
    }
  }
  std::sort(ts.begin(), ts.end(), [](const T& a, const T& b) { return less(a, b); });
  std::vector<T> out;
  for (const T& t : ts)
    if (out.empty() || sign_of(t - out.back()) != 0) out.push_back(t);
  return out;
}

/// true iff the open segment (p, q) meets the open region (some point strictly inside).
template <class T>
bool open_segment_meets_open_region(const std::vector<std::vector<P2<T>>>& loops, const P2<T>& p, const P2<T>& q) {
  std::vector<T> ts = boundary_hits(loops, p, q);
  ts.insert(ts.begin(), T(0));
  ts.push_back(T(1));
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    const T m = (ts[i] + ts[i + 1]) / T(2);
    const P2<T> pt{p.u + m * (q.u - p.u), p.v + m * (q.v - p.v)};
    if (locate(loops, pt) == Where::inside) return true;
  }
  return false;
}

/// true iff the closed segment [p, q] meets the closed region.
template <class T>
bool closed_segment_meets_closed_region(const std::vector<std::vector<P2<T>>>& loops, const P2<T>& p,
                                        const P2<T>& q) {
  if (locate(loops, p) != Where::outside || locate(loops, q) != Where::outside) return true;
  if (!boundary_hits(loops, p, q).empty()) return true;
  const P2<T> mid{(p.u + q.u) / T(2), (p.v + q.v) / T(2)};
  return locate(loops, mid) != Where::outside;
}

}  // namespace cstate::internal
