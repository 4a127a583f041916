// The exact half-space normal solver (the reference of the load-dependence check,
// bench/contact_reference_check.py) against Hertz on quadratic gaps, where Hertz is the exact
// solution of the same half-space problem.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "contact_test_gaps.hpp"
#include "model/contact/contact_reference.hpp"
#include "model/contact/halfspace_normal.hpp"
#include "model/contact/hertz.hpp"

namespace test_halfspace_normal {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim::contact;

TEST_CASE("half-space normal contact on a quadratic gap converges to Hertz") {
  const double E = 210e9, nu = 0.28, N = 60e3;
  // circle and a wheel-on-crown ellipse (B/A = 1.53); 60 kN gives semi-axes ≈ 5-7 mm
  struct Case {
    double A, B;
  };
  for (const auto& [A, B] : {Case{0.5 / 0.46, 0.5 / 0.46}, Case{0.5 / 0.46, 0.5 / 0.3}}) {
    CAPTURE(B / A);
    const auto owned = test::quadratic_gap(A, B);
    const auto hz = HertzContact(A, B, E, nu).from_load(N);
    double err_delta[2], err_area[2];
    for (int k = 0; k < 2; ++k) {
      HalfspaceNormalSettings st;
      st.youngs_modulus = E;
      st.poisson_ratio = nu;
      st.cell_size = k == 0 ? 4e-4 : 2e-4;
      ContactPatchField field(1, 1, 1);
      const auto sol = solve_halfspace_normal(owned.view(), N, st, WheelSide::left, field);
      err_delta[k] = sol.approach / hz.approach - 1.0;
      err_area[k] = sol.area / (std::numbers::pi * hz.semi_axis_x * hz.semi_axis_y) - 1.0;
      MESSAGE("cell " << st.cell_size * 1e3 << " mm: delta " << sol.approach * 1e6 << " um (Hertz " << hz.approach * 1e6
                      << "), area " << sol.area * 1e6 << " mm2, p_max " << sol.max_pressure * 1e-6 << " MPa (Hertz "
                      << hz.max_pressure * 1e-6 << "), " << sol.iterations << " iterations, " << sol.cells << " cells");
      // load balance is exact; a symmetric gap gives the point reference
      double load = 0.0;
      for (int j = 0; j < field.n_strips(); ++j)
        for (int c = 0; c < field.cells_per_strip(); ++c) {
          const auto i = std::size_t(field.cell_index(0, j, c));
          load += field.pressure[i] * field.cell_dx[i] * field.strip_width[std::size_t(j)];
        }
      CHECK(load == doctest::Approx(N).epsilon(1e-9));
      CHECK(contact_reference(ContactReference::patch, owned.view(), field).s == doctest::Approx(0.0).epsilon(1e-12));
    }
    // Piecewise-constant pressure on cells of size d (collocation at the centres): the approach
    // converges as O((d/a)²) (measured ≈ 0.03 (d/a)², a the smaller semi-axis); bound 0.1 (d/a)²
    // (5e-4 at 0.4 mm, 1.2e-4 at 0.2 mm), and it must fall with d. The area counts whole cells:
    // its error is O(d/a), bound 0.5 d/a.
    const double a = std::min(hz.semi_axis_x, hz.semi_axis_y);
    for (int k = 0; k < 2; ++k) {
      const double d_over_a = (k == 0 ? 4e-4 : 2e-4) / a;
      CHECK(std::abs(err_delta[k]) < 0.1 * d_over_a * d_over_a);
      CHECK(std::abs(err_area[k]) < 0.5 * d_over_a);
    }
    CHECK(std::abs(err_delta[1]) < std::abs(err_delta[0]));
  }
}

}  // namespace test_halfspace_normal
