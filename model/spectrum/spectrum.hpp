#pragma once
/// Spectral analysis of output signals: one-sided power spectral density by Welch's method,
/// and octave / one-third-octave band powers by integrating the PSD over the exact band edges
/// (IEC 61260-1 base-10 bands: exact centre f_m = 1000·10^{x/10} Hz for one-third octaves,
/// x a multiple of 3 for octaves, edges f_m·10^{∓1/20} (∓3/20 for octaves)).
///
/// Band integration treats each PSD bin k as a rectangle of width Δf centred on k Δf and adds
/// the part of it inside the band, so that summing all bands reproduces the total power
/// (Parseval) and bands narrower than a bin are still defined.
#include <span>
#include <string>
#include <vector>

namespace wtsim::spectrum {

enum class Window { hann, rectangular };

struct WelchOptions {
  std::size_t segment_length = 0;  ///< samples per segment; 0 → largest power of two ≤ n/8 (≥ 16)
  double overlap = 0.5;            ///< fraction of a segment shared by neighbours, [0, 1)
  Window window = Window::hann;
  bool remove_mean = true;         ///< subtract each segment's mean (a static load is not "vibration")
};

struct PowerSpectralDensity {
  std::vector<double> frequency;  ///< Hz, k Δf for k = 0 … N/2
  std::vector<double> density;    ///< (signal unit)² / Hz, one-sided
  double resolution = 0.0;        ///< Δf, Hz
  std::size_t segments = 0;       ///< averaged segments
  [[nodiscard]] double total_power() const;  ///< ∫ PSD df (mean square), (signal unit)²
};

/// @param signal samples at a uniform rate  @param sample_rate Hz (> 0)
PowerSpectralDensity welch_psd(std::span<const double> signal, double sample_rate, const WelchOptions& options = {});

enum class BandType { third_octave, octave };

struct Band {
  double nominal;  ///< Hz, IEC nominal label (…, 800, 1000, 1250, 1600, …)
  double centre;   ///< Hz, exact base-10 centre
  double lower;    ///< Hz, exact lower edge
  double upper;    ///< Hz, exact upper edge
};

/// Bands whose nominal centre lies in [fmin, fmax] (Hz), so that 20…10000 includes both ends.
std::vector<Band> standard_bands(BandType type, double fmin, double fmax);

/// Power in each band (signal unit²): ∫_lower^upper PSD df.
std::vector<double> band_powers(const PowerSpectralDensity& psd, const std::vector<Band>& bands);

/// 10 log10(power / reference²), dB; −inf for zero power.
double level_db(double power, double reference);

/// Default dB reference for a signal in `units` (UDUNITS text): force 1 N, velocity 1e-9 m/s,
/// displacement/roughness 1 µm, acceleration 1e-6 m/s² (EN/ISO conventions for rail vibration
/// and roughness), otherwise 1.
double default_level_reference(const std::string& units);

/// Default band range (nominal centres, Hz) of a PSD: from max(10 Hz, 4 PSD lines) up to the
/// band whose upper edge (≈ 1.12 × centre) stays below Nyquist.
struct BandRange {
  double fmin, fmax;
};
BandRange default_band_range(double sample_rate, double resolution);

BandType parse_band_type(const std::string& s);  ///< "third-octave" | "octave"
Window parse_window(const std::string& s);       ///< "hann" | "rectangular"

}  // namespace wtsim::spectrum
