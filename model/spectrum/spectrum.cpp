#include "model/spectrum/spectrum.hpp"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace wtsim::spectrum {

double PowerSpectralDensity::total_power() const {
  double s = 0.0;
  for (double d : density) s += d;
  return s * resolution;
}

PowerSpectralDensity welch_psd(std::span<const double> signal, double sample_rate, const WelchOptions& o) {
  if (!(sample_rate > 0.0)) throw std::invalid_argument("welch_psd: sample rate must be > 0 Hz");
  if (!(o.overlap >= 0.0 && o.overlap < 1.0)) throw std::invalid_argument("welch_psd: overlap must be in [0, 1)");
  const std::size_t n = signal.size();
  std::size_t len = o.segment_length;
  if (len == 0) {
    len = 16;
    while (len * 2 <= n / 8) len *= 2;
  }
  if (len < 4 || len > n)
    throw std::invalid_argument("welch_psd: segment length " + std::to_string(len) + " does not fit a signal of " +
                                std::to_string(n) + " samples");
  std::vector<double> w(len, 1.0);
  if (o.window == Window::hann)  // periodic Hann (DFT-even): exact overlap-add at 50 %
    for (std::size_t i = 0; i < len; ++i) w[i] = 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * double(i) / double(len)));
  double w2 = 0.0;
  for (double v : w) w2 += v * v;

  const std::size_t hop = std::max<std::size_t>(1, std::size_t(std::llround(double(len) * (1.0 - o.overlap))));
  const std::size_t bins = len / 2 + 1;
  PowerSpectralDensity psd;
  psd.resolution = sample_rate / double(len);
  psd.density.assign(bins, 0.0);
  psd.frequency.resize(bins);
  for (std::size_t k = 0; k < bins; ++k) psd.frequency[k] = double(k) * psd.resolution;

  Eigen::FFT<double> fft;
  std::vector<double> segment(len);
  std::vector<std::complex<double>> spectrum(len);
  for (std::size_t start = 0; start + len <= n; start += hop) {
    double mean = 0.0;
    if (o.remove_mean) {
      for (std::size_t i = 0; i < len; ++i) mean += signal[start + i];
      mean /= double(len);
    }
    for (std::size_t i = 0; i < len; ++i) segment[i] = (signal[start + i] - mean) * w[i];
    fft.fwd(spectrum, segment);
    for (std::size_t k = 0; k < bins; ++k) psd.density[k] += std::norm(spectrum[k]);
    ++psd.segments;
  }
  // one-sided density: |X_k|² / (fs Σw²), doubled except at DC and (even len) Nyquist
  const double scale = 1.0 / (sample_rate * w2 * double(psd.segments));
  for (std::size_t k = 0; k < bins; ++k) {
    const bool edge = k == 0 || (len % 2 == 0 && k == bins - 1);
    psd.density[k] *= scale * (edge ? 1.0 : 2.0);
  }
  return psd;
}

std::vector<Band> standard_bands(BandType type, double fmin, double fmax) {
  if (!(fmin > 0.0 && fmax >= fmin)) throw std::invalid_argument("standard_bands: need 0 < fmin <= fmax (Hz)");
  static constexpr double mantissa[10] = {1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0};
  const double half_width = type == BandType::octave ? 0.15 : 0.05;  // decades
  std::vector<Band> out;
  const int x0 = int(std::floor(10.0 * std::log10(fmin / 1000.0))) - 3;
  const int x1 = int(std::ceil(10.0 * std::log10(fmax / 1000.0))) + 3;
  for (int x = x0; x <= x1; ++x) {
    if (type == BandType::octave && ((x % 3) + 3) % 3 != 0) continue;  // octaves: x = …, −3, 0, 3, …
    const double centre = 1000.0 * std::pow(10.0, x / 10.0);
    const int decade = int(std::floor(x / 10.0));
    const double nominal = mantissa[((x % 10) + 10) % 10] * std::pow(10.0, decade + 3);
    if (nominal < fmin * (1 - 1e-12) || nominal > fmax * (1 + 1e-12)) continue;
    out.push_back({nominal, centre, centre * std::pow(10.0, -half_width), centre * std::pow(10.0, half_width)});
  }
  return out;
}

std::vector<double> band_powers(const PowerSpectralDensity& psd, const std::vector<Band>& bands) {
  std::vector<double> out(bands.size(), 0.0);
  const double df = psd.resolution;
  for (std::size_t b = 0; b < bands.size(); ++b) {
    const auto& band = bands[b];
    // bins whose rectangle [f_k − Δf/2, f_k + Δf/2] meets the band
    const long k0 = std::max(0L, long(std::floor(band.lower / df - 0.5)));
    const long k1 = std::min(long(psd.density.size()) - 1, long(std::ceil(band.upper / df + 0.5)));
    double p = 0.0;
    for (long k = k0; k <= k1; ++k) {
      const double lo = std::max(band.lower, (double(k) - 0.5) * df);
      const double hi = std::min(band.upper, (double(k) + 0.5) * df);
      if (hi > lo) p += psd.density[std::size_t(k)] * (hi - lo);
    }
    out[b] = p;
  }
  return out;
}

double level_db(double power, double reference) {
  if (!(reference > 0.0)) throw std::invalid_argument("level_db: reference must be > 0");
  return power > 0.0 ? 10.0 * std::log10(power / (reference * reference)) : -HUGE_VAL;
}

BandType parse_band_type(const std::string& s) {
  if (s == "third-octave") return BandType::third_octave;
  if (s == "octave") return BandType::octave;
  throw std::invalid_argument("bands must be third-octave or octave (got '" + s + "')");
}

Window parse_window(const std::string& s) {
  if (s == "hann") return Window::hann;
  if (s == "rectangular") return Window::rectangular;
  throw std::invalid_argument("window must be hann or rectangular (got '" + s + "')");
}

double default_level_reference(const std::string& units) {
  if (units == "m s-1") return 1e-9;
  if (units == "m") return 1e-6;
  if (units == "m s-2") return 1e-6;
  return 1.0;
}

BandRange default_band_range(double sample_rate, double resolution) {
  return {std::max(10.0, 4.0 * resolution), sample_rate / 2.0 / 1.13};
}

}  // namespace wtsim::spectrum
