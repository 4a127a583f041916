// Static rail deflection of the modal track (Timoshenko UIC60 on Table 1 pads/sleepers/ballast)
// vs an independent FE Timoshenko beam on the same discrete supports, above a sleeper and at
// mid-span; equilibrium of the support reactions.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <cmath>
#include <numbers>

#include "model/rail/rail_point_probe.hpp"
#include "model/support/discrete_pad_force.hpp"
#include "tests/support/support_test_setup.hpp"

namespace test_static_deflection {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {

constexpr double kLength = 14.4;  // 24 bays: the deflection decays as e^{−1.4 x/m}, e^{−10} at L/2
constexpr double kLoad = 60e3;    // N, downward at the crown

struct StaticResult {
  double deflection;     // m, crown, at the load
  double ballast_sum;    // N, Σ vertical ballast forces
  double pad_sum;        // N, Σ vertical pad reactions
};

// Modal model: K [q; d] = [Φᵀ F; 0] with the pad operator assembled column by column from
// DiscretePadForce (V = 0, no rates): K = [Ω² − P_qq, −P_qd; −R_q, K_b − R_d].
StaticResult modal_static(const rail::CyclicRailBasis& b, const support::SupportParameters& par, double x_load) {
  support::DiscretePadForce pads(b, par);
  const int nm = b.mode_count(), ns = pads.sleeper_count(), n = nm + 3 * ns;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
  std::vector<double> q(static_cast<std::size_t>(nm), 0.0), z(static_cast<std::size_t>(nm), 0.0), d(static_cast<std::size_t>(3 * ns), 0.0),
      v(static_cast<std::size_t>(3 * ns), 0.0), Q(static_cast<std::size_t>(nm)), R(static_cast<std::size_t>(3 * ns));
  for (int col = 0; col < n; ++col) {
    if (col < nm) q[static_cast<std::size_t>(col)] = 1.0; else d[static_cast<std::size_t>(col - nm)] = 1.0;
    std::fill(Q.begin(), Q.end(), 0.0);
    std::fill(R.begin(), R.end(), 0.0);
    pads.add_forces(0.0, 0.0, q, z, d, v, Q, R);
    for (int i = 0; i < nm; ++i) K(i, col) = -Q[static_cast<std::size_t>(i)];
    for (int i = 0; i < 3 * ns; ++i) K(nm + i, col) = -R[static_cast<std::size_t>(i)];
    if (col < nm) q[static_cast<std::size_t>(col)] = 0.0; else d[static_cast<std::size_t>(col - nm)] = 0.0;
  }
  for (int i = 0; i < nm; ++i) K(i, i) += std::pow(b.modes()[static_cast<std::size_t>(i)].omega, 2);
  const double kb[3] = {par.ballast_longitudinal.stiffness, par.ballast_lateral.stiffness, par.ballast_vertical.stiffness};
  for (int s = 0; s < ns; ++s)
    for (int c = 0; c < 3; ++c) K(nm + 3 * s + c, nm + 3 * s + c) += kb[c];
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  const rail::RailPointProbe crown = b.probe(0.0, 0.0);
  std::vector<double> fq(static_cast<std::size_t>(nm), 0.0);
  crown.add_modal_forces(x_load, Eigen::Vector3d(0, 0, -kLoad), fq);
  for (int i = 0; i < nm; ++i) f(i) = fq[static_cast<std::size_t>(i)];
  const Eigen::VectorXd sol = K.partialPivLu().solve(f);
  std::vector<double> qs(sol.data(), sol.data() + nm);
  StaticResult r{crown.displacement(x_load, qs).z(), 0.0, 0.0};
  std::vector<double> ds(sol.data() + nm, sol.data() + n);
  std::fill(Q.begin(), Q.end(), 0.0);
  std::fill(R.begin(), R.end(), 0.0);
  pads.add_forces(0.0, 0.0, qs, z, ds, v, Q, R);
  for (int s = 0; s < ns; ++s) {
    r.ballast_sum += kb[2] * ds[static_cast<std::size_t>(3 * s + 2)];
    r.pad_sum += R[static_cast<std::size_t>(3 * s + 2)];
  }
  return r;
}

// Independent reference: periodic FE Timoshenko beam (DOFs u, w, θ_y per node; linear elements,
// one-point shear integration against locking; h = 5 mm so the footprint edges are nodes), pads
// as distributed springs k_z/ℓ on (w − d_z) and k_x/ℓ on the foot-bottom axial displacement
// (u + e θ − d_x), e = z_foot − z_c; sleepers on ballast. Discretisation error O((βh)²) ≈ 1e-4.
double fe_static(const rail::TimoshenkoSection& sec, const support::SupportParameters& par, double x_load) {
  const auto& p = sec.properties();
  const fe::IsotropicMaterial mat;
  const double EA = mat.youngs_modulus * p.area, EI = mat.youngs_modulus * p.i_vertical,
               kGA = p.shear_coefficient_vertical * mat.shear_modulus() * p.area;
  const double h = 0.005, l = par.footprint_length, e = par.beam_foot_bottom_z - p.z_ref;
  const int ne = static_cast<int>(std::lround(kLength / h)), ns = static_cast<int>(std::lround(kLength / 0.6));
  const int n = 3 * ne + 2 * ns;  // + sleeper (x, z)
  std::vector<Eigen::Triplet<double>> t;
  auto add = [&](int i, int j, double v) { t.emplace_back(i, j, v); };
  const double kx = par.pad_longitudinal.stiffness / l, kz = par.pad_vertical.stiffness / l;
  for (int el = 0; el < ne; ++el) {
    const int a = el, bn = (el + 1) % ne;
    const int U[2] = {3 * a, 3 * bn}, W[2] = {3 * a + 1, 3 * bn + 1}, T[2] = {3 * a + 2, 3 * bn + 2};
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        const double sij = (i == j ? 1.0 : -1.0) / h;
        add(U[i], U[j], EA * sij);
        add(T[i], T[j], EI * sij);
        // shear κGA ∫(w' + θ)², one-point rule: w' = (w_b − w_a)/h, θ = (θ_a + θ_b)/2
        const double dw_i = (i == 0 ? -1.0 : 1.0) / h, dw_j = (j == 0 ? -1.0 : 1.0) / h;
        add(W[i], W[j], kGA * h * dw_i * dw_j);
        add(W[i], T[j], kGA * h * dw_i * 0.5);
        add(T[i], W[j], kGA * h * 0.5 * dw_j);
        add(T[i], T[j], kGA * h * 0.25);
      }
    // pad under this element? (element midpoint within a footprint centred on a sleeper)
    const double xm = (el + 0.5) * h;
    const int s = static_cast<int>(std::lround(xm / 0.6)) % ns;
    double dist = std::abs(xm - std::lround(xm / 0.6) * 0.6);
    if (dist < 0.5 * l) {
      const int DX = 3 * ne + 2 * s, DZ = DX + 1;
      const double mm[2][2] = {{h / 3, h / 6}, {h / 6, h / 3}};  // ∫N_i N_j
      for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) {
          add(W[i], W[j], kz * mm[i][j]);
          // axial foot displacement u + e θ
          add(U[i], U[j], kx * mm[i][j]);
          add(U[i], T[j], kx * e * mm[i][j]);
          add(T[i], U[j], kx * e * mm[i][j]);
          add(T[i], T[j], kx * e * e * mm[i][j]);
        }
        add(W[i], DZ, -kz * h / 2);
        add(DZ, W[i], -kz * h / 2);
        add(U[i], DX, -kx * h / 2);
        add(DX, U[i], -kx * h / 2);
        add(T[i], DX, -kx * e * h / 2);
        add(DX, T[i], -kx * e * h / 2);
      }
      add(DZ, DZ, kz * h);
      add(DX, DX, kx * h);
    }
  }
  for (int s = 0; s < ns; ++s) {
    add(3 * ne + 2 * s, 3 * ne + 2 * s, par.ballast_longitudinal.stiffness);
    add(3 * ne + 2 * s + 1, 3 * ne + 2 * s + 1, par.ballast_vertical.stiffness);
  }
  Eigen::SparseMatrix<double> K(n, n);
  K.setFromTriplets(t.begin(), t.end());
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  const int node = static_cast<int>(std::lround(x_load / h));
  f(3 * node + 1) = -kLoad;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(K);
  REQUIRE(solver.info() == Eigen::Success);
  return solver.solve(f)(3 * node + 1);
}

