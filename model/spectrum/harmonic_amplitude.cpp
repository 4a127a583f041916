#include "model/spectrum/harmonic_amplitude.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>

namespace wtsim::spectrum {

double harmonic_amplitude(std::span<const double> signal, double sample_rate, double frequency) {
  if (signal.empty() || !(sample_rate > 0.0) || !(frequency > 0.0) || !(frequency < 0.5 * sample_rate))
    throw std::invalid_argument("harmonic_amplitude: need samples and 0 < f < f_s / 2");
  const double n = double(signal.size());
  const double mean = std::accumulate(signal.begin(), signal.end(), 0.0) / n;
  // the phasor e^{-iωk/f_s} advanced by one complex multiplication per sample
  const double w = 2.0 * M_PI * frequency / sample_rate;
  const double cw = std::cos(w), sw = std::sin(w);
  double c = 1.0, s = 0.0, re = 0.0, im = 0.0;
  for (std::size_t k = 0; k < signal.size(); ++k) {
    const double x = signal[k] - mean;
    re += x * c;
    im -= x * s;
    const double c_next = c * cw - s * sw;
    s = s * cw + c * sw;
    c = c_next;
  }
  return 2.0 / n * std::hypot(re, im);
}

SpectralPeak strongest_component(std::span<const double> signal, double sample_rate, double f_low, double f_high,
                                 double step) {
  if (!(step > 0.0) || !(f_low <= f_high)) throw std::invalid_argument("strongest_component: need step > 0, f_low <= f_high");
  SpectralPeak best;
  for (double f = f_low; f <= f_high * (1.0 + 1e-12); f += step) {
    const double a = harmonic_amplitude(signal, sample_rate, f);
    if (a > best.amplitude) best = {f, a};
  }
  return best;
}

}  // namespace wtsim::spectrum
