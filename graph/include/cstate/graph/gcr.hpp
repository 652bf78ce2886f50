// cstate/graph/gcr.hpp — goal-contact-relaxation (GCR) graphs: growth from seeds, merging,
// and search for contact-state plans (Xiao & Ji §3.1, §3.2; DESIGN.md §9; graph/README.md).
#pragma once

#include "cstate/contact/detect.hpp"
#include "cstate/contact/relax.hpp"
#include "cstate/graph/contact_state_graph.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace cstate {

/// Events of a growth (Boost.Graph visitor style); every method has an empty default.
class Gcr_visitor {
 public:
  virtual ~Gcr_visitor() = default;
  virtual void state_discovered(const Gcr_graph&, State_id) {}
  virtual void state_joined(const Gcr_graph&, State_id /*existing*/) {}
  virtual void hypothesis_rejected(const Gcr_graph&, const Rejected_hypothesis&) {}
  virtual void transition_certified(const Gcr_graph&, State_id /*from*/, State_id /*to*/) {}
  /// Called after each state is expanded.
  virtual void state_expanded(const Gcr_graph&, State_id) {}
};

struct Gcr_options {
  Relax_options relax;                   ///< budget of each motion search
  std::size_t max_states = 2000;         ///< stop discovering states beyond this many
  std::size_t max_motion_searches = 100000;
  std::size_t max_expanded = 1000000;    ///< expand at most this many states (the rest stay unexpanded)
  /// Expand only states whose depth (relaxation steps from their seed) is below this: with
  /// k, every state within k relaxations of the seed that the searches find is discovered,
  /// and those at depth k stay unexpanded (the graph is the GCR graph to depth k).
  int max_depth = 1000000;
  /// A state whose CF has more keep/drop/relax choices than this (lcn_cfs's limit: the
  /// product over its PCs of 2 + its LCN PC count) is left unexpanded and counted.
  std::size_t max_hypotheses_per_state = 1000000;
  bool include_free_space = true;        ///< hypothesize "none" (separation) too
  /// The kept-contact filter of turning regions (height_conflict: a kept f-f fixes heights, a
  /// kept point or line in a plane bounds them); off, those hypotheses go to the motion
  /// search (the tests compare both).
  bool height_filter = true;
  /// Identity checks: after the straight-line connect() fails, a roadmap of exact samples
  /// (plan_in_cf) with at most this many samples and connect() attempts; 0 disables it.
  /// Off by default: measured on the cube/table graph, 8 samples / 16 edges joined 3 more
  /// states of 185 for 4x the time.
  std::size_t join_roadmap_samples = 8, join_roadmap_edges = 0;
};

/// Grows the GCR graph of the seed pose (breadth first) into `graph` (which may already
/// hold states: sequential merging — a reached CF joins an existing state when connect()
/// certifies a CF-compliant path between the two poses, and existing expanded states are not
/// expanded again). For each state every topological LCN CF is hypothesized; cheap exact
/// filters prune (convexity; for a state whose region is one pose — DOF 0 — the hypotheses
/// whose element pairs do not meet there, and those with rank-6 equalities); the rest go to
/// relax() from the state's pose (reconfiguration within the state's CF, then the
/// transition). Found transitions are edges; everything else is kept in graph.rejected with
/// its reason. Deterministic. Returns the seed's state. Throws Input_error when A is not in
/// contact at the seed pose.
State_id grow_gcr(const Contact_body& a, const Contact_body& b, const Pose& seed, Gcr_graph& graph,
                  const Gcr_options& options = {}, Gcr_visitor* visitor = nullptr);

/// Merges g2 into g1 (both of the same models: the hashes must match, Input_error otherwise):
/// g2's states are copied; a copied state and a state of g1 with the same CF become one
/// when connect() certifies a path between their poses (the edges are re-attached, their
/// paths extended by that join path so every edge still runs between representative
/// poses); otherwise both stay, marked not joined. Returns the map from g2's states to
/// g1's.
std::vector<State_id> merge_graphs(const Contact_body& a, const Contact_body& b, Gcr_graph& g1, const Gcr_graph& g2,
                                   Graph_stats* stats = nullptr);

/// A contact-state plan: the shortest sequence of states from `from` to `to` (edges in
/// either direction, unit weights: BGL Dijkstra), and the global motion — the edges' paths
/// concatenated, reversed where an edge is traversed from target to source (making
/// contact) — certified end to end.
struct Plan {
  bool found = false;          ///< a sequence exists in the graph
  std::vector<State_id> states;
  Contact_path path;
  bool certified = false;      ///< certify() of the whole path
  std::string reason;
};
Plan plan(const Contact_body& a, const Contact_body& b, const Gcr_graph& graph, State_id from, State_id to);

/// One-screen summary of a graph: states, CFs, edges, by DOF and by PC count, hypotheses
/// tried and pruned, time.
std::string summary(const Gcr_graph& graph);

}  // namespace cstate
