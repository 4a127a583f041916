#pragma once
/// Frequency-domain linear corrugation growth model (Hempelmann–Knothe type; docs/growth.md
/// "Linear growth model"), built from wtsim's own linearised quantities at the operating point
/// of a passage: roughness r(X) = r̂ e^{ikX} at wavenumber k = 2π/λ, frequency ω = kV, gives
///
///   1. contact force fluctuation (track axes, on the wheel), with the contact tangent
///      dF = K u + C v + (∂F/∂δ) n_z r  (K = ∂F/∂u, C = ∂F/∂v, ∂F/∂δ = −K n; u = u_w − u_r,
///      v = v_w − v_r = iω u) and the receptances u_w = G_w F, u_r = −G_r F:
///        F̂ = [I − (K + iωC)(G_w + G_r)]⁻¹ (−K n n_z) r̂;
///      the normal force fluctuation ΔN = n·F̂, and through C the creep forces' feedback;
///   2. approach and creepage fluctuations Δδ = −n·û + n_z r̂, Δξ = x·v̂/V, Δη = y·v̂/V;
///   3. wear: the patch's quasi-steady wear-rate field d'(x, s) (m per m rolled) and its
///      derivatives ∂d'/∂p (p = δ, ξ, η) give the worn depth of the material point X passing
///      the patch, D(X, s) = ∫ d'(x, s; p((X − x)/V)) dx, so its fluctuation is
///        ΔD̂(k, s) = Σ_p [∫ ∂d'/∂p(x, s) e^{−ikx} dx] Δp̂
///      (the contact filter of the patch as it is, including where in the patch the wear falls);
///      the contact line sees Σ_s ω_s ΔD̂(k, s) with ω_s the worn-volume weights of the growth
///      loop's contact-line average (model/wear/roughness_update.hpp);
///   4. growth: r_{g+1}(k) = r_g(k) − N H(k) r_g(k) per N axles with H = ΔD̂_line / r̂, so the
///      level grows by −(20/ln 10) Re H per axle (dB), reported per 10⁵ axles.
/// Quasi-steady in the tangential problem, as the time-domain FASTSIM is (no Kalker transient);
/// what the model leaves out is listed in docs/growth.md.
#include <complex>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace wtsim::wear {

/// Wear-rate field of the patch on a local grid around the contact point (x along the rolling
/// direction, relative to the contact point; s columns = the growth grid's lateral cells), at the
/// operating point and its derivatives with respect to the approach and the creepages.
struct PatchWearSensitivity {
  std::vector<double> x;           ///< m, cell centres along x (relative to the contact point)
  double dx = 0.0;                 ///< m
  std::size_t ns = 0;              ///< lateral columns
  std::vector<double> rate;        ///< d'(x, s), m m-1, row-major [i_x][j_s]
  std::vector<double> d_approach;      ///< ∂d'/∂δ, m m-1 per m of approach
  std::vector<double> d_longitudinal;  ///< ∂d'/∂ξ, m m-1 per unit creepage
  std::vector<double> d_lateral;       ///< ∂d'/∂η, m m-1 per unit creepage
};

/// The contact tangent at the operating point (WheelRailCoupling::linearise_force) and frame.
struct LinearContact {
  Eigen::Matrix3d stiffness = Eigen::Matrix3d::Zero();  ///< ∂F/∂u, N m-1 (track axes)
  Eigen::Matrix3d damping = Eigen::Matrix3d::Zero();    ///< ∂F/∂v, N s m-1
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();          ///< n (rail → wheel), track axes
  Eigen::Vector3d longitudinal = Eigen::Vector3d::UnitX();    ///< contact x, track axes
  Eigen::Vector3d lateral = Eigen::Vector3d::UnitY();         ///< contact y, track axes
  double speed = 0.0;                                         ///< V, m s-1
};

/// Responses per unit roughness amplitude at one wavelength (complex amplitudes of e^{ikX}).
struct LinearGrowthPoint {
  double wavelength = 0.0;                      ///< m
  double frequency = 0.0;                       ///< Hz, V/λ
  std::complex<double> normal_force;            ///< ΔN / r, N m-1
  std::complex<double> approach;                ///< Δδ / r, 1
  std::complex<double> longitudinal_creepage;   ///< Δξ / r, m-1
  std::complex<double> lateral_creepage;        ///< Δη / r, m-1
  std::complex<double> wear_from_approach;      ///< contact-line depth per axle per unit r through Δδ, 1
  std::complex<double> wear_from_longitudinal;  ///< … through Δξ, 1
  std::complex<double> wear_from_lateral;       ///< … through Δη, 1
  std::complex<double> transfer;                ///< H = ΔD_line / r per axle (the sum), 1
  double growth_rate = 0.0;                     ///< dB per 1e5 axles, −(20/ln 10) 1e5 Re H
};

/// Contact-line weights ω_s (Σ = 1) of the lateral columns: the worn volume of each column at
/// the operating point (the loop's lateral_weight after a generation of this wear). Throws
/// std::runtime_error if the patch does not wear.
std::vector<double> lateral_weights(const PatchWearSensitivity& p);

/// ∫ Σ_s ω_s f(x, s) e^{−ikx} dx for one of the fields of p (m per unit input), k in rad m-1.
std::complex<double> line_filter(const PatchWearSensitivity& p, const std::vector<double>& weights,
                                 const std::vector<double>& field, double wavenumber);

/// The chain 1–4 at one wavelength (m, > 0) with the wheel and rail point receptance matrices
/// G_w, G_r (m N-1, track axes) at ω = 2πV/λ.
LinearGrowthPoint linear_growth_point(const LinearContact& contact, const PatchWearSensitivity& wear,
                                      const std::vector<double>& weights, const Eigen::Matrix3cd& wheel_receptance,
                                      const Eigen::Matrix3cd& rail_receptance, double wavelength);

/// Level change in dB per 1e5 axles for the per-axle transfer H: infinitesimal rate
/// −(20/ln 10)·1e5·Re H (axles = 0) or the finite step of `axles` axles, 20 log10|1 − N H|·1e5/N.
double growth_rate_db(std::complex<double> transfer, double axles = 0.0);

/// Mean of the complex responses over points (e.g. positions in the sleeper bay): the wear of a
/// section spanning whole bays at wavenumber k is the mean of the local responses.
LinearGrowthPoint mean_point(const std::vector<LinearGrowthPoint>& points);

}  // namespace wtsim::wear
