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

namespace {

// ln δ grid of the field, relative to the calibration approach δ_c: e^−5 … e^2.5 (loads ≈ δ^{3/2}:
// 1/1800 … 40 × the calibration load) in steps of 0.1 (cubic interpolation error ~ 0.1⁴/384 of
// the fourth x-derivative of smooth, power-law-like data)
constexpr double kLowerSpan = 5.0, kUpperSpan = 2.5, kStep = 0.1;

// Tridiagonal solve (Thomas algorithm, no pivoting): sub[m] d[m−1] + diag[m] d[m] + sup[m] d[m+1] = rhs[m].
std::vector<double> solve_tridiagonal(std::vector<double> sub, std::vector<double> diag, std::vector<double> sup,
                                      std::vector<double> rhs) {
  const std::size_t n = diag.size();
  for (std::size_t m = 1; m < n; ++m) {
    const double w = sub[m] / diag[m - 1];
    diag[m] -= w * sup[m - 1];
    rhs[m] -= w * rhs[m - 1];
  }
  std::vector<double> d(n);
  d[n - 1] = rhs[n - 1] / diag[n - 1];
  for (std::size_t m = n - 1; m-- > 0;) d[m] = (rhs[m] - sup[m] * d[m + 1]) / diag[m];
  return d;
}

// Right-hand side of the natural cubic spline's slope equations on a uniform grid of step dx:
// T d = B f with T = tridiag(1, 4, 1) (2 at the ends) and B f = 3 (f_{m+1} − f_{m−1})/dx
// (one-sided at the ends).
std::vector<double> spline_rhs(const std::vector<double>& f, double dx) {
  const std::size_t n = f.size();
  std::vector<double> r(n);
  r[0] = 3.0 * (f[1] - f[0]) / dx;
  r[n - 1] = 3.0 * (f[n - 1] - f[n - 2]) / dx;
  for (std::size_t m = 1; m + 1 < n; ++m) r[m] = 3.0 * (f[m + 1] - f[m - 1]) / dx;
  return r;
}

// Slopes (per unit x) of the natural cubic spline through f: linear in f, so a sum of splined
// columns is the spline of the sum (the jump condition below relies on it).
std::vector<double> natural_spline_slopes(const std::vector<double>& f, double dx) {
  const std::size_t n = f.size();
  std::vector<double> sub(n, 1.0), diag(n, 4.0), sup(n, 1.0);
  diag[0] = diag[n - 1] = 2.0;
  return solve_tridiagonal(sub, diag, sup, spline_rhs(f, dx));
}

}  // namespace

StripLawEnergyField::Cell StripLawEnergyField::cell(double x) const {
  Cell c{};
  const double t = (x - x0_) / dx_;
  if (t <= 0.0 || t >= double(nodes_ - 1)) {  // the end node continued along its slope
    const bool low = t <= 0.0;
    c.m = low ? 0 : nodes_ - 2;
    const double d = low ? x - x0_ : x - (x0_ + double(nodes_ - 1) * dx_);
    const int k = low ? 0 : 2;
    c.w[k] = 1.0, c.w[k + 1] = d, c.wx[k + 1] = 1.0;
    return c;
  }
  c.m = std::min(std::size_t(t), nodes_ - 2);
  const double v = t - double(c.m), v2 = v * v;
  const auto [h00, h10, h01, h11] = hermite_basis(v);
  c.w[0] = h00, c.w[1] = dx_ * h10, c.w[2] = h01, c.w[3] = dx_ * h11;
  c.wx[0] = (6 * v2 - 6 * v) / dx_, c.wx[1] = 3 * v2 - 4 * v + 1, c.wx[2] = -c.wx[0], c.wx[3] = 3 * v2 - 2 * v;
  return c;
}

