// cstate/kernel/internal/relation_builds.hpp — other builds of relation(), for benchmarks
// and tests only. Internal.
#pragma once

#include "cstate/kernel/non_penetration.hpp"

namespace cstate::internal {

/// The same algorithm (box trees, separating-axis test) evaluated in plain double
/// arithmetic, without filter or exact fallback. NOT exact: for benchmarks only.
Relation relation_double(const Body& a, const Body& b, const Pose& pose_of_a);

/// The exact stage alone: every piece pair, every candidate axis, in GMP integers (no box
/// filter, no float filter, no 128-bit stage). Exact and slow: the reference of the
/// adversarial tests of the filters.
Relation relation_exact(const Body& a, const Body& b, const Pose& pose_of_a);

}  // namespace cstate::internal
