#pragma once
/// Direct approximate inverse of a linear operator that is block diagonal in a known basis plus a
/// low-rank part: M = Q A' Qᵀ + U Wᵀ, solved as
///   M⁻¹ b = A⁻¹ b − A⁻¹ U (I + Wᵀ A⁻¹ U)⁻¹ Wᵀ A⁻¹ b   (Woodbury),  A⁻¹ = Q A'⁻¹ Qᵀ,
/// with A' block diagonal over the connected components of its entries (dense LU per block) and
/// Q orthogonal, acting as identity except on given subsets of the unknowns (e.g. a rail's
/// sleeper displacements in a discrete Fourier basis, where the uniform pads decouple).
/// Used as the static start's preconditioner (static_start_preconditioner.hpp): A the linear
/// track and wheelset, U Wᵀ the contacts' linearised stiffness.
#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "model/system/csc_matrix.hpp"

namespace wtsim::system {

/// x[index[k]] = Σ_a basis(k, a) x'[index[a]] on the unknowns `index`; `basis` orthogonal.
struct OrthogonalSubspace {
  std::vector<std::size_t> index;
  Eigen::MatrixXd basis;
};

class BlockPreconditioner {
 public:
  /// n unknowns; `entries` of A' (transformed coordinates, duplicates summed); every unknown
  /// must have a nonzero block. Throws std::invalid_argument if a block is singular or larger
  /// than `max_block` unknowns (the structure was not what the caller assumed).
  BlockPreconditioner(std::size_t n, const std::vector<Triplet>& entries, std::vector<OrthogonalSubspace> subspaces,
                      std::size_t max_block = 1500);

  [[nodiscard]] std::size_t size() const { return n_; }
  [[nodiscard]] std::size_t block_count() const { return blocks_.size(); }
  [[nodiscard]] std::size_t largest_block() const;
  /// Sets the low-rank part U Wᵀ (n × r each, original coordinates; r = 0 removes it). If
  /// I + Wᵀ A⁻¹ U is numerically singular (reciprocal condition ≤ 1e-12) the part is dropped.
  void set_low_rank(const Eigen::MatrixXd& U, const Eigen::MatrixXd& W);
  /// out = M⁻¹ b (b, out: length n; may alias)
  void solve(const double* b, double* out) const;

 private:
  struct Block {
    std::vector<std::size_t> index;
    Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  };
  void to_transformed(Eigen::VectorXd& v) const;
  void from_transformed(Eigen::VectorXd& v) const;
  void solve_blocks(Eigen::VectorXd& v) const;  // v ← A'⁻¹ v (transformed coordinates)

  std::size_t n_ = 0;
  std::vector<Block> blocks_;
  std::vector<OrthogonalSubspace> subspaces_;
  Eigen::MatrixXd y_, w_;                     // A'⁻¹ U' and W' (transformed)
  Eigen::PartialPivLU<Eigen::MatrixXd> capacitance_;  // I + W'ᵀ A'⁻¹ U'
  mutable Eigen::VectorXd work_;
};

}  // namespace wtsim::system
