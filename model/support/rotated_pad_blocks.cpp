#include "model/support/rotated_pad_blocks.hpp"

#include <algorithm>
#include <stdexcept>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define WTSIM_PAD_BLOCKS_FMA 1
#include <immintrin.h>
#endif

namespace wtsim::support {

namespace {

// The product walks a block in row tiles of 16, 8, 4, 2, 1 rows (largest first) and keeps a
// tile's outputs (rows × columns) in registers over all the block's columns j: one sequential
// pass over the coefficients per call, each output stored once. Coefficients are stored in
// that order.
constexpr int tile_sizes[] = {16, 8, 4, 2, 1};

int tile_rows(int remaining) {
  for (int t : tile_sizes)
    if (remaining >= t) return t;
  return 0;
}

// Generic kernel (SSE2): `Rows` ≤ 8 rows of a tile of `step / 2` rows, whose coefficients per
// column j are K(tile, j) then C(tile, j). Eigen fixed-size arrays give explicit SIMD packets
// along the rows (left to itself the compiler vectorises across j instead, with shuffles);
// 8 rows × 2 columns are 8 accumulators, which with the operands fit the 16 SSE registers.
template <int Rows, int Columns>
void sub_tile_product(const double* coef, int step, int n, const double* q, const double* v, int stride, double* out) {
  using Tile = Eigen::Array<double, Rows, 1>;
  const int damping_offset = step / 2;
  Tile acc[Columns];
  for (int k = 0; k < Columns; ++k) acc[k].setZero();
  for (int j = 0; j < n; ++j, coef += step) {
    const Eigen::Map<const Tile> stiffness(coef), damping(coef + damping_offset);
    for (int k = 0; k < Columns; ++k) acc[k] += stiffness * q[k * stride + j] + damping * v[k * stride + j];
  }
  for (int k = 0; k < Columns; ++k) Eigen::Map<Tile>(out + k * stride) = acc[k];
}

template <int Columns>
void block_product(const double* coef, int n, const double* q, const double* v, double* out) {
  for (int i0 = 0; i0 < n;) {
    const int rows = tile_rows(n - i0), step = 2 * rows;
    switch (rows) {
      case 16:  // two passes of 8 rows (16 × 2 accumulators would not fit the registers)
        sub_tile_product<8, Columns>(coef, step, n, q, v, n, out + i0);
        sub_tile_product<8, Columns>(coef + 8, step, n, q, v, n, out + i0 + 8);
        break;
      case 8: sub_tile_product<8, Columns>(coef, step, n, q, v, n, out + i0); break;
      case 4: sub_tile_product<4, Columns>(coef, step, n, q, v, n, out + i0); break;
      case 2: sub_tile_product<2, Columns>(coef, step, n, q, v, n, out + i0); break;
      default: sub_tile_product<1, Columns>(coef, step, n, q, v, n, out + i0); break;
    }
    coef += static_cast<std::ptrdiff_t>(step) * n;
    i0 += rows;
  }
}

#ifdef WTSIM_PAD_BLOCKS_FMA
// The same product with 4-wide fused multiply-adds (AVX2 + FMA, selected at run time, so the
// build stays generic x86-64); whole tiles of 4·Vectors rows (16 rows were fastest measured).
template <int Vectors, int Columns>
__attribute__((target("avx2,fma"))) void tile_product_fma(const double* coef, int n, const double* q, const double* v, int stride,
                                                          double* out) {
  constexpr int Rows = 4 * Vectors;
  __m256d acc[Columns][Vectors];
  for (int k = 0; k < Columns; ++k)
    for (int t = 0; t < Vectors; ++t) acc[k][t] = _mm256_setzero_pd();
  for (int j = 0; j < n; ++j, coef += 2 * Rows) {
    for (int k = 0; k < Columns; ++k) {
      const __m256d x = _mm256_broadcast_sd(q + k * stride + j), w = _mm256_broadcast_sd(v + k * stride + j);
      for (int t = 0; t < Vectors; ++t)
        acc[k][t] = _mm256_fmadd_pd(_mm256_loadu_pd(coef + Rows + 4 * t), w, _mm256_fmadd_pd(_mm256_loadu_pd(coef + 4 * t), x, acc[k][t]));
    }
  }
  for (int k = 0; k < Columns; ++k)
    for (int t = 0; t < Vectors; ++t) _mm256_storeu_pd(out + k * stride + 4 * t, acc[k][t]);
}

// 2- and 1-row tails in 128-bit registers (staying in VEX code: no SSE/AVX transitions)
template <int Rows, int Columns>
__attribute__((target("avx2,fma"))) void tail_product_fma(const double* coef, int n, const double* q, const double* v, int stride,
                                                          double* out) {
  static_assert(Rows == 1 || Rows == 2);
  auto load = [](const double* p) { return Rows == 2 ? _mm_loadu_pd(p) : _mm_load_sd(p); };
  __m128d acc[Columns];
  for (int k = 0; k < Columns; ++k) acc[k] = _mm_setzero_pd();
  for (int j = 0; j < n; ++j, coef += 2 * Rows)
    for (int k = 0; k < Columns; ++k)
      acc[k] = _mm_fmadd_pd(load(coef + Rows), _mm_set1_pd(v[k * stride + j]), _mm_fmadd_pd(load(coef), _mm_set1_pd(q[k * stride + j]), acc[k]));
  for (int k = 0; k < Columns; ++k) {
    if constexpr (Rows == 2)
      _mm_storeu_pd(out + k * stride, acc[k]);
    else
      _mm_store_sd(out + k * stride, acc[k]);
  }
}

template <int Columns>
__attribute__((target("avx2,fma"))) void block_product_fma(const double* coef, int n, const double* q, const double* v, double* out) {
  for (int i0 = 0; i0 < n;) {
    const int rows = tile_rows(n - i0);
    switch (rows) {
      case 16: tile_product_fma<4, Columns>(coef, n, q, v, n, out + i0); break;
      case 8: tile_product_fma<2, Columns>(coef, n, q, v, n, out + i0); break;
      case 4: tile_product_fma<1, Columns>(coef, n, q, v, n, out + i0); break;
      case 2: tail_product_fma<2, Columns>(coef, n, q, v, n, out + i0); break;
      default: tail_product_fma<1, Columns>(coef, n, q, v, n, out + i0); break;
    }
    coef += static_cast<std::ptrdiff_t>(2 * rows) * n;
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
  coefficients_.reserve(coefficients_.size() + static_cast<std::size_t>(2 * n * n));
  // tile by tile (as the products walk them): for each column j, K(tile, j) then C(tile, j)
  for (Eigen::Index i0 = 0; i0 < n;) {
    const Eigen::Index rows = tile_rows(static_cast<int>(n - i0));
    for (Eigen::Index j = 0; j < n; ++j) {
      for (Eigen::Index t = 0; t < rows; ++t) coefficients_.push_back(stiffness(i0 + t, j));
      for (Eigen::Index t = 0; t < rows; ++t) coefficients_.push_back(damping(i0 + t, j));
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
