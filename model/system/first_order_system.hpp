#pragma once
/// The model–solver boundary (DESIGN.md §4). A model is a first-order system in the state
/// y = [q; q̇] of all its subsystems, split for IMEX integration into
///   ẏ = J y + f_E(t, y)
/// where J (the implicit part) is linear and *constant* — modal stiffness and damping,
/// gyroscopic and convective terms, continuous supports — given once as a CSC matrix with a
/// fixed pattern, and f_E (the explicit part) holds the nonlinear and time-varying forces
/// (contact, discrete supports, excitation, constant loads).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "model/core/fork_join.hpp"
#include "model/system/csc_matrix.hpp"
#include "model/system/low_rank_operator.hpp"

namespace wtsim::system {

/// Thrown by a model from its right-hand side when the step should be retried with a smaller
/// step (e.g. a table lookup slightly out of range during a trial stage); the solver returns a
/// recoverable-error flag to SUNDIALS instead of stopping.
class RecoverableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RowCompressedOperator;  // model/system/row_compressed_operator.hpp

class FirstOrderSystem {
 public:
  virtual ~FirstOrderSystem() = default;
  /// Length of y.
  [[nodiscard]] virtual std::size_t size() const = 0;
  /// Physical name of state component i, e.g. "track.rail_mass.velocity" (used in diagnostics).
  [[nodiscard]] virtual std::string state_name(std::size_t i) const = 0;
  /// J, size() × size(), constant for the whole run.
  [[nodiscard]] virtual const CscMatrix& implicit_operator() const = 0;
  /// Products J·y split J = C + S: C (this, default J) in compressed rows
  /// (RowCompressedOperator), S by add_structured_product — blocks a model applies faster
  /// through their structure than as rows (a continuous support's harmonics). The integrators
  /// factorise J itself.
  [[nodiscard]] virtual const CscMatrix& compressed_implicit_operator() const { return implicit_operator(); }
  /// d += S y for S's pieces whose first row is in [r0, r1). Like RowCompressedOperator::apply_rows,
  /// the range must not cut a connected piece of J. Thread-safe for disjoint ranges. Default: S = 0.
  virtual void add_structured_product(std::int64_t /*r0*/, std::int64_t /*r1*/, const double* /*y*/, double* /*d*/) const {}
  /// Writes f_E(t, y) into ydot (length size()); no allocation.
  virtual void explicit_rhs(double t, const double* y, double* ydot) = 0;

  /// ydot = J y + f_E(t, y) in one pass, for the integrators that need the whole right-hand side
  /// (ERK, CVODE). `rows` is C in compressed rows (RowCompressedOperator::from_csc of
  /// compressed_implicit_operator()); the model adds S y itself. A model whose subsystems are independent in J can apply each one's
  /// rows of J inside the fork that evaluates its explicit part (no zero fill, no second fork).
  /// Returns false (ydot untouched) if the model has no fused form: the integrator then adds J·y
  /// to explicit_rhs. Default: false.
  virtual bool full_rhs(double /*t*/, const double* /*y*/, double* /*ydot*/, const RowCompressedOperator& /*rows*/) {
    return false;
  }
  /// Optional stiff part of f_E linearised at (t, y) as a low-rank operator L (e.g. the contact
  /// stiffness and creep damping): an IMEX integrator may then integrate
  ///   ẏ = (J + L) y + (f_E − L y),
  /// the same right-hand side with L treated implicitly, refreshing L between steps. Returns
  /// false (L untouched) if the model has no such part. Default: none.
  virtual bool linearise_explicit_part(double /*t*/, const double* /*y*/, LowRankOperator& /*L*/) { return false; }

  /// Event functions g_i(t, y) whose sign changes the integrator locates (e.g. the approach
  /// δ of each contact: a fall through zero is a contact loss, a rise a regain). Default: none.
  [[nodiscard]] virtual int event_count() const { return 0; }
  virtual void event_functions(double /*t*/, const double* /*y*/, double* /*g*/) {}
  /// Names of a falling and a rising crossing of g_i, e.g. "contact loss" / "contact regain".
  [[nodiscard]] virtual std::string event_name(int /*i*/, bool /*rising*/) const { return ""; }

  /// The two-way fork–join the model evaluates its right-hand side with; the integrator uses the
  /// same one for its vector operations and the block solves of I − γJ, so a process has one
  /// worker thread. nullptr: the model is serial (the integrator then is too).
  [[nodiscard]] virtual core::ForkJoin* fork_join() { return nullptr; }
};

}  // namespace wtsim::system
