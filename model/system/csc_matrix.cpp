#include "model/system/csc_matrix.hpp"

#include <algorithm>
#include <stdexcept>

namespace wtsim::system {

void CscMatrix::multiply_add(const double* x, double* y) const { multiply_add_columns(0, cols, x, y); }

void CscMatrix::multiply_add_columns(int c0, int c1, const double* x, double* y) const {
  for (int c = c0; c < c1; ++c) {
    const double xc = x[c];
    for (int k = col_ptr[c]; k < col_ptr[c + 1]; ++k) y[row_index[k]] += values[k] * xc;
  }
}

double CscMatrix::coeff(int row, int col) const {
  const auto first = row_index.begin() + col_ptr[col];
  const auto last = row_index.begin() + col_ptr[col + 1];
  const auto it = std::lower_bound(first, last, row);
  return (it != last && *it == row) ? values[it - row_index.begin()] : 0.0;
}

CscMatrix csc_from_triplets(int rows, int cols, std::vector<Triplet> triplets, bool with_diagonal) {
  if (rows < 0 || cols < 0) throw std::invalid_argument("csc_from_triplets: negative size");
  if (with_diagonal)
    for (int i = 0; i < std::min(rows, cols); ++i) triplets.push_back({i, i, 0.0});
  for (const auto& t : triplets)
    if (t.row < 0 || t.row >= rows || t.col < 0 || t.col >= cols)
      throw std::out_of_range("csc_from_triplets: entry outside the matrix");
  // column-major order: a counting sort by column (stable), then each column by row — mostly
  // already in order (operators are assembled column by column), so nearly linear where one
  // comparison sort of all entries cost 67e6 instructions of the full model's set-up. Equal
  // (row, col) entries keep their input order, so their sums below are deterministic.
  {
    std::vector<std::size_t> start(static_cast<std::size_t>(cols) + 1, 0);
    for (const auto& t : triplets) ++start[static_cast<std::size_t>(t.col) + 1];
    for (int c = 0; c < cols; ++c) start[static_cast<std::size_t>(c) + 1] += start[static_cast<std::size_t>(c)];
    std::vector<Triplet> sorted(triplets.size());
    std::vector<std::size_t> next(start.begin(), start.end() - 1);
    for (const auto& t : triplets) sorted[next[static_cast<std::size_t>(t.col)]++] = t;
    const auto by_row = [](const Triplet& a, const Triplet& b) { return a.row < b.row; };
    for (int c = 0; c < cols; ++c) {
      const auto first = sorted.begin() + long(start[static_cast<std::size_t>(c)]);
      const auto last = sorted.begin() + long(start[static_cast<std::size_t>(c) + 1]);
      if (!std::is_sorted(first, last, by_row)) std::stable_sort(first, last, by_row);
    }
    triplets = std::move(sorted);
  }
  CscMatrix m;
  m.rows = rows;
  m.cols = cols;
  m.col_ptr.assign(static_cast<std::size_t>(cols) + 1, 0);
  for (std::size_t k = 0; k < triplets.size(); ++k) {
    const auto& t = triplets[k];
    if (!m.row_index.empty() && k > 0 && triplets[k - 1].col == t.col && triplets[k - 1].row == t.row) {
      m.values.back() += t.value;  // duplicate: sum
      continue;
    }
    m.row_index.push_back(t.row);
    m.values.push_back(t.value);
    m.col_ptr[t.col + 1] = static_cast<int>(m.values.size());
  }
  for (int c = 0; c < cols; ++c) m.col_ptr[c + 1] = std::max(m.col_ptr[c + 1], m.col_ptr[c]);
  return m;
}

}  // namespace wtsim::system
