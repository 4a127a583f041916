#pragma once
// Registry of subcommands. Each cmd_*.cpp defines one add_*_command() that declares its
// options on a CLI11 subcommand and returns the action to run after parsing.
#include <CLI/CLI.hpp>

#include <functional>
#include <vector>

namespace wtsim::cli {

struct Command {
  CLI::App* app;
  std::function<int()> action;  ///< returns the process exit code
};

void register_all(CLI::App& app);
/// Runs the parsed subcommand; maps InputError to exit code 2 and other failures to 1.
int run_selected(CLI::App& app);

Command add_version_command(CLI::App& app);
Command add_config_command(CLI::App& app);
Command add_check_command(CLI::App& app);
Command add_run_command(CLI::App& app);
Command add_geometry_command(CLI::App& app);
Command add_contact_command(CLI::App& app);
Command add_spectrum_command(CLI::App& app);
Command add_roughness_command(CLI::App& app);
Command add_modes_command(CLI::App& app);
Command add_mesh_command(CLI::App& app);
Command add_receptance_command(CLI::App& app);
Command add_sweep_command(CLI::App& app);
Command add_compare_command(CLI::App& app);
Command add_grow_command(CLI::App& app);
Command add_grow_passage_command(CLI::App& app);
Command add_grow_linear_command(CLI::App& app);

}  // namespace wtsim::cli
