#include "model/contact/strip_law_energy.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace wtsim::contact {

StripLawEnergy strip_law_energy(const ContactGapView& gap, double approach, double bed_constant,
                                double virtual_penetration_factor) {
  StripLawEnergy r;
  const std::size_t n = gap.s.size();
  if (!(approach > 0.0) || n < 2) return r;
  const double level = virtual_penetration_factor * approach;  // ε δ
  double sum_c = 0.0, sum_c2 = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const double c = level - gap.separation[j];
    if (!(c > 0.0)) continue;
    // trapezoid weight of grid point j (half cells at the ends)
    const double w = 0.5 * (gap.s[std::min(j + 1, n - 1)] - gap.s[j == 0 ? 0 : j - 1]);
    const double inv_sqrt_kappa = 1.0 / std::sqrt(gap.longitudinal_curvature[j]);
    sum_c += w * c * inv_sqrt_kappa;
    sum_c2 += w * c * c * inv_sqrt_kappa;
  }
  const double a = std::numbers::pi / std::numbers::sqrt2 * bed_constant;  // (π/√2) k
  r.normal_force = a * sum_c;
  r.energy = 0.5 * a / virtual_penetration_factor * sum_c2;
  return r;
}

double strip_law_bed_constant(const ContactGapView& gap, double approach, double normal_force,
                              double virtual_penetration_factor) {
  const double unit = strip_law_energy(gap, approach, 1.0, virtual_penetration_factor).normal_force;
  if (!(unit > 0.0) || !(normal_force > 0.0))
    throw std::invalid_argument("strip-law contact: no interpenetration at approach " + std::to_string(approach) +
                                " m to calibrate the bed constant to " + std::to_string(normal_force) + " N");
  return normal_force / unit;
}

namespace {

// δ (m) at which the increasing normal_force(δ) reaches `load`: bisection on ln δ to 1e-13.
template <class Force>
double approach_for_force(const Force& normal_force, double load) {
  double hi = 1e-3;
  if (!(normal_force(hi) >= load))
    throw std::runtime_error("strip-law contact: " + std::to_string(load) + " N is not reached below 1 mm approach");
  double lo = hi;
  while (normal_force(lo) >= load && lo > 1e-15) lo *= 0.5;
  while (hi / lo - 1.0 > 1e-13) {
    const double mid = std::sqrt(lo * hi);
    (normal_force(mid) < load ? lo : hi) = mid;
  }
  return std::sqrt(lo * hi);
}

}  // namespace

double strip_law_approach_for_load(const ContactGapView& gap, double normal_force, double bed_constant,
                                   double virtual_penetration_factor) {
  return approach_for_force(
      [&](double d) { return strip_law_energy(gap, d, bed_constant, virtual_penetration_factor).normal_force; },
      normal_force);
}

double StripLawEnergyField::approach_for_load(double normal_force, double dy) const {
  return approach_for_force([&](double d) { return evaluate(d, dy).normal_force; }, normal_force);
}

StripLawEnergyField::StripLawEnergyField(const ContactGeometryTable& table, WheelSide side, double bed_constant,
                                         double virtual_penetration_factor, double calibration_load)
    : table_(table), side_(side), bed_constant_(bed_constant), epsilon_(virtual_penetration_factor) {
  const auto& c = table.side(side);
  const auto roll = table.roll();
  const std::size_t n = table.rows();
  const double r0 = table.setup().nominal_rolling_radius, sigma = lateral_sign(side);
  slide_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    // roll slope of the table's linear rows: central at a row, one-sided at the ends
    const std::size_t a = i == 0 ? 0 : i - 1, b = std::min(i + 1, n - 1);
    const double roll_slope = (roll[b] - roll[a]) / (table.dy()[b] - table.dy()[a]);
    slide_[i] = sigma * (1.0 + r0 * roll_slope) / std::cos(c.contact_angle[i]);
  }
  scale_.assign(n, 1.0);
  if (!(calibration_load > 0.0)) return;
  // k_i/k0 along the rows (see the header), marching out from the row of Δy = 0: the pieces'
  // secant must be the mean of their end slopes, U_t − U_f = ±(h/2)(D_f + D_t), at the approach
  // that carries the calibration load on the two rows (mean of their δ_c; fixed-point passes). Linear in
  // k_t: k_t (Ũ_t ∓ h D̃_t/2) = k_f (Ũ_f ± h D̃_f/2) (tilde: bed constant k0). Across a flagged
  // jump the same condition makes the two rows' linear continuations meet at the midpoint.
  const double h = table.options().dy_step;
  const std::size_t centre = std::size_t(std::clamp(std::lround(-table.dy().front() / h), 0L, long(n - 1)));
  const std::size_t ns = table.s_grid().size();
  const auto approach_at_row = [&](std::size_t i) {
    ContactGapView g;
    g.s = table.s_grid();
    g.separation = std::span<const double>(c.separation.data() + i * ns, ns);
    g.longitudinal_curvature = std::span<const double>(c.longitudinal_curvature_s.data() + i * ns, ns);
    return strip_law_approach_for_load(g, calibration_load, bed_constant_ * scale_[i], epsilon_);
  };
  const auto march = [&](std::size_t from, std::size_t to) {
    const double half = (to > from ? 0.5 : -0.5) * h;  // ± h/2 outward along Δy
    scale_[to] = scale_[from];
    const double d_from = approach_at_row(from);
    double d = d_from;
    for (int pass = 0; pass < 30; ++pass) {  // fixed point in k_t: converges in a few passes
      const RowTerms f = row_terms(from, d), t = row_terms(to, d);
      const double inner = f.energy + half * f.slope, outer = t.energy - half * t.slope;
      if (!(inner > 0.0) || !(outer > 0.0)) return;  // a row without contact: keep the constant
      const double previous = scale_[to];
      scale_[to] = scale_[from] * inner / outer;
      d = 0.5 * (d_from + approach_at_row(to));
      if (pass > 0 && std::abs(scale_[to] / previous - 1.0) < 1e-12) break;
    }
  };
  for (std::size_t i = centre; i + 1 < n; ++i) march(i, i + 1);
  for (std::size_t i = centre; i > 0; --i) march(i, i - 1);
}

