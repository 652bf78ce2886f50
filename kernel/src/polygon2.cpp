// Exact 2-D polygon predicates with an interval filter (see internal/polygon2.hpp).
#include "cstate/kernel/internal/polygon2.hpp"

#include "cstate/kernel/error.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace cstate::internal {
namespace {

using Interval = CGAL::Interval_nt<false>;

// [lo, hi] enclosing r: get_d() truncates toward zero, so widening by one ulp each way
// certainly encloses the exact value.
void enclose(const Rational& r, double& lo, double& hi) {
  double d = r.get_d();
  lo = std::nextafter(d, -std::numeric_limits<double>::infinity());
  hi = std::nextafter(d, std::numeric_limits<double>::infinity());
}

}  // namespace

Projection::Projection(const Vec3& n) {
  Rational ax = abs(n.x), ay = abs(n.y), az = abs(n.z);
  if (ax >= ay && ax >= az)
    drop = 0;
  else if (ay >= az)
    drop = 1;
  else
    drop = 2;
  swap = sgn(n[drop]) < 0;
}

Point2 Projection::operator()(const Vec3& p) const {
  Point2 q;
  q.u = p[(drop + 1) % 3];
  q.v = p[(drop + 2) % 3];
  if (swap) std::swap(q.u, q.v);
  enclose(q.u, q.lo_u, q.hi_u);
  enclose(q.v, q.lo_v, q.hi_v);
  return q;
}

int orient2(const Point2& a, const Point2& b, const Point2& c) {
  {
    CGAL::Protect_FPU_rounding<true> guard;
    Interval au(a.lo_u, a.hi_u), av(a.lo_v, a.hi_v);
    Interval bu(b.lo_u, b.hi_u), bv(b.lo_v, b.hi_v);
    Interval cu(c.lo_u, c.hi_u), cv(c.lo_v, c.hi_v);
    Interval d = (bu - au) * (cv - av) - (bv - av) * (cu - au);
    if (d.inf() > 0) return 1;
    if (d.sup() < 0) return -1;
  }
  Rational d = (b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u);
  return sgn(d);
}

Rational signed_area2(const std::vector<Point2>& loop) {
  Rational s = 0;
  const std::size_t n = loop.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& p = loop[i];
    const Point2& q = loop[(i + 1) % n];
    s += p.u * q.v - p.v * q.u;
  }
  return s;
}

bool on_segment(const Point2& a, const Point2& b, const Point2& p) {
  if (orient2(a, b, p) != 0) return false;
  // Collinear: inside the bounding box of [a, b].
  return std::min(a.u, b.u) <= p.u && p.u <= std::max(a.u, b.u) && std::min(a.v, b.v) <= p.v &&
         p.v <= std::max(a.v, b.v);
}

bool segments_intersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  // Cheap box rejection on the enclosing boxes (certain: boxes enclose the exact points).
  if (std::max(a.hi_u, b.hi_u) < std::min(c.lo_u, d.lo_u) || std::max(c.hi_u, d.hi_u) < std::min(a.lo_u, b.lo_u) ||
      std::max(a.hi_v, b.hi_v) < std::min(c.lo_v, d.lo_v) || std::max(c.hi_v, d.hi_v) < std::min(a.lo_v, b.lo_v))
    return false;
  int o1 = orient2(a, b, c), o2 = orient2(a, b, d), o3 = orient2(c, d, a), o4 = orient2(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  if (o1 == 0 && on_segment(a, b, c)) return true;
  if (o2 == 0 && on_segment(a, b, d)) return true;
  if (o3 == 0 && on_segment(c, d, a)) return true;
  if (o4 == 0 && on_segment(c, d, b)) return true;
  return false;
}

namespace {

bool is_simple_small(const std::vector<Point2>& loop) {
  const std::size_t n = loop.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (loop[i].u == loop[j].u && loop[i].v == loop[j].v) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = loop[i];
    const Point2& b = loop[(i + 1) % n];
    for (std::size_t j = i + 1; j < n; ++j) {
      const Point2& c = loop[j];
      const Point2& d = loop[(j + 1) % n];
      const bool adjacent_next = j == i + 1;        // edges share b == c
      const bool adjacent_prev = (j + 1) % n == i;  // edges share d == a
      if (adjacent_next || adjacent_prev) {
        // Adjacent edges meet at their shared vertex; with distinct points they can only
        // overlap further when collinear and folding back onto each other.
        const Point2& shared = adjacent_next ? b : a;
        const Point2& far1 = adjacent_next ? a : b;
        const Point2& far2 = adjacent_next ? d : c;
        if (orient2(far1, shared, far2) == 0) {
          Rational d1u = far1.u - shared.u, d1v = far1.v - shared.v;
          Rational d2u = far2.u - shared.u, d2v = far2.v - shared.v;
          if (sgn(d1u * d2u + d1v * d2v) > 0) return false;
        }
        continue;
      }
      if (segments_intersect(a, b, c, d)) return false;
    }
  }
  return true;
}

