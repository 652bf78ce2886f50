// The CF-compliant roadmap (roadmap.hpp; contact/README.md, "Roadmap"). Doubles appear only
// in the distance that orders the candidate pairs; every edge is a connect() path that
// certify() accepted, and every returned path is certified again.
#include "cstate/contact/roadmap.hpp"

#include "cstate/contact/relax.hpp"
#include "cstate/kernel/error.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/connected_components.hpp>
#include <boost/graph/incremental_components.hpp>
#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

namespace cstate {
namespace {

// ---- the graph ----------------------------------------------------------------------------

struct Roadmap_node {
  Pose pose;
  std::array<double, 7> key{};  // unit quaternion (w, x, y, z) and translation, in doubles
};
struct Roadmap_edge {
  Contact_path path;        // certified, from node `source` to the other end
  std::size_t source = 0;
};
using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, Roadmap_node, Roadmap_edge>;
using Node_id = boost::graph_traits<Graph>::vertex_descriptor;

// splitmix64: a seed per sampling call, fixed by the standard-free arithmetic below.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

std::array<double, 7> key_of(const Pose& p) {
  std::array<double, 7> k{};
  const Quaternion& q = p.rotation();
  double n = 0;
  for (int i = 0; i < 4; ++i) {
    k[static_cast<std::size_t>(i)] = to_double(Rational(q[i]));
    n += k[static_cast<std::size_t>(i)] * k[static_cast<std::size_t>(i)];
  }
  n = std::sqrt(n);
  for (int i = 0; i < 4; ++i) k[static_cast<std::size_t>(i)] /= n;
  for (int c = 0; c < 3; ++c) k[static_cast<std::size_t>(4 + c)] = to_double(p.translation()[c]);
  return k;
}

// |Δt| + L·θ, θ the angle between the rotations (q and −q are one rotation), L a length of
// A. A proposal only: it orders the pairs that connect() is asked to join.
double distance(const std::array<double, 7>& p, const std::array<double, 7>& q, double length) {
  double dot = 0, dt = 0;
  for (std::size_t i = 0; i < 4; ++i) dot += p[i] * q[i];
  for (std::size_t i = 4; i < 7; ++i) dt += (p[i] - q[i]) * (p[i] - q[i]);
  const double c = std::min(1.0, std::fabs(dot));
  return std::sqrt(dt) + length * 2 * std::acos(c);
}

// Half the diagonal of A's bounding box, in doubles.
double body_length(const Polyhedron& a) {
  std::array<double, 3> lo{}, hi{};
  bool first = true;
  for (const auto& v : a.vertices())
    for (int c = 0; c < 3; ++c) {
      const double x = to_double(v.point[c]);
      const auto i = static_cast<std::size_t>(c);
      if (first || x < lo[i]) lo[i] = x;
      if (first || x > hi[i]) hi[i] = x;
      if (c == 2) first = false;
    }
  double d = 0;
  for (std::size_t i = 0; i < 3; ++i) d += (hi[i] - lo[i]) * (hi[i] - lo[i]);
  return std::sqrt(d) / 2;
}

// ---- the roadmap builder ------------------------------------------------------------------

class Roadmap {
 public:
  Roadmap(const Contact_body& a, const Contact_body& b, const Contact_formation& cf, const Roadmap_options& o,
          std::size_t capacity, Roadmap_stats& stats)
      : a_(a), b_(b), cf_(cf), o_(o), stats_(stats), length_(body_length(a.polyhedron())), rank_(capacity),
        parent_(capacity), sets_(rank_.data(), parent_.data()) {}

  std::size_t size() const { return boost::num_vertices(g_); }
  bool full() const { return size() >= rank_.size(); }
  bool edges_left() const { return stats_.edges_tried < o_.max_edge_attempts; }
  const Pose& pose(Node_id v) const { return g_[v].pose; }
  bool joined(Node_id u, Node_id v) { return boost::same_component(u, v, sets_); }

  bool contains(const Pose& p) const {
    for (Node_id v = 0; v < size(); ++v)
      if (g_[v].pose == p) return true;
    return false;
  }

  // A node without edges (its own component).
  Node_id add(const Pose& p) {
    if (full()) throw Internal_error("roadmap: more nodes than reserved");
    const Node_id v = boost::add_vertex(Roadmap_node{p, key_of(p)}, g_);
    sets_.make_set(v);
    return v;
  }

