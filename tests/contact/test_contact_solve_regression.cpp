// Regression of the contact solve (table lookup, EKP, FASTSIM, Hertz + FASTSIM) against the
// results of the code before the issue #18 session-6 rewrite (commit 9a825c7), stored in
// tests/data/contact_solve_regression.txt: S1002 / UIC60 1:40 (the Manchester benchmark
// profiles), both wheels, several wheelset shifts (tread to flange root), loads and creepages.
//
// The rewrite evaluates the same expressions in a different order (fewer logarithms per cell
// edge, one clearing pass, checks without branches), so the results differ by round-off only.
// Bound: each exact rectangle integral of 1/r is now a sum of 3 logarithmic terms per edge
// instead of 4, each with a relative rounding error of a few u = 2^-53 ≈ 1.1e-16; the
// difference of the edge terms cancels at most by |G(X)| / |I| ≲ 50 next to the singular cell,
// so each cell term moves by ≲ 50 · 10 u ≈ 6e-14 of itself; the normal displacement, the
// force and the pressure scale are sums of positive terms and keep that relative size. FASTSIM
// marches the same operations on pressures that moved by that much; its forces are Lipschitz
// in the pressure bound with constant ≤ μ (scaled traction), so they move by ≲ 1e-13 μN.
// Tolerance 1e-11 relative to N (and μN): 100× the bound (headroom for the sums over 380 cells).
// A cell whose trial traction lies within round-off of μp may switch between slip and adhesion:
// the traction is continuous there, so the forces are unaffected, and the slip count and the
// adhesion fraction may move by one cell.
//
// Regenerate (only on purpose, from the code the data should describe):
//   WTSIM_WRITE_CONTACT_REGRESSION=tests/data/contact_solve_regression.txt build/tests/wtsim_tests -tc="Contact solve regression: write*" --no-skip
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "model/contact/contact_geometry_table.hpp"
#include "model/contact/contact_reference.hpp"
#include "model/contact/contact_solver.hpp"
#include "model/contact/hertz.hpp"
#include "model/geometry/s1002_wheel.hpp"
#include "model/geometry/uic60_rail.hpp"

