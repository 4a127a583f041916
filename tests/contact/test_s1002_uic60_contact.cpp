// The paper's contact (Fig. 8): S1002 on UIC60 1:40 at zero shift, 60 kN, 19 strips.
// References available here: Hertz on the same geometry (curvatures at the contact point from
// the table) and the shape criterion "non-elliptic". No published EKP/CONTACT values for this
// exact pair could be retrieved (docs/contact.md says so), so the bounds are physical:
// the near-conformal crown contact spreads the load over a patch comparable to the Hertz
// ellipse (within ±30 %), and the EKP patch must not be an ellipse.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "model/contact/contact_geometry_table.hpp"
#include "model/contact/contact_solver.hpp"
#include "model/geometry/s1002_wheel.hpp"
#include "model/geometry/uic60_rail.hpp"

namespace test_s1002_uic60_contact {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {
/// The S1002 / UIC60 1:40 contact of one wheel at zero wheelset shift (a three-row table whose
/// middle row is Δy = 0). The table outlives the call in a static: the sample's gap views point
/// into it and into the workspace, so a sample is valid until the next call.
contact::ContactSample centred_contact(contact::WheelSide side) {
  contact::ContactTableOptions o;
  o.dy_min = -1e-4;
  o.dy_max = 1e-4;
  o.dy_step = 1e-4;
  static const contact::ContactGeometryTable table(geometry::make_s1002_profile(), geometry::make_uic60_head_profile(),
                                                   {}, o);
  static auto ws = table.make_workspace();
  contact::ContactSample sample;
  table.lookup(side, 0.0, ws, sample);
  return sample;
}
}  // namespace

TEST_CASE("S1002 / UIC60 1:40, 60 kN, zero shift: non-elliptic EKP patch close to Hertz in size and pressure") {
  const auto sample = centred_contact(contact::WheelSide::left);

  contact::ContactSolverSettings s;
  s.youngs_modulus = 2.1e11;
  s.poisson_ratio = 0.28;
  contact::WheelRailContactSolver solver(s);
  const contact::Creepages creep{0.001, 0.001, 0.0};
  const auto& f = solver.evaluate_ekp_for_load(sample.gap, 60e3, 0.0, contact::WheelSide::left, creep, 0.3);
  REQUIRE(f.n_patches >= 1);
  CHECK(f.normal_force == doctest::Approx(60e3).epsilon(1e-8));
  const auto& p = f.patches[0];

  const contact::HertzContact hz(0.5 * sample.longitudinal_curvature, 0.5 * sample.gap.transverse_curvature, 2.1e11,
                                 0.28);
  const auto h = hz.from_load(60e3);
  const double hertz_area = M_PI * h.semi_axis_x * h.semi_axis_y;
  CHECK(f.area / hertz_area == doctest::Approx(1.0).epsilon(0.3));
  CHECK(p.max_pressure / h.max_pressure == doctest::Approx(1.0).epsilon(0.3));
  CHECK(p.max_pressure > 0.3e9);
  CHECK(p.max_pressure < 1.5e9);

  // Non-elliptic: an ellipse's strip lengths are symmetric about the widest strip and follow
  // L(s) = L0 sqrt(1 − ((s − s_c)/w)²); measure the largest deviation from that shape.
  const int n = f.n_strips();
  double s_lo = 1e9, s_hi = -1e9, L0 = 0.0, s_c = 0.0;
  for (int j = 0; j < n; ++j) {
    const double L = f.strip_x_leading[j] - f.strip_x_trailing[j];
    s_lo = std::min(s_lo, f.strip_s[j] - 0.5 * f.strip_width[j]);
    s_hi = std::max(s_hi, f.strip_s[j] + 0.5 * f.strip_width[j]);
    if (L > L0) {
      L0 = L;
      s_c = f.strip_s[j];
    }
  }
  const double half = 0.5 * (s_hi - s_lo), centre = 0.5 * (s_hi + s_lo);
  double deviation = 0.0;
  for (int j = 0; j < n; ++j) {
    const double u = (f.strip_s[j] - centre) / half;
    const double ellipse = L0 * std::sqrt(std::max(0.0, 1.0 - u * u));
    deviation = std::max(deviation, std::abs(f.strip_x_leading[j] - f.strip_x_trailing[j] - ellipse) / L0);
  }
  MESSAGE("EKP: area " << f.area * 1e6 << " mm2 (Hertz " << hertz_area * 1e6 << "), p_max " << p.max_pressure / 1e6
                       << " MPa (Hertz " << h.max_pressure / 1e6 << "), shape deviation from an ellipse " << deviation
                       << ", widest strip offset " << (s_c - centre) * 1e3 << " mm");
  CHECK(deviation > 0.05);  // an elliptic patch on 19 strips deviates < 1 % (discretisation only)
}

TEST_CASE("S1002 / UIC60 1:40, 10 kN, zero shift: EKP against CONTACT's KPEC reference (Manchester case A2.2)") {
  // Reference: E. Vollebregt's CONTACT, examples/mbench_a22_kpec.ref_out, case 1 (right wheel,
  // y_ws = 0, F_z = 10 kN, ν = 0.28, G = 82 GPa, the same MBench S1002 / UIC60 1:40 profiles):
  // approach 17.79 µm, p_max 381.9 MPa, contact area 1033 elements × 0.2 × 0.2 mm = 41.3 mm².
  // KPEC corrects the virtual penetration per strip so that it is exact for ellipses, EKP uses
  // ε = 0.5 (paper): the methods differ by construction on this near-two-point contact. Bounds
  // of 15 % keep factor-level errors (modulus, p0 scaling, patch size) out; measured: approach
  // −5 %, area +11 %, p_max −12 %.
  const auto sample = centred_contact(contact::WheelSide::right);
  contact::ContactSolverSettings s;
  s.youngs_modulus = 2.0 * 82e9 * (1.0 + 0.28);  // CONTACT's G and ν
  s.poisson_ratio = 0.28;
  contact::WheelRailContactSolver solver(s);
  const auto& f = solver.evaluate_ekp_for_load(sample.gap, 10e3, 0.0, contact::WheelSide::right, {0, 0, 0}, 0.3);
  double pmax = 0.0;
  for (int i = 0; i < f.n_patches; ++i) pmax = std::max(pmax, f.patches[i].max_pressure);
  MESSAGE("EKP vs KPEC: approach " << f.approach * 1e6 << " um (17.79), area " << f.area * 1e6 << " mm2 (41.3), p_max "
                                   << pmax / 1e6 << " MPa (381.9)");
  CHECK(f.approach == doctest::Approx(17.79e-6).epsilon(0.15));
  CHECK(f.area == doctest::Approx(41.3e-6).epsilon(0.15));
  CHECK(pmax == doctest::Approx(381.9e6).epsilon(0.15));
}

}  // namespace test_s1002_uic60_contact
