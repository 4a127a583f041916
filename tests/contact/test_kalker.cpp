#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "model/contact/kalker_coefficients.hpp"

namespace test_kalker {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim::contact;

TEST_CASE("Kalker coefficients reproduce Table E.3 entries exactly") {
  // Spot entries of the facts file §5 (both halves of the table, all three ν columns).
  auto c = kalker_coefficients(0.1, 0.0);
  CHECK(c.c11 == 2.51);
  CHECK(c.c22 == 2.51);
  CHECK(c.c23 == 0.334);
  c = kalker_coefficients(1.0, 0.25);
  CHECK(c.c11 == 4.12);
  CHECK(c.c22 == 3.67);
  CHECK(c.c23 == 1.47);
  c = kalker_coefficients(0.8, 0.25);
  CHECK(c.c23 == 1.25);  // the facts file flags a 1.15 typo in one public transcription
  c = kalker_coefficients(1.0 / 0.8, 0.25);  // row b/a = 0.8
  CHECK(c.c11 == doctest::Approx(4.36).epsilon(1e-14));
  CHECK(c.c22 == doctest::Approx(3.99).epsilon(1e-14));
  CHECK(c.c23 == doctest::Approx(1.75).epsilon(1e-14));
  c = kalker_coefficients(10.0, 0.5);  // row b/a = 0.1
  CHECK(c.c11 == doctest::Approx(12.9).epsilon(1e-14));
  CHECK(c.c22 == doctest::Approx(16.0).epsilon(1e-14));
  CHECK(c.c23 == doctest::Approx(18.0).epsilon(1e-14));
  CHECK(kalker_c33(0.5, 0.0) == doctest::Approx(1.74).epsilon(1e-14));
}

TEST_CASE("Kalker coefficients: linear interpolation in the ratio and in nu") {
  // Halfway between ν columns and between rows: bilinear average of the four entries.
  const auto c = kalker_coefficients(0.55, 0.125);
  CHECK(c.c11 == doctest::Approx(0.25 * (2.88 + 3.62 + 2.98 + 3.72)).epsilon(1e-14));
  CHECK(c.c23 == doctest::Approx(0.25 * (0.827 + 0.929 + 0.930 + 1.03)).epsilon(1e-14));
  // Between a/b = 1 and b/a = 0.9 the interpolation is linear in b/a: b/a = 0.95.
  const auto d = kalker_coefficients(1.0 / 0.95, 0.5);
  CHECK(d.c22 == doctest::Approx(0.5 * (3.98 + 4.16)).epsilon(1e-14));
  // ν = 0.28 lies between the 0.25 and 0.5 columns at 12 % of the way.
  CHECK(kalker_coefficients(1.0, 0.28).c11 == doctest::Approx(4.12 + 0.12 * (5.20 - 4.12)).epsilon(1e-14));
}

TEST_CASE("Kalker coefficients beyond the table follow the asymptotes continuously") {
  const double nu = 0.25;
  // a ≪ b: C11 and C22 tend to constants, so they stay at the a/b = 0.1 row values.
  CHECK(kalker_coefficients(0.05, nu).c11 == doctest::Approx(3.31).epsilon(1e-12));
  CHECK(kalker_coefficients(0.05, nu).c22 == doctest::Approx(2.52).epsilon(1e-12));
  // The unscaled asymptote C11 = π²/(4(1 − ν)) is within 1 % of the row value (3.29 vs 3.31),
  // which confirms that the asymptote is the right limit of the table.
  CHECK(std::numbers::pi * std::numbers::pi / (4 * (1 - nu)) == doctest::Approx(3.31).epsilon(0.01));
  // Continuity at the last rows (both ends).
  CHECK(kalker_coefficients(0.0999999, nu).c23 == doctest::Approx(0.473).epsilon(1e-5));
  CHECK(kalker_coefficients(10.00001, nu).c11 == doctest::Approx(11.7).epsilon(1e-5));
  // C23 ∝ sqrt(g)(1 + ν(ln(16/g) − 5)) for a ≪ b: ratio between g = 0.05 and 0.1.
  const double ratio = std::sqrt(0.5) * (1 + nu * (std::log(16 / 0.05) - 5)) / (1 + nu * (std::log(16 / 0.1) - 5));
  CHECK(kalker_coefficients(0.05, nu).c23 == doctest::Approx(0.473 * ratio).epsilon(1e-12));
  // a ≫ b grows: C11(b/a = 0.05) > C11(b/a = 0.1).
  CHECK(kalker_coefficients(20.0, nu).c11 > 11.7);
}

TEST_CASE("FASTSIM flexibilities and the weighted single flexibility") {
  const double a = 6e-3, b = 4e-3, G = 8.1e10, nu = 0.28;
  const auto c = kalker_coefficients(a / b, nu);
  const auto f = fastsim_flexibilities(a, b, G, nu);
  CHECK(f.l1 == doctest::Approx(8 * a / (3 * c.c11 * G)).epsilon(1e-14));
  CHECK(f.l2 == doctest::Approx(8 * a / (3 * c.c22 * G)).epsilon(1e-14));
  CHECK(f.l3 == doctest::Approx(std::numbers::pi * a * std::sqrt(a / b) / (4 * c.c23 * G)).epsilon(1e-14));
  const double cc = std::sqrt(a * b);
  CHECK(weighted_flexibility(f, cc, 1e-3, 0, 0) == doctest::Approx(f.l1));
  CHECK(weighted_flexibility(f, cc, 0, -1e-3, 0) == doctest::Approx(f.l2));
  CHECK(weighted_flexibility(f, cc, 0, 0, 0.5) == doctest::Approx(f.l3));
  CHECK(weighted_flexibility(f, cc, 1e-3, 1e-3, 0) == doctest::Approx((f.l1 + f.l2) / std::sqrt(2.0)));
}

TEST_CASE("Kalker coefficients: bad inputs throw") {
  CHECK_THROWS_AS(kalker_coefficients(0.0, 0.25), std::invalid_argument);
  CHECK_THROWS_AS(kalker_coefficients(NAN, 0.25), std::invalid_argument);
  CHECK_THROWS_AS(kalker_coefficients(1.0, 0.6), std::invalid_argument);
  CHECK_THROWS_AS(kalker_c33(0.05, 0.25), std::invalid_argument);
  CHECK_THROWS_AS(fastsim_flexibilities(-1e-3, 1e-3, 8e10, 0.28), std::invalid_argument);
}

}  // namespace test_kalker
