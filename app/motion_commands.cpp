// app/motion_commands.cpp — motions of A: certify, events (and, as they arrive, relax,
// sample, connect).
#include "cli.hpp"

#include "cstate/contact/certify.hpp"
#include "cstate/contact/detect.hpp"
#include "cstate/contact/io/json.hpp"
#include "cstate/contact/path.hpp"
#include "cstate/contact/relax.hpp"
#include "cstate/contact/sampling.hpp"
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

struct Relax_cli {
  std::string a, b, pose, to;
  bool json = false;
  std::uint64_t seed = 1;
  int shortenings = 12, targets = 12;
};

json stats_json(const Relax_stats& s) {
  return {{"lps", s.lps},
          {"candidates", s.candidates},
          {"certifications", s.certifications},
          {"reconfigurations_tried", s.reconfigurations_tried},
          {"certify", to_json(s.certify)}};
}

int run_relax(const Relax_cli& o) {
  const Pose pose = parse_pose(o.pose);
  const Contact_body a(read_polyhedron(o.a)), b(read_polyhedron(o.b));
  const Contact_formation to = parse_contact_formation(o.to, &a.polyhedron(), &b.polyhedron());
  Relax_options opt;
  opt.seed = o.seed;
  opt.max_shortenings = o.shortenings;
  opt.reconfiguration_targets = o.targets;
  const Relax_result r = relax(a, b, pose, to, opt);
  std::ostringstream out;
  if (o.json) {
    json j = {{"result", to_string(r.status)}, {"stats", stats_json(r.stats)}};
    if (r.status == Relax_status::found) {
      j["path"] = to_json(r.path);
      j["reached"] = {{"pose", to_json(r.reached)}, {"cf", to_json(r.reached_cf)}};
      j["reconfigured"] = r.reconfigured;
    } else {
      j["reason"] = r.reason;
    }
    out << j.dump() << "\n";
  } else if (r.status == Relax_status::found) {
    out << "found: " << to_string(r.reached_cf) << " at " << to_string(r.reached) << " (" << r.path.segments.size()
        << " certified segment" << (r.path.segments.size() == 1 ? "" : "s") << (r.reconfigured ? ", after reconfiguration" : "")
        << ")\n";
  } else {
    out << to_string(r.status) << ": " << r.reason << "\n";
  }
  emit(out.str());
  return 0;
}

struct Sample_cli {
  std::string a, b, cf, from;
  std::size_t n = 16;
  bool json = false;
  std::uint64_t seed = 1;
  std::size_t attempts = 2000;
};

int run_sample(const Sample_cli& o) {
  const Contact_body a(read_polyhedron(o.a)), b(read_polyhedron(o.b));
  const Contact_formation cf = parse_contact_formation(o.cf, &a.polyhedron(), &b.polyhedron());
  if (cf.empty()) throw Input_error("sample: --cf none has no contact to sample (free space is not a CF region)");
  Sample_options opt;
  opt.seed = o.seed;
  opt.count = o.n;
  opt.max_attempts = o.attempts;
  Sample_result r;
  if (o.from.empty()) {
    r = sample_cf(a, b, cf, opt);
  } else {
    const Pose from = parse_pose(o.from);
    const Detect_result d = detect(a, b, from);
    if (d.status != Detect_status::contact || d.cf != cf)
      throw Input_error("sample: --from pose is in '" + to_string(Path_state{d.status, d.cf}) + "', not in '" +
                        to_string(cf) + "'");
    r = sample_cf_near(a, b, cf, from, opt);
  }
  std::ostringstream out;
  if (o.json) {
    json samples = json::array();
    for (const auto& p : r.samples) samples.push_back(to_json(p));
    json j = {{"cf", to_json(cf)},
              {"status", to_string(r.status)},
              {"samples", samples},
              {"stats",
               {{"attempts", r.stats.attempts},
                {"accepted", r.stats.accepted},
                {"rejected_no_rotation", r.stats.rejected_no_rotation},
                {"rejected_no_translation", r.stats.rejected_no_translation},
                {"rejected_separated", r.stats.rejected_separated},
                {"rejected_penetrating", r.stats.rejected_penetrating},
                {"rejected_other_cf", r.stats.rejected_other_cf}}}};
    if (!r.reason.empty()) j["reason"] = r.reason;
    out << j.dump() << "\n";
  } else {
    out << to_string(r.status) << ": " << r.samples.size() << " sample" << (r.samples.size() == 1 ? "" : "s") << " of "
        << to_string(cf) << "\n";
    for (const auto& p : r.samples) out << to_string(p) << "\n";
    if (!r.reason.empty()) out << r.reason << "\n";
  }
  emit(out.str());
  return 0;
}

