#pragma once
/// One passage of a growth generation (docs/growth.md): a normal coupled run of a resolved
/// passage case (its roughness is the current grown profile, given as a measured-roughness
/// file) that accumulates the wear of every FASTSIM cell of the recorded rail on the (X, s)
/// grid at every output record (the passage case's output rate is V / growth.dx, so one
/// record per grid step of rolling), and writes the grid and the passage summary to a file.
/// Inputs and outputs are files, so the same task can run as a child process or a Slurm task.
#include <string>

#include "io/case_file.hpp"
#include "runner/run_driver.hpp"

namespace wtsim::runner {

struct PassageSummary {
  std::string status;                ///< of the run (completed | interrupted | failed: …)
  double worn_volume_grid = 0.0;     ///< Σ depth ΔX Δs on the grid, m³
  double worn_volume_sampled = 0.0;  ///< Σ over records of the law's volume rate × Δt, m³
  double worn_volume_outside = 0.0;  ///< deposited outside the grid, m³
  double worn_volume_grid_opposite = 0.0;  ///< Σ depth ΔX Δs on the opposite rail's grid, m³
  double normal_force_mean = 0.0;    ///< recorded wheel, N
  double normal_force_rms = 0.0;     ///< dynamic part (about the mean), N
  double contact_losses = 0.0;       ///< contact-loss events of the recorded wheel
  double wall_time = 0.0;            ///< s
};

/// Runs the passage, writes the wear grids to `wear_path` (NetCDF: wear_depth(x, s) of
/// growth.rail, wear_depth_opposite(x, s) of the other rail, and the summary) and the run's own output to `run_path`. Throws InputError for invalid input.
PassageSummary run_growth_passage(const io::CaseParameters& c, const std::string& wear_path, const std::string& run_path,
                                  io::ProgressMode progress);

/// Reads a wear file written by run_growth_passage: the depth grids (row-major x, s) of
/// growth.rail and of the opposite rail, and the summary.
PassageSummary read_passage_wear(const std::string& wear_path, std::vector<double>& depth,
                                 std::vector<double>& depth_opposite);

}  // namespace wtsim::runner
