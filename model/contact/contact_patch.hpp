#pragma once
/// The discretised contact patches of one wheel–rail contact and everything computed on them:
/// strips, cells, pressure (normal solvers: EKP, Hertz) and tractions, slip map, forces and wear
/// indicators (FASTSIM). All buffers are sized once at construction, so the solvers that fill a
/// field never allocate; the first n_patches × strips_per_patch strips (and their cells) are valid.
///
/// Frames (see docs/contact.md):
///   * x: rolling direction (track X, direction of travel); the material passes the patch in −x,
///     so the *leading* edge of a strip is its largest x.
///   * s: lateral coordinate of the ContactGapView (s = 0 at the contact point, + toward the field
///     side of the rail).
///   * y = σ s with σ = +1 on the left wheel, −1 on the right wheel: the lateral axis of the
///     right-handed contact frame (x, y, n), n from the rail into the wheel. y points roughly to
///     track +Y (left) on both wheels. Tangential forces and creepages use (x, y).
/// Forces are those exerted *by the rail on the wheel*, in the contact frame: N along +n,
/// Fx along x, Fy along y, spin moment Mz about n through the contact point (x = y = 0).
#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "model/contact/wheel_side.hpp"

namespace wtsim::contact {

// σ = lateral_sign(side): +1 for the left wheel, −1 for the right wheel (y = σ s).

/// Results for one patch (one connected interpenetration region).
struct PatchSummary {
  // normal problem
  double normal_force = 0.0;          ///< N, N
  double penetration = 0.0;           ///< δ_p = δ − (minimum gap of the patch), m
  double virtual_penetration = 0.0;   ///< ε δ_p, m (depth of the interpenetration that defines the patch)
  double s_max_penetration = 0.0;     ///< s of the point of maximum penetration, m
  double x_max_penetration = 0.0;     ///< x of the point of maximum penetration, m
  double s_min = 0.0;                 ///< lateral extent of the patch, from, m
  double s_max = 0.0;                 ///< lateral extent of the patch, to, m
  double length = 0.0;                ///< longest strip x_l − x_t, m
  double width = 0.0;                 ///< s_max − s_min, m
  double area = 0.0;                  ///< Σ strip length × strip width, m²
  double max_pressure = 0.0;          ///< peak of the pressure distribution, Pa
  double p0 = 0.0;                    ///< eq. 34 p0 = pressure scale × strip half-length at the max-penetration point, Pa
  double equivalent_semi_axis_x = 0.0;  ///< a_e of the equivalent ellipse (same area and length/width), m
  double equivalent_semi_axis_y = 0.0;  ///< b_e, m
  // tangential problem (FASTSIM)
  double fx = 0.0;                    ///< longitudinal force on the wheel, N
  double fy = 0.0;                    ///< lateral force on the wheel (along y), N
  double mz = 0.0;                    ///< spin moment on the wheel about n through x = y = 0, N m
  double adhesion_fraction = 0.0;     ///< adhesion area / patch area, −
  double wear_number = 0.0;           ///< Tγ = −(Fx ξ + Fy η), N (energy per unit rolling distance, no spin part)
  double wear_number_per_area = 0.0;  ///< Tγ / area, N/m² (paper §2.3.2, Fig. 7)
  double frictional_work = 0.0;       ///< Σ cell work density × cell area (includes spin), N
};

struct ContactPatchField {
  ContactPatchField(int max_patches, int strips_per_patch, int cells_per_strip);

