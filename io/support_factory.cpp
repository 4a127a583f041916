#include "io/support_factory.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "io/input_error.hpp"
#include "io/input_file.hpp"

namespace wtsim::io {

support::SupportParameters support_parameters(const CaseParameters& c) {
  support::SupportParameters p;
  p.pad_vertical = {c.real("track.pad.vertical_stiffness"), c.real("track.pad.vertical_damping")};
  p.pad_lateral = {c.real("track.pad.lateral_stiffness"), c.real("track.pad.lateral_damping")};
  p.pad_longitudinal = {c.real("track.pad.longitudinal_stiffness"), c.real("track.pad.longitudinal_damping")};
  p.ballast_vertical = {c.real("track.ballast.vertical_stiffness"), c.real("track.ballast.vertical_damping")};
  p.ballast_lateral = {c.real("track.ballast.lateral_stiffness"), c.real("track.ballast.lateral_damping")};
  p.ballast_longitudinal = {c.real("track.ballast.longitudinal_stiffness"),
                            c.real("track.ballast.longitudinal_damping")};
  p.sleeper_mass = c.real("track.sleeper.mass");
  p.footprint_length = c.real("track.pad.footprint_length");
  if (p.footprint_length > c.real("track.sleeper_spacing"))
    c.reject("track.pad.footprint_length", "the pad footprint is longer than the sleeper bay (track.sleeper_spacing = " +
                                               std::to_string(c.real("track.sleeper_spacing")) + " m)");
  return p;
}

support::SleeperVariations sleeper_variations(const CaseParameters& c, int sleepers) {
  support::SleeperVariations v;
  const auto& file = c.text("track.sleeper_variations_file");
  if (!file.empty()) {
    std::ifstream in = open_input_file(file, "sleeper variations file (track.sleeper_variations_file)");
    v.pad_stiffness_factor.assign(std::size_t(sleepers), 1.0);
    v.pad_damping_factor.assign(std::size_t(sleepers), 1.0);
    v.position_offset.assign(std::size_t(sleepers), 0.0);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
      if (const auto h = line.find('#'); h != std::string::npos) line.resize(h);
      for (char& ch : line)
        if (ch == ',' || ch == ';' || ch == '\t') ch = ' ';
      std::istringstream ls(line);
      long index;
      double ks, cs, dx;
      std::string extra;
      if (!(ls >> index)) continue;
      const std::string where = file + ":" + std::to_string(number) + ": error: ";
      if (!(ls >> ks >> cs >> dx) || (ls >> extra))
        throw InputError(where + "expected: sleeper index, pad stiffness factor, pad damping factor, offset (m)");
      if (index < 0 || index >= sleepers)
        throw InputError(where + "sleeper index " + std::to_string(index) + " is outside the window [0, " +
                         std::to_string(sleepers - 1) + "]");
      if (!(ks >= 0 && cs >= 0 && std::isfinite(dx)))
        throw InputError(where + "factors must be >= 0 and the offset finite");
      v.pad_stiffness_factor[std::size_t(index)] = ks;
      v.pad_damping_factor[std::size_t(index)] = cs;
      v.position_offset[std::size_t(index)] = dx;
    }
  }
  const long hanging = c.integer("track.hanging_sleeper");
  if (hanging >= sleepers)
    c.reject("track.hanging_sleeper", "outside the window: sleepers are numbered 0.." + std::to_string(sleepers - 1) +
                                          " (track.window_length / track.sleeper_spacing)");
  if (hanging >= 0) {
    if (v.pad_stiffness_factor.empty()) {
      v.pad_stiffness_factor.assign(std::size_t(sleepers), 1.0);
      v.pad_damping_factor.assign(std::size_t(sleepers), 1.0);
      v.position_offset.assign(std::size_t(sleepers), 0.0);
    }
    v.set_hanging({int(hanging)}, sleepers);
  }
  try {
    v.validate(sleepers, c.real("track.sleeper_spacing"), c.real("track.pad.footprint_length"));
  } catch (const std::invalid_argument& e) {
    throw InputError((file.empty() ? std::string("track.hanging_sleeper") : file) + ": error: " + e.what());
  }
  return v;
}

}  // namespace wtsim::io
