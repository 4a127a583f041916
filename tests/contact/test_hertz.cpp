#include <doctest/doctest.h>

#include <cmath>
#include <initializer_list>
#include <numbers>
#include <utility>

#include "model/contact/hertz.hpp"

namespace test_hertz {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim::contact;
constexpr double pi = std::numbers::pi;

TEST_CASE("complete elliptic integrals match tabulated values") {
  // Reference values (Abramowitz & Stegun Table 17.1 / DLMF 19.6): K(0.5), E(0.5); K(0)=E(0)=π/2.
  const auto half = complete_elliptic_integrals(0.5);
  CHECK(half.K == doctest::Approx(1.8540746773013719).epsilon(1e-15));
  CHECK(half.E == doctest::Approx(1.3506438810476755).epsilon(1e-15));
  const auto zero = complete_elliptic_integrals(0.0);
  CHECK(zero.K == doctest::Approx(pi / 2).epsilon(1e-15));
  CHECK(zero.E == doctest::Approx(pi / 2).epsilon(1e-15));
  // Legendre relation at m = 0.3: E K' + E' K − K K' = π/2.
  const auto a = complete_elliptic_integrals(0.3), b = complete_elliptic_integrals(0.7);
  CHECK(a.E * b.K + b.E * a.K - a.K * b.K == doctest::Approx(pi / 2).epsilon(1e-14));
}

TEST_CASE("Hertz: sphere on a plane equals the closed form") {
  const double R = 0.46, E = 2.1e11, nu = 0.28, N = 60e3;
  const HertzContact hz(0.5 / R, 0.5 / R, E, nu);
  const double Estar = E / (2 * (1 - nu * nu));
  const double a = std::cbrt(3 * N * R / (4 * Estar));
  const auto s = hz.from_load(N);
  CHECK(s.semi_axis_x == doctest::Approx(a).epsilon(1e-12));
  CHECK(s.semi_axis_y == doctest::Approx(a).epsilon(1e-12));
  CHECK(s.approach == doctest::Approx(a * a / R).epsilon(1e-12));
  CHECK(s.max_pressure == doctest::Approx(3 * N / (2 * pi * a * a)).epsilon(1e-12));
  CHECK(s.normal_force == doctest::Approx(N).epsilon(1e-12));
}

// Displacement of the half-space surface at (x0, y0) under the Hertz pressure
// p = p0 sqrt(1 − x²/a² − y²/b²), from Boussinesq: u = 1/(π E*) ∫∫ p / r dA. In polar
// coordinates around (x0, y0) the 1/r cancels the Jacobian and the radial integral of the
// square root of a quadratic is a circular-segment area in closed form; the remaining angular
// integral is periodic and smooth, so the trapezoidal rule converges exponentially. This is
// independent of the eccentricity solve and checks δ − A x0² − B y0² = u.
static double boussinesq_displacement(double a, double b, double p0, double Estar, double x0, double y0) {
  const int n = 4000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double th = 2 * pi * (i + 0.5) / n;
    const double c = std::cos(th), s = std::sin(th);
    // 1 − ((x0 + ρc)²/a² + (y0 + ρs)²/b²) = −α ρ² − 2β ρ + γ
    const double alpha = c * c / (a * a) + s * s / (b * b);
    const double beta = x0 * c / (a * a) + y0 * s / (b * b);
    const double gam = 1 - x0 * x0 / (a * a) - y0 * y0 / (b * b);
    // sqrt(α) sqrt(R² − (ρ − ρc)²) with ρc = −β/α, R² = (β² + αγ)/α²; integrate ρ ∈ [0, ρc + R]
    const double rc = -beta / alpha, R = std::sqrt(beta * beta + alpha * gam) / alpha;
    const double u0 = -rc;  // lower limit in the shifted variable
    const double F_R = 0.25 * pi * R * R;
    const double F_u0 = 0.5 * (u0 * std::sqrt(R * R - u0 * u0) + R * R * std::asin(u0 / R));
    sum += std::sqrt(alpha) * (F_R - F_u0);
  }
  return p0 * sum * (2 * pi / n) / (pi * Estar);
}

TEST_CASE("Hertz: elliptic contact satisfies the Boussinesq displacement condition") {
  // Crossed cylinders of radii 0.46 m (wheel, along x) and 0.3 m (rail crown, along y), and a
  // strongly elongated case; the relative accuracy of the check is limited only by quadrature.
  const double E = 2.1e11, nu = 0.3;
  for (const auto& [A, B] : {std::pair{0.5 / 0.46, 0.5 / 0.3}, std::pair{0.5 / 0.46, 0.5 / 5.0}}) {
    const HertzContact hz(A, B, E, nu);
    const auto s = hz.from_approach(80e-6);
    const double a = s.semi_axis_x, b = s.semi_axis_y;
    CHECK(s.normal_force == doctest::Approx(2.0 / 3.0 * pi * a * b * s.max_pressure).epsilon(1e-13));
    for (const auto& [fx, fy] : {std::pair{0.0, 0.0}, std::pair{0.5, 0.0}, std::pair{0.0, 0.6}, std::pair{0.3, -0.4}}) {
      const double x0 = fx * a, y0 = fy * b;
      const double u = boussinesq_displacement(a, b, s.max_pressure, hz.contact_modulus(), x0, y0);
      CHECK(u == doctest::Approx(s.approach - A * x0 * x0 - B * y0 * y0).epsilon(1e-6));
    }
  }
}

TEST_CASE("Hertz: no contact gives zeros, load round-trips, bad input throws") {
  const HertzContact hz(1.0, 2.0, 2.1e11, 0.28);
  const auto none = hz.from_approach(-1e-6);
  CHECK(none.normal_force == 0.0);
  CHECK_FALSE(none.in_contact());
  CHECK(hz.from_approach(std::nan("")).normal_force == 0.0);
  const auto s = hz.from_load(1e5);
  CHECK(hz.from_approach(s.approach).normal_force == doctest::Approx(1e5).epsilon(1e-13));
  CHECK(s.semi_axis_x > s.semi_axis_y);  // smaller curvature along x → ellipse long along x
  CHECK_THROWS(HertzContact(0.0, 1.0, 2.1e11, 0.3));
  CHECK_THROWS((void)hz.from_load(-1.0));
}

}  // namespace test_hertz
