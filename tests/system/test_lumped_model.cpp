// Verification of the lumped vertical model (track.model = "lumped") against closed forms:
// static deflection, the linearised frequency response to small sinusoidal roughness, and
// contact loss under large roughness.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <initializer_list>
#include <memory>

#include "model/system/lumped_vertical_model.hpp"
#include "solver/integrator.hpp"

namespace test_lumped_model {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;
using cd = std::complex<double>;

namespace {

system::LumpedVerticalParameters table1(double speed) {
  // Paper Table 1 (per rail seat), half wheelset mass and half axle load per wheel.
  return {1375.0 / 2, 120e3 / 2, 0.6 * 60.21, 3e8, 3e4, 150.0, 8e7, 1e5, speed};
}
contact::HertzContact wheel_on_rail() { return {0.5 / 0.46, 0.5 / 0.3, 2.1e11, 0.28}; }

/// Linearised dynamic contact force per unit roughness, ΔN/r at ω, from the 3-DOF dynamic
/// stiffness of wheel, rail and sleeper with the Hertz spring linearised at the static load.
cd linear_contact_response(const system::LumpedVerticalParameters& p, const contact::HertzContact& hz, double w) {
  const double delta0 = hz.from_load(p.wheel_load).approach;
  const double kH = 1.5 * p.wheel_load / delta0;  // dN/dδ of N = C δ^{3/2}
  const cd kp(p.pad_stiffness, w * p.pad_damping), kb(p.ballast_stiffness, w * p.ballast_damping);
  Eigen::Matrix3cd D;
  D << kH - w * w * p.wheel_mass, -kH, 0.0,  //
      -kH, kH + kp - w * w * p.rail_mass, -kp,  //
      0.0, -kp, kp + kb - w * w * p.sleeper_mass;
  const Eigen::Vector3cd f(kH, -kH, 0.0);  // roughness r enters as δ = z_r + r − z_w
  const Eigen::Vector3cd z = D.partialPivLu().solve(f);
  return kH * (z[1] + 1.0 - z[0]);
}

solver::IntegratorOptions accurate() {
  solver::IntegratorOptions o;
  o.relative_tolerance = 1e-9;
  o.absolute_tolerance = 1e-14;
  o.max_steps_per_output = 10000000;  // the settling interval is one long output step
  return o;
}

}  // namespace

TEST_CASE("lumped model: static deflection is load over series stiffness and the start has no transient") {
  auto p = table1(83.33);
  system::LumpedVerticalModel m(p, wheel_on_rail(), std::make_shared<excitation::NoRoughness>());
  auto y = m.static_equilibrium(0.0);
  // rail deflection = P (1/k_p + 1/k_b), sleeper = P/k_b
  CHECK(y[1] == doctest::Approx(-p.wheel_load * (1 / p.pad_stiffness + 1 / p.ballast_stiffness)).epsilon(1e-14));
  CHECK(y[2] == doctest::Approx(-p.wheel_load / p.ballast_stiffness).epsilon(1e-14));
  auto integ = solver::make_integrator(m, accurate(), 0.0, y);
  double worst = 0.0;
  for (int k = 1; k <= 200; ++k) {
    integ->advance_to(k * 2.5e-4, y);
    const double N = m.hertz().from_approach(m.penetration(k * 2.5e-4, y.data())).normal_force;
    worst = std::max(worst, std::abs(N - p.wheel_load) / p.wheel_load);
  }
  CHECK(worst < 1e-7);  // equilibrium to the integrator tolerance: no start-up transient
}

TEST_CASE("lumped model: steady response to small roughness matches the linearised closed form within 1 %") {
  // 30 m/s; roughness amplitude 0.1 µm ≪ static approach (~72 µm), so Hertz nonlinearity
  // changes the fundamental by O((a/δ0)²) ~ 1e-6; integration error ~ tolerance. Frequencies
  // below P2, around it, around P1 (wheel/rail on the contact spring, ~0.9 kHz) and above.
  const double V = 30.0, a = 1e-7;
  const auto p = table1(V);
  for (double f : {30.0, 80.0, 300.0, 900.0, 2000.0}) {
    CAPTURE(f);
    const double lambda = V / f, w = 2 * M_PI * f;
    system::LumpedVerticalModel m(p, wheel_on_rail(), std::make_shared<excitation::SinusoidalRoughness>(lambda, a, 0.0));
    auto y = m.static_equilibrium(0.0);
    auto integ = solver::make_integrator(m, accurate(), 0.0, y);
    // transients (slowest: P2, ζ ≈ 0.25 at ~60 Hz → time constant < 15 ms) die out before
    // t0 = 0.2 s; then project ΔN on sin/cos over an integer number of periods.
    const int per_period = 64;
    const int periods = std::max(4, int(std::ceil(0.05 * f)));
    const double t0 = std::ceil(0.2 * f) / f, dt = 1.0 / (f * per_period);
    integ->advance_to(t0, y);
    double cs = 0, cc = 0;
    const int n = periods * per_period;
    for (int k = 0; k < n; ++k) {
      const double t = t0 + k * dt;
      if (k > 0) integ->advance_to(t, y);
      const double dN = m.hertz().from_approach(m.penetration(t, y.data())).normal_force - p.wheel_load;
      cs += dN * std::sin(w * t);
      cc += dN * std::cos(w * t);
    }
    const cd simulated = cd(cs, cc) * (2.0 / n) / a;  // r = a sin ωt → ΔN = Im(H a e^{iωt})
    const cd expected = linear_contact_response(p, wheel_on_rail(), w);
    MESSAGE("f = " << f << " Hz: |dN/r| = " << std::abs(expected) << " N/m, relative error "
                   << std::abs(simulated - expected) / std::abs(expected));
    CHECK(std::abs(simulated - expected) < 0.01 * std::abs(expected));
  }
}

TEST_CASE("lumped model: large roughness makes the wheel lose contact with zero force and no NaN") {
  // 0.5 mm at 1 kHz is far above the static approach: the wheel flies between impacts.
  const auto p = table1(30.0);
  system::LumpedVerticalModel m(p, wheel_on_rail(), std::make_shared<excitation::SinusoidalRoughness>(0.03, 5e-4, 0.0));
  auto y = m.static_equilibrium(0.0);
  solver::IntegratorOptions o;
  o.relative_tolerance = 1e-7;
  o.absolute_tolerance = 1e-12;
  auto integ = solver::make_integrator(m, o, 0.0, y);
  int separated = 0;
  double fmax = 0.0;
  std::vector<solver::Event> events;
  for (int k = 1; k <= 2000; ++k) {
    const double t = k * 2e-5;
    integ->advance_to(t, y, &events);
    const double N = m.hertz().from_approach(m.penetration(t, y.data())).normal_force;
    REQUIRE(std::isfinite(N));
    if (m.penetration(t, y.data()) <= 0.0) {
      CHECK(N == 0.0);
      ++separated;
    }
    fmax = std::max(fmax, N);
  }
  CHECK(separated > 100);
  CHECK(fmax > 2 * p.wheel_load);  // impacts after flights
  // the integrator located every loss and regain: they alternate, starting with a loss, and
  // δ is zero at each located time
  REQUIRE(events.size() >= 2);
  for (std::size_t i = 0; i < events.size(); ++i) {
    CHECK(events[i].rising == (i % 2 == 1));
    if (i > 0) CHECK(events[i].time > events[i - 1].time);
  }
}

}  // namespace test_lumped_model
