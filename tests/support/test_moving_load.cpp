// Moving frame: a constant load fixed in the moving frame on discretely supported track gives a
// support force that is periodic at the sleeper-passing frequency V/d (integrated with the
// solver layer, IMEX ARK + KLU, coarse basis).
#include <doctest/doctest.h>

#include <cmath>

#include "model/system/track_system.hpp"
#include "solver/integrator.hpp"
#include "tests/support/support_test_setup.hpp"

namespace test_moving_load {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

TEST_CASE("track system: support force under a constant moving load is periodic at V/d") {
  // 6 m window, 2 kHz, loss factor 0.05 so that the start-up transient dies within ~5 periods
  const auto b = test::make_basis(test::uic60_beam_section(), 6.0, 2000.0, 0.05);
  const double V = 300.0 / 3.6, d = 0.6, T = d / V;  // 7.2 ms, 139 Hz
  system::TrackRailSetup rail;
  rail.basis = b;
  system::MovingPointLoad load;
  load.x = 3.0;
  load.force = {0.0, 0.0, -60e3};
  system::TrackSystem track({rail}, V, {load});
  support::DiscretePadForce pads(*b, rail.supports);  // same pads, to read the reactions
  const std::size_t nm = static_cast<std::size_t>(b->mode_count()), ns3 = static_cast<std::size_t>(3 * pads.sleeper_count());

  solver::IntegratorOptions opt;
  opt.relative_tolerance = 1e-7;
  opt.absolute_tolerance = 1e-12;
  std::vector<double> y(track.size(), 0.0);
  auto integ = solver::make_integrator(track, opt, 0.0, y);
  std::vector<double> Q(nm), R(ns3);
  const rail::RailPointProbe crown = track.make_probe(0, 0.0, 0.0);
  const int per_period = 24, periods = 10, ns = pads.sleeper_count();
  std::vector<double> w;                    // crown deflection under the load, m
  std::vector<std::vector<double>> react;   // vertical pad reaction of every sleeper, N
  for (int i = 1; i <= per_period * periods; ++i) {
    const double t = i * T / per_period;
    integ->advance_to(t, y);
    w.push_back(track.displacement(0, crown, load.x, y.data()).z());
    std::fill(Q.begin(), Q.end(), 0.0);
    std::fill(R.begin(), R.end(), 0.0);
    const double* s = y.data() + 2 * nm;
    pads.add_forces(t, V, {y.data(), nm}, {y.data() + nm, nm}, {s, ns3}, {s + ns3, ns3}, Q, R);
    std::vector<double> rz;
    for (int k = 0; k < ns; ++k) rz.push_back(R[static_cast<std::size_t>(3 * k + 2)]);
    react.push_back(rz);
  }
  MESSAGE(b->mode_count() << " modes, " << integ->statistics().summary());
  // last two periods: w(t + T) = w(t); sleeper s+1 takes over the force of sleeper s one period
  // later, R_{s+1}(t + T) = R_s(t) (sleepers are material and move by −d per period)
  double dw = 0.0, wmin = 1e30, wmax = -1e30, dr = 0.0, rmax = 0.0;
  for (int i = 0; i < per_period; ++i) {
    const std::size_t a = static_cast<std::size_t>(per_period * (periods - 1) + i), p = a - per_period;
    dw = std::max(dw, std::abs(w[a] - w[p]));
    wmin = std::min(wmin, w[a]);
    wmax = std::max(wmax, w[a]);
    for (int k = 0; k < ns; ++k) {
      dr = std::max(dr, std::abs(react[a][static_cast<std::size_t>((k + 1) % ns)] - react[p][static_cast<std::size_t>(k)]));
      rmax = std::max(rmax, std::abs(react[a][static_cast<std::size_t>(k)]));
    }
  }
  MESSAGE("deflection under the load: mean " << 0.5 * (wmin + wmax) << " m, modulation " << wmax - wmin << " m, period-to-period change "
          << dw << " m; largest sleeper force " << rmax << " N, shift-periodicity error " << dr << " N");
  // the load passing sleepers modulates the deflection (static, 6 kHz basis: 4 % between
  // above-sleeper and mid-span; this 2 kHz basis keeps only harmonics n ≤ 7 < S = 10, so only
  // n + m = S couple and the modulation is smaller, 0.55 %)
  CHECK(wmax - wmin > 1e-3 * std::abs(wmax));
  // periodic at T = d/V once the start-up transient has decayed (∝ e^{−ζωt}, nine periods)
  CHECK(dw < 0.02 * (wmax - wmin));
  CHECK(dr < 1e-3 * rmax);
}

}  // namespace test_moving_load
