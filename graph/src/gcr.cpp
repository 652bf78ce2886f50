// GCR growth, merging and search (gcr.hpp; graph/README.md).
#include "cstate/graph/gcr.hpp"

#include "cstate/contact/certify.hpp"
#include "cstate/contact/constraints.hpp"
#include "cstate/contact/neighbours.hpp"
#include "cstate/contact/regions.hpp"
#include "cstate/contact/roadmap.hpp"
#include "cstate/contact/sampling.hpp"
#include "cstate/contact/validity.hpp"
#include "cstate/kernel/error.hpp"

#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <chrono>
#include <cstdio>
#include <deque>
#include <map>
#include <sstream>

namespace cstate {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// p then q (q starts where p ends).
Contact_path concatenated(Contact_path p, const Contact_path& q) {
  p.segments.insert(p.segments.end(), q.segments.begin(), q.segments.end());
  return p;
}

int dof_of(const Polyhedron& a, const Polyhedron& b, const Contact_formation& cf, const Pose& pose) {
  return cf.empty() ? 6 : dof(a, b, cf, pose);
}

// The largest L1 norm of A's vertices: a bound on |R x| over A's points for every rotation R.
Rational l1_reach(const Polyhedron& pa) {
  Rational reach = 0;
  for (const auto& v : pa.vertices()) reach = std::max<Rational>(reach, abs(v.point.x) + abs(v.point.y) + abs(v.point.z));
  return reach;
}

// Free space: two separated poses joined through a far pose — lift A along an axis
// direction until it is beyond B's bounding box, turn there (connect), and come back.
std::optional<Contact_path> free_space_join(const Contact_body& a, const Contact_body& b, const Pose& from,
                                            const Pose& to) {
  const Polyhedron& pa = a.polyhedron();
  const Polyhedron& pb = b.polyhedron();
  const Rational reach = l1_reach(pa);
  for (int axis = 0; axis < 3; ++axis)
    for (int sense : {1, -1}) {
      Vec3 d;
      d[axis] = sense;
      Rational far = 0;  // max over B of d·x
      for (const auto& v : pb.vertices()) far = std::max<Rational>(far, Rational(sense) * v.point[axis]);
      auto lift_of = [&](const Pose& p) -> Rational { return far + reach + 1 - Rational(sense) * p.translation()[axis]; };
      const Rational L = std::max<Rational>(std::max<Rational>(lift_of(from), lift_of(to)), Rational(1));
      const Pose up_from(from.rotation(), from.translation() + L * d), up_to(to.rotation(), to.translation() + L * d);
      Contact_path p{from, Contact_formation(), {}};
      p.segments.push_back(translation_segment(from, L * d, Rational(1), Contact_formation()));
      const Connect_result turn = connect(a, b, up_from, up_to);
      if (!turn.found) continue;
      p.segments.insert(p.segments.end(), turn.path.segments.begin(), turn.path.segments.end());
      p.segments.push_back(translation_segment(up_to, -L * d, Rational(1), Contact_formation()));
      if (certify(a, b, p).certified) return p;
    }
  return std::nullopt;
}

// A free pose moved on along d (the way the relaxation that reached it moved A) until a
// plane normal to d separates A from B whatever A's rotation: with M = max over B of d·y and
// ρ the largest L1 norm of A's vertices (ρ ≥ |x| ≥ |R x|), the end t' has d·t' = M +
// ρ(|d|² + 1) + |d|² > M + ρ|d|, so d·(t' + R x) > M for every point x of A. The translation
// is certified; none when d is zero, A is there already, or the certificate fails. Joins in
// free space then happen between such far poses (connect() far from B, where swept boxes meet
// nothing), not near B. Covariant: d, M, the lift and its end move with the scene.
std::optional<Contact_path> lift_clear(const Contact_body& a, const Contact_body& b, const Pose& from, const Vec3& d,
                                       Graph_stats& st) {
  if (d.is_zero()) return std::nullopt;
  const Polyhedron& pa = a.polyhedron();
  const Polyhedron& pb = b.polyhedron();
  const Rational reach = l1_reach(pa);
  Rational M = dot(d, pb.vertex(0).point);
  for (const auto& v : pb.vertices()) M = std::max(M, dot(d, v.point));
  const Rational dd = dot(d, d);
  const Rational lambda = (M + reach * (dd + 1) + dd - dot(d, from.translation())) / dd;
  if (sgn(lambda) <= 0) return std::nullopt;
  Contact_path p{from, Contact_formation(), {translation_segment(from, lambda * d, Rational(1), Contact_formation())}};
  Certify_stats cs;
  const bool ok = certify(a, b, p, &cs).certified;
  st.certifications += cs.calls;
  st.seconds_certifying += cs.seconds;
  if (!ok) return std::nullopt;
  return p;
}

// The identity decision: the state of `g` with this CF that a certified CF-compliant path
// joins to `pose` (the path from pose to the state's pose), or none; marks the ones tried.
struct Join {
  std::optional<State_id> state;
  Contact_path path;  // pose → state's pose
  std::vector<State_id> tried;
  std::vector<State_id> distinct;  // proved other regions (not tried)
};
Join find_join(const Contact_body& a, const Contact_body& b, const Gcr_graph& graph, const Contact_formation& cf,
               const Pose& pose, Graph_stats& st, std::size_t roadmap_samples = 0, std::size_t roadmap_edges = 0) {
  Join out;
  const auto t0 = Clock::now();
  for (auto v : boost::make_iterator_range(boost::vertices(graph.g))) {
    if (graph.g[v].cf != cf) continue;
    if (!cf.empty() && proved_different_regions(a.polyhedron(), b.polyhedron(), cf, pose, graph.g[v].pose)) {
      ++st.proved_distinct;
      out.distinct.push_back(v);
      continue;
    }
    ++st.joins_tried;
    if (graph.g[v].pose == pose) {
      out.state = v;
      out.path = Contact_path{pose, cf, {}};
      ++st.joins_proved;
      break;
    }
    Connect_result c = connect(a, b, pose, graph.g[v].pose);
    st.certifications += c.stats.calls;
    st.seconds_certifying += c.stats.seconds;
    if (!c.found && !cf.empty()) {
      // connect() is not symmetric (its turns are built from the start's frame): the other
      // way, reversed.
      Connect_result back = connect(a, b, graph.g[v].pose, pose);
      st.certifications += back.stats.calls;
      st.seconds_certifying += back.stats.seconds;
      if (back.found) {
        c.found = true;
        c.path = reversed(back.path);
      }
    }
    if (c.found) {
      out.state = v;
      out.path = c.path;
      ++st.joins_proved;
      break;
    }
    if (cf.empty()) {
      if (auto p = free_space_join(a, b, pose, graph.g[v].pose)) {
        out.state = v;
        out.path = std::move(*p);
        ++st.joins_proved;
        break;
      }
    } else if (roadmap_edges > 0) {
      Roadmap_options ro;
      ro.max_samples = roadmap_samples;
      ro.samples_per_round = std::max<std::size_t>(1, roadmap_samples / 2);
      ro.max_edge_attempts = roadmap_edges;
      const Roadmap_result r = plan_in_cf(a, b, pose, graph.g[v].pose, ro);
      st.certifications += r.stats.certify.calls;
      st.seconds_certifying += r.stats.certify.seconds;
      if (r.status == Roadmap_status::found) {
        out.state = v;
        out.path = r.path;
        ++st.joins_proved;
        break;
      }
    }
    out.tried.push_back(v);
  }
  st.seconds_joining += since(t0);
  return out;
}

// Whether the equalities of pc hold at the pose (CF equalities are closed conditions, so
// they hold where a transition into the CF starts): its orientation equalities (they do not
// depend on t), and its translational ones too when `translational`. An e-e-cross whose
// edges are parallel at the pose can be the limit of crossings: not decided (true).
bool start_equalities_hold(const Polyhedron& a, const Polyhedron& b, const Principal_contact& pc, const Pose& pose,
                           bool translational) {
  if (pc.type == Pc_type::e_e_cross) {
    if (!translational || parallel(pose.apply_to_vector(a.edge_direction(pc.a)), b.edge_direction(pc.b))) return true;
    return equalities_hold(a, b, pc, pose);
  }
  if (translational) return equalities_hold(a, b, pc, pose);
  for (const auto& o : equalities(a, b, pc, pose).orientation)
    if (sgn(dot(pose.apply_to_vector(o.a_vector), o.b_vector)) != 0) return false;
  return true;
}

// A same-CF relation between states (Contact_state::not_joined or ::distinct), kept
// symmetric: v and each of `others` list each other; ids from `limit` on are skipped.
using Same_cf_list = std::vector<std::size_t> Contact_state::*;
void mark_pairs(Gcr_graph& graph, Same_cf_list list, State_id v, const std::vector<State_id>& others,
                std::size_t limit = static_cast<std::size_t>(-1)) {
  for (auto o : others) {
    if (o >= limit) continue;
    (graph.g[v].*list).push_back(o);
    (graph.g[o].*list).push_back(v);
  }
}

}  // namespace

