#include "model/contact/ekp.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "model/contact/hertz.hpp"
#include "model/core/simd_clones.hpp"

namespace wtsim::contact {
namespace {
constexpr double pi = std::numbers::pi;

std::string num(double v) { return std::to_string(v); }

// Primitive of 1/sqrt(x² + y²): ∂²F/∂x∂y = 1/r, F = x asinh(y/|x|) + y asinh(x/|y|), written with
// logarithms sharing one sqrt; each term is 0 when its prefactor vanishes (the limits at the axes).
double inverse_distance_primitive(double x, double y) {
  const double ax = std::abs(x), ay = std::abs(y);
  if (ax == 0.0 || ay == 0.0) return 0.0;
  const double r = std::sqrt(x * x + y * y);
  const double v = ax * std::log((ay + r) / ax) + ay * std::log((ax + r) / ay);
  return ((x > 0.0) == (y > 0.0)) ? v : -v;
}

// Every sample finite and s strictly ascending, branch-free in blocks of four (it runs on every
// solve); validate_gap looks for the offending sample only if it fails. 0·x is 0 for finite x
// and NaN otherwise, so a sum of them stays 0 exactly when every sample is finite.
WTSIM_AVX2_CLONES bool gap_samples_valid_n(const double* s, const double* h, const double* k, std::size_t n) {
  using core::at4;
  using core::Vec4;
  using Mask4 = long long __attribute__((vector_size(32)));
  Vec4 zero_if_finite = {0.0, 0.0, 0.0, 0.0};
  Mask4 descending = {0, 0, 0, 0};
  std::size_t i = 0;
  for (; i + 5 <= n; i += 4) {
    const Vec4 si = at4(s + i);
    zero_if_finite += si * 0.0 + at4(h + i) * 0.0 + at4(k + i) * 0.0;
    descending |= at4(s + i + 1) <= si;
  }
  double tail = 0.0;
  bool ok = true;
  for (; i < n; ++i) {
    tail += s[i] * 0.0 + h[i] * 0.0 + k[i] * 0.0;
    if (i + 1 < n) ok = ok && s[i + 1] > s[i];
  }
  for (int l = 0; l < 4; ++l) ok = ok && zero_if_finite[l] == 0.0 && descending[l] == 0;
  return ok && tail == 0.0;
}
bool gap_samples_valid(const ContactGapView& g) {
  return gap_samples_valid_n(g.s.data(), g.separation.data(), g.longitudinal_curvature.data(), g.s.size());
}

// G(X) = F(X, S2) − F(X, S1) for one strip's lateral cell edges S1 < S2, so that the exact
// integral over the cell [X1, X2] × [S1, S2] is G(X2) − G(X1) and consecutive cells share G at
// their common edge. With F = sx sy (ax ln((ay + r)/ax) + ay ln((ax + r)/ay)) (the primitive
// above), the two X terms combine into one logarithm: ln((a2 + r2)/(a1 + r1)) when S1, S2 have
// the same sign, ln((a2 + r2)(a1 + r1)/ax²) when they straddle 0, so an edge costs three
// logarithms instead of four (the same exact value, other roundings).
class StripEdgeIntegral {
 public:
  StripEdgeIntegral(double S1, double S2)
      : a1_(std::abs(S1)), a2_(std::abs(S2)), sg1_(sign(S1)), sg2_(sign(S2)), S1sq_(S1 * S1), S2sq_(S2 * S2) {}
  double operator()(double X) const {
    const double ax = std::abs(X);
    if (ax == 0.0) return 0.0;  // F(0, y) = 0
    const double X2 = X * X;
    const double r1 = std::sqrt(X2 + S1sq_), r2 = std::sqrt(X2 + S2sq_);
    double v;  // ax-terms: sg2 ax ln((a2 + r2)/ax) − sg1 ax ln((a1 + r1)/ax)
    if (sg1_ == sg2_) v = sg2_ * ax * std::log((a2_ + r2) / (a1_ + r1));
    else if (sg1_ == 0.0) v = sg2_ * ax * std::log((a2_ + r2) / ax);
    else if (sg2_ == 0.0) v = -sg1_ * ax * std::log((a1_ + r1) / ax);
    else v = sg2_ * ax * std::log((a2_ + r2) * (a1_ + r1) / X2);  // sg1 = −sg2
    if (a2_ > 0.0) v += sg2_ * a2_ * std::log((ax + r2) / a2_);
    if (a1_ > 0.0) v -= sg1_ * a1_ * std::log((ax + r1) / a1_);
    return X > 0.0 ? v : -v;
  }

