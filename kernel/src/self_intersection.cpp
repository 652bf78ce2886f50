// Exact self-intersection test of a triangle surface.
//
// Pairs of triangles of different input faces whose (outward-rounded) boxes overlap (CGAL
// box_intersection_d, all three axes) are tested exactly (Epeck predicates):
//  * no shared vertex: CGAL::do_intersect(Triangle_3, Triangle_3);
//  * one shared vertex v, T1 = (v,a,b), T2 = (v,c,d): they meet beyond v iff segment ab
//    meets T2 or segment cd meets T1 (the intersection is a convex set containing v; its
//    far end lies on an edge opposite v of one of them, or on an incident edge whose far
//    end or exit point again lies on an opposite edge);
//  * a shared mesh edge uv with apexes a and b: they overlap iff coplanar and a, b lie on
//    the same side of uv; a shared triangulation diagonal is always an intersection.
#include "cstate/kernel/internal/self_intersection.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace cstate::internal {
namespace {

// Epeck: exact predicates on the exact input coordinates, answered by an interval filter
// when it is certain (the usual case for triangles that merely have overlapping boxes).
using K = CGAL::Exact_predicates_exact_constructions_kernel;
using P3 = K::Point_3;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, int>;

// get_d() truncates toward zero (and overflows to ±inf), so one ulp outward encloses r.
double down(const Rational& r) { return std::nextafter(r.get_d(), -std::numeric_limits<double>::infinity()); }
double up(const Rational& r) { return std::nextafter(r.get_d(), std::numeric_limits<double>::infinity()); }

}  // namespace

std::optional<std::pair<int, int>> find_self_intersection(const std::vector<Vec3>& points,
                                                          const std::vector<std::array<int, 3>>& tris,
                                                          const std::vector<int>& tri_face,
                                                          const std::vector<std::pair<int, int>>& mesh_edges) {
  auto at = [](auto& v, int i) -> decltype(auto) { return v[static_cast<std::size_t>(i)]; };
  std::vector<P3> P;
  P.reserve(points.size());
  for (const auto& p : points) P.emplace_back(K::FT(p.x), K::FT(p.y), K::FT(p.z));
  std::vector<Box> boxes;
  boxes.reserve(tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t) {
    double lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::numeric_limits<double>::infinity();
      hi[k] = -std::numeric_limits<double>::infinity();
    }
    for (int idx : tris[t])
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], down(at(points, idx)[k]));
        hi[k] = std::max(hi[k], up(at(points, idx)[k]));
      }
    boxes.emplace_back(lo, hi, static_cast<int>(t));
  }

  auto tri = [&](int t) {
    const auto& v = at(tris, t);
    return K::Triangle_3(at(P, v[0]), at(P, v[1]), at(P, v[2]));
  };

  auto intersect = [&](int s, int t) -> bool {
    const auto& A = at(tris, s);
    const auto& B = at(tris, t);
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
    auto pa = [&](int i) -> const P3& { return at(P, A[static_cast<std::size_t>(i)]); };
    auto pb = [&](int j) -> const P3& { return at(P, B[static_cast<std::size_t>(j)]); };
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
      // Coplanar: they overlap iff the apexes lie on the same side of uv.
      return CGAL::coplanar_orientation(u, v, a, b) == CGAL::POSITIVE;
    }
    return true;  // the same triangle twice
  };

  // Every pair of overlapping closed boxes (CGAL's box_intersection_d: a segment-tree sweep
  // in all three dimensions, O(n log³ n + k) for k reported pairs); the answer is the
  // intersecting pair of the smallest (lower face, higher face), so it does not depend on
  // the order in which the pairs are reported.
  std::optional<std::pair<int, int>> best;
  std::pair<int, int> best_faces{std::numeric_limits<int>::max(), std::numeric_limits<int>::max()};
  auto report = [&](const Box& bs, const Box& bt) {
    const int s = bs.info(), t = bt.info();
    const int fs = at(tri_face, s), ft = at(tri_face, t);
    if (fs == ft) return;
    const std::pair<int, int> faces(std::min(fs, ft), std::max(fs, ft));
    if (faces >= best_faces) return;
    if (intersect(s, t)) {
      best_faces = faces;
      best = std::make_pair(std::min(s, t), std::max(s, t));
    }
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), report);
  return best;
}

}  // namespace cstate::internal
