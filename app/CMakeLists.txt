add_executable(cstate main.cpp)
target_link_libraries(cstate PRIVATE cstate::kernel nlohmann_json::nlohmann_json CLI11::CLI11 cstate_warnings)
