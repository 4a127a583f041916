#include "model/system/row_compressed_operator.hpp"

#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "model/core/simd_clones.hpp"

namespace wtsim::system {
namespace {

// A row joins a panel only with at least this many entries: the sparse rows of the modal
// operators (Λ, modal damping, the 2×2 convective and gyroscopic couplings, sleepers: ≤ 8
// entries) stay in compressed rows, bitwise as before and without padding.
constexpr std::int64_t panel_row_min_entries = 12;
// ... and the panel only if at least half of its dense storage holds entries of J (a continuous
// support's assembled q̈ rows, e.g. in tests or the full J, fill ≈ 3/4: dense in the
// displacements, family-block dense in the velocities).
constexpr double panel_min_fill = 0.5;
constexpr std::size_t panel_min_rows = 4;

int find_root(std::vector<int>& parent, int i) {
  while (parent[std::size_t(i)] != i) {
    parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];
    i = parent[std::size_t(i)];
  }
  return i;
}

// sums[0, Tile·4) = (0 or sums) + Σ_j panel(:, j) y[cols[j]], j ascending, one register per 4 rows
// (zero_first: sums is not read)
template <int Tiles>
__attribute__((target("avx2"))) void tile_product_avx2(const double* column, std::int64_t ld, const int* cols, int ncols,
                                                       const double* y, double* sums, bool zero_first) {
  __m256d acc[Tiles];
  for (int t = 0; t < Tiles; ++t) acc[t] = zero_first ? _mm256_setzero_pd() : _mm256_loadu_pd(sums + 4 * t);
  for (int j = 0; j < ncols; ++j, column += ld) {
    const __m256d x = _mm256_set1_pd(y[cols[j]]);
    // a separate multiply and add (no FMA): the rounding of the compressed-row product
    for (int t = 0; t < Tiles; ++t) acc[t] = _mm256_add_pd(acc[t], _mm256_mul_pd(_mm256_loadu_pd(column + 4 * t), x));
  }
  for (int t = 0; t < Tiles; ++t) _mm256_storeu_pd(sums + 4 * t, acc[t]);
}

template <int Tiles>
void tile_product_generic(const double* column, std::int64_t ld, const int* cols, int ncols, const double* y, double* sums,
                          bool zero_first) {
  double acc[4 * Tiles];
  for (int i = 0; i < 4 * Tiles; ++i) acc[i] = zero_first ? 0.0 : sums[i];
  for (int j = 0; j < ncols; ++j, column += ld) {
    const double x = y[cols[j]];
    for (int i = 0; i < 4 * Tiles; ++i) acc[i] += column[i] * x;
  }
  for (int i = 0; i < 4 * Tiles; ++i) sums[i] = acc[i];
}

bool cpu_has_avx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}

// d[rows] = d[rows] + panel · y[cols], in tiles of up to 16 rows (4 AVX registers) summed on the
// stack (the two halves of J·y apply their panels concurrently)
void panel_product(const RowCompressedOperator& R, const DensePanel& p, const double* y, double* d, bool zero_first) {
  const bool avx2 = cpu_has_avx2();
  const std::int64_t* rows = R.panel_rows.data() + p.row_offset;
  const int* cols = R.panel_cols.data() + p.col_offset;
  const int nc = p.col_count;
  for (int i0 = 0; i0 < p.padded_rows;) {
    const int tiles = std::min(4, (p.padded_rows - i0) / 4);
    const int n = std::min(4 * tiles, p.row_count - i0);
    // not zero-initialised (a rep stos per tile was a quarter of apply_rows on a continuous support)
    double s[16];
    if (!zero_first) {
      for (int i = 0; i < n; ++i) s[i] = d[rows[i0 + i]];
      for (int i = n; i < 4 * tiles; ++i) s[i] = 0.0;  // the padding rows (results dropped)
    }
    const double* column = R.panel_values.data() + p.value_offset + i0;
    switch (tiles) {
      case 4: avx2 ? tile_product_avx2<4>(column, p.padded_rows, cols, nc, y, s, zero_first) : tile_product_generic<4>(column, p.padded_rows, cols, nc, y, s, zero_first); break;
      case 3: avx2 ? tile_product_avx2<3>(column, p.padded_rows, cols, nc, y, s, zero_first) : tile_product_generic<3>(column, p.padded_rows, cols, nc, y, s, zero_first); break;
      case 2: avx2 ? tile_product_avx2<2>(column, p.padded_rows, cols, nc, y, s, zero_first) : tile_product_generic<2>(column, p.padded_rows, cols, nc, y, s, zero_first); break;
      default: avx2 ? tile_product_avx2<1>(column, p.padded_rows, cols, nc, y, s, zero_first) : tile_product_generic<1>(column, p.padded_rows, cols, nc, y, s, zero_first); break;
    }
    for (int i = 0; i < n; ++i) d[rows[i0 + i]] = s[i];
    i0 += 4 * tiles;
  }
}

