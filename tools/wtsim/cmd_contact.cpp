// `wtsim contact`: one static wheel–rail contact (normal EKP or Hertz + FASTSIM) at a given
// wheelset shift, for studies and scripted checks; `--strip-study` reproduces the paper's
// Fig. 7 (wear number per unit area vs number of strips).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "io/contact_patch_output.hpp"
#include "io/input_error.hpp"
#include "io/json.hpp"
#include "io/output_file.hpp"
#include "io/parameter_schema.hpp"
#include "model/contact/contact_geometry_table.hpp"
#include "model/contact/contact_reference.hpp"
#include "model/contact/strip_law_energy.hpp"
#include "model/contact/contact_solver.hpp"
#include "model/contact/creepage.hpp"
#include "model/contact/halfspace_normal.hpp"
#include "model/contact/strip_study.hpp"
#include "model/system/contact_potential_gradient.hpp"
#include "tools/wtsim/commands.hpp"
#include "tools/wtsim/profile_options.hpp"
#include "tools/wtsim/ranged_option.hpp"

namespace wtsim::cli {
namespace {

// The case-file default of a key (the static command follows the coupled model's defaults).
std::string schema_text(const char* key) { return std::get<std::string>(io::find_parameter(key)->default_value); }
bool schema_boolean(const char* key) { return std::get<bool>(io::find_parameter(key)->default_value); }

struct Args {
  ProfileOptions p;
  std::string side = "left", creepage = "0,0,0", normal = "ekp", patch, output;
  std::string reference = schema_text("contact.reference");
  std::string normal_energy = schema_text("contact.normal_energy");
  double shift = 0.0, yaw = 0.0, load = 0.0, approach = 0.0, vertical_load = 0.0, friction = 0.3, E = 2.1e11, nu = 0.28;
  double halfspace_cell = 2e-4;  // m, --normal halfspace
  double strip_law_calibration_load = 0.0;  // N, --strip-law-calibration-load (0: the contact's own load)
  int strips = 19, cells = 20;
  bool json = false, strip_study = false, overwrite = false, zero_roll = false;
  bool potential_force = schema_boolean("contact.lateral_potential_force");
  CLI::Option *load_opt = nullptr, *approach_opt = nullptr, *creepage_opt = nullptr, *strips_opt = nullptr,
              *cells_opt = nullptr, *vertical_load_opt = nullptr, *calibration_opt = nullptr,
              *normal_energy_opt = nullptr;
};

contact::Creepages parse_creepages(const std::string& text) {
  const std::string usage = "--creepage '" + text + "': error: expected XI,ETA,PHI (longitudinal, lateral: 1; spin: 1/m)";
  double v[3];
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = text.find(',', start);
    if ((i < 2) != (comma != std::string::npos)) throw io::InputError(usage);
    const std::string part = text.substr(start, i < 2 ? comma - start : std::string::npos);
    char* end = nullptr;
    v[i] = std::strtod(part.c_str(), &end);
    if (part.empty() || end != part.c_str() + part.size()) throw io::InputError(usage);
    if (!std::isfinite(v[i])) throw io::InputError("--creepage '" + text + "': error: creepages must be finite numbers");
    start = comma + 1;
  }
  return {v[0], v[1], v[2]};
}

std::string num(double v) { return io::format_value(v); }

void require(bool ok, const std::string& message) {
  if (!ok) throw io::InputError(message);
}

int run_contact(const Args& a) {
  require(a.side == "left" || a.side == "right", "--side '" + a.side + "': error: expected left or right");
  require(a.normal == "ekp" || a.normal == "hertz" || a.normal == "halfspace",
          "--normal '" + a.normal + "': error: expected ekp, hertz or halfspace");
  require(a.reference == "point" || a.reference == "patch",
          "--reference '" + a.reference + "': error: expected point or patch");
  require(a.normal_energy == "model" || a.normal_energy == "strip_law",
          "--normal-energy '" + a.normal_energy + "': error: expected model or strip_law");
  // the half-space reference has its own energy: the strip-law default does not apply to it
  const bool explicit_energy = a.normal_energy_opt != nullptr && a.normal_energy_opt->count() > 0;
  const bool strip_law = a.normal_energy == "strip_law" && (a.normal != "halfspace" || explicit_energy);
  require(strip_law || a.calibration_opt->count() == 0,
          "--strip-law-calibration-load: error: only with --normal-energy strip_law");
  require(!strip_law || a.normal != "halfspace",
          "--normal-energy strip_law: error: not with --normal halfspace (the reference has its own energy)");
  // numeric ranges: checked while parsing (io/option_schema.cpp)
  const bool by_vertical = a.vertical_load_opt->count() > 0;
  const bool by_load = a.load_opt->count() > 0;
  if (!a.strip_study) {
    require(int(by_load) + int(a.approach_opt->count() > 0) + int(by_vertical) == 1,
            "wtsim contact: error: give exactly one of --load N, --vertical-load N or --approach DELTA");
    require(a.output.empty(), "-o " + a.output + ": error: -o writes the strip study (--strip-study); the patch maps go to --patch FILE");
  } else {
    // the strip study sweeps its own strip counts with EKP at a given load: nothing else is used
    require(a.approach_opt->count() == 0, "--approach: error: the strip study (--strip-study) is at a load (--load N)");
    require(!by_vertical, "--vertical-load: error: the strip study (--strip-study) is at a normal load (--load N)");
    require(a.patch.empty(), "--patch: error: not written by the strip study (--strip-study); use -o FILE");
    require(a.strips_opt->count() == 0 && a.cells_opt->count() == 0,
            "--strips/--cells: error: the strip study (--strip-study) sweeps 5..53 strips itself");
    require(a.normal == "ekp", "--normal " + a.normal + ": error: the strip study (--strip-study) uses EKP");
  }
  // a wrong -o or --patch (a directory, a missing directory, a profile file, an existing file
  // without --overwrite) is reported before the table build and the solve, as `wtsim run` does
  const std::vector<std::string> inputs{a.p.profiles.wheel, a.p.profiles.rail};
  if (!a.output.empty()) io::check_output_path(a.output, a.overwrite, inputs);
  if (!a.patch.empty()) io::check_output_path(a.patch, a.overwrite, inputs);
  if (by_vertical)
    require(a.vertical_load > 0.0 && std::isfinite(a.vertical_load),
            "--vertical-load " + num(a.vertical_load) + ": error: the vertical load must be > 0 N");
  const auto creep = a.creepage_opt->count() > 0 || !a.strip_study ? parse_creepages(a.creepage)
                                                                   : contact::Creepages{0.001, 0.001, 0.0};
  const bool halfspace = a.normal == "halfspace";
  if (halfspace) {
    // the exact half-space reference is frictionless, at a load, without yaw (model/contact/halfspace_normal.hpp)
    require(a.approach_opt->count() == 0, "--approach: error: --normal halfspace solves at a load (--load or --vertical-load)");
    require(creep.longitudinal == 0.0 && creep.lateral == 0.0 && creep.spin == 0.0,
            "--creepage " + a.creepage + ": error: --normal halfspace is the frictionless reference (creepages 0,0,0)");
    require(a.yaw == 0.0, "--yaw " + num(a.yaw) + ": error: --normal halfspace has no yaw (0 rad)");
  }
  // The coupled model's table (default options, which also bound --shift) and its lookup: the
  // static contact is the one the coupled model sees at this shift (--zero-roll: roll held at 0).
  const auto side = a.side == "left" ? contact::WheelSide::left : contact::WheelSide::right;
  const double dy = a.shift * contact::lateral_sign(side);  // --shift is toward the queried wheel
  contact::ContactTableOptions topt;
  topt.solve_roll = !a.zero_roll;
  const auto wheel = io::load_wheel_profile(a.p.profiles);
  const auto rail = io::load_rail_profile(a.p.profiles);
  std::unique_ptr<contact::ContactGeometryTable> table;
  try {
    table = std::make_unique<contact::ContactGeometryTable>(wheel, rail, a.p.resolved_setup(), topt);
  } catch (const io::InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw io::InputError("--shift " + num(a.shift) + ": error: no contact geometry: " + e.what());
  }
  auto ws = table->make_workspace();
  contact::ContactSample sample;
  table->lookup(side, dy, ws, sample);

  if (a.strip_study) {
    contact::StripStudySettings s;
    s.youngs_modulus = a.E;
    s.poisson_ratio = a.nu;
    s.normal_force = by_load ? a.load : 60e3;
    s.friction_coefficient = a.friction;
    s.creepages = creep;
    s.yaw = a.yaw;
    s.side = side;
    for (int n = 5; n <= 53; n += 2) s.strip_counts.push_back(n);
    const auto r = contact::strip_study(sample.gap, s);
    if (!a.output.empty())
      io::write_strip_study(r, a.output, a.overwrite,
                            "wheel " + a.p.profiles.wheel + ", rail " + a.p.profiles.rail + ", N = " +
                                std::to_string(s.normal_force) + " N, creepage " + std::to_string(creep.longitudinal) +
                                "/" + std::to_string(creep.lateral));
    if (a.json) {
      io::JsonWriter w(std::cout);
      w.begin_object();
      w.key("strips").begin_array();
      for (int n : r.strips) w.value(n);
      w.end_array();
      w.key("wear_number_per_area").begin_array();
      for (double v : r.wear_number_per_area) w.value(v);
      w.end_array();
      w.key("output").value(a.output);
      w.end_object();
      std::cout << "\n";
    } else {
      std::cout << "strip study (paper Fig. 7): N = " << s.normal_force << " N, creepages " << creep.longitudinal
                << ", " << creep.lateral << ", " << creep.spin << " 1/m\n  strips   Tgamma/A [N/m2]   area [mm2]\n";
      for (std::size_t i = 0; i < r.strips.size(); ++i)
        std::printf("  %6d   %15.6g   %10.4f\n", r.strips[i], r.wear_number_per_area[i], r.area[i] * 1e6);
      if (!a.output.empty()) std::cout << "  written to " << a.output << "\n";
    }
    return 0;
  }

  contact::ContactSolverSettings cs;
  cs.youngs_modulus = a.E;
  cs.poisson_ratio = a.nu;
  cs.strips = a.strips;
  cs.cells_per_strip = a.cells;
  contact::WheelRailContactSolver solver(cs);
  std::optional<contact::HertzContact> hertz;
  if (a.normal == "hertz") {
    const double A = 0.5 * sample.longitudinal_curvature, B = 0.5 * sample.gap.transverse_curvature;
    require(A > 0.0 && B > 0.0, "--normal hertz: error: the relative curvatures at this shift are not both positive "
                                "(A = " + std::to_string(A) + " 1/m, B = " + std::to_string(B) +
                                    " 1/m): Hertz does not apply, use --normal ekp");
    hertz.emplace(A, B, a.E, a.nu);
  }
  // Normal problem, contact reference, then FASTSIM at the reference (the coupled model's order,
  // wheel_rail_coupling.cpp step 5). --vertical-load prescribes the track-vertical force of the
  // resultant instead of N: N ← N Fz/Fz(N) converges in a few steps (Fz ∝ N up to the slow
  // change of the reference angle with the patch size).
  const auto kind = contact::parse_contact_reference(a.reference);
  contact::ContactReferencePoint ref;
  double normal_load = by_vertical ? a.vertical_load : a.load;
  contact::HalfspaceNormalSettings hs;
  hs.youngs_modulus = a.E;
  hs.poisson_ratio = a.nu;
  hs.cell_size = a.halfspace_cell;
  contact::ContactPatchField halfspace_field(1, 1, 1);
  // --normal-energy strip_law (strip_law_energy.hpp): the normal force and the approach are the
  // strip law's, its bed constant calibrated to the normal model on the centred row (Δy = 0) at
  // the load (the coupled model calibrates at the static wheel load); the normal model at that
  // approach supplies the patch shape for the reference and FASTSIM, scaled to the strip law's N.
  const double epsilon = cs.virtual_penetration_factor;
  double strip_approach = a.approach;
  std::optional<contact::StripLawEnergyField> strip_field;
  // (an approach ≤ 0 without a load is no contact: zero forces, nothing to calibrate)
  if (!a.strip_study && strip_law && (by_load || by_vertical || a.approach > 0.0)) {
    auto ws0 = table->make_workspace();
    contact::ContactSample centred;
    table->lookup(side, 0.0, ws0, centred);
    const double A0 = 0.5 * centred.longitudinal_curvature, B0 = 0.5 * centred.gap.transverse_curvature;
    const auto model_approach = [&](double load) {
      return hertz ? contact::HertzContact(A0, B0, a.E, a.nu).from_load(load).approach
                   : solver.evaluate_ekp_for_load(centred.gap, load, 0.0, side, contact::Creepages{}, a.friction).approach;
    };
    double calibration_load = by_vertical ? a.vertical_load : a.load;
    if (!by_load && !by_vertical)  // at an approach: the model's load at that approach on the centred row
      calibration_load = hertz ? contact::HertzContact(A0, B0, a.E, a.nu).from_approach(a.approach).normal_force
                               : solver.solve_normal_ekp(centred.gap, a.approach, 0.0, side).normal_force;
    if (a.calibration_opt->count() > 0) calibration_load = a.strip_law_calibration_load;
    require(calibration_load > 0.0, "--approach " + num(a.approach) +
                                        ": error: no contact on the centred row to calibrate the strip law");
    const double bed_constant =
        contact::strip_law_bed_constant(centred.gap, model_approach(calibration_load), calibration_load, epsilon);
    strip_field.emplace(*table, side, bed_constant, epsilon, calibration_load);  // as the coupled model's
    const double n_z = std::cos(sample.gap.contact_angle);  // frictionless: Fz = N n_z at the geometric point
    if (by_load || by_vertical)
      strip_approach = strip_field->approach_for_load(by_load ? a.load : a.vertical_load / n_z, dy);
  }
  const auto solve_once = [&]() -> const contact::ContactPatchField& {
    const bool load_given = by_load || by_vertical;
    if (strip_field) {
      const double n = strip_field->evaluate(strip_approach, dy).normal_force;
      const auto& shape = hertz ? solver.solve_normal_hertz(hertz->from_approach(strip_approach), side)
                                : solver.solve_normal_ekp(sample.gap, strip_approach, a.yaw, side);
      if (shape.n_patches == 0) return shape;
      solver.scale_normal_pressure(n / shape.normal_force);
      ref = contact::contact_reference(kind, sample.gap, solver.field());
      return solver.solve_tangential(creep, a.friction, ref.s);
    }
    if (halfspace) {
      try {
        contact::solve_halfspace_normal(sample.gap, normal_load, hs, side, halfspace_field);
      } catch (const std::runtime_error& e) {
        throw io::InputError("--normal halfspace at --shift " + num(a.shift) + ": error: " + e.what());
      }
      ref = contact::contact_reference(kind, sample.gap, halfspace_field);
      return halfspace_field;
    }
    if (hertz) {
      const auto h = load_given ? hertz->from_load(normal_load) : hertz->from_approach(a.approach);
      solver.solve_normal_hertz(h, side);
    } else if (load_given) {
      solver.evaluate_ekp_for_load(sample.gap, normal_load, a.yaw, side, contact::Creepages{}, a.friction);
    } else {
      solver.solve_normal_ekp(sample.gap, a.approach, a.yaw, side);
    }
    ref = contact::contact_reference(kind, sample.gap, solver.field());
    if (solver.field().n_patches == 0) return solver.field();
    return solver.solve_tangential(creep, a.friction, ref.s);
  };
  const auto solve = [&]() -> const contact::ContactPatchField& {
    if (!by_vertical || strip_law) return solve_once();
    const contact::ContactPatchField* last = nullptr;
    for (int it = 0; it < 50; ++it) {
      last = &solve_once();
      const double fz = contact::contact_frame(ref.contact_angle, side).to_track(last->fx, last->fy, last->normal_force).z();
      if (std::abs(fz - a.vertical_load) <= 1e-10 * a.vertical_load) break;
      normal_load *= a.vertical_load / fz;
    }
    return *last;
  };
  // time the evaluation over repeated calls (one call is a few microseconds; the half-space
  // reference takes about a second: once)
  const int repeats = halfspace ? 1 : 200;
  const auto t0 = std::chrono::steady_clock::now();
  const contact::ContactPatchField* solved = nullptr;
  for (int i = 0; i < repeats; ++i) solved = &solve();
  const double solve_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / repeats;
  const auto& f = *solved;

  // the principal patch carries the largest normal force
  int principal = 0;
  double pmax = 0.0, adhesion_area = 0.0;
  for (int i = 0; i < f.n_patches; ++i) {
    if (f.patches[i].normal_force > f.patches[principal].normal_force) principal = i;
    pmax = std::max(pmax, f.patches[i].max_pressure);
    adhesion_area += f.patches[i].adhesion_fraction * f.patches[i].area;
  }
  const auto& pp = f.patches[principal];
  const bool touching = f.n_patches > 0;
  const double patch_length = touching ? pp.length : 0.0, patch_width = touching ? pp.width : 0.0;
  const double ea = hertz ? hertz->from_approach(f.approach).semi_axis_x : (touching ? pp.equivalent_semi_axis_x : 0.0);
  const double eb = hertz ? hertz->from_approach(f.approach).semi_axis_y : (touching ? pp.equivalent_semi_axis_y : 0.0);

  if (!a.patch.empty())
    io::write_contact_patch(f, a.patch, a.overwrite,
                            a.normal + " + FASTSIM, wheel " + a.p.profiles.wheel + ", rail " + a.p.profiles.rail +
                                ", side " + a.side + ", shift " + std::to_string(a.shift) + " m");
  // Forces on the wheel in track axes (+Y left, +Z up) for both references: the normal-pressure
  // resultant N n_ref (what --reference compares), and for the chosen reference the total with
  // the creep forces and, with --potential-force, the lateral potential force −∂U/∂Δy|_δ of the
  // contact stiffness (rigid bodies: the coupled model's elastic-gradient parts do not exist here).
  const auto ref_point = contact::contact_reference(contact::ContactReference::point, sample.gap, f);
  const auto ref_patch = contact::contact_reference(contact::ContactReference::patch, sample.gap, f);
  const auto normal_resultant = [&](const contact::ContactReferencePoint& r) {
    return contact::contact_frame(r.contact_angle, side).to_track(0.0, 0.0, f.normal_force);
  };
  const Eigen::Vector3d point_force = normal_resultant(ref_point), patch_force = normal_resultant(ref_patch);
  double potential = 0.0, energy = 0.0;
  if (touching && !halfspace) {  // the half-space reference has no table energy U(δ, Δy): 0
    system::ContactPotentialGradient gradient(*table, side, cs);
    if (strip_field) {
      const auto v = strip_field->evaluate(f.approach, dy);
      energy = v.energy;
      potential = -v.lateral_slope;
    } else {
      energy = 0.4 * f.normal_force * f.approach;  // U ≈ (2/5) N δ (contact_potential_gradient.hpp)
      potential = hertz ? -gradient.hertz(sample, f.approach) : -gradient.ekp(dy, sample, f.approach, f.normal_force);
    }
  }
  // strip law: N along the geometric normal plus −dU/dΔy (always: together they are −∇U), creep
  // forces at the reference (the coupled model's split, wheel_rail_coupling.cpp)
  const bool with_potential = a.potential_force || strip_law;
  const Eigen::Vector3d force_track =
      (strip_law ? Eigen::Vector3d(contact::contact_frame(sample.gap.contact_angle, side).to_track(0.0, 0.0, f.normal_force) +
                                   contact::contact_frame(ref.contact_angle, side).to_track(f.fx, f.fy, 0.0))
                 : contact::contact_frame(ref.contact_angle, side).to_track(f.fx, f.fy, f.normal_force)) +
      Eigen::Vector3d(0.0, with_potential ? potential : 0.0, 0.0);
  // geometric spin of pure rolling at each reference: φ = −σ sin γ_ref / r(reference point)
  const double sigma = contact::lateral_sign(side);
  const auto rolling_spin = [&](const contact::ContactReferencePoint& r) {
    const double S = sample.wheel_y + r.s / std::sqrt(1.0 + std::pow(wheel.slope(sample.wheel_y), 2));
    return -sigma * std::sin(r.contact_angle) / (a.p.setup.nominal_rolling_radius + wheel.height(S));
  };
  const std::pair<const char*, double> results[] = {
      {"normal_force", f.normal_force},
      {"approach", f.approach},
      {"contact_angle", sample.gap.contact_angle},
      {"rolling_radius", sample.gap.rolling_radius},
      {"contact_y_wheel", sample.wheel_y},
      {"contact_y_rail", sample.rail_y},
      {"patch_length", patch_length},
      {"patch_width", patch_width},
      {"patch_area", f.area},
      {"max_pressure", touching ? pmax : 0.0},
      {"ellipse_a", ea},
      {"ellipse_b", eb},
      {"creep_force_longitudinal", f.fx},
      {"creep_force_lateral", f.fy},
      {"spin_moment", f.mz},
      {"wear_number", f.wear_number},
      {"adhesion_fraction", f.area > 0 ? adhesion_area / f.area : 0.0},
      {"lateral_force_track", force_track.y()},
      {"vertical_force_track", force_track.z()},
      {"longitudinal_force_track", force_track.x()},
      {"lateral_potential_force", potential},
      {"contact_energy", energy},
      {"contact_angle_point", ref_point.contact_angle},
      {"contact_angle_patch", ref_patch.contact_angle},
      {"reference_offset_patch", ref_patch.s},
      {"normal_resultant_lateral_point", point_force.y()},
      {"normal_resultant_vertical_point", point_force.z()},
      {"normal_resultant_lateral_patch", patch_force.y()},
      {"normal_resultant_vertical_patch", patch_force.z()},
      {"rolling_spin_point", rolling_spin(ref_point)},
      {"rolling_spin_patch", rolling_spin(ref_patch)},
  };
  if (a.json) {
    io::JsonWriter w(std::cout);
    w.begin_object();
    for (const auto& [k, v] : results) w.key(k).value(v);
    w.key("n_patches").value(f.n_patches);
    w.key("solve_time_us").value(solve_us);
    w.key("normal_model").value(a.normal);
    w.key("contact_reference").value(a.reference);
    w.key("lateral_potential_force_included").value(with_potential);
    w.key("normal_energy").value(std::string(strip_law ? "strip_law" : "model"));
    w.key("side").value(a.side);
    w.key("shift").value(a.shift);
    w.key("has_second_contact").value(sample.has_second);
    w.end_object();
    std::cout << "\n";
    return 0;
  }
  static const char* units[] = {"N", "m", "rad", "m", "m", "m", "m", "m", "m2", "Pa", "m", "m", "N", "N", "N m",
                                "N", "1", "N", "N", "N", "N", "J", "rad", "rad", "m", "N", "N", "N", "N", "1/m", "1/m"};
  static_assert(sizeof(units) / sizeof(units[0]) == sizeof(results) / sizeof(results[0]));
  std::cout << a.normal << " + FASTSIM, " << a.side << " wheel, shift " << a.shift << " m, yaw " << a.yaw
            << " rad, creepages " << creep.longitudinal << ", " << creep.lateral << ", " << creep.spin << " 1/m, mu "
            << a.friction << ", reference " << a.reference << (with_potential ? " + lateral potential force" : "")
            << (strip_law ? ", strip-law normal energy" : "")
            << "\n";
  for (std::size_t i = 0; i < std::size(results); ++i)
    std::printf("  %-26s %14.6g %s\n", results[i].first, results[i].second, units[i]);
  std::printf("  %-26s %14d\n  %-26s %14.3g us\n", "n_patches", f.n_patches, "solve_time", solve_us);
  if (sample.has_second) std::cout << "  note: the geometry has a second contact near this shift (only the principal one is solved)\n";
  if (!a.patch.empty()) std::cout << "  patch maps written to " << a.patch << "\n";
  return 0;
}

}  // namespace

