#pragma once
/// The roughness update of one growth generation (docs/growth.md "The loop"):
///   r_{g+1}(X, s) = r_g(X, s) − N_g [Δw_g(X, s) − mean_X Δw_g(·, s)]
/// with Δw_g = Σ_p axles_p · w_p the wear of the generation's traffic mix (depth per mix) and
/// N_g its scale: 1 for a fixed update, or chosen so that the largest change of r is `limit`
/// (adaptive). The X-mean of each lateral column (uniform wear, the slow change of the
/// transverse profile, not fed back into the contact geometry) is removed from r and reported
/// as worn depth. The contact sees the lateral average of r(X, s) weighted by the worn volume
/// of each lateral column so far, i.e. by where the patches actually ran (uniform weights
/// before any wear).
#include <cstddef>
#include <vector>

namespace wtsim::wear {

struct RoughnessMap {
  std::size_t nx = 0, ns = 0;
  double dx = 0.0, ds = 0.0;               ///< m
  std::vector<double> height;              ///< r(X, s), m, row-major [i_x][j_s]
  std::vector<double> lateral_weight;      ///< worn volume per lateral column so far, m³ (size ns)
};

struct GenerationUpdate {
  double scale = 0.0;            ///< N_g: multiples of the traffic mix this generation stands for
  double mean_worn_depth = 0.0;  ///< uniform worn depth of the generation (volume-weighted over s), m
  double max_change = 0.0;       ///< largest |change| of r(X, s), m
};

/// Largest |Δw(X, s) − mean_X Δw(·, s)| of `mix_wear` (m, same layout as height): the change
/// of r that one multiple of the mix makes.
double largest_wear_fluctuation(const RoughnessMap& r, const std::vector<double>& mix_wear);

/// Applies the generation with a given scale N_g (multiples of the mix). Several rails under
/// the same traffic share one scale (runner/growth_loop: the adaptive limit over all rails).
GenerationUpdate apply_generation_wear(RoughnessMap& r, const std::vector<double>& mix_wear, double scale);

/// Applies the generation: `mix_wear` = Σ_p axles_p w_p (m, same layout as height).
/// adaptive: scale = limit / max|fluctuation| (limit > 0, m); else scale = 1.
/// Throws std::runtime_error when the adaptive update meets a generation without wear.
GenerationUpdate apply_generation_wear(RoughnessMap& r, const std::vector<double>& mix_wear, bool adaptive,
                                       double limit);

/// r(X) on the contact line: lateral average of r(X, s) weighted by lateral_weight (uniform
/// while all weights are zero).
std::vector<double> contact_line_roughness(const RoughnessMap& r);

}  // namespace wtsim::wear
