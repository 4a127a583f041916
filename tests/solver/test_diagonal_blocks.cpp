// Independent diagonal blocks of a CSC pattern (solver/diagonal_blocks.hpp).
#include <doctest/doctest.h>

#include "model/system/csc_matrix.hpp"
#include "solver/diagonal_blocks.hpp"

namespace test_diagonal_blocks {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {
solver::DiagonalBlocks blocks_of(int n, const std::vector<system::Triplet>& t) {
  const auto m = system::csc_from_triplets(n, n, t, true);
  return solver::find_diagonal_blocks(std::int64_t(n), m.col_ptr.data(), m.row_index.data());
}
}  // namespace

TEST_CASE("diagonal blocks: contiguous ranges that no entry crosses, dealt to two sides") {
  // blocks [0,3) [3,7) [7,8): entries inside each, one upper and one lower entry per block
  const std::vector<system::Triplet> t = {{0, 2, 1.0}, {2, 0, 1.0}, {3, 6, 1.0}, {5, 4, 1.0}, {6, 3, 1.0}};
  const auto b = blocks_of(8, t);
  REQUIRE(b.begin.size() == 3);
  CHECK(b.begin == std::vector<std::int64_t>{0, 3, 7});
  CHECK(b.end == std::vector<std::int64_t>{3, 7, 8});
  // non-zeros (diagonal stored): 5, 7, 1 → the largest block alone on side 0, the others on side 1
  CHECK(b.side[0] == std::vector<int>{1});
  CHECK(b.side[1] == std::vector<int>{0, 2});

  // one entry coupling rows 1 and 5 joins the first two blocks
  auto coupled = t;
  coupled.push_back({1, 5, 1.0});
  const auto c = blocks_of(8, coupled);
  CHECK(c.begin == std::vector<std::int64_t>{0, 7});
  CHECK(c.end == std::vector<std::int64_t>{7, 8});

  // an entry from the last row to the first column: a single block
  auto full = t;
  full.push_back({7, 0, 1.0});
  const auto f = blocks_of(8, full);
  CHECK(f.begin.size() == 1);
  CHECK(f.side[1].empty());

  // diagonal only: every index its own block, sides balanced to within one block
  const auto d = blocks_of(5, {});
  CHECK(d.begin.size() == 5);
  CHECK(d.side[0].size() + d.side[1].size() == 5);
  CHECK(d.side[0].size() == 3);
}

}  // namespace test_diagonal_blocks
