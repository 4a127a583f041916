#pragma once
/// Worn depth on the rail head, on a grid over the material coordinate X along the rail and the
/// lateral rail-profile coordinate s (crown = 0, + toward the field side), filled one contact
/// patch sample at a time (docs/growth.md "Wear accumulation").
///
/// A rail material point at X passing the patch loses d(X) = ∫ d'(X − V t, t) V dt, with d' the
/// wear law's depth per rolling distance (wear_law.hpp). The integral is sampled on a uniform
/// distance grid: each sample deposits, for every FASTSIM cell, the volume d'·(cell area)·ΔL
/// (ΔL = V Δt the distance rolled per sample) onto the grid cells that the cell's rectangle
/// overlaps at its rail-fixed position, in proportion to the overlap area. The deposit is
/// therefore exactly conservative and the contact filter (the averaging of the wear over the
/// patch length) results from the deposit itself.
#include <cstddef>
#include <vector>

#include "model/contact/contact_patch.hpp"
#include "model/wear/wear_law.hpp"

namespace wtsim::wear {

struct WearGridSpec {
  double x_start = 0.0, x_end = 1.0;  ///< growth section, m (material X)
  double dx = 1e-3;                   ///< m
  double s_min = -0.02, s_max = 0.02; ///< lateral band, m
  double ds = 1e-3;                   ///< m
  [[nodiscard]] std::size_t nx() const;  ///< cells along X
  [[nodiscard]] std::size_t ns() const;  ///< cells across
  [[nodiscard]] double x_centre(std::size_t i) const { return x_start + (double(i) + 0.5) * dx; }
  [[nodiscard]] double s_centre(std::size_t j) const { return s_min + (double(j) + 0.5) * ds; }
};

class WearGrid {
 public:
  /// Throws std::invalid_argument for an empty section or non-positive steps.
  explicit WearGrid(const WearGridSpec& spec);

  /// Deposits one sample of the patch: contact point at material X = x_contact and rail-profile
  /// s = s_contact, distance rolled per sample `distance` (m). Returns the volume (m³) removed
  /// by the law in this sample, inside and outside the grid.
  double deposit(const contact::ContactPatchField& field, double x_contact, double s_contact, double distance,
                 double rolling_speed, const WearLawParameters& law);

  [[nodiscard]] const WearGridSpec& spec() const { return spec_; }
  /// Worn depth, m, row-major [i_x][j_s].
  [[nodiscard]] const std::vector<double>& depth() const { return depth_; }
  [[nodiscard]] double volume_in_grid() const;  ///< Σ depth · ΔX Δs, m³
  [[nodiscard]] double volume_outside() const { return outside_; }  ///< deposited off the grid, m³

 private:
  void add_rectangle(double x0, double x1, double s0, double s1, double volume);
  WearGridSpec spec_;
  std::size_t nx_, ns_;
  std::vector<double> depth_;
  double outside_ = 0.0;
};

}  // namespace wtsim::wear
