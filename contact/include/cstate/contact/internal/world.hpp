// cstate/contact/internal/world.hpp — a body's elements in world coordinates over a scalar
// type T (see geometry.hpp), eager (intervals, doubles) or lazy (exact), and the
// element-pair tests written once over T. Internal to contact/.
#pragma once

#include "cstate/contact/internal/geometry.hpp"
#include "cstate/kernel/polyhedron.hpp"
#include "cstate/kernel/pose.hpp"

#include <optional>
#include <vector>

namespace cstate::internal {

template <class T>
struct Face_geom {
  P3<T> n;      // outward normal (positive multiple)
  T d;          // plane n · x = d
  int drop = 2; // projection axis, n[drop] != 0
  std::vector<std::vector<P2<T>>> loops;  // corner loops projected
  P3<T> interior;                         // a point strictly inside the face
};

template <class T>
T from_rational(const Rational& r);
template <>
inline Rational from_rational<Rational>(const Rational& r) { return r; }
template <>
inline double from_rational<double>(const Rational& r) { return r.get_d(); }
template <>
inline Interval from_rational<Interval>(const Rational& r) { return Interval(CGAL::to_interval(r)); }

template <class T>
P3<T> from_vec(const Vec3& v) { return {from_rational<T>(v.x), from_rational<T>(v.y), from_rational<T>(v.z)}; }

/// Body-frame interior points of the faces: the centroid of each face's first triangle
/// (a point strictly inside the face).
std::vector<Vec3> face_interior_points(const Polyhedron& p);

/// Chooses the projection axis from a double proposal: the component of largest magnitude
/// of an (exactly nonzero) integer-scaled normal is nonzero exactly.
int projection_axis(double nx, double ny, double nz);

/// Face geometry from world vertices `w.vertex(i)`, a world normal and interior point.
template <class T, class W>
Face_geom<T> make_face_geom(const Polyhedron& p, int f, const W& w, const P3<T>& n, const P3<T>& interior) {
  const Face& F = p.faces()[static_cast<std::size_t>(f)];
  Face_geom<T> g;
  g.n = n;
  g.d = dot(n, w.vertex(F.loops[0][0]));
  g.drop = projection_axis(CGAL::to_double(n.x), CGAL::to_double(n.y), CGAL::to_double(n.z));
  for (const auto& loop : F.loops) {
    std::vector<P2<T>> l;
    for (int v : loop) l.push_back(project(w.vertex(v), g.drop));
    g.loops.push_back(std::move(l));
  }
  g.interior = interior;
  return g;
}

/// World geometry of a body for scalar T, all elements computed up front.
template <class T>
class World {
 public:
  World() = default;
  World(const Polyhedron& p, std::vector<P3<T>> world_vertices, const std::vector<P3<T>>& world_normals,
        const std::vector<P3<T>>& world_interiors)
      : v_(std::move(world_vertices)) {
    const std::size_t nf = p.faces().size();
    f_.reserve(nf);
    for (std::size_t i = 0; i < nf; ++i)
      f_.push_back(make_face_geom<T>(p, static_cast<int>(i), *this, world_normals[i], world_interiors[i]));
  }
  const P3<T>& vertex(int i) const { return v_[static_cast<std::size_t>(i)]; }
  const Face_geom<T>& face(int i) const { return f_[static_cast<std::size_t>(i)]; }

 private:
  std::vector<P3<T>> v_;
  std::vector<Face_geom<T>> f_;
};

/// Exact world geometry of A at a pose, computed lazily per element and cached.
class Exact_world {
 public:
  Exact_world(const Polyhedron& p, const std::vector<Vec3>& interiors, const Pose& pose)
      : p_(&p), interiors_(&interiors), pose_(&pose), v_(p.vertices().size()), f_(p.faces().size()) {}
  const P3<Rational>& vertex(int i) const;
  const Face_geom<Rational>& face(int i) const;

