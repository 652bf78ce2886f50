#include "cli.hpp"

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

}  // namespace cstate::cli
