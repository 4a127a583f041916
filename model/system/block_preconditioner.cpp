#include "model/system/block_preconditioner.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace wtsim::system {
namespace {

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

BlockPreconditioner::BlockPreconditioner(std::size_t n, const std::vector<Triplet>& entries,
                                         std::vector<OrthogonalSubspace> subspaces, std::size_t max_block)
    : n_(n), subspaces_(std::move(subspaces)), work_(Eigen::Index(n)) {
  for (const auto& s : subspaces_)
    if (s.basis.rows() != Eigen::Index(s.index.size()) || s.basis.cols() != s.basis.rows())
      throw std::invalid_argument("block preconditioner: a subspace basis must be square, one row per unknown");
  // blocks = connected components of the entries' graph
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  for (const auto& e : entries) {
    if (std::size_t(e.row) >= n || std::size_t(e.col) >= n) throw std::invalid_argument("block preconditioner: entry outside the matrix");
    if (e.value == 0.0) continue;
    const std::size_t a = find_root(parent, std::size_t(e.row)), b = find_root(parent, std::size_t(e.col));
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  std::vector<std::size_t> block_of(n), local(n);
  std::vector<long> root_block(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t r = find_root(parent, i);
    if (root_block[r] < 0) {
      root_block[r] = long(blocks_.size());
      blocks_.emplace_back();
    }
    Block& b = blocks_[std::size_t(root_block[r])];
    block_of[i] = std::size_t(root_block[r]);
    local[i] = b.index.size();
    b.index.push_back(i);
  }
  std::vector<Eigen::MatrixXd> dense(blocks_.size());
  for (std::size_t k = 0; k < blocks_.size(); ++k) {
    const std::size_t m = blocks_[k].index.size();
    if (m > max_block)
      throw std::invalid_argument("block preconditioner: a block of " + std::to_string(m) + " unknowns (limit " +
                                  std::to_string(max_block) + ")");
    dense[k] = Eigen::MatrixXd::Zero(Eigen::Index(m), Eigen::Index(m));
  }
  for (const auto& e : entries) {
    const std::size_t k = block_of[std::size_t(e.row)];
    if (e.value != 0.0) dense[k](Eigen::Index(local[std::size_t(e.row)]), Eigen::Index(local[std::size_t(e.col)])) += e.value;
  }
  for (std::size_t k = 0; k < blocks_.size(); ++k) {
    blocks_[k].lu.compute(dense[k]);
    const double rcond = blocks_[k].lu.rcond();
    if (!(rcond > 1e-15))
      throw std::invalid_argument("block preconditioner: singular block of " + std::to_string(blocks_[k].index.size()) +
                                  " unknowns (reciprocal condition " + std::to_string(rcond) + ")");
  }
}

std::size_t BlockPreconditioner::largest_block() const {
  std::size_t m = 0;
  for (const auto& b : blocks_) m = std::max(m, b.index.size());
  return m;
}

void BlockPreconditioner::to_transformed(Eigen::VectorXd& v) const {
  for (const auto& s : subspaces_) {
    Eigen::VectorXd part(Eigen::Index(s.index.size()));
    for (std::size_t k = 0; k < s.index.size(); ++k) part[Eigen::Index(k)] = v[Eigen::Index(s.index[k])];
    const Eigen::VectorXd t = s.basis.transpose() * part;
    for (std::size_t k = 0; k < s.index.size(); ++k) v[Eigen::Index(s.index[k])] = t[Eigen::Index(k)];
  }
}

void BlockPreconditioner::from_transformed(Eigen::VectorXd& v) const {
  for (const auto& s : subspaces_) {
    Eigen::VectorXd part(Eigen::Index(s.index.size()));
    for (std::size_t k = 0; k < s.index.size(); ++k) part[Eigen::Index(k)] = v[Eigen::Index(s.index[k])];
    const Eigen::VectorXd t = s.basis * part;
    for (std::size_t k = 0; k < s.index.size(); ++k) v[Eigen::Index(s.index[k])] = t[Eigen::Index(k)];
  }
}

void BlockPreconditioner::solve_blocks(Eigen::VectorXd& v) const {
  for (const auto& b : blocks_) {
    Eigen::VectorXd part(Eigen::Index(b.index.size()));
    for (std::size_t k = 0; k < b.index.size(); ++k) part[Eigen::Index(k)] = v[Eigen::Index(b.index[k])];
    part = b.lu.solve(part);
    for (std::size_t k = 0; k < b.index.size(); ++k) v[Eigen::Index(b.index[k])] = part[Eigen::Index(k)];
  }
}

void BlockPreconditioner::set_low_rank(const Eigen::MatrixXd& U, const Eigen::MatrixXd& W) {
  if (U.cols() == 0) {
    y_.resize(Eigen::Index(n_), 0);
    w_.resize(Eigen::Index(n_), 0);
    return;
  }
  if (U.rows() != Eigen::Index(n_) || W.rows() != Eigen::Index(n_) || U.cols() != W.cols())
    throw std::invalid_argument("block preconditioner: low-rank factors must be n × r");
  y_ = U;
  w_ = W;
  for (Eigen::Index j = 0; j < U.cols(); ++j) {
    Eigen::VectorXd u = y_.col(j), w = w_.col(j);
    to_transformed(u);
    solve_blocks(u);
    to_transformed(w);
    y_.col(j) = u;
    w_.col(j) = w;
  }
  const Eigen::MatrixXd c = Eigen::MatrixXd::Identity(U.cols(), U.cols()) + w_.transpose() * y_;
  capacitance_.compute(c);
  if (!(capacitance_.rcond() > 1e-12)) {  // A + U Wᵀ (nearly) singular: the blocks alone
    y_.resize(Eigen::Index(n_), 0);
    w_.resize(Eigen::Index(n_), 0);
  }
}

void BlockPreconditioner::solve(const double* b, double* out) const {
  for (std::size_t i = 0; i < n_; ++i) work_[Eigen::Index(i)] = b[i];
  to_transformed(work_);
  solve_blocks(work_);
  if (y_.cols() > 0) work_ -= y_ * capacitance_.solve(w_.transpose() * work_);
  from_transformed(work_);
  for (std::size_t i = 0; i < n_; ++i) out[i] = work_[Eigen::Index(i)];
}

}  // namespace wtsim::system
