// `wtsim sweep plan|run|slurm|task|collect`: parameter sweeps on a local process pool or as
// Slurm job arrays, both running the same manifest (runner/sweep_*.hpp).
//   plan SWEEP.toml [-o manifest.json] [--dir D] [--force] [--no-calibrate] [--json]
//   run SWEEP.toml [--jobs N] [--dir D] [--force] [--replan]
//   slurm SWEEP.toml [--submit] [--partition P] [--time T] [--cpus-per-task C] [--mem M]
//         [--max-concurrent K] [--max-array-size N] [--signal-seconds S] [--collect OUT.nc]
//   task MANIFEST --index I [--progress log]
//   collect SWEEP.toml -o sweep.nc [--dir D] [--time-series] [--overwrite]
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "io/input_error.hpp"
#include "io/json.hpp"
#include "runner/process_pool.hpp"
#include "runner/slurm_array.hpp"
#include "runner/sweep_collect.hpp"
#include "runner/sweep_estimate.hpp"
#include "runner/sweep_local.hpp"
#include "runner/sweep_task.hpp"
#include "tools/wtsim/commands.hpp"
#include "tools/wtsim/run_summary.hpp"
#include "tools/wtsim/slurm_options.hpp"

namespace wtsim::cli {
namespace fs = std::filesystem;
namespace {

/// Options every sweep subcommand that reads a sweep file shares.
struct SweepArgs {
  std::string sweep_file, dir;
  bool force = false, replan = false;
  void add_to(CLI::App* sub, bool with_replan) {
    sub->add_option("SWEEP", sweep_file, "Sweep file (TOML, see docs/sweeps.md)")->required();
    sub->add_option("--dir", dir, "Sweep directory: manifest, member outputs, logs (default: [sweep] output_dir or ./<name>)");
    sub->add_flag("--force", force, "Allow more than 100000 members");
    if (with_replan)
      sub->add_flag("--replan", replan, "Replace a manifest that no longer matches the sweep file (its members are rerun)");
  }
};

struct Planned {
  runner::SweepDefinition sweep;
  std::string directory, manifest_path;
  runner::SweepManifest manifest;
};

/// The sweep's output directory must be creatable and writable (an input error otherwise).
void require_writable_directory(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir) || ::access(dir.c_str(), W_OK) != 0)
    throw io::InputError(dir + ": error: the sweep directory cannot be created or written" +
                         (ec ? " (" + ec.message() + ")" : std::string()) + "; choose another with --dir");
}

/// When the members get the model-level checks of `wtsim check` (runner::validate_member_models).
enum class ModelChecks {
  always,          ///< sweep plan: that is what it is for
  unless_planned,  ///< run/slurm: not again when <dir>/manifest.json matches (it was written after them)
  never,           ///< collect: runs nothing, only reads the outputs
};

/// Loads, expands and validates the sweep; compares with (or writes) <dir>/manifest.json.
Planned plan(const SweepArgs& a, bool write, ModelChecks checks) {
  Planned p;
  p.sweep = runner::load_sweep(a.sweep_file);
  p.directory = runner::sweep_directory(p.sweep, a.dir);
  p.manifest_path = (fs::path(p.directory) / "manifest.json").string();
  const auto members = runner::expand_sweep(p.sweep, p.directory, a.force);
  p.manifest = runner::make_manifest(p.sweep, members, p.directory);
  bool planned = false;
  if (fs::exists(p.manifest_path) && !a.replan) {
    runner::check_manifest_matches(runner::read_manifest(p.manifest_path), p.manifest, p.manifest_path);
    planned = true;
  }
  if (checks == ModelChecks::always || (checks == ModelChecks::unless_planned && !planned))
    runner::validate_member_models(p.sweep, p.manifest.members);
  if (write) {
    require_writable_directory(p.directory);
    runner::write_manifest(p.manifest, p.manifest_path);
  }
  return p;
}

std::string human_time(double s) {
  char buf[64];
  if (s < 120)
    std::snprintf(buf, sizeof buf, "%.1f s", s);
  else if (s < 7200)
    std::snprintf(buf, sizeof buf, "%.1f min", s / 60);
  else
    std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
  return buf;
}

