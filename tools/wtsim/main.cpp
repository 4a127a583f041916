// wtsim command-line front end: each subcommand lives in its own cmd_*.cpp and registers
// itself here; main only dispatches and maps errors to exit codes (0 ok, 1 run failure,
// 2 invalid input).
#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

#include "tools/wtsim/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"wtsim: high-frequency wheelset-track interaction in the time domain"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Help for every subcommand");
  wtsim::cli::register_all(app);
  // CLI11 would call an unknown first word a missing subcommand: name it and list the real ones
  const auto is_subcommand = [&](const std::string& name) {
    for (const auto* sub : app.get_subcommands({}))
      if (sub->check_name(name)) return true;
    return false;
  };
  if (argc > 1 && argv[1][0] != '-' && !is_subcommand(argv[1])) {
    std::cerr << "wtsim: error: unknown subcommand '" << argv[1] << "'; the subcommands are:";
    for (const auto* sub : app.get_subcommands({})) std::cerr << " " << sub->get_name();
    std::cerr << " (see wtsim --help)\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  return wtsim::cli::run_selected(app);
}
