#pragma once
/// The constant implicit operator J in compressed rows, for the products J·y of every
/// right-hand side (f_I of IMEX, the full right-hand side of ERK/CVODE).
///
/// The model hands J over in compressed columns (model/system/csc_matrix.hpp), whose product
/// scatters into d: per non-zero a load and a store of d[row]. In rows, each d[r] is loaded
/// and stored once and the row's terms are summed in a register. The terms of a row are added
/// in ascending column order, starting from d[r] (or 0), exactly as the column-wise product adds
/// them, so both products are bitwise the same.
///
/// Runs of consecutive rows whose entries are 1 at consecutive columns c plus, optionally, the
/// stored zero diagonal (the kinematic rows q̇ = v of every modal block, ~45 % of the rows of the
/// full model) are kept as unit runs and applied as d[r] = ((d[r] or 0) + 0·y[r]) + y[c] (the
/// diagonal term where the general loop adds it, before or after c) — the same roundings as the
/// general loop, since 1·y is exact — in a vectorised loop without index loads (AVX2 copy chosen
/// at load time).
#include <cstdint>
#include <vector>

#include "model/system/csc_matrix.hpp"

namespace wtsim::solver {

struct RowCompressedOperator {
  std::vector<std::int64_t> row_ptr;  ///< length rows + 1
  std::vector<int> col_index;         ///< ascending within each row
  std::vector<double> values;
  /// rows [row_begin, row_end) hold the entry 1 at column col_begin + (r − row_begin) and, if
  /// diagonal ≠ none, an explicit 0 at column r, before or after the 1 in column order
  enum class ZeroDiagonal { none, before, after };
  struct UnitRun {
    std::int64_t row_begin = 0, row_end = 0;
    int col_begin = 0;
    ZeroDiagonal diagonal = ZeroDiagonal::none;
  };
  std::vector<UnitRun> unit_runs;  ///< ascending, disjoint; runs of at least min_unit_run rows
  static constexpr std::int64_t min_unit_run = 8;

  /// Transposes the storage of a CSC matrix (same entries, explicit zeros included).
  static RowCompressedOperator from_csc(const system::CscMatrix& J);
  /// d[r] = Σ_c J(r, c) y[c] (zero_first) or d[r] += that, for the rows [r0, r1).
  void apply_rows(std::int64_t r0, std::int64_t r1, const double* y, double* d, bool zero_first) const;
};

}  // namespace wtsim::solver
