#pragma once
/// Amplitude of single sinusoidal components of a sampled signal (the sleeper-passing and
/// pinned-pinned components of a contact force): one DFT coefficient at an arbitrary frequency,
/// rectangular window, mean removed. Exact for a record that holds a whole number of periods;
/// otherwise leakage from other components is of the order of their amplitude / (periods held).
#include <span>

namespace wtsim::spectrum {

/// 2/N |Σ_k (x_k − x̄) e^{−i 2π f k / f_s}| (signal unit); f in (0, f_s / 2).
double harmonic_amplitude(std::span<const double> signal, double sample_rate, double frequency);

struct SpectralPeak {
  double frequency = 0.0;  ///< Hz
  double amplitude = 0.0;  ///< signal unit
};
/// The largest harmonic_amplitude on the grid f_low, f_low + step, … ≤ f_high (Hz).
SpectralPeak strongest_component(std::span<const double> signal, double sample_rate, double f_low, double f_high,
                                 double step);

}  // namespace wtsim::spectrum
