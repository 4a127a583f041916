#pragma once
/// One wheel–rail contact of the coupled model (paper §2.3, DESIGN.md §3.4): from the state of
/// the wheelset and the track to the contact forces, and back as generalized forces.
///
/// Per evaluation:
///  1. relative lateral displacement Δy = (wheel centre lateral motion: mean of the tape-circle
///     points at the top and bottom, so that roll does not count) − (rail crown lateral motion);
///     the deformation does not move the contact point (the paper's approximation);
///  2. contact geometry table at Δy → contact point on the wheel profile (wheel_y) and on the
///     rail head (rail_y), contact angle γ, rolling radius, gap for EKP, curvatures for Hertz;
///  3. wheel and rail surface points at the contact (linear interpolation between precomputed
///     points across the tread / head): displacement u and material velocity v, including the
///     rigid rolling parts (wheel Ω e_Y × p, rail −V e_X) and the convective terms;
///  4. normal approach δ = n·(u_g − (u_w − u_r)) + r n_z, where u_g(Δy) is the relative wheel
///     displacement of the rigid contact configuration (rigid_contact_path.hpp: the wheel slides
///     along the tangent plane, so δ is stationary in Δy and N n is the gradient of the contact
///     energy) and r the roughness at X = V t (positive = material on the rail);
///  5. normal problem (EKP or Hertz) at δ; contact reference (contact_reference.hpp): the
///     geometric point ("point", the paper's) or the pressure resultant over the patch ("patch":
///     normal γ_ref, centre of pressure s_ref); the wheel and rail points, the rolling radius and
///     the contact frame move to the reference; creepages there from v_w − v_r and the wheel spin
///     plus the elastic rotation rates of the two surfaces about the normal (creepage.hpp);
///     FASTSIM with the spin pole at s_ref → force F on the wheel, in track axes, −F on the rail;
///  6. the lateral gradient of the contact energy U(δ, Δy) (not in the paper; docs/model.md):
///     F_Δy = −dU/dΔy at fixed modal state, in four parts, each an output: the contact
///     stiffness at the moving contact point (contact_potential_gradient.hpp) and, through δ,
///     the elastic displacement gradients of the wheel and of the rail sampled at contact points
///     that move with Δy (probe grid differences), and the turning normal plus the roughness
///     band. Applied where Δy is measured: F_Δy e_Y on the wheel, half at each tape-circle
///     reference point, −F_Δy e_Y on the rail at the crown probe;
///  7. the spin moment M_z about the normal, on the wheel and (−M_z) on the rail, as a couple of
///     longitudinal forces ±M_z/Δ between the two probe-grid points around the reference
///     (spacing Δ along the tangent): its generalized force is M_z times the rotation about n of
///     the surface neighbourhood, −∂u_x/∂y (for a rigid body exactly ω·n).
/// Not included: wheelset yaw in the EKP patch shape (yaw = 0). The rail section is canted like
/// the profile of the contact table (TrackRailSetup::cant_angle): the head points are section
/// points, their vectors in track axes.
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "model/contact/contact_geometry_table.hpp"
#include "model/contact/contact_reference.hpp"
#include "model/contact/contact_solver.hpp"
#include "model/contact/creepage.hpp"
#include "model/contact/strip_law_energy.hpp"
#include "model/excitation/roughness.hpp"
#include "model/geometry/profile_curve.hpp"
#include "model/system/contact_potential_gradient.hpp"
#include "model/system/railhead_probes.hpp"
#include "model/system/rigid_contact_path.hpp"
#include "model/system/track_system.hpp"
#include "model/wheelset/packed_point_map.hpp"
#include "model/wheelset/wheelset_model.hpp"

