# The `cstate` program: a thin front end, one file per command group (app/cli.hpp).
add_executable(cstate main.cpp cli.cpp model_commands.cpp contact_commands.cpp motion_commands.cpp graph_commands.cpp)
target_link_libraries(cstate PRIVATE cstate::contact cstate::contact_io cstate::graph cstate::graph_io CLI11::CLI11 cstate_allocator cstate_warnings)
