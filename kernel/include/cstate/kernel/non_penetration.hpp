// cstate/kernel/non_penetration.hpp — exact non-penetration of two polyhedra (DESIGN.md §5).
//
// relation(A, B, pose) decides, exactly, whether A placed by `pose` and B (at its file
// coordinates) are
//   separated   — the closed bodies are disjoint,
//   touching    — they intersect but their interiors are disjoint,
//   penetrating — their interiors intersect.
// Guarantee: every answer is exact (no tolerance). Two methods, chosen per body pair
// automatically (kernel/README.md, "Non-penetration"):
//  * convex pieces (convex bodies, and small non-convex ones): the pieces of each body
//    (computed once, in the body's frame, on first need), a box broad phase over pieces, then
//    per piece pair a separating-axis test over face normals and edge × edge directions with
//    non-strict inequalities, evaluated in certified doubles first, then exactly in checked
//    128-bit integers, then in intervals and GMP integers only for what is still open;
//  * the surface method (large non-convex bodies, or a body whose decomposition fails): exact
//    triangle-level tests behind box trees over the boundary triangles, local cone tests at
//    contacts, ray parity when the boundaries do not meet (proofs/relation-surface.md).
#pragma once

#include "cstate/kernel/convex_decomposition.hpp"
#include "cstate/kernel/polyhedron.hpp"
#include "cstate/kernel/pose.hpp"

#include <cstdint>
#include <memory>

namespace cstate {

enum class Relation { separated, touching, penetrating };
const char* to_string(Relation r);

/// A polyhedron prepared for non-penetration queries. Construction only copies the polyhedron
/// (cheap). What relation() needs is computed once, on the first query (thread-safe:
/// concurrent first queries compute it once): the convex pieces for a convex body or a small
/// non-convex one, the boundary-triangle data for a large non-convex one or when the
/// decomposition fails (then relation() does not throw). pieces(), piece_count() and
/// prepare_pieces() compute the convex decomposition on request, whatever relation() uses;
/// if it fails (for instance CGAL's convex_decomposition_3 on some meshes), that call and
/// every later one throws the same Decomposition_error (convex_decomposition.hpp).
class Body {
 public:
  explicit Body(const Polyhedron& p);
  ~Body();
  Body(Body&&) noexcept;
  Body& operator=(Body&&) noexcept;
  Body(const Body&) = delete;
  Body& operator=(const Body&) = delete;

  const Polyhedron& polyhedron() const;
  /// Computes the pieces if not done yet.
  std::size_t piece_count() const;
  const std::vector<Convex_piece>& pieces() const;
  void prepare_pieces() const;
  /// Whether the pieces have been computed (successfully); never computes them.
  bool pieces_ready() const;

 private:
  struct Impl;
  friend struct Body_access;
  std::unique_ptr<Impl> impl_;
};

/// How often each stage ran (accumulated over calls that are given the same object).
/// Stages: certified doubles, then exact checked 128-bit integers, then intervals on the
/// integers, then exact GMP integers, each on what the previous left open. "Exact" counts
/// the two exact stages (128-bit and GMP) together.
struct Relation_stats {
  std::uint64_t queries = 0;
  std::uint64_t piece_pairs_tested = 0;   ///< pairs that survived the box broad phase
  std::uint64_t axis_tests = 0;           ///< axis evaluations, all stages
  std::uint64_t exact_axis_tests = 0;     ///< axis evaluations by the exact stages (128-bit, GMP)
  std::uint64_t gmp_axis_tests = 0;       ///< of those, by the GMP stage
  std::uint64_t queries_with_exact = 0;   ///< queries in which an exact stage ran
  std::uint64_t queries_with_gmp = 0;     ///< queries in which the GMP stage ran
  std::uint64_t surface_queries = 0;      ///< queries decided by the surface method (no pieces)
  std::uint64_t triangle_pairs_tested = 0;  ///< surface method: triangle pairs past the box broad phase
};

/// The exact relation of A placed by pose_of_a against B.
Relation relation(const Body& a, const Body& b, const Pose& pose_of_a, Relation_stats* stats = nullptr);

/// relation(...) == Relation::penetrating.
bool interiors_intersect(const Body& a, const Body& b, const Pose& pose_of_a);

}  // namespace cstate
