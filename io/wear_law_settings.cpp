#include "io/wear_law_settings.hpp"

#include <stdexcept>

namespace wtsim::io {

wear::WearLawParameters wear_law_parameters(const CaseParameters& c) {
  wear::WearLawParameters p;
  p.model = wear::parse_wear_model(c.text("wear.model"));  // the schema admits only valid names
  p.density = c.real("wear.density");
  p.calibration = c.real("wear.calibration");
  p.usfd.k1 = c.real("wear.usfd.k1");
  p.usfd.k2 = c.real("wear.usfd.k2");
  p.usfd.k3 = c.real("wear.usfd.k3");
  p.usfd.k3_offset = c.real("wear.usfd.k3_offset");
  p.usfd.bound_mild = c.real("wear.usfd.bound_mild");
  p.usfd.bound_severe = c.real("wear.usfd.bound_severe");
  p.archard.hardness = c.real("wear.archard.hardness");
  p.archard.k_low_speed = c.real("wear.archard.k_low_speed");
  p.archard.k_mid_speed = c.real("wear.archard.k_mid_speed");
  p.archard.k_high_speed = c.real("wear.archard.k_high_speed");
  p.archard.k_seizure = c.real("wear.archard.k_seizure");
  p.archard.velocity_low = c.real("wear.archard.velocity_low");
  p.archard.velocity_high = c.real("wear.archard.velocity_high");
  p.archard.pressure_fraction = c.real("wear.archard.pressure_fraction");
  p.energy_coefficient = c.real("wear.frictional_work.energy_coefficient");
  try {
    wear::validate(p);
  } catch (const std::invalid_argument& e) {
    // the message names the coefficient ("wear law coefficient wear.usfd.bound_severe = …")
    const std::string what = e.what();
    const auto start = what.find("wear.");
    const std::string key = what.substr(start, what.find(' ', start) - start);
    if (find_parameter(key) != nullptr) c.reject(key, what);
    c.reject("wear.model", what);
  }
  return p;
}

}  // namespace wtsim::io
