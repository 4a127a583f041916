// Convergence of the rail receptance at the contact point with the modal truncation f_max
// (issue #8, docs/verification.md "Convergence with f_max").
//
// The modes above f_max respond quasi-statically to the contact force, so what truncation drops
// from the point receptance at frequencies well below f_max is their residual flexibility
//   E(ω_c) = Σ_{ω_m > ω_c} Φ_m(p)² / ω_m²,   ω_c = 2π f_max.
// On the cyclic window Σ_n (2/L)(…) → (1/π) ∫ dk, and for a branch with ω = c k whose static
// flexibility per harmonic is 1/(S k²) (S = κGA for shear, GJ/lever² for torsion):
//   E ≈ (1/π) ∫_{ω_c/c}^∞ dk / (S k²) = c / (π S ω_c) = 1 / (π ρA c ω_c)   (shear, ρA c² = κGA)
// so E ∝ f_max^(−1) (Euler–Bernoulli bending alone, ω ∝ k², would give f_max^(−3/2)).
//
// The test: Timoshenko UIC60 rail, 24 m window, crown point. E(f_max) = R_full − R_trunc with
// R_trunc the basis' own modal sum (probe values / ω², harmonics n ≥ 1) and R_full the exact static
// flexibility of the same beam harmonic by harmonic, summed in closed form (ζ(2), ζ(4)):
//   Σ_{n≥1} (2/L) / k_n² = L/12,   Σ_{n≥1} (2/L) / k_n⁴ = L³/720.
// Tolerance (derived, not fitted): per branch part, (i) the pre-asymptotic bending correction —
// the lower Timoshenko branch is ω² = c²k²[1 − ω_0²/((c_b² − c²)k²) + …] with ω_0² = c²/r_g²,
// c_b² = E/ρ, r_g² = I/A, so the cut wavenumber and the dropped flexibility move by
// ε = c²/((c_b² − c²) r_g² k_c²) relative (torsion, ω = c_t k exactly: 0); (ii) the sum over
// harmonics vs the integral: the cut falls anywhere within one spacing Δk = 2π/L, Δk/k_c.
// |E/E_theory − 1| ≤ Σ_parts w_part (ε_part + Δk/k_c,part), w_part = part share of E_theory,
// and the local order between rungs then lies within 1 ± ln((1 + tol_i)/(1 − tol_j))/ln(f_j/f_i).
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include <Eigen/Dense>

#include "model/rail/cyclic_rail_basis.hpp"
#include "model/rail/rail_point_probe.hpp"
#include "model/rail/timoshenko_section.hpp"
#include "tests/rail/uic60_beam_properties.hpp"

