#include "tools/wtsim/run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/netcdf_reader.hpp"
#include "model/spectrum/harmonic_amplitude.hpp"

namespace wtsim::cli {
namespace {

/// What the run shows physically, read back from the file: the normal force range of each
/// wheel and, on discrete supports, its sleeper-passing component (at V / sleeper spacing) and
/// the strongest component in the pinned-pinned range of the rail (0.7–1.5 kHz).
void print_physics(std::ostream& os, const io::CaseParameters& c, const runner::RunResult& r) {
  const double rate = c.real("output.rate");
  if (r.records < 64) return;
  std::vector<double> q;
  std::size_t wheels = 1;
  try {
    io::NetcdfReader nc(r.output_path);
    if (!nc.has_variable("normal_contact_force")) return;
    const auto shape = nc.shape("normal_contact_force");
    wheels = shape.size() > 1 ? shape[1] : 1;
    q = nc.read("normal_contact_force");  // (time, wheel)
  } catch (const std::exception&) {
    return;  // an unreadable file was reported by the run itself
  }
  const std::size_t n = q.size() / wheels;
  const double speed = c.real("wheelset.speed");
  const bool discrete = c.text("track.model") == "flexible" && c.text("track.support") == "discrete";
  const double f_sleeper = speed / c.real("track.sleeper_spacing");
  const double duration = double(n - 1) / rate;
  char line[256];
  os << "  physics: normal contact force Q over " << n << " records (" << duration << " s)\n";
  for (std::size_t w = 0; w < wheels; ++w) {
    std::vector<double> x(n);
    for (std::size_t k = 0; k < n; ++k) x[k] = q[k * wheels + w];
    const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
    double mean = 0.0, ms = 0.0;
    for (double v : x) mean += v / double(n);
    for (double v : x) ms += (v - mean) * (v - mean) / double(n);
    const char* name = wheels == 2 ? (w == 0 ? "left " : "right") : "wheel";
    std::snprintf(line, sizeof line, "    %s Q = %.2f ... %.2f kN, mean %.2f kN, dynamic rms %.3f kN\n", name, *lo * 1e-3,
                  *hi * 1e-3, mean * 1e-3, std::sqrt(ms) * 1e-3);
    os << line;
    // a component needs about two periods in the record to be told apart from its neighbours
    if (discrete && duration * f_sleeper >= 2.0 && f_sleeper < 0.5 * rate) {
      const double a = spectrum::harmonic_amplitude(x, rate, f_sleeper);
      std::snprintf(line, sizeof line, "      sleeper passing V/a = %.1f Hz: amplitude %.3f kN\n", f_sleeper, a * 1e-3);
      os << line;
    }
    if (discrete && duration >= 2.0 / 700.0 && 1500.0 < 0.5 * rate) {
      const auto p = spectrum::strongest_component(x, rate, 700.0, 1500.0, std::min(5.0, 0.25 / duration));
      std::snprintf(line, sizeof line,
                    "      pinned-pinned range 0.7-1.5 kHz: strongest component %.0f Hz, amplitude %.3f kN\n",
                    p.frequency, p.amplitude * 1e-3);
      os << line;
    }
  }
  os << "  plot:  /usr/bin/python3 tools/plot/plot_time_history.py " << r.output_path << " --var normal_contact_force\n"
     << "  bands: wtsim spectrum " << r.output_path << " --var normal_contact_force --select wheel=left\n";
}

}  // namespace

void print_run_summary(std::ostream& os, const io::CaseParameters& c, const runner::RunResult& r) {
  char line[256];
  os << "case " << c.text("case.name") << " -> " << r.output_path << " (" << r.status << ")\n";
  std::snprintf(line, sizeof line, "  %zu records, %.6g s simulated in %.3f s wall (%.3g simulated s per wall s)\n",
                r.records, r.simulated_time, r.wall_time, r.wall_time > 0 ? r.simulated_time / r.wall_time : 0.0);
  os << line;
  std::snprintf(line, sizeof line, "  set-up (model build, static start) %.3f s (%.3f s CPU)\n", r.setup_time, r.setup_cpu_time);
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
  print_physics(os, c, r);
}

}  // namespace wtsim::cli
