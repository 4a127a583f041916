// Continuous (smeared) support: static deflection vs the per-harmonic beam on a two-layer
// foundation; moving load: steady (time-independent) response in the moving frame.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <numbers>

#include "model/system/track_system.hpp"
#include "solver/integrator.hpp"
#include "tests/support/support_test_setup.hpp"
#include "tests/support/track_steady_state.hpp"

namespace test_continuous_support {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

TEST_CASE("continuous support: static deflection equals the beam on a two-layer foundation, harmonic by harmonic") {
  const double L = 14.4, F = 60e3, xf = 0.3;
  const auto sec = test::uic60_beam_section();
  const auto b = test::make_basis(sec, L, 6000.0);
  const support::SupportParameters par;
  system::TrackRailSetup rail;
  rail.kind = system::SupportKind::continuous;
  rail.basis = b;
  system::MovingPointLoad load;
  load.x = xf;
  load.force = {0, 0, -F};
  system::TrackSystem track({rail}, 0.0, {load});
  const std::vector<double> y = test::moving_frame_steady_state(track);
  const double w_modal = track.displacement(0, track.make_probe(0, 0.0, 0.0), xf, y.data()).z();

  // Reference: per harmonic n, the Timoshenko section's own K(k) restricted to (u, w, θ_y) plus
  // the smeared pad (K/d) on w − s_z and on the foot's axial displacement u + eθ − s_x, the
  // smeared ballast on s; load per unit length (2/L)F (n ≥ 1), F/L (n = 0). Summed to n = 20000
  // (tail < 1e-12 m).
  const double d = 0.6, e = par.beam_foot_bottom_z - sec->properties().z_ref;
  const double kz = par.pad_vertical.stiffness / d, kx = par.pad_longitudinal.stiffness / d;
  const double bz = par.ballast_vertical.stiffness / d, bx = par.ballast_longitudinal.stiffness / d;
  double w_ref = -F / L / (1.0 / (1.0 / kz + 1.0 / bz));  // n = 0: rail and layer translate
  for (int n = 1; n <= 20000; ++n) {
    const double k = 2 * std::numbers::pi * n / L;
    const Eigen::MatrixXd Ks = Eigen::MatrixXd(sec->stiffness_matrix(k));
    const int idx[3] = {0, 2, 4};
    Eigen::Matrix<double, 5, 5> K = Eigen::Matrix<double, 5, 5>::Zero();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) K(i, j) = Ks(idx[i], idx[j]);
    // pad z on (w − s_z): w index 1, s_z index 4; pad x on (u + eθ − s_x): u 0, θ 2, s_x 3
    const Eigen::Matrix<double, 5, 1> gz = (Eigen::Matrix<double, 5, 1>() << 0, 1, 0, 0, -1).finished();
    const Eigen::Matrix<double, 5, 1> gx = (Eigen::Matrix<double, 5, 1>() << 1, 0, e, -1, 0).finished();
    K += kz * gz * gz.transpose() + kx * gx * gx.transpose();
    K(3, 3) += bx;
    K(4, 4) += bz;
    Eigen::Matrix<double, 5, 1> f = Eigen::Matrix<double, 5, 1>::Zero();
    f(1) = -2.0 * F / L;
    w_ref += K.ldlt().solve(f)(1);
  }
  MESSAGE("continuous support, static crown deflection: modal " << w_modal << " m, harmonic beam reference " << w_ref << " m, difference "
          << w_modal - w_ref);
  // truncation: the modal basis misses the static flexibility of the harmonics/branches above
  // f_max, ≈ 4e-6 m for this basis (see the discrete static test); 20 % margin as there
  CHECK(std::abs(w_modal - w_ref) < 1.2 * 4.06e-6);
  CHECK(std::abs(w_modal) < std::abs(w_ref));  // truncation stiffens
}

