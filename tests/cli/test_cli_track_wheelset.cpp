// `wtsim receptance`, `wtsim modes --component wheelset` and `wtsim mesh wheelset` as scripts
// call them, and the support/wheelset case keys' validation.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "io/netcdf_reader.hpp"
#include "tests/cli/run_wtsim.hpp"

namespace test_cli_track_wheelset {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using wtsim::test::run_wtsim;

namespace {
std::string in_build(const std::string& name) { return (std::filesystem::path(WTSIM_BINARY_DIR) / name).string(); }
const std::string coarse_rail =
    " --no-cache --set track.rail.f_max=2500 --set track.rail.mesh_size_head=0.012 --set track.rail.mesh_size=0.016";
}  // namespace

TEST_CASE("wtsim receptance: pinned-pinned peak at mid-span, not above a sleeper, decay rates written") {
  // The vertical pinned-pinned resonance of UIC60 on 0.6 m bays (≈ 1.0–1.1 kHz, facts §4.1) shows
  // as a peak of the mid-span receptance and a much smaller one above the sleeper.
  const auto mid = in_build("cli_rec_mid.nc"), above = in_build("cli_rec_above.nc");
  const std::string f = " --f 800:1400:61 --set track.window_length=24 --overwrite";
  REQUIRE(run_wtsim("receptance" + coarse_rail + f + " --position mid-span -o " + mid).exit_code == 0);
  REQUIRE(run_wtsim("receptance" + coarse_rail + f + " --position above-sleeper -o " + above).exit_code == 0);
  wtsim::io::NetcdfReader m(mid), a(above);
  const auto freq = m.read("frequency"), rm = m.read("receptance_magnitude"), ra = a.read("receptance_magnitude");
  std::size_t peak = 0;
  for (std::size_t i = 0; i < rm.size(); ++i)
    if (rm[i] > rm[peak]) peak = i;
  CAPTURE(freq[peak]);
  CHECK(freq[peak] > 1000.0);
  CHECK(freq[peak] < 1120.0);
  CHECK(rm[peak] > 2.0 * ra[peak]);
  CHECK(m.attribute("decay_rate_vertical", "units") == "dB m-1");
}

TEST_CASE("support keys: bad input is refused naming the key") {
  const std::pair<const char*, const char*> bad[] = {
      {"receptance --set track.hanging_sleeper=80", "track.hanging_sleeper = 80: outside the window"},
      {"receptance --set track.pad.footprint_length=0.7", "longer than the sleeper bay"},
      {"receptance --set track.pad.vertical_stiffness=0", "is out of range"},
      {"receptance --set track.hanging_sleeper=3", "uniform track"},
  };
  for (const auto& [args, message] : bad) {
    CAPTURE(args);
    const auto r = run_wtsim(std::string(args) + coarse_rail);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find(message) != std::string::npos);
  }
}

TEST_CASE("wtsim modes --component wheelset: 1375 kg, listing with types and forward/backward split") {
  const auto r = run_wtsim("modes --component wheelset --json --no-cache --set wheelset.f_max=2000 --set wheelset.mesh_size=0.04");
  CAPTURE(r.output.substr(0, 400));
  REQUIRE(r.exit_code == 0);
  const auto k = r.output.find("\"mass\":");
  REQUIRE(k != std::string::npos);
  CHECK(std::stod(r.output.substr(k + 7)) == doctest::Approx(1375.0).epsilon(1e-6));
  CHECK(r.output.find("\"type\":\"torsion\"") != std::string::npos);
  CHECK(r.output.find("\"type\":\"axle bending\"") != std::string::npos);
  CHECK(r.output.find("\"forward\":") != std::string::npos);
  const auto bad = run_wtsim("modes --component wheelset --no-cache --set wheelset.section.hub_outer_radius=0.28 --set wheelset.section.rim_inner_radius=0.25");
  CHECK(bad.exit_code == 2);
  CHECK(bad.output.find("inconsistent wheelset section") != std::string::npos);
  CHECK(bad.output.find("wheelset.section.hub_outer_radius = 0.28") != std::string::npos);  // not wheelset.mass
}

TEST_CASE("wtsim mesh wheelset --export writes a revolved Abaqus mesh") {
  const auto inp = in_build("cli_wheelset.inp");
  const auto r = run_wtsim("mesh wheelset --segments 8 --set wheelset.mesh_size=0.04 --export " + inp);
  REQUIRE(r.exit_code == 0);
  std::ifstream in(inp);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text.find("*ELEMENT") != std::string::npos);
  CHECK(text.find("C3D20") != std::string::npos);
}

TEST_CASE("wtsim run: contact-patch snapshots of the coupled model at chosen times") {
  // Timoshenko rails (fast), rigid wheelset, Hertz: the snapshot of each wheel at the record
  // nearest to each requested time carries the Hertz load of the static start (±10 %: 1 ms of
  // sleeper-passing dynamics) and the patch maps; a bad time is refused naming the key.
  const auto out = in_build("cli_patch_run.nc");
  const std::string c = " " WTSIM_SOURCE_DIR "/cases/lumped_quickstart.toml --set track.model=\\\"flexible\\\" --set track.rail.section=\\\"timoshenko\\\""
                        " --set track.rail.f_max=1500 --set track.window_length=24 --set solver.end_time=0.001"
                        " --set output.rate=20000 --set solver.run_in_distance=0"
                        " --set excitation.type=\\\"none\\\" --progress none --overwrite";
  REQUIRE(run_wtsim("run" + c + " --set output.patch_snapshot_times=\\\"0.0005,0.00099\\\" -o " + out).exit_code == 0);
  for (const char* name : {"cli_patch_run_patch_left_0.000500.nc", "cli_patch_run_patch_right_0.001000.nc"}) {
    CAPTURE(name);
    wtsim::io::NetcdfReader r(in_build(name));
    const auto p = r.read("pressure");
    double p_max = 0.0;
    for (double v : p) p_max = std::max(p_max, v);
    CHECK(p_max > 3e8);  // Hertz p0 at 60 kN on S1002/UIC60 ≈ 650 MPa
    CHECK(p_max < 1e9);
  }
  const auto bad = run_wtsim("run" + c + " --set output.patch_snapshot_times=\\\"0.5\\\" -o " + out);
  CHECK(bad.exit_code == 2);
  CHECK(bad.output.find("output.patch_snapshot_times") != std::string::npos);

  // A snapshot path that cannot be written is refused before the run starts (not at the
  // snapshot's time): here a directory stands where the left wheel's 0.5 ms snapshot would go.
  const auto blocked_out = in_build("cli_patch_blocked.nc");
  const auto blocked_dir = in_build("cli_patch_blocked_patch_left_0.000500.nc");
  std::filesystem::remove_all(blocked_out);
  std::filesystem::remove_all(blocked_dir);
  std::filesystem::create_directories(blocked_dir);
  const auto blocked = run_wtsim("run" + c + " --set output.patch_snapshot_times=\\\"0.0005\\\" -o " + blocked_out);
  CHECK(blocked.exit_code == 2);
  CHECK(blocked.output.find("cli_patch_blocked_patch_left_0.000500.nc") != std::string::npos);
  CHECK(blocked.output.find("directory") != std::string::npos);
  CHECK(blocked.output.find("output.patch_snapshot_times") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(blocked_out));  // nothing was run
  std::filesystem::remove_all(blocked_dir);
}

}  // namespace test_cli_track_wheelset
