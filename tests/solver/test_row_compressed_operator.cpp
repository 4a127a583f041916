// J in compressed rows (solver/row_compressed_operator.hpp): the same product as the model's
// column-wise one, bitwise, with explicit zeros, empty rows and columns, and block ranges.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

#include "model/system/csc_matrix.hpp"
#include "solver/row_compressed_operator.hpp"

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
  const solver::RowCompressedOperator R = solver::RowCompressedOperator::from_csc(J);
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

}  // namespace test_row_compressed_operator
