#include "solver/row_compressed_operator.hpp"

#include <algorithm>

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
  // unit runs: maximal sequences of rows with the single entry 1.0 at consecutive columns
  auto unit_row = [&](std::int64_t r) {
    return R.row_ptr[static_cast<std::size_t>(r) + 1] - R.row_ptr[static_cast<std::size_t>(r)] == 1 &&
           R.values[static_cast<std::size_t>(R.row_ptr[static_cast<std::size_t>(r)])] == 1.0;
  };
  auto column = [&](std::int64_t r) { return R.col_index[static_cast<std::size_t>(R.row_ptr[static_cast<std::size_t>(r)])]; };
  for (std::int64_t r = 0; r < J.rows;) {
    if (!unit_row(r)) {
      ++r;
      continue;
    }
    std::int64_t e = r + 1;
    while (e < J.rows && unit_row(e) && column(e) == column(e - 1) + 1) ++e;
    if (e - r >= min_unit_run) R.unit_runs.push_back({r, e, column(r)});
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

// d[r0 + i] = (0 or d[r0 + i]) + y[c0 + i]; 0 + y keeps the general loop's rounding of −0
WTSIM_AVX2_CLONES
void unit_rows(std::int64_t r0, std::int64_t r1, const double* y, double* d, bool zero_first) {
  const std::int64_t n = r1 - r0;
  if (zero_first)
    for (std::int64_t i = 0; i < n; ++i) d[r0 + i] = 0.0 + y[i];
  else
    for (std::int64_t i = 0; i < n; ++i) d[r0 + i] = d[r0 + i] + y[i];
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
    unit_rows(r, unit_end, y + run->col_begin + (r - run->row_begin), d, zero_first);
    r = unit_end;
    ++run;
  }
}

}  // namespace wtsim::solver
