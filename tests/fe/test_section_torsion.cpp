#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "model/fe/polygon_mesher.hpp"
#include "model/fe/section_torsion.hpp"
#include "model/rail/safe_section.hpp"
#include "tests/fe/test_shapes.hpp"

namespace test_section_torsion {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

TEST_CASE("St Venant torsion constant: rectangle vs exact series, converging from above") {
  const double j = test::rectangle_torsion_constant(0.1, 0.05);
  double err[2];
  const double hs[2] = {0.02, 0.01};
  for (int i = 0; i < 2; ++i) {
    err[i] = fe::torsion_constant(fe::mesh_polygon(test::rectangle(0.05, 0.1), hs[i])) / j - 1;
    MESSAGE("h = ", hs[i], " m: J_FE/J - 1 = ", err[i]);
  }
  // displacement FE (minimisation) ⇒ J_FE ≥ J; smooth warping, quadratic elements ⇒ error ~ h⁴
  CHECK(err[0] > 0);
  CHECK(err[1] > 0);
  CHECK(err[0] / err[1] > 8.0);
  CHECK(err[1] < 5e-4);
}

TEST_CASE("St Venant torsion constant of the rail-like section equals the SAFE low-k torsion stiffness") {
  // At k → 0 the SAFE torsion branch is ω² = GJk²/(ρI_p) with J from the same warping
  // minimisation on the same mesh, up to O(k²) warping-inertia/rigidity terms (k = 0.05 1/m:
  // E Γ k²/(GJ) ~ 1e-5 with Γ ≈ 2e-8 m⁶) and the Lanczos/Rayleigh precision.
  fe::PolygonMesherOptions opt;
  opt.size = [](double, double z) { return z > 0.12 ? 0.006 : 0.009; };
  const fe::SectionMesh mesh = fe::mesh_polygon(test::rail_like(), opt);
  const double j = fe::torsion_constant(mesh);
  const fe::SectionProperties p = fe::section_properties(mesh);
  MESSAGE("rail-like section J = ", j * 1e8, " cm4 (60E1 reference about 221 cm4)");
  const fe::IsotropicMaterial mat{};
  const rail::SafeSection s(mesh, mat);
  const double k = 0.05;
  // the torsion branch is the 3rd mode (lateral, vertical bending below it at this k)
  const auto m = s.solve(k, 1.2 * std::sqrt(mat.shear_modulus() * j / (mat.density * (p.i_yy + p.i_zz))) * k);
  REQUIRE(m.omega.size() >= 3);
  const double j_safe = std::pow(m.omega(2) / k, 2) * mat.density * (p.i_yy + p.i_zz) / mat.shear_modulus();
  CHECK(j_safe == doctest::Approx(j).epsilon(1e-4));
}

}  // namespace test_section_torsion
