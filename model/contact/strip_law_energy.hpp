#pragma once
/// Strip-law normal-contact energy: a conservative normal contact on the tabulated gap whose
/// normal force and lateral force are the two derivatives of one stored energy (issue #15).
///
/// The material is a bed of independent columns over the tangent plane carrying the pressure
///     p(x, s) = k sqrt(ε δ − h(x, s)),   h(x, s) = separation(s) + ½ κx(s) x²   (ContactGapView),
/// where it is positive: the Kik–Piotrowski virtual interpenetration ε δ (ekp.hpp, ε = 0.5) with
/// the Hertz half-ellipse law of each strip, so that on a paraboloid the pressure is exactly
/// Hertz's semi-ellipsoid and N ∝ δ^{3/2}. Each column stores (k/ε)(2/3)(ε δ − h)^{3/2}, so the
/// energy per unit s (x integrated in closed form, ∫(c − ½κx²)^{3/2} dx = (3π/8)√(2/κ) c²) is
///     U(δ) = (π/(2√2)) (k/ε) ∫ c(s)² / √κx(s) ds,   c = (ε δ − separation(s))₊,
/// and N = ∂U/∂δ = (π/√2) k ∫ c(s) / √κx(s) ds (both by the trapezoid rule on the gap's s-grid:
/// N is the exact δ-derivative of the discrete U, and U is C¹ in δ).
/// Because U depends on the configuration only through the gap h, its derivative with respect to
/// any rigid motion is ∫ p ∂h/∂(motion) dA (no stiffness factor that moves with the contact point):
/// the lateral resultant −∂U/∂Δy is the pressure-weighted slope of the patch, as in the exact
/// half-space theory (envelope theorem on the complementary-energy minimum), while U remains a
/// potential. The bed constant k (Pa/√m) is calibrated so that N equals the chosen normal model
/// (EKP or Hertz) at the calibration load on the centred row; StripLawEnergyField carries it to
/// the other rows (below).
#include <cmath>
#include <vector>

#include "model/contact/contact_gap.hpp"
#include "model/contact/contact_geometry_table.hpp"

