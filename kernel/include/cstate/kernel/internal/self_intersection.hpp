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
/// Triangles of the same input face (tri_face equal) are not compared. face_normals[f] is
/// the primitive (coprime integer) normal of input face f; mesh_edges holds the undirected
/// edges (i < j) of the input faces, sorted, and edge_faces[k] the two input faces of
/// mesh_edges[k]. Two triangles sharing two vertices that are not the edge between their
/// two faces (a triangulation diagonal of one of them) meet along a segment interior to a
/// face, which is a self-intersection. Preconditions: distinct points; the triangles form
/// an edge-manifold consistently oriented surface; each face's triangles are CCW about its
/// normal. When several pairs intersect, the one of the smallest (lower, higher) input
/// faces is returned. Exact (CGAL Epeck predicates: interval filter, exact fallback), with
/// CGAL's box_intersection_d as broad phase (all three axes): O(n log³ n + k) box work for
/// k overlapping box pairs.
std::optional<std::pair<int, int>> find_self_intersection(const std::vector<Vec3>& points,
                                                          const std::vector<std::array<int, 3>>& tris,
                                                          const std::vector<int>& tri_face,
                                                          const std::vector<Vec3>& face_normals,
                                                          const std::vector<std::pair<int, int>>& mesh_edges,
                                                          const std::vector<std::pair<int, int>>& edge_faces);

}  // namespace cstate::internal