// Static crown flexibility (m/N) missing from the truncated basis: the free Timoshenko beam's
// exact harmonic flexibility (2/L)[1/(EIk⁴) + 1/(κGAk²)] summed over all n ≥ 1 (closed form via
// ζ(2), ζ(4)) minus what the kept modes carry, Σ U_w²/ω². The supports (≈1e8 N/m²) are
// negligible against EIk⁴ at the cut-off harmonics, so this is the truncation error of w.
double truncated_flexibility(const rail::CyclicRailBasis& b, const rail::TimoshenkoSection& sec) {
  const auto& p = sec.properties();
  const fe::IsotropicMaterial mat;
  const double EI = mat.youngs_modulus * p.i_vertical, kGA = p.shear_coefficient_vertical * mat.shear_modulus() * p.area;
  const double L = kLength, k1 = 2 * std::numbers::pi / L, pi = std::numbers::pi;
  double exact = (2 / L) * (pi * pi * pi * pi / 90 / (EI * std::pow(k1, 4)) + pi * pi / 6 / (kGA * k1 * k1));
  double kept = 0.0;
  const auto harm = b.pair_harmonics();
  const auto om = b.pair_omegas();
  for (int pr = 0; pr < b.pair_count(); ++pr)
    if (harm[static_cast<std::size_t>(pr)] > 0) kept += std::pow(b.pair_shapes()(2, pr), 2) / std::pow(om[static_cast<std::size_t>(pr)], 2);
  return exact - kept;
}

}  // namespace

