#pragma once
/// Parameters of the rail supports (pad, sleeper, ballast), paper Table 1 per rail seat, and the
/// per-sleeper variations of an irregular track. DESIGN.md §3.2, docs/support.md.
#include <vector>

#include <Eigen/Core>

namespace wtsim::support {

/// One visco-elastic element per rail seat.
struct SpringDamper {
  double stiffness = 0.0;  ///< N/m
  double damping = 0.0;    ///< N s/m
  bool operator==(const SpringDamper&) const = default;
};

struct SupportParameters {
  // pad (rail seat), paper Table 1
  SpringDamper pad_vertical{3e8, 3e4};
  SpringDamper pad_lateral{2e7, 8e3};
  SpringDamper pad_longitudinal{2e7, 8e3};
  // ballast under one rail seat, paper Table 1
  SpringDamper ballast_vertical{8e7, 1e5};
  SpringDamper ballast_lateral{8e6, 8e3};
  SpringDamper ballast_longitudinal{8e6, 8e3};
  /// kg, rigid sleeper mass per rail seat. Not given in the paper: half a monoblock sleeper.
  double sleeper_mass = 150.0;
  /// m, pad footprint length along x (the width is the rail-foot width)
  double footprint_length = 0.15;
  /// Foot-bottom line for a beam (rigid) section: its z (m, in the section's frame) and width
  /// (m). A SAFE section takes both from its mesh (lowest boundary edges) instead.
  double beam_foot_bottom_z = -0.172;
  double beam_foot_width = 0.15;

  /// Throws std::invalid_argument naming the quantity if a stiffness or the sleeper mass is not
  /// > 0, a damping is < 0, or the footprint is not in (0, bay] (m).
  void validate(double bay) const;
  bool operator==(const SupportParameters&) const = default;
};

/// Canted rail seat (docs/support.md §6): the rail section, its foot and the pads are turned by
/// the cant angle θ about +X, so the pad acts along the canted foot normal and tangent in the
/// section's own axes, while the ballast under the horizontal sleeper acts along the track axes.
/// The sleeper (a rigid translating mass, isotropic inertia) is described in the seat axes, so
/// the ballast becomes Rᵀ diag(d_x, d_y, d_z) R with R the seat → track rotation
/// [[1, 0, 0], [0, c, −s], [0, s, c]]: yy = c²d_y + s²d_z, zz = s²d_y + c²d_z, yz = cs(d_z − d_y).
/// θ = 0 gives the diagonal exactly (no off-diagonal entries).
Eigen::Matrix3d seat_axes_tensor(const Eigen::Vector3d& track_diagonal, double cant_angle);

/// Per-sleeper deviations from the uniform track (all vectors empty = uniform). Sleeper s sits
/// at the material position X_s = s·d + position_offset[s] (m) of the cyclic window.
struct SleeperVariations {
  std::vector<double> pad_stiffness_factor;  ///< ×pad stiffness (all directions), ≥ 0 (0 = voided)
  std::vector<double> pad_damping_factor;    ///< ×pad damping, ≥ 0
  std::vector<double> position_offset;       ///< m, |offset| small enough that footprints do not overlap
  /// Voided/hanging sleepers: pad stiffness and damping factors set to 0. Throws
  /// std::invalid_argument if an index is outside [0, sleepers).
  void set_hanging(const std::vector<int>& sleeper_indices, int sleepers);
  [[nodiscard]] bool uniform() const;
  /// Throws std::invalid_argument on wrong sizes, negative factors or overlapping footprints.
  void validate(int sleepers, double bay, double footprint_length) const;
  bool operator==(const SleeperVariations&) const = default;
};

}  // namespace wtsim::support
