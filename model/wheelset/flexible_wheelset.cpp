#include "model/wheelset/flexible_wheelset.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>

#include "model/fe/axisymmetric_modes.hpp"
#include "model/geometry/wheelset_section.hpp"
#include "model/wheelset/modal_integrals.hpp"
#include "model/wheelset/stress_stiffening.hpp"

namespace wtsim::wheelset {
namespace {
constexpr double pi = std::numbers::pi;
constexpr int max_supported_harmonic = 63;

const WheelsetModalBasis& checked(const std::shared_ptr<const WheelsetModalBasis>& basis,
                                  const FlexibleWheelsetOptions& options) {
  if (!basis) throw std::invalid_argument("flexible wheelset: no modal basis");
  basis->validate();
  options.validate();
  return *basis;
}

}  // namespace

void FlexibleWheelsetOptions::validate() const {
  if (!(speed >= 0.0) || !std::isfinite(speed))
    throw std::invalid_argument("flexible wheelset: speed must be >= 0 m/s, got " + std::to_string(speed));
  if (!(loss_factor >= 0.0 && loss_factor < 2.0))
    throw std::invalid_argument("flexible wheelset: loss factor must be in [0, 2), got " + std::to_string(loss_factor));
  suspension.validate();
}

FlexibleWheelset::FlexibleWheelset(std::shared_ptr<const WheelsetModalBasis> basis, const FlexibleWheelsetOptions& options)
    : basis_(std::move(basis)), options_(options), locator_(checked(basis_, options).mesh) {
  omega_ = options.speed / basis_->nominal_radius;
  for (int n : basis_->harmonic) max_harmonic_ = std::max(max_harmonic_, n);
  if (max_harmonic_ > max_supported_harmonic)
    throw std::invalid_argument("flexible wheelset: harmonic " + std::to_string(max_harmonic_) + " above the supported " +
                                std::to_string(max_supported_harmonic));
  const auto& b = *basis_;
  node_major_ = node_major_shapes(b);
  const auto mp = geometry::section_mass_properties(b.mesh, b.material.density, true);
  mass_ = mp.mass, polar_ = mp.polar_inertia, transverse_ = mp.transverse_inertia;
  compute_modal_integrals();
  compute_spin_rotation();
  options_.loads.validate(mass_);
  compute_stress_stiffness();
  compute_suspension_and_loads();
}

int FlexibleWheelset::spin_coordinate() const {
  const auto& b = *basis_;
  for (int i = 0; i < b.size(); ++i)
    if (b.is_rigid(i) && b.harmonic[i] == 0 && b.family[i] == 1 && b.symmetry[i] > 0) return i;
  return -1;
}

void FlexibleWheelset::compute_spin_rotation() {
  const int spin = spin_coordinate();
  if (spin < 0) return;
  // a rigid rotation β about +Y moves every particle by u_θ = β r; the mode's circumferential
  // displacement is u_θ = −T(r, y) (family 1, n = 0: evaluate_point), so β per unit coordinate is
  // −T / r at any node off the axis — taken at the outermost node, where it is best resolved
  const auto& b = *basis_;
  int outer = 0;
  for (int a = 1; a < b.mesh.node_count(); ++a)
    if (b.mesh.r[std::size_t(a)] > b.mesh.r[std::size_t(outer)]) outer = a;
  spin_rotation_ = -node_major_(3 * b.shape[spin] + 1, outer) / b.mesh.r[std::size_t(outer)];
}

std::string FlexibleWheelset::dof_name(int i) const {
  const auto& b = *basis_;
  return "wheelset.mode" + std::to_string(i) + "(n=" + std::to_string(b.harmonic[i]) + "," +
         (b.family[i] == 0 ? "cos" : "sin") + "," + (b.symmetry[i] > 0 ? "sym" : "anti") + ")";
}

void FlexibleWheelset::compute_modal_integrals() {
  // from the modal cache with the basis when it carries them (io/wheelset_factory.cpp), else computed
  const auto& b = *basis_;
  const WheelsetModalIntegrals computed = b.integrals.sized(b.size()) ? WheelsetModalIntegrals{} : modal_integrals(b, node_major_);
  const WheelsetModalIntegrals& mi = b.integrals.sized(b.size()) ? b.integrals : computed;
  G_ = mi.gyroscopic;
  A_ = mi.convective;
  f_ = mi.centrifugal_load;
  gravity_ = (-options_.loads.gravity * pi) * mi.gravity_shape_sum;
}

void FlexibleWheelset::compute_stress_stiffness() {
  const int m = basis_->size();
  if (!options_.stress_stiffening) {
    Ks_.setZero(m, m);
  } else if (basis_->stress_stiffness.rows() == m && basis_->stress_stiffness.cols() == m) {
    Ks_ = basis_->stress_stiffness;  // carried with the basis (modal cache)
  } else {
    Ks_ = centrifugal_stress_stiffness(*basis_);
  }
}

void FlexibleWheelset::compute_suspension_and_loads() {
  const auto& b = *basis_;
  const int m = b.size();
  Eigen::MatrixXd Kj = Eigen::MatrixXd::Zero(m, m), Cj = Eigen::MatrixXd::Zero(m, m);
  Eigen::VectorXd Qj = Eigen::VectorXd::Zero(m);
  const auto& s = options_.suspension;
  const Eigen::Vector3d k(s.longitudinal_stiffness, s.lateral_stiffness, s.vertical_stiffness);
  const Eigen::Vector3d c(s.longitudinal_damping, s.lateral_damping, s.vertical_damping);
  const double sprung = options_.loads.axle_load - mass_ * options_.loads.gravity;
  PointKinematics pk(m);
  Eigen::Matrix<double, 3, Eigen::Dynamic> Pj(3, m);
  for (double side : {1.0, -1.0}) {
    // Journal centre: on the axle axis (solid axle), or the mean motion of the bore circle of a
    // hollow axle — the average over M points is exact for the Cartesian harmonics ≤ N + 1 when
    // M > N + 1. There the material velocity is P q̇ (the circle mean of ∂/∂θ vanishes).
    const double rj = b.journal_inner_radius, yj = side * b.journal_centre_y;
    const int M = rj > 0 ? 2 * (max_harmonic_ + 2) : 1;
    Pj.setZero();
    for (int i = 0; i < M; ++i) {
      try {
        evaluate_point({rj, yj, 2 * pi * i / M}, pk);
      } catch (const std::out_of_range&) {
        throw std::invalid_argument("flexible wheelset: the journal centre circle (r = " + std::to_string(rj) +
                                    " m, y = " + std::to_string(yj) + " m) is outside the body");
      }
      Pj += pk.P / M;
    }
    Kj.noalias() += Pj.transpose() * k.asDiagonal() * Pj;
    Cj.noalias() += Pj.transpose() * c.asDiagonal() * Pj;
    Qj.noalias() += Pj.transpose() * Eigen::Vector3d(0, 0, -0.5 * sprung);
  }
  const Eigen::VectorXd w = Eigen::Map<const Eigen::VectorXd>(b.omega.data(), m);
  Keff_ = Eigen::MatrixXd(w.array().square().matrix().asDiagonal()) + omega_ * omega_ * (Ks_ - A_) + Kj;
  Ceff_ = 2 * omega_ * G_ + Eigen::MatrixXd((options_.loss_factor * w).asDiagonal()) + Cj;
  constant_ = omega_ * omega_ * f_ + gravity_ + Qj;
}

void FlexibleWheelset::evaluate_point(const SpatialPoint& p, PointKinematics& k) const {
  const auto& b = *basis_;
  if (k.P.cols() != b.size()) throw std::invalid_argument("flexible wheelset: point kinematics of the wrong size");
  SectionLocation loc;
  locator_.locate(p.r, std::abs(p.y), loc);
  const bool mirrored = p.y < 0;
  std::array<double, max_supported_harmonic + 1> cn{}, sn{};
  for (int n = 0; n <= max_harmonic_; ++n) cn[n] = std::cos(n * p.theta), sn[n] = std::sin(n * p.theta);
  const Eigen::Vector3d er = radial_direction(p.theta), et = circumferential_direction(p.theta), ey(0, 1, 0);
  // Interpolated (R, T, Y) of every shape column at the point, from contiguous node columns.
  const int S = static_cast<int>(node_major_.rows()) / 3;
  auto rty = k.workspace.head(3 * S);
  rty.setZero();
  const auto& conn = b.mesh.elements[loc.element];
  for (int a = 0; a < fe::AxisymmetricMesh::nodes_of(b.mesh.types[loc.element]); ++a)
    rty.noalias() += loc.N[a] * node_major_.col(conn[a]);
  for (int i = 0; i < b.size(); ++i) {
    const int col = b.shape[i];
    double R = rty[3 * col], T = rty[3 * col + 1], Y = rty[3 * col + 2];
    if (mirrored) {  // u(r, −y) = (σ u_r, σ u_θ, −σ u_y)(r, y), σ = symmetry
      const double sg = b.symmetry[i];
      R *= sg, T *= sg, Y *= -sg;
    }
    const int n = b.harmonic[i];
    const double c = cn[n], s = sn[n];
    double ur, ut, uy, dr, dt, dy;
    if (b.family[i] == 0) {
      ur = R * c, ut = T * s, uy = Y * c;
      dr = -(n * R + T) * s, dt = (n * T + R) * c, dy = -n * Y * s;
    } else {
      ur = R * s, ut = -T * c, uy = Y * s;
      dr = (n * R + T) * c, dt = (n * T + R) * s, dy = n * Y * c;
    }
    k.P.col(i) = ur * er + ut * et + uy * ey;
    k.P_theta.col(i) = dr * er + dt * et + dy * ey;
  }
  // The rigid rotation about the axle is a cyclic coordinate of the axisymmetric body: its angle
  // grows without bound at any steady creep (spin slip ξV/r), and the linearised term Ω P' q of
  // that mode (−Ω r θ e_r: the velocity of the particle whose *reference* point is p, now r θ
  // away) would turn into a spurious radial velocity at the contact, projected onto the lateral
  // creepage by sin γ (issue #15 finding 8: a lateral force drift of ~10 N/ms). The particle that
  // is at p moves as before, so the angle must not enter the kinematics: P' of the spin mode is 0
  // (its rate still does, through P q̇; the moment through Pᵀ F).
  if (const int spin = spin_coordinate(); spin >= 0) k.P_theta.col(spin).setZero();
  k.inverse_mass.setOnes();
}

void FlexibleWheelset::append_implicit_triplets(int q_offset, int v_offset, std::vector<system::Triplet>& out) const {
  const int m = dof_count();
  for (int i = 0; i < m; ++i) out.push_back({q_offset + i, v_offset + i, 1.0});
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      if (Keff_(i, j) != 0.0) out.push_back({v_offset + i, q_offset + j, -Keff_(i, j)});
      if (Ceff_(i, j) != 0.0) out.push_back({v_offset + i, v_offset + j, -Ceff_(i, j)});
    }
}

}  // namespace wtsim::wheelset
