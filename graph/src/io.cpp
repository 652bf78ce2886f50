// Exports of GCR graphs (io.hpp).
#include "cstate/graph/io.hpp"

#include "cstate/contact/io/json.hpp"
#include "cstate/kernel/error.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace cstate {
namespace {

std::string at(std::string_view where) { return std::string(where) + ": "; }

const nlohmann::json& member(const nlohmann::json& j, const char* key, std::string_view where) {
  if (!j.is_object()) throw Input_error(at(where) + "expected an object, got " + excerpt(j.dump()));
  auto it = j.find(key);
  if (it == j.end()) throw Input_error(at(where) + "missing \"" + key + "\"");
  return *it;
}

std::size_t index_of(const nlohmann::json& j, std::string_view where, std::size_t n) {
  if (!j.is_number_integer() || j.get<long long>() < 0)
    throw Input_error(at(where) + "expected a state id (a number >= 0), got " + excerpt(j.dump()));
  const auto v = static_cast<std::size_t>(j.get<long long>());
  if (v >= n) throw Input_error(at(where) + "no state " + std::to_string(v) + " (the graph has " + std::to_string(n) + ")");
  return v;
}

std::string xml(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string dot_label(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o;
}

}  // namespace

nlohmann::json to_json(const Gcr_graph& graph) {
  using nlohmann::json;
  const auto& g = graph.g;
  json nodes = json::array(), edges = json::array(), rejected = json::array();
  for (auto v : boost::make_iterator_range(boost::vertices(g))) {
    const Contact_state& s = g[v];
    const json nj(s.not_joined), ds(s.distinct);
    nodes.push_back({{"id", v},
                     {"cf", to_json(s.cf)},
                     {"text", to_string(s.cf)},
                     {"pose", to_json(s.pose)},
                     {"dof", s.dof},
                     {"seed", s.seed},
                     {"depth", s.depth},
                     {"expanded", s.expanded},
                     {"not_joined", nj},
                     {"distinct", ds}});
  }
  for (auto e : boost::make_iterator_range(boost::edges(g))) {
    json j = json::object();
    j["from"] = boost::source(e, g);
    j["to"] = boost::target(e, g);
    j["relation"] = to_string(g[e].relation);
    j["path"] = to_json(g[e].path);
    edges.push_back(std::move(j));
  }
  // Objects are filled member by member and moved in: a braced list would copy every
  // sub-object (its elements are const), and the rejected hypotheses run to tens of thousands.
  rejected.get_ref<json::array_t&>().reserve(graph.rejected.size());
  for (const auto& r : graph.rejected) {
    json j = json::object();
    j["from"] = r.from;
    j["cf"] = to_json(r.cf);
    j["text"] = to_string(r.cf);
    j["reason"] = to_string(r.reason);
    j["why"] = r.why;
    rejected.push_back(std::move(j));
  }
  const Graph_stats& s = graph.stats;
  json stats = {{"hypotheses", s.hypotheses},
                {"pruned_convexity", s.pruned_convexity},
                {"pruned_isolated", s.pruned_isolated},
                {"pruned_unreachable", s.pruned_unreachable},
                {"pruned_by_height", s.pruned_by_height},
                {"pruned_orientation", s.pruned_orientation},
                {"element_lps", s.element_lps},
                {"certifications", s.certifications},
                {"motion_searches", s.motion_searches},
                {"found", s.found},
                {"proved_infeasible", s.proved_infeasible},
                {"not_found", s.not_found},
                {"out_of_reach", s.out_of_reach},
                {"budget_stops", s.budget_stops},
                {"states_over_hypothesis_limit", s.states_over_hypothesis_limit},
                {"joins_tried", s.joins_tried},
                {"joins_proved", s.joins_proved},
                {"proved_distinct", s.proved_distinct}};
  // Times stay out of the file (the summary prints them): the same input gives the same bytes.
  json out = json::object();
  out["format"] = "cstate-graph/1";
  out["models"] = {{"a", {{"name", graph.model_a}, {"hash", graph.hash_a}}}, {"b", {{"name", graph.model_b}, {"hash", graph.hash_b}}}};
  out["nodes"] = std::move(nodes);
  out["edges"] = std::move(edges);
  out["rejected"] = std::move(rejected);
  out["stats"] = std::move(stats);
  return out;
}

Gcr_graph gcr_graph_from_json(const nlohmann::json& j, std::string_view where, const Polyhedron* a, const Polyhedron* b) {
  const std::string w(where);
  const auto& fmt = member(j, "format", w);
  if (!fmt.is_string() || fmt.get<std::string>() != "cstate-graph/1")
    throw Input_error(at(w + ".format") + "expected \"cstate-graph/1\", got " + excerpt(fmt.dump()));
  Gcr_graph out;
  const auto& models = member(j, "models", w);
  auto text = [&](const nlohmann::json& x, const std::string& ww) {
    if (!x.is_string()) throw Input_error(at(ww) + "expected a string, got " + excerpt(x.dump()));
    return x.get<std::string>();
  };
  out.model_a = text(member(member(models, "a", w + ".models"), "name", w + ".models.a"), w + ".models.a.name");
  out.hash_a = text(member(member(models, "a", w + ".models"), "hash", w + ".models.a"), w + ".models.a.hash");
  out.model_b = text(member(member(models, "b", w + ".models"), "name", w + ".models.b"), w + ".models.b.name");
  out.hash_b = text(member(member(models, "b", w + ".models"), "hash", w + ".models.b"), w + ".models.b.hash");
  const auto& nodes = member(j, "nodes", w);
  if (!nodes.is_array()) throw Input_error(at(w + ".nodes") + "expected an array");
  const std::size_t n = nodes.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::string wn = w + ".nodes[" + std::to_string(i) + "]";
    const auto& x = nodes[i];
    if (index_of(member(x, "id", wn), wn + ".id", n) != i) throw Input_error(at(wn + ".id") + "ids must be 0, 1, 2, ... in order");
    Contact_state s;
    s.cf = contact_formation_from_json(member(x, "cf", wn), wn + ".cf", a, b);
    s.pose = pose_from_json(member(x, "pose", wn), wn + ".pose");
    const auto& d = member(x, "dof", wn);
    if (!d.is_number_integer() || d.get<int>() < 0 || d.get<int>() > 6) throw Input_error(at(wn + ".dof") + "expected 0..6");
    s.dof = d.get<int>();
    auto flag = [&](const char* key) {
      if (!x.contains(key)) return false;
      if (!x[key].is_boolean()) throw Input_error(at(wn + "." + key) + "expected true or false");
      return x[key].get<bool>();
    };
    s.seed = flag("seed");
    s.expanded = flag("expanded");
    if (x.contains("depth") && x["depth"].is_number_integer()) s.depth = x["depth"].get<int>();
    auto ids = [&](const char* key, std::vector<std::size_t>& out) {  // optional arrays of state ids
      if (!x.contains(key)) return;
      const auto& a = x[key];
      const std::string where = wn + "." + key;
      if (!a.is_array()) throw Input_error(at(where) + "expected an array of state ids");
      for (std::size_t k = 0; k < a.size(); ++k) out.push_back(index_of(a[k], where + "[" + std::to_string(k) + "]", n));
    };
    ids("not_joined", s.not_joined);
    ids("distinct", s.distinct);
    boost::add_vertex(s, out.g);
  }
  const auto& edges = member(j, "edges", w);
  if (!edges.is_array()) throw Input_error(at(w + ".edges") + "expected an array");
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const std::string we = w + ".edges[" + std::to_string(i) + "]";
    const auto& x = edges[i];
    const std::size_t u = index_of(member(x, "from", we), we + ".from", n), v = index_of(member(x, "to", we), we + ".to", n);
    Contact_transition t;
    t.path = contact_path_from_json(member(x, "path", we), we + ".path", a, b);
    boost::add_edge(u, v, t, out.g);
  }
  if (j.contains("rejected") && j["rejected"].is_array())
    for (std::size_t i = 0; i < j["rejected"].size(); ++i) {
      const std::string wr = w + ".rejected[" + std::to_string(i) + "]";
      const auto& x = j["rejected"][i];
      Rejected_hypothesis r;
      r.from = index_of(member(x, "from", wr), wr + ".from", n);
      r.cf = contact_formation_from_json(member(x, "cf", wr), wr + ".cf", a, b);
      const std::string reason = text(member(x, "reason", wr), wr + ".reason");
      bool known = false;
      for (Rejection k : {Rejection::pruned_convexity, Rejection::pruned_isolated, Rejection::pruned_unreachable,
                          Rejection::pruned_orientation, Rejection::proved_infeasible,
                          Rejection::not_found, Rejection::budget})
        if (reason == to_string(k)) {
          r.reason = k;
          known = true;
        }
      if (!known) throw Input_error(at(wr + ".reason") + "unknown reason '" + excerpt(reason) + "'");
      if (x.contains("why") && x["why"].is_string()) r.why = x["why"].get<std::string>();
      out.rejected.push_back(std::move(r));
    }
  if (j.contains("stats") && j["stats"].is_object()) {
    const auto& s = j["stats"];
    auto u64 = [&](const char* key) { return s.contains(key) && s[key].is_number_unsigned() ? s[key].get<std::uint64_t>() : 0; };
    auto dbl = [&](const char* key) { return s.contains(key) && s[key].is_number() ? s[key].get<double>() : 0.0; };
    auto& t = out.stats;
    t.hypotheses = u64("hypotheses");
    t.pruned_convexity = u64("pruned_convexity");
    t.pruned_isolated = u64("pruned_isolated");
    t.pruned_unreachable = u64("pruned_unreachable");
    t.pruned_by_height = u64("pruned_by_height");
    t.pruned_orientation = u64("pruned_orientation");
    t.element_lps = u64("element_lps");
    t.certifications = u64("certifications");
    t.motion_searches = u64("motion_searches");
    t.found = u64("found");
    t.proved_infeasible = u64("proved_infeasible");
    t.not_found = u64("not_found");
    t.out_of_reach = u64("out_of_reach");
    t.budget_stops = u64("budget_stops");
    t.states_over_hypothesis_limit = u64("states_over_hypothesis_limit");
    t.joins_tried = u64("joins_tried");
    t.joins_proved = u64("joins_proved");
    t.proved_distinct = u64("proved_distinct");
    t.seconds = dbl("seconds");
    t.seconds_pruning = dbl("seconds_pruning");
    t.seconds_motion = dbl("seconds_motion");
    t.seconds_joining = dbl("seconds_joining");
  }
  return out;
}

