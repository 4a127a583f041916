#include "io/profile_selection.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "io/input_error.hpp"
#include "io/profile_file.hpp"
#include "model/geometry/profile_smoothing.hpp"
#include "model/geometry/s1002_wheel.hpp"
#include "model/geometry/uic60_rail.hpp"

namespace wtsim::io {
namespace {

geometry::ProfileCurve from_file(const std::string& path, const ProfileChoice& c, int expected_type,
                                 const char* what, const std::string& source) {
  const ProfilePoints p = read_profile_file(path, std::string(what) + " profile file (" + source + ")");
  if (p.type >= 0 && p.type != expected_type)
    throw InputError(path + ": error: this is a " + (p.type == 0 ? "rail" : "wheel") + " profile, expected a " + what +
                     " profile (" + source + ")");
  try {
    if (c.smoothing_length > 0.0) {
      geometry::SmoothingOptions o;
      o.length_scale = c.smoothing_length;
      o.output_spacing = std::min(0.1e-3, c.smoothing_length / 2);
      return geometry::smooth_profile(p.y, p.z, o);
    }
    return geometry::ProfileCurve(p.y, p.z);
  } catch (const std::exception& e) {
    throw InputError(path + ": error: cannot use it as a " + what + " profile (" + source + "): " + e.what());
  }
}

double parse_number(const std::string& s, const std::string& option, const std::string& whole) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v))
    throw InputError(option + " '" + whole + "': error: '" + s + "' is not a number");
  return v;
}

}  // namespace

geometry::ProfileCurve load_wheel_profile(const ProfileChoice& c) {
  if (c.wheel == "s1002") return geometry::make_s1002_profile();
  return from_file(c.wheel, c, 1, "wheel", c.wheel_source);
}

geometry::ProfileCurve load_rail_profile(const ProfileChoice& c) {
  if (c.rail == "uic60") return geometry::make_uic60_head_profile();
  return from_file(c.rail, c, 0, "rail", c.rail_source);
}

double parse_inclination(const std::string& text, const std::string& option) {
  double v = 0.0;
  const auto slash = text.find('/');
  if (slash != std::string::npos) {
    const double num = parse_number(text.substr(0, slash), option, text);
    const double den = parse_number(text.substr(slash + 1), option, text);
    if (den == 0.0) throw InputError(option + " '" + text + "': error: division by zero");
    v = num / den;
  } else {
    v = parse_number(text, option, text);
  }
  if (!(v >= 0.0 && v <= 0.2))
    throw InputError(option + " '" + text + "': error: rail inclination (tan of the cant angle) must be in [0, 0.2], "
                     "e.g. 1/40 or 1/20");
  return v;
}

contact::ContactTableOptions parse_lateral_range(const std::string& text, const std::string& option) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  for (std::string p; std::getline(ss, p, ':');) parts.push_back(p);
  if (parts.size() != 3) throw InputError(option + " '" + text + "': error: expected MIN:MAX:STEP in m");
  contact::ContactTableOptions o;
  o.dy_min = parse_number(parts[0], option, text);
  o.dy_max = parse_number(parts[1], option, text);
  o.dy_step = parse_number(parts[2], option, text);
  try {
    o.validate();
  } catch (const std::exception& e) {
    throw InputError(option + " '" + text + "': error: " + e.what());
  }
  return o;
}

}  // namespace wtsim::io
