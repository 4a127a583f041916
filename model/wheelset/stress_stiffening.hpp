#pragma once
/// Stress stiffening of the rotating wheelset by its centrifugal prestress (docs/wheelset.md):
/// K_σ per Ω² in the modal coordinates of a basis. The n = 0 symmetric prestress under the
/// body force ρ r e_r is solved once on the half-section, and its geometric stiffness is
/// projected onto every (n, symmetry) group of shapes (block diagonal per group; for n ≥ 1 one
/// block serves both the cos and the sin family).
///
/// Depends on the basis only (mesh, material, shapes) — not on the speed — so it is computed
/// once per basis and stored with it in the modal cache (io/wheelset_factory.cpp).
#include <Eigen/Core>

#include "model/wheelset/modal_basis.hpp"

namespace wtsim::wheelset {

/// K_σ / Ω², modes × modes, symmetric. Throws std::runtime_error if the prestress solve fails.
Eigen::MatrixXd centrifugal_stress_stiffness(const WheelsetModalBasis& basis);

}  // namespace wtsim::wheelset
