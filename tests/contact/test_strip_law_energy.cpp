// Strip-law normal-contact energy (model/contact/strip_law_energy.hpp, issue #15): its normal
// force and lateral slope are the derivatives of its energy (a potential, so a coupling built on
// it conserves energy), on a paraboloid it is Hertzian in shape and exponent, and its static
// lateral resultant is the pressure-weighted slope of the patch.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "model/contact/contact_geometry_table.hpp"
#include "model/contact/contact_reference.hpp"
#include "model/contact/ekp.hpp"
#include "model/contact/strip_law_energy.hpp"
#include "model/geometry/s1002_wheel.hpp"
#include "model/geometry/uic60_rail.hpp"

namespace test_strip_law_energy {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {

const contact::ContactGeometryTable& table() {
  static const geometry::ProfileCurve wheel = geometry::make_s1002_profile();
  static const geometry::ProfileCurve rail = geometry::make_uic60_head_profile();
  static const contact::ContactGeometryTable t(wheel, rail, geometry::WheelRailSetup{});
  return t;
}

}  // namespace

TEST_CASE("strip-law energy: N = dU/dδ exactly, and N ∝ δ^{3/2} on a paraboloid") {
  // paraboloid gap: separation B s², κx = 2A
  const double A = 2.0, B = 4.0;
  std::vector<double> s, sep, kx;
  for (int j = -200; j <= 200; ++j) s.push_back(j * 0.05e-3), sep.push_back(B * s.back() * s.back()), kx.push_back(2 * A);
  contact::ContactGapView gap;
  gap.s = s, gap.separation = sep, gap.longitudinal_curvature = kx;
  const double k = 1e12, eps = 0.5;
  for (double d : {2e-5, 5e-5, 1e-4}) {
    const double h = 1e-4 * d;
    const auto p = contact::strip_law_energy(gap, d + h, k, eps), m = contact::strip_law_energy(gap, d - h, k, eps);
    const auto c = contact::strip_law_energy(gap, d, k, eps);
    // central difference of a C¹ piecewise quadratic in δ: O(h²) plus the kinks where grid points enter
    CHECK((p.energy - m.energy) / (2 * h) == doctest::Approx(c.normal_force).epsilon(1e-6));
    // closed form of the continuous law: N = (2π/3) k (εδ)^{3/2} / sqrt(AB) (trapezoid on 0.05 mm: <1e-3)
    CHECK(c.normal_force == doctest::Approx(2 * M_PI / 3 * k * std::pow(eps * d, 1.5) / std::sqrt(A * B)).epsilon(2e-3));
  }
}

TEST_CASE("strip-law energy field: N and the lateral slope are the gradient of U in (δ, Δy), across rows and jumps") {
  const auto& t = table();
  const auto side = contact::WheelSide::right;
  const contact::StripLawEnergyField f(t, side, 1e12, 0.5, 60e3);
  int checked = 0;
  // mid-row, at a row, near the ends of a piece, and in both halves of flagged jump intervals
  std::vector<double> points{-1.03e-3, -0.5e-3, 0.0, 0.037e-3, 1.2501e-3, 3.33e-3, 5.04e-3};
  const auto& c = t.side(side);
  for (std::size_t i = 1; i < t.rows(); ++i)
    if (c.contact_jump[i] && std::abs(t.dy()[i]) < 8e-3)
      points.push_back(t.dy()[i - 1] + 0.2 * 1e-4), points.push_back(t.dy()[i - 1] + 0.8 * 1e-4);
  // at 10, 60 and 150 kN (between the ln δ nodes), and below and above the ln δ grid
  for (double d : {f.approach_for_load(10e3, 0.0), f.approach_for_load(60e3, 0.0), f.approach_for_load(150e3, 0.0),
                   1e-8, 3e-3}) {
    for (double y : points) {
      const double hd = 1e-5 * d, hy = 1e-9;
      const auto v = f.evaluate(d, y);
      const double dU_dd = (f.evaluate(d + hd, y).energy - f.evaluate(d - hd, y).energy) / (2 * hd);
      const double dU_dy = (f.evaluate(d, y + hy).energy - f.evaluate(d, y - hy).energy) / (2 * hy);
      INFO("δ = " << d << " m, dy = " << y * 1e3 << " mm: N " << v.normal_force << " vs " << dU_dd << ", dU/dy "
                  << v.lateral_slope << " vs " << dU_dy);
      // central differences of a C² function: truncation ~(h/δ)² ≈ 1e-10 relative; round-off
      // ~1e-16 U/h ≤ 1e-8 relative
      CHECK(dU_dd == doctest::Approx(v.normal_force).epsilon(1e-6));
      CHECK(std::abs(dU_dy - v.lateral_slope) < 1e-6 * v.normal_force);
      ++checked;
    }
  }
  CHECK(checked >= 40);
}

// The defect of the single-load calibration (issue #15): off that load U stepped by ≈ 15 % at the
// contact jumps (Δy ≈ ±0.25 mm). U must be continuous in Δy at every load: over a scan with step
// dy, |ΔU| may not exceed what its own slope allows, max|∂U/∂Δy| dy, and across each flagged
// jump's midpoint (where the nearer row changes) the two sides agree to round-off.
TEST_CASE("strip-law energy field: U has no step in Δy at 30, 60 and 90 kN") {
  const auto& t = table();
  const double dy = 2e-7;  // m, 500 samples a row
  for (const auto side : {contact::WheelSide::left, contact::WheelSide::right}) {
    const contact::StripLawEnergyField f(t, side, 1e12, 0.5, 60e3);
    const auto& c = t.side(side);
    for (double load : {30e3, 60e3, 90e3}) {
      const double d = f.approach_for_load(load, 0.0);
      double worst = 0.0, where = 0.0;
      auto prev = f.evaluate(d, -8e-3);
      for (double y = -8e-3 + dy; y <= 8e-3; y += dy) {
        const auto v = f.evaluate(d, y);
        const double allowed = std::max(std::abs(prev.lateral_slope), std::abs(v.lateral_slope)) * dy;
        const double r = std::abs(v.energy - prev.energy) / (allowed + 1e-12 * v.energy);
        if (r > worst) worst = r, where = y;
        prev = v;
      }
      MESSAGE("side " << int(side) << ", " << load / 1e3 << " kN: largest |ΔU| / (max|∂U/∂Δy| dy) " << worst
                      << " at " << where * 1e3 << " mm");
      // smooth U: ≤ 1 (mean-value theorem, up to the slope's change over dy, which the max of the
      // two end slopes covers unless the slope peaks inside the step: allow 1.5); a step of 1e-4 U
      // would give ≈ 1e-4 U / (D dy) ≈ 100
      CHECK(worst < 1.5);
      int jumps = 0;
      for (std::size_t i = 1; i < t.rows(); ++i) {
        if (!c.contact_jump[i] || std::abs(t.dy()[i]) > 8e-3) continue;
        const double mid = 0.5 * (t.dy()[i - 1] + t.dy()[i]);
        const auto a = f.evaluate(d, mid - 1e-12), b = f.evaluate(d, mid + 1e-12);
        INFO("jump at " << mid * 1e3 << " mm: U " << a.energy << " / " << b.energy);
        // what the slopes allow over the 2e-12 m between the two points, plus round-off
        const double allowed = (std::abs(a.lateral_slope) + std::abs(b.lateral_slope)) * 2e-12 + 1e-13 * a.energy;
        CHECK(std::abs(a.energy - b.energy) < allowed);
        ++jumps;
      }
      CHECK(jumps >= 1);
    }
  }
}

// The calibration follows the load: at a row, the field's lateral derivative per unit normal
// force equals the row's own pressure-weighted slope per unit strip load, D_i/N_i, at every load
// the model sees (not only at the calibration load).
TEST_CASE("strip-law energy field: lateral slope / N is the row's D_i / N_i from 10 to 150 kN") {
  const auto& t = table();
  for (const auto side : {contact::WheelSide::left, contact::WheelSide::right}) {
    const contact::StripLawEnergyField f(t, side, 1e12, 0.5, 60e3);
    double worst = 0.0, at_load = 0.0, at_y = 0.0;
    for (double load : {10e3, 30e3, 60e3, 90e3, 150e3}) {
      for (std::size_t i = 0; i < t.rows(); ++i) {
        const double y = t.dy()[i];
        if (std::abs(y) > 6e-3) continue;
        const double d = f.approach_for_load(load, y);
        const auto v = f.evaluate(d, y);
        const auto r = f.row(i, d);
        // in units of the slope of a 1 mrad offset of the resultant (N · 1e-3)
        const double e = std::abs(v.lateral_slope / v.normal_force - r.lateral_slope / r.normal_force) / 1e-3;
        if (e > worst) worst = e, at_load = load, at_y = y;
      }
    }
    MESSAGE("side " << int(side) << ": largest |∂U/∂Δy / N − D_i/N_i| " << worst << " mrad at " << at_load / 1e3
                    << " kN, dy " << at_y * 1e3 << " mm");
    // the ratio is exact at the rows' ln δ nodes; between them the cubic interpolation in ln δ
    // (measured ≤ 0.16 mrad): bound 0.5 mrad, 5 % of the ≈ 10 mrad by which the patch resultant
    // leans off the geometric normal at Δy = 0 (docs/verification.md), the static check's target
    CHECK(worst < 0.5);
  }
}

TEST_CASE("strip-law energy field: at a row the lateral force is the pressure-weighted slope of the patch") {
  // N n(γ) − ∂U/∂Δy e_Y over N n_z must equal tan(γ + θ̄) to first order in θ̄ (θ̄ the
  // strip-load-weighted interface slope, as contact_reference's patch angle), for the strip law's
  // own strip loads: compare with EKP's patch angle on the same gap, which differs only by the
  // strip shape (constant vs √κ pressure scale): within 3 % of the angle offset. The field's
  // ∂U/∂Δy / N is the row's D_i/N_i at every load (test above); this compares that strip shape
  // with EKP's at the same approach.
  const auto& t = table();
  const auto side = contact::WheelSide::right;
  const double load = 60e3;
  const contact::StripLawEnergyField f(t, side, 1e12, 0.5, load);
  auto ws = t.make_workspace();
  contact::ContactSample sample;
  contact::EkpNormalSolver ekp({2.1e11, 0.28, 0.5});
  contact::ContactPatchField field(4, 19, 20);
  const double sigma = contact::lateral_sign(side);
  for (double y : {-1e-3, 0.0, 1e-3}) {
    t.lookup(side, y, ws, sample);  // y on a row
    const double d = f.approach_for_load(load, y);
    const auto v = f.evaluate(d, y);
    const double g = sample.gap.contact_angle;
    const double fy = -sigma * v.normal_force * std::sin(g) - v.lateral_slope, fz = v.normal_force * std::cos(g);
    ekp.solve(sample.gap, d, 0.0, side, field);
    const auto ref = contact::contact_reference(contact::ContactReference::patch, sample.gap, field);
    const double offset_strip = std::atan(-sigma * fy / fz) - g, offset_ekp = ref.contact_angle - g;
    INFO("dy = " << y * 1e3 << " mm: angle offset strip law " << offset_strip << ", EKP patch " << offset_ekp);
    CHECK(std::abs(offset_strip - offset_ekp) < 0.03 * std::abs(offset_ekp) + 1e-4);
  }
}

// The row ripple that made the starts cycle (issue #15): with one bed constant the rows' energies
// changed with Δy at ≈ 1/ε = 2× their pressure-weighted slopes D, so Hermite pieces with D as
// slopes swung from D at the rows to ≈ 2.5 D̄ between them (at 60 kN: −640 N at the rows, −1640 N
// mid-row, a washboard with the 0.1 mm row period). The field's Φ is smooth data interpolated by
// C¹ cubics, so what is left between rows at any load is the interpolation error,
// O(h² ∂³U/∂Δy³): measured at most 0.15 % of N at 30 / 60 / 90 kN over |Δy| ≤ 2 mm (the
// single-load calibration before: 0.4 / 1.5 / 1.9 %); bound 3 % of N, as before.
TEST_CASE("strip-law energy field: no lateral ripple between table rows at the calibration load and near it") {
  const auto& t = table();
  const double load = 60e3;
  for (const auto side : {contact::WheelSide::left, contact::WheelSide::right}) {
    const contact::StripLawEnergyField f(t, side, 1e12, 0.5, load);
    const auto& c = t.side(side);
    const double h = t.options().dy_step;
    double worst[3] = {0.0, 0.0, 0.0}, where[3] = {0.0, 0.0, 0.0};
    for (std::size_t i = 0; i + 1 < t.rows(); ++i) {
      const double y0 = t.dy()[i];
      if (std::abs(y0) > 2e-3 || c.contact_jump[i + 1]) continue;  // tread contact, no jump in the interval
      int l = 0;
      for (double q : {0.5, 1.0, 1.5}) {
        const double d = f.approach_for_load(q * load, y0);
        const double a = f.evaluate(d, y0).lateral_slope, b = f.evaluate(d, y0 + h).lateral_slope;
        const double mid = f.evaluate(d, y0 + 0.5 * h).lateral_slope;
        const double r = std::abs(mid - 0.5 * (a + b)) / (q * load);
        if (r > worst[l]) worst[l] = r, where[l] = y0;
        ++l;
      }
    }
    MESSAGE("side " << int(side) << ": largest |mid-row slope - mean of the rows'| / N at 30 / 60 / 90 kN: "
                    << worst[0] << " / " << worst[1] << " / " << worst[2] << " at dy " << where[0] * 1e3 << " / "
                    << where[1] * 1e3 << " / " << where[2] * 1e3 << " mm");
    for (double w : worst) CHECK(w < 0.03);
  }
}
}  // namespace test_strip_law_energy