 private:
  static double sign(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }
  double a1_, a2_, sg1_, sg2_, S1sq_, S2sq_;
};

void validate_gap(const ContactGapView& g) {
  const std::size_t n = g.s.size();
  if (n < 3)
    throw std::invalid_argument("EKP: the contact gap needs at least 3 lateral samples, got " + std::to_string(n));
  if (g.separation.size() != n || g.longitudinal_curvature.size() != n)
    throw std::invalid_argument("EKP: contact gap arrays s (" + std::to_string(n) + "), separation (" +
                                std::to_string(g.separation.size()) + ") and longitudinal_curvature (" +
                                std::to_string(g.longitudinal_curvature.size()) + ") must have the same length");
  if (!std::isfinite(g.contact_angle))
    throw std::invalid_argument("EKP: contact angle must be finite, got " + num(g.contact_angle));
  if (gap_samples_valid(g)) return;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(g.s[i]) || !std::isfinite(g.separation[i]) || !std::isfinite(g.longitudinal_curvature[i]))
      throw std::invalid_argument("EKP: contact gap sample " + std::to_string(i) + " is not finite");
    if (i > 0 && !(g.s[i] > g.s[i - 1]))
      throw std::invalid_argument("EKP: contact gap s must be strictly ascending (s[" + std::to_string(i) +
                                  "] = " + num(g.s[i]) + " m after " + num(g.s[i - 1]) + " m)");
  }
}

// s where the linear interpolant of `sep` between samples i and i+1 equals `level`.
double crossing(const ContactGapView& g, std::size_t i, double level) {
  const double h0 = g.separation[i], h1 = g.separation[i + 1];
  const double t = (level - h0) / (h1 - h0);
  return g.s[i] + std::clamp(t, 0.0, 1.0) * (g.s[i + 1] - g.s[i]);
}
// Normal displacement at the point (x_m, s_m) due to the cell pressures of patch p at unit scale
// (eq. 34 denominator, without 1/(π E*)): exact rectangle integrals of 1/r for cells within two
// cell sizes h, the corrected midpoint rule (relative error ~ (h/r)⁴/80) beyond 3 h, and a
// smoothstep blend in between (so N(δ) has no jumps when cells cross the switching distance).
double unit_displacement(const ContactPatchField& field, int p, double ds, double s_m, double x_m) {
  const int ns = field.strips_per_patch(), nc = field.cells_per_strip();
  double u_unit = 0.0;
  for (int j = 0; j < ns; ++j) {
    const int js = p * ns + j;
    const double xl = field.strip_x_leading[js];
    const double a = 0.5 * (xl - field.strip_x_trailing[js]);
    if (a <= 0.0) continue;
    const double dx = 2.0 * a / nc;
    const double S1 = field.strip_s[js] - 0.5 * ds - s_m, S2 = S1 + ds, Sc = S1 + 0.5 * ds;
    const double dist_s = S1 > 0.0 ? S1 : (S2 < 0.0 ? -S2 : 0.0);
    const double hmax = std::max(dx, ds);
    const double far2 = 9.0 * hmax * hmax;
    const double* pk = &field.pressure[js * nc];
    // Corrected midpoint rule (error ~ (h/r)⁴/80 relative) for one cell, per unit dx ds.
    const double x0 = xl - x_m - 0.5 * dx, Sc2 = Sc * Sc, cx = dx * dx / 24.0, cs = ds * ds / 24.0;
    auto far_rule = [&](int k) {
      const double Xc = x0 - k * dx;
      const double X2c = Xc * Xc;
      const double r2 = X2c + Sc2;
      const double inv_r = 1.0 / std::sqrt(r2), inv_r2 = inv_r * inv_r;  // one division per cell
      return inv_r + (cx * (2.0 * X2c - Sc2) + cs * (2.0 * Sc2 - X2c)) * (inv_r * inv_r2 * inv_r2);
    };
    // Cells closer than 3 h (index range [k_lo, k_hi], empty when the strip is far): exact
    // rectangle integral within 2 h, smoothstep blend toward the far-field rule between 2 h and
    // 3 h (keeps N(δ) continuously differentiable as cells cross the switching distance).
    int k_lo = nc, k_hi = nc - 1;
    if (dist_s * dist_s < far2) {
      const double reach = std::sqrt(far2 - dist_s * dist_s);
      k_lo = std::max(0, static_cast<int>(std::floor((xl - x_m - reach) / dx)) - 1);
      k_hi = std::min(nc - 1, static_cast<int>(std::ceil((xl - x_m + reach) / dx)));
      if (k_lo > k_hi) k_lo = nc, k_hi = nc - 1;
    }
    double acc0 = 0.0, acc1 = 0.0;
    const int n_before = std::min(k_lo, nc);
    int k = 0;
    for (; k + 1 < n_before; k += 2) {
      acc0 += pk[k] * far_rule(k);
      acc1 += pk[k + 1] * far_rule(k + 1);
    }
    if (k < n_before) acc0 += pk[k] * far_rule(k);
    for (k = k_hi + 1; k + 1 < nc; k += 2) {
      acc0 += pk[k] * far_rule(k);
      acc1 += pk[k + 1] * far_rule(k + 1);
    }
    if (k < nc) acc0 += pk[k] * far_rule(k);
    double strip_u = (acc0 + acc1) * dx * ds;
    const StripEdgeIntegral G(S1, S2);
    double cached_x = 0.0, g_cached = 0.0;
    bool have_cache = false;
    for (int q2 = k_lo; q2 <= k_hi; ++q2) {
      // Consecutive cells share an edge: reuse the previous lower edge bit-for-bit.
      const double X2 = have_cache ? cached_x : xl - q2 * dx - x_m, X1 = X2 - dx;
      const double dist_x = X1 > 0.0 ? X1 : (X2 < 0.0 ? -X2 : 0.0);
      const double dist2 = dist_x * dist_x + dist_s * dist_s;
      if (!(dist2 < far2)) {
        strip_u += pk[q2] * far_rule(q2) * dx * ds;
        have_cache = false;
        continue;
      }
      const double t = std::sqrt(dist2) / hmax - 2.0;
      const double w_far = t <= 0.0 ? 0.0 : t * t * (3.0 - 2.0 * t);
      const double g_hi = have_cache ? g_cached : G(X2), g_lo = G(X1);
      double I = (1.0 - w_far) * (g_hi - g_lo);
      if (w_far > 0.0) I += w_far * far_rule(q2) * dx * ds;  // dist > 2 h here: r > 0
      strip_u += pk[q2] * I;
      cached_x = X1;
      g_cached = g_lo;
      have_cache = true;
    }
    u_unit += strip_u;
  }
  return u_unit;
}
}  // namespace

