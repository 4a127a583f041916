// `wtsim grow` on every model option of `wtsim run` (issue #14): rigid/flexible wheelset ×
// Timoshenko/solid rails × discrete/continuous support × Hertz/EKP normal contact, each one
// generation of one short passage of the small growth case (tests/data/growth_small.toml), and
// traction on the flexible wheelset in the traffic (torque, prescribed creepage).
// Checks per run: the generation is complete; the passage wore the rail (worn volume > 0);
// the adaptive update changed r(X, s) by exactly growth.max_update at its largest (the update
// scales the generation's axles to that); the mean normal force is the static wheel load.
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

namespace test_cli_grow_models {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

namespace fs = std::filesystem;

namespace {

constexpr double max_update = 5e-8;      // m, growth.max_update of the small case
constexpr double wheel_load = 0.5 * 120e3;  // N, static load per wheel (wheelset.axle_load default)

// The small growth case (150 mm section, the shortest allowed is 10 patch lengths) with one
// passage per generation.
std::string one_passage_case(const std::string& traffic_extra = "") {
  std::string s = wtsim::test::small_growth_case();
  s.replace(s.find("passages = 2"), 12, "passages = 1");
  return s + traffic_extra;
}

struct GrowthRun {
  double worn_volume = 0.0;  ///< m3, of the passage on growth.rail
};

GrowthRun grow_one_generation(const std::string& name, const std::string& text, const std::vector<std::string>& sets) {
  const auto dir = fs::path(WTSIM_BINARY_DIR) / "cli_grow_models";
  fs::create_directories(dir);
  const auto case_path = (dir / (name + ".toml")).string(), out = (dir / (name + ".nc")).string();
  std::ofstream(case_path) << text;
  std::string cmd = "grow " + case_path + " --generations 1 --jobs 1 --progress none --overwrite -o " + out;
  for (const auto& s : sets) cmd += " --set " + s;
  const auto r = wtsim::test::run_wtsim(cmd);
  INFO(name << ": " << r.output);
  REQUIRE(r.exit_code == 0);
  const wtsim::io::NetcdfReader nc(out);
  const auto done = nc.read("generation_complete");
  REQUIRE(done.size() == 2);
  CHECK(done[1] == 1.0);
  const auto volume = nc.read("passage_worn_volume");
  const auto force = nc.read("passage_normal_force_mean"), force_rms = nc.read("passage_normal_force_rms");
  REQUIRE(volume.size() == 2);  // [generation][passage]
  CHECK(std::isfinite(volume[1]));
  CHECK(volume[1] > 0.0);
  // the adaptive update: the largest change of r(X, s) over both rails is max_update
  double largest = 0.0;
  for (const char* name : {"roughness_map", "roughness_map_opposite"}) {
    const auto map = nc.read(name);  // [generation][x][s]
    const std::size_t cells = map.size() / 2;
    for (std::size_t k = 0; k < cells; ++k) largest = std::max(largest, std::abs(map[cells + k] - map[k]));
  }
  MESSAGE(name << ": worn volume " << volume[1] << " m3, largest change of r " << largest << " m, mean normal force "
               << force[1] << " N (rms " << force_rms[1] << " N)");
  CHECK(std::abs(largest - max_update) <= 1e-9 * max_update);  // rounding of r ~ 1e-5 m: ~1e-21 m
  // mean over the passage = static load, up to the finite record of a fluctuating force (3 rms)
  // and 1/cos γ − 1 ≤ 1 % of the normal to the vertical load (contact angle < 8°)
  CHECK(std::abs(force[1] - wheel_load) <= 3.0 * force_rms[1] + 0.01 * wheel_load);
  return {volume[1]};
}

void grow_on_every_support_and_contact(const std::string& wheelset, const std::string& rail) {
  for (const std::string support : {"discrete", "continuous"})
    for (const std::string normal : {"hertz", "ekp"}) {
      const std::string name = wheelset + "_" + rail + "_" + support + "_" + normal;
      INFO(name);
      (void)grow_one_generation(name, one_passage_case(),
                                {"wheelset.model=" + wheelset, "track.rail.section=" + rail, "track.support=" + support,
                                 "contact.normal=" + normal});
    }
}

}  // namespace

TEST_CASE("wtsim grow on every model option: rigid wheelset, Timoshenko rails") {
  grow_on_every_support_and_contact("rigid", "timoshenko");
}
TEST_CASE("wtsim grow on every model option: rigid wheelset, solid rails") {
  grow_on_every_support_and_contact("rigid", "solid");
}
TEST_CASE("wtsim grow on every model option: flexible wheelset, Timoshenko rails") {
  grow_on_every_support_and_contact("flexible", "timoshenko");
}
TEST_CASE("wtsim grow on every model option: flexible wheelset, solid rails") {
  grow_on_every_support_and_contact("flexible", "solid");
}

TEST_CASE("wtsim grow: traction on the flexible wheelset (traffic torque, prescribed creepage) adds wear") {
  // The same passage without and with traction: the longitudinal creep force adds its frictional
  // power to the spin-driven wear of free rolling, so the worn volume grows.
  const std::vector<std::string> full = {"wheelset.model=flexible", "track.rail.section=solid", "contact.normal=ekp",
                                         "wheelset.suspension.longitudinal_stiffness=1e7"};
  const double free_rolling = grow_one_generation("traction_none", one_passage_case(), full).worn_volume;
  std::string torque = one_passage_case();
  torque.insert(torque.find("axles = 1000.0"), "torque = 5000.0\n");  // 30 % of mu N r0
  const double driven = grow_one_generation("traction_torque", torque, full).worn_volume;
  std::string creepage = one_passage_case();
  creepage.insert(creepage.find("axles = 1000.0"), "longitudinal_creepage = -1e-3\n");
  const double slipping = grow_one_generation("traction_creepage", creepage, full).worn_volume;
  MESSAGE("worn volume: free rolling " << free_rolling << " m3, torque 5 kN m " << driven << " m3, creepage -1e-3 "
                                       << slipping << " m3");
  CHECK(driven > free_rolling);
  CHECK(slipping > free_rolling);
}

}  // namespace test_cli_grow_models
