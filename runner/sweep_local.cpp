#include "runner/sweep_local.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "io/interrupt.hpp"
#include "runner/member_output.hpp"
#include "runner/process_pool.hpp"

namespace wtsim::runner {

LocalSweepReport run_sweep_locally(const SweepManifest& manifest, const std::string& manifest_path, int jobs,
                                   std::ostream& log) {
  const auto start = std::chrono::steady_clock::now();
  const SweepDefinition sweep = definition_of(manifest);
  LocalSweepReport report;
  report.members = manifest.members.size();
  const std::string exe = self_executable_path();
  const std::string manifest_abs = std::filesystem::absolute(manifest_path).string();
  std::filesystem::create_directories(std::filesystem::path(manifest.log_path(0)).parent_path());
  std::vector<ProcessTask> tasks;
  std::vector<std::size_t> member_of_task;
  for (const auto& m : manifest.members) {
    if (inspect_member_output(m.output_path, m.case_sha256).complete) {
      ++report.skipped;
      continue;
    }
    tasks.push_back({"member " + std::to_string(m.index) + " (" + describe_member(sweep, m) + ")",
                     {exe, "sweep", "task", manifest_abs, "--index", std::to_string(m.index), "--progress", "log"},
                     manifest.log_path(m.index)});
    member_of_task.push_back(m.index);
  }
  char line[512];
  std::snprintf(line, sizeof line, "sweep %s: %zu members, %zu complete (skipped), %zu to run on %d processes\n",
                manifest.name.c_str(), report.members, report.skipped, tasks.size(), jobs);
  log << line << std::flush;

  std::size_t finished = 0;
  double busy = 0.0;  // summed wall time of finished tasks, s
  const auto on_finished = [&](std::size_t t, const ProcessOutcome& o) {
    ++finished;
    busy += o.wall_time;
    const std::size_t index = member_of_task[t];
    if (o.succeeded()) {
      ++report.completed;
    } else {
      std::string why = !o.started ? o.message
                        : o.signal   ? "killed by signal " + std::to_string(o.signal)
                                     : "exit code " + std::to_string(o.exit_code);
      if (o.started && !o.message.empty()) why += ":\n" + o.message;
      report.failures.push_back({index, describe_member(sweep, manifest.members[index]), why});
    }
    const double eta = double(tasks.size() - finished) * (busy / double(finished)) / double(jobs);
    std::snprintf(line, sizeof line, "[%zu/%zu] member %zu %s in %.2f s; done %zu, failed %zu, ETA %.0f s\n", finished,
                  tasks.size(), index, o.succeeded() ? "completed" : "FAILED", o.wall_time, report.completed,
                  report.failures.size(), eta);
    log << line << std::flush;
  };
  io::install_interrupt_handlers();
  const auto outcomes = run_process_pool(tasks, jobs, on_finished, [] { return io::interrupt_signal() != 0; });
  for (std::size_t t = 0; t < outcomes.size(); ++t)
    if (!outcomes[t].started && outcomes[t].message == "not started (stopped)") {
      report.interrupted = true;
      const std::size_t index = member_of_task[t];
      report.failures.push_back({index, describe_member(sweep, manifest.members[index]), outcomes[t].message});
    }
  report.interrupted = report.interrupted || io::interrupt_signal() != 0;
  report.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace wtsim::runner
