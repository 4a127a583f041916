#include "model/spectrum/wavelength_bands.hpp"

#include <algorithm>
#include <cmath>

#include "model/spectrum/spectrum.hpp"

namespace wtsim::spectrum {

WavelengthSpectrum roughness_band_spectrum(std::span<const double> r, double dx) {
  WavelengthSpectrum out;
  const std::size_t n = r.size();
  if (n < 64) return out;
  WelchOptions wo;
  wo.segment_length =
      std::size_t(1) << std::min<int>(20, int(std::floor(std::log2(std::max<double>(16.0, double(n) / 4.0)))));
  const auto psd = welch_psd(r, 1.0 / dx, wo);
  out.rms = std::sqrt(psd.total_power());
  // at least 4 PSD bins below the longest band; shortest band at 2.5 samples per wavelength
  const double n_lo = std::max(4.0 * psd.resolution, 1.0 / 2.0), n_hi = 1.0 / (2.5 * dx);
  const auto bands = standard_bands(BandType::third_octave, n_lo, n_hi);
  const auto p = band_powers(psd, bands);
  for (std::size_t b = bands.size(); b-- > 0;) {  // high wavenumber first: ascending wavelength
    out.wavelength.push_back(1.0 / bands[b].nominal);
    out.wavenumber_nominal.push_back(bands[b].nominal);
    out.level.push_back(level_db(p[b], 1e-6));
  }
  return out;
}

}  // namespace wtsim::spectrum
