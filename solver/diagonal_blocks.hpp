#pragma once
/// The independent diagonal blocks of the implicit operator J and their split into two halves.
///
/// J of the coupled model is block diagonal: rail left (modes, sleepers or support layer), rail
/// right, wheelset — nothing implicit couples them (the contacts and pads are explicit). The
/// blocks are found from the pattern alone (contiguous index ranges that no entry crosses), so
/// J·y and the solves of I − γJ split into independent pieces; the pieces are dealt to two
/// sides with about equal non-zeros, one per thread of the fork–join.
#include <array>
#include <cstdint>
#include <vector>

namespace wtsim::solver {

struct DiagonalBlocks {
  std::vector<std::int64_t> begin, end;  ///< block b covers rows and columns [begin[b], end[b])
  std::array<std::vector<int>, 2> side;  ///< block indices of each half (side 0: calling thread)
};

/// From a square CSC pattern (column pointers of length n + 1, row indices). Index types of
/// the model (int) and of SUNDIALS (int64) are both accepted.
template <class Index>
DiagonalBlocks find_diagonal_blocks(std::int64_t n, const Index* col_ptr, const Index* row_index);

}  // namespace wtsim::solver
