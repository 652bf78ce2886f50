// nef.cpp — the one translation unit of cstate that instantiates CGAL Nef_polyhedron_3.
//
// Implements
//  * convex_decomposition() (convex_decomposition.hpp): CGAL::convex_decomposition_3 on the
//    Nef polyhedron of the closed input surface; every marked bounded volume becomes one
//    Convex_piece. Guarantees: the pieces are closed convex polytopes with nonempty
//    interior, pairwise disjoint interiors, union = the body; all data exact (vertices are
//    the exact Nef vertices, face planes and edge directions derived exactly from them).
//    A convex body (every edge convex) is returned as one piece directly from its
//    Polyhedron elements, without Nef.
//  * Nef_body / nef_relation() (internal/nef_oracle.hpp): an exact oracle that shares no code with
//    the separating-axis test. separated iff the closed intersection A(C) ∩ B is empty;
//    penetrating iff interior(A(C)) ∩ interior(B) is nonempty; touching otherwise.
//    A(C) is built from the input points of A mapped exactly by Pose::apply (no Nef
//    transform, see TOOLCHAIN.md pitfalls).
// Kernel: Epeck; with CGAL_USE_GMPXX=1 its exact type is mpq_class, read with CGAL::exact.
#include "cstate/kernel/convex_decomposition.hpp"
#include "cstate/kernel/error.hpp"
#include "cstate/kernel/internal/nef_oracle.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_decomposition_3.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace cstate {

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point_3 = Kernel::Point_3;
using Nef = CGAL::Nef_polyhedron_3<Kernel>;
using Mesh = CGAL::Surface_mesh<Point_3>;
using Poly = CGAL::Polyhedron_3<Kernel>;

static_assert(std::is_same_v<std::decay_t<decltype(CGAL::exact(std::declval<Kernel::FT>()))>, mpq_class>,
              "Epeck's exact type must be mpq_class (CGAL_USE_GMPXX=1 through CGAL::CGAL)");

Kernel::FT to_ft(const Rational& r) { return Kernel::FT(r); }
Point_3 to_point(const Vec3& v) { return Point_3(to_ft(v.x), to_ft(v.y), to_ft(v.z)); }
Vec3 to_vec(const Point_3& p) {
  return Vec3(Rational(CGAL::exact(p.x())), Rational(CGAL::exact(p.y())), Rational(CGAL::exact(p.z())));
}

// Closed triangle surface -> Nef polyhedron (the closed solid it bounds).
Nef nef_from_triangles(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& tris,
                       const std::string& name) {
  Mesh m;
  std::vector<Mesh::Vertex_index> vi;
  vi.reserve(points.size());
  for (const Vec3& p : points) vi.push_back(m.add_vertex(to_point(p)));
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const auto& tr = tris[t];
    for (int k = 0; k < 3; ++k) {
      if (tr[static_cast<std::size_t>(k)] < 0 || static_cast<std::size_t>(tr[static_cast<std::size_t>(k)]) >= points.size())
        throw Internal_error("model '" + name + "': triangle " + std::to_string(t) + " has a bad vertex index");
    }
    auto f = m.add_face(vi[static_cast<std::size_t>(tr[0])], vi[static_cast<std::size_t>(tr[1])],
                        vi[static_cast<std::size_t>(tr[2])]);
    if (f == Mesh::null_face())
      throw Internal_error("model '" + name + "': triangle " + std::to_string(t) +
                               " cannot be added to a manifold surface (not a validated polyhedron?)");
  }
  Nef n(m);
  if (n.is_empty()) throw Internal_error("model '" + name + "': Nef polyhedron of the surface is empty");
  return n;
}

struct Vec3_less {
  bool operator()(const Vec3& a, const Vec3& b) const { return a < b; }
};

// Builds a piece from its vertices, its (possibly non-triangular) boundary polygons and its
// edges. Face orientation is fixed with the vertex centroid, which lies in the interior of a
// convex polytope with nonempty interior, so the input orientation does not matter.
Convex_piece make_piece(std::vector<Vec3> verts, const std::vector<std::vector<Vec3>>& polygons,
                        const std::vector<std::pair<Vec3, Vec3>>& edges) {
  Convex_piece piece;
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  if (verts.size() < 4) throw Internal_error("convex piece with fewer than 4 vertices");
  Vec3 c;
  for (const Vec3& v : verts) c += v;
  c = c / Rational(static_cast<long>(verts.size()));

  std::set<Vec3, Vec3_less> normals_seen;
  for (const auto& poly : polygons) {
    // Newell normal: exact for a planar polygon (2 * area * unit normal).
    Vec3 n;
    for (std::size_t i = 0; i < poly.size(); ++i) n += cross(poly[i], poly[(i + 1) % poly.size()]);
    if (n.is_zero()) throw Internal_error("convex piece has a face of zero area");
    n = primitive_direction(n);
    Rational off = dot(n, poly[0]);
    int side = sgn(dot(n, c) - off);
    if (side == 0) throw Internal_error("convex piece is flat (centroid on a face plane)");
    if (side > 0) {
      n = -n;
      off = -off;
    }
    if (normals_seen.insert(n).second) {
      piece.face_normals.push_back(n);
      piece.face_offsets.push_back(off);
    }
  }
  std::set<Vec3, Vec3_less> dirs_seen;
  for (const auto& e : edges) {
    Vec3 d = e.second - e.first;
    if (d.is_zero()) continue;
    Vec3 s = line_direction(d);
    if (dirs_seen.insert(s).second) piece.edge_directions.push_back(s);
  }
  // Postcondition: every vertex satisfies every face inequality (exact check, cheap).
  for (const Vec3& v : verts)
    for (std::size_t k = 0; k < piece.face_normals.size(); ++k)
      if (dot(piece.face_normals[k], v) > piece.face_offsets[k])
        throw Internal_error("convex decomposition produced a non-convex piece");
  piece.vertices = std::move(verts);
  return piece;
}

