#pragma once
/// Time integrators for a wtsim::system::FirstOrderSystem (ẏ = J y + f_E(t, y)):
///  - imex-ark: ARKODE ARKStep, J implicit (SUNSparseMatrix + KLU, ARKStepSetLinear(mem, 0):
///    the flag means "time-dependent", 0 = constant), f_E explicit;
///  - erk: ARKODE ERKStep on the full right-hand side;
///  - cvode-bdf: CVODE BDF, Newton with KLU on J (f_E's Jacobian is not included: modified
///    Newton, fine while the explicit forces are not the stiffest part);
///  - cvode-adams: CVODE Adams–Moulton with fixed-point iteration (non-stiff problems).
/// Butcher tables and the step controller are always set explicitly, so results do not change
/// with SUNDIALS' defaults.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "model/system/first_order_system.hpp"

namespace wtsim::solver {

enum class Method { imex_ark, erk, cvode_bdf, cvode_adams };

/// How ARKODE's adaptive steps produce the state at an output time between two steps.
/// Hermite: from y and f at both ends of the step; degree 4 adds f evaluations at interior points
/// of the step for every output time (SUNDIALS 6.4, measured: 1 per output time on a system
/// without event functions, 2 on the coupled model; ARKODE caps the degree at the method's
/// order − 1, so 5 is 4 for Dormand–Prince), degree ≤ 3 none (f at the step's end is the FSAL
/// stage or the next step's first stage). Lagrange: a polynomial through the last degree + 1 step
/// ends, no f evaluations (less accurate over unequal steps).
enum class DenseOutput { hermite, lagrange };

/// ARKODE's step-size controllers (SUNDIALS 6.4 ARK/ERKStepSetAdaptivityMethod 0 … 5, each with
/// its default parameters): PID (k1 0.58, k2 0.21, k3 0.1), PI (0.8, 0.31), I (1), explicit
/// Gustafsson (0.367, 0.268), implicit Gustafsson (0.98, 0.95), ImEx Gustafsson (both).
enum class StepController { pid, pi, i, explicit_gustafsson, implicit_gustafsson, imex_gustafsson };

/// How adaptive ARKODE steps follow the error estimate ε (the WRMS norm of the embedded local
/// error, × error_bias): h_new = safety_factor · h · ε^(−k1/p) … (controller), capped at
/// max_growth · h; kept at h while h_new / h ∈ [hold_lower, hold_upper]. The defaults are
/// ARKODE's (set explicitly, so results do not move with SUNDIALS' defaults).
struct StepControl {
  StepController controller = StepController::pid;
  double safety_factor = 0.96;  ///< in (0, 1)
  /// ≥ 1, or 0: the method's own SUNDIALS 6.4 default (ERKStep 1.2, ARKStep 1.5), set
  /// explicitly. ε·bias at (rtol, atol) is exactly ε at (rtol, atol)/bias.
  double error_bias = 0.0;
  double max_growth = 20.0;     ///< > 1, largest h_new / h after an accepted step (ARKODE's 20)
  double hold_lower = 1.0;      ///< ≤ 1
  double hold_upper = 1.5;      ///< ≥ 1
};

struct IntegratorOptions {
  Method method = Method::imex_ark;
  /// imex-ark: ARK2, ARK324L2SA, ARK436L2SA, ARK437L2SA, ARK548L2SA, ARK548L2SAb;
  /// erk: HEUN_EULER_2_1_2, BOGACKI_SHAMPINE_4_2_3, ZONNEVELD_5_3_4, CASH_KARP_6_4_5,
  /// DORMAND_PRINCE_7_4_5, VERNER_8_5_6, FEHLBERG_13_7_8 (ARKODE table names without prefix),
  /// and the user tables of solver/erk_tables.hpp (TSITOURAS_7_4_5, BOGACKI_SHAMPINE_8_4_5).
  std::string table = "ARK436L2SA";
  bool fixed_step = false;
  double step = 1e-5;          ///< s, fixed step (fixed_step) or initial step (0 = estimate)
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-10;         ///< on displacement-type states (m, rad, modal m kg^0.5)
  /// on rate-type states (m s-1, rad s-1, modal m kg^0.5 s-1: q̇ of modes, sleeper velocities,
  /// wheelset rates; solver/absolute_tolerances.hpp); 0 = absolute_tolerance
  double absolute_tolerance_rate = 0.0;
  /// adaptive ARKODE steps only (fixed steps land on the output times; CVODE interpolates its
  /// own Nordsieck history)
  DenseOutput dense_output = DenseOutput::hermite;
  int dense_output_degree = 3;  ///< 0 … 5
  double max_step = 0.0;       ///< s, 0 = unlimited
  StepControl step_control;    ///< adaptive ARKODE steps only
  long max_steps_per_output = 100000;
  /// imex-ark: integrate the system's linearised explicit part (the contact stiffness and creep
  /// damping) implicitly, as a low-rank update of the factorisation of I − γJ
  /// (solver/low_rank_update.hpp), refreshed at every output time; same right-hand side.
  bool implicit_linearisation = false;
};

struct SolverStatistics {
  long steps = 0;
  long error_test_failures = 0;
  long explicit_rhs_evals = 0;
  long implicit_rhs_evals = 0;
  long jacobian_evals = 0;
  long linear_setups = 0;
  long nonlinear_iterations = 0;
  long nonlinear_convergence_failures = 0;
  double last_step = 0.0;
  /// "nst=… netf=… nfe=… nfi=… nje=… nsetups=… nni=… ncfn=… hlast=…"
  [[nodiscard]] std::string summary() const;
};

/// What went wrong, for messages that name the case keys controlling it.
enum class IntegrationFailure {
  other,
  non_finite,          ///< NaN/Inf in the state or right-hand side
  too_much_work,       ///< more than max_steps_per_output internal steps to the next output
  too_much_accuracy,   ///< tolerances below what double precision can deliver
  error_test,          ///< repeated error-test failures (step at its minimum)
  convergence,         ///< repeated nonlinear/linear solver convergence failures
};

/// Integration failed (solver error, NaN/Inf in the state or right-hand side).
class IntegrationError : public std::runtime_error {
 public:
  IntegrationError(const std::string& what, double time, IntegrationFailure kind = IntegrationFailure::other)
      : std::runtime_error(what), time_(time), kind_(kind) {}
  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] IntegrationFailure kind() const { return kind_; }

