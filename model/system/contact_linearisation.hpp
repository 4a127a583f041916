#pragma once
/// The stiff linear part of the wheel–rail contact forces as a low-rank operator on the state
/// (for the IMEX integrator's implicit side; first_order_system.hpp, solver/low_rank_update.hpp).
///
/// Why: the explicit contact forces limit the step by stability, not accuracy — the normal
/// contact stiffness k_N = dN/dδ (≈ 1–2e9 N/m) and the creep damping ≈ G c² C_ij / V
/// (≈ 5e5 N s/m laterally) act on the light rail section (docs/performance.md).
///
/// Linearisation at the contact state of an evaluation (WheelRailCoupling::linearise_force):
/// the force on the wheel F(u, v), u = u_w − u_r and v = v_w − v_r the relative displacement and
/// velocity of the contact points, gives K = ∂F/∂u and C = ∂F/∂v (3 × 3, forward differences of
/// the contact solve at fixed geometry: one perturbation of δ — ∂δ/∂u = −nᵀ — and three of v).
/// With M = [P_w, −Φ_r] (3 × (wheelset + rail modes): the wheel's modal displacement map at the
/// contact point and the rail's at its contact point, so u = M q) the linear force is
///   dF = K M q + C M q̇,  generalized accelerations Mᵀ dF on the wheelset and rail rows
/// (unit modal masses), i.e. L = U Wᵀ with U = Mᵀ on the q̇ rows and Wᵀ = [K M, C M] on the
/// (q, q̇) rows: rank 3 per wheel in contact. Left out (they stay explicit, in f_E − L y): the
/// convective parts of v (Ω ∂P_w/∂θ q, −V ∂Φ_r/∂x q), the motion of the contact point with Δy,
/// and the lateral potential force.
#include <vector>

#include "model/system/low_rank_operator.hpp"
#include "model/system/track_system.hpp"
#include "model/system/wheel_rail_coupling.hpp"

namespace wtsim::system {

/// Appends the rank-3 block of one contact, linearised at its last evaluate(), to L (nothing if
/// the wheel is out of contact). `scratch`: length track.size(), all zero on entry and exit.
void append_contact_operator(WheelRailCoupling& coupling, const TrackSystem& track, int wheelset_dofs,
                             LowRankOperator& L, std::vector<double>& scratch);

}  // namespace wtsim::system
