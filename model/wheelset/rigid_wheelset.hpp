#pragma once
/// Rigid spinning wheelset with the DOF that matter for wheel–rail interaction:
///   q = [y (lateral, m), z (vertical, m), φ (roll about X, rad), ψ (yaw about Z, rad),
///        β (spin perturbation about Y, rad)]
/// Small rotations ϑ = (φ, β, ψ) about the centre; at a spatial point p the displacement is
/// u = (0, y, z) + ϑ × p and the material velocity (Eulerian, as for the flexible model)
/// v = u̇ + Ω ϑ × (e_Y × p). Equations of motion of an axisymmetric body spinning at Ω e_Y:
///   m ÿ = F_y,  m z̈ = F_z,  I_t φ̈ − I_p Ω ψ̇ = M_x,  I_t ψ̈ + I_p Ω φ̇ = M_z,  I_p β̈ = M_y
/// (gyroscopic roll–yaw coupling through the polar moment). Mass and inertias come from the
/// same section mesh as the flexible model.
#include "model/geometry/wheelset_section.hpp"
#include "model/wheelset/wheelset_model.hpp"

namespace wtsim::wheelset {

struct RigidWheelsetOptions {
  double speed = 0.0;  ///< V, m/s
  WheelsetLoads loads{};
  PrimarySuspension suspension{};
};

class RigidWheelset final : public WheelsetModel {
 public:
  enum Dof : int { lateral = 0, vertical = 1, roll = 2, yaw = 3, spin = 4, count = 5 };

  /// Mass properties from the section mesh (mirrored half-section).
  RigidWheelset(const geometry::WheelsetSection& section, const RigidWheelsetOptions& options);
  /// Explicit mass properties: mass kg, polar and transverse inertia kg m², r0 m, journal y m.
  RigidWheelset(double mass, double polar_inertia, double transverse_inertia, double nominal_radius,
                double journal_centre_y, const RigidWheelsetOptions& options);

  [[nodiscard]] int dof_count() const override { return count; }
  [[nodiscard]] std::string dof_name(int i) const override;
  [[nodiscard]] double spin_speed() const override { return omega_; }
  void evaluate_point(const SpatialPoint& p, PointKinematics& k) const override;
  void append_implicit_triplets(int q_offset, int v_offset, std::vector<system::Triplet>& out) const override;
  [[nodiscard]] const Eigen::VectorXd& constant_acceleration() const override { return constant_; }
  [[nodiscard]] double mass() const override { return mass_; }
  [[nodiscard]] int spin_coordinate() const override { return spin; }
  [[nodiscard]] double spin_acceleration_per_torque() const override { return 1.0 / polar_; }  // I_p β̈ = M_y + T
  [[nodiscard]] double polar_inertia() const { return polar_; }
  [[nodiscard]] double transverse_inertia() const { return transverse_; }
  /// Mass, stiffness and damping matrices (5×5) of M q̈ + C q̇ + K q = Q.
  [[nodiscard]] const Eigen::Matrix<double, 5, 5>& mass_matrix() const { return M_; }
  [[nodiscard]] const Eigen::Matrix<double, 5, 5>& damping_matrix() const { return C_; }
  [[nodiscard]] const Eigen::Matrix<double, 5, 5>& stiffness_matrix() const { return K_; }

 private:
  void build(const RigidWheelsetOptions& options);
  double mass_, polar_, transverse_, r0_, journal_y_, omega_ = 0;
  Eigen::Matrix<double, 5, 5> M_, C_, K_;
  Eigen::VectorXd constant_;
};

}  // namespace wtsim::wheelset
