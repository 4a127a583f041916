#include "model/wheelset/rigid_wheelset.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

namespace wtsim::wheelset {

RigidWheelset::RigidWheelset(const geometry::WheelsetSection& section, const RigidWheelsetOptions& options) {
  const auto mp = geometry::section_mass_properties(section.mesh, section.material.density, true);
  mass_ = mp.mass, polar_ = mp.polar_inertia, transverse_ = mp.transverse_inertia;
  r0_ = section.nominal_radius, journal_y_ = section.journal_centre_y;
  build(options);
}

RigidWheelset::RigidWheelset(double mass, double polar_inertia, double transverse_inertia, double nominal_radius,
                             double journal_centre_y, const RigidWheelsetOptions& options)
    : mass_(mass), polar_(polar_inertia), transverse_(transverse_inertia), r0_(nominal_radius), journal_y_(journal_centre_y) {
  build(options);
}

void RigidWheelset::build(const RigidWheelsetOptions& o) {
  for (auto [name, v] : {std::pair{"mass", mass_}, {"polar inertia", polar_}, {"transverse inertia", transverse_},
                         {"nominal radius", r0_}, {"journal centre y", journal_y_}})
    if (!(v > 0.0) || !std::isfinite(v))
      throw std::invalid_argument(std::string("rigid wheelset: ") + name + " must be > 0, got " + std::to_string(v));
  if (!(o.speed >= 0.0)) throw std::invalid_argument("rigid wheelset: speed must be >= 0 m/s");
  o.loads.validate(mass_);
  o.suspension.validate();
  omega_ = o.speed / r0_;
  M_.setZero();
  M_.diagonal() << mass_, mass_, transverse_, transverse_, polar_;
  C_.setZero();
  K_.setZero();
  C_(roll, yaw) = -polar_ * omega_;  // I_t φ̈ − I_p Ω ψ̇ = M_x
  C_(yaw, roll) = polar_ * omega_;   // I_t ψ̈ + I_p Ω φ̇ = M_z
  // Journal springs/dampers: evaluate the journal-centre kinematics and add Pᵀ k P.
  PointKinematics pk(count);
  constant_.setZero(count);
  Eigen::VectorXd Q = Eigen::VectorXd::Zero(count);
  const Eigen::Vector3d k(o.suspension.longitudinal_stiffness, o.suspension.lateral_stiffness, o.suspension.vertical_stiffness);
  const Eigen::Vector3d c(o.suspension.longitudinal_damping, o.suspension.lateral_damping, o.suspension.vertical_damping);
  for (double side : {1.0, -1.0}) {
    evaluate_point({0.0, side * journal_y_, 0.0}, pk);
    K_.noalias() += pk.P.transpose() * k.asDiagonal() * pk.P;
    C_.noalias() += pk.P.transpose() * c.asDiagonal() * pk.P;
  }
  // Weight plus sprung load = the axle load, downward through the centre (symmetric journals).
  Q[vertical] = -o.loads.axle_load;
  constant_ = M_.diagonal().cwiseInverse().cwiseProduct(Q);
}

std::string RigidWheelset::dof_name(int i) const {
  static const char* names[] = {"wheelset.lateral", "wheelset.vertical", "wheelset.roll", "wheelset.yaw",
                                "wheelset.spin_perturbation"};
  return i >= 0 && i < count ? names[i] : "?";
}

void RigidWheelset::evaluate_point(const SpatialPoint& p, PointKinematics& k) const {
  if (k.P.cols() != count) throw std::invalid_argument("rigid wheelset: point kinematics of the wrong size");
  const Eigen::Vector3d x = p.r * radial_direction(p.theta) + Eigen::Vector3d(0, p.y, 0);
  const Eigen::Vector3d ey(0, 1, 0), spin_dir = ey.cross(x);  // ∂x/∂θ of the rotating point
  const Eigen::Vector3d ax[3] = {{1, 0, 0}, {0, 0, 1}, {0, 1, 0}};  // roll, yaw, spin axes
  k.P.setZero();
  k.P_theta.setZero();
  k.P(1, lateral) = 1.0;
  k.P(2, vertical) = 1.0;
  for (int a = 0; a < 3; ++a) {
    k.P.col(roll + a) = ax[a].cross(x);
    k.P_theta.col(roll + a) = ax[a].cross(spin_dir);
  }
  // the spin angle is cyclic: it must not enter the kinematics (FlexibleWheelset::evaluate_point)
  k.P_theta.col(spin).setZero();
  k.inverse_mass = M_.diagonal().cwiseInverse();
}

void RigidWheelset::append_implicit_triplets(int q_offset, int v_offset, std::vector<system::Triplet>& out) const {
  for (int i = 0; i < count; ++i) out.push_back({q_offset + i, v_offset + i, 1.0});
  for (int i = 0; i < count; ++i)
    for (int j = 0; j < count; ++j) {
      if (K_(i, j) != 0.0) out.push_back({v_offset + i, q_offset + j, -K_(i, j) / M_(i, i)});
      if (C_(i, j) != 0.0) out.push_back({v_offset + i, v_offset + j, -C_(i, j) / M_(i, i)});
    }
}

}  // namespace wtsim::wheelset
