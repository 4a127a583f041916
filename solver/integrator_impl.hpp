#pragma once
// Internal: the concrete integrators behind make_integrator().
#include "solver/integrator.hpp"
#include "solver/parallel_vector_ops.hpp"
#include "solver/rhs_adapter.hpp"
#include "solver/sundials_handles.hpp"

namespace wtsim::solver::detail {

/// Shared pieces: context, state vector, adapter, and the sparse J + KLU solver.
struct SundialsCommon {
  ContextPtr context;
  VectorPtr state;
  RhsAdapter adapter;
  MatrixPtr jacobian;
  LinearSolverPtr linear_solver;
  double t = 0.0;

  SundialsCommon(system::FirstOrderSystem& system, double t0, std::span<const double> y0);
  void make_sparse_linear_solver();
  /// The per-component absolute tolerances of o (solver/absolute_tolerances.hpp) as a vector,
  /// or null when one scalar applies to every component (o.absolute_tolerance_rate = 0).
  [[nodiscard]] VectorPtr absolute_tolerance_vector(const IntegratorOptions& o);
  /// Turns a SUNDIALS return flag into an exception (rethrowing a stored callback error first).
  void check(int flag, const char* call);
  /// After a root return: appends the crossings reported in roots_found (+1 rising, −1 falling).
  void record_events(std::vector<Event>* events) const;
  std::vector<int> roots_found;  ///< sized event_count(); filled by XGetRootInfo
};

std::unique_ptr<Integrator> make_arkode_imex(system::FirstOrderSystem&, const IntegratorOptions&, double,
                                             std::span<const double>);
std::unique_ptr<Integrator> make_arkode_erk(system::FirstOrderSystem&, const IntegratorOptions&, double,
                                            std::span<const double>);
std::unique_ptr<Integrator> make_cvode(system::FirstOrderSystem&, const IntegratorOptions&, double,
                                       std::span<const double>);

}  // namespace wtsim::solver::detail
