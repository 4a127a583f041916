#pragma once
/// The coupled wheelset–track model (paper §2, DESIGN.md §3–4): a rotating wheelset (rigid or
/// flexible, Eulerian) on two cyclic rails in the moving frame (Timoshenko or SAFE solid
/// sections, discrete or continuous support), coupled at the two wheel–rail contacts.
///
/// State y = [track (TrackSystem layout) | wheelset q | wheelset q̇].
/// Implicit part J: the track's constant operator ⊕ the wheelset's (modal stiffness, damping,
/// gyroscopic and convective terms, suspension). Explicit part f_E: discrete pad forces,
/// wheelset constant loads (weight, sprung load, centrifugal) and the two contacts.
/// The wheelset centre runs at the moving-frame position x = contact_x of both rails; the
/// material track coordinate under it is X = V t (roughness, sleeper passing).
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "model/excitation/roughness.hpp"
#include "model/system/simulation_model.hpp"
#include "model/system/static_equilibrium_solver.hpp"
#include "model/system/track_system.hpp"
#include "model/system/wheel_rail_coupling.hpp"
#include "model/wheelset/wheelset_model.hpp"

namespace wtsim::system {

/// Rail points whose normal velocity is written (paper Fig. 15), in section coordinates.
struct RailOutputPoint {
  std::string name;        ///< e.g. "railhead"
  double y = 0.0, z = 0.0; ///< m, section point on the field side of the left rail (mirrored on the right)
  double normal_y = 0.0, normal_z = 0.0;  ///< outward unit normal of the surface there (left rail)
};

struct CoupledContactSetup {
  NormalContactModel normal = NormalContactModel::ekp;
  bool tangential = true;  ///< FASTSIM creep forces (false: frictionless, for verification)
  bool lateral_potential_force = false;  ///< −dU/dΔy (WheelRailCouplingSettings)
  contact::ContactReference reference = contact::ContactReference::patch;  ///< WheelRailCouplingSettings
  bool strip_law_energy = false;  ///< WheelRailCouplingSettings (calibrated at half the axle load)
  double probe_grid_step = 1e-3;  ///< m, spacing of the contact probe points across tread and head
  contact::ContactSolverSettings solver;
  double friction_coefficient = 0.3;
  /// Traction/braking. Driving torque on the axle about +Y, N m (DESIGN.md §1: the wheelset
  /// spins at Ω = V/r0 > 0 about +Y): > 0 traction (the creep forces on the wheels point along
  /// +X), < 0 braking; it acts on the wheelset's spin coordinate (rigid spin angle or the
  /// flexible basis's rigid rotation mode). In the steady rolling state it is balanced by the
  /// longitudinal creep forces, Σ F_x r = T; the net tractive force T/r is taken by the imposed
  /// constant speed (no longitudinal degree of freedom: the moving frame holds the wheelset, like
  /// a rigid longitudinal link to the vehicle).
  double drive_torque = 0.0;
  /// ≠ 0: the rolling start solves the torque that holds this steady longitudinal creepage
  /// (mean of the two wheels; traction < 0, braking > 0) on the undisturbed rail, and the run
  /// keeps that torque (static_equilibrium(); replaces drive_torque).
  double prescribed_longitudinal_creepage = 0.0;
  double contact_x = 0.0;  ///< m, moving-frame position of the wheelset on the rails
  double axle_load = 120e3;  ///< N, static load of the wheelset on the rails (for the static start)
  RoughnessLateralExtent roughness_extent;
  std::shared_ptr<const contact::ContactGeometryTable> table;
  std::shared_ptr<const geometry::ProfileCurve> wheel_tread;  ///< same on both wheels
  std::shared_ptr<const geometry::ProfileCurve> rail_head;    ///< same on both rails
  std::shared_ptr<const excitation::Roughness> roughness_left, roughness_right;
};

struct CoupledOutputOptions {
  std::vector<RailOutputPoint> rail_points;
  bool modal_amplitudes = false;  ///< write every wheelset and rail modal coordinate (large)
  std::vector<double> wheelset_mode_frequencies;  ///< Hz, at rest (for the output attributes; empty: rigid)
};

class CoupledModel final : public SimulationModel {
 public:
  CoupledModel(std::unique_ptr<TrackSystem> track, std::unique_ptr<wheelset::WheelsetModel> wheelset,
               const CoupledContactSetup& contact, const CoupledOutputOptions& outputs, std::string description);

