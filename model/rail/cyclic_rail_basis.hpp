#pragma once
/// Modal basis of a free prismatic rail on a cyclic window, described in the frame moving with
/// the wheelset (x = X − V t), paper §2.2.1 eq. 5–26, 33.
///
/// 3D modes, for harmonic n (k_n = 2πn/L) and section mode j (ω_{n,j} = ω_j(k_n) ≤ ω_max):
///   cos family: u_x = a U_x sin(k_n x),   (u_y, u_z) = a (U_y, U_z) cos(k_n x)
///   sin family: u_x = −a U_x cos(k_n x),  (u_y, u_z) = a (U_y, U_z) sin(k_n x)
/// (the sin family is the cos family shifted by a quarter wavelength, so it has the same ω);
/// n = 0: all components constant, one family ("cos") only. a = √(2/L) (n ≥ 1) or √(1/L)
/// (n = 0) makes every mode mass-normalised, ∫ρ Φᵀ Φ dV = 1, given Uᵀ M U = 1.
///
/// Equation of motion (paper eq. 33) in modal coordinates q (order: n ascending, j ascending,
/// cos before sin):
///   q̈ + (C̃ − 2V D̃) q̇ + (K̃ − V² Ã) q = Q
/// K̃ = diag ω², C̃ = 2ζ√K̃ (eq. 25), and because ∂Φ^c/∂x = −k Φ^s, ∂Φ^s/∂x = k Φ^c, the
/// matrices D̃ = ∫ρ Φᵀ ∂Φ/∂x and Ã = ∫ρ ∂Φᵀ/∂x ∂Φ/∂x are 2×2 block diagonal per (n, j):
///   D̃ = [[0, k], [−k, 0]] (skew),  Ã = k² I (symmetric PSD).  Derivation: docs/rail.md.
/// Waves leaving the window re-enter at the other end (periodicity); the window must be long
/// enough for them to be damped out before they return.
#include <memory>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "model/rail/cyclic_window.hpp"
#include "model/rail/mode_count.hpp"
#include "model/rail/section_model.hpp"
#include "model/system/csc_matrix.hpp"

namespace wtsim::rail {

struct CyclicRailOptions {
  double length = 48.0;       ///< L, m (integer number of bays)
  double bay = 0.6;           ///< d, m
  double f_max = 10000.0;     ///< Hz, keep modes with f ≤ f_max (cut-off per harmonic)
  double loss_factor = 0.012; ///< ζ of the modal damping C̃ = 2ζ√K̃ (paper eq. 25)
  /// false (paper eq. 33): damping acts on q̇ of the moving frame. true: on the material rate
  /// q̇ − V D̃ q (adds the circulatory term V C̃ D̃ q; free waves then Doppler-shift exactly).
  bool damping_on_material_rate = false;
  long max_modes = 20000;     ///< refuse to build more modes than this (estimate checked first)
  int threads = 2;            ///< worker threads for the per-harmonic section solves
};

enum class ModeFamily { Cos = 0, Sin = 1 };

struct RailMode {
  int n = 0;                    ///< axial harmonic
  ModeFamily family = ModeFamily::Cos;
  int j = 0;                    ///< section mode index at k_n (0 = lowest)
  int pair = 0;                 ///< index of the (n, j) section shape
  double wavenumber = 0.0;      ///< k_n, 1/m
  double omega = 0.0;           ///< rad/s
  [[nodiscard]] double frequency_hz() const;
};

class RailPointProbe;

class CyclicRailBasis {
 public:
  /// Estimates the mode count first and throws std::invalid_argument (with the estimate) if it
  /// exceeds options.max_modes; then solves the section at every harmonic.
  CyclicRailBasis(std::shared_ptr<const SectionModel> section, const CyclicRailOptions& options);

  /// Restores a basis from plain arrays (e.g. read back from a modal cache), without solving:
  /// per (n, j) pair, in basis order, its harmonic n (non-decreasing), ω (rad/s) and its scaled
  /// section shape (column of pair_shapes, as returned by pair_shapes()). Throws
  /// std::invalid_argument on inconsistent sizes, order or values.
  CyclicRailBasis(std::shared_ptr<const SectionModel> section, const CyclicRailOptions& options,
                  const std::vector<int>& pair_harmonic, const std::vector<double>& pair_omega, Eigen::MatrixXd pair_shapes);

  [[nodiscard]] int mode_count() const { return static_cast<int>(modes_.size()); }
  [[nodiscard]] const std::vector<RailMode>& modes() const { return modes_; }
  [[nodiscard]] const CyclicWindow& window() const { return window_; }
  [[nodiscard]] const CyclicRailOptions& options() const { return options_; }
  [[nodiscard]] const SectionModel& section() const { return *section_; }
  [[nodiscard]] const ModeCountEstimate& estimate() const { return estimate_; }

  /// (n, j) section shapes, columns scaled by a (see above): dof_count × pair_count.
  [[nodiscard]] const Eigen::MatrixXd& pair_shapes() const { return pair_shapes_; }
  [[nodiscard]] int pair_count() const { return static_cast<int>(pair_shapes_.cols()); }
  [[nodiscard]] int pair_first_mode(int pair) const { return pair_first_mode_[static_cast<std::size_t>(pair)]; }
  /// harmonic n and ω (rad/s) of each pair: with pair_shapes() the complete serialisable state
  [[nodiscard]] std::vector<int> pair_harmonics() const;
  [[nodiscard]] std::vector<double> pair_omegas() const;

  [[nodiscard]] double modal_damping(int mode) const;  ///< C̃_ii = 2ζω_i, 1/s

  /// Section DOF values of 3D mode `mode` at axial position x (m): out has dof_count entries.
  void mode_dofs_at(int mode, double x, Eigen::Ref<Eigen::VectorXd> out) const;

  /// Modal D̃ (skew) and Ã (symmetric) as triplets (mode_count × mode_count).
  [[nodiscard]] std::vector<system::Triplet> convective_d_triplets() const;
  [[nodiscard]] std::vector<system::Triplet> convective_a_triplets() const;

  /// Implicit linear operator J of ẏ = J y + forces for y = [q; q̇] (2·mode_count entries, at
  /// rows/cols offset + ...): q̇ rows give identity, q̈ rows −(K̃ − V²Ã) q − (C̃ − 2VD̃) q̇
  /// (plus V C̃ D̃ q with damping_on_material_rate). speed V in m/s.
  [[nodiscard]] std::vector<system::Triplet> implicit_operator_triplets(double speed, int offset = 0) const;

  /// Point probe at section point (y, z), m, vectors in the axes turned by cant_angle (rad) from
  /// the section axes (see rail_point_probe.hpp).
  [[nodiscard]] RailPointProbe probe(double y, double z, double cant_angle = 0.0) const;

 private:
  void validate_options();
  /// fills modes_ / pair_first_mode_ from pair data (pair_shapes_ already set)
  void build_mode_list(const std::vector<int>& pair_harmonic, const std::vector<double>& pair_omega);

  std::shared_ptr<const SectionModel> section_;
  CyclicRailOptions options_;
  CyclicWindow window_;
  ModeCountEstimate estimate_;
  std::vector<RailMode> modes_;
  Eigen::MatrixXd pair_shapes_;
  std::vector<int> pair_first_mode_;
};

}  // namespace wtsim::rail
