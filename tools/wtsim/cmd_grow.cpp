// `wtsim grow CASE.toml -o growth.nc [--generations N] [--jobs N] [--resume growth.nc]`: the
// corrugation-growth loop (runner/growth_loop.hpp, docs/growth.md); and the hidden task
// `wtsim grow-passage PASSAGE.toml --wear W.nc --output RUN.nc` that runs one passage of a
// generation (the loop starts it as a child process; on a cluster it is an array task).
// On Slurm: `--passages-on-slurm [Slurm options]` runs the loop here and each generation's
// passages as a job array (runner/slurm_task_runner.hpp); `--slurm [--submit]` writes (and
// submits) a one-CPU driver job that runs exactly that.
#include <filesystem>
#include <iostream>
#include <memory>

#include "io/input_error.hpp"
#include "runner/growth_loop.hpp"
#include "runner/growth_passage.hpp"
#include "runner/slurm_task_runner.hpp"
#include "tools/wtsim/case_options.hpp"
#include "tools/wtsim/commands.hpp"
#include "tools/wtsim/slurm_options.hpp"

namespace wtsim::cli {

namespace {
namespace fs = std::filesystem;

/// `--slurm`: a one-CPU job running `wtsim grow … --passages-on-slurm` (absolute paths, the
/// same --set, Slurm options passed on), written to <output>.work/slurm/driver.sbatch.
template <class Args>
int write_growth_driver(const Args& a, const io::CaseParameters& c) {
  std::vector<std::string> argv = {runner::self_executable_path(), "grow", fs::absolute(a.c.case_file).string()};
  for (const auto& s : a.c.overrides) argv.insert(argv.end(), {"--set", s});
  argv.insert(argv.end(), {"-o", fs::absolute(a.output).string(), "--passages-on-slurm", "--progress", "log"});
  if (a.generations > 0) argv.insert(argv.end(), {"--generations", std::to_string(a.generations)});
  if (a.jobs > 0) argv.insert(argv.end(), {"--jobs", std::to_string(a.jobs)});
  if (!a.resume.empty()) argv.insert(argv.end(), {"--resume", fs::absolute(a.resume).string()});
  if (a.overwrite) argv.push_back("--overwrite");
  for (const auto& w : slurm_option_words(a.slurm_options)) argv.push_back(w);
  runner::SlurmOptions driver;
  driver.job_name = c.text("case.name") + "-grow";
  driver.partition = a.slurm_options.partition;
  driver.time_limit = a.driver_time;
  driver.work_dir = fs::current_path().string();
  driver.log_dir = fs::absolute(a.output + ".work/slurm").string();
  const std::string script = driver.log_dir + "/driver.sbatch";
  runner::write_single_job_script(driver, argv, script);
  std::cout << "wrote " << script << "\n";
  if (!a.submit) {
    std::cout << "submit with: sbatch " << script << "\n";
    return 0;
  }
  std::cout << "submitted " << script << " as job " << runner::submit_sbatch(script) << "\n";
  return 0;
}

}  // namespace

Command add_grow_command(CLI::App& app) {
  auto* sub = app.add_subcommand("grow", "Long-run corrugation growth: wear fed back over generations of traffic");
  struct Args {
    CaseOptions c;
    std::string output, resume, progress = "auto";
    int generations = 0, jobs = 0;
    bool overwrite = false;
    bool slurm = false, submit = false, passages_on_slurm = false;
    std::string driver_time;
    runner::SlurmOptions slurm_options;
  };
  auto a = std::make_shared<Args>();
  a->c.add_to(sub, true);
  sub->add_option("-o,--output", a->output, "Growth NetCDF file")->required();
  sub->add_option("--generations", a->generations, "Total generations to reach (default: growth.generations)")
      ->check(CLI::Range(1, 100000));
  sub->add_option("--jobs", a->jobs, "Passages run at the same time (default: the number of cores)")
      ->check(CLI::Range(1, 1024));
  sub->add_option("--resume", a->resume, "Continue from the last complete generation of this growth file");
  sub->add_option("--progress", a->progress, "Progress display on stderr")
      ->check(CLI::IsMember({"auto", "bar", "log", "none"}));
  sub->add_flag("--overwrite", a->overwrite, "Replace an existing output file");
  sub->add_flag("--passages-on-slurm", a->passages_on_slurm,
                "Run each generation's passages as a Slurm job array (the loop runs here and waits)");
  sub->add_flag("--slurm", a->slurm, "Write a Slurm driver job that runs this growth with --passages-on-slurm");
  sub->add_flag("--submit", a->submit, "With --slurm: submit the driver job and print its job id");
  sub->add_option("--driver-time", a->driver_time, "With --slurm: time limit of the driver job (default: partition's)");
  add_slurm_options(sub, a->slurm_options);
  return {sub, [a] {
            const auto c = a->c.load();
            if (a->submit && !a->slurm) throw io::InputError("--submit: error: needs --slurm");
            if (a->slurm && a->passages_on_slurm)
              throw io::InputError("--slurm: error: the driver job adds --passages-on-slurm itself; give one of them");
            if (a->slurm) return write_growth_driver(*a, c);
            runner::GrowthOptions o;
            o.output_path = a->output;
            o.resume_path = a->resume;
            o.generations = a->generations;
            o.jobs = a->jobs;
            o.overwrite = a->overwrite;
            o.progress = io::parse_progress_mode(a->progress);
            o.command_line = "wtsim grow " + a->c.case_file + " -o " + a->output;
            for (const auto& s : a->c.overrides) o.command_line += " --set " + s;
            if (a->generations > 0) o.command_line += " --generations " + std::to_string(a->generations);
            if (!a->resume.empty()) o.command_line += " --resume " + a->resume;
            if (a->passages_on_slurm) {
              runner::SlurmOptions so = a->slurm_options;
              so.job_name = c.text("case.name") + "-passages";
              so.work_dir = fs::current_path().string();
              so.log_dir = fs::absolute(a->output + ".work/slurm").string();
              o.launch_passages = [so](const std::vector<runner::ProcessTask>& tasks, const std::string& stem,
                                       const std::function<bool()>& stop) {
                return runner::run_tasks_on_slurm(so, tasks, stem, stop);
              };
            }
            const auto r = runner::run_growth(c, o);
            std::cout << "growth: " << r.generations - 1 << " generations after the initial one, "
                      << r.cumulative_axles << " axles, stop: " << r.stop_reason << ", " << r.wall_time << " s -> "
                      << a->output << "\n";
            if (r.status == "completed") return 0;
            std::cerr << "wtsim grow: " << r.status << "\n";
            return 1;
          }};
}

Command add_grow_passage_command(CLI::App& app) {
  auto* sub = app.add_subcommand("grow-passage", "Task of `wtsim grow`: one passage of a generation");
  sub->group("");  // hidden: started by `wtsim grow` (or as a cluster array task)
  struct Args {
    std::string case_file, wear, output, progress = "none";
  };
  auto a = std::make_shared<Args>();
  sub->add_option("PASSAGE", a->case_file, "Resolved passage case (written by wtsim grow)")->required();
  sub->add_option("--wear", a->wear, "Wear grid output (NetCDF)")->required();
  sub->add_option("--output", a->output, "The passage's run output (NetCDF)")->required();
  sub->add_option("--progress", a->progress, "Progress display on stderr")
      ->check(CLI::IsMember({"auto", "bar", "log", "none"}));
  return {sub, [a] {
            const auto c = io::load_case(a->case_file);
            const auto s = runner::run_growth_passage(c, a->wear, a->output, io::parse_progress_mode(a->progress));
            std::cout << "passage: " << s.status << ", worn volume " << s.worn_volume_grid << " m3 on the grid ("
                      << s.worn_volume_sampled << " m3 sampled, " << s.worn_volume_outside << " m3 outside), "
                      << s.wall_time << " s\n";
            return s.status == "completed" ? 0 : 1;
          }};
}

}  // namespace wtsim::cli
