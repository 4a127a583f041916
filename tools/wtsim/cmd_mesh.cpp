// `wtsim mesh rail [CASE.toml] [--length L --axial-elements N] --export FILE.inp`: the rail
// section of the case extruded to a 3D quadratic-wedge mesh in Abaqus/CalculiX format.
#include <fstream>
#include <iostream>
#include <memory>

#include "io/abaqus_export.hpp"
#include "io/input_error.hpp"
#include "io/rail_section_factory.hpp"
#include "io/wheelset_factory.hpp"
#include "model/wheelset/revolved_mesh.hpp"
#include "tools/wtsim/case_options.hpp"
#include "tools/wtsim/commands.hpp"
#include "tools/wtsim/ranged_option.hpp"

namespace wtsim::cli {

Command add_mesh_command(CLI::App& app) {
  auto* sub = app.add_subcommand("mesh", "Export the 3D FE mesh of the rail (extruded) or the wheelset (revolved) in Abaqus .inp format");
  struct Args {
    std::string component, case_file, output;
    std::vector<std::string> overrides;
    double length = 0.6;
    int axial = 12;
    int segments = 48;
  };
  auto a = std::make_shared<Args>();
  sub->add_option("COMPONENT", a->component, "rail or wheelset")->required()->check(CLI::IsMember({"rail", "wheelset"}));
  sub->add_option("CASE", a->case_file, "Case file (default: built-in case) for track.rail.* keys");
  sub->add_option("--set", a->overrides, "Override a case parameter: key=value")->take_all();
  add_ranged_option(sub, "--length", a->length, "Rail length to extrude, m")->capture_default_str();
  add_ranged_option(sub, "--axial-elements", a->axial, "Quadratic elements along the length")->capture_default_str();
  add_ranged_option(sub, "--segments", a->segments, "Wheelset: circumferential segments of the revolved mesh")
      ->capture_default_str();
  sub->add_option("--export", a->output, "Output .inp file")->required();
  return {sub, [a] {
            const auto c = a->case_file.empty() ? io::default_case(a->overrides) : io::load_case(a->case_file, a->overrides);
            if (a->component == "wheelset") {
              const auto section = geometry::build_wheelset_section(io::wheelset_parameters(c));
              std::ofstream out(a->output);
              if (!out) throw io::InputError(a->output + ": error: cannot write the mesh file");
              wheelset::write_wheelset_inp(out, section, a->segments);
              std::cout << "wheelset mesh: " << section.mesh.element_count() << " half-section elements revolved in "
                        << a->segments << " segments, mirrored -> " << a->output << "\n";
              return 0;
            }
            const auto s = io::rail_section(c);
            std::ofstream out(a->output);
            if (!out) throw io::InputError(a->output + ": error: cannot write the mesh file");
            try {
              io::write_extruded_section_inp(out, *s.mesh, a->length, a->axial, c.real("track.rail.youngs_modulus"),
                                             c.real("track.rail.poisson_ratio"), c.real("track.rail.density"),
                                             "wtsim rail " + c.text("track.rail.profile") + ", " +
                                                 std::to_string(a->axial) + " C3D15 layers over " +
                                                 std::to_string(a->length) + " m");
            } catch (const std::invalid_argument& e) {
              throw io::InputError(std::string("wtsim mesh rail: ") + e.what());
            }
            std::cout << "rail mesh: " << s.mesh->node_count() << " section nodes, " << s.mesh->element_count()
                      << " triangles x " << a->axial << " layers = " << s.mesh->element_count() * a->axial
                      << " C3D15 elements -> " << a->output << "\n";
            return 0;
          }};
}

}  // namespace wtsim::cli