std::string to_graphml(const Gcr_graph& graph) {
  const auto& g = graph.g;
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\">\n"
    << "  <key id=\"cf\" for=\"node\" attr.name=\"cf\" attr.type=\"string\"/>\n"
    << "  <key id=\"dof\" for=\"node\" attr.name=\"dof\" attr.type=\"int\"/>\n"
    << "  <key id=\"pcs\" for=\"node\" attr.name=\"pcs\" attr.type=\"int\"/>\n"
    << "  <key id=\"seed\" for=\"node\" attr.name=\"seed\" attr.type=\"boolean\"/>\n"
    << "  <key id=\"depth\" for=\"node\" attr.name=\"depth\" attr.type=\"int\"/>\n"
    << "  <key id=\"not_joined\" for=\"node\" attr.name=\"not_joined\" attr.type=\"string\"/>\n"
    << "  <key id=\"distinct\" for=\"node\" attr.name=\"distinct\" attr.type=\"string\"/>\n"
    << "  <key id=\"expanded\" for=\"node\" attr.name=\"expanded\" attr.type=\"boolean\"/>\n"
    << "  <key id=\"relation\" for=\"edge\" attr.name=\"relation\" attr.type=\"string\"/>\n"
    << "  <key id=\"segments\" for=\"edge\" attr.name=\"segments\" attr.type=\"int\"/>\n"
    << "  <graph id=\"gcr\" edgedefault=\"directed\">\n";
  for (auto v : boost::make_iterator_range(boost::vertices(g))) {
    auto ids = [](const std::vector<std::size_t>& v) {
      std::string out;
      for (auto x : v) {
        if (!out.empty()) out += ' ';
        out += std::to_string(x);
      }
      return out;
    };
    o << "    <node id=\"n" << v << "\"><data key=\"cf\">" << xml(to_string(g[v].cf)) << "</data><data key=\"dof\">"
      << g[v].dof << "</data><data key=\"pcs\">" << g[v].cf.size() << "</data><data key=\"seed\">"
      << (g[v].seed ? "true" : "false") << "</data><data key=\"depth\">" << g[v].depth
      << "</data><data key=\"not_joined\">" << ids(g[v].not_joined) << "</data><data key=\"distinct\">"
      << ids(g[v].distinct) << "</data><data key=\"expanded\">" << (g[v].expanded ? "true" : "false")
      << "</data></node>\n";
  }
  for (auto e : boost::make_iterator_range(boost::edges(g)))
    o << "    <edge source=\"n" << boost::source(e, g) << "\" target=\"n" << boost::target(e, g)
      << "\"><data key=\"relation\">" << to_string(g[e].relation) << "</data><data key=\"segments\">"
      << g[e].path.segments.size() << "</data></edge>\n";
  o << "  </graph>\n</graphml>\n";
  return o.str();
}

