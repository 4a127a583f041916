#pragma once
/// The wheelset part of the static start's stiffness diagonal D (static_equilibrium_solver.hpp):
/// −∂q̈_i/∂q_i of the generalized accelerations the wheel–rail contacts put on the wheelset
/// coordinates, at a state with the velocities held (CoupledModel::stiffness_diagonal).
///
/// A contact reads the wheelset coordinates only through a few linear functionals, the rows of
/// B = WheelRailCoupling::wheelset_position_functionals() (14 per wheel: Δy, δ and its gradient,
/// the convective creepage terms), so its generalized accelerations are G(q) = H(B q) and the
/// Jacobian is J = ∂G/∂q = J V Vᵀ for an orthonormal basis V of B's row space (r ≤ 14 columns).
/// Hence, exactly (to the finite-difference error),
///   J_ii = Σ_k (J v_k)_i (v_k)_i,   J v_k ≈ (G(q + h v_k) − G(q)) / h,
/// r contact evaluations per wheel instead of one per wheelset coordinate (430 for the paper's
/// flexible wheelset; the same directional forward difference with step h = 1e-8 as before).
/// Unlike the linearised contact of the preconditioner (contact_linearisation.hpp, which holds
/// the geometry fixed), this keeps every geometric term: the contact point moving with Δy (the
/// lateral rigid motion's contact stiffness is ≈ 0 because δ is stationary along the rigid
/// path), the turning normal, the convective creepages. A wheelset with r ≥ its coordinate count
/// (rigid) is differenced per coordinate.
#include <cstddef>
#include <vector>

#include "model/system/wheel_rail_coupling.hpp"

namespace wtsim::system {

/// Adds −∂q̈_i/∂q_i of `contact`'s forces to diagonal[i] for the wheelset coordinates i of the
/// state y (evaluated at t, y; y is restored). `scratch`: length y.size() (any content).
/// Throws what WheelRailCoupling::evaluate throws.
void add_contact_stiffness_diagonal(WheelRailCoupling& contact, double t, std::vector<double>& y, int wheelset_dofs,
                                    std::vector<double>& diagonal, std::vector<double>& scratch);

}  // namespace wtsim::system
