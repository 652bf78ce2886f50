// app/cli.hpp — what the command groups of the `cstate` program share. Nothing here is
// for library users: every capability lives in the libraries; a command parses, calls, prints.
//
// Conventions of every command:
//  * the whole output is printed at once at the end (emit), never partially;
//  * errors: one line "cstate: error: ..." on stderr, nothing on stdout; exit status
//    0 done, 1 bad input, 2 bad usage, 3 internal error, 4 a definite "no" to a yes/no
//    question;
//  * --help on every subcommand.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace cstate::cli {

/// A subcommand and what runs it once parsed; run() returns the exit status.
struct Command {
  CLI::App* sub = nullptr;
  std::function<int()> run;
};
using Registry = std::vector<Command>;

/// Command groups (one file each).
void add_model_commands(CLI::App& app, Registry& out);    // inspect, penetrates
void add_contact_commands(CLI::App& app, Registry& out);  // detect, lcn, mcn, dof
void add_motion_commands(CLI::App& app, Registry& out);   // certify, events, relax, sample, connect
void add_graph_commands(CLI::App& app, Registry& out);    // gcr, grow, merge, plan

/// The two model positionals every pair command takes.
void add_models(CLI::App* sub, std::string& a_path, std::string& b_path);
/// The --pose option.
void add_pose(CLI::App* sub, std::string& pose_text, const std::string& what = "Pose of A");

/// Writes the whole output to stdout at once.
void emit(const std::string& text);

/// Reads a JSON file; Input_error naming the file when it cannot be opened or parsed.
nlohmann::json read_json_file(const std::string& file);

}  // namespace cstate::cli
