#pragma once
/// Slurm job arrays for any list of independent tasks: sweep members (`wtsim sweep task
/// MANIFEST --index i`) or the passages of a growth generation (arbitrary command lines).
/// Writes sbatch scripts, chunked below the cluster's MaxArraySize, with `%K` throttling,
/// --requeue, and a SIGTERM to the task a while before the time limit (the task is `exec`ed,
/// so the signal reaches wtsim, which stops between records and marks its file
/// "interrupted"), and submits them with sbatch.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace wtsim::runner {

struct SlurmOptions {
  std::string job_name = "wtsim";
  std::string partition;        ///< "" → the cluster's default
  std::string time_limit;       ///< sbatch --time (e.g. "02:00:00"), "" → partition default
  int cpus_per_task = 1;
  std::string memory;           ///< sbatch --mem (e.g. "2G"), "" → default
  int max_concurrent = 0;       ///< %K throttle, 0 = none
  std::size_t max_array_size = 0;  ///< cluster MaxArraySize; 0 → ask scontrol, else 1001
  int signal_seconds = 120;     ///< SIGTERM this long before the time limit
  std::string work_dir;         ///< --chdir (relative case paths resolve here)
  std::string log_dir;          ///< per-task stdout/stderr: <log_dir>/<job>_%A_%a.out
};

struct SlurmArrayScript {
  std::string path;       ///< the sbatch script
  std::size_t first = 0;  ///< task index of array index 0
  std::size_t count = 0;  ///< array indices 0 … count−1
};

/// Scripts for `task_count` tasks whose command is `command_template` (shell text) with every
/// "{index}" replaced by the task index: $SLURM_ARRAY_TASK_ID in the first chunk,
/// $((SLURM_ARRAY_TASK_ID + first)) in later ones. Written as <script_stem>_<chunk>.sbatch.
std::vector<SlurmArrayScript> write_array_scripts(const SlurmOptions& options, std::size_t task_count,
                                                  const std::string& command_template, const std::string& script_stem);

/// For a list of task command lines (argv each; e.g. the passages of a `wtsim grow`
/// generation): writes them to <script_stem>.tasks (one shell-quoted line per task) and array
/// scripts whose task i runs line i + 1, with its stdout and stderr into log_paths[i] where
/// given (as the local process pool does).
std::vector<SlurmArrayScript> write_task_list_scripts(const SlurmOptions& options,
                                                      const std::vector<std::vector<std::string>>& tasks,
                                                      const std::string& script_stem,
                                                      const std::vector<std::string>& log_paths = {});

/// A one-task job (e.g. `wtsim sweep collect`) written as <script_path>.
void write_single_job_script(const SlurmOptions& options, const std::vector<std::string>& argv,
                             const std::string& script_path);

/// sbatch --parsable [extra…] SCRIPT; returns the job id. Throws std::runtime_error with
/// sbatch's message when submission fails.
std::string submit_sbatch(const std::string& script, const std::vector<std::string>& extra_arguments = {});

/// MaxArraySize from `scontrol show config`, or 1001 (Slurm's default) if it cannot be asked.
std::size_t cluster_max_array_size();

/// Runs `command` with /bin/sh; its exit status and stdout + stderr.
std::pair<int, std::string> capture_command(const std::string& command);

/// POSIX shell quoting ('…', with embedded quotes escaped).
std::string shell_quote(const std::string& word);

}  // namespace wtsim::runner
