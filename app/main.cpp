// cstate — command-line front end: registers the command groups, parses, runs, and maps
// errors to exit statuses (app/cli.hpp).
#include "cli.hpp"

#include "cstate/kernel/error.hpp"

#include <iostream>
#include <new>

namespace {

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  if (s.size() > 2000) s = s.substr(0, 1997) + "...";
  return s;
}

int fail(int status, const char* kind, const std::string& what) {
  std::cerr << "cstate: " << kind << ": " << one_line(what) << "\n";
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace cstate;
  CLI::App app{"cstate — exact contact state graphs between two polyhedra (Xiao & Ji, divide and merge)", "cstate"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Show the help of every subcommand");

  cli::Registry commands;
  cli::add_model_commands(app, commands);
  cli::add_contact_commands(app, commands);
  cli::add_motion_commands(app, commands);
  cli::add_graph_commands(app, commands);

  if (argc > 1 && argv[1][0] != '-') {
    const std::string sub = argv[1];
    bool known = false;
    std::string names;
    for (const auto& c : commands) {
      known = known || c.sub->get_name() == sub;
      if (!names.empty()) names += ", ";
      names += c.sub->get_name();
    }
    if (!known) return fail(2, "error", "unknown subcommand '" + sub + "' (expected one of " + names + ")");
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(2, "error", std::string(e.what()) + " (see 'cstate --help')");
  }

  try {
    for (const auto& c : commands)
      if (*c.sub) return c.run();
  } catch (const Input_error& e) {
    return fail(1, "error", e.what());
  } catch (const Internal_error& e) {  // its message starts with "internal error: "
    std::cerr << "cstate: " << one_line(e.what()) << "\n";
    return 3;
  } catch (const std::bad_alloc&) {
    return fail(3, "internal error", "out of memory");
  } catch (const std::exception& e) {
    // Precondition_error here means the front end let through what it should have refused.
    return fail(3, "internal error", e.what());
  } catch (...) {
    return fail(3, "internal error", "unknown exception");
  }
  return 2;
}
