#include "solver/integrator.hpp"

#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "solver/absolute_tolerances.hpp"
#include "solver/block_klu_solver.hpp"
#include "solver/parallel_vector_ops.hpp"
#include "solver/integrator_impl.hpp"

namespace wtsim::solver {

std::string SolverStatistics::summary() const {
  std::ostringstream s;
  s << "nst=" << steps << " netf=" << error_test_failures << " nfe=" << explicit_rhs_evals
    << " nfi=" << implicit_rhs_evals << " nje=" << jacobian_evals << " nsetups=" << linear_setups
    << " nni=" << nonlinear_iterations << " ncfn=" << nonlinear_convergence_failures << " hlast=" << last_step;
  return s.str();
}

Method parse_method(const std::string& name) {
  if (name == "imex-ark") return Method::imex_ark;
  if (name == "erk") return Method::erk;
  if (name == "cvode-bdf") return Method::cvode_bdf;
  if (name == "cvode-adams") return Method::cvode_adams;
  throw std::invalid_argument("unknown integration method '" + name +
                              "' (expected imex-ark, erk, cvode-bdf or cvode-adams)");
}

std::string method_name(Method m) {
  switch (m) {
    case Method::imex_ark: return "imex-ark";
    case Method::erk: return "erk";
    case Method::cvode_bdf: return "cvode-bdf";
    case Method::cvode_adams: return "cvode-adams";
  }
  return "?";
}

StepController parse_step_controller(const std::string& name) {
  for (StepController c : {StepController::pid, StepController::pi, StepController::i,
                           StepController::explicit_gustafsson, StepController::implicit_gustafsson,
                           StepController::imex_gustafsson})
    if (name == step_controller_name(c)) return c;
  throw std::invalid_argument("unknown step controller '" + name +
                              "' (expected pid, pi, i, explicit-gustafsson, implicit-gustafsson or imex-gustafsson)");
}

std::string step_controller_name(StepController c) {
  switch (c) {
    case StepController::pid: return "pid";
    case StepController::pi: return "pi";
    case StepController::i: return "i";
    case StepController::explicit_gustafsson: return "explicit-gustafsson";
    case StepController::implicit_gustafsson: return "implicit-gustafsson";
    case StepController::imex_gustafsson: return "imex-gustafsson";
  }
  return "?";
}

std::unique_ptr<Integrator> make_integrator(system::FirstOrderSystem& system, const IntegratorOptions& options,
                                            double t0, std::span<const double> y0) {
  if (y0.size() != system.size()) throw std::invalid_argument("make_integrator: initial state has the wrong length");
  if (options.fixed_step && !(options.step > 0.0))
    throw std::invalid_argument("fixed-step integration needs a step > 0 s");
  if (!options.fixed_step && !(options.relative_tolerance > 0.0 && options.absolute_tolerance > 0.0))
    throw std::invalid_argument("adaptive integration needs tolerances > 0");
  if (!(options.absolute_tolerance_rate >= 0.0))
    throw std::invalid_argument("the absolute tolerance of the rates must be >= 0 (0: the displacements' one)");
  if (options.dense_output_degree < 0 || options.dense_output_degree > 5)
    throw std::invalid_argument("the dense output degree must be 0 ... 5");
  // ARKODE would replace any of these silently by its default
  const StepControl& sc = options.step_control;
  if (!(sc.safety_factor > 0.0 && sc.safety_factor < 1.0))
    throw std::invalid_argument("the step controller's safety factor must be in (0, 1)");
  if (!(sc.error_bias == 0.0 || sc.error_bias >= 1.0))
    throw std::invalid_argument("the error bias must be >= 1 (or 0: the method's default)");
  if (!(sc.max_growth > 1.0)) throw std::invalid_argument("the largest step growth must be > 1");
  if (!(sc.hold_lower > 0.0 && sc.hold_lower <= 1.0 && sc.hold_upper >= 1.0))
    throw std::invalid_argument("the step hold band [lower, upper] must have 0 < lower <= 1 <= upper");
  switch (options.method) {
    case Method::imex_ark: return detail::make_arkode_imex(system, options, t0, y0);
    case Method::erk: return detail::make_arkode_erk(system, options, t0, y0);
    case Method::cvode_bdf:
    case Method::cvode_adams: return detail::make_cvode(system, options, t0, y0);
  }
  throw std::invalid_argument("make_integrator: unknown method");
}

namespace detail {

SundialsCommon::SundialsCommon(system::FirstOrderSystem& system, double t0, std::span<const double> y0) : t(t0) {
  SUNContext ctx = nullptr;
  if (compat::create_context(&ctx) != 0) throw std::runtime_error("SUNContext_Create failed");
  context.reset(ctx);
  state.reset(N_VNew_Serial(static_cast<sunindextype>(y0.size()), context.get()));
  // Fused vector operations: a stage's linear combination of many vectors is one pass over
  // memory instead of a chain of pairwise sums; all operations split in halves for the model's
  // fork-join (the integrator's vectors are cloned from this one).
  if (state) {
    N_VEnableFusedOps_Serial(state.get(), SUNTRUE);
    install_parallel_vector_ops(state.get());
  }
  std::memcpy(N_VGetArrayPointer(state.get()), y0.data(), y0.size() * sizeof(double));
  adapter.attach(system);
  adapter.check_state(y0.data(), t0);
  roots_found.assign(std::size_t(std::max(0, system.event_count())), 0);
}

void SundialsCommon::make_sparse_linear_solver() {
  const auto& J = adapter.system->implicit_operator();
  const auto n = static_cast<sunindextype>(adapter.system->size());
  if (J.rows != n || J.cols != n) throw std::invalid_argument("implicit operator has the wrong size");
  jacobian.reset(SUNSparseMatrix(n, n, static_cast<sunindextype>(std::max<std::size_t>(J.nnz(), 1)), CSC_MAT,
                                 context.get()));
  // One KLU factorisation per independent block of J (rails, wheelset), solved on both threads.
  linear_solver.reset(make_block_klu_solver(context.get(), adapter.system->fork_join()));
  if (!jacobian || !linear_solver) throw std::runtime_error("could not create the sparse KLU linear solver");
}

VectorPtr SundialsCommon::absolute_tolerance_vector(const IntegratorOptions& o) {
  if (o.absolute_tolerance_rate == 0.0) return {};
  const std::vector<double> atol =
      absolute_tolerances(*adapter.system, o.absolute_tolerance, o.absolute_tolerance_rate);
  VectorPtr v(N_VClone(state.get()));
  if (!v) throw std::runtime_error("could not allocate the absolute tolerance vector");
  std::memcpy(N_VGetArrayPointer(v.get()), atol.data(), atol.size() * sizeof(double));
  return v;
}

void SundialsCommon::record_events(std::vector<Event>* events) const {
  if (!events) return;
  for (std::size_t i = 0; i < roots_found.size(); ++i)
    if (roots_found[i] != 0) events->push_back({t, int(i), roots_found[i] > 0});
}

void SundialsCommon::check(int flag, const char* call) {
  adapter.rethrow_pending();
  if (!adapter.nonfinite.empty()) throw IntegrationError(adapter.nonfinite, t, IntegrationFailure::non_finite);
  if (flag < 0) {
    // ARKODE and CVODE share these codes: -1 too much work, -2 too much accuracy, -3 error
    // test failures, -4 convergence failures (ARK_/CV_ TOO_MUCH_WORK … CONV_FAILURE)
    const IntegrationFailure kind = flag == -1   ? IntegrationFailure::too_much_work
                                    : flag == -2 ? IntegrationFailure::too_much_accuracy
                                    : flag == -3 ? IntegrationFailure::error_test
                                    : flag == -4 ? IntegrationFailure::convergence
                                                 : IntegrationFailure::other;
    throw IntegrationError(std::string(call) + " failed with flag " + std::to_string(flag) + " at t = " +
                               std::to_string(t) + " s" +
                               (adapter.solver_message.empty() ? "" : " (" + adapter.solver_message + ")"),
                           t, kind);
  }
}

}  // namespace detail
}  // namespace wtsim::solver
