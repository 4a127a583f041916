#pragma once
/// A local pool of child processes: runs independent tasks (sweep members, the passages of a
/// growth generation) at most `jobs` at a time. Each task is a command line executed with
/// execv (normally this wtsim executable with a task subcommand), its stdout+stderr sent to
/// its own log file, so a task that crashes cannot take the pool down and results do not
/// depend on how many run at once. Both `wtsim sweep run` and `wtsim grow` use this one pool;
/// on a cluster the same task command lines become Slurm array tasks.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace wtsim::runner {

struct ProcessTask {
  std::string label;              ///< shown in progress and failure lists (e.g. "member 12")
  std::vector<std::string> argv;  ///< argv[0] = path of the executable
  std::string log_path;           ///< stdout and stderr of the task ("" → /dev/null)
};

struct ProcessOutcome {
  bool started = false;     ///< false: fork/exec failed (see message)
  int exit_code = -1;       ///< exit status when the child exited normally
  int signal = 0;           ///< terminating signal, 0 if none
  double wall_time = 0.0;   ///< s
  std::string message;      ///< last lines of the log (or why it could not start)
  bool succeeded() const { return started && signal == 0 && exit_code == 0; }
};

/// Called in the parent after each task ends (index into the task list), in completion order.
using TaskFinished = std::function<void(std::size_t index, const ProcessOutcome&)>;

/// Runs all tasks, `jobs` ≥ 1 at a time, in list order of starting. Returns one outcome per
/// task. If `stop_requested` returns true (polled every 50 ms; e.g. SIGINT seen), no new task is
/// started, running children receive SIGTERM and are waited for; tasks never started keep
/// started == false with message "not started (stopped)".
std::vector<ProcessOutcome> run_process_pool(const std::vector<ProcessTask>& tasks, int jobs,
                                             const TaskFinished& on_finished = {},
                                             const std::function<bool()>& stop_requested = {});

/// The last `max_lines` non-empty lines of a task's log file (the failure message shown).
std::string log_tail(const std::string& path, std::size_t max_lines = 5);

/// Absolute path of the running executable (/proc/self/exe), for tasks that rerun wtsim.
std::string self_executable_path();

/// Number of online processors (≥ 1): the default for --jobs.
int available_cores();

}  // namespace wtsim::runner