const char* to_string(Transition_relation) { return "lcn"; }

const char* to_string(Rejection r) {
  switch (r) {
    case Rejection::pruned_convexity: return "pruned_convexity";
    case Rejection::pruned_isolated: return "pruned_isolated";
    case Rejection::pruned_unreachable: return "pruned_unreachable";
    case Rejection::pruned_orientation: return "pruned_orientation";
    case Rejection::proved_infeasible: return "proved_infeasible";
    case Rejection::not_found: return "not_found";
    case Rejection::budget: return "budget";
  }
  return "?";
}

std::string model_hash(const Polyhedron& p) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const std::string& s) {
    for (unsigned char c : s) {
      h ^= c;
      h *= 1099511628211ull;
    }
    h ^= 0xff;
    h *= 1099511628211ull;
  };
  for (const auto& x : p.input_points()) mix(to_string(x));
  for (const auto& t : p.triangles()) mix(std::to_string(t[0]) + "," + std::to_string(t[1]) + "," + std::to_string(t[2]));
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

State_id grow_gcr(const Contact_body& a, const Contact_body& b, const Pose& seed, Gcr_graph& graph,
                  const Gcr_options& options, Gcr_visitor* visitor) {
  const auto t_start = Clock::now();
  const Polyhedron& pa = a.polyhedron();
  const Polyhedron& pb = b.polyhedron();
  if (graph.hash_a.empty()) {
    graph.model_a = pa.name();
    graph.model_b = pb.name();
    graph.hash_a = model_hash(pa);
    graph.hash_b = model_hash(pb);
  } else if (graph.hash_a != model_hash(pa) || graph.hash_b != model_hash(pb)) {
    throw Input_error("the graph belongs to other models ('" + graph.model_a + "', '" + graph.model_b + "')");
  }
  // Every detect() of the growth (certify, the motion search, connect) goes through one
  // memo: most of its poses are asked more than once (detect.hpp).
  const Detect_memo memo(a, b);
  const Detect_result d = detect(a, b, seed);
  if (d.status != Detect_status::contact)
    throw Input_error("the seed pose '" + to_string(seed) + "' is not a contact state (A is " +
                      std::string(to_string(d.status)) + ")");
  Graph_stats& st = graph.stats;
  auto& g = graph.g;
  std::deque<State_id> queue;

  // A state for (cf, pose): an existing one joined by a certified path, or a new one.
  auto state_for = [&](const Contact_formation& cf, const Pose& reached, int depth, Contact_path* incoming) -> State_id {
    Pose pose = reached;
    if (cf.empty() && incoming) {
      // Free space: first on, clear of B, the way the relaxation left (lift_clear).
      const auto t0 = Clock::now();
      if (auto lift = lift_clear(a, b, reached, reached.translation() - incoming->start.translation(), st)) {
        pose = traversal_end(reached, lift->segments.front());
        *incoming = concatenated(*incoming, *lift);
      }
      st.seconds_joining += since(t0);
    }
    Join j = find_join(a, b, graph, cf, pose, st, options.join_roadmap_samples, options.join_roadmap_edges);
    if (j.state) {
      if (incoming) *incoming = concatenated(*incoming, j.path);
      if (visitor) visitor->state_joined(graph, *j.state);
      return *j.state;
    }
    Contact_state s;
    s.cf = cf;
    s.pose = pose;
    s.dof = dof_of(pa, pb, cf, pose);
    s.depth = depth;
    const State_id v = boost::add_vertex(s, g);
    mark_pairs(graph, &Contact_state::not_joined, v, j.tried);
    mark_pairs(graph, &Contact_state::distinct, v, j.distinct);
    queue.push_back(v);
    if (visitor) visitor->state_discovered(graph, v);
    return v;
  };

  const State_id root = state_for(d.cf, seed, 0, nullptr);
  g[root].seed = true;
  if (g[root].expanded) queue.clear();
  for (auto v : boost::make_iterator_range(boost::vertices(g)))
    if (!g[v].expanded && v != root && std::find(queue.begin(), queue.end(), v) == queue.end()) queue.push_back(v);

  std::size_t expanded_here = 0;
  while (!queue.empty() && expanded_here < options.max_expanded) {
    const State_id s = queue.front();
    queue.pop_front();
    if (g[s].expanded || g[s].depth >= options.max_depth) continue;
    g[s].expanded = true;
    ++expanded_here;
    const Contact_formation cf = g[s].cf;
    if (cf.empty()) {
      if (visitor) visitor->state_expanded(graph, s);
      continue;  // free space relaxes to nothing
    }
    const Pose pose = g[s].pose;
    const int dof_s = g[s].dof;
    auto t0 = Clock::now();
    std::vector<Contact_formation> hyps;
    try {
      Lcn_options lo;
      lo.limit = options.max_hypotheses_per_state;
      hyps = lcn_cfs(pa, pb, cf, lo);
    } catch (const Precondition_error& e) {
      // Too many topological LCN CFs to enumerate (a CF of many PCs): the state stays
      // unexpanded, counted, and the graph is partial.
      g[s].expanded = false;
      ++st.states_over_hypothesis_limit;
      st.seconds_pruning += since(t0);
      if (visitor) visitor->state_expanded(graph, s);
      continue;
    }
    if (options.include_free_space) hyps.push_back(Contact_formation());
    st.seconds_pruning += since(t0);
    // The unreachable filter (states of DOF > 0 whose rotation is fixed): a transition to h
    // starts at a pose of the state's region or its closure (reconfiguration stays in the
    // region), where the rotation is the state's and the elements of every PC of cf and of h
    // meet; elements_can_meet decides that exactly over their convex hulls. PCs new in h are
    // tested one at a time first (cached), then together.
    // When the state's translations at that rotation form a line t0 + s·d (one translational
    // freedom, the usual case: a block sliding along a corner or a slot), each new PC gives
    // an interval of s (two LPs, cached) and a hypothesis is reachable only if its intervals
    // meet — no LP per hypothesis. Otherwise one joint LP per hypothesis, at most
    // kJointLps per state (past that, hypotheses go unfiltered to the motion search).
    const bool fixed_rotation = dof_s > 0 && orientation_fixed(pa, pb, cf, pose);
    std::optional<std::pair<Vec3, Vec3>> line;
    if (fixed_rotation) {
      const Cf_translations ts = cf_translations(pa, pb, cf, pose.rotation());
      if (ts.status == Translations_status::ok && ts.set.directions.size() == 1)
        line.emplace(ts.set.point, ts.set.directions.front());
    }
    constexpr std::size_t kJointLps = 256;
    std::size_t joint_lps = 0;
    std::map<Principal_contact, Meet_range> range_alone;
    std::map<Principal_contact, bool> meets_alone;
    std::map<Principal_contact, std::optional<std::string>> height_apart;  // height_conflict per new PC
    std::map<Principal_contact, int> at_pose;  // DOF 0: 0 valid at the pose, 1 elements apart, 2 equalities fail
    // DOF of a hypothesis at the pose, dof()'s answer from each PC's Jacobian rows computed
    // once per state (the hypotheses share their PCs).
    std::map<Principal_contact, std::vector<std::array<Vec3, 2>>> jacobian_at_pose;
    auto dof_at_pose = [&](const Contact_formation& h) {
      std::vector<std::array<Vec3, 2>> rows;
      for (const auto& pc : h.pcs()) {
        auto it = jacobian_at_pose.find(pc);
        if (it == jacobian_at_pose.end()) it = jacobian_at_pose.emplace(pc, jacobian_rows(pa, pb, pc, pose)).first;
        rows.insert(rows.end(), it->second.begin(), it->second.end());
      }
      return 6 - exact_rank(rows);
    };
    auto reachable = [&](const Contact_formation& h) {
      std::vector<Principal_contact> added;
      for (const auto& pc : h.pcs())
        if (!cf.contains(pc)) added.push_back(pc);
      std::optional<Rational> lo, hi;  // the intersection of the intervals (line states)
      for (const auto& pc : added) {
        std::vector<Principal_contact> pcs = cf.pcs();
        pcs.push_back(pc);
        if (line) {
          auto it = range_alone.find(pc);
          if (it == range_alone.end()) {
            st.element_lps += 2;
            it = range_alone.emplace(pc, elements_meet_range(pa, pb, pcs, pose.rotation(), line->first, line->second)).first;
          }
          const Meet_range& r = it->second;
          if (!r.feasible) return false;
          if (r.lo && (!lo || *r.lo > *lo)) lo = r.lo;
          if (r.hi && (!hi || *r.hi < *hi)) hi = r.hi;
          if (lo && hi && *lo > *hi) return false;
          continue;
        }
        auto it = meets_alone.find(pc);
        if (it == meets_alone.end()) {
          ++st.element_lps;
          it = meets_alone.emplace(pc, elements_can_meet(pa, pb, pcs, pose.rotation())).first;
        }
        if (!it->second) return false;
      }
      if (line || added.size() < 2 || joint_lps >= kJointLps) return true;
      std::vector<Principal_contact> pcs = cf.pcs();
      pcs.insert(pcs.end(), added.begin(), added.end());
      ++st.element_lps;
      ++joint_lps;
      return elements_can_meet(pa, pb, pcs, pose.rotation());
    };
    std::optional<Relax_start> start;
    auto reject = [&](const Contact_formation& h, Rejection why, std::string text) {
      graph.rejected.push_back({s, h, why, std::move(text)});
      if (visitor) visitor->hypothesis_rejected(graph, graph.rejected.back());
    };
    for (const auto& h : hyps) {
      ++st.hypotheses;
      t0 = Clock::now();
      std::optional<std::string> pruned;
      for (const auto& pc : h.pcs())
        if (auto why = convexity_conflict(pa, pb, pc)) {
          pruned = to_string(pc) + ": " + *why;
          break;
        }
      if (pruned) {
        st.seconds_pruning += since(t0);
        ++st.pruned_convexity;
        reject(h, Rejection::pruned_convexity, *pruned);
        continue;
      }
      if (dof_s == 0 && !h.empty()) {
        // The region is this one pose: a transition starts here, so every PC of h must have
        // its elements in contact here (closed condition), and h's equalities must leave
        // freedom (rank < 6).
        for (const auto& pc : h.pcs()) {
          // (The hypotheses share their PCs: each PC is tested once per state.)
          auto it = at_pose.find(pc);
          if (it == at_pose.end())
            it = at_pose.emplace(pc, !is_valid(a, b, pc, pose) ? 1 : !start_equalities_hold(pa, pb, pc, pose, true) ? 2 : 0)
                     .first;
          if (it->second == 1) {
            pruned = "the state's region is one pose (DOF 0), where the elements of " + to_string(pc) + " do not meet";
            break;
          }
          if (it->second == 2) {
            pruned = "the state's region is one pose (DOF 0), where the equalities of " + to_string(pc) + " do not hold";
            break;
          }
        }
        if (!pruned && dof_at_pose(h) == 0)
          pruned = "the state's region is one pose (DOF 0) and the equalities of the hypothesis have rank 6 there";
      }
      if (pruned) {
        st.seconds_pruning += since(t0);
        ++st.pruned_isolated;
        reject(h, Rejection::pruned_isolated, *pruned);
        continue;
      }
      if (fixed_rotation && !h.empty()) {
        for (const auto& pc : h.pcs())
          if (!cf.contains(pc) && !start_equalities_hold(pa, pb, pc, pose, false)) {
            pruned = "the state's rotation is fixed (its orientation equalities have rank 3) and the orientation "
                     "equalities of " + to_string(pc) + " do not hold at it";
            break;
          }
        if (pruned) {
          st.seconds_pruning += since(t0);
          ++st.pruned_unreachable;
          reject(h, Rejection::pruned_unreachable, *pruned);
          continue;
        }
      }
      if (fixed_rotation && !h.empty() && !reachable(h)) {
        st.seconds_pruning += since(t0);
        ++st.pruned_unreachable;
        reject(h, Rejection::pruned_unreachable,
               "the state's rotation is fixed (its orientation equalities have rank 3) and at that rotation no "
               "translation makes the elements of every PC of the state and of the hypothesis meet");
        continue;
      }
      // A turning region (DOF > 0, rotation not fixed) keeps its PCs' equalities: a face on a
      // face fixes the height of every point of A above that plane, a point or line kept in a
      // plane bounds the heights of the other body's points by their distances from it. A new
      // PC whose elements lie at heights that cannot overlap cannot start to hold from the
      // region or its closure (height_conflict, relax.hpp).
      if (options.height_filter && dof_s > 0 && !fixed_rotation && !h.empty()) {
        for (const auto& pc : h.pcs()) {
          if (cf.contains(pc)) continue;
          auto it = height_apart.find(pc);
          if (it == height_apart.end()) it = height_apart.emplace(pc, height_conflict(pa, pb, cf, pc)).first;
          if (it->second) {
            pruned = *it->second;
            break;
          }
        }
        if (pruned) {
          st.seconds_pruning += since(t0);
          ++st.pruned_unreachable;
          ++st.pruned_by_height;
          reject(h, Rejection::pruned_unreachable, *pruned);
          continue;
        }
      }
      // Orientation compatibility: along the rotations h allows next to the region, a PC of h
      // keeps a larger contact with it (contact/README.md, "Orientation filter").
      if (!h.empty())
        if (auto why = orientation_conflict(pa, pb, h, pose.rotation(), dof_s == 0 || fixed_rotation)) {
          st.seconds_pruning += since(t0);
          ++st.pruned_orientation;
          reject(h, Rejection::pruned_orientation, *why);
          continue;
        }
      st.seconds_pruning += since(t0);
      if (st.motion_searches >= options.max_motion_searches || boost::num_vertices(g) >= options.max_states) {
        ++st.budget_stops;
        reject(h, Rejection::budget, "the growth budget ran out before this hypothesis was tried");
        continue;
      }
      ++st.motion_searches;
      t0 = Clock::now();
      if (!start) start.emplace(a, b, pose);  // detect, DOF and touching pairs once per state
      const Relax_result r = relax(*start, h, options.relax);
      st.seconds_motion += since(t0);
      st.certifications += r.stats.certify.calls;
      st.seconds_certifying += r.stats.certify.seconds;
      if (r.status == Relax_status::proved_infeasible) {
        ++st.proved_infeasible;
        reject(h, Rejection::proved_infeasible, r.reason);
        continue;
      }
      if (r.status == Relax_status::not_found) {
        ++st.not_found;
        if (r.out_of_reach) ++st.out_of_reach;
        reject(h, Rejection::not_found, r.reason);
        continue;
      }
      ++st.found;
      Contact_path path = r.path;
      const State_id t = state_for(h, r.reached, g[s].depth + 1, &path);
      if (!boost::edge(s, t, g).second) {
        Contact_transition e;
        e.path = std::move(path);
        boost::add_edge(s, t, e, g);
        if (visitor) visitor->transition_certified(graph, s, t);
      }
    }
    if (visitor) visitor->state_expanded(graph, s);
  }
  st.seconds += since(t_start);
  return root;
}

