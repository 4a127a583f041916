#pragma once
/// Lateral gradient of the normal-contact potential at fixed approach (energy consistency of the
/// coupling; the paper, §2.3, has no such force).
///
/// The normal contact stores the energy U(δ, Δy) = ∫₀^δ N(s, Δy) ds. Its stiffness depends on
/// the relative lateral displacement Δy because the contact point, and with it the curvatures
/// (Hertz) or the undeformed gap (EKP), moves with Δy. The generalized forces N n of the contact
/// solver are ∂U/∂δ ∂δ/∂q only; the remaining ∂U/∂Δy|_δ ∂Δy/∂q is the part computed here:
///
///   Hertz: U = (2/5) C_H(Δy) δ^{5/2} = (2/5) N δ exactly, ∂U/∂Δy|_δ = (2/5) δ ∂N/∂Δy|_δ, with
///          dC_H/dΔy = ∂C_H/∂A A' + ∂C_H/∂B B' by a central difference of C_H along the tangent
///          (A + h A', B + h B') of the table's C¹ cubic A(Δy), B(Δy) (O(h²), h = 1e-4 row).
///   EKP:   N(s) ∝ s^{3/2} at fixed Δy up to the discretisation and the non-quadratic gap
///          (docs/contact.md: local exponent 1.5 ± 0.4 %), so ∂U/∂Δy|_δ ≈ (2/5) δ ∂N/∂Δy|_δ as
///          well; ∂N/∂Δy|_δ is a one-sided difference of one extra EKP normal solve on the table
///          gap at Δy + h (forward, h = 1e-4 row: truncation ~1e-4 relative; continuous in Δy).
/// The table is C¹ in Δy (cubic Hermite rows), so both are continuous in Δy; both are zero across
/// a flagged contact jump (the table uses the nearer row: U does not move with Δy there; the jump
/// itself is a discontinuity of U).
#include "model/contact/contact_geometry_table.hpp"
#include "model/contact/contact_patch.hpp"
#include "model/contact/contact_solver.hpp"
#include "model/contact/ekp.hpp"

namespace wtsim::system {

class ContactPotentialGradient {
 public:
  ContactPotentialGradient(const contact::ContactGeometryTable& table, contact::WheelSide side,
                           const contact::ContactSolverSettings& settings);

  /// ∂U/∂Δy at fixed δ (m > 0), N, for the Hertz contact on the curvatures of `sample` (the
  /// table sample at Δy).
  [[nodiscard]] double hertz(const contact::ContactSample& sample, double approach) const;
  /// ∂U/∂Δy at fixed δ, N, for EKP; `normal_force` is the EKP force of `sample` at δ (N).
  /// Uses its own workspace and field (no shared state between contacts; no allocation).
  [[nodiscard]] double ekp(double dy, const contact::ContactSample& sample, double approach, double normal_force);

 private:
  const contact::ContactGeometryTable& table_;
  contact::WheelSide side_;
  /// Forward step in Δy for a lookup at dy of `sample` (backward at the table's upper end), m.
  [[nodiscard]] double forward_step(double dy, const contact::ContactSample& sample) const;

  double youngs_modulus_, poisson_ratio_;
  contact::EkpNormalSolver ekp_;
  contact::ContactPatchField field_;
  contact::ContactLookupWorkspace workspace_;
  contact::ContactSample shifted_;
};

}  // namespace wtsim::system
