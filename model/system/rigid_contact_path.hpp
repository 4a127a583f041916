#pragma once
/// The rigid relative wheel displacement u_g(Δy) at which one wheel just touches its rail, built
/// so that the approach δ = n·(u_g − d) does not change to first order when Δy moves the contact
/// point (the wheel slides along the tangent plane): n(γ(Δy)) · du_g/dΔy = 0 exactly for the
/// table's interpolated contact angle. With the table's roll φ_g(Δy) (linear per row) the
/// contact point also moves laterally by φ_g r0, so
///   u_g = (0, Δy + φ_g r0, h(Δy)),   h' = σ tan γ(Δy) (1 + r0 φ_g'),   σ = +1 left, −1 right,
/// integrated row by row (γ is the table's C¹ cubic Hermite: 6-point Gauss–Legendre on [0, s],
/// exact to round-off for the smooth tan γ over a 0.1 mm row), with the nearer row
/// used across a flagged contact jump as in the table lookup, and h(0) = the table's rise of the
/// contact point at Δy = 0. This keeps the contact forces N n the gradient of the contact energy
/// (up to terms of the order of γ' times the tangential mismatch), which the table's own
/// rise/roll interpolation does not (sawtooth of their piecewise-linear rows).
#include <vector>

#include <Eigen/Core>

#include "model/contact/contact_geometry_table.hpp"

namespace wtsim::system {

class RigidContactPath {
 public:
  RigidContactPath(const contact::ContactGeometryTable& table, contact::WheelSide side);
  /// u_g(Δy), m (track axes; x = 0). Δy inside the table range.
  [[nodiscard]] Eigen::Vector3d displacement(double dy) const;

 private:
  struct Interval {
    double gamma0, gamma1;  // contact angle at the row ends, rad
    double tangent0, tangent1;  // dγ/dΔy × row step at the row ends (the table's Hermite tangents), rad
    double roll0, roll_slope;  // φ_g at the start, rad, and dφ_g/dΔy, rad/m
    bool jump;                 // nearer row across the interval
    double rise0;              // h at the start, m
  };
  [[nodiscard]] double integral_of_tan(const Interval& iv, double s) const;  // ∫_0^s tan γ, m

  std::vector<Interval> rows_;
  double dy0_, step_, sigma_, r0_;
};

}  // namespace wtsim::system