 private:
  const Polyhedron* p_;
  const std::vector<Vec3>* interiors_;
  const Pose* pose_;
  mutable std::vector<std::optional<P3<Rational>>> v_;
  mutable std::vector<std::optional<Face_geom<Rational>>> f_;
};

/// Interval (T = Interval) or double world geometry of A at a pose, eager. For intervals
/// the caller must hold CGAL::Protect_FPU_rounding<true>.
template <class T>
World<T> moved_world(const Polyhedron& p, const std::vector<Vec3>& interiors, const Pose& pose);

/// The identity placement (for B).
template <class T>
World<T> fixed_world(const Polyhedron& p, const std::vector<Vec3>& interiors);

// ---- element-pair tests, relative interiors (open) ----------------------------------
// A-side and B-side accessors are World<T> or Exact_world; ea/eb index the polyhedra.

/// 0: no contact, 1: e-e-cross, 2: e-e-touch (open edges meet).
template <class T>
int edge_edge(const P3<T>& a1, const P3<T>& a2, const P3<T>& b1, const P3<T>& b2) {
  const P3<T> da = a2 - a1, db = b2 - b1, w = b1 - a1;
  const P3<T> n = cross(da, db);
  if (sign_of(dot(n, w)) != 0) return 0;  // not coplanar
  if (is_zero(n)) {
    if (!is_zero(cross(w, da))) return 0;  // parallel lines apart
    const T L = dot(da, da), t1 = dot(w, da), t2 = dot(b2 - a1, da);
    const T lo = less(t1, t2) ? t1 : t2, hi = less(t1, t2) ? t2 : t1;
    const T from = sign_of(lo) > 0 ? lo : T(0), to = less(hi, L) ? hi : L;
    return less(from, to) ? 2 : 0;
  }
  const T nn = dot(n, n), s = dot(cross(w, db), n), r = dot(cross(w, da), n);
  return (sign_of(s) > 0 && less(s, nn) && sign_of(r) > 0 && less(r, nn)) ? 1 : 0;
}

/// Open vertex p in open edge (a, b).
template <class T>
bool vertex_edge(const P3<T>& p, const P3<T>& a, const P3<T>& b) {
  const P3<T> d = b - a, w = p - a;
  if (!is_zero(cross(w, d))) return false;
  const T s = dot(w, d);
  return sign_of(s) > 0 && less(s, dot(d, d));
}

/// Vertex p in the open face g.
template <class T>
bool vertex_face(const P3<T>& p, const Face_geom<T>& g) {
  if (sign_of(dot(g.n, p) - g.d) != 0) return false;
  return locate(g.loops, project(p, g.drop)) == Where::inside;
}

/// Open edge (a, b) in the open face g: the edge lies in the plane and meets the open face.
template <class T>
bool edge_face(const P3<T>& a, const P3<T>& b, const Face_geom<T>& g) {
  if (sign_of(dot(g.n, a) - g.d) != 0 || sign_of(dot(g.n, b) - g.d) != 0) return false;
  return open_segment_meets_open_region(g.loops, project(a, g.drop), project(b, g.drop));
}

/// Face loops of a polyhedron face as projected world points (for a foreign projection).
template <class T, class W>
std::vector<std::vector<P2<T>>> loops_projected(const Polyhedron& p, int f, const W& w, int drop) {
  std::vector<std::vector<P2<T>>> out;
  for (const auto& loop : p.faces()[static_cast<std::size_t>(f)].loops) {
    std::vector<P2<T>> l;
    for (int v : loop) l.push_back(project(w.vertex(v), drop));
    out.push_back(std::move(l));
  }
  return out;
}

/// Open faces fa (of A) and fb (of B) overlap in positive area: coplanar with opposite
/// normals, and (1) an open sub-segment of an edge of one lies inside the other, or (2) an
/// interior point of one lies inside the other (covers identical and nested faces).
template <class T, class WA, class WB>
bool face_face(const Polyhedron& pa, int fa, const WA& wa, int fb, const WB& wb) {
  const Face_geom<T>& A = wa.face(fa);
  const Face_geom<T>& B = wb.face(fb);
  if (!is_zero(cross(A.n, B.n)) || sign_of(dot(A.n, B.n)) >= 0) return false;
  if (sign_of(dot(B.n, A.interior) - B.d) != 0) return false;
  const int drop = B.drop;  // A.n ∥ B.n: the same axis projects both bijectively
  const auto la = loops_projected<T>(pa, fa, wa, drop);
  const auto& lb = B.loops;
  for (const auto& loop : la)
    for (std::size_t i = 0; i < loop.size(); ++i)
      if (open_segment_meets_open_region(lb, loop[i], loop[(i + 1) % loop.size()])) return true;
  for (const auto& loop : lb)
    for (std::size_t i = 0; i < loop.size(); ++i)
      if (open_segment_meets_open_region(la, loop[i], loop[(i + 1) % loop.size()])) return true;
  if (locate(lb, project(A.interior, drop)) == Where::inside) return true;
  return locate(la, project(B.interior, drop)) == Where::inside;
}

}  // namespace cstate::internal