 private:
  double time_;
  IntegrationFailure kind_;
};

/// A located sign change of one of the system's event functions.
struct Event {
  double time;   ///< s
  int index;     ///< which event function
  bool rising;   ///< g went from negative to positive
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  /// Advances to tout and writes y(tout) (dense output between internal steps). Sign changes of
  /// the system's event functions on the way are located and appended to `events` (if given);
  /// integration continues through them.
  virtual void advance_to(double tout, std::span<double> y, std::vector<Event>* events = nullptr) = 0;
  [[nodiscard]] virtual SolverStatistics statistics() const = 0;
  [[nodiscard]] virtual double current_step() const = 0;
};

/// Creates the integrator selected by options, initialised at (t0, y0). Invalid option
/// combinations throw std::invalid_argument with a user-facing message.
std::unique_ptr<Integrator> make_integrator(system::FirstOrderSystem& system, const IntegratorOptions& options,
                                            double t0, std::span<const double> y0);

Method parse_method(const std::string& name);  ///< "imex-ark" | "erk" | "cvode-bdf" | "cvode-adams"
std::string method_name(Method m);
/// "pid" | "pi" | "i" | "explicit-gustafsson" | "implicit-gustafsson" | "imex-gustafsson"
StepController parse_step_controller(const std::string& name);
std::string step_controller_name(StepController c);

}  // namespace wtsim::solver