TEST_CASE("supports: static deflection under 60 kN equals an FE beam on discrete supports, reactions sum to the load") {
  const auto sec = test::uic60_beam_section();
  const auto b = test::make_basis(sec, kLength, 6000.0);
  const support::SupportParameters par;
  const double tail = truncated_flexibility(*b, *sec) * kLoad;
  MESSAGE(b->mode_count() << " modes; truncation estimate of the deflection " << tail << " m");
  for (double x_load : {0.0, 0.3}) {
    const StaticResult m = modal_static(*b, par, x_load);
    const double ref = fe_static(*sec, par, x_load);
    MESSAGE(std::string(x_load == 0.0 ? "above sleeper" : "mid-span") << ": modal " << m.deflection << " m, FE beam " << ref
            << " m, difference " << m.deflection - ref << " m (" << (m.deflection - ref) / ref << ")");
    // modal truncation makes the model stiffer by ≈ the missing free-rail flexibility; allow 20 %
    // of it for the support coupling of the missing harmonics (the pad under the load stiffens
    // them a little), plus the FE error 2e-4·|w|. (At f_max = 12 kHz, 899 modes, the difference
    // is 1.04 / 0.995 × the tail estimate above sleeper / mid-span.)
    CHECK(std::abs(m.deflection - (ref + tail)) < 0.2 * tail + 2e-4 * std::abs(ref));
    // equilibrium: the n = 0 rigid translation is in the basis, so Σ pad = Σ ballast = load
    CHECK(m.pad_sum == doctest::Approx(-kLoad).epsilon(1e-9));
    CHECK(m.ballast_sum == doctest::Approx(-kLoad).epsilon(1e-9));
  }
  // above a sleeper the rail is stiffer than at mid-span
  CHECK(std::abs(modal_static(*b, par, 0.0).deflection) < std::abs(modal_static(*b, par, 0.3).deflection));
}

}  // namespace test_static_deflection