StripLawEnergyField::RowTerms StripLawEnergyField::row_terms(std::size_t i, double approach) const {
  RowTerms t{0.0, 0.0, 0.0, 0.0};
  if (!(approach > 0.0)) return t;
  const auto& c = table_.side(side_);
  const auto s = table_.s_grid();
  const std::size_t n = s.size();
  const double* sep = c.separation.data() + i * n;
  const double* kappa = c.longitudinal_curvature_s.data() + i * n;
  const double* slope = c.surface_slope.data() + i * n;
  const double level = epsilon_ * approach;
  double sum_c = 0.0, sum_c2 = 0.0, sum_c_sin = 0.0, sum_sin = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const double cj = level - sep[j];
    if (!(cj > 0.0)) continue;
    const double w = 0.5 * (s[std::min(j + 1, n - 1)] - s[j == 0 ? 0 : j - 1]) / std::sqrt(kappa[j]);
    const double sin_theta = slope[j] / std::sqrt(1.0 + slope[j] * slope[j]);  // sin atan(slope)
    sum_c += w * cj;
    sum_c2 += w * cj * cj;
    sum_c_sin += w * cj * sin_theta;
    sum_sin += w * sin_theta;
  }
  const double a = std::numbers::pi / std::numbers::sqrt2 * bed_constant_;  // (π/√2) k0
  t.energy = 0.5 * a / epsilon_ * sum_c2;
  t.normal_force = a * sum_c;
  t.slope = slide_[i] * a * sum_c_sin;
  t.slope_d_delta = slide_[i] * a * epsilon_ * sum_sin;
  return t;
}

StripLawEnergyField::Value StripLawEnergyField::row(std::size_t i, double approach) const {
  const auto t = row_terms(i, approach);
  return {t.energy, t.normal_force, t.slope};
}

StripLawEnergyField::Value StripLawEnergyField::evaluate(double approach, double dy) const {
  const auto grid = table_.dy();
  if (!(dy >= grid.front() && dy <= grid.back())) throw OutOfTableRange(dy, grid.front(), grid.back());
  const double step = table_.options().dy_step;
  const std::size_t n = grid.size();
  const std::size_t i0 = std::size_t(std::clamp(std::floor((dy - grid.front()) / step), 0.0, double(n - 2)));
  const double u = std::clamp((dy - grid[i0]) / step, 0.0, 1.0);
  // the two rows with their own bed constants: U_i, N_i = ∂U_i/∂δ, D_i = ∂U/∂Δy, ∂D_i/∂δ
  RowTerms r[2];
  for (int k = 0; k < 2; ++k) {
    const RowTerms t = row_terms(i0 + std::size_t(k), approach);
    const double f = scale_[i0 + std::size_t(k)];
    r[k] = {f * t.energy, f * t.normal_force, f * t.slope, f * t.slope_d_delta};
  }
  if (table_.side(side_).contact_jump[i0 + 1] != 0) {
    // nearer row, as ContactGeometryTable::lookup, continued along its own slope (the two
    // continuations meet at the interval's midpoint at the calibration load; U steps there at
    // other loads, where the geometric contact point jumps)
    const int k = u < 0.5 ? 0 : 1;
    const double d = dy - grid[i0 + std::size_t(k)];
    return {r[k].energy + r[k].slope * d, r[k].normal_force + r[k].slope_d_delta * d, r[k].slope};
  }
  // cubic Hermite in Δy of the row values with the rows' exact lateral slopes as tangents (C¹);
  // N from the same interpolation of the δ-derivatives, so N = ∂U/∂δ exactly
  const auto [h00, h10, h01, h11] = hermite_basis(u);
  const double u2 = u * u;
  const double d00 = 6 * u2 - 6 * u, d10 = 3 * u2 - 4 * u + 1, d11 = 3 * u2 - 2 * u;  // d/du
  const RowTerms &a = r[0], &b = r[1];
  return {h00 * a.energy + h10 * step * a.slope + h01 * b.energy + h11 * step * b.slope,
          h00 * a.normal_force + h10 * step * a.slope_d_delta + h01 * b.normal_force + h11 * step * b.slope_d_delta,
          (d00 * (a.energy - b.energy)) / step + d10 * a.slope + d11 * b.slope};
}

}  // namespace wtsim::contact
