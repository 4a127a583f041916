#pragma once
/// Evaluation of the cyclic rail modes at one section point (y, z) and any axial position x of
/// the moving frame. The section-shape values at the point are precomputed once; each
/// evaluation walks the modes with a cos/sin(k_n x) recurrence — O(modes), no allocation.
/// Vectors are (x, y, z) track components: axial, lateral (+left), vertical (+up).
/// Canted rail (rail_cant.hpp, docs/rail.md §11): the probe point (y, z) is given in section
/// coordinates (it moves with the rail) and the vectors are turned into track axes by the cant
/// angle; the rotation is folded into the stored shape values, so it costs nothing per call and
/// θ = 0 reproduces the upright probe exactly.
#include <array>
#include <limits>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace wtsim::rail {

class CyclicRailBasis;

class RailPointProbe {
 public:
  /// (y, z): section point, m; cant_angle θ: rad, rotation of the section axes about +X from the
  /// track axes (+ turns the section's +z toward track −Y).
  RailPointProbe(const CyclicRailBasis& basis, double y, double z, double cant_angle = 0.0);

  [[nodiscard]] int mode_count() const { return mode_count_; }
  /// displacement w(x, y, z), m, from modal coordinates q (length mode_count)
  [[nodiscard]] Eigen::Vector3d displacement(double x, std::span<const double> q) const;
  /// moving-frame rate ∂w/∂t at fixed x, m/s
  [[nodiscard]] Eigen::Vector3d velocity(double x, std::span<const double> qdot) const;
  /// ∂w/∂x, 1 (m/m)
  [[nodiscard]] Eigen::Vector3d slope(double x, std::span<const double> q) const;
  /// material velocity ẇ − V ∂w/∂x of the rail particle at that place, m/s (speed V in m/s)
  [[nodiscard]] Eigen::Vector3d material_velocity(double x, std::span<const double> q, std::span<const double> qdot,
                                                  double speed) const;
  /// modal forces += Φ(x, y, z)ᵀ F for a point force F (N) at x: the transpose of displacement()
  void add_modal_forces(double x, const Eigen::Vector3d& force, std::span<double> modal_forces) const;
  /// mode shape values Φ_m(x, y, z) for all modes into `out` (mode_count × 3 row-major)
  void mode_values(double x, std::span<double> out) const;
  /// Makes this probe the linear interpolation (1 − w) a + w b of two probes of the same basis
  /// (paper §2.3: the contact point between two section nodes is interpolated linearly).
  /// Reuses this probe's storage: no allocation when it was built on the same basis.
  void assign_interpolated(const RailPointProbe& a, const RailPointProbe& b, double w);

  /// y (lateral) component of displacement(x, q) alone: the same sum, without the x and z ones
  [[nodiscard]] double lateral_displacement(double x, std::span<const double> q) const;

  /// Binds the probe to one axial position x0 (m): the mode values Φ_m(x0) are stored per mode,
  /// contiguous in q's order, so that every evaluation and force at exactly x = x0 is a set of
  /// independent dot products (4 lanes, several accumulators; no cos/sin recurrence). The
  /// contact points of the moving frame sit at a fixed x, so their probes are bound once. Calls
  /// at any other x take the recurrence. The bound sums are ordered differently from the
  /// recurrence's (they agree to round-off, not bitwise); the order is fixed, so results do not
  /// depend on threads or on the CPU (the AVX2 clones use no FMA). assign_interpolated()
  /// carries a common binding of its two probes.
  void bind(double x);
  /// true if bound to exactly x
  [[nodiscard]] bool bound_at(double x) const { return bound_ && x == bound_x_; }

  /// A point between two probes of one basis, (1 − weight) lower + weight upper (paper §2.3),
  /// evaluated from the two probes' stored values inside the pass over the modes: no
  /// interpolated copy is formed (assign_interpolated() writes 3 values per pair per call). Its
  /// shape values are formed as assign_interpolated() forms them, so the results are bitwise
  /// those of the interpolated probe.
  struct Between {
    const RailPointProbe* lower = nullptr;
    const RailPointProbe* upper = nullptr;
    double weight = 0.0;
  };
  /// material_velocity() of the point between, and (same pass) the axial (x) components of the
  /// material velocity at its two ends (bitwise material_velocity(...).x() of lower and upper)
  static Eigen::Vector3d material_velocity_between(const Between& point, double x, std::span<const double> q,
                                                   std::span<const double> qdot, double speed, double& lower_axial,
                                                   double& upper_axial);
  /// The contact kinematics of the rail in one pass: displacements of both ends (bitwise
  /// displacements({lower, upper})) and material_velocity_between() of the point
  struct BetweenKinematics {
    Eigen::Vector3d lower_displacement, upper_displacement;  // m
    Eigen::Vector3d material_velocity;                       // of the point between, m/s
    double lower_axial_velocity = 0.0, upper_axial_velocity = 0.0;  // m/s
    /// material velocities of the two ends, m/s (bound probes only, else NaN): the velocity of
    /// any other point between the same two is (1 − w) lower + w upper
    Eigen::Vector3d lower_velocity = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    Eigen::Vector3d upper_velocity = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  };
  static BetweenKinematics kinematics_between(const Between& point, double x, std::span<const double> q,
                                              std::span<const double> qdot, double speed);
  /// modal forces += Φᵀ F of the point between (force `point_force`), then of probes[i] (forces[i]),
  /// in that order in one pass (bitwise the batch with the interpolated probe first);
  /// 1 + probes.size() ≤ max_batch
  static void add_modal_forces(const Between& point, const Eigen::Vector3d& point_force,
                               std::span<const RailPointProbe* const> probes, double x,
                               std::span<const Eigen::Vector3d> forces, std::span<double> modal_forces);