namespace test_contact_solve_regression {  // file scope of its own: test files share unity batches

using namespace wtsim;
using contact::WheelSide;

namespace {
constexpr double E = 2.1e11, nu = 0.28, mu = 0.3;
const std::string kDataFile = std::string(WTSIM_SOURCE_DIR) + "/tests/data/contact_solve_regression.txt";

const contact::ContactGeometryTable& table() {
  static const contact::ContactGeometryTable t = [] {
    contact::ContactTableOptions o;
    o.dy_min = -8e-3;
    o.dy_max = 8e-3;
    o.dy_step = 0.5e-3;
    return contact::ContactGeometryTable(geometry::make_s1002_profile(), geometry::make_uic60_head_profile(), {}, o);
  }();
  return t;
}

struct Case {
  int normal;  // 0 = EKP, 1 = Hertz
  int side;
  double shift;  // m
  double load;   // N (EKP: the approach is stored; Hertz: from the load)
  int creep;     // index into kCreepages
  int flex;      // FlexibilityModel
};
const contact::Creepages kCreepages[] = {{1e-4, 2e-4, 0.05}, {3e-3, -2e-3, 0.8}, {-8e-3, 6e-3, -1.5}};

std::vector<Case> cases() {
  std::vector<Case> out;
  for (int side = 0; side < 2; ++side)
    for (double shift : {-6.1e-3, -3e-3, 0.0, 1.7e-3, 4.2e-3, 4.9e-3, 6.6e-3})
      for (double load : {20e3, 78e3, 140e3})
        for (int creep = 0; creep < 3; ++creep) {
          out.push_back({0, side, shift, load, creep, 0});
          if (creep == 1) out.push_back({0, side, shift, load, creep, 1});
          if (load == 78e3) out.push_back({1, side, shift, load, creep, 0});
        }
  return out;
}

// What is compared: the normal solution and the tangential one, as field-wide sums.
struct Result {
  double approach = 0, normal_force = 0, area = 0, patches = 0, max_pressure = 0, sum_p = 0, sum_px = 0, sum_ps = 0;
  double fx = 0, fy = 0, mz = 0, work = 0, wear = 0, sum_t2 = 0, slips = 0, adhesion = 0;
  static constexpr int count = 16;
  double* data() { return &approach; }
};

Result summarise(const contact::ContactPatchField& f) {
  Result r;
  r.approach = f.approach;
  r.normal_force = f.normal_force;
  r.area = f.area;
  r.patches = f.n_patches;
  const int nc = f.cells_per_strip();
  for (int c = 0; c < f.n_cells(); ++c) {
    const double dA = f.cell_dx[c] * f.strip_width[c / nc];
    r.sum_p += f.pressure[c] * dA;
    r.sum_px += f.pressure[c] * f.cell_x[c] * dA;
    r.sum_ps += f.pressure[c] * f.cell_s[c] * dA;
    r.sum_t2 += (f.traction_x[c] * f.traction_x[c] + f.traction_y[c] * f.traction_y[c]) * dA;
    r.slips += f.slip[c];
  }
  for (int p = 0; p < f.n_patches; ++p) {
    r.max_pressure = std::max(r.max_pressure, f.patches[p].max_pressure);
    r.adhesion += f.patches[p].adhesion_fraction;
  }
  r.fx = f.fx;
  r.fy = f.fy;
  r.mz = f.mz;
  r.work = f.frictional_work;
  r.wear = f.wear_number;
  return r;
}

contact::ContactSolverSettings solver_settings(int flex) {
  contact::ContactSolverSettings s;
  s.youngs_modulus = E;
  s.poisson_ratio = nu;
  s.flexibility = static_cast<contact::FlexibilityModel>(flex);
  return s;
}

// One case at approach δ (EKP; δ < 0: find it from the load first) or from the load (Hertz).
Result solve(const Case& c, double approach) {
  const auto& t = table();
  auto ws = t.make_workspace();
  contact::ContactSample sample;
  const auto side = static_cast<WheelSide>(c.side);
  t.lookup(side, c.shift, ws, sample);
  contact::WheelRailContactSolver solver(solver_settings(c.flex));
  const auto& cr = kCreepages[c.creep];
  if (c.normal == 1) {
    const contact::HertzContact hz(0.5 * sample.longitudinal_curvature, 0.5 * sample.gap.transverse_curvature, E, nu);
    return summarise(solver.evaluate_hertz(hz.from_load(c.load), side, cr, mu));
  }
  if (approach < 0)
    return summarise(solver.evaluate_ekp_for_load(sample.gap, c.load, 0.0, side, cr, mu));
  solver.solve_normal_ekp(sample.gap, approach, 0.0, side);
  return summarise(solver.solve_tangential(cr, mu, 0.0));
}
}  // namespace

TEST_CASE("Contact solve regression: write the reference data" * doctest::skip()) {
  const char* path = std::getenv("WTSIM_WRITE_CONTACT_REGRESSION");
  REQUIRE_MESSAGE(path != nullptr, "set WTSIM_WRITE_CONTACT_REGRESSION to the output file");
  std::ofstream out(path);
  out << "# normal side shift load creep flex | approach N area patches p_max sum_p sum_px sum_ps fx fy mz work wear "
         "sum_t2 slips adhesion\n";
  char buf[64];
  for (const auto& c : cases()) {
    Result r = solve(c, -1.0);
    out << c.normal << ' ' << c.side << ' ' << c.shift << ' ' << c.load << ' ' << c.creep << ' ' << c.flex << " |";
    for (int i = 0; i < Result::count; ++i) {
      std::snprintf(buf, sizeof buf, " %.17g", r.data()[i]);
      out << buf;
    }
    out << '\n';
  }
}

TEST_CASE("Contact solve regression: S1002 / UIC60 lookups, EKP, FASTSIM and Hertz agree with the stored results to round-off") {
  std::ifstream in(kDataFile);
  REQUIRE_MESSAGE(in.good(), "missing " << kDataFile);
  const auto all = cases();
  std::string line;
  std::getline(in, line);  // header
  std::size_t n = 0;
  double worst = 0.0;
  int two_patch = 0;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    Case c{};
    std::string bar;
    ls >> c.normal >> c.side >> c.shift >> c.load >> c.creep >> c.flex >> bar;
    Result ref;
    for (int i = 0; i < Result::count; ++i) ls >> ref.data()[i];
    REQUIRE(n < all.size());
    REQUIRE(c.normal == all[n].normal);  // the stored cases are cases() in order
    CAPTURE(line);
    const Result r = solve(c, c.normal == 0 ? ref.approach : -1.0);
    const double N = ref.normal_force, muN = mu * N;
    REQUIRE(N > 0.0);
    CHECK(r.patches == ref.patches);
    two_patch += ref.patches > 1;
    auto rel = [&](double a, double b, double scale) {
      const double e = std::abs(a - b) / scale;
      worst = std::max(worst, e);
      return e;
    };
    constexpr double tol = 1e-11;
    CHECK(rel(r.normal_force, ref.normal_force, N) < tol);
    CHECK(rel(r.area, ref.area, ref.area) < tol);
    CHECK(rel(r.max_pressure, ref.max_pressure, ref.max_pressure) < tol);
    CHECK(rel(r.sum_p, ref.sum_p, N) < tol);
    const double extent = std::sqrt(ref.area);  // m: moments relative to N × patch size
    CHECK(rel(r.sum_px, ref.sum_px, N * extent) < tol);
    CHECK(rel(r.sum_ps, ref.sum_ps, N * extent) < tol);
    CHECK(rel(r.fx, ref.fx, muN) < tol);
    CHECK(rel(r.fy, ref.fy, muN) < tol);
    CHECK(rel(r.mz, ref.mz, muN * extent) < tol);
    CHECK(rel(r.wear, ref.wear, muN * 1e-2) < tol);
    CHECK(rel(r.work, ref.work, muN * 1e-2) < tol);
    CHECK(rel(r.sum_t2, ref.sum_t2, muN * muN / ref.area) < tol);
    CHECK(std::abs(r.slips - ref.slips) <= 1.0);
    const double one_cell = 1.0 / (solver_settings(0).strips * solver_settings(0).cells_per_strip);
    CHECK(std::abs(r.adhesion - ref.adhesion) <= 4.0 * one_cell * ref.patches);
    ++n;
  }
  CHECK(n == all.size());
  CHECK(two_patch > 0);  // the flange-root shifts exercise the two-patch path
  MESSAGE("largest relative difference " << worst << " over " << n << " cases (" << two_patch << " with two patches)");
}

}  // namespace test_contact_solve_regression

