#pragma once
/// Random rail roughness realised from a one-third-octave wavelength spectrum (paper §3.2:
/// ISO 3095 limit curve over 0.01–0.63 m), deterministic given the seed.
///
/// Band i (centre wavelength λ_i, level L_i dB re 1 µm) has mean square r_i² = (1e-6·10^{L_i/20})²
/// spread uniformly in wavenumber over the band [k_i 2^{-1/6}, k_i 2^{1/6}], k = 2π/λ. It is
/// realised by N components per band at wavenumbers k_j drawn uniformly inside the band,
/// amplitudes A_j = sqrt(2 S δk) with S = r_i²/Δk_i (δk = Δk_i/N) and independent uniform random
/// phases, so the band mean square is exactly r_i² and the result is not a line spectrum:
///   r(X) = Σ_j A_j cos(k_j X + φ_j).
/// For speed the sum is tabulated once on a grid over the run's distance (spacing λ_min/64) with
/// its exact slope, and evaluated by cubic Hermite interpolation (relative error < 1e-5).
#include <cstdint>
#include <vector>

#include "model/excitation/roughness.hpp"

namespace wtsim::excitation {

struct RoughnessBand {
  double wavelength;  ///< m, band centre
  double level;       ///< dB re 1 µm
};

/// How the ISO 3095 limit curve continues beyond its longest tabulated band (40 cm) to 2 m; the
/// paper's range ends at 63 cm, so its 50 and 63 cm bands are always an extrapolation.
enum class Iso3095Extrapolation {
  flat,   ///< 17.1 dB, the level at 40 cm (the CNOSSOS-EU rail table, EU 2021/1226 Table G-1b "E")
  none,   ///< no bands beyond 40 cm: only what ISO 3095:2013 Fig. 2 tabulates
  slope,  ///< the curve's last slope continued, 2.1 dB per band (31.5 -> 40 cm); no standard behind it
};

/// ISO 3095:2013 Fig. 2 limit curve (= EN 15610 Annex B TSI limit), 40 cm … 3.15 mm, continued
/// to 2 m as `longer` says.
std::vector<RoughnessBand> iso3095_limit_spectrum(Iso3095Extrapolation longer = Iso3095Extrapolation::flat);

struct RandomRoughnessOptions {
  double wavelength_min = 0.01;    ///< m, shortest band centre included
  double wavelength_max = 0.63;    ///< m, longest band centre included
  int components_per_band = 20;
  std::uint64_t seed = 1;
  double level_offset = 0.0;       ///< dB added to every band (parameter studies)
  double x_min = 0.0;              ///< m, tabulated range of the track coordinate
  double x_max = 100.0;            ///< m
};

class BandSpectrumRoughness final : public Roughness {
 public:
  BandSpectrumRoughness(const std::vector<RoughnessBand>& spectrum, const RandomRoughnessOptions& options);
  /// Throws std::out_of_range outside [x_min, x_max].
  [[nodiscard]] double height(double x) const override;
  [[nodiscard]] double slope(double x) const override;
  /// Exact sum (no table), for verification.
  [[nodiscard]] double height_exact(double x) const;
  /// The bands actually realised (levels include level_offset).
  [[nodiscard]] const std::vector<RoughnessBand>& bands() const { return bands_; }
  [[nodiscard]] std::vector<double> band_mean_squares() const;
  /// Mean square of the realisation's components falling in each band (m²): equals the target.
  [[nodiscard]] std::vector<double> component_mean_squares() const;

 private:
  std::vector<RoughnessBand> bands_;
  std::vector<double> k_, amplitude_, phase_;
  std::vector<int> band_of_component_;
  double x0_, dx_;
  std::vector<double> table_r_, table_slope_;
};

}  // namespace wtsim::excitation
