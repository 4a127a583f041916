#pragma once
/// Track in the moving frame as a first-order system (DESIGN.md §3.2, §4): one or more cyclic
/// rails, each on discrete pads → rigid sleepers (x, y, z translations) → ballast to ground, or
/// on the continuous (smeared) equivalent.
/// State, per rail r (in rail order): [q (modes), q̇ (modes), then either sleeper displacements
/// (3·S, index 3s + c, c = x, y, z along the rail-seat axes, i.e. the track axes turned by the
/// rail's cant) and sleeper velocities (3·S) (discrete), or the smeared
/// sleeper-layer coordinates a and ȧ (continuous, ContinuousSupport)].
/// Continuous support is entirely in J (time-invariant); products J·y apply its terms through
/// their per-harmonic structure (ContinuousSupport::add_implicit_product: compressed part +
/// structured part, FirstOrderSystem).
/// Implicit (constant) part J: rail modal stiffness/damping/convective terms
/// (CyclicRailBasis::implicit_operator_triplets) and the ballast springs/dampers with the sleeper
/// mass. Explicit part: the pad forces (time-varying in the moving frame, DiscretePadForce) on
/// rail and sleepers, plus constant point loads fixed in the moving frame (optional).
/// Sleepers are material: sleeper s stays the same state components for ever; its place in the
/// moving frame x_s = X_s − V t wraps round the cyclic window (no resets).
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/rail/cyclic_rail_basis.hpp"
#include "model/rail/rail_point_probe.hpp"
#include "model/support/continuous_support.hpp"
#include "model/support/discrete_pad_force.hpp"
#include "model/system/first_order_system.hpp"

namespace wtsim::system {

enum class SupportKind { discrete, continuous };

struct TrackRailSetup {
  std::string name = "left";  ///< used in state names: rail.<name>...
  SupportKind kind = SupportKind::discrete;
  std::shared_ptr<const rail::CyclicRailBasis> basis;
  support::SupportParameters supports;
  support::SleeperVariations variations;
  support::PadEvaluation evaluation = support::PadEvaluation::automatic;
  double first_sleeper_x = 0.0;  ///< m, material position X_0 of sleeper 0
  /// rad, rail cant: rotation of the section axes about +X from the track axes (+ turns the
  /// section's +z toward track −Y: the left rail canted inward). Pads act in the section axes,
  /// sleeper translations are in the section (seat) axes, the ballast along the track axes;
  /// probes report vectors in track axes. docs/rail.md §11.
  double cant_angle = 0.0;
};

/// Force fixed in the moving frame (e.g. a static wheel load), N in track axes, at section point
/// (y, z) and x, m.
struct MovingPointLoad {
  int rail = 0;
  double x = 0.0, y = 0.0, z = 0.0;
  Eigen::Vector3d force{0.0, 0.0, 0.0};
};

class TrackSystem final : public FirstOrderSystem {
 public:
  /// speed V in m/s (≥ 0). Throws std::invalid_argument on invalid setups.
  TrackSystem(std::vector<TrackRailSetup> rails, double speed, std::vector<MovingPointLoad> loads = {});

  [[nodiscard]] std::size_t size() const override { return size_; }
  [[nodiscard]] std::string state_name(std::size_t i) const override;
  [[nodiscard]] const CscMatrix& implicit_operator() const override { return operator_; }
  /// J without the continuous supports' structured terms (= J on discrete supports)
  [[nodiscard]] const CscMatrix& compressed_implicit_operator() const override {
    return has_structured_ ? compressed_operator_ : operator_;
  }
  void add_structured_product(std::int64_t r0, std::int64_t r1, const double* y, double* d) const override;
  /// ydot = pad forces + moving point loads (no allocation)
  void explicit_rhs(double t, const double* y, double* ydot) override;

