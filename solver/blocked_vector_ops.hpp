#pragma once
/// A cache-blocked linear combination z = Σ c_i X_i for SUNDIALS serial vectors. The serial
/// N_Vector's own version walks z once per term (z += c_i X_i), so a Runge–Kutta stage that
/// combines 10–16 vectors of the modal state (~17 000 entries, larger than L2) reads and writes
/// z as often; this one sums all terms per block of 256 entries in registers/L1 and writes z
/// once. Installed on the template vector, it is inherited by every vector the integrator clones.
#include <sundials/sundials_nvector.h>

namespace wtsim::solver::detail {

/// z may alias X[0] (the SUNDIALS contract of N_VLinearCombination).
int blocked_linear_combination(int nvec, realtype* c, N_Vector* X, N_Vector z);

/// Replaces the linear-combination operation of `v` (a serial vector) by the blocked one.
void install_blocked_vector_ops(N_Vector v);

}  // namespace wtsim::solver::detail