  // One connect() attempt between u and v (counted); keeps the edge when it certifies and
  // ends exactly at v.
  bool try_edge(Node_id u, Node_id v) {
    tried_.insert(std::minmax(u, v));
    ++stats_.edges_tried;
    Connect_options local;  // the local planner: no detours (the samples are the detours)
    local.waypoints = false;
    Connect_result r = connect(a_, b_, g_[u].pose, g_[v].pose, local);
    stats_.certify += r.stats;
    if (!r.found) return false;
    if (r.path.start != g_[u].pose || segment_start_poses(r.path).back() != g_[v].pose) return false;
    for (const auto& s : r.path.segments)
      if (s.cf != cf_ || s.final_cf() != cf_) return false;
    boost::add_edge(u, v, Roadmap_edge{std::move(r.path), u}, g_);
    sets_.union_set(u, v);
    ++stats_.edges_certified;
    return true;
  }

  // The new node v tries its k nearest nodes in other components (nearest first; a node
  // joined to v meanwhile, or a pair tried before, is skipped). Stops when `done()` holds or the edge budget ends.
  template <class Done>
  void connect_new(Node_id v, Done done) {
    std::vector<std::pair<double, Node_id>> near;
    for (Node_id u = 0; u < size(); ++u)
      if (u != v) near.emplace_back(distance(g_[u].key, g_[v].key, length_), u);
    std::sort(near.begin(), near.end());
    std::size_t tried = 0;
    for (const auto& [d, u] : near) {
      if (tried >= o_.neighbours || done() || !edges_left()) break;
      if (joined(u, v) || tried_.count(std::minmax(u, v))) continue;
      ++tried;
      try_edge(u, v);
    }
  }

  // The bridge pass: pairs (u, v) not tried yet, of different components that both hold a
  // node of `relevant` (a predicate on a component representative), nearest first, until
  // `done()` or the edge budget ends.
  template <class Relevant, class Done>
  void bridge(Relevant relevant, Done done) {
    std::vector<std::pair<double, std::pair<Node_id, Node_id>>> pairs;
    for (Node_id u = 0; u < size(); ++u)
      for (Node_id v = u + 1; v < size(); ++v)
        if (!joined(u, v) && !tried_.count({u, v}) && relevant(sets_.find_set(u)) && relevant(sets_.find_set(v)))
          pairs.push_back({distance(g_[u].key, g_[v].key, length_), {u, v}});
    std::sort(pairs.begin(), pairs.end());
    for (const auto& [d, uv] : pairs) {
      if (done() || !edges_left()) break;
      if (!joined(uv.first, uv.second)) try_edge(uv.first, uv.second);
    }
  }

  Node_id find(Node_id v) { return sets_.find_set(v); }

  std::size_t components() {
    std::size_t n = 0;
    for (Node_id v = 0; v < size(); ++v)
      if (sets_.find_set(v) == v) ++n;
    return n;
  }

  // boost::connected_components over the roadmap (agrees with the incremental sets).
  std::vector<std::size_t> component_labels() const {
    std::vector<std::size_t> c(size());
    if (!c.empty()) boost::connected_components(g_, c.data());
    return c;
  }

  // The path from u to v along the breadth-first tree from u (u and v joined): the edges'
  // paths in order, each reversed() where it is used against its direction, concatenated,
  // certified end to end.
  Contact_path path(Node_id u, Node_id v) {
    std::vector<Node_id> pred(size());
    for (Node_id x = 0; x < size(); ++x) pred[x] = x;
    boost::breadth_first_search(
        g_, u, boost::visitor(boost::make_bfs_visitor(boost::record_predecessors(pred.data(), boost::on_tree_edge()))));
    std::vector<Node_id> nodes{v};
    while (nodes.back() != u) {
      const Node_id p = pred[nodes.back()];
      if (p == nodes.back()) throw Internal_error("roadmap: joined nodes without a path");
      nodes.push_back(p);
    }
    std::reverse(nodes.begin(), nodes.end());
    Contact_path out;
    out.start = g_[u].pose;
    out.start_cf = cf_;
    for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
      const auto [e, ok] = boost::edge(nodes[i], nodes[i + 1], g_);
      if (!ok) throw Internal_error("roadmap: a tree edge is missing");
      const Roadmap_edge& re = g_[e];
      const Contact_path piece = re.source == nodes[i] ? re.path : reversed(re.path);
      out.segments.insert(out.segments.end(), piece.segments.begin(), piece.segments.end());
    }
    const Certify_result c = certify(a_, b_, out, &stats_.certify);
    if (!c.certified)
      throw Internal_error("roadmap: a concatenation of certified edges does not certify: " + c.violation->message);
    if (segment_start_poses(out).back() != g_[v].pose) throw Internal_error("roadmap: the path ends elsewhere");
    return out;
  }

