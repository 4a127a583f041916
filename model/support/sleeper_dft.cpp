#include "model/support/sleeper_dft.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "model/core/simd_clones.hpp"

namespace wtsim::support {

SleeperDft::SleeperDft(int sleepers, int signals) : sleepers_(sleepers), residues_(sleepers / 2 + 1), signals_(signals) {
  if (sleepers < 1 || signals < 1)
    throw std::invalid_argument("sleeper DFT: " + std::to_string(sleepers) + " sleepers, " + std::to_string(signals) +
                                " signals, expected at least one of each");
  const auto h = static_cast<std::size_t>(residues_);
  cos_.resize(h * h);
  sin_.resize(h * h);
  for (std::size_t a = 0; a < h; ++a)
    for (std::size_t b = 0; b < h; ++b) {
      // reduce a·b mod S first: the table then holds the exactly rounded twiddles
      const double phase = 2.0 * std::numbers::pi * static_cast<double>((a * b) % static_cast<std::size_t>(sleepers_)) / sleepers_;
      cos_[a * h + b] = std::cos(phase);
      sin_[a * h + b] = std::sin(phase);
    }
  even_.assign(static_cast<std::size_t>(signals_) * h, 0.0);
  odd_.assign(even_.size(), 0.0);
}

// X(r) = Σ_{s ≤ S/2} E_s cos(2πrs/S) − i Σ O_s sin(2πrs/S) with E_s = x_s + x_{S−s},
// O_s = x_s − x_{S−s} (s = 0 and s = S/2 unpaired: E = x_s, O = 0).
WTSIM_AVX2_CLONES
void SleeperDft::forward(const double* x, double* re, double* im) {
  const auto S = static_cast<std::size_t>(sleepers_), h = static_cast<std::size_t>(residues_);
  for (std::size_t c = 0; c < static_cast<std::size_t>(signals_); ++c) {
    const double* xc = x + c * S;
    double* __restrict rc = re + c * h;
    double* __restrict ic = im + c * h;
    std::fill(rc, rc + h, 0.0);
    std::fill(ic, ic + h, 0.0);
    for (std::size_t s = 0; s < h; ++s) {
      const bool paired = s > 0 && S - s != s;
      const double e = paired ? xc[s] + xc[S - s] : xc[s], o = paired ? xc[s] - xc[S - s] : 0.0;
      const double* cs = cos_.data() + s * h;
      const double* sn = sin_.data() + s * h;
      for (std::size_t r = 0; r < h; ++r) {
        rc[r] += e * cs[r];
        ic[r] -= o * sn[r];
      }
    }
  }
}

// y_s = E_s + O_s, y_{S−s} = E_s − O_s with E_s = Σ_r Re A(r) cos(2πrs/S), O_s = −Σ_r Im A(r) sin(2πrs/S).
WTSIM_AVX2_CLONES
void SleeperDft::synthesise(const double* re, const double* im, double* y) {
  const auto S = static_cast<std::size_t>(sleepers_), h = static_cast<std::size_t>(residues_);
  for (std::size_t c = 0; c < static_cast<std::size_t>(signals_); ++c) {
    double* __restrict ev = even_.data() + c * h;
    double* __restrict od = odd_.data() + c * h;
    std::fill(ev, ev + h, 0.0);
    std::fill(od, od + h, 0.0);
    for (std::size_t r = 0; r < h; ++r) {
      const double a = re[c * h + r], b = im[c * h + r];
      const double* cs = cos_.data() + r * h;
      const double* sn = sin_.data() + r * h;
      for (std::size_t s = 0; s < h; ++s) {
        ev[s] += a * cs[s];
        od[s] -= b * sn[s];
      }
    }
    double* yc = y + c * S;
    for (std::size_t s = 0; s < h; ++s) {
      yc[s] = ev[s] + od[s];
      if (s > 0 && S - s != s) yc[S - s] = ev[s] - od[s];
    }
  }
}

}  // namespace wtsim::support
