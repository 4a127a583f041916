#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "io/profile_file.hpp"
#include "model/contact/contact_geometry_conicity.hpp"
#include "model/contact/contact_geometry_table.hpp"
#include "model/geometry/s1002_wheel.hpp"
#include "model/geometry/uic60_rail.hpp"

namespace test_contact_table {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;
using contact::ContactGeometryTable;
using contact::WheelSide;

namespace {

/// S1002 on UIC60 1:40, gauge 1435 mm, back-to-back 1360 mm, r0 = 0.46 m (paper §2.3).
const ContactGeometryTable& s1002_table() {
  static const geometry::ProfileCurve wheel = geometry::make_s1002_profile();
  static const geometry::ProfileCurve rail = geometry::make_uic60_head_profile();
  static const ContactGeometryTable table(wheel, rail, geometry::WheelRailSetup{});
  return table;
}

geometry::ProfileCurve cylinder_wheel() {
  std::vector<double> y, z;
  for (int i = -60; i <= 60; ++i) {
    y.push_back(i * 1e-3);
    z.push_back(0.0);
  }
  return geometry::ProfileCurve(y, z);
}

geometry::ProfileCurve circle_rail(double radius) {
  std::vector<double> y, z;
  for (int i = -2000; i <= 2000; ++i) {
    y.push_back(i * 0.02e-3);
    z.push_back(radius - std::sqrt(radius * radius - y.back() * y.back()));
  }
  return geometry::ProfileCurve(y, z);
}

}  // namespace

TEST_CASE("Contact table: left/right symmetry for mirrored shifts") {
  const ContactGeometryTable& t = s1002_table();
  const auto& L = t.side(WheelSide::left);
  const auto& R = t.side(WheelSide::right);
  const std::size_t n = t.rows(), ns = t.s_grid().size();
  // The model is mirror-symmetric and both sides use the same sample grids in their local
  // coordinates, so mirrored rows must agree to round-off and the solver tolerances (1e-13 m):
  // 1e-9 m / 1e-9 rad leaves ample margin while catching any sign or side error.
  double dmax = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = n - 1 - i;
    REQUIRE(t.dy()[i] == doctest::Approx(-t.dy()[k]).epsilon(0).scale(1).epsilon(1e-15));
    CHECK(t.roll()[i] == doctest::Approx(-t.roll()[k]).epsilon(0).scale(1).epsilon(1e-9));
    CHECK(t.delta_r()[i] == doctest::Approx(-t.delta_r()[k]).epsilon(0).scale(1).epsilon(1e-9));
    CHECK(L.wheel_y[i] == doctest::Approx(R.wheel_y[k]).epsilon(0).scale(1).epsilon(1e-9));
    CHECK(L.rail_y[i] == doctest::Approx(R.rail_y[k]).epsilon(0).scale(1).epsilon(1e-9));
    CHECK(L.track_y[i] == doctest::Approx(-R.track_y[k]).epsilon(0).scale(1).epsilon(1e-9));
    CHECK(L.contact_angle[i] == doctest::Approx(R.contact_angle[k]).epsilon(0).scale(1).epsilon(1e-9));
    CHECK(L.rolling_radius[i] == doctest::Approx(R.rolling_radius[k]).epsilon(0).scale(1).epsilon(1e-9));
    CHECK(L.transverse_curvature[i] == doctest::Approx(R.transverse_curvature[k]).epsilon(1e-6));
    CHECK(L.has_second[i] == R.has_second[k]);
    CHECK(L.contact_jump[i] == R.contact_jump[std::min(k + 1, n - 1)]);  // a jump between i−1, i ↔ between k, k+1
    for (std::size_t j = 0; j < ns; ++j)
      dmax = std::max(dmax, std::abs(L.separation[i * ns + j] - R.separation[k * ns + j]));
  }
  MESSAGE("max |separation_left(dy) - separation_right(-dy)| = " << dmax << " m");
  CHECK(dmax < 1e-9);
}

