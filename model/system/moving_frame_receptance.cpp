#include "model/system/moving_frame_receptance.hpp"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

namespace wtsim::system {

std::vector<Eigen::Matrix3cd> moving_frame_point_receptance(const TrackSystem& track, int rail,
                                                            const rail::RailPointProbe& probe, double x,
                                                            const std::vector<double>& frequencies) {
  if (track.rail_setup(rail).kind != SupportKind::continuous)
    throw std::invalid_argument("moving-frame receptance: the rail is discretely supported (time-varying in the moving frame)");
  using cd = std::complex<double>;
  const CscMatrix& J = track.implicit_operator();
  const int n = J.rows;
  const std::size_t q0 = track.q_offset(rail), v0 = track.qdot_offset(rail);
  const int modes = probe.mode_count();
  if (int(v0 - q0) != modes) throw std::invalid_argument("moving-frame receptance: probe of another rail basis");
  // B: the point force's modal forces Φ(x)ᵀ e_d on the q̈ rows (unit modal masses)
  Eigen::MatrixXcd rhs = Eigen::MatrixXcd::Zero(n, 3);
  std::vector<double> scratch(static_cast<std::size_t>(n), 0.0);
  Eigen::MatrixXd phi_t(modes, 3);
  for (int d = 0; d < 3; ++d) {
    std::fill(scratch.begin(), scratch.end(), 0.0);
    track.add_point_force(rail, probe, x, Eigen::Vector3d::Unit(d), scratch.data());
    for (int m = 0; m < modes; ++m) {
      phi_t(m, d) = scratch[v0 + std::size_t(m)];
      rhs(Eigen::Index(v0) + m, d) = scratch[v0 + std::size_t(m)];
    }
  }
  std::vector<Eigen::Triplet<cd>> base;
  base.reserve(J.nnz() + std::size_t(n));
  for (int c = 0; c < J.cols; ++c)
    for (int k = J.col_ptr[std::size_t(c)]; k < J.col_ptr[std::size_t(c) + 1]; ++k)
      base.emplace_back(J.row_index[std::size_t(k)], c, -J.values[std::size_t(k)]);
  std::vector<Eigen::Matrix3cd> out;
  out.reserve(frequencies.size());
  for (double f : frequencies) {
    if (!(f > 0.0) || !std::isfinite(f))
      throw std::invalid_argument("moving-frame receptance: frequency " + std::to_string(f) + " Hz, expected > 0");
    auto t = base;
    const cd iw(0.0, 2.0 * std::numbers::pi * f);
    for (int i = 0; i < n; ++i) t.emplace_back(i, i, iw);
    Eigen::SparseMatrix<cd> A(n, n);
    A.setFromTriplets(t.begin(), t.end());  // duplicates summed: iω I − J
    Eigen::SparseLU<Eigen::SparseMatrix<cd>> lu(A);
    if (lu.info() != Eigen::Success) throw std::runtime_error("moving-frame receptance: singular track operator");
    const Eigen::MatrixXcd y = lu.solve(rhs);
    // û = Φ(x) q̂ with Φ = (Φᵀ)ᵀ from the same probe
    out.emplace_back(phi_t.transpose().cast<cd>() * y.middleRows(Eigen::Index(q0), modes));
  }
  return out;
}

}  // namespace wtsim::system
