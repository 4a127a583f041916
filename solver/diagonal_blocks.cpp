#include "solver/diagonal_blocks.hpp"

#include <algorithm>
#include <numeric>

namespace wtsim::solver {

template <class Index>
DiagonalBlocks find_diagonal_blocks(std::int64_t n, const Index* col_ptr, const Index* row_index) {
  // A cut at s separates [0, s) from [s, n) iff no entry of the columns < s has a row ≥ s and no
  // entry of the columns ≥ s has a row < s. Track the largest row (and column) reached so far
  // from the left and the smallest from the right.
  std::vector<std::int64_t> reach_left(std::size_t(n) + 1, 0), reach_right(std::size_t(n) + 1, n);
  for (std::int64_t c = 0; c < n; ++c) {
    std::int64_t hi = c, lo = c;
    for (Index k = col_ptr[c]; k < col_ptr[c + 1]; ++k) {
      hi = std::max<std::int64_t>(hi, row_index[k]);
      lo = std::min<std::int64_t>(lo, row_index[k]);
    }
    reach_left[std::size_t(c) + 1] = std::max(reach_left[std::size_t(c)], hi + 1);
    reach_right[std::size_t(c)] = lo;
  }
  for (std::int64_t c = n - 1; c >= 0; --c)
    reach_right[std::size_t(c)] = std::min(reach_right[std::size_t(c)], reach_right[std::size_t(c) + 1]);
  DiagonalBlocks b;
  std::int64_t start = 0;
  for (std::int64_t s = 1; s <= n; ++s)
    if (s == n || (reach_left[std::size_t(s)] <= s && reach_right[std::size_t(s)] >= s)) {
      b.begin.push_back(start);
      b.end.push_back(s);
      start = s;
    }
  // Deal the blocks to the lighter side, largest first (non-zeros ≈ work of J·y and the solves).
  std::vector<std::int64_t> work(b.begin.size());
  for (std::size_t i = 0; i < work.size(); ++i) work[i] = std::int64_t(col_ptr[b.end[i]] - col_ptr[b.begin[i]]);
  std::vector<int> order(work.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int c) { return work[std::size_t(a)] > work[std::size_t(c)]; });
  std::int64_t load[2] = {0, 0};
  for (int i : order) {
    const int s = load[1] < load[0] ? 1 : 0;
    b.side[std::size_t(s)].push_back(i);
    load[s] += work[std::size_t(i)];
  }
  for (auto& s : b.side) std::sort(s.begin(), s.end());
  return b;
}

template DiagonalBlocks find_diagonal_blocks<int>(std::int64_t, const int*, const int*);
template DiagonalBlocks find_diagonal_blocks<std::int64_t>(std::int64_t, const std::int64_t*, const std::int64_t*);
template DiagonalBlocks find_diagonal_blocks<long long>(std::int64_t, const long long*, const long long*);

}  // namespace wtsim::solver
