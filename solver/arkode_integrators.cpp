// ARKODE integrators: ARKStep IMEX (J implicit with KLU, f_E explicit) and ERKStep.
#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_erkstep.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "solver/erk_tables.hpp"
#include "solver/integrator_impl.hpp"
#include "solver/low_rank_update.hpp"

namespace wtsim::solver::detail {
namespace {

/// Adds the event counters of `more` to `total` (not last_step): ARKODE's counters restart at
/// every reset, the run reports the sum.
void add_counters(SolverStatistics& total, const SolverStatistics& more) {
  total.steps += more.steps;
  total.error_test_failures += more.error_test_failures;
  total.explicit_rhs_evals += more.explicit_rhs_evals;
  total.implicit_rhs_evals += more.implicit_rhs_evals;
  total.jacobian_evals += more.jacobian_evals;
  total.linear_setups += more.linear_setups;
  total.nonlinear_iterations += more.nonlinear_iterations;
  total.nonlinear_convergence_failures += more.nonlinear_convergence_failures;
}

// The IMEX pairs Debian's SUNDIALS 6.4 ships (ARK*L2SA: ESDIRK with constant diagonal, so one
// factorisation of I − γJ serves every implicit stage of a step).
struct ImexPair {
  const char* name;
  const char* dirk;
  const char* erk;
};
constexpr std::array<ImexPair, 4> imex_pairs = {{
    {"ARK324L2SA", "ARKODE_ARK324L2SA_DIRK_4_2_3", "ARKODE_ARK324L2SA_ERK_4_2_3"},
    {"ARK436L2SA", "ARKODE_ARK436L2SA_DIRK_6_3_4", "ARKODE_ARK436L2SA_ERK_6_3_4"},
    {"ARK437L2SA", "ARKODE_ARK437L2SA_DIRK_7_3_4", "ARKODE_ARK437L2SA_ERK_7_3_4"},
    {"ARK548L2SA", "ARKODE_ARK548L2SA_DIRK_8_4_5", "ARKODE_ARK548L2SA_ERK_8_4_5"},
}};
constexpr std::array<const char*, 9> erk_tables = {
    "HEUN_EULER_2_1_2", "BOGACKI_SHAMPINE_4_2_3", "ZONNEVELD_5_3_4", "ARK436L2SA_ERK_6_3_4", "CASH_KARP_6_4_5",
    "DORMAND_PRINCE_7_4_5", "VERNER_8_5_6", "FEHLBERG_13_7_8", "FEHLBERG_6_4_5"};

std::string joined_erk_names() {
  std::string s;
  for (const char* n : erk_tables) s += (s.empty() ? "" : ", ") + std::string(n);
  for (const ButcherTableau& t : user_erk_tables()) s += ", " + t.name;
  return s;
}

/// ARKStep's and ERKStep's controller setters (the same ARKODE adaptivity module behind both).
struct ControllerCalls {
  int (*method)(void*, int, int, int, compat::real*);
  int (*safety)(void*, compat::real);
  int (*bias)(void*, compat::real);
  int (*growth)(void*, compat::real);
  int (*bounds)(void*, compat::real, compat::real);
  /// SUNDIALS 6.4's own error bias of the module (measured: with it set explicitly the adaptive
  /// runs are bitwise those of the default; ERKStep's differs from ARKStep's)
  double default_error_bias;
};
constexpr ControllerCalls arkstep_controller{ARKStepSetAdaptivityMethod, ARKStepSetSafetyFactor, ARKStepSetErrorBias,
                                             ARKStepSetMaxGrowth, ARKStepSetFixedStepBounds, 1.5};
constexpr ControllerCalls erkstep_controller{ERKStepSetAdaptivityMethod, ERKStepSetSafetyFactor, ERKStepSetErrorBias,
                                             ERKStepSetMaxGrowth, ERKStepSetFixedStepBounds, 1.2};

/// Every controller setting given explicitly (IntegratorOptions::step_control), so results do
/// not change with SUNDIALS' defaults. ARKODE replaces out-of-range values silently by its
/// defaults, so make_integrator() has checked them already. pq = 0: the exponents use the
/// embedding's order p (the estimate is of the order-p solution's local error).
void configure_controller(SundialsCommon& c, void* m, const ControllerCalls& f, const StepControl& s) {
  c.check(f.method(m, int(s.controller), 1, 0, nullptr), "SetAdaptivityMethod");
  c.check(f.safety(m, s.safety_factor), "SetSafetyFactor");
  c.check(f.bias(m, s.error_bias > 0.0 ? s.error_bias : f.default_error_bias), "SetErrorBias");
  c.check(f.growth(m, s.max_growth), "SetMaxGrowth");
  c.check(f.bounds(m, s.hold_lower, s.hold_upper), "SetFixedStepBounds");
}

/// A table of solver/erk_tables.hpp given to ERKStep (which keeps its own copy).
void set_user_table(SundialsCommon& c, void* m, const ButcherTableau& t) {
  std::vector<compat::real> A(t.a.begin(), t.a.end()), b(t.b.begin(), t.b.end()), d(t.d.begin(), t.d.end()),
      cc(t.c.begin(), t.c.end());
  ARKodeButcherTable B = ARKodeButcherTable_Create(t.stages, t.order, t.embedded_order, cc.data(), A.data(), b.data(), d.data());
  if (!B) throw std::runtime_error("ARKodeButcherTable_Create failed for " + t.name);
  const int flag = ERKStepSetTable(m, B);
  ARKodeButcherTable_Free(B);
  c.check(flag, "ERKStepSetTable");
}

class ArkImexIntegrator final : public Integrator {
 public:
  ArkImexIntegrator(system::FirstOrderSystem& sys, const IntegratorOptions& o, double t0, std::span<const double> y0)
      : c_(sys, t0, y0) {
    const auto pair = std::find_if(imex_pairs.begin(), imex_pairs.end(),
                                   [&](const ImexPair& p) { return o.table == p.name; });
    if (pair == imex_pairs.end())
      throw std::invalid_argument("unknown IMEX table '" + o.table +
                                  "' (expected ARK324L2SA, ARK436L2SA, ARK437L2SA or ARK548L2SA)");
    mem_.reset(ARKStepCreate(explicit_part, implicit_part, t0, c_.state.get(), c_.context.get()));
    if (!mem_) throw std::runtime_error("ARKStepCreate failed");
    void* m = mem_.get();
    c_.check(ARKStepSetUserData(m, &c_.adapter), "ARKStepSetUserData");
    c_.check(ARKStepSetErrHandlerFn(m, keep_solver_message, &c_.adapter), "ARKStepSetErrHandlerFn");
    c_.check(ARKStepSetTableName(m, pair->dirk, pair->erk), "ARKStepSetTableName");
    c_.make_sparse_linear_solver();
    if (o.implicit_linearisation) {
      // I − γ(J + L): the factorisation of I − γJ with a low-rank update for L = U Wᵀ; γ is the
      // one ARKODE formed the matrix with (queried at each setup).
      SUNLinearSolver wrapped = make_low_rank_update_solver(
          c_.context.get(), c_.linear_solver.release(), &c_.adapter.linearised,
          [m] {
            compat::real gamma = 0.0;
            ARKStepGetCurrentGamma(m, &gamma);
            return double(gamma);
          },
          c_.state.get());
      if (!wrapped) throw std::runtime_error("could not create the low-rank update linear solver");
      c_.linear_solver.reset(wrapped);
      implicit_linearisation_ = true;
    }
    c_.check(ARKStepSetLinearSolver(m, c_.linear_solver.get(), c_.jacobian.get()), "ARKStepSetLinearSolver");
    c_.check(ARKStepSetJacFn(m, constant_jacobian), "ARKStepSetJacFn");
    c_.check(ARKStepSetLinear(m, 0), "ARKStepSetLinear");  // 0: J does not depend on time
    // The implicit part is linear and solved exactly in one Newton iteration, so f_I at a stage
    // follows from the stage equation instead of another J·z product (one product per stage less).
    c_.check(ARKStepSetDeduceImplicitRhs(m, SUNTRUE), "ARKStepSetDeduceImplicitRhs");
    // ARKStepSetLinear makes every change of γ = h·a_ii beyond 100 round-offs refactor I − γJ.
    // Fixed steps that land on the output grid differ from h by ulp(t) (relative 1e-13 at
    // t ≈ 0.1 s), which then refactored on almost every step; a stale γ off by 1e-8 costs a
    // relative error of that order in one linear solve, far below the step's truncation error.
    c_.check(ARKStepSetDeltaGammaMax(m, 1e-8), "ARKStepSetDeltaGammaMax");
    if (sys.event_count() > 0) c_.check(ARKStepRootInit(m, sys.event_count(), event_functions), "ARKStepRootInit");
    configure_steps(o);
  }

