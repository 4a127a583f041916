#pragma once
/// One sweep member, as run by a local pool child or a Slurm array task
/// (`wtsim sweep task MANIFEST --index i`): the member's case is resolved again from the base
/// and its overrides, checked against the manifest's case hash, and run with the sweep's
/// provenance in the output. A member whose output is already complete is not rerun (a
/// requeued array task costs nothing).
#include <cstddef>
#include <optional>
#include <string>

#include "io/progress.hpp"
#include "runner/run_driver.hpp"
#include "runner/sweep_manifest.hpp"

namespace wtsim::runner {

struct SweepTaskResult {
  io::CaseParameters case_parameters;
  std::optional<RunResult> run;  ///< empty: the member was already complete
};

/// Throws io::InputError for an index out of range or a case that no longer matches the
/// manifest (exit 2), io::OutputError when the member's output cannot be written.
SweepTaskResult run_sweep_task(const std::string& manifest_path, std::size_t index, io::ProgressMode progress);

}  // namespace wtsim::runner
