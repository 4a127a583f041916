#include "model/system/contact_potential_gradient.hpp"

#include <cmath>

#include "model/contact/hertz.hpp"

namespace wtsim::system {
namespace {

// Difference step as a fraction of the table piece (0.1 mm rows): the curvatures and the gap
// change by O(1) over a piece at most, so truncation is O(1e-8) (central, along the tangent) /
// O(1e-4) (one-sided) of the gradient, and round-off of N (~1e-14 N relative) stays ≪ the gradient.
constexpr double step_fraction = 1e-4;

}  // namespace

ContactPotentialGradient::ContactPotentialGradient(const contact::ContactGeometryTable& table, contact::WheelSide side,
                                                   const contact::ContactSolverSettings& s)
    : table_(table),
      side_(side),
      youngs_modulus_(s.youngs_modulus),
      poisson_ratio_(s.poisson_ratio),
      ekp_(contact::EkpSettings{s.youngs_modulus, s.poisson_ratio, s.virtual_penetration_factor}),
      field_(s.max_patches, s.strips, s.cells_per_strip),
      workspace_(table.make_workspace(false)) {}  // the shifted gap's normal problem only

double ContactPotentialGradient::hertz(const contact::ContactSample& sample, double approach) const {
  if (!(approach > 0.0) || sample.piece_constant) return 0.0;
  // A, B continued along their tangent at Δy: the central difference is dC_H/dΔy to O(h²).
  const double h = step_fraction * (sample.piece_upper - sample.piece_lower);
  const double A = 0.5 * sample.longitudinal_curvature, dA = 0.5 * sample.slope.longitudinal_curvature;
  const double B = 0.5 * sample.gap.transverse_curvature, dB = 0.5 * sample.slope.transverse_curvature;
  if (dA == 0.0 && dB == 0.0) return 0.0;
  const double cp = contact::HertzContact(A + h * dA, B + h * dB, youngs_modulus_, poisson_ratio_).force_coefficient();
  const double cm = contact::HertzContact(A - h * dA, B - h * dB, youngs_modulus_, poisson_ratio_).force_coefficient();
  // U = (2/5) C_H δ^{5/2}
  return 0.4 * approach * approach * std::sqrt(approach) * (cp - cm) / (2.0 * h);
}

double ContactPotentialGradient::ekp(double dy, const contact::ContactSample& sample, double approach,
                                     double normal_force) {
  if (!(approach > 0.0) || sample.piece_constant) return 0.0;
  // Always forward (the table is C¹, so the quotient is continuous in Δy also where Δy + h passes
  // a row; a flagged jump's nearer row starts only at the interval's midpoint). Switching to a
  // backward difference at each row, as for linear rows, made the gradient jump by its O(h)
  // truncation (~1e-4 relative) there, which the static solver's J·v differences (~1e-11 m)
  // amplify into spurious stiffnesses. Backward only at the table's upper end.
  const double h = forward_step(dy, sample);
  table_.lookup(side_, dy + h, workspace_, shifted_);
  ekp_.solve(shifted_.gap, approach, 0.0, side_, field_);
  // U = ∫₀^δ N ds ≈ (2/5) N δ for N ∝ δ^{3/2}
  return 0.4 * approach * (field_.normal_force - normal_force) / h;
}

double ContactPotentialGradient::forward_step(double dy, const contact::ContactSample& sample) const {
  const double h = step_fraction * (sample.piece_upper - sample.piece_lower);
  return dy + h > table_.dy().back() ? -h : h;
}

}  // namespace wtsim::system