Command add_contact_command(CLI::App& app) {
  auto* sub = app.add_subcommand("contact", "Solve one static wheel-rail contact (EKP or Hertz + FASTSIM)");
  auto a = std::make_shared<Args>();
  a->p.add_to(sub);
  sub->add_option("--side", a->side, "Which wheel: left or right")->capture_default_str();
  add_ranged_option(sub, "--shift", a->shift, "Wheelset lateral displacement toward the queried wheel's side, m")
      ->capture_default_str();
  add_ranged_option(sub, "--yaw", a->yaw, "Wheelset yaw angle, rad")->capture_default_str();
  a->load_opt = add_ranged_option(sub, "--load", a->load, "Normal load, N");
  a->approach_opt = add_ranged_option(sub, "--approach", a->approach, "Approach of the undeformed surfaces, m");
  a->vertical_load_opt = sub->add_option("--vertical-load", a->vertical_load,
                                         "Vertical force between wheel and rail in track axes (instead of --load), N");
  sub->add_option("--reference", a->reference,
                  "Contact reference of the track-axes forces: point (geometric contact point) or patch (pressure "
                  "resultant; contact.reference)")
      ->capture_default_str();
  sub->add_option("--potential-force", a->potential_force,
                  "Include the lateral potential force in lateral_force_track (true/false; "
                  "contact.lateral_potential_force)")
      ->capture_default_str();
  a->normal_energy_opt = sub->add_option("--normal-energy", a->normal_energy,
                  "Normal force and lateral potential force: model (the normal model's N, EKP or Hertz) or strip_law "
                  "(one stored energy U(δ, Δy), conservative; contact.normal_energy)")
      ->capture_default_str();
  a->calibration_opt = add_ranged_option(sub, "--strip-law-calibration-load", a->strip_law_calibration_load,
                                         "Load at which the strip law matches the normal model on the centred row, N "
                                         "(default: the contact's own load; the coupled model: half the axle load)");
  a->creepage_opt = sub->add_option("--creepage", a->creepage, "Creepages XI,ETA,PHI (1, 1, 1/m)")->capture_default_str();
  add_ranged_option(sub, "--friction", a->friction, "Friction coefficient")->capture_default_str();
  sub->add_option("--normal", a->normal,
                  "Normal contact model: ekp or hertz; or halfspace, the exact frictionless half-space reference "
                  "(static only: at --load or --vertical-load, no creepage, no yaw; model/contact/halfspace_normal.hpp)")
      ->capture_default_str();
  add_ranged_option(sub, "--halfspace-cell", a->halfspace_cell, "Cell size of --normal halfspace, m")->capture_default_str();
  a->strips_opt = add_ranged_option(sub, "--strips", a->strips, "Strips across the patch")->capture_default_str();
  a->cells_opt = add_ranged_option(sub, "--cells", a->cells, "Cells per strip")->capture_default_str();
  add_ranged_option(sub, "--E", a->E, "Young's modulus, Pa")->capture_default_str();
  add_ranged_option(sub, "--nu", a->nu, "Poisson's ratio")->capture_default_str();
  sub->add_flag("--zero-roll", a->zero_roll,
                "Hold the wheelset roll at zero (single-wheel references) instead of letting both wheels touch");
  sub->add_flag("--json", a->json, "Print one JSON object");
  sub->add_option("--patch", a->patch, "Write pressure, traction and slip maps to this NetCDF file");
  sub->add_flag("--strip-study", a->strip_study,
                "Wear number per unit area vs strips 5..53 (paper Fig. 7; default 60 kN, 0.1 % creepage)");
  sub->add_option("-o,--output", a->output, "Strip study output NetCDF file");
  sub->add_flag("--overwrite", a->overwrite, "Replace existing output files");
  return {sub, [a] { return run_contact(*a); }};
}

}  // namespace wtsim::cli
