// `wtsim spectrum` on a synthetic output file with a known tone: band, level, reference.
#include <doctest/doctest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "io/netcdf_reader.hpp"
#include "io/netcdf_writer.hpp"
#include "tests/cli/run_wtsim.hpp"

namespace test_cli_spectrum {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

namespace {
std::string run_cmd(const std::string& args, int& code) {
  const auto r = wtsim::test::run_wtsim(args);
  code = r.exit_code;
  return r.output;
}
}  // namespace

TEST_CASE("wtsim spectrum: a 1 kHz tone of 100 N amplitude gives 10 log10(100²/2) dB re 1 N in the 1 kHz band") {
  const auto path = (std::filesystem::path(WTSIM_BINARY_DIR) / "cli_tone.nc").string();
  {
    wtsim::io::NetcdfWriterOptions o;
    o.overwrite = true;
    wtsim::io::NetcdfTimeSeriesWriter w(path, {{"normal_contact_force", "force", "N", "wheel", {"left", "right"}}}, {}, o);
    const double fs = 40960.0;
    for (int k = 0; k < 1 << 16; ++k) {
      const double t = k / fs;
      const double rec[2] = {60e3 + 100.0 * std::sin(2 * std::numbers::pi * 1000.0 * t), 0.0};
      w.append(t, rec);
    }
    w.close("completed");
  }
  int code = 0;
  const auto out = run_cmd("spectrum " + path + " --var normal_contact_force --select wheel=left --json --overwrite -o " +
                               (std::filesystem::path(WTSIM_BINARY_DIR) / "cli_tone_spec.nc").string(),
                           code);
  CAPTURE(out);
  REQUIRE(code == 0);
  wtsim::io::NetcdfReader spec((std::filesystem::path(WTSIM_BINARY_DIR) / "cli_tone_spec.nc").string());
  const auto nominal = spec.read("nominal_frequency");
  const auto level = spec.read("level");
  bool found = false;
  for (std::size_t i = 0; i < nominal.size(); ++i)
    if (nominal[i] == 1000.0) {
      found = true;
      CHECK(std::abs(level[i] - 10 * std::log10(100.0 * 100.0 / 2)) < 0.1);
    }
  CHECK(found);
  CHECK(out.find("\"level_reference\":\"dB re 1.0 N\"") != std::string::npos);
  int bad = 0;
  run_cmd("spectrum " + path + " --var nope", bad);
  CHECK(bad == 2);
  run_cmd("spectrum " + path + " --var normal_contact_force --select wheel=middle", bad);
  CHECK(bad == 2);
}

}  // namespace test_cli_spectrum
