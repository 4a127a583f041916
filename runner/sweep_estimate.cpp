#include "runner/sweep_estimate.hpp"

#include <algorithm>
#include <chrono>

#include "io/model_factory.hpp"
#include "runner/member_output.hpp"

namespace wtsim::runner {

SweepEstimate estimate_sweep(const SweepDefinition& sweep, const std::vector<SweepMember>& members, bool calibrate) {
  using Clock = std::chrono::steady_clock;
  SweepEstimate e;
  if (members.empty()) return e;
  const auto t0 = Clock::now();
  const auto c = resolve_member_case(sweep, members.front());
  auto model = io::build_model(c);
  std::size_t values = 0;
  for (const auto& ch : model->output_channels()) values += ch.count();
  for (const auto& m : members) e.bytes += m.records * double(values + 1) * 8.0;
  if (calibrate) {
    // a short stretch: 2 % of the run, at least 20 output intervals, at most the whole run
    const double end = c.real("solver.end_time");
    const double stretch = std::min(end, std::max(0.02 * end, 20.0 / c.real("output.rate")));
    auto y = model->static_equilibrium(0.0);
    auto integrator = solver::make_integrator(*model, io::integrator_options(c), 0.0, y);
    const auto t1 = Clock::now();
    e.setup_time = std::chrono::duration<double>(t1 - t0).count();
    const double interval = 1.0 / c.real("output.rate");
    for (double t = interval; t <= stretch + 0.5 * interval; t += interval) integrator->advance_to(t, y);
    e.wall_per_simulated = std::chrono::duration<double>(Clock::now() - t1).count() / stretch;
  }
  for (const auto& m : members) {
    const auto state = inspect_member_output(m.output_path, m.case_sha256);
    if (state.complete) {
      ++e.complete;
      continue;
    }
    e.cpu_time += e.setup_time + e.wall_per_simulated * m.simulated_time;
  }
  e.calibration_time = std::chrono::duration<double>(Clock::now() - t0).count();
  return e;
}

}  // namespace wtsim::runner