std::vector<State_id> merge_graphs(const Contact_body& a, const Contact_body& b, Gcr_graph& g1, const Gcr_graph& g2,
                                   Graph_stats* stats) {
  if (g1.hash_a != g2.hash_a || g1.hash_b != g2.hash_b)
    throw Input_error("the two graphs belong to different models ('" + g1.model_a + "', '" + g1.model_b + "' and '" +
                      g2.model_a + "', '" + g2.model_b + "')");
  if (g1.hash_a != model_hash(a.polyhedron()) || g1.hash_b != model_hash(b.polyhedron()))
    throw Input_error("the graphs belong to other models than the ones given");
  Graph_stats local;
  Graph_stats& st = stats ? *stats : local;
  const auto t0 = Clock::now();
  const Detect_memo memo(a, b);
  std::vector<State_id> map(boost::num_vertices(g2.g));
  std::vector<Contact_path> join(boost::num_vertices(g2.g));  // g2 state's pose → mapped state's pose
  const std::size_t n1 = boost::num_vertices(g1.g);
  for (auto v2 : boost::make_iterator_range(boost::vertices(g2.g))) {
    const Contact_state& s2 = g2.g[v2];
    // Only states of g1 as it was: g2's own copies are distinct states of g2.
    Join j = find_join(a, b, g1, s2.cf, s2.pose, st);
    if (j.state && *j.state >= n1) j.state.reset();
    if (j.state) {
      map[v2] = *j.state;
      join[v2] = j.path;
      g1.g[*j.state].seed = g1.g[*j.state].seed || s2.seed;
      g1.g[*j.state].expanded = g1.g[*j.state].expanded || s2.expanded;
      continue;
    }
    Contact_state copy = s2;
    copy.not_joined.clear();
    copy.distinct.clear();
    const State_id v = boost::add_vertex(copy, g1.g);
    map[v2] = v;
    join[v2] = Contact_path{s2.pose, s2.cf, {}};
    mark_pairs(g1, &Contact_state::not_joined, v, j.tried, n1);
    mark_pairs(g1, &Contact_state::distinct, v, j.distinct, n1);
  }
  for (auto v2 : boost::make_iterator_range(boost::vertices(g2.g)))
    for (Same_cf_list list : {&Contact_state::not_joined, &Contact_state::distinct})
      for (auto o : g2.g[v2].*list) {
        auto& l = g1.g[map[v2]].*list;
        if (map[v2] != map[o] && std::find(l.begin(), l.end(), map[o]) == l.end()) l.push_back(map[o]);
      }
  for (auto e : boost::make_iterator_range(boost::edges(g2.g))) {
    const State_id u = map[boost::source(e, g2.g)], w = map[boost::target(e, g2.g)];
    if (u == w || boost::edge(u, w, g1.g).second) continue;
    Contact_transition t = g2.g[e];
    t.path = concatenated(concatenated(reversed(join[boost::source(e, g2.g)]), t.path), join[boost::target(e, g2.g)]);
    boost::add_edge(u, w, t, g1.g);
  }
  for (auto r : g2.rejected) {
    r.from = map[r.from];
    g1.rejected.push_back(std::move(r));
  }
  st.seconds_joining = 0;  // counted below with the rest of the merge's time
  g1.stats += g2.stats;
  g1.stats.joins_tried += st.joins_tried;
  g1.stats.joins_proved += st.joins_proved;
  g1.stats.proved_distinct += st.proved_distinct;
  g1.stats.seconds += since(t0);
  g1.stats.seconds_joining += since(t0);
  return map;
}