Convex_piece piece_from_convex_polyhedron(const Polyhedron& p) {
  Convex_piece piece;
  for (const Vertex& v : p.vertices()) piece.vertices.push_back(v.point);
  std::sort(piece.vertices.begin(), piece.vertices.end());
  for (const Face& f : p.faces()) {
    piece.face_normals.push_back(f.normal);
    piece.face_offsets.push_back(f.offset);
  }
  std::set<Vec3, Vec3_less> dirs_seen;
  for (std::size_t e = 0; e < p.edges().size(); ++e) {
    Vec3 s = line_direction(p.edge_direction(static_cast<int>(e)));
    if (dirs_seen.insert(s).second) piece.edge_directions.push_back(s);
  }
  return piece;
}


// "CGAL <kind> in <file>:<line>: <expression>", each part cut to ~60 characters.
std::string describe(const CGAL::Failure_exception& e) {
  auto cut = [](std::string s) {
    for (char& c : s)
      if (c == '\n' || c == '\r') c = ' ';
    return s.size() > 60 ? s.substr(0, 57) + "..." : s;
  };
  std::string file = e.filename();
  if (auto k = file.find_last_of('/'); k != std::string::npos) file = file.substr(k + 1);
  std::string out = "CGAL check failed in " + cut(file) + ":" + std::to_string(e.line_number());
  if (!e.expression().empty()) out += ": " + cut(e.expression());
  if (!e.message().empty()) out += " (" + cut(e.message()) + ")";
  return out;
}

}  // namespace

std::vector<Convex_piece> convex_decomposition(const Polyhedron& p) {
  if (p.is_convex()) return {piece_from_convex_polyhedron(p)};

  std::vector<Convex_piece> pieces;
  try {
    Nef n = nef_from_triangles(p.input_points(), p.triangles(), p.name());
    CGAL::convex_decomposition_3(n);
    // The first volume is the outer (unbounded) one.
    auto vol = n.volumes_begin();
    if (vol != n.volumes_end()) ++vol;
    for (; vol != n.volumes_end(); ++vol) {
      if (!vol->mark()) continue;
      Poly poly;
      n.convert_inner_shell_to_polyhedron(vol->shells_begin(), poly);
      std::vector<Vec3> verts;
      for (auto v = poly.vertices_begin(); v != poly.vertices_end(); ++v) verts.push_back(to_vec(v->point()));
      std::vector<std::vector<Vec3>> polygons;
      for (auto f = poly.facets_begin(); f != poly.facets_end(); ++f) {
        std::vector<Vec3> loop;
        auto h = f->facet_begin();
        do {
          loop.push_back(to_vec(h->vertex()->point()));
        } while (++h != f->facet_begin());
        polygons.push_back(std::move(loop));
      }
      std::vector<std::pair<Vec3, Vec3>> edges;
      for (auto e = poly.edges_begin(); e != poly.edges_end(); ++e)
        edges.emplace_back(to_vec(e->opposite()->vertex()->point()), to_vec(e->vertex()->point()));
      pieces.push_back(make_piece(std::move(verts), polygons, edges));
    }
  } catch (const CGAL::Failure_exception& e) {
    // CGAL's failed checks throw (CGAL_error_behaviour THROW_EXCEPTION, the default).
    throw Decomposition_error("model '" + p.name() + "': exact convex decomposition (CGAL convex_decomposition_3) " +
                              "failed on this mesh: " + describe(e));
  }
  if (pieces.empty()) throw Internal_error("model '" + p.name() + "': convex decomposition has no pieces");
  return pieces;
}

// ---------------------------------------------------------------------------------------
// Oracle

struct Nef_body::Impl {
  Nef nef;
  Nef interior;
};

Nef_body::Nef_body(const Polyhedron& p) : impl_(std::make_unique<Impl>()) {
  impl_->nef = nef_from_triangles(p.input_points(), p.triangles(), p.name());
  impl_->interior = impl_->nef.interior();
}
Nef_body::~Nef_body() = default;
Nef_body::Nef_body(Nef_body&&) noexcept = default;
Nef_body& Nef_body::operator=(Nef_body&&) noexcept = default;

Relation nef_relation(const Polyhedron& a, const Nef_body& b, const Pose& pose_of_a) {
  std::vector<Vec3> moved;
  moved.reserve(a.input_points().size());
  for (const Vec3& x : a.input_points()) moved.push_back(pose_of_a.apply(x));
  Nef na = nef_from_triangles(moved, a.triangles(), a.name());
  Nef closed = na * b.impl().nef;
  if (closed.is_empty()) return Relation::separated;
  Nef open = na.interior() * b.impl().interior;
  if (!open.is_empty()) return Relation::penetrating;
  return Relation::touching;
}

}  // namespace cstate