  void advance_to(double tout, std::span<double> y, std::vector<Event>* events) override {
    if (implicit_linearisation_) refresh_linearisation();
    if (fixed_step_ > 0.0) {
      // Fixed steps land on the output time (no interpolation error of lower order than the
      // method); the step before tout is shortened if tout is off the step grid.
      c_.check(ARKStepSetStopTime(mem_.get(), tout), "ARKStepSetStopTime");
    }
    for (;;) {  // a located event returns early: record it and go on to tout
      const VectorOpsScope vector_ops(c_.adapter.system->fork_join());
      const int flag = ARKStepEvolve(mem_.get(), tout, c_.state.get(), &c_.t, ARK_NORMAL);
      c_.check(flag, "ARKStepEvolve");
      if (flag != ARK_ROOT_RETURN) break;
      ARKStepGetRootInfo(mem_.get(), c_.roots_found.data());
      c_.record_events(events);
    }
    if (fixed_step_ > 0.0) c_.check(ARKStepSetFixedStep(mem_.get(), fixed_step_), "ARKStepSetFixedStep");
    std::memcpy(y.data(), N_VGetArrayPointer(c_.state.get()), y.size() * sizeof(double));
    c_.adapter.check_state(y.data(), c_.t);
  }

  [[nodiscard]] SolverStatistics statistics() const override {
    SolverStatistics s = counted_before_reset_;
    const SolverStatistics now = current_statistics();
    add_counters(s, now);
    s.last_step = now.last_step;
    return s;
  }

