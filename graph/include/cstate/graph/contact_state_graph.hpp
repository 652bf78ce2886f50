// cstate/graph/contact_state_graph.hpp — the contact state graph (Xiao & Ji §3; DESIGN.md §9):
// a Boost.Graph adjacency_list with bundled properties. A vertex is a contact state — a CF
// with an exact representative pose; an edge is a neighbour relation with its certified
// motion. Edges are stored in the direction of relaxation (from the more constrained state
// to its LCN state); traversed backwards an edge is the MCN ("making contact") transition,
// its path reversed.
//
// Invariant: every edge's path is a cstate-path/1 path certified by certify() that starts at
// the source state's representative pose and ends at the target state's representative pose.
#pragma once

#include "cstate/contact/path.hpp"
#include "cstate/contact/principal_contact.hpp"
#include "cstate/kernel/pose.hpp"

#include <boost/graph/adjacency_list.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace cstate {

/// A contact state: one CF-connected region of configurations, known by a representative.
struct Contact_state {
  Contact_formation cf;      ///< "none" (empty) is free space
  Pose pose;                 ///< an exact pose of the region, detect(pose) == cf
  int dof = 6;               ///< DOF of the CF at the pose (DESIGN.md §7), 6 for free space
  bool seed = false;         ///< a seed of a GCR graph
  int depth = 0;             ///< relaxation steps from its seed
  bool expanded = false;     ///< its LCN hypotheses have been tried
  /// Other states with the same CF that could not be joined to this one by a certified
  /// CF-compliant path within the budget ("not joined": they may still be one region).
  std::vector<std::size_t> not_joined;
  /// Other states with the same CF proved to be other regions by an exact invariant
  /// (contact/regions.hpp: e-e-cross edges crossing with the opposite sense).
  std::vector<std::size_t> distinct;
};

enum class Transition_relation { lcn };  ///< stored direction: source relaxes to target
const char* to_string(Transition_relation r);

struct Contact_transition {
  Transition_relation relation = Transition_relation::lcn;
  Contact_path path;  ///< certified, from the source's pose to the target's pose
};

using Contact_state_graph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::bidirectionalS, Contact_state, Contact_transition>;
using State_id = Contact_state_graph::vertex_descriptor;

/// Why a hypothesized LCN CF did not become a transition.
enum class Rejection {
  pruned_convexity,       ///< a PC cannot hold without penetration (neighbours.hpp)
  pruned_isolated,        ///< the state's region is one pose and the hypothesis is not next to it
  pruned_unreachable,     ///< no pose of the state's region (closure) lets all the elements meet: its rotation is
                          ///< fixed and no translation does, or a kept f-f fixes heights that keep them apart
  pruned_orientation,     ///< the rotations the hypothesis allows keep a larger contact with one of its PCs
  proved_infeasible,      ///< relax() proved it
  not_found,              ///< relax() found nothing within its budget
  budget,                 ///< not tried: the growth budget ran out
};
const char* to_string(Rejection r);

struct Rejected_hypothesis {
  std::size_t from = 0;  ///< the state whose LCN CF it is
  Contact_formation cf;
  Rejection reason = Rejection::not_found;
  std::string why;
};

/// Counts of a growth or merge.
struct Graph_stats {
  std::uint64_t hypotheses = 0;          ///< LCN CFs hypothesized (topological)
  std::uint64_t pruned_convexity = 0;
  std::uint64_t pruned_isolated = 0;
  std::uint64_t pruned_unreachable = 0;
  std::uint64_t pruned_by_height = 0;    ///< of pruned_unreachable: turning regions, a kept f-f's heights (height_conflict)
  std::uint64_t pruned_orientation = 0;  ///< orientation compatibility (constraints.hpp, orientation_conflict)
  std::uint64_t element_lps = 0;         ///< exact LPs of the unreachable filter
  std::uint64_t motion_searches = 0;     ///< relax() calls
  std::uint64_t found = 0;
  std::uint64_t proved_infeasible = 0;
  std::uint64_t not_found = 0;
  std::uint64_t out_of_reach = 0;        ///< of not_found: no motion of the search can hold it (relax, no search run)
  std::uint64_t joins_tried = 0;         ///< same-CF identity checks (connect)
  std::uint64_t joins_proved = 0;
  std::uint64_t proved_distinct = 0;     ///< same-CF pairs proved different regions (no connect tried)
  std::uint64_t budget_stops = 0;
  std::uint64_t states_over_hypothesis_limit = 0;  ///< left unexpanded: too many LCN CFs to enumerate
  double seconds = 0;
  std::uint64_t certifications = 0;      ///< certify() calls (motion searches and joins)
  double seconds_pruning = 0, seconds_motion = 0, seconds_joining = 0;
  double seconds_certifying = 0;         ///< of motion search and joining, the time in certify()

  Graph_stats& operator+=(const Graph_stats& o) {
    hypotheses += o.hypotheses;
    pruned_convexity += o.pruned_convexity;
    pruned_isolated += o.pruned_isolated;
    pruned_unreachable += o.pruned_unreachable;
    pruned_by_height += o.pruned_by_height;
    pruned_orientation += o.pruned_orientation;
    element_lps += o.element_lps;
    certifications += o.certifications;
    seconds_certifying += o.seconds_certifying;
    motion_searches += o.motion_searches;
    found += o.found;
    proved_infeasible += o.proved_infeasible;
    not_found += o.not_found;
    out_of_reach += o.out_of_reach;
    joins_tried += o.joins_tried;
    joins_proved += o.joins_proved;
    proved_distinct += o.proved_distinct;
    budget_stops += o.budget_stops;
    states_over_hypothesis_limit += o.states_over_hypothesis_limit;
    seconds += o.seconds;
    seconds_pruning += o.seconds_pruning;
    seconds_motion += o.seconds_motion;
    seconds_joining += o.seconds_joining;
    return *this;
  }
};

/// A contact state graph with what a growth left behind: the rejected hypotheses, the
/// models it belongs to (names and content hashes, checked when graphs are merged) and stats.
struct Gcr_graph {
  Contact_state_graph g;
  std::vector<Rejected_hypothesis> rejected;
  std::string model_a, model_b;      ///< names as given
  std::string hash_a, hash_b;        ///< content hashes of the models (see model_hash)
  Graph_stats stats;
};

/// A content hash of a polyhedron (FNV-1a over its exact vertex coordinates and faces), so a
/// graph file is checked against the models it is used with.
std::string model_hash(const Polyhedron& p);

}  // namespace cstate
