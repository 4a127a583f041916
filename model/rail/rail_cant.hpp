#pragma once
/// Canted rail section (docs/rail.md §11): the section model lives in its own axes, turned about
/// +X by the cant angle θ relative to the track axes, with the crown (section origin) as the
/// pivot — the same rotation the contact geometry table applies to the rail profile. A vector
/// with section components (v_y, v_z) has track components (c v_y − s v_z, s v_y + c v_z),
/// c = cos θ, s = sin θ; θ > 0 turns the section's +z toward track −Y.
#include <cmath>

#include <Eigen/Core>

namespace wtsim::rail {

/// Cant angle (rad) of the rail on the side with lateral sign σ (+1 left rail at +Y, −1 right)
/// for the inward inclination tan θ (1/40: 0.025): inward = the top toward the track centre, so
/// +θ on the left rail and −θ on the right one.
inline double inward_cant_angle(double lateral_sign, double inclination) { return lateral_sign * std::atan(inclination); }

/// Section (y, z) components → track (Y, Z) components; exact identity for θ = 0.
inline Eigen::Vector2d section_to_track(const Eigen::Vector2d& v, double cant_angle) {
  if (cant_angle == 0.0) return v;
  const double c = std::cos(cant_angle), s = std::sin(cant_angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

/// Track (Y, Z) components → section (y, z) components (the transpose).
inline Eigen::Vector2d track_to_section(const Eigen::Vector2d& v, double cant_angle) { return section_to_track(v, -cant_angle); }

}  // namespace wtsim::rail
