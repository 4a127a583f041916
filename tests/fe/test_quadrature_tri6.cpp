#include <doctest/doctest.h>

#include <cmath>

#include "model/fe/quadrature.hpp"
#include "model/fe/tri6.hpp"

namespace test_quadrature_tri6 {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim::fe;

namespace {
double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }
}  // namespace

TEST_CASE("triangle rules integrate monomials exactly up to their degree") {
  for (int degree = 1; degree <= 5; ++degree) {
    for (int a = 0; a <= degree; ++a) {
      for (int b = 0; a + b <= degree; ++b) {
        double sum = 0;
        for (const auto& p : triangle_rule(degree)) sum += p.weight * std::pow(p.xi, a) * std::pow(p.eta, b);
        // ∫_T ξ^a η^b = a! b! / (a + b + 2)!
        const double exact = factorial(a) * factorial(b) / factorial(a + b + 2);
        CHECK(sum == doctest::Approx(exact).epsilon(1e-12));
      }
    }
  }
  CHECK_THROWS_AS(triangle_rule(6), std::invalid_argument);
}

TEST_CASE("Gauss-Legendre rules are exact to degree 2n-1") {
  for (int n = 1; n <= 5; ++n) {
    for (int d = 0; d <= 2 * n - 1; ++d) {
      double sum = 0;
      for (const auto& p : gauss_legendre(n)) sum += p.weight * std::pow(p.s, d);
      const double exact = d % 2 ? 0.0 : 2.0 / (d + 1);
      CHECK(sum == doctest::Approx(exact).epsilon(1e-13));
    }
  }
}

TEST_CASE("tri6 shape functions: Kronecker property, partition of unity, quadratic completeness") {
  const double nodes[6][2] = {{0, 0}, {1, 0}, {0, 1}, {0.5, 0}, {0.5, 0.5}, {0, 0.5}};
  for (int i = 0; i < 6; ++i) {
    const Tri6Shape s = tri6_shape(nodes[i][0], nodes[i][1]);
    for (int j = 0; j < 6; ++j) CHECK(s.n[j] == doctest::Approx(i == j ? 1.0 : 0.0));
  }
  // a distorted straight-sided element; a quadratic field f = 1 + 2y − z + y² + 3yz − 2z² is interpolated exactly
  std::array<Eigen::Vector2d, 6> x = {Eigen::Vector2d(0.1, 0.0), Eigen::Vector2d(1.3, 0.2), Eigen::Vector2d(0.4, 0.9),
                                      Eigen::Vector2d(), Eigen::Vector2d(), Eigen::Vector2d()};
  x[3] = 0.5 * (x[0] + x[1]);
  x[4] = 0.5 * (x[1] + x[2]);
  x[5] = 0.5 * (x[2] + x[0]);
  auto f = [](const Eigen::Vector2d& p) { return 1 + 2 * p.x() - p.y() + p.x() * p.x() + 3 * p.x() * p.y() - 2 * p.y() * p.y(); };
  for (double xi : {0.1, 0.3, 0.6}) {
    for (double eta : {0.05, 0.2, 0.3}) {
      const Tri6Point tp = tri6_point(x, xi, eta);
      double sum = 0, val = 0, gy = 0, gz = 0;
      Eigen::Vector2d p(0, 0);
      for (int i = 0; i < 6; ++i) {
        sum += tp.n[i];
        val += tp.n[i] * f(x[i]);
        gy += tp.dn_dy[i] * f(x[i]);
        gz += tp.dn_dz[i] * f(x[i]);
        p += tp.n[i] * x[i];
      }
      CHECK(sum == doctest::Approx(1.0).epsilon(1e-14));
      CHECK(val == doctest::Approx(f(p)).epsilon(1e-13));
      CHECK(gy == doctest::Approx(2 + 2 * p.x() + 3 * p.y()).epsilon(1e-12));
      CHECK(gz == doctest::Approx(-1 + 3 * p.x() - 4 * p.y()).epsilon(1e-12));
    }
  }
  for (auto& p : x) p.x() = -p.x();  // mirror image: clockwise → inverted
  CHECK_THROWS_AS(tri6_point(x, 0.2, 0.2), std::invalid_argument);
}

}  // namespace test_quadrature_tri6
