#include <doctest/doctest.h>

#include "model/system/csc_matrix.hpp"

namespace test_csc_matrix {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim::system;

TEST_CASE("CSC from triplets sums duplicates, stores the diagonal and multiplies") {
  // A = [[1, 0, 2], [0, 0, 0], [3, 4, 0]] given with a duplicate (0,0) = 0.5 + 0.5
  const auto a = csc_from_triplets(3, 3, {{0, 0, 0.5}, {2, 0, 3}, {0, 0, 0.5}, {2, 1, 4}, {0, 2, 2}}, true);
  CHECK(a.nnz() == 6);  // 4 distinct + diagonal (1,1) and (2,2)
  CHECK(a.coeff(0, 0) == 1.0);
  CHECK(a.coeff(1, 1) == 0.0);
  CHECK(a.coeff(2, 1) == 4.0);
  const double x[3] = {1, 2, 3};
  double y[3] = {0, 0, 0};
  a.multiply_add(x, y);
  CHECK(y[0] == 7.0);
  CHECK(y[1] == 0.0);
  CHECK(y[2] == 11.0);
  CHECK_THROWS(csc_from_triplets(2, 2, {{2, 0, 1.0}}, false));
}

}  // namespace test_csc_matrix