namespace test_fmax_convergence {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {

constexpr double pi = std::numbers::pi;

struct BranchPart {
  double weight_flexibility;  // c / (π S), m/N · rad/s: E_part = weight_flexibility / ω_c
  double speed;               // c, m/s
  double bending_ratio;       // c² / ((c_b² − c²) r_g²), 1/m² (0 for torsion): ε = bending_ratio / k_c²
};

}  // namespace

TEST_CASE("f_max convergence: residual flexibility of the truncated Timoshenko rail at the crown falls as 1/f_max") {
  auto props = test::uic60_beam_properties();
  props.z_ref = -0.172 + 0.0809;  // crown at z = 0, centroid 80.9 mm above the foot
  const fe::IsotropicMaterial mat{};
  const auto section = std::make_shared<rail::TimoshenkoSection>(props, mat);
  const double length = 24.0, e = mat.youngs_modulus, g = mat.shear_modulus(), rho = mat.density;
  const double a = props.area, lever = -props.z_ref;  // crown above the centroid, m
  const double ip = props.i_vertical + props.i_lateral;
  const double ks_z = props.shear_coefficient_vertical * g * a, ks_y = props.shear_coefficient_lateral * g * a;
  const double gj = g * props.torsion_constant;

  // exact static flexibility at the crown (x = 0) of the cyclic beam without its mean (n = 0):
  // vertical w (the crown is on the centroid line, no torsion), lateral v − lever·φ
  const double r_full_v = length / (12 * ks_z) + std::pow(length, 3) / (720 * e * props.i_vertical);
  const double r_full_l = length / (12 * ks_y) + std::pow(length, 3) / (720 * e * props.i_lateral) +
                          lever * lever * length / (12 * gj);
  // … cross-checked against the section's own K(k) at a few harmonics (dense 6×6 solve)
  {
    const auto interp = section->interpolate(0.0, 0.0);
    for (double k : {0.26, 3.0, 40.0}) {
      const Eigen::MatrixXd kk = Eigen::MatrixXd(section->stiffness_matrix(k));
      for (int c : {1, 2}) {
        Eigen::VectorXd f = Eigen::VectorXd::Zero(6);
        for (auto [dof, wgt] : interp.terms[std::size_t(c)]) f[dof] += wgt;
        const double flex = f.dot(kk.ldlt().solve(f));
        const double ref = c == 2 ? 1 / (ks_z * k * k) + 1 / (e * props.i_vertical * std::pow(k, 4))
                                  : 1 / (ks_y * k * k) + 1 / (e * props.i_lateral * std::pow(k, 4)) + lever * lever / (gj * k * k);
        CHECK(flex == doctest::Approx(ref).epsilon(1e-10));
      }
    }
  }

  // asymptotic theory: vertical = shear branch; lateral = shear branch + torsion through the lever
  const double cb2 = e / rho;
  auto shear = [&](double s, double i) {
    const double c = std::sqrt(s / (rho * a));
    return BranchPart{c / (pi * s), c, c * c / ((cb2 - c * c) * (i / a))};
  };
  const double c_t = std::sqrt(gj / (rho * ip));
  const std::vector<BranchPart> vertical{shear(ks_z, props.i_vertical)};
  const std::vector<BranchPart> lateral{shear(ks_y, props.i_lateral), {lever * lever * c_t / (pi * gj), c_t, 0.0}};
  const double dk = 2 * pi / length;
  auto theory = [&](const std::vector<BranchPart>& parts, double wc, double& tol) {
    double sum = 0.0;
    for (const auto& p : parts) sum += p.weight_flexibility / wc;
    tol = 0.0;
    for (const auto& p : parts) {
      const double kc = wc / p.speed;
      tol += (p.weight_flexibility / wc / sum) * (p.bending_ratio / (kc * kc) + dk / kc);
    }
    return sum;
  };

  const std::vector<double> f_max{6000.0, 12000.0, 24000.0, 48000.0};  // Hz
  std::vector<double> err_v, err_l, tol_v, tol_l;
  for (double f : f_max) {
    rail::CyclicRailOptions o;
    o.length = length;
    o.bay = 0.6;
    o.f_max = f;
    const rail::CyclicRailBasis basis(section, o);
    const auto probe = basis.probe(0.0, 0.0);
    std::vector<double> phi(std::size_t(3 * basis.mode_count()));
    probe.mode_values(0.0, phi);
    double r_v = 0.0, r_l = 0.0;  // truncated modal static flexibility, harmonics n ≥ 1
    for (int m = 0; m < basis.mode_count(); ++m) {
      const auto& mode = basis.modes()[std::size_t(m)];
      if (mode.n == 0) continue;
      const double w2 = mode.omega * mode.omega;
      r_l += phi[std::size_t(3 * m + 1)] * phi[std::size_t(3 * m + 1)] / w2;
      r_v += phi[std::size_t(3 * m + 2)] * phi[std::size_t(3 * m + 2)] / w2;
    }
    const double wc = 2 * pi * f;
    double tv = 0, tl = 0;
    const double th_v = theory(vertical, wc, tv), th_l = theory(lateral, wc, tl);
    err_v.push_back(r_full_v - r_v);
    err_l.push_back(r_full_l - r_l);
    tol_v.push_back(tv);
    tol_l.push_back(tl);
    MESSAGE("f_max " << f << " Hz, " << basis.mode_count() << " modes: residual vertical " << err_v.back() << " m/N (theory "
                     << th_v << ", ratio " << err_v.back() / th_v << ", bound ±" << tv << "), lateral " << err_l.back()
                     << " m/N (theory " << th_l << ", ratio " << err_l.back() / th_l << ", bound ±" << tl << ")");
    CHECK(std::abs(err_v.back() / th_v - 1) <= tv);
    CHECK(std::abs(err_l.back() / th_l - 1) <= tl);
  }
  for (std::size_t i = 0; i + 1 < f_max.size(); ++i) {
    const double span = std::log(f_max[i + 1] / f_max[i]);
    const double p_v = std::log(err_v[i] / err_v[i + 1]) / span, p_l = std::log(err_l[i] / err_l[i + 1]) / span;
    const double d_v = std::log((1 + std::max(tol_v[i], tol_v[i + 1])) / (1 - std::max(tol_v[i], tol_v[i + 1]))) / span;
    const double d_l = std::log((1 + std::max(tol_l[i], tol_l[i + 1])) / (1 - std::max(tol_l[i], tol_l[i + 1]))) / span;
    MESSAGE("order " << f_max[i] << " -> " << f_max[i + 1] << " Hz: vertical " << p_v << " (1 ± " << d_v << "), lateral "
                     << p_l << " (1 ± " << d_l << ")");
    CHECK(p_v >= 1 - d_v);
    CHECK(p_v <= 1 + d_v);
    CHECK(p_l >= 1 - d_l);
    CHECK(p_l <= 1 + d_l);
  }
}

}  // namespace test_fmax_convergence
