// io::compare_outputs and `wtsim compare` on synthetic output files with known differences,
// written through the project's own NetCDF writer.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>
#include <string>

#include <unistd.h>

#include "io/input_error.hpp"
#include "io/netcdf_writer.hpp"
#include "io/output_comparison.hpp"
#include "tests/cli/run_wtsim.hpp"

namespace test_output_comparison {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

namespace {

constexpr double pi = std::numbers::pi;

// ctest runs each test case as its own process, two at a time: the pid keeps their files apart.
std::string temp_file(const std::string& name) {
  return (std::filesystem::path(WTSIM_BINARY_DIR) / ("compare_" + std::to_string(::getpid()) + "_" + name + ".nc")).string();
}

/// A file with a per-wheel force and a scalar channel; x(t, wheel) given by `force`.
std::string write_file(const std::string& name, double t0, double t1, double rate,
                       const std::function<double(double, int)>& force, std::vector<std::string> wheels = {"left", "right"},
                       const std::string& scalar = "lateral_displacement") {
  const auto path = temp_file(name);
  wtsim::io::NetcdfWriterOptions o;
  o.overwrite = true;
  const std::vector<wtsim::system::OutputChannel> channels = {
      {"normal_contact_force", "normal force", "N", "wheel", wheels}, {scalar, "wheelset lateral shift", "m", "", {}}};
  wtsim::io::NetcdfTimeSeriesWriter w(path, channels, {}, o);
  const auto n = std::size_t(std::llround((t1 - t0) * rate));
  std::vector<double> rec(wheels.size() + 1);
  for (std::size_t k = 0; k <= n; ++k) {
    const double t = t0 + double(k) / rate;
    for (std::size_t i = 0; i < wheels.size(); ++i) rec[i] = force(t, int(i));
    rec[wheels.size()] = 1e-3 * std::sin(2 * pi * 50.0 * t);
    w.append(t, rec.data());
  }
  w.close("completed");
  return path;
}

/// Reference: a 60 kN static load with a 500 Hz, 100 N dynamic part (right wheel: 2 kHz).
double reference_force(double t, int wheel) {
  return 60e3 + 100.0 * std::sin(2 * pi * (wheel == 0 ? 500.0 : 2000.0) * t);
}

const wtsim::io::ChannelComparison& channel(const wtsim::io::ComparisonResult& r, const std::string& name) {
  for (const auto& c : r.channels)
    if (c.name() == name) return c;
  FAIL("no channel " << name);
  return r.channels.front();
}

}  // namespace

TEST_CASE("compare: a 1 % dynamic error gives rms and max 1e-2 and sqrt(2)e-2 of the dynamic rms, +0.086 dB in its band") {
  const auto b = write_file("ref", 0.0, 0.2, 40960.0, reference_force);
  // A = B + 1 N at 500 Hz in phase on the left wheel: e = sin, rms(e) = 1/√2 N, B's dynamic
  // rms = 100/√2 N (the 60 kN mean excluded) → 1e-2; max |e| = 1 N → √2·1e-2.
  const auto a = write_file("a1", 0.0, 0.2, 40960.0, [](double t, int w) {
    return reference_force(t, w) + (w == 0 ? std::sin(2 * pi * 500.0 * t) : 0.0);
  });
  const auto r = wtsim::io::compare_outputs(a, b);
  CHECK(r.alignment.same_grid);
  CHECK(r.alignment.samples == 8193);
  CHECK(r.run_status_a == "completed");
  REQUIRE(r.channels.size() == 3);
  const auto& left = channel(r, "normal_contact_force[wheel=left]");
  CHECK(left.units == "N");
  CHECK(left.reference_mean == doctest::Approx(60e3).epsilon(1e-9));
  CHECK(left.reference_dynamic_rms == doctest::Approx(100.0 / std::sqrt(2.0)).epsilon(1e-4));
  REQUIRE(left.rms_relative);
  CHECK(*left.rms_relative == doctest::Approx(1e-2).epsilon(1e-4));
  CHECK(*left.max_relative == doctest::Approx(std::sqrt(2.0) * 1e-2).epsilon(1e-4));
  // Band levels: the 500 Hz band holds the tone, L_A − L_B = 20 log10(101/100).
  bool found = false;
  for (const auto& band : left.bands)
    if (band.nominal == 500.0) {
      found = true;
      REQUIRE(band.difference_db);
      CHECK(*band.difference_db == doctest::Approx(20 * std::log10(1.01)).epsilon(1e-3));
    }
  CHECK(found);
  CHECK(*left.max_abs_band_difference_db() == doctest::Approx(20 * std::log10(1.01)).epsilon(1e-3));
  const auto& right = channel(r, "normal_contact_force[wheel=right]");
  CHECK(right.rms_error == 0.0);
  CHECK(*right.rms_relative == 0.0);
  CHECK(channel(r, "lateral_displacement").label.empty());
}

TEST_CASE("compare: different output rates are compared on the coarser grid (exact sub-sampling, linear interpolation)") {
  const auto b = write_file("ref", 0.0, 0.2, 40960.0, reference_force);
  // A at twice B's rate holds B's sample times: the same signal compares to round-off on B's grid.
  const auto fine = write_file("fine", 0.0, 0.2, 81920.0, reference_force);
  const auto r1 = wtsim::io::compare_outputs(fine, b);
  CHECK(r1.alignment.grid == 'B');
  CHECK_FALSE(r1.alignment.same_grid);
  CHECK(r1.alignment.samples == 8193);
  for (const auto& c : r1.channels) CHECK(*c.rms_relative < 1e-9);
  // A coarser at 30 kHz (B interpolated onto A's grid): linear interpolation of a sinusoid of
  // amplitude a and angular frequency ω on steps h errs by at most a (ωh)²/8 (h²/8 max|x''|;
  // right wheel: 2 kHz on B's 1/40960 s steps → 0.0118 a).
  const auto coarse = write_file("coarse", 0.0, 0.2, 30000.0, reference_force);
  const auto r2 = wtsim::io::compare_outputs(coarse, b);
  CHECK(r2.alignment.grid == 'A');
  CHECK(r2.alignment.samples == 6001);
  const double h = 1.0 / 40960.0;
  for (const auto& [name, f] : {std::pair{"normal_contact_force[wheel=left]", 500.0}, {"normal_contact_force[wheel=right]", 2000.0}}) {
    const double bound = 100.0 * std::pow(2 * pi * f * h, 2) / 8;  // N, amplitude 100 N
    const auto& c = channel(r2, name);
    CHECK(c.max_error <= bound);
    CHECK(c.max_error > 0.2 * bound);  // the interpolation error is really there
  }
}

TEST_CASE("compare: time alignment — offsets reported, only the overlap compared") {
  const auto b = write_file("ref", 0.0, 0.2, 40960.0, reference_force);
  const double t0 = 64.0 / 40960.0;  // starts on B's grid, 64 samples later, ends 32 samples earlier
  const auto a = write_file("late", t0, 0.2 - 32.0 / 40960.0, 40960.0, reference_force);
  const auto r = wtsim::io::compare_outputs(a, b);
  CHECK(r.alignment.start_offset == doctest::Approx(t0));
  CHECK(r.alignment.end_offset == doctest::Approx(-32.0 / 40960.0));
  CHECK(r.alignment.overlap_start == doctest::Approx(t0));
  CHECK(r.alignment.samples == 8193 - 64 - 32);
  for (const auto& c : r.channels) CHECK(c.rms_error < 1e-9 * 60e3);
}

TEST_CASE("compare: incompatible files are input errors and `wtsim compare` exits 2, compatible ones exit 0") {
  const auto b = write_file("ref", 0.0, 0.2, 40960.0, reference_force);
  const auto three = write_file("three", 0.0, 0.2, 40960.0, reference_force, {"left", "right", "middle"});
  const auto renamed = write_file("renamed", 0.0, 0.2, 40960.0, reference_force, {"left", "right"}, "yaw");
  const auto later = write_file("later", 0.5, 0.6, 40960.0, reference_force);
  const auto broken = write_file("nan", 0.0, 0.2, 40960.0,
                                 [](double t, int w) { return t > 0.1 ? std::nan("") : reference_force(t, w); });
  using wtsim::io::InputError;
  CHECK_THROWS_AS(wtsim::io::compare_outputs(three, b), InputError);    // different wheels
  CHECK_THROWS_AS(wtsim::io::compare_outputs(renamed, b), InputError);  // different channels
  CHECK_THROWS_AS(wtsim::io::compare_outputs(later, b), InputError);    // no overlap
  CHECK_THROWS_AS(wtsim::io::compare_outputs(broken, b), InputError);   // non-finite samples
  wtsim::io::ComparisonOptions only_force;
  only_force.variables = {"normal_contact_force"};
  CHECK(wtsim::io::compare_outputs(renamed, b, only_force).channels.size() == 2);  // --vars selects common ones
  only_force.variables = {"yaw"};
  CHECK_THROWS_AS(wtsim::io::compare_outputs(renamed, b, only_force), InputError);

  const auto a = write_file("a1", 0.0, 0.2, 40960.0, [](double t, int w) {
    return reference_force(t, w) + (w == 0 ? std::sin(2 * pi * 500.0 * t) : 0.0);
  });
  auto ok = wtsim::test::run_wtsim("compare " + a + " " + b + " --json --vars normal_contact_force");
  CAPTURE(ok.output);
  CHECK(ok.exit_code == 0);
  CHECK(ok.output.find("\"channel\":\"normal_contact_force[wheel=left]\"") != std::string::npos);
  const auto key = ok.output.find("\"max_rms_relative\":");
  REQUIRE(key != std::string::npos);
  CHECK(std::stod(ok.output.substr(key + 19)) == doctest::Approx(1e-2).epsilon(1e-4));
  ok = wtsim::test::run_wtsim("compare " + a + " " + b + " --bands");
  CHECK(ok.exit_code == 0);
  CHECK(ok.output.find("normal_contact_force[wheel=left]") != std::string::npos);
  for (const auto& bad : {three, renamed, later, broken}) {
    const auto r = wtsim::test::run_wtsim("compare " + bad + " " + b);
    CAPTURE(r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("error") != std::string::npos);
  }
  CHECK(wtsim::test::run_wtsim("compare " + a + " " + b + " --vars nope").exit_code == 2);
  CHECK(wtsim::test::run_wtsim("compare " + a + " " + temp_file("missing")).exit_code == 2);
  CHECK(wtsim::test::run_wtsim("compare " + a + " " + b + " --fmin 2000 --fmax 100").exit_code == 2);
}

}  // namespace test_output_comparison
