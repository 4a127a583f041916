// Receptance of the stationary discretely supported track: class decomposition vs a dense solve
// of the same model, pinned-pinned and rail-on-pad resonances, window length, decay rates.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "model/rail/rail_point_probe.hpp"
#include "model/support/discrete_pad_force.hpp"
#include "model/system/receptance.hpp"
#include "tests/support/support_test_setup.hpp"

namespace test_receptance {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {

// log-spaced frequencies
std::vector<double> log_freqs(double f0, double f1, int n) {
  std::vector<double> f;
  for (int i = 0; i < n; ++i) f.push_back(f0 * std::pow(f1 / f0, i / double(n - 1)));
  return f;
}

// frequency of the largest |A| in [lo, hi]
double peak_frequency(const system::ReceptanceResult& r, std::size_t col, double lo, double hi) {
  double best = 0.0, fbest = 0.0;
  const std::size_t nx = r.response_x.size();
  for (std::size_t k = 0; k < r.frequency.size(); ++k)
    if (r.frequency[k] >= lo && r.frequency[k] <= hi && std::abs(r.values[k * nx + col]) > best) {
      best = std::abs(r.values[k * nx + col]);
      fbest = r.frequency[k];
    }
  return fbest;
}

}  // namespace

TEST_CASE("receptance: class decomposition equals a dense solve over all modes and sleepers") {
  const auto b = test::make_basis(test::uic60_beam_section(), 6.0, 3000.0);
  const support::SupportParameters par;
  const system::TrackReceptance track(b, par);
  // dense reference: K, C of the whole model from the support operator, column by column
  support::DiscretePadForce pads(*b, par, {}, support::PadEvaluation::general);
  const int nm = b->mode_count(), S = pads.sleeper_count(), n = nm + 3 * S;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n), C = K;
  std::vector<double> z(static_cast<std::size_t>(n), 0.0), Q(static_cast<std::size_t>(nm)), R(static_cast<std::size_t>(3 * S));
  for (int part = 0; part < 2; ++part)
    for (int col = 0; col < n; ++col) {
      std::vector<double> q(static_cast<std::size_t>(nm), 0.0), qd = q, d(static_cast<std::size_t>(3 * S), 0.0), v = d;
      if (col < nm) (part ? qd : q)[static_cast<std::size_t>(col)] = 1.0; else (part ? v : d)[static_cast<std::size_t>(col - nm)] = 1.0;
      std::fill(Q.begin(), Q.end(), 0.0);
      std::fill(R.begin(), R.end(), 0.0);
      pads.add_forces(0.0, 0.0, q, qd, d, v, Q, R);
      Eigen::MatrixXd& T = part ? C : K;
      for (int i = 0; i < nm; ++i) T(i, col) = -Q[static_cast<std::size_t>(i)];
      for (int i = 0; i < 3 * S; ++i) T(nm + i, col) = -R[static_cast<std::size_t>(i)];
    }
  Eigen::VectorXd M = Eigen::VectorXd::Ones(n);
  for (int i = 0; i < nm; ++i) {
    K(i, i) += std::pow(b->modes()[static_cast<std::size_t>(i)].omega, 2);
    C(i, i) += b->modal_damping(i);
  }
  const double kb[3] = {par.ballast_longitudinal.stiffness, par.ballast_lateral.stiffness, par.ballast_vertical.stiffness};
  const double cb[3] = {par.ballast_longitudinal.damping, par.ballast_lateral.damping, par.ballast_vertical.damping};
  for (int s = 0; s < S; ++s)
    for (int c = 0; c < 3; ++c) {
      K(nm + 3 * s + c, nm + 3 * s + c) += kb[c];
      C(nm + 3 * s + c, nm + 3 * s + c) += cb[c];
      M(nm + 3 * s + c) = par.sleeper_mass;
    }
  const rail::RailPointProbe crown = b->probe(0.0, 0.0);
  std::vector<double> fm(static_cast<std::size_t>(nm), 0.0), vals(static_cast<std::size_t>(3 * nm));
  const double xf = 0.3, xr = 1.1;
  crown.add_modal_forces(xf, Eigen::Vector3d(0, 0, 1), fm);
  crown.mode_values(xr, vals);
  const std::vector<double> freqs = {80.0, 460.0, 1050.0, 2500.0};
  const auto r = track.compute(freqs, xf, {0.0, 0.0, system::ReceptanceDirection::vertical}, {xr}, {0.0, 0.0, system::ReceptanceDirection::vertical});
  MESSAGE(track.class_count() << " classes, largest " << track.largest_class() << " unknowns (dense: " << n << ")");
  for (std::size_t k = 0; k < freqs.size(); ++k) {
    const double w = 2 * std::numbers::pi * freqs[k];
    Eigen::MatrixXcd D = K.cast<std::complex<double>>() + std::complex<double>(0, w) * C.cast<std::complex<double>>();
    for (int i = 0; i < n; ++i) D(i, i) -= w * w * M(i);
    Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(n);
    for (int i = 0; i < nm; ++i) rhs(i) = fm[static_cast<std::size_t>(i)];
    const Eigen::VectorXcd x = D.partialPivLu().solve(rhs);
    std::complex<double> u = 0.0;
    for (int i = 0; i < nm; ++i) u += vals[static_cast<std::size_t>(3 * i + 2)] * x(i);
    const double err = std::abs(r.values[k] - u) / std::abs(u);
    MESSAGE(freqs[k] << " Hz: |A| = " << std::abs(u) << " m/N, class vs dense " << err);
    CHECK(err < 1e-9);  // same operator, rounding of the LU solves (condition ≲ 1e5)
  }
}