 private:
  /// The counters of ARKODE since its creation or last reset.
  [[nodiscard]] SolverStatistics current_statistics() const {
    SolverStatistics s;
    void* m = mem_.get();
    ARKStepGetNumSteps(m, &s.steps);
    ARKStepGetNumErrTestFails(m, &s.error_test_failures);
    ARKStepGetNumRhsEvals(m, &s.explicit_rhs_evals, &s.implicit_rhs_evals);
    ARKStepGetNumJacEvals(m, &s.jacobian_evals);
    ARKStepGetNumLinSolvSetups(m, &s.linear_setups);
    ARKStepGetNumNonlinSolvIters(m, &s.nonlinear_iterations);
    ARKStepGetNumNonlinSolvConvFails(m, &s.nonlinear_convergence_failures);
    ARKStepGetLastStep(m, &s.last_step);
    return s;
  }

 public:
  [[nodiscard]] double current_step() const override {
    double h = 0.0;
    ARKStepGetCurrentStep(mem_.get(), &h);
    return h;
  }

 private:
  /// New L at the current (t, y). ARKODE reuses the last stage's f_E and f_I as the first stage
  /// of the next step (c_s = 1), which would mix two splittings within one step; a reset makes it
  /// evaluate both again with the new L (the step size carries over; the counters are kept here).
  void refresh_linearisation() {
    void* m = mem_.get();
    const double* y = N_VGetArrayPointer(c_.state.get());
    if (!c_.adapter.system->linearise_explicit_part(c_.t, y, c_.adapter.linearised)) {
      c_.adapter.linearised.clear();  // the model has no such part: plain IMEX, no resets
      implicit_linearisation_ = false;
      return;
    }
    low_rank_changed(c_.linear_solver.get());
    if (!started_) {
      started_ = true;
      return;
    }
    const SolverStatistics now = current_statistics(), before = counted_before_reset_;
    const double h = current_step();
    add_counters(counted_before_reset_, now);
    if (fixed_step_ > 0.0) {
      c_.check(ARKStepSetFixedStep(m, fixed_step_), "ARKStepSetFixedStep");
    } else if (h > 0.0) {
      c_.check(ARKStepSetInitStep(m, h), "ARKStepSetInitStep");
    }
    c_.check(ARKStepReset(m, c_.t, c_.state.get()), "ARKStepReset");
    long steps_after = 0;
    ARKStepGetNumSteps(m, &steps_after);
    if (steps_after != 0) counted_before_reset_ = before;  // this SUNDIALS keeps its counters
  }

