// cstate/kernel/convex_decomposition.hpp — convex pieces of a polyhedron, exact.
//
// Computed once per body in its own frame with CGAL Nef_polyhedron_3 and
// convex_decomposition_3 (kernel/src/nef.cpp, the only translation unit instantiating Nef).
// The union of the pieces is the body; pieces have pairwise disjoint interiors.
#pragma once

#include "cstate/kernel/polyhedron.hpp"
#include "cstate/kernel/vec3.hpp"

#include <stdexcept>
#include <vector>

namespace cstate {

/// The exact convex decomposition failed on a valid polyhedron: CGAL's
/// convex_decomposition_3 stopped on one of its own checks (known for some meshes, e.g.
/// "wrong handle" in SM_walls.h on CGAL's fandisk.off). Not the user's bad file and not a
/// crash: the message names the model and the CGAL check. The body can still be loaded and
/// inspected; non-penetration queries on it are not available.
class Decomposition_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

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

/// The convex pieces of a validated polyhedron. Complexity: CGAL convex_decomposition_3
/// (the Nef construction dominates: seconds for ~1,000 faces, see kernel/README.md).
/// Throws Decomposition_error when CGAL fails on the mesh.
std::vector<Convex_piece> convex_decomposition(const Polyhedron& p);

}  // namespace cstate