// The panels of the connected pieces of J (rows and columns linked by an entry; J square),
// appended to R's panel arrays in the order of their first rows.
void find_panels(const CscMatrix& J, RowCompressedOperator& R) {
  if (J.rows != J.cols) return;
  const int n = J.rows;
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  for (int c = 0; c < n; ++c)
    for (int k = J.col_ptr[std::size_t(c)]; k < J.col_ptr[std::size_t(c) + 1]; ++k) {
      const int a = find_root(parent, c), b = find_root(parent, J.row_index[std::size_t(k)]);
      if (a != b) parent[std::size_t(std::max(a, b))] = std::min(a, b);
    }
  // dense rows per piece, in ascending row order; pieces in the order of their first dense row
  std::vector<std::vector<std::int64_t>> dense_rows(static_cast<std::size_t>(n));
  std::vector<int> piece_order;
  for (int r = 0; r < n; ++r)
    if (R.row_ptr[std::size_t(r) + 1] - R.row_ptr[std::size_t(r)] >= panel_row_min_entries) {
      auto& rows = dense_rows[std::size_t(find_root(parent, r))];
      if (rows.empty()) piece_order.push_back(find_root(parent, r));
      rows.push_back(r);
    }
  std::vector<int> position(static_cast<std::size_t>(n), -1);
  for (int piece : piece_order) {
    const auto& rows = dense_rows[std::size_t(piece)];
    if (rows.size() < panel_min_rows) continue;
    std::vector<int> cols;
    std::int64_t entries = 0;
    for (std::int64_t r : rows) {
      entries += R.row_ptr[std::size_t(r) + 1] - R.row_ptr[std::size_t(r)];
      for (std::int64_t k = R.row_ptr[std::size_t(r)]; k < R.row_ptr[std::size_t(r) + 1]; ++k) cols.push_back(R.col_index[std::size_t(k)]);
    }
    std::sort(cols.begin(), cols.end());
    cols.erase(std::unique(cols.begin(), cols.end()), cols.end());
    if (double(entries) < panel_min_fill * double(rows.size()) * double(cols.size())) continue;
    DensePanel p;
    p.first_row = rows[0];
    p.row_offset = R.panel_rows.size();
    p.col_offset = R.panel_cols.size();
    p.value_offset = R.panel_values.size();
    p.row_count = int(rows.size());
    p.col_count = int(cols.size());
    p.padded_rows = (p.row_count + 3) / 4 * 4;
    R.panel_rows.insert(R.panel_rows.end(), rows.begin(), rows.end());
    R.panel_cols.insert(R.panel_cols.end(), cols.begin(), cols.end());
    R.panel_values.resize(p.value_offset + std::size_t(p.padded_rows) * cols.size(), 0.0);
    double* values = R.panel_values.data() + p.value_offset;
    for (std::size_t j = 0; j < cols.size(); ++j) position[std::size_t(cols[j])] = int(j);
    for (std::size_t i = 0; i < rows.size(); ++i)
      for (std::int64_t k = R.row_ptr[std::size_t(rows[i])]; k < R.row_ptr[std::size_t(rows[i]) + 1]; ++k)
        values[std::size_t(position[std::size_t(R.col_index[std::size_t(k)])]) * std::size_t(p.padded_rows) + i] = R.values[std::size_t(k)];
    for (int c : cols) position[std::size_t(c)] = -1;
    R.panels.push_back(p);
  }
}


