// cstate/kernel/convex_decomposition.hpp — convex pieces of a polyhedron, exact.
//
// Computed once per body in its own frame with CGAL Nef_polyhedron_3 and
// convex_decomposition_3 (the only place, with nef_oracle, where Nef is instantiated).
// The union of the pieces is the body; pieces have pairwise disjoint interiors.
#pragma once

#include "cstate/kernel/polyhedron.hpp"
#include "cstate/kernel/vec3.hpp"

#include <vector>

namespace cstate {

/// One closed convex piece with nonempty interior, exact.
struct Convex_piece {
  std::vector<Vec3> vertices;
  /// Outward face planes normal · x <= offset (normals coprime integers, one per distinct
  /// plane).
  std::vector<Vec3> face_normals;
  std::vector<Rational> face_offsets;
  /// Edge directions, one per parallel class, coprime integers, first nonzero positive.
  std::vector<Vec3> edge_directions;
};

/// The convex pieces of a validated polyhedron. Complexity: CGAL convex_decomposition_3.
std::vector<Convex_piece> convex_decomposition(const Polyhedron& p);

}  // namespace cstate