  void configure_steps(const IntegratorOptions& o) {
    void* m = mem_.get();
    c_.check(ARKStepSetMaxNumSteps(m, o.max_steps_per_output), "ARKStepSetMaxNumSteps");
    if (o.fixed_step) {
      fixed_step_ = o.step;
      c_.check(ARKStepSetFixedStep(m, o.step), "ARKStepSetFixedStep");
      return;
    }
    // Dense output between steps (IntegratorOptions::dense_output says what each choice costs).
    if (o.dense_output == DenseOutput::lagrange)
      c_.check(ARKStepSetInterpolantType(m, ARK_INTERP_LAGRANGE), "ARKStepSetInterpolantType");
    c_.check(ARKStepSetInterpolantDegree(m, o.dense_output_degree), "ARKStepSetInterpolantDegree");
    if (const VectorPtr atol = c_.absolute_tolerance_vector(o))
      c_.check(ARKStepSVtolerances(m, o.relative_tolerance, atol.get()), "ARKStepSVtolerances");  // copied
    else
      c_.check(ARKStepSStolerances(m, o.relative_tolerance, o.absolute_tolerance), "ARKStepSStolerances");
    configure_controller(c_, m, arkstep_controller, o.step_control);
    if (o.step > 0.0) c_.check(ARKStepSetInitStep(m, o.step), "ARKStepSetInitStep");
    if (o.max_step > 0.0) c_.check(ARKStepSetMaxStep(m, o.max_step), "ARKStepSetMaxStep");
  }

