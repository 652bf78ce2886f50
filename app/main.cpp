// cstate — command-line front end.
//
// Every subcommand prints its whole output at once at the end (no partial output), errors
// go to stderr as one line "cstate: error: ..." with exit status 1 (bad input) or 2 (bad
// usage). --help works on every subcommand.
#include "cstate/contact/constraints.hpp"
#include "cstate/contact/contact_plane.hpp"
#include "cstate/contact/detect.hpp"
#include "cstate/contact/neighbours.hpp"
#include "cstate/contact/validity.hpp"
#include "cstate/kernel/error.hpp"
#include "cstate/kernel/non_penetration.hpp"
#include "cstate/kernel/pose.hpp"
#include "cstate/kernel/read_polyhedron.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <iostream>
#include <sstream>
#include <string>

namespace {

using nlohmann::json;

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

json element_json(const cstate::Polyhedron& p) {
  using cstate::to_string;
  json vs = json::array(), es = json::array(), fs = json::array();
  for (std::size_t i = 0; i < p.vertices().size(); ++i) {
    const auto& v = p.vertices()[i];
    json e = {{"id", "v" + std::to_string(i)},
              {"point", {to_string(v.point.x), to_string(v.point.y), to_string(v.point.z)}},
              {"kind", to_string(v.kind)},
              {"input_index", v.input_index}};
    json ee = json::array(), ff = json::array();
    for (int k : v.edges) ee.push_back("e" + std::to_string(k));
    for (int k : v.faces) ff.push_back("f" + std::to_string(k));
    e["edges"] = ee;
    e["faces"] = ff;
    vs.push_back(e);
  }
  for (std::size_t i = 0; i < p.edges().size(); ++i) {
    const auto& d = p.edges()[i];
    es.push_back({{"id", "e" + std::to_string(i)},
                  {"vertices", {"v" + std::to_string(d.vertices[0]), "v" + std::to_string(d.vertices[1])}},
                  {"face_left", "f" + std::to_string(d.face_left)},
                  {"face_right", "f" + std::to_string(d.face_right)},
                  {"convex", d.convex}});
  }
  for (std::size_t i = 0; i < p.faces().size(); ++i) {
    const auto& f = p.faces()[i];
    json loops = json::array();
    for (const auto& l : f.loops) {
      json jl = json::array();
      for (int v : l) jl.push_back("v" + std::to_string(v));
      loops.push_back(jl);
    }
    json ee = json::array();
    for (int k : f.edges) ee.push_back("e" + std::to_string(k));
    fs.push_back({{"id", "f" + std::to_string(i)},
                  {"normal", {to_string(f.normal.x), to_string(f.normal.y), to_string(f.normal.z)}},
                  {"offset", to_string(f.offset)},
                  {"loops", loops},
                  {"edges", ee},
                  {"input_faces", f.input_faces}});
  }
  return {{"vertex_list", vs}, {"edge_list", es}, {"face_list", fs}};
}

int run_inspect(const std::string& model, bool as_json, bool elements) {
  const cstate::Polyhedron p = cstate::read_polyhedron(model);
  const cstate::Body body(p);
  std::size_t kinds[3] = {0, 0, 0}, holed = 0;
  for (const auto& v : p.vertices()) ++kinds[static_cast<int>(v.kind)];
  for (const auto& f : p.faces()) holed += f.loops.size() > 1 ? 1 : 0;
  std::ostringstream out;
  if (as_json) {
    json j = {{"model", model},
              {"vertices", p.vertices().size()},
              {"edges", p.edges().size()},
              {"faces", p.faces().size()},
              {"convex_edges", p.convex_edge_count()},
              {"concave_edges", p.concave_edge_count()},
              {"convex_pieces", body.piece_count()},
              {"convex_vertices", kinds[0]},
              {"concave_vertices", kinds[1]},
              {"saddle_vertices", kinds[2]},
              {"faces_with_holes", holed},
              {"input_vertices", p.input_points().size()},
              {"input_triangles", p.triangles().size()},
              {"volume", cstate::to_string(p.volume())},
              {"is_convex", p.is_convex()}};
    if (elements) j.update(element_json(p));
    out << j.dump(elements ? 2 : -1) << "\n";
  } else {
    out << "model " << model << "\n"
        << "  vertices " << p.vertices().size() << " (convex " << kinds[0] << ", concave " << kinds[1] << ", saddle "
        << kinds[2] << ")\n"
        << "  edges    " << p.edges().size() << " (convex " << p.convex_edge_count() << ", concave "
        << p.concave_edge_count() << ")\n"
        << "  faces    " << p.faces().size() << " (" << holed << " with holes)\n"
        << "  convex pieces " << body.piece_count() << "\n"
        << "  volume   " << cstate::to_string(p.volume()) << "\n";
    if (elements) {
      for (std::size_t i = 0; i < p.vertices().size(); ++i)
        out << "  v" << i << " (" << cstate::to_string(p.vertices()[i].point) << ") "
            << cstate::to_string(p.vertices()[i].kind) << "\n";
      for (std::size_t i = 0; i < p.edges().size(); ++i) {
        const auto& e = p.edges()[i];
        out << "  e" << i << " v" << e.vertices[0] << "-v" << e.vertices[1] << " between f" << e.face_left << " and f"
            << e.face_right << " " << (e.convex ? "convex" : "concave") << "\n";
      }
      for (std::size_t i = 0; i < p.faces().size(); ++i) {
        const auto& f = p.faces()[i];
        out << "  f" << i << " normal (" << cstate::to_string(f.normal) << ") offset " << cstate::to_string(f.offset)
            << " loops";
        for (const auto& l : f.loops) {
          out << " [";
          for (std::size_t k = 0; k < l.size(); ++k) out << (k ? " " : "") << "v" << l[k];
          out << "]";
        }
        out << "\n";
      }
    }
  }
  std::cout << out.str();
  return 0;
}

int run_penetrates(const std::string& a_path, const std::string& b_path, const std::string& pose_text, bool as_json) {
  const cstate::Pose pose = cstate::parse_pose(pose_text);
  const cstate::Polyhedron a = cstate::read_polyhedron(a_path);
  const cstate::Polyhedron b = cstate::read_polyhedron(b_path);
  const cstate::Body ba(a), bb(b);
  const cstate::Relation r = cstate::relation(ba, bb, pose);
  std::ostringstream out;
  if (as_json)
    out << json{{"relation", cstate::to_string(r)}}.dump() << "\n";
  else
    out << cstate::to_string(r) << "\n";
  std::cout << out.str();
  return 0;
}

int run_detect(const std::string& a_path, const std::string& b_path, const std::string& pose_text, bool as_json) {
  const cstate::Pose pose = cstate::parse_pose(pose_text);
  const cstate::Contact_body a(cstate::read_polyhedron(a_path)), b(cstate::read_polyhedron(b_path));
  const cstate::Detect_result r = cstate::detect(a, b, pose);
  std::ostringstream out;
  if (as_json) {
    json j = {{"status", cstate::to_string(r.status)}};
    if (r.status == cstate::Detect_status::contact) {
      json pcs = json::array();
      for (const auto& pc : r.cf.pcs()) {
        json o = cstate::to_json(pc);
        if (auto pl = cstate::contact_plane(a.polyhedron(), b.polyhedron(), pc, pose))
          o["plane"] = {{"normal", {cstate::to_string(pl->normal.x), cstate::to_string(pl->normal.y), cstate::to_string(pl->normal.z)}},
                        {"offset", cstate::to_string(pl->offset)}};
        pcs.push_back(o);
      }
      j["cf"] = pcs;
      j["text"] = cstate::to_string(r.cf);
      j["dof"] = cstate::dof(a.polyhedron(), b.polyhedron(), r.cf, pose);
    }
    out << j.dump() << "\n";
  } else {
    out << (r.status == cstate::Detect_status::contact ? cstate::to_string(r.cf) : cstate::to_string(r.status)) << "\n";
  }
  std::cout << out.str();
  return 0;
}

// The CFs of a neighbour enumeration, one text form per line or {"cf", "count", key: [...]}.
void print_cfs(const char* key, const cstate::Contact_formation& cf, const std::vector<cstate::Contact_formation>& list,
               bool as_json) {
  std::ostringstream out;
  if (as_json) {
    json arr = json::array();
    for (const auto& c : list) arr.push_back({{"cf", cstate::to_json(c)}, {"text", cstate::to_string(c)}});
    out << json{{"cf", cstate::to_string(cf)}, {"count", list.size()}, {key, arr}}.dump() << "\n";
  } else {
    for (const auto& c : list) out << cstate::to_string(c) << "\n";
  }
  std::cout << out.str();
}

// Runs an enumeration whose size is bounded by --limit, turning the refusal into bad input.
template <class F>
std::vector<cstate::Contact_formation> within_limit(F&& enumerate) {
  try {
    return enumerate();
  } catch (const cstate::Precondition_error& e) {
    throw cstate::Input_error(std::string(e.what()) + " (raise --limit to enumerate them)");
  }
}

int run_lcn(const std::string& a_path, const std::string& b_path, const std::string& cf_text, bool as_json,
            std::size_t limit) {
  const cstate::Polyhedron a = cstate::read_polyhedron(a_path), b = cstate::read_polyhedron(b_path);
  const cstate::Contact_formation cf = cstate::parse_contact_formation(cf_text, &a, &b);
  if (cf.empty()) throw cstate::Input_error("the empty CF 'none' has no LCN CFs (give at least one principal contact)");
  print_cfs("lcn", cf, within_limit([&] { return cstate::lcn_cfs(a, b, cf, limit); }), as_json);
  return 0;
}

std::vector<cstate::Element_pair> parse_candidates(const std::string& text, const cstate::Polyhedron& a,
                                                   const cstate::Polyhedron& b) {
  std::vector<cstate::Element_pair> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    const auto colon = item.find(':');
    if (colon == std::string::npos)
      throw cstate::Input_error("candidate '" + item + "' is not a pair A:B of element ids (e.g. v0:f1)");
    cstate::Element_pair p{cstate::parse_element_ref(item.substr(0, colon)), cstate::parse_element_ref(item.substr(colon + 1))};
    a.check(p.a);
    b.check(p.b);
    out.push_back(p);
  }
  if (out.empty()) throw cstate::Input_error("no candidate element pairs given (e.g. --candidates v0:f1,e2:e3)");
  return out;
}

