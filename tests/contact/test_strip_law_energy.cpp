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
  const contact::StripLawEnergyField f(t, side, 1e12, 0.5);
  const double d = 5e-5;
  int checked = 0;
  // mid-row, at a row, near the ends of a piece, and in both halves of flagged jump intervals
  std::vector<double> points{-1.03e-3, -0.5e-3, 0.0, 0.037e-3, 1.2501e-3, 3.33e-3};
  const auto& c = t.side(side);
  for (std::size_t i = 1; i < t.rows(); ++i)
    if (c.contact_jump[i] && std::abs(t.dy()[i]) < 8e-3)
      points.push_back(t.dy()[i - 1] + 0.2 * 1e-4), points.push_back(t.dy()[i - 1] + 0.8 * 1e-4);
  for (double y : points) {
    const double hd = 1e-9, hy = 1e-9;
    const auto v = f.evaluate(d, y);
    const double dU_dd = (f.evaluate(d + hd, y).energy - f.evaluate(d - hd, y).energy) / (2 * hd);
    const double dU_dy = (f.evaluate(d, y + hy).energy - f.evaluate(d, y - hy).energy) / (2 * hy);
    INFO("dy = " << y * 1e3 << " mm: N " << v.normal_force << " vs " << dU_dd << ", dU/dy " << v.lateral_slope << " vs "
                 << dU_dy);
    // central differences: truncation ~h² U''' ≪ 1e-6 relative; round-off ~1e-16 U/h ≈ 1e-8 relative
    CHECK(dU_dd == doctest::Approx(v.normal_force).epsilon(1e-6));
    CHECK(std::abs(dU_dy - v.lateral_slope) < 1e-6 * v.normal_force);
    ++checked;
  }
  CHECK(checked >= 8);
}

TEST_CASE("strip-law energy field: at a row the lateral force is the pressure-weighted slope of the patch") {
  // N n(γ) − ∂U/∂Δy e_Y over N n_z must equal tan(γ + θ̄) to first order in θ̄ (θ̄ the
  // strip-load-weighted interface slope, as contact_reference's patch angle), for the strip law's
  // own strip loads: compare with EKP's patch angle on the same gap, which differs only by the
  // strip shape (constant vs √κ pressure scale): within 3 % of the angle offset.
  const auto& t = table();
  const auto side = contact::WheelSide::right;
  const contact::StripLawEnergyField f(t, side, 1e12, 0.5);
  auto ws = t.make_workspace();
  contact::ContactSample sample;
  contact::EkpNormalSolver ekp({2.1e11, 0.28, 0.5});
  contact::ContactPatchField field(4, 19, 20);
  const double sigma = contact::lateral_sign(side);
  for (double y : {-1e-3, 0.0, 1e-3}) {
    t.lookup(side, y, ws, sample);  // y on a row
    const double d = 5e-5;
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

}  // namespace test_strip_law_energy
