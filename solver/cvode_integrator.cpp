// CVODE integrators: BDF with Newton + KLU on the constant operator J, or Adams–Moulton with
// fixed-point iteration. CVODE is variable-order/variable-step only (no fixed-step mode).
#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cstring>
#include <stdexcept>

#include "solver/integrator_impl.hpp"

namespace wtsim::solver::detail {
namespace {

class CvodeIntegrator final : public Integrator {
 public:
  CvodeIntegrator(system::FirstOrderSystem& sys, const IntegratorOptions& o, double t0, std::span<const double> y0)
      : c_(sys, t0, y0), bdf_(o.method == Method::cvode_bdf) {
    if (o.fixed_step)
      throw std::invalid_argument(
          "CVODE is a variable-order, variable-step integrator: fixed steps are not available "
          "(use solver.method = \"imex-ark\" or \"erk\" for fixed-step runs)");
    mem_.reset(CVodeCreate(bdf_ ? CV_BDF : CV_ADAMS, c_.context.get()));
    if (!mem_) throw std::runtime_error("CVodeCreate failed");
    void* m = mem_.get();
    c_.check(CVodeInit(m, full_rhs, t0, c_.state.get()), "CVodeInit");
    c_.check(CVodeSetUserData(m, &c_.adapter), "CVodeSetUserData");
    c_.check(CVodeSetErrHandlerFn(m, keep_solver_message, &c_.adapter), "CVodeSetErrHandlerFn");
    if (const VectorPtr atol = c_.absolute_tolerance_vector(o))
      c_.check(CVodeSVtolerances(m, o.relative_tolerance, atol.get()), "CVodeSVtolerances");  // copied
    else
      c_.check(CVodeSStolerances(m, o.relative_tolerance, o.absolute_tolerance), "CVodeSStolerances");
    c_.check(CVodeSetMaxNumSteps(m, o.max_steps_per_output), "CVodeSetMaxNumSteps");
    if (sys.event_count() > 0) c_.check(CVodeRootInit(m, sys.event_count(), event_functions), "CVodeRootInit");
    if (o.step > 0.0) c_.check(CVodeSetInitStep(m, o.step), "CVodeSetInitStep");
    if (o.max_step > 0.0) c_.check(CVodeSetMaxStep(m, o.max_step), "CVodeSetMaxStep");
    if (bdf_) {
      c_.make_sparse_linear_solver();
      c_.check(CVodeSetLinearSolver(m, c_.linear_solver.get(), c_.jacobian.get()), "CVodeSetLinearSolver");
      c_.check(CVodeSetJacFn(m, constant_jacobian), "CVodeSetJacFn");
    } else {
      fixed_point_.reset(SUNNonlinSol_FixedPoint(c_.state.get(), 0, c_.context.get()));
      c_.check(CVodeSetNonlinearSolver(m, fixed_point_.get()), "CVodeSetNonlinearSolver");
    }
  }

  void advance_to(double tout, std::span<double> y, std::vector<Event>* events) override {
    for (;;) {
      const VectorOpsScope vector_ops(c_.adapter.system->fork_join());
      const int flag = CVode(mem_.get(), tout, c_.state.get(), &c_.t, CV_NORMAL);
      c_.check(flag, "CVode");
      if (flag != CV_ROOT_RETURN) break;
      CVodeGetRootInfo(mem_.get(), c_.roots_found.data());
      c_.record_events(events);
    }
    std::memcpy(y.data(), N_VGetArrayPointer(c_.state.get()), y.size() * sizeof(double));
    c_.adapter.check_state(y.data(), c_.t);
  }

  [[nodiscard]] SolverStatistics statistics() const override {
    SolverStatistics s;
    void* m = mem_.get();
    CVodeGetNumSteps(m, &s.steps);
    CVodeGetNumErrTestFails(m, &s.error_test_failures);
    CVodeGetNumRhsEvals(m, &s.explicit_rhs_evals);
    CVodeGetNumLinSolvSetups(m, &s.linear_setups);
    CVodeGetNumNonlinSolvIters(m, &s.nonlinear_iterations);
    CVodeGetNumNonlinSolvConvFails(m, &s.nonlinear_convergence_failures);
    if (bdf_) CVodeGetNumJacEvals(m, &s.jacobian_evals);
    CVodeGetLastStep(m, &s.last_step);
    return s;
  }
  [[nodiscard]] double current_step() const override {
    double h = 0.0;
    CVodeGetCurrentStep(mem_.get(), &h);
    return h;
  }

 private:
  SundialsCommon c_;
  bool bdf_;
  NonlinearSolverPtr fixed_point_;
  CvodePtr mem_;
};

}  // namespace

std::unique_ptr<Integrator> make_cvode(system::FirstOrderSystem& s, const IntegratorOptions& o, double t0,
                                       std::span<const double> y0) {
  return std::make_unique<CvodeIntegrator>(s, o, t0, y0);
}

}  // namespace wtsim::solver::detail
