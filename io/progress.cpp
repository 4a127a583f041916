#include "io/progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <stdexcept>

namespace wtsim::io {

ProgressMode parse_progress_mode(const std::string& s) {
  if (s == "auto") return ProgressMode::automatic;
  if (s == "bar") return ProgressMode::bar;
  if (s == "log") return ProgressMode::log;
  if (s == "none") return ProgressMode::none;
  throw std::invalid_argument("--progress must be auto, bar, log or none (got '" + s + "')");
}

ProgressReporter::ProgressReporter(ProgressMode mode, double start_time, double end_time)
    : mode_(mode), t0_(start_time), t1_(end_time) {
  if (mode_ == ProgressMode::automatic) mode_ = isatty(fileno(stderr)) ? ProgressMode::bar : ProgressMode::log;
  start_ = last_ = std::chrono::steady_clock::now();
}

void ProgressReporter::update(double t, double step, long steps) {
  if (mode_ == ProgressMode::none) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (since < (mode_ == ProgressMode::bar ? 0.2 : 10.0)) return;
  last_ = now;
  print(t, step, steps, false);
}

void ProgressReporter::finish(double t, long steps) {
  if (mode_ == ProgressMode::none) return;
  print(t, 0.0, steps, true);
}

void ProgressReporter::print(double t, double step, long steps, bool final_line) {
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double frac = t1_ > t0_ ? std::min(1.0, std::max(0.0, (t - t0_) / (t1_ - t0_))) : 1.0;
  const double eta = frac > 0 ? wall * (1 - frac) / frac : 0.0;
  const double rate = wall > 0 ? (t - t0_) / wall : 0.0;  // simulated seconds per wall second
  if (mode_ == ProgressMode::bar) {
    const int width = 30, filled = int(frac * width);
    std::fprintf(stderr, "\r[%.*s%*s] %5.1f%%  t = %.4g s  wall %.1f s  ETA %.1f s  %.3g sim-s/s  h = %.2e s  steps %ld ",
                 filled, "##############################", width - filled, "", 100 * frac, t, wall, eta, rate, step,
                 steps);
    if (final_line) std::fputc('\n', stderr);
  } else {
    std::fprintf(stderr, "progress: %5.1f%% t = %.6g s wall = %.1f s ETA = %.1f s rate = %.3g sim-s/s steps = %ld\n",
                 100 * frac, t, wall, eta, rate, steps);
  }
  // A closed pipe (`wtsim run 2>&1 | head`; SIGPIPE is ignored in main): stop reporting, never
  // stop the run.
  if (std::fflush(stderr) != 0 || std::ferror(stderr)) {
    std::clearerr(stderr);
    mode_ = ProgressMode::none;
  }
}

}  // namespace wtsim::io
