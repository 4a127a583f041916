#include "model/support/rotated_pad_blocks.hpp"

#include <algorithm>
#include <stdexcept>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define WTSIM_PAD_BLOCKS_FMA 1
#include <immintrin.h>
#endif

namespace wtsim::support {

namespace {

// The product walks a block in row tiles of up to 16 rows and keeps a tile's outputs
// (rows × columns) in registers over all of the block's columns j: one sequential pass over the
// coefficients per call, each output stored once. The last tile of a block is padded with zero
// rows to a multiple of 4 (one AVX2 vector): a 31-row block is two 16-row tiles instead of
// 16 + 8 + 4 + 2 + 1, whose short tiles each cost as much time per column as a full one (their
// few accumulators wait on the FMA latency). Coefficients are stored in that order: per tile,
// per column j, K(tile, j) then C(tile, j), `height` values each.
constexpr int max_tile_rows = 16;

int tile_height(int remaining) { return std::min(max_tile_rows, (remaining + 3) / 4 * 4); }

// Generic kernel (SSE2): `Rows` ≤ 8 rows of a tile of `step / 2` rows, whose coefficients per
// column j are K(tile, j) then C(tile, j). Eigen fixed-size arrays give explicit SIMD packets
// along the rows (left to itself the compiler vectorises across j instead, with shuffles);
// 8 rows × 2 columns are 8 accumulators, which with the operands fit the 16 SSE registers.
// Output column k at out + k·out_stride.
template <int Rows, int Columns>
void sub_tile_product(const double* coef, int step, int n, const double* q, const double* v, int stride, double* out,
                      int out_stride) {
  using Tile = Eigen::Array<double, Rows, 1>;
  const int damping_offset = step / 2;
  Tile acc[Columns];
  for (int k = 0; k < Columns; ++k) acc[k].setZero();
  for (int j = 0; j < n; ++j, coef += step) {
    const Eigen::Map<const Tile> stiffness(coef), damping(coef + damping_offset);
    for (int k = 0; k < Columns; ++k) acc[k] += stiffness * q[k * stride + j] + damping * v[k * stride + j];
  }
  for (int k = 0; k < Columns; ++k) Eigen::Map<Tile>(out + k * out_stride) = acc[k];
}

// Copies the `rows` valid outputs of a tile (column k at tile + k·max_tile_rows) to the block.
template <int Columns>
void store_tile(const double* tile, int rows, int stride, double* out) {
  for (int k = 0; k < Columns; ++k)
    for (int t = 0; t < rows; ++t) out[k * stride + t] = tile[k * max_tile_rows + t];
}

template <int Columns>
void block_product(const double* coef, int n, const double* q, const double* v, double* out) {
  double tile[Columns * max_tile_rows];
  for (int i0 = 0; i0 < n;) {
    const int rows = std::min(max_tile_rows, n - i0), height = tile_height(n - i0), step = 2 * height;
    const bool full = rows == height;  // a padded tile goes through the tile buffer
    double* target = full ? out + i0 : tile;
    const int target_stride = full ? n : max_tile_rows;
    for (int t0 = 0; t0 < height; t0 += 8) {  // passes of 8 rows (16 × 2 accumulators would not fit the registers)
      if (height - t0 >= 8)
        sub_tile_product<8, Columns>(coef + t0, step, n, q, v, n, target + t0, target_stride);
      else
        sub_tile_product<4, Columns>(coef + t0, step, n, q, v, n, target + t0, target_stride);
    }
    if (!full) store_tile<Columns>(tile, rows, n, out + i0);
    coef += static_cast<std::ptrdiff_t>(step) * n;
    i0 += rows;
  }
}

#ifdef WTSIM_PAD_BLOCKS_FMA
// The same product with 4-wide fused multiply-adds (AVX2 + FMA, selected at run time, so the
// build stays generic x86-64); tiles of 4·Vectors rows. The K and C terms of an accumulator form
// one chain of two FMAs per column j (latency 2 × 4 cycles); with Vectors × Columns ≥ 8
// accumulators that hides the latency at two FMAs per cycle. Smaller tiles (the padded last
// tile, the one-column blocks) keep the K and the C sums in separate accumulators (Split):
// twice the independent chains, summed once at the end.
template <int Vectors, int Columns, bool Split>
__attribute__((target("avx2,fma"))) void tile_product_fma(const double* coef, int n, const double* q, const double* v, int stride,
                                                          double* out, int out_stride) {
  constexpr int Rows = 4 * Vectors;
  __m256d acc[Columns][Vectors], acc_damping[Split ? Columns : 1][Vectors];
  for (int k = 0; k < Columns; ++k)
    for (int t = 0; t < Vectors; ++t) acc[k][t] = _mm256_setzero_pd();
  for (int k = 0; k < (Split ? Columns : 1); ++k)
    for (int t = 0; t < Vectors; ++t) acc_damping[k][t] = _mm256_setzero_pd();
  for (int j = 0; j < n; ++j, coef += 2 * Rows) {
    for (int k = 0; k < Columns; ++k) {
      const __m256d x = _mm256_broadcast_sd(q + k * stride + j), w = _mm256_broadcast_sd(v + k * stride + j);
      for (int t = 0; t < Vectors; ++t) {
        if constexpr (Split) {
          acc[k][t] = _mm256_fmadd_pd(_mm256_loadu_pd(coef + 4 * t), x, acc[k][t]);
          acc_damping[k][t] = _mm256_fmadd_pd(_mm256_loadu_pd(coef + Rows + 4 * t), w, acc_damping[k][t]);
        } else {
          acc[k][t] = _mm256_fmadd_pd(_mm256_loadu_pd(coef + Rows + 4 * t), w, _mm256_fmadd_pd(_mm256_loadu_pd(coef + 4 * t), x, acc[k][t]));
        }
      }
    }
  }
  for (int k = 0; k < Columns; ++k)
    for (int t = 0; t < Vectors; ++t) {
      const __m256d sum = Split ? _mm256_add_pd(acc[k][t], acc_damping[Split ? k : 0][t]) : acc[k][t];
      _mm256_storeu_pd(out + k * out_stride + 4 * t, sum);
    }
}

template <int Columns>
__attribute__((target("avx2,fma"))) void block_product_fma(const double* coef, int n, const double* q, const double* v, double* out) {
  double tile[Columns * max_tile_rows];
  for (int i0 = 0; i0 < n;) {
    const int rows = std::min(max_tile_rows, n - i0), height = tile_height(n - i0);
    const bool full = rows == height;  // a padded tile goes through the tile buffer
    double* target = full ? out + i0 : tile;
    const int target_stride = full ? n : max_tile_rows;
    constexpr bool wide = Columns >= 2;  // 3–4 vectors × 2 columns: 6–8 accumulators, no split needed
    switch (height) {
      case 16: tile_product_fma<4, Columns, !wide>(coef, n, q, v, n, target, target_stride); break;
      case 12: tile_product_fma<3, Columns, !wide>(coef, n, q, v, n, target, target_stride); break;
      case 8: tile_product_fma<2, Columns, true>(coef, n, q, v, n, target, target_stride); break;
      default: tile_product_fma<1, Columns, true>(coef, n, q, v, n, target, target_stride); break;
    }
    if (!full) store_tile<Columns>(tile, rows, n, out + i0);
    coef += static_cast<std::ptrdiff_t>(2 * height) * n;
    i0 += rows;
  }
}
#endif

bool cpu_has_fma() {
#ifdef WTSIM_PAD_BLOCKS_FMA
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

}  // namespace

RotatedPadBlocks::RotatedPadBlocks(bool use_fma) : fused_(use_fma && cpu_has_fma()) {}

std::size_t RotatedPadBlocks::add(const Eigen::MatrixXd& stiffness, const Eigen::MatrixXd& damping, int columns) {
  const Eigen::Index n = stiffness.rows();
  if (stiffness.cols() != n || damping.rows() != n || damping.cols() != n || columns < 1 || columns > 2)
    throw std::invalid_argument("rotated pad blocks: square stiffness and damping of equal size and 1 or 2 columns expected");
  Block b;
  b.size = static_cast<int>(n);
  b.columns = columns;
  b.coefficients = coefficients_.size();
  b.vectors = vector_size_;
  coefficients_.reserve(coefficients_.size() + static_cast<std::size_t>(2 * n * ((n + 3) / 4 * 4)));
  // tile by tile (as the products walk them): for each column j, K(tile, j) then C(tile, j),
  // the last tile's rows padded with zeros to its height
  for (Eigen::Index i0 = 0; i0 < n;) {
    const Eigen::Index rows = std::min<Eigen::Index>(max_tile_rows, n - i0), height = tile_height(static_cast<int>(n - i0));
    for (Eigen::Index j = 0; j < n; ++j) {
      for (Eigen::Index t = 0; t < height; ++t) coefficients_.push_back(t < rows ? stiffness(i0 + t, j) : 0.0);
      for (Eigen::Index t = 0; t < height; ++t) coefficients_.push_back(t < rows ? damping(i0 + t, j) : 0.0);
    }
    i0 += rows;
  }
  vector_size_ += static_cast<std::size_t>(n * columns);
  blocks_.push_back(b);
  return b.vectors;
}

void RotatedPadBlocks::apply(const double* q, const double* v, double* out) const {
  for (const Block& b : blocks_) {
    const double* coef = coefficients_.data() + b.coefficients;
    const double *qb = q + b.vectors, *vb = v + b.vectors;
    double* ob = out + b.vectors;
#ifdef WTSIM_PAD_BLOCKS_FMA
    if (fused_) {
      if (b.columns == 1)
        block_product_fma<1>(coef, b.size, qb, vb, ob);
      else
        block_product_fma<2>(coef, b.size, qb, vb, ob);
      continue;
    }
#endif
    if (b.columns == 1)
      block_product<1>(coef, b.size, qb, vb, ob);
    else
      block_product<2>(coef, b.size, qb, vb, ob);
  }
}

}  // namespace wtsim::support
