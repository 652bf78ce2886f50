# cstate::graph — contact state graphs: GCR growth, merging, search (Boost.Graph).
add_library(cstate_graph src/gcr.cpp)
add_library(cstate::graph ALIAS cstate_graph)
target_include_directories(cstate_graph PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cstate_graph PUBLIC cstate::contact Boost::graph PRIVATE cstate_warnings)

# cstate::graph_io — JSON (cstate-graph/1), GraphML, DOT and SVG exports.
add_library(cstate_graph_io src/io.cpp)
add_library(cstate::graph_io ALIAS cstate_graph_io)
target_link_libraries(cstate_graph_io PUBLIC cstate::graph cstate::contact_io nlohmann_json::nlohmann_json PRIVATE cstate_warnings)