// the maximal runs of rows of one kind with the entry 1.0 at consecutive columns (after the panel
// rows were emptied: those hold no entries and are never unit rows)
void find_unit_runs(std::int64_t rows, RowCompressedOperator& R) {
  using Z = RowCompressedOperator::ZeroDiagonal;
  struct UnitRow {
    bool unit = false;
    int column = 0;
    Z diagonal = Z::none;
  };
  auto unit_row = [&](std::int64_t r) {
    const auto b = static_cast<std::size_t>(R.row_ptr[static_cast<std::size_t>(r)]);
    const auto count = static_cast<std::size_t>(R.row_ptr[static_cast<std::size_t>(r) + 1]) - b;
    const int* c = R.col_index.data() + b;
    const double* v = R.values.data() + b;
    if (count == 1 && v[0] == 1.0) return UnitRow{true, c[0], Z::none};
    if (count == 2 && c[0] == r && v[0] == 0.0 && !std::signbit(v[0]) && v[1] == 1.0) return UnitRow{true, c[1], Z::before};
    if (count == 2 && c[1] == r && v[1] == 0.0 && !std::signbit(v[1]) && v[0] == 1.0) return UnitRow{true, c[0], Z::after};
    return UnitRow{};
  };
  for (std::int64_t r = 0; r < rows;) {
    const UnitRow first = unit_row(r);
    if (!first.unit) {
      ++r;
      continue;
    }
    std::int64_t e = r + 1;
    for (; e < rows; ++e) {
      const UnitRow u = unit_row(e);
      if (!u.unit || u.diagonal != first.diagonal || u.column != first.column + (e - r)) break;
    }
    if (e - r >= RowCompressedOperator::min_unit_run) R.unit_runs.push_back({r, e, first.column, first.diagonal});
    r = e;
  }
}

// the maximal runs of row pairs with the pattern of PairRun (after the panels and unit runs: a
// row with three entries is neither), their values moved out of the compressed rows
void find_pair_runs(std::int64_t rows, RowCompressedOperator& R) {
  using Run = RowCompressedOperator::PairRun;
  auto entries = [&](std::int64_t r) { return R.row_ptr[std::size_t(r) + 1] - R.row_ptr[std::size_t(r)]; };
  auto col = [&](std::int64_t r, int j) { return R.col_index[std::size_t(R.row_ptr[std::size_t(r)] + j)]; };
  // row r as local row k of a run with columns (q_col, v_col)
  auto fits = [&](std::int64_t r, std::int64_t k, int q_col, int v_col) {
    const std::int64_t e = k & ~std::int64_t(1);
    return entries(r) == 3 && col(r, 0) == q_col + k && col(r, 1) == v_col + e && col(r, 2) == v_col + e + 1 &&
           q_col + k < v_col + e;
  };
  std::vector<Run> runs;
  for (std::int64_t r = 0; r + 1 < rows;) {
    if (entries(r) != 3 || col(r, 2) != col(r, 1) + 1) {
      ++r;
      continue;
    }
    const int q_col = col(r, 0), v_col = col(r, 1);
    std::int64_t e = r;
    while (e + 1 < rows && fits(e, e - r, q_col, v_col) && fits(e + 1, e + 1 - r, q_col, v_col)) e += 2;
    if (e - r >= RowCompressedOperator::min_pair_run) {
      runs.push_back({r, e, q_col, v_col, 0});
      r = e;
    } else {
      ++r;
    }
  }
  if (runs.empty()) return;
  std::vector<char> in_run(std::size_t(rows), 0);
  for (Run& run : runs) {
    const std::size_t n = std::size_t(run.row_end - run.row_begin);
    run.value_offset = R.pair_values.size();
    R.pair_values.resize(run.value_offset + 3 * n);
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t b = std::size_t(R.row_ptr[std::size_t(run.row_begin) + k]);
      for (std::size_t j = 0; j < 3; ++j) R.pair_values[run.value_offset + j * n + k] = R.values[b + j];
      in_run[std::size_t(run.row_begin) + k] = 1;
    }
  }
  // drop the run rows from the compressed rows
  std::int64_t out = 0;
  for (std::int64_t r = 0; r < rows; ++r) {
    const std::int64_t k0 = R.row_ptr[std::size_t(r)], k1 = R.row_ptr[std::size_t(r) + 1];
    R.row_ptr[std::size_t(r)] = out;
    if (in_run[std::size_t(r)]) continue;
    for (std::int64_t k = k0; k < k1; ++k, ++out) {
      R.col_index[std::size_t(out)] = R.col_index[std::size_t(k)];
      R.values[std::size_t(out)] = R.values[std::size_t(k)];
    }
  }
  R.row_ptr[std::size_t(rows)] = out;
  R.col_index.resize(std::size_t(out));
  R.values.resize(std::size_t(out));
  R.pair_runs = std::move(runs);
}

