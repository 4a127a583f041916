#include "runner/growth_loop.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "io/build_info.hpp"
#include "io/growth_output.hpp"
#include "io/growth_settings.hpp"
#include "io/input_error.hpp"
#include "io/interrupt.hpp"
#include "io/model_factory.hpp"
#include "io/netcdf_writer.hpp"
#include "model/excitation/band_spectrum_roughness.hpp"
#include "model/spectrum/wavelength_bands.hpp"
#include "model/wear/roughness_update.hpp"
#include "runner/growth_passage.hpp"
#include "runner/process_pool.hpp"
#include "runner/run_driver.hpp"

namespace wtsim::runner {
namespace fs = std::filesystem;
namespace {

constexpr double standard_gravity = 9.80665;  // m s-2, axle load → tonnage
constexpr double axles_per_rate_unit = 1e5;   // growth rate in dB per 1e5 axles

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::vector<io::GrowthVariable> growth_variables() {
  return {
      {"roughness", "m", "r(X) on the contact line: lateral average of roughness_map weighted by lateral_weight", {"x"}},
      {"roughness_map", "m", "r(X, s) on the lateral grid (positive = material on the rail head)", {"x", "s"}},
      {"lateral_weight", "m3", "worn volume per lateral column so far (weights of the contact-line average)", {"s"}},
      {"generation_axles", "1", "axles that generation g stands for", {}},
      {"cumulative_axles", "1", "axles after generation g", {}},
      {"cumulative_tonnage", "t", "tonnage (axle load / g) after generation g", {}},
      {"mean_worn_depth", "m", "uniform worn depth removed from r so far (volume-weighted over s)", {}},
      {"roughness_rms", "m", "rms of r(X) on the contact line over the section", {}},
      {"roughness_level", "dB", "one-third-octave roughness level of r(X), dB re 1 um", {"band"}},
      {"growth_rate", "dB", "level change per 1e5 axles from generation g-1 to g (0 at generation 0)", {"band"}},
      {"passage_axles", "1", "axles the passage stood for in generation g", {"passage"}},
      {"passage_speed", "m s-1", "speed of the passage", {"passage"}},
      {"passage_axle_load", "N", "axle load of the passage", {"passage"}},
      {"passage_phase", "1", "start position in the sleeper bay (fraction of the bay)", {"passage"}},
      {"passage_worn_volume", "m3", "worn volume of one passage on the grid", {"passage"}},
      {"passage_normal_force_mean", "N", "mean normal contact force of the recorded wheel", {"passage"}},
      {"passage_normal_force_rms", "N", "rms of the normal contact force about its mean (force rms)", {"passage"}},
      {"passage_contact_losses", "1", "contact-loss events of the recorded wheel", {"passage"}},
      {"passage_wall_time", "s", "wall-clock time of the passage", {"passage"}},
  };
}

// Variables of growth.rail that the opposite rail has as well (name + opposite_suffix).
constexpr const char* per_rail_variables[] = {"roughness",      "roughness_map", "lateral_weight",      "mean_worn_depth",
                                              "roughness_rms",  "roughness_level", "growth_rate",
                                              "passage_worn_volume"};
constexpr const char* opposite_suffix = "_opposite";


/// The initial roughness of the case, sampled on the lattice X_k = x_start + (k + ½) dx over
/// [x_min, x_max] (the passage range).
struct Lattice {
  long k_min = 0, k_max = 0;
  double x_start = 0.0, dx = 0.0;
  [[nodiscard]] double x(long k) const { return x_start + (double(k) + 0.5) * dx; }
};

/// Time between wear samples (= passage output records): one grid step of rolling, dx / V; with
/// fixed steps the smallest whole number of steps not shorter than that (a record between two
/// steps would shorten a step).
double wear_sample_interval(const io::CaseParameters& c, double dx, double speed) {
  const double dt = dx / speed;
  if (c.text("solver.step_control") != "fixed") return dt;
  const double h = c.real("solver.fixed_step");
  return h * std::max(1.0, std::ceil(dt / h * (1.0 - 1e-12)));
}

}  // namespace

std::vector<io::GrowthVariable> growth_file_variables() {
  auto v = growth_variables();
  for (const char* name : per_rail_variables)
    for (const auto& base : growth_variables())
      if (base.name == name)
        v.push_back({base.name + opposite_suffix, base.units, base.long_name + " (opposite rail)", base.dimensions});
  return v;
}

GrowthResult run_growth(const io::CaseParameters& c, const GrowthOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const io::GrowthSettings g = io::growth_settings(c);
  const int total_generations = options.generations > 0 ? options.generations : g.generations;
  const std::size_t nx = g.grid.nx(), ns = g.grid.ns(), np = g.passages.size();

  // ---- the initial roughness over the passage range
  Lattice lat;
  lat.x_start = g.grid.x_start;
  lat.dx = g.grid.dx;
  lat.k_min = long(std::floor((g.x_min - g.grid.x_start) / g.grid.dx));
  lat.k_max = long(std::ceil((g.x_max - g.grid.x_start) / g.grid.dx));
  // r0[side][k]: side 0 = growth.rail, 1 = the opposite rail (its own realisation or file
  // with excitation.rails = "independent", else the same roughness)
  std::array<std::vector<double>, 2> r0;
  {
    const double v = c.real("wheelset.speed");
    const io::CaseParameters wide = io::parse_case_text(
        c.canonical_toml(), c.source_file,
        {"solver.run_in_distance=" + num(-lat.x(lat.k_min) + g.grid.dx), "solver.end_time=" + num((lat.x(lat.k_max) + g.grid.dx) / v)});
    const bool independent = c.text("excitation.rails") == "independent";
    for (int side = 0; side < 2; ++side) {
      const bool right = (side == 0) == (g.rail == 1);
      const auto rough = io::build_roughness(wide, independent && right);
      for (long k = lat.k_min; k <= lat.k_max; ++k) r0[side].push_back(rough->height(lat.x(k)));
    }
  }

  // ---- layout and the state of the last complete generation
  io::GrowthFileLayout layout;
  for (std::size_t i = 0; i < nx; ++i) layout.x.push_back(g.grid.x_centre(i));
  for (std::size_t j = 0; j < ns; ++j) layout.s.push_back(g.grid.s_centre(j));
  std::array<std::vector<double>, 2> line0;
  for (int side = 0; side < 2; ++side)
    for (std::size_t i = 0; i < nx; ++i) line0[side].push_back(r0[side][std::size_t(long(i) - lat.k_min)]);
  const auto spectrum0 = spectrum::roughness_band_spectrum(line0[0], g.grid.dx);
  layout.wavelength = spectrum0.wavelength;
  for (double nominal : spectrum0.wavenumber_nominal) {
    double level = io::growth_output_fill;
    for (const auto& b : excitation::iso3095_limit_spectrum())
      if (std::abs(b.wavelength * nominal - 1.0) < 0.02 && b.wavelength <= 0.4) level = b.level;
    layout.iso3095_limit.push_back(level);
  }
  for (const auto& p : g.passages)
    layout.passage_labels.push_back("traffic " + std::to_string(p.entry + 1) + " passage " + std::to_string(p.repeat + 1));
  layout.variables = growth_file_variables();
  // the name of a per-rail variable for a side
  const auto named = [](const std::string& name, int side) { return side == 0 ? name : name + opposite_suffix; };

  std::array<wear::RoughnessMap, 2> maps;
  for (auto& map : maps) map.nx = nx, map.ns = ns, map.dx = g.grid.dx, map.ds = g.grid.ds;
  std::unique_ptr<io::GrowthOutput> out;
  io::GenerationRecord last;
  std::size_t generation = 0;
  if (!options.resume_path.empty()) {
    if (fs::absolute(options.resume_path) != fs::absolute(options.output_path)) {
      if (fs::exists(options.output_path) && !options.overwrite)
        throw io::OutputError(options.output_path + ": output file exists (use --overwrite to replace it)");
      fs::copy_file(options.resume_path, options.output_path, fs::copy_options::overwrite_existing);
    }
    out = std::make_unique<io::GrowthOutput>(options.output_path, layout);
    const std::string hash = out->attribute("case_sha256");
    if (hash != c.sha256())
      throw io::InputError(options.resume_path + ": error: --resume: the file was made with a different case (case_sha256 " +
                           (hash.empty() ? std::string("missing") : hash) + ", this case " + c.sha256() +
                           "); resume with the same case file and --set options");
    const std::size_t done = out->completed_generations();
    if (done == 0) throw io::InputError(options.resume_path + ": error: --resume: no complete generation in the file");
    generation = done - 1;
    last = out->read(generation);
    for (int side = 0; side < 2; ++side) {
      maps[side].height = last.at(named("roughness_map", side));
      maps[side].lateral_weight = last.at(named("lateral_weight", side));
    }
  } else {
    out = std::make_unique<io::GrowthOutput>(options.output_path, layout, options.overwrite);
    const auto info = io::build_info();
    out->set_attributes({{"Conventions", "CF-1.8"},
                         {"title", "wtsim corrugation growth, case " + c.text("case.name")},
                         {"source", info.source_attribute()},
                         {"history", utc_now() + ": " + options.command_line},
                         {"comment", c.text("case.description")},
                         {"case_name", c.text("case.name")},
                         {"case_toml", c.canonical_toml()},
                         {"case_sha256", c.sha256()},
                         {"git_commit", info.git_commit},
                         {"wear_model", wear::wear_model_name(g.law.model)},
                         {"run_status", "running"},
                         {"rail", g.rail == 0 ? "left" : "right"},
                         {"opposite_rail", g.rail == 0 ? "right" : "left"}});
    for (const char* k : {"generation_axles", "cumulative_axles", "cumulative_tonnage"}) last[k] = {0.0};
    for (int side = 0; side < 2; ++side) {
      auto& map = maps[side];
      map.height.assign(nx * ns, 0.0);
      for (std::size_t i = 0; i < nx; ++i)
        for (std::size_t j = 0; j < ns; ++j) map.height[i * ns + j] = line0[side][i];
      map.lateral_weight.assign(ns, 0.0);
      const auto spec = spectrum::roughness_band_spectrum(line0[side], g.grid.dx);
      last[named("roughness", side)] = line0[side];
      last[named("roughness_map", side)] = map.height;
      last[named("lateral_weight", side)] = map.lateral_weight;
      last[named("mean_worn_depth", side)] = {0.0};
      last[named("roughness_rms", side)] = {spec.rms};
      last[named("roughness_level", side)] = spec.level;
      last[named("growth_rate", side)].assign(spec.level.size(), 0.0);
    }
    for (const auto& v : layout.variables)
      if (v.dimensions == std::vector<std::string>{"passage"}) last[v.name].assign(np, 0.0);
    out->write(0, last);
  }

  const fs::path work = fs::path(options.output_path + ".work");
  fs::create_directories(work);
  io::install_interrupt_handlers();
  GrowthResult result;
  result.status = "completed";
  result.stop_reason = "generations (" + std::to_string(total_generations) + ")";
  const int jobs = options.jobs > 0 ? options.jobs : available_cores();
  const std::string self = self_executable_path();
  while (true) {
    const double axles = last.at("cumulative_axles")[0], tonnage = last.at("cumulative_tonnage")[0];
    double peak_level = -HUGE_VAL;  // over both rails
    for (int side = 0; side < 2; ++side)
      for (double l : last.at(named("roughness_level", side))) peak_level = std::max(peak_level, l);
    if (int(generation) >= total_generations) break;
    if (g.max_axles > 0.0 && axles >= g.max_axles) {
      result.stop_reason = "growth.max_axles reached";
      break;
    }
    if (g.max_tonnage > 0.0 && tonnage >= g.max_tonnage) {
      result.stop_reason = "growth.max_tonnage reached";
      break;
    }
    if (g.roughness_limit != 0.0 && peak_level >= g.roughness_limit) {
      result.stop_reason = "growth.roughness_limit reached";
      break;
    }
    const std::size_t next = generation + 1;
    char stem[32];
    std::snprintf(stem, sizeof stem, "g%05zu", next);
    // ---- the roughness the passages see: each rail's grown contact line inside the section
    std::array<std::string, 2> rough_paths;  // by wheel: 0 left, 1 right
    for (int side = 0; side < 2; ++side) {
      const int wheel = side == 0 ? g.rail : 1 - g.rail;
      const std::string& path = rough_paths[wheel] =
          (work / (std::string(stem) + (wheel == 0 ? "_roughness_left.txt" : "_roughness_right.txt"))).string();
      std::ofstream f(path);
      f << "# wtsim grow: contact-line roughness of the " << (wheel == 0 ? "left" : "right") << " rail, generation "
        << generation << " (X m, r m)\n";
      const auto& line = last.at(named("roughness", side));
      for (long k = lat.k_min; k <= lat.k_max; ++k) {
        const bool inside = k >= 0 && k < long(nx);
        f << num(lat.x(k)) << " " << num(inside ? line[std::size_t(k)] : r0[side][std::size_t(k - lat.k_min)]) << "\n";
      }
      if (!f) throw io::OutputError(path + ": cannot write the roughness file");
    }
    std::vector<ProcessTask> tasks;
    std::vector<std::string> wear_paths, run_paths;
    for (std::size_t p = 0; p < np; ++p) {
      const auto& tp = g.passages[p];
      const std::string base = (work / (std::string(stem) + "_p" + std::to_string(p + 1))).string();
      const io::CaseParameters pc = io::parse_case_text(
          c.canonical_toml(), c.source_file,
          {"wheelset.speed=" + num(tp.speed), "wheelset.axle_load=" + num(tp.axle_load),
           "contact.friction_coefficient=" + num(tp.friction_coefficient),
           "contact.longitudinal_creepage=" + num(tp.longitudinal_creepage),
           "wheelset.drive_torque=" + num(tp.drive_torque),
           "solver.run_in_distance=" + num(c.real("solver.run_in_distance") + tp.phase * c.real("track.sleeper_spacing")),
           "solver.end_time=" + num((g.grid.x_end + g.run_out_distance) / tp.speed),
           "output.rate=" + num(1.0 / wear_sample_interval(c, g.grid.dx, tp.speed)), "output.patch_snapshot_times=\"\"", "excitation.type=\"measured\"",
           "excitation.rails=\"independent\"",
           "excitation.measured.file=\"" + fs::absolute(rough_paths[0]).string() + "\"",
           "excitation.measured.file_right=\"" + fs::absolute(rough_paths[1]).string() + "\"",
           "excitation.measured.height_scale=1.0",
           // concurrent passages share the cores: one thread each (results are bitwise the same)
           jobs > 1 ? "solver.threads=1" : "solver.threads=" + std::to_string(c.integer("solver.threads"))});
      const std::string toml_path = base + ".toml";
      std::ofstream(toml_path) << pc.canonical_toml();
      wear_paths.push_back(base + "_wear.nc");
      run_paths.push_back(base + "_run.nc");
      tasks.push_back({"passage " + std::to_string(p + 1),
                       {self, "grow-passage", toml_path, "--wear", wear_paths.back(), "--output", run_paths.back(),
                        "--progress", "none"},
                       base + ".log"});
    }
    if (options.progress != io::ProgressMode::none)
      std::fprintf(stderr, "generation %zu: %zu passages, %d at a time\n", next, np, jobs);
    const auto stop = [] { return io::interrupt_signal() != 0; };
    const auto outcomes = options.launch_passages ? options.launch_passages(tasks, (work / stem).string(), stop)
                                                  : run_process_pool(tasks, jobs, {}, stop);
    if (io::interrupt_signal() != 0) {
      result.status = "interrupted";
      result.stop_reason = "interrupted during generation " + std::to_string(next);
      break;
    }
    std::string failure;
    for (std::size_t p = 0; p < np && failure.empty(); ++p)
      if (!outcomes[p].succeeded())
        failure = tasks[p].label + " (log " + tasks[p].log_path + "): " + outcomes[p].message;
    // ---- the generation's wear: Σ_p axles_p w_p, summaries per passage
    io::GenerationRecord rec;
    std::array<std::vector<double>, 2> mix{std::vector<double>(nx * ns, 0.0), std::vector<double>(nx * ns, 0.0)};
    double mix_axles = 0.0, mix_tonnage = 0.0;
    for (const char* k : {"passage_axles", "passage_speed", "passage_axle_load", "passage_phase", "passage_worn_volume",
                          "passage_normal_force_mean", "passage_normal_force_rms", "passage_contact_losses",
                          "passage_wall_time", "passage_worn_volume_opposite"})
      rec[k].assign(np, 0.0);
    for (std::size_t p = 0; p < np && failure.empty(); ++p) {
      std::array<std::vector<double>, 2> depth;
      const PassageSummary s = read_passage_wear(wear_paths[p], depth[0], depth[1]);
      if (s.status != "completed") {
        failure = tasks[p].label + ": run " + s.status;
        break;
      }
      const auto& tp = g.passages[p];
      for (int side = 0; side < 2; ++side)
        for (std::size_t k = 0; k < depth[side].size(); ++k) mix[side][k] += tp.axles * depth[side][k];
      mix_axles += tp.axles;
      mix_tonnage += tp.axles * tp.axle_load / standard_gravity / 1000.0;
      rec["passage_speed"][p] = tp.speed;
      rec["passage_axle_load"][p] = tp.axle_load;
      rec["passage_phase"][p] = tp.phase;
      rec["passage_worn_volume"][p] = s.worn_volume_grid;
      rec["passage_worn_volume_opposite"][p] = s.worn_volume_grid_opposite;
      rec["passage_normal_force_mean"][p] = s.normal_force_mean;
      rec["passage_normal_force_rms"][p] = s.normal_force_rms;
      rec["passage_contact_losses"][p] = s.contact_losses;
      rec["passage_wall_time"][p] = s.wall_time;
    }
    if (!failure.empty()) {
      result.status = "failed: generation " + std::to_string(next) + ", " + failure;
      break;
    }
    // ---- one scale N_g for both rails (the same traffic): fixed 1, or adaptive so that the
    // largest change of r on either rail is its limit
    double scale = 1.0;
    if (g.adaptive) {
      scale = HUGE_VAL;
      for (int side = 0; side < 2; ++side) {
        const double rms = last.at(named("roughness_rms", side))[0];
        double limit = g.max_update;
        if (g.max_update_rms_fraction > 0.0)
          limit = limit > 0.0 ? std::min(limit, g.max_update_rms_fraction * rms) : g.max_update_rms_fraction * rms;
        const double fluct = wear::largest_wear_fluctuation(maps[side], mix[side]);
        if (fluct > 0.0) scale = std::min(scale, limit / fluct);
      }
      if (!(scale < HUGE_VAL)) {
        result.status = "failed: generation " + std::to_string(next) +
                        ": no wear fluctuation on the growth section of either rail in this generation (no contact, "
                        "or zero wear rate): the adaptive update cannot scale it";
        break;
      }
    }
    for (std::size_t p = 0; p < np; ++p) rec["passage_axles"][p] = scale * g.passages[p].axles;
    const double gen_axles = scale * mix_axles;
    rec["generation_axles"] = {gen_axles};
    rec["cumulative_axles"] = {axles + gen_axles};
    rec["cumulative_tonnage"] = {tonnage + scale * mix_tonnage};
    double max_change = 0.0, rms_main = 0.0;
    for (int side = 0; side < 2; ++side) {
      const wear::GenerationUpdate u = wear::apply_generation_wear(maps[side], mix[side], scale);
      max_change = std::max(max_change, u.max_change);
      const auto line = wear::contact_line_roughness(maps[side]);
      const auto spec = spectrum::roughness_band_spectrum(line, g.grid.dx);
      if (side == 0) rms_main = spec.rms;
      rec[named("roughness", side)] = line;
      rec[named("roughness_map", side)] = maps[side].height;
      rec[named("lateral_weight", side)] = maps[side].lateral_weight;
      rec[named("mean_worn_depth", side)] = {last.at(named("mean_worn_depth", side))[0] + u.mean_worn_depth};
      rec[named("roughness_rms", side)] = {spec.rms};
      rec[named("roughness_level", side)] = spec.level;
      auto& rate = rec[named("growth_rate", side)];
      rate.assign(spec.level.size(), 0.0);
      const auto& previous = last.at(named("roughness_level", side));
      for (std::size_t b = 0; b < rate.size(); ++b)
        rate[b] = (spec.level[b] - previous[b]) / gen_axles * axles_per_rate_unit;
    }
    out->write(next, rec);
    generation = next;
    last = std::move(rec);
    if (options.progress != io::ProgressMode::none)
      std::fprintf(stderr, "generation %zu: %.6g axles (cumulative %.6g), rms %.4g um, max change %.3g um\n", next,
                   gen_axles, last.at("cumulative_axles")[0], rms_main * 1e6, max_change * 1e6);
    if (!g.keep_passage_outputs)
      for (std::size_t p = 0; p < np; ++p) fs::remove(run_paths[p]);
  }
  result.generations = generation + 1;
  result.cumulative_axles = last.at("cumulative_axles")[0];
  result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  out->set_attributes({{"run_status", result.status}, {"stop_reason", result.stop_reason}});
  out->close();
  return result;
}

}  // namespace wtsim::runner
