// cstate/kernel/internal/surface_relation.hpp — the piece-free exact relation of two closed
// polyhedra from their boundary triangles (no convex decomposition), and the internal option
// that chooses between it and the convex pieces. Internal (kernel, tests, benchmarks).
//
// relation() (non_penetration.hpp) uses it automatically for non-convex bodies beyond
// kSurfaceMinFaces faces or kSurfaceMinConcaveEdges concave edges, and for any body whose
// convex decomposition fails; the derivation is proofs/relation-surface.md.
#pragma once

#include "cstate/kernel/non_penetration.hpp"
#include "cstate/kernel/polyhedron.hpp"
#include "cstate/kernel/pose.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>

namespace cstate::internal {

/// How relation() decides a body.
enum class Relation_method {
  automatic,      ///< convex: one piece; small non-convex: Nef pieces; large or failing: surface
  convex_pieces,  ///< always the convex pieces (Decomposition_error reaches the caller)
  surface,        ///< always the boundary-triangle method
};

/// Bodies beyond either bound use the surface method under `automatic` (kernel/README.md,
/// "Non-penetration", for the measurements behind them).
constexpr std::size_t kSurfaceMinFaces = 1500;
constexpr std::size_t kSurfaceMinConcaveEdges = 600;

/// How a Body chooses (the public constructor: the defaults).
struct Body_options {
  Relation_method method = Relation_method::automatic;
  /// Under `automatic`, a non-convex body with at least this many faces or concave edges
  /// uses the surface method without trying the decomposition.
  std::size_t surface_min_faces = kSurfaceMinFaces;
  std::size_t surface_min_concave_edges = kSurfaceMinConcaveEdges;
};

/// A Body that relation() decides as `options` say.
Body make_body(const Polyhedron& p, const Body_options& options);
inline Body make_body(const Polyhedron& p, Relation_method method) {
  Body_options o;
  o.method = method;
  return make_body(p, o);
}

/// The method relation() uses for this body, `automatic` resolved. For a small non-convex
/// automatic body this runs the convex decomposition (to learn whether it succeeds).
Relation_method resolved_method(const Body& b);

/// The triangle-level data of one body in its own frame: integer-scaled input points, a
/// Box_tree over the triangles, the element of every triangle primitive, vertex fans.
struct Surface;
std::shared_ptr<const Surface> make_surface(const Polyhedron& p);

/// The exact relation of A at pose_of_a and B, from their surfaces (`sa` made from `a`, `sb`
/// from `b`). Counts into stats: queries, surface_queries, triangle_pairs_tested.
Relation surface_relation(const Polyhedron& a, const Surface& sa, const Polyhedron& b, const Surface& sb,
                          const Pose& pose_of_a, Relation_stats* stats);

/// How often each case of the surface method ran, over the whole process (relaxed atomic
/// counters; for tests that must show every branch exercised, and for benchmarks).
struct Surface_case_counts {
  std::uint64_t proper_crossings = 0;      ///< penetration by an open edge through an open triangle
  std::uint64_t face_face = 0;             ///< cone tests by kind of pair
  std::uint64_t face_edge = 0;
  std::uint64_t edge_edge = 0;
  std::uint64_t face_vertex_ray_below = 0;     ///< (i) a fan ray strictly inside the half-space
  std::uint64_t face_vertex_flat_triangle = 0; ///< (ii) a fan triangle in the plane
  std::uint64_t face_vertex_flat_ray = 0;      ///< (iii) an isolated fan ray in the plane
  std::uint64_t face_vertex_projection = 0;    ///< (iv) all rays above: projected orientation
  std::uint64_t containment_tests = 0;     ///< ray parity (boundaries disjoint)
};
Surface_case_counts surface_case_counts();

}  // namespace cstate::internal
