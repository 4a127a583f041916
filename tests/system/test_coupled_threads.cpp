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

TEST_CASE("coupled model with implicit contact: one and two threads bitwise equal, and the run of the explicit contact") {
  std::vector<double> f1, f2, fe;
  const auto y1 = run_on(1, &f1, true);
  const auto y2 = run_on(2, &f2, true);
  CHECK(y1 == y2);
  CHECK(f1 == f2);
  // Same right-hand side, other splitting: the forces differ by the truncation errors of the two
  // runs at 10 µs (≤ 4e-4 of the dynamic rms for the normal force, docs/performance.md), far
  // below 3e-3 of the fluctuation; a wrong low-rank update (e.g. a lost column) gives 1e-2.
  run_on(1, &fe, false);
  REQUIRE(fe.size() == f1.size());
  double fluctuation = 0, worst = 0;
  for (std::size_t k = 0; k < fe.size(); k += 2) {
    fluctuation = std::max(fluctuation, std::abs(fe[k] - fe[k % 4]));
    worst = std::max(worst, std::abs(f1[k] - fe[k]));
  }
  MESSAGE("normal force: implicit vs explicit contact max difference " << worst << " N, fluctuation " << fluctuation << " N");
  CHECK(fluctuation > 100.0);
  CHECK(worst <= 3e-3 * fluctuation);
}

TEST_CASE("coupled model with adaptive explicit Dormand-Prince (the paper cases' integrator): one and two threads bitwise equal") {
  // The error norm of the step controller sums over the whole state: the two halves' partial
  // sums must combine in the same order on one and on two threads, or the step sequences drift.
  const std::vector<std::string> erk = {"solver.method=\"erk\"", "solver.erk_table=\"DORMAND_PRINCE_7_4_5\"",
                                        "solver.step_control=\"adaptive\"", "solver.relative_tolerance=1e-3",
                                        "solver.absolute_tolerance=1e-7"};
  std::vector<double> f1, f2, fi;
  const auto y1 = run_on(1, &f1, false, erk);
  const auto y2 = run_on(2, &f2, false, erk);
  CHECK(y1 == y2);
  CHECK(f1 == f2);
  // and it is the same physics as the IMEX run: the two differ by their truncation errors (max
  // ≤ 1.4e-3 of the dynamic rms for ERK rtol 1e-3, ≤ 4e-4 for IMEX 10 µs, docs/performance.md),
  // below 3e-3 of the fluctuation; a wrong right-hand side assembly in the ERK path gives 1e-2 or more
  run_on(1, &fi, false);
  REQUIRE(fi.size() == f1.size());
  double fluctuation = 0, worst = 0;
  for (std::size_t k = 0; k < fi.size(); k += 2) {
    fluctuation = std::max(fluctuation, std::abs(fi[k] - fi[k % 4]));
    worst = std::max(worst, std::abs(f1[k] - fi[k]));
  }
  MESSAGE("normal force: ERK vs IMEX max difference " << worst << " N, fluctuation " << fluctuation << " N");
  CHECK(fluctuation > 100.0);
  CHECK(worst <= 3e-3 * fluctuation);
}