TEST_CASE("receptance: pinned-pinned and rail-on-pad resonances of UIC60 on 0.6 m bays") {
  const auto b = test::make_basis(test::uic60_beam_section(), 48.0, 3000.0);
  const support::SupportParameters par;
  const system::TrackReceptance track(b, par);
  const auto freqs = log_freqs(50.0, 2000.0, 160);
  const double d = 0.6, x0 = 24.0;  // sleeper 40 at x = 24 m
  const system::ReceptancePoint vert{0.0, 0.0, system::ReceptanceDirection::vertical};
  const system::ReceptancePoint lat{0.0, -0.0381, system::ReceptanceDirection::lateral};  // railhead side, 38 mm below the crown
  const auto rv = track.compute(freqs, x0, vert, {x0}, vert);
  const auto rvm = track.compute(freqs, x0 + d / 2, vert, {x0 + d / 2}, vert);
  const auto rl = track.compute(freqs, x0, lat, {x0}, lat);
  const auto rlm = track.compute(freqs, x0 + d / 2, lat, {x0 + d / 2}, lat);
  // vertical pinned-pinned: facts file §4.1 Timoshenko estimate 1068 Hz (κ = 0.4); mid-span
  // receptance peaks there, the above-sleeper one does not (anti-resonance nearby)
  const double f_pp = peak_frequency(rvm, 0, 800.0, 1400.0);
  std::size_t kpp = 0;
  while (rvm.frequency[kpp] != f_pp) ++kpp;
  const double ratio = std::abs(rvm.values[kpp]) / std::abs(rv.values[kpp]);
  MESSAGE("vertical pinned-pinned " << f_pp << " Hz, |A_mid|/|A_sleeper| there " << ratio);
  CHECK(f_pp >= 1000.0);
  CHECK(f_pp <= 1150.0);
  CHECK(ratio > 3.0);
  // lateral pinned-pinned (bending only, Timoshenko κ = 0.54: 555 Hz; facts: 0.4–0.6 kHz): the
  // soft lateral pad (20 MN/m) makes it a weak feature on a falling receptance, so locate it as
  // the largest mid-span / above-sleeper ratio
  double f_ppl = 0.0, best = 0.0;
  for (std::size_t k = 0; k < freqs.size(); ++k)
    if (freqs[k] > 300.0 && freqs[k] < 800.0 && std::abs(rlm.values[k]) / std::abs(rl.values[k]) > best) {
      best = std::abs(rlm.values[k]) / std::abs(rl.values[k]);
      f_ppl = freqs[k];
    }
  MESSAGE("lateral pinned-pinned " << f_ppl << " Hz, |A_mid|/|A_sleeper| " << best);
  CHECK(best > 1.5);
  CHECK(f_ppl >= 400.0);
  CHECK(f_ppl <= 650.0);
  // two-layer resonances of the k = 0 track per bay (rail m'd on the pad, sleeper on ballast),
  // with the Table 1 damping: the point receptance peaks where this damped 2-DOF receptance
  // peaks (the heavily damped ballast layer, ζ ≈ 0.4, puts the lower peak ~20 % below its
  // undamped frequency). Tolerance 10 %: the rail's bending spreads a point load over several
  // bays (≈ a few % shift) plus the 2.3 % frequency grid.
  const double mr = 7850.0 * 76.70e-4 * d, ms = par.sleeper_mass;
  const double kp = par.pad_vertical.stiffness, kb = par.ballast_vertical.stiffness, cp = par.pad_vertical.damping,
               cb = par.ballast_vertical.damping;
  system::ReceptanceResult two;
  two.frequency = freqs;
  two.response_x = {0.0};
  for (double f : freqs) {
    const double w = 2 * std::numbers::pi * f;
    Eigen::Matrix2cd D;
    D << kp + std::complex<double>(0, w * cp) - w * w * mr, -kp - std::complex<double>(0, w * cp), -kp - std::complex<double>(0, w * cp),
        kp + kb + std::complex<double>(0, w * (cp + cb)) - w * w * ms;
    two.values.push_back(D.inverse()(0, 0));
  }
  const double f1 = peak_frequency(two, 0, 50.0, 250.0), f2 = peak_frequency(two, 0, 250.0, 900.0);
  const double p1 = peak_frequency(rv, 0, 50.0, 250.0), p2 = peak_frequency(rvm, 0, 250.0, 900.0);
  MESSAGE("damped two-layer receptance peaks " << f1 << " / " << f2 << " Hz; track receptance peaks " << p1 << " / " << p2 << " Hz");
  CHECK(std::abs(p1 / f1 - 1.0) < 0.1);
  CHECK(std::abs(p2 / f2 - 1.0) < 0.1);
}

