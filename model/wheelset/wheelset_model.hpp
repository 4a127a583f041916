#pragma once
/// Interface shared by the rigid and the flexible rotating wheelset (DESIGN.md §3.3).
///
/// Frames: track axes X (travel), Y (lateral, +left), Z (up), origin at the wheelset centre.
/// A point of the wheelset is given by cylindrical coordinates about the axle (r, y, θ) fixed
/// in space (Eulerian): X = r sin θ, Y = y, Z = r cos θ, so θ = 0 is the top, θ = π the bottom
/// (the nominal contact point) and θ increases in the sense of rolling (spin vector Ω e_Y with
/// Ω = V / r0 > 0 for travel toward +X).
///
/// Generalized coordinates q (dof_count()); the state of the system is y = [q; q̇]. With the
/// Eulerian description the displacement at a fixed spatial point p is u = P(p) q and the
/// *material* velocity of the particle there (without the rigid spin Ω e_Y × p) is
///   v = P(p) q̇ + Ω P'(p) q,   P' = ∂P/∂θ (Cartesian components, along the rotation).
/// Point forces F at p enter as generalized forces Pᵀ F.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "model/system/csc_matrix.hpp"

namespace wtsim::wheelset {

/// A point fixed in space, given in cylindrical coordinates about the axle.
struct SpatialPoint {
  double r;      ///< distance from the axle axis, m
  double y;      ///< lateral coordinate from the mid-plane, m (+ left)
  double theta;  ///< angle from the top (+Z) toward +X, rad
};

/// Constant loads (paper §2: sprung masses are not modelled, their weight is).
struct WheelsetLoads {
  double axle_load = 120e3;  ///< total vertical load of the wheelset on the rails, N (paper Table 1)
  double gravity = 9.81;     ///< m/s²
  /// The wheelset weight acts as a body force; the rest of the axle load (the sprung load)
  /// acts downward at the two journal centres, half each. Throws if axle_load < weight.
  void validate(double wheelset_mass) const;
};

/// Optional primary suspension: springs and dampers from each journal centre (the axis point;
/// for a hollow axle the mean motion of the bore circle) to a fixed bogie frame (per journal,
/// in track axes). All zero = no suspension.
struct PrimarySuspension {
  double longitudinal_stiffness = 0;  ///< k_x per journal, N/m
  double lateral_stiffness = 0;       ///< k_y per journal, N/m
  double vertical_stiffness = 0;      ///< k_z per journal, N/m
  double longitudinal_damping = 0;    ///< c_x per journal, N s/m
  double lateral_damping = 0;         ///< c_y per journal, N s/m
  double vertical_damping = 0;        ///< c_z per journal, N s/m
  void validate() const;
};

/// Kinematics of one spatial point, filled by WheelsetModel::evaluate_point without allocation
/// (construct with the model's dof_count()).
class PointKinematics {
 public:
  explicit PointKinematics(int dof_count);
  /// u = P q, m (track axes X, Y, Z).
  [[nodiscard]] Eigen::Vector3d displacement(const double* q) const;
  /// v = P q̇ + Ω P' q, m/s.
  [[nodiscard]] Eigen::Vector3d material_velocity(const double* q, const double* qdot, double spin_speed) const;
  /// Q += Pᵀ F (generalized forces of a point force F in track axes, N).
  void add_generalized_force(const Eigen::Vector3d& F, double* Q) const;
  /// q̈ += M⁻¹ Pᵀ F (for the flexible model M = I).
  void add_acceleration(const Eigen::Vector3d& F, double* qddot) const;

  Eigen::Matrix<double, 3, Eigen::Dynamic> P;        ///< displacement map, m per unit q
  Eigen::Matrix<double, 3, Eigen::Dynamic> P_theta;  ///< ∂P/∂θ, m per unit q
  Eigen::VectorXd inverse_mass;                      ///< diagonal of M⁻¹
  Eigen::VectorXd workspace;                         ///< scratch for the model (3 × dof_count)
};

class WheelsetModel {
 public:
  virtual ~WheelsetModel() = default;
  [[nodiscard]] virtual int dof_count() const = 0;
  [[nodiscard]] virtual std::string dof_name(int i) const = 0;
  /// Ω = V / r0, rad/s.
  [[nodiscard]] virtual double spin_speed() const = 0;
  /// Fills k for the point p (no allocation). Throws std::out_of_range outside the body.
  virtual void evaluate_point(const SpatialPoint& p, PointKinematics& k) const = 0;
  /// Appends the linear constant operator of ẏ = J y for this subsystem, with its coordinates q
  /// at state indices q_offset… and its velocities at v_offset…:
  ///   rows q: q̇;   rows q̇: −M⁻¹ K_eff q − M⁻¹ C_eff q̇.
  virtual void append_implicit_triplets(int q_offset, int v_offset, std::vector<system::Triplet>& out) const = 0;
  /// Constant part of q̈ (M⁻¹ × constant generalized forces: weight, sprung load at the
  /// journals, centrifugal load), length dof_count().
  [[nodiscard]] virtual const Eigen::VectorXd& constant_acceleration() const = 0;
  /// Total mass, kg.
  [[nodiscard]] virtual double mass() const = 0;
  /// Index of the coordinate of the rigid rotation about the axle (the spin perturbation), whose
  /// steady rate the rolling start solves for; −1 if the model has none.
  [[nodiscard]] virtual int spin_coordinate() const = 0;
  /// Acceleration of the spin coordinate per N m of torque about +Y on the axle (its generalised
  /// force per unit torque over its mass): 1/I_p for the rigid spin angle, the rotation per unit
  /// coordinate of the mass-normalised rigid rotation mode for the flexible basis; 0 without one.
  [[nodiscard]] virtual double spin_acceleration_per_torque() const = 0;
};

/// Cartesian (track axes) unit vectors of the cylindrical basis at angle θ.
Eigen::Vector3d radial_direction(double theta);
Eigen::Vector3d circumferential_direction(double theta);

}  // namespace wtsim::wheelset
