// Verification: a constant vertical load moving at V on a continuously supported UIC60
// Timoshenko rail (cyclic moving frame, TrackSystem with SupportKind::continuous) against the
// analytic steady state of an infinite Timoshenko beam on a two-layer visco-elastic foundation
// (pad – smeared sleeper mass – ballast, paper Table 1 per rail seat divided by d), written
// independently of the modal code: a continuous Fourier integral over k with its own quadrature.
//
// Convention (material frame X, moving frame ξ = X − V t, load moving towards +X): fields
// ∝ exp(i(kX + ωt)). A steady field W(ξ) = (1/2π)∫Ŵ(k) e^{ikξ} dk = (1/2π)∫Ŵ e^{i(kX − kVt)} dk, so
// each wavenumber k oscillates at the material-frame (Doppler) frequency ω = −kV, and
//   W(ξ) = (1/2π) ∫ G(k, ω = −kV) P̂ e^{ikξ} dk,  G = [D(k, ω)⁻¹]_WW,  P̂ = −F (point load at ξ = 0).   (A1)
// G(−k) = conj G(k) (real parameters), so W(ξ) = −(F/π) ∫_0^∞ Re[G e^{ikξ}] dk.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <vector>

#include "model/fe/quadrature.hpp"
#include "model/system/track_system.hpp"
#include "solver/integrator.hpp"
#include "tests/support/support_test_setup.hpp"
#include "tests/support/track_steady_state.hpp"