// the listed rows rows[0, count) (ascending, no panel or run rows)
void general_row_sums(const std::int64_t* rows, std::size_t count, const std::int64_t* ptr, const int* col, const double* val,
                      const double* y, double* d, bool zero_first) {
  for (std::size_t i = 0; i < count; ++i) {
    const std::int64_t r = rows[i];
    double acc = zero_first ? 0.0 : d[r];
    for (std::int64_t k = ptr[r]; k < ptr[r + 1]; ++k) acc += val[k] * y[col[k]];
    d[r] = acc;
  }
}

// d[r] = (0 or d[r]) [+ 0·y[r]] + y[c0 + r − r0] [+ 0·y[r]]: the general loop's operations for
// these rows (0 + y keeps its rounding of −0; 0·y its NaN for a non-finite y)
template <RowCompressedOperator::ZeroDiagonal Diagonal>
void unit_rows_of(std::int64_t r0, std::int64_t r1, const double* y_unit, const double* y, double* d, bool zero_first) {
  using Z = RowCompressedOperator::ZeroDiagonal;
  for (std::int64_t r = r0; r < r1; ++r) {
    double acc = zero_first ? 0.0 : d[r];
    if constexpr (Diagonal == Z::before) acc += 0.0 * y[r];
    acc += y_unit[r - r0];
    if constexpr (Diagonal == Z::after) acc += 0.0 * y[r];
    d[r] = acc;
  }
}

WTSIM_AVX2_CLONES
void unit_rows(RowCompressedOperator::ZeroDiagonal diagonal, std::int64_t r0, std::int64_t r1, const double* y_unit, const double* y,
               double* d, bool zero_first) {
  using Z = RowCompressedOperator::ZeroDiagonal;
  switch (diagonal) {
    case Z::none: unit_rows_of<Z::none>(r0, r1, y_unit, y, d, zero_first); break;
    case Z::before: unit_rows_of<Z::before>(r0, r1, y_unit, y, d, zero_first); break;
    case Z::after: unit_rows_of<Z::after>(r0, r1, y_unit, y, d, zero_first); break;
  }
}