int run_plan(const SweepArgs& a, const std::string& output, bool calibrate, bool json) {
  const Planned p = plan(a, false, ModelChecks::always);
  if (!output.empty()) runner::write_manifest(p.manifest, output);
  const auto e = runner::estimate_sweep(p.sweep, p.manifest.members, calibrate);
  const std::size_t n = p.manifest.members.size();
  const int cores = runner::available_cores();
  if (json) {
    io::JsonWriter w(std::cout);
    w.begin_object();
    w.key("sweep").value(p.sweep.path);
    w.key("sweep_sha256").value(p.sweep.sha256);
    w.key("members").value(n);
    w.key("complete").value(e.complete);
    w.key("directory").value(p.directory);
    w.key("manifest").value(output);
    w.key("estimated_cpu_time_s").value(calibrate ? e.cpu_time : -1.0);
    w.key("estimated_wall_time_s").value(calibrate ? e.cpu_time / cores : -1.0);
    w.key("estimated_bytes").value(e.bytes);
    w.end_object();
    std::cout << "\n";
    return 0;
  }
  std::cout << "sweep " << p.sweep.name << " (" << p.sweep.path << ", sha256 " << p.sweep.sha256.substr(0, 12)
            << "…): " << n << " members (" << p.sweep.combination_count() << " cases"
            << (p.sweep.seeds > 0 ? " x " + std::to_string(p.sweep.seeds) + " realizations" : std::string()) << ", "
            << p.sweep.mode << "), " << e.complete << " already complete\n";
  for (const auto& ax : p.sweep.axes) {
    std::cout << "  axis " << ax.name << " (" << ax.key << "): " << ax.values.size() << " values, "
              << io::format_value(ax.values.front());
    if (ax.values.size() > 1) std::cout << " … " << io::format_value(ax.values.back());
    std::cout << "\n";
  }
  std::cout << "  directory " << p.directory << "\n";
  if (calibrate)
    std::cout << "  estimated run time: " << human_time(e.cpu_time) << " on one core, " << human_time(e.cpu_time / cores)
              << " with --jobs " << cores << " (calibrated on member 0: setup " << human_time(e.setup_time) << ", "
              << e.wall_per_simulated << " s wall per simulated s)\n";
  std::printf("  estimated disk size: %.3g MB before compression\n", e.bytes / 1e6);
  if (!output.empty()) std::cout << "  manifest written to " << output << "\n";
  return 0;
}

int run_local(const SweepArgs& a, int jobs) {
  if (jobs < 1) throw io::InputError("--jobs " + std::to_string(jobs) + ": error: expected an integer >= 1");
  const Planned p = plan(a, true, ModelChecks::unless_planned);
  const auto r = runner::run_sweep_locally(p.manifest, p.manifest_path, jobs, std::cerr);
  std::cout << "sweep " << p.sweep.name << ": " << r.members << " members, " << r.skipped << " already complete, "
            << r.completed << " completed now, " << r.failures.size() << " failed or not run, in "
            << human_time(r.wall_time) << "\n";
  if (r.failures.empty()) return 0;
  std::cout << "failures:\n";
  for (const auto& f : r.failures)
    std::cout << "  member " << f.index << " (" << f.description << "), log "
              << p.manifest.log_path(f.index) << ": " << f.message << "\n";
  if (r.interrupted) std::cout << "interrupted: rerun the same command to continue\n";
  return 1;
}

struct SlurmArgs {
  runner::SlurmOptions o;
  bool submit = false;
  std::string collect;
};

int run_slurm(const SweepArgs& a, SlurmArgs s) {
  const Planned p = plan(a, true, ModelChecks::unless_planned);
  s.o.job_name = p.sweep.name;
  s.o.work_dir = fs::current_path().string();
  s.o.log_dir = (fs::path(p.directory) / "logs").string();
  const std::string exe = runner::self_executable_path();
  const std::string command = runner::shell_quote(exe) + " sweep task " + runner::shell_quote(p.manifest_path) +
                              " --index {index} --progress log";
  const auto scripts = runner::write_array_scripts(s.o, p.manifest.members.size(), command,
                                                   (fs::path(p.directory) / "slurm" / "members").string());
  for (const auto& sc : scripts)
    std::cout << "wrote " << sc.path << " (members " << sc.first << " … " << sc.first + sc.count - 1 << ")\n";
  std::string collect_script;
  if (!s.collect.empty()) {
    collect_script = (fs::path(p.directory) / "slurm" / "collect.sbatch").string();
    runner::SlurmOptions co = s.o;
    co.job_name = p.sweep.name + "-collect";
    runner::write_single_job_script(co,
                                    {exe, "sweep", "collect", fs::absolute(a.sweep_file).string(), "--dir",
                                     p.directory, "-o", fs::absolute(s.collect).string(), "--overwrite"},
                                    collect_script);
    std::cout << "wrote " << collect_script << "\n";
  }
  if (!s.submit) {
    std::cout << "submit with: sbatch " << (scripts.empty() ? "" : scripts.front().path)
              << (scripts.size() > 1 ? " (and the other chunks)" : "") << "\n";
    return 0;
  }
  std::vector<std::string> ids;
  for (const auto& sc : scripts) {
    ids.push_back(runner::submit_sbatch(sc.path));
    std::cout << "submitted " << sc.path << " as job " << ids.back() << "\n";
  }
  if (!collect_script.empty()) {
    std::string dep = "--dependency=afterok";
    for (const auto& id : ids) dep += ":" + id;
    std::cout << "submitted " << collect_script << " as job " << runner::submit_sbatch(collect_script, {dep})
              << " (" << dep << ")\n";
  }
  std::cout << "job";
  for (const auto& id : ids) std::cout << " " << id;
  std::cout << "\n";
  return 0;
}

