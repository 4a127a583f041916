#pragma once
/// The Slurm counterpart of the local process pool: runs a list of ProcessTasks (the same
/// command lines the pool would execv, e.g. the passages of a `wtsim grow` generation) as
/// Slurm job arrays (runner/slurm_array.hpp: chunks, %K throttle, --requeue, signal before the
/// time limit), waits until none is queued or running and returns one outcome per task, like
/// run_process_pool: exit code and signal from Slurm's job records, the message from the end
/// of the task's log.
#include <functional>
#include <string>
#include <vector>

#include "runner/process_pool.hpp"
#include "runner/slurm_array.hpp"

namespace wtsim::runner {

/// Writes the scripts as <script_stem>_<chunk>.sbatch (task list <script_stem>.tasks), submits
/// them and polls every `poll_seconds`. If `stop_requested` returns true the arrays are
/// cancelled (scancel) and waited for (at most 2 min). A submission that fails leaves every task
/// not started with sbatch's message; if squeue fails for 5 min in a row (controller gone) the
/// unfinished tasks are given up with that message.
std::vector<ProcessOutcome> run_tasks_on_slurm(const SlurmOptions& options, const std::vector<ProcessTask>& tasks,
                                               const std::string& script_stem,
                                               const std::function<bool()>& stop_requested = {},
                                               double poll_seconds = 1.0);

/// The final state of one array task as `scontrol show job -o` reports it.
struct SlurmTaskRecord {
  std::string state;      ///< JobState, e.g. COMPLETED, FAILED, CANCELLED, TIMEOUT
  int exit_code = -1;     ///< first half of ExitCode=a:b
  int signal = 0;         ///< second half
  double run_time = 0.0;  ///< s, RunTime
};

/// Parses `scontrol show job -o` output: array task id → record, for the lines of finished
/// array tasks of array job `array_job_id` (pending ranges such as ArrayTaskId=3-5%2 skipped).
std::vector<std::pair<std::size_t, SlurmTaskRecord>> parse_finished_array_tasks(const std::string& scontrol_output,
                                                                               const std::string& array_job_id);

}  // namespace wtsim::runner
