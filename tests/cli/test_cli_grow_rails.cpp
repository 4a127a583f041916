// `wtsim grow` per-rail feedback (docs/growth.md "Each rail its own roughness"): with independent
// initial roughness on the two rails, each rail's wheel sees its own rail's roughness, and each
// rail's update is r_1 − r_0 = −Σ_p axles_p (w_p − mean_X w_p) with its own wheel's wear w_p.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/netcdf_reader.hpp"
#include "tests/cli/run_wtsim.hpp"
#include "tests/cli/small_growth_case.hpp"

namespace test_cli_grow_rails {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

namespace fs = std::filesystem;

namespace {

// The small case of the CLI tests with independent roughness and the passage outputs kept.
std::string two_rail_case() {
  return wtsim::test::small_growth_case({{"random.seed = 5", "rails = \"independent\""},
                                         {"[growth]", "keep_passage_outputs = true"}});
}

double rms(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return std::sqrt(s / double(v.size()));
}

}  // namespace

TEST_CASE("wtsim grow: each rail carries its own roughness, fed by its own wheel's wear") {
  const auto dir = fs::path(WTSIM_BINARY_DIR) / "cli_grow_rails";
  fs::create_directories(dir);
  const auto case_path = (dir / "two_rails.toml").string();
  std::ofstream(case_path) << two_rail_case();
  const auto out = (dir / "two_rails.nc").string();
  const auto r = wtsim::test::run_wtsim("grow " + case_path + " --generations 1 --jobs 2 --progress none --overwrite -o " + out);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);

  const wtsim::io::NetcdfReader nc(out);
  CHECK(nc.attribute("", "rail") == "left");
  const std::size_t nx = nc.dimension_length("x"), ns = nc.dimension_length("s"), np = nc.dimension_length("passage");
  const auto x = nc.read("x");
  const auto axles = nc.read("passage_axles");  // [generation][passage]
  for (const std::string side : {"", "_opposite"}) {
    INFO("rail variables '" << side << "'");
    const auto map = nc.read("roughness_map" + side);  // [generation][x][s]
    REQUIRE(map.size() == 2 * nx * ns);
    // the update of this rail from the wear of this rail's wheel
    std::vector<double> expected(nx * ns, 0.0);
    for (std::size_t p = 0; p < np; ++p) {
      const wtsim::io::NetcdfReader w((fs::path(out + ".work") / ("g00001_p" + std::to_string(p + 1) + "_wear.nc")).string());
      const auto depth = w.read(side.empty() ? "wear_depth" : "wear_depth_opposite");
      REQUIRE(depth.size() == nx * ns);
      for (std::size_t j = 0; j < ns; ++j) {
        double mean = 0.0;
        for (std::size_t i = 0; i < nx; ++i) mean += depth[i * ns + j] / double(nx);
        for (std::size_t i = 0; i < nx; ++i) expected[i * ns + j] -= axles[np + p] * (depth[i * ns + j] - mean);
      }
    }
    double worst = 0.0, scale = 0.0;
    for (std::size_t k = 0; k < nx * ns; ++k) {
      worst = std::max(worst, std::abs(map[nx * ns + k] - map[k] - expected[k]));
      scale = std::max(scale, std::abs(expected[k]));
    }
    CHECK(scale > 0.0);
    CHECK(worst <= 1e-9 * scale);  // sums of the same terms in another order: rounding only
  }

  // independent initial roughness, and each wheel ran over its own rail's roughness
  const auto line = nc.read("roughness"), other = nc.read("roughness_opposite");
  const std::vector<double> line0(line.begin(), line.begin() + long(nx)), other0(other.begin(), other.begin() + long(nx));
  std::vector<double> difference(nx);
  for (std::size_t i = 0; i < nx; ++i) difference[i] = line0[i] - other0[i];
  CHECK(rms(difference) > 0.5 * rms(line0));
  const wtsim::io::NetcdfReader run((fs::path(out + ".work") / "g00001_p1_run.nc").string());
  const auto position = run.read("wheel_position"), seen = run.read("roughness_at_contact");  // [time][wheel]
  double worst_left = 0.0, worst_right = 0.0;
  int compared = 0;
  for (std::size_t t = 0; t < position.size(); ++t) {
    const double X = position[t];
    if (X < x.front() || X > x.back()) continue;
    const auto i = std::size_t(std::upper_bound(x.begin(), x.end(), X) - x.begin()) - 1;
    const double f = (X - x[i]) / (x[std::min(i + 1, nx - 1)] - x[i] + 1e-300);
    const auto at = [&](const std::vector<double>& v) { return v[i] + f * (v[std::min(i + 1, nx - 1)] - v[i]); };
    worst_left = std::max(worst_left, std::abs(seen[2 * t] - at(line0)));
    worst_right = std::max(worst_right, std::abs(seen[2 * t + 1] - at(other0)));
    ++compared;
  }
  CHECK(compared > 100);
  INFO("left " << worst_left << " right " << worst_right << " rms " << rms(line0));
  // the file is the lattice sampled once per grid step; a smooth interpolation differs from the
  // linear one by far less than the rms
  CHECK(worst_left < 0.05 * rms(line0));
  CHECK(worst_right < 0.05 * rms(other0));
}

}  // namespace test_cli_grow_rails