int run_mcn(const std::string& a_path, const std::string& b_path, const std::string& cf_text,
            const std::string& candidates, std::size_t max_added, bool as_json, std::size_t limit) {
  const cstate::Polyhedron a = cstate::read_polyhedron(a_path), b = cstate::read_polyhedron(b_path);
  const cstate::Contact_formation cf = cstate::parse_contact_formation(cf_text, &a, &b);
  const auto pairs = parse_candidates(candidates, a, b);
  print_cfs("mcn", cf, within_limit([&] { return cstate::mcn_cfs(a, b, cf, pairs, max_added, limit); }), as_json);
  return 0;
}

int run_dof(const std::string& a_path, const std::string& b_path, const std::string& cf_text,
            const std::string& pose_text, bool as_json) {
  const cstate::Pose pose = cstate::parse_pose(pose_text);
  const cstate::Contact_body a(cstate::read_polyhedron(a_path)), b(cstate::read_polyhedron(b_path));
  const cstate::Contact_formation cf = cstate::parse_contact_formation(cf_text, &a.polyhedron(), &b.polyhedron());
  const cstate::Detect_result r = cstate::detect(a, b, pose);
  const std::string at = "at pose '" + cstate::to_string(pose) + "'";
  if (r.status == cstate::Detect_status::penetrating)
    throw cstate::Input_error(at + " A penetrates B (their interiors intersect), so the CF '" + cstate::to_string(cf) +
                              "' cannot hold");
  if (r.status == cstate::Detect_status::separated)
    throw cstate::Input_error(at + " A and B are separated, so the CF '" + cstate::to_string(cf) + "' does not hold");
  if (r.cf != cf)
    throw cstate::Input_error("the CF '" + cstate::to_string(cf) + "' does not hold " + at + " (detected: '" +
                              cstate::to_string(r.cf) + "')");
  const int d = cstate::dof(a.polyhedron(), b.polyhedron(), cf, pose);
  const cstate::Keeping_axes axes = cstate::keeping_axes(a.polyhedron(), b.polyhedron(), cf, pose);
  std::ostringstream out;
  if (as_json) {
    json j = {{"cf", cstate::to_string(cf)}, {"dof", d}};
    if (axes.any) {
      j["keeping_axes"] = "any";
    } else {
      json ax = json::array();
      for (const auto& v : axes.directions) ax.push_back({cstate::to_string(v.x), cstate::to_string(v.y), cstate::to_string(v.z)});
      j["keeping_axes"] = ax;
    }
    out << j.dump() << "\n";
  } else {
    out << "dof " << d << "\nkeeping axes ";
    if (axes.any) out << "any";
    if (!axes.any && axes.directions.empty()) out << "none";
    for (std::size_t i = 0; i < axes.directions.size(); ++i) out << (i ? " " : "") << "(" << cstate::to_string(axes.directions[i]) << ")";
    out << "\n";
  }
  std::cout << out.str();
  return 0;
}

}  // namespace