  // sample_cf_near from node `root`, call number `call`: the new distinct samples.
  std::vector<Pose> sample(Node_id root, std::uint64_t call, std::size_t count) {
    Sample_options so = o_.sampling;
    so.seed = mix(o_.seed ^ mix(call));
    so.count = count;
    ++stats_.sample_calls;
    const Sample_result r = sample_cf_near(a_, b_, cf_, g_[root].pose, so);
    std::vector<Pose> out;
    for (const auto& p : r.samples)
      if (!contains(p) && std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
    return out;
  }

 private:

  const Contact_body& a_;
  const Contact_body& b_;
  const Contact_formation& cf_;
  const Roadmap_options& o_;
  Roadmap_stats& stats_;
  double length_;
  Graph g_;
  std::set<std::pair<Node_id, Node_id>> tried_;  // (min, max): pairs given to connect()
  std::vector<std::size_t> rank_;
  std::vector<Node_id> parent_;
  boost::disjoint_sets<std::size_t*, Node_id*> sets_;
};

// Grows the roadmap from `roots` (nodes 0 .. roots − 1): rounds of sample_cf_near, one call
// per root and round, the new samples inserted interleaved, each connected to its nearest
// nodes; then the bridge pass. Returns why it stopped when `done()` does not hold.
template <class Relevant, class Done>
std::string grow(Roadmap& rm, std::size_t roots, const Roadmap_options& o, Roadmap_stats& stats, Relevant relevant,
                 Done done) {
  const std::size_t batch = std::max<std::size_t>(1, o.samples_per_round);
  std::uint64_t call = 0;
  bool dry = false;
  while (!done() && rm.edges_left() && stats.samples < o.max_samples && !dry) {
    std::vector<std::vector<Pose>> fresh(roots);
    std::size_t got = 0;
    for (std::size_t r = 0; r < roots && stats.samples + got < o.max_samples; ++r) {
      fresh[r] = rm.sample(r, call++, std::min(batch, o.max_samples - stats.samples - got));
      got += fresh[r].size();
    }
    dry = got == 0;
    for (std::size_t i = 0; !done() && rm.edges_left(); ++i) {
      bool any = false;
      for (std::size_t r = 0; r < roots && !done() && rm.edges_left(); ++r) {
        if (i >= fresh[r].size()) continue;
        any = true;
        if (rm.contains(fresh[r][i]) || rm.full()) continue;
        const Node_id v = rm.add(fresh[r][i]);
        ++stats.samples;
        rm.connect_new(v, done);
      }
      if (!any) break;
    }
  }
  if (!done() && rm.edges_left()) rm.bridge(relevant, done);
  if (done()) return {};
  std::string why;
  if (!rm.edges_left()) why = "the edge budget ran out (" + std::to_string(o.max_edge_attempts) + " connect() attempts)";
  else if (dry) why = "sample_cf_near gave no new samples";
  else why = "the sample budget ran out (" + std::to_string(o.max_samples) + " samples) and the bridge pass found no edge";
  return why + "; " + std::to_string(stats.samples) + " samples, " + std::to_string(stats.edges_tried) +
         " edges tried, " + std::to_string(stats.edges_certified) + " certified";
}

std::string state_text(const Detect_result& d) { return to_string(Path_state{d.status, d.cf}); }

}  // namespace

const char* to_string(Roadmap_status s) {
  switch (s) {
    case Roadmap_status::found: return "found";
    case Roadmap_status::not_found_within_budget: return "not_found_within_budget";
  }
  return "?";
}

Roadmap_result plan_in_cf(const Contact_body& a, const Contact_body& b, const Pose& from, const Pose& to,
                          const Roadmap_options& options) {
  const Detect_result d0 = detect(a, b, from), d1 = detect(a, b, to);
  if (d0.status != Detect_status::contact || d1.status != Detect_status::contact || d0.cf != d1.cf)
    throw Input_error("plan_in_cf: both poses must be in contact with one CF; 'from' is in '" + state_text(d0) +
                      "', 'to' is in '" + state_text(d1) + "'");
  const Contact_formation& cf = d0.cf;
  Roadmap_result out;
  Roadmap_stats& st = out.stats;
  Roadmap rm(a, b, cf, options, 2 + options.max_samples, st);
  const Node_id s = rm.add(from), t = from == to ? s : rm.add(to);
  auto done = [&] { return rm.joined(s, t); };
  std::string why;
  if (!done()) {
    if (!rm.edges_left()) {
      why = "the edge budget is 0: not even the straight line was tried";
    } else if (rm.try_edge(s, t)) {
      st.straight_line = true;
    } else {
      why = grow(
          rm, 2, options, st, [&](Node_id rep) { return rep == rm.find(s) || rep == rm.find(t); }, done);
    }
  }
  st.components = rm.components();
  if (!done()) {
    out.status = Roadmap_status::not_found_within_budget;
    out.reason = "'from' and 'to' are not joined within budget: " + why;
    return out;
  }
  out.status = Roadmap_status::found;
  out.path = rm.path(s, t);
  return out;
}

Cf_regions_result cf_regions(const Contact_body& a, const Contact_body& b, const Contact_formation& cf,
                             const std::vector<Pose>& poses, const Roadmap_options& options) {
  if (cf.empty()) throw Precondition_error("cf_regions: the CF is empty (a roadmap in a CF needs contact)");
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Detect_result d = detect(a, b, poses[i]);
    if (d.status != Detect_status::contact || d.cf != cf)
      throw Input_error("cf_regions: pose " + std::to_string(i) + " ('" + to_string(poses[i]) + "') is in '" +
                        state_text(d) + "', not in '" + to_string(cf) + "'");
  }
  Cf_regions_result out;
  Roadmap_stats& st = out.stats;
  Roadmap rm(a, b, cf, options, poses.size() + options.max_samples, st);
  // node[i]: the roadmap node of poses[i] (repeated poses share one).
  std::vector<Node_id> node(poses.size());
  std::vector<Node_id> roots;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const auto same = std::find(poses.begin(), poses.begin() + static_cast<long>(i), poses[i]);
    if (same != poses.begin() + static_cast<long>(i)) {
      node[i] = node[static_cast<std::size_t>(same - poses.begin())];
      continue;
    }
    node[i] = rm.add(poses[i]);
    roots.push_back(node[i]);
  }
  auto done = [&] {
    for (std::size_t i = 1; i < node.size(); ++i)
      if (!rm.joined(node[0], node[i])) return false;
    return true;
  };
  auto relevant = [&](Node_id rep) {
    return std::any_of(roots.begin(), roots.end(), [&](Node_id r) { return rm.find(r) == rep; });
  };
  // The given poses first, each against the earlier ones; then the samples.
  for (std::size_t i = 1; i < roots.size() && !done() && rm.edges_left(); ++i) rm.connect_new(roots[i], done);
  if (!done()) grow(rm, roots.size(), options, st, relevant, done);
  st.components = rm.components();
  const std::vector<std::size_t> comp = rm.component_labels();
  std::vector<std::size_t> first_of;  // component -> first pose index with it
  std::vector<std::size_t> comp_of_label;
  out.label.resize(poses.size());
  out.joins.resize(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const std::size_t c = comp[node[i]];
    const auto it = std::find(comp_of_label.begin(), comp_of_label.end(), c);
    if (it == comp_of_label.end()) {
      out.label[i] = comp_of_label.size();
      comp_of_label.push_back(c);
      first_of.push_back(i);
      continue;
    }
    out.label[i] = static_cast<std::size_t>(it - comp_of_label.begin());
    const Node_id r = node[first_of[out.label[i]]];
    if (r == node[i]) {
      Contact_path p;  // the same pose twice: the empty path
      p.start = poses[i];
      p.start_cf = cf;
      out.joins[i] = std::move(p);
    } else {
      out.joins[i] = rm.path(r, node[i]);
    }
  }
  out.labels = comp_of_label.size();
  return out;
}

}  // namespace cstate
