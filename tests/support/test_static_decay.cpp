// The cyclic-window bound of model/support/static_decay.hpp against the Winkler-beam solution
// it rests on: the images of a point load at ±nL add Σ 2 e^{−nβL}(cos nβL + sin nβL) of the
// deflection under the load, which the bound 2√2/(e^{βL} − 1) must never fall below.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "model/support/static_decay.hpp"

namespace test_static_decay {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim::support;

TEST_CASE("static decay: beta of a Winkler foundation, image sum below the bound, inverse bound") {
  // series pad/ballast per seat over the bay: k = (3e8 · 8e7 / 3.8e8) / 0.6 N/m²
  const double E = 2.1e11, I = 3.055e-5, bay = 0.6;
  const double k = 3e8 * 8e7 / (3e8 + 8e7) / bay;
  const double beta = static_decay_wavenumber(3e8, 8e7, bay, E, I);
  CHECK(beta == doctest::Approx(std::pow(k / (4 * E * I), 0.25)).epsilon(1e-14));
  for (double L : {0.6, 1.2, 2.4, 4.8, 9.6, 48.0}) {
    double images = 0.0;  // w(nL)/w(0) for the images on both sides, n = 1 … until negligible
    for (int n = 1; n < 10000; ++n) {
      const double x = beta * n * L;
      images += 2.0 * std::exp(-x) * (std::cos(x) + std::sin(x));
      if (std::exp(-x) < 1e-18) break;
    }
    CAPTURE(L);
    CHECK(std::abs(images) <= periodic_image_error(beta, L) * (1 + 1e-12));
  }
  // a one-bay window: the images change the deflection by the order of itself
  CHECK(periodic_image_error(beta, 0.6) > 0.5);
  for (double tol : {0.5, 0.01, 1e-4})
    CHECK(periodic_image_error(beta, minimum_window_length(beta, tol)) == doctest::Approx(tol).epsilon(1e-12));
  CHECK_THROWS_AS(static_decay_wavenumber(0.0, 8e7, bay, E, I), std::invalid_argument);
}

}  // namespace test_static_decay
