#include "runner/run_driver.hpp"

#include "io/case_plausibility.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <ctime>

#include "io/build_info.hpp"
#include "io/contact_patch_output.hpp"
#include "io/input_error.hpp"
#include "io/interrupt.hpp"
#include "io/model_factory.hpp"
#include "io/netcdf_writer.hpp"
#include "io/output_file.hpp"
#include "io/sha256.hpp"
#include "model/system/coupled_model.hpp"

namespace wtsim::runner {
using namespace io;  // the driver composes io (case, NetCDF, factories) with the solver
std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return buf;
}

namespace {

std::string host_name() {
  char buf[256] = {};
  return gethostname(buf, sizeof buf - 1) == 0 ? buf : "unknown";
}

/// Every real case parameter as a 0-d variable (e.g. track_pad_vertical_stiffness), so that
/// files of a parameter study concatenate into columns (xarray open_mfdataset).
std::vector<ScalarVariable> case_scalars(const CaseParameters& c) {
  std::vector<ScalarVariable> out;
  for (const auto& p : case_schema()) {
    if (p.type != ParameterType::real || !table_array_of(p.key).empty()) continue;
    std::string name = p.key;
    for (char& ch : name)
      if (ch == '.') ch = '_';
    out.push_back({name, p.description, p.unit, c.real(p.key)});
  }
  return out;
}

/// output.patch_snapshot_times: "t1, t2, ..." in s, each within [0, end_time].
std::vector<double> patch_snapshot_times(const CaseParameters& c) {
  std::vector<double> times;
  const std::string& text = c.text("output.patch_snapshot_times");
  if (text.empty()) return times;
  if (c.text("track.model") != "flexible")
    c.reject("output.patch_snapshot_times", "contact-patch snapshots need track.model = \"flexible\"");
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, end - start);
    char* stop = nullptr;
    const double t = std::strtod(item.c_str(), &stop);
    if (stop == item.c_str() || !std::isfinite(t) || t < 0.0 || t > c.real("solver.end_time") ||
        std::string(stop).find_first_not_of(" \t") != std::string::npos)
      c.reject("output.patch_snapshot_times", "'" + item + "' is not a time in [0, solver.end_time = " +
                                                  std::to_string(c.real("solver.end_time")) + "] s");
    times.push_back(t);
    start = end + 1;
  }
  return times;
}

/// A snapshot requested at ts goes to the record at t nearest to it: −half < ts − t ≤ half.
bool snapshot_due(double ts, double t, double half_interval) {
  const double d = ts - t;
  return d > -half_interval && d <= half_interval;
}

/// File of one wheel's snapshot at the record time t, next to the run's output file.
std::string patch_snapshot_path(const std::string& output_path, const char* wheel, double t) {
  const std::string stem = output_path.size() > 3 && output_path.substr(output_path.size() - 3) == ".nc"
                               ? output_path.substr(0, output_path.size() - 3)
                               : output_path;
  char when[32];
  std::snprintf(when, sizeof when, "%.6f", t);
  return stem + "_patch_" + wheel + "_" + when + ".nc";
}

constexpr const char* wheel_names[2] = {"left", "right"};

/// Before the run: every snapshot file the run will write must be writable (not a directory,
/// not an existing file without --overwrite, not an input), so that a bad path is an input error
/// at the start and not a failure at the snapshot's time.
void check_patch_snapshot_paths(const std::vector<double>& times, double rate, std::size_t n_records,
                                const std::string& output_path, bool overwrite, const std::vector<std::string>& inputs) {
  for (double ts : times) {
    const long k_near = std::lround(ts * rate);
    for (long k = std::max(0L, k_near - 1); k <= k_near + 1 && k < long(n_records); ++k) {
      const double t = double(k) / rate;  // the record times of the run loop
      if (!snapshot_due(ts, t, 0.5 / rate)) continue;
      for (const char* wheel : wheel_names) {
        try {
          check_output_path(patch_snapshot_path(output_path, wheel, t), overwrite, inputs);
        } catch (const InputError& e) {
          throw InputError(std::string(e.what()) + " (the " + wheel + " wheel's contact-patch snapshot asked for by output.patch_snapshot_times at " +
                           std::to_string(ts) + " s)");
        }
      }
    }
  }
}

/// Snapshots due at the record time t (each requested time goes to its nearest record).
void write_patch_snapshots(system::SimulationModel& model, const std::vector<double>& times, double t, double half_interval,
                           const double* y, const std::string& output_path, bool overwrite) {
  if (times.empty()) return;
  auto* coupled = dynamic_cast<system::CoupledModel*>(&model);
  if (coupled == nullptr) return;
  for (double ts : times) {
    if (!snapshot_due(ts, t, half_interval)) continue;
    char when[32];
    std::snprintf(when, sizeof when, "%.6f", t);
    for (int w = 0; w < 2; ++w) {
      const char* wheel = wheel_names[w];
      write_contact_patch(coupled->contact_patch(w, t, y), patch_snapshot_path(output_path, wheel, t), overwrite,
                          std::string("contact patch of the ") + wheel + " wheel at t = " + when + " s (" +
                              model.description() + ")");
    }
  }
}

