#pragma once
/// Command-line / case selection of wheel and rail profiles ("s1002" / "uic60" or a profile
/// file), rail inclination given as "1/40", "0.025" or "0", and the lateral range "MIN:MAX:STEP".
/// Every problem is an InputError naming the option, the value and what is expected.
#include <string>

#include "model/contact/contact_geometry_table.hpp"
#include "model/geometry/profile_curve.hpp"

namespace wtsim::io {

struct ProfileChoice {
  std::string wheel = "s1002";      ///< "s1002" or a .prw / two-column file
  std::string rail = "uic60";       ///< "uic60" or a .prr / two-column file
  double smoothing_length = 0.0;    ///< m, Gaussian length scale for file profiles (0: none)
  /// what named the files (a case key or a command-line option), for the messages
  std::string wheel_source = "--wheel-profile", rail_source = "--rail-profile";
};

geometry::ProfileCurve load_wheel_profile(const ProfileChoice& c);
geometry::ProfileCurve load_rail_profile(const ProfileChoice& c);

/// "1/40" → 0.025; "0.025" → 0.025; must be in [0, 0.2] (tan of the cant angle).
double parse_inclination(const std::string& text, const std::string& option = "--inclination");
/// "MIN:MAX:STEP" in m → table options (the other options keep their defaults).
contact::ContactTableOptions parse_lateral_range(const std::string& text, const std::string& option = "--range");

}  // namespace wtsim::io
