// `wtsim modes CASE.toml [--component rail|wheelset] [--json] [-o modes.nc] [--no-cache]
//  [--cache-dir DIR]`: the modal basis of a component — mode count, frequencies, dispersion.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "io/input_error.hpp"
#include "io/json.hpp"
#include "io/netcdf_dataset.hpp"
#include "io/wheelset_factory.hpp"
#include "model/wheelset/modes_listing.hpp"
#include "io/rail_modes_output.hpp"
#include "io/rail_section_factory.hpp"
#include "tools/wtsim/case_options.hpp"
#include "tools/wtsim/commands.hpp"
#include "tools/wtsim/ranged_option.hpp"

namespace wtsim::cli {
namespace {

struct Args {
  CaseOptions c;
  std::string component = "rail", output, cache_dir;
  bool json = false, no_cache = false, overwrite = false;
  int shapes = 16;
};

int rail_modes(const Args& a) {
  const auto c = a.c.load();
  io::ModalCacheOptions cache;
  cache.enabled = !a.no_cache;
  cache.directory = a.cache_dir;
  const auto b = io::rail_basis(c, cache);
  const auto& basis = *b.basis;
  if (!a.output.empty()) io::write_rail_modes(b, a.output, a.overwrite, a.shapes);
  const auto q = b.section.mesh->quality();
  if (a.json) {
    io::JsonWriter w(std::cout);
    w.begin_object();
    w.key("component").value("rail");
    w.key("section").value(basis.section().description());
    w.key("section_nodes").value(b.section.mesh->node_count());
    w.key("section_elements").value(b.section.mesh->element_count());
    w.key("section_dofs").value(basis.section().dof_count());
    w.key("mesh_min_angle_deg").value(q.min_angle_deg);
    w.key("window_length").value(basis.window().length);
    w.key("f_max").value(basis.options().f_max);
    w.key("mode_count").value(basis.mode_count());
    w.key("mode_count_estimate").value(static_cast<long long>(basis.estimate().modes));
    w.key("harmonic_end").value(basis.estimate().harmonic_end);
    w.key("from_cache").value(b.from_cache);
    w.key("cache_file").value(b.cache_file);
    w.key("build_seconds").value(b.build_seconds);
    w.key("modes").begin_array();
    for (const auto& m : basis.modes()) {
      w.begin_object();
      w.key("n").value(m.n);
      w.key("family").value(m.family == rail::ModeFamily::Cos ? "cos" : "sin");
      w.key("j").value(m.j);
      w.key("frequency").value(m.frequency_hz());
      w.end_object();
    }
    w.end_array();
    w.end_object();
    std::cout << "\n";
    return 0;
  }
  std::cout << "rail: " << basis.section().description() << "\n"
            << "  section mesh: " << b.section.mesh->node_count() << " nodes, " << b.section.mesh->element_count()
            << " tri6 elements, " << basis.section().dof_count() << " DOFs, min angle " << q.min_angle_deg << " deg\n"
            << "  window " << basis.window().length << " m (" << basis.window().bays << " bays), f_max "
            << basis.options().f_max << " Hz: " << basis.mode_count() << " modes (estimate "
            << basis.estimate().modes << "), harmonics 0.." << basis.estimate().harmonic_end - 1 << "\n"
            << "  built in " << b.build_seconds << " s" << (b.from_cache ? " (from cache " : " (cache ")
            << (b.cache_file.empty() ? "disabled" : b.cache_file) << ")\n";
  // the cut-on frequencies of the section branches at the first harmonics (k ≈ 0)
  std::printf("  branch   f(n=0) [Hz]   f(n=1) [Hz]\n");
  const auto harmonics = basis.pair_harmonics();
  const auto omegas = basis.pair_omegas();
  std::vector<double> f0, f1;
  for (std::size_t p = 0; p < harmonics.size(); ++p) {
    if (harmonics[p] == 0) f0.push_back(omegas[p] / (2 * M_PI));
    if (harmonics[p] == 1) f1.push_back(omegas[p] / (2 * M_PI));
  }
  for (std::size_t j = 0; j < std::min<std::size_t>(std::max(f0.size(), f1.size()), 24); ++j)
    std::printf("  %6zu   %11.1f   %11.1f\n", j, j < f0.size() ? f0[j] : NAN, j < f1.size() ? f1[j] : NAN);
  if (!a.output.empty()) std::cout << "  written to " << a.output << "\n";
  return 0;
}

int wheelset_modes(const Args& a) {
  const auto c = a.c.load();
  io::ModalCacheOptions cache;
  cache.enabled = !a.no_cache;
  cache.directory = a.cache_dir;
  const auto b = io::wheelset_basis(c, cache);
  const auto params = io::wheelset_parameters(c);
  const auto mass = geometry::section_mass_properties(b.section.mesh, b.section.material.density, true);
  // the forward/backward split is that of the rotating model at the case's speed
  const wheelset::FlexibleWheelset at_speed(b.basis, io::flexible_wheelset_options(c));
  const auto listing = wheelset::list_modes(*b.basis, &at_speed);
  if (!a.output.empty()) {
    io::NetcdfDataset nc(a.output, a.overwrite, "wtsim wheelset modes");
    nc.set_attribute("speed_m_s", c.real("wheelset.speed"));
    nc.set_attribute("mass_kg", mass.mass);
    std::vector<double> f, n, fw, bw, sym, axle;
    for (const auto& e : listing) {
      f.push_back(e.frequency_hz);
      n.push_back(e.harmonic);
      fw.push_back(e.has_split ? e.forward_hz : std::nan(""));
      bw.push_back(e.has_split ? e.backward_hz : std::nan(""));
      sym.push_back(e.symmetry == "symmetric" ? 1.0 : -1.0);
      axle.push_back(e.axle_energy_fraction);
    }
    nc.add_dimension("mode", f.size());
    nc.add_variable("frequency", {"mode"}, f, "Hz", "non-rotating natural frequency");
    nc.add_variable("harmonic", {"mode"}, n, "1", "circumferential harmonic n");
    nc.add_variable("symmetry", {"mode"}, sym, "1", "+1 symmetric, -1 antisymmetric about the mid-plane");
    nc.add_variable("forward_frequency", {"mode"}, fw, "Hz", "fixed-frame forward wave at speed (NaN: n = 0)");
    nc.add_variable("backward_frequency", {"mode"}, bw, "Hz", "fixed-frame backward wave at speed (NaN: n = 0)");
    nc.add_variable("axle_energy_fraction", {"mode"}, axle, "1", "share of the strain energy in the axle");
    nc.close();
  }
  if (a.json) {
    io::JsonWriter w(std::cout);
    w.begin_object();
    w.key("component").value("wheelset");
    w.key("mode_count").value(b.basis->size());
    w.key("f_max").value(c.real("wheelset.f_max"));
    w.key("mass").value(mass.mass);
    w.key("polar_inertia").value(mass.polar_inertia);
    w.key("transverse_inertia").value(mass.transverse_inertia);
    w.key("brake_disc_thickness").value(params.brake_disc_thickness);
    w.key("from_cache").value(b.from_cache);
    w.key("build_seconds").value(b.build_seconds);
    w.key("modes").begin_array();
    for (const auto& e : listing) {
      w.begin_object();
      w.key("frequency").value(e.frequency_hz);
      w.key("n").value(e.harmonic);
      w.key("family").value(e.family);
      w.key("symmetry").value(e.symmetry);
      w.key("type").value(e.type);
      if (e.has_split) {
        w.key("forward").value(e.forward_hz);
        w.key("backward").value(e.backward_hz);
      }
      w.end_object();
    }
    w.end_array();
    w.end_object();
    std::cout << "\n";
    return 0;
  }
  std::cout << "wheelset: " << b.section.mesh.element_count() << " elements, mass " << mass.mass << " kg (brake discs "
            << params.brake_disc_thickness * 1e3 << " mm thick), I_polar " << mass.polar_inertia << " kg m2, I_transverse "
            << mass.transverse_inertia << " kg m2\n  " << b.basis->size() << " modes to " << c.real("wheelset.f_max")
            << " Hz, built in " << b.build_seconds << " s" << (b.from_cache ? " (from cache)" : "") << "; split at "
            << c.real("wheelset.speed") << " m/s\n"
            << wheelset::format_mode_listing(listing);
  return 0;
}

}  // namespace

Command add_modes_command(CLI::App& app) {
  auto* sub = app.add_subcommand("modes", "Modal basis of the rail (or wheelset): mode count, frequencies, dispersion");
  auto a = std::make_shared<Args>();
  a->c.add_to(sub, false);  // no CASE: the built-in default case
  sub->add_option("--component", a->component, "rail or wheelset")->check(CLI::IsMember({"rail", "wheelset"}))->capture_default_str();
  sub->add_flag("--json", a->json, "Print one JSON object");
  sub->add_option("-o,--output", a->output, "Write modes, dispersion curves, mesh and section shapes (NetCDF)");
  sub->add_flag("--overwrite", a->overwrite, "Replace an existing output file");
  sub->add_flag("--no-cache", a->no_cache, "Neither read nor write the modal cache");
  sub->add_option("--cache-dir", a->cache_dir, "Modal cache directory (default: $WTSIM_CACHE_DIR or ~/.cache/wtsim)");
  add_ranged_option(sub, "--shapes", a->shapes, "Section shapes to write with -o (first branches at n = 1)")->capture_default_str();
  auto* shapes = sub->get_option("--shapes");
  return {sub, [a, shapes] {
            if (shapes->count() > 0 && (a->component != "rail" || a->output.empty()))
              throw io::InputError("--shapes: error: section shapes are written with the rail modes only "
                                   "(--component rail -o FILE)");
            if (a->component == "rail") return rail_modes(*a);
            return wheelset_modes(*a);
          }};
}

}  // namespace wtsim::cli
