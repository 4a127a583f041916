#include "tools/wtsim/run_case_options.hpp"

namespace wtsim::cli {
io::CaseParameters load_run_case(const CaseOptions& options) {
  return options.case_file.empty() ? io::quickstart_case(options.overrides) : options.load();
}
}  // namespace wtsim::cli
