#pragma once
/// Rail points across the running surface of one rail, for the moving contact point (paper
/// §2.3: the contact point moves across the head with the relative lateral displacement; its
/// displacement and velocity come from linear interpolation between section points).
/// Probes are precomputed on a uniform lateral grid of the rail profile coordinate (the contact
/// table's rail_y: uncanted rail frame, crown at 0, + toward the field side) and placed on the
/// head surface z = −depth(rail_y); `interpolate` blends the two neighbours into a work probe
/// without allocation.
#include <utility>
#include <vector>

#include "model/contact/wheel_side.hpp"
#include "model/geometry/profile_curve.hpp"
#include "model/rail/cyclic_rail_basis.hpp"
#include "model/rail/rail_point_probe.hpp"

namespace wtsim::system {

class RailheadProbes {
 public:
  /// Grid over rail_y ∈ [range.first − margin, range.second + margin] (m, clipped to the profile)
  /// with spacing ≤ step (m). `head` is the rail head profile in its local convention (z = depth,
  /// down). The section frame has y along track +Y, so the field side is +y on the left rail and
  /// −y on the right one. The head profile is the rail's own (uncanted) profile, so the points
  /// are section points whatever the cant; cant_angle (rad, TrackRailSetup::cant_angle) only
  /// turns the probes' vectors into track axes.
  RailheadProbes(const rail::CyclicRailBasis& basis, const geometry::ProfileCurve& head, contact::WheelSide side,
                 std::pair<double, double> range, double margin, double step, double cant_angle = 0.0);

  /// The two grid probes around rail_y and the weight of the upper one (rail_y clamped to the
  /// grid; `inside` = false when it was clamped, so the interpolant does not move with rail_y).
  struct Bracket {
    const rail::RailPointProbe* lower;
    const rail::RailPointProbe* upper;
    double weight;
    bool inside;
  };
  [[nodiscard]] Bracket bracket(double rail_y) const;
  /// Binds every probe to the axial position x (m) of the contact (RailPointProbe::bind)
  void bind(double x) {
    for (rail::RailPointProbe& p : probes_) p.bind(x);
  }
  /// Grid spacing, m.
  [[nodiscard]] double step() const { return step_; }
  /// Work probe := linear interpolation at rail_y (clamped to the grid). No allocation.
  void interpolate(double rail_y, rail::RailPointProbe& work) const;
  /// A probe usable as the `work` argument (allocates; call once).
  [[nodiscard]] rail::RailPointProbe make_work_probe() const { return probes_.front(); }
  /// Section coordinates (y, z) of the surface point at rail_y, m.
  [[nodiscard]] double section_y(double rail_y) const { return sign_ * rail_y; }
  [[nodiscard]] double section_z(double rail_y) const;

 private:
  const geometry::ProfileCurve* head_;
  double sign_, y0_, step_;
  std::vector<rail::RailPointProbe> probes_;
};

}  // namespace wtsim::system
