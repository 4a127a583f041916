#include "tools/wtsim/slurm_options.hpp"

namespace wtsim::cli {

void add_slurm_options(CLI::App* sub, runner::SlurmOptions& o) {
  sub->add_option("--partition", o.partition, "Slurm partition");
  sub->add_option("--time", o.time_limit, "Time limit per task (sbatch --time, e.g. 01:00:00)");
  sub->add_option("--cpus-per-task", o.cpus_per_task, "CPUs per task")->check(CLI::Range(1, 4096));
  sub->add_option("--mem", o.memory, "Memory per task (sbatch --mem, e.g. 2G)");
  sub->add_option("--max-concurrent", o.max_concurrent, "At most K tasks at once (%K), 0 = no limit")
      ->check(CLI::Range(0, 1000000));
  sub->add_option("--max-array-size", o.max_array_size,
                  "Cluster MaxArraySize (default: from scontrol show config, else 1001)")
      ->check(CLI::Range(2, 100000000));
  sub->add_option("--signal-seconds", o.signal_seconds,
                  "SIGTERM this many seconds before the time limit (the task stops, marked interrupted)")
      ->check(CLI::Range(1, 86400))
      ->capture_default_str();
}

std::vector<std::string> slurm_option_words(const runner::SlurmOptions& o) {
  std::vector<std::string> w;
  const auto add = [&](const char* flag, const std::string& value) {
    if (!value.empty()) w.insert(w.end(), {flag, value});
  };
  add("--partition", o.partition);
  add("--time", o.time_limit);
  add("--cpus-per-task", std::to_string(o.cpus_per_task));
  add("--mem", o.memory);
  if (o.max_concurrent > 0) add("--max-concurrent", std::to_string(o.max_concurrent));
  if (o.max_array_size > 0) add("--max-array-size", std::to_string(o.max_array_size));
  add("--signal-seconds", std::to_string(o.signal_seconds));
  return w;
}

}  // namespace wtsim::cli
