// cstate/kernel/internal/nef_oracle.hpp — an independent exact oracle for relation(), built on CGAL
// Nef_polyhedron_3 boolean operations (slow: milliseconds per query). Used by the tests and
// by later cross-checks (it shares no code with the separating-axis test except the
// validated input meshes and Pose::apply).
#pragma once

#include "cstate/kernel/non_penetration.hpp"
#include "cstate/kernel/polyhedron.hpp"
#include "cstate/kernel/pose.hpp"

#include <memory>

namespace cstate {

// Internal: for tests and cross-checks (not part of the public kernel API).

/// A polyhedron converted to a Nef polyhedron once (for B, which does not move).
class Nef_body {
 public:
  explicit Nef_body(const Polyhedron& p);
  ~Nef_body();
  Nef_body(Nef_body&&) noexcept;
  Nef_body& operator=(Nef_body&&) noexcept;
  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// Relation of A at pose_of_a and B by Nef booleans: separated iff A(C) ∩ B is empty,
/// penetrating iff interior(A(C)) ∩ interior(B) is nonempty, touching otherwise.
Relation nef_relation(const Polyhedron& a, const Nef_body& b, const Pose& pose_of_a);

}  // namespace cstate
