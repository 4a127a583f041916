#include "model/wheelset/packed_point_map.hpp"

#include <stdexcept>

#include "model/core/simd_clones.hpp"

namespace wtsim::wheelset {
namespace {
using core::at4;
using core::Vec4;

// out[i] = Σ_k rows[i][k] xs[i][k] for N (row, vector) pairs in one pass over k: four partial
// sums per pair in one vector, reduced (s0 + s1) + (s2 + s3), then the tail k ≥ m − m mod 4 in
// order. The rows are zero-padded, the vectors (state slices) are read only up to m.
template <int N>
[[gnu::always_inline]] inline void sums(const double* const* rows, const double* const* xs, int m, double* out) {
  Vec4 acc[N];
#pragma GCC unroll 12
  for (int i = 0; i < N; ++i) acc[i] = Vec4{0.0, 0.0, 0.0, 0.0};
  const int m4 = m & ~3;
  for (int k = 0; k < m4; k += 4) {
#pragma GCC unroll 12
    for (int i = 0; i < N; ++i) acc[i] += at4(rows[i] + k) * at4(xs[i] + k);
  }
  for (int i = 0; i < N; ++i) {
    double s = (acc[i][0] + acc[i][1]) + (acc[i][2] + acc[i][3]);
    for (int k = m4; k < m; ++k) s += rows[i][k] * xs[i][k];
    out[i] = s;
  }
}

WTSIM_AVX2_CLONES void sums1(const double* const* rows, const double* const* xs, int m, double* out) {
  sums<1>(rows, xs, m, out);
}
WTSIM_AVX2_CLONES void sums3(const double* const* rows, const double* const* xs, int m, double* out) {
  sums<3>(rows, xs, m, out);
}
WTSIM_AVX2_CLONES void sums6(const double* const* rows, const double* const* xs, int m, double* out) {
  sums<6>(rows, xs, m, out);
}

// q̈_k += M⁻¹_k ((a_x,k F_a,x + a_y,k F_a,y + a_z,k F_a,z) + (b_x,k F_b,x + b_y,k F_b,y + b_z,k F_b,z))
WTSIM_AVX2_CLONES void add_two_point_forces(const double* a, const double* b, int stride, const double* inverse_mass,
                                            const double* F, double* qddot, int m) {
  const double *ax = a, *ay = a + stride, *az = a + 2 * stride, *bx = b, *by = b + stride, *bz = b + 2 * stride;
  const Vec4 f0{F[0], F[0], F[0], F[0]}, f1{F[1], F[1], F[1], F[1]}, f2{F[2], F[2], F[2], F[2]};
  const Vec4 g0{F[3], F[3], F[3], F[3]}, g1{F[4], F[4], F[4], F[4]}, g2{F[5], F[5], F[5], F[5]};
  const int m4 = m & ~3;
  for (int k = 0; k < m4; k += 4)
    at4(qddot + k) += at4(inverse_mass + k) * ((at4(ax + k) * f0 + at4(ay + k) * f1 + at4(az + k) * f2) +
                                               (at4(bx + k) * g0 + at4(by + k) * g1 + at4(bz + k) * g2));
  for (int k = m4; k < m; ++k)
    qddot[k] += inverse_mass[k] * ((ax[k] * F[0] + ay[k] * F[1] + az[k] * F[2]) + (bx[k] * F[3] + by[k] * F[4] + bz[k] * F[5]));
}

}  // namespace

PackedPointMap::PackedPointMap(const PointKinematics& k)
    : dofs_(int(k.P.cols())),
      stride_((int(k.P.cols()) + 3) & ~3),
      rows_(6 * std::size_t(stride_), 0.0),
      inverse_mass_(std::size_t(stride_), 0.0) {
  if (k.P_theta.cols() != k.P.cols() || k.inverse_mass.size() != k.P.cols())
    throw std::invalid_argument("packed point map: P, P_theta and inverse_mass of different sizes");
  for (int r = 0; r < 3; ++r)
    for (int j = 0; j < dofs_; ++j) {
      rows_[std::size_t(r * stride_ + j)] = k.P(r, j);
      rows_[std::size_t((r + 3) * stride_ + j)] = k.P_theta(r, j);
    }
  for (int j = 0; j < dofs_; ++j) inverse_mass_[std::size_t(j)] = k.inverse_mass[j];
}

Eigen::Vector3d PackedPointMap::displacement(const double* q) const {
  const double* rows[3] = {row(0), row(1), row(2)};
  const double* xs[3] = {q, q, q};
  Eigen::Vector3d u;
  sums3(rows, xs, dofs_, u.data());
  return u;
}

void PackedPointMap::displacements(const PackedPointMap& a, const PackedPointMap& b, const double* q,
                                   Eigen::Vector3d& u_a, Eigen::Vector3d& u_b) {
  if (a.dofs_ != b.dofs_) throw std::invalid_argument("packed point map: points of different wheelsets");
  const double* rows[6] = {a.row(0), a.row(1), a.row(2), b.row(0), b.row(1), b.row(2)};
  const double* xs[6] = {q, q, q, q, q, q};
  double s[6];
  sums6(rows, xs, a.dofs_, s);
  u_a = {s[0], s[1], s[2]};
  u_b = {s[3], s[4], s[5]};
}

double PackedPointMap::lateral_displacement(const double* q) const {
  const double* rows[1] = {row(1)};
  const double* xs[1] = {q};
  double u = 0.0;
  sums1(rows, xs, dofs_, &u);
  return u;
}

Eigen::Vector3d PackedPointMap::material_velocity(const double* q, const double* qdot, double spin_speed) const {
  const double* rows[6] = {row(0), row(1), row(2), row(3), row(4), row(5)};
  const double* xs[6] = {qdot, qdot, qdot, q, q, q};
  double s[6];
  sums6(rows, xs, dofs_, s);
  return {s[0] + spin_speed * s[3], s[1] + spin_speed * s[4], s[2] + spin_speed * s[5]};
}

void PackedPointMap::add_accelerations(const PackedPointMap& a, const Eigen::Vector3d& F_a, const PackedPointMap& b,
                                       const Eigen::Vector3d& F_b, double* qddot) {
  if (a.dofs_ != b.dofs_)  // (the inverse masses are a's: the points are of one wheelset)
    throw std::invalid_argument("packed point map: forces on points of different wheelsets");
  const double F[6] = {F_a.x(), F_a.y(), F_a.z(), F_b.x(), F_b.y(), F_b.z()};
  add_two_point_forces(a.rows_.data(), b.rows_.data(), a.stride_, a.inverse_mass_.data(), F, qddot, a.dofs_);
}

}  // namespace wtsim::wheelset
