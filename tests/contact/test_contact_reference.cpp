// Contact reference (model/contact/contact_reference.hpp): the patch-resultant normal and centre
// of pressure on synthetic gaps where they are known exactly, the spin pole of FASTSIM, and the
// S1002/UIC60 1:40 resultant against values of the exact half-space reference (issue #15).
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "model/contact/contact_geometry_table.hpp"
#include "model/contact/contact_reference.hpp"
#include "model/contact/ekp.hpp"
#include "model/contact/fastsim.hpp"
#include "model/contact/kalker_coefficients.hpp"
#include "model/geometry/s1002_wheel.hpp"
#include "model/geometry/uic60_rail.hpp"
#include "contact_test_gaps.hpp"

namespace test_contact_reference {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;
using namespace wtsim::contact;

namespace {

constexpr double E = 2.1e11, nu = 0.28;

ContactPatchField solve(const ContactGapView& gap, double approach) {
  ContactPatchField f(4, 19, 20);
  EkpNormalSolver(EkpSettings{E, nu, 0.5}).solve(gap, approach, 0.0, WheelSide::left, f);
  return f;
}

}  // namespace

TEST_CASE("contact reference: exact on synthetic interfaces (flat, tilted, constant curvature, two patches)") {
  auto g = contact::test::quadratic_gap(1.0 / (2 * 0.46), 1.0 / (2 * 0.3));
  std::vector<double> slope(g.s.size(), 0.0);
  auto view = g.view();
  view.contact_angle = 0.05;
  const auto f = solve(view, 50e-6);
  REQUIRE(f.n_patches == 1);
  // point: the table's γ, s = 0, whatever the interface
  const auto point = contact_reference(ContactReference::point, view, f);
  CHECK(point.contact_angle == 0.05);
  CHECK(point.s == 0.0);
  // no interface slope given: patch = point
  CHECK(contact_reference(ContactReference::patch, view, f).angle_offset == 0.0);
  // a uniformly tilted interface turns the resultant by exactly the tilt; the symmetric patch's
  // centre of pressure stays at s = 0 (round-off of the strip sums)
  for (auto& v : slope) v = 0.02;
  view.surface_slope = slope;
  const auto tilted = contact_reference(ContactReference::patch, view, f);
  CHECK(tilted.angle_offset == doctest::Approx(std::atan(0.02)).epsilon(1e-13));
  CHECK(tilted.contact_angle == doctest::Approx(0.05 + std::atan(0.02)).epsilon(1e-13));
  CHECK(std::abs(tilted.s) < 1e-12);
  // constant curvature (θ odd in s) on a symmetric patch: the point normal
  for (std::size_t j = 0; j < slope.size(); ++j) slope[j] = g.s[j] / 0.3;
  const auto curved = contact_reference(ContactReference::patch, view, f);
  CHECK(std::abs(curved.angle_offset) < 1e-15);
  // two patches with different interface tilts: the resultant of their loads
  auto two = contact::test::two_minima_gap(1.0 / (2 * 0.46), 1.0 / (2 * 0.3), 12e-3, 10e-6);
  std::vector<double> slope2(two.s.size());
  for (std::size_t j = 0; j < two.s.size(); ++j) slope2[j] = two.s[j] > 6e-3 ? 0.5 : 0.0;
  auto v2 = two.view();
  v2.surface_slope = slope2;
  const auto f2 = solve(v2, 40e-6);
  REQUIRE(f2.n_patches == 2);
  const double n0 = f2.patches[0].normal_force, n1 = f2.patches[1].normal_force;
  const auto r2 = contact_reference(ContactReference::patch, v2, f2);
  const double theta = std::atan(0.5);
  CHECK(r2.angle_offset == doctest::Approx(std::atan2(n1 * std::sin(theta), n0 + n1 * std::cos(theta))).epsilon(1e-12));
  // centre of pressure between the patches, at the load-weighted mean of their strip centres
  CHECK(r2.s > 0.0);
  CHECK(r2.s < 12e-3);
}

TEST_CASE("contact reference: FASTSIM's spin pole at s_p is a longitudinal creepage sigma phi s_p L1/L3") {
  // Traction slope along x: ξ/L1 − φ y/L3 with y = σ (s − s_p): moving the pole by s_p is the
  // longitudinal creepage σ φ s_p L1/L3 at the gap origin (same tractions, so same forces).
  auto g = contact::test::quadratic_gap(1.0 / (2 * 0.46), 1.0 / (2 * 0.3));
  const auto view = g.view();
  ContactPatchField a(4, 19, 20), b(4, 19, 20);
  const EkpNormalSolver ekp(EkpSettings{E, nu, 0.5});
  ekp.solve(view, 50e-6, 0.0, WheelSide::right, a);
  ekp.solve(view, 50e-6, 0.0, WheelSide::right, b);
  const Fastsim fs(FastsimSettings{E, nu, FlexibilityModel::three_flexibilities});
  const double phi = 0.3, s_p = 1.5e-3, sigma = lateral_sign(WheelSide::right);
  const auto flex = fastsim_flexibilities(a.patches[0].equivalent_semi_axis_x, a.patches[0].equivalent_semi_axis_y,
                                          fs.shear_modulus(), nu);
  fs.solve({0.0005, 0.0002, phi}, 0.3, a, s_p);
  fs.solve({0.0005 + sigma * phi * s_p * flex.l1 / flex.l3, 0.0002, phi}, 0.3, b, 0.0);
  CHECK(a.fx == doctest::Approx(b.fx).epsilon(1e-12));
  CHECK(a.fy == doctest::Approx(b.fy).epsilon(1e-12));
  // the moments are about different points: M_a = M_b + (σ s_p) Fx (moment of Fx about the pole)
  CHECK(a.mz == doctest::Approx(b.mz + sigma * s_p * b.fx).epsilon(1e-10));
}

TEST_CASE("contact reference: S1002/UIC60 1:40, 60 kN, patch resultant within 10 % of the 3D half-space reference") {
  // Fy/Fz of the frictionless contact from the exact half-space solution (data of
  // ../shared/reference/contact_lateral_normal_60kN.csv: right wheel, roll held at zero,
  // Fz_track = 60 kN) at shifts y_ws (mm, toward the right rail); the target is 10 % at
  // every shift (bench/contact_reference_check.py runs all 38). The point reference misses the
  // first two by −30 % and +59 % (docs/verification.md), so the check separates the two.
  const double shifts[] = {-2.0, 0.0, 0.3, 1.0, 3.0, 5.0, 6.0};
  const double fy_over_fz[] = {0.015375, 0.034582, 0.041051, 0.057735, 0.091458, 0.166813, 0.391919};
  ContactTableOptions o;
  o.dy_min = -6.1e-3;
  o.dy_max = 2.1e-3;
  o.solve_roll = false;
  const ContactGeometryTable table(geometry::make_s1002_profile(), geometry::make_uic60_head_profile(),
                                   geometry::WheelRailSetup{}, o);
  auto ws = table.make_workspace();
  ContactSample sample;
  ContactPatchField f(4, 19, 20);
  const EkpNormalSolver ekp(EkpSettings{E, nu, 0.5});
  for (std::size_t i = 0; i < std::size(shifts); ++i) {
    table.lookup(WheelSide::right, -shifts[i] * 1e-3, ws, sample);
    // N n_ref carries Fz = 60 kN: N = Fz / cos γ_ref (two passes: γ_ref depends weakly on N)
    double N = 60e3 / std::cos(sample.gap.contact_angle);
    ContactReferencePoint patch;
    for (int pass = 0; pass < 2; ++pass) {
      ekp.solve_for_load(sample.gap, N, 0.0, WheelSide::right, f);
      patch = contact_reference(ContactReference::patch, sample.gap, f);
      N = 60e3 / std::cos(patch.contact_angle);
    }
    const double ratio = std::tan(patch.contact_angle), point = std::tan(sample.gap.contact_angle);
    MESSAGE("y_ws = " << shifts[i] << " mm: Fy/Fz reference " << fy_over_fz[i] << ", patch " << ratio << " ("
                      << 100 * (ratio / fy_over_fz[i] - 1) << " %), point " << point << " ("
                      << 100 * (point / fy_over_fz[i] - 1) << " %)");
    CHECK(std::abs(ratio / fy_over_fz[i] - 1) < 0.10);
    if (shifts[i] == 0.0 || shifts[i] == 0.3) CHECK(std::abs(point / fy_over_fz[i] - 1) > 0.25);
  }
}

}  // namespace test_contact_reference
