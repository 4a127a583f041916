#include "model/system/low_rank_operator.hpp"

#include <algorithm>

namespace wtsim::system {

void LowRankOperator::clear() {
  rank = 0;
  u_rows.clear();
  w_rows.clear();
  u.clear();
  w.clear();
}

// Rows are stored with the full width `rank`; a block added later pads earlier rows with zeros.
void LowRankOperator::begin_columns(int count) {
  const int old = rank;
  rank += count;
  const auto widen = [&](std::vector<double>& v) {
    const std::size_t rows = old == 0 ? 0 : v.size() / std::size_t(old);
    std::vector<double> wide(rows * std::size_t(rank), 0.0);
    for (std::size_t k = 0; k < rows; ++k)
      std::copy_n(v.begin() + std::ptrdiff_t(k * std::size_t(old)), old, wide.begin() + std::ptrdiff_t(k * std::size_t(rank)));
    v.swap(wide);
  };
  widen(u);
  widen(w);
}

namespace {
void add_row(std::vector<std::size_t>& rows, std::vector<double>& values, int rank, std::size_t row, const double* v,
             int count) {
  rows.push_back(row);
  values.resize(values.size() + std::size_t(rank), 0.0);
  std::copy_n(v, count, values.end() - count);
}
}  // namespace

void LowRankOperator::add_u(std::size_t row, const double* values, int count) { add_row(u_rows, u, rank, row, values, count); }
void LowRankOperator::add_w(std::size_t row, const double* values, int count) { add_row(w_rows, w, rank, row, values, count); }

void LowRankOperator::project(const double* y, double* c) const {
  std::fill_n(c, rank, 0.0);
  for (std::size_t k = 0; k < w_rows.size(); ++k) {
    const double yk = y[w_rows[k]];
    const double* wk = w.data() + k * std::size_t(rank);
    for (int j = 0; j < rank; ++j) c[j] += wk[j] * yk;
  }
}

void LowRankOperator::add_range(const double* c, double scale, double* out) const {
  for (std::size_t k = 0; k < u_rows.size(); ++k) {
    const double* uk = u.data() + k * std::size_t(rank);
    double s = 0.0;
    for (int j = 0; j < rank; ++j) s += uk[j] * c[j];
    out[u_rows[k]] += scale * s;
  }
}

void LowRankOperator::apply(const double* y, double scale, double* out, double* work) const {
  if (rank == 0) return;
  project(y, work);
  add_range(work, scale, out);
}

}  // namespace wtsim::system
