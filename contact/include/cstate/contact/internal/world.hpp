// cstate/contact/internal/world.hpp — a body's elements in world coordinates over a scalar
// type T (see geometry.hpp), eager (intervals, doubles) or lazy (exact), and the
// element-pair tests written once over T. Internal to contact/.
#pragma once

#include "cstate/contact/internal/geometry.hpp"
#include "cstate/kernel/error.hpp"
#include "cstate/kernel/polyhedron.hpp"
#include "cstate/kernel/pose.hpp"
#include "cstate/kernel/internal/integer_scaling.hpp"

#include <array>
#include <optional>
#include <type_traits>
#include <vector>

namespace cstate::internal {

template <class T>
struct Face_geom {
  P3<T> n;      // outward normal (positive multiple)
  T d;          // plane n · x = d
  int drop = 2; // projection axis, n[drop] != 0
  std::vector<std::vector<P2<T>>> loops;  // corner loops projected
  P3<T> interior;                         // a point strictly inside the face
  Compact_loops compact;                  // Int128: loops' 64-bit copies (geometry.hpp); else empty
  /// The copies for locate / boundary_hits, or null.
  const Compact_loops* compact_loops() const { return compact.valid ? &compact : nullptr; }
};

/// An integer as T: exact for Integer, and for double and intervals when it has at most
/// 53 bits (enclosed otherwise).
template <class T>
T from_integer(const Integer& z) {
  if constexpr (std::is_same_v<T, Integer>) {
    return z;
  } else if constexpr (std::is_same_v<T, Int128>) {
    if (mpz_sizeinbase(z.get_mpz_t(), 2) > 62) int128_overflow();
    return Int128::raw(static_cast<int128_t>(z.get_si()));
  } else {
    if (mpz_sizeinbase(z.get_mpz_t(), 2) <= 53) return T(z.get_d());
    if constexpr (std::is_same_v<T, double>) return z.get_d();
    else return T(CGAL::to_interval(Rational(z)));
  }
}
template <class T>
P3<T> from_integers(const P3<Integer>& v) { return {from_integer<T>(v.x), from_integer<T>(v.y), from_integer<T>(v.z)}; }

/// Body-frame points of interior of the faces: the centroid of each face's first triangle
/// (a point strictly inside the face).
std::vector<Vec3> face_interior_points(const Polyhedron& p);

/// A body's coordinates in scalar T (points, face-interior points, face normals).
template <class T>
struct Body_coords {
  std::vector<P3<T>> vertices, interiors, normals;
};

/// A body's coordinates as integers: X = x · L with L the lcm of every denominator of the
/// vertex and face-interior coordinates. Normals are the faces' coprime integer normals.
struct Body_integers : Body_coords<Integer> {
  Integer L = 1;
};
Body_integers body_integers(const Polyhedron& p, const std::vector<Vec3>& interiors);

/// The same coordinates converted to T (exact when at most 53 bits, enclosed otherwise).
template <class T>
Body_coords<T> convert(const Body_coords<Integer>& b) {
  Body_coords<T> out;
  for (const auto& v : b.vertices) out.vertices.push_back(from_integers<T>(v));
  for (const auto& v : b.interiors) out.interiors.push_back(from_integers<T>(v));
  for (const auto& v : b.normals) out.normals.push_back(from_integers<T>(v));
  return out;
}

/// A body placed in a query's common integer frame: world point · D = s · (Mi X + Ti) for
/// body integers X, and world normal ∝ Mn · n. D is the common denominator of the query.
template <class T>
struct Placement_t {
  std::array<std::array<T, 3>, 3> Mi, Mn;
  std::array<T, 3> Ti;
  T s;
};
using Placement = Placement_t<Integer>;

template <class T>
Placement_t<T> convert(const Placement& p) {
  Placement_t<T> out;
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 3; ++c) {
      out.Mi[r][c] = from_integer<T>(p.Mi[r][c]);
      out.Mn[r][c] = from_integer<T>(p.Mn[r][c]);
    }
    out.Ti[r] = from_integer<T>(p.Ti[r]);
  }
  out.s = from_integer<T>(p.s);
  return out;
}

/// The placements of A (moved by the pose) and B (fixed) in one common frame, and D:
/// with den = |q|², L_t the lcm of t's denominators and T = t L_t,
///   A: s = L_B, Mi = L_t M, Ti = den L_A T, Mn = M;   B: s = den L_A L_t, Mi = I, Ti = 0, Mn = I;
///   D = den L_A L_t L_B.
/// Computed directly in T (GMP integers, checked 128-bit integers — which throw on
/// overflow — or intervals), so no stage builds another stage's numbers.
template <class T>
struct Query_frame_t {
  Placement_t<T> a, b;
  T D;
};
using Query_frame = Query_frame_t<Integer>;

