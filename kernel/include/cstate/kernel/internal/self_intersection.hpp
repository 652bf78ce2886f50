// cstate/kernel/internal/self_intersection.hpp — exact self-intersection test of a closed
// triangle surface (used by Polyhedron validation). Internal.
#pragma once

#include "cstate/kernel/vec3.hpp"

#include <array>
#include <optional>
#include <utility>
#include <vector>

namespace cstate::internal {

/// The first pair of triangles (indices into tris) from different input faces that
/// intersect other than in their shared vertices/edge, or nullopt when there is none.
/// Triangles of the same input face (tri_face equal) are not compared. mesh_edges holds the
/// undirected edges (i < j) of the input faces, sorted: two triangles sharing two vertices
/// that are not a mesh edge (a triangulation diagonal) meet along a segment interior to a
/// face, which is a self-intersection. Preconditions:
/// distinct points; the triangles form an edge-manifold consistently oriented surface.
/// Exact (CGAL predicates on Simple_cartesian<mpq_class>), with a box broad phase.
std::optional<std::pair<int, int>> find_self_intersection(const std::vector<Vec3>& points,
                                                          const std::vector<std::array<int, 3>>& tris,
                                                          const std::vector<int>& tri_face,
                                                          const std::vector<std::pair<int, int>>& mesh_edges);

}  // namespace cstate::internal
