#include "solver/blocked_vector_ops.hpp"

#include <algorithm>

#include <nvector/nvector_serial.h>

namespace wtsim::solver::detail {

int blocked_linear_combination(int nvec, realtype* c, N_Vector* X, N_Vector z) {
  if (nvec < 1) return -1;
  const sunindextype n = NV_LENGTH_S(z);
  realtype* zd = NV_DATA_S(z);
  constexpr sunindextype block = 256;
  realtype acc[block];
  for (sunindextype j0 = 0; j0 < n; j0 += block) {
    const sunindextype m = std::min(block, n - j0);
    const realtype* x0 = NV_DATA_S(X[0]) + j0;
    for (sunindextype j = 0; j < m; ++j) acc[j] = c[0] * x0[j];
    for (int i = 1; i < nvec; ++i) {
      const realtype ci = c[i];
      const realtype* xi = NV_DATA_S(X[i]) + j0;
      for (sunindextype j = 0; j < m; ++j) acc[j] += ci * xi[j];
    }
    std::copy(acc, acc + m, zd + j0);
  }
  return 0;
}

void install_blocked_vector_ops(N_Vector v) { v->ops->nvlinearcombination = blocked_linear_combination; }

}  // namespace wtsim::solver::detail
