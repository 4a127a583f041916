// Single-frequency DFT amplitudes (the sleeper-passing and pinned-pinned lines of the run
// summary): exact for whole periods, mean removed, peak search on a grid.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "model/spectrum/harmonic_amplitude.hpp"

namespace test_harmonic_amplitude {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim::spectrum;

TEST_CASE("harmonic_amplitude: exact amplitudes of a record of whole periods, static part ignored") {
  const double fs = 10000.0;
  std::vector<double> x(1000);  // 0.1 s: 10 periods of 100 Hz, 104 of 1040 Hz
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double t = double(k) / fs;
    x[k] = 60e3 + 2.0 * std::sin(2 * M_PI * 100.0 * t + 0.3) + 0.5 * std::cos(2 * M_PI * 1040.0 * t);
  }
  // distinct DFT bins of the record (multiples of 10 Hz): no leakage between them
  CHECK(harmonic_amplitude(x, fs, 100.0) == doctest::Approx(2.0).epsilon(1e-9));
  CHECK(harmonic_amplitude(x, fs, 1040.0) == doctest::Approx(0.5).epsilon(1e-9));
  CHECK(harmonic_amplitude(x, fs, 500.0) < 1e-9);
  const auto p = strongest_component(x, fs, 700.0, 1500.0, 5.0);
  CHECK(p.frequency == doctest::Approx(1040.0));
  CHECK(p.amplitude == doctest::Approx(0.5).epsilon(1e-9));
  CHECK_THROWS(harmonic_amplitude(x, fs, 6000.0));  // above Nyquist
}

}  // namespace test_harmonic_amplitude
