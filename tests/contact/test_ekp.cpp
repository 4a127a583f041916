#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "contact_test_gaps.hpp"
#include "model/contact/contact_solver.hpp"
#include "model/contact/ekp.hpp"
#include "model/contact/elliptic_integrals.hpp"
#include "model/contact/fastsim.hpp"
#include "model/contact/hertz.hpp"

namespace test_ekp {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim::contact;
using wtsim::contact::test::quadratic_gap;
constexpr double pi = std::numbers::pi;
constexpr double E = 2.1e11, nu = 0.28;

namespace {
// Exact EKP result for a quadratic gap A x² + B s²: the virtual region at depth ε δ is the
// ellipse a_v = sqrt(εδ/A), b_v = sqrt(εδ/B), and strip-wise semi-elliptic pressure on an ellipse
// is the ellipsoidal (Hertz-type) distribution, whose central displacement is p0 b_min K(e)/E*
// (Johnson §3.9). So p0 = E* δ / (b_min K(e)), N = (2/3) π a_v b_v p0.
struct EllipseReference {
  double a, b, p0, N;
};
EllipseReference ekp_exact_for_quadratic_gap(double A, double B, double delta, double eps) {
  const double av = std::sqrt(eps * delta / A), bv = std::sqrt(eps * delta / B);
  const double mn = std::min(av, bv), mj = std::max(av, bv);
  const double K = complete_elliptic_integrals(1.0 - (mn * mn) / (mj * mj)).K;
  const double Estar = E / (2 * (1 - nu * nu));
  const double p0 = Estar * delta / (mn * K);
  return {av, bv, p0, 2.0 / 3.0 * pi * av * bv * p0};
}

ContactPatchField solve(const ContactGapView& g, double delta, int strips, int cells, double yaw = 0.0,
                        WheelSide side = WheelSide::left, int max_patches = 4) {
  const EkpNormalSolver ekp({E, nu, 0.5});
  ContactPatchField f(max_patches, strips, cells);
  ekp.solve(g, delta, yaw, side, f);
  return f;
}
}  // namespace

TEST_CASE("EKP on a quadratic gap converges to the exact virtual-ellipse solution and to Hertz") {
  // Three curvature ratios: circle (B/A = 1), wheel on rail crown (1.53), elongated (0.092).
  struct Case {
    double A, B;
  };
  for (const auto& [A, B] : {Case{0.5 / 0.46, 0.5 / 0.46}, Case{0.5 / 0.46, 0.5 / 0.3}, Case{0.5 / 0.46, 0.5 / 5.0}}) {
    CAPTURE(B / A);
    const auto owned = quadratic_gap(A, B);
    const auto g = owned.view();
    const double delta = 80e-6;
    const auto ref = ekp_exact_for_quadratic_gap(A, B, delta, 0.5);
    const auto hz = HertzContact(A, B, E, nu).from_approach(delta);
    // Discretisation error: the strip (midpoint) rule on the square-root lateral profile of the
    // patch converges as n^{-3/2}; measured |err| ≈ 0.3 n^{-3/2} (0.36 % at 19 strips × 20
    // cells, 0.11 % at 39 × 40). Tolerances: 0.6 % at 19 strips, ratio ≥ 2.5 per doubling
    // (2^{1.5} = 2.83 expected).
    const auto f19 = solve(g, delta, 19, 20);
    const auto f39 = solve(g, delta, 39, 40);
    REQUIRE(f19.n_patches == 1);
    const auto& p = f19.patches[0];
    const double err19 = f19.normal_force / ref.N - 1, err39 = f39.normal_force / ref.N - 1;
    CHECK(std::abs(err19) < 6e-3);
    CHECK(std::abs(err19) / std::abs(err39) > 2.5);
    CHECK(p.area == doctest::Approx(pi * ref.a * ref.b).epsilon(6e-3));
    CHECK(std::abs(f39.patches[0].area / (pi * ref.a * ref.b) - 1) < std::abs(p.area / (pi * ref.a * ref.b) - 1) / 2.5);
    CHECK(p.max_pressure == doctest::Approx(ref.p0).epsilon(6e-3));
    // Area vs Hertz: the virtual ellipse has area π δ/(2 sqrt(AB)); its ratio to the Hertz area
    // is 1 (circle), 1.006 (R460/R300) and 1.071 (elongated): EKP reproduces it.
    const double hertz_area = pi * hz.semi_axis_x * hz.semi_axis_y;
    CHECK(p.area / hertz_area == doctest::Approx(ref.a * ref.b / (hz.semi_axis_x * hz.semi_axis_y)).epsilon(6e-3));
    if (A == B) CHECK(ref.a * ref.b == doctest::Approx(hz.semi_axis_x * hz.semi_axis_y).epsilon(1e-12));
    CHECK(p.length == doctest::Approx(2 * ref.a).epsilon(1e-6));  // odd strip count: central strip at s = 0
    CHECK(p.width == doctest::Approx(2 * ref.b).epsilon(1e-4));   // lateral edges from the sampled gap
    CHECK(p.penetration == doctest::Approx(delta));
    CHECK(p.p0 == doctest::Approx(p.max_pressure).epsilon(1e-12));  // max pressure at the max-penetration strip
    // EKP vs Hertz at the same approach: with ε = 0.5 the virtual region of a circular contact
    // is exactly the Hertz circle (a² = R δ), so EKP = Hertz; for an ellipse EKP keeps the gap's
    // axis ratio sqrt(B/A) instead of Hertz's, giving the analytic ratio below (1.0000, 0.9991,
    // 0.9755 for the three cases). The solver reproduces that ratio within its discretisation error.
    const double expected_ratio = ref.N / hz.normal_force;
    if (A == B) CHECK(expected_ratio == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(f19.normal_force / hz.normal_force == doctest::Approx(expected_ratio).epsilon(6e-3));
    CHECK(f39.normal_force / hz.normal_force == doctest::Approx(expected_ratio).epsilon(2e-3));
    // Odd cell counts put a cell centre exactly on the max-penetration point (r = 0 for a
    // midpoint rule): the exact near-field integral handles it, same accuracy.
    for (const int n : {5, 19, 21}) {
      const auto fo = solve(g, delta, n, n);
      CAPTURE(n);
      CHECK(std::isfinite(fo.normal_force));
      // measured 3.6 %, 0.37 %, 0.31 %: ≈ 0.3–0.4 n^{-3/2}, as for the even counts above
      CHECK(std::abs(fo.normal_force / ref.N - 1) < 0.45 * std::pow(n, -1.5));
    }
  }
}

TEST_CASE("EKP: pressure map integrates to the normal force and has the semi-elliptic shape") {
  const auto owned = quadratic_gap(0.5 / 0.46, 0.5 / 0.3);
  const auto f = solve(owned.view(), 70e-6, 19, 20);
  double load = 0.0, pmax = 0.0;
  for (int c = 0; c < f.n_cells(); ++c) {
    load += f.pressure[c] * f.cell_dx[c] * f.strip_width[c / f.cells_per_strip()];
    pmax = std::max(pmax, f.pressure[c]);
  }
  CHECK(load == doctest::Approx(f.normal_force).epsilon(1e-12));
  CHECK(pmax <= f.patches[0].max_pressure * 1.01);  // cell values of the semi-ellipse, normalised per strip
  // Strip edges symmetric without yaw; cells ordered from the leading edge.
  const int j = 9;
  CHECK(f.strip_x_leading[j] == doctest::Approx(-f.strip_x_trailing[j]).epsilon(1e-14));
  CHECK(f.cell_x[f.cell_index(0, j, 0)] > f.cell_x[f.cell_index(0, j, 1)]);
}

TEST_CASE("EKP: the force-approach relation is smooth (no jumps for the time integrator)") {
  // For a quadratic gap N ∝ δ^{3/2} exactly (the patch scales self-similarly with sqrt(δ)), so
  // the local exponent d ln N / d ln δ must stay at 1.5 over a fine sweep of δ: any switching
  // between integration rules or strip/cell reassignment would show up as a jump.
  const auto owned = quadratic_gap(0.5 / 0.46, 0.5 / 0.3);
  const EkpNormalSolver ekp({E, nu, 0.5});
  ContactPatchField f(4, 19, 20);
  double prev_logN = 0.0, prev_logd = 0.0;
  for (int i = 0; i <= 400; ++i) {
    const double delta = 60e-6 * (1.0 + 0.25 * i / 400.0);
    ekp.solve(owned.view(), delta, 0.0, WheelSide::left, f);
    const double logN = std::log(f.normal_force), logd = std::log(delta);
    if (i > 0) {
      CAPTURE(delta);
      // Tolerance: the gap is linearly interpolated between samples (every 0.05 mm), so the patch
      // edges move with small kinks when they cross a sample: a relative change of the edge
      // speed ~ Δs/width ≈ 0.5 % (measured exponent range 1.498–1.502). A jump of only 1e-5 in
      // ln N across one step (Δ ln δ = 6e-4) would change the exponent by 0.017.
      CHECK((logN - prev_logN) / (logd - prev_logd) == doctest::Approx(1.5).epsilon(4e-3));
    }
    prev_logN = logN;
    prev_logd = logd;
  }
}

TEST_CASE("EKP: approach <= 0 gives zero force and no patch, NaN approach throws") {
  const auto owned = quadratic_gap(1.0, 1.5);
  for (const double d : {0.0, -1e-5}) {
    const auto f = solve(owned.view(), d, 19, 20);
    CHECK(f.n_patches == 0);
    CHECK(f.normal_force == 0.0);
    CHECK(f.area == 0.0);
  }
  CHECK_THROWS_AS(solve(owned.view(), NAN, 19, 20), std::invalid_argument);
}

TEST_CASE("EKP: approach from load is the inverse of the force–approach relation") {
  const double A = 0.5 / 0.46, B = 0.5 / 0.3;
  const auto owned = quadratic_gap(A, B);
  const EkpNormalSolver ekp({E, nu, 0.5});
  ContactPatchField f(4, 19, 20);
  for (const double N : {1e3, 60e3, 200e3}) {
    const double delta = ekp.solve_for_load(owned.view(), N, 0.0, WheelSide::left, f);
    CHECK(f.normal_force == doctest::Approx(N).epsilon(1e-10));
    CHECK(f.approach == delta);
    // N ∝ δ^{3/2} for a quadratic gap, and EKP ≈ Hertz (ratio 0.9991 · (1 + discretisation)) so
    // the approach agrees with Hertz to 2/3 of the force tolerance.
    CHECK(delta == doctest::Approx(HertzContact(A, B, E, nu).from_load(N).approach).epsilon(5e-3));
  }
  CHECK_THROWS_WITH_AS(ekp.solve_for_load(owned.view(), 0.0, 0.0, WheelSide::left, f),
                       doctest::Contains("normal load must be finite and > 0 N"), std::invalid_argument);
  CHECK_THROWS_AS(ekp.solve_for_load(owned.view(), -5.0, 0.0, WheelSide::left, f), std::invalid_argument);
}

TEST_CASE("EKP: a gap with two separated minima gives two patches, each solved") {
  const double A = 0.5 / 0.46, B = 0.5 / 0.3, h2 = 10e-6, delta = 60e-6;
  // Hump between the minima at s = d/2: B d²/4 = 167 µm > δ for d = 20 mm: separate regions.
  const auto owned = wtsim::contact::test::two_minima_gap(A, B, 0.02, h2);
  const auto f = solve(owned.view(), delta, 19, 20);
  REQUIRE(f.n_patches == 2);
  const auto& p1 = f.patches[0];
  const auto& p2 = f.patches[1];
  CHECK(p1.s_max_penetration == doctest::Approx(0.0));
  CHECK(p2.s_max_penetration == doctest::Approx(0.02));
  CHECK(p2.penetration == doctest::Approx(delta - h2));
  // Each patch is an independent quadratic-gap EKP problem: compare with the single-patch solver.
  const auto single1 = solve(quadratic_gap(A, B).view(), delta, 19, 20);
  const auto single2 = solve(quadratic_gap(A, B).view(), delta - h2, 19, 20);
  CHECK(p1.normal_force == doctest::Approx(single1.normal_force).epsilon(1e-6));
  CHECK(p2.normal_force == doctest::Approx(single2.normal_force).epsilon(1e-6));
  CHECK(f.normal_force == doctest::Approx(p1.normal_force + p2.normal_force).epsilon(1e-14));
  // Strips of the second patch lie around s = 20 mm.
  CHECK(f.strip_s[19] > 0.015);
  // FASTSIM on both patches: totals are the sums of the per-patch forces.
  ContactPatchField g = f;
  Fastsim({E, nu}).solve({0.001, 0.0005, 0.0}, 0.3, g);
  CHECK(g.fx == doctest::Approx(g.patches[0].fx + g.patches[1].fx).epsilon(1e-14));
  CHECK(g.patches[1].fx < 0.0);
  CHECK(std::abs(g.patches[1].fx) < std::abs(g.patches[0].fx));  // smaller patch, smaller force
  // Minima closer together (hump 26.7 µm < δ): one connected region, one patch.
  const auto close = solve(wtsim::contact::test::two_minima_gap(A, B, 0.008, h2).view(), delta, 19, 20);
  CHECK(close.n_patches == 1);
  // Capacity exceeded → clear error.
  CHECK_THROWS_WITH_AS(solve(owned.view(), delta, 19, 20, 0.0, WheelSide::left, 1), doctest::Contains("max_patches"),
                       std::runtime_error);
}

TEST_CASE("EKP: yaw shears the strips along x_c = -psi cos(gamma) y") {
  auto owned = quadratic_gap(0.5 / 0.46, 0.5 / 0.3);
  owned.angle = 0.3;
  const double psi = 0.01, delta = 80e-6;
  const auto f0 = solve(owned.view(), delta, 19, 20);
  for (const auto side : {WheelSide::left, WheelSide::right}) {
    const auto f = solve(owned.view(), delta, 19, 20, psi, side);
    const double sigma = lateral_sign(side);
    for (const int j : {0, 5, 13}) {
      const double xc = 0.5 * (f.strip_x_leading[j] + f.strip_x_trailing[j]);
      CHECK(xc == doctest::Approx(-psi * std::cos(0.3) * sigma * f.strip_s[j]).epsilon(1e-12));
      CHECK(f.strip_x_leading[j] != doctest::Approx(-f.strip_x_trailing[j]));
      // strip lengths are unchanged by the shear
      CHECK(f.strip_x_leading[j] - f.strip_x_trailing[j] ==
            doctest::Approx(f0.strip_x_leading[j] - f0.strip_x_trailing[j]).epsilon(1e-12));
    }
    // A sheared quadratic gap A(x + ψn y)² + B y² has the same determinant AB: its principal
    // curvatures change by O(ψ²) only, so N changes by O(ψ²) ~ 1e-4 (plus the change in how the
    // strips cut the sheared patch).
    CHECK(f.normal_force == doctest::Approx(f0.normal_force).epsilon(1e-3));
  }
}

TEST_CASE("EKP: realistic two-radius gap (UIC60 crown R300/R80 junction) at 60 kN is non-elliptic") {
  const auto owned = wtsim::contact::test::two_arc_rail_gap(8.5);
  const EkpNormalSolver ekp({E, nu, 0.5});
  ContactPatchField f(4, 19, 20);
  ekp.solve_for_load(owned.view(), 60e3, 0.0, WheelSide::left, f);
  REQUIRE(f.n_patches == 1);
  const auto& p = f.patches[0];
  // The R80 arc begins 2 mm on the +s side: the patch is cut short there. An ellipse centred at
  // the contact point would have s_min = −s_max; here the lateral asymmetry is ≈ 12 % of the width.
  const double asymmetry = (p.s_max + p.s_min) / p.width;
  CHECK(asymmetry < -0.08);
  // Strip half-lengths fall faster toward +s than toward −s at equal distance from the contact point.
  const auto half_length_at = [&](double s) {
    int best = 0;
    for (int j = 0; j < 19; ++j)
      if (std::abs(f.strip_s[j] - s) < std::abs(f.strip_s[best] - s)) best = j;
    return 0.5 * (f.strip_x_leading[best] - f.strip_x_trailing[best]);
  };
  CHECK(half_length_at(3.5e-3) < 0.8 * half_length_at(-3.5e-3));
  // Plausible maximum pressure for 60 kN on a 460 mm wheel and a railhead crown (≈ 1–1.5 GPa);
  // Hertz with R300 alone gives 1.035 GPa, the narrower EKP patch a little more.
  CHECK(p.max_pressure > 1.0e9);
  CHECK(p.max_pressure < 1.5e9);
  CHECK(p.max_pressure > HertzContact(0.5 / 0.46, 0.5 / 0.3, E, nu).from_load(60e3).max_pressure);
}

TEST_CASE("EKP: bad gaps and settings throw with clear messages") {
  const EkpNormalSolver ekp({E, nu, 0.5});
  ContactPatchField f(2, 19, 20);
  auto owned = quadratic_gap(1.0, 1.5);
  auto bad = owned;
  bad.curvature.pop_back();
  CHECK_THROWS_WITH_AS(ekp.solve(bad.view(), 1e-5, 0.0, WheelSide::left, f), doctest::Contains("same length"),
                       std::invalid_argument);
  bad = owned;
  std::swap(bad.s[10], bad.s[11]);
  CHECK_THROWS_WITH_AS(ekp.solve(bad.view(), 1e-5, 0.0, WheelSide::left, f), doctest::Contains("strictly ascending"),
                       std::invalid_argument);
  bad = owned;
  std::fill(bad.curvature.begin(), bad.curvature.end(), -1.0);
  CHECK_THROWS_WITH_AS(ekp.solve(bad.view(), 1e-5, 0.0, WheelSide::left, f), doctest::Contains("longitudinal curvature"),
                       std::invalid_argument);
  // Interpenetration beyond the tabulated range: B · 0.03² = 1.35 mm < 2 mm approach.
  CHECK_THROWS_WITH_AS(ekp.solve(owned.view(), 4e-3, 0.0, WheelSide::left, f), doctest::Contains("wider range of s"),
                       std::runtime_error);
  CHECK_THROWS_AS(EkpNormalSolver({0.0, nu, 0.5}), std::invalid_argument);
  CHECK_THROWS_AS(EkpNormalSolver({E, 0.5, 0.5}), std::invalid_argument);
  CHECK_THROWS_AS(EkpNormalSolver({E, nu, 0.0}), std::invalid_argument);
}

TEST_CASE("Exact 1/r integral over rectangles") {
  // Square [−h, h]² around the origin: ∬ 1/r = 8 h asinh(1).
  const double h = 1.3e-3;
  CHECK(rectangle_inverse_distance_integral(-h, h, -h, h) == doctest::Approx(8 * h * std::asinh(1.0)).epsilon(1e-14));
  // Offset rectangles (and ones touching the axes) vs a fine 2D Gauss–Legendre product rule
  // (the integrand is smooth away from the origin: 10 × 10 panels of 4 × 4 points, error ≪ 1e-9).
  const double gx[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
  const double gw[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
  struct R {
    double x1, x2, s1, s2;
  };
  for (const auto& r : {R{1.0, 2.5, -0.5, 0.7}, R{-3.0, -1.0, 2.0, 2.5}, R{0.5, 1.0, 0.0, 0.3}, R{-1.0, -0.2, -2.0, -1.5}}) {
    double ref = 0.0;
    const int m = 10;
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j)
        for (int a = 0; a < 4; ++a)
          for (int b = 0; b < 4; ++b) {
            const double hx = (r.x2 - r.x1) / m, hs = (r.s2 - r.s1) / m;
            const double x = r.x1 + (i + 0.5 + 0.5 * gx[a]) * hx, s = r.s1 + (j + 0.5 + 0.5 * gx[b]) * hs;
            ref += gw[a] * gw[b] * 0.25 * hx * hs / std::sqrt(x * x + s * s);
          }
    CHECK(rectangle_inverse_distance_integral(r.x1, r.x2, r.s1, r.s2) == doctest::Approx(ref).epsilon(1e-9));
  }
}

}  // namespace test_ekp
