#pragma once
// The case that `wtsim run` and `wtsim config --show` work on: the CASE argument,
// or without one the first-run case cases/quickstart.toml (compiled in), with --set overrides.
// Other subcommands (modes, receptance, mesh) keep the plain schema defaults without CASE.
#include "tools/wtsim/case_options.hpp"

namespace wtsim::cli {
io::CaseParameters load_run_case(const CaseOptions& options);
}
