#include "io/option_schema.hpp"

#include <stdexcept>

#include "model/contact/contact_geometry_table.hpp"

namespace wtsim::io {
namespace {

CommandOptionSpec shared(std::string command, std::string option, const std::string& case_key) {
  const ParameterSpec* spec = find_parameter(case_key);
  if (!spec) throw std::logic_error("option schema: no case key " + case_key);
  return {std::move(command), std::move(option), case_key, *spec};
}
CommandOptionSpec real(std::string command, std::string option, std::string unit, std::optional<Bound> lo,
                       std::optional<Bound> hi, std::string doc) {
  ParameterSpec s{command + " " + option, ParameterType::real, std::move(unit), 0.0, lo, hi, {}, std::move(doc)};
  return {std::move(command), std::move(option), "", std::move(s)};
}
CommandOptionSpec integer(std::string command, std::string option, std::optional<Bound> lo, std::optional<Bound> hi,
                          std::string doc) {
  ParameterSpec s{command + " " + option, ParameterType::integer, "1", 0LL, lo, hi, {}, std::move(doc)};
  return {std::move(command), std::move(option), "", std::move(s)};
}
constexpr Bound above(double v) { return {v, false}; }
constexpr Bound at_least(double v) { return {v, true}; }
constexpr Bound at_most(double v) { return {v, true}; }

std::vector<CommandOptionSpec> build() {
  // the coupled model looks the contact geometry up in the default table: the static contact
  // command answers over the same lateral range
  const contact::ContactTableOptions table;
  std::vector<CommandOptionSpec> out;
  for (const char* command : {"contact", "geometry"}) {  // tools/wtsim/profile_options.cpp
    out.push_back(shared(command, "--gauge", "track.gauge"));
    out.push_back(shared(command, "--rolling-radius", "wheelset.nominal_rolling_radius"));
    out.push_back(real(command, "--back-to-back", "m", at_least(1.0), at_most(1.7),
                       "Wheel back-to-back distance (must also be below the gauge)"));
    out.push_back(real(command, "--smooth", "m", at_least(0.0), at_most(0.01),
                       "Gaussian smoothing length of file profiles (0: none)"));
  }
  out.push_back(shared("contact", "--friction", "contact.friction_coefficient"));
  out.push_back(shared("contact", "--E", "contact.youngs_modulus"));
  out.push_back(shared("contact", "--nu", "contact.poisson_ratio"));
  out.push_back(shared("contact", "--strips", "contact.strips"));
  out.push_back(shared("contact", "--cells", "contact.cells_per_strip"));
  out.push_back(real("contact", "--shift", "m", at_least(table.dy_min), at_most(table.dy_max),
                     "Wheelset lateral shift: the range of the coupled model's contact geometry table"));
  out.push_back(real("contact", "--yaw", "rad", at_least(-0.05), at_most(0.05), "Wheelset yaw angle"));
  out.push_back(real("contact", "--halfspace-cell", "m", at_least(2e-5), at_most(2e-3),
                     "Cell size of the exact half-space reference (--normal halfspace); its cost grows as d^-4"));
  out.push_back(real("contact", "--load", "N", above(0.0), at_most(500e3),
                     "Normal load on the wheel (up to the largest axle load of the case schema)"));
  out.push_back(real("contact", "--strip-law-calibration-load", "N", above(0.0), at_most(500e3),
                     "Load at which the strip law's bed constant matches the normal model on the centred row "
                     "(--normal-energy strip_law; default the contact's own load; the coupled model uses half "
                     "the axle load)"));
  out.push_back(real("contact", "--approach", "m", at_least(-0.01), at_most(0.5e-3),
                     "Approach of the undeformed surfaces (0.5 mm is several MN on steel)"));
  out.push_back(integer("modes", "--shapes", at_least(0), at_most(100), "Section shapes written with -o"));
  out.push_back(real("spectrum", "--fmin", "Hz", above(0.0), at_most(10e6), "Lowest band (nominal centre)"));
  out.push_back(real("spectrum", "--fmax", "Hz", above(0.0), at_most(10e6), "Highest band (nominal centre)"));
  out.push_back(real("spectrum", "--reference", "", above(0.0), at_most(1e30),
                     "dB reference in the unit of the variable"));
  out.push_back(integer("spectrum", "--segment", at_least(16), at_most(1 << 26), "Welch segment length, samples"));
  out.push_back(real("mesh", "--length", "m", above(0.0), at_most(100.0), "Rail length to extrude"));
  out.push_back(integer("mesh", "--axial-elements", at_least(1), at_most(10000), "Quadratic elements along the rail"));
  out.push_back(integer("mesh", "--segments", at_least(8), at_most(720), "Circumferential segments of the wheelset"));
  return out;
}

}  // namespace

const std::vector<CommandOptionSpec>& command_option_schema() {
  static const std::vector<CommandOptionSpec> table = build();
  return table;
}

const CommandOptionSpec& command_option(const std::string& command, const std::string& option) {
  for (const auto& o : command_option_schema())
    if (o.command == command && o.option == option) return o;
  throw std::logic_error("option schema: no entry for wtsim " + command + " " + option);
}

}  // namespace wtsim::io
