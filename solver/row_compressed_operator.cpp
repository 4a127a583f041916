#include "solver/row_compressed_operator.hpp"

#include <algorithm>
#include <cmath>

#include "model/core/simd_clones.hpp"

namespace wtsim::solver {

RowCompressedOperator RowCompressedOperator::from_csc(const system::CscMatrix& J) {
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
  // unit runs: maximal sequences of rows of one kind with the entry 1.0 at consecutive columns
  struct UnitRow {
    bool unit = false;
    int column = 0;
    ZeroDiagonal diagonal = ZeroDiagonal::none;
  };
  auto unit_row = [&](std::int64_t r) {
    const auto b = static_cast<std::size_t>(R.row_ptr[static_cast<std::size_t>(r)]);
    const auto count = static_cast<std::size_t>(R.row_ptr[static_cast<std::size_t>(r) + 1]) - b;
    const int* c = R.col_index.data() + b;
    const double* v = R.values.data() + b;
    if (count == 1 && v[0] == 1.0) return UnitRow{true, c[0], ZeroDiagonal::none};
    if (count == 2 && c[0] == r && v[0] == 0.0 && !std::signbit(v[0]) && v[1] == 1.0) return UnitRow{true, c[1], ZeroDiagonal::before};
    if (count == 2 && c[1] == r && v[1] == 0.0 && !std::signbit(v[1]) && v[0] == 1.0) return UnitRow{true, c[0], ZeroDiagonal::after};
    return UnitRow{};
  };
  for (std::int64_t r = 0; r < J.rows;) {
    const UnitRow first = unit_row(r);
    if (!first.unit) {
      ++r;
      continue;
    }
    std::int64_t e = r + 1;
    for (;; ++e) {
      if (e >= J.rows) break;
      const UnitRow u = unit_row(e);
      if (!u.unit || u.diagonal != first.diagonal || u.column != first.column + (e - r)) break;
    }
    if (e - r >= min_unit_run) R.unit_runs.push_back({r, e, first.column, first.diagonal});
    r = e;
  }
  return R;
}

namespace {
void general_rows(std::int64_t r0, std::int64_t r1, const std::int64_t* ptr, const int* col, const double* val, const double* y,
                  double* d, bool zero_first) {
  for (std::int64_t r = r0; r < r1; ++r) {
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
}  // namespace

void RowCompressedOperator::apply_rows(std::int64_t r0, std::int64_t r1, const double* y, double* d, bool zero_first) const {
  const std::int64_t* ptr = row_ptr.data();
  const int* col = col_index.data();
  const double* val = values.data();
  // the first unit run that ends after r0
  auto run = std::upper_bound(unit_runs.begin(), unit_runs.end(), r0, [](std::int64_t r, const UnitRun& u) { return r < u.row_end; });
  std::int64_t r = r0;
  while (r < r1) {
    const std::int64_t general_end = run == unit_runs.end() ? r1 : std::clamp(run->row_begin, r, r1);
    general_rows(r, general_end, ptr, col, val, y, d, zero_first);
    r = general_end;
    if (r >= r1) break;
    const std::int64_t unit_end = std::min(run->row_end, r1);
    unit_rows(run->diagonal, r, unit_end, y + run->col_begin + (r - run->row_begin), y, d, zero_first);
    r = unit_end;
    ++run;
  }
}

}  // namespace wtsim::solver
