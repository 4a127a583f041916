#include "io/coupled_model_factory.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>

#include "io/input_error.hpp"
#include "io/model_factory.hpp"
#include "io/profile_selection.hpp"
#include "io/rail_section_factory.hpp"
#include "io/support_factory.hpp"
#include "io/wheelset_factory.hpp"
#include "model/rail/rail_cant.hpp"
#include "model/wheelset/flexible_wheelset.hpp"
#include "model/wheelset/rigid_wheelset.hpp"

namespace wtsim::io {
namespace {

struct OutlineCrossing {
  double coordinate;  // y of a crossing of z = const, or z of a crossing of y = const
  double normal_y, normal_z;
};

/// Crossings of the closed counter-clockwise outline with the line {z = value} (along = false)
/// or {y = value} (along = true), with the outward normal of the crossed edge.
std::vector<OutlineCrossing> crossings(const std::vector<Eigen::Vector2d>& outline, double value, bool vertical_line) {
  std::vector<OutlineCrossing> out;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Eigen::Vector2d a = outline[i], b = outline[(i + 1) % outline.size()];
    const int k = vertical_line ? 0 : 1;  // coordinate held fixed on the line
    if ((a[k] - value) * (b[k] - value) > 0.0 || a[k] == b[k]) continue;
    const double s = (value - a[k]) / (b[k] - a[k]);
    const Eigen::Vector2d p = a + s * (b - a), d = (b - a).normalized();
    out.push_back({p[1 - k], d.y(), -d.x()});  // CCW: outward normal = (dz, −dy)
  }
  return out;
}

/// The contact geometry table depends only on the two profiles and the wheel–rail setup, and
/// is about 40 % of a flexible model build; the members of a sweep (validated one after the
/// other at plan time) mostly share it, so the last table built is kept for an identical input.
std::shared_ptr<const contact::ContactGeometryTable> contact_table(const geometry::ProfileCurve& wheel,
                                                                   const geometry::ProfileCurve& rail,
                                                                   const geometry::WheelRailSetup& setup) {
  const auto key_of = [&] {
    std::vector<double> k = {setup.gauge, setup.gauge_measuring_depth, setup.back_to_back, setup.tape_circle_offset,
                             setup.nominal_rolling_radius, setup.rail_inclination, double(wheel.y_samples().size())};
    for (const auto* p : {&wheel, &rail}) {
      k.insert(k.end(), p->y_samples().begin(), p->y_samples().end());
      k.insert(k.end(), p->z_samples().begin(), p->z_samples().end());
    }
    return k;
  };
  static std::mutex guard;
  static std::vector<double> last_key;
  static std::shared_ptr<const contact::ContactGeometryTable> last_table;
  auto key = key_of();
  const std::lock_guard<std::mutex> lock(guard);
  if (last_table && key == last_key) return last_table;
  last_table = std::make_shared<const contact::ContactGeometryTable>(wheel, rail, setup);
  last_key = std::move(key);
  return last_table;
}

}  // namespace

std::vector<system::RailOutputPoint> rail_output_points(const CaseParameters& c) {
  const auto outline = rail_outline(c);
  double z_min = HUGE_VAL, z_max = -HUGE_VAL, y_max = -HUGE_VAL;
  for (const auto& p : outline) z_min = std::min(z_min, p.y()), z_max = std::max(z_max, p.y()), y_max = std::max(y_max, p.x());
  const double height = z_max - z_min;
  std::vector<system::RailOutputPoint> points;
  auto field_side = [&](const std::string& name, double z) {
    const auto xs = crossings(outline, z, false);
    const OutlineCrossing* best = nullptr;
    for (const auto& x : xs)
      if (!best || x.coordinate > best->coordinate) best = &x;
    if (!best) c.reject("track.rail.profile", "no outline at the " + name + " output point height");
    points.push_back({name, best->coordinate, z, best->normal_y, best->normal_z});
  };
  // 1 railhead: field-side face 20 mm below the crown; 2 web: mid-height of the rail
  field_side("railhead", z_max - 0.020);
  field_side("web", z_max - 0.5 * height);
  // 3 foot: upper surface of the foot at 80 % of its half width
  const double y_foot = 0.8 * y_max;
  const auto xs = crossings(outline, y_foot, true);
  const OutlineCrossing* top = nullptr;
  for (const auto& x : xs)
    if (x.normal_z > 0.0 && (!top || x.coordinate > top->coordinate)) top = &x;
  if (!top) c.reject("track.rail.profile", "no foot surface found for the foot output point");
  points.push_back({"foot", y_foot, top->coordinate, top->normal_y, top->normal_z});
  return points;
}