struct Connect_cli {
  std::string a, b, from, to;
  bool json = false;
};

int run_connect(const Connect_cli& o) {
  const Pose from = parse_pose(o.from), to = parse_pose(o.to);
  const Contact_body a(read_polyhedron(o.a)), b(read_polyhedron(o.b));
  const Connect_result r = connect(a, b, from, to);
  std::ostringstream out;
  if (o.json) {
    json j = {{"result", r.found ? "found" : "not_found"}, {"stats", to_json(r.stats)}};
    if (r.found) j["path"] = to_json(r.path);
    else j["reason"] = r.reason;
    out << j.dump() << "\n";
  } else if (r.found) {
    out << "found: " << r.path.segments.size() << " certified segment" << (r.path.segments.size() == 1 ? "" : "s") << "\n";
  } else {
    out << "not_found: " << r.reason << "\n";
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
  {
    auto o = std::make_shared<Relax_cli>();
    auto* r = app.add_subcommand("relax", "Certified neighbouring relaxation from a pose to an LCN CF (found / "
                                          "proved_infeasible / not_found)");
    add_models(r, o->a, o->b);
    add_pose(r, o->pose, "Pose of A (in contact: its CF is the start CF)");
    r->add_option("--to", o->to, "The LCN CF to reach, e.g. \"e-f(e9,f5)\"; \"none\" separates")->required();
    r->add_option("--seed", o->seed, "Seed of the random reconfiguration targets")->capture_default_str();
    r->add_option("--max-shortenings", o->shortenings, "Budget: shorter segments tried per candidate motion")
        ->capture_default_str()
        ->check(CLI::Range(0, 1000));
    r->add_option("--reconfiguration-targets", o->targets, "Budget: reconfiguration poses tried")
        ->capture_default_str()
        ->check(CLI::Range(0, 100000));
    r->add_flag("--json", o->json, "Print {\"result\", \"path\", \"reached\", \"reason\", \"stats\"}");
    out.push_back({r, [o] { return run_relax(*o); }});
  }
  {
    auto o = std::make_shared<Sample_cli>();
    auto* c = app.add_subcommand("sample", "Exact seeded samples of a CF (from nothing, or near a pose of it)");
    add_models(c, o->a, o->b);
    c->add_option("--cf", o->cf, "The CF to sample")->required();
    c->add_option("-n", o->n, "Samples wanted")->capture_default_str()->check(CLI::Range(1, 1000000));
    c->add_option("--from", o->from, "A pose in the CF: sample its region by exact moves from there");
    c->add_option("--seed", o->seed, "Random seed (the same seed gives the same samples)")->capture_default_str();
    c->add_option("--max-attempts", o->attempts, "Budget: proposals in all")->capture_default_str();
    c->add_flag("--json", o->json, "Print {\"cf\", \"status\", \"samples\": [{\"q\", \"t\"}], \"stats\"}");
    out.push_back({c, [o] { return run_sample(*o); }});
  }
  {
    auto o = std::make_shared<Connect_cli>();
    auto* c = app.add_subcommand("connect", "A certified CF-compliant path between two poses of one CF");
    add_models(c, o->a, o->b);
    c->add_option("--from", o->from, "Start pose")->required();
    c->add_option("--to", o->to, "Goal pose (the same CF)")->required();
    c->add_flag("--json", o->json, "Print {\"result\", \"path\", \"reason\", \"stats\"}");
    out.push_back({c, [o] { return run_connect(*o); }});
  }
}

}  // namespace cstate::cli
