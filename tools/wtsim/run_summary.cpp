#include "tools/wtsim/run_summary.hpp"

#include <cstdio>

namespace wtsim::cli {

void print_run_summary(std::ostream& os, const io::CaseParameters& c, const runner::RunResult& r) {
  char line[256];
  os << "case " << c.text("case.name") << " -> " << r.output_path << " (" << r.status << ")\n";
  std::snprintf(line, sizeof line, "  %zu records, %.6g s simulated in %.3f s wall (%.3g simulated s per wall s)\n",
                r.records, r.simulated_time, r.wall_time, r.wall_time > 0 ? r.simulated_time / r.wall_time : 0.0);
  os << line;
  std::snprintf(line, sizeof line, "  set-up (model build, static start) %.3f s\n", r.setup_time);
  os << line;
  std::snprintf(line, sizeof line, "  %-34s %-6s %13s %13s %13s %13s\n", "channel", "units", "min", "mean", "max",
                "rms");
  os << line;
  for (const auto& ch : r.channels) {
    std::snprintf(line, sizeof line, "  %-34s %-6s %13.6g %13.6g %13.6g %13.6g\n", ch.name.c_str(), ch.units.c_str(),
                  ch.min, ch.mean, ch.max, ch.rms);
    os << line;
  }
  for (const auto& [name, n] : r.event_counts) os << "  events: " << name << " x " << n << "\n";
  os << "  solver: " << c.text("solver.method") << ", " << r.statistics.summary() << "\n";
}

}  // namespace wtsim::cli