namespace wtsim::system {

enum class NormalContactModel { hertz, ekp };

/// Roughness acting over part of the head width only (e.g. a corrugation band): weight 1 for
/// |rail_y − centre| ≤ half_width, a cosine taper of `taper` m outside, 0 beyond. width ≤ 0: everywhere.
struct RoughnessLateralExtent {
  double centre = 0.0;  ///< m, rail profile coordinate (crown = 0, + toward the field side)
  double width = 0.0;   ///< m, 0 = whole head
  double taper = 2e-3;  ///< m
  [[nodiscard]] double weight(double rail_y) const;
  [[nodiscard]] double weight_slope(double rail_y) const;  ///< d weight / d rail_y, 1/m
};

struct WheelRailCouplingSettings {
  contact::WheelSide side = contact::WheelSide::left;
  int rail = 0;                ///< rail index in the TrackSystem
  NormalContactModel normal = NormalContactModel::ekp;
  bool tangential = true;      ///< false: creep forces are dropped (frictionless contact)
  /// the lateral potential force −dU/dΔy (energy-consistent coupling); false: the paper's
  /// coupling (N n and creep forces only), whose energy is not conserved
  bool lateral_potential_force = false;
  /// normal, reference point and spin at the geometric point or from the patch resultant (step 5)
  contact::ContactReference reference = contact::ContactReference::patch;
  /// the normal force and the lateral potential force from the strip-law energy U(δ, Δy)
  /// (strip_law_energy.hpp; always both: they are −∇U, applied at the geometric point) instead of
  /// the normal model's N; the normal model then supplies the patch shape (scaled) for FASTSIM
  bool strip_law_energy = false;
  double strip_law_calibration_load = 0.0;  ///< N, normal load at which the strip law matches the normal model at Δy = 0
  contact::ContactSolverSettings solver;
  double friction_coefficient = 0.3;
  double speed = 0.0;          ///< V, m/s
  double contact_x = 0.0;      ///< moving-frame x of the wheelset centre on the rail, m
  std::size_t wheelset_q_offset = 0, wheelset_v_offset = 0;  ///< wheelset state blocks
  double grid_step = 1e-3;     ///< m, spacing of the precomputed points across tread and head (probe grid)
  RoughnessLateralExtent roughness_extent;
};

/// Everything one evaluation computed (for outputs and tests). Forces on the wheel.
struct WheelRailContactState {
  double lateral_shift = 0;     ///< Δy, m
  double approach = 0;          ///< δ, m
  double roughness = 0;         ///< r at the contact (weighted), m
  double contact_angle = 0;     ///< γ_ref, rad: the normal of the forces and creepages (reference)
  double geometric_contact_angle = 0;  ///< γ of the table's geometric contact point, rad
  double reference_offset = 0;  ///< s_ref, m: reference point from the geometric point along the tangent (+ field side)
  double rolling_radius = 0;    ///< m, at the reference point
  double wheel_y = 0, rail_y = 0, track_y = 0;  ///< m, reference point (wheel profile, rail profile, track Y)
  contact::Creepages creepages{};
  double normal_force = 0, longitudinal_force = 0, lateral_force = 0;  ///< N, contact frame (N, Fx, Fy)
  double spin_moment = 0;       ///< N m
  /// N on the wheel, track axes: the contact force (N, Fx, Fy rotated) plus the lateral
  /// potential force F_Δy along Y (the total force between wheel and rail).
  Eigen::Vector3d force_track = Eigen::Vector3d::Zero();
  /// F_Δy = −dU/dΔy, N on the wheel along track Y (step 6 above; included in force_track.y()).
  double potential_lateral_force = 0;
  /// The parts of F_Δy, N (sum = potential_lateral_force): −∂U/∂Δy|_δ (contact stiffness),
  /// −N ∂δ/∂Δy through the rail's and the wheel's elastic displacement gradient along the
  /// profile at the contact, and through the turning normal and the roughness band.
  double potential_force_stiffness = 0, potential_force_rail_gradient = 0, potential_force_wheel_gradient = 0,
         potential_force_turning = 0;
  double approach_slope = 0;    ///< dδ/dΔy at fixed modal state, m/m
  /// U of the normal contact, J: the strip law's stored energy, or (2/5) N δ for the normal model
  double contact_energy = 0;
  double approach_slope_rail = 0, approach_slope_wheel = 0;  ///< its rail / wheel gradient parts, m/m
  double area = 0, max_pressure = 0, semi_axis_x = 0, semi_axis_y = 0;  ///< m², Pa, m, m
  double wear_number = 0;       ///< Tγ, N
  double adhesion_fraction = 0;
  int patches = 0;
  Eigen::Vector3d wheel_displacement = Eigen::Vector3d::Zero();  ///< at the contact, m
  Eigen::Vector3d rail_displacement = Eigen::Vector3d::Zero();   ///< at the contact, m
};

/// Tangent of the contact force on the wheel (track axes), see WheelRailCoupling::linearise_force.
struct ContactForceLinearisation {
  bool in_contact = false;
  Eigen::Matrix3d stiffness = Eigen::Matrix3d::Zero();  ///< ∂F/∂(u_w − u_r), N/m
  Eigen::Matrix3d damping = Eigen::Matrix3d::Zero();    ///< ∂F/∂(v_w − v_r), N s/m
  /// Strip-law energy U(δ, Δy) only (else 0): its normal force N n and its lateral force −∂U/∂Δy
  /// on Δy also depend on Δy, ∂²U/∂δ∂Δy = ∂N/∂Δy and ∂²U/∂Δy² at fixed δ, N/m; `normal` is n.
  double normal_force_lateral_slope = 0.0, lateral_stiffness = 0.0;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
};

class WheelRailCoupling {
 public:
  WheelRailCoupling(const WheelRailCouplingSettings& settings, std::shared_ptr<const contact::ContactGeometryTable> table,
                    const TrackSystem& track, const wheelset::WheelsetModel& wheelset,
                    std::shared_ptr<const geometry::ProfileCurve> wheel_tread,
                    std::shared_ptr<const geometry::ProfileCurve> rail_head,
                    std::shared_ptr<const excitation::Roughness> roughness);

