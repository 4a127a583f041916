#pragma once
/// Run-time and disk-size estimate of a sweep for `wtsim sweep plan`: one member (the first)
/// is built and integrated over a short stretch to measure its setup time and wall time per
/// simulated second; the other members scale with their simulated time. Members already
/// complete in the output directory contribute their measured wall time instead.
#include <string>
#include <vector>

#include "runner/sweep_file.hpp"

namespace wtsim::runner {

struct SweepEstimate {
  double setup_time = 0.0;          ///< s per member: model build + static equilibrium
  double wall_per_simulated = 0.0;  ///< s of wall time per s of simulated time (calibration member)
  double calibration_time = 0.0;    ///< s spent estimating
  double cpu_time = 0.0;            ///< s, all incomplete members on one core
  double bytes = 0.0;               ///< all member files, before compression
  std::size_t complete = 0;         ///< members already complete (not counted in cpu_time)
};

/// `calibrate` false: no integration, only the disk size (from the first member's channels).
SweepEstimate estimate_sweep(const SweepDefinition& sweep, const std::vector<SweepMember>& members, bool calibrate);

}  // namespace wtsim::runner
