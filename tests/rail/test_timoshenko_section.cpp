#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "model/fe/polygon_mesher.hpp"
#include "model/fe/section_torsion.hpp"
#include "model/rail/safe_section.hpp"
#include "model/rail/timoshenko_section.hpp"
#include "tests/rail/uic60_beam_properties.hpp"
#include "tests/fe/test_shapes.hpp"

namespace test_timoshenko_section {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {

rail::BeamSectionProperties uic60_like() {
  return test::uic60_beam_properties();  // 60E1 values
}

// Timoshenko dispersion, written independently: det[[κGAk² − ρAω², κGAk], [κGAk, EIk² + κGA − ρIω²]] = 0
// → (ρA ρI) ω⁴ − (ρA(EIk² + κGA) + ρI κGAk²) ω² + κGA·EI·k⁴ = 0
std::pair<double, double> timoshenko_branches(double k, double e, double g, double rho, double a, double i, double kappa) {
  const double s = kappa * g * a;
  const double qa = rho * a * rho * i, qb = rho * a * (e * i * k * k + s) + rho * i * s * k * k, qc = s * e * i * std::pow(k, 4);
  const double d = std::sqrt(qb * qb - 4 * qa * qc);
  const double w2_hi = (qb + d) / (2 * qa);
  return {std::sqrt(qc / (qa * w2_hi)), std::sqrt(w2_hi)};
}

}  // namespace

TEST_CASE("Timoshenko section reproduces the analytic bending, torsion and axial dispersion") {
  const fe::IsotropicMaterial mat{};
  const rail::BeamSectionProperties p = uic60_like();
  const rail::TimoshenkoSection sec(p, mat);
  const double e = mat.youngs_modulus, g = mat.shear_modulus(), rho = mat.density;
  for (double k : {0.0, 0.01, 0.3, 2.0, 15.0, 80.0, 400.0}) {
    std::vector<double> expected;
    const auto v = timoshenko_branches(k, e, g, rho, p.area, p.i_vertical, p.shear_coefficient_vertical);
    const auto l = timoshenko_branches(k, e, g, rho, p.area, p.i_lateral, p.shear_coefficient_lateral);
    expected = {v.first, v.second, l.first, l.second, std::sqrt(e / rho) * k,
                std::sqrt(g * p.torsion_constant / (rho * (p.i_vertical + p.i_lateral))) * k};
    if (k == 0.0) {  // rigid modes and the two shear cut-offs
      expected = {0, 0, 0, 0, std::sqrt(p.shear_coefficient_vertical * g * p.area / (rho * p.i_vertical)),
                  std::sqrt(p.shear_coefficient_lateral * g * p.area / (rho * p.i_lateral))};
    }
    std::sort(expected.begin(), expected.end());
    const auto m = sec.solve(k, 1e12);
    REQUIRE(m.omega.size() == 6);
    for (int i = 0; i < 6; ++i) {
      // closed-form blocks: agreement to round-off (a few ulp of the quadratic formula)
      CHECK(m.omega(i) == doctest::Approx(expected[static_cast<std::size_t>(i)]).epsilon(1e-13));
    }
    // M-orthonormal shapes that solve K(k) U = ω² M U
    const Eigen::MatrixXd kd(sec.stiffness_matrix(k)), md(sec.mass_matrix());
    CHECK((m.shapes.transpose() * md * m.shapes - Eigen::MatrixXd::Identity(6, 6)).norm() < 1e-12);
    for (int i = 0; i < 6; ++i) {
      const Eigen::VectorXd r = kd * m.shapes.col(i) - m.omega(i) * m.omega(i) * md * m.shapes.col(i);
      CHECK(r.norm() <= 1e-12 * kd.norm() * m.shapes.col(i).norm());
    }
  }
  CHECK(sec.count_modes_below(2.0, 100.0) == 0);
  rail::BeamSectionProperties bad = p;
  bad.torsion_constant = 0.0;
  CHECK_THROWS_WITH_AS(rail::TimoshenkoSection(bad, mat), doctest::Contains("torsion constant"), std::invalid_argument);
}

TEST_CASE("free rail-like section: SAFE bending dispersion matches Timoshenko at low k") {
  const fe::IsotropicMaterial mat{};
  fe::PolygonMesherOptions opt;
  opt.size = [](double, double z) { return z > 0.12 ? 0.006 : 0.009; };
  const fe::SectionMesh mesh = fe::mesh_polygon(test::rail_like(), opt);
  const fe::SectionProperties sp = fe::section_properties(mesh);
  const rail::SafeSection safe(mesh, mat);
  rail::BeamSectionProperties bp;
  bp.area = sp.area;
  bp.i_vertical = sp.i_yy;
  bp.i_lateral = sp.i_zz;
  bp.torsion_constant = fe::torsion_constant(mesh);
  bp.shear_coefficient_vertical = 0.4;
  bp.shear_coefficient_lateral = 0.54;
  bp.y_ref = sp.centroid.x();
  bp.z_ref = sp.centroid.y();
  const rail::TimoshenkoSection beam(bp, mat);
  for (double k : {0.25, 0.5}) {
    const auto s = safe.solve(k, 400.0 * k * k);  // the two bending branches (ω ≈ 138k² and 325k²)
    REQUIRE(s.omega.size() == 2);
    const auto b = beam.solve(k, 400.0 * k * k);
    REQUIRE(b.omega.size() == 2);
    const double e_lat = s.omega(0) / b.omega(0) - 1, e_vert = s.omega(1) / b.omega(1) - 1;
    MESSAGE("k = ", k, " 1/m: SAFE/Timoshenko - 1: lateral ", e_lat, ", vertical ", e_vert);
    // Vertical (symmetric plane, no coupling): both models carry the same EI; the shear term
    // ½(kr)²E/(κG) ≈ 1.6e-3 at k = 0.5 (r = 63 mm) is only known to ±25 % through κ, and the
    // section FE error in EI is < 1e-5, so |Δ| < 4e-4·(k/0.5)².
    CHECK(std::abs(e_vert) < 4e-4 * (k / 0.5) * (k / 0.5));
    // Lateral: in addition the inertia coupling with torsion through the shear-centre offset
    // e ≈ 35 mm (absent from the beam) lowers SAFE by ~ (ω_L/ω_T)²·ρAe²/(ρI_p) ≈ 2e-3·(k/0.5)²
    CHECK(e_lat < 0.0);
    CHECK(std::abs(e_lat) < 4e-3 * (k / 0.5) * (k / 0.5));
  }
}

}  // namespace test_timoshenko_section