int run_task(const std::string& manifest, long long index, const std::string& progress) {
  if (index < 0) throw io::InputError("--index " + std::to_string(index) + ": error: expected an integer >= 0");
  const auto r = runner::run_sweep_task(manifest, std::size_t(index), io::parse_progress_mode(progress));
  if (!r.run) {
    std::cout << "member " << index << ": already complete\n";
    return 0;
  }
  print_run_summary(std::cout, r.case_parameters, *r.run);
  if (r.run->status == "completed") return 0;
  std::cerr << "wtsim sweep task: member " << index << ": " << r.run->status << "\n";
  return 1;
}

int run_collect(const SweepArgs& a, const std::string& output, bool time_series, bool overwrite) {
  const Planned p = plan(a, false, ModelChecks::never);
  runner::CollectOptions o;
  o.time_series = time_series;
  o.overwrite = overwrite;
  const auto r = runner::collect_sweep(p.manifest, output, o);
  std::cout << "collected " << r.complete << " of " << r.members << " members into " << output << "\n";
  for (const auto& n : r.notes) std::cout << "note: " << n << "\n";
  for (const auto& [i, status] : r.incomplete)
    std::cout << "  member " << i << " (" << runner::describe_member(p.sweep, p.manifest.members[i]) << "): " << status
              << "\n";
  return 0;
}

}  // namespace

Command add_sweep_command(CLI::App& app) {
  auto* sweep = app.add_subcommand("sweep", "Parameter sweeps: plan, run locally or on Slurm, collect into one NetCDF");
  sweep->require_subcommand(1);

  auto* plan_cmd = sweep->add_subcommand("plan", "Expand and validate a sweep; print its size and estimates");
  auto pa = std::make_shared<SweepArgs>();
  auto plan_out = std::make_shared<std::string>();
  auto no_calibrate = std::make_shared<bool>(false);
  auto plan_json = std::make_shared<bool>(false);
  pa->add_to(plan_cmd, false);
  plan_cmd->add_option("-o,--output", *plan_out, "Write the manifest (JSON) here");
  plan_cmd->add_flag("--no-calibrate", *no_calibrate, "Skip the short calibration run of member 0 (no time estimate)");
  plan_cmd->add_flag("--json", *plan_json, "Print one JSON object");

  auto* run_cmd = sweep->add_subcommand("run", "Run the sweep on a local process pool (resumable)");
  auto ra = std::make_shared<SweepArgs>();
  auto jobs = std::make_shared<int>(runner::available_cores());
  ra->add_to(run_cmd, true);
  run_cmd->add_option("-j,--jobs", *jobs, "Members run at once (default: number of cores)")->capture_default_str();

  auto* slurm_cmd = sweep->add_subcommand("slurm", "Write (and with --submit, submit) Slurm job-array scripts");
  auto sa = std::make_shared<SweepArgs>();
  auto so = std::make_shared<SlurmArgs>();
  sa->add_to(slurm_cmd, true);
  slurm_cmd->add_flag("--submit", so->submit, "Submit with sbatch and print the job id");
  add_slurm_options(slurm_cmd, so->o);
  slurm_cmd->add_option("--collect", so->collect, "Also write a collect job into this NetCDF, chained afterok");

  auto* task_cmd = sweep->add_subcommand("task", "Run one member of a manifest (what each array task runs)");
  auto manifest = std::make_shared<std::string>();
  auto index = std::make_shared<long long>(-1);
  auto progress = std::make_shared<std::string>("log");
  task_cmd->add_option("MANIFEST", *manifest, "Sweep manifest (JSON)")->required();
  task_cmd->add_option("--index", *index, "Member index")->required();
  task_cmd->add_option("--progress", *progress, "Progress display on stderr")
      ->check(CLI::IsMember({"auto", "bar", "log", "none"}))
      ->capture_default_str();

  auto* collect_cmd = sweep->add_subcommand("collect", "Collect member summaries into one NetCDF (case dimension)");
  auto ca = std::make_shared<SweepArgs>();
  auto collect_out = std::make_shared<std::string>();
  auto series = std::make_shared<bool>(false);
  auto overwrite = std::make_shared<bool>(false);
  ca->add_to(collect_cmd, false);
  collect_cmd->add_option("-o,--output", *collect_out, "Collected NetCDF file")->required();
  collect_cmd->add_flag("--time-series", *series, "Also the full time series (members must share the time axis)");
  collect_cmd->add_flag("--overwrite", *overwrite, "Replace an existing output file");

  return {sweep, [=]() -> int {
            if (plan_cmd->parsed()) return run_plan(*pa, *plan_out, !*no_calibrate, *plan_json);
            if (run_cmd->parsed()) return run_local(*ra, *jobs);
            if (slurm_cmd->parsed()) return run_slurm(*sa, *so);
            if (task_cmd->parsed()) return run_task(*manifest, *index, *progress);
            if (collect_cmd->parsed()) return run_collect(*ca, *collect_out, *series, *overwrite);
            return 2;
          }};
}

}  // namespace wtsim::cli
