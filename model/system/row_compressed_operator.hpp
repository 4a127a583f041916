#pragma once
/// The constant implicit operator J in compressed rows, for the products J·y of every
/// right-hand side (f_I of IMEX, the full right-hand side of ERK/CVODE) and of the static start's
/// residual (model/system/static_equilibrium_solver.cpp).
///
/// The model hands J over in compressed columns (model/system/csc_matrix.hpp), whose product
/// scatters into d: per non-zero a load and a store of d[row]. In rows, each d[r] is loaded
/// and stored once and the row's terms are summed in a register. The terms of a row are added
/// in ascending column order, starting from d[r] (or 0), exactly as the column-wise product adds
/// them, so both products are bitwise the same.
///
/// Dense panels: where a set of rows couples (nearly) all the columns of its connected piece of
/// J — e.g. the flexible wheelset's few dense rows; a continuously supported rail's harmonics
/// are not here: the model applies them through their structure (FirstOrderSystem::
/// add_structured_product) and hands over J without them — the per-non-zero traversal
/// (index load, indirect load of y, value load) is replaced by a dense column-major panel over
/// those rows and columns, applied in register tiles of rows, one column after the other. Each
/// row's sum still starts from d[r] (or 0) and adds its terms in ascending column order; the
/// panel's zeros add exact zeros, so the product stays bitwise the column-wise one (finite y).
///
/// Unit runs: runs of consecutive rows whose entries are 1 at consecutive columns c plus,
/// optionally, the stored zero diagonal (the kinematic rows q̇ = v of every modal block, ~45 % of
/// the rows of the full model) are applied as d[r] = ((d[r] or 0) + 0·y[r]) + y[c] (the diagonal
/// term where the general loop adds it, before or after c) — the same roundings as the general
/// loop, since 1·y is exact — in a vectorised loop without index loads (AVX2 copy chosen at load
/// time).
///
/// Pair runs (see PairRun): the rails' modal acceleration rows — three entries each, at columns
/// fixed by the row's place in its cos/sin pair — as three coefficient arrays applied in a
/// vectorised loop, each row still summed from d[r] (or 0) in ascending column order.
#include <cstdint>
#include <vector>

#include "model/system/csc_matrix.hpp"

namespace wtsim::system {

/// One panel: its rows, columns and values are slices of RowCompressedOperator's panel arrays
/// (one contiguous stream over all panels, in the order they are applied).
struct DensePanel {
  std::int64_t first_row = 0;                    ///< = its first global row (the panels' order)
  std::size_t row_offset = 0, col_offset = 0;    ///< into panel_rows / panel_cols
  std::size_t value_offset = 0;                  ///< into panel_values
  int row_count = 0, col_count = 0;
  int padded_rows = 0;  ///< row_count rounded up to a multiple of 4 (the tile height)
};

struct RowCompressedOperator {
  std::vector<std::int64_t> row_ptr;  ///< length rows + 1 (panel rows: empty)
  std::vector<int> col_index;         ///< ascending within each row
  std::vector<double> values;
  std::vector<DensePanel> panels;     ///< ordered by first row
  std::vector<std::int64_t> panel_rows;  ///< global rows of each panel, ascending
  std::vector<int> panel_cols;           ///< global columns (the union of its rows' columns), ascending
  std::vector<double> panel_values;      ///< column-major, padded_rows per column (padding: zeros)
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
  /// Pair runs: the q̈ rows of the modal blocks whose cos/sin pairs are coupled by the
  /// convective/gyroscopic 2×2 blocks (rail modes −(ω² − V²k²) q − c q̇ + 2V D q̇): local row
  /// k = r − row_begin holds exactly three entries, at columns q_col + k, v_col + 2⌊k/2⌋ and
  /// v_col + 2⌊k/2⌋ + 1, ascending. Their values are in pair_values (three arrays of the run's
  /// length from value_offset: the q term, the even and the odd q̇ term), applied without index
  /// loads in the general loop's order, so bitwise as the compressed rows.
  struct PairRun {
    std::int64_t row_begin = 0, row_end = 0;
    int q_col = 0, v_col = 0;
    std::size_t value_offset = 0;
  };
  std::vector<PairRun> pair_runs;  ///< ascending, disjoint from each other and the unit runs
  std::vector<double> pair_values;
  static constexpr std::int64_t min_pair_run = 8;
  /// the rows neither in a panel nor in a run, ascending: the general loop visits only these
  /// (a continuous support's emptied panel rows are ≈ half of its J)
  std::vector<std::int64_t> general_rows;

  /// Transposes the storage of a CSC matrix (same entries, explicit zeros included) and moves
  /// the dense rows of each connected piece of J into a panel (see above).
  static RowCompressedOperator from_csc(const CscMatrix& J);
  /// d[r] = Σ_c J(r, c) y[c] (zero_first) or d[r] += that, for the rows [r0, r1). The range must
  /// not cut a connected piece of J (the diagonal blocks of find_diagonal_blocks never do):
  /// a panel is applied with the range that holds its first row.
  void apply_rows(std::int64_t r0, std::int64_t r1, const double* y, double* d, bool zero_first) const;
  /// entries stored in the panels (padding included) and in compressed rows
  [[nodiscard]] std::int64_t panel_entries() const;
};

}  // namespace wtsim::system