double rectangle_inverse_distance_integral(double x1, double x2, double s1, double s2) {
  return inverse_distance_primitive(x2, s2) - inverse_distance_primitive(x1, s2) -
         inverse_distance_primitive(x2, s1) + inverse_distance_primitive(x1, s1);
}

EkpNormalSolver::EkpNormalSolver(const EkpSettings& settings) : settings_(settings) {
  if (!(settings.youngs_modulus > 0.0) || !std::isfinite(settings.youngs_modulus))
    throw std::invalid_argument("EKP: Young's modulus must be > 0 Pa, got " + num(settings.youngs_modulus));
  if (!(settings.poisson_ratio >= 0.0 && settings.poisson_ratio < 0.5))
    throw std::invalid_argument("EKP: Poisson's ratio must be in [0, 0.5), got " + num(settings.poisson_ratio));
  if (!(settings.virtual_penetration_factor > 0.0 && settings.virtual_penetration_factor <= 1.0))
    throw std::invalid_argument("EKP: virtual penetration factor ε must be in (0, 1], got " +
                                num(settings.virtual_penetration_factor));
  contact_modulus_ = settings.youngs_modulus / (2.0 * (1.0 - settings.poisson_ratio * settings.poisson_ratio));
}

void EkpNormalSolver::solve(const ContactGapView& gap, double approach, double yaw, WheelSide side,
                            ContactPatchField& field) const {
  if (!std::isfinite(approach)) throw std::invalid_argument("EKP: approach must be finite, got " + num(approach));
  if (!std::isfinite(yaw)) throw std::invalid_argument("EKP: yaw angle must be finite, got " + num(yaw));
  field.reset_totals();  // the cells made valid below are all written (set_normal_cell, clear_slip)
  field.side = side;
  if (!(approach > 0.0)) return;  // separated surfaces: no contact, not an error
  validate_gap(gap);
  field.approach = approach;

  const double eps = settings_.virtual_penetration_factor;
  const double sigma = lateral_sign(side);
  const double shear = -yaw * std::cos(gap.contact_angle) * sigma;  // x_c = shear · s
  const int ns = field.strips_per_patch(), nc = field.cells_per_strip();
  const std::size_t n = gap.s.size();
  std::size_t i = 0;
  while (i < n) {
    if (!(gap.separation[i] < approach)) {
      ++i;
      continue;
    }
    // Connected interpenetration region [i0, i1] (in samples): one patch.
    const std::size_t i0 = i;
    while (i < n && gap.separation[i] < approach) ++i;
    const std::size_t i1 = i - 1;
    std::size_t im = i0;
    for (std::size_t q = i0; q <= i1; ++q)
      if (gap.separation[q] < gap.separation[im]) im = q;
    const double h_min = gap.separation[im];
    const double dp = approach - h_min;
    const double level = h_min + eps * dp;
    std::size_t ia = i0, ib = i1;
    while (!(gap.separation[ia] < level)) ++ia;
    while (!(gap.separation[ib] < level)) --ib;
    if (ia == 0 || ib == n - 1)
      throw std::runtime_error("EKP: the interpenetration region reaches the end of the contact gap's lateral range (s = " +
                               num(ia == 0 ? gap.s.front() : gap.s.back()) +
                               " m); the gap must be tabulated over a wider range of s");
    const int p = field.n_patches;
    if (p >= field.max_patches())
      throw std::runtime_error("EKP: more than " + std::to_string(field.max_patches()) +
                               " separate contact patches; construct the contact field with a larger max_patches");
    const double s_lo = crossing(gap, ia - 1, level);
    const double s_hi = crossing(gap, ib, level);
    const double ds = (s_hi - s_lo) / ns;
    const double s_m = gap.s[im];
    const double x_m = shear * s_m;

    // Strip geometry and unit-scale (P = 1) cell pressures.
    std::size_t q = ia - 1;
    double sum_a2 = 0.0, max_a = 0.0, area = 0.0, length = 0.0;
    for (int j = 0; j < ns; ++j) {
      const double sj = s_lo + (j + 0.5) * ds;
      while (q + 2 < n && gap.s[q + 1] < sj) ++q;
      const double t = (sj - gap.s[q]) / (gap.s[q + 1] - gap.s[q]);
      const double sep = gap.separation[q] + t * (gap.separation[q + 1] - gap.separation[q]);
      const double kap = gap.longitudinal_curvature[q] + t * (gap.longitudinal_curvature[q + 1] - gap.longitudinal_curvature[q]);
      const double g = level - sep;
      double a = 0.0;
      if (g > 0.0) {
        if (!(kap > 0.0))
          throw std::invalid_argument("EKP: longitudinal curvature must be > 0 1/m inside the contact, got " + num(kap) +
                                      " at s = " + num(sj) + " m");
        a = std::sqrt(2.0 * g / kap);
      }
      const double xc = shear * sj;
      const int js = p * ns + j;
      field.strip_s[js] = sj;
      field.strip_width[js] = ds;
      field.strip_x_trailing[js] = xc - a;
      field.strip_x_leading[js] = xc + a;
      const double dx = 2.0 * a / nc;
      for (int k = 0; k < nc; ++k) {
        const double u = 1.0 - (2.0 * k + 1.0) / nc;
        field.set_normal_cell(js * nc + k, xc + a * u, sj, dx, a * field.unit_shape[k]);
      }
      field.clear_slip(js * nc, nc);
      sum_a2 += a * a;
      max_a = std::max(max_a, a);
      area += 2.0 * a * ds;
      length = std::max(length, 2.0 * a);
    }

    // Degenerate resolution: every strip centre fell outside a non-convex virtual region (only
    // possible with very few strips); nothing of this region is resolved, so it carries no load.
    if (sum_a2 == 0.0) continue;

    const double u_unit = unit_displacement(field, p, ds, s_m, x_m);
    if (!(u_unit > 0.0) || !std::isfinite(u_unit))
      throw std::runtime_error("EKP: internal error, displacement integral at the max-penetration point is " +
                               num(u_unit) + " (patch width " + num(s_hi - s_lo) + " m)");
    // Displacement condition (eq. 34): (1/(π E*)) P u_unit = δ_p.
    const double P = pi * contact_modulus_ * dp / u_unit;
    for (int c = p * ns * nc; c < (p + 1) * ns * nc; ++c) field.pressure[c] *= P;

    auto& sum = field.patches[p];
    sum.normal_force = P * ds * (pi / 2.0) * sum_a2;
    sum.penetration = dp;
    sum.virtual_penetration = eps * dp;
    sum.s_max_penetration = s_m;
    sum.x_max_penetration = x_m;
    sum.s_min = s_lo;
    sum.s_max = s_hi;
    sum.length = length;
    sum.width = s_hi - s_lo;
    sum.area = area;
    sum.max_pressure = P * max_a;
    const double kap_m = gap.longitudinal_curvature[im];
    sum.p0 = kap_m > 0.0 ? P * std::sqrt(2.0 * eps * dp / kap_m) : 0.0;
    // Equivalent ellipse (Kik–Piotrowski 2008): same area, a_e/b_e = length/width.
    const double r = std::sqrt(area / pi);
    sum.equivalent_semi_axis_x = r * std::sqrt(length / sum.width);
    sum.equivalent_semi_axis_y = r * std::sqrt(sum.width / length);
    field.normal_force += sum.normal_force;
    field.area += area;
    field.n_patches = p + 1;
  }
}

