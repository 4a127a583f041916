#include "solver/row_compressed_operator.hpp"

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
  return R;
}

void RowCompressedOperator::apply_rows(std::int64_t r0, std::int64_t r1, const double* y, double* d, bool zero_first) const {
  const std::int64_t* ptr = row_ptr.data();
  const int* col = col_index.data();
  const double* val = values.data();
  for (std::int64_t r = r0; r < r1; ++r) {
    double acc = zero_first ? 0.0 : d[r];
    for (std::int64_t k = ptr[r]; k < ptr[r + 1]; ++k) acc += val[k] * y[col[k]];
    d[r] = acc;
  }
}

}  // namespace wtsim::solver
