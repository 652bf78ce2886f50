// cstate/kernel/polyhedron.hpp — validated closed polyhedra with exact rational coordinates
// and the element structure (vertices, edges, maximal planar faces) that contacts refer to.
//
// Conventions (DESIGN.md §4, kernel/README.md):
//  * The surface is closed, 2-manifold, consistently oriented with outward normals, free of
//    self-intersections, made of one connected shell; input faces are planar, nonzero area.
//  * Faces are *maximal planar polygons*: edge-adjacent coplanar input faces with the same
//    orientation are merged. A face may be non-convex and may have holes. Its loops[0] is
//    the outer boundary, counter-clockwise seen from outside (i.e. about the outward normal),
//    loops[1..] are holes, clockwise seen from outside.
//  * Vertices are the input vertices that remain corners: a vertex interior to a merged face
//    or in the middle of a straight edge (exactly two collinear incident edges) is not an
//    element. Edges are maximal straight segments between two different faces.
//  * Ids (all 0-based, stable for a given file): v<i> in the order of the input vertex
//    index; f<i> in the order of the smallest input face index of the group; e<i> sorted by
//    (lower vertex id, higher vertex id).
//  * Face plane: normal · x = offset, with normal the outward normal scaled to coprime
//    integers. Edge e = (v0, v1) with v0 < v1; face_left traverses v0 → v1 on its boundary,
//    face_right traverses v1 → v0. convex iff (n_left × n_right) · (p1 − p0) > 0.
//  * Vertex kind: convex (every incident edge convex), concave (every incident edge
//    concave), saddle (both kinds present).
#pragma once

