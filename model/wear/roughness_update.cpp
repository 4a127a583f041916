#include "model/wear/roughness_update.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wtsim::wear {

GenerationUpdate apply_generation_wear(RoughnessMap& r, const std::vector<double>& mix_wear, bool adaptive,
                                       double limit) {
  if (mix_wear.size() != r.nx * r.ns) throw std::invalid_argument("generation wear: grid size mismatch");
  std::vector<double> column_mean(r.ns, 0.0);
  for (std::size_t i = 0; i < r.nx; ++i)
    for (std::size_t j = 0; j < r.ns; ++j) column_mean[j] += mix_wear[i * r.ns + j];
  for (double& m : column_mean) m /= double(r.nx);
  double max_fluct = 0.0;
  for (std::size_t i = 0; i < r.nx; ++i)
    for (std::size_t j = 0; j < r.ns; ++j)
      max_fluct = std::max(max_fluct, std::abs(mix_wear[i * r.ns + j] - column_mean[j]));
  GenerationUpdate u;
  if (adaptive) {
    if (!(max_fluct > 0.0))
      throw std::runtime_error("no wear fluctuation on the growth section in this generation (no contact, or zero "
                               "wear rate): the adaptive update cannot scale it");
    u.scale = limit / max_fluct;
  } else {
    u.scale = 1.0;
  }
  u.max_change = u.scale * max_fluct;
  double volume = 0.0, weighted_depth = 0.0;
  for (std::size_t j = 0; j < r.ns; ++j) {
    const double column_volume = u.scale * column_mean[j] * double(r.nx) * r.dx * r.ds;
    r.lateral_weight[j] += column_volume;
    volume += column_volume;
    weighted_depth += column_volume * u.scale * column_mean[j];
  }
  for (std::size_t i = 0; i < r.nx; ++i)
    for (std::size_t j = 0; j < r.ns; ++j) r.height[i * r.ns + j] -= u.scale * (mix_wear[i * r.ns + j] - column_mean[j]);
  u.mean_worn_depth = volume > 0.0 ? weighted_depth / volume : 0.0;
  return u;
}

std::vector<double> contact_line_roughness(const RoughnessMap& r) {
  double total = 0.0;
  for (double w : r.lateral_weight) total += w;
  std::vector<double> line(r.nx, 0.0);
  for (std::size_t i = 0; i < r.nx; ++i) {
    double sum = 0.0;
    for (std::size_t j = 0; j < r.ns; ++j)
      sum += (total > 0.0 ? r.lateral_weight[j] / total : 1.0 / double(r.ns)) * r.height[i * r.ns + j];
    line[i] = sum;
  }
  return line;
}

}  // namespace wtsim::wear
