#pragma once
/// The undeformed wheel–rail gap around one contact point, in the contact frame: the
/// interface between the contact geometry table (which produces it) and the normal-contact
/// solvers (Hertz uses its curvatures at s = 0, EKP uses the whole profile, paper §2.3.1).
///
/// Contact frame: x along the rolling direction (track X), n the contact normal (from rail into
/// wheel), s the lateral coordinate in the tangent plane, s = 0 at the contact point and s
/// increasing toward the *field side* of that rail (+Y for the left rail, −Y for the right one).
/// The tangent plane is tilted from the track's Y–X plane by the contact angle.
///
/// Near the contact point the gap is modelled as
///   h(x, s) = separation(s) + 0.5 * longitudinal_curvature(s) * x²
/// which is exact to second order in x for a wheel of revolution on a straight prismatic rail.
#include <span>

namespace wtsim::contact {

struct ContactGapView {
  /// rad, angle between the contact normal and track Z; positive when the normal leans toward the
  /// gauge (inner) side, as on a flange contact (so it is ~+1.2 rad at the flange root).
  double contact_angle = 0.0;
  double rolling_radius = 0.0; ///< m, wheel rolling radius at the contact point
  std::span<const double> s;                       ///< m, ascending, contains 0
  std::span<const double> separation;              ///< m, ≥ 0, = 0 at s = 0 (undeformed normal gap)
  std::span<const double> longitudinal_curvature;  ///< 1/m, wheel + rail curvature along x at each s
  double transverse_curvature = 0.0;  ///< 1/m, d²separation/ds² at s = 0 (for Hertz)
  /// −, slope dh/ds of the contact interface (mid-surface of the undeformed wheel and rail
  /// surfaces, height h along the normal) at each s: the local normal is inclined from the
  /// contact normal by atan(surface_slope) toward the gauge side (+ like contact_angle).
  /// Empty: a flat interface (the patch-resultant reference then equals the point reference).
  std::span<const double> surface_slope;
};

}  // namespace wtsim::contact
