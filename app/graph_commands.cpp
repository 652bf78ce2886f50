// app/graph_commands.cpp — contact state graphs: gcr, grow, merge, plan.
#include "cli.hpp"

#include "cstate/contact/io/json.hpp"
#include "cstate/graph/gcr.hpp"
#include "cstate/graph/io.hpp"
#include "cstate/kernel/error.hpp"
#include "cstate/kernel/read_polyhedron.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <unistd.h>

namespace cstate::cli {
namespace {

using nlohmann::json;


// Progress on stderr for runs longer than a second (one line, rewritten).
class Progress : public Gcr_visitor {
 public:
  void state_expanded(const Gcr_graph& g, State_id) override {
    ++expanded_;
    const auto now = std::chrono::steady_clock::now();
    // On a terminal one line rewritten twice a second; in a log a line every 5 s.
    const auto every = tty_ ? std::chrono::milliseconds(500) : std::chrono::milliseconds(5000);
    if (now - start_ < std::chrono::seconds(1) || now - last_ < every) return;
    last_ = now;
    std::cerr << (tty_ ? "\r" : "") << "cstate: " << boost::num_vertices(g.g) << " states, " << expanded_
              << " expanded, " << g.stats.motion_searches << " motion searches" << (tty_ ? "" : "\n") << std::flush;
    shown_ = true;
  }
  ~Progress() override {
    if (shown_ && tty_) std::cerr << "\n";
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_ = start_;
  std::size_t expanded_ = 0;
  bool shown_ = false;
  bool tty_ = ::isatty(2) != 0;
};

struct Outputs {
  std::string json_out, graphml, dot, svg;
  bool quiet = false;
};

void add_outputs(CLI::App* sub, Outputs& o) {
  sub->add_option("-o,--output", o.json_out, "Write the graph as cstate-graph/1 JSON")->required();
  sub->add_option("--graphml", o.graphml, "Also write GraphML (networkx reads it)");
  sub->add_option("--dot", o.dot, "Also write graphviz DOT");
  sub->add_option("--svg", o.svg, "Also draw the graph as SVG (graphviz dot)");
  sub->add_flag("-q,--quiet", o.quiet, "Do not print the summary");
}

// Every output is produced first, then written (each through a temporary file).
void write_outputs(const Gcr_graph& g, const Outputs& o) {
  const std::string text = to_json(g).dump(1) + "\n";
  const std::string graphml = o.graphml.empty() ? "" : to_graphml(g);
  const std::string dot = o.dot.empty() ? "" : to_dot(g);
  const std::string svg = o.svg.empty() ? "" : to_svg(g);
  write_file_atomically(o.json_out, text);
  if (!o.graphml.empty()) write_file_atomically(o.graphml, graphml);
  if (!o.dot.empty()) write_file_atomically(o.dot, dot);
  if (!o.svg.empty()) write_file_atomically(o.svg, svg);
  if (!o.quiet) emit(summary(g));
}

struct Gcr_cli {
  std::string a, b, seed, graph_in;
  Outputs out;
  std::size_t max_states = 2000, max_searches = 100000;
  int max_depth = -1;
  int shortenings = 12, targets = 12;
  int roadmap_edges = 0, roadmap_samples = 8;
  std::uint64_t rng = 1;
};

Gcr_options options_of(const Gcr_cli& o) {
  Gcr_options opt;
  opt.max_states = o.max_states;
  opt.max_motion_searches = o.max_searches;
  if (o.max_depth >= 0) opt.max_depth = o.max_depth;
  opt.relax.max_shortenings = o.shortenings;
  opt.relax.reconfiguration_targets = o.targets;
  opt.relax.seed = o.rng;
  opt.join_roadmap_edges = static_cast<std::size_t>(o.roadmap_edges);
  opt.join_roadmap_samples = static_cast<std::size_t>(o.roadmap_samples);
  return opt;
}

int run_gcr(const Gcr_cli& o) {
  const Pose seed = parse_pose(o.seed);
  const Contact_body a(read_polyhedron(o.a)), b(read_polyhedron(o.b));
  Gcr_graph g;
  {
    Progress progress;  // ends its line before the summary
    grow_gcr(a, b, seed, g, options_of(o), &progress);
  }
  write_outputs(g, o.out);
  return 0;
}

int run_grow(const Gcr_cli& o) {
  const Pose seed = parse_pose(o.seed);
  const Contact_body a(read_polyhedron(o.a)), b(read_polyhedron(o.b));
  Gcr_graph g = gcr_graph_from_json(read_json_file(o.graph_in), o.graph_in, &a.polyhedron(), &b.polyhedron());
  {
    Progress progress;
    grow_gcr(a, b, seed, g, options_of(o), &progress);
  }
  write_outputs(g, o.out);
  return 0;
}

struct Merge_cli {
  std::string a, b, g1, g2;
  Outputs out;
};

int run_merge(const Merge_cli& o) {
  const Contact_body a(read_polyhedron(o.a)), b(read_polyhedron(o.b));
  Gcr_graph g1 = gcr_graph_from_json(read_json_file(o.g1), o.g1, &a.polyhedron(), &b.polyhedron());
  const Gcr_graph g2 = gcr_graph_from_json(read_json_file(o.g2), o.g2, &a.polyhedron(), &b.polyhedron());
  merge_graphs(a, b, g1, g2);
  write_outputs(g1, o.out);
  return 0;
}

struct Plan_cli {
  std::string a, b, graph, out;
  std::size_t from = 0, to = 0;
  bool json_flag = false;
};

int run_plan(const Plan_cli& o) {
  const Contact_body a(read_polyhedron(o.a)), b(read_polyhedron(o.b));
  const Gcr_graph g = gcr_graph_from_json(read_json_file(o.graph), o.graph, &a.polyhedron(), &b.polyhedron());
  const Plan p = plan(a, b, g, o.from, o.to);
  json j = {{"result", p.found ? (p.certified ? "found" : "failed") : "not_found"}};
  if (p.found) {
    j["states"] = p.states;
    j["certified"] = p.certified;
    j["path"] = to_json(p.path);
  }
  if (!p.reason.empty()) j["reason"] = p.reason;
  if (!o.out.empty() && p.found) write_file_atomically(o.out, to_json(p.path).dump(1) + "\n");
  std::ostringstream s;
  if (o.json_flag) {
    s << j.dump() << "\n";
  } else if (p.found) {
    s << (p.certified ? "found" : "failed") << ": " << p.states.size() << " states";
    for (auto v : p.states) s << (v == p.states.front() ? " " : " -> ") << v << " (" << to_string(g.g[v].cf) << ")";
    s << "; " << p.path.segments.size() << " segments" << (p.certified ? ", certified end to end" : "") << "\n";
    if (!p.reason.empty()) s << p.reason << "\n";
  } else {
    s << "not_found: " << p.reason << "\n";
  }
  emit(s.str());
  return 0;
}

}  // namespace

void add_graph_commands(CLI::App& app, Registry& out) {
  auto budgets = [](CLI::App* c, Gcr_cli& o) {
    c->add_option("--max-states", o.max_states, "Budget: states discovered")->capture_default_str();
    c->add_option("--max-motion-searches", o.max_searches, "Budget: relax() calls")->capture_default_str();
    c->add_option("--max-depth", o.max_depth,
                  "Budget: expand only states fewer than this many relaxations from a seed (default: no limit)")
        ->check(CLI::Range(0, 1000000));
    c->add_option("--max-shortenings", o.shortenings, "Budget per motion search: shorter segments tried")
        ->capture_default_str()
        ->check(CLI::Range(0, 1000));
    c->add_option("--reconfiguration-targets", o.targets, "Budget per motion search: reconfiguration poses")
        ->capture_default_str()
        ->check(CLI::Range(0, 100000));
    c->add_option("--seed-rng", o.rng, "Seed of the random reconfiguration targets")->capture_default_str();
    c->add_option("--join-roadmap-edges", o.roadmap_edges,
                  "Budget per failed identity check: connect() calls of a CF-compliant roadmap between the two poses "
                  "(0: none)")
        ->capture_default_str()
        ->check(CLI::Range(0, 100000));
    c->add_option("--join-roadmap-samples", o.roadmap_samples, "Budget per failed identity check: the roadmap's samples")
        ->capture_default_str()
        ->check(CLI::Range(1, 100000));
  };
  {
    auto o = std::make_shared<Gcr_cli>();
    auto* c = app.add_subcommand("gcr", "Grow the GCR graph of a seed contact state (Xiao & Ji 3.1)");
    add_models(c, o->a, o->b);
    c->add_option("--seed", o->seed, "Seed pose \"q=W,X,Y,Z t=X,Y,Z\" (A in contact)")->required();
    add_outputs(c, o->out);
    budgets(c, *o);
    out.push_back({c, [o] { return run_gcr(*o); }});
  }
  {
    auto o = std::make_shared<Gcr_cli>();
    auto* c = app.add_subcommand("grow", "Grow a GCR graph from a new seed into an existing graph (sequential merge)");
    add_models(c, o->a, o->b);
    c->add_option("graph", o->graph_in, "An existing cstate-graph/1 file of the same models")->required();
    c->add_option("--seed", o->seed, "Seed pose (A in contact)")->required();
    add_outputs(c, o->out);
    budgets(c, *o);
    out.push_back({c, [o] { return run_grow(*o); }});
  }
  {
    auto o = std::make_shared<Merge_cli>();
    auto* c = app.add_subcommand("merge", "Merge two GCR graphs of the same models (states joined by certified paths)");
    add_models(c, o->a, o->b);
    c->add_option("g1", o->g1, "cstate-graph/1 file")->required();
    c->add_option("g2", o->g2, "cstate-graph/1 file")->required();
    add_outputs(c, o->out);
    out.push_back({c, [o] { return run_merge(*o); }});
  }
  {
    auto o = std::make_shared<Plan_cli>();
    auto* c = app.add_subcommand("plan", "Shortest contact-state sequence between two states and its certified motion");
    add_models(c, o->a, o->b);
    c->add_option("graph", o->graph, "cstate-graph/1 file")->required();
    c->add_option("--from", o->from, "State id")->required();
    c->add_option("--to", o->to, "State id")->required();
    c->add_option("-o,--output", o->out, "Write the global motion (cstate-path/1)");
    c->add_flag("--json", o->json_flag, "Print {\"result\", \"states\", \"certified\", \"path\"}");
    out.push_back({c, [o] { return run_plan(*o); }});
  }
}

}  // namespace cstate::cli