  /// Batched forms for up to max_batch probes of the same basis at the same x: one pass over the
  /// modal coordinates (and one cos/sin recurrence) serves every probe. Each probe's sums are
  /// formed in the same order as by the single-probe call, so the results are bitwise the same.
  static constexpr int max_batch = 5;
  /// out[i] = probes[i]->displacement(x, q)
  static void displacements(std::span<const RailPointProbe* const> probes, double x, std::span<const double> q,
                            std::span<Eigen::Vector3d> out);
  /// out[i] = probes[i]->material_velocity(x, q, qdot, speed)
  static void material_velocities(std::span<const RailPointProbe* const> probes, double x, std::span<const double> q,
                                  std::span<const double> qdot, double speed, std::span<Eigen::Vector3d> out);
  /// probes[0]->add_modal_forces(x, forces[0], f), then probes[1]… in that order (per entry the
  /// same additions in the same order)
  static void add_modal_forces(std::span<const RailPointProbe* const> probes, double x,
                               std::span<const Eigen::Vector3d> forces, std::span<double> modal_forces);

 private:
  // one group per harmonic n: its pairs are consecutive, and so are their modes
  // (n = 0: one mode per pair; n ≥ 1: cos, sin, cos, sin, ...)
  struct Group {
    int n;
    double k;        // 1/m
    int pair_begin;  // into ax_/ay_/az_
    int pair_end;
    int mode_begin;
  };
  // cos/sin(k_n x) of every group, by the rotation recurrence (groups ascend in n)
  template <typename F>
  void for_each_group(double x, F&& f) const;
  static void check_batch(std::span<const RailPointProbe* const> probes);
  template <int N>
  static void displacements_n(const RailPointProbe* const* probes, double x, const double* q, Eigen::Vector3d* out);
  template <int N>
  static void material_velocities_n(const RailPointProbe* const* probes, double x, const double* q, const double* qdot,
                                    double speed, Eigen::Vector3d* out);
  // with Between0, entry 0 is `point` (its shape values formed from its two ends per pair) and
  // probes[0] is unused; entries 1 … N − 1 are probes[1 …]
  template <int N, bool Between0>
  static void add_modal_forces_n(const Between& point, const RailPointProbe* const* probes, double x,
                                 const Eigen::Vector3d* forces, double* modal_forces);
  static void check_between(const Between& point);
  /// the pass of material_velocity_between() (WithEnds = false) and kinematics_between() (true)
  template <bool WithEnds>
  static BetweenKinematics between_pass(const Between& point, double x, std::span<const double> q,
                                        std::span<const double> qdot, double speed);

  // the bound forms (bind()): sums over the modes with the stored mode values
  static bool all_bound(std::span<const RailPointProbe* const> probes, double x);
  template <int N>
  static void bound_displacements(const RailPointProbe* const* probes, const double* q, Eigen::Vector3d* out);
  template <int N>
  static void bound_material_velocities(const RailPointProbe* const* probes, const double* q, const double* qdot,
                                        double speed, Eigen::Vector3d* out);
  static void bound_add_modal_forces(const RailPointProbe* const* probes, const Eigen::Vector3d* forces, std::size_t count,
                                     double* modal_forces);

  std::vector<Group> groups_;
  std::vector<double> ax_, ay_, az_;  // scaled section-shape values of u_x, u_y, u_z at the point, per pair
  // binding: Φ_m(x0) components, phi_[c · mode_count_ + m] (c = x, y, z), and the convective
  // coefficients of q̇ − V ∂/∂x in modal form: e_m = q̇_m + V (k_prev_m q_{m−1} + k_next_m q_{m+1})
  // (cos mode of harmonic n: k_next = −k_n; sin mode: k_prev = +k_n; n = 0: both 0)
  bool bound_ = false;
  double bound_x_ = 0.0;  // m
  std::vector<double> phi_, k_prev_, k_next_;
  double k1_ = 0.0;  // 2π/L
  int mode_count_ = 0;
};

}  // namespace wtsim::rail