namespace wtsim::contact {

struct StripLawEnergy {
  double energy = 0.0;        ///< U, J
  double normal_force = 0.0;  ///< N = ∂U/∂δ, N
};

/// U and N at approach δ (m) on `gap` for bed constant k (Pa/√m) and virtual penetration factor
/// ε (0, 1]. δ ≤ 0: zero.
StripLawEnergy strip_law_energy(const ContactGapView& gap, double approach, double bed_constant,
                                double virtual_penetration_factor);

/// Bed constant k (Pa/√m) at which strip_law_energy gives `normal_force` (N > 0) at approach
/// δ (m > 0) on `gap`. Throws std::invalid_argument if the gap has no interpenetration at δ.
double strip_law_bed_constant(const ContactGapView& gap, double approach, double normal_force,
                              double virtual_penetration_factor);

/// The strip-law energy as a function of the coupling's coordinates (δ, Δy) of one wheel:
///     U(δ, Δy) = cubic Hermite in Δy of the rows' energies U_i(δ) = (k_i/k0) Ũ_i(δ) (row i's own
///     gap, its own bed constant k_i) with the rows' lateral slopes D_i(δ) as tangents,
/// D_i the pressure-weighted slope (k_i/k0 times the k0 value)
///     D_i = σ (1 + r0 φ_g') / cos γ · Σ_s P(s) sin atan(surface_slope(s)),
/// P the strip loads: moving Δy at fixed δ slides the wheel along the tangent plane by
/// (1 + r0 φ_g')/cos γ per m (rigid_contact_path.hpp), and the derivative of an elastic energy
/// along a rigid slide is the pressure-weighted slope of the interface (envelope theorem; the
/// exact half-space resultant, docs/verification.md). So ∂U/∂Δy = D_i at every row and load.
/// Why the rows need their own k_i: the strip law's pressure depends on ε δ − h, so U's
/// δ-derivative sees ε dδ while a slide sees the whole dh; with one constant k the rows' energies
/// change with Δy at (1/ε ≈ 2) × D (measured 2.01–2.16 on S1002/UIC60), and a Hermite piece whose
/// secant is not the mean of its end tangents bulges: its midpoint slope is 1.5 ΔU/h − ¼ΣD, a
/// washboard lateral force (±1 kN at 60 kN with the 0.1 mm row period) on which the starts cycled
/// (issue #15). The k_i are marched out from the row of Δy = 0 (k0) so that every piece's secant
/// is the mean of its end slopes at the approach carrying the calibration load on its rows: there
/// ∂U/∂Δy is then exactly the linear interpolation of the rows' D between rows (at other loads it
/// departs from it by the load dependence of the rows' energies, docs/verification.md's load
/// check). (The version before kept one smooth factor k(Δy) = k0 e^λ(Δy) and interpolated it and
/// the k0 energies separately; their interpolation errors did not cancel in the product: lateral
/// slope swings of ±300 N and lateral stiffnesses of ±1.2e7 N/m between rows at 60 kN, on which
/// the solid-rail Hertz + patch static starts stalled.)
/// Interpolating the rows' *gaps* instead (ContactGeometryTable::lookup blends two rows' gaps at
/// fixed s while the contact point moves along s) lifts the blended gap's minimum between rows
/// and makes ∂U/∂Δy of any energy on it wrong by up to ~1 kN at 60 kN (docs/verification.md).
/// N = ∂U/∂δ (the same Hermite of N_i and ∂D_i/∂δ) and ∂U/∂Δy are the analytic derivatives of
/// this one function (exactly conservative; C¹ in Δy). Across a flagged contact jump the nearer
/// row is used, as in the table lookup, continued linearly along its slope D_i; the same
/// condition on k makes the two continuations meet at the interval's midpoint at the calibration
/// load (at other loads U steps there).
class StripLawEnergyField {
 public:
  struct Value {
    double energy = 0.0;          ///< U, J
    double normal_force = 0.0;    ///< ∂U/∂δ, N
    double lateral_slope = 0.0;   ///< ∂U/∂Δy at fixed δ, N
  };
  /// `bed_constant` (Pa/√m) on the row of Δy = 0; calibration_load > 0 (N): the other rows' bed
  /// constants by the consistency march described above (≤ 0: one constant for every row).
  StripLawEnergyField(const ContactGeometryTable& table, WheelSide side, double bed_constant,
                      double virtual_penetration_factor, double calibration_load);
  /// Bed constant k at row i, Pa/√m.
  [[nodiscard]] double bed_constant(std::size_t i) const { return bed_constant_ * scale_[i]; }
  /// Δy inside the table range (m), δ (m); δ ≤ 0: zero.
  [[nodiscard]] Value evaluate(double approach, double dy) const;
  /// Approach δ (m) at which evaluate(δ, Δy) gives `normal_force` (N > 0), to 1e-13 relative.
  /// Throws std::runtime_error if no δ up to 1 mm reaches it.
  [[nodiscard]] double approach_for_load(double normal_force, double dy) const;
  /// Row i alone, with the bed constant k0: U_i, N_i and the pressure-weighted slope D_i (N) at δ.
  [[nodiscard]] Value row(std::size_t i, double approach) const;

 private:
  struct RowTerms {
    double energy, normal_force, slope, slope_d_delta;
  };
  [[nodiscard]] RowTerms row_terms(std::size_t i, double approach) const;

  const ContactGeometryTable& table_;
  WheelSide side_;
  double bed_constant_, epsilon_;  // k0 (Pa/√m, the row of Δy = 0), ε
  std::vector<double> scale_;      // k_i/k0 at the rows
  std::vector<double> slide_;      // σ (1 + r0 φ_g')/cos γ per row, 1
};

/// Approach δ (m) at which strip_law_energy gives `normal_force` (N > 0): bisection on ln δ to
/// 1e-13 relative (N is increasing in δ). Throws std::runtime_error if no δ up to 1 mm reaches it.
double strip_law_approach_for_load(const ContactGapView& gap, double normal_force, double bed_constant,
                                   double virtual_penetration_factor);

}  // namespace wtsim::contact