template <class T>
Query_frame_t<T> query_frame_in(const Body_integers& a, const Body_integers& b, const Pose& pose) {
  const Rotation_matrix& R = pose.matrix();
  const Vec3& t = pose.translation();
  const Integer Lt = lcm_of_denominators(t);
  const T lt = from_integer<T>(Lt), den = from_integer<T>(R.den);
  const T la = from_integer<T>(a.L), lb = from_integer<T>(b.L);
  Query_frame_t<T> q;
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 3; ++c) {
      q.a.Mn[r][c] = from_integer<T>(R.m[r][c]);
      q.a.Mi[r][c] = lt * q.a.Mn[r][c];
      q.b.Mn[r][c] = q.b.Mi[r][c] = T(r == c ? 1 : 0);
    }
    q.a.Ti[r] = den * la * from_integer<T>(scaled_to_integer(t[static_cast<int>(r)], Lt));
    q.b.Ti[r] = T(0);
  }
  q.a.s = lb;
  q.b.s = den * la * lt;
  q.D = q.b.s * lb;
  return q;
}

/// The exact frame (GMP integers).
inline Query_frame query_frame(const Body_integers& a, const Body_integers& b, const Pose& pose) {
  return query_frame_in<Integer>(a, b, pose);
}

template <class T>
P3<T> place_point(const Placement_t<T>& pl, const P3<T>& x) {
  auto c = [&](std::size_t r) -> T { return pl.s * (pl.Mi[r][0] * x.x + pl.Mi[r][1] * x.y + pl.Mi[r][2] * x.z + pl.Ti[r]); };
  return {c(0), c(1), c(2)};
}
template <class T>
P3<T> place_normal(const Placement_t<T>& pl, const P3<T>& n) {
  auto c = [&](std::size_t r) -> T { return pl.Mn[r][0] * n.x + pl.Mn[r][1] * n.y + pl.Mn[r][2] * n.z; };
  return {c(0), c(1), c(2)};
}

/// Proposes the projection axis from doubles: the component of largest magnitude.
int projection_axis(double nx, double ny, double nz);

/// The projection axis of normal n: the double proposal, checked exactly (sign_of: exact for
/// integers, certain-or-throw for intervals) to be a nonzero component; another nonzero
/// component otherwise. Throws Precondition_error for the zero vector.
template <class T>
int nonzero_axis(const P3<T>& n) {
  const int proposed = projection_axis(approx(n.x), approx(n.y), approx(n.z));
  if (sign_of(n[proposed]) != 0) return proposed;
  for (int k = 0; k < 3; ++k)
    if (sign_of(n[k]) != 0) return k;
  throw Internal_error("nonzero_axis: the zero normal has no projection axis");
}

/// Fills g from world vertices `w.vertex(i)`, a world normal and interior point, reusing
/// g's storage (no allocation once g has held this face before).
template <class T, class W>
void fill_face_geom(Face_geom<T>& g, const Polyhedron& p, int f, const W& w, const P3<T>& n, const P3<T>& interior) {
  const Face& F = p.faces()[static_cast<std::size_t>(f)];
  g.n = n;
  g.d = dot(n, w.vertex(F.loops[0][0]));
  g.drop = nonzero_axis(n);
  g.loops.resize(F.loops.size());
  for (std::size_t k = 0; k < F.loops.size(); ++k) {
    auto& l = g.loops[k];
    l.clear();
    for (int v : F.loops[k]) l.push_back(project(w.vertex(v), g.drop));
  }
  if constexpr (std::is_same_v<T, Int128>) g.compact.assign(g.loops);
  g.interior = interior;
}

/// A body's elements in the query frame for scalar T, all computed up front; reused
/// across queries (place_world fills it in place).
template <class T>
struct World {
  std::vector<P3<T>> v;
  std::vector<Face_geom<T>> f;
  const P3<T>& vertex(int i) const { return v[static_cast<std::size_t>(i)]; }
  const Face_geom<T>& face(int i) const { return f[static_cast<std::size_t>(i)]; }
};

/// out := the body placed by pl, in T (intervals: the caller holds
/// CGAL::Protect_FPU_rounding<true>).
template <class T>
void place_world(const Polyhedron& p, const Body_coords<T>& bi, const Placement_t<T>& pl, World<T>& out) {
  out.v.resize(bi.vertices.size());
  for (std::size_t i = 0; i < bi.vertices.size(); ++i) out.v[i] = place_point<T>(pl, bi.vertices[i]);
  out.f.resize(bi.normals.size());
  for (std::size_t i = 0; i < bi.normals.size(); ++i)
    fill_face_geom(out.f[i], p, static_cast<int>(i), out, place_normal<T>(pl, bi.normals[i]),
                   place_point<T>(pl, bi.interiors[i]));
}

