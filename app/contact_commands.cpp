// app/contact_commands.cpp — contacts at a pose and the neighbour relations: detect, lcn,
// mcn, dof.
#include "cli.hpp"

#include "cstate/contact/constraints.hpp"
#include "cstate/contact/contact_plane.hpp"
#include "cstate/contact/detect.hpp"
#include "cstate/contact/io/json.hpp"
#include "cstate/contact/neighbours.hpp"
#include "cstate/kernel/error.hpp"
#include "cstate/kernel/pose.hpp"
#include "cstate/kernel/read_polyhedron.hpp"

#include <nlohmann/json.hpp>

#include <memory>
#include <sstream>

namespace cstate::cli {
namespace {

using nlohmann::json;

struct Pair_options {
  std::string a, b, pose, cf, candidates;
  bool json = false;
  std::size_t limit = 100000, max_added = 1;
};

int run_detect(const Pair_options& o) {
  const Pose pose = parse_pose(o.pose);
  const Contact_body a(read_polyhedron(o.a)), b(read_polyhedron(o.b));
  const Detect_result r = detect(a, b, pose);
  std::ostringstream out;
  if (o.json) {
    json j = {{"status", to_string(r.status)}};
    if (r.status == Detect_status::contact) {
      json pcs = json::array();
      for (const auto& pc : r.cf.pcs()) {
        json x = to_json(pc);
        if (auto pl = contact_plane(a.polyhedron(), b.polyhedron(), pc, pose)) x["plane"] = to_json(*pl);
        pcs.push_back(x);
      }
      j["cf"] = pcs;
      j["text"] = to_string(r.cf);
      j["dof"] = dof(a.polyhedron(), b.polyhedron(), r.cf, pose);
    }
    out << j.dump() << "\n";
  } else {
    out << (r.status == Detect_status::contact ? to_string(r.cf) : std::string(to_string(r.status))) << "\n";
  }
  emit(out.str());
  return 0;
}

// The CFs of a neighbour enumeration, one text form per line or {"cf", "count", key: [...]}.
void print_cfs(const char* key, const Contact_formation& cf, const std::vector<Contact_formation>& list, bool as_json) {
  std::ostringstream out;
  if (as_json) {
    json arr = json::array();
    for (const auto& c : list) arr.push_back({{"cf", to_json(c)}, {"text", to_string(c)}});
    out << json{{"cf", to_string(cf)}, {"count", list.size()}, {key, arr}}.dump() << "\n";
  } else {
    for (const auto& c : list) out << to_string(c) << "\n";
  }
  emit(out.str());
}

// Runs an enumeration whose size is bounded by --limit, turning the refusal into bad input.
// (The CF's admissibility is checked before, with its own message.)
template <class F>
std::vector<Contact_formation> within_limit(F&& enumerate) {
  try {
    return enumerate();
  } catch (const Precondition_error& e) {
    throw Input_error(std::string(e.what()) + " (raise --limit to enumerate them)");
  }
}

int run_lcn(const Pair_options& o) {
  const Polyhedron a = read_polyhedron(o.a), b = read_polyhedron(o.b);
  const Contact_formation cf = parse_contact_formation(o.cf, &a, &b);
  if (cf.empty()) throw Input_error("the empty CF 'none' has no LCN CFs (give at least one principal contact)");
  check_admissible(a, b, cf);
  print_cfs("lcn", cf, within_limit([&] { return lcn_cfs(a, b, cf, {.limit = o.limit}); }), o.json);
  return 0;
}

std::vector<Element_pair> parse_candidates(const std::string& text, const Polyhedron& a, const Polyhedron& b) {
  std::vector<Element_pair> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    const auto colon = item.find(':');
    if (colon == std::string::npos)
      throw Input_error("candidate '" + excerpt(item) + "' is not a pair A:B of element ids (e.g. v0:f1)");
    Element_pair p{parse_element_ref(item.substr(0, colon)), parse_element_ref(item.substr(colon + 1))};
    a.check(p.a);
    b.check(p.b);
    out.push_back(p);
  }
  if (out.empty()) throw Input_error("no candidate element pairs given (e.g. --candidates v0:f1,e2:e3)");
  return out;
}

int run_mcn(const Pair_options& o) {
  const Polyhedron a = read_polyhedron(o.a), b = read_polyhedron(o.b);
  const Contact_formation cf = parse_contact_formation(o.cf, &a, &b);
  check_admissible(a, b, cf);
  const auto pairs = parse_candidates(o.candidates, a, b);
  print_cfs("mcn", cf,
            within_limit([&] { return mcn_cfs(a, b, cf, pairs, {.max_added = o.max_added, .limit = o.limit}); }),
            o.json);
  return 0;
}

int run_dof(const Pair_options& o) {
  const Pose pose = parse_pose(o.pose);
  const Contact_body a(read_polyhedron(o.a)), b(read_polyhedron(o.b));
  const Contact_formation cf = parse_contact_formation(o.cf, &a.polyhedron(), &b.polyhedron());
  const Detect_result r = detect(a, b, pose);
  const std::string at = "at pose '" + to_string(pose) + "'";
  if (r.status == Detect_status::penetrating)
    throw Input_error(at + " A penetrates B (their interiors intersect), so the CF '" + to_string(cf) + "' cannot hold");
  if (r.status == Detect_status::separated)
    throw Input_error(at + " A and B are separated, so the CF '" + to_string(cf) + "' does not hold");
  if (r.cf != cf)
    throw Input_error("the CF '" + to_string(cf) + "' does not hold " + at + " (detected: '" + to_string(r.cf) + "')");
  const int d = dof(a.polyhedron(), b.polyhedron(), cf, pose);
  const Keeping_axes axes = keeping_axes(a.polyhedron(), b.polyhedron(), cf, pose);
  std::ostringstream out;
  if (o.json) {
    json j = {{"cf", to_string(cf)}, {"dof", d}};
    if (axes.any) {
      j["keeping_axes"] = "any";
    } else {
      json ax = json::array();
      for (const auto& v : axes.directions) ax.push_back(to_json(v));
      j["keeping_axes"] = ax;
    }
    out << j.dump() << "\n";
  } else {
    out << "dof " << d << "\nkeeping axes ";
    if (axes.any) out << "any";
    if (!axes.any && axes.directions.empty()) out << "none";
    for (std::size_t i = 0; i < axes.directions.size(); ++i) out << (i ? " " : "") << "(" << to_string(axes.directions[i]) << ")";
    out << "\n";
  }
  emit(out.str());
  return 0;
}

}  // namespace

