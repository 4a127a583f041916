// Interpolation of the strip-law energy between table rows (model/contact/strip_law_energy.hpp,
// issue #15): the rows carry their own bed constants, and each piece is the cubic Hermite of the
// rows' energies with the rows' exact lateral slopes D_i as tangents. The bed constants make each
// piece's secant the mean of its end slopes at the calibration load, so there the lateral slope
// ∂U/∂Δy is exactly the linear interpolation of the rows' D (for a cubic Hermite with
// ΔU/h = (D_a + D_b)/2 the derivative is D_a (1 − u) + D_b u). The field before multiplied two
// separately interpolated factors (k(Δy) and the k0 energy), whose interpolation errors did not
// cancel: at 60 kN the lateral slope swung from −307 N (row −0.1 mm) to +151 N and back to −100 N
// (row 0) on the right wheel, lateral stiffnesses of ±1.2e7 N/m (5× the rows' secant, of both
// signs) — the washboard on which the solid-rail Hertz + patch static starts stalled.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "model/contact/contact_geometry_table.hpp"
#include "model/contact/strip_law_energy.hpp"
#include "model/geometry/s1002_wheel.hpp"
#include "model/geometry/uic60_rail.hpp"

namespace test_strip_law_interpolation {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

TEST_CASE("strip-law energy field: between rows the lateral slope follows the rows' slopes linearly at the calibration load") {
  static const geometry::ProfileCurve wheel = geometry::make_s1002_profile();
  static const geometry::ProfileCurve rail = geometry::make_uic60_head_profile();
  static const contact::ContactGeometryTable t(wheel, rail, geometry::WheelRailSetup{});
  const double load = 60e3, h = t.options().dy_step;
  for (const auto side : {contact::WheelSide::left, contact::WheelSide::right}) {
    const contact::StripLawEnergyField f(t, side, 1e12, 0.5, load);
    const auto& c = t.side(side);
    double worst = 0.0, where = 0.0;
    int pieces = 0;
    for (std::size_t i = 0; i + 1 < t.rows(); ++i) {
      const double y0 = t.dy()[i];
      if (std::abs(y0) > 2e-3 || c.contact_jump[i + 1]) continue;
      // the approach of the bed constants' consistency condition: mean of the rows' δ_c
      const double d = 0.5 * (f.approach_for_load(load, y0) + f.approach_for_load(load, y0 + h));
      const double a = f.evaluate(d, y0).lateral_slope, b = f.evaluate(d, y0 + h).lateral_slope;
      for (double u : {0.25, 0.5, 0.75}) {
        const double e = std::abs(f.evaluate(d, y0 + u * h).lateral_slope - ((1 - u) * a + u * b));
        if (e > worst) worst = e, where = y0;
      }
      ++pieces;
    }
    MESSAGE("side " << int(side) << ": " << pieces << " pieces, largest |dU/dy - linear interpolation of the rows'| = "
                    << worst << " N at dy " << where * 1e3 << " mm");
    CHECK(pieces > 30);
    // exact up to the round-off of the approach solves (1e-13 relative) and of U/h: measured
    // < 1e-9 N; bound 1e-6 N per N of load, against the ~300 N swings of the product interpolation
    CHECK(worst < 1e-6 * load);
  }
}

}  // namespace test_strip_law_interpolation
