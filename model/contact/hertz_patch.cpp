#include "model/contact/hertz_patch.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace wtsim::contact {

void fill_hertz_patch(const HertzSolution& hz, WheelSide side, ContactPatchField& field) {
  field.reset_totals();  // every cell made valid below is written (set_normal_cell, clear_slip)
  field.side = side;
  if (!hz.in_contact()) return;
  const double a = hz.semi_axis_x, b = hz.semi_axis_y;
  const int ns = field.strips_per_patch(), nc = field.cells_per_strip();
  const double ds = 2.0 * b / ns;
  double discrete_load = 0.0, max_len = 0.0, area = 0.0;
  for (int j = 0; j < ns; ++j) {
    const double sj = -b + (j + 0.5) * ds;
    const double aj = a * std::sqrt(std::max(0.0, 1.0 - (sj / b) * (sj / b)));
    field.strip_s[j] = sj;
    field.strip_width[j] = ds;
    field.strip_x_trailing[j] = -aj;
    field.strip_x_leading[j] = aj;
    const double dx = 2.0 * aj / nc;
    for (int k = 0; k < nc; ++k) {
      const int c = j * nc + k;
      const double x = aj - (k + 0.5) * dx;
      field.set_normal_cell(c, x, sj, dx,
                            hz.max_pressure * std::sqrt(std::max(0.0, 1.0 - (x / a) * (x / a) - (sj / b) * (sj / b))));
      discrete_load += field.pressure[c] * dx * ds;
    }
    field.clear_slip(j * nc, nc);
    max_len = std::max(max_len, 2.0 * aj);
    area += 2.0 * aj * ds;
  }
  const double scale = hz.normal_force / discrete_load;
  for (int c = 0; c < ns * nc; ++c) field.pressure[c] *= scale;

  field.n_patches = 1;
  field.approach = hz.approach;
  field.normal_force = hz.normal_force;
  field.area = area;
  auto& s = field.patches[0];
  s.normal_force = hz.normal_force;
  s.penetration = hz.approach;
  s.virtual_penetration = hz.approach;
  s.s_min = -b;
  s.s_max = b;
  s.length = max_len;
  s.width = 2.0 * b;
  s.area = area;
  s.max_pressure = hz.max_pressure;
  s.p0 = hz.max_pressure;
  s.equivalent_semi_axis_x = a;
  s.equivalent_semi_axis_y = b;
}

}  // namespace wtsim::contact
