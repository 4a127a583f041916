// Dense output of the adaptive ARKODE integrators (solver.dense_output, solver.dense_output_degree):
// the interpolant never changes the step sequence, its cost in right-hand side evaluations per
// output time is the one SUNDIALS 6.4's arkode_interp.c implies, and its error on a harmonic
// solution stays within the Hermite interpolation bound.
// (Degree 5 is only reachable with a method of order ≥ 6: ERKStep/ARKStep cap it at order − 1.)
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "solver/integrator.hpp"
#include "tests/solver/linear_test_system.hpp"

using namespace wtsim;
using wtsim::test::LinearTestSystem;
using wtsim::test::oscillator;

namespace {

struct DenseRun {
  long steps = 0, rhs_evals = 0;
  double max_error = 0.0;  ///< max |x − x_exact| over the output times, relative to the amplitude
};

// Undamped ω = 2π·100 Hz oscillator, all of it explicit (ERK) or all implicit (IMEX), 100 output
// times per period; steps at most ωh = 0.25 (max_step), the tolerance makes them shorter.
DenseRun run(solver::Method method, solver::DenseOutput type, int degree) {
  const double w = 2 * M_PI * 100, A = 1e-3, T = 0.02, h = 0.25 / w;
  const Eigen::MatrixXd osc = oscillator(w, 0.0), zero = Eigen::MatrixXd::Zero(2, 2);
  LinearTestSystem sys(method == solver::Method::erk ? zero : osc, method == solver::Method::erk ? osc : zero);
  solver::IntegratorOptions o;
  o.method = method;
  o.table = method == solver::Method::erk ? "DORMAND_PRINCE_7_4_5" : "ARK436L2SA";
  o.relative_tolerance = 1e-9;
  o.absolute_tolerance = 1e-15;
  o.max_step = h;
  o.step = h;
  o.dense_output = type;
  o.dense_output_degree = degree;
  Eigen::VectorXd y0(2);
  y0 << A, 0.0;
  auto integ = solver::make_integrator(sys, o, 0.0, std::span<const double>(y0.data(), 2));
  Eigen::VectorXd y(2);
  DenseRun r;
  const int outputs = 200;
  for (int k = 1; k <= outputs; ++k) {
    const double t = T * k / outputs;
    integ->advance_to(t, std::span<double>(y.data(), 2));
    r.max_error = std::max(r.max_error, std::abs(y[0] - A * std::cos(w * t)) / A);
  }
  const auto s = integ->statistics();
  r.steps = s.steps;
  r.rhs_evals = method == solver::Method::erk ? s.explicit_rhs_evals : s.implicit_rhs_evals;
  return r;
}

}  // namespace

TEST_CASE("dense output: same steps for every interpolant, extra right-hand sides only for Hermite degree 4 (and 5)") {
  const DenseRun h5 = run(solver::Method::erk, solver::DenseOutput::hermite, 5);
  const DenseRun h4 = run(solver::Method::erk, solver::DenseOutput::hermite, 4);
  const DenseRun h3 = run(solver::Method::erk, solver::DenseOutput::hermite, 3);
  const DenseRun l5 = run(solver::Method::erk, solver::DenseOutput::lagrange, 5);
  // the interpolant only reads the step history: identical step sequences
  CHECK(h4.steps == h5.steps);
  CHECK(h3.steps == h5.steps);
  CHECK(l5.steps == h5.steps);
  // 200 output times: the quartic Hermite evaluates f at an interior point of the step for each
  // of them (once here; twice per output time on the full model, docs/performance.md — probably
  // the root finding of its event functions, which interpolates the state at the last output
  // time again at the next step);
  // ERKStep caps the degree at the method's order − 1, so degree 5 is degree 4 for
  // Dormand–Prince; degree 3 and Lagrange use only the step ends' y and f (f at the end is the
  // FSAL stage): no evaluations.
  MESSAGE("degree 4 - degree 3: ", h4.rhs_evals - h3.rhs_evals, " evaluations for 200 output times");
  CHECK(h4.rhs_evals - h3.rhs_evals >= 200);
  CHECK(h5.rhs_evals == h4.rhs_evals);
  CHECK(l5.rhs_evals == h3.rhs_evals);
}

TEST_CASE("dense output: interpolation error within the Hermite bound at the output times") {
  // Cubic Hermite on [t_n, t_n + h]: |x − p| ≤ h⁴/384 max|x⁗| = (ωh)⁴/384 A ≤ 1.0e-5 A for
  // ωh ≤ 0.25 (max_step); the step ends carry the integration error (rtol 1e-9 over 2 periods:
  // < 1e-7 A).
  const double w = 2 * M_PI * 100, T = 0.02;
  const double bound3 = std::pow(0.25, 4) / 384.0;
  for (auto method : {solver::Method::erk, solver::Method::imex_ark}) {
    CAPTURE(solver::method_name(method));
    const DenseRun h3 = run(method, solver::DenseOutput::hermite, 3);
    const DenseRun h1 = run(method, solver::DenseOutput::hermite, 1);
    CHECK(h3.max_error < bound3 + 1e-7);
    // not vacuous: linear interpolation misses by up to (ωh)²/8 A inside a step of the mean
    // length T/steps (an output near mid-step where |cos| is near 1 sees at least a quarter)
    const double wh = w * T / double(h1.steps);
    CAPTURE(wh);
    CHECK(h1.max_error > 0.25 * wh * wh / 8.0);
    CHECK(h3.max_error < 0.1 * h1.max_error);
    const DenseRun h5 = run(method, solver::DenseOutput::hermite, 5);
    if (method == solver::Method::erk) {
      // Dormand–Prince (order 5): degree 4, error O((ωh)⁵), below the cubic's bound
      CHECK(h5.max_error < bound3);
    } else {
      CHECK(h5.max_error == h3.max_error);  // ARK436L2SA is of order 4: capped at degree 3
    }
  }
  // Lagrange through the last six step ends: O((ωh)⁶) on equal steps, below the cubic's bound
  CHECK(run(solver::Method::erk, solver::DenseOutput::lagrange, 5).max_error < bound3);
}
