#pragma once
/// Rotating flexible wheelset in Eulerian modal coordinates (paper §2.1, eq. 1–4; derivation in
/// docs/wheelset.md). With u = Φ q the displacement at fixed spatial points and the material
/// velocity v = Ω e_Y × p + Φ q̇ + Ω Φ' q (Φ' = ∂Φ/∂θ in Cartesian components), Lagrange's
/// equations with mass-normalised modes give
///
///   q̈ + (2Ω G + D + C_s) q̇ + (Λ + Ω² (K_σ − A) + K_s) q = Ω² f + Q_g + Q_j + Pᵀ F_contact
///
///   G   = ∫ρ Φᵀ Φ' dV          gyroscopic (skew), the paper's Φᵀ V Φ
///   A   = ∫ρ Φ'ᵀ Φ' dV         convective/centrifugal softening, the paper's −Φᵀ(A − C)Φ
///   f   = ∫ρ Φ'ᵀ (e_Y × p) dV   centrifugal load, the paper's Φᵀ L (n = 0 radial modes only)
///   K_σ = stress stiffening by the centrifugal prestress (per Ω²); it cancels A exactly for
///         rigid-body motions, so that the rigid-body limit is the spinning rigid wheelset
///         (can be switched off to reproduce eq. 3 literally)
///   D   = η Λ^{1/2} modal damping with loss factor η; K_s, C_s the primary suspension.
/// In the harmonic basis ∂/∂θ maps cos nθ ↔ sin nθ, so G couples each cos/sin pair of the same
/// n (and, through the Coriolis term, shapes of the same n and symmetry); A and K_σ are block
/// diagonal per (n, symmetry, family). No allocation in evaluate_point.
#include <Eigen/Core>
#include <complex>
#include <memory>
#include <vector>

#include "model/wheelset/modal_basis.hpp"
#include "model/wheelset/section_locator.hpp"
#include "model/wheelset/wheelset_model.hpp"

namespace wtsim::wheelset {

struct FlexibleWheelsetOptions {
  double speed = 0.0;              ///< V, m/s (Ω = V / r0)
  double loss_factor = 0.0;        ///< modal loss factor η (modal damping η ω_k), 1
  bool stress_stiffening = true;   ///< include K_σ (recommended)
  WheelsetLoads loads{};
  PrimarySuspension suspension{};
  void validate() const;
};

class FlexibleWheelset final : public WheelsetModel {
 public:
  FlexibleWheelset(std::shared_ptr<const WheelsetModalBasis> basis, const FlexibleWheelsetOptions& options);

  [[nodiscard]] int dof_count() const override { return basis_->size(); }
  [[nodiscard]] std::string dof_name(int i) const override;
  [[nodiscard]] double spin_speed() const override { return omega_; }
  void evaluate_point(const SpatialPoint& p, PointKinematics& k) const override;
  void append_implicit_triplets(int q_offset, int v_offset, std::vector<system::Triplet>& out) const override;
  [[nodiscard]] const Eigen::VectorXd& constant_acceleration() const override { return constant_; }
  [[nodiscard]] double mass() const override { return mass_; }
  /// the rigid n = 0 torsional ("sin"), mirror-symmetric mode; −1 if the basis lacks it
  [[nodiscard]] int spin_coordinate() const override;
  /// the rotation about +Y per unit coordinate of the rigid rotation mode (mass-normalised:
  /// ±1/√I_p), which is also its acceleration per N m of axle torque
  [[nodiscard]] double spin_acceleration_per_torque() const override { return spin_rotation_; }

  [[nodiscard]] const WheelsetModalBasis& basis() const { return *basis_; }
  /// G (skew), A, K_σ (per Ω²), f (per Ω²) in modal coordinates.
  [[nodiscard]] const Eigen::MatrixXd& gyroscopic() const { return G_; }
  [[nodiscard]] const Eigen::MatrixXd& convective() const { return A_; }
  [[nodiscard]] const Eigen::MatrixXd& stress_stiffness() const { return Ks_; }
  [[nodiscard]] const Eigen::VectorXd& centrifugal_load() const { return f_; }
  /// K_eff and C_eff of the equation above (dense, for analysis and tests).
  [[nodiscard]] const Eigen::MatrixXd& effective_stiffness() const { return Keff_; }
  [[nodiscard]] const Eigen::MatrixXd& effective_damping() const { return Ceff_; }
  /// Polar and transverse moments of inertia from the same mesh, kg m².
  [[nodiscard]] double polar_inertia() const { return polar_; }
  [[nodiscard]] double transverse_inertia() const { return transverse_; }

 private:
  void compute_modal_integrals();
  void compute_spin_rotation();
  void compute_stress_stiffness();
  void compute_suspension_and_loads();

  std::shared_ptr<const WheelsetModalBasis> basis_;
  FlexibleWheelsetOptions options_;
  SectionLocator locator_;
  double omega_ = 0, mass_ = 0, polar_ = 0, transverse_ = 0;
  double spin_rotation_ = 0;  // rad about +Y per unit of the spin coordinate
  int max_harmonic_ = 0;
  Eigen::MatrixXd G_, A_, Ks_, Keff_, Ceff_;
  /// Shapes node-major: column = node, rows (R, T, Y) of every shape column (contiguous reads
  /// when interpolating at a point).
  Eigen::MatrixXd node_major_;
  Eigen::VectorXd f_, gravity_, constant_;
};

}  // namespace wtsim::wheelset