std::string to_dot(const Gcr_graph& graph) {
  const auto& g = graph.g;
  std::ostringstream o;
  o << "digraph gcr {\n  rankdir=TB;\n  node [shape=box, fontsize=10, fontname=\"Helvetica\"];\n  edge [arrowsize=0.6];\n";
  for (auto v : boost::make_iterator_range(boost::vertices(g))) {
    const std::string text = g[v].cf.empty() ? "free space" : to_string(g[v].cf);
    o << "  n" << v << " [label=\"" << v << ": " << dot_label(text) << "\\nDOF " << g[v].dof << "\"";
    if (g[v].seed) o << ", style=\"bold,filled\", fillcolor=\"#ffe9a8\"";
    else if (!g[v].not_joined.empty()) o << ", style=dashed";
    else if (!g[v].distinct.empty()) o << ", style=filled, fillcolor=\"#dde8ff\"";  // one of a CF's proved regions
    o << "];\n";
  }
  for (auto e : boost::make_iterator_range(boost::edges(g)))
    o << "  n" << boost::source(e, g) << " -> n" << boost::target(e, g) << ";\n";
  o << "}\n";
  return o.str();
}

std::string to_svg(const Gcr_graph& graph) {
  char in_name[] = "/tmp/cstate_dot_XXXXXX";
  const int fd = ::mkstemp(in_name);
  if (fd < 0) throw Input_error("cannot create a temporary file for graphviz");
  ::close(fd);
  { std::ofstream(in_name) << to_dot(graph); }
  const std::string out_name = std::string(in_name) + ".svg";
  const std::string cmd = "dot -Tsvg '" + std::string(in_name) + "' -o '" + out_name + "' 2>/dev/null";
  const int rc = std::system(cmd.c_str());
  std::remove(in_name);
  if (rc != 0) {
    std::remove(out_name.c_str());
    throw Input_error("graphviz 'dot' failed or is missing (install the Debian package graphviz)");
  }
  std::ifstream in(out_name);
  std::ostringstream s;
  s << in.rdbuf();
  std::remove(out_name.c_str());
  return s.str();
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw Input_error("cannot write '" + excerpt(path) + "'");
    out << text;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw Input_error("cannot write '" + excerpt(path) + "'");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw Input_error("cannot write '" + excerpt(path) + "'");
  }
}

}  // namespace cstate