TEST_CASE("Contact table: rolling radius at dy = 0") {
  const ContactGeometryTable& t = s1002_table();
  const std::size_t i0 = (t.rows() - 1) / 2;
  REQUIRE(t.dy()[i0] == 0.0);
  const auto& L = t.side(WheelSide::left);
  const double r0 = t.setup().nominal_rolling_radius;
  MESSAGE("dy = 0: wheel contact S = " << L.wheel_y[i0] * 1e3 << " mm, rail y = " << L.rail_y[i0] * 1e3
          << " mm, r - r0 = " << (L.rolling_radius[i0] - r0) * 1e3 << " mm, contact angle = " << L.contact_angle[i0]);
  CHECK(t.delta_r()[i0] == doctest::Approx(0.0).epsilon(0).scale(1).epsilon(1e-12));
  CHECK(t.roll()[i0] == doctest::Approx(0.0).epsilon(0).scale(1).epsilon(1e-12));
  // r = r0 + F(S_c) exactly (independent evaluation of the analytic profile).
  CHECK(L.rolling_radius[i0] - r0 ==
        doctest::Approx(1e-3 * geometry::s1002_height_blended_mm(L.wheel_y[i0] * 1e3)).epsilon(0).scale(1).epsilon(1e-10));
  // Centred, the contact must lie on the tread near the tape circle (|S| < 5 mm); on the 1:30
  // tread (slope 0.034 at S = 0) that bounds |r − r0| by 0.2 mm (nominal design intent r = r0).
  CHECK(std::abs(L.wheel_y[i0]) < 5e-3);
  CHECK(std::abs(L.rolling_radius[i0] - r0) < 0.2e-3);
}

TEST_CASE("Contact table: contact angle equals the local wheel and rail profile slopes") {
  const ContactGeometryTable& t = s1002_table();
  const geometry::ProfileCurve wheel = geometry::make_s1002_profile();
  const geometry::ProfileCurve rail = geometry::make_uic60_head_profile();
  const double cant = t.setup().cant_angle();
  double ew = 0, er = 0;
  for (int w = 0; w < 2; ++w) {
    const auto& c = t.side(static_cast<WheelSide>(w));
    const double sigma = w == 0 ? 1.0 : -1.0;
    for (std::size_t i = 0; i < t.rows(); ++i) {
      // wheel: γ = σφ − atan F'(S_c); rail: γ = cant − atan d'(y_c) (both sides, derivation in docs/geometry.md)
      ew = std::max(ew, std::abs(c.contact_angle[i] - (sigma * t.roll()[i] - std::atan(wheel.slope(c.wheel_y[i])))));
      er = std::max(er, std::abs(c.contact_angle[i] - (cant - std::atan(rail.slope(c.rail_y[i])))));
    }
  }
  MESSAGE("max |contact angle - wheel slope angle| = " << ew << " rad, rail: " << er << " rad");
  // The table takes the angle from the canted rail in the track frame; the common tangent is
  // exact at the refined gap minimum (S to 1e-13 m → slope error ~1e-11); 1e-6 rad allows for
  // the spline of the canted samples.
  CHECK(ew < 1e-6);
  CHECK(er < 1e-6);
}

TEST_CASE("Contact table: gap is zero at the contact point, positive elsewhere, curvature consistent") {
  const ContactGeometryTable& t = s1002_table();
  const auto s = t.s_grid();
  const std::size_t ns = s.size(), j0 = (ns - 1) / 2;
  REQUIRE(s[j0] == 0.0);
  const std::size_t jh = j0 + 5;  // s = 0.5 mm
  const double h = s[jh];
  double worst_rel = 0;
  for (int w = 0; w < 2; ++w) {
    const auto& c = t.side(static_cast<WheelSide>(w));
    for (std::size_t i = 0; i < t.rows(); ++i) {
      const double* sep = c.separation.data() + i * ns;
      CHECK(sep[j0] == 0.0);
      for (std::size_t j = 0; j < ns; ++j) {
        CHECK(sep[j] >= 0.0);
        const bool near_second = c.has_second[i] && std::abs(s[j] - c.second_s[i]) < 1e-3;
        if (j != j0 && std::abs(s[j]) >= 0.1e-3 && !near_second) CHECK(sep[j] > 0.0);
      }
      // Symmetric second difference at ±0.5 mm vs the analytic transverse curvature from the
      // profile curvatures: the cubic term cancels, the quartic term is O(h² κ''/12) relative, so
      // allow 1 % plus 0.1 1/m (linear interpolation of 0.02 mm samples: h_s²κ/8 ≤ 7e-9 m for
      // κ ≤ 130 1/m, divided by h²/2 = 1.25e-7 m² gives 0.05 1/m).
      const double ks_num = (sep[jh] + sep[2 * j0 - jh]) / (h * h);
      const double ks = c.transverse_curvature[i];
      // Skip contacts within 0.7 mm of a curvature discontinuity (profile segment joints), where
      // a ±0.5 mm difference straddles two curvatures; the ±2 mm blends at -26/-35 mm likewise.
      bool joint = std::abs(c.wheel_y[i] + 26e-3) < 2.5e-3 || std::abs(c.wheel_y[i] + 35e-3) < 2.5e-3;
      for (double bw : {32.15796, -38.426669071, -39.764473993, -49.662510381, -62.764705882})
        joint = joint || std::abs(c.wheel_y[i] - bw * 1e-3) < 0.7e-3;
      for (double br : {10.5, 25.988, 36.0})
        joint = joint || std::abs(std::abs(c.rail_y[i]) - br * 1e-3) < 0.7e-3;
      if (!joint) {
        worst_rel = std::max(worst_rel, std::abs(ks_num - ks) / (0.01 * std::abs(ks) + 0.1));
        CHECK(std::abs(ks_num - ks) < 0.01 * std::abs(ks) + 0.1);
      }
      CHECK(c.longitudinal_curvature_s[i * ns + j0] == doctest::Approx(c.longitudinal_curvature[i]));
    }
  }
  MESSAGE("worst transverse-curvature mismatch (fraction of tolerance) = " << worst_rel);
}