double EkpNormalSolver::solve_for_load(const ContactGapView& gap, double normal_force, double yaw, WheelSide side,
                                       ContactPatchField& field) const {
  if (!(normal_force > 0.0) || !std::isfinite(normal_force))
    throw std::invalid_argument("EKP: normal load must be finite and > 0 N, got " + num(normal_force));
  validate_gap(gap);
  const double target = std::log(normal_force);
  // Residual in log–log form: N ∝ δ^{3/2} for a Hertzian gap, so the secant is nearly exact.
  auto residual = [&](double log_delta) {
    solve(gap, std::exp(log_delta), yaw, side, field);
    return field.normal_force > 0.0 ? std::log(field.normal_force) - target : -HUGE_VAL;
  };
  // Starting guess from Hertz with the curvatures at the contact point (if both are available).
  double guess = 1e-4;
  {
    const auto it = std::lower_bound(gap.s.begin(), gap.s.end(), 0.0);
    const std::size_t i0 = std::min<std::size_t>(static_cast<std::size_t>(it - gap.s.begin()), gap.s.size() - 1);
    const double kap0 = gap.longitudinal_curvature[i0];
    if (kap0 > 0.0 && gap.transverse_curvature > 0.0) {
      const HertzContact hz(0.5 * kap0, 0.5 * gap.transverse_curvature, settings_.youngs_modulus, settings_.poisson_ratio);
      guess = hz.from_load(normal_force).approach;
    }
  }
  double ul = std::log(guess), fl = residual(ul);
  double uh = ul, fh = fl;
  int expand = 0;
  if (fl < 0.0) {
    while (fh < 0.0) {
      if (++expand > 80) throw std::runtime_error("EKP: could not bracket the approach for load " + num(normal_force) + " N");
      ul = uh;
      fl = fh;
      uh += std::log(2.0);
      fh = residual(uh);
    }
  } else {
    while (fl >= 0.0) {
      if (++expand > 80) throw std::runtime_error("EKP: could not bracket the approach for load " + num(normal_force) + " N");
      uh = ul;
      fh = fl;
      ul -= std::log(2.0);
      fl = residual(ul);
    }
  }
  // Illinois false position on [ul, uh] with fl < 0 ≤ fh; bisection while fl is −∞ (no contact).
  int last_side = 0;
  double u = uh;
  for (int it = 0; it < 200; ++it) {
    u = std::isfinite(fl) ? uh - fh * (uh - ul) / (fh - fl) : 0.5 * (ul + uh);
    if (!(u > ul && u < uh)) u = 0.5 * (ul + uh);
    const double f = residual(u);
    if (std::abs(f) < 1e-13 || uh - ul < 1e-14) break;
    if (f < 0.0) {
      ul = u;
      fl = f;
      if (last_side == -1) fh *= 0.5;
      last_side = -1;
    } else {
      uh = u;
      fh = f;
      if (last_side == 1 && std::isfinite(fl)) fl *= 0.5;
      last_side = 1;
    }
  }
  const double delta = std::exp(u);
  solve(gap, delta, yaw, side, field);
  return delta;
}

}  // namespace wtsim::contact