namespace test_contact_solve_regression {

TEST_CASE("Contact table lookup without the surface slope: the same gap, the slope left empty, the point reference") {
  const auto& t = table();
  auto with = t.make_workspace(), without = t.make_workspace(false);
  contact::ContactSample a, b;
  for (double dy : {-5.3e-3, 0.0, 2.05e-3, 4.9e-3}) {
    CAPTURE(dy);
    t.lookup(WheelSide::left, dy, with, a);
    t.lookup(WheelSide::left, dy, without, b);
    CHECK(a.gap.surface_slope.size() == a.gap.s.size());
    CHECK(b.gap.surface_slope.empty());
    for (std::size_t j = 0; j < a.gap.s.size(); ++j) {  // bitwise: the same row combination
      CHECK(a.gap.separation[j] == b.gap.separation[j]);
      CHECK(a.gap.longitudinal_curvature[j] == b.gap.longitudinal_curvature[j]);
    }
    contact::ContactPatchField field(4, 19, 20);
    const contact::EkpNormalSolver ekp({E, nu, 0.5});
    ekp.solve_for_load(b.gap, 78e3, 0.0, WheelSide::left, field);
    const auto ref = contact::contact_reference(contact::ContactReference::patch, b.gap, field);
    CHECK(ref.s == 0.0);  // no slope: the point reference (contact_reference.hpp)
    CHECK(ref.contact_angle == b.gap.contact_angle);
  }
}

}  // namespace test_contact_solve_regression
