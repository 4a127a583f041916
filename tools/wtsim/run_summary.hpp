#pragma once
#include <ostream>

#include "io/case_file.hpp"
#include "runner/run_driver.hpp"

namespace wtsim::cli {
/// Short end-of-run report: output file, status, timing, channel statistics, solver statistics.
void print_run_summary(std::ostream& os, const io::CaseParameters& c, const runner::RunResult& r);
}
