#pragma once
/// Static equilibrium of a first-order mechanical system ẏ = J y + f_E(t0, y): the positions x
/// for which every acceleration vanishes with all velocities held at zero (the moving-frame
/// steady state when J carries convective terms). Solved by an inexact Newton method whose
/// linear systems are solved by restarted GMRES on finite-difference Jacobian–vector products
/// (Jacobian-free: the contact and discrete-support forces are only available as functions),
/// right-preconditioned by the diagonal of the Jacobian (or by a caller's approximate inverse of
/// the Jacobian, StaticPreconditioner), with a backtracking line search.
#include <cstddef>
#include <string>
#include <vector>

#include "model/system/first_order_system.hpp"

namespace wtsim::system {

/// An unknown of the static problem and the state index of its acceleration (the row of its
/// velocity). Usually the unknown is a position (its velocity is held at zero); for a coordinate
/// without static stiffness it may be the velocity itself (a steady rate: position = velocity).
struct PositionVelocityPair {
  std::size_t position;
  std::size_t velocity;
};

struct StaticSolveOptions {
  int max_newton_iterations = 40;
  int krylov_dimension = 80;     ///< GMRES restart length
  int max_krylov_iterations = 2000;
  double krylov_tolerance = 1e-8;  ///< relative residual reduction per Newton step
  /// λ added to the preconditioned Jacobian (≈ identity for stiff coordinates), 1
  double regularisation = 1e-7;
  /// Converged when the preconditioned residual (an equivalent displacement, m) is below this.
  double displacement_tolerance = 1e-12;
};

struct StaticSolveReport {
  bool converged = false;
  int newton_iterations = 0;
  long residual_evaluations = 0;
  double initial_residual = 0.0;  ///< m (preconditioned ∞-norm)
  double final_residual = 0.0;    ///< m
  int held_coordinates = 0;       ///< coordinates without static stiffness, held at zero (set by the caller)
  std::string note;               ///< caller's remark appended to the summary (e.g. which start was used)
  [[nodiscard]] std::string summary() const;
};

/// Optional right preconditioner of the Newton steps: an approximate inverse of the Jacobian
/// ∂R/∂x of the residual R (the pairs' accelerations), refreshed at every Newton iterate. With
/// it GMRES solves the same regularised Newton system (∂R/∂x + λ D) Δx = −R to the same
/// tolerance, in fewer iterations; the convergence measure stays the diagonal one.
class StaticPreconditioner {
 public:
  virtual ~StaticPreconditioner() = default;
  /// y: the full state at the Newton iterate (the pairs' unknowns set, other velocities zero)
  virtual void update(double t0, const std::vector<double>& y) = 0;
  /// out ≈ (∂R/∂x)⁻¹ in; in, out: one entry per pair (may alias)
  virtual void solve(const double* in, double* out) const = 0;
};

/// `y` holds the initial guess (velocities must be zero) and receives the solution.
/// `stiffness_diagonal[i]` ≈ −∂(acceleration of pair i)/∂(unknown i) (1/s² for positions, 1/s for
/// rates), signed (a negative moving-frame stiffness is allowed); entries = 0 are
/// replaced by a floor (free or unstiffened coordinates).
StaticSolveReport solve_static_equilibrium(FirstOrderSystem& system, double t0, const std::vector<PositionVelocityPair>& pairs,
                                           const std::vector<double>& stiffness_diagonal, std::vector<double>& y,
                                           const StaticSolveOptions& options = {},
                                           StaticPreconditioner* preconditioner = nullptr);

}  // namespace wtsim::system
