#pragma once
/// Checks of a valid case that would not give a meaningful run: every key is in range, but the
/// combination simulates nothing or would not fit on the disk. Errors name the key at fault
/// (InputError, exit 2). The per-domain checks live with their data: the cyclic window against
/// the track decay in io/rail_section_factory.cpp, roughness magnitudes in io/roughness_file.cpp.
#include <string>

#include "io/case_file.hpp"
#include "model/system/simulation_model.hpp"

namespace wtsim::io {

/// The default output file <case.name>.nc in the working directory; throws (naming case.name) if
/// the name is not a plain file name, so that the default output never lands elsewhere. The one
/// check of case.name: check_case_plausibility and the run's output path both call it.
std::string default_output_file(const CaseParameters& c);

/// Throws if case.name is not a plain file name (default_output_file), if the run
/// would record no interval (solver.end_time · output.rate < 1), if the run-in
/// would take longer than the longest admissible run (tiny speeds), or if the shortest roughness
/// wavelength excites frequencies above half the output rate.
void check_case_plausibility(const CaseParameters& c);

struct OutputSizeEstimate {
  long long records = 0;
  double bytes = 0.0;  ///< uncompressed: records × (values per record + time) × 8 B
};
OutputSizeEstimate estimate_output_size(const CaseParameters& c, const system::SimulationModel& model);
/// Throws if the uncompressed output exceeds the free space of the file system that will hold
/// `output_path` (an upper bound: deflate only makes it smaller).
void check_output_space(const CaseParameters& c, const OutputSizeEstimate& size, const std::string& output_path);

}  // namespace wtsim::io
