// Wear accumulation on the (X, s) grid: conservation (grid volume = time integral of the wear
// rate), the steady depth of a uniform patch, and the contact filter that the deposit produces.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "model/wear/roughness_update.hpp"
#include "model/wear/wear_grid.hpp"

namespace test_wear_grid {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;
using namespace wtsim::wear;

namespace {

/// A rectangular patch 2a × 2b, uniform work density w (Pa), `strips` × `cells` cells.
contact::ContactPatchField uniform_patch(double a, double b, double w, int strips = 10, int cells = 20) {
  contact::ContactPatchField f(1, strips, cells);
  f.n_patches = 1;
  const double ds = 2.0 * b / strips, dx = 2.0 * a / cells;
  for (int j = 0; j < strips; ++j) {
    f.strip_s[std::size_t(j)] = -b + (j + 0.5) * ds;
    f.strip_width[std::size_t(j)] = ds;
    f.strip_x_leading[std::size_t(j)] = a;
    f.strip_x_trailing[std::size_t(j)] = -a;
    for (int k = 0; k < cells; ++k) {
      const auto c = std::size_t(f.cell_index(0, j, k));
      f.cell_x[c] = a - (k + 0.5) * dx;
      f.cell_s[c] = f.strip_s[std::size_t(j)];
      f.cell_dx[c] = dx;
      f.pressure[c] = 1e9;
      f.work_density[c] = w;
      f.traction_x[c] = 3e8;
      f.traction_y[c] = 0.0;
    }
  }
  return f;
}

}  // namespace

TEST_CASE("wear grid: worn volume on the grid equals the time integral of the wear rate") {
  const double a = 6e-3, b = 5e-3, w = 2e6;  // Tγ/A = 2 N/mm²: USFD mild regime
  auto f = uniform_patch(a, b, w);
  WearGridSpec spec{0.0, 0.2, 5e-4, -0.01, 0.01, 1e-3};
  WearGrid grid(spec);
  const WearLawParameters law;
  const double step = 5e-4, V = 80.0;
  double sampled = 0.0;
  // a patch whose centre wanders laterally (and not on grid nodes): overlaps are split over cells
  for (int k = 0; k * step <= 0.25; ++k)
    sampled += grid.deposit(f, -0.03 + k * step + 1.3e-4, 7e-4 * std::sin(0.3 * k), step, V, law);
  const double rate_volume = depth_per_distance(law, {w, 1e9, 3e8, V}) * (4.0 * a * b);  // m³ per m rolled
  CHECK(sampled == doctest::Approx(rate_volume * step * double(int(0.25 / step) + 1)).epsilon(1e-12));
  CHECK(grid.volume_in_grid() + grid.volume_outside() == doctest::Approx(sampled).epsilon(1e-12));
  CHECK(grid.volume_outside() > 0.0);  // the patch started and ended off the section
  // a run entirely inside the grid loses nothing
  WearGrid inner(spec);
  double inside = 0.0;
  for (int k = 0; k < 200; ++k) inside += inner.deposit(f, 0.05 + k * step, 0.0, step, V, law);
  CHECK(inner.volume_outside() == doctest::Approx(0.0).scale(inside));
  CHECK(inner.volume_in_grid() == doctest::Approx(inside).epsilon(1e-12));
}

TEST_CASE("wear grid: steady uniform patch wears depth d' x 2a under its full passage") {
  const double a = 6e-3, b = 5e-3, w = 2e6;
  auto f = uniform_patch(a, b, w);
  WearGrid grid({0.0, 0.2, 5e-4, -0.01, 0.01, 1e-3});
  const WearLawParameters law;
  const double step = 2.5e-4;
  for (int k = 0; k * step <= 0.2; ++k) grid.deposit(f, k * step, 0.0, step, 80.0, law);
  const double expected = depth_per_distance(law, {w, 1e9, 3e8, 80.0}) * 2.0 * a;
  const auto& d = grid.depth();
  const std::size_t ns = grid.spec().ns();
  for (std::size_t i = 100; i < 300; i += 37) {  // interior of the section, centre of the band
    CHECK(d[i * ns + 10] == doctest::Approx(expected).epsilon(1e-9));
    CHECK(d[i * ns + 0] == 0.0);  // outside the patch width (|s| > b)
  }
}

TEST_CASE("wear grid: the contact filter comes out of the deposit (uniform weighting: sin(ka)/(ka))") {
  // A wear rate modulated in time as 1 + eps sin(k V t) over a uniform patch of length 2a: a
  // material point integrates it over its transit, so the depth varies as eps sinc(k a) sin(k X).
  const double a = 6e-3, b = 5e-3, w0 = 2e6, eps = 0.2;
  const WearLawParameters law;
  for (double lambda : {0.010, 0.012, 0.020, 0.050, 0.200}) {
    const double k = 2.0 * std::numbers::pi / lambda, step = 2.5e-4;
    WearGrid grid({0.0, 1.0, 2.5e-4, -0.01, 0.01, 1e-3});
    for (int n = 0; n * step <= 1.0 + 2 * a; ++n) {
      const double X = n * step - a;
      auto f = uniform_patch(a, b, w0 * (1.0 + eps * std::sin(k * X)));
      grid.deposit(f, X, 0.0, step, 80.0, law);
    }
    // amplitude of the sin(kX) component of the depth over whole wavelengths in the interior
    const std::size_t ns = grid.spec().ns();
    double s_sum = 0.0, c_sum = 0.0, mean = 0.0;
    const std::size_t i0 = 200, cells = std::size_t(std::lround(std::floor(0.7 / lambda) * lambda / 2.5e-4));
    for (std::size_t i = i0; i < i0 + cells; ++i) {
      const double X = grid.spec().x_centre(i), d = grid.depth()[i * ns + 10];
      s_sum += d * std::sin(k * X);
      c_sum += d * std::cos(k * X);
      mean += d;
    }
    mean /= double(cells);
    const double amplitude = 2.0 * std::hypot(s_sum, c_sum) / double(cells);
    const double transfer = amplitude / (eps * mean);
    // The discrete deposit is the midpoint rule of the transit integral over 20 cells of 0.6 mm:
    // its error relative to the unfiltered amplitude is ≈ (k Δx_cell)²/24 ≤ 0.006 at λ = 10 mm;
    // the 0.25 mm grid cells average the depth by sinc(k·0.125 mm) > 0.999. Hence 0.01 absolute.
    const double ka = k * a, expected = std::abs(std::sin(ka) / ka);
    INFO("lambda = " << lambda << " m, transfer " << transfer << ", sinc " << expected);
    CHECK(std::abs(transfer - expected) < 0.01);
  }
}

TEST_CASE("roughness update: mean removed per column, adaptive scale, weighted contact line") {
  RoughnessMap r;
  r.nx = 4, r.ns = 2, r.dx = 1e-3, r.ds = 1e-3;
  r.height.assign(8, 1e-6);
  r.lateral_weight.assign(2, 0.0);
  // contact line before any wear: uniform lateral average
  CHECK(contact_line_roughness(r)[0] == doctest::Approx(1e-6));
  const std::vector<double> wear = {1e-9, 0.0, 3e-9, 0.0, 1e-9, 0.0, 3e-9, 0.0};  // only column 0 wears
  const auto u = apply_generation_wear(r, wear, true, 1e-7);
  CHECK(u.scale == doctest::Approx(1e-7 / 1e-9));  // max |fluctuation| = 1e-9 about the mean 2e-9
  CHECK(u.max_change == doctest::Approx(1e-7));
  CHECK(u.mean_worn_depth == doctest::Approx(100.0 * 2e-9));  // all volume in column 0
  CHECK(r.height[0] == doctest::Approx(1e-6 + 1e-7));  // less wear than average → higher
  CHECK(r.height[2] == doctest::Approx(1e-6 - 1e-7));
  CHECK(r.height[1] == doctest::Approx(1e-6));
  CHECK(r.lateral_weight[1] == 0.0);
  const auto line = contact_line_roughness(r);  // weighted to column 0 only
  CHECK(line[0] == doctest::Approx(1e-6 + 1e-7));
  CHECK_THROWS(apply_generation_wear(r, std::vector<double>(8, 0.0), true, 1e-7));
  const auto fixed = apply_generation_wear(r, wear, false, 0.0);
  CHECK(fixed.scale == 1.0);
}

}  // namespace test_wear_grid
