// `wtsim grow-linear CASE.toml [--wavelengths L1,L2,...] [--positions N] [--json]`: the
// frequency-domain linear growth model (Hempelmann–Knothe type) of a growth case from the case's
// own receptances, contact tangent and wear law (runner/linear_growth_setup.hpp, docs/growth.md
// "Linear growth model"): growth rate per wavelength in dB per 1e5 axles, bay mean and per
// position in the sleeper bay. bench/run_linear_growth.py compares it with `wtsim grow`.
#include <cmath>
#include <complex>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "io/input_error.hpp"
#include "io/json.hpp"
#include "runner/linear_growth_setup.hpp"
#include "tools/wtsim/case_options.hpp"
#include "tools/wtsim/commands.hpp"

namespace wtsim::cli {
namespace {

struct Args {
  CaseOptions c;
  std::string wavelengths = "0.02,0.025,0.0315,0.04,0.05,0.063,0.08,0.1,0.125,0.16,0.2";
  int positions = 8;
  double approach_step = 0.0, creepage_step = 0.0;
  bool json = false;
};

std::vector<double> parse_wavelengths(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !(v > 0.0) || !(v <= 10.0))
      throw io::InputError("--wavelengths '" + text + "': error: '" + item +
                           "' is not a wavelength; expected a comma-separated list of values in (0, 10] m");
    out.push_back(v);
  }
  if (out.empty()) throw io::InputError("--wavelengths: error: empty list; expected wavelengths in m");
  return out;
}

void write_point(io::JsonWriter& w, const wear::LinearGrowthPoint& p) {
  const auto cplx = [&](const char* name, std::complex<double> z) {
    w.key(name).begin_array().value(z.real()).value(z.imag()).end_array();
  };
  w.begin_object();
  w.key("wavelength").value(p.wavelength);
  w.key("frequency").value(p.frequency);
  w.key("growth_rate").value(p.growth_rate);
  cplx("transfer", p.transfer);
  cplx("normal_force", p.normal_force);
  cplx("approach", p.approach);
  cplx("longitudinal_creepage", p.longitudinal_creepage);
  cplx("lateral_creepage", p.lateral_creepage);
  cplx("wear_from_approach", p.wear_from_approach);
  cplx("wear_from_longitudinal", p.wear_from_longitudinal);
  cplx("wear_from_lateral", p.wear_from_lateral);
  w.end_object();
}

int run_grow_linear(const Args& a) {
  runner::LinearGrowthOptions o;
  o.wavelengths = parse_wavelengths(a.wavelengths);
  o.bay_positions = a.positions;
  if (a.approach_step > 0.0) o.approach_step = a.approach_step;
  if (a.creepage_step > 0.0) o.creepage_step = a.creepage_step;
  const auto c = a.c.load();
  const auto r = runner::linear_growth(c, o);
  if (a.json) {
    io::JsonWriter w(std::cout);
    w.begin_object();
    w.key("speed").value(r.speed);
    w.key("normal_force").value(r.normal_force);
    w.key("approach").value(r.approach);
    w.key("contact_angle").value(r.contact_angle);
    w.key("contact_stiffness").value(r.contact_stiffness);
    w.key("semi_axis_x").value(r.semi_axis_x);
    w.key("semi_axis_y").value(r.semi_axis_y);
    w.key("adhesion_fraction").value(r.adhesion_fraction);
    w.key("creepages").begin_array().value(r.creepages.longitudinal).value(r.creepages.lateral).value(r.creepages.spin).end_array();
    w.key("depth_per_axle").value(r.depth_per_axle);
    w.key("wear_length").value(r.wear_length);
    w.key("wheel_mass").value(r.wheel_mass);
    w.key("sleeper_spacing").value(r.sleeper_spacing);
    w.key("bay_position").begin_array();
    for (double v : r.bay_position) w.value(v);
    w.end_array();
    w.key("bay_mean").begin_array();
    for (const auto& p : r.bay_mean) write_point(w, p);
    w.end_array();
    w.key("local").begin_array();
    for (const auto& row : r.local) {
      w.begin_array();
      for (const auto& p : row) write_point(w, p);
      w.end_array();
    }
    w.end_array();
    w.end_object();
    std::cout << "\n";
    return 0;
  }
  std::printf("linear growth model: V = %.3f m/s, N = %.1f N, dN/ddelta = %.4g N/m, a = %.2f mm, b = %.2f mm, "
              "creepages (%.3g, %.3g, %.3g 1/m), wear length %.2f mm, %.4g m per axle\n",
              r.speed, r.normal_force, r.contact_stiffness, 1e3 * r.semi_axis_x, 1e3 * r.semi_axis_y,
              r.creepages.longitudinal, r.creepages.lateral, r.creepages.spin, 1e3 * r.wear_length, r.depth_per_axle);
  std::printf("  lambda [mm]  f [Hz]  |dN/r| [N/um]  growth [dB/1e5 axles], bay mean (min, max over %zu positions)\n",
              r.bay_position.size());
  for (std::size_t k = 0; k < r.bay_mean.size(); ++k) {
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (const auto& row : r.local) lo = std::min(lo, row[k].growth_rate), hi = std::max(hi, row[k].growth_rate);
    const auto& p = r.bay_mean[k];
    std::printf("  %10.2f  %7.1f  %12.4g  %12.4g  (%.4g, %.4g)\n", 1e3 * p.wavelength, p.frequency,
                1e-6 * std::abs(p.normal_force), p.growth_rate, lo, hi);
  }
  return 0;
}

}  // namespace

Command add_grow_linear_command(CLI::App& app) {
  auto* sub = app.add_subcommand("grow-linear",
                                 "Linear (frequency-domain) corrugation growth model of a growth case: dB per 1e5 axles");
  auto a = std::make_shared<Args>();
  a->c.add_to(sub, true);
  sub->add_option("--wavelengths", a->wavelengths, "Roughness wavelengths, m, comma-separated")->capture_default_str();
  sub->add_option("--positions", a->positions, "Positions across the sleeper bay")->check(CLI::Range(1, 256))->capture_default_str();
  sub->add_option("--approach-step", a->approach_step, "Central-difference step of the approach, m (default 2e-7)")
      ->check(CLI::Range(1e-10, 1e-5));
  sub->add_option("--creepage-step", a->creepage_step, "Central-difference step of the creepages (default 2e-6)")
      ->check(CLI::Range(1e-9, 1e-3));
  sub->add_flag("--json", a->json, "Print one JSON object");
  return {sub, [a] { return run_grow_linear(*a); }};
}

}  // namespace wtsim::cli