std::vector<std::array<int, 3>> triangulate_small(const std::vector<Point2>& loop) {
  const int n = static_cast<int>(loop.size());
  std::vector<std::array<int, 3>> out;
  if (n < 3) throw Precondition_error("triangulate: polygon with fewer than 3 vertices");
  std::vector<int> prev(static_cast<std::size_t>(n)), next(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    prev[static_cast<std::size_t>(i)] = (i + n - 1) % n;
    next[static_cast<std::size_t>(i)] = (i + 1) % n;
  }
  auto P = [&](int i) -> const Point2& { return loop[static_cast<std::size_t>(i)]; };
  // An ear: a strictly convex vertex whose closed triangle holds no other remaining vertex.
  int remaining = n;
  int cur = 0;
  int guard = 0;
  auto is_ear = [&](int i) {
    int a = prev[static_cast<std::size_t>(i)], c = next[static_cast<std::size_t>(i)];
    if (orient2(P(a), P(i), P(c)) <= 0) return false;
    for (int j = next[static_cast<std::size_t>(c)]; j != a; j = next[static_cast<std::size_t>(j)]) {
      const Point2& q = P(j);
      if (orient2(P(a), P(i), q) >= 0 && orient2(P(i), P(c), q) >= 0 && orient2(P(c), P(a), q) >= 0) return false;
    }
    return true;
  };
  while (remaining > 3) {
    if (is_ear(cur)) {
      int a = prev[static_cast<std::size_t>(cur)], c = next[static_cast<std::size_t>(cur)];
      out.push_back({a, cur, c});
      next[static_cast<std::size_t>(a)] = c;
      prev[static_cast<std::size_t>(c)] = a;
      --remaining;
      cur = c;
      guard = 0;
    } else {
      cur = next[static_cast<std::size_t>(cur)];
      if (++guard > remaining) throw Precondition_error("triangulate: no ear found (polygon not simple)");
    }
  }
  int a = prev[static_cast<std::size_t>(cur)], c = next[static_cast<std::size_t>(cur)];
  if (orient2(P(a), P(cur), P(c)) <= 0) throw Precondition_error("triangulate: degenerate last triangle");
  out.push_back({a, cur, c});
  return out;
}

// Polygons of more than small_polygon vertices use CGAL's plane sweep (is_simple_2,
// O(n log n)) and a constrained Delaunay triangulation of the loop (O(n log n)), with
// Epeck: exact predicates on the exact coordinates behind an interval filter. Smaller ones
// use the direct tests above (O(n²) and O(n³) with tiny constants). Both decide the same
// property: distinct points, no two non-adjacent edges meet, adjacent edges only at their
// shared vertex (collinear neighbours allowed, folding back not).
constexpr std::size_t small_polygon = 32;

using Ek = CGAL::Exact_predicates_exact_constructions_kernel;

std::vector<Ek::Point_2> to_epeck(const std::vector<Point2>& loop) {
  std::vector<Ek::Point_2> out;
  out.reserve(loop.size());
  for (const auto& p : loop) out.emplace_back(Ek::FT(p.u), Ek::FT(p.v));
  return out;
}

bool is_simple_large(const std::vector<Point2>& loop) {
  const auto pts = to_epeck(loop);
  return CGAL::is_simple_2(pts.begin(), pts.end(), Ek());
}

struct Face_info {
  int nesting = -1;
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, Ek>;
using Fb0 = CGAL::Constrained_triangulation_face_base_2<Ek>;
using Fb = CGAL::Triangulation_face_base_with_info_2<Face_info, Ek, Fb0>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Ek, Tds, CGAL::No_constraint_intersection_tag>;

// Nesting level of every face: 0 outside, +1 across each constrained edge (CGAL's
// "triangulating a polygonal domain" example); the polygon's interior is level 1.
void mark_nesting(Cdt& cdt) {
  std::vector<Cdt::Edge> border;
  auto flood = [&](Cdt::Face_handle start, int level) {
    if (start->info().nesting != -1) return;
    std::vector<Cdt::Face_handle> stack{start};
    while (!stack.empty()) {
      auto fh = stack.back();
      stack.pop_back();
      if (fh->info().nesting != -1) continue;
      fh->info().nesting = level;
      for (int i = 0; i < 3; ++i) {
        auto n = fh->neighbor(i);
        if (n->info().nesting != -1) continue;
        if (cdt.is_constrained(Cdt::Edge(fh, i)))
          border.emplace_back(fh, i);
        else
          stack.push_back(n);
      }
    }
  };
  flood(cdt.infinite_face(), 0);
  while (!border.empty()) {
    Cdt::Edge e = border.back();
    border.pop_back();
    auto n = e.first->neighbor(e.second);
    if (n->info().nesting == -1) flood(n, e.first->info().nesting + 1);
  }
}

std::vector<std::array<int, 3>> triangulate_large(const std::vector<Point2>& loop) {
  const auto pts = to_epeck(loop);
  const std::size_t n = pts.size();
  std::vector<std::pair<Ek::Point_2, int>> with_info;
  with_info.reserve(n);
  for (std::size_t i = 0; i < n; ++i) with_info.emplace_back(pts[i], static_cast<int>(i));
  Cdt cdt;
  cdt.insert(with_info.begin(), with_info.end());
  if (cdt.number_of_vertices() != n) throw Precondition_error("triangulate: repeated points");
  std::vector<Cdt::Vertex_handle> handle(n);
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) handle[static_cast<std::size_t>(v->info())] = v;
  for (std::size_t i = 0; i < n; ++i) cdt.insert_constraint(handle[i], handle[(i + 1) % n]);
  mark_nesting(cdt);
  std::vector<std::array<int, 3>> out;
  out.reserve(n - 2);
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->info().nesting % 2 == 1) out.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  if (out.size() != n - 2) throw Precondition_error("triangulate: the loop does not bound a simple polygon");
  return out;
}

}  // namespace

bool is_simple(const std::vector<Point2>& loop) {
  return loop.size() <= small_polygon ? is_simple_small(loop) : is_simple_large(loop);
}

std::vector<std::array<int, 3>> triangulate(const std::vector<Point2>& loop) {
  if (loop.size() > small_polygon) return triangulate_large(loop);
  try {
    return triangulate_small(loop);
  } catch (const Precondition_error&) {
    // Ear clipping needs a strictly convex ear at every stage; should collinear vertices
    // ever leave none, the constrained triangulation handles every simple polygon.
    return triangulate_large(loop);
  }
}

}  // namespace cstate::internal
