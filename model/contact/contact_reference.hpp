#pragma once
/// Contact reference of one wheel–rail contact: the normal direction, the reference point (spin
/// pole, point where the forces act) and with them the spin creepage, either at the rigid
/// geometric contact point of the table ("point", the paper's choice) or from the resultant of
/// the EKP pressure over the curved patch ("patch", issue #15 finding 1).
///
/// "patch": every strip j carries its load F_j = Σ_k p_jk ΔA_jk along the normal of the contact
/// interface at s_j, which is inclined from the table's normal n(γ) by θ_j = atan(h'(s_j))
/// toward the gauge side (h the mid-surface of the undeformed wheel and rail surfaces,
/// ContactGapView::surface_slope: for two bodies with equal elastic constants both surfaces
/// deform equally, so the deformed interface is that mid-surface). The resultant of the pressure
/// is then along
///     γ_ref = γ + atan2(Σ F_j sin θ_j, Σ F_j cos θ_j)
/// and the reference point is the centre of pressure s_ref = Σ F_j s_j / Σ F_j. Pressure
/// weighting (not interpenetration weighting) because the quantity wanted is the force
/// resultant: the direction of Σ p n dA is exactly this pressure-weighted mean normal, and the
/// spin pole at the centre of pressure makes the spin moment vanish for a uniform traction.
/// The magnitude of the resultant, Σ F_j cos(θ_j − Δγ) = N (1 − O(θ²) ≈ 1 − 1e-4), is taken as N.
/// Several patches of one contact (two-region contact) enter the same sums, so their resultant
/// has one direction and one centre.
///
/// Hertz: the same definition on the Hertz ellipse's pressure (hertz_patch.hpp, centred at the
/// geometric point). On an interface of constant curvature its θ is odd in s and the ellipse
/// symmetric, so the patch reference is the point reference exactly; it differs only through the
/// change of the interface curvature across the ellipse (the geometry Hertz itself ignores).
#include <string_view>

#include "model/contact/contact_gap.hpp"
#include "model/contact/contact_patch.hpp"

namespace wtsim::contact {

enum class ContactReference { point, patch };

/// "point" / "patch"; throws std::invalid_argument naming the accepted values otherwise.
ContactReference parse_contact_reference(std::string_view text);
[[nodiscard]] const char* to_string(ContactReference r);

struct ContactReferencePoint {
  double contact_angle = 0.0;  ///< γ_ref, rad (ContactGapView convention: + toward the gauge side)
  double angle_offset = 0.0;   ///< γ_ref − γ, rad
  double s = 0.0;              ///< m, reference point in the gap coordinate (+ toward the field side)
};

/// The reference of the normal solution in `field` on `gap` (point: γ, s = 0; patch: see above;
/// a field without contact, or a gap without surface_slope, gives the point reference). No
/// allocation.
ContactReferencePoint contact_reference(ContactReference kind, const ContactGapView& gap, const ContactPatchField& field);

}  // namespace wtsim::contact
