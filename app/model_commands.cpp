// app/model_commands.cpp — one model or a pair without contacts: inspect, penetrates.
#include "cli.hpp"

#include "cstate/kernel/non_penetration.hpp"
#include "cstate/kernel/pose.hpp"
#include "cstate/kernel/read_polyhedron.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <memory>
#include <sstream>

namespace cstate::cli {
namespace {

using nlohmann::json;

std::string id(Element_kind kind, std::size_t index) { return to_string(Element_ref{kind, static_cast<int>(index)}); }

json element_json(const Polyhedron& p) {

  json vs = json::array(), es = json::array(), fs = json::array();
  for (std::size_t i = 0; i < p.vertices().size(); ++i) {
    const auto& v = p.vertices()[i];
    json e = {{"id", id(Element_kind::vertex, i)},
              {"point", {to_string(v.point.x), to_string(v.point.y), to_string(v.point.z)}},
              {"kind", to_string(v.kind)},
              {"input_index", v.input_index}};
    json ee = json::array(), ff = json::array();
    for (int k : v.edges) ee.push_back(id(Element_kind::edge, k));
    for (int k : v.faces) ff.push_back(id(Element_kind::face, k));
    e["edges"] = ee;
    e["faces"] = ff;
    vs.push_back(e);
  }
  for (std::size_t i = 0; i < p.edges().size(); ++i) {
    const auto& d = p.edges()[i];
    es.push_back({{"id", id(Element_kind::edge, i)},
                  {"vertices", {id(Element_kind::vertex, d.vertices[0]), id(Element_kind::vertex, d.vertices[1])}},
                  {"face_left", id(Element_kind::face, d.face_left)},
                  {"face_right", id(Element_kind::face, d.face_right)},
                  {"convex", d.convex}});
  }
  for (std::size_t i = 0; i < p.faces().size(); ++i) {
    const auto& f = p.faces()[i];
    json loops = json::array();
    for (const auto& l : f.loops) {
      json jl = json::array();
      for (int v : l) jl.push_back(id(Element_kind::vertex, v));
      loops.push_back(jl);
    }
    json ee = json::array();
    for (int k : f.edges) ee.push_back(id(Element_kind::edge, k));
    fs.push_back({{"id", id(Element_kind::face, i)},
                  {"normal", {to_string(f.normal.x), to_string(f.normal.y), to_string(f.normal.z)}},
                  {"offset", to_string(f.offset)},
                  {"loops", loops},
                  {"edges", ee},
                  {"input_faces", f.input_faces}});
  }
  return {{"vertex_list", vs}, {"edge_list", es}, {"face_list", fs}};
}

struct Inspect_options {
  std::string model;
  bool json = false, elements = false, pieces = false;
};

int run_inspect(const Inspect_options& o) {
  const Polyhedron p = read_polyhedron(o.model);
  // The convex decomposition is paid only when asked for (--pieces).
  std::optional<Body> body;
  if (o.pieces) body.emplace(p);
  std::size_t kinds[3] = {0, 0, 0}, holed = 0;
  for (const auto& v : p.vertices()) ++kinds[static_cast<int>(v.kind)];
  for (const auto& f : p.faces()) holed += f.loops.size() > 1 ? 1 : 0;
  std::ostringstream out;
  if (o.json) {
    json j = {{"model", o.model},
              {"vertices", p.vertices().size()},
              {"edges", p.edges().size()},
              {"faces", p.faces().size()},
              {"convex_edges", p.convex_edge_count()},
              {"concave_edges", p.concave_edge_count()},
              {"convex_vertices", kinds[0]},
              {"concave_vertices", kinds[1]},
              {"saddle_vertices", kinds[2]},
              {"faces_with_holes", holed},
              {"input_vertices", p.input_points().size()},
              {"input_triangles", p.triangles().size()},
              {"volume", to_string(p.volume())},
              {"is_convex", p.is_convex()}};
    if (body) j["convex_pieces"] = body->piece_count();
    if (o.elements) j.update(element_json(p));
    out << j.dump(o.elements ? 2 : -1) << "\n";
  } else {
    out << "model " << o.model << "\n"
        << "  vertices " << p.vertices().size() << " (convex " << kinds[0] << ", concave " << kinds[1] << ", saddle "
        << kinds[2] << ")\n"
        << "  edges    " << p.edges().size() << " (convex " << p.convex_edge_count() << ", concave "
        << p.concave_edge_count() << ")\n"
        << "  faces    " << p.faces().size() << " (" << holed << " with holes)\n";
    if (body) out << "  convex pieces " << body->piece_count() << "\n";
    out << "  volume   " << to_string(p.volume()) << "\n";
    if (o.elements) {
      for (std::size_t i = 0; i < p.vertices().size(); ++i)
        out << "  v" << i << " (" << to_string(p.vertices()[i].point) << ") "
            << to_string(p.vertices()[i].kind) << "\n";
      for (std::size_t i = 0; i < p.edges().size(); ++i) {
        const auto& e = p.edges()[i];
        out << "  e" << i << " v" << e.vertices[0] << "-v" << e.vertices[1] << " between f" << e.face_left << " and f"
            << e.face_right << " " << (e.convex ? "convex" : "concave") << "\n";
      }
      for (std::size_t i = 0; i < p.faces().size(); ++i) {
        const auto& f = p.faces()[i];
        out << "  f" << i << " normal (" << to_string(f.normal) << ") offset " << to_string(f.offset)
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
  emit(out.str());
  return 0;
}

struct Penetrates_options {
  std::string a, b, pose;
  bool json = false;
};

int run_penetrates(const Penetrates_options& o) {
  const Pose pose = parse_pose(o.pose);
  const Polyhedron a = read_polyhedron(o.a), b = read_polyhedron(o.b);
  const Body ba(a), bb(b);
  const Relation r = relation(ba, bb, pose);
  emit(o.json ? json{{"relation", to_string(r)}}.dump() + "\n" : std::string(to_string(r)) + "\n");
  return 0;
}

}  // namespace

void add_model_commands(CLI::App& app, Registry& out) {
  auto in = std::make_shared<Inspect_options>();
  auto* inspect = app.add_subcommand("inspect", "Validate a model (OFF/OBJ) and print its element counts");
  inspect->add_option("MODEL", in->model, "Model file (.off or .obj)")->required();
  inspect->add_flag("--json", in->json, "Print one JSON object");
  inspect->add_flag("--elements", in->elements, "Also list every vertex, edge and face with its relations");
  inspect->add_flag("--pieces", in->pieces, "Also compute the exact convex decomposition and count its pieces");
  out.push_back({inspect, [in] { return run_inspect(*in); }});

  auto pe = std::make_shared<Penetrates_options>();
  auto* pen = app.add_subcommand("penetrates", "Exact relation (separated/touching/penetrating) of A at a pose and B");
  add_models(pen, pe->a, pe->b);
  add_pose(pen, pe->pose);
  pen->add_flag("--json", pe->json, "Print {\"relation\": ...}");
  out.push_back({pen, [pe] { return run_penetrates(*pe); }});
}

}  // namespace cstate::cli
