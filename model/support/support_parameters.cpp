#include "model/support/support_parameters.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace wtsim::support {

namespace {
void check_positive(double v, const char* name, const char* unit) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw std::invalid_argument(std::string("support: ") + name + " = " + std::to_string(v) + " " + unit +
                                ", expected a finite value > 0");
}
void check_spring(const SpringDamper& s, const char* name) {
  check_positive(s.stiffness, (std::string(name) + " stiffness").c_str(), "N/m");
  if (!(s.damping >= 0.0) || !std::isfinite(s.damping))
    throw std::invalid_argument(std::string("support: ") + name + " damping = " + std::to_string(s.damping) +
                                " N s/m, expected a finite value >= 0");
}
}  // namespace

void SupportParameters::validate(double bay) const {
  check_spring(pad_vertical, "pad vertical");
  check_spring(pad_lateral, "pad lateral");
  check_spring(pad_longitudinal, "pad longitudinal");
  check_spring(ballast_vertical, "ballast vertical");
  check_spring(ballast_lateral, "ballast lateral");
  check_spring(ballast_longitudinal, "ballast longitudinal");
  check_positive(sleeper_mass, "sleeper mass", "kg");
  check_positive(footprint_length, "pad footprint length", "m");
  check_positive(beam_foot_width, "beam foot width", "m");
  if (footprint_length > bay * (1.0 + 1e-12))
    throw std::invalid_argument("support: pad footprint length = " + std::to_string(footprint_length) +
                                " m is longer than the sleeper bay " + std::to_string(bay) + " m, expected (0, bay]");
}

Eigen::Matrix3d seat_axes_tensor(const Eigen::Vector3d& track_diagonal, double cant_angle) {
  Eigen::Matrix3d t = track_diagonal.asDiagonal();
  if (cant_angle == 0.0) return t;
  const double c = std::cos(cant_angle), s = std::sin(cant_angle);
  const double dy = track_diagonal.y(), dz = track_diagonal.z();
  t(1, 1) = c * c * dy + s * s * dz;
  t(2, 2) = s * s * dy + c * c * dz;
  t(1, 2) = t(2, 1) = c * s * (dz - dy);
  return t;
}

void SleeperVariations::set_hanging(const std::vector<int>& sleeper_indices, int sleepers) {
  if (pad_stiffness_factor.empty()) pad_stiffness_factor.assign(static_cast<std::size_t>(sleepers), 1.0);
  if (pad_damping_factor.empty()) pad_damping_factor.assign(static_cast<std::size_t>(sleepers), 1.0);
  for (int s : sleeper_indices) {
    if (s < 0 || s >= sleepers)
      throw std::invalid_argument("support: hanging sleeper index " + std::to_string(s) + " is outside the window, expected 0 ... " +
                                  std::to_string(sleepers - 1));
    pad_stiffness_factor[static_cast<std::size_t>(s)] = 0.0;
    pad_damping_factor[static_cast<std::size_t>(s)] = 0.0;
  }
}

bool SleeperVariations::uniform() const {
  for (double f : pad_stiffness_factor)
    if (f != 1.0) return false;
  for (double f : pad_damping_factor)
    if (f != 1.0) return false;
  for (double o : position_offset)
    if (o != 0.0) return false;
  return true;
}

void SleeperVariations::validate(int sleepers, double bay, double footprint_length) const {
  auto check_size = [&](const std::vector<double>& v, const char* name) {
    if (!v.empty() && static_cast<int>(v.size()) != sleepers)
      throw std::invalid_argument(std::string("support: ") + name + " has " + std::to_string(v.size()) + " entries, expected " +
                                  std::to_string(sleepers) + " (one per sleeper) or none");
  };
  check_size(pad_stiffness_factor, "pad_stiffness_factor");
  check_size(pad_damping_factor, "pad_damping_factor");
  check_size(position_offset, "position_offset");
  for (const auto* v : {&pad_stiffness_factor, &pad_damping_factor})
    for (std::size_t s = 0; s < v->size(); ++s)
      if (!((*v)[s] >= 0.0) || !std::isfinite((*v)[s]))
        throw std::invalid_argument("support: pad factor of sleeper " + std::to_string(s) + " = " + std::to_string((*v)[s]) +
                                    ", expected a finite value >= 0");
  for (std::size_t s = 0; s < position_offset.size(); ++s) {
    const std::size_t next = (s + 1) % position_offset.size();
    const double gap = bay + position_offset[next] - position_offset[s] - footprint_length;
    if (!std::isfinite(position_offset[s]) || gap < 0.0)
      throw std::invalid_argument("support: position_offset of sleeper " + std::to_string(s) + " = " +
                                  std::to_string(position_offset[s]) + " m makes its pad footprint overlap the next one");
  }
}

}  // namespace wtsim::support