TEST_CASE("continuous support: constant moving load gives a time-independent response in the moving frame") {
  const auto b = test::make_basis(test::uic60_beam_section(), 6.0, 2000.0, 0.05);
  system::TrackRailSetup rail;
  rail.kind = system::SupportKind::continuous;
  rail.basis = b;
  system::MovingPointLoad load;
  load.x = 3.0;
  load.force = {0, 0, -60e3};
  const double V = 300.0 / 3.6;
  system::TrackSystem track({rail}, V, {load});
  CHECK(track.state_name(track.sleeper_offset(0)) == "rail.left.layer(n=0,cos).x");
  const std::vector<double> ys = test::moving_frame_steady_state(track);
  solver::IntegratorOptions opt;
  opt.relative_tolerance = 1e-8;
  opt.absolute_tolerance = 1e-13;
  // start in the moving-frame steady state: with continuous support it is an equilibrium for all
  // t (no parametric excitation), so the integrated state must not move (a discretely supported
  // track started in its static state oscillates at V/d, see the discrete moving-load test)
  std::vector<double> y = ys;
  auto integ = solver::make_integrator(track, opt, 0.0, y);
  const rail::RailPointProbe crown = track.make_probe(0, 0.0, 0.0);
  const double ws = track.displacement(0, crown, 3.0, ys.data()).z();
  double wmin = 1e30, wmax = -1e30;
  for (int i = 1; i <= 20; ++i) {
    integ->advance_to(i * 0.001, y);  // 20 ms ≈ 3 sleeper periods
    const double w = track.displacement(0, crown, 3.0, y.data()).z();
    wmin = std::min(wmin, w);
    wmax = std::max(wmax, w);
  }
  MESSAGE("steady state " << ws << " m; integrated over 20 ms: " << wmin << " … " << wmax << " m; " << integ->statistics().summary());
  // integrator error only (rtol 1e-8)
  CHECK(wmax - wmin < 1e-6 * std::abs(ws));
  CHECK(std::abs(0.5 * (wmin + wmax) - ws) < 1e-6 * std::abs(ws));
  // and it is the moving-frame solution: at V = 0 the static deflection differs (convective terms)
  system::TrackSystem track0({rail}, 0.0, {load});
  const std::vector<double> y0 = test::moving_frame_steady_state(track0);
  const double w0 = track0.displacement(0, crown, 3.0, y0.data()).z();
  MESSAGE("static (V = 0) " << w0 << " m vs moving " << ws << " m");
  CHECK(std::abs(ws - w0) > 1e-6 * std::abs(w0));
}

}  // namespace test_continuous_support

