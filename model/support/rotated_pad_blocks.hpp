#pragma once
/// Time-invariant uniform-pad operator in rotated modal coordinates (docs/support.md §2):
/// block diagonal over the harmonic classes, each block Q̃ = K q̃ + C ṽ with K, C the pad
/// stiffness and damping matrices of the class (rows and columns: the class's modes of one
/// parity, rotated displacement q̃ and rotated material rate ṽ).
///
/// Storage is chosen for the per-call product, the largest part of the explicit pad force:
/// * one contiguous array for all blocks, row tile by row tile (16 rows; a block's last tile
///   padded with zero rows to a multiple of 4), per column j K(tile, j) then C(tile, j): the
///   product streams through it once, keeping a tile's outputs in registers (one pass over the
///   coefficients, each output stored once). With the padding every tile is whole AVX2 vectors,
///   and the product runs at the FMA throughput bound (docs/performance.md, "Discrete pad
///   forces", bench_support BM_pad_class_blocks);
/// * a block may serve two right-hand sides ("columns"): for 0 < r < S/2 the sin-family block
///   of a class equals D K_cos D with D = ±1 (sign of n ≡ ±r mod S), so the cos block is
///   applied to [q̃_cos, D q̃_sin], which halves the stored doubles.
/// Two kernels: generic SSE2, and AVX2 + FMA selected at run time (the build targets generic
/// x86-64); they differ in rounding only. No allocation in apply().
#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace wtsim::support {

class RotatedPadBlocks {
 public:
  /// use_fma: take the AVX2/FMA kernel when the CPU has it (false: the generic SSE2 kernel)
  explicit RotatedPadBlocks(bool use_fma = true);

  /// Appends a block (stiffness and damping: size × size) acting on `columns` right-hand
  /// sides; returns the offset of its first column in the rotated vectors. Column k of the
  /// block occupies [offset + k·size, offset + (k + 1)·size).
  std::size_t add(const Eigen::MatrixXd& stiffness, const Eigen::MatrixXd& damping, int columns);

  /// length of the rotated vectors q̃, ṽ, Q̃ (all blocks and columns)
  [[nodiscard]] std::size_t vector_size() const { return vector_size_; }
  /// stored doubles, padding included (cost measure: each is used for `columns` multiply-adds per call)
  [[nodiscard]] std::size_t stored_coefficients() const { return coefficients_.size(); }
  /// whether apply() uses the AVX2/FMA kernel (rounding differs from the SSE2 one at 1e-16)
  [[nodiscard]] bool uses_fused_multiply_add() const { return fused_; }

  /// out = K q + C v blockwise (out overwritten); q, v, out: vector_size()
  void apply(const double* q, const double* v, double* out) const;

 private:
  struct Block {
    int size = 0, columns = 0;
    std::size_t coefficients = 0;  // offset of column 0 of K in coefficients_
    std::size_t vectors = 0;       // offset of the block's first column in q̃, ṽ, Q̃
  };
  std::vector<Block> blocks_;
  std::vector<double> coefficients_;  // per block, per row tile, per column j: K(tile, j) then C(tile, j)
  std::size_t vector_size_ = 0;
  bool fused_ = false;  // AVX2 + FMA kernel (CPU checked at run time)
};

}  // namespace wtsim::support
