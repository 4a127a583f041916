#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "io/input_error.hpp"
#include "io/profile_file.hpp"
#include "model/geometry/polygon_properties.hpp"
#include "model/geometry/profile_curve.hpp"
#include "model/geometry/profile_smoothing.hpp"
#include "model/geometry/s1002_wheel.hpp"
#include "model/geometry/uic60_rail.hpp"

namespace test_profiles {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim::geometry;

namespace {
const std::string kRef = "/work/shared/reference/profiles/";
const std::string kData = std::string(WTSIM_SOURCE_DIR) + "/tests/data/profiles/";
}  // namespace

TEST_CASE("S1002 segment formulas reproduce the published test values") {
  // Values recomputed in the facts file §1.3 from the same formulas (independent evaluation);
  // they are given to 1e-6 mm, hence the 2e-6 mm tolerance.
  const double s[] = {0, 10, 20, 32.15796, 60, -10, -20, -26, -30, -35, -55, -70};
  const double f[] = {0, -0.208401, -0.311765, -0.779540, -2.635676, 0.522759, 1.596563, 2.741043, 3.921571, 6.867385, 28.0, 9.519259};
  for (int i = 0; i < 12; ++i) CHECK(s1002_height_mm(s[i]) == doctest::Approx(f[i]).epsilon(0).scale(1).epsilon(2e-6));
  // Flange geometry: height 28 mm at S = -55, flank angle 70°.
  CHECK(s1002_height_mm(-55.0) == doctest::Approx(28.0).epsilon(1e-9));
  const double flank = (s1002_height_mm(-39.0) - s1002_height_mm(-38.6)) / (-0.4);
  CHECK(std::atan(std::abs(flank)) * 180 / M_PI == doctest::Approx(70.0).epsilon(1e-6));
  // Blending changes the published joints by at most the published jump (1.18e-4 mm).
  double dmax = 0;
  for (double x = -40; x <= -20; x += 0.01) dmax = std::max(dmax, std::abs(s1002_height_blended_mm(x) - s1002_height_mm(x)));
  CHECK(dmax < 1.2e-4);
  CHECK_THROWS_AS(s1002_height_mm(61.0), std::out_of_range);
}

TEST_CASE("S1002 generator matches the Manchester benchmark wheel file") {
  const auto pts = wtsim::io::read_profile_file(kRef + "MBench_S1002_v3.prw");
  CHECK(pts.type == 1);
  const ProfileCurve w = make_s1002_profile();
  double dmax = 0, dn = 0;
  int n = 0;
  for (std::size_t i = 0; i < pts.y.size(); ++i) {
    if (!w.contains(pts.y[i])) continue;  // file starts at S = -69.61 mm, our cut is at -69 mm
    const auto l = w.evaluate(pts.y[i]);
    const double dz = std::abs(l.z - pts.z[i]);
    dmax = std::max(dmax, dz);
    dn = std::max(dn, dz / std::sqrt(1 + l.dz * l.dz));
    ++n;
  }
  MESSAGE("S1002 vs MBench_S1002_v3.prw: " << n << " points, max |dz| = " << dmax * 1e3 << " mm, max normal = " << dn * 1e3 << " mm");
  CHECK(n > 380);
  // File = raw formulas to 1.6e-6 mm (facts §1.2); ours differs by the joint blend (< 1.2e-4 mm)
  // plus spline error (~1e-9 mm at 0.02 mm spacing): bound 1.5e-4 mm.
  CHECK(dmax < 1.5e-7);
}

TEST_CASE("UIC60 head arcs reproduce the published test values") {
  // Facts file §2.1 (uncanted, depth down), given to 1e-4 mm.
  const double y[] = {0, 5, 10.5, 15, 20, 25.988, 30, 33, 36};
  const double z[] = {0, 0.0417, 0.1838, 0.4686, 1.0860, 2.2532, 3.9442, 6.5829, 14.2602};
  for (int i = 0; i < 9; ++i) {
    CHECK(uic60_head_depth_mm(y[i]) == doctest::Approx(z[i]).epsilon(0).scale(1).epsilon(1.5e-4));
    CHECK(uic60_head_depth_mm(-y[i]) == doctest::Approx(z[i]).epsilon(0).scale(1).epsilon(1.5e-4));
  }
  // head width 72 mm at the R13 / 1:20 tangent point (depth 14.26 mm), flank slope 1:20 below it
  CHECK(uic60_head_depth_mm(36.0) == doctest::Approx(14.2602).epsilon(0).scale(1).epsilon(1.5e-4));
  CHECK((uic60_head_depth_mm(37.0) - uic60_head_depth_mm(36.5)) / 0.5 == doctest::Approx(20.0).epsilon(1e-9));
}

TEST_CASE("UIC60 generator matches the Manchester benchmark rail file after undoing the 1:40 cant") {
  const auto pts = wtsim::io::read_profile_file(kRef + "MBench_UIC60_v3.prr");
  CHECK(pts.type == 0);
  const ProfileCurve head = make_uic60_head_profile();
  // The file is canted 1:40 and its origin is the top of the canted head ("reference point not
  // SIMPACK standard"). Undo the cant (both senses tried, the better kept) and fit only the
  // two-parameter translation of the origin (Gauss–Newton on the vertical residual over the
  // running surface |y| < 30 mm); the shape itself is not fitted.
  double best = 1e9, best_sign = 0, best_max_normal = 0, best_ty = 0, best_tz = 0;
  int best_n = 0;
  for (double sign : {-1.0, 1.0}) {
    const double a = sign * std::atan(1.0 / 40.0);
    std::vector<double> yr(pts.y.size()), zr(pts.y.size());
    for (std::size_t i = 0; i < pts.y.size(); ++i) {
      yr[i] = std::cos(a) * pts.y[i] - std::sin(a) * pts.z[i];
      zr[i] = std::sin(a) * pts.y[i] + std::cos(a) * pts.z[i];
    }
    // our frame = rotated file frame + (ty, tz); start from a coarse scan of ty (the crown is
    // about ±7.5 mm from the canted top) so that Gauss–Newton starts in the right basin.
    double ty = 0, tz = 0, best_scan = 1e9;
    for (double t = -15e-3; t <= 15e-3; t += 0.25e-3) {
      // vertical offset that best aligns (mean residual), then the sum of squares
      double mean = 0, sq = 0;
      int m = 0;
      for (std::size_t i = 0; i < yr.size(); ++i) {
        const double y = yr[i] + t;
        if (std::abs(y) > 0.030) continue;
        mean += head.height(y) - zr[i];
        ++m;
      }
      mean /= m;
      for (std::size_t i = 0; i < yr.size(); ++i) {
        const double y = yr[i] + t;
        if (std::abs(y) > 0.030) continue;
        const double r = head.height(y) - zr[i] - mean;
        sq += r * r;
      }
      if (sq < best_scan) {
        best_scan = sq;
        ty = t;
        tz = mean;
      }
    }
    for (int it = 0; it < 20; ++it) {
      double jtj[3] = {0, 0, 0}, jtr[2] = {0, 0};
      for (std::size_t i = 0; i < yr.size(); ++i) {
        const double y = yr[i] + ty;
        if (std::abs(y) > 0.030) continue;
        const auto l = head.evaluate(y);
        const double r = l.z - (zr[i] + tz);
        const double j0 = l.dz, j1 = -1.0;
        jtj[0] += j0 * j0; jtj[1] += j0 * j1; jtj[2] += j1 * j1;
        jtr[0] += j0 * r; jtr[1] += j1 * r;
      }
      const double det = jtj[0] * jtj[2] - jtj[1] * jtj[1];
      ty -= (jtj[2] * jtr[0] - jtj[1] * jtr[1]) / det;
      tz -= (-jtj[1] * jtr[0] + jtj[0] * jtr[1]) / det;
    }
    double maxn = 0, sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < yr.size(); ++i) {
      const double y = yr[i] + ty;
      if (!head.contains(y)) continue;
      const auto l = head.evaluate(y);
      const double dn = std::abs(l.z - (zr[i] + tz)) / std::sqrt(1 + l.dz * l.dz);
      maxn = std::max(maxn, dn);
      sum += dn;
      ++n;
    }
    if (sum / n < best) {
      best = sum / n;
      best_sign = sign;
      best_max_normal = maxn;
      best_ty = ty;
      best_tz = tz;
      best_n = n;
    }
  }
  MESSAGE("UIC60 vs MBench_UIC60_v3.prr (cant undone with sign " << best_sign << "): origin offset (" << best_ty * 1e3
          << ", " << best_tz * 1e3 << ") mm, " << best_n << " points, max normal deviation " << best_max_normal * 1e3
          << " mm, mean " << best * 1e3 << " mm");
  // the crown lies ~R300·(1/40) = 7.5 mm from the top of the canted head
  CHECK(std::abs(best_ty) == doctest::Approx(300e-3 * std::sin(std::atan(1.0 / 40.0))).epsilon(0.01));
  // Facts §2.1: circle fits to this file have residuals < 1e-7 mm and the fitted centres are given
  // to 1e-4 mm; the head half-width in the file ends at z = 37.5 (our flank stops at the R3
  // tangent, 35.2 mm). Expected deviation: the rounding of the published centres, ~1e-4 mm.
  CHECK(best_max_normal < 1e-6);
}

