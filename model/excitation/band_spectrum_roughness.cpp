#include "model/excitation/band_spectrum_roughness.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

namespace wtsim::excitation {

std::vector<RoughnessBand> iso3095_limit_spectrum(Iso3095Extrapolation longer) {
  // facts_profiles_standards.md §3: wavelength in cm, level dB re 1 µm, 40 cm … 3.15 mm tabulated.
  static const double cm[] = {40, 31.5, 25, 20, 16, 12.5, 10, 8, 6.3, 5, 4, 3.15, 2.5, 2.0,
                              1.6, 1.25, 1.0, 0.8, 0.63, 0.5, 0.4, 0.315};
  static const double dB[] = {17.1, 15.0, 13.0, 11.0, 9.0,  7.0,  4.9,  2.9,  0.9,   -1.1,  -3.2,
                              -5.0, -5.6, -6.2, -6.8, -7.4, -8.0, -8.6, -9.2, -9.8, -10.4, -11.0};
  // bands beyond the table, longest first: 2 m … 50 cm, n bands above 40 cm
  static const double longer_cm[] = {200, 160, 125, 100, 80, 63, 50};
  std::vector<RoughnessBand> out;
  if (longer != Iso3095Extrapolation::none) {
    const double slope_per_band = dB[0] - dB[1];  // 2.1 dB from 31.5 to 40 cm
    for (std::size_t i = 0; i < std::size(longer_cm); ++i) {
      const double bands_above = double(std::size(longer_cm) - i);
      const double level = longer == Iso3095Extrapolation::flat ? dB[0] : dB[0] + slope_per_band * bands_above;
      out.push_back({longer_cm[i] * 1e-2, level});
    }
  }
  for (std::size_t i = 0; i < std::size(cm); ++i) out.push_back({cm[i] * 1e-2, dB[i]});
  return out;
}

BandSpectrumRoughness::BandSpectrumRoughness(const std::vector<RoughnessBand>& spectrum,
                                             const RandomRoughnessOptions& o) {
  if (!(o.wavelength_min > 0.0 && o.wavelength_max >= o.wavelength_min))
    throw std::invalid_argument("random roughness: need 0 < wavelength_min <= wavelength_max (m)");
  if (o.components_per_band < 1 || o.components_per_band > 1000)
    throw std::invalid_argument("random roughness: components per band must be in [1, 1000]");
  if (!(o.x_max > o.x_min)) throw std::invalid_argument("random roughness: x_max must exceed x_min");
  const double tol = 1.0 + 1e-3;  // nominal band labels vs exact centres
  for (const auto& b : spectrum)
    if (b.wavelength >= o.wavelength_min / tol && b.wavelength <= o.wavelength_max * tol)
      bands_.push_back({b.wavelength, b.level + o.level_offset});
  if (bands_.empty()) throw std::invalid_argument("random roughness: no spectrum band inside the wavelength range");

  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double half = std::pow(2.0, 1.0 / 6.0);
  for (std::size_t b = 0; b < bands_.size(); ++b) {
    const double kc = 2 * std::numbers::pi / bands_[b].wavelength;
    const double k_lo = kc / half, k_hi = kc * half, dk_band = k_hi - k_lo;
    const double r_rms = 1e-6 * std::pow(10.0, bands_[b].level / 20.0);
    const double amp = std::sqrt(2.0 * r_rms * r_rms / o.components_per_band);  // sqrt(2 S δk)
    for (int j = 0; j < o.components_per_band; ++j) {
      // stratified: one component in each of N equal sub-bands, at a random position inside it
      const double sub = dk_band / o.components_per_band;
      k_.push_back(k_lo + sub * (j + unit(rng)));
      amplitude_.push_back(amp);
      phase_.push_back(2 * std::numbers::pi * unit(rng));
      band_of_component_.push_back(int(b));
    }
  }
  // Tabulate r and r' for cubic Hermite evaluation.
  double k_max = 0.0;
  for (double k : k_) k_max = std::max(k_max, k);
  dx_ = 2 * std::numbers::pi / k_max / 64.0;
  x0_ = o.x_min;
  const std::size_t n = std::size_t(std::ceil((o.x_max - o.x_min) / dx_)) + 2;
  if (n > 50'000'000)
    throw std::invalid_argument("random roughness: the run distance needs " + std::to_string(n) +
                                " table points (> 5e7); shorten the run or raise wavelength_min");
  table_r_.assign(n, 0.0);
  table_slope_.assign(n, 0.0);
  // Each component advances by a rotation e^{i k dx} per grid step (4 multiplications instead of
  // a cos and a sin), re-anchored exactly every 1024 steps so rounding cannot drift.
  for (std::size_t j = 0; j < k_.size(); ++j) {
    const double cr = std::cos(k_[j] * dx_), sr = std::sin(k_[j] * dx_);
    double c = 0.0, sn = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if ((i & 1023) == 0) {
        const double arg = k_[j] * (x0_ + double(i) * dx_) + phase_[j];
        c = std::cos(arg);
        sn = std::sin(arg);
      }
      table_r_[i] += amplitude_[j] * c;
      table_slope_[i] -= amplitude_[j] * k_[j] * sn;
      const double c_next = c * cr - sn * sr;
      sn = sn * cr + c * sr;
      c = c_next;
    }
  }
}

double BandSpectrumRoughness::height_exact(double x) const {
  double r = 0.0;
  for (std::size_t j = 0; j < k_.size(); ++j) r += amplitude_[j] * std::cos(k_[j] * x + phase_[j]);
  return r;
}

namespace {
struct HermiteIndex {
  std::size_t i;
  double u;
};
HermiteIndex locate(double x, double x0, double dx, std::size_t n) {
  const double p = (x - x0) / dx;
  if (!(p >= 0.0 && p <= double(n - 2)))
    throw std::out_of_range("rail roughness evaluated at X = " + std::to_string(x) +
                            " m, outside the realised range (the run distance plus run-in)");
  const auto i = std::size_t(p);
  return {i, p - double(i)};
}
}  // namespace

double BandSpectrumRoughness::height(double x) const {
  const auto [i, u] = locate(x, x0_, dx_, table_r_.size());
  const double h00 = (1 + 2 * u) * (1 - u) * (1 - u), h10 = u * (1 - u) * (1 - u);
  const double h01 = u * u * (3 - 2 * u), h11 = u * u * (u - 1);
  return h00 * table_r_[i] + h10 * dx_ * table_slope_[i] + h01 * table_r_[i + 1] + h11 * dx_ * table_slope_[i + 1];
}

double BandSpectrumRoughness::slope(double x) const {
  const auto [i, u] = locate(x, x0_, dx_, table_r_.size());
  const double d00 = 6 * u * (u - 1), d10 = (1 - u) * (1 - 3 * u), d01 = -d00, d11 = u * (3 * u - 2);
  return (d00 * table_r_[i] + d01 * table_r_[i + 1]) / dx_ + d10 * table_slope_[i] + d11 * table_slope_[i + 1];
}

std::vector<double> BandSpectrumRoughness::band_mean_squares() const {
  std::vector<double> out;
  for (const auto& b : bands_) out.push_back(std::pow(1e-6 * std::pow(10.0, b.level / 20.0), 2));
  return out;
}

std::vector<double> BandSpectrumRoughness::component_mean_squares() const {
  std::vector<double> out(bands_.size(), 0.0);
  for (std::size_t j = 0; j < k_.size(); ++j) out[band_of_component_[j]] += 0.5 * amplitude_[j] * amplitude_[j];
  return out;
}

}  // namespace wtsim::excitation