  [[nodiscard]] std::size_t size() const override { return size_; }
  [[nodiscard]] std::string state_name(std::size_t i) const override;
  [[nodiscard]] const CscMatrix& implicit_operator() const override { return operator_; }
  /// the track's compressed part ⊕ the wheelset's J (the wheelset has no structured part)
  [[nodiscard]] const CscMatrix& compressed_implicit_operator() const override {
    return has_structured_ ? compressed_operator_ : operator_;
  }
  void add_structured_product(std::int64_t r0, std::int64_t r1, const double* y, double* d) const override {
    track_->add_structured_product(r0, r1, y, d);
  }
  void explicit_rhs(double t, const double* y, double* ydot) override;
  /// J y + f_E in one fork: each rail's rows of J·y, then its pad forces, point loads and contact
  /// forces on the thread of that rail; the wheelset rows after the join.
  bool full_rhs(double t, const double* y, double* ydot, const RowCompressedOperator& rows) override;
  /// The contacts' normal stiffness and creep damping at (t, y), rank 3 per wheel in contact
  /// (contact_linearisation.hpp).
  bool linearise_explicit_part(double t, const double* y, LowRankOperator& L) override;
  /// One event per wheel: the approach δ (contact loss falling, regain rising).
  [[nodiscard]] int event_count() const override { return 2; }
  void event_functions(double t, const double* y, double* g) override;
  [[nodiscard]] std::string event_name(int i, bool rising) const override;

  [[nodiscard]] std::vector<double> static_equilibrium(double t0) override;
  [[nodiscard]] std::vector<OutputChannel> output_channels() const override;
  void evaluate_outputs(double t, const double* y, double* out) override;
  [[nodiscard]] std::vector<SubsystemInfo> subsystems() const override;
  [[nodiscard]] std::string description() const override { return description_; }
  /// rail_mode_count, rail_mode_frequencies_hz (per (n, j) pair), wheelset_mode_count,
  /// wheelset_mode_frequencies_hz, static_start (solver report), drive_torque ("T N m": given, or
  /// solved for a prescribed creepage)
  [[nodiscard]] std::vector<std::pair<std::string, std::string>> attributes() const override;

  [[nodiscard]] const TrackSystem& track() const { return *track_; }
  [[nodiscard]] const wheelset::WheelsetModel& wheelset() const { return *wheelset_; }
  [[nodiscard]] std::size_t wheelset_q_offset() const { return track_->size(); }
  [[nodiscard]] std::size_t wheelset_v_offset() const { return track_->size() + std::size_t(wheelset_->dof_count()); }
  /// Contact of wheel w (0 left, 1 right) at (t, y), without adding forces.
  const WheelRailContactState& contact_state(int w, double t, const double* y);
  /// Contact patch of wheel w at (t, y) (for snapshots; valid until the next evaluation).
  const contact::ContactPatchField& contact_patch(int w, double t, const double* y);
  /// The coupling of wheel w: its state() and patch() are those of its last evaluation (wear
  /// accumulation reads the patch of the contact_state() call it just made).
  [[nodiscard]] const WheelRailCoupling& coupling(int w) const { return *wheels_[std::size_t(w)]; }
  /// Mutable coupling of wheel w, for linearisations about a state (WheelRailCoupling::patch_at).
  [[nodiscard]] WheelRailCoupling& coupling(int w) { return *wheels_[std::size_t(w)]; }
  [[nodiscard]] const StaticSolveReport& static_report() const { return static_report_; }
  /// N m, the driving torque of the run: CoupledContactSetup::drive_torque, or the torque the
  /// rolling start solved for a prescribed creepage (valid after static_equilibrium()).
  [[nodiscard]] double drive_torque() const { return drive_torque_; }
  /// true (default): static_equilibrium() is the steady rolling state (steady spin rate solved
  /// for, negative-stiffness support coordinates solved); false: the plain static start that
  /// holds both at zero (the behaviour before issue #15). See static_equilibrium().
  void set_rolling_start(bool on) { rolling_start_ = on; }
  /// 1 (default) or 2 threads: the left rail with its contact and the right rail with its
  /// contact are evaluated concurrently; results do not depend on the count.
  void set_threads(int threads) { fork_join_ = std::make_unique<core::ForkJoin>(threads); }
  [[nodiscard]] core::ForkJoin* fork_join() override { return fork_join_.get(); }

