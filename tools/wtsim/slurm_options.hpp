#pragma once
// The Slurm job options shared by `wtsim sweep slurm` and `wtsim grow --slurm`
// (runner::SlurmOptions): partition, time limit, CPUs and memory per task, %K throttle,
// MaxArraySize, signal before the time limit.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "runner/slurm_array.hpp"

namespace wtsim::cli {

void add_slurm_options(CLI::App* sub, runner::SlurmOptions& o);

/// The options set in `o` as command-line words (to pass them on to a driver job).
std::vector<std::string> slurm_option_words(const runner::SlurmOptions& o);

}  // namespace wtsim::cli