  [[nodiscard]] int max_patches() const { return max_patches_; }
  [[nodiscard]] int strips_per_patch() const { return strips_per_patch_; }
  [[nodiscard]] int cells_per_strip() const { return cells_per_strip_; }
  [[nodiscard]] int n_strips() const { return n_patches * strips_per_patch_; }
  [[nodiscard]] int n_cells() const { return n_strips() * cells_per_strip_; }
  /// Index of cell k (0 = at the leading edge) of strip j of patch p in the cell arrays.
  [[nodiscard]] int cell_index(int patch, int strip, int k) const {
    return (patch * strips_per_patch_ + strip) * cells_per_strip_ + k;
  }
  /// Zero every result (n_patches = 0); keeps the buffers.
  void clear();
  /// Zero the tangential results only (tractions, slip map, forces).
  void clear_tangential();
  /// Zero the totals and the patch summaries (n_patches = 0) but not the cell arrays: for a
  /// normal solver that writes every cell it makes valid with set_normal_cell (one pass over the
  /// cells instead of a clearing pass and a filling pass).
  void reset_totals();
  /// Cell c of a normal solution: its geometry and pressure, and zero tractions and work density
  /// (the slip map by clear_slip over the strip: a byte store in this loop may alias every
  /// buffer pointer, which then would be reloaded per cell).
  void set_normal_cell(int c, double x, double s, double dx, double p) {
    const auto i = static_cast<std::size_t>(c);
    cell_x[i] = x;
    cell_s[i] = s;
    cell_dx[i] = dx;
    pressure[i] = p;
    traction_x[i] = traction_y[i] = work_density[i] = 0.0;
  }
  /// Slip map of cells [first, first + count): adhesion (0).
  void clear_slip(int first, int count) {
    std::fill_n(slip.begin() + first, count, std::uint8_t{0});
  }
  /// Zero the totals of the tangential results (forces, per-patch tangential summaries), not the
  /// cell arrays: for a tangential solver that writes every valid cell.
  void reset_tangential_totals();
  /// Multiply the normal pressure (cells, totals, patch forces and peaks) by `factor` ≥ 0, keeping
  /// the patch shape: a normal problem whose force comes from elsewhere (strip_law_energy.hpp).
  void scale_normal_pressure(double factor);

  // ---- totals over all patches --------------------------------------------------------
  WheelSide side = WheelSide::left;
  double approach = 0.0;       ///< δ, rigid approach of the undeformed surfaces, m
  int n_patches = 0;
  double normal_force = 0.0;   ///< N
  double fx = 0.0, fy = 0.0;   ///< N
  double mz = 0.0;             ///< N m
  double wear_number = 0.0;    ///< N
  double frictional_work = 0.0;  ///< N
  double area = 0.0;           ///< m²
  std::vector<PatchSummary> patches;  ///< size max_patches; the first n_patches are valid

  // ---- strips (flat, n_strips() valid) ---------------------------------------------------
  std::vector<double> strip_s;           ///< strip centre s, m
  std::vector<double> strip_width;       ///< Δs, m
  std::vector<double> strip_x_trailing;  ///< x_t, m
  std::vector<double> strip_x_leading;   ///< x_l, m (x_l = x_t for a strip without contact)

  // ---- cells (flat, n_cells() valid; cell k of a strip spans [x_l − (k+1)Δx, x_l − kΔx]) ----
  std::vector<double> cell_x;          ///< cell centre x, m
  std::vector<double> cell_s;          ///< cell centre s, m
  std::vector<double> cell_dx;         ///< cell length Δx, m (cell area = cell_dx × strip width)
  std::vector<double> pressure;        ///< normal pressure, Pa
  std::vector<double> traction_x;      ///< tangential traction on the wheel along x, Pa
  std::vector<double> traction_y;      ///< tangential traction on the wheel along y, Pa
  std::vector<std::uint8_t> slip;      ///< 1 = slip, 0 = adhesion (or no contact)
  std::vector<double> work_density;    ///< frictional work per unit area and rolling distance, Pa

  /// sqrt(1 − u_k²) at the cell centres u_k = 1 − (2k+1)/cells of a unit semi-ellipse, times the
  /// factor that makes their midpoint sum equal π/2 (so a strip's cells carry its exact load).
  std::vector<double> unit_shape;

  // Views of the valid entries of a per-strip or per-cell array (for printing / output).
  [[nodiscard]] std::span<const double> valid_strips(const std::vector<double>& v) const {
    return {v.data(), static_cast<std::size_t>(n_strips())};
  }
  [[nodiscard]] std::span<const double> valid_cells(const std::vector<double>& v) const {
    return {v.data(), static_cast<std::size_t>(n_cells())};
  }

 private:
  int max_patches_, strips_per_patch_, cells_per_strip_;
};

}  // namespace wtsim::contact