namespace test_moving_load_analytic {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {

using cplx = std::complex<double>;
constexpr double pi = std::numbers::pi;
constexpr double asymptote_decay = 2.0;  // c of the subtracted tail G_as, 1/m (any c > 0 works)

// ---------------------------------------------------------------------------------------------
// Analytic model, per metre of track.
struct TwoLayerTrack {
  double bending = 0.0;         ///< EI_y, N m²
  double shear = 0.0;           ///< κ_z G A, N
  double axial = 0.0;           ///< EA, N
  double mass = 0.0;            ///< ρA, kg/m
  double rotary_inertia = 0.0;  ///< ρI_y, kg m
  double foot_offset = 0.0;     ///< e = z_foot − z_centroid, m (the pad acts on the foot bottom)
  support::SpringDamper pad_z, pad_x, ballast_z, ballast_x;  ///< per metre: N/m², N s/m²
  double sleeper_mass = 0.0;    ///< m_s/d, kg/m
  bool longitudinal = true;     ///< false: vertical pad only (the textbook two-layer model)
};

TwoLayerTrack table1_track(const rail::TimoshenkoSection& section, const support::SupportParameters& par, double bay) {
  const rail::BeamSectionProperties& p = section.properties();
  const fe::IsotropicMaterial mat;  // the section's own (default) material: E 2.1e11, ν 0.3, ρ 7850
  TwoLayerTrack t;
  t.bending = mat.youngs_modulus * p.i_vertical;
  t.shear = p.shear_coefficient_vertical * mat.shear_modulus() * p.area;
  t.axial = mat.youngs_modulus * p.area;
  t.mass = mat.density * p.area;
  t.rotary_inertia = mat.density * p.i_vertical;
  t.foot_offset = par.beam_foot_bottom_z - p.z_ref;
  auto per_metre = [bay](support::SpringDamper s) { return support::SpringDamper{s.stiffness / bay, s.damping / bay}; };
  t.pad_z = per_metre(par.pad_vertical);
  t.pad_x = per_metre(par.pad_longitudinal);
  t.ballast_z = per_metre(par.ballast_vertical);
  t.ballast_x = per_metre(par.ballast_longitudinal);
  t.sleeper_mass = par.sleeper_mass / bay;
  return t;
}

// Dynamic stiffness D(k, ω) of the beam + foundation for amplitudes (U, W, Θ, S_x, S_z) ∝
// exp(i(kX + ωt)): rail axial u, deflection w, section rotation θ_y, sleeper layer s_x, s_z.
// From the energy ½[EA u'² + EI θ'² + κGA (w' + θ)²] (shear strain γ = ikW + Θ), the rail
// inertia ρA(u, w), ρIθ, and the pad on the foot-bottom relative displacement (w − s_z,
// u + eθ − s_x), pad and ballast complex stiffness K + iωC (material rates: in the material
// frame every rate is just iω), the layer inertia −ω² m_s/d.
Eigen::MatrixXcd dynamic_stiffness(const TwoLayerTrack& t, double k, double omega) {
  enum { U, W, TH, SX, SZ };
  const cplx iw(0.0, omega);
  auto z = [&](support::SpringDamper s) { return cplx(s.stiffness) + iw * s.damping; };
  Eigen::Matrix<cplx, 5, 5> d = Eigen::Matrix<cplx, 5, 5>::Zero();
  const double w2 = omega * omega;
  d(U, U) = t.axial * k * k - w2 * t.mass;
  d(W, W) = t.shear * k * k - w2 * t.mass;
  d(W, TH) = cplx(0.0, -k * t.shear);  // conj(ik) κGA: from ∂/∂W̄ of ½κGA|ikW + Θ|²
  d(TH, W) = cplx(0.0, k * t.shear);
  d(TH, TH) = t.shear + t.bending * k * k - w2 * t.rotary_inertia;
  const cplx pz = z(t.pad_z);
  d(W, W) += pz;
  d(SZ, SZ) += pz;
  d(W, SZ) -= pz;
  d(SZ, W) -= pz;
  d(SZ, SZ) += z(t.ballast_z) - w2 * t.sleeper_mass;
  if (!t.longitudinal) {
    const int keep[3] = {W, TH, SZ};
    Eigen::MatrixXcd r(3, 3);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(i, j) = d(keep[i], keep[j]);
    return r;
  }
  const cplx px = z(t.pad_x);
  const Eigen::Matrix<double, 5, 1> g = (Eigen::Matrix<double, 5, 1>() << 1.0, 0.0, t.foot_offset, -1.0, 0.0).finished();
  d += px * (g * g.transpose()).cast<cplx>();
  d(SX, SX) += z(t.ballast_x) - w2 * t.sleeper_mass;
  return d;
}

// G(k) of (A1): W response to a unit vertical force, Doppler frequency ω = −kV
cplx compliance(const TwoLayerTrack& t, double k, double speed) {
  const Eigen::MatrixXcd d = dynamic_stiffness(t, k, -k * speed);
  const int w = t.longitudinal ? 1 : 0;
  Eigen::VectorXcd e = Eigen::VectorXcd::Zero(d.rows());
  e(w) = 1.0;
  return d.partialPivLu().solve(e)(w);
}

// composite Gauss–Legendre nodes on [a, b], panels of width ≤ h
struct Nodes {
  std::vector<double> k, weight;
};
Nodes composite_nodes(double a, double b, double h) {
  const auto& gl = fe::gauss_legendre(5);
  const int panels = std::max(1, static_cast<int>(std::ceil((b - a) / h)));
  const double hp = (b - a) / panels;
  Nodes n;
  for (int p = 0; p < panels; ++p)
    for (const auto& q : gl) {
      n.k.push_back(a + hp * (p + 0.5 * (q.s + 1.0)));
      n.weight.push_back(0.5 * hp * q.weight);
    }
  return n;
}

// Steady deflection (A1) at offsets r from the load (m), for load F (N, downwards).
// Full line: the 1/k² tail of G (shear, G → 1/(κ'k²), κ' = κGA − ρAV²) is subtracted as
// G_as = 1/(κ'(k² + c²)), whose transform is e^{−c|r|}/(2cκ') in closed form; the remainder
// decays like k⁻³ (damping, imaginary) and k⁻⁴, so cutting it at k_end = 1000 1/m leaves
// ≈ 1e-12 m (bounded in the static check, convergence checked by halving k_end and h).
struct AnalyticSteadyState {
  std::vector<double> full;  ///< ∫ over 0 ≤ k < ∞, m
  std::vector<double> kept;  ///< ∫ over 0 ≤ k ≤ k_cut only (what a basis ending at k_cut can represent), m
};
AnalyticSteadyState analytic_deflection(const TwoLayerTrack& t, double speed, double force, const std::vector<double>& r,
                                        double k_cut, double k_end = 1000.0, double h = 0.05) {
  const double kappa = t.shear - t.mass * speed * speed, c = asymptote_decay;
  AnalyticSteadyState out{std::vector<double>(r.size(), 0.0), std::vector<double>(r.size(), 0.0)};
  // panels split at k_cut so that both integrals are exact Gauss sums
  for (int part = 0; part < 2; ++part) {
    const Nodes nodes = part == 0 ? composite_nodes(0.0, k_cut, h) : composite_nodes(k_cut, k_end, h);
    for (std::size_t i = 0; i < nodes.k.size(); ++i) {
      const double k = nodes.k[i], wq = nodes.weight[i];
      const cplx g = compliance(t, k, speed);
      const double g_as = 1.0 / (kappa * (k * k + c * c));
      for (std::size_t j = 0; j < r.size(); ++j) {
        const cplx e = std::exp(cplx(0.0, k * r[j]));
        out.full[j] += -force / pi * wq * std::real((g - g_as) * e);
        if (part == 0) out.kept[j] += -force / pi * wq * std::real(g * e);
      }
    }
  }
  for (std::size_t j = 0; j < r.size(); ++j) out.full[j] += -force * std::exp(-c * std::abs(r[j])) / (2.0 * c * kappa);
  return out;
}

// Free (undamped, unsupported) Timoshenko bending branches at k: ω² (ascending) and |U_W|² of the
// ρA/ρI mass-normalised shapes. Real phase form K = [[s k², −s k], [−s k, EI k² + s]].
struct BeamBranches {
  double omega2[2];
  double w2[2];
};
BeamBranches free_beam(const TwoLayerTrack& t, double k) {
  Eigen::Matrix2d K, M;
  K << t.shear * k * k, -t.shear * k, -t.shear * k, t.bending * k * k + t.shear;
  M << t.mass, 0.0, 0.0, t.rotary_inertia;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> es(K, M);  // vᵀ M v = 1
  BeamBranches b{};
  for (int j = 0; j < 2; ++j) {
    b.omega2[j] = std::max(es.eigenvalues()(j), 0.0);
    b.w2[j] = es.eigenvectors()(0, j) * es.eigenvectors()(0, j);
  }
  return b;
}

// Static Timoshenko beam on a Winkler foundation k_f (closed form, the V = 0 sanity check):
// eliminating Θ, D_eff = EI k⁴/(1 + s k²) + k_f, s = EI/κGA, so with −λ² the roots in k² of
// EI k⁴ + k_f s k² + k_f,  (1/2π)∫(1 + s k²)e^{ikr}/(EI(k² + λ₁²)(k² + λ₂²)) dk
//   = [(1 − sλ₁²) e^{−λ₁|r|}/(2λ₁) − (1 − sλ₂²) e^{−λ₂|r|}/(2λ₂)] / (EI (λ₂² − λ₁²)).
double winkler_timoshenko_static(double ei, double kga, double kf, double force, double r) {
  const double s = ei / kga;
  const cplx disc = std::sqrt(cplx(kf * kf * s * s - 4.0 * ei * kf));
  const cplx l1sq = (kf * s + disc) / (2.0 * ei), l2sq = (kf * s - disc) / (2.0 * ei);
  const cplx l1 = std::sqrt(l1sq), l2 = std::sqrt(l2sq);  // principal roots: Re λ > 0
  const double a = std::abs(r);
  const cplx v = ((1.0 - s * l1sq) * std::exp(-l1 * a) / (2.0 * l1) - (1.0 - s * l2sq) * std::exp(-l2 * a) / (2.0 * l2)) / (ei * (l2sq - l1sq));
  return -force * v.real();
}

// Critical speed of the undamped track (vertical model): the load at speed V resonates where
// the Doppler line ω = kV touches a free-wave branch ω_j(k), so V_cr is the lowest local minimum
// of a phase velocity ω_j(k)/k. For Table 1 the lowest branch (rail and sleepers in phase on the
// ballast, 104 Hz cut-on) has no minimum: it bends over to the sleeper layer's k-independent
// resonance ω_s = √((k_p + k_b)/m_s) = 253 Hz before its bending stiffness can raise ω₁/k again,
// so ω₁/k falls monotonically to 0 (≈ 400 m/s at k = 2.5 1/m, the range of the one-layer estimate
// (4k_s EI/(m_r + m_s)²)^{1/4} = 409 m/s). Its crossing at k = ω_s/V exists at every speed; there
// the rail hardly moves and the sleeper resonance is damped at ζ ≈ 0.27. The minimum that exists
// is on branch 2 (rail on the pad): that is V_cr.
struct CriticalSpeed {
  double speed = 1e300, wavenumber = 0.0;
  int branch = -1;
};
CriticalSpeed critical_speed(const TwoLayerTrack& t) {
  auto phase_velocities = [&](double k) {
    Eigen::Matrix3d K, M;
    const double kp = t.pad_z.stiffness, kb = t.ballast_z.stiffness;
    K << t.shear * k * k + kp, -t.shear * k, -kp, -t.shear * k, t.bending * k * k + t.shear, 0.0, -kp, 0.0, kp + kb;
    M = Eigen::Vector3d(t.mass, t.rotary_inertia, t.sleeper_mass).asDiagonal();
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix3d> es(K, M, Eigen::EigenvaluesOnly);
    return Eigen::Vector3d(es.eigenvalues().cwiseMax(0.0).cwiseSqrt() / k);
  };
  CriticalSpeed best;
  const double dk = 0.005;
  for (int j = 0; j < 3; ++j)
    for (double k = 2 * dk; k < 60.0; k += dk) {
      const double c0 = phase_velocities(k - dk)(j), c1 = phase_velocities(k)(j), c2 = phase_velocities(k + dk)(j);
      if (!(c1 < c0 && c1 < c2)) continue;
      double a = k - dk, b = k + dk;  // golden-section refinement of the local minimum
      for (int it = 0; it < 60; ++it) {
        const double m1 = b - 0.618033988749895 * (b - a), m2 = a + 0.618033988749895 * (b - a);
        if (phase_velocities(m1)(j) < phase_velocities(m2)(j))
          b = m2;
        else
          a = m1;
      }
      const double km = 0.5 * (a + b), cm = phase_velocities(km)(j);
      if (cm < best.speed) best = {cm, km, j};
    }
  return best;
}

// ---------------------------------------------------------------------------------------------
// Modal side

// The rail's modal damping (loss factor 0.012) acts on the moving-frame q̇ (paper eq. 33,
// damping_on_material_rate = false), which is zero in the steady state: the analytic beam is
// undamped and all dissipation is in the pads and the ballast.
struct Setup {
  double window = 48.0, bay = 0.6, f_max = 10000.0, force = 60e3, load_x = 24.0;
  std::shared_ptr<rail::TimoshenkoSection> section = test::uic60_beam_section();
  support::SupportParameters supports;  // paper Table 1; sleeper_mass = track.sleeper.mass default 150 kg
  std::shared_ptr<rail::CyclicRailBasis> basis;
  Setup() { basis = test::make_basis(section, window, f_max); }
  system::TrackSystem track(double speed) const {
    system::TrackRailSetup rail;
    rail.kind = system::SupportKind::continuous;
    rail.basis = basis;
    rail.supports = supports;
    system::MovingPointLoad load;
    load.x = load_x;
    load.force = {0.0, 0.0, -force};
    return system::TrackSystem({rail}, speed, {load});
  }
};

// Continuous-k equivalents of the basis truncation: harmonic n is kept with a vertical bending
// branch j if ω_j(k_n) ≤ ω_max; the harmonic sum is the midpoint rule of (A1) with Δk = 2π/L,
// so "harmonics 0…n_j" corresponds to |k| ≤ (n_j + ½)Δk.
struct TruncationCut {
  double k_flexural = 0.0;  ///< branch 1 (flexural) kept below this
  double k_shear = 0.0;     ///< branch 2 (shear/rotation, cut-on √(κGA/ρI)) kept below this
};
TruncationCut truncation_cut(const TwoLayerTrack& t, double window, double f_max) {
  const double dk = 2 * pi / window, w2max = std::pow(2 * pi * f_max, 2);
  TruncationCut c;
  int last[2] = {-1, -1};
  for (int n = 0; n < 100000; ++n) {
    const BeamBranches b = free_beam(t, n * dk);
    for (int j = 0; j < 2; ++j)
      if (b.omega2[j] <= w2max) last[j] = n;
    if (b.omega2[0] > w2max) break;
  }
  c.k_flexural = (last[0] + 0.5) * dk;
  c.k_shear = last[1] < 0 ? 0.0 : (last[1] + 0.5) * dk;
  return c;
}

// Truncation estimate E(r) (sign: the deflection the basis misses; modal ≈ analytic − E):
//  (a) the wavenumbers the basis lacks entirely, |k| > k_flexural: W_full − W_kept, exact;
//  (b) in k_shear < |k| ≤ k_flexural the basis keeps the flexural branch only; the missing shear
//      branch (ω₂ > ω_max, foundation terms k_p/(ρA ω_max²) ≈ 0.2 % neglected) contributes its
//      quasi-static modal flexibility |U_W2|²/(ω₂² − k²V²).
struct TruncationEstimate {
  std::vector<double> total;         ///< E = (a) + (b), m
  std::vector<double> shear_branch;  ///< (b) alone, m
};
TruncationEstimate truncation_estimate(const TwoLayerTrack& t, const AnalyticSteadyState& a, const TruncationCut& cut, double speed,
                                       double force, const std::vector<double>& r) {
  TruncationEstimate e{std::vector<double>(r.size()), std::vector<double>(r.size(), 0.0)};
  for (std::size_t j = 0; j < r.size(); ++j) e.total[j] = a.full[j] - a.kept[j];
  if (cut.k_flexural > cut.k_shear) {
    const Nodes nodes = composite_nodes(cut.k_shear, cut.k_flexural, 0.05);
    for (std::size_t i = 0; i < nodes.k.size(); ++i) {
      const double k = nodes.k[i];
      const BeamBranches b = free_beam(t, k);
      const double g2 = b.w2[1] / (b.omega2[1] - k * k * speed * speed);
      for (std::size_t j = 0; j < r.size(); ++j) e.shear_branch[j] += -force / pi * nodes.weight[i] * g2 * std::cos(k * r[j]);
    }
  }
  for (std::size_t j = 0; j < r.size(); ++j) e.total[j] += e.shear_branch[j];
  return e;
}

std::vector<double> offsets() {  // ξ − x_load within ±3 m
  std::vector<double> r;
  for (int i = -30; i <= 30; ++i) r.push_back(0.1 * i);
  return r;
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

}  // namespace

TEST_CASE("moving load analytic: quadrature of the Fourier integral vs the closed-form static Timoshenko–Winkler beam") {
  const Setup s;
  TwoLayerTrack t = table1_track(*s.section, s.supports, s.bay);
  t.longitudinal = false;
  const double kf = 1.0 / (1.0 / t.pad_z.stiffness + 1.0 / t.ballast_z.stiffness);  // pad and ballast in series, static
  const std::vector<double> r = offsets();
  const AnalyticSteadyState a = analytic_deflection(t, 0.0, s.force, r, 50.0);
  double dev = 0.0;
  for (std::size_t j = 0; j < r.size(); ++j) dev = std::max(dev, std::abs(a.full[j] - winkler_timoshenko_static(t.bending, t.shear, kf, s.force, r[j])));
  const double w0 = winkler_timoshenko_static(t.bending, t.shear, kf, s.force, 0.0);
  // what the quadrature leaves out: the k⁻⁴ remainder of G − G_as beyond k_end = 1000 1/m,
  // G − G_as → (1/s + c² − k_f s/EI)/(κGA k⁴), s = EI/κGA, c = 2 1/m, integrated: (F/π)·that/(3k_end³)
  const double sh = t.bending / t.shear;
  const double k_end = 1000.0;
  const double tail = s.force / pi * (1.0 / sh + asymptote_decay * asymptote_decay - kf * sh / t.bending) / (t.shear * 3.0 * std::pow(k_end, 3));
  MESSAGE("static closed form under the load " << w0 << " m; Fourier quadrature max deviation over ±3 m " << dev
          << " m; k > 1000 1/m tail estimate " << tail << " m");
  // Gauss–Legendre on smooth panels (h = 0.05 1/m) is exact to round-off; the tail cut is what is left
  CHECK(dev < 1.5 * tail);
  CHECK(tail < 1e-8 * std::abs(w0));
}

TEST_CASE("moving load analytic: continuously supported Timoshenko rail reaches the analytic moving-load steady state") {
  const Setup s;
  const TwoLayerTrack t = table1_track(*s.section, s.supports, s.bay);
  const TruncationCut cut = truncation_cut(t, s.window, s.f_max);
  const CriticalSpeed vc = critical_speed(t);
  MESSAGE(s.basis->mode_count() << " modes; cut-offs: flexural k ≤ " << cut.k_flexural << " 1/m, shear branch k ≤ " << cut.k_shear
          << " 1/m; critical speed " << vc.speed << " m/s (" << vc.speed * 3.6 << " km/h) at k = " << vc.wavenumber << " 1/m, branch "
          << vc.branch + 1);
  const std::vector<double> r = offsets();
  const rail::RailPointProbe crown = s.basis->probe(0.0, 0.0);

  for (const double speed : {0.0, 300.0 / 3.6, 150.0}) {
    CAPTURE(speed);
    REQUIRE(speed < 0.8 * vc.speed);
    system::TrackSystem track = s.track(speed);
    const std::vector<double> y = test::moving_frame_steady_state(track);
    std::vector<double> modal(r.size());
    for (std::size_t j = 0; j < r.size(); ++j) modal[j] = track.displacement(0, crown, s.load_x + r[j], y.data()).z();

    const AnalyticSteadyState a = analytic_deflection(t, speed, s.force, r, cut.k_flexural);
    // quadrature convergence: half the range and twice the panel width
    const AnalyticSteadyState coarse = analytic_deflection(t, speed, s.force, r, cut.k_flexural, 500.0, 0.1);
    // window: the harmonic sum is the periodic sum Σ_m W(ξ + mL); the images are bounded by the
    // decayed analytic response at |ξ| ≥ L − 3 m
    const std::vector<double> far = analytic_deflection(t, speed, s.force, {-(s.window - 3.0), s.window - 3.0}, cut.k_flexural).full;
    const TruncationEstimate e = truncation_estimate(t, a, cut, speed, s.force, r);
    TwoLayerTrack vertical = t;
    vertical.longitudinal = false;
    const std::vector<double> a_vertical = analytic_deflection(vertical, speed, s.force, r, cut.k_flexural).full;

    double dev = 0.0, residual = 0.0, quad = 0.0, w_max = 0.0, r_max = 0.0, lon = 0.0, asym = 0.0, asym_modal = 0.0;
    for (std::size_t j = 0; j < r.size(); ++j) {
      const std::size_t m = r.size() - 1 - j;  // r[m] = −r[j]
      if (r[j] < 0.0 && std::abs(a.full[j] - a.full[m]) > std::abs(asym)) {
        asym = a.full[j] - a.full[m];
        asym_modal = modal[j] - modal[m];
      }
      dev = std::max(dev, std::abs(modal[j] - a.full[j]));
      residual = std::max(residual, std::abs(modal[j] - (a.full[j] - e.total[j])));
      quad = std::max(quad, std::abs(a.full[j] - coarse.full[j]));
      lon = std::max(lon, std::abs(a.full[j] - a_vertical[j]));
      if (std::abs(a.full[j]) > w_max) {
        w_max = std::abs(a.full[j]);
        r_max = r[j];
      }
    }
    const double images = 2.0 * max_abs(far), e_max = max_abs(e.total);
    const std::size_t j0 = r.size() / 2;
    MESSAGE("V = " << speed << " m/s: under the load modal " << modal[j0] << " m, analytic " << a.full[j0] << " m (max |w| "
            << w_max << " m at ξ = " << r_max << " m); max |modal − analytic| over ±3 m " << dev << " m; truncation estimate max "
            << e_max << " m (shear-branch part " << max_abs(e.shear_branch) << " m); max |modal − (analytic − estimate)| " << residual
            << " m; quadrature change " << quad << " m; window images < " << images << " m; longitudinal pad effect (analytic) " << lon
            << " m; largest trailing − leading asymmetry w(−|ξ|) − w(|ξ|): analytic " << asym << " m, modal " << asym_modal << " m");
    // k_end 1000 → 500 and h 0.05 → 0.1 1/m: 8× the k⁻⁴ tail (≈ 1e-12 m, see the static check)
    CHECK(quad < 1e-11);
    // Tolerance from theory, not tuned: the basis misses the deflection E(ξ) estimated above
    // (k beyond the last harmonic, shear branch above f_max), the cyclic window adds the periodic
    // images; 2× the estimate bounds the error of the estimate itself (midpoint-rule boundary
    // ±Δk/2, quasi-static treatment of the dropped shear branch).
    const double tolerance = 2.0 * e_max + images;
    CHECK(dev < tolerance);
    // The estimate itself is an approximation only in (b) (quasi-static dropped branch: foundation
    // terms ≈ k_p/(ρA ω_max²) = 0.2 % of (b) neglected) and in the ±Δk/2 midpoint boundary
    // (second order): the modal error must be explained by E to 1 % of E.
    CHECK(residual < 0.01 * e_max);
    // and the truncation never softens: the modal rail is the stiffer one under the load
    CHECK(std::abs(modal[j0]) < std::abs(a.full[j0]));
    // sign of the Doppler/convective terms: with damping the trailing side (ξ < 0) is the deeper
    // one, in both; the asymmetry exceeds twice the tolerance, so a mirrored profile (wrong sign
    // of ω = −kV or of the convective terms) would fail the comparison above
    if (speed > 0.0) {
      CHECK(asym < 0.0);
      CHECK(std::abs(asym) > 2.0 * tolerance);
      CHECK(std::abs(asym_modal - asym) < tolerance);
    }
  }
}

TEST_CASE("moving load analytic: time integration from the static state decays to the moving steady state") {
  // Coarser window and f_max than above (transient only; the comparison with the analytic
  // solution is the direct solve). The static (V = 0) state is not an equilibrium at V: the
  // convective terms (−2VD̃q̇, V²Ãq, −VC𝒟) change the response by 1 % under the load and 5 % at
  // ±1 m (the profile lags); the difference leaves as free waves damped by the pads/ballast and
  // the rail's modal damping.
  Setup s;
  s.f_max = 3000.0;
  s.basis = test::make_basis(s.section, s.window, s.f_max);
  const double speed = 300.0 / 3.6;
  system::TrackSystem moving = s.track(speed);
  system::TrackSystem resting = s.track(0.0);
  const std::vector<double> y_ss = test::moving_frame_steady_state(moving);
  std::vector<double> y = test::moving_frame_steady_state(resting);
  const rail::RailPointProbe crown = s.basis->probe(0.0, 0.0);
  const std::vector<double> r = {-1.0, 0.0, 1.0};
  auto deviation = [&](const std::vector<double>& state) {
    double d = 0.0;
    for (double x : r)
      d = std::max(d, std::abs(moving.displacement(0, crown, s.load_x + x, state.data()).z() -
                               moving.displacement(0, crown, s.load_x + x, y_ss.data()).z()));
    return d;
  };
  const double d0 = deviation(y), w_ss = moving.displacement(0, crown, s.load_x, y_ss.data()).z();
  solver::IntegratorOptions opt;
  opt.relative_tolerance = 1e-7;
  opt.absolute_tolerance = 1e-12;
  auto integ = solver::make_integrator(moving, opt, 0.0, y);
  std::vector<double> history;
  for (int i = 1; i <= 40; ++i) {
    integ->advance_to(i * 0.005, y);
    history.push_back(deviation(y));
  }
  std::ostringstream h;
  h << std::setprecision(3);
  for (std::size_t i = 1; i < history.size(); i += 2) h << " " << history[i];
  MESSAGE(s.basis->mode_count() << " modes; steady deflection under the load " << w_ss << " m; |w − w_ss| at t = 0: " << d0
          << " m; every 10 ms:" << h.str() << " m; " << integ->statistics().summary());
  // the start is a real transient (|Δw| ≈ 5 % of w at ±1 m)
  CHECK(d0 > 1e-2 * std::abs(w_ss));
  // measured envelope ≈ e^{−125 t} (1e-6 m at 10 ms → 1e-12 m at 120 ms), consistent with rail
  // waves that hardly load the pads and decay at the rail's ζω (0.012 · 2π · ~1.7 kHz); so after
  // 0.1 s (≥ 12 e-folds) the state is 1e-5 of the initial difference …
  CHECK(history[19] < 1e-5 * d0);
  // … and at 0.2 s it is the direct steady state to the integrator's tolerance (rtol · |w|)
  CHECK(history.back() < 10.0 * opt.relative_tolerance * std::abs(w_ss));
}

}  // namespace test_moving_load_analytic