  SundialsCommon c_;
  double fixed_step_ = 0.0;  ///< s, 0 = adaptive
  bool implicit_linearisation_ = false;
  bool started_ = false;
  SolverStatistics counted_before_reset_;  ///< ARKODE's counters up to its last reset
  ArkStepPtr mem_;
};

class ErkIntegrator final : public Integrator {
 public:
  ErkIntegrator(system::FirstOrderSystem& sys, const IntegratorOptions& o, double t0, std::span<const double> y0)
      : c_(sys, t0, y0) {
    const ButcherTableau* user_table = find_user_erk_table(o.table);
    if (!user_table && std::find(erk_tables.begin(), erk_tables.end(), o.table) == erk_tables.end())
      throw std::invalid_argument("unknown ERK table '" + o.table + "' (expected one of " + joined_erk_names() + ")");
    mem_.reset(ERKStepCreate(full_rhs, t0, c_.state.get(), c_.context.get()));
    if (!mem_) throw std::runtime_error("ERKStepCreate failed");
    void* m = mem_.get();
    c_.check(ERKStepSetUserData(m, &c_.adapter), "ERKStepSetUserData");
    c_.check(ERKStepSetErrHandlerFn(m, keep_solver_message, &c_.adapter), "ERKStepSetErrHandlerFn");
    if (user_table)
      set_user_table(c_, m, *user_table);
    else
      c_.check(ERKStepSetTableName(m, ("ARKODE_" + o.table).c_str()), "ERKStepSetTableName");
    c_.check(ERKStepSetMaxNumSteps(m, o.max_steps_per_output), "ERKStepSetMaxNumSteps");
    if (sys.event_count() > 0) c_.check(ERKStepRootInit(m, sys.event_count(), event_functions), "ERKStepRootInit");
    if (o.fixed_step) {
      fixed_step_ = o.step;
      c_.check(ERKStepSetFixedStep(m, o.step), "ERKStepSetFixedStep");
    } else {
      if (o.dense_output == DenseOutput::lagrange)
        c_.check(ERKStepSetInterpolantType(m, ARK_INTERP_LAGRANGE), "ERKStepSetInterpolantType");
      c_.check(ERKStepSetInterpolantDegree(m, o.dense_output_degree), "ERKStepSetInterpolantDegree");
      if (const VectorPtr atol = c_.absolute_tolerance_vector(o))
        c_.check(ERKStepSVtolerances(m, o.relative_tolerance, atol.get()), "ERKStepSVtolerances");  // copied
      else
        c_.check(ERKStepSStolerances(m, o.relative_tolerance, o.absolute_tolerance), "ERKStepSStolerances");
      configure_controller(c_, m, erkstep_controller, o.step_control);
      if (o.step > 0.0) c_.check(ERKStepSetInitStep(m, o.step), "ERKStepSetInitStep");
      if (o.max_step > 0.0) c_.check(ERKStepSetMaxStep(m, o.max_step), "ERKStepSetMaxStep");
    }
  }

  void advance_to(double tout, std::span<double> y, std::vector<Event>* events) override {
    if (fixed_step_ > 0.0) c_.check(ERKStepSetStopTime(mem_.get(), tout), "ERKStepSetStopTime");
    for (;;) {
      const VectorOpsScope vector_ops(c_.adapter.system->fork_join());
      const int flag = ERKStepEvolve(mem_.get(), tout, c_.state.get(), &c_.t, ARK_NORMAL);
      c_.check(flag, "ERKStepEvolve");
      if (flag != ARK_ROOT_RETURN) break;
      ERKStepGetRootInfo(mem_.get(), c_.roots_found.data());
      c_.record_events(events);
    }
    if (fixed_step_ > 0.0) c_.check(ERKStepSetFixedStep(mem_.get(), fixed_step_), "ERKStepSetFixedStep");
    std::memcpy(y.data(), N_VGetArrayPointer(c_.state.get()), y.size() * sizeof(double));
    c_.adapter.check_state(y.data(), c_.t);
  }

  [[nodiscard]] SolverStatistics statistics() const override {
    SolverStatistics s;
    void* m = mem_.get();
    ERKStepGetNumSteps(m, &s.steps);
    ERKStepGetNumErrTestFails(m, &s.error_test_failures);
    ERKStepGetNumRhsEvals(m, &s.explicit_rhs_evals);
    ERKStepGetLastStep(m, &s.last_step);
    return s;
  }
  [[nodiscard]] double current_step() const override {
    double h = 0.0;
    ERKStepGetCurrentStep(mem_.get(), &h);
    return h;
  }

 private:
  SundialsCommon c_;
  double fixed_step_ = 0.0;  ///< s, 0 = adaptive
  ErkStepPtr mem_;
};

}  // namespace

std::unique_ptr<Integrator> make_arkode_imex(system::FirstOrderSystem& s, const IntegratorOptions& o, double t0,
                                             std::span<const double> y0) {
  return std::make_unique<ArkImexIntegrator>(s, o, t0, y0);
}
std::unique_ptr<Integrator> make_arkode_erk(system::FirstOrderSystem& s, const IntegratorOptions& o, double t0,
                                            std::span<const double> y0) {
  return std::make_unique<ErkIntegrator>(s, o, t0, y0);
}

}  // namespace wtsim::solver::detail