TEST_CASE("Contact table: cylindrical wheel on a circular rail head matches the analytic gap") {
  const double R = 0.08, r0 = 0.46;
  const geometry::ProfileCurve wheel = cylinder_wheel();
  const geometry::ProfileCurve rail = circle_rail(R);
  contact::ContactTableOptions o;
  o.dy_min = -5e-3;
  o.dy_max = 5e-3;
  o.dy_step = 0.5e-3;
  for (double incl : {0.0, 1.0 / 40.0}) {
    geometry::WheelRailSetup setup;
    setup.rail_inclination = incl;
    setup.gauge_measuring_depth = 0.005;  // the circle is only 40 mm wide
    const ContactGeometryTable t(wheel, rail, setup, o);
    const auto s = t.s_grid();
    const std::size_t ns = s.size();
    double emax = 0;
    for (int w = 0; w < 2; ++w) {
      const auto& c = t.side(static_cast<WheelSide>(w));
      for (std::size_t i = 0; i < t.rows(); ++i) {
        // The canted circle is still a circle: the flat tread touches its highest point, at
        // y = R sin(cant) toward the field side; contact angle 0; no roll; r = r0.
        CHECK(t.roll()[i] == doctest::Approx(0.0).epsilon(0).scale(1).epsilon(1e-12));
        CHECK(c.rail_y[i] == doctest::Approx(R * std::sin(std::atan(incl))).epsilon(0).scale(1).epsilon(1e-9));
        CHECK(c.contact_angle[i] == doctest::Approx(0.0).epsilon(0).scale(1).epsilon(1e-9));
        CHECK(c.rolling_radius[i] == doctest::Approx(r0).epsilon(1e-12));
        CHECK(c.longitudinal_curvature[i] == doctest::Approx(1.0 / r0).epsilon(1e-12));
        // spline curvature of the sampled circle: relative error ~h²/R² → 1e-6
        CHECK(c.transverse_curvature[i] == doctest::Approx(1.0 / R).epsilon(1e-5));
        CHECK(c.has_second[i] == 0);
        CHECK(c.gap_valid_s_min[i] == doctest::Approx(-o.gap_half_width));
        CHECK(c.gap_valid_s_max[i] == doctest::Approx(o.gap_half_width));
        for (std::size_t j = 0; j < ns; ++j) {
          const double exact = R - std::sqrt(R * R - s[j] * s[j]);
          emax = std::max(emax, std::abs(c.separation[i * ns + j] - exact));
          CHECK(c.longitudinal_curvature_s[i * ns + j] == doctest::Approx(1.0 / r0).epsilon(1e-12));
        }
      }
    }
    CHECK(t.summary().conicity_3mm.value() == doctest::Approx(0.0).epsilon(0).scale(1).epsilon(1e-12));
    MESSAGE("cylinder on circle, inclination " << incl << ": max |separation - analytic| = " << emax << " m");
    // linear interpolation of 0.02 mm samples: h²/(8R) = 6e-10 m
    CHECK(emax < 2e-9);
  }
}