/// The keys that control a solver failure of this kind, with their values, for the message.
std::string failure_keys(const CaseParameters& c, solver::IntegrationFailure kind) {
  const auto item = [&](const std::string& key) { return key + " = " + format_value(c.value(key)); };
  const bool fixed = c.text("solver.step_control") == "fixed";
  std::string advice;
  switch (kind) {
    case solver::IntegrationFailure::too_much_work:
      advice = "more internal steps than " + item("solver.max_steps_per_output") + " between two output records (" +
               item("output.rate") + " Hz): raise solver.max_steps_per_output" +
               (fixed ? " or solver.fixed_step" : ", or check solver.max_step = " +
                                                      format_value(c.value("solver.max_step")) + " s");
      break;
    case solver::IntegrationFailure::too_much_accuracy:
      advice = "the tolerances cannot be met in double precision: raise " + item("solver.relative_tolerance") +
               " or " + item("solver.absolute_tolerance");
      break;
    case solver::IntegrationFailure::error_test:
    case solver::IntegrationFailure::convergence:
      advice = "the step shrank to its minimum: loosen " + item("solver.relative_tolerance") + " / " +
               item("solver.absolute_tolerance") + ", set solver.max_step, or try another " + item("solver.method");
      break;
    case solver::IntegrationFailure::non_finite:
      advice = fixed ? "the fixed step is too large for the stiffest explicit part: lower " + item("solver.fixed_step")
                     : "tighten " + item("solver.relative_tolerance") + " or set solver.max_step (now " +
                           format_value(c.value("solver.max_step")) + " s), and check the excitation amplitude and " +
                           item("wheelset.speed") + " m/s";
      break;
    case solver::IntegrationFailure::other:
      advice = "controlled by " + item("solver.method") + ", solver.relative_tolerance, solver.absolute_tolerance, "
               "solver.max_step and solver.max_steps_per_output";
      break;
  }
  return advice;
}

}  // namespace

std::string output_path_for(const CaseParameters& c, const RunOptions& options) {
  if (!options.output_path.empty()) return options.output_path;
  if (!c.text("output.file").empty()) return c.text("output.file");
  return io::default_output_file(c);
}

