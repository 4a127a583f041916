// Modal vs direct receptance (the paper's Fig. 4 comparison): the modal model (section modes up
// to f_max) against a direct frequency-domain solution of the same track with the untruncated
// cross-section (every section DOF at every harmonic up to N_d, the section's own K(k), M and the
// same damping and pads).
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "model/system/receptance.hpp"
#include "tests/support/support_test_setup.hpp"

namespace test_receptance_direct {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {

struct Comparison {
  double worst_rel[2];  // max |A_modal − A_direct| / |A_direct| over 100 … 1500 Hz, above sleeper / mid-span
  double rms_rel[2];    // ‖A_modal − A_direct‖₂ / ‖A_direct‖₂ over the same frequencies
  double static_rel[2];  // same at 1 Hz (quasi-static truncation error of the supported track)
  int modes;
};

Comparison compare(double f_max) {
  const double L = 6.0, zeta = 0.012;
  const int n_direct = 60;  // k = 63 1/m: every Timoshenko branch there is far above f_max
  const auto sec = test::uic60_beam_section();
  const auto modal = test::make_basis(sec, L, f_max, zeta);
  // direct "basis": one pair per (n, section DOF) with the unit DOF vector as its shape (scaled
  // by a = √(2/L), √(1/L) at n = 0), so the support operator is the exact one in DOF space
  const int nd = sec->dof_count();
  std::vector<int> harm;
  std::vector<double> om;
  Eigen::MatrixXd shapes = Eigen::MatrixXd::Zero(nd, nd * (n_direct + 1));
  for (int n = 0; n <= n_direct; ++n)
    for (int j = 0; j < nd; ++j) {
      harm.push_back(n);
      om.push_back(1.0);  // unused: the rail matrices come from the callback below
      shapes(j, n * nd + j) = n == 0 ? std::sqrt(1.0 / L) : std::sqrt(2.0 / L);
    }
  rail::CyclicRailOptions o = modal->options();
  const auto direct_basis = std::make_shared<rail::CyclicRailBasis>(sec, o, harm, om, shapes);
  // per harmonic: K(k_n), M and the damping of all section modes, C = 2ζ M U diag(ω) Uᵀ M
  std::vector<Eigen::MatrixXd> K(static_cast<std::size_t>(n_direct + 1)), C = K;
  const Eigen::MatrixXd M = Eigen::MatrixXd(sec->mass_matrix());
  double missing = 0.0;  // crown vertical static flexibility of the modes the modal basis lacks, m/N
  for (int n = 0; n <= n_direct; ++n) {
    const double k = 2 * std::numbers::pi * n / L;
    K[static_cast<std::size_t>(n)] = Eigen::MatrixXd(sec->stiffness_matrix(k));
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K[static_cast<std::size_t>(n)], M);
    const Eigen::VectorXd w = es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
    const Eigen::MatrixXd U = es.eigenvectors();
    C[static_cast<std::size_t>(n)] = 2 * zeta * M * U * w.asDiagonal() * U.transpose() * M;
    if (n == 0) continue;
    for (int j = 0; j < nd; ++j)
      if (w(j) > 2 * std::numbers::pi * f_max) missing += (2.0 / L) * U(2, j) * U(2, j) / (w(j) * w(j));
  }
  const system::RailMatrices direct_rail = [&](const std::vector<int>& modes, Eigen::MatrixXd& k, Eigen::MatrixXd& c, Eigen::MatrixXd& m) {
    const auto& md = direct_basis->modes();
    for (std::size_t a = 0; a < modes.size(); ++a)
      for (std::size_t b = 0; b < modes.size(); ++b) {
        const rail::RailMode &ma = md[static_cast<std::size_t>(modes[a])], &mb = md[static_cast<std::size_t>(modes[b])];
        if (ma.n != mb.n || ma.family != mb.family) continue;
        const auto i = static_cast<Eigen::Index>(a), jj = static_cast<Eigen::Index>(b);
        k(i, jj) = K[static_cast<std::size_t>(ma.n)](ma.j, mb.j);
        c(i, jj) = C[static_cast<std::size_t>(ma.n)](ma.j, mb.j);
        m(i, jj) = M(ma.j, mb.j);
      }
  };
  const support::SupportParameters par;
  const system::TrackReceptance tm(modal, par), td(direct_basis, par, 0.0, direct_rail);
  MESSAGE("modal " << modal->mode_count() << " modes; direct " << direct_basis->mode_count() << " section-DOF unknowns, largest class "
                   << td.largest_class() << "; missing static flexibility " << missing << " m/N");
  const system::ReceptancePoint vert{0.0, 0.0, system::ReceptanceDirection::vertical};
  std::vector<double> freqs = {1.0};
  for (int i = 0; i < 25; ++i) freqs.push_back(100.0 * std::pow(15.0, i / 24.0));  // 100 … 1500 Hz
  Comparison out{{0, 0}, {0, 0}, {0, 0}, modal->mode_count()};
  for (int p = 0; p < 2; ++p) {
    const double x = p == 0 ? 0.0 : 0.3;
    const auto am = tm.compute(freqs, x, vert, {x}, vert), ad = td.compute(freqs, x, vert, {x}, vert);
    out.static_rel[p] = std::abs(am.values[0] - ad.values[0]) / std::abs(ad.values[0]);
    double num = 0.0, den = 0.0;
    for (std::size_t k = 1; k < freqs.size(); ++k) {
      out.worst_rel[p] = std::max(out.worst_rel[p], std::abs(am.values[k] - ad.values[k]) / std::abs(ad.values[k]));
      num += std::norm(am.values[k] - ad.values[k]);
      den += std::norm(ad.values[k]);
    }
    out.rms_rel[p] = std::sqrt(num / den);
  }
  (void)missing;
  return out;
}

}  // namespace

TEST_CASE("receptance: modal superposition matches the direct untruncated-section solution up to f_max/2") {
  const Comparison c3 = compare(3000.0), c6 = compare(6000.0);
  for (int p = 0; p < 2; ++p)
    MESSAGE(std::string(p == 0 ? "above sleeper" : "mid-span") << ": max relative difference 100–1500 Hz " << c3.worst_rel[p] << " (f_max 3 kHz, "
            << c3.modes << " modes) → " << c6.worst_rel[p] << " (6 kHz, " << c6.modes << " modes); static " << c3.static_rel[p] << " → "
            << c6.static_rel[p] << "; rms " << c3.rms_rel[p] << " → " << c6.rms_rel[p]);
  for (int p = 0; p < 2; ++p) {
    // the difference is the modal truncation: it shrinks as f_max grows (missing flexibility
    // ∝ 1/k_max: about halved from 3 to 6 kHz) ...
    CHECK(c6.worst_rel[p] < 0.7 * c3.worst_rel[p]);
    CHECK(c6.rms_rel[p] < 0.7 * c3.rms_rel[p]);
    // ... and below f_max/2 its rms over frequency stays within a small multiple of the
    // quasi-static truncation error (the missing modes respond with amplification ≤ 4/3; the
    // truncation also shifts the resonances slightly, which raises the error near peaks and
    // dips — pointwise relative errors at the anti-resonances are not a useful measure)
    CHECK(c3.rms_rel[p] < 3.0 * c3.static_rel[p]);
    CHECK(c6.rms_rel[p] < 3.0 * c6.static_rel[p]);
  }
}

}  // namespace test_receptance_direct
