// Spectra: band levels of known signals (tone, white noise), Parseval, IEC band definitions.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "model/spectrum/spectrum.hpp"

namespace test_spectrum {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim::spectrum;

TEST_CASE("IEC 61260 base-10 bands: nominal labels, exact centres and edges") {
  const auto b = standard_bands(BandType::third_octave, 20.0, 10000.0);
  REQUIRE(b.size() == 28);  // 20 Hz … 10 kHz
  CHECK(b.front().nominal == 20.0);
  CHECK(b[17].nominal == 1000.0);
  CHECK(b[17].centre == doctest::Approx(1000.0).epsilon(1e-15));
  CHECK(b[18].nominal == 1250.0);
  CHECK(b[18].centre == doctest::Approx(1258.9254117941673).epsilon(1e-14));
  CHECK(b[22].nominal == 3150.0);
  CHECK(b.back().nominal == 10000.0);
  for (std::size_t i = 0; i + 1 < b.size(); ++i) CHECK(b[i].upper == doctest::Approx(b[i + 1].lower).epsilon(1e-14));
  const auto o = standard_bands(BandType::octave, 30.0, 9000.0);
  REQUIRE(o.size() == 9);  // 31.5, 63, …, 4000, 8000 Hz
  CHECK(o.front().nominal == 31.5);
  CHECK(o.back().nominal == 8000.0);
  CHECK(o[5].upper / o[5].lower == doctest::Approx(std::pow(10.0, 0.3)));
}

TEST_CASE("a pure tone lands in its band with its level (±0.1 dB) and Parseval holds") {
  const double fs = 51200.0, A = 3.0, f0 = 1000.0;  // 1 kHz centre band, amplitude 3 → power A²/2
  std::vector<double> x(1 << 17);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 5.0 + A * std::sin(2 * std::numbers::pi * f0 * i / fs + 0.3);
  const auto psd = welch_psd(x, fs);
  const auto bands = standard_bands(BandType::third_octave, 10.0, 20000.0);
  const auto p = band_powers(psd, bands);
  double total = 0.0;
  for (std::size_t i = 0; i < bands.size(); ++i) {
    total += p[i];
    if (bands[i].nominal == 1000.0) CHECK(level_db(p[i], 1.0) == doctest::Approx(10 * std::log10(A * A / 2)).epsilon(0.1 / 6.5));
    else CHECK(p[i] < 1e-6 * A * A);  // Hann leakage outside the tone's band is negligible
  }
  CHECK(total == doctest::Approx(A * A / 2).epsilon(1e-3));  // mean removed: variance = A²/2
  CHECK(psd.total_power() == doctest::Approx(A * A / 2).epsilon(1e-3));
}

TEST_CASE("white noise: band levels rise by 10 log10(2^(1/3)) per third-octave band") {
  // Exact for a constant PSD: the band power is proportional to the bandwidth.
  PowerSpectralDensity flat;
  flat.resolution = 1.0;
  flat.density.assign(25001, 2e-3);
  const auto bands = standard_bands(BandType::third_octave, 50.0, 10000.0);
  const auto p = band_powers(flat, bands);
  for (std::size_t i = 0; i + 1 < bands.size(); ++i)
    CHECK(level_db(p[i + 1], 1.0) - level_db(p[i], 1.0) == doctest::Approx(10 * std::log10(std::pow(10.0, 0.1))).epsilon(1e-9));
  // Welch on Gaussian white noise: flat PSD σ²/(fs/2) and total power σ² within the
  // statistical scatter (≈ 1/√(segments·bins) ≪ 2 %).
  std::mt19937_64 rng(42);
  std::normal_distribution<double> g(0.0, 2.0);
  std::vector<double> x(1 << 18);
  for (double& v : x) v = g(rng);
  const double fs = 10000.0;
  const auto psd = welch_psd(x, fs);
  CHECK(psd.total_power() == doctest::Approx(4.0).epsilon(0.02));
  double mean = 0.0;
  for (std::size_t k = 1; k + 1 < psd.density.size(); ++k) mean += psd.density[k];
  mean /= double(psd.density.size() - 2);
  CHECK(mean == doctest::Approx(4.0 / (fs / 2)).epsilon(0.02));
  const auto nb = standard_bands(BandType::third_octave, 200.0, 4000.0);
  const auto np = band_powers(psd, nb);
  for (std::size_t i = 0; i + 1 < nb.size(); ++i)
    CHECK(level_db(np[i + 1], 1.0) - level_db(np[i], 1.0) == doctest::Approx(1.0).epsilon(0.5));
}

TEST_CASE("spectrum inputs are validated") {
  std::vector<double> x(100, 1.0);
  CHECK_THROWS_AS(welch_psd(x, 0.0), std::invalid_argument);
  WelchOptions o;
  o.segment_length = 1000;
  CHECK_THROWS_AS(welch_psd(x, 100.0, o), std::invalid_argument);
  CHECK_THROWS_AS(standard_bands(BandType::octave, 0.0, 10.0), std::invalid_argument);
  CHECK_THROWS_AS(parse_band_type("narrowish"), std::invalid_argument);
}

}  // namespace test_spectrum
