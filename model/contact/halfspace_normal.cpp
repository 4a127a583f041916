#include "model/contact/halfspace_normal.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/contact/ekp.hpp"
#include "model/contact/hertz.hpp"

namespace wtsim::contact {
namespace {

/// Linear interpolation of separation and longitudinal curvature at s (inside the gap grid).
void gap_at(const ContactGapView& gap, double s, double& separation, double& curvature) {
  const auto& g = gap.s;
  const auto it = std::upper_bound(g.begin(), g.end(), s);
  const std::size_t i = std::clamp<std::size_t>(std::size_t(it - g.begin()), 1, g.size() - 1) - 1;
  const double t = (s - g[i]) / (g[i + 1] - g[i]);
  separation = gap.separation[i] + t * (gap.separation[i + 1] - gap.separation[i]);
  curvature = gap.longitudinal_curvature[i] + t * (gap.longitudinal_curvature[i + 1] - gap.longitudinal_curvature[i]);
}

struct Grid {
  int j0 = 0, ns = 0, half_x = 0;          // s_j = (j0 + j) d, x_i = i d, i ∈ [−half_x, half_x]
  std::vector<int> ix, js;                 // candidate cells
  std::vector<double> h;                   // their gap, m
};

Grid make_grid(const ContactGapView& gap, double level, double d) {
  if (gap.separation.front() <= level || gap.separation.back() <= level)
    throw std::runtime_error("half-space normal contact: the region with gap below " + std::to_string(level * 1e6) +
                             " um reaches the end of the tabulated gap; the gap must cover a wider range of s");
  Grid g;
  const int jlo = int(std::floor(gap.s.front() / d)) + 1, jhi = int(std::ceil(gap.s.back() / d)) - 1;
  int first = jhi + 1, last = jlo - 1;
  double x_max = 0.0;
  for (int j = jlo; j <= jhi; ++j) {
    double sep, kap;
    gap_at(gap, j * d, sep, kap);
    if (sep > level) continue;
    if (!(kap > 0.0))
      throw std::runtime_error("half-space normal contact: longitudinal curvature " + std::to_string(kap) +
                               " 1/m <= 0 inside the contact at s = " + std::to_string(j * d) + " m");
    first = std::min(first, j), last = std::max(last, j);
    x_max = std::max(x_max, std::sqrt(2.0 * (level - sep) / kap));
  }
  if (first > last) throw std::runtime_error("half-space normal contact: no cell below the gap level");
  g.j0 = first - 1;
  g.ns = last - first + 3;
  g.half_x = int(std::ceil(x_max / d)) + 1;
  for (int j = 0; j < g.ns; ++j) {
    double sep, kap;
    gap_at(gap, (g.j0 + j) * d, sep, kap);
    for (int i = -g.half_x; i <= g.half_x; ++i) {
      const double x = i * d, h = sep + 0.5 * kap * x * x;
      if (h > level) continue;
      g.ix.push_back(i), g.js.push_back(j), g.h.push_back(h);
    }
  }
  return g;
}

}  // namespace

HalfspaceNormalSolution solve_halfspace_normal(const ContactGapView& gap, double normal_force,
                                               const HalfspaceNormalSettings& st, WheelSide side,
                                               ContactPatchField& field) {
  if (!(st.youngs_modulus > 0.0)) throw std::invalid_argument("half-space normal contact: Young's modulus must be > 0 Pa");
  if (!(st.poisson_ratio >= 0.0 && st.poisson_ratio < 0.5))
    throw std::invalid_argument("half-space normal contact: Poisson's ratio must be in [0, 0.5)");
  if (!(st.cell_size > 0.0)) throw std::invalid_argument("half-space normal contact: the cell size must be > 0 m");
  if (!(normal_force > 0.0) || !std::isfinite(normal_force))
    throw std::invalid_argument("half-space normal contact: the normal load must be > 0 N");
  if (gap.s.size() < 2) throw std::invalid_argument("half-space normal contact: the gap needs at least two points");
  const double d = st.cell_size, area = d * d;
  const double compliance = 2.0 * (1.0 - st.poisson_ratio * st.poisson_ratio) / (std::numbers::pi * st.youngs_modulus);
  // first level: the Hertz approach of the curvatures at s = 0 (or 0.1 mm for a conformal gap)
  double level = 1e-4;
  {
    double sep, kap;
    gap_at(gap, 0.0, sep, kap);
    const double A = 0.5 * kap, B = 0.5 * gap.transverse_curvature;
    if (A > 0.0 && B > 0.0) level = 1.5 * HertzContact(A, B, st.youngs_modulus, st.poisson_ratio).from_load(normal_force).approach;
  }
  for (int attempt = 0; attempt < 20; ++attempt, level *= 1.5) {
    const Grid g = make_grid(gap, level, d);
    const std::size_t n = g.h.size();
    // influence of a unit pressure on a cell at offset (|Δi|, |Δj|) cells
    const int nx = 2 * g.half_x + 1;
    std::vector<double> K(std::size_t(nx) * std::size_t(g.ns));
    for (int di = 0; di < nx; ++di)
      for (int dj = 0; dj < g.ns; ++dj)
        K[std::size_t(di) * std::size_t(g.ns) + std::size_t(dj)] =
            compliance * rectangle_inverse_distance_integral((di - 0.5) * d, (di + 0.5) * d, (dj - 0.5) * d, (dj + 0.5) * d);
    auto influence = [&](std::size_t a, std::size_t b) {
      return K[std::size_t(std::abs(g.ix[a] - g.ix[b])) * std::size_t(g.ns) + std::size_t(std::abs(g.js[a] - g.js[b]))];
    };
    // y = K x over all candidates, x sparse (only its nonzero entries contribute)
    std::vector<std::size_t> support;
    auto apply = [&](const std::vector<double>& x, std::vector<double>& y) {
      support.clear();
      for (std::size_t b = 0; b < n; ++b)
        if (x[b] != 0.0) support.push_back(b);
      for (std::size_t a = 0; a < n; ++a) {
        double s = 0.0;
        for (std::size_t b : support) s += influence(a, b) * x[b];
        y[a] = s;
      }
    };
    // Polonsky & Keer (1999) constrained conjugate gradients at prescribed load
    std::vector<double> p(n, normal_force / (area * double(n))), p_old(n), u(n), gres(n), t(n, 0.0), r(n);
    double G_old = 1.0, mean_g = 0.0;
    bool conjugate = false, converged = false;
    int it = 0;
    for (; it < st.max_iterations; ++it) {
      apply(p, u);
      double sum_g = 0.0;
      std::size_t in_contact = 0;
      for (std::size_t i = 0; i < n; ++i) {
        gres[i] = u[i] + g.h[i];
        if (p[i] > 0.0) sum_g += gres[i], ++in_contact;
      }
      mean_g = sum_g / double(in_contact);
      double G = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        gres[i] -= mean_g;
        if (p[i] > 0.0) G += gres[i] * gres[i];
      }
      for (std::size_t i = 0; i < n; ++i) t[i] = p[i] > 0.0 ? gres[i] + (conjugate ? G / G_old * t[i] : 0.0) : 0.0;
      G_old = G;
      apply(t, r);
      double mean_r = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        if (p[i] > 0.0) mean_r += r[i];
      mean_r /= double(in_contact);
      double num = 0.0, den = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        if (p[i] > 0.0) num += gres[i] * t[i], den += (r[i] - mean_r) * t[i];
      const double tau = den != 0.0 ? num / den : 0.0;
      p_old = p;
      for (std::size_t i = 0; i < n; ++i)
        if (p[i] > 0.0) p[i] = std::max(p[i] - tau * t[i], 0.0);
      bool overlap = false;
      for (std::size_t i = 0; i < n; ++i)
        if (p[i] == 0.0 && gres[i] < 0.0) p[i] = -tau * gres[i], overlap = true;  // penetrating, unloaded: load it
      conjugate = !overlap;
      double total = 0.0;
      for (double v : p) total += v;
      const double scale = normal_force / (area * total);
      double change = 0.0;
      for (std::size_t i = 0; i < n; ++i) p[i] *= scale, change += std::abs(p[i] - p_old[i]);
      if (change * area <= st.tolerance * normal_force) {
        converged = true;
        ++it;
        break;
      }
    }
    if (!converged)
      throw std::runtime_error("half-space normal contact: no convergence in " + std::to_string(st.max_iterations) +
                               " iterations");
    // approach: the mean of u + h over the loaded cells (u + h = δ there)
    apply(p, u);
    double sum = 0.0;
    std::size_t loaded = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (p[i] > 0.0) sum += u[i] + g.h[i], ++loaded;
    const double approach = sum / double(loaded);
    if (approach >= level) continue;  // a cell above the level could touch: larger grid
    // the result as one patch: strips = columns in s, cells = rows in x (k = 0 at the leading edge)
    field = ContactPatchField(1, g.ns, nx);
    field.side = side;
    HalfspaceNormalSolution sol;
    sol.approach = approach;
    sol.normal_force = normal_force;
    sol.iterations = it;
    sol.cells = int(n);
    double s_min = HUGE_VAL, s_max = -HUGE_VAL;
    for (int j = 0; j < g.ns; ++j) {
      const double s = (g.j0 + j) * d;
      field.strip_s[std::size_t(j)] = s;
      field.strip_width[std::size_t(j)] = d;
      field.strip_x_trailing[std::size_t(j)] = field.strip_x_leading[std::size_t(j)] = 0.0;
      for (int k = 0; k < nx; ++k) {
        const std::size_t c = std::size_t(field.cell_index(0, j, k));
        field.cell_x[c] = (g.half_x - k) * d;
        field.cell_s[c] = s;
        field.cell_dx[c] = d;
        field.pressure[c] = 0.0;
      }
    }
    std::vector<double> x_lo(std::size_t(g.ns), HUGE_VAL), x_hi(std::size_t(g.ns), -HUGE_VAL);
    for (std::size_t i = 0; i < n; ++i) {
      if (!(p[i] > 0.0)) continue;
      const std::size_t j = std::size_t(g.js[i]);
      field.pressure[std::size_t(field.cell_index(0, int(j), g.half_x - g.ix[i]))] = p[i];
      sol.max_pressure = std::max(sol.max_pressure, p[i]);
      sol.area += area;
      x_lo[j] = std::min(x_lo[j], g.ix[i] * d - 0.5 * d), x_hi[j] = std::max(x_hi[j], g.ix[i] * d + 0.5 * d);
      s_min = std::min(s_min, (g.j0 + int(j)) * d - 0.5 * d), s_max = std::max(s_max, (g.j0 + int(j)) * d + 0.5 * d);
    }
    for (int j = 0; j < g.ns; ++j)
      if (x_hi[std::size_t(j)] > x_lo[std::size_t(j)]) {
        field.strip_x_trailing[std::size_t(j)] = x_lo[std::size_t(j)];
        field.strip_x_leading[std::size_t(j)] = x_hi[std::size_t(j)];
        sol.length = std::max(sol.length, x_hi[std::size_t(j)] - x_lo[std::size_t(j)]);
      }
    sol.width = s_max - s_min;
    field.n_patches = 1;
    field.approach = approach;
    field.normal_force = normal_force;
    field.area = sol.area;
    auto& ps = field.patches[0];
    ps.normal_force = normal_force;
    ps.penetration = ps.virtual_penetration = approach;
    ps.s_min = s_min, ps.s_max = s_max;
    ps.length = sol.length, ps.width = sol.width, ps.area = sol.area;
    ps.max_pressure = ps.p0 = sol.max_pressure;
    // equivalent ellipse: same area, same length/width
    const double ratio = sol.length / sol.width;
    ps.equivalent_semi_axis_y = std::sqrt(sol.area / (std::numbers::pi * ratio));
    ps.equivalent_semi_axis_x = ratio * ps.equivalent_semi_axis_y;
    return sol;
  }
  throw std::runtime_error("half-space normal contact: the grid level did not reach the approach");
}

}  // namespace wtsim::contact
