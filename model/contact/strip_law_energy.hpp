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
/// (EKP or Hertz) at the calibration load on the centred row; StripLawEnergyField builds U(δ, Δy)
/// from that row's energy and every row's strip sums (below), because on one gap the law's
/// Δy-derivative is 1/ε times the weighted slope (δ enters it as ε δ, a slide as the whole dh).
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

/// The strip-law energy as a function of the coupling's coordinates (δ, Δy) of one wheel, whose
/// lateral derivative is the pressure-weighted slope of the patch at every load.
///
/// The rows' lateral target is the pressure-weighted slope
///     D_i(δ) = σ (1 + r0 φ_g') / cos γ · Σ_s P(s) sin atan(surface_slope(s)),
/// P the strip loads: moving Δy at fixed δ slides the wheel along the tangent plane by
/// (1 + r0 φ_g')/cos γ per m (rigid_contact_path.hpp), and the derivative of an elastic energy
/// along a rigid slide is the pressure-weighted slope of the interface (envelope theorem; the
/// exact half-space resultant, docs/verification.md). So, as in the exact theory,
///     ∂U/∂Δy = (D_i/N_i) ∂U/∂δ,
/// with the ratio of the row's own strip sums (load per unit load: independent of the bed
/// constant). The rows' own strip-law energies cannot be used as U: the strip pressure depends
/// on ε δ − h, so ∂U_i/∂δ sees ε dδ while a slide sees the whole dh, and the rows' energies change
/// with Δy at ≈ 1/ε = 2 × D (measured 2.01–2.16 on S1002/UIC60; interpolating them made a
/// washboard lateral force, issue #15). The relation above is a transport equation: U is constant
/// along the characteristics d ln δ / dΔy = −ρ, ρ = D_i/(N_i δ), so
///     U(δ, Δy) = U_c(exp Φ(ln δ, Δy)),   Φ_Δy = ρ Φ_x   (x = ln δ),   Φ(x, 0) = x,
/// U_c the centred row's strip law with bed constant k0 (N = ∂U/∂δ equals the normal model at the
/// calibration load there) and Φ the centred row's ln δ reached along the characteristic. Φ is
/// marched row by row (Heun along the characteristic: Φ_{i±1}(x) = Φ_i(x*), x* its foot on row i)
/// on a grid of ln δ, and represented by the C¹ bicubic Hermite of Φ, Φ_x (natural-spline slopes,
/// C²), Φ_Δy = ρ Φ_x and its spline slopes; ln U_c is a natural spline of ln δ. N = ∂U/∂δ and
/// ∂U/∂Δy are the analytic derivatives of this one function (exactly conservative), their ratio
/// at every row and ln δ node is D_i/N_i: the calibration follows the load. N(δ, Δy) away from
/// Δy = 0 follows from the lateral resultant (as in the exact theory, ∂N/∂Δy = ∂D/∂δ), not from
/// the row's own strip law; it stays positive and increasing in δ (characteristics do not cross);
/// docs/contact.md compares it with EKP and the half-space solver. (The previous version fixed
/// the lateral derivative at one calibration load with a row factor k(Δy); off that load U
/// stepped by ≈ 15 % at the contact jumps.)
/// Across a flagged contact jump the nearer row is used, as in the table lookup: Φ continued
/// linearly along its own Φ_Δy, the outer row's Φ solved (one tridiagonal system over the ln δ
/// nodes) so that both continuations are the same function of ln δ at the interval's midpoint:
/// U is continuous there at every load (its Δy derivative steps, as the geometric normal does).
/// Outside the ln δ grid (δ_c e^−5 … δ_c e^2.5, δ_c the approach of the calibration load on the
/// centred row: loads ≈ 1/1800 … 40 × it) the columns are continued linearly in ln δ (C¹).
/// Interpolating the rows' *gaps* instead (ContactGeometryTable::lookup blends two rows' gaps at
/// fixed s while the contact point moves along s) lifts the blended gap's minimum between rows
/// and makes ∂U/∂Δy of any energy on it wrong by up to ~1 kN at 60 kN (docs/verification.md).
class StripLawEnergyField {
 public:
  struct Value {
    double energy = 0.0;          ///< U, J
    double normal_force = 0.0;    ///< ∂U/∂δ, N
    double lateral_slope = 0.0;   ///< ∂U/∂Δy at fixed δ, N
  };
  /// `bed_constant` k0 (Pa/√m) of the centred row (Δy = 0); calibration_load > 0 (N) centres the
  /// ln δ grid (above). Throws std::invalid_argument for a load ≤ 0.
  StripLawEnergyField(const ContactGeometryTable& table, WheelSide side, double bed_constant,
                      double virtual_penetration_factor, double calibration_load);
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
  struct Tangent {
    double wm, w0, wp;  // weights of rows i − 1, i, i + 1 in the tangent per unit u at row i
  };
  [[nodiscard]] Tangent tangent_weights(std::size_t i) const;

  /// The columns at (row i, ln δ node m), each a value and its slope per unit x = ln δ.
  struct Node {
    double phi, phi_x;  // Φ, 1
    double p, p_x;      // Φ_Δy = ρ Φ_x, 1/m
  };
  /// A column of ln δ nodes at x: node m and the weights of (F_m, F'_m, F_{m+1}, F'_{m+1}) in
  /// the value (w) and in the x-derivative (wx); linear continuation outside the grid.
  struct Cell {
    std::size_t m;
    double w[4], wx[4];
  };
  [[nodiscard]] Cell cell(double x) const;
  std::vector<double> lnu_c_, lnu_c_x_;  // ln U_c at the nodes (J), its spline slopes
  double bed_constant_, epsilon_;  // k0 (Pa/√m, the row of Δy = 0), ε
  std::vector<double> slide_;      // σ (1 + r0 φ_g')/cos γ per row, 1
  double x0_ = 0.0, dx_ = 0.0;     // ln δ of node 0, node step (ln δ units)
  std::size_t nodes_ = 0;          // ln δ nodes per row
  std::vector<Node> grid_;         // [row * nodes_ + m]
};

/// Approach δ (m) at which strip_law_energy gives `normal_force` (N > 0): bisection on ln δ to
/// 1e-13 relative (N is increasing in δ). Throws std::runtime_error if no δ up to 1 mm reaches it.
double strip_law_approach_for_load(const ContactGapView& gap, double normal_force, double bed_constant,
                                   double virtual_penetration_factor);

}  // namespace wtsim::contact