// local rows [k0, k1) of a pair run: d[k] = (((0 or d[k]) + a_k yq[k]) + b_k yv[2⌊k/2⌋]) + c_k yv[2⌊k/2⌋ + 1],
// the general loop's operations in its order; four rows (two pairs) per vector step
WTSIM_AVX2_CLONES
void pair_rows(const double* a, const double* b, const double* c, std::int64_t k0, std::int64_t k1, const double* yq,
               const double* yv, double* d, bool zero_first) {
  using core::at4;
  using core::Vec4;
  using Lanes = long __attribute__((vector_size(32)));
  auto one_row = [&](std::int64_t k) {
    const std::int64_t e = k & ~std::int64_t(1);
    double acc = zero_first ? 0.0 : d[k];
    acc += a[k] * yq[k];
    acc += b[k] * yv[e];
    acc += c[k] * yv[e + 1];
    d[k] = acc;
  };
  std::int64_t k = k0;
  for (; k < k1 && (k & 3) != 0; ++k) one_row(k);
  for (; k + 4 <= k1; k += 4) {
    Vec4 acc = zero_first ? Vec4{0.0, 0.0, 0.0, 0.0} : at4(d + k);
    const Vec4 v = at4(yv + k);  // q̇ of the pairs k/2 and k/2 + 1
    acc += at4(a + k) * at4(yq + k);
    acc += at4(b + k) * __builtin_shuffle(v, Lanes{0, 0, 2, 2});
    acc += at4(c + k) * __builtin_shuffle(v, Lanes{1, 1, 3, 3});
    at4(d + k) = acc;
  }
  for (; k < k1; ++k) one_row(k);
}

// the rows left to the general loop: neither panel rows (the panels start their sums from 0
// or d[r] themselves) nor run rows, so that the loop never visits the (emptied) panel rows (a
// continuous support's assembled q̈ rows are ≈ half of its J)
void list_general_rows(std::int64_t rows, RowCompressedOperator& R) {
  std::vector<char> special(std::size_t(rows), 0);
  for (std::int64_t r : R.panel_rows) special[std::size_t(r)] = 1;
  for (const auto& u : R.unit_runs) std::fill(special.begin() + u.row_begin, special.begin() + u.row_end, 1);
  for (const auto& p : R.pair_runs) std::fill(special.begin() + p.row_begin, special.begin() + p.row_end, 1);
  R.general_rows.clear();
  for (std::int64_t r = 0; r < rows; ++r)
    if (!special[std::size_t(r)]) R.general_rows.push_back(r);
}

}  // namespace

RowCompressedOperator RowCompressedOperator::from_csc(const CscMatrix& J) {
  RowCompressedOperator R;
  R.row_ptr.assign(static_cast<std::size_t>(J.rows) + 1, 0);
  for (int r : J.row_index) ++R.row_ptr[static_cast<std::size_t>(r) + 1];
  for (int r = 0; r < J.rows; ++r) R.row_ptr[static_cast<std::size_t>(r) + 1] += R.row_ptr[static_cast<std::size_t>(r)];
  R.col_index.resize(J.nnz());
  R.values.resize(J.nnz());
  std::vector<std::int64_t> next(R.row_ptr.begin(), R.row_ptr.end() - 1);
  // columns in ascending order, so each row receives its columns ascending
  for (int c = 0; c < J.cols; ++c)
    for (int k = J.col_ptr[static_cast<std::size_t>(c)]; k < J.col_ptr[static_cast<std::size_t>(c) + 1]; ++k) {
      const auto slot = static_cast<std::size_t>(next[static_cast<std::size_t>(J.row_index[static_cast<std::size_t>(k)])]++);
      R.col_index[slot] = c;
      R.values[slot] = J.values[static_cast<std::size_t>(k)];
    }
  find_panels(J, R);
  if (R.panels.empty()) {
    find_unit_runs(J.rows, R);
    find_pair_runs(J.rows, R);
    list_general_rows(J.rows, R);
    return R;
  }
  // drop the panel rows from the compressed rows
  std::vector<char> in_panel(static_cast<std::size_t>(J.rows), 0);
  for (std::int64_t r : R.panel_rows) in_panel[static_cast<std::size_t>(r)] = 1;
  std::int64_t out = 0;
  for (int r = 0; r < J.rows; ++r) {
    const std::int64_t k0 = R.row_ptr[static_cast<std::size_t>(r)], k1 = R.row_ptr[static_cast<std::size_t>(r) + 1];
    R.row_ptr[static_cast<std::size_t>(r)] = out;
    if (in_panel[static_cast<std::size_t>(r)]) continue;
    for (std::int64_t k = k0; k < k1; ++k, ++out) {
      R.col_index[static_cast<std::size_t>(out)] = R.col_index[static_cast<std::size_t>(k)];
      R.values[static_cast<std::size_t>(out)] = R.values[static_cast<std::size_t>(k)];
    }
  }
  R.row_ptr[static_cast<std::size_t>(J.rows)] = out;
  R.col_index.resize(static_cast<std::size_t>(out));
  R.values.resize(static_cast<std::size_t>(out));
  find_unit_runs(J.rows, R);
  find_pair_runs(J.rows, R);
  list_general_rows(J.rows, R);
  return R;
}

