#include "tools/wtsim/profile_options.hpp"

#include "io/input_error.hpp"
#include "tools/wtsim/ranged_option.hpp"

namespace wtsim::cli {

void ProfileOptions::add_to(CLI::App* sub) {
  sub->add_option("--wheel-profile", profiles.wheel, "s1002 or a wheel profile file (.prw, or two columns y z in mm)")
      ->capture_default_str();
  sub->add_option("--rail-profile", profiles.rail, "uic60 or a rail profile file (.prr, or two columns y z in mm)")
      ->capture_default_str();
  sub->add_option("--inclination", inclination, "Rail inclination (tan of the cant), e.g. 1/40, 1/20, 0")
      ->capture_default_str();
  add_ranged_option(sub, "--smooth", profiles.smoothing_length,
                  "Smooth file profiles: Gaussian length scale along the profile, m (0: none)")
      ->capture_default_str();
  add_ranged_option(sub, "--gauge", setup.gauge, "Track gauge, m")->capture_default_str();
  add_ranged_option(sub, "--back-to-back", setup.back_to_back, "Wheel back-to-back distance, m")->capture_default_str();
  add_ranged_option(sub, "--rolling-radius", setup.nominal_rolling_radius, "Nominal rolling radius r0, m")
      ->capture_default_str();
}

geometry::WheelRailSetup ProfileOptions::resolved_setup() const {
  geometry::WheelRailSetup s = setup;
  s.rail_inclination = io::parse_inclination(inclination);
  try {
    s.validate();
  } catch (const std::exception& e) {
    throw io::InputError(std::string("invalid wheel-rail setup: ") + e.what());
  }
  return s;
}

}  // namespace wtsim::cli