#include "cstate/kernel/vec3.hpp"

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cstate {

enum class Element_kind { vertex, edge, face };

/// A reference to one element of one polyhedron: "v3", "e12", "f0".
struct Element_ref {
  Element_kind kind = Element_kind::vertex;
  int index = 0;

  friend bool operator==(const Element_ref&, const Element_ref&) = default;
  friend auto operator<=>(const Element_ref&, const Element_ref&) = default;
};

/// "v3" / "e12" / "f0".
std::string to_string(const Element_ref& r);
/// Parses "v3" / "e12" / "f0" (syntax only). Throws Input_error naming the token.
Element_ref parse_element_ref(std::string_view token);

enum class Vertex_kind { convex, concave, saddle };
const char* to_string(Vertex_kind k);

struct Vertex {
  Vec3 point;
  int input_index = -1;        ///< index of this vertex in the input file
  std::vector<int> edges;      ///< incident edge ids, sorted
  std::vector<int> faces;      ///< incident face ids, sorted
  Vertex_kind kind = Vertex_kind::convex;
};

struct Edge {
  std::array<int, 2> vertices{};  ///< v0 < v1
  int face_left = -1;             ///< traverses v0 -> v1
  int face_right = -1;            ///< traverses v1 -> v0
  bool convex = true;
  /// Input vertices along the edge from v0 to v1, both ends included (more than two when
  /// collinear input edges were merged).
  std::vector<int> input_chain;
};

struct Face {
  Vec3 normal;      ///< outward, coprime integer components
  Rational offset;  ///< the plane is normal · x = offset
  /// loops[0] outer boundary CCW about normal, loops[1..] holes (CW). Entries are vertex ids.
  std::vector<std::vector<int>> loops;
  /// The same loops as input vertex indices, with every input vertex on the boundary
  /// (including those in the middle of merged edges).
  std::vector<std::vector<int>> input_loops;
  std::vector<int> edges;        ///< bounding edge ids, sorted
  std::vector<int> vertices;     ///< bounding vertex ids, sorted
  std::vector<int> input_faces;  ///< the input faces merged into this face, sorted
};

/// A validated polyhedron. Immutable after construction; cheap to share by const&.
class Polyhedron {
 public:
  /// Builds and validates from an indexed polygon mesh (each face a loop of point indices,
  /// counter-clockwise seen from outside). Throws Input_error naming the element and the
  /// defect (see kernel/README.md for the list of checks and messages).
  /// `name` is used in messages (typically the file name).
  Polyhedron(std::vector<Vec3> points, std::vector<std::vector<int>> faces, std::string name = "model");

  const std::string& name() const { return name_; }

  const std::vector<Vertex>& vertices() const { return vertices_; }
  const std::vector<Edge>& edges() const { return edges_; }
  const std::vector<Face>& faces() const { return faces_; }
  const Vertex& vertex(int i) const { return vertices_.at(static_cast<std::size_t>(i)); }
  const Edge& edge(int i) const { return edges_.at(static_cast<std::size_t>(i)); }
  const Face& face(int i) const { return faces_.at(static_cast<std::size_t>(i)); }

  /// Coordinates of an edge's endpoints.
  const Vec3& edge_source(int e) const { return vertex(edge(e).vertices[0]).point; }
  const Vec3& edge_target(int e) const { return vertex(edge(e).vertices[1]).point; }
  /// p1 − p0 of an edge.
  Vec3 edge_direction(int e) const { return edge_target(e) - edge_source(e); }

  /// true iff r names an existing element.
  bool has(const Element_ref& r) const;
  /// Throws Input_error ("model 'X' has no element e99 (it has 12 edges)") unless has(r).
  void check(const Element_ref& r) const;

  /// The input points and the input faces triangulated (every input face split into
  /// triangles of input point indices, CCW seen from outside). This is the closed surface
  /// handed to CGAL (Nef construction) and to the self-intersection test.
  const std::vector<Vec3>& input_points() const { return points_; }
  const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }
  /// The input face each triangle came from.
  const std::vector<int>& triangle_input_face() const { return triangle_face_; }
  /// The merged face each input face belongs to.
  const std::vector<int>& input_face_to_face() const { return input_face_to_face_; }

  std::size_t convex_edge_count() const;
  std::size_t concave_edge_count() const;

  /// true iff every edge is convex (the polyhedron is a convex body).
  bool is_convex() const { return concave_edge_count() == 0; }

  /// The boundary elements of r: a face's edges (sorted), then its vertices (sorted); an
  /// edge's two vertices; nothing for a vertex. This relation is what the LCN relation of
  /// contacts is built from (Xiao & Ji §2.2).
  std::vector<Element_ref> boundary(const Element_ref& r) const;
  /// The elements that have r in their boundary (its cofaces): a vertex's edges, then its
  /// faces; an edge's left face, then its right face; nothing for a face.
  std::vector<Element_ref> cofaces(const Element_ref& r) const;
  /// f(c) for the cofaces c of r in the order of cofaces(), without allocating; true as soon
  /// as one call returns true.
  template <class F>
  bool any_coface(const Element_ref& r, F&& f) const {
    if (r.kind == Element_kind::vertex) {
      const Vertex& v = vertex(r.index);
      for (int e : v.edges)
        if (f(Element_ref{Element_kind::edge, e})) return true;
      for (int g : v.faces)
        if (f(Element_ref{Element_kind::face, g})) return true;
    } else if (r.kind == Element_kind::edge) {
      const Edge& e = edge(r.index);
      return f(Element_ref{Element_kind::face, e.face_left}) || f(Element_ref{Element_kind::face, e.face_right});
    }
    return false;
  }
  /// The faces incident to a vertex or an edge (sorted); {r} itself for a face.
  std::vector<int> incident_faces(const Element_ref& r) const;
  /// A convex edge, a convex vertex, or any face (a face is flat, never non-convex). The
  /// non-convex elements are concave edges and concave or saddle vertices.
  bool is_convex(const Element_ref& r) const;

  /// Exact signed volume (positive for a valid outward-oriented polyhedron).
  Rational volume() const;

 private:
  std::string name_;
  std::vector<Vec3> points_;
  std::vector<std::vector<int>> input_faces_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<int> triangle_face_;
  std::vector<int> input_face_to_face_;
  std::vector<Vertex> vertices_;
  std::vector<Edge> edges_;
  std::vector<Face> faces_;
};

}  // namespace cstate