void RowCompressedOperator::apply_rows(std::int64_t r0, std::int64_t r1, const double* y, double* d, bool zero_first) const {
  const std::int64_t* ptr = row_ptr.data();
  const int* col = col_index.data();
  const double* val = values.data();
  // compressed rows, with the unit and pair runs in their vectorised loops: the first run of each
  // kind that ends after r0
  auto unit = std::upper_bound(unit_runs.begin(), unit_runs.end(), r0, [](std::int64_t r, const UnitRun& u) { return r < u.row_end; });
  auto pair = std::upper_bound(pair_runs.begin(), pair_runs.end(), r0, [](std::int64_t r, const PairRun& p) { return r < p.row_end; });
  // the listed general rows in [r0, r1): they lie between the runs, in ascending order
  const std::int64_t* general = std::lower_bound(general_rows.data(), general_rows.data() + general_rows.size(), r0);
  const std::int64_t* general_last = std::lower_bound(general, general_rows.data() + general_rows.size(), r1);
  for (std::int64_t r = r0; r < r1;) {
    const std::int64_t unit_begin = unit == unit_runs.end() ? r1 : std::clamp(unit->row_begin, r, r1);
    const std::int64_t pair_begin = pair == pair_runs.end() ? r1 : std::clamp(pair->row_begin, r, r1);
    const std::int64_t general_end = std::min(unit_begin, pair_begin);
    const std::int64_t* segment_end = general;
    while (segment_end != general_last && *segment_end < general_end) ++segment_end;
    general_row_sums(general, std::size_t(segment_end - general), ptr, col, val, y, d, zero_first);
    general = segment_end;
    r = general_end;
    if (r >= r1) break;
    if (unit_begin == r) {
      const std::int64_t end = std::min(unit->row_end, r1);
      unit_rows(unit->diagonal, r, end, y + unit->col_begin + (r - unit->row_begin), y, d, zero_first);
      r = end;
      ++unit;
    } else {
      const std::int64_t n = pair->row_end - pair->row_begin, end = std::min(pair->row_end, r1);
      const double* a = pair_values.data() + pair->value_offset;
      pair_rows(a, a + n, a + 2 * n, r - pair->row_begin, end - pair->row_begin, y + pair->q_col, y + pair->v_col,
                d + pair->row_begin, zero_first);
      r = end;
      ++pair;
    }
  }
  // panels whose first row is in [r0, r1)
  auto p = std::lower_bound(panels.begin(), panels.end(), r0, [](const DensePanel& a, std::int64_t r) { return a.first_row < r; });
  for (; p != panels.end() && p->first_row < r1; ++p) panel_product(*this, *p, y, d, zero_first);
}

std::int64_t RowCompressedOperator::panel_entries() const { return std::int64_t(panel_values.size()); }

}  // namespace wtsim::system
