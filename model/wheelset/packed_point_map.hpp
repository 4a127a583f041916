#pragma once
/// A wheel point's maps P and P' = ∂P/∂θ (PointKinematics, wheelset_model.hpp) stored row by
/// row for the contact's per-evaluation sums over the wheelset coordinates (paper eq. 1–4: the
/// wheel's displacement P q and material velocity P q̇ + Ω P' q at the contact, and the
/// generalised forces Pᵀ F). PointKinematics keeps P column-major (3 × m), for which Eigen's
/// product handles the three rows in one and a half SSE2 packets; here each of the six rows is
/// contiguous and zero-padded to a multiple of 4, so every sum runs in 4-wide vectors (AVX2 copies
/// chosen at load time, model/core/simd_clones.hpp) — for the flexible wheelset's ≈ 430 modes
/// about 4× fewer instructions than the Eigen products. The sums are in a fixed order (four
/// interleaved partial sums over k, reduced (s0 + s1) + (s2 + s3), then the tail in order), so
/// results do not depend on the thread count or the CPU; they differ from Eigen's products at
/// round-off.
#include <Eigen/Core>
#include <vector>

#include "model/wheelset/wheelset_model.hpp"

namespace wtsim::wheelset {

class PackedPointMap {
 public:
  PackedPointMap() = default;
  /// Copies k.P, k.P_theta and k.inverse_mass (a fixed point: call again if the point changes).
  explicit PackedPointMap(const PointKinematics& k);

  [[nodiscard]] int dof_count() const { return dofs_; }
  /// u = P q, m.
  [[nodiscard]] Eigen::Vector3d displacement(const double* q) const;
  /// u_a = P_a q and u_b = P_b q of two points of one wheelset in one pass over q, m.
  static void displacements(const PackedPointMap& a, const PackedPointMap& b, const double* q, Eigen::Vector3d& u_a,
                            Eigen::Vector3d& u_b);
  /// Y component of P q, m.
  [[nodiscard]] double lateral_displacement(const double* q) const;
  /// v = P q̇ + Ω P' q, m/s (without the rigid spin Ω e_Y × p).
  [[nodiscard]] Eigen::Vector3d material_velocity(const double* q, const double* qdot, double spin_speed) const;
  /// q̈ += M⁻¹ (P_aᵀ F_a + P_bᵀ F_b): point forces F_a at a and F_b at b (N, track axes) in one
  /// pass over the coordinates (a and b of the same wheelset).
  static void add_accelerations(const PackedPointMap& a, const Eigen::Vector3d& F_a, const PackedPointMap& b,
                                const Eigen::Vector3d& F_b, double* qddot);

 private:
  [[nodiscard]] const double* row(int r) const { return rows_.data() + std::size_t(r) * std::size_t(stride_); }
  int dofs_ = 0, stride_ = 0;       // m and m rounded up to a multiple of 4
  std::vector<double> rows_;        // P_x, P_y, P_z, P'_x, P'_y, P'_z, each stride_ long, zero-padded
  std::vector<double> inverse_mass_;  // stride_ long, zero-padded
};

}  // namespace wtsim::wheelset