Plan plan(const Contact_body& a, const Contact_body& b, const Gcr_graph& graph, State_id from, State_id to) {
  if (graph.hash_a != model_hash(a.polyhedron()) || graph.hash_b != model_hash(b.polyhedron()))
    throw Input_error("the graph belongs to other models ('" + graph.model_a + "', '" + graph.model_b + "')");
  const auto& g = graph.g;
  const std::size_t n = boost::num_vertices(g);
  if (from >= n || to >= n)
    throw Input_error("no state " + std::to_string(from >= n ? from : to) + " in the graph (it has " +
                      std::to_string(n) + " states)");
  using U = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                  boost::property<boost::edge_weight_t, int>>;
  U u(n);
  for (auto e : boost::make_iterator_range(boost::edges(g))) boost::add_edge(boost::source(e, g), boost::target(e, g), 1, u);
  std::vector<std::size_t> pred(n);
  std::vector<int> dist(n);
  boost::dijkstra_shortest_paths(u, from, boost::predecessor_map(pred.data()).distance_map(dist.data()));
  Plan out;
  if (from != to && pred[to] == to) {
    out.reason = "no sequence of states joins state " + std::to_string(from) + " to state " + std::to_string(to) +
                 " in this graph";
    return out;
  }
  out.found = true;
  for (std::size_t v = to;; v = pred[v]) {
    out.states.push_back(v);
    if (v == from) break;
  }
  std::reverse(out.states.begin(), out.states.end());
  out.path = Contact_path{g[from].pose, g[from].cf, {}};
  for (std::size_t k = 0; k + 1 < out.states.size(); ++k) {
    const State_id x = out.states[k], y = out.states[k + 1];
    auto fwd = boost::edge(x, y, g);
    out.path = fwd.second ? concatenated(out.path, g[fwd.first].path)
                          : concatenated(out.path, reversed(g[boost::edge(y, x, g).first].path));
  }
  const Certify_result c = certify(a, b, out.path);
  out.certified = c.certified;
  if (!c.certified) out.reason = "the concatenated motion does not certify: " + c.violation->message;
  return out;
}

