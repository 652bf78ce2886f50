// Exact self-intersection test of a triangle surface.
//
// Pairs of triangles of different input faces whose (outward-rounded) boxes overlap are
// tested exactly:
//  * no shared vertex: CGAL::do_intersect(Triangle_3, Triangle_3);
//  * one shared vertex v, T1 = (v,a,b), T2 = (v,c,d): they meet beyond v iff segment ab
//    meets T2 or segment cd meets T1 (the intersection is a convex set containing v; its
//    far end lies on an edge opposite v of one of them, or on an incident edge whose far
//    end or exit point again lies on an opposite edge);
//  * a shared mesh edge uv with apexes a and b: they overlap iff coplanar and a, b lie on
//    the same side of uv; a shared triangulation diagonal is always an intersection.
#include "cstate/kernel/internal/self_intersection.hpp"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/gmpxx.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace cstate::internal {
namespace {

using K = CGAL::Simple_cartesian<mpq_class>;
using P3 = K::Point_3;

struct Box {
  double lo[3], hi[3];
};

double down(const Rational& r) { return std::nextafter(r.get_d(), -std::numeric_limits<double>::infinity()); }
double up(const Rational& r) { return std::nextafter(r.get_d(), std::numeric_limits<double>::infinity()); }

}  // namespace

std::optional<std::pair<int, int>> find_self_intersection(const std::vector<Vec3>& points,
                                                          const std::vector<std::array<int, 3>>& tris,
                                                          const std::vector<int>& tri_face,
                                                          const std::vector<std::pair<int, int>>& mesh_edges) {
  std::vector<P3> P;
  P.reserve(points.size());
  for (const auto& p : points) P.emplace_back(p.x, p.y, p.z);
  std::vector<Box> boxes(tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t) {
    Box& b = boxes[t];
    for (int k = 0; k < 3; ++k) {
      b.lo[k] = std::numeric_limits<double>::infinity();
      b.hi[k] = -std::numeric_limits<double>::infinity();
    }
    for (int idx : tris[t])
      for (int k = 0; k < 3; ++k) {
        b.lo[k] = std::min(b.lo[k], down(points[static_cast<std::size_t>(idx)][k]));
        b.hi[k] = std::max(b.hi[k], up(points[static_cast<std::size_t>(idx)][k]));
      }
  }
  std::vector<int> order(tris.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return boxes[static_cast<std::size_t>(a)].lo[0] < boxes[static_cast<std::size_t>(b)].lo[0]; });

  auto tri = [&](int t) {
    const auto& v = tris[static_cast<std::size_t>(t)];
    return K::Triangle_3(P[static_cast<std::size_t>(v[0])], P[static_cast<std::size_t>(v[1])], P[static_cast<std::size_t>(v[2])]);
  };

  auto intersect = [&](int s, int t) -> bool {
    const auto& A = tris[static_cast<std::size_t>(s)];
    const auto& B = tris[static_cast<std::size_t>(t)];
    int shared = 0;
    int ia[3], ib[3];  // positions of shared vertices
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (A[static_cast<std::size_t>(i)] == B[static_cast<std::size_t>(j)]) {
          ia[shared] = i;
          ib[shared] = j;
          ++shared;
        }
    if (shared == 0) return CGAL::do_intersect(tri(s), tri(t));
    auto pa = [&](int i) -> const P3& { return P[static_cast<std::size_t>(A[static_cast<std::size_t>(i)])]; };
    auto pb = [&](int j) -> const P3& { return P[static_cast<std::size_t>(B[static_cast<std::size_t>(j)])]; };
    if (shared == 1) {
      K::Segment_3 opp_a(pa((ia[0] + 1) % 3), pa((ia[0] + 2) % 3));
      K::Segment_3 opp_b(pb((ib[0] + 1) % 3), pb((ib[0] + 2) % 3));
      return CGAL::do_intersect(opp_a, tri(t)) || CGAL::do_intersect(opp_b, tri(s));
    }
    if (shared == 2) {
      std::pair<int, int> key(std::min(A[static_cast<std::size_t>(ia[0])], A[static_cast<std::size_t>(ia[1])]),
                              std::max(A[static_cast<std::size_t>(ia[0])], A[static_cast<std::size_t>(ia[1])]));
      // A shared diagonal: the segment lies inside one face and on the other triangle.
      if (!std::binary_search(mesh_edges.begin(), mesh_edges.end(), key)) return true;
      const P3& u = pa(ia[0]);
      const P3& v = pa(ia[1]);
      const P3& a = pa(3 - ia[0] - ia[1]);
      const P3& b = pb(3 - ib[0] - ib[1]);
      if (CGAL::orientation(u, v, a, b) != CGAL::COPLANAR) return false;
      K::Vector_3 e = v - u;
      return CGAL::cross_product(e, a - u) * CGAL::cross_product(e, b - u) > 0;
    }
    return true;  // the same triangle twice
  };

  for (std::size_t i = 0; i < order.size(); ++i) {
    const int s = order[i];
    const Box& bs = boxes[static_cast<std::size_t>(s)];
    for (std::size_t j = i + 1; j < order.size(); ++j) {
      const int t = order[j];
      const Box& bt = boxes[static_cast<std::size_t>(t)];
      if (bt.lo[0] > bs.hi[0]) break;
      if (bt.lo[1] > bs.hi[1] || bs.lo[1] > bt.hi[1] || bt.lo[2] > bs.hi[2] || bs.lo[2] > bt.hi[2]) continue;
      if (tri_face[static_cast<std::size_t>(s)] == tri_face[static_cast<std::size_t>(t)]) continue;
      if (intersect(s, t)) return std::make_pair(std::min(s, t), std::max(s, t));
    }
  }
  return std::nullopt;
}

}  // namespace cstate::internal
