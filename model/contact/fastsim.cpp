#include "model/contact/fastsim.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "model/contact/kalker_coefficients.hpp"

namespace wtsim::contact {
namespace {
// Tangential results of cells [first, first + count) without contact: zero.
void zero_tangential_cells(ContactPatchField& field, int first, int count) {
  const auto b = static_cast<std::size_t>(first), n = static_cast<std::size_t>(count);
  std::fill_n(field.traction_x.begin() + b, n, 0.0);
  std::fill_n(field.traction_y.begin() + b, n, 0.0);
  std::fill_n(field.work_density.begin() + b, n, 0.0);
  std::fill_n(field.slip.begin() + b, n, std::uint8_t{0});
}
}  // namespace

Fastsim::Fastsim(const FastsimSettings& settings) : settings_(settings) {
  if (!(settings.youngs_modulus > 0.0) || !std::isfinite(settings.youngs_modulus))
    throw std::invalid_argument("FASTSIM: Young's modulus must be > 0 Pa, got " + std::to_string(settings.youngs_modulus));
  if (!(settings.poisson_ratio >= 0.0 && settings.poisson_ratio < 0.5))
    throw std::invalid_argument("FASTSIM: Poisson's ratio must be in [0, 0.5), got " + std::to_string(settings.poisson_ratio));
  shear_modulus_ = settings.youngs_modulus / (2.0 * (1.0 + settings.poisson_ratio));
}

void Fastsim::solve(const Creepages& cr, double mu, ContactPatchField& field, double spin_pole_s) const {
  if (!(mu > 0.0) || !std::isfinite(mu))
    throw std::invalid_argument("FASTSIM: friction coefficient must be finite and > 0, got " + std::to_string(mu));
  if (!std::isfinite(cr.longitudinal) || !std::isfinite(cr.lateral) || !std::isfinite(cr.spin))
    throw std::invalid_argument("FASTSIM: creepages must be finite, got xi = " + std::to_string(cr.longitudinal) +
                                ", eta = " + std::to_string(cr.lateral) + ", phi = " + std::to_string(cr.spin) + " 1/m");
  // Every valid cell is written below (a strip or patch without contact gets zeros), so only the
  // totals need resetting: no clearing pass over the cell arrays.
  field.reset_tangential_totals();
  const double xi = cr.longitudinal, eta = cr.lateral, phi = cr.spin;
  const double sigma = lateral_sign(field.side);
  const int ns = field.strips_per_patch(), nc = field.cells_per_strip();

  for (int p = 0; p < field.n_patches; ++p) {
    auto& sum = field.patches[p];
    const double ae = sum.equivalent_semi_axis_x, be = sum.equivalent_semi_axis_y;
    if (!(ae > 0.0 && be > 0.0)) {
      zero_tangential_cells(field, p * ns * nc, ns * nc);
      continue;
    }
    auto flex = fastsim_flexibilities(ae, be, shear_modulus_, settings_.poisson_ratio);
    if (settings_.flexibility == FlexibilityModel::single_weighted) {
      const double L = weighted_flexibility(flex, std::sqrt(ae * be), xi, eta, phi);
      flex = {L, L, L};
    }
    const double gx = xi / flex.l1, gy = eta / flex.l2, gs = phi / flex.l3;  // traction slopes, Pa/m
    double fx = 0.0, fy = 0.0, mz = 0.0, adhesion_area = 0.0, work = 0.0;
    for (int j = 0; j < ns; ++j) {
      const int js = p * ns + j;
      const double xl = field.strip_x_leading[js];
      const double len = xl - field.strip_x_trailing[js];
      if (len <= 0.0) {
        zero_tangential_cells(field, js * nc, nc);
        continue;
      }
      const double y = sigma * (field.strip_s[js] - spin_pole_s);  // from the spin pole
      const double ds = field.strip_width[js];
      const double dx = len / nc;
      const double dA = dx * ds;
      double px = 0.0, py = 0.0, x_prev = xl;
      // the strip's cells through local pointers: the byte stores of the slip map may alias any
      // buffer pointer in memory, which would be reloaded per cell
      const int c0 = js * nc;
      const double* cell_x = field.cell_x.data() + c0;
      const double* pressure = field.pressure.data() + c0;
      double* traction_x = field.traction_x.data() + c0;
      double* traction_y = field.traction_y.data() + c0;
      double* work_density = field.work_density.data() + c0;
      std::uint8_t* slip = field.slip.data() + c0;
      for (int c = 0; c < nc; ++c) {
        const double x = cell_x[c];
        const double h = x_prev - x;  // dx/2 for the first cell, dx afterwards
        const double x_mid = 0.5 * (x_prev + x);
        // Elastic trial step from the upstream point (adhesion).
        const double qx = px - h * (gx - gs * y);
        const double qy = py - h * (gy + gs * x_mid);
        const double bound = mu * pressure[c];
        const double q2 = qx * qx + qy * qy;
        if (q2 <= bound * bound) {
          px = qx;
          py = qy;
          adhesion_area += dA;
          slip[c] = 0;
          work_density[c] = 0.0;
        } else {
          const double scale = bound / std::sqrt(q2);
          px = qx * scale;
          py = qy * scale;
          slip[c] = 1;
          // Slip per unit rolling distance s = L (p − p_trial) / h; work density −p·s ≥ 0.
          const double sx = flex.l1 * (px - qx) / h, sy = flex.l2 * (py - qy) / h;
          work_density[c] = -(px * sx + py * sy);
          work += work_density[c] * dA;
        }
        traction_x[c] = px;
        traction_y[c] = py;
        fx += px * dA;
        fy += py * dA;
        mz += (x * py - y * px) * dA;
        x_prev = x;
      }
    }
    sum.fx = fx;
    sum.fy = fy;
    sum.mz = mz;
    sum.adhesion_fraction = sum.area > 0.0 ? adhesion_area / sum.area : 0.0;
    sum.wear_number = -(fx * xi + fy * eta);
    sum.wear_number_per_area = sum.area > 0.0 ? sum.wear_number / sum.area : 0.0;
    sum.frictional_work = work;
    field.fx += fx;
    field.fy += fy;
    field.mz += mz;
    field.wear_number += sum.wear_number;
    field.frictional_work += work;
  }
}

}  // namespace wtsim::contact
