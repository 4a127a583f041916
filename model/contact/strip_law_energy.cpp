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
  lambda_.assign(n, 0.0);
  lambda_slope_.assign(n, 0.0);
  if (!(calibration_load > 0.0)) return;
  // ln(k/k0) along the rows (see the header), marching out from the row of Δy = 0: at each row
  // λ' = (D − ∂Ũ/∂Δy)/Ũ at the approach δ_c that carries the calibration load there, so that
  // ∂U/∂Δy = k (λ' Ũ + ∂Ũ/∂Δy) is the pressure-weighted slope D at δ_c; λ by the trapezoid rule
  // between rows (a predictor and two corrector passes for δ_c of the new row). Across a flagged
  // jump the two rows' linear continuations meet at the interval's midpoint at δ_c instead.
  const double h = table.options().dy_step;
  const std::size_t centre = std::size_t(std::clamp(std::lround(-table.dy().front() / h), 0L, long(n - 1)));
  const std::size_t ns = table.s_grid().size();
  const auto approach_at_row = [&](std::size_t i) {
    ContactGapView g;
    g.s = table.s_grid();
    g.separation = std::span<const double>(c.separation.data() + i * ns, ns);
    g.longitudinal_curvature = std::span<const double>(c.longitudinal_curvature_s.data() + i * ns, ns);
    return strip_law_approach_for_load(g, calibration_load, bed_constant_ * std::exp(lambda_[i]), epsilon_);
  };
  const auto ends = [&](std::size_t i, double approach) {  // Ũ_i and its tangent per unit u
    const Tangent w = tangent_weights(i);
    double u = row_terms(i, approach).energy, t = w.w0 * u;
    if (w.wm != 0.0) t += w.wm * row_terms(i - 1, approach).energy;
    if (w.wp != 0.0) t += w.wp * row_terms(i + 1, approach).energy;
    return std::pair<double, double>{u, t};
  };
  const auto slope_at = [&](std::size_t i) {  // λ'_i at the row's δ_c
    const double d = approach_at_row(i);
    const auto [u, t] = ends(i, d);
    return u > 0.0 ? (row_terms(i, d).slope - t / h) / u : 0.0;
  };
  lambda_slope_[centre] = slope_at(centre);
  const auto march = [&](std::size_t from, std::size_t to) {
    const double sign = to > from ? 1.0 : -1.0;  // outward along Δy
    double jump_term = 0.0;
    if (c.contact_jump[std::max(from, to)] != 0) {
      const double d = approach_at_row(from);
      const auto [ui, ti] = ends(from, d);
      const auto [uo, to_] = ends(to, d);
      const double inner = ui + sign * 0.5 * ti, outer = uo - sign * 0.5 * to_;
      if (inner > 0.0 && outer > 0.0) jump_term = std::log(inner / outer);
    }
    lambda_[to] = lambda_[from] + sign * h * lambda_slope_[from] + jump_term;  // predictor
    for (int pass = 0; pass < 2; ++pass) {
      lambda_slope_[to] = slope_at(to);
      lambda_[to] = lambda_[from] + sign * 0.5 * h * (lambda_slope_[from] + lambda_slope_[to]) + jump_term;
    }
    lambda_slope_[to] = slope_at(to);
  };
  for (std::size_t i = centre; i + 1 < n; ++i) march(i, i + 1);
  for (std::size_t i = centre; i > 0; --i) march(i, i - 1);
}

StripLawEnergyField::Tangent StripLawEnergyField::tangent_weights(std::size_t i) const {
  // central difference of the row values, one-sided next to a flagged jump or a table end
  const auto& jump = table_.side(side_).contact_jump;
  const std::size_t n = table_.rows();
  const bool left = i > 0 && jump[i] == 0, right = i + 1 < n && jump[i + 1] == 0;
  if (left && right) return {-0.5, 0.0, 0.5};
  if (right) return {0.0, -1.0, 1.0};
  if (left) return {-1.0, 1.0, 0.0};
  return {0.0, 0.0, 0.0};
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
  // the unit rows i0 − 1 … i0 + 2 that the two rows' values and tangents need
  RowTerms r[4] = {};
  for (int k = 0; k < 4; ++k) {
    const long i = long(i0) - 1 + k;
    if (i >= 0 && i < long(n)) r[k] = row_terms(std::size_t(i), approach);
  }
  const auto tangent = [&](std::size_t i, double RowTerms::*field) {  // per unit u, i ∈ {i0, i0 + 1}
    const Tangent w = tangent_weights(i);
    const int k = int(i - i0) + 1;
    return w.wm * (k > 0 ? r[k - 1].*field : 0.0) + w.w0 * r[k].*field + w.wp * (k < 3 ? r[k + 1].*field : 0.0);
  };
  double U, N, U_y, lambda, lambda_y;
  if (table_.side(side_).contact_jump[i0 + 1] != 0) {
    // nearer row, as ContactGeometryTable::lookup, continued along its own tangent (C¹ at the
    // row; U steps at the interval's midpoint, where the geometric contact point jumps)
    const std::size_t i = u < 0.5 ? i0 : i0 + 1;
    const double d = dy - grid[i];
    const RowTerms& t = r[int(i - i0) + 1];
    U_y = tangent(i, &RowTerms::energy) / step;
    U = t.energy + U_y * d;
    N = t.normal_force + tangent(i, &RowTerms::normal_force) / step * d;
    lambda = lambda_[i] + lambda_slope_[i] * d;
    lambda_y = lambda_slope_[i];
  } else {
    const auto [h00, h10, h01, h11] = hermite_basis(u);
    const double u2 = u * u;
    const double d00 = 6 * u2 - 6 * u, d10 = 3 * u2 - 4 * u + 1, d11 = 3 * u2 - 2 * u;  // d/du
    const RowTerms &a = r[1], &b = r[2];
    const double ta = tangent(i0, &RowTerms::energy), tb = tangent(i0 + 1, &RowTerms::energy);
    U = h00 * a.energy + h10 * ta + h01 * b.energy + h11 * tb;
    U_y = (d00 * (a.energy - b.energy) + d10 * ta + d11 * tb) / step;
    N = h00 * a.normal_force + h10 * tangent(i0, &RowTerms::normal_force) + h01 * b.normal_force +
        h11 * tangent(i0 + 1, &RowTerms::normal_force);
    const double la = lambda_[i0], lb = lambda_[i0 + 1];
    const double ma = step * lambda_slope_[i0], mb = step * lambda_slope_[i0 + 1];
    lambda = h00 * la + h10 * ma + h01 * lb + h11 * mb;
    lambda_y = (d00 * (la - lb) + d10 * ma + d11 * mb) / step;
  }
  const double k = std::exp(lambda);  // k(Δy)/k0
  return {k * U, k * N, k * (lambda_y * U + U_y)};
}

}  // namespace wtsim::contact
