// cstate/contact/roadmap.hpp — sampling-based CF-compliant reconfiguration (issue 7, item 5;
// DESIGN.md §8 "CF-compliant reconfiguration", §9 "Regions of a CF"; method in
// contact/README.md, "Roadmap").
//
// A probabilistic roadmap (Kavraki, Švestka, Latombe, Overmars, IEEE T-RA 12(4), 1996,
// doi:10.1109/70.508439) over exact CF-compliant samples (sampling.hpp, sample_cf_near),
// with the straight-line planner connect() (relax.hpp) as the local planner. Doubles only
// propose which pairs of nodes to try (a distance on (unit quaternion, translation)); every
// edge kept is a path that certify() accepted, and every path returned is the concatenation
// of such edges, certified again end to end.
//
// One-sided, as OMPL's planners without PlannerSpecs::provingSolutionNonExistence:
//   found                     — proved: the certified path joins the two poses inside the CF;
//   not_found_within_budget   — proves nothing (the poses may still be joined).
// The graph is internal (Boost.Graph in roadmap.cpp): contact/ exposes no graph type.
#pragma once

#include "cstate/contact/certify.hpp"
#include "cstate/contact/detect.hpp"
#include "cstate/contact/path.hpp"
#include "cstate/contact/sampling.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace cstate {

/// Budgets and settings of the roadmap. Defaults suit 12-face pairs (a few hundred
/// certify() calls at most).
struct Roadmap_options {
  std::uint64_t seed = 1;              ///< deterministic: the same seed, the same answer
  std::size_t max_samples = 256;       ///< exact samples in all (the given poses not counted)
  std::size_t samples_per_round = 16;  ///< Sample_options::count of one sample_cf_near call
  std::size_t max_edge_attempts = 512; ///< connect() calls in all (the straight line included)
  std::size_t neighbours = 6;          ///< k: a new node tries its k nearest nodes of other components
  /// The settings of sample_cf_near; its `seed` and `count` are set by the roadmap (a seed
  /// per call derived from `seed`, `count` from samples_per_round).
  Sample_options sampling;
};

struct Roadmap_stats {
  std::size_t samples = 0;          ///< sample nodes added (distinct, exact, verified by detect())
  std::size_t sample_calls = 0;     ///< sample_cf_near calls
  std::size_t edges_tried = 0;      ///< connect() calls
  std::size_t edges_certified = 0;  ///< of those, found (a certified path): the roadmap's edges
  std::size_t components = 0;       ///< of the roadmap when it stopped
  bool straight_line = false;       ///< plan_in_cf: the answer is connect(from, to) itself
  Certify_stats certify;            ///< summed over the connect() calls and the final check
};

enum class Roadmap_status { found, not_found_within_budget };
const char* to_string(Roadmap_status s);

struct Roadmap_result {
  Roadmap_status status = Roadmap_status::not_found_within_budget;
  /// found: a cstate-path/1 path from `from` to `to`, every segment claiming the CF, certified
  /// by certify() end to end (and its start and end are exactly the two poses).
  Contact_path path;
  Roadmap_stats stats;
  std::string reason;  ///< not found: which budget ran out and what was tried
};

/// A certified CF-compliant path between two poses of one CF. First the straight-line
/// planner connect(a, b, from, to); when it does not certify, a roadmap: nodes `from`, `to`
/// and exact samples drawn by sample_cf_near from each of them in turn (rounds of
/// samples_per_round, seeds derived from options.seed), each new node trying connect() with
/// its `neighbours` nearest nodes (double distance, proposer only) that lie in other
/// components, until `from` and `to` share a component (incremental components), the
/// samples or the edge attempts run out. The node sequence is the breadth-first path in the
/// roadmap; edges used against their direction are reversed() exactly; the concatenation is
/// certified again. Deterministic for a seed.
///
/// Inputs: the two bodies, two poses. Throws Input_error when a pose is not in contact or the
/// two CFs differ (the message names both states). Cost: at most max_edge_attempts
/// connect() calls (each one certify()) and max_samples / samples_per_round sampling calls,
/// plus O(n²) double distances for n nodes.
Roadmap_result plan_in_cf(const Contact_body& a, const Contact_body& b, const Pose& from, const Pose& to,
                          const Roadmap_options& options = {});

/// Which of the given poses of one CF a certified roadmap joins (the seed of "regions of a
/// CF", DESIGN.md §9).
struct Cf_regions_result {
  /// label[i] for poses[i]: the labels are 0, 1, ... in order of first appearance. Equal
  /// labels: proved joined (a certified CF-compliant path exists, `joins` holds it).
  /// Different labels mean "not joined within budget", never "different regions".
  std::vector<std::size_t> label;
  std::size_t labels = 0;  ///< distinct labels
  /// joins[i]: for a pose that is not the first of its label, a certified path from the first
  /// pose with that label (poses[r], r < i, label[r] == label[i]) to poses[i]; empty otherwise.
  std::vector<std::optional<Contact_path>> joins;
  Roadmap_stats stats;
};

/// The components of a certified roadmap over the given poses (every one must have exactly
/// `cf`: Input_error naming the first that has not) and up to options.max_samples samples
/// drawn near them (round robin). Stops early when all poses share one component. The
/// labels are the connected components (boost::connected_components) of the roadmap
/// restricted to the given poses. One-sided: equal labels are proved, different labels are
/// only "not joined within budget". Throws Precondition_error for an empty cf.
Cf_regions_result cf_regions(const Contact_body& a, const Contact_body& b, const Contact_formation& cf,
                             const std::vector<Pose>& poses, const Roadmap_options& options = {});

}  // namespace cstate
