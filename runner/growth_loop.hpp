#pragma once
/// `wtsim grow`: the corrugation-growth loop (docs/growth.md). Each generation writes the current
/// roughness as a file, runs the generation's passages as child processes (`wtsim grow-passage`,
/// through the process pool), reads their wear grids, updates r(X, s) (model/wear/
/// roughness_update.hpp) and appends the generation to the output file, synced. Everything a
/// generation needs is in the file, so `--resume` continues bitwise identically.
#include <functional>
#include <string>
#include <vector>

#include "io/case_file.hpp"
#include "io/growth_output.hpp"
#include "io/progress.hpp"
#include "runner/process_pool.hpp"

namespace wtsim::runner {

struct GrowthOptions {
  std::string output_path;   ///< growth NetCDF file
  std::string resume_path;   ///< "" → new run; else continue this file (copied to output_path if different)
  int generations = 0;       ///< total generations to reach; 0 → growth.generations
  int jobs = 0;              ///< concurrent passages; 0 → available cores
  bool overwrite = false;
  io::ProgressMode progress = io::ProgressMode::automatic;
  std::string command_line;
  /// Runs one generation's passages (tasks, scripts/logs under `stem`, `stop` polls the
  /// interrupt) and returns one outcome each; empty → the local process pool, `jobs` at a time.
  /// `wtsim grow --passages-on-slurm` passes runner::run_tasks_on_slurm (Slurm job arrays).
  std::function<std::vector<ProcessOutcome>(const std::vector<ProcessTask>& tasks, const std::string& stem,
                                            const std::function<bool()>& stop)>
      launch_passages;
};

struct GrowthResult {
  std::string status;        ///< completed | interrupted | failed: …
  std::string stop_reason;   ///< why the loop ended (generations, axles, tonnage, roughness limit)
  std::size_t generations = 0;  ///< complete generations in the file (generation 0 = the initial roughness)
  double cumulative_axles = 0.0;
  double wall_time = 0.0;       ///< s
};

/// The per-generation variables of the growth file (both rails; docs/growth.md "Output").
std::vector<io::GrowthVariable> growth_file_variables();

/// Throws InputError for invalid input (bad growth keys, resume from another case).
GrowthResult run_growth(const io::CaseParameters& c, const GrowthOptions& options);

}  // namespace wtsim::runner
