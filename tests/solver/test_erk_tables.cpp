// The user Butcher tables of solver/erk_tables.hpp (Tsitouras 5(4), Bogacki–Shampine 5(4)):
// every order condition of the solution weights up to order 5 and of the embedded weights up to
// order 4 holds to round-off, the embedding is not of order 5 (else the error estimate would
// vanish), FSAL structure; and the step controllers of solver.step_controller all integrate a
// damped oscillator within tolerance.
#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <vector>

#include "solver/erk_tables.hpp"
#include "solver/integrator.hpp"
#include "tests/solver/linear_test_system.hpp"

namespace test_erk_tables {

using namespace wtsim;
using Vec = std::vector<double>;

namespace {

/// A vector of per-stage values together with the same sums of absolute values (the scale of
/// its round-off: a sum of n products carries at most γ_n Σ|terms|, Higham's bound).
struct Stage {
  Vec v, abs;
};

struct Tableau {
  const solver::ButcherTableau& t;
  [[nodiscard]] int s() const { return t.stages; }
  [[nodiscard]] Stage c() const {
    Stage r{t.c, t.c};
    for (double& x : r.abs) x = std::abs(x);
    return r;
  }
  [[nodiscard]] Stage ones() const { return {Vec(std::size_t(s()), 1.0), Vec(std::size_t(s()), 1.0)}; }
  /// A·x
  [[nodiscard]] Stage A(const Stage& x) const {
    Stage r{Vec(std::size_t(s()), 0.0), Vec(std::size_t(s()), 0.0)};
    for (int i = 0; i < s(); ++i)
      for (int j = 0; j < s(); ++j) {
        const double a = t.a[std::size_t(i * s() + j)];
        r.v[std::size_t(i)] += a * x.v[std::size_t(j)];
        r.abs[std::size_t(i)] += std::abs(a) * x.abs[std::size_t(j)];
      }
    return r;
  }
};

Stage times(const Stage& x, const Stage& y) {
  Stage r = x;
  for (std::size_t i = 0; i < x.v.size(); ++i) {
    r.v[i] = x.v[i] * y.v[i];
    r.abs[i] = x.abs[i] * y.abs[i];
  }
  return r;
}

/// One rooted tree: its elementary weight Φ (per stage) and density γ; the condition is
/// Σ w_i Φ_i = 1/γ.
struct Tree {
  const char* name;
  int order;
  double density;
  std::function<Stage(const Tableau&)> phi;
};

std::vector<Tree> trees() {
  using T = const Tableau&;
  return {
      {"1", 1, 1, [](T t) { return t.ones(); }},
      {"c", 2, 2, [](T t) { return t.c(); }},
      {"c2", 3, 3, [](T t) { return times(t.c(), t.c()); }},
      {"Ac", 3, 6, [](T t) { return t.A(t.c()); }},
      {"c3", 4, 4, [](T t) { return times(t.c(), times(t.c(), t.c())); }},
      {"c Ac", 4, 8, [](T t) { return times(t.c(), t.A(t.c())); }},
      {"A c2", 4, 12, [](T t) { return t.A(times(t.c(), t.c())); }},
      {"AAc", 4, 24, [](T t) { return t.A(t.A(t.c())); }},
      {"c4", 5, 5, [](T t) { return times(times(t.c(), t.c()), times(t.c(), t.c())); }},
      {"c2 Ac", 5, 10, [](T t) { return times(times(t.c(), t.c()), t.A(t.c())); }},
      {"c A c2", 5, 15, [](T t) { return times(t.c(), t.A(times(t.c(), t.c()))); }},
      {"c AAc", 5, 30, [](T t) { return times(t.c(), t.A(t.A(t.c()))); }},
      {"Ac Ac", 5, 20, [](T t) { return times(t.A(t.c()), t.A(t.c())); }},
      {"A c3", 5, 20, [](T t) { return t.A(times(t.c(), times(t.c(), t.c()))); }},
      {"A(c Ac)", 5, 40, [](T t) { return t.A(times(t.c(), t.A(t.c()))); }},
      {"AA c2", 5, 60, [](T t) { return t.A(t.A(times(t.c(), t.c()))); }},
      {"AAAc", 5, 120, [](T t) { return t.A(t.A(t.A(t.c()))); }},
  };
}

struct Residual {
  double value, bound;  ///< Σ w Φ − 1/γ and its round-off bound
};

/// The residual of one tree's condition for weights w, with the bound γ_n Σ|w||Φ| + ulp(1/γ);
/// n = 6 s covers the nested sums and products of an order-5 weight (and the 16-digit
/// rounding of the published decimals, each a relative ε/2).
Residual residual(const Tableau& t, const Vec& w, const Tree& tree) {
  const Stage phi = tree.phi(t);
  double sum = 0.0, scale = 0.0;
  for (int i = 0; i < t.s(); ++i) {
    sum += w[std::size_t(i)] * phi.v[std::size_t(i)];
    scale += std::abs(w[std::size_t(i)]) * phi.abs[std::size_t(i)];
  }
  const double eps = std::numeric_limits<double>::epsilon();
  const double n = 6.0 * t.s();
  return {sum - 1.0 / tree.density, n * eps / (1 - n * eps) * scale + eps / tree.density};
}

/// R(z) = 1 + z bᵀ (I − zA)⁻¹ 1, the stability function (A strictly lower triangular: forward
/// substitution).
std::complex<double> stability_function(const solver::ButcherTableau& t, std::complex<double> z) {
  const auto s = std::size_t(t.stages);
  std::vector<std::complex<double>> k(s);
  std::complex<double> sum = 0.0;
  for (std::size_t i = 0; i < s; ++i) {
    k[i] = 1.0;
    for (std::size_t j = 0; j < i; ++j) k[i] += z * t.a[i * s + j] * k[j];
    sum += t.b[i] * k[i];
  }
  return 1.0 + z * sum;
}

/// First |z| on the ray z = x·direction (step 1e-4) where |R(z)| exceeds 1 + 1e-12.
double axis_limit(const solver::ButcherTableau& t, std::complex<double> direction) {
  double x = 1e-4;
  while (std::abs(stability_function(t, x * direction)) <= 1.0 + 1e-12) x += 1e-4;
  return x;
}

}  // namespace

TEST_CASE("user ERK tables: stability on the imaginary and the negative real axis") {
  // Where each stability region leaves the axes (docs/performance.md quotes these; Dormand–Prince's
  // are 0.997 i and −3.307, bench/erk_stability.py). An undamped mode ω is integrated without
  // growth while ω h stays below the imaginary limit; a wrong coefficient moves the limits.
  const solver::ButcherTableau& tsit = *solver::find_user_erk_table("TSITOURAS_7_4_5");
  const solver::ButcherTableau& bs = *solver::find_user_erk_table("BOGACKI_SHAMPINE_8_4_5");
  const double tsit_imag = axis_limit(tsit, {0, 1}), tsit_real = axis_limit(tsit, {-1, 0});
  const double bs_imag = axis_limit(bs, {0, 1}), bs_real = axis_limit(bs, {-1, 0});
  MESSAGE("TSITOURAS_7_4_5: imaginary axis to ", tsit_imag, ", real axis to -", tsit_real);
  MESSAGE("BOGACKI_SHAMPINE_8_4_5: imaginary axis to ", bs_imag, ", real axis to -", bs_real);
  CHECK(tsit_imag == doctest::Approx(0.478).epsilon(2e-3));
  CHECK(tsit_real == doctest::Approx(3.507).epsilon(1e-3));
  CHECK(bs_imag == doctest::Approx(1.664).epsilon(1e-3));
  CHECK(bs_real == doctest::Approx(3.988).epsilon(1e-3));
}

TEST_CASE("user ERK tables: order conditions to round-off (order 5, embedded order 4), FSAL") {
  REQUIRE(solver::user_erk_tables().size() == 2);
  for (const solver::ButcherTableau& tab : solver::user_erk_tables()) {
    CAPTURE(tab.name);
    const Tableau t{tab};
    const auto s = std::size_t(tab.stages);
    REQUIRE(tab.a.size() == s * s);
    REQUIRE(tab.b.size() == s);
    REQUIRE(tab.d.size() == s);
    REQUIRE(tab.c.size() == s);
    CHECK(tab.order == 5);
    CHECK(tab.embedded_order == 4);
    double max_row_sum_error = 0.0;
    for (std::size_t i = 0; i < s; ++i) {
      double sum = 0.0, scale = 0.0;
      for (std::size_t j = 0; j < s; ++j) {
        if (j >= i) CHECK(tab.a[i * s + j] == 0.0);  // explicit
        sum += tab.a[i * s + j];
        scale += std::abs(tab.a[i * s + j]);
      }
      // c_i = Σ_j a_ij (the trees above are written with c)
      CHECK(std::abs(sum - tab.c[i]) <= 2.0 * double(s) * std::numeric_limits<double>::epsilon() * (scale + 1));
      max_row_sum_error = std::max(max_row_sum_error, std::abs(sum - tab.c[i]));
    }
    MESSAGE(tab.name, ": largest |sum_j a_ij - c_i| = ", max_row_sum_error);
    // FSAL (b is a's last row by construction): the last stage sits at the step's end, so its f
    // is the next step's first stage
    CHECK(tab.c[s - 1] == 1.0);
    CHECK(tab.b[s - 1] == 0.0);
    double worst_embedded_order5 = 0.0;
    for (const Tree& tree : trees()) {
      CAPTURE(tree.name);
      const Residual rb = residual(t, tab.b, tree);
      CHECK(std::abs(rb.value) <= rb.bound);
      const Residual rd = residual(t, tab.d, tree);
      if (tree.order <= 4)
        CHECK(std::abs(rd.value) <= rd.bound);
      else
        worst_embedded_order5 = std::max(worst_embedded_order5, std::abs(rd.value) / rd.bound);
    }
    // a genuine order-4 embedding: some order-5 condition misses by far more than round-off
    CHECK(worst_embedded_order5 > 1e6);
  }
}

TEST_CASE("user ERK tables and every step controller integrate a damped oscillator within tolerance") {
  // ω = 2π·50 Hz, ζ = 0.05, 10 periods, rtol 1e-8: as the test of the built-in tables
  // (global error ≈ steps × local tolerance, bound 1e-6 of the amplitude).
  const double w = 2 * M_PI * 50, T = 0.2;
  test::LinearTestSystem sys(Eigen::MatrixXd::Zero(2, 2), test::oscillator(w, 0.05));
  Eigen::VectorXd y0(2);
  y0 << 1e-3, 0.0;
  const Eigen::VectorXd ex = sys.exact(T, y0);
  for (const char* table : {"DORMAND_PRINCE_7_4_5", "TSITOURAS_7_4_5", "BOGACKI_SHAMPINE_8_4_5"})
    for (const char* controller : {"pid", "pi", "i", "explicit-gustafsson", "implicit-gustafsson", "imex-gustafsson"}) {
      CAPTURE(std::string(table));
      CAPTURE(std::string(controller));
      solver::IntegratorOptions o;
      o.method = solver::Method::erk;
      o.table = table;
      o.relative_tolerance = 1e-8;
      o.absolute_tolerance = 1e-14;
      o.step_control.controller = solver::parse_step_controller(controller);
      CHECK(solver::step_controller_name(o.step_control.controller) == controller);
      auto integ = solver::make_integrator(sys, o, 0.0, std::span<const double>(y0.data(), 2));
      Eigen::VectorXd y(2);
      integ->advance_to(T, std::span<double>(y.data(), 2));
      CHECK(std::abs(y[0] - ex[0]) < 1e-3 * 1e-3);
      const auto st = integ->statistics();
      // FSAL: s − 1 evaluations per attempted step (+ the first one)
      const long per_step = std::string(table) == "BOGACKI_SHAMPINE_8_4_5" ? 7 : 6;
      CHECK(st.explicit_rhs_evals <= per_step * (st.steps + st.error_test_failures) + 2);
    }
}

TEST_CASE("step controller options out of ARKODE's range are rejected, not replaced by its defaults") {
  test::LinearTestSystem sys(Eigen::MatrixXd::Zero(2, 2), test::oscillator(10.0, 0.1));
  Eigen::VectorXd y0 = Eigen::VectorXd::Ones(2);
  const auto make = [&](const solver::StepControl& sc) {
    solver::IntegratorOptions o;
    o.method = solver::Method::erk;
    o.table = "TSITOURAS_7_4_5";
    o.step_control = sc;
    return solver::make_integrator(sys, o, 0.0, std::span<const double>(y0.data(), 2));
  };
  solver::StepControl sc;
  sc.safety_factor = 1.0;
  CHECK_THROWS_WITH_AS(make(sc), doctest::Contains("safety factor"), std::invalid_argument);
  sc = {};
  sc.error_bias = 0.5;
  CHECK_THROWS_WITH_AS(make(sc), doctest::Contains("error bias"), std::invalid_argument);
  sc = {};
  sc.max_growth = 1.0;
  CHECK_THROWS_WITH_AS(make(sc), doctest::Contains("step growth"), std::invalid_argument);
  sc = {};
  sc.hold_upper = 0.9;
  CHECK_THROWS_WITH_AS(make(sc), doctest::Contains("hold band"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(solver::parse_step_controller("pd"), doctest::Contains("expected pid, pi, i"),
                       std::invalid_argument);
  solver::IntegratorOptions o;
  o.method = solver::Method::erk;
  o.table = "TSITOURAS";
  CHECK_THROWS_WITH_AS(solver::make_integrator(sys, o, 0.0, std::span<const double>(y0.data(), 2)),
                       doctest::Contains("TSITOURAS_7_4_5, BOGACKI_SHAMPINE_8_4_5"), std::invalid_argument);
}

}  // namespace test_erk_tables
