// Inputs and outputs on the file system (issue #17 items 2, 4, 8, 9): a directory where a file is
// expected, an output path that is an input, a missing directory or a directory, case.name
// escaping the working directory, SIGPIPE on progress output, long run-ins in pieces, and
// solver failures that name the keys controlling them.
#include <doctest/doctest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/case_file.hpp"
#include "io/netcdf_reader.hpp"
#include "tests/cli/run_wtsim.hpp"

namespace test_cli_paths {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

namespace {
namespace fs = std::filesystem;
using wtsim::test::run_wtsim;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(WTSIM_BINARY_DIR) / "paths" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}
const std::string lumped = WTSIM_SOURCE_DIR "/cases/lumped_quickstart.toml";

void expect(const wtsim::test::CommandResult& r, int code, const std::string& fragment) {
  CAPTURE(r.output);
  CHECK(r.exit_code == code);
  CHECK(r.output.find(fragment) != std::string::npos);
  CHECK(r.output.find("Permission denied") == std::string::npos);
}
}  // namespace

TEST_CASE("a directory given where a file is expected: exit 2 'is a directory', never an empty read") {
  const auto dir = scratch("dir_inputs");
  const std::string d = dir.string();
  expect(run_wtsim("run " + d + " --progress none -o " + (dir / "o.nc").string()), 2, "is a directory");
  expect(run_wtsim("run " + d + "/ --progress none"), 2, "is a directory");
  expect(run_wtsim("check " + d), 2, "is a directory");
  expect(run_wtsim("config --show " + d), 2, "is a directory");
  expect(run_wtsim("roughness " + d + " -o " + (dir / "r.nc").string()), 2, "is a directory");
  const std::string sets[] = {
      "--set excitation.type=measured --set excitation.measured.file=" + d,
      "--set contact.wheel_profile=" + d,
      "--set contact.rail_profile=" + d,
      "--set track.rail.profile=" + d + " --set track.rail.section=solid",
      "--set track.sleeper_variations_file=" + d,
  };
  for (const auto& s : sets) {
    CAPTURE(s);
    const auto r = run_wtsim("--no-cache check " + lumped + " --set track.model=flexible --set track.rail.section=timoshenko "
                             "--set track.rail.f_max=1500 --set track.window_length=6 " + s);
    expect(r, 2, "is a directory");
    CHECK(r.output.find("at least 4 points") == std::string::npos);
  }
}

TEST_CASE("output paths: never an input file, say when the directory is missing or the path is a directory") {
  const auto dir = scratch("out_paths");
  const auto case_copy = dir / "case.toml";
  fs::copy_file(lumped, case_copy);
  const auto before = fs::file_size(case_copy);
  expect(run_wtsim("run " + case_copy.string() + " --progress none --overwrite -o " + case_copy.string()), 2,
         "it is the input file");
  CHECK(fs::file_size(case_copy) == before);
  expect(run_wtsim("run " + lumped + " --progress none -o " + (dir / "missing" / "o.nc").string()), 2,
         "does not exist");
  expect(run_wtsim("run " + lumped + " --progress none --overwrite -o " + dir.string()), 2, "is a directory");
  expect(run_wtsim("roughness " + case_copy.string() + " --overwrite -o " + case_copy.string()), 2, "it is the input file");
  expect(run_wtsim("geometry -o " + (dir / "missing" / "t.nc").string()), 2, "does not exist");
  expect(run_wtsim("mesh rail --export " + (dir / "missing" / "r.inp").string()), 2, "does not exist");
  // case.name becomes <case.name>.nc in the working directory: it must not climb out of it
  expect(run_wtsim("run " + lumped + " --progress none --set case.name=../escaped"), 2, "case.name");
  CHECK_FALSE(fs::exists(fs::path(WTSIM_BINARY_DIR).parent_path() / "escaped.nc"));
}

TEST_CASE("SIGPIPE: a closed progress pipe (wtsim run 2>&1 | head) never ends the run") {
  const auto dir = scratch("sigpipe");
  const auto file = dir / "o.nc", rc = dir / "rc";
  // head exits after one byte; the run goes on writing its progress bar every 0.2 s
  const std::string cmd = "{ " WTSIM_EXE " run " + lumped + " --progress bar --set solver.end_time=0.5 --overwrite -o " +
                          file.string() + "; echo $? > " + rc.string() + "; } 2>&1 | head -c 1 > /dev/null";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream in(rc);
  int code = -1;
  in >> code;
  CHECK(code == 0);
  wtsim::io::NetcdfReader nc(file.string());
  CHECK(nc.attribute("", "run_status") == "completed");
}

TEST_CASE("long run-in: integrated in output-interval pieces, so the per-output step budget applies per piece") {
  // 5 m at 300 km/h with at most 500 steps per output: one 60 ms step of the integrator failed
  // with a bare "mxstep" before; in 20 us pieces it completes.
  const auto dir = scratch("run_in");
  const auto r = run_wtsim("run " + lumped + " --progress none --set solver.run_in_distance=5 "
                           "--set solver.max_steps_per_output=500 --set solver.end_time=0.001 --overwrite -o " +
                           (dir / "o.nc").string());
  CAPTURE(r.output);
  CHECK(r.exit_code == 0);
  CHECK(r.output.find("(completed)") != std::string::npos);
  // the documented range: 200 m (2.4 s at 300 km/h) works too
  const auto far = run_wtsim("run " + lumped + " --progress none --set solver.run_in_distance=200 "
                             "--set solver.end_time=0.001 --overwrite -o " + (dir / "far.nc").string());
  CAPTURE(far.output);
  CHECK(far.exit_code == 0);
}

TEST_CASE("solver failure messages name the case keys that control them") {
  const auto dir = scratch("solver_keys");
  const auto r = run_wtsim("run " + lumped + " --progress none --set solver.max_steps_per_output=1 --overwrite -o " +
                           (dir / "o.nc").string());
  CAPTURE(r.output);
  CHECK(r.exit_code == 1);
  CHECK(r.output.find("solver.max_steps_per_output = 1") != std::string::npos);
  CHECK(r.output.find("output.rate") != std::string::npos);
  wtsim::io::NetcdfReader nc((dir / "o.nc").string());
  CHECK(nc.attribute("", "run_status").find("solver.max_steps_per_output") != std::string::npos);
}

TEST_CASE("the first-run case compiled into wtsim is cases/quickstart.toml") {
  std::ifstream in(WTSIM_SOURCE_DIR "/cases/quickstart.toml", std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto c = wtsim::io::quickstart_case();
  CHECK(c.source_text == text);
  CHECK(c.text("wheelset.model") == "flexible");
  CHECK(c.text("track.rail.section") == "solid");
  CHECK(c.text("track.support") == "discrete");
  CHECK(c.text("contact.normal") == "ekp");
  CHECK(c.text("contact.tangential") == "fastsim");
}

}  // namespace test_cli_paths
