// app/motion_commands.cpp — motions of A: certify, events (and, as they arrive, relax,
// sample, connect).
#include "cli.hpp"

#include "cstate/contact/certify.hpp"
#include "cstate/contact/detect.hpp"
#include "cstate/contact/io/json.hpp"
#include "cstate/contact/path.hpp"
#include "cstate/kernel/error.hpp"
#include "cstate/kernel/read_polyhedron.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <memory>
#include <sstream>

namespace cstate::cli {
namespace {

using nlohmann::json;

struct Path_options {
  std::string a, b, path;
  bool json = false;
};

json read_json_file(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw Input_error("cannot open '" + excerpt(file) + "'");
  try {
    return json::parse(in);
  } catch (const json::parse_error& e) {
    throw Input_error("'" + excerpt(file) + "' is not valid JSON: " + e.what());
  }
}

std::string parameter_text(const Real_root& r) { return r.to_string(); }

int run_certify(const Path_options& o) {
  const Contact_body a(read_polyhedron(o.a)), b(read_polyhedron(o.b));
  const Contact_path path = contact_path_from_json(read_json_file(o.path), o.path, &a.polyhedron(), &b.polyhedron());
  Certify_stats stats;
  const Certify_result r = certify(a, b, path, &stats);
  std::ostringstream out;
  if (o.json) {
    json j = {{"certified", r.certified}, {"segments", path.segments.size()}, {"stats", to_json(stats)}};
    if (r.violation) j["violation"] = to_json(*r.violation);
    out << j.dump() << "\n";
  } else if (r.certified) {
    out << "certified: " << path.segments.size() << " segment" << (path.segments.size() == 1 ? "" : "s") << ", "
        << stats.cells << " cells, " << stats.roots << " breakpoints\n";
  } else {
    out << "not certified: " << r.violation->message << "\n";
  }
  emit(out.str());
  return r.certified ? 0 : 4;
}

int run_events(const Path_options& o) {
  const Contact_body a(read_polyhedron(o.a)), b(read_polyhedron(o.b));
  const Contact_path path = contact_path_from_json(read_json_file(o.path), o.path, &a.polyhedron(), &b.polyhedron());
  Certify_stats stats;
  const auto events = path_events(a, b, path, &stats);
  std::ostringstream out;
  if (o.json) {
    json arr = json::array();
    for (const auto& e : events) arr.push_back(to_json(e));
    out << json{{"events", arr}, {"stats", to_json(stats)}}.dump() << "\n";
  } else {
    for (const auto& e : events) {
      out << "segment " << e.from_segment << " sigma " << parameter_text(e.from);
      if (!e.instant) out << " .. segment " << e.to_segment << " sigma " << parameter_text(e.to);
      out << ": " << to_string(e.state) << "\n";
    }
  }
  emit(out.str());
  return 0;
}

}  // namespace

void add_motion_commands(CLI::App& app, Registry& out) {
  {
    auto o = std::make_shared<Path_options>();
    auto* c = app.add_subcommand("certify",
                                 "Decide exactly whether a cstate-path/1 path keeps its claimed CFs (exit 0 certified, 4 "
                                 "violated)");
    add_models(c, o->a, o->b);
    c->add_option("path", o->path, "A cstate-path/1 file, or any cstate JSON holding one under \"path\"")->required();
    c->add_flag("--json", o->json, "Print {\"certified\", \"violation\", \"stats\"}");
    out.push_back({c, [o] { return run_certify(*o); }});
  }
  {
    auto o = std::make_shared<Path_options>();
    auto* e = app.add_subcommand("events", "The CF sequence along a path, exactly (instants at exact or algebraic sigma)");
    add_models(e, o->a, o->b);
    e->add_option("path", o->path, "A cstate-path/1 file, or any cstate JSON holding one under \"path\"")->required();
    e->add_flag("--json", o->json, "Print {\"events\": [{\"status\", \"cf\", \"from\", \"to\", \"instant\"}], \"stats\"}");
    out.push_back({e, [o] { return run_events(*o); }});
  }
}

}  // namespace cstate::cli
