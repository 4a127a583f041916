#include "model/system/contact_linearisation.hpp"

#include <algorithm>
#include <cmath>

namespace wtsim::system {

ContactForceLinearisation WheelRailCoupling::linearise_force() {
  ContactForceLinearisation lin;
  const auto& s = state_;
  if (!(s.normal_force > 0.0)) return lin;
  lin.in_contact = true;
  // the strip law's normal force acts at the geometric point, outside contact_force_; track_force
  // (below) includes it, so the base force must too (without it the "stiffness" was N n / dδ)
  const Eigen::Vector3d F0 = contact_force_ + normal_force_geometric_;
  // Normal: δ = n·(u_g − u) + r n_z ⇒ ∂δ/∂u = −nᵀ. A relative step of 1e-3 of δ resolves
  // dN/dδ (N ∝ δ^{3/2} for Hertz: the forward difference errs by ≈ 2.5e-4 relative).
  const double d_delta = std::max(1e-3 * std::abs(s.approach), 1e-10);
  const Eigen::Vector3d F_delta = track_force(solve_patch(s.approach + d_delta, s.creepages));
  lin.stiffness = -((F_delta - F0) / d_delta) * frame_.normal.transpose();
  // Creep: a velocity step of 1e-7 V is a creepage step of 1e-7, far inside FASTSIM's linear
  // range at creepages of 1e-4…1e-2 and far above round-off of the forces.
  const double d_velocity = 1e-7 * std::max(settings_.speed, 1.0);
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d v = relative_velocity_;
    v[k] += d_velocity;
    const Eigen::Vector3d F = track_force(solve_patch(s.approach, creepages_for(v)));
    lin.damping.col(k) = (F - F0) / d_velocity;
  }
  solve_patch(s.approach, s.creepages);  // the patch of the evaluation again (snapshots read it)
  if (strip_law_ && s.approach > 0.0) {
    // ∂N/∂Δy and ∂²U/∂Δy² by a central difference of the field (C¹ in Δy, so its second
    // derivative is piecewise smooth): 0.1 µm, far below the 0.1 mm rows, one-sided at the table ends
    const auto grid = table_->dy();
    const double yp = std::min(s.lateral_shift + 1e-7, grid.back()), ym = std::max(s.lateral_shift - 1e-7, grid.front());
    const auto p = strip_law_->evaluate(s.approach, yp), m = strip_law_->evaluate(s.approach, ym);
    lin.normal_force_lateral_slope = (p.normal_force - m.normal_force) / (yp - ym);
    lin.lateral_stiffness = (p.lateral_slope - m.lateral_slope) / (yp - ym);
    lin.normal = frame_.normal;
  }
  return lin;
}

void append_contact_operator(WheelRailCoupling& coupling, const TrackSystem& track, int wheelset_dofs,
                             LowRankOperator& L, std::vector<double>& scratch) {
  const auto lin = coupling.linearise_force();
  if (!lin.in_contact) return;
  const auto& set = coupling.settings();
  const int rail = set.rail;
  const std::size_t rail_q = track.q_offset(rail), rail_v = track.qdot_offset(rail);
  const std::size_t rail_modes = rail_v - rail_q;
  const auto& P = coupling.wheel_contact_map();  // 3 × wheelset DOFs
  // Φ_r at the rail contact point: add_point_force(e_k) writes row k of Φ_r on the rail's q̇ rows.
  Eigen::Matrix<double, 3, Eigen::Dynamic> Phi(3, Eigen::Index(rail_modes));
  for (int k = 0; k < 3; ++k) {
    track.add_point_force(rail, coupling.rail_contact_probe(), set.contact_x, Eigen::Vector3d::Unit(k), scratch.data());
    for (std::size_t i = 0; i < rail_modes; ++i) {
      Phi(k, Eigen::Index(i)) = scratch[rail_v + i];
      scratch[rail_v + i] = 0.0;
    }
  }
  L.begin_columns(3);
  const auto add_dofs = [&](const Eigen::Matrix<double, 3, Eigen::Dynamic>& M, double sign, std::size_t q0, std::size_t v0) {
    const Eigen::Matrix<double, 3, Eigen::Dynamic> KM = sign * lin.stiffness * M, CM = sign * lin.damping * M;
    for (Eigen::Index i = 0; i < M.cols(); ++i) {
      const Eigen::Vector3d m = sign * M.col(i);
      L.add_u(v0 + std::size_t(i), m.data(), 3);
      const Eigen::Vector3d wq = KM.col(i), wv = CM.col(i);
      L.add_w(q0 + std::size_t(i), wq.data(), 3);
      L.add_w(v0 + std::size_t(i), wv.data(), 3);
    }
  };
  add_dofs(P.leftCols(wheelset_dofs), 1.0, set.wheelset_q_offset, set.wheelset_v_offset);
  add_dofs(Phi, -1.0, rail_q, rail_v);
  if (lin.normal_force_lateral_slope == 0.0 && lin.lateral_stiffness == 0.0) return;
  // Strip law: the generalized force −∇U(δ, Δy), ∇δ = −Mᵀn and g = ∇Δy (the tape-circle points
  // minus the rail crown), has beyond the normal stiffness above the tangent
  //   U_δy (Mᵀn gᵀ + g nᵀM) − U_yy g gᵀ:
  // rank 2, columns Mᵀn (row weights U_δy gᵀ) and g (row weights U_δy nᵀM − U_yy gᵀ).
  const Eigen::RowVectorXd g_wheel = coupling.lateral_shift_wheel_map();
  track.add_point_force(rail, coupling.lateral_shift_rail_probe(), set.contact_x, Eigen::Vector3d::UnitY(), scratch.data());
  Eigen::VectorXd g_rail = Eigen::VectorXd::Zero(Eigen::Index(rail_modes));
  for (std::size_t i = 0; i < rail_modes; ++i) {
    g_rail[Eigen::Index(i)] = -scratch[rail_v + i];  // Δy = ... − e_Y·u_crown
    scratch[rail_v + i] = 0.0;
  }
  const double u_dy = lin.normal_force_lateral_slope, u_yy = lin.lateral_stiffness;
  L.begin_columns(2);
  const auto add_pair = [&](std::size_t q, std::size_t v, double mn, double g) {
    const double u[2] = {mn, g}, w[2] = {u_dy * g, u_dy * mn - u_yy * g};
    L.add_u(v, u, 2);
    L.add_w(q, w, 2);
  };
  const Eigen::RowVectorXd n_wheel = lin.normal.transpose() * P.leftCols(wheelset_dofs);
  for (int i = 0; i < wheelset_dofs; ++i)
    add_pair(set.wheelset_q_offset + std::size_t(i), set.wheelset_v_offset + std::size_t(i), n_wheel[i], g_wheel[i]);
  const Eigen::RowVectorXd n_rail = -lin.normal.transpose() * Phi;
  for (std::size_t i = 0; i < rail_modes; ++i)
    add_pair(rail_q + i, rail_v + i, n_rail[Eigen::Index(i)], g_rail[Eigen::Index(i)]);
}

}  // namespace wtsim::system