  /// Contact at (t, y); if ydot is given, adds the forces to the wheelset and rail rows of ydot.
  /// Throws RecoverableError when Δy leaves the table (the step is retried smaller).
  const WheelRailContactState& evaluate(double t, const double* y, double* ydot);
  /// Adds the forces of the last evaluate() to the wheelset and rail rows of ydot (evaluate with
  /// ydot = nullptr and apply_forces later lets the two contacts be evaluated concurrently).
  /// wheelset_qddot ≠ nullptr: the wheelset's generalized accelerations go there instead (length
  /// the wheelset's dof count; added to), so the two contacts can apply their forces concurrently
  /// (each rail's rows are its own, the wheelset rows shared).
  void apply_forces(double* ydot, double* wheelset_qddot = nullptr) const;
  /// δ only (kinematics and geometry, no contact solve): the event function.
  double approach(double t, const double* y);
  /// Adds the generalized forces of a moment `moment` (N m) about the contact normal of the last
  /// evaluate(), on the wheel and −moment on the rail, to ydot (step 7; apply_forces uses it
  /// for M_z). Nothing if a reference point lies at the end of its probe grid.
  void add_normal_moment(double moment, double* ydot) const;
  /// Elastic rotation about the contact normal of the wheel minus that of the rail surface
  /// neighbourhood at the last evaluate()'s reference, per unit q: Rᵀ q is that rotation, rad
  /// (−∂u_x/∂y of both probe grids; the generalized force of a moment M about n is M R_wheel on
  /// the wheelset coordinates and −M R_rail on the rail's). Wheelset part only (for tests).
  [[nodiscard]] Eigen::RowVectorXd wheel_normal_rotation_map() const;
  /// Rows whose span holds every linear functional of the wheelset coordinates q that the last
  /// evaluate() read (velocities held): the tape-circle points' lateral maps (Δy), the
  /// displacement maps P of the two wheel grid points around the geometric point (δ, the wheel
  /// gradient of dδ/dΔy) and the convective maps ∂P/∂θ of the two around the reference point
  /// (creepages, elastic spin). For small changes of q that keep these brackets, the contact's
  /// generalized forces depend on q only through these rows (contact_stiffness_diagonal.hpp):
  /// 14 × wheelset DOFs.
  [[nodiscard]] Eigen::MatrixXd wheelset_position_functionals() const;
  [[nodiscard]] const WheelRailContactState& state() const { return state_; }
  /// The patch (strips, cells, pressure, tractions, slip) of the last evaluate().
  [[nodiscard]] const contact::ContactPatchField& patch() const { return solver_.field(); }
  [[nodiscard]] const WheelRailCouplingSettings& settings() const { return settings_; }
  /// Displacement map P (3 × wheelset DOFs) of the wheel contact point of the last evaluation
  /// (interpolated between its two probe-grid neighbours, formed on request).
  [[nodiscard]] Eigen::Matrix<double, 3, Eigen::Dynamic> wheel_contact_map() const;
  /// Linearisation of the contact force on the wheel (track axes) at the last evaluate():
  /// ∂F/∂u and ∂F/∂v with respect to the relative displacement u = u_w − u_r and the relative
  /// velocity v = v_w − v_r of the contact points, geometry held fixed (contact_linearisation.cpp).
  [[nodiscard]] ContactForceLinearisation linearise_force();
  /// Rail surface point of the contact of the last evaluation (with wheel_contact_map()); formed
  /// on request (the evaluation itself works on the two grid probes around it).
  [[nodiscard]] const rail::RailPointProbe& rail_contact_probe() const;
  /// Δy = (wheel map) q_wheelset − e_Y·(rail crown probe displacement) (step 1): the wheelset
  /// row, 1 × wheelset DOFs (mean lateral motion of the two tape-circle points), and the crown probe.
  [[nodiscard]] Eigen::RowVectorXd lateral_shift_wheel_map() const {
    return 0.5 * (wheel_ref_top_.P.row(1) + wheel_ref_bottom_.P.row(1));
  }
  [[nodiscard]] const rail::RailPointProbe& lateral_shift_rail_probe() const { return rail_crown_; }
  /// The patch (normal and tangential problem) at approach δ (m) and creepages, with the
  /// geometry and the FASTSIM spin pole of the last evaluate() held fixed, as linearise_force()
  /// perturbs it (for the linear growth model's wear sensitivities, runner/linear_growth_setup).
  /// Call evaluate() again afterwards if the evaluation's own patch is needed.
  const contact::ContactPatchField& patch_at(double approach, const contact::Creepages& creepages) {
    return solve_patch(approach, creepages);
  }
  /// Static normal load solve of the rigid table contact: approach δ (m) giving normal force N (N).
  [[nodiscard]] double approach_for_normal_load(double normal_force);

