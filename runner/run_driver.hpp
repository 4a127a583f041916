#pragma once
/// One simulation run: build the model from the case, start from static equilibrium, run the
/// optional run-in (not written), integrate to the end time writing every output record on
/// a fixed grid, and close the NetCDF file with its final run_status. Failures leave a valid,
/// flagged file ("failed: <reason>" / "interrupted").
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "io/case_file.hpp"
#include "io/progress.hpp"
#include "model/system/simulation_model.hpp"
#include "solver/integrator.hpp"

namespace wtsim::runner {

using io::CaseParameters;
using io::ProgressMode;

struct RunOptions {
  std::string output_path;  ///< "" → output.file, or <case.name>.nc
  bool overwrite = false;
  ProgressMode progress = ProgressMode::automatic;
  std::string command_line;  ///< recorded in the history attribute
  /// Called after each output record with the state of that record (not during the run-in);
  /// `wtsim grow` samples the contact patches for the wear accumulation here.
  std::function<void(system::SimulationModel& model, double t, const double* y)> record_observer;
  /// Extra global attributes (name, text), e.g. a sweep member's sweep_sha256 and index.
  std::vector<std::pair<std::string, std::string>> provenance;
};

/// Running statistics of one output value over the written records.
struct ChannelSummary {
  std::string name, units;
  double min = 0, max = 0, mean = 0, rms = 0;
};

struct RunResult {
  std::string output_path;
  std::string status;        ///< completed | interrupted | failed: …
  std::size_t records = 0;
  double simulated_time = 0.0;  ///< s
  double wall_time = 0.0;       ///< s
  double setup_time = 0.0;      ///< s of wall_time before the first step: model build (modal cache), static start
  double setup_cpu_time = 0.0;  ///< s of process CPU time (all threads) in the same set-up: the load-independent figure
  double model_build_cpu_time = 0.0;  ///< s of it in the model build (modal cache reads included); the rest is the static start
  solver::SolverStatistics statistics;
  std::vector<ChannelSummary> channels;  ///< one per output value (labelled: name[label])
  std::map<std::string, long> event_counts;  ///< e.g. "contact loss" → 12 (run-in excluded)
};

/// Runs the case. Returns normally also for interrupted or failed runs (status says which);
/// throws InputError for invalid input and OutputError when the file cannot be written.
RunResult run_case(const CaseParameters& c, const RunOptions& options);

/// Current UTC time as ISO 8601 ("2026-01-31T12:00:00Z"), for history attributes.
std::string utc_now();

/// The path the run will write: options.output_path, else output.file, else <case.name>.nc.
std::string output_path_for(const CaseParameters& c, const RunOptions& options);

}  // namespace wtsim::runner
