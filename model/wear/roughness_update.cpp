#include "model/wear/roughness_update.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wtsim::wear {

namespace {

std::vector<double> column_means(const RoughnessMap& r, const std::vector<double>& mix_wear) {
  if (mix_wear.size() != r.nx * r.ns) throw std::invalid_argument("generation wear: grid size mismatch");
  std::vector<double> column_mean(r.ns, 0.0);
  for (std::size_t i = 0; i < r.nx; ++i)
    for (std::size_t j = 0; j < r.ns; ++j) column_mean[j] += mix_wear[i * r.ns + j];
  for (double& m : column_mean) m /= double(r.nx);
  return column_mean;
}

}  // namespace

double largest_wear_fluctuation(const RoughnessMap& r, const std::vector<double>& mix_wear) {
  const auto column_mean = column_means(r, mix_wear);
  double max_fluct = 0.0;
  for (std::size_t i = 0; i < r.nx; ++i)
    for (std::size_t j = 0; j < r.ns; ++j)
      max_fluct = std::max(max_fluct, std::abs(mix_wear[i * r.ns + j] - column_mean[j]));
  return max_fluct;
}

GenerationUpdate apply_generation_wear(RoughnessMap& r, const std::vector<double>& mix_wear, double scale) {
  const auto column_mean = column_means(r, mix_wear);
  GenerationUpdate u;
  u.scale = scale;
  u.max_change = scale * largest_wear_fluctuation(r, mix_wear);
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

GenerationUpdate apply_generation_wear(RoughnessMap& r, const std::vector<double>& mix_wear, bool adaptive,
                                       double limit) {
  if (!adaptive) return apply_generation_wear(r, mix_wear, 1.0);
  const double max_fluct = largest_wear_fluctuation(r, mix_wear);
  if (!(max_fluct > 0.0))
    throw std::runtime_error("no wear fluctuation on the growth section in this generation (no contact, or zero "
                             "wear rate): the adaptive update cannot scale it");
  return apply_generation_wear(r, mix_wear, limit / max_fluct);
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