 private:
  std::vector<PositionVelocityPair> position_pairs() const;
  /// The right-hand side on the fork–join: rails (+ their rows of J·y when `rows` is given) and
  /// contacts per side, the wheelset rows after the join.
  void evaluate_rhs(double t, const double* y, double* ydot, const RowCompressedOperator* rows);
  /// One side of evaluate_rhs: the rows of rail `side` (J·y of them or zero, pad forces, point
  /// loads), contact `side` evaluated and its forces on that rail, its wheelset accelerations
  /// into wheel_accelerations_[side]; side 1 also the wheelset rows of J·y (when `rows` is given).
  void rail_and_contact(int side, double t, const double* y, double* ydot, const RowCompressedOperator* rows);
  /// The wheelset rows after both sides: q̈ += constant accelerations, driving torque and the two
  /// contacts' accelerations (onto J·y, or onto zero for explicit_rhs).
  void add_wheelset_loads(double* ydot) const;
  std::vector<double> stiffness_diagonal(double t0, const std::vector<PositionVelocityPair>& pairs, std::vector<double>& y);
  void initial_wheelset_guess(double t0, std::vector<double>& y);
  /// one attempt at the start (rolling or static, see static_equilibrium()); sets static_report_
  std::vector<double> start_state(double t0, bool rolling);
  /// the rolling start with the spin rate set to hold contact_.prescribed_longitudinal_creepage
  /// and the torque solved; sets static_report_ and drive_torque_
  void hold_prescribed_creepage(double t0, std::vector<PositionVelocityPair> pairs, std::vector<double> diag,
                                std::vector<double>& y);
  /// solve_static_equilibrium of `pairs` from y, preconditioned by CoupledStaticPreconditioner
  StaticSolveReport solve_static(double t0, const std::vector<PositionVelocityPair>& pairs, const std::vector<double>& diag,
                                 std::vector<double>& y);
  /// mean longitudinal creepage of the two wheels at (t, y)
  double mean_longitudinal_creepage(double t, const std::vector<double>& y);

  std::unique_ptr<TrackSystem> track_;
  std::unique_ptr<wheelset::WheelsetModel> wheelset_;
  CoupledContactSetup contact_;
  CoupledOutputOptions outputs_;
  std::string description_;
  std::vector<std::unique_ptr<WheelRailCoupling>> wheels_;
  std::vector<rail::RailPointProbe> output_probes_;  // per rail, per output point
  std::size_t size_ = 0;
  CscMatrix operator_, compressed_operator_;
  bool has_structured_ = false;  // the track has a structured part: compressed_operator_ ≠ J
  StaticSolveReport static_report_;
  std::vector<double> linearisation_scratch_;  // track rows, zero between uses
  std::array<std::vector<double>, 2> wheel_accelerations_;  // wheelset q̈ from each contact (evaluate_rhs)
  bool rails_independent_in_j_ = false;  // J couples no rail with another row range: full_rhs fuses
  bool rolling_start_ = true;
  double rolling_spin_rate_ = 0.0;  // steady rate of the spin coordinate found by the rolling start
  double drive_torque_ = 0.0;       // N m about +Y on the spin coordinate (CoupledContactSetup)
  std::unique_ptr<core::ForkJoin> fork_join_ = std::make_unique<core::ForkJoin>(1);
};

}  // namespace wtsim::system