namespace test_continuous_support_product {

using namespace wtsim;

// ContinuousSupport::add_implicit_product (the complex per-harmonic form) against the column-wise
// product of its own structured_triplets: the same terms, the damping applied to the material
// rate W = Ż + iVkZ formed first. No entry of the triplets is a difference of two terms (K and
// V C 𝒟 sit at different columns: 𝒟 swaps the families; the layer's inertia V²k² on its diagonal
// is a separate triplet), so both sums are within γ_k Σ|J_rc y_c|
// of the exact S·y (k terms per row, one more rounding for W, two for the layer's inertia):
// |difference| ≤ 2 γ_{k+4} Σ|J_rc y_c| per row, k the row's entries.
void check_product(const rail::CyclicRailBasis& basis, double cant, double speed) {
  support::SupportParameters par;
  const support::ContinuousSupport sup(basis, par, cant);
  const int modes = basis.mode_count(), nl = sup.layer_dof_count(), n = 2 * modes + 2 * nl;
  const std::vector<system::Triplet> triplets = sup.structured_triplets(speed, 0, 2 * modes);
  const system::CscMatrix S = system::csc_from_triplets(n, n, triplets, true);
  std::vector<double> y(std::size_t(n), 0.0);
  for (int i = 0; i < n; ++i) y[std::size_t(i)] = (i < modes || (i >= 2 * modes && i < 2 * modes + nl) ? 1e-6 : 1e-3) * std::sin(0.37 * i + 0.2);
  std::vector<double> reference(std::size_t(n), 0.0), scale(std::size_t(n), 0.0), structured(std::size_t(n), 0.0);
  std::vector<int> terms(std::size_t(n), 4);
  S.multiply_add(y.data(), reference.data());
  // Σ|terms| over the triplets one by one: the layer's diagonal holds two (−K/μ and V²k²), which
  // S sums into one entry
  for (const system::Triplet& t : triplets) {
    scale[std::size_t(t.row)] += std::abs(t.value * y[std::size_t(t.col)]);
    ++terms[std::size_t(t.row)];
  }
  // in two row ranges split at the middle of the q̈ rows: each harmonic applied once
  sup.add_implicit_product(speed, y.data(), structured.data(), 0, modes + modes / 2);
  sup.add_implicit_product(speed, y.data(), structured.data(), modes + modes / 2, n);
  const double u = std::numeric_limits<double>::epsilon() / 2;
  double worst = 0.0, largest = 0.0;
  for (int r = 0; r < n; ++r) {
    const auto ur = std::size_t(r);
    const double bound = 2.0 * terms[ur] * u / (1.0 - terms[ur] * u) * scale[ur];
    const double diff = std::abs(structured[ur] - reference[ur]);
    CHECK_MESSAGE(diff <= bound, "row " << r << ": " << structured[ur] << " vs " << reference[ur]);
    worst = std::max(worst, diff / std::max(bound, 1e-300));
    largest = std::max(largest, std::abs(reference[ur]));
  }
  CHECK(largest > 0.0);
  // every row that S has gets its terms (a row left out would differ by its whole value)
  MESSAGE("structured continuous-support product: largest difference / bound " << worst << ", values " << sup.product_values()
                                                                              << " vs " << S.nnz() << " entries of S");
}

TEST_CASE("continuous support: the per-harmonic complex product equals its triplets' product to round-off") {
  SUBCASE("Timoshenko rail, upright, 300 km/h") { check_product(*test::make_basis(test::uic60_beam_section(), 14.4, 3000.0), 0.0, 83.3); }
  SUBCASE("Timoshenko rail, canted 1:40, at rest") {
    check_product(*test::make_basis(test::uic60_beam_section(), 14.4, 3000.0), std::atan(1.0 / 40.0), 0.0);
  }
  SUBCASE("SAFE rail, canted 1:40, 300 km/h") {
    check_product(*test::make_basis(test::uic60_safe_section(), 4.8, 3000.0), std::atan(1.0 / 40.0), 83.3);
  }
}

TEST_CASE("continuous support: the track's compressed part plus its structured part is J") {
  system::TrackRailSetup left;
  left.kind = system::SupportKind::continuous;
  left.basis = test::make_basis(test::uic60_beam_section(), 14.4, 2000.0);
  left.cant_angle = std::atan(1.0 / 40.0);
  system::TrackRailSetup right = left;
  right.name = "right";
  right.kind = system::SupportKind::discrete;
  const system::TrackSystem track({left, right}, 83.3);
  const auto n = track.size();
  std::vector<double> y(n), full(n, 0.0), split(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) y[i] = 1e-6 * std::cos(0.91 * double(i));
  track.implicit_operator().multiply_add(y.data(), full.data());
  track.compressed_implicit_operator().multiply_add(y.data(), split.data());
  track.add_structured_product(0, std::int64_t(n), y.data(), split.data());
  CHECK(track.compressed_implicit_operator().nnz() < track.implicit_operator().nnz());
  double largest = 0.0, diff = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    largest = std::max(largest, std::abs(full[i]));
    diff = std::max(diff, std::abs(full[i] - split[i]));
  }
  // the per-row bound of the test above, with the rows' size: a few hundred ulps of the largest row
  CHECK(largest > 0.0);
  CHECK(diff <= 1e-13 * largest);
  // the discrete rail's rows are J's own: bitwise
  for (std::size_t i = track.q_offset(1); i < track.rail_end(1); ++i) CHECK(full[i] == split[i]);
}

}  // namespace test_continuous_support_product