TEST_CASE("Contact table: flange contact, contact jumps and second contacts (S1002/UIC60 1:40)") {
  const ContactGeometryTable& t = s1002_table();
  const auto sum = t.summary();
  REQUIRE(sum.flange_contact_onset_left.has_value());
  REQUIRE(sum.flange_contact_onset_right.has_value());
  MESSAGE("flange contact onset: left " << *sum.flange_contact_onset_left * 1e3 << " mm, right "
          << *sum.flange_contact_onset_right * 1e3 << " mm; jumps " << sum.jumps_left << " / " << sum.jumps_right);
  CHECK(*sum.flange_contact_onset_left == doctest::Approx(-*sum.flange_contact_onset_right).epsilon(1e-12));
  // Nominal flangeway clearance: gauge − back-to-back − 2 × flange thickness (32.5 mm, measured
  // 10 mm above the tape circle) = 1435 − 1360 − 65 = 10 mm, i.e. ±5 mm; the gauge is measured
  // 14 mm below the rail top and the flange root is rounded, so flange contact starts a little
  // later: expect 5–8 mm.
  CHECK(*sum.flange_contact_onset_left > 5e-3);
  CHECK(*sum.flange_contact_onset_left < 8e-3);
  // Maximum contact angle: the 70° flank of S1002 (in the wheelset frame; the track-frame
  // angle adds the roll angle).
  const auto& L = t.side(WheelSide::left);
  double amax = 0;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    CHECK(L.contact_angle[i] - t.roll()[i] < std::atan(2.747477419) + 1e-9);
    amax = std::max(amax, L.contact_angle[i] - t.roll()[i]);
  }
  CHECK(amax > 60.0 * M_PI / 180.0);
  // The switch from tread to flange is a jump of the contact point, flagged in the table.
  int jumps_before_onset = 0;
  for (std::size_t i = 0; i < t.rows(); ++i)
    if (L.contact_jump[i] && t.dy()[i] > 0 && t.dy()[i] <= *sum.flange_contact_onset_left) ++jumps_before_onset;
  CHECK(jumps_before_onset >= 1);
  // Where a second contact is reported, the contact-frame gap (computed from the fine samples
  // in the tangent plane) must show it too: normal separation ≈ vertical gap · cos γ2 / cos(γ2 − γ1)
  // (parallel surfaces near the second point); 5 % + 2 µm for the curvature of both surfaces.
  const auto s = t.s_grid();
  const std::size_t ns = s.size();
  int n2 = 0;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    if (!L.has_second[i]) continue;
    if (std::abs(L.second_s[i]) > 0.9 * 25e-3) continue;
    ++n2;
    const double expect = L.second_gap[i] * std::cos(L.second_contact_angle[i]) / std::cos(L.second_contact_angle[i] - L.contact_angle[i]);
    // local minimum of the separation within ±1 mm of second_s
    double m = 1e9;
    for (std::size_t j = 0; j < ns; ++j)
      if (std::abs(s[j] - L.second_s[i]) <= 1e-3) m = std::min(m, L.separation[i * ns + j]);
    CHECK(m == doctest::Approx(expect).epsilon(0).scale(1).epsilon(0.05 * expect + 2e-6));
    CHECK(L.second_gap[i] < t.options().second_contact_gap);
  }
  MESSAGE(n2 << " left rows with a second contact inside the gap grid");
  CHECK(n2 > 0);
}

