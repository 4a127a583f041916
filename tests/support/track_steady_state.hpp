#pragma once
// Moving-frame steady state of a track whose support is entirely in J (continuous support) under
// loads fixed in the moving frame: ẏ = 0 ⇒ J y = −f_E, solved directly (sparse LU).
#include <doctest/doctest.h>

#include <vector>

#include <Eigen/Sparse>

#include "model/system/track_system.hpp"

namespace wtsim::test {

inline Eigen::SparseMatrix<double> to_eigen(const system::CscMatrix& a) {
  std::vector<Eigen::Triplet<double>> t;
  for (int c = 0; c < a.cols; ++c)
    for (int k = a.col_ptr[static_cast<std::size_t>(c)]; k < a.col_ptr[static_cast<std::size_t>(c) + 1]; ++k)
      t.emplace_back(a.row_index[static_cast<std::size_t>(k)], c, a.values[static_cast<std::size_t>(k)]);
  Eigen::SparseMatrix<double> m(a.rows, a.cols);
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

inline std::vector<double> moving_frame_steady_state(system::TrackSystem& track) {
  const Eigen::SparseMatrix<double> J = to_eigen(track.implicit_operator());
  std::vector<double> zero(track.size(), 0.0), f(track.size(), 0.0);
  track.explicit_rhs(0.0, zero.data(), f.data());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(J);
  REQUIRE(lu.info() == Eigen::Success);
  const Eigen::VectorXd y = lu.solve(-Eigen::Map<Eigen::VectorXd>(f.data(), static_cast<Eigen::Index>(f.size())));
  return {y.data(), y.data() + y.size()};
}

}  // namespace wtsim::test
