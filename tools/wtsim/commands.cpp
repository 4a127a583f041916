#include "tools/wtsim/commands.hpp"

#include <iostream>

#include "io/input_error.hpp"
#include "io/netcdf_writer.hpp"

namespace wtsim::cli {
namespace {
std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace

void register_all(CLI::App& app) {
  auto& r = registry();
  r.push_back(add_run_command(app));
  r.push_back(add_check_command(app));
  r.push_back(add_config_command(app));
  r.push_back(add_geometry_command(app));
  r.push_back(add_contact_command(app));
  r.push_back(add_spectrum_command(app));
  r.push_back(add_roughness_command(app));
  r.push_back(add_modes_command(app));
  r.push_back(add_mesh_command(app));
  r.push_back(add_receptance_command(app));
  r.push_back(add_sweep_command(app));
  r.push_back(add_compare_command(app));
  r.push_back(add_grow_command(app));
  r.push_back(add_grow_passage_command(app));
  r.push_back(add_grow_linear_command(app));
  r.push_back(add_version_command(app));
}

int run_selected(CLI::App& /*app*/) {
  for (auto& c : registry()) {
    if (!c.app->parsed()) continue;
    try {
      return c.action();
    } catch (const io::InputError& e) {
      std::cerr << e.what() << "\n";
      return 2;
    } catch (const std::invalid_argument& e) {  // option combinations rejected by a library
      std::cerr << "wtsim " << c.app->get_name() << ": invalid input: " << e.what() << "\n";
      return 2;
    } catch (const io::OutputError& e) {
      std::cerr << "wtsim " << c.app->get_name() << ": output error: " << e.what() << "\n";
      return 1;
    } catch (const std::exception& e) {
      std::cerr << "wtsim " << c.app->get_name() << ": error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "wtsim: no subcommand given (see wtsim --help)\n";
  return 2;
}

}  // namespace wtsim::cli