 private:
  // point forces on this wheel's rail, gathered so that one pass over the rail modes adds them
  // all (in the order they were gathered)
  struct RailForces {
    const rail::RailPointProbe* probes[rail::RailPointProbe::max_batch];
    Eigen::Vector3d forces[rail::RailPointProbe::max_batch];
    std::size_t count = 0;
    void add(const rail::RailPointProbe& probe, const Eigen::Vector3d& force) {
      probes[count] = &probe;
      forces[count++] = force;
    }
  };
  /// the rail contact point of the last evaluation, between its two grid probes
  [[nodiscard]] rail::RailPointProbe::Between rail_contact_point() const {
    return {reference_rail_.lower, reference_rail_.upper, reference_rail_.weight};
  }
  /// The couple of add_normal_moment: the longitudinal force on the upper wheel grid neighbour
  /// of the reference (−fw on it, +fw on the lower one), N; the rail part into rail_forces.
  /// 0 (nothing added) if a reference point lies at the end of its probe grid.
  double normal_moment_couple(double moment, RailForces& rail_forces) const;
  /// with_rail_velocity: also the rail's material velocity at the geometric point (same pass over
  /// the rail modes; place_reference() uses it when the reference is that point)
  void kinematics(double t, const double* y, bool with_rail_velocity = false);
  /// Creepages of the last kinematics() at relative velocity v (m/s) of the contact points.
  [[nodiscard]] contact::Creepages creepages_for(const Eigen::Vector3d& relative_velocity) const;
  /// Normal problem (EKP or Hertz) only, at the last kinematics()' geometry.
  const contact::ContactPatchField& solve_normal(double approach);
  /// Normal and tangential problem at the last kinematics()' geometry, FASTSIM's spin pole at the
  /// reference of the last evaluate().
  const contact::ContactPatchField& solve_patch(double approach, const contact::Creepages& creepages);
  /// The tangential problem on `field`, the solver's normal solution of the last solve_normal().
  /// (with the strip law, its pressure is first scaled to the strip law's N at `approach`, m).
  const contact::ContactPatchField& solve_tangential_after_normal(const contact::ContactPatchField& field, double approach,
                                                                  const contact::Creepages& creepages);
  /// Contact force on the wheel in track axes from a solved patch (creep forces dropped if !tangential).
  [[nodiscard]] Eigen::Vector3d track_force(const contact::ContactPatchField& field) const;
  struct WheelBracket {
    std::size_t lower;  // grid index
    double weight;      // of lower + 1
    bool inside;        // false when wheel_y was clamped to the grid
  };
  /// the grid neighbours of wheel_y only (no interpolation of the wheel point)
  [[nodiscard]] WheelBracket wheel_bracket(double wheel_y) const;
  void place_reference(const contact::ContactReferencePoint& ref, const double* y);

