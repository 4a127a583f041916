#include "runner/linear_growth_setup.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "io/growth_settings.hpp"
#include "io/input_error.hpp"
#include "io/model_factory.hpp"
#include "model/contact/creepage.hpp"
#include "model/system/coupled_model.hpp"
#include "model/system/moving_frame_receptance.hpp"
#include "model/system/receptance.hpp"
#include "model/wear/wear_grid.hpp"
#include "model/wheelset/rigid_wheelset.hpp"

namespace wtsim::runner {
namespace {

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// The wear-rate field d'(x, s) of a patch on the local grid: one deposit of one metre of
/// rolling with the contact point at x = 0 puts d' × 1 m into every grid cell under the patch.
std::vector<double> wear_rate_field(const contact::ContactPatchField& field, const wear::WearGridSpec& spec,
                                    double rail_y, double speed, const wear::WearLawParameters& law) {
  wear::WearGrid grid(spec);
  const double volume = grid.deposit(field, 0.0, rail_y, 1.0, speed, law);
  if (grid.volume_outside() > 1e-6 * volume)
    throw std::runtime_error("linear growth model: the patch reaches beyond the local wear grid (lateral band "
                             "growth.lateral_min … growth.lateral_max too narrow for the patch?)");
  return grid.depth();
}

std::vector<double> central_difference(const std::vector<double>& plus, const std::vector<double>& minus, double step) {
  std::vector<double> d(plus.size());
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = (plus[i] - minus[i]) / (2.0 * step);
  return d;
}

}  // namespace

LinearGrowthResult linear_growth(const io::CaseParameters& c, const LinearGrowthOptions& options) {
  const io::GrowthSettings g = io::growth_settings(c);
  if (g.passages.empty()) throw io::InputError(c.source_file + ": the linear growth model needs a [[growth.traffic]] entry");
  if (c.text("wheelset.model") != "rigid")
    c.reject("wheelset.model", "the linear growth model takes the wheel receptance of the rigid wheelset; set \"rigid\"");
  if (options.wavelengths.empty()) throw io::InputError("linear growth model: no wavelengths given");
  for (double l : options.wavelengths)
    if (!(l > 0.0) || !std::isfinite(l))
      throw io::InputError("linear growth model: wavelength " + num(l) + " m, expected > 0");
  if (options.bay_positions < 1) throw io::InputError("linear growth model: bay positions must be >= 1");
  // the passage of the first traffic entry, as the loop resolves it (runner/growth_loop.cpp)
  const auto& tp = g.passages.front();
  const io::CaseParameters pc = io::parse_case_text(
      c.canonical_toml(), c.source_file,
      {"wheelset.speed=" + num(tp.speed), "wheelset.axle_load=" + num(tp.axle_load),
       "contact.friction_coefficient=" + num(tp.friction_coefficient),
       "contact.longitudinal_creepage=" + num(tp.longitudinal_creepage), "wheelset.drive_torque=" + num(tp.drive_torque),
       // the operating point is that of the smooth rail (the roughness is the linear input)
       "excitation.type=\"none\"", "solver.end_time=" + num((g.grid.x_end + g.run_out_distance) / tp.speed)});
  const double V = tp.speed;
  auto model = io::build_model(pc);
  auto* cm = dynamic_cast<system::CoupledModel*>(model.get());
  if (cm == nullptr) c.reject("track.model", "the linear growth model needs the flexible track");
  const auto* rigid = dynamic_cast<const wheelset::RigidWheelset*>(&cm->wheelset());
  if (rigid == nullptr) c.reject("wheelset.model", "the linear growth model needs the rigid wheelset");
  const double t0 = -pc.real("solver.run_in_distance") / V;
  const std::vector<double> y = cm->static_equilibrium(t0);
  const int wheel = g.rail, other = 1 - g.rail;
  (void)cm->contact_state(other, t0, y.data());  // its contact map (the second wheel of the symmetric load)
  const system::WheelRailContactState state = cm->contact_state(wheel, t0, y.data());
  if (!(state.normal_force > 0.0))
    throw std::runtime_error("linear growth model: the recorded wheel is out of contact at static equilibrium");
  auto& coupling = cm->coupling(wheel);

  LinearGrowthResult out;
  out.speed = V;
  out.normal_force = state.normal_force;
  out.approach = state.approach;
  out.contact_angle = state.contact_angle;
  out.semi_axis_x = state.semi_axis_x;
  out.semi_axis_y = state.semi_axis_y;
  out.adhesion_fraction = state.adhesion_fraction;
  out.creepages = state.creepages;
  out.wheel_mass = rigid->mass();
  out.sleeper_spacing = pc.real("track.sleeper_spacing");

  // 1. contact tangent and frame (Hertz/EKP normal stiffness, FASTSIM creep of this patch)
  const auto lin = coupling.linearise_force();
  const auto frame = contact::contact_frame(state.contact_angle, coupling.settings().side);
  wear::LinearContact contact;
  contact.stiffness = lin.stiffness;
  contact.damping = lin.damping;
  contact.normal = frame.normal;
  contact.longitudinal = frame.longitudinal;
  contact.lateral = frame.lateral;
  contact.speed = V;
  out.contact_stiffness = -frame.normal.dot(lin.stiffness * frame.normal);

  // 2. wear-rate field and its derivatives (central differences at fixed geometry)
  wear::WearGridSpec spec;
  const double half = std::max(0.02, 3.0 * state.semi_axis_x);
  spec.x_start = -half;
  spec.x_end = half;
  spec.dx = options.map_dx;
  spec.s_min = g.grid.s_min;
  spec.s_max = g.grid.s_max;
  spec.ds = g.grid.ds;
  const auto field_at = [&](double approach, const contact::Creepages& cr) {
    return wear_rate_field(coupling.patch_at(approach, cr), spec, state.rail_y, V, g.law);
  };
  wear::PatchWearSensitivity w;
  w.dx = spec.dx;
  w.ns = spec.ns();
  for (std::size_t i = 0; i < spec.nx(); ++i) w.x.push_back(spec.x_centre(i));
  const contact::Creepages c0 = state.creepages;
  w.rate = field_at(state.approach, c0);
  const double hd = options.approach_step, hc = options.creepage_step;
  w.d_approach = central_difference(field_at(state.approach + hd, c0), field_at(state.approach - hd, c0), hd);
  auto cp = c0, cm_ = c0;
  cp.longitudinal += hc;
  cm_.longitudinal -= hc;
  w.d_longitudinal = central_difference(field_at(state.approach, cp), field_at(state.approach, cm_), hc);
  cp = cm_ = c0;
  cp.lateral += hc;
  cm_.lateral -= hc;
  w.d_lateral = central_difference(field_at(state.approach, cp), field_at(state.approach, cm_), hc);
  (void)coupling.patch_at(state.approach, c0);  // the evaluation's patch again
  const auto weights = wear::lateral_weights(w);
  out.depth_per_axle = wear::line_filter(w, weights, w.rate, 0.0).real();
  double x_lo = HUGE_VAL, x_hi = -HUGE_VAL, peak = 0.0;
  for (std::size_t i = 0; i < w.x.size(); ++i)
    for (std::size_t j = 0; j < w.ns; ++j) peak = std::max(peak, w.rate[i * w.ns + j]);
  for (std::size_t i = 0; i < w.x.size(); ++i)
    for (std::size_t j = 0; j < w.ns; ++j)
      if (w.rate[i * w.ns + j] > 1e-6 * peak) x_lo = std::min(x_lo, w.x[i] - 0.5 * w.dx), x_hi = std::max(x_hi, w.x[i] + 0.5 * w.dx);
  out.wear_length = x_hi - x_lo;

  // 3. frequencies and the wheel receptance: P (K − ω²M + iωC)⁻¹ (Pᵀ + P_otherᵀ S), S mirroring
  // the force of the recorded wheel onto the other one (equal roughness on both rails)
  out.wavelengths = options.wavelengths;
  std::vector<double> freqs;
  for (double l : options.wavelengths) freqs.push_back(V / l);
  using cd = std::complex<double>;
  const int nq = rigid->dof_count();
  const Eigen::MatrixXd P = coupling.wheel_contact_map().leftCols(nq);
  const Eigen::MatrixXd P_other = cm->coupling(other).wheel_contact_map().leftCols(nq);
  const Eigen::Matrix3d mirror = Eigen::Vector3d(1.0, -1.0, 1.0).asDiagonal();
  const Eigen::MatrixXd load_map = P.transpose() + P_other.transpose() * mirror;
  std::vector<Eigen::Matrix3cd> wheel_receptance;
  for (double f : freqs) {
    const double om = 2.0 * std::numbers::pi * f;
    const Eigen::MatrixXcd dyn = (rigid->stiffness_matrix() - om * om * rigid->mass_matrix()).cast<cd>() +
                                 cd(0.0, om) * rigid->damping_matrix().cast<cd>();
    wheel_receptance.emplace_back(P.cast<cd>() * dyn.partialPivLu().solve(load_map.cast<cd>()));
  }

  // 4. rail receptance at the contact probe: discrete supports at V = 0 per position in the bay
  // (sleeper at x_c − x_b); continuous support in the moving frame at V (one position)
  const int rail = coupling.settings().rail;
  const auto& setup = cm->track().rail_setup(rail);
  const double xc = coupling.settings().contact_x;
  const bool discrete = setup.kind == system::SupportKind::discrete;
  const int positions = discrete ? options.bay_positions : 1;
  for (int b = 0; b < positions; ++b) {
    const double xb = out.sleeper_spacing * double(b) / double(positions);
    out.bay_position.push_back(xb);
    const auto rail_receptance =
        discrete ? system::TrackReceptance(setup.basis, setup.supports, xc - xb)
                       .point_matrices(freqs, xc, coupling.rail_contact_probe())
                 : system::moving_frame_point_receptance(cm->track(), rail, coupling.rail_contact_probe(), xc, freqs);
    std::vector<wear::LinearGrowthPoint> row;
    for (std::size_t k = 0; k < freqs.size(); ++k)
      row.push_back(wear::linear_growth_point(contact, w, weights, wheel_receptance[k], rail_receptance[k],
                                              options.wavelengths[k]));
    out.local.push_back(std::move(row));
  }
  for (std::size_t k = 0; k < freqs.size(); ++k) {
    std::vector<wear::LinearGrowthPoint> column;
    for (const auto& row : out.local) column.push_back(row[k]);
    out.bay_mean.push_back(wear::mean_point(column));
  }
  return out;
}

}  // namespace wtsim::runner
