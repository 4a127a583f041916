#pragma once
/// Vector operations of the integrators for SUNDIALS serial vectors, split in two halves that run
/// on the model's fork–join (model/core/fork_join.hpp) while an integrator call is in progress.
///
/// A Runge–Kutta stage of the full model combines 10–16 state vectors of ~11 000–18 000 entries;
/// these operations were ~25–30 % of a run. Every operation is split at the same index (half the
/// length) whether one or two threads run it, and reductions sum each half in a fixed order
/// (four interleaved partial sums) before adding the halves, so results are bitwise independent
/// of the thread count. The linear combination sums all terms per tile of 16 entries in registers
/// and writes z once (the serial vector's own version walks z once per term), in the serial
/// left-to-right order per entry; it has an AVX2 copy chosen at load time (model/core/simd_clones.hpp,
/// bitwise equal).
#include <sundials/sundials_nvector.h>

#include "model/core/fork_join.hpp"

namespace wtsim::solver::detail {

/// Replaces the operations of `v` (a serial vector; clones inherit them).
void install_parallel_vector_ops(N_Vector v);

/// While alive, the operations of this thread run on `fork_join` (nullptr: serial). Set around
/// each integrator call (the operations have no user-data pointer of their own).
class VectorOpsScope {
 public:
  explicit VectorOpsScope(core::ForkJoin* fork_join);
  ~VectorOpsScope();
  VectorOpsScope(const VectorOpsScope&) = delete;
  VectorOpsScope& operator=(const VectorOpsScope&) = delete;

 private:
  core::ForkJoin* previous_;
};

// Exposed for the tests (z may alias X[0], as SUNDIALS allows).
int blocked_linear_combination(int nvec, realtype* c, N_Vector* X, N_Vector z);
realtype wrms_norm(N_Vector x, N_Vector w);

}  // namespace wtsim::solver::detail