  WheelRailCouplingSettings settings_;
  std::shared_ptr<const contact::ContactGeometryTable> table_;
  const TrackSystem& track_;
  const wheelset::WheelsetModel& wheelset_;
  std::shared_ptr<const geometry::ProfileCurve> wheel_tread_, rail_head_;
  std::shared_ptr<const excitation::Roughness> roughness_;
  double sigma_, tape_half_distance_, r0_;
  // reference points for Δy
  wheelset::PointKinematics wheel_ref_top_, wheel_ref_bottom_;
  rail::RailPointProbe rail_crown_;
  // points across the tread (wheel_y grid) and the head (rail_y grid)
  double wheel_y0_ = 0, wheel_step_ = 0;
  std::vector<wheelset::PointKinematics> wheel_grid_;
  // the same points row by row for the per-evaluation sums (the contact point is the
  // interpolation between two of them: its kinematics and forces go through both)
  wheelset::PackedPointMap wheel_ref_top_rows_, wheel_ref_bottom_rows_;
  std::vector<wheelset::PackedPointMap> wheel_grid_rows_;
  RailheadProbes rail_grid_;
  mutable rail::RailPointProbe rail_point_;  // rail_contact_probe()'s interpolated copy
  // strip-law energy: the field and the geometric contact points where its normal force acts
  std::unique_ptr<contact::StripLawEnergyField> strip_law_;
  wheelset::PointKinematics wheel_geometric_;
  rail::RailPointProbe rail_geometric_;
  Eigen::Vector3d normal_force_geometric_ = Eigen::Vector3d::Zero();  // strip law: N n at the geometric point, track axes
  RigidContactPath rigid_path_;
  ContactPotentialGradient potential_;
  // lookup
  contact::ContactLookupWorkspace lookup_ws_;
  contact::ContactSample sample_;
  contact::WheelRailContactSolver solver_;
  // kinematics of the last evaluation
  Eigen::Vector3d relative_velocity_ = Eigen::Vector3d::Zero();
  double elastic_spin_rate_ = 0.0;  // (ω_wheel − ω_rail)·n of the surface neighbourhoods, rad/s
  contact::ContactFrame frame_{};            // geometric point (approach)
  contact::ContactFrame reference_frame_{};  // reference (forces, creepages)
  // probe-grid brackets around the reference point and d(profile coordinate)/ds (spin couple)
  WheelBracket reference_wheel_{};
  RailheadProbes::Bracket reference_rail_{};
  // the geometric point's rail bracket and kinematics of the last kinematics()
  RailheadProbes::Bracket geometric_rail_{};
  rail::RailPointProbe::BetweenKinematics geometric_rail_kinematics_{};
  bool geometric_rail_velocity_valid_ = false;
  double wheel_dS_ds_ = 1.0, rail_dR_ds_ = 1.0;
  Eigen::Vector3d contact_force_ = Eigen::Vector3d::Zero();  // contact solver's force on the wheel, track axes
  WheelRailContactState state_;
};

}  // namespace wtsim::system