RunResult run_case(const CaseParameters& c, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  // a wrong -o (directory, missing directory, an input file) is reported before the model build
  check_output_path(output_path_for(c, options), options.overwrite, case_input_files(c));
  auto model = build_model(c);
  const auto integ_options = integrator_options(c);
  const double speed = c.real("wheelset.speed");
  const double t_start = -c.real("solver.run_in_distance") / speed;
  const double end_time = c.real("solver.end_time");
  const double rate = c.real("output.rate");
  const auto size = estimate_output_size(c, *model);
  check_output_space(c, size, output_path_for(c, options));
  const auto n_records = std::size_t(size.records);

  if (c.text("track.model") == "flexible") {
    // The modes are kept to f_max ≈ 1.3–1.5 × the band of interest; sampling below twice that
    // band folds the upper part of the spectra onto lower frequencies.
    const double band = c.real("track.rail.f_max") / 1.5;
    if (rate < 2.0 * band)
      std::fprintf(stderr,
                   "warning: output.rate = %g Hz is below twice the band of interest (%g Hz = track.rail.f_max / 1.5); "
                   "spectra above %g Hz will be aliased\n",
                   rate, band, 0.5 * rate);
  }
  const std::vector<double> snapshot_times = patch_snapshot_times(c);
  check_patch_snapshot_paths(snapshot_times, rate, n_records, output_path_for(c, options), options.overwrite,
                             case_input_files(c));
  std::vector<double> y = model->static_equilibrium(t_start);
  auto integrator = solver::make_integrator(*model, integ_options, t_start, y);

  RunResult result;
  result.setup_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.setup_cpu_time = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  result.output_path = output_path_for(c, options);
  const auto channels = model->output_channels();
  NetcdfWriterOptions wopt;
  wopt.chunk_records = std::size_t(c.integer("output.chunk_records"));
  wopt.deflate_level = int(c.integer("output.deflate_level"));
  wopt.sync_interval = c.real("output.sync_interval");
  wopt.overwrite = options.overwrite;
  wopt.inputs = case_input_files(c);
  NetcdfTimeSeriesWriter writer(result.output_path, channels, case_scalars(c), wopt);
  const auto info = build_info();
  writer.set_attribute("title", "wtsim run, case " + c.text("case.name"));
  writer.set_attribute("source", info.source_attribute());
  writer.set_attribute("history", utc_now() + ": " + options.command_line);
  writer.set_attribute("institution", "");
  writer.set_attribute("comment", c.text("case.description"));
  writer.set_attribute("model", model->description());
  writer.set_attribute("case_name", c.text("case.name"));
  writer.set_attribute("case_toml", c.canonical_toml());
  writer.set_attribute("case_sha256", c.sha256());
  writer.set_attribute("case_file", c.source_file.empty() ? "(built-in default case)" : c.source_file);
  writer.set_attribute("case_file_sha256", sha256_hex(c.source_text));
  writer.set_attribute("git_commit", info.git_commit);
  writer.set_attribute("wtsim_version", info.version);
  std::string libraries;
  for (const auto& [name, version] : info.libraries) libraries += (libraries.empty() ? "" : "; ") + name + " " + version;
  writer.set_attribute("library_versions", libraries);
  for (const auto& [name, text] : options.provenance) writer.set_attribute(name, text);
  writer.set_attribute("host", host_name());
  writer.set_attribute("start_time_utc", utc_now());
  writer.flush_and_sync();

  std::size_t width = 0;
  for (const auto& ch : channels) width += ch.count();
  std::vector<double> record(width);
  std::vector<double> sum(width, 0.0), sum_sq(width, 0.0), lo(width, HUGE_VAL), hi(width, -HUGE_VAL);
  ProgressReporter progress(options.progress, t_start, end_time);
  install_interrupt_handlers();
  result.status = "completed";
  std::vector<solver::Event> events;
  std::string event_log;  // first events, also stored in the file
  const auto log_events = [&] {
    for (const auto& e : events) {
      const std::string name = model->event_name(e.index, e.rising);
      const long n = ++result.event_counts[name];
      if (n <= 10 && options.progress != ProgressMode::none)
        std::fprintf(stderr, "event: %s at t = %.9g s%s\n", name.c_str(), e.time, n == 10 ? " (further ones counted)" : "");
      if (event_log.size() < 64000) event_log += std::to_string(e.time) + " s: " + name + "\n";
    }
    events.clear();
  };
  const auto interrupted = [&] {
    if (interrupt_signal() == 0) return false;  // SIGINT/SIGTERM: stop between records, file stays valid
    result.status = "interrupted";
    return true;
  };
  try {
    // Run-in (not written, events not counted) in output-interval pieces: the step budget
    // solver.max_steps_per_output applies per piece as it does per record, and Ctrl-C works.
    bool stop = false;
    for (long k = 1; t_start < 0.0 && !stop; ++k) {
      const double t = t_start + double(k) / rate;
      integrator->advance_to(t < -0.5 / rate ? t : 0.0, y);
      if (t >= -0.5 / rate) break;
      stop = interrupted();
      if ((k & 63) == 0) progress.update(t, integrator->current_step(), integrator->statistics().steps);
    }
    for (std::size_t k = 0; k < n_records && !stop; ++k) {
      const double t = double(k) / rate;
      if (k > 0) {
        integrator->advance_to(t, y, &events);
        if (!events.empty()) log_events();
      }
      model->evaluate_outputs(t, y.data(), record.data());
      writer.append(t, record.data());
      if (options.record_observer) options.record_observer(*model, t, y.data());
      write_patch_snapshots(*model, snapshot_times, t, 0.5 / rate, y.data(), result.output_path, options.overwrite);
      for (std::size_t i = 0; i < width; ++i) {
        sum[i] += record[i];
        sum_sq[i] += record[i] * record[i];
        lo[i] = std::min(lo[i], record[i]);
        hi[i] = std::max(hi[i], record[i]);
      }
      result.simulated_time = t;
      if (interrupted()) break;
      if ((k & 63) == 0) progress.update(t, integrator->current_step(), integrator->statistics().steps);
    }
  } catch (const solver::IntegrationError& e) {
    result.status = std::string("failed: ") + e.what() + (e.time() < 0.0 ? " during the run-in" : "") + "; " +
                    failure_keys(c, e.kind());
  } catch (const InputError&) {
    writer.close("failed: invalid input");
    throw;
  } catch (const std::exception& e) {
    result.status = std::string("failed: ") + e.what();
  }
  result.statistics = integrator->statistics();
  progress.finish(result.simulated_time, result.statistics.steps);
  result.records = writer.records_written();
  result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const double n = double(std::max<std::size_t>(result.records, 1));
  std::size_t i = 0;
  for (const auto& ch : channels)
    for (std::size_t j = 0; j < ch.count(); ++j, ++i)
      result.channels.push_back({ch.labels.empty() ? ch.name : ch.name + "[" + ch.labels[j] + "]", ch.units, lo[i],
                                 hi[i], sum[i] / n, std::sqrt(sum_sq[i] / n)});
  writer.set_attribute("solver_stats", result.statistics.summary());
  std::string counts;
  for (const auto& [name, count] : result.event_counts)
    counts += (counts.empty() ? "" : "; ") + name + ": " + std::to_string(count);
  writer.set_attribute("event_counts", counts.empty() ? "none" : counts);
  if (!event_log.empty()) writer.set_attribute("events", event_log);
  for (const auto& [name, text] : model->attributes()) writer.set_attribute(name, text);
  writer.set_attribute("end_time_utc", utc_now());
  writer.set_attribute("wall_time_s", std::to_string(result.wall_time));
  writer.set_attribute("setup_time_s", std::to_string(result.setup_time));
  writer.set_attribute("setup_cpu_time_s", std::to_string(result.setup_cpu_time));
  writer.close(result.status);
  return result;
}

}  // namespace wtsim::runner
