#include "cli.hpp"

#include "cstate/kernel/error.hpp"

#include <fstream>
#include <iostream>

namespace cstate::cli {

void add_models(CLI::App* sub, std::string& a_path, std::string& b_path) {
  sub->add_option("A", a_path, "Model A (moving, placed by the pose)")->required();
  sub->add_option("B", b_path, "Model B (fixed)")->required();
}

void add_pose(CLI::App* sub, std::string& pose_text, const std::string& what) {
  sub->add_option("--pose", pose_text, what + ": \"q=W,X,Y,Z t=X,Y,Z\" (exact numbers)")->required();
}

void emit(const std::string& text) { std::cout << text << std::flush; }

nlohmann::json read_json_file(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw Input_error("cannot open '" + excerpt(file) + "'");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw Input_error("'" + excerpt(file) + "' is not valid JSON: " + e.what());
  }
}

}  // namespace cstate::cli
