#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "contact_test_gaps.hpp"
#include "model/contact/contact_solver.hpp"
#include "model/contact/fastsim.hpp"
#include "model/contact/hertz_patch.hpp"
#include "model/contact/kalker_coefficients.hpp"
#include "model/contact/strip_study.hpp"

namespace test_fastsim {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim::contact;
constexpr double pi = std::numbers::pi;
constexpr double E = 2.1e11, nu = 0.28, G = E / (2 * (1 + nu)), mu = 0.3;

namespace {
HertzSolution hertz_60kN() { return HertzContact(0.5 / 0.46, 0.5 / 0.3, E, nu).from_load(60e3); }

ContactSolverSettings settings(int strips, int cells) {
  ContactSolverSettings s;
  s.youngs_modulus = E;
  s.poisson_ratio = nu;
  s.strips = strips;
  s.cells_per_strip = cells;
  return s;
}

// Continuous FASTSIM (three flexibilities, elliptic traction bound) for pure longitudinal
// creepage on a Hertz ellipse, strip by strip in closed form: on a strip of half-length α with
// bound μ P sqrt(t(2α − t))/α (t = x_l − x, P = p0 α/a), the adhesion traction k t (k = ξ/L1)
// meets the bound at t* = 2α μ²P² / (k²α² + μ²P²); beyond it the strip slips at the bound. The
// strip force is −k t*²/2 − (μP/α) ∫_{t*}^{2α} sqrt(t(2α − t)) dt (a circular segment). The
// lateral integral uses a fine midpoint rule (error ≪ 1e-5). Independent of the discrete march.
double continuous_fastsim_fx(const HertzSolution& hz, double xi) {
  const double a = hz.semi_axis_x, b = hz.semi_axis_y;
  const auto flex = fastsim_flexibilities(a, b, G, nu);
  const double k = std::abs(xi) / flex.l1;
  const int m = 20000;
  double fx = 0.0;
  for (int i = 0; i < m; ++i) {
    const double y = -b + (i + 0.5) * 2 * b / m;
    const double alpha = a * std::sqrt(1 - (y / b) * (y / b));
    const double P = mu * hz.max_pressure * alpha / a;
    const double ts = 2 * alpha * P * P / (k * k * alpha * alpha + P * P);
    const double us = ts - alpha;
    const double segment = alpha * alpha * pi / 4 - 0.5 * (us * std::sqrt(alpha * alpha - us * us) + alpha * alpha * std::asin(us / alpha));
    fx += (k * ts * ts / 2 + P / alpha * segment) * (2 * b / m);
  }
  return xi > 0 ? -fx : fx;
}
}  // namespace

TEST_CASE("FASTSIM at small creepage reproduces Kalker's linear theory") {
  const auto hz = hertz_60kN();
  const double a = hz.semi_axis_x, b = hz.semi_axis_y, c = std::sqrt(a * b);
  const auto K = kalker_coefficients(a / b, nu);
  // In full adhesion the cell-centred march is exact along x for the linear traction of ξ and η;
  // the only error is the midpoint rule over the strips for ∫(1 − y²/b²)dy (relative ≈ 1/(2n²):
  // 0.14 % at 19 strips). The spin traction is quadratic in x, so its cell-midpoint sum adds a
  // relative error ∝ 1/cells² (≈ 0.5/cells²).
  double prev_err = 1.0;
  for (const int n : {10, 19, 40}) {
    WheelRailContactSolver solver(settings(n, 20));
    const double tol = 0.7 / (n * n);
    auto f = solver.evaluate_hertz(hz, WheelSide::left, {1e-6, 0, 0}, mu);
    CHECK(f.patches[0].adhesion_fraction == doctest::Approx(1.0));
    CHECK(f.fx == doctest::Approx(-G * c * c * K.c11 * 1e-6).epsilon(tol));
    CHECK(std::abs(f.fy) < 1e-9 * std::abs(f.fx));
    const double err = std::abs(f.fx / (-G * c * c * K.c11 * 1e-6) - 1);
    CHECK(err < prev_err / 3.0);  // second order in the strip count
    prev_err = err;
    f = solver.evaluate_hertz(hz, WheelSide::left, {0, -2e-6, 0}, mu);
    CHECK(f.fy == doctest::Approx(G * c * c * K.c22 * 2e-6).epsilon(tol));
    f = solver.evaluate_hertz(hz, WheelSide::left, {0, 0, 1e-4}, mu);
    CHECK(f.fy == doctest::Approx(-G * c * c * c * K.c23 * 1e-4).epsilon(tol + 0.6 / (20 * 20)));
  }
  // The single weighted flexibility equals L1 for pure ξ: the same linear force.
  ContactSolverSettings s1 = settings(19, 20);
  s1.flexibility = FlexibilityModel::single_weighted;
  WheelRailContactSolver single(s1);
  CHECK(single.evaluate_hertz(hz, WheelSide::left, {1e-6, 0, 0}, mu).fx ==
        doctest::Approx(-G * c * c * K.c11 * 1e-6).epsilon(0.7 / (19 * 19)));
}

TEST_CASE("FASTSIM at large creepage saturates at mu N, opposite to the creepage") {
  const auto hz = hertz_60kN();
  WheelRailContactSolver solver(settings(19, 20));
  for (const Creepages cr : {Creepages{1.0, 0, 0}, Creepages{0.3, -0.4, 0}, Creepages{0, 0.5, 2.0}}) {
    const auto& f = solver.evaluate_hertz(hz, WheelSide::left, cr, mu);
    // Full slip: every cell at μ p, and Σ p ΔA = N exactly on the discrete patch.
    CHECK(std::hypot(f.fx, f.fy) == doctest::Approx(mu * 60e3).epsilon(cr.spin == 0 ? 1e-9 : 0.02));
    CHECK(f.patches[0].adhesion_fraction == 0.0);
    if (cr.spin == 0.0) {
      // With three flexibilities the elastic trial traction, and so the saturated traction, points
      // along −(ξ/L1, η/L2) ∝ −(C11 ξ, C22 η): a known FASTSIM property, not along −(ξ, η).
      const auto flex = fastsim_flexibilities(hz.semi_axis_x, hz.semi_axis_y, G, nu);
      const double dx = cr.longitudinal / flex.l1, dy = cr.lateral / flex.l2, norm = std::hypot(dx, dy);
      CHECK(f.fx == doctest::Approx(-mu * 60e3 * dx / norm).epsilon(1e-9));
      CHECK(f.fy == doctest::Approx(-mu * 60e3 * dy / norm).epsilon(1e-9));
    }
  }
  // With the single weighted flexibility the saturated force is exactly opposite the creepage.
  ContactSolverSettings s1 = settings(19, 20);
  s1.flexibility = FlexibilityModel::single_weighted;
  WheelRailContactSolver single(s1);
  const auto& fs = single.evaluate_hertz(hz, WheelSide::left, {0.3, -0.4, 0}, mu);
  CHECK(fs.fx == doctest::Approx(-mu * 60e3 * 0.6).epsilon(1e-9));
  CHECK(fs.fy == doctest::Approx(mu * 60e3 * 0.8).epsilon(1e-9));
  // In deep slip the frictional work ≈ Tγ (elastic part of the slip ≪ rigid slip).
  const auto& f = solver.evaluate_hertz(hz, WheelSide::left, {10.0, 0, 0}, mu);
  CHECK(f.frictional_work == doctest::Approx(f.wear_number).epsilon(1e-3));
  CHECK(f.wear_number == doctest::Approx(mu * 60e3 * 10.0).epsilon(1e-9));
}

TEST_CASE("FASTSIM: odd symmetry in the creepages") {
  const auto owned = wtsim::contact::test::two_arc_rail_gap(8.5);
  WheelRailContactSolver solver(settings(19, 20));
  const Creepages cr{0.0015, -0.0008, 0.3};
  const auto plus = solver.evaluate_ekp_for_load(owned.view(), 60e3, 0.0, WheelSide::left, cr, mu);
  const auto minus = solver.evaluate_ekp_for_load(owned.view(), 60e3, 0.0, WheelSide::left,
                                                  {-cr.longitudinal, -cr.lateral, -cr.spin}, mu);
  CHECK(minus.fx == doctest::Approx(-plus.fx).epsilon(1e-12));
  CHECK(minus.fy == doctest::Approx(-plus.fy).epsilon(1e-12));
  CHECK(minus.mz == doctest::Approx(-plus.mz).epsilon(1e-12));
  CHECK(minus.patches[0].adhesion_fraction == plus.patches[0].adhesion_fraction);
  CHECK(minus.wear_number == doctest::Approx(plus.wear_number).epsilon(1e-12));
  // Pure ξ on a patch symmetric in x gives no lateral force.
  const auto& px = solver.evaluate_ekp_for_load(owned.view(), 60e3, 0.0, WheelSide::left, {0.002, 0, 0}, mu);
  CHECK(std::abs(px.fy) < 1e-9 * std::abs(px.fx));
}

TEST_CASE("FASTSIM converges with cells to the continuous strip solution at partial slip") {
  const auto hz = hertz_60kN();
  for (const double xi : {0.001, 0.003}) {
    CAPTURE(xi);
    const double ref = continuous_fastsim_fx(hz, xi);
    double prev = 1.0;
    for (const int n : {10, 20, 40, 80}) {
      WheelRailContactSolver solver(settings(n, n));
      const auto& f = solver.evaluate_hertz(hz, WheelSide::left, {xi, 0, 0}, mu);
      const double err = std::abs(f.fx / ref - 1);
      CAPTURE(n);
      CHECK(f.patches[0].adhesion_fraction > 0.05);
      CHECK(f.patches[0].adhesion_fraction < 0.95);
      // Adhesion at the leading edge, slip at the trailing edge of the central strip.
      CHECK(f.slip[f.cell_index(0, n / 2, 0)] == 0);
      CHECK(f.slip[f.cell_index(0, n / 2, n - 1)] == 1);
      CHECK(f.work_density[f.cell_index(0, n / 2, n - 1)] > 0.0);
      CHECK(f.work_density[f.cell_index(0, n / 2, 0)] == 0.0);
      // First order at least (the adhesion/slip transition falls inside a cell); 1 % at 20 × 20.
      CHECK(err < prev / 1.6);
      if (n == 20) CHECK(err < 0.01);
      prev = err;
    }
  }
}

TEST_CASE("FASTSIM: EKP patch of a circular gap matches the Hertz patch") {
  // For B = A the EKP patch is the Hertz circle (ε = 0.5 exact), so both give the same forces
  // within the EKP discretisation error (0.4 %, see the EKP tests).
  const double A = 0.5 / 0.46;
  const auto owned = wtsim::contact::test::quadratic_gap(A, A);
  WheelRailContactSolver solver(settings(19, 20));
  const Creepages cr{0.001, 0.0005, 0.1};
  const auto ekp = solver.evaluate_ekp_for_load(owned.view(), 60e3, 0.0, WheelSide::left, cr, mu);
  const auto hz = HertzContact(A, A, E, nu).from_load(60e3);
  const auto hertz = solver.evaluate_hertz(hz, WheelSide::left, cr, mu);
  CHECK(ekp.fx == doctest::Approx(hertz.fx).epsilon(0.01));
  CHECK(ekp.fy == doctest::Approx(hertz.fy).epsilon(0.01));
  CHECK(ekp.patches[0].adhesion_fraction == doctest::Approx(hertz.patches[0].adhesion_fraction).epsilon(0.05));
}

TEST_CASE("FASTSIM: bad inputs throw with clear messages") {
  const auto hz = hertz_60kN();
  WheelRailContactSolver solver(settings(19, 20));
  CHECK_THROWS_WITH_AS(solver.evaluate_hertz(hz, WheelSide::left, {0.001, 0, 0}, 0.0),
                       doctest::Contains("friction coefficient must be finite and > 0"), std::invalid_argument);
  CHECK_THROWS_AS(solver.evaluate_hertz(hz, WheelSide::left, {0.001, 0, 0}, -0.1), std::invalid_argument);
  CHECK_THROWS_WITH_AS(solver.evaluate_hertz(hz, WheelSide::left, {NAN, 0, 0}, mu),
                       doctest::Contains("creepages must be finite"), std::invalid_argument);
  CHECK_THROWS_AS(Fastsim(FastsimSettings{E, 0.6}), std::invalid_argument);
  // No contact: zero everything, no NaN.
  const auto& none = solver.evaluate_hertz(HertzSolution{}, WheelSide::left, {0.001, 0, 0}, mu);
  CHECK(none.n_patches == 0);
  CHECK(none.fx == 0.0);
}

TEST_CASE("Strip study: wear number per unit area plateaus from about 15 strips (paper Fig. 7)") {
  // 60 kN on the quadratic wheel/crown gap (R460 × R300), 0.1 % creepage, cells = strips.
  const auto owned = wtsim::contact::test::quadratic_gap(0.5 / 0.46, 0.5 / 0.3, 0.02);
  StripStudySettings s;
  s.youngs_modulus = E;
  s.poisson_ratio = nu;
  s.normal_force = 60e3;
  for (int n = 5; n <= 53; n += 4) s.strip_counts.push_back(n);
  const auto r = strip_study(owned.view(), s);
  REQUIRE(r.strips.size() == s.strip_counts.size());
  const double last = r.wear_number_per_area.back();
  // At 0.1 % creepage the patch is mostly in adhesion, so W_n ≈ G (C11 ξ² + C22 η²) c²/A up to
  // the discretisation errors of the patch area and equivalent ellipse, O(n^{-3/2}): ≈ 0.3 % at
  // 15 strips. Relative change beyond 15 strips must stay below 1 %.
  for (std::size_t i = 0; i < r.strips.size(); ++i) {
    CHECK(r.wear_number_per_area[i] > 0.0);
    if (r.strips[i] >= 15) CHECK(std::abs(r.wear_number_per_area[i] / last - 1) < 0.01);
  }
  // Without spin the traction direction is fixed and partial slip only lowers its magnitude, so
  // W_n stays below the linear-theory value for the (≈ Hertz) equivalent ellipse.
  const auto hz = hertz_60kN();
  const double c2 = hz.semi_axis_x * hz.semi_axis_y;
  const auto K = kalker_coefficients(hz.semi_axis_x / hz.semi_axis_y, nu);
  const double linear = G * c2 * (K.c11 + K.c22) * 1e-6 / (pi * c2);
  CHECK(last < linear);
  // Same plateau on the non-Hertzian two-radius rail gap (measured spread 0.2 % from 15 strips).
  const auto rail = strip_study(wtsim::contact::test::two_arc_rail_gap(8.5).view(), s);
  for (std::size_t i = 0; i < rail.strips.size(); ++i)
    if (rail.strips[i] >= 15) CHECK(std::abs(rail.wear_number_per_area[i] / rail.wear_number_per_area.back() - 1) < 0.01);
}

}  // namespace test_fastsim