TEST_CASE("Contact table: interpolated lookup and out-of-range errors") {
  const ContactGeometryTable& t = s1002_table();
  auto ws = t.make_workspace();
  contact::ContactSample a, b, m;
  const auto& L = t.side(WheelSide::left);
  // pick an interval with no jump in it or next to it (central tangents at both rows)
  std::size_t i = 10;
  while (L.contact_jump[i - 1] || L.contact_jump[i] || L.contact_jump[i + 1] || L.contact_jump[i + 2]) ++i;
  const double dy0 = t.dy()[i], dy1 = t.dy()[i + 1];
  t.lookup(WheelSide::left, 0.5 * (dy0 + dy1), ws, m);
  // cubic Hermite with central-difference tangents: the midpoint is (9 (v0 + v1) − v−1 − v2) / 16
  auto mid = [&](const std::vector<double>& v, std::size_t stride = 1, std::size_t j = 0) {
    return (9.0 * (v[i * stride + j] + v[(i + 1) * stride + j]) - v[(i - 1) * stride + j] - v[(i + 2) * stride + j]) / 16.0;
  };
  CHECK(m.gap.rolling_radius == doctest::Approx(mid(L.rolling_radius)).epsilon(1e-14));
  CHECK(m.gap.contact_angle == doctest::Approx(mid(L.contact_angle)).epsilon(1e-12));
  const std::size_t ns = t.s_grid().size();
  CHECK(m.gap.separation.size() == ns);
  CHECK(m.gap.separation[ns / 2 + 7] == doctest::Approx(mid(L.separation, ns, ns / 2 + 7)));
  CHECK(m.gap.separation[(ns - 1) / 2] == 0.0);
  // C¹: the slope is continuous across row i + 1 and is the derivative of the values
  contact::ContactSample lo, hi, p, q;
  const double eps = 1e-9 * (dy1 - dy0), dyr = dy1;
  t.lookup(WheelSide::left, dyr - eps, ws, lo);
  t.lookup(WheelSide::left, dyr + eps, ws, hi);
  CHECK(lo.slope.transverse_curvature == doctest::Approx(hi.slope.transverse_curvature).epsilon(1e-6));
  CHECK(lo.slope.contact_angle == doctest::Approx(hi.slope.contact_angle).epsilon(1e-6));
  const double h = 1e-3 * (dy1 - dy0), at = dy0 + 0.3 * (dy1 - dy0);
  t.lookup(WheelSide::left, at + h, ws, p);
  const double kp = p.gap.transverse_curvature;
  t.lookup(WheelSide::left, at - h, ws, q);
  t.lookup(WheelSide::left, at, ws, m);
  CHECK(m.slope.transverse_curvature == doctest::Approx((kp - q.gap.transverse_curvature) / (2 * h)).epsilon(1e-6));
  // at a row: exact row values
  t.lookup(WheelSide::right, t.dy()[i], ws, a);
  CHECK(a.gap.rolling_radius == t.side(WheelSide::right).rolling_radius[i]);
  // across a jump: the nearer row, no intermediate contact point
  std::size_t k = 1;
  while (!L.contact_jump[k]) ++k;
  t.lookup(WheelSide::left, t.dy()[k - 1] + 0.3 * (t.dy()[k] - t.dy()[k - 1]), ws, b);
  CHECK(b.rail_y == L.rail_y[k - 1]);
  // out of range
  try {
    t.lookup(WheelSide::left, 12.5e-3, ws, a);
    FAIL("no exception");
  } catch (const contact::OutOfTableRange& e) {
    const std::string msg = e.what();
    INFO(msg);
    CHECK(msg.find("12.5000 mm") != std::string::npos);
    CHECK(msg.find("[-12.0000, 12.0000] mm") != std::string::npos);
    CHECK(e.value == 12.5e-3);
  }
  CHECK_THROWS_AS(t.lookup(WheelSide::left, std::numeric_limits<double>::quiet_NaN(), ws, a), contact::OutOfTableRange);
  contact::ContactLookupWorkspace bad;
  CHECK_THROWS_AS(t.lookup(WheelSide::left, 0.0, bad, a), std::invalid_argument);
}

TEST_CASE("Equivalent conicity: exact for a cone, S1002/UIC60 1:40 in the published range") {
  // Cone: Δr = 2 λ Δy → λe = λ at every amplitude (harmonic linearisation is exact).
  std::vector<double> dy, dr;
  for (int i = -100; i <= 100; ++i) {
    dy.push_back(i * 1e-4);
    dr.push_back(2 * 0.05 * dy.back());
  }
  for (double a : {1e-3, 2e-3, 3e-3, 4e-3}) CHECK(contact::equivalent_conicity(dy, dr, a) == doctest::Approx(0.05).epsilon(1e-9));
  CHECK_THROWS_AS(contact::equivalent_conicity(dy, dr, 11e-3), std::invalid_argument);

  const auto summ = s1002_table().summary();
  REQUIRE(summ.conicity_2mm.has_value());
  REQUIRE(summ.conicity_3mm.has_value());
  REQUIRE(summ.conicity_4mm.has_value());
  struct {
    double conicity_2mm, conicity_3mm, conicity_4mm;
  } sum{*summ.conicity_2mm, *summ.conicity_3mm, *summ.conicity_4mm};
  MESSAGE("S1002/UIC60 1:40, 1435/1360: equivalent conicity 2 mm " << sum.conicity_2mm << ", 3 mm " << sum.conicity_3mm
          << ", 4 mm " << sum.conicity_4mm);
  // Published range for this nominal combination at 3 mm amplitude: ~0.15–0.2 (the range quoted
  // in the project brief, consistent with values usually reported for new S1002 on UIC60 1:40
  // at standard gauge; we could not retrieve a primary table through the search tool). Our
  // value uses harmonic linearisation; EN 15302 / UIC 519 accept several methods.
  CHECK(sum.conicity_3mm > 0.15);
  CHECK(sum.conicity_3mm < 0.20);
  // Two-point-contact behaviour near the centre makes λe fall with amplitude.
  CHECK(sum.conicity_2mm > sum.conicity_3mm);
  CHECK(sum.conicity_3mm > sum.conicity_4mm);
}