void add_contact_commands(CLI::App& app, Registry& out) {
  {
    auto o = std::make_shared<Pair_options>();
    auto* det = app.add_subcommand("detect", "Exact contact formation (principal contacts) of A at a pose against B");
    add_models(det, o->a, o->b);
    add_pose(det, o->pose);
    det->add_flag("--json", o->json, "Print {\"status\", \"cf\", \"text\", \"dof\"}");
    out.push_back({det, [o] { return run_detect(*o); }});
  }
  {
    auto o = std::make_shared<Pair_options>();
    auto* lcn = app.add_subcommand("lcn", "The less-constrained-neighbour CFs of a CF (topology, Xiao & Ji 2.2)");
    add_models(lcn, o->a, o->b);
    lcn->add_option("--cf", o->cf, "CF text, e.g. \"f-f(f0,f5) + e-f(e3,f2)\"")->required();
    lcn->add_option("--limit", o->limit, "Refuse to enumerate more than this many CFs")->capture_default_str();
    lcn->add_flag("--json", o->json, "Print {\"lcn\": [{\"cf\", \"text\"}, ...]}");
    out.push_back({lcn, [o] { return run_lcn(*o); }});
  }
  {
    auto o = std::make_shared<Pair_options>();
    auto* mcn = app.add_subcommand("mcn", "The more-constrained-neighbour CFs of a CF made of candidate element pairs");
    add_models(mcn, o->a, o->b);
    mcn->add_option("--cf", o->cf, "CF text; \"none\" (free space) gives the single PCs of the candidates")->required();
    mcn->add_option("--candidates", o->candidates, "Element pairs A:B that may come into contact, e.g. v0:f1,e2:e3")
        ->required();
    mcn->add_option("--max-added", o->max_added, "At most this many PCs added to the CF")->capture_default_str();
    mcn->add_option("--limit", o->limit, "Refuse to enumerate more than this many CFs")->capture_default_str();
    mcn->add_flag("--json", o->json, "Print {\"mcn\": [{\"cf\", \"text\"}, ...]}");
    out.push_back({mcn, [o] { return run_mcn(*o); }});
  }
  {
    auto o = std::make_shared<Pair_options>();
    auto* d = app.add_subcommand("dof", "DOF and rotation axes of a CF at a pose where it holds");
    add_models(d, o->a, o->b);
    d->add_option("--cf", o->cf, "CF text; it must hold at the pose")->required();
    add_pose(d, o->pose);
    d->add_flag("--json", o->json, "Print {\"dof\", \"keeping_axes\"}");
    out.push_back({d, [o] { return run_dof(*o); }});
  }
}

}  // namespace cstate::cli
