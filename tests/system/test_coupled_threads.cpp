// The coupled model on two threads (left rail + left contact | right rail + right contact, the
// block solves, the vector operations) gives bitwise the same run as on one thread.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "io/case_file.hpp"
#include "io/model_factory.hpp"
#include "model/system/coupled_model.hpp"
#include "solver/integrator.hpp"

namespace test_coupled_threads {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {

// Rigid wheelset on Timoshenko rails on discrete pads (the time-varying explicit support), EKP
// + FASTSIM, independent random roughness on the two rails so the two halves differ.
std::vector<double> run_on(int threads, std::vector<double>* forces, bool implicit_contact = false,
                           std::vector<std::string> solver_settings = {}) {
  const std::string text = R"([wheelset]
model = "rigid"
[track]
model = "flexible"
support = "discrete"
window_length = 24.0
rail.section = "timoshenko"
rail.f_max = 2500.0
[contact]
normal = "ekp"
[excitation]
type = "random"
rails = "independent"
[solver]
step_control = "fixed"
fixed_step = 1e-5
)";
  solver_settings.push_back("solver.threads=" + std::to_string(threads));
  solver_settings.push_back(std::string("solver.implicit_contact=") + (implicit_contact ? "true" : "false"));
  auto c = io::parse_case_text(text, "threads-test", solver_settings);
  auto model = io::build_model(c);
  auto* m = dynamic_cast<system::CoupledModel*>(model.get());
  REQUIRE(m != nullptr);
  REQUIRE(m->fork_join()->threads() == threads);
  auto y = m->static_equilibrium(0.0);
  auto integ = solver::make_integrator(*m, io::integrator_options(c), 0.0, y);
  for (int k = 1; k <= 20; ++k) {  // 2 ms
    integ->advance_to(k * 1e-4, y);
    for (int w = 0; w < 2; ++w) {
      const auto& s = m->contact_state(w, k * 1e-4, y.data());
      forces->push_back(s.normal_force);
      forces->push_back(s.lateral_force);
    }
  }
  return y;
}

/// Largest normal-force difference of `run` from `baseline` (both as run_on records them) and the
/// baseline's fluctuation (largest distance from its first record, per wheel).
struct NormalForceDifference {
  double fluctuation = 0, worst = 0;
};
NormalForceDifference normal_force_difference(const std::vector<double>& run, const std::vector<double>& baseline) {
  REQUIRE(run.size() == baseline.size());
  NormalForceDifference d;
  for (std::size_t k = 0; k < baseline.size(); k += 2) {
    d.fluctuation = std::max(d.fluctuation, std::abs(baseline[k] - baseline[k % 4]));
    d.worst = std::max(d.worst, std::abs(run[k] - baseline[k]));
  }
  return d;
}

}  // namespace

TEST_CASE("coupled model: one and two threads give bitwise the same run") {
  std::vector<double> f1, f2;
  const auto y1 = run_on(1, &f1);
  const auto y2 = run_on(2, &f2);
  CHECK(y1 == y2);
  CHECK(f1 == f2);
  // the run is not trivial: the roughness drives both wheels, differently
  double left = 0, right = 0, differ = 0;
  for (std::size_t k = 4; k < f1.size(); k += 4) {
    left = std::max(left, std::abs(f1[k] - f1[0]));
    right = std::max(right, std::abs(f1[k + 2] - f1[2]));
    differ = std::max(differ, std::abs(f1[k] - f1[k + 2]));
  }
  MESSAGE("normal force fluctuation left " << left << " N, right " << right << " N, max left-right " << differ << " N");
  CHECK(left > 100.0);
  CHECK(right > 100.0);
  CHECK(differ > 100.0);
}

/// Runs the case on one and on two threads with (implicit_contact, settings), checks them
/// bitwise equal, and checks the forces against the explicit-contact IMEX run (run_on's default):
/// the same right-hand side, so the two differ only by their truncation errors.
static void check_threads_and_baseline(const char* what, bool implicit_contact, const std::vector<std::string>& settings) {
  std::vector<double> f1, f2, fb;
  const auto y1 = run_on(1, &f1, implicit_contact, settings);
  const auto y2 = run_on(2, &f2, implicit_contact, settings);
  CHECK(y1 == y2);
  CHECK(f1 == f2);
  run_on(1, &fb, false);
  const auto d = normal_force_difference(f1, fb);
  MESSAGE("normal force: " << std::string(what) << " vs IMEX with explicit contact: max difference " << d.worst
          << " N, fluctuation " << d.fluctuation << " N");
  CHECK(d.fluctuation > 100.0);
  CHECK(d.worst <= 3e-3 * d.fluctuation);
}

// Other splitting: the truncation errors of the two runs at 10 µs are ≤ 4e-4 of the dynamic rms
// for the normal force (docs/performance.md), far below 3e-3 of the fluctuation; a wrong
// low-rank update (e.g. a lost column) gives 1e-2.
TEST_CASE("coupled model with implicit contact: one and two threads bitwise equal, and the run of the explicit contact") {
  check_threads_and_baseline("implicit contact", true, {});
}

// The paper cases' integrator. The error norm of the step controller sums over the whole state:
// the two halves' partial sums must combine in the same order on one and on two threads, or the
// step sequences drift apart. Against IMEX: max errors ≤ 1.4e-3 of the dynamic rms for ERK rtol
// 1e-3 at atol 1e-7 (less at the cases' 1e-8), ≤ 4e-4 for IMEX 10 µs (docs/performance.md), so
// below 3e-3 of the fluctuation (measured: 2.6e-5).
TEST_CASE("coupled model with adaptive explicit Dormand-Prince (the paper cases' integrator): one and two threads bitwise equal") {
  check_threads_and_baseline("ERK", false,
                             {"solver.method=\"erk\"", "solver.erk_table=\"DORMAND_PRINCE_7_4_5\"",
                              "solver.step_control=\"adaptive\"", "solver.relative_tolerance=1e-3",
                              "solver.absolute_tolerance=1e-8"});
}

}  // namespace test_coupled_threads
