// wtsim command-line front end: each subcommand lives in its own cmd_*.cpp and registers
// itself here; main only dispatches and maps errors to exit codes (0 ok, 1 run failure,
// 2 invalid input).
#include <CLI/CLI.hpp>

#include <csignal>
#include <iostream>
#include <string>

#include "io/modal_cache.hpp"
#include "io/netcdf_status.hpp"
#include "tools/wtsim/commands.hpp"

int main(int argc, char** argv) {
  // Progress and summaries go to pipes (`wtsim run 2>&1 | head`): a reader that goes away must
  // not end a run by SIGPIPE, writes then fail with EPIPE and are dropped.
  std::signal(SIGPIPE, SIG_IGN);
  // Beyond a file-size limit (ulimit -f) a write then fails with EFBIG, which every writer
  // reports ("File too large", path, exit 1) and survives, instead of the process being killed.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"wtsim: high-frequency wheelset-track interaction in the time domain"};
  app.require_subcommand(1);
  app.fallthrough();  // global options are accepted after the subcommand too
  app.set_help_all_flag("--help-all", "Help for every subcommand");
  bool no_cache = false;
  app.add_flag("--no-cache", no_cache,
               "Neither read nor write the modal cache ($WTSIM_CACHE_DIR, else ~/.cache/wtsim): bases are rebuilt");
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
  int rc = 0;
  try {
    app.parse(argc, argv);
    wtsim::io::set_modal_cache_enabled_by_default(!no_cache);
    rc = wtsim::cli::run_selected(app);
  } catch (const CLI::ParseError& e) {
    rc = app.exit(e) == 0 ? 0 : 2;
  }
  // After a write failure HDF5 may still hold a file it could not close; its exit handler
  // would then crash (exit 139) — exit_process skips it in that case only.
  wtsim::io::exit_process(rc);
}
