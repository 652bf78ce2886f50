// cstate/graph/io.hpp — exports of GCR graphs (target cstate_graph_io; graph/README.md).
//
//   JSON "cstate-graph/1" (read and written): everything, exact numbers as strings;
//   GraphML (written) that networkx reads: per node cf (text), dof, seed, pcs, depth, x/y
//     none; per edge relation and segments;
//   DOT (written) for graphviz, and SVG through graphviz's `dot` (Debian `graphviz`).
#pragma once

#include "cstate/graph/contact_state_graph.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace cstate {

nlohmann::json to_json(const Gcr_graph& graph);
/// Reads a cstate-graph/1 object; element ids are checked against the models when given.
/// Throws Input_error naming what is wrong ("graph.edges[3].to: no state 17 (the graph has 12)").
Gcr_graph gcr_graph_from_json(const nlohmann::json& j, std::string_view where, const Polyhedron* a = nullptr,
                              const Polyhedron* b = nullptr);

std::string to_graphml(const Gcr_graph& graph);
std::string to_dot(const Gcr_graph& graph);
/// SVG drawn by graphviz `dot` from to_dot(). Throws Input_error when `dot` is missing or
/// fails (the message says to install graphviz).
std::string to_svg(const Gcr_graph& graph);

/// Writes text to path through a temporary file in the same directory and a rename, so a
/// failure never leaves a partial file. Throws Input_error naming the path.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace cstate
