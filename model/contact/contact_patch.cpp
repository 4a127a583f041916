#include "model/contact/contact_patch.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace wtsim::contact {

ContactPatchField::ContactPatchField(int max_patches, int strips_per_patch, int cells_per_strip)
    : max_patches_(max_patches), strips_per_patch_(strips_per_patch), cells_per_strip_(cells_per_strip) {
  if (max_patches < 1 || max_patches > 64)
    throw std::invalid_argument("ContactPatchField: max_patches must be in [1, 64], got " + std::to_string(max_patches));
  if (strips_per_patch < 1 || strips_per_patch > 10000)
    throw std::invalid_argument("ContactPatchField: strips per patch must be in [1, 10000], got " +
                                std::to_string(strips_per_patch));
  if (cells_per_strip < 1 || cells_per_strip > 10000)
    throw std::invalid_argument("ContactPatchField: cells per strip must be in [1, 10000], got " +
                                std::to_string(cells_per_strip));
  const auto ns = static_cast<std::size_t>(max_patches) * strips_per_patch;
  const auto nc = ns * cells_per_strip;
  patches.resize(max_patches);
  for (auto* v : {&strip_s, &strip_width, &strip_x_trailing, &strip_x_leading}) v->assign(ns, 0.0);
  for (auto* v : {&cell_x, &cell_s, &cell_dx, &pressure, &traction_x, &traction_y, &work_density}) v->assign(nc, 0.0);
  slip.assign(nc, 0);
  unit_shape.resize(cells_per_strip);
  double sum = 0.0;
  for (int k = 0; k < cells_per_strip; ++k) {
    const double u = 1.0 - (2.0 * k + 1.0) / cells_per_strip;
    unit_shape[k] = std::sqrt(1.0 - u * u);
    sum += unit_shape[k];
  }
  const double norm = (std::numbers::pi / 2.0) / (2.0 * sum / cells_per_strip);
  for (auto& v : unit_shape) v *= norm;
}

void ContactPatchField::clear_tangential() {
  const auto nc = static_cast<std::size_t>(n_cells());
  std::fill_n(traction_x.begin(), nc, 0.0);
  std::fill_n(traction_y.begin(), nc, 0.0);
  std::fill_n(work_density.begin(), nc, 0.0);
  std::fill_n(slip.begin(), nc, std::uint8_t{0});
  reset_tangential_totals();
}

void ContactPatchField::reset_tangential_totals() {
  fx = fy = mz = wear_number = frictional_work = 0.0;
  for (int p = 0; p < n_patches; ++p) {
    auto& s = patches[p];
    s.fx = s.fy = s.mz = s.adhesion_fraction = s.wear_number = s.wear_number_per_area = s.frictional_work = 0.0;
  }
}

void ContactPatchField::clear() {
  clear_tangential();
  reset_totals();
}

void ContactPatchField::reset_totals() {
  fx = fy = mz = wear_number = frictional_work = 0.0;
  n_patches = 0;
  approach = normal_force = area = 0.0;
  std::fill(patches.begin(), patches.end(), PatchSummary{});
}

void ContactPatchField::scale_normal_pressure(double factor) {
  if (!(factor >= 0.0)) throw std::invalid_argument("ContactPatchField: pressure factor must be >= 0");
  for (int c = 0; c < n_cells(); ++c) pressure[std::size_t(c)] *= factor;
  normal_force *= factor;
  for (int p = 0; p < n_patches; ++p) {
    auto& sum = patches[std::size_t(p)];
    sum.normal_force *= factor;
    sum.max_pressure *= factor;
    sum.p0 *= factor;
  }
}

}  // namespace wtsim::contact
