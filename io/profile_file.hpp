#pragma once
/// Reading wheel/rail profile files into SI points (the model's ProfileCurve input).
///
/// Formats (chosen by extension):
///  - `.prw` / `.prr`: SIMPACK rail–wheel profile (header/spline/point blocks, `!` comments).
///    The spline-block keys are applied in SIMPACK's order: point.dist.min filter → shift.y/z →
///    rotate (about x, counter-clockwise in (y, z), in units.ang.f) → bound.y.min/max (points
///    outside removed; disabled when min >= max) → bound.z.min/max (z clipped) → mirror.y →
///    mirror.z → inversion (reverse order) → division by units.len.f (l[user]/l[m]).
///    Unknown keys are rejected; `units.len` (if given) must be consistent with units.len.f.
///  - anything else: plain text, two columns "y z" in mm, `#` starts a comment, blank lines ignored.
/// Both give y (lateral, toward the field side) and z (positive downward, SIMPACK convention) in m.
/// After processing y must be strictly monotonic (a decreasing profile is returned reversed, so
/// the result is always ascending in y), all values finite, at least 4 points.
/// Every problem throws wtsim::io::InputError "file:line: problem".
#include <string>
#include <vector>

namespace wtsim::io {

struct ProfilePoints {
  std::vector<double> y;  ///< m
  std::vector<double> z;  ///< m, positive downward
  int type = -1;          ///< SIMPACK header type: 0 rail, 1 wheel, -1 unknown (plain text)
  std::string comment;    ///< SIMPACK `comment` key, if any
};

/// `role` names the file in messages, with the case key or option that gave it, e.g.
/// "wheel profile file (contact.wheel_profile)".
ProfilePoints read_profile_file(const std::string& path, const std::string& role = "profile file");

}  // namespace wtsim::io
