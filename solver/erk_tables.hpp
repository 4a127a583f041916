#pragma once
/// Explicit Runge–Kutta pairs that Debian's SUNDIALS 6.4 does not ship, given to ARKODE as user
/// Butcher tables (ARKodeButcherTable_Create + ERKStepSetTable). Plain data here (no SUNDIALS),
/// so the order-condition test reads exactly what the integrator is given.
#include <span>
#include <string>
#include <vector>

namespace wtsim::solver {

struct ButcherTableau {
  std::string name;   ///< the solver.erk_table value
  int stages = 0;
  int order = 0;           ///< q of the solution weights b
  int embedded_order = 0;  ///< p of the embedded weights d (the error estimate is h Σ (b − d) k)
  std::vector<double> a;   ///< stages × stages, row-major, strictly lower triangular
  std::vector<double> b, d, c;
};

/// The user tables, by solver.erk_table name (TSITOURAS_7_4_5, BOGACKI_SHAMPINE_8_4_5).
std::span<const ButcherTableau> user_erk_tables();
/// nullptr when `name` is not one of them.
const ButcherTableau* find_user_erk_table(const std::string& name);

}  // namespace wtsim::solver
