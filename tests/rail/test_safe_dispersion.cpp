#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "model/fe/polygon_mesher.hpp"
#include "model/rail/safe_section.hpp"
#include "tests/fe/test_shapes.hpp"

namespace test_safe_dispersion {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {

constexpr double kWidth = 0.05;   // m, along y
constexpr double kHeight = 0.10;  // m, along z

double rectangle_torsion_constant(double a, double b) { return test::rectangle_torsion_constant(a, b); }

rail::SafeSection rectangle_section(double h) {
  return rail::SafeSection(fe::mesh_polygon(test::rectangle(kWidth, kHeight), h), fe::IsotropicMaterial{});
}

}  // namespace

TEST_CASE("SAFE rectangle: low-k bending -> Euler-Bernoulli, longitudinal -> bar speed, torsion -> St Venant") {
  const fe::IsotropicMaterial mat{};
  const double a = kWidth * kHeight;
  const double i_lat = kHeight * std::pow(kWidth, 3) / 12, i_vert = kWidth * std::pow(kHeight, 3) / 12;
  const double e = mat.youngs_modulus, rho = mat.density, g = mat.shear_modulus();
  const double j = rectangle_torsion_constant(kHeight, kWidth);
  const rail::SafeSection s = rectangle_section(0.01);
  MESSAGE(s.description());

  double err_bend[2][2];
  const double ks[2] = {0.5, 0.25};
  for (int ik = 0; ik < 2; ++ik) {
    const double k = ks[ik];
    const auto modes = s.solve(k, 2.2 * std::sqrt(e / rho) * k);  // the 4 low branches only
    REQUIRE(modes.omega.size() == 4);
    const double w_lat = std::sqrt(e * i_lat / (rho * a)) * k * k;
    const double w_vert = std::sqrt(e * i_vert / (rho * a)) * k * k;
    const double w_tors = std::sqrt(g * j / (rho * (i_lat + i_vert))) * k;
    const double w_long = std::sqrt(e / rho) * k;
    err_bend[ik][0] = modes.omega(0) / w_lat - 1;
    err_bend[ik][1] = modes.omega(1) / w_vert - 1;
    const double err_t = modes.omega(2) / w_tors - 1, err_l = modes.omega(3) / w_long - 1;
    MESSAGE("k = ", k, ": rel. errors lateral ", err_bend[ik][0], ", vertical ", err_bend[ik][1], ", torsion ", err_t,
            ", longitudinal ", err_l);
    // shear + rotary inertia lower the bending frequency by ≈ ½(kr)²(1 + E/(κG)) with r = h/√12,
    // κ = 0.85: 4.3e-4 (vertical) at k = 0.5; the section FE error is far smaller
    CHECK(err_bend[ik][0] < 0.0);
    CHECK(err_bend[ik][1] < 0.0);
    CHECK(std::abs(err_bend[ik][1]) < 6e-4 * (k / 0.5) * (k / 0.5));
    CHECK(std::abs(err_bend[ik][0]) < 6e-4 * (k / 0.5) * (k / 0.5));
    // Love's lateral-inertia correction ν²k²I_p/(2A) = 1.2e-5 at k = 0.5
    CHECK(std::abs(err_l) < 3e-5);
    // warping inertia/rigidity corrections are O(k²) and tiny; the FE error in J dominates (< 0.1 % at h = b/5)
    CHECK(std::abs(err_t) < 1e-3);
  }
  // the deviation from Euler-Bernoulli is O(k²): halving k divides it by ≈ 4
  for (int c = 0; c < 2; ++c) CHECK(err_bend[0][c] / err_bend[1][c] == doctest::Approx(4.0).epsilon(0.05));
}

TEST_CASE("SAFE rectangle: St Venant torsion constant converges under mesh refinement") {
  const fe::IsotropicMaterial mat{};
  const double j = rectangle_torsion_constant(kHeight, kWidth);
  const double ip = (kHeight * std::pow(kWidth, 3) + kWidth * std::pow(kHeight, 3)) / 12;
  const double k = 0.25;
  double err[2];
  const double hs[2] = {0.02, 0.01};
  for (int i = 0; i < 2; ++i) {
    const rail::SafeSection s = rectangle_section(hs[i]);
    const auto modes = s.solve(k, 2.2 * std::sqrt(mat.youngs_modulus / mat.density) * k);
    REQUIRE(modes.omega.size() == 4);
    const double j_fe = std::pow(modes.omega(2) / k, 2) * mat.density * ip / mat.shear_modulus();
    err[i] = j_fe / j - 1;
    MESSAGE("h = ", hs[i], " m: J_FE / J_exact - 1 = ", err[i]);
  }
  // displacement FE is stiff: J_FE ≥ J; with quadratic elements the energy error falls ~ h⁴
  CHECK(err[0] > 0);
  CHECK(err[1] > 0);
  CHECK(err[0] / err[1] > 8.0);
}

}  // namespace test_safe_dispersion
