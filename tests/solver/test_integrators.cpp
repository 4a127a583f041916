// Integrators on problems with exact solutions: accuracy, convergence order measured from two
// step sizes against the method's theoretical order, IMEX stability with a stiff implicit mode,
// error reporting (NaN names the state component) and option validation.
#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "solver/integrator.hpp"
#include "tests/solver/linear_test_system.hpp"

namespace test_integrators {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;
using wtsim::test::LinearTestSystem;
using wtsim::test::oscillator;

namespace {
Eigen::VectorXd integrate(system::FirstOrderSystem& sys, const solver::IntegratorOptions& o, const Eigen::VectorXd& y0,
                          double T) {
  auto integ = solver::make_integrator(sys, o, 0.0, std::span<const double>(y0.data(), y0.size()));
  Eigen::VectorXd y(y0.size());
  integ->advance_to(T, std::span<double>(y.data(), y.size()));
  return y;
}

// Order from the errors at steps T/n and T/(2n), measured in the weighted norm
// |W (y − y_exact)| (weights make displacement and velocity/ω comparable: the error of a
// single coordinate can vanish by accident where the phase error is at an extremum).
double observed_order(system::FirstOrderSystem& sys, solver::IntegratorOptions o, const Eigen::VectorXd& y0, double T,
                      int n, const Eigen::VectorXd& exact, const Eigen::VectorXd& weights) {
  o.fixed_step = true;
  o.step = T / n;
  const double e1 = (weights.asDiagonal() * (integrate(sys, o, y0, T) - exact)).norm();
  o.step = T / (2 * n);
  const double e2 = (weights.asDiagonal() * (integrate(sys, o, y0, T) - exact)).norm();
  return std::log2(e1 / e2);
}
}  // namespace

TEST_CASE("adaptive integrators reproduce a damped oscillator within their tolerance") {
  // ω = 2π·50 Hz, ζ = 0.05, over 10 periods. All of J implicit (imex-ark), or J + 0 (others).
  const double w = 2 * M_PI * 50, T = 0.2;
  LinearTestSystem sys(oscillator(w, 0.05), Eigen::MatrixXd::Zero(2, 2));
  Eigen::VectorXd y0(2);
  y0 << 1e-3, 0.0;
  const Eigen::VectorXd ex = sys.exact(T, y0);
  for (auto [method, table] : {std::pair{solver::Method::imex_ark, "ARK436L2SA"},
                               std::pair{solver::Method::erk, "DORMAND_PRINCE_7_4_5"},
                               std::pair{solver::Method::erk, "TSITOURAS_7_4_5"},
                               std::pair{solver::Method::erk, "BOGACKI_SHAMPINE_8_4_5"},
                               std::pair{solver::Method::cvode_bdf, ""}, std::pair{solver::Method::cvode_adams, ""}}) {
    CAPTURE(solver::method_name(method));
    CAPTURE(std::string(table));
    solver::IntegratorOptions o;
    o.method = method;
    o.table = table;
    o.relative_tolerance = 1e-8;
    o.absolute_tolerance = 1e-14;
    const Eigen::VectorXd y = integrate(sys, o, y0, T);
    // Global error ≈ (number of steps) × local tolerance; 1e-3 of the amplitude is a safe
    // bound for rtol 1e-8 over ~10 periods (a wrong sign or frequency gives O(1) errors).
    CHECK(std::abs(y[0] - ex[0]) < 1e-3 * 1e-3);
  }
}

TEST_CASE("fixed-step convergence orders match theory") {
  const double w = 2 * M_PI * 10, T = 0.25;
  Eigen::VectorXd y0(2);
  y0 << 1.0, 0.0;
  SUBCASE("explicit tables") {
    LinearTestSystem sys(Eigen::MatrixXd::Zero(2, 2), oscillator(w, 0.02));
    const Eigen::VectorXd ex = sys.exact(T, y0);
    for (auto [table, order] : {std::pair{"HEUN_EULER_2_1_2", 2}, std::pair{"BOGACKI_SHAMPINE_4_2_3", 3},
                                std::pair{"ZONNEVELD_5_3_4", 4}, std::pair{"DORMAND_PRINCE_7_4_5", 5},
                                std::pair{"TSITOURAS_7_4_5", 5}, std::pair{"BOGACKI_SHAMPINE_8_4_5", 5}}) {
      CAPTURE(std::string(table));
      solver::IntegratorOptions o;
      o.method = solver::Method::erk;
      o.table = table;
      // step sizes in the asymptotic range (ωh ≈ 0.05–0.1): the observed order is within
      // ±0.25 of the theoretical one; a table of another order misses by ≥ 0.75.
      CHECK(observed_order(sys, o, y0, T, 200, ex, Eigen::Vector2d(1.0, 1.0 / w)) ==
            doctest::Approx(order).epsilon(0.25 / order));
    }
  }
  SUBCASE("IMEX pairs: soft mode explicit, stiff mode implicit at ω_s h ≫ 1") {
    // y = [x_f, v_f, x_s, v_s]; soft ẍ_f = −ω_f² x_f (explicit); stiff ẍ_s + 2ζ_s ω_s ẋ_s +
    // ω_s² x_s = ω_f² x_f (implicit part, driven by the soft mode through the explicit part).
    // Exact: x_f = cos ω_f t; x_s = Re[X e^{iω_f t}] with X = ω_f²/(ω_s² − ω_f² + 2iζ_s ω_s ω_f)
    // (the homogeneous part has decayed by e^{−ζ_s ω_s T} ≈ e^{−5e4}). Written in closed form
    // because an eigen-decomposition loses ~1e-7 of the soft mode to the stiff mode's norm.
    const double ws = 2 * M_PI * 5e4, zs = 0.5;
    Eigen::MatrixXd Ji = Eigen::MatrixXd::Zero(4, 4), Je = Eigen::MatrixXd::Zero(4, 4);
    Ji(0, 1) = 1;
    Ji(2, 3) = 1;
    Ji(3, 2) = -ws * ws;
    Ji(3, 3) = -2 * zs * ws;
    Je(1, 0) = -w * w;
    Je(3, 0) = w * w;
    LinearTestSystem sys(Ji, Je);
    Eigen::VectorXd z0 = Eigen::VectorXd::Zero(4);
    z0[0] = 1.0;
    const std::complex<double> X = w * w / std::complex<double>(ws * ws - w * w, 2 * zs * ws * w);
    const double xs_exact = (X * std::exp(std::complex<double>(0, w * T))).real();
    Eigen::VectorXd ex = Eigen::VectorXd::Zero(4);
    ex[0] = std::cos(w * T);
    ex[1] = -w * std::sin(w * T);
    ex[2] = xs_exact;
    for (auto [table, order] : {std::pair{"ARK324L2SA", 3}, std::pair{"ARK436L2SA", 4}, std::pair{"ARK548L2SA", 5}}) {
      CAPTURE(std::string(table));
      solver::IntegratorOptions o;
      o.method = solver::Method::imex_ark;
      o.table = table;
      // n = 100 → 200 steps: ω_s h ≈ 790–390 (an explicit method would be unstable by far),
      // ω_f h ≈ 0.016–0.008 (asymptotic range for the soft mode's classical order).
      // On a linear autonomous problem only the linear order conditions apply, so a pair may
      // converge faster than its nominal order (ARK436L2SA shows 5); never slower.
      CHECK(observed_order(sys, o, z0, T, 100, ex, Eigen::Vector4d(1.0, 1.0 / w, 0.0, 0.0)) > order - 0.3);
      // The stiff, driven coordinate converges with the stage order of the ESDIRK (2), the
      // known order reduction for stiff components; it must not be unstable or O(1) wrong.
      CHECK(observed_order(sys, o, z0, T, 100, ex, Eigen::Vector4d(0.0, 0.0, 1.0, 0.0)) > 1.8);
      o.fixed_step = true;
      o.step = T / 200;
      CHECK(std::abs(integrate(sys, o, z0, T)[2] - xs_exact) < 0.02 * std::abs(xs_exact));
    }
  }
}

TEST_CASE("NaN in the right-hand side stops the run and names the state component") {
  LinearTestSystem sys(Eigen::MatrixXd::Zero(2, 2), oscillator(10.0, 0.0));
  sys.nan_after = 0.05;
  sys.nan_index = 1;
  Eigen::VectorXd y0(2);
  y0 << 1.0, 0.0;
  for (auto method : {solver::Method::imex_ark, solver::Method::erk, solver::Method::cvode_bdf}) {
    solver::IntegratorOptions o;
    o.method = method;
    o.table = method == solver::Method::erk ? "ZONNEVELD_5_3_4" : "ARK436L2SA";
    try {
      integrate(sys, o, y0, 0.1);
      FAIL("expected an IntegrationError");
    } catch (const solver::IntegrationError& e) {
      CHECK(std::string(e.what()).find("test.y1") != std::string::npos);
    }
  }
}

TEST_CASE("invalid integrator options are rejected with a clear message") {
  LinearTestSystem sys(oscillator(10.0, 0.1), Eigen::MatrixXd::Zero(2, 2));
  Eigen::VectorXd y0 = Eigen::VectorXd::Ones(2);
  solver::IntegratorOptions o;
  o.table = "NOPE";
  CHECK_THROWS_WITH_AS(integrate(sys, o, y0, 0.1), doctest::Contains("unknown IMEX table 'NOPE'"), std::invalid_argument);
  o.method = solver::Method::cvode_bdf;
  o.fixed_step = true;
  CHECK_THROWS_WITH_AS(integrate(sys, o, y0, 0.1), doctest::Contains("fixed steps are not available"),
                       std::invalid_argument);
  CHECK_THROWS_AS(solver::parse_method("rk4"), std::invalid_argument);
}

}  // namespace test_integrators
