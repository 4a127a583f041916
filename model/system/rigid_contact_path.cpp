#include "model/system/rigid_contact_path.hpp"

#include <algorithm>
#include <cmath>

namespace wtsim::system {

RigidContactPath::RigidContactPath(const contact::ContactGeometryTable& table, contact::WheelSide side)
    : dy0_(table.dy().front()),
      step_(table.dy()[1] - table.dy()[0]),
      sigma_(contact::lateral_sign(side)),
      r0_(table.setup().nominal_rolling_radius) {
  const auto& c = table.side(side);
  const auto roll = table.roll();
  const std::size_t n = table.rows();
  rows_.resize(n - 1);
  auto tangent = [&](std::size_t i) {
    const auto t = table.row_tangent(side, i);
    const double m = i > 0 ? c.contact_angle[i - 1] : 0.0, p = i + 1 < n ? c.contact_angle[i + 1] : 0.0;
    return t.wm * m + t.w0 * c.contact_angle[i] + t.wp * p;
  };
  for (std::size_t i = 0; i + 1 < n; ++i)
    rows_[i] = {c.contact_angle[i], c.contact_angle[i + 1], tangent(i), tangent(i + 1), roll[i],
                (roll[i + 1] - roll[i]) / step_, c.contact_jump[i + 1] != 0, 0.0};
  // rise at the row starts by integrating h' from the row of Δy = 0, where h = the table's rise of
  // the contact point (centre rise + roll × lateral position of the contact on the wheelset)
  std::vector<double> H(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i)
    H[i + 1] = H[i] + sigma_ * (1.0 + r0_ * rows_[i].roll_slope) * integral_of_tan(rows_[i], step_);
  const std::size_t i_zero = std::size_t(std::clamp(std::lround(-dy0_ / step_), 0L, long(n - 1)));
  const double Y0 = c.track_y[i_zero] - table.dy()[i_zero];  // contact point relative to the centre
  const double h0 = table.vertical()[i_zero] + roll[i_zero] * Y0;
  for (std::size_t i = 0; i + 1 < n; ++i) rows_[i].rise0 = H[i] - H[i_zero] + h0;
}

double RigidContactPath::integral_of_tan(const Interval& iv, double s) const {
  if (iv.jump) {
    const double half = 0.5 * step_;
    return s < half ? std::tan(iv.gamma0) * s : std::tan(iv.gamma0) * half + std::tan(iv.gamma1) * (s - half);
  }
  // γ(u) on the row, u = Δy offset / step: the table's cubic Hermite (contact_geometry_table.cpp)
  static constexpr double node[6] = {-0.9324695142031521, -0.6612093864662645, -0.2386191860831969,
                                     0.2386191860831969, 0.6612093864662645, 0.9324695142031521};
  static constexpr double weight[6] = {0.1713244923791704, 0.3607615730481386, 0.4679139345726910,
                                       0.4679139345726910, 0.3607615730481386, 0.1713244923791704};
  double sum = 0.0;
  for (int k = 0; k < 6; ++k) {
    const auto h = contact::hermite_basis(0.5 * (1.0 + node[k]) * s / step_);
    const double gamma = h.h00 * iv.gamma0 + h.h10 * iv.tangent0 + h.h01 * iv.gamma1 + h.h11 * iv.tangent1;
    sum += weight[k] * std::tan(gamma);
  }
  return 0.5 * s * sum;
}

Eigen::Vector3d RigidContactPath::displacement(double dy) const {
  const double x = std::clamp(std::floor((dy - dy0_) / step_), 0.0, double(rows_.size() - 1));
  const auto i = std::size_t(x);
  const Interval& iv = rows_[i];
  const double s = std::clamp(dy - (dy0_ + double(i) * step_), 0.0, step_);
  const double roll = iv.roll0 + iv.roll_slope * s;
  const double rise = iv.rise0 + sigma_ * (1.0 + r0_ * iv.roll_slope) * integral_of_tan(iv, s);
  return {0.0, dy + roll * r0_, rise};
}

}  // namespace wtsim::system
