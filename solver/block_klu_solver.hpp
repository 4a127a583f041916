#pragma once
/// Direct solver for I − γJ: one KLU factorisation per independent diagonal block of J (rails,
/// wheelset; solver/diagonal_blocks.hpp), the blocks of each half solved on one thread of the
/// model's fork–join. A SUNDIALS matrix-based linear solver (the integrator forms I − γJ in the
/// sparse matrix it passes to setup), used by ARKODE's IMEX method and CVODE's BDF.
///
/// Per block: symbolic analysis once (the pattern is constant), numeric factorisation at the
/// first setup, refactorisation with the same pivot order afterwards (checked by the reciprocal
/// condition estimate, refactored from scratch if it drops), as SUNDIALS' own KLU solver does.
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

#include "model/core/fork_join.hpp"

namespace wtsim::solver::detail {

/// fork_join may be nullptr (serial). Returns nullptr on allocation failure.
SUNLinearSolver make_block_klu_solver(SUNContext context, core::ForkJoin* fork_join);

}  // namespace wtsim::solver::detail
