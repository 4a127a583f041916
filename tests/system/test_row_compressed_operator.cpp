// J in compressed rows (model/system/row_compressed_operator.hpp): the same product as the model's
// column-wise one, bitwise, with explicit zeros, empty rows and columns, and block ranges; with
// dense panels over the dense rows of interleaved connected pieces (a continuously supported
// rail's harmonics) too.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "model/system/csc_matrix.hpp"
#include "model/system/row_compressed_operator.hpp"

namespace test_row_compressed_operator {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

TEST_CASE("row-compressed J: y -> J y bitwise equal to the column-wise product, per block of rows") {
  const int n = 200;
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> block_index(0, 3);
  std::normal_distribution<double> nd;
  // four diagonal blocks [0,50) [50,100) [100,150) [150,200); entries of widely varying size so
  // that a different summation order would show in the last bits
  std::vector<system::Triplet> t;
  for (int k = 0; k < 1500; ++k) {
    const int b = block_index(rng), r = 50 * b + int(rng() % 50), c = 50 * b + int(rng() % 50);
    if (r == 17) continue;  // an empty row (the diagonal is stored as an explicit zero)
    t.push_back({r, c, nd(rng) * std::pow(10.0, double(int(rng() % 13)) - 6.0)});
  }
  const system::CscMatrix J = system::csc_from_triplets(n, n, t, true);
  const system::RowCompressedOperator R = system::RowCompressedOperator::from_csc(J);
  REQUIRE(R.panels.empty());  // ≈ 7 entries a row: all in compressed rows
  REQUIRE(R.values.size() == J.nnz());
  std::vector<double> y(n), start(n);
  for (int i = 0; i < n; ++i) y[i] = nd(rng) * std::pow(10.0, double(i % 9) - 4.0), start[i] = nd(rng);
  for (bool zero_first : {true, false}) {
    std::vector<double> by_columns = start, by_rows = start;
    for (int b = 0; b < 4; ++b) {
      if (zero_first) std::fill(by_columns.begin() + 50 * b, by_columns.begin() + 50 * (b + 1), 0.0);
      J.multiply_add_columns(50 * b, 50 * (b + 1), y.data(), by_columns.data());
      R.apply_rows(50 * b, 50 * (b + 1), y.data(), by_rows.data(), zero_first);
    }
    CHECK(by_rows == by_columns);
    CHECK(by_rows[17] == (zero_first ? 0.0 : start[17]));
  }
}

TEST_CASE("row-compressed J with dense panels: bitwise the column-wise product") {
  // Two diagonal blocks [0, 300) and [300, 420). The first holds interleaved pieces like a
  // continuously supported rail: piece h owns the indices i ≡ h (mod 6) below 240, each a first-
  // order pair [q; q̇] with dense q̈ rows (a few zeros, values of widely varying size); then 60
  // rows of 2×2 sparse couplings. The second block is sparse (≤ 3 entries a row).
  const int n = 420;
  std::mt19937 rng(11);
  std::normal_distribution<double> nd;
  std::vector<system::Triplet> t;
  const int pieces = 6, per_piece = 40;  // 20 positions + 20 velocities each
  for (int h = 0; h < pieces; ++h) {
    auto index = [&](int local) { return h + pieces * local; };
    for (int i = 0; i < per_piece / 2; ++i) {
      t.push_back({index(i), index(per_piece / 2 + i), 1.0});  // q̇ = v
      for (int j = 0; j < per_piece; ++j) {
        if (rng() % 7 == 0) continue;  // a zero the panel stores
        t.push_back({index(per_piece / 2 + i), index(j), nd(rng) * std::pow(10.0, double(int(rng() % 13)) - 6.0)});
      }
    }
  }
  for (int i = 240; i < 300; i += 2) {
    t.push_back({i, i + 1, 1.0});
    t.push_back({i + 1, i, -nd(rng) * 1e6});
    t.push_back({i + 1, i + 1, -nd(rng)});
  }
  for (int i = 300; i < n; ++i) {
    t.push_back({i, i, nd(rng)});
    if (i + 1 < n) t.push_back({i, i + 1, nd(rng)});
    if (i > 300) t.push_back({i, i - 1, nd(rng)});
  }
  const system::CscMatrix J = system::csc_from_triplets(n, n, t, true);
  const system::RowCompressedOperator R = system::RowCompressedOperator::from_csc(J);
  REQUIRE(R.panels.size() == std::size_t(pieces));  // one per piece, the q̈ rows only
  for (const auto& p : R.panels) CHECK(p.row_count == per_piece / 2);
  CHECK(R.panel_entries() == pieces * (per_piece / 2) * per_piece);  // 20 rows (no padding) × 40 columns
  // the general loop visits only the rows outside panels and runs (the panels start their rows'
  // sums from 0 or d[r] themselves), each once, ascending
  {
    std::vector<char> listed(std::size_t(n), 0);
    for (std::int64_t r : R.general_rows) listed[std::size_t(r)] = 1;
    for (std::int64_t r : R.panel_rows) CHECK_FALSE(listed[std::size_t(r)]);
    for (const auto& u : R.unit_runs)
      for (std::int64_t r = u.row_begin; r < u.row_end; ++r) CHECK_FALSE(listed[std::size_t(r)]);
    for (const auto& w : R.pair_runs)
      for (std::int64_t r = w.row_begin; r < w.row_end; ++r) CHECK_FALSE(listed[std::size_t(r)]);
    std::int64_t run_rows = 0;
    for (const auto& u : R.unit_runs) run_rows += u.row_end - u.row_begin;
    for (const auto& w : R.pair_runs) run_rows += w.row_end - w.row_begin;
    CHECK(std::int64_t(R.general_rows.size()) == n - std::int64_t(R.panel_rows.size()) - run_rows);
    CHECK(std::is_sorted(R.general_rows.begin(), R.general_rows.end()));
  }
  std::vector<double> y(n), start(n);
  for (int i = 0; i < n; ++i) y[i] = nd(rng) * std::pow(10.0, double(i % 9) - 4.0), start[i] = nd(rng);
  for (bool zero_first : {true, false}) {
    std::vector<double> by_columns = start, by_rows = start, whole = start;
    const int bounds[3] = {0, 300, n};
    for (int b = 0; b < 2; ++b) {
      if (zero_first) std::fill(by_columns.begin() + bounds[b], by_columns.begin() + bounds[b + 1], 0.0);
      J.multiply_add_columns(bounds[b], bounds[b + 1], y.data(), by_columns.data());
      R.apply_rows(bounds[b], bounds[b + 1], y.data(), by_rows.data(), zero_first);
    }
    R.apply_rows(0, n, y.data(), whole.data(), zero_first);
    CHECK(by_rows == by_columns);
    CHECK(whole == by_columns);
  }
}

TEST_CASE("row-compressed J: unit runs (q' = v rows) give the general loop's results bitwise, in any row range") {
  for (bool with_diagonal : {false, true}) {
  CAPTURE(with_diagonal);
  // modal blocks as in the model: rows [0, m) q' = v (entry 1 at column m + i), rows [m, 2m) the
  // v rows with a few couplings; a second block shifted by 2m; a short unit stretch (below
  // min_unit_run) and a unit row at a non-consecutive column stay general
  const int m = 37, n = 4 * m + 5;
  std::mt19937 rng(7);
  std::normal_distribution<double> nd;
  std::vector<system::Triplet> t;
  for (int b = 0; b < 2; ++b) {
    const int o = 2 * m * b;
    for (int i = 0; i < m; ++i) {
      t.push_back({o + i, o + m + i, 1.0});
      t.push_back({o + m + i, o + i, nd(rng) * 1e6});
      t.push_back({o + m + i, o + m + i, nd(rng)});
      if (i % 3 == 0) t.push_back({o + m + i, o + m + (i + 7) % m, nd(rng) * 1e-3});
    }
  }
  for (int i = 0; i < 4; ++i) t.push_back({4 * m + i, i, 1.0});  // short stretch
  t.push_back({4 * m + 4, 3, 1.0});                                // column not consecutive
  // a unit run whose 1 lies left of the diagonal (the stored zero diagonal comes after it)
  const int extra = 12;
  for (int i = 0; i < extra; ++i) t.push_back({n + i, 6 + i, 1.0});  // not continuing row 4m + 4 (column 3)
  const int size = n + extra;
  // the model's form stores the diagonal (zeros where J has none)
  const system::CscMatrix J = system::csc_from_triplets(size, size, t, with_diagonal);
  const system::RowCompressedOperator R = system::RowCompressedOperator::from_csc(J);
  using Z = system::RowCompressedOperator::ZeroDiagonal;
  REQUIRE(R.unit_runs.size() == 3);
  CHECK(R.unit_runs[0].row_begin == 0);
  CHECK(R.unit_runs[0].row_end == m);
  CHECK(R.unit_runs[0].col_begin == m);
  CHECK(R.unit_runs[0].diagonal == (with_diagonal ? Z::before : Z::none));
  CHECK(R.unit_runs[1].row_begin == 2 * m);
  CHECK(R.unit_runs[1].col_begin == 3 * m);
  CHECK(R.unit_runs[2].row_begin == n);
  CHECK(R.unit_runs[2].row_end == size);
  CHECK(R.unit_runs[2].diagonal == (with_diagonal ? Z::after : Z::none));
  std::vector<double> y(size), start(size);
  for (int i = 0; i < size; ++i) y[i] = nd(rng) * std::pow(10.0, double(i % 9) - 4.0), start[i] = nd(rng);
  y[m + 5] = -0.0;  // 0 + (−0) = +0 in the general loop: the unit run must do the same
  // ranges that start and end inside runs, at their edges, and the whole matrix
  const std::vector<std::pair<int, int>> ranges = {{0, size}, {5, 20}, {0, m}, {m - 3, 2 * m + 4}, {2 * m + 10, size - 3}, {40, 41}};
  for (bool zero_first : {true, false})
    for (auto [r0, r1] : ranges) {
      std::vector<double> by_columns = start, by_rows = start;
      if (zero_first) std::fill(by_columns.begin() + r0, by_columns.begin() + r1, 0.0);
      // the column-wise product over a row range: all columns, keeping only rows in [r0, r1)
      std::vector<double> full = by_columns;
      J.multiply_add_columns(0, size, y.data(), full.data());
      for (int r = r0; r < r1; ++r) by_columns[r] = full[r];
      R.apply_rows(r0, r1, y.data(), by_rows.data(), zero_first);
      CHECK_MESSAGE(by_rows == by_columns, "rows [" << r0 << ", " << r1 << "), zero_first " << zero_first);
      if (zero_first && r0 <= 5 && 5 < r1) CHECK_FALSE(std::signbit(by_rows[5]));
    }
  }
}

TEST_CASE("row-compressed J: pair runs (the rails' coupled cos/sin q'' rows) give the general loop's results bitwise") {
  // A rail-like modal block: m modes, the first `singles` without a partner (n = 0 shapes: q̈ row
  // with the q and the q̇ diagonal only), then cos/sin pairs whose q̈ rows hold
  // −(ω² − V²k²) q_i, −c q̇_i and ±2V D q̇_partner (three entries, ascending columns). A second
  // block of the same kind after it, an odd pair count, and ranges that start and end inside runs.
  const int singles = 8, m = singles + 2 * 23, n = 4 * m;
  std::mt19937 rng(11);
  std::normal_distribution<double> nd;
  std::vector<system::Triplet> t;
  for (int b = 0; b < 2; ++b) {
    const int o = 2 * m * b;
    for (int i = 0; i < m; ++i) {
      t.push_back({o + i, o + m + i, 1.0});
      t.push_back({o + m + i, o + i, -std::pow(10.0, 6.0 + 3.0 * nd(rng))});
      t.push_back({o + m + i, o + m + i, -std::abs(nd(rng)) * 10.0});
      if (i >= singles) {
        const int partner = (i - singles) % 2 == 0 ? i + 1 : i - 1;
        t.push_back({o + m + i, o + m + partner, nd(rng) * 1e3});
      }
    }
  }
  const system::CscMatrix J = system::csc_from_triplets(n, n, t, true);
  const system::RowCompressedOperator R = system::RowCompressedOperator::from_csc(J);
  REQUIRE(R.pair_runs.size() == 2);
  CHECK(R.pair_runs[0].row_begin == m + singles);
  CHECK(R.pair_runs[0].row_end == 2 * m);
  CHECK(R.pair_runs[0].q_col == singles);
  CHECK(R.pair_runs[0].v_col == m + singles);
  CHECK(R.pair_runs[1].row_begin == 3 * m + singles);
  CHECK(R.values.size() == J.nnz() - 2 * 3 * std::size_t(m - singles));  // the run rows left the compressed rows
  std::vector<double> y(n), start(n);
  for (int i = 0; i < n; ++i) y[i] = nd(rng) * std::pow(10.0, double(i % 9) - 4.0), start[i] = nd(rng);
  y[m + singles + 2] = std::nan("");  // a NaN q̇ reaches exactly the rows that read it, as in the general loop
  const std::vector<std::pair<int, int>> ranges = {{0, n}, {0, 2 * m}, {m + singles + 1, 2 * m - 3}, {m + singles + 2, m + singles + 7}, {2 * m - 1, n}, {5, 3 * m + singles + 5}};
  for (bool zero_first : {true, false})
    for (auto [r0, r1] : ranges) {
      std::vector<double> by_columns = start, by_rows = start;
      if (zero_first) std::fill(by_columns.begin() + r0, by_columns.begin() + r1, 0.0);
      std::vector<double> full = by_columns;
      J.multiply_add_columns(0, n, y.data(), full.data());
      for (int r = r0; r < r1; ++r) by_columns[r] = full[r];
      R.apply_rows(r0, r1, y.data(), by_rows.data(), zero_first);
      bool same = true;
      for (int r = 0; r < n; ++r)
        same = same && (std::isnan(by_columns[r]) ? std::isnan(by_rows[r])
                                                   : std::memcmp(&by_rows[r], &by_columns[r], sizeof(double)) == 0);
      CHECK_MESSAGE(same, "rows [" << r0 << ", " << r1 << "), zero_first " << zero_first);
    }
}

}  // namespace test_row_compressed_operator
