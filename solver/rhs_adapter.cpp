#include "solver/rhs_adapter.hpp"

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "solver/integrator.hpp"

namespace wtsim::solver {
namespace {

template <class F>
int guarded(void* user_data, double t, N_Vector ydot, F&& body) {
  auto* a = static_cast<RhsAdapter*>(user_data);
  try {
    body(*a);
  } catch (const system::RecoverableError&) {
    return 1;
  } catch (...) {
    if (!a->pending) a->pending = std::current_exception();
    return -1;
  }
  const double* d = N_VGetArrayPointer(ydot);
  const std::size_t n = a->system->size();
  // x·0 is ±0 for finite x and NaN for NaN/Inf, so sums of x·0 screen the whole right-hand side;
  // eight independent partial sums (no reassociation needed) let the compiler use vector
  // instructions. Only a hit pays for the search that names the component.
  double screen[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  std::size_t i0 = 0;
  for (; i0 + 8 <= n; i0 += 8)
    for (std::size_t k = 0; k < 8; ++k) screen[k] += d[i0 + k] * 0.0;
  for (; i0 < n; ++i0) screen[0] += d[i0] * 0.0;
  double total = 0.0;
  for (double x : screen) total += x;
  if (total == 0.0) return 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(d[i])) {
      if (a->nonfinite.empty())
        a->nonfinite = "non-finite right-hand side (" + std::to_string(d[i]) + ") in d/dt of " +
                       a->system->state_name(i) + " at t = " + std::to_string(t) + " s";
      return -1;
    }
  }
  return 0;
}

}  // namespace

void RhsAdapter::rethrow_pending() {
  if (pending) {
    auto p = pending;
    pending = nullptr;
    std::rethrow_exception(p);
  }
}

void RhsAdapter::attach(system::FirstOrderSystem& s) {
  system = &s;
  const auto& J = s.implicit_operator();
  blocks = find_diagonal_blocks(std::int64_t(J.cols), J.col_ptr.data(), J.row_index.data());
  rows = system::RowCompressedOperator::from_csc(s.compressed_implicit_operator());
}

void RhsAdapter::apply_implicit_operator(const double* y, double* d, bool zero_first) const {
  auto side = [&](int s) {
    for (int b : blocks.side[std::size_t(s)]) {  // a block's rows hold only the block's columns
      rows.apply_rows(blocks.begin[std::size_t(b)], blocks.end[std::size_t(b)], y, d, zero_first);
      system->add_structured_product(blocks.begin[std::size_t(b)], blocks.end[std::size_t(b)], y, d);
    }
  };
  core::run_pair(system->fork_join(), [&] { side(0); }, [&] { side(1); });
}

void RhsAdapter::apply_linearised(const double* y, double* d, double sign) {
  if (linearised.rank == 0) return;
  low_rank_work.resize(std::size_t(linearised.rank));
  linearised.apply(y, sign, d, low_rank_work.data());
}

void RhsAdapter::check_state(const double* y, double t) const {
  const std::size_t n = system->size();
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(y[i]))
      throw IntegrationError("non-finite state " + system->state_name(i) + " at t = " + std::to_string(t) + " s", t,
                             IntegrationFailure::non_finite);
}

void keep_solver_message(int, const char* module, const char* function, char* msg, void* eh_data) {
  static_cast<RhsAdapter*>(eh_data)->solver_message = std::string(module) + "/" + function + ": " + msg;
}

int explicit_part(compat::real t, N_Vector y, N_Vector ydot, void* user_data) {
  return guarded(user_data, t, ydot, [&](RhsAdapter& a) {
    a.system->explicit_rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    a.apply_linearised(N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), -1.0);
  });
}

int implicit_part(compat::real t, N_Vector y, N_Vector ydot, void* user_data) {
  return guarded(user_data, t, ydot, [&](RhsAdapter& a) {
    a.apply_implicit_operator(N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), true);
    a.apply_linearised(N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), 1.0);
  });
}

int full_rhs(compat::real t, N_Vector y, N_Vector ydot, void* user_data) {
  return guarded(user_data, t, ydot, [&](RhsAdapter& a) {
    double* d = N_VGetArrayPointer(ydot);
    const double* state = N_VGetArrayPointer(y);
    if (a.system->full_rhs(t, state, d, a.rows)) return;  // J·y inside the model's own fork
    a.system->explicit_rhs(t, state, d);
    a.apply_implicit_operator(state, d, false);
  });
}

int event_functions(compat::real t, N_Vector y, compat::real* g, void* user_data) {
  auto* a = static_cast<RhsAdapter*>(user_data);
  try {
    a->system->event_functions(t, N_VGetArrayPointer(y), g);
  } catch (...) {
    if (!a->pending) a->pending = std::current_exception();
    return -1;
  }
  return 0;
}

int constant_jacobian(compat::real, N_Vector, N_Vector, SUNMatrix jac, void* user_data, N_Vector, N_Vector,
                      N_Vector) {
  const auto& J = static_cast<RhsAdapter*>(user_data)->system->implicit_operator();
  if (SUNSparseMatrix_NNZ(jac) < static_cast<sunindextype>(J.nnz())) return -1;
  sunindextype* colptr = SUNSparseMatrix_IndexPointers(jac);
  sunindextype* rowidx = SUNSparseMatrix_IndexValues(jac);
  double* data = SUNSparseMatrix_Data(jac);
  for (int c = 0; c <= J.cols; ++c) colptr[c] = J.col_ptr[c];
  std::copy(J.row_index.begin(), J.row_index.end(), rowidx);
  std::copy(J.values.begin(), J.values.end(), data);
  return 0;
}

}  // namespace wtsim::solver
