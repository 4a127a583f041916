#include "io/model_factory.hpp"

#include <cmath>

#include "io/case_plausibility.hpp"
#include "io/coupled_model_factory.hpp"
#include "io/input_error.hpp"
#include "io/roughness_file.hpp"
#include "model/excitation/band_spectrum_roughness.hpp"
#include "model/excitation/sampled_roughness.hpp"
#include "model/system/lumped_vertical_model.hpp"

namespace wtsim::io {
namespace {
excitation::Iso3095Extrapolation iso3095_extrapolation(const std::string& name) {
  if (name == "none") return excitation::Iso3095Extrapolation::none;
  if (name == "slope") return excitation::Iso3095Extrapolation::slope;
  return excitation::Iso3095Extrapolation::flat;  // the schema admits only these three
}
}  // namespace

std::shared_ptr<const excitation::Roughness> build_roughness(const CaseParameters& c, bool right_rail) {
  const auto& type = c.text("excitation.type");
  // the track coordinates the run visits: X = V t for t in [−run_in/V, end_time]
  const double x_min = -c.real("solver.run_in_distance");
  const double x_max = c.real("wheelset.speed") * c.real("solver.end_time");
  if (type == "random") {
    excitation::RandomRoughnessOptions o;
    o.wavelength_min = c.real("excitation.random.wavelength_min");
    o.wavelength_max = c.real("excitation.random.wavelength_max");
    if (o.wavelength_max < o.wavelength_min)
      c.reject("excitation.random.wavelength_max", "must be >= excitation.random.wavelength_min");
    o.components_per_band = int(c.integer("excitation.random.components_per_band"));
    // an independent right rail: the next seed (a different realisation of the same spectrum)
    o.seed = std::uint64_t(c.integer("excitation.random.seed")) + (right_rail ? 1u : 0u);
    o.level_offset = c.real("excitation.random.level_offset");
    o.x_min = x_min - 0.01;
    o.x_max = x_max + 0.01;
    std::shared_ptr<excitation::BandSpectrumRoughness> random;
    try {
      random = std::make_shared<excitation::BandSpectrumRoughness>(
          excitation::iso3095_limit_spectrum(iso3095_extrapolation(c.text("excitation.random.iso3095_extrapolation"))),
          o);
    } catch (const std::invalid_argument& e) {
      c.reject("excitation.random.wavelength_min", e.what());
    }
    // rms from the band mean squares r_i² = (1e-6·10^{L_i/20})²; a Gaussian realisation peaks
    // near 3 rms, which must stay below the largest amplitude a case may give a sinusoid
    double mean_square = 0.0;
    for (const auto& band : random->bands()) mean_square += std::pow(1e-6 * std::pow(10.0, band.level / 20.0), 2);
    const double limit = find_parameter("excitation.sinusoid.amplitude")->max->value;
    if (3.0 * std::sqrt(mean_square) > limit)
      c.reject("excitation.random.level_offset", "implausible roughness: rms " + std::to_string(std::sqrt(mean_square)) +
                                                      " m (peaks near 3 rms) exceeds a third of " + std::to_string(limit) +
                                                      " m; rail roughness is micrometres to a millimetre or two");
    return random;
  }
  if (type == "measured") {
    const std::string key = right_rail ? "excitation.measured.file_right" : "excitation.measured.file";
    const auto& file = c.text(key);
    if (file.empty() && right_rail)
      c.reject("excitation.rails", "independent measured roughness needs excitation.measured.file_right");
    if (file.empty())
      c.reject("excitation.type", "needs excitation.measured.file (a file of two columns: X in m, r)");
    auto s = read_roughness_file(file, c.real("excitation.measured.height_scale"));
    if (s.x.front() > x_min || s.x.back() < x_max)
      c.reject(key, "the file covers X in [" + std::to_string(s.x.front()) + ", " +
                                               std::to_string(s.x.back()) + "] m but the run needs [" +
                                               std::to_string(x_min) + ", " + std::to_string(x_max) +
                                               "] m (run-in distance and speed x end time)");
    return std::make_shared<excitation::SampledRoughness>(std::move(s.x), std::move(s.r));
  }
  if (type == "sinusoid") {
    if (right_rail)
      c.reject("excitation.rails", "independent rails need random or measured roughness (a sinusoid is the same on both)");
    return std::make_shared<excitation::SinusoidalRoughness>(c.real("excitation.sinusoid.wavelength"),
                                                             c.real("excitation.sinusoid.amplitude"),
                                                             c.real("excitation.sinusoid.phase"));
  }
  return std::make_shared<excitation::NoRoughness>();
}

std::unique_ptr<system::SimulationModel> build_model(const CaseParameters& c) {
  check_case_plausibility(c);
  if (c.text("track.model") == "flexible") return build_coupled_model(c);
  if (c.text("wheelset.model") != "rigid")
    c.reject("wheelset.model", "the lumped track carries a rigid wheel only (use track.model = \"flexible\")");
  if (c.text("contact.normal") != "hertz")
    c.reject("contact.normal", "the lumped track uses Hertz contact only (use track.model = \"flexible\" for EKP)");
  // The lumped model reduces the Hertz contact to the principal relative curvatures at the
  // contact point: along the track the wheel's rolling radius (the rail is straight), across it
  // the wheel and rail transverse profile curvatures.
  const double A = 0.5 / c.real("wheelset.nominal_rolling_radius");
  const double B =
      0.5 * (c.real("contact.lumped.wheel_transverse_curvature") + c.real("contact.lumped.rail_transverse_curvature"));
  const contact::HertzContact hertz(A, B, c.real("contact.youngs_modulus"), c.real("contact.poisson_ratio"));
  system::LumpedVerticalParameters p{};
  p.wheel_mass = 0.5 * c.real("wheelset.mass");
  p.wheel_load = 0.5 * c.real("wheelset.axle_load");
  p.rail_mass = c.real("track.lumped.rail_mass");
  p.pad_stiffness = c.real("track.pad.vertical_stiffness");
  p.pad_damping = c.real("track.pad.vertical_damping");
  p.sleeper_mass = c.real("track.sleeper.mass");
  p.ballast_stiffness = c.real("track.ballast.vertical_stiffness");
  p.ballast_damping = c.real("track.ballast.vertical_damping");
  p.speed = c.real("wheelset.speed");
  return std::make_unique<system::LumpedVerticalModel>(p, hertz, build_roughness(c));
}

solver::IntegratorOptions integrator_options(const CaseParameters& c) {
  solver::IntegratorOptions o;
  o.method = solver::parse_method(c.text("solver.method"));
  o.table = o.method == solver::Method::erk ? c.text("solver.erk_table") : c.text("solver.imex_table");
  o.fixed_step = c.text("solver.step_control") == "fixed";
  o.step = o.fixed_step ? c.real("solver.fixed_step") : c.real("solver.initial_step");
  o.relative_tolerance = c.real("solver.relative_tolerance");
  o.absolute_tolerance = c.real("solver.absolute_tolerance");
  o.absolute_tolerance_rate = c.real("solver.absolute_tolerance_rate");
  o.dense_output =
      c.text("solver.dense_output") == "lagrange" ? solver::DenseOutput::lagrange : solver::DenseOutput::hermite;
  o.dense_output_degree = int(c.integer("solver.dense_output_degree"));
  o.max_step = c.real("solver.max_step");
  o.step_control.controller = solver::parse_step_controller(c.text("solver.step_controller"));
  o.step_control.safety_factor = c.real("solver.safety_factor");
  o.step_control.error_bias = c.real("solver.error_bias");
  if (o.step_control.error_bias > 0.0 && o.step_control.error_bias < 1.0)
    c.reject("solver.error_bias", "expected 0 (the method's default) or a value in [1, 100], got " +
                                      std::to_string(o.step_control.error_bias));
  o.step_control.max_growth = c.real("solver.max_step_growth");
  o.step_control.hold_lower = c.real("solver.step_hold_lower");
  o.step_control.hold_upper = c.real("solver.step_hold_upper");
  o.max_steps_per_output = c.integer("solver.max_steps_per_output");
  o.implicit_linearisation = c.boolean("solver.implicit_contact");
  if (o.implicit_linearisation && o.method != solver::Method::imex_ark)
    c.reject("solver.implicit_contact", "the implicit contact linearisation needs solver.method = \"imex-ark\"");
  if (o.fixed_step && (o.method == solver::Method::cvode_bdf || o.method == solver::Method::cvode_adams))
    c.reject("solver.step_control",
             "fixed steps are not available with CVODE (variable order and step); use solver.method = "
             "\"imex-ark\" or \"erk\"");
  const double output_interval = 1.0 / c.real("output.rate");
  if (o.fixed_step && o.step > output_interval * (1 + 1e-12))
    c.reject("solver.fixed_step", "the fixed step must not exceed the output interval 1/output.rate = " +
                                      std::to_string(output_interval) + " s");
  return o;
}

}  // namespace wtsim::io