TEST_CASE("Contact table: option and setup validation") {
  const geometry::ProfileCurve wheel = cylinder_wheel();
  const geometry::ProfileCurve rail = circle_rail(0.08);
  contact::ContactTableOptions o;
  o.dy_step = 0.07e-3;
  CHECK_THROWS_WITH_AS(o.validate(), doctest::Contains("must be a positive integer"), std::invalid_argument);
  geometry::WheelRailSetup s;
  s.gauge = 2.5;
  CHECK_THROWS_WITH_AS(s.validate(), doctest::Contains("gauge = 2500 mm is outside [600, 1800] mm"), std::invalid_argument);
  s = {};
  s.back_to_back = 1.5;
  CHECK_THROWS_WITH_AS(s.validate(), doctest::Contains("back_to_back = 1500 mm must be smaller than gauge"), std::invalid_argument);
}

TEST_CASE("Contact table from the benchmark profile files agrees with the analytic profiles") {
  // MBench_UIC60_v3.prr is already canted 1:40, so it is used with rail_inclination = 0; its
  // local y runs toward the side the head leans away from (the field side), as our frame needs.
  // Independent input path: file reader + splines through ~0.15–0.4 mm point spacing.
  const auto wf = wtsim::io::read_profile_file("/work/shared/reference/profiles/MBench_S1002_v3.prw");
  const auto rf = wtsim::io::read_profile_file("/work/shared/reference/profiles/MBench_UIC60_v3.prr");
  const geometry::ProfileCurve wheel(wf.y, wf.z), rail(rf.y, rf.z);
  geometry::WheelRailSetup setup;
  setup.rail_inclination = 0.0;
  const ContactGeometryTable tf(wheel, rail, setup);
  const ContactGeometryTable& ta = s1002_table();
  const auto sf = tf.summary(), sa = ta.summary();
  MESSAGE("conicity from files: " << sf.conicity_2mm.value() << " / " << sf.conicity_3mm.value() << " / "
          << sf.conicity_4mm.value() << ", analytic: " << sa.conicity_2mm.value() << " / " << sa.conicity_3mm.value()
          << " / " << sa.conicity_4mm.value());
  // Profiles agree to 1.5e-4 mm, radii away from jumps to ~1 µm (checked below); a jump
  // location shifting by one row (0.1 mm) would change λe(3 mm) by ~0.5 %: that is the bound.
  CHECK(sf.conicity_3mm.value() == doctest::Approx(sa.conicity_3mm.value()).epsilon(0.005));
  CHECK(sf.conicity_4mm.value() == doctest::Approx(sa.conicity_4mm.value()).epsilon(0.005));
  REQUIRE(sf.flange_contact_onset_left.has_value());
  CHECK(*sf.flange_contact_onset_left == doctest::Approx(*sa.flange_contact_onset_left).epsilon(0).scale(1).epsilon(0.11e-3));
  double dr = 0;
  int n = 0;
  const auto& Lf = tf.side(WheelSide::left);
  const auto& La = ta.side(WheelSide::left);
  for (std::size_t i = 1; i + 1 < ta.rows(); ++i) {
    if (La.contact_jump[i] || La.contact_jump[i + 1] || Lf.contact_jump[i] || Lf.contact_jump[i + 1]) continue;
    if (std::abs(La.wheel_y[i] - Lf.wheel_y[i]) > 1e-3) continue;  // different branch next to a jump
    // A spline through the file's 0.39 mm points cannot follow the curvature jumps between the
    // flange segments (slope error ~ h·Δκ/8 ≈ 2e-3 rad at the flank/R20 joint), which moves a
    // flank contact by δθ/k_s ≈ 0.03 mm and r by 2.75× that: skip contacts within 1 mm of them.
    bool near_joint = false;
    for (double bw : {-38.426669071, -39.764473993, -49.662510381})
      near_joint = near_joint || std::abs(La.wheel_y[i] - bw * 1e-3) < 1e-3;
    if (near_joint) continue;
    dr = std::max(dr, std::abs(La.rolling_radius[i] - Lf.rolling_radius[i]));
    ++n;
  }
  MESSAGE("rolling radius, files vs analytic: max difference " << dr * 1e3 << " mm over " << n << " rows");
  CHECK(n > 200);
  CHECK(dr < 5e-6);
}

}  // namespace test_contact_table
