// Random roughness from the ISO 3095 one-third-octave spectrum: exact band mean squares,
// determinism, table interpolation accuracy, and re-analysis of the realisation recovering the
// band levels.
#include <doctest/doctest.h>

#include <cmath>

#include "model/excitation/band_spectrum_roughness.hpp"
#include "model/spectrum/spectrum.hpp"

namespace test_roughness {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

TEST_CASE("ISO 3095 realisation: band mean squares exact, deterministic by seed, accurate table") {
  excitation::RandomRoughnessOptions o;
  o.x_max = 30.0;
  const excitation::BandSpectrumRoughness r(excitation::iso3095_limit_spectrum(), o);
  REQUIRE(r.bands().size() == 19);  // 0.63 m … 0.01 m, the paper's range
  const auto target = r.band_mean_squares(), got = r.component_mean_squares();
  for (std::size_t b = 0; b < target.size(); ++b) CHECK(got[b] == doctest::Approx(target[b]).epsilon(1e-12));
  const excitation::BandSpectrumRoughness same(excitation::iso3095_limit_spectrum(), o);
  CHECK(same.height(3.21) == r.height(3.21));
  o.seed = 2;
  const excitation::BandSpectrumRoughness other(excitation::iso3095_limit_spectrum(), o);
  CHECK(other.height(3.21) != r.height(3.21));
  double rms = 0.0;
  for (double t : target) rms += t;
  rms = std::sqrt(rms);
  double worst = 0.0, worst_slope = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double x = 0.0137 * i;
    worst = std::max(worst, std::abs(r.height(x) - r.height_exact(x)));
    const double h = 1e-7;
    worst_slope = std::max(worst_slope, std::abs(r.slope(x) - (r.height_exact(x + h) - r.height_exact(x - h)) / (2 * h)));
  }
  CHECK(worst < 1e-5 * rms);  // cubic Hermite on λ_min/64: (2π/64)^4/384 ≈ 2.4e-7 of each component
  CHECK(worst_slope < 1e-3 * rms * 2 * M_PI / 0.01);
  CHECK_THROWS_AS((void)r.height(35.0), std::out_of_range);
}

TEST_CASE("re-analysis of a long realisation recovers the one-third-octave levels within 1 dB") {
  excitation::RandomRoughnessOptions o;
  o.x_max = 120.0;
  o.wavelength_max = 0.4;  // 300 wavelengths of the longest band in the record
  const excitation::BandSpectrumRoughness r(excitation::iso3095_limit_spectrum(), o);
  const double dx = 0.5e-3;  // sampling at 2000 /m (Nyquist 1000 /m ≫ 1/0.01 m)
  std::vector<double> x(std::size_t(o.x_max / dx));
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = r.height(i * dx);
  spectrum::WelchOptions w;
  w.segment_length = 1 << 14;  // 8 m segments (14 averages): resolution 1/8 m⁻¹, ≥ 5 lines in the 0.4 m band
  const auto psd = spectrum::welch_psd(x, 1.0 / dx, w);
  std::vector<spectrum::Band> bands;
  for (const auto& b : r.bands()) {
    const double n = 1.0 / b.wavelength;  // cycles per metre
    bands.push_back({n, n, n / std::pow(2.0, 1.0 / 6.0), n * std::pow(2.0, 1.0 / 6.0)});
  }
  const auto p = spectrum::band_powers(psd, bands);
  for (std::size_t b = 0; b < bands.size(); ++b) {
    CAPTURE(r.bands()[b].wavelength);
    // 20 components per band, random phases, 28 half-overlapping segments: scatter ≈ 0.4 dB; leakage at the
    // band edges is balanced between neighbours. 1 dB is the usual re-analysis tolerance.
    CHECK(std::abs(spectrum::level_db(p[b], 1e-6) - r.bands()[b].level) < 1.0);
  }
}

TEST_CASE("ISO 3095 beyond its 0.4 m band: flat, none or the last slope continued") {
  using excitation::Iso3095Extrapolation;
  auto level = [](Iso3095Extrapolation e, double wavelength) {
    for (const auto& b : excitation::iso3095_limit_spectrum(e))
      if (std::abs(b.wavelength / wavelength - 1.0) < 1e-3) return b.level;
    return -999.0;  // band absent
  };
  CHECK(level(Iso3095Extrapolation::flat, 0.4) == 17.1);  // the tabulated end, the same for all three
  CHECK(level(Iso3095Extrapolation::none, 0.4) == 17.1);
  CHECK(level(Iso3095Extrapolation::slope, 0.4) == 17.1);
  CHECK(level(Iso3095Extrapolation::flat, 0.63) == 17.1);
  CHECK(level(Iso3095Extrapolation::flat, 2.0) == 17.1);
  CHECK(level(Iso3095Extrapolation::none, 0.5) == -999.0);
  CHECK(excitation::iso3095_limit_spectrum(Iso3095Extrapolation::none).front().wavelength == doctest::Approx(0.4));
  // 2.1 dB per band (15.0 dB at 31.5 cm -> 17.1 dB at 40 cm), one band = a factor 2^(1/3) in wavelength
  CHECK(level(Iso3095Extrapolation::slope, 0.5) == doctest::Approx(19.2));
  CHECK(level(Iso3095Extrapolation::slope, 0.63) == doctest::Approx(21.3));
  CHECK(level(Iso3095Extrapolation::slope, 2.0) == doctest::Approx(17.1 + 7 * 2.1));
  // the paper's range with `none` realises the 17 tabulated bands 0.4 ... 0.01 m only
  excitation::RandomRoughnessOptions o;
  o.x_max = 5.0;
  const excitation::BandSpectrumRoughness r(excitation::iso3095_limit_spectrum(Iso3095Extrapolation::none), o);
  CHECK(r.bands().size() == 17);
}

}  // namespace test_roughness
