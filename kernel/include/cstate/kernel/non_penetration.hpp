// cstate/kernel/non_penetration.hpp — exact non-penetration of two polyhedra (DESIGN.md §5).
//
// relation(A, B, pose) decides, exactly, whether A placed by `pose` and B (at its file
// coordinates) are
//   separated   — the closed bodies are disjoint,
//   touching    — they intersect but their interiors are disjoint,
//   penetrating — their interiors intersect.
// Guarantee: every answer is exact (no tolerance). Method: convex pieces of each body
// (computed once, in the body's frame), a box broad phase over pieces (interval boxes of the
// moved pieces), then per piece pair a separating-axis test over face normals and edge ×
// edge directions with non-strict inequalities, evaluated with interval arithmetic first
// and exactly (integers over a common denominator) only when the interval cannot decide.
#pragma once

#include "cstate/kernel/convex_decomposition.hpp"
#include "cstate/kernel/polyhedron.hpp"
#include "cstate/kernel/pose.hpp"

#include <cstdint>
#include <memory>

namespace cstate {

enum class Relation { separated, touching, penetrating };
const char* to_string(Relation r);

/// A polyhedron prepared for non-penetration queries: its convex pieces and boxes.
/// Construct once per model (costs one convex decomposition), then query many poses.
class Body {
 public:
  explicit Body(const Polyhedron& p);
  ~Body();
  Body(Body&&) noexcept;
  Body& operator=(Body&&) noexcept;
  Body(const Body&) = delete;
  Body& operator=(const Body&) = delete;

  const Polyhedron& polyhedron() const;
  std::size_t piece_count() const;
  const std::vector<Convex_piece>& pieces() const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// How often each path ran (accumulated over calls that are given the same object).
struct Relation_stats {
  std::uint64_t queries = 0;
  std::uint64_t piece_pairs_tested = 0;   ///< pairs that survived the box broad phase
  std::uint64_t axis_tests = 0;           ///< axis evaluations (interval or exact)
  std::uint64_t exact_axis_tests = 0;     ///< axis evaluations the interval filter left open
  std::uint64_t queries_with_exact = 0;   ///< queries in which the exact path ran at all
};

/// The exact relation of A placed by pose_of_a against B.
Relation relation(const Body& a, const Body& b, const Pose& pose_of_a, Relation_stats* stats = nullptr);

/// relation(...) == Relation::penetrating.
bool interiors_intersect(const Body& a, const Body& b, const Pose& pose_of_a);

namespace internal {
/// The same algorithm evaluated in plain double arithmetic, without filter or exact
/// fallback. NOT exact: for benchmarks (the cost of exactness) only.
Relation relation_double(const Body& a, const Body& b, const Pose& pose_of_a);
}  // namespace internal

}  // namespace cstate
