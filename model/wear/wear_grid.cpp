#include "model/wear/wear_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace wtsim::wear {

std::size_t WearGridSpec::nx() const { return std::size_t(std::llround((x_end - x_start) / dx)); }
std::size_t WearGridSpec::ns() const { return std::size_t(std::llround((s_max - s_min) / ds)); }

WearGrid::WearGrid(const WearGridSpec& spec) : spec_(spec) {
  if (!(spec.dx > 0.0) || !(spec.ds > 0.0) || !(spec.x_end > spec.x_start) || !(spec.s_max > spec.s_min))
    throw std::invalid_argument("wear grid: the section and the lateral band must be non-empty with positive steps");
  nx_ = spec.nx();
  ns_ = spec.ns();
  if (nx_ == 0 || ns_ == 0) throw std::invalid_argument("wear grid: fewer than one cell along X or s");
  // the section is a whole number of cells (the end moves to the last cell edge)
  spec_.x_end = spec.x_start + double(nx_) * spec.dx;
  spec_.s_max = spec.s_min + double(ns_) * spec.ds;
  depth_.assign(nx_ * ns_, 0.0);
}

void WearGrid::add_rectangle(double x0, double x1, double s0, double s1, double volume) {
  const double area = (x1 - x0) * (s1 - s0);
  if (!(area > 0.0) || volume == 0.0) return;
  const double density = volume / area;  // m³ per m² of rectangle = depth over the rectangle
  const double gx0 = (x0 - spec_.x_start) / spec_.dx, gx1 = (x1 - spec_.x_start) / spec_.dx;
  const double gs0 = (s0 - spec_.s_min) / spec_.ds, gs1 = (s1 - spec_.s_min) / spec_.ds;
  const long i_lo = std::max(0L, long(std::floor(gx0))), i_hi = std::min(long(nx_) - 1, long(std::floor(gx1)));
  const long j_lo = std::max(0L, long(std::floor(gs0))), j_hi = std::min(long(ns_) - 1, long(std::floor(gs1)));
  double inside = 0.0;
  const double cell_area = spec_.dx * spec_.ds;
  for (long i = i_lo; i <= i_hi; ++i) {
    const double ox = std::min(gx1, double(i + 1)) - std::max(gx0, double(i));
    if (ox <= 0.0) continue;
    for (long j = j_lo; j <= j_hi; ++j) {
      const double os = std::min(gs1, double(j + 1)) - std::max(gs0, double(j));
      if (os <= 0.0) continue;
      const double v = density * ox * os * cell_area;  // overlap area in grid units × cell area
      depth_[std::size_t(i) * ns_ + std::size_t(j)] += v / cell_area;
      inside += v;
    }
  }
  outside_ += volume - inside;
}

double WearGrid::deposit(const contact::ContactPatchField& f, double x_contact, double s_contact, double distance,
                         double rolling_speed, const WearLawParameters& law) {
  double total = 0.0;
  const int cells = f.cells_per_strip();
  for (int strip = 0; strip < f.n_strips(); ++strip) {
    const double width = f.strip_width[std::size_t(strip)];
    if (!(width > 0.0)) continue;
    for (int k = 0; k < cells; ++k) {
      const std::size_t c = std::size_t(strip) * std::size_t(cells) + std::size_t(k);
      const double dx = f.cell_dx[c];
      if (!(dx > 0.0) || !(f.pressure[c] > 0.0)) continue;
      CellWearInput in;
      in.work_density = f.work_density[c];
      in.pressure = f.pressure[c];
      in.traction = std::hypot(f.traction_x[c], f.traction_y[c]);
      in.rolling_speed = rolling_speed;
      const double volume = depth_per_distance(law, in) * dx * width * distance;
      if (volume == 0.0) continue;
      total += volume;
      const double xc = x_contact + f.cell_x[c], sc = s_contact + f.cell_s[c];
      add_rectangle(xc - 0.5 * dx, xc + 0.5 * dx, sc - 0.5 * width, sc + 0.5 * width, volume);
    }
  }
  return total;
}

double WearGrid::volume_in_grid() const {
  double v = 0.0;
  for (double d : depth_) v += d;
  return v * spec_.dx * spec_.ds;
}

}  // namespace wtsim::wear