TEST_CASE("UIC60 outline: closed CCW polygon with the 60E1 section properties") {
  const RailOutline o = uic60_outline(0.25e-3);
  REQUIRE(o.y.size() == o.z.size());
  CHECK(!polygon_self_intersects(o.y, o.z));
  const PolygonProperties p = polygon_properties(o.y, o.z);
  const double zmin = *std::min_element(o.z.begin(), o.z.end()), zmax = *std::max_element(o.z.begin(), o.z.end());
  const double ymin = *std::min_element(o.y.begin(), o.y.end()), ymax = *std::max_element(o.y.begin(), o.y.end());
  MESSAGE("UIC60 outline: " << o.y.size() << " points, A = " << p.area * 1e4 << " cm², centroid "
          << (p.centroid_z - zmin) * 1e3 << " mm above foot, I_yy = " << p.i_yy * 1e8 << " cm⁴, I_zz = " << p.i_zz * 1e8
          << " cm⁴");
  CHECK(p.area > 0);  // counter-clockwise
  CHECK((zmax - zmin) == doctest::Approx(0.172).epsilon(1e-9));
  CHECK((ymax - ymin) == doctest::Approx(0.150).epsilon(1e-9));
  // 60E1 values (facts §2.2, EN 13674-1 via the British Steel datasheet): A = 76.70 cm²,
  // I = 3038.3 / 512.3 cm⁴, neutral axis 80.9 mm above the foot. The brief asks for 1 % on A;
  // we hold the second moments to the same 1 % (the tabulated values have 4-5 digits, our
  // radii are the drawing's; the polygon error at 0.25 mm spacing is < 1e-4 relative).
  CHECK(p.area * 1e4 == doctest::Approx(76.70).epsilon(0.01));
  CHECK(p.i_yy * 1e8 == doctest::Approx(3038.3).epsilon(0.01));
  CHECK(p.i_zz * 1e8 == doctest::Approx(512.3).epsilon(0.01));
  CHECK((p.centroid_z - zmin) * 1e3 == doctest::Approx(80.9).epsilon(0).scale(1).epsilon(0.5));
  CHECK(std::abs(p.centroid_y) < 1e-9);
  CHECK(std::abs(p.i_yz) < 1e-12);
  // polygon formulas: a 2 x 1 rectangle
  const double ry[] = {0, 2, 2, 0}, rz[] = {0, 0, 1, 1};
  const PolygonProperties r = polygon_properties(ry, rz);
  CHECK(r.area == doctest::Approx(2.0));
  CHECK(r.i_yy == doctest::Approx(2.0 / 12.0));
  CHECK(r.i_zz == doctest::Approx(8.0 / 12.0));
}

