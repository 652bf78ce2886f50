add_executable(cstate main.cpp)
target_link_libraries(cstate PRIVATE cstate::contact nlohmann_json::nlohmann_json CLI11::CLI11 cstate_warnings)
