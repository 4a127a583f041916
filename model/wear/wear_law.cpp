#include "model/wear/wear_law.hpp"

#include <cmath>
#include <string>
#include <utility>
#include <stdexcept>

namespace wtsim::wear {
namespace {

// µg m-1 mm-2 → kg m-1 m-2 (mass per metre rolled per unit area): 1e-9 kg / 1e-6 m².
constexpr double usfd_rate_to_si = 1e-3;
constexpr double pa_to_n_per_mm2 = 1e-6;

void require(bool ok, const std::string& name, double value, const std::string& expected) {
  if (!ok)
    throw std::invalid_argument("wear law coefficient " + name + " = " + std::to_string(value) + ": expected " +
                                expected);
}
void non_negative(const std::string& name, double v) { require(std::isfinite(v) && v >= 0.0, name, v, ">= 0"); }
void positive(const std::string& name, double v) { require(std::isfinite(v) && v > 0.0, name, v, "> 0"); }

}  // namespace

WearModel parse_wear_model(const std::string& name) {
  if (name == "usfd") return WearModel::usfd;
  if (name == "archard") return WearModel::archard;
  if (name == "frictional_work") return WearModel::frictional_work;
  throw std::invalid_argument("unknown wear model '" + name + "' (expected usfd, archard or frictional_work)");
}

const char* wear_model_name(WearModel m) {
  switch (m) {
    case WearModel::usfd: return "usfd";
    case WearModel::archard: return "archard";
    case WearModel::frictional_work: return "frictional_work";
  }
  return "?";
}

void validate(const WearLawParameters& p) {
  const auto& u = p.usfd;
  const auto& a = p.archard;
  positive("wear.density", p.density);
  positive("wear.archard.hardness", a.hardness);
  positive("wear.archard.pressure_fraction", a.pressure_fraction);
  // every rate coefficient and lower regime bound: finite and >= 0
  const std::pair<const char*, double> non_negatives[] = {
      {"wear.calibration", p.calibration}, {"wear.usfd.k1", u.k1}, {"wear.usfd.k2", u.k2}, {"wear.usfd.k3", u.k3},
      {"wear.usfd.k3_offset", u.k3_offset}, {"wear.usfd.bound_mild", u.bound_mild},
      {"wear.archard.k_low_speed", a.k_low_speed}, {"wear.archard.k_mid_speed", a.k_mid_speed},
      {"wear.archard.k_high_speed", a.k_high_speed}, {"wear.archard.k_seizure", a.k_seizure},
      {"wear.archard.velocity_low", a.velocity_low}, {"wear.frictional_work.energy_coefficient", p.energy_coefficient}};
  for (const auto& [name, value] : non_negatives) non_negative(name, value);
  // regime bounds ascending
  const auto above = [](const char* name, double value, const char* lower_name, double lower) {
    require(std::isfinite(value) && value > lower, name, value, std::string("> ") + lower_name);
  };
  above("wear.usfd.bound_severe", u.bound_severe, "wear.usfd.bound_mild", u.bound_mild);
  above("wear.archard.velocity_high", a.velocity_high, "wear.archard.velocity_low", a.velocity_low);
}

double usfd_rate(const UsfdCoefficients& c, double x) {
  if (!(x > 0.0)) return 0.0;
  if (x < c.bound_mild) return c.k1 * x;
  if (x <= c.bound_severe) return c.k2;
  // The catastrophic line as published starts near zero at the boundary (61.9·77.2 − 4778.7 ≈ 0);
  // it is used as given, never negative.
  return std::max(0.0, c.k3 * x - c.k3_offset);
}

double archard_coefficient(const ArchardCoefficients& c, double sliding_velocity, double pressure) {
  if (pressure > c.pressure_fraction * c.hardness) return c.k_seizure;
  if (sliding_velocity < c.velocity_low) return c.k_low_speed;
  if (sliding_velocity <= c.velocity_high) return c.k_mid_speed;
  return c.k_high_speed;
}

double depth_per_distance(const WearLawParameters& p, const CellWearInput& cell) {
  const double w = cell.work_density;
  if (!(w > 0.0)) return 0.0;  // adhesion cells and cells without contact do not wear
  double depth = 0.0;
  switch (p.model) {
    case WearModel::usfd:
      depth = usfd_rate(p.usfd, w * pa_to_n_per_mm2) * usfd_rate_to_si / p.density;
      break;
    case WearModel::archard: {
      // work per area and rolling distance = |τ| · (sliding distance per rolling distance), so the
      // sliding velocity is V w / |τ|; Archard's depth per sliding distance is k p / H.
      if (!(cell.traction > 0.0)) return 0.0;
      const double slide_per_roll = w / cell.traction;
      const double k = archard_coefficient(p.archard, cell.rolling_speed * slide_per_roll, cell.pressure);
      depth = k * cell.pressure / p.archard.hardness * slide_per_roll;
      break;
    }
    case WearModel::frictional_work:
      depth = p.energy_coefficient * w / p.density;
      break;
  }
  return p.calibration * depth;
}

}  // namespace wtsim::wear
