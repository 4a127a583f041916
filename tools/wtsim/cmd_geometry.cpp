// `wtsim geometry [--wheel-profile s1002|FILE] [--rail-profile uic60|FILE] [--inclination 1/40]
//  [--range MIN:MAX:STEP] [-o table.nc] [--json]`: builds the contact geometry table, writes it
// (NetCDF) and prints a summary (equivalent conicity at 2 and 4 mm, flange-contact onset).
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>

#include "io/output_file.hpp"
#include "io/contact_table_output.hpp"
#include "io/json.hpp"
#include "tools/wtsim/commands.hpp"
#include "tools/wtsim/profile_options.hpp"

namespace wtsim::cli {
namespace {
void json_optional(io::JsonWriter& w, const char* key, const std::optional<double>& v) {
  w.key(key);
  if (v)
    w.value(*v);
  else
    w.null();
}
std::string text(const std::optional<double>& v, double scale, const char* unit) {
  return v ? std::to_string(*v * scale) + " " + unit : std::string("none in range");
}
}  // namespace

Command add_geometry_command(CLI::App& app) {
  auto* sub = app.add_subcommand("geometry", "Build the wheel-rail contact geometry table and print its summary");
  struct Args {
    ProfileOptions p;
    std::string range = "-0.012:0.012:0.0001", output;
    bool json = false, overwrite = false;
  };
  auto a = std::make_shared<Args>();
  a->p.add_to(sub);
  sub->add_option("--range", a->range, "Wheelset lateral displacement range MIN:MAX:STEP, m")->capture_default_str();
  sub->add_option("-o,--output", a->output, "Write the table to this NetCDF file");
  sub->add_flag("--overwrite", a->overwrite, "Replace an existing output file");
  sub->add_flag("--json", a->json, "Print the summary as one JSON object");
  return {sub, [a] {
            if (!a->output.empty())
              io::check_output_path(a->output, a->overwrite, {a->p.profiles.wheel, a->p.profiles.rail});
            const auto setup = a->p.resolved_setup();
            const auto options = io::parse_lateral_range(a->range);
            const auto wheel = io::load_wheel_profile(a->p.profiles);
            const auto rail = io::load_rail_profile(a->p.profiles);
            const auto t0 = std::chrono::steady_clock::now();
            const contact::ContactGeometryTable table(wheel, rail, setup, options);
            const double build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            const auto s = table.summary();
            if (!a->output.empty())
              io::write_contact_table(table, wheel, rail, a->output, a->overwrite,
                                      "wheel " + a->p.profiles.wheel + ", rail " + a->p.profiles.rail +
                                          ", inclination " + a->p.inclination);
            if (a->json) {
              io::JsonWriter w(std::cout);
              w.begin_object();
              w.key("wheel_profile").value(a->p.profiles.wheel);
              w.key("rail_profile").value(a->p.profiles.rail);
              w.key("rail_inclination").value(setup.rail_inclination);
              w.key("rows").value(table.rows());
              json_optional(w, "equivalent_conicity_2mm", s.conicity_2mm);
              json_optional(w, "equivalent_conicity_3mm", s.conicity_3mm);
              json_optional(w, "equivalent_conicity_4mm", s.conicity_4mm);
              json_optional(w, "flange_contact_onset_left", s.flange_contact_onset_left);
              json_optional(w, "flange_contact_onset_right", s.flange_contact_onset_right);
              json_optional(w, "second_contact_onset_left", s.second_contact_onset_left);
              json_optional(w, "second_contact_onset_right", s.second_contact_onset_right);
              w.key("contact_jumps_left").value(s.jumps_left);
              w.key("contact_jumps_right").value(s.jumps_right);
              w.key("build_time_ms").value(build_ms);
              w.key("output").value(a->output);
              w.end_object();
              std::cout << "\n";
              return 0;
            }
            std::cout << "contact geometry: wheel " << a->p.profiles.wheel << " on rail " << a->p.profiles.rail
                      << ", inclination " << a->p.inclination << ", gauge " << setup.gauge << " m, back-to-back "
                      << setup.back_to_back << " m\n"
                      << "  " << table.rows() << " rows over " << a->range << " m, built in " << build_ms << " ms\n"
                      << "  equivalent conicity: " << (s.conicity_2mm ? std::to_string(*s.conicity_2mm) : "n/a")
                      << " at 2 mm, " << (s.conicity_4mm ? std::to_string(*s.conicity_4mm) : "n/a") << " at 4 mm\n"
                      << "  flange contact from: left " << text(s.flange_contact_onset_left, 1e3, "mm") << ", right "
                      << text(s.flange_contact_onset_right, 1e3, "mm") << "\n"
                      << "  second contact from: left " << text(s.second_contact_onset_left, 1e3, "mm") << ", right "
                      << text(s.second_contact_onset_right, 1e3, "mm") << "\n"
                      << "  contact-point jumps: left " << s.jumps_left << ", right " << s.jumps_right << "\n";
            if (!a->output.empty()) std::cout << "  table written to " << a->output << "\n";
            return 0;
          }};
}

}  // namespace wtsim::cli