/// The exact (integer) elements of a body in the query frame, computed on first use, in
/// T = Integer (GMP) or T = Int128 (checked; throws on overflow).
template <class T>
class Exact_world_t {
 public:
  Exact_world_t(const Polyhedron& p, const Body_coords<T>& bi, const Placement_t<T>& pl)
      : p_(&p), bi_(&bi), pl_(pl), v_(bi.vertices.size()), f_(bi.normals.size()) {}
  const P3<T>& vertex(int i) const {
    auto& slot = v_[static_cast<std::size_t>(i)];
    if (!slot) slot = place_point<T>(pl_, bi_->vertices[static_cast<std::size_t>(i)]);
    return *slot;
  }
  const Face_geom<T>& face(int i) const {
    auto& slot = f_[static_cast<std::size_t>(i)];
    if (!slot) {
      Face_geom<T> g;
      fill_face_geom(g, *p_, i, *this, place_normal<T>(pl_, bi_->normals[static_cast<std::size_t>(i)]),
                     place_point<T>(pl_, bi_->interiors[static_cast<std::size_t>(i)]));
      slot = std::move(g);
    }
    return *slot;
  }

 private:
  const Polyhedron* p_;
  const Body_coords<T>* bi_;
  Placement_t<T> pl_;
  mutable std::vector<std::optional<P3<T>>> v_;
  mutable std::vector<std::optional<Face_geom<T>>> f_;
};
using Exact_world = Exact_world_t<Integer>;

// ---- element-pair tests, relative interiors (open) ----------------------------------
// A-side and B-side accessors are World<T> or Exact_world; ea/eb index the polyhedra.

/// 0: no contact, 1: e-e-cross, 2: e-e-touch (open edges meet).
template <class T>
int edge_edge(const P3<T>& a1, const P3<T>& a2, const P3<T>& b1, const P3<T>& b2) {
  const P3<T> da = a2 - a1, db = b2 - b1, w = b1 - a1;
  const P3<T> n = cross(da, db);
  if (sign_of(T(dot(n, w))) != 0) return 0;  // not coplanar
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
  if (sign_of(T(dot(g.n, p) - g.d)) != 0 || gave_up<T>()) return false;
  return locate(g.loops, project(p, g.drop), g.compact_loops()) == Where::inside;
}

/// Open edge (a, b) in the open face g: the edge lies in the plane and meets the open face.
template <class T>
bool edge_face(const P3<T>& a, const P3<T>& b, const Face_geom<T>& g) {
  if (!all_zero(T(dot(g.n, a) - g.d), T(dot(g.n, b) - g.d)) || gave_up<T>()) return false;
  return open_segment_meets_open_region(g.loops, project(a, g.drop), project(b, g.drop), g.compact_loops());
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
  if (!is_zero(cross(A.n, B.n)) || sign_of(T(dot(A.n, B.n))) >= 0) return false;
  if (sign_of(T(dot(B.n, A.interior) - B.d)) != 0) return false;
  if (gave_up<T>()) return false;
  const int drop = B.drop;  // A.n ∥ B.n: the same axis projects both bijectively
  // A's loops as stored when A was projected along the same axis (parallel normals usually
  // pick the same one), else projected again.
  std::vector<std::vector<P2<T>>> reprojected;
  if (A.drop != drop) reprojected = loops_projected<T>(pa, fa, wa, drop);
  const auto& la = A.drop == drop ? A.loops : reprojected;
  const auto& lb = B.loops;
  const Compact_loops* ca = A.drop == drop ? A.compact_loops() : nullptr;
  const Compact_loops* cb = B.compact_loops();
  // (2) first: two point locations, linear in the loops' sizes, settle nested, identical and
  // centrally overlapping faces before (1), a segment test per edge (quadratic when it finds
  // nothing).
  if (locate(lb, project(A.interior, drop), cb) == Where::inside) return true;
  if (locate(la, project(B.interior, drop), ca) == Where::inside) return true;
  for (const auto& loop : la)
    for (std::size_t i = 0; i < loop.size(); ++i) {
      if (open_segment_meets_open_region(lb, loop[i], loop[(i + 1) % loop.size()], cb)) return true;
      if (gave_up<T>()) return false;
    }
  for (const auto& loop : lb)
    for (std::size_t i = 0; i < loop.size(); ++i) {
      if (open_segment_meets_open_region(la, loop[i], loop[(i + 1) % loop.size()], ca)) return true;
      if (gave_up<T>()) return false;
    }
  return false;
}

}  // namespace cstate::internal
