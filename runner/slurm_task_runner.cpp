#include "runner/slurm_task_runner.hpp"

#include <chrono>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace wtsim::runner {
namespace {

using Clock = std::chrono::steady_clock;

/// The value of `key=` in one `scontrol show job -o` line ("" if absent).
std::string field(const std::string& line, const std::string& key) {
  std::istringstream words(line);
  for (std::string w; words >> w;)
    if (w.rfind(key + "=", 0) == 0) return w.substr(key.size() + 1);
  return {};
}

/// "[days-]HH:MM:SS" → s.
double run_time_seconds(const std::string& text) {
  double days = 0.0;
  std::string hms = text;
  if (const auto dash = text.find('-'); dash != std::string::npos) {
    days = std::atof(text.substr(0, dash).c_str());
    hms = text.substr(dash + 1);
  }
  double total = 0.0;
  std::istringstream parts(hms);
  for (std::string p; std::getline(parts, p, ':');) total = 60.0 * total + std::atof(p.c_str());
  return 86400.0 * days + total;
}

bool finished_state(const std::string& s) {
  return s == "COMPLETED" || s == "FAILED" || s == "CANCELLED" || s == "TIMEOUT" || s == "NODE_FAIL" ||
         s == "OUT_OF_MEMORY" || s == "BOOT_FAIL" || s == "DEADLINE" || s == "PREEMPTED";
}

enum class QueueState { busy, gone, unreachable };

/// gone once none of the jobs is queued or running (also once Slurm has forgotten them).
QueueState queue_state(const std::string& id_list, std::string& message) {
  const auto [rc, out] = capture_command("squeue -h -o %i -j " + id_list);
  if (out.find("Invalid job id") != std::string::npos) return QueueState::gone;
  if (rc != 0) {
    message = out;
    return QueueState::unreachable;
  }
  return out.find_first_not_of(" \n") == std::string::npos ? QueueState::gone : QueueState::busy;
}

/// How long squeue may fail in a row (controller restarting) before the tasks are given up,
/// and how long cancelled tasks get to end (Slurm's KillWait is 30 s by default).
constexpr double unreachable_limit_s = 300.0;
constexpr double cancel_wait_s = 120.0;

}  // namespace

std::vector<std::pair<std::size_t, SlurmTaskRecord>> parse_finished_array_tasks(const std::string& scontrol_output,
                                                                               const std::string& array_job_id) {
  std::vector<std::pair<std::size_t, SlurmTaskRecord>> out;
  std::istringstream lines(scontrol_output);
  for (std::string line; std::getline(lines, line);) {
    if (field(line, "ArrayJobId") != array_job_id) continue;
    const std::string task = field(line, "ArrayTaskId");
    if (task.empty() || task.find_first_not_of("0123456789") != std::string::npos) continue;  // a pending range
    SlurmTaskRecord r;
    r.state = field(line, "JobState");
    if (!finished_state(r.state)) continue;
    const std::string code = field(line, "ExitCode");
    const auto colon = code.find(':');
    r.exit_code = std::atoi(code.substr(0, colon).c_str());
    if (colon != std::string::npos) r.signal = std::atoi(code.substr(colon + 1).c_str());
    r.run_time = run_time_seconds(field(line, "RunTime"));
    out.emplace_back(std::size_t(std::stoul(task)), r);
  }
  return out;
}

std::vector<ProcessOutcome> run_tasks_on_slurm(const SlurmOptions& options, const std::vector<ProcessTask>& tasks,
                                               const std::string& script_stem,
                                               const std::function<bool()>& stop_requested, double poll_seconds) {
  std::vector<ProcessOutcome> outcomes(tasks.size());
  if (tasks.empty()) return outcomes;
  std::vector<std::vector<std::string>> argv;
  std::vector<std::string> logs;
  for (const auto& t : tasks) argv.push_back(t.argv), logs.push_back(t.log_path);
  const auto scripts = write_task_list_scripts(options, argv, script_stem, logs);
  std::vector<std::string> ids;
  try {
    for (const auto& s : scripts) ids.push_back(submit_sbatch(s.path));
  } catch (const std::runtime_error& e) {
    for (const auto& id : ids) (void)capture_command("scancel " + id);  // no half-submitted generation
    for (auto& o : outcomes) o.message = e.what();
    return outcomes;
  }
  std::string id_list;
  for (const auto& id : ids) id_list += (id_list.empty() ? "" : ",") + id;

  std::map<std::size_t, SlurmTaskRecord> records;  // task index → last finished record seen
  const auto snapshot = [&] {
    // polled while the arrays run: Slurm keeps a finished task's record only MinJobAge (300 s)
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const auto [rc, out] = capture_command("scontrol show job -o " + ids[k]);
      if (rc != 0) continue;
      for (const auto& [task, r] : parse_finished_array_tasks(out, ids[k])) records[scripts[k].first + task] = r;
    }
  };
  bool cancelled = false;
  std::string lost;  // why the wait was given up ("" = all tasks ended)
  const auto poll = std::chrono::duration<double>(poll_seconds);
  const auto seconds_since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  Clock::time_point cancel_time, reachable = Clock::now();
  while (true) {
    if (!cancelled && stop_requested && stop_requested()) {
      (void)capture_command("scancel " + id_list);
      cancelled = true;
      cancel_time = Clock::now();
    }
    snapshot();
    std::string message;
    const auto q = queue_state(id_list, message);
    if (q == QueueState::gone) break;
    if (q == QueueState::busy) reachable = Clock::now();
    if (seconds_since(reachable) > unreachable_limit_s) {
      lost = "Slurm unreachable for " + std::to_string(int(unreachable_limit_s)) + " s (squeue: " + message + ")";
      break;
    }
    if (cancelled && seconds_since(cancel_time) > cancel_wait_s) {
      lost = "still queued or running " + std::to_string(int(cancel_wait_s)) + " s after scancel " + id_list;
      break;
    }
    std::this_thread::sleep_for(poll);
  }
  snapshot();
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    ProcessOutcome& o = outcomes[i];
    const auto it = records.find(i);
    if (it == records.end()) {
      o.message = !lost.empty() ? lost
                  : cancelled     ? "not started (stopped)"
                                  : "no final state from Slurm (log " + tasks[i].log_path + ")";
      continue;
    }
    const auto& r = it->second;
    o.started = true;
    o.exit_code = r.exit_code;
    o.signal = r.signal;
    o.wall_time = r.run_time;
    if (r.state != "COMPLETED" && o.exit_code == 0 && o.signal == 0) o.exit_code = -1;  // e.g. cancelled while pending
    if (!o.succeeded()) {
      const std::string tail = log_tail(tasks[i].log_path);
      o.message = "Slurm " + r.state + (tail.empty() ? "" : ": " + tail);
    }
  }
  return outcomes;
}

}  // namespace wtsim::runner
