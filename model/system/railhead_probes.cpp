#include "model/system/railhead_probes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace wtsim::system {

RailheadProbes::RailheadProbes(const rail::CyclicRailBasis& basis, const geometry::ProfileCurve& head,
                               contact::WheelSide side, std::pair<double, double> range, double margin, double step,
                               double cant_angle)
    : head_(&head), sign_(side == contact::WheelSide::left ? 1.0 : -1.0) {
  const double rail_y_min = std::max(range.first - margin, head.y_min());
  const double rail_y_max = std::min(range.second + margin, head.y_max());
  if (!(step > 0.0) || !(rail_y_max > rail_y_min))
    throw std::invalid_argument("railhead probes: need a non-empty lateral range on the head and step > 0");
  const int intervals = std::max(1, int(std::ceil((rail_y_max - rail_y_min) / step)));
  y0_ = rail_y_min;
  step_ = (rail_y_max - rail_y_min) / intervals;
  probes_.reserve(std::size_t(intervals) + 1);
  // The section mesh is a polygon through the outline, so the exact profile point may lie just
  // outside it: each point is moved 0.2 mm inward along the surface normal (the displacement
  // gradient over that depth is negligible).
  constexpr double inward = 2e-4;  // m
  for (int i = 0; i <= intervals; ++i) {
    const double ry = y0_ + i * step_;
    const double slope = head.slope(ry);  // d(depth)/d(rail_y)
    const double norm = std::sqrt(1.0 + slope * slope);
    probes_.emplace_back(basis, section_y(ry) - inward * sign_ * slope / norm, section_z(ry) - inward / norm, cant_angle);
  }
}

double RailheadProbes::section_z(double rail_y) const { return -head_->height(rail_y); }

RailheadProbes::Bracket RailheadProbes::bracket(double rail_y) const {
  const double x = (rail_y - y0_) / step_;
  const double u = std::clamp(x, 0.0, double(probes_.size() - 1));
  const std::size_t i = std::min(std::size_t(u), probes_.size() - 2);
  return {&probes_[i], &probes_[i + 1], u - double(i), x == u};
}

void RailheadProbes::interpolate(double rail_y, rail::RailPointProbe& work) const {
  const Bracket b = bracket(rail_y);
  work.assign_interpolated(*b.lower, *b.upper, b.weight);
}

}  // namespace wtsim::system
