// `wtsim contact`: one static wheel–rail contact (normal EKP or Hertz + FASTSIM) at a given
// wheelset shift, for studies and scripted checks; `--strip-study` reproduces the paper's
// Fig. 7 (wear number per unit area vs number of strips).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "io/contact_patch_output.hpp"
#include "io/input_error.hpp"
#include "io/json.hpp"
#include "io/parameter_schema.hpp"
#include "model/contact/contact_geometry_table.hpp"
#include "model/contact/contact_solver.hpp"
#include "model/contact/strip_study.hpp"
#include "tools/wtsim/commands.hpp"
#include "tools/wtsim/profile_options.hpp"
#include "tools/wtsim/ranged_option.hpp"

namespace wtsim::cli {
namespace {

struct Args {
  ProfileOptions p;
  std::string side = "left", creepage = "0,0,0", normal = "ekp", patch, output;
  double shift = 0.0, yaw = 0.0, load = 0.0, approach = 0.0, friction = 0.3, E = 2.1e11, nu = 0.28;
  int strips = 19, cells = 20;
  bool json = false, strip_study = false, overwrite = false;
  CLI::Option *load_opt = nullptr, *approach_opt = nullptr, *creepage_opt = nullptr, *strips_opt = nullptr,
              *cells_opt = nullptr;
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
  require(a.normal == "ekp" || a.normal == "hertz", "--normal '" + a.normal + "': error: expected ekp or hertz");
  // numeric ranges: checked while parsing (io/option_schema.cpp)
  const bool by_load = a.load_opt->count() > 0;
  if (!a.strip_study) {
    require(by_load != (a.approach_opt->count() > 0), "wtsim contact: error: give exactly one of --load N or --approach DELTA");
    require(a.output.empty(), "-o " + a.output + ": error: -o writes the strip study (--strip-study); the patch maps go to --patch FILE");
  } else {
    // the strip study sweeps its own strip counts with EKP at a given load: nothing else is used
    require(a.approach_opt->count() == 0, "--approach: error: the strip study (--strip-study) is at a load (--load N)");
    require(a.patch.empty(), "--patch: error: not written by the strip study (--strip-study); use -o FILE");
    require(a.strips_opt->count() == 0 && a.cells_opt->count() == 0,
            "--strips/--cells: error: the strip study (--strip-study) sweeps 5..53 strips itself");
    require(a.normal == "ekp", "--normal " + a.normal + ": error: the strip study (--strip-study) uses EKP");
  }
  const auto creep = a.creepage_opt->count() > 0 || !a.strip_study ? parse_creepages(a.creepage)
                                                                   : contact::Creepages{0.001, 0.001, 0.0};
  // The coupled model's table (default options, which also bound --shift) and its lookup: the
  // static contact is the one the coupled model sees at this shift.
  const auto side = a.side == "left" ? contact::WheelSide::left : contact::WheelSide::right;
  const double dy = a.shift * contact::lateral_sign(side);  // --shift is toward the queried wheel
  const contact::ContactTableOptions topt;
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
  const auto solve = [&]() -> const contact::ContactPatchField& {
    if (hertz) {
      const auto h = by_load ? hertz->from_load(a.load) : hertz->from_approach(a.approach);
      return solver.evaluate_hertz(h, side, creep, a.friction);
    }
    return by_load ? solver.evaluate_ekp_for_load(sample.gap, a.load, a.yaw, side, creep, a.friction)
                   : solver.evaluate_ekp(sample.gap, a.approach, a.yaw, side, creep, a.friction);
  };
  // time the evaluation over repeated calls (one call is a few microseconds)
  const int repeats = 200;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < repeats; ++i) solve();
  const double solve_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / repeats;
  const auto& f = solver.field();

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
  };
  if (a.json) {
    io::JsonWriter w(std::cout);
    w.begin_object();
    for (const auto& [k, v] : results) w.key(k).value(v);
    w.key("n_patches").value(f.n_patches);
    w.key("solve_time_us").value(solve_us);
    w.key("normal_model").value(a.normal);
    w.key("side").value(a.side);
    w.key("shift").value(a.shift);
    w.key("has_second_contact").value(sample.has_second);
    w.end_object();
    std::cout << "\n";
    return 0;
  }
  static const char* units[] = {"N", "m", "rad", "m", "m", "m", "m", "m", "m2", "Pa", "m", "m", "N", "N", "N m", "N", "1"};
  std::cout << a.normal << " + FASTSIM, " << a.side << " wheel, shift " << a.shift << " m, yaw " << a.yaw
            << " rad, creepages " << creep.longitudinal << ", " << creep.lateral << ", " << creep.spin << " 1/m, mu "
            << a.friction << "\n";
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
  a->creepage_opt = sub->add_option("--creepage", a->creepage, "Creepages XI,ETA,PHI (1, 1, 1/m)")->capture_default_str();
  add_ranged_option(sub, "--friction", a->friction, "Friction coefficient")->capture_default_str();
  sub->add_option("--normal", a->normal, "Normal contact model: ekp or hertz")->capture_default_str();
  a->strips_opt = add_ranged_option(sub, "--strips", a->strips, "Strips across the patch")->capture_default_str();
  a->cells_opt = add_ranged_option(sub, "--cells", a->cells, "Cells per strip")->capture_default_str();
  add_ranged_option(sub, "--E", a->E, "Young's modulus, Pa")->capture_default_str();
  add_ranged_option(sub, "--nu", a->nu, "Poisson's ratio")->capture_default_str();
  sub->add_flag("--json", a->json, "Print one JSON object");
  sub->add_option("--patch", a->patch, "Write pressure, traction and slip maps to this NetCDF file");
  sub->add_flag("--strip-study", a->strip_study,
                "Wear number per unit area vs strips 5..53 (paper Fig. 7; default 60 kN, 0.1 % creepage)");
  sub->add_option("-o,--output", a->output, "Strip study output NetCDF file");
  sub->add_flag("--overwrite", a->overwrite, "Replace existing output files");
  return {sub, [a] { return run_contact(*a); }};
}

}  // namespace wtsim::cli
