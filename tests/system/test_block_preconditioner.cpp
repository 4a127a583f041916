// BlockPreconditioner (model/system/block_preconditioner.hpp): M = Q A' Qᵀ + U Wᵀ with A' block
// diagonal in a basis Q that is orthogonal on a subset of the unknowns; solve() must be M⁻¹ to
// round-off (Woodbury is exact algebra), and the blocks must be the connected components.
#include <doctest/doctest.h>

#include <random>
#include <vector>

#include <Eigen/Dense>

#include "model/system/block_preconditioner.hpp"

using namespace wtsim::system;

namespace {

// Dense M for the same data, to check against.
Eigen::MatrixXd dense_operator(std::size_t n, const std::vector<Triplet>& entries, const OrthogonalSubspace& sub,
                               const Eigen::MatrixXd& U, const Eigen::MatrixXd& W) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(Eigen::Index(n), Eigen::Index(n));
  for (const auto& e : entries) A(e.row, e.col) += e.value;
  Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(Eigen::Index(n), Eigen::Index(n));
  for (std::size_t a = 0; a < sub.index.size(); ++a)
    for (std::size_t b = 0; b < sub.index.size(); ++b)
      Q(Eigen::Index(sub.index[a]), Eigen::Index(sub.index[b])) = sub.basis(Eigen::Index(a), Eigen::Index(b));
  return Q * A * Q.transpose() + U * W.transpose();
}

}  // namespace

TEST_CASE("block preconditioner: blocks in a rotated subspace plus a low-rank part are inverted to round-off") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::size_t n = 40;
  // three blocks: {0..9}, {10..24}, {25..39}, diagonally dominant (well conditioned)
  std::vector<Triplet> entries;
  const std::vector<std::pair<int, int>> ranges = {{0, 10}, {10, 25}, {25, 40}};
  for (const auto& [a, b] : ranges)
    for (int i = a; i < b; ++i)
      for (int j = a; j < b; ++j) entries.push_back({i, j, (i == j ? 20.0 : 0.0) + u(rng)});
  // orthogonal basis on an index set that spans two blocks
  OrthogonalSubspace sub;
  for (std::size_t i = 5; i < 15; ++i) sub.index.push_back(i);
  Eigen::MatrixXd R = Eigen::MatrixXd::NullaryExpr(10, 10, [&] { return u(rng); });
  sub.basis = Eigen::HouseholderQR<Eigen::MatrixXd>(R).householderQ();
  BlockPreconditioner P(n, entries, {sub});
  CHECK(P.block_count() == 3);
  CHECK(P.largest_block() == 15);

  const Eigen::MatrixXd U = Eigen::MatrixXd::NullaryExpr(Eigen::Index(n), 4, [&] { return u(rng); });
  const Eigen::MatrixXd W = Eigen::MatrixXd::NullaryExpr(Eigen::Index(n), 4, [&] { return u(rng); });
  for (const bool low_rank : {false, true}) {
    INFO("low-rank part " << low_rank);
    if (low_rank) P.set_low_rank(U, W);
    const Eigen::MatrixXd M = dense_operator(n, entries, sub, low_rank ? U : Eigen::MatrixXd::Zero(Eigen::Index(n), 4),
                                             low_rank ? W : Eigen::MatrixXd::Zero(Eigen::Index(n), 4));
    const Eigen::VectorXd x = Eigen::VectorXd::NullaryExpr(Eigen::Index(n), [&] { return u(rng); });
    const Eigen::VectorXd b = M * x;
    Eigen::VectorXd z = Eigen::VectorXd::Zero(Eigen::Index(n));
    P.solve(b.data(), z.data());
    // backward-stable solves: error ≈ cond(M) ε ‖x‖ with cond(M) = O(10) here
    CHECK((z - x).lpNorm<Eigen::Infinity>() <= 1e-12 * x.lpNorm<Eigen::Infinity>());
  }
}

TEST_CASE("block preconditioner: a singular block is refused") {
  std::vector<Triplet> entries = {{0, 0, 1.0}, {1, 1, 1.0}, {1, 2, 1.0}, {2, 1, 1.0}, {2, 2, 1.0}};
  CHECK_THROWS_AS(BlockPreconditioner(3, entries, {}), std::invalid_argument);
  entries = {{0, 0, 1.0}, {1, 1, 1.0}, {1, 0, 1.0}};
  CHECK_THROWS_AS(BlockPreconditioner(2, entries, {}, 1), std::invalid_argument);  // block of 2 > limit 1
}