TEST_CASE("ProfileCurve: spline height, slope and curvature of a circle") {
  const double R = 0.3;
  std::vector<double> y, z;
  for (int i = -400; i <= 400; ++i) {
    y.push_back(i * 1e-4);
    z.push_back(R - std::sqrt(R * R - y.back() * y.back()));
  }
  const ProfileCurve c(y, z);
  for (double x : {-0.03, -0.011, 0.0, 0.017, 0.035}) {
    CHECK(c.height(x) == doctest::Approx(R - std::sqrt(R * R - x * x)).epsilon(0).scale(1).epsilon(1e-12));
    CHECK(c.slope(x) == doctest::Approx(x / std::sqrt(R * R - x * x)).epsilon(0).scale(1).epsilon(1e-8));
    CHECK(c.curvature(x) == doctest::Approx(1.0 / R).epsilon(1e-4));
  }
  CHECK_THROWS_AS(c.height(0.05), std::out_of_range);
  CHECK_THROWS_AS(ProfileCurve({0, 1, 1, 2}, {0, 0, 0, 0}), std::invalid_argument);
}

TEST_CASE("Profile smoothing removes measurement noise from an S1002 profile") {
  // Noisy 'measurement': S1002 at 0.1 mm with uniform noise of ±5 µm (deterministic LCG).
  std::vector<double> y, z;
  unsigned long long st = 12345;
  double raw_rms = 0;
  for (double s = -65.0; s <= 58.0; s += 0.1) {
    st = st * 6364136223846793005ULL + 1442695040888963407ULL;
    const double u = static_cast<double>(st >> 11) / 9007199254740992.0;
    const double noise = (u - 0.5) * 10e-6;
    y.push_back(s * 1e-3);
    z.push_back(s1002_height_mm(s) * 1e-3 + noise);
    raw_rms += noise * noise;
  }
  raw_rms = std::sqrt(raw_rms / y.size());
  SmoothingOptions o;
  o.length_scale = 1.0e-3;
  o.output_spacing = 0.1e-3;
  const ProfileCurve sm = smooth_profile(y, z, o);
  double rms = 0, maxd = 0;
  int n = 0;
  for (std::size_t i = 0; i < sm.y_samples().size(); ++i) {
    const double ys = sm.y_samples()[i];
    if (ys < -30e-3 || ys > 50e-3) continue;  // tread: smooth curvature, no segment corners
    const double d = sm.z_samples()[i] - s1002_height_mm(ys * 1e3) * 1e-3;
    rms += d * d;
    maxd = std::max(maxd, std::abs(d));
    ++n;
  }
  rms = std::sqrt(rms / n);
  MESSAGE("smoothing: raw noise rms " << raw_rms * 1e6 << " µm → residual rms " << rms * 1e6 << " µm, max " << maxd * 1e6 << " µm");
  // Theory: ~sqrt(2 sqrt(pi) l / h)/~1.5 ≈ 4x noise reduction for a local quadratic with l = 1 mm,
  // h = 0.1 mm; the tread curvature bias (l⁴ z⁗) is < 0.1 µm. Require 3x.
  CHECK(rms < raw_rms / 3.0);
  CHECK(maxd < 5e-6);
}

