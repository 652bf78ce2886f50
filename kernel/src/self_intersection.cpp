// Exact self-intersection test of a triangle surface.
//
// Pairs of triangles of different input faces whose (outward-rounded) boxes overlap (CGAL
// box_intersection_d, all three axes) are tested exactly (Epeck predicates):
//  * no shared vertex: CGAL::do_intersect(Triangle_3, Triangle_3);
//  * one shared vertex v, T1 = (v,a,b), T2 = (v,c,d): they meet beyond v iff segment ab
//    meets T2 or segment cd meets T1 (the intersection is a convex set containing v; its
//    far end lies on an edge opposite v of one of them, or on an incident edge whose far
//    end or exit point again lies on an opposite edge);
//  * a shared mesh edge uv of the two faces: they overlap iff the faces are coplanar with
//    opposite normals (decided on the faces' exact primitive normals, no predicate); a
//    shared segment that is a diagonal of either face is always an intersection.
#include "cstate/kernel/internal/self_intersection.hpp"

#include "cstate/kernel/internal/polygon2.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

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
                                                          const std::vector<Vec3>& face_normals,
                                                          const std::vector<std::pair<int, int>>& mesh_edges,
                                                          const std::vector<std::pair<int, int>>& edge_faces) {
  auto at = [](auto& v, int i) -> decltype(auto) { return v[static_cast<std::size_t>(i)]; };
  std::vector<P3> P;
  P.reserve(points.size());
  for (const auto& p : points) P.emplace_back(K::FT(p.x), K::FT(p.y), K::FT(p.z));
  // Outward-rounded point boxes, then triangle boxes with the axes ordered by decreasing
  // extent of the model: box_intersection_d ends each recursion with a scan along its
  // first axis, which is quickest along the axis that separates the boxes most (the length
  // of a long, thin model).
  std::vector<std::array<double, 6>> pbox(points.size());
  double mlo[3], mhi[3];
  for (int k = 0; k < 3; ++k) {
    mlo[k] = std::numeric_limits<double>::infinity();
    mhi[k] = -std::numeric_limits<double>::infinity();
  }
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      pbox[i][static_cast<std::size_t>(k)] = down(points[i][k]);
      pbox[i][static_cast<std::size_t>(k) + 3] = up(points[i][k]);
      mlo[k] = std::min(mlo[k], pbox[i][static_cast<std::size_t>(k)]);
      mhi[k] = std::max(mhi[k], pbox[i][static_cast<std::size_t>(k) + 3]);
    }
  int axis[3] = {0, 1, 2};
  auto extent = [&](int a) {  // +inf for coordinates beyond the double range (inf - inf is NaN)
    const double e = mhi[a] - mlo[a];
    return std::isnan(e) ? std::numeric_limits<double>::infinity() : e;
  };
  std::stable_sort(axis, axis + 3, [&](int a, int b) { return extent(a) > extent(b); });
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
        lo[k] = std::min(lo[k], at(pbox, idx)[static_cast<std::size_t>(axis[k])]);
        hi[k] = std::max(hi[k], at(pbox, idx)[static_cast<std::size_t>(axis[k]) + 3]);
      }
    boxes.emplace_back(lo, hi, static_cast<int>(t));
  }

  // Faces in one plane get one plane id: the normal made canonical (first nonzero
  // component positive) and the offset n·p, compared exactly. Coplanar candidate pairs
  // are decided in 2-D (the projection of polygon2.hpp, interval-filtered orientations):
  // in 3-D every orientation among coplanar points is exactly zero and no filter answers.
  const std::size_t nfaces = face_normals.size();
  std::vector<Vec3> canonical(nfaces);
  std::vector<Rational> offset(nfaces);
  {
    std::vector<int> some_point(nfaces, -1);
    for (std::size_t t = 0; t < tris.size(); ++t)
      if (at(some_point, at(tri_face, static_cast<int>(t))) < 0) some_point[static_cast<std::size_t>(at(tri_face, static_cast<int>(t)))] = tris[t][0];
    for (std::size_t f = 0; f < nfaces; ++f) {
      const Vec3& n = face_normals[f];
      const int first = sgn(n.x) != 0 ? sgn(n.x) : (sgn(n.y) != 0 ? sgn(n.y) : sgn(n.z));
      canonical[f] = first > 0 ? n : -n;
      if (some_point[f] >= 0) offset[f] = dot(canonical[f], at(points, some_point[f]));
    }
  }
  std::vector<int> plane_id(nfaces, -1);
  {
    std::vector<int> order(nfaces);
    std::iota(order.begin(), order.end(), 0);
    auto key_less = [&](int a, int b) {
      if (at(canonical, a) != at(canonical, b)) return at(canonical, a) < at(canonical, b);
      return at(offset, a) < at(offset, b);
    };
    std::sort(order.begin(), order.end(), key_less);
    int id = -1;
    for (std::size_t k = 0; k < nfaces; ++k) {
      if (k == 0 || key_less(order[k - 1], order[k])) ++id;
      plane_id[static_cast<std::size_t>(order[k])] = id;
    }
  }
  // Closed triangle (either orientation) contains p.
  auto in_triangle = [](const Point2& a, const Point2& b, const Point2& c, const Point2& p) {
    const int s1 = orient2(a, b, p), s2 = orient2(b, c, p), s3 = orient2(c, a, p);
    return !((s1 > 0 || s2 > 0 || s3 > 0) && (s1 < 0 || s2 < 0 || s3 < 0));
  };
  auto segment_meets_triangle = [&](const Point2& p, const Point2& q, const std::array<Point2, 3>& T) {
    if (in_triangle(T[0], T[1], T[2], p) || in_triangle(T[0], T[1], T[2], q)) return true;
    for (int k = 0; k < 3; ++k)
      if (segments_intersect(p, q, T[static_cast<std::size_t>(k)], T[static_cast<std::size_t>((k + 1) % 3)])) return true;
    return false;
  };
  auto coplanar_intersect = [&](int s, int t, int shared, const int* ia, const int* ib) {
    const Projection proj(at(face_normals, at(tri_face, s)));
    std::array<Point2, 3> A, B;
    for (std::size_t k = 0; k < 3; ++k) {
      A[k] = proj(at(points, at(tris, s)[k]));
      B[k] = proj(at(points, at(tris, t)[k]));
    }
    if (shared == 1) {
      const std::size_t a = static_cast<std::size_t>(ia[0]), b = static_cast<std::size_t>(ib[0]);
      return segment_meets_triangle(A[(a + 1) % 3], A[(a + 2) % 3], B) ||
             segment_meets_triangle(B[(b + 1) % 3], B[(b + 2) % 3], A);
    }
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j)
        if (segments_intersect(A[i], A[(i + 1) % 3], B[j], B[(j + 1) % 3])) return true;
    return in_triangle(B[0], B[1], B[2], A[0]) || in_triangle(A[0], A[1], A[2], B[0]);
  };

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
    const bool coplanar = at(plane_id, at(tri_face, s)) == at(plane_id, at(tri_face, t));
    if (coplanar && shared <= 1) return coplanar_intersect(s, t, shared, ia, ib);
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
      auto it = std::lower_bound(mesh_edges.begin(), mesh_edges.end(), key);
      // A shared diagonal: the segment lies inside one face and on the other triangle.
      if (it == mesh_edges.end() || *it != key) return true;
      // uv is a mesh edge; unless it is the edge between these two faces, it is a diagonal
      // of one of them and lies inside that face.
      const auto& [left, right] = edge_faces[static_cast<std::size_t>(it - mesh_edges.begin())];
      const int fs = at(tri_face, s), ft = at(tri_face, t);
      if (!((fs == left && ft == right) || (fs == right && ft == left))) return true;
      // The two faces of edge uv, consistently oriented: they traverse uv in opposite
      // directions, so they overlap beyond uv iff they are coplanar with opposite normals
      // (folded flat onto each other). Equal primitive normals: coplanar, apexes on
      // opposite sides of uv; otherwise not coplanar.
      return at(face_normals, fs) == -at(face_normals, ft);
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
