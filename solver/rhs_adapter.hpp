#pragma once
// Bridges the C callbacks of ARKODE/CVODE to a FirstOrderSystem. Exceptions never cross into
// C: a RecoverableError returns 1 (the integrator retries with a smaller step), anything else
// is stored and returns −1, and the integrator rethrows it after the SUNDIALS call returns.
// Every right-hand side is checked for NaN/Inf, and the message names the state component.
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

#include <exception>
#include <string>
#include <vector>

#include "model/system/first_order_system.hpp"
#include "solver/diagonal_blocks.hpp"
#include "model/system/row_compressed_operator.hpp"
#include "solver/sundials_compat.hpp"

namespace wtsim::solver {

struct RhsAdapter {
  system::FirstOrderSystem* system = nullptr;
  std::exception_ptr pending;   ///< first non-recoverable error from a callback
  std::string nonfinite;        ///< description of the first NaN/Inf seen
  std::string solver_message;   ///< last error message of SUNDIALS itself (kept, not printed)
  DiagonalBlocks blocks;        ///< of J, see attach()
  system::RowCompressedOperator rows;   ///< J's compressed part in compressed rows (+ the model's structured part: J·y)
  /// The system's linearised explicit part L (FirstOrderSystem::linearise_explicit_part) when
  /// the integrator treats it implicitly: f_I = J y + L y and f_E − L y (rank 0: not used).
  system::LowRankOperator linearised;
  std::vector<double> low_rank_work;  ///< rank doubles

  /// Rethrows a stored callback error (call after every SUNDIALS integrator call).
  void rethrow_pending();
  /// Binds the system and finds the independent blocks of its J (for the split J·y).
  void attach(system::FirstOrderSystem& s);
  /// d = J y (zero_first) or d += J y, block by block on the system's fork–join.
  void apply_implicit_operator(const double* y, double* d, bool zero_first) const;
  /// d += sign · L y (nothing when L has rank 0)
  void apply_linearised(const double* y, double* d, double sign);
  /// Throws IntegrationError naming the first non-finite component of y.
  void check_state(const double* y, double t) const;
};

/// SUNDIALS error handler: keeps the message in RhsAdapter::solver_message (eh_data).
void keep_solver_message(int error_code, const char* module, const char* function, char* msg, void* eh_data);

// Callbacks; user_data is a RhsAdapter*.
int explicit_part(compat::real t, N_Vector y, N_Vector ydot, void* user_data);  ///< f_E
int implicit_part(compat::real t, N_Vector y, N_Vector ydot, void* user_data);  ///< J y
int full_rhs(compat::real t, N_Vector y, N_Vector ydot, void* user_data);       ///< J y + f_E
int event_functions(compat::real t, N_Vector y, compat::real* g, void* user_data);  ///< g_i(t, y)
/// Copies the constant CSC operator J into the SUNDIALS sparse matrix (pattern included:
/// SUNDIALS zeroes the pattern before every Jacobian call).
int constant_jacobian(compat::real t, N_Vector y, N_Vector fy, SUNMatrix jac, void* user_data, N_Vector tmp1,
                      N_Vector tmp2, N_Vector tmp3);

}  // namespace wtsim::solver