// The two model positionals every pair command takes.
void add_models(CLI::App* sub, std::string& a_path, std::string& b_path) {
  sub->add_option("A", a_path, "Model A (moving, placed by the pose)")->required();
  sub->add_option("B", b_path, "Model B (fixed)")->required();
}

int main(int argc, char** argv) {
  CLI::App app{"cstate — exact contact state graphs between two polyhedra (Xiao & Ji, divide and merge)", "cstate"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Show the help of every subcommand");

  std::string model, a_path, b_path, pose_text, cf_text;
  bool as_json = false, elements = false;
  std::size_t limit = 100000, max_added = 1;
  std::string candidates;

  auto* inspect = app.add_subcommand("inspect", "Validate a model (OFF/OBJ) and print its element counts");
  inspect->add_option("MODEL", model, "Model file (.off or .obj)")->required();
  inspect->add_flag("--json", as_json, "Print one JSON object");
  inspect->add_flag("--elements", elements, "Also list every vertex, edge and face with its relations");

  auto* pen = app.add_subcommand("penetrates", "Exact relation (separated/touching/penetrating) of A at a pose and B");
  add_models(pen, a_path, b_path);
  pen->add_option("--pose", pose_text, "Pose of A: \"q=W,X,Y,Z t=X,Y,Z\" (exact numbers)")->required();
  pen->add_flag("--json", as_json, "Print {\"relation\": ...}");

  auto* det = app.add_subcommand("detect", "Exact contact formation (principal contacts) of A at a pose against B");
  add_models(det, a_path, b_path);
  det->add_option("--pose", pose_text, "Pose of A: \"q=W,X,Y,Z t=X,Y,Z\" (exact numbers)")->required();
  det->add_flag("--json", as_json, "Print {\"status\", \"cf\", \"text\", \"dof\"}");

  auto* lcn = app.add_subcommand("lcn", "The less-constrained-neighbour CFs of a CF (topology, Xiao & Ji 2.2)");
  add_models(lcn, a_path, b_path);
  lcn->add_option("--cf", cf_text, "CF text, e.g. \"f-f(f0,f5) + e-f(e3,f2)\"")->required();
  lcn->add_option("--limit", limit, "Refuse to enumerate more than this many CFs")->capture_default_str();
  lcn->add_flag("--json", as_json, "Print {\"lcn\": [{\"cf\", \"text\"}, ...]}");

  auto* mcn = app.add_subcommand("mcn", "The more-constrained-neighbour CFs of a CF made of candidate element pairs");
  add_models(mcn, a_path, b_path);
  mcn->add_option("--cf", cf_text, "CF text (may be \"none\")")->required();
  mcn->add_option("--candidates", candidates, "Element pairs A:B that may come into contact, e.g. v0:f1,e2:e3")->required();
  mcn->add_option("--max-added", max_added, "At most this many PCs added to the CF")->capture_default_str();
  mcn->add_option("--limit", limit, "Refuse to enumerate more than this many CFs")->capture_default_str();
  mcn->add_flag("--json", as_json, "Print {\"mcn\": [{\"cf\", \"text\"}, ...]}");

  auto* dofc = app.add_subcommand("dof", "DOF and rotation axes of a CF at a pose where it holds");
  add_models(dofc, a_path, b_path);
  dofc->add_option("--cf", cf_text, "CF text; it must hold at the pose")->required();
  dofc->add_option("--pose", pose_text, "Pose of A")->required();
  dofc->add_flag("--json", as_json, "Print {\"dof\", \"keeping_axes\"}");

  if (argc > 1 && argv[1][0] != '-') {
    const std::string sub = argv[1];
    bool known = false;
    for (const auto* c : app.get_subcommands({})) known = known || c->get_name() == sub;
    if (!known) {
      std::string names;
      for (const auto* c : app.get_subcommands({})) names += (names.empty() ? "" : ", ") + c->get_name();
      std::cerr << "cstate: error: unknown subcommand '" << sub << "' (expected one of " << names << ")\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "cstate: error: " << one_line(e.what()) << " (see 'cstate --help')\n";
    return 2;
  }

  try {
    if (*inspect) return run_inspect(model, as_json, elements);
    if (*pen) return run_penetrates(a_path, b_path, pose_text, as_json);
    if (*det) return run_detect(a_path, b_path, pose_text, as_json);
    if (*lcn) return run_lcn(a_path, b_path, cf_text, as_json, limit);
    if (*mcn) return run_mcn(a_path, b_path, cf_text, candidates, max_added, as_json, limit);
    if (*dofc) return run_dof(a_path, b_path, cf_text, pose_text, as_json);
  } catch (const cstate::Input_error& e) {
    std::cerr << "cstate: error: " << one_line(e.what()) << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "cstate: internal error: " << one_line(e.what()) << "\n";
    return 1;
  }
  return 2;
}
