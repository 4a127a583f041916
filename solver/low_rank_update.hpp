#pragma once
/// Linear solver for (I − γJ) − γ U Wᵀ from one for A = I − γJ: the low-rank update of the
/// constant factorisation by the Sherman–Morrison–Woodbury identity
///   (A − γ U Wᵀ)⁻¹ b = x₀ + Z (I_r − γ Wᵀ Z)⁻¹ γ Wᵀ x₀,   x₀ = A⁻¹ b,  Z = A⁻¹ U,
/// used when the model's stiff linearised explicit part L = U Wᵀ (rank r, e.g. the contact
/// stiffness and creep damping, model/system/contact_linearisation.hpp) is integrated
/// implicitly. A is factored by the inner solver as before (constant pattern, refactored only
/// when γ changes); Z (r inner solves) and the r × r matrix S = I_r − γ Wᵀ Z are recomputed on
/// the first solve after a setup or after L changed — per solve the update costs r dot products,
/// an r × r back-substitution and r vector updates on the rows where Z is non-zero.
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_nvector.h>

#include <functional>

#include "model/system/low_rank_operator.hpp"

namespace wtsim::solver::detail {

/// Takes ownership of `inner`. `low_rank` (owned by the caller, outliving the solver) may change
/// between solves; call low_rank_changed() when it does. `gamma` returns the γ with which the
/// integrator formed A = I − γJ (queried at every setup). Returns nullptr on allocation failure.
SUNLinearSolver make_low_rank_update_solver(SUNContext context, SUNLinearSolver inner,
                                            const system::LowRankOperator* low_rank, std::function<double()> gamma,
                                            N_Vector template_vector);
/// L = U Wᵀ changed: Z and S are recomputed at the next solve.
void low_rank_changed(SUNLinearSolver S);

}  // namespace wtsim::solver::detail
