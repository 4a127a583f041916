#pragma once
/// Exact frictionless normal contact of two elastic half-spaces of the same material on the
/// tabulated wheel–rail gap (a reference for EKP and Hertz, not used by the dynamic model).
///
/// Unknown: the pressure p ≥ 0, piecewise constant on square cells of side d in the tangent
/// plane (x along rolling, s across), on the gap h(x, s) = separation(s) + ½ κ(s) x²
/// (ContactGapView, linear in s between its grid points). Conditions (Johnson §5.9, Kalker's
/// variational normal problem):
///     g_i = h_i + Σ_j K_ij p_j − δ ≥ 0,  p_i ≥ 0,  p_i g_i = 0,  Σ p_i d² = N,
/// with the Boussinesq influence of a uniformly loaded cell (both bodies, u = 1/(π E*) ∬ p/r dA,
/// E* = E / (2(1 − ν²)), as hertz.hpp) from the exact 1/r integral over the cell
/// (rectangle_inverse_distance_integral, ekp.hpp). Solved at a prescribed load by the
/// constrained conjugate-gradient method of Polonsky & Keer (Wear 231, 1999), which converges to
/// the unique minimiser of the complementary energy. Only cells with h ≤ (1 + margin) δ can
/// carry load (u ≥ 0), so the grid is the box of {h ≤ level}, level raised until it exceeds δ.
/// The cost is O(cells²) per iteration (no FFT): ~0.5 s at 0.2 mm cells on a 60 kN patch.
#include "model/contact/contact_gap.hpp"
#include "model/contact/contact_patch.hpp"

namespace wtsim::contact {

struct HalfspaceNormalSettings {
  double youngs_modulus = 0.0;   ///< E, Pa
  double poisson_ratio = -1.0;   ///< ν, [0, 0.5)
  double cell_size = 2e-4;       ///< d, m (CONTACT's grid of the 60 kN reference: 0.2 mm)
  double tolerance = 1e-10;      ///< relative change of the pressure (ℓ1, in N) per iteration at convergence
  int max_iterations = 5000;
};

struct HalfspaceNormalSolution {
  double approach = 0.0;       ///< δ, m
  double normal_force = 0.0;   ///< N (= the prescribed load)
  double area = 0.0;           ///< m², cells with p > 0
  double max_pressure = 0.0;   ///< Pa
  double length = 0.0;         ///< m, largest extent along x of the loaded cells
  double width = 0.0;          ///< m, extent along s of the loaded cells
  int iterations = 0;
  int cells = 0;               ///< cells of the solution grid
};

/// Solve at normal load N (> 0) and fill `field` (one patch: its strips are the grid columns in s,
/// its cells the grid rows in x; pressure in Pa) so that contact_reference() applies to it.
/// Throws std::invalid_argument for bad settings, std::runtime_error if the loaded region reaches
/// the end of the tabulated gap or the iteration does not converge.
HalfspaceNormalSolution solve_halfspace_normal(const ContactGapView& gap, double normal_force,
                                               const HalfspaceNormalSettings& settings, WheelSide side,
                                               ContactPatchField& field);

}  // namespace wtsim::contact