std::unique_ptr<system::CoupledModel> build_coupled_model(const CaseParameters& c, const ModalCacheOptions& cache) {
  const double speed = c.real("wheelset.speed");
  // cheap checks first, before the modal bases are built
  double inclination = 0.0;
  try {
    inclination = parse_inclination(c.text("track.rail_inclination"), "track.rail_inclination");
  } catch (const InputError& e) {
    const std::string what = e.what();
    c.reject("track.rail_inclination", what.substr(what.find("error: ") + 7));
  }
  // rail section cant (tan), "profile" = the contact profile's inclination
  double section_cant = inclination;
  if (c.text("track.rail.cant") != "profile") {
    try {
      section_cant = parse_inclination(c.text("track.rail.cant"), "track.rail.cant");
    } catch (const InputError& e) {
      const std::string what = e.what();
      c.reject("track.rail.cant", what.substr(what.find("error: ") + 7) + " (or \"profile\")");
    }
  }
  auto roughness_left = build_roughness(c);
  auto roughness_right = c.text("excitation.rails") == "independent" ? build_roughness(c, true) : roughness_left;
  // ---- track: two rails on the same basis
  const auto rail = rail_basis(c, cache);
  const auto supports = support_parameters(c);
  const auto variations = sleeper_variations(c, rail.basis->window().bays);
  const bool discrete = c.text("track.support") == "discrete";
  std::vector<system::TrackRailSetup> rails(2);
  for (int r = 0; r < 2; ++r) {
    auto& s = rails[std::size_t(r)];
    s.name = r == 0 ? "left" : "right";
    s.kind = discrete ? system::SupportKind::discrete : system::SupportKind::continuous;
    s.basis = rail.basis;
    s.supports = supports;
    s.variations = variations;
    // inward: the left rail (+Y) turns its top toward −Y, the right one toward +Y (as the
    // contact table turns the profiles, contact_geometry_table.cpp)
    s.cant_angle = rail::inward_cant_angle(r == 0 ? 1.0 : -1.0, section_cant);
  }
  std::unique_ptr<system::TrackSystem> track;
  try {
    track = std::make_unique<system::TrackSystem>(std::move(rails), speed);
  } catch (const std::invalid_argument& e) {
    c.reject("track.support", e.what());
  }
  // ---- wheelset
  std::unique_ptr<wheelset::WheelsetModel> ws;
  std::string ws_text;
  std::vector<double> wheelset_hz;
  if (c.text("wheelset.model") == "flexible") {
    const auto b = wheelset_basis(c, cache);
    try {
      ws = std::make_unique<wheelset::FlexibleWheelset>(b.basis, flexible_wheelset_options(c));
    } catch (const std::invalid_argument& e) {
      c.reject("wheelset.axle_load", e.what());
    }
    for (int k = 0; k < b.basis->size(); ++k) wheelset_hz.push_back(b.basis->frequency_hz(k));
    ws_text = "flexible rotating wheelset (" + std::to_string(b.basis->size()) + " modes to " +
              std::to_string(int(c.real("wheelset.f_max"))) + " Hz)";
  } else {
    const auto section = geometry::build_wheelset_section(wheelset_parameters(c));
    try {
      ws = std::make_unique<wheelset::RigidWheelset>(section, rigid_wheelset_options(c));
    } catch (const std::invalid_argument& e) {
      c.reject("wheelset.axle_load", e.what());
    }
    ws_text = "rigid spinning wheelset";
  }
  // ---- contact geometry
  const auto section_params = wheelset_parameters(c);
  geometry::WheelRailSetup setup;
  setup.gauge = c.real("track.gauge");
  setup.back_to_back = 2.0 * (section_params.tape_circle_y - section_params.tape_circle_offset);
  setup.tape_circle_offset = section_params.tape_circle_offset;
  setup.nominal_rolling_radius = c.real("wheelset.nominal_rolling_radius");
  setup.rail_inclination = inclination;
  ProfileChoice profiles;
  profiles.wheel = c.text("contact.wheel_profile");
  profiles.rail = c.text("contact.rail_profile");
  profiles.wheel_source = "contact.wheel_profile";
  profiles.rail_source = "contact.rail_profile";
  system::CoupledContactSetup contact;
  try {
    setup.validate();
    contact.wheel_tread = std::make_shared<geometry::ProfileCurve>(load_wheel_profile(profiles));
    contact.rail_head = std::make_shared<geometry::ProfileCurve>(load_rail_profile(profiles));
    contact.table = contact_table(*contact.wheel_tread, *contact.rail_head, setup);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    c.reject("contact.wheel_profile", std::string("contact geometry: ") + e.what());
  }
  contact.normal = c.text("contact.normal") == "ekp" ? system::NormalContactModel::ekp : system::NormalContactModel::hertz;
  contact.tangential = c.text("contact.tangential") == "fastsim";
  contact.lateral_potential_force = c.boolean("contact.lateral_potential_force");
  contact.reference = contact::parse_contact_reference(c.text("contact.reference"));
  contact.strip_law_energy = c.text("contact.normal_energy") == "strip_law";
  contact.probe_grid_step = c.real("contact.probe_grid_step");
  contact.solver.youngs_modulus = c.real("contact.youngs_modulus");
  contact.solver.poisson_ratio = c.real("contact.poisson_ratio");
  contact.solver.strips = int(c.integer("contact.strips"));
  contact.solver.cells_per_strip = int(c.integer("contact.cells_per_strip"));
  contact.solver.virtual_penetration_factor = c.real("contact.virtual_penetration_factor");
  contact.friction_coefficient = c.real("contact.friction_coefficient");
  contact.drive_torque = c.real("wheelset.drive_torque");
  contact.prescribed_longitudinal_creepage = c.real("contact.longitudinal_creepage");
  contact.axle_load = c.real("wheelset.axle_load");
  contact.roughness_extent.width = c.real("excitation.lateral_width");
  contact.roughness_extent.centre = c.real("excitation.lateral_centre");
  // ---- roughness per rail
  contact.roughness_left = roughness_left;
  contact.roughness_right = roughness_right;
  // ---- outputs
  system::CoupledOutputOptions out;
  if (c.boolean("output.rail_velocities")) out.rail_points = rail_output_points(c);
  out.modal_amplitudes = c.boolean("output.modal_amplitudes");
  out.wheelset_mode_frequencies = wheelset_hz;
  const std::string description =
      ws_text + " on two " + (c.text("track.rail.section") == "solid" ? "3D solid (SAFE)" : "Timoshenko beam") +
      " rails (" + std::to_string(rail.basis->mode_count()) + " modes each to " +
      std::to_string(int(c.real("track.rail.f_max"))) + " Hz, " + std::to_string(int(c.real("track.window_length"))) +
      " m window) on " + (discrete ? "discrete" : "continuous") + " support, " +
      (contact.normal == system::NormalContactModel::ekp ? "EKP" : "Hertz") + " normal contact, " +
      (contact.tangential ? "FASTSIM" : "no") + " tangential contact";
  try {
    auto model = std::make_unique<system::CoupledModel>(std::move(track), std::move(ws), contact, out, description);
    const int threads = int(c.integer("solver.threads"));
    model->set_threads(threads == 0 ? std::min(2, core::ForkJoin::available_threads()) : threads);
    model->set_rolling_start(c.text("solver.start") == "rolling");
    return model;
  } catch (const std::invalid_argument& e) {
    c.reject("track.model", e.what());
  }
}

}  // namespace wtsim::io