TEST_CASE("receptance: 48 m vs 72 m window changes the point receptance by < 2 % above 100 Hz") {
  // Waves that travel once round the cyclic window come back attenuated by DR·L dB; with the
  // vertical decay rates of this track (≥ ~1 dB/m, see the decay-rate test) that is ≥ 48 dB,
  // i.e. < 0.4 % in amplitude: 2 % leaves margin for the bands of lowest decay.
  const support::SupportParameters par;
  const auto freqs = log_freqs(100.0, 2500.0, 60);
  const system::ReceptancePoint vert{0.0, 0.0, system::ReceptanceDirection::vertical};
  double worst = 0.0, f_worst = 0.0;
  std::vector<system::ReceptanceResult> res;
  for (double L : {48.0, 72.0}) {
    const system::TrackReceptance track(test::make_basis(test::uic60_beam_section(), L, 3000.0), par);
    res.push_back(track.compute(freqs, 0.3, vert, {0.3}, vert));
  }
  for (std::size_t k = 0; k < freqs.size(); ++k) {
    const double e = std::abs(res[0].values[k] - res[1].values[k]) / std::abs(res[1].values[k]);
    if (e > worst) {
      worst = e;
      f_worst = freqs[k];
    }
  }
  MESSAGE("largest relative change " << worst << " at " << f_worst << " Hz");
  CHECK(worst < 0.02);
}

TEST_CASE("receptance: decay rates (EN 15461) and ISO 3095 limits") {
  const auto b = test::make_basis(test::uic60_beam_section(), 48.0, 3000.0);
  const system::TrackReceptance track(b, support::SupportParameters{});
  const std::vector<double> bands = {250, 315, 400, 500, 630, 800, 1000, 1250, 1600, 2000};
  const auto dist = system::en15461_distances(0.6, 21.6);
  const auto v = system::decay_rate(track, 24.3, {0.0, 0.0, system::ReceptanceDirection::vertical}, bands, dist);
  const auto l = system::decay_rate(track, 24.3, {0.0, -0.0381, system::ReceptanceDirection::lateral}, bands, dist);
  for (std::size_t i = 0; i < bands.size(); ++i)
    MESSAGE(bands[i] << " Hz: vertical " << v.decay_rate[i] << " dB/m (ISO limit " << v.iso3095_limit[i] << "), lateral " << l.decay_rate[i]
                     << " (limit " << l.iso3095_limit[i] << ")");
  CHECK(dist.back() == doctest::Approx(21.6));
  // a stiff pad (300 MN/m) couples the rail to the sleepers: high vertical decay below the
  // pinned-pinned frequency, low above (Thompson, Railway Noise and Vibration, ch. 3)
  CHECK(v.decay_rate[2] > 2.0 * v.decay_rate[9]);
  for (double dr : v.decay_rate) CHECK(dr > 0.0);
  CHECK(system::iso3095_decay_rate_limit(system::ReceptanceDirection::vertical, 1000.0) == doctest::Approx(0.8));
  CHECK(system::iso3095_decay_rate_limit(system::ReceptanceDirection::lateral, 250.0) == doctest::Approx(2.04));
  CHECK_THROWS_AS(system::iso3095_decay_rate_limit(system::ReceptanceDirection::lateral, 100.0), std::invalid_argument);
  CHECK_THROWS_AS(system::decay_rate(track, 0.0, {}, bands, {0.0, 30.0}), std::invalid_argument);
}

TEST_CASE("receptance: pinned-pinned of the SAFE UIC60 section (real 60E1 outline, coarse mesh)") {
  const auto b = test::make_basis(test::uic60_safe_section(), 48.0, 1800.0);
  const system::TrackReceptance track(b, support::SupportParameters{});
  const auto freqs = log_freqs(700.0, 1500.0, 60);
  const system::ReceptancePoint vert{0.0, 0.0, system::ReceptanceDirection::vertical};
  const auto rs = track.compute(freqs, 24.0, vert, {24.0}, vert);
  const auto rm = track.compute(freqs, 24.3, vert, {24.3}, vert);
  const double f_pp = peak_frequency(rm, 0, 800.0, 1400.0);
  std::size_t k = 0;
  while (rm.frequency[k] != f_pp) ++k;
  MESSAGE(b->mode_count() << " modes; vertical pinned-pinned " << f_pp << " Hz, |A_mid|/|A_sleeper| " << std::abs(rm.values[k]) / std::abs(rs.values[k]));
  // facts file §4.1: Timoshenko estimate 1068 Hz, complete models ≈ 1 kHz (+ pad stiffening)
  CHECK(f_pp >= 950.0);
  CHECK(f_pp <= 1150.0);
  CHECK(std::abs(rm.values[k]) / std::abs(rs.values[k]) > 3.0);
}

}  // namespace test_receptance
