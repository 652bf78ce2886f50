// cstate/kernel/internal/relation_double.hpp — the double-only build of relation(), for
// benchmarks (the cost of exactness) only. NOT exact. Internal.
#pragma once

#include "cstate/kernel/non_penetration.hpp"

namespace cstate::internal {

/// The same algorithm (box trees, separating-axis test) evaluated in plain double
/// arithmetic, without filter or exact fallback. NOT exact: for benchmarks only.
Relation relation_double(const Body& a, const Body& b, const Pose& pose_of_a);

}  // namespace cstate::internal
