#pragma once
/// `wtsim sweep run`: the members of a manifest on the local process pool, each as a child
/// `wtsim sweep task MANIFEST --index i` (exactly what a Slurm array task runs). Resumable:
/// complete members are skipped; failed, interrupted or missing ones are (re)run.
#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "runner/sweep_manifest.hpp"

namespace wtsim::runner {

struct MemberFailure {
  std::size_t index;
  std::string description;  ///< swept values
  std::string message;      ///< exit status and the last lines of the member's log
};

struct LocalSweepReport {
  std::size_t members = 0, skipped = 0, completed = 0;
  std::vector<MemberFailure> failures;  ///< failed or not started (stopped by a signal)
  bool interrupted = false;             ///< SIGINT/SIGTERM stopped the pool
  double wall_time = 0.0;               ///< s
};

/// Runs the incomplete members `jobs` at a time; progress lines (done/failed/ETA) go to `log`.
LocalSweepReport run_sweep_locally(const SweepManifest& manifest, const std::string& manifest_path, int jobs,
                                   std::ostream& log);

}  // namespace wtsim::runner
