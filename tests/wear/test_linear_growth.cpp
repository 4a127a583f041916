// Linear growth model chain (model/wear/linear_growth.hpp) against closed forms: a wheel mass on
// a Hertz-like contact spring over a rigid rail, and a uniform wear-rate derivative over the patch
// (contact filter 2a·sin(ka)/(ka)). The time-domain cross-check is the ctest
// linear_growth_crosscheck (bench/run_linear_growth.py --check).
#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "model/wear/linear_growth.hpp"

namespace test_linear_growth {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {
constexpr double pi = std::numbers::pi;

/// Uniform fields over |x| < a on one lateral column: rate r0, ∂/∂δ = g, ∂/∂ξ = ∂/∂η = 0.
wear::PatchWearSensitivity uniform_patch(double a, double rate, double d_approach) {
  wear::PatchWearSensitivity p;
  p.dx = 1e-5;
  p.ns = 1;
  const int n = int(std::lround(2.0 * a / p.dx));
  for (int i = 0; i < n; ++i) {
    p.x.push_back(-a + (i + 0.5) * p.dx);
    p.rate.push_back(rate);
    p.d_approach.push_back(d_approach);
    p.d_longitudinal.push_back(0.0);
    p.d_lateral.push_back(0.0);
  }
  return p;
}
}  // namespace

TEST_CASE("linear growth model: wheel mass on a contact spring over a rigid rail, uniform patch") {
  const double k_n = 1.5e9, mass = 600.0, V = 80.0, a = 5e-3, g = 2e-4;  // N/m, kg, m/s, m, (m/m)/m
  wear::LinearContact c;
  c.stiffness = -k_n * Eigen::Vector3d::UnitZ() * Eigen::Vector3d::UnitZ().transpose();  // K = −(∂F/∂δ) nᵀ
  c.speed = V;
  const auto patch = uniform_patch(a, 1e-6, g);
  const auto weights = wear::lateral_weights(patch);
  REQUIRE(weights.size() == 1);
  CHECK(weights[0] == doctest::Approx(1.0));
  for (double lambda : {0.02, 0.05, 0.1, 0.3}) {
    const double k = 2 * pi / lambda, w = k * V;
    Eigen::Matrix3cd Gw = Eigen::Matrix3cd::Zero();
    Gw(2, 2) = -1.0 / (mass * w * w);  // free mass: u = −F/(m ω²)
    const auto p = wear::linear_growth_point(c, patch, weights, Gw, Eigen::Matrix3cd::Zero(), lambda);
    // ΔN = r / (1/k_N + α_w): the classical roughness → force transfer
    const std::complex<double> dN = 1.0 / (1.0 / k_n + Gw(2, 2));
    CHECK(std::abs(p.normal_force - dN) < 1e-9 * std::abs(dN));
    CHECK(std::abs(p.approach - dN / k_n) < 1e-9 * std::abs(dN / k_n));
    CHECK(std::abs(p.lateral_creepage) < 1e-15);
    // wear: ∫ g e^{−ikx} dx over the patch = 2 a g sin(ka)/(ka) (midpoint rule: relative error ≈ (k dx)²/24)
    const double filter = 2 * a * g * std::sin(k * a) / (k * a);
    const std::complex<double> H = filter * p.approach;
    CHECK(std::abs(p.transfer - H) < 1e-4 * std::abs(H) + 1e-18);
    CHECK(p.growth_rate == doctest::Approx(-20.0 / std::log(10.0) * 1e5 * H.real()).epsilon(1e-4));
    // finite step: 20 log10|1 − N H| × 1e5/N
    CHECK(wear::growth_rate_db(H, 1e4) == doctest::Approx(20 * std::log10(std::abs(1.0 - 1e4 * H)) * 10.0));
  }
  // below the wheel–contact resonance ω² = k_N/m the wheel follows r and ΔN = −mω² r/(1 − mω²/k_N)
  // is out of phase with it: less wear on the crests, growth; above it ΔN is in phase: decay
  const double lambda_slow = 2 * pi * V / std::sqrt(k_n / mass) * 1.2;  // below the resonance frequency
  Eigen::Matrix3cd Gw = Eigen::Matrix3cd::Zero();
  const double w = 2 * pi * V / lambda_slow;
  Gw(2, 2) = -1.0 / (mass * w * w);
  CHECK(wear::linear_growth_point(c, patch, weights, Gw, Eigen::Matrix3cd::Zero(), lambda_slow).growth_rate > 0.0);
  const double lambda_fast = 2 * pi * V / std::sqrt(k_n / mass) / 1.2;
  const double w2 = 2 * pi * V / lambda_fast;
  Gw(2, 2) = -1.0 / (mass * w2 * w2);
  CHECK(wear::linear_growth_point(c, patch, weights, Gw, Eigen::Matrix3cd::Zero(), lambda_fast).growth_rate < 0.0);
}

TEST_CASE("linear growth model: bay mean and bad input") {
  std::vector<wear::LinearGrowthPoint> pts(2);
  pts[0].transfer = {1e-6, 2e-6};
  pts[1].transfer = {3e-6, -2e-6};
  const auto m = wear::mean_point(pts);
  CHECK(m.transfer.real() == doctest::Approx(2e-6));
  CHECK(m.transfer.imag() == doctest::Approx(0.0));
  CHECK(m.growth_rate == doctest::Approx(-20.0 / std::log(10.0) * 1e5 * 2e-6));
  CHECK_THROWS(wear::mean_point({}));
  const auto no_wear = uniform_patch(5e-3, 0.0, 1.0);
  CHECK_THROWS(wear::lateral_weights(no_wear));
}

}  // namespace test_linear_growth