std::string summary(const Gcr_graph& graph) {
  const auto& g = graph.g;
  std::map<int, std::size_t> by_dof, by_pcs;
  std::map<Contact_formation, std::size_t> cfs;
  std::size_t seeds = 0, not_joined = 0, expanded = 0, distinct = 0;
  for (auto v : boost::make_iterator_range(boost::vertices(g))) {
    expanded += g[v].expanded ? 1 : 0;
    ++by_dof[g[v].dof];
    ++by_pcs[static_cast<int>(g[v].cf.size())];
    ++cfs[g[v].cf];
    seeds += g[v].seed ? 1 : 0;
    not_joined += g[v].not_joined.empty() ? 0 : 1;
    distinct += g[v].distinct.empty() ? 0 : 1;
  }
  std::size_t multi = 0;
  for (const auto& [cf, k] : cfs) multi += k > 1 ? 1 : 0;
  const Graph_stats& s = graph.stats;
  std::ostringstream o;
  o << "GCR graph of A = " << graph.model_a << ", B = " << graph.model_b << "\n";
  o << "  states " << boost::num_vertices(g) << " (" << seeds << " seed" << (seeds == 1 ? "" : "s") << "), CFs "
    << cfs.size() << " (" << multi << " with several states: " << distinct << " states proved distinct regions, "
    << not_joined << " marked not joined), edges "
    << boost::num_edges(g) << "\n";
  o << "  states expanded " << expanded << " of " << boost::num_vertices(g);
  if (expanded < boost::num_vertices(g)) o << " (the others are beyond a budget: the graph is partial)";
  if (graph.stats.states_over_hypothesis_limit > 0)
    o << "; " << graph.stats.states_over_hypothesis_limit << " with too many LCN CFs to enumerate";
  o << "\n";
  o << "  states by DOF:";
  for (const auto& [d, k] : by_dof) o << "  " << d << ": " << k;
  o << "\n  states by PC count:";
  for (const auto& [p, k] : by_pcs) o << "  " << p << ": " << k;
  o << "\n  hypotheses " << s.hypotheses << ": pruned "
    << (s.pruned_convexity + s.pruned_isolated + s.pruned_unreachable + s.pruned_orientation) << " (convexity "
    << s.pruned_convexity << ", isolated region " << s.pruned_isolated << ", unreachable " << s.pruned_unreachable
    << " (" << s.pruned_by_height << " by kept contacts' heights, the rest by " << s.element_lps
    << " exact LPs), orientation " << s.pruned_orientation << "), motion searches "
    << s.motion_searches
    << " (found " << s.found << ", proved infeasible " << s.proved_infeasible << ", not found " << s.not_found
    << ", " << s.out_of_reach << " of them out of the search's reach"
    << "), not tried (budget) " << s.budget_stops << "\n";
  o << "  identity checks " << s.joins_tried << " (joined " << s.joins_proved << "), proved distinct without a check "
    << s.proved_distinct << "\n";
  char t[240];
  std::snprintf(t, sizeof t,
                "  time %.3f s (pruning %.3f s, motion search %.3f s, joining %.3f s; of the last two, %llu "
                "certifications %.3f s)\n",
                s.seconds, s.seconds_pruning, s.seconds_motion, s.seconds_joining,
                static_cast<unsigned long long>(s.certifications), s.seconds_certifying);
  o << t;
  return o.str();
}

}  // namespace cstate
