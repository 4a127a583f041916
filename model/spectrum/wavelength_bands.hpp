#pragma once
/// One-third-octave roughness spectrum of a profile r(X) sampled on a uniform grid (the
/// analysis of `wtsim roughness`, ISO 3095 / EN 15610 style, and of the growth spectra):
/// Welch PSD over the spatial frequency 1/λ (cycles per metre), integrated over the IEC base-10
/// one-third-octave bands of spectrum.hpp; a band of nominal centre n m-1 is the wavelength band
/// of nominal centre 1/n m. Levels in dB re 1 µm, bands listed by ascending wavelength.
#include <span>
#include <vector>

namespace wtsim::spectrum {

struct WavelengthSpectrum {
  std::vector<double> wavelength;        ///< m, nominal band centre, ascending
  std::vector<double> wavenumber_nominal;///< m-1, the same bands as nominal spatial frequencies
  std::vector<double> level;             ///< dB re 1 µm
  double rms = 0.0;                      ///< m, from the PSD (mean removed per segment)
};

/// The bands depend only on the sample count and spacing, so profiles of equal length share
/// them. Fewer than 64 samples: no bands.
WavelengthSpectrum roughness_band_spectrum(std::span<const double> r, double dx);

}  // namespace wtsim::spectrum