StripLawEnergyField::StripLawEnergyField(const ContactGeometryTable& table, WheelSide side, double bed_constant,
                                         double virtual_penetration_factor, double calibration_load)
    : table_(table), side_(side), bed_constant_(bed_constant), epsilon_(virtual_penetration_factor) {
  if (!(calibration_load > 0.0) || !(bed_constant > 0.0))
    throw std::invalid_argument("strip-law contact: the calibration load (" + std::to_string(calibration_load) +
                                " N) and the bed constant (" + std::to_string(bed_constant) +
                                " Pa/m^0.5) must be > 0");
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
  // the ln δ grid around the calibration approach on the centred row
  const double h = table.options().dy_step;
  const std::size_t centre = std::size_t(std::clamp(std::lround(-table.dy().front() / h), 0L, long(n - 1)));
  const std::size_t ns = table.s_grid().size();
  ContactGapView g0;
  g0.s = table.s_grid();
  g0.separation = std::span<const double>(c.separation.data() + centre * ns, ns);
  g0.longitudinal_curvature = std::span<const double>(c.longitudinal_curvature_s.data() + centre * ns, ns);
  const double x_c = std::log(strip_law_approach_for_load(g0, calibration_load, bed_constant_, epsilon_));
  dx_ = kStep;
  nodes_ = std::size_t(std::lround((kLowerSpan + kUpperSpan) / kStep)) + 1;
  x0_ = x_c - kLowerSpan;
  const std::size_t M = nodes_;
  // ρ = D_i/(N_i δ) at every node (1/m) and its spline slopes; ln U_c on the centred row
  std::vector<double> rho(n * M), rho_x(n * M), column(M);
  lnu_c_.resize(M);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t m = 0; m < M; ++m) {
      const double d = std::exp(x0_ + double(m) * dx_);
      const RowTerms t = row_terms(i, d);
      if (!(t.normal_force > 0.0))
        throw std::runtime_error("strip-law contact: no interpenetration on table row " + std::to_string(i) +
                                 " at approach " + std::to_string(d) + " m");
      column[m] = rho[i * M + m] = t.slope / (t.normal_force * d);
      if (i == centre) lnu_c_[m] = std::log(t.energy);
    }
    const auto slopes = natural_spline_slopes(column, dx_);
    std::copy(slopes.begin(), slopes.end(), rho_x.begin() + std::ptrdiff_t(i * M));
  }
  lnu_c_x_ = natural_spline_slopes(lnu_c_, dx_);
  grid_.assign(n * M, Node{});
  // a column of row i at x (value, x-derivative) from its node values f and slopes f_x
  const auto column_at = [&](const double* f, const double* f_x, double x) {
    const Cell q = cell(x);
    const std::size_t m = q.m;
    return std::pair<double, double>{q.w[0] * f[m] + q.w[1] * f_x[m] + q.w[2] * f[m + 1] + q.w[3] * f_x[m + 1],
                                     q.wx[0] * f[m] + q.wx[1] * f_x[m] + q.wx[2] * f[m + 1] + q.wx[3] * f_x[m + 1]};
  };
  std::vector<double> phi(M), phi_x(M), p(M);
  const auto finish_row = [&](std::size_t i) {  // Φ, Φ_x given: Φ_Δy = ρ Φ_x and its spline slopes
    for (std::size_t m = 0; m < M; ++m) p[m] = rho[i * M + m] * phi_x[m];
    const auto p_x = natural_spline_slopes(p, dx_);
    for (std::size_t m = 0; m < M; ++m) grid_[i * M + m] = {phi[m], phi_x[m], p[m], p_x[m]};
  };
  for (std::size_t m = 0; m < M; ++m) phi[m] = x0_ + double(m) * dx_, phi_x[m] = 1.0;  // Φ(x, 0) = x
  finish_row(centre);
  // march outward from the centred row, one row at a time
  const auto march = [&](std::size_t from, std::size_t to) {
    const double dir = to > from ? 1.0 : -1.0;
    std::vector<double> f(M), f_x(M);
    for (std::size_t m = 0; m < M; ++m) f[m] = grid_[from * M + m].phi, f_x[m] = grid_[from * M + m].phi_x;
    if (c.contact_jump[std::max(from, to)] != 0) {
      // both rows continued linearly, Φ_to ∓ (h/2) Φ_Δy,to = Φ_from ± (h/2) Φ_Δy,from =: R at the
      // midpoint: with Φ_to = R + dir (h/2) ρ_to Φ'_to and the spline relation T Φ' = B Φ this is
      // (T − dir (h/2) B diag ρ_to) Φ'_to = B R, tridiagonal; equal node values and splines of
      // equal node values make the two continuations the same cubic in ln δ everywhere
      std::vector<double> R(M), cm(M), sub(M, 1.0), diag(M, 4.0), sup(M, 1.0);
      for (std::size_t m = 0; m < M; ++m) {
        R[m] = f[m] + dir * 0.5 * h * grid_[from * M + m].p;
        cm[m] = dir * 0.5 * h * rho[to * M + m];  // Φ_to = R + cm Φ'_to
      }
      diag[0] = diag[M - 1] = 2.0;
      const double b = 3.0 / dx_;
      diag[0] += b * cm[0], sup[0] -= b * cm[1];
      diag[M - 1] -= b * cm[M - 1], sub[M - 1] += b * cm[M - 2];
      for (std::size_t m = 1; m + 1 < M; ++m) sub[m] += b * cm[m - 1], sup[m] -= b * cm[m + 1];
      const auto d = solve_tridiagonal(sub, diag, sup, spline_rhs(R, dx_));
      for (std::size_t m = 0; m < M; ++m) phi[m] = R[m] + cm[m] * d[m], phi_x[m] = d[m];
    } else {
      // Φ is constant along d x / dΔy = −ρ: Φ_to(x) = Φ_from(x*), the foot x* on the row `from`
      // by Heun's rule (ρ of the row `to` at x, of the row `from` at the predicted foot)
      for (std::size_t m = 0; m < M; ++m) {
        const double x = x0_ + double(m) * dx_;
        const double k1 = rho[to * M + m];
        const double xp = x + dir * h * k1;
        const double k2 = column_at(&rho[from * M], &rho_x[from * M], xp).first;
        phi[m] = column_at(f.data(), f_x.data(), x + dir * h * 0.5 * (k1 + k2)).first;
      }
      const auto s = natural_spline_slopes(phi, dx_);
      std::copy(s.begin(), s.end(), phi_x.begin());
    }
    finish_row(to);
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
  if (!(approach > 0.0)) return {};
  const double step = table_.options().dy_step;
  const std::size_t n = grid.size();
  const std::size_t i0 = std::size_t(std::clamp(std::floor((dy - grid.front()) / step), 0.0, double(n - 2)));
  const double u = std::clamp((dy - grid[i0]) / step, 0.0, 1.0);
  const Cell q = cell(std::log(approach));
  // a column of row i at x: value and x-derivative
  const auto at = [&](std::size_t i, double Node::*f, double Node::*f_x) {
    const Node &a = grid_[i * nodes_ + q.m], &b = grid_[i * nodes_ + q.m + 1];
    return std::pair<double, double>{q.w[0] * a.*f + q.w[1] * a.*f_x + q.w[2] * b.*f + q.w[3] * b.*f_x,
                                     q.wx[0] * a.*f + q.wx[1] * a.*f_x + q.wx[2] * b.*f + q.wx[3] * b.*f_x};
  };
  double phi, phi_x, phi_y;  // Φ, ∂Φ/∂ln δ, ∂Φ/∂Δy
  if (table_.side(side_).contact_jump[i0 + 1] != 0) {
    // nearer row, as ContactGeometryTable::lookup, Φ continued linearly along its own Φ_Δy
    const std::size_t i = u < 0.5 ? i0 : i0 + 1;
    const double d = dy - grid[i];
    const auto [f, f_x] = at(i, &Node::phi, &Node::phi_x);
    const auto [p, p_x] = at(i, &Node::p, &Node::p_x);
    phi = f + p * d, phi_x = f_x + p_x * d, phi_y = p;
  } else {  // bicubic Hermite: rows i0, i0 + 1 with their Δy slopes Φ_Δy
    const auto [fa, fa_x] = at(i0, &Node::phi, &Node::phi_x);
    const auto [pa, pa_x] = at(i0, &Node::p, &Node::p_x);
    const auto [fb, fb_x] = at(i0 + 1, &Node::phi, &Node::phi_x);
    const auto [pb, pb_x] = at(i0 + 1, &Node::p, &Node::p_x);
    const auto [h00, h10, h01, h11] = hermite_basis(u);
    const double u2 = u * u;
    const double d00 = 6 * u2 - 6 * u, d10 = 3 * u2 - 4 * u + 1, d11 = 3 * u2 - 2 * u;  // d/du
    phi = h00 * fa + step * h10 * pa + h01 * fb + step * h11 * pb;
    phi_x = h00 * fa_x + step * h10 * pa_x + h01 * fb_x + step * h11 * pb_x;
    phi_y = d00 * (fa - fb) / step + d10 * pa + d11 * pb;
  }
  // U = U_c(e^Φ): ln U_c at Φ by its spline
  const Cell z = cell(phi);
  const std::size_t m = z.m;
  const double L = z.w[0] * lnu_c_[m] + z.w[1] * lnu_c_x_[m] + z.w[2] * lnu_c_[m + 1] + z.w[3] * lnu_c_x_[m + 1];
  const double L_z = z.wx[0] * lnu_c_[m] + z.wx[1] * lnu_c_x_[m] + z.wx[2] * lnu_c_[m + 1] + z.wx[3] * lnu_c_x_[m + 1];
  const double U = std::exp(L);
  return {U, U * L_z * phi_x / approach, U * L_z * phi_y};
}

}  // namespace wtsim::contact