TEST_CASE("Profile files: SIMPACK keys are applied in SIMPACK's order") {
  const auto a = wtsim::io::read_profile_file(kData + "keys-shift-mirror.prw");
  REQUIRE(a.y.size() == 5);
  CHECK(a.type == 1);
  CHECK(a.comment == "key test");
  const double ey[] = {-0.02, -0.01, 0.0, 0.01, 0.02}, ez[] = {0.045, 0.035, 0.025, 0.015, 0.005};
  for (int i = 0; i < 5; ++i) {
    CHECK(a.y[i] == doctest::Approx(ey[i]).epsilon(0).scale(1).epsilon(1e-15));
    CHECK(a.z[i] == doctest::Approx(ez[i]));
  }
  const auto b = wtsim::io::read_profile_file(kData + "keys-rotate.prr");
  REQUIRE(b.y.size() == 4);
  const double by[] = {2e-3, 3e-3, 4e-3, 5e-3}, bz[] = {4e-3, 3e-3, 2e-3, 1e-3};
  for (int i = 0; i < 4; ++i) {
    CHECK(b.y[i] == doctest::Approx(by[i]).epsilon(1e-12));
    CHECK(b.z[i] == doctest::Approx(bz[i]).epsilon(1e-12));
  }
}

TEST_CASE("Profile files: plain two-column text in mm with comments") {
  const auto p = wtsim::io::read_profile_file(kData + "plain-ok.txt");
  REQUIRE(p.y.size() == 5);
  CHECK(p.type == -1);
  const double ey[] = {-2e-3, -1e-3, 0.0, 1e-3, 2e-3}, ez[] = {0.4e-3, 0.1e-3, 0.0, 0.1e-3, 0.4e-3};
  for (int i = 0; i < 5; ++i) {
    CHECK(p.y[i] == doctest::Approx(ey[i]).epsilon(0).scale(1).epsilon(1e-15));
    CHECK(p.z[i] == doctest::Approx(ez[i]).epsilon(0).scale(1).epsilon(1e-15));
  }
}

namespace {
std::string error_of(const std::string& file) {
  try {
    wtsim::io::read_profile_file(file);
  } catch (const wtsim::io::InputError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST_CASE("Profile files: bad input names the file, the line and the problem") {
  struct Case {
    const char* file;
    const char* where;
    const char* what;
  } cases[] = {
      {"bad-too-few.txt", "bad-too-few.txt:4", "3 points"},
      {"bad-nonmonotonic.txt", "bad-nonmonotonic.txt:5", "not monotonic"},
      {"bad-duplicate.txt", "bad-duplicate.txt:3", "duplicated lateral coordinate y = 1 mm"},
      {"bad-nan.txt", "bad-nan.txt:3", "z is not finite"},
      {"bad-columns.txt", "bad-columns.txt:2", "expected 2 columns"},
      {"bad-units.prr", "bad-units.prr:7", "unknown length unit 'furlong'"},
      {"does-not-exist.txt", "does-not-exist.txt", "cannot open"},
  };
  for (const Case& c : cases) {
    const std::string msg = error_of(kData + c.file);
    INFO(msg);
    CHECK(msg.find(c.where) != std::string::npos);
    CHECK(msg.find(c.what) != std::string::npos);
  }
}

}  // namespace test_profiles