  // ---- interface for the coupled model ----
  [[nodiscard]] int rail_count() const { return static_cast<int>(rails_.size()); }
  [[nodiscard]] double speed() const { return speed_; }
  [[nodiscard]] const rail::CyclicRailBasis& basis(int rail) const { return *rails_[static_cast<std::size_t>(rail)].setup.basis; }
  /// The setup of a rail (basis, supports, sleeper positions, cant) as given to the constructor.
  [[nodiscard]] const TrackRailSetup& rail_setup(int rail) const { return rails_[static_cast<std::size_t>(rail)].setup; }
  /// discrete support: sleepers of the rail; continuous: 0
  [[nodiscard]] int sleeper_count(int rail) const;
  /// true if the pads of this rail are uniform (equal sleepers, equal spacing): then they couple
  /// only rail harmonics n, n' with n' ≡ ±n (mod sleeper_count) — the structure of the fast path
  [[nodiscard]] bool uniform_pads(int rail) const;
  /// continuous support of the rail (nullptr: discrete)
  [[nodiscard]] const support::ContinuousSupport* continuous_support(int rail) const {
    return rails_[static_cast<std::size_t>(rail)].continuous.get();
  }
  /// continuous support: number of sleeper-layer coordinates (state: a then ȧ after q̇); discrete: 0
  [[nodiscard]] int layer_dof_count(int rail) const;
  [[nodiscard]] std::size_t q_offset(int rail) const { return rails_[static_cast<std::size_t>(rail)].offset; }
  [[nodiscard]] std::size_t qdot_offset(int rail) const;
  [[nodiscard]] std::size_t sleeper_offset(int rail) const;           ///< first sleeper displacement (or layer coordinate)
  [[nodiscard]] std::size_t sleeper_velocity_offset(int rail) const;  ///< first sleeper velocity (or layer rate)
  /// moving-frame position of sleeper s at time t, wrapped into [0, L), m
  [[nodiscard]] double sleeper_x(int rail, int s, double t) const;
  /// rad, the rail's cant (TrackRailSetup::cant_angle)
  [[nodiscard]] double cant_angle(int rail) const { return rails_[static_cast<std::size_t>(rail)].setup.cant_angle; }
  /// probe for a rail surface point (y, z) in section coordinates, vectors in track axes
  /// (precomputed section values; reuse it every step)
  [[nodiscard]] rail::RailPointProbe make_probe(int rail, double y, double z) const;
  /// displacement (m) / material velocity (m/s) of the probe's point at moving-frame x from state y
  [[nodiscard]] Eigen::Vector3d displacement(int rail, const rail::RailPointProbe& probe, double x, const double* y) const;
  [[nodiscard]] Eigen::Vector3d material_velocity(int rail, const rail::RailPointProbe& probe, double x, const double* y) const;
  /// ydot's q̈ rows += Φ(x)ᵀ F: a point force F (N) on the rail at the probe's point and x (unit modal masses)
  void add_point_force(int rail, const rail::RailPointProbe& probe, double x, const Eigen::Vector3d& force, double* ydot) const;
  /// The same for up to RailPointProbe::max_batch probes at one x in one pass over the modes
  /// (bitwise the single calls; forces are added in probe order)
  void displacements(int rail, std::span<const rail::RailPointProbe* const> probes, double x, const double* y,
                     std::span<Eigen::Vector3d> out) const;
  void material_velocities(int rail, std::span<const rail::RailPointProbe* const> probes, double x, const double* y,
                           std::span<Eigen::Vector3d> out) const;
  void add_point_forces(int rail, std::span<const rail::RailPointProbe* const> probes, double x,
                        std::span<const Eigen::Vector3d> forces, double* ydot) const;
  /// y component of displacement() alone (m)
  [[nodiscard]] double lateral_displacement(int rail, const rail::RailPointProbe& probe, double x, const double* y) const;
  /// material velocity (m/s) of a point between two probes, and the axial components at its ends
  /// (RailPointProbe::material_velocity_between)
  [[nodiscard]] Eigen::Vector3d material_velocity_between(int rail, const rail::RailPointProbe::Between& point, double x,
                                                          const double* y, double& lower_axial, double& upper_axial) const;
  /// displacements of a point's two ends and its material velocity in one pass
  /// (RailPointProbe::kinematics_between)
  [[nodiscard]] rail::RailPointProbe::BetweenKinematics kinematics_between(int rail, const rail::RailPointProbe::Between& point,
                                                                           double x, const double* y) const;
  /// add_point_forces with a point between two probes first (RailPointProbe::add_modal_forces)
  void add_point_forces(int rail, const rail::RailPointProbe::Between& point, const Eigen::Vector3d& point_force,
                        std::span<const rail::RailPointProbe* const> probes, double x,
                        std::span<const Eigen::Vector3d> forces, double* ydot) const;
  /// ydot += discrete-support forces on all rails and sleepers at time t (the explicit support part)
  void add_support_forces(double t, const double* y, double* ydot);
  /// One rail's share of explicit_rhs: zeroes the rows of `rail` (modes, sleepers or layer) and
  /// adds its pad forces; touches no other rows, so the rails can be evaluated concurrently.
  void explicit_rhs_of_rail(int rail, double t, const double* y, double* ydot);
  /// ydot += the pad forces of `rail` (explicit_rhs_of_rail without the zero fill: onto rows that
  /// already hold J·y, the fused right-hand side of CoupledModel::full_rhs)
  void add_explicit_of_rail(int rail, double t, const double* y, double* ydot);
  /// ydot += the moving point loads (after the rails' explicit_rhs_of_rail)
  void add_point_loads(double* ydot) const;
  /// ydot += the moving point loads on `rail` only (its rows only; in load order)
  void add_point_loads_of_rail(int rail, double* ydot) const;
  /// state rows of `rail`: [q_offset(rail), rail_end(rail))
  [[nodiscard]] std::size_t rail_end(int rail) const;

 private:
  struct Rail {
    TrackRailSetup setup;
    std::unique_ptr<support::DiscretePadForce> pads;           // discrete
    std::unique_ptr<support::ContinuousSupport> continuous;    // continuous
    std::size_t offset = 0, end = 0;  // state rows [offset, end)
    int modes = 0;
    std::vector<double> sleeper_force;  // work buffer 3·S
  };
  std::vector<Rail> rails_;
  double speed_ = 0.0;
  std::size_t size_ = 0;
  CscMatrix operator_, compressed_operator_;
  bool has_structured_ = false;
  struct Load {
    MovingPointLoad load;
    rail::RailPointProbe probe;
  };
  std::vector<Load> loads_;
  void add_pad_forces(Rail& r, double t, const double* y, double* ydot);
};

}  // namespace wtsim::system
