#pragma once
/// FASTSIM (Kalker 1982) on a strip-discretised contact patch: the tangential problem on the
/// actual strips [x_t(s), x_l(s)] of an EKP (or Hertz) patch, with the local pressure as the
/// Coulomb traction bound μ p (paper §2.3.1).
///
/// Per strip, tractions start at zero at the leading edge x_l and are marched toward the trailing
/// edge; in adhesion  ∂p_x/∂x = ξ/L1 − φ y/L3,  ∂p_y/∂x = η/L2 + φ x/L3  (simplified theory with
/// the rigid slip w = (ξ − φ y, η + φ x)). Tractions are evaluated at the cell centres (first step
/// half a cell from x_l, the x of the spin term at the mid-step), so the discrete forces are
/// second-order accurate in full adhesion and equal μN exactly in full slip. A cell whose trial
/// traction exceeds μ p is in slip; its traction is scaled back onto the bound.
/// Flexibilities L1, L2, L3 (or one weighted L) come from Kalker's coefficients of the patch's
/// equivalent ellipse (same area, same length/width; for a Hertz patch, the Hertz ellipse).
#include "model/contact/contact_patch.hpp"

namespace wtsim::contact {

/// Creepages (rigid slip of the wheel relative to the rail per unit rolling distance) in the
/// right-handed contact frame (x, y, n); see creepage.hpp for how they are computed.
struct Creepages {
  double longitudinal = 0.0;  ///< ξ, −
  double lateral = 0.0;       ///< η, −
  double spin = 0.0;          ///< φ, 1/m
};

enum class FlexibilityModel {
  three_flexibilities,  ///< L1, L2, L3 separately: exact linear theory at small creepage
  single_weighted,      ///< Kalker's single weighted L (better near saturation)
};

struct FastsimSettings {
  double youngs_modulus = 0.0;   ///< E, Pa (both bodies), required (> 0)
  double poisson_ratio = -1.0;   ///< ν, required, in [0, 0.5)
  FlexibilityModel flexibility = FlexibilityModel::three_flexibilities;
};

class Fastsim {
 public:
  explicit Fastsim(const FastsimSettings& settings);

  /// Tangential solution on the patches already in `field` (from EkpNormalSolver or
  /// fill_hertz_patch) for creepages and friction coefficient μ (> 0). Writes tractions, slip
  /// map, per-cell frictional work density and per-patch and total forces. No heap allocation.
  /// `spin_pole_s`, m: gap coordinate s of the point the creepages refer to (the spin pole, and
  /// the origin of the spin moment Mz; 0 = the gap origin, the geometric contact point).
  void solve(const Creepages& creepages, double friction_coefficient, ContactPatchField& field,
             double spin_pole_s = 0.0) const;

  [[nodiscard]] double shear_modulus() const { return shear_modulus_; }
  [[nodiscard]] const FastsimSettings& settings() const { return settings_; }

 private:
  FastsimSettings settings_;
  double shear_modulus_;  ///< G = E / (2(1 + ν)), Pa
};

}  // namespace wtsim::contact
