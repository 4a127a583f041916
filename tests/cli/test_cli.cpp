// The wtsim executable as scripts use it: exit codes (0 ok, 1 run failure, 2 invalid input),
// the default case end to end, and SIGTERM stopping a run with a flagged file.
#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <csignal>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <string>

#include "io/netcdf_reader.hpp"
#include "tests/cli/run_wtsim.hpp"

namespace test_cli {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

namespace {
using Result = wtsim::test::CommandResult;
Result run(const std::string& args) { return wtsim::test::run_wtsim(args); }
std::string out_path(const std::string& name) {
  return (std::filesystem::path(WTSIM_BINARY_DIR) / ("cli_" + name + ".nc")).string();
}
}  // namespace

TEST_CASE("wtsim run with no case runs the built-in quickstart case: the real model, with a physics summary") {
  // cases/quickstart.toml compiled in: flexible wheelset, SAFE rails on discrete supports, EKP +
  // FASTSIM, random roughness. 20 ms here (three sleeper bays) instead of its 50 ms.
  setenv("WTSIM_CACHE_DIR", WTSIM_BINARY_DIR "/modal_cache", 0);
  const auto path = out_path("default");
  const auto r = run("run -o " + path + " --overwrite --progress none --set solver.end_time=0.02");
  CAPTURE(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK(r.output.find("(completed)") != std::string::npos);
  CHECK(r.output.find("nst=") != std::string::npos);  // solver statistics at the end
  CHECK(r.output.find("sleeper passing V/a = 138.9 Hz") != std::string::npos);
  CHECK(r.output.find("pinned-pinned range") != std::string::npos);
  CHECK(r.output.find("plot:") != std::string::npos);
  wtsim::io::NetcdfReader nc(path);
  CHECK(nc.attribute("", "run_status") == "completed");
  CHECK(nc.attribute("", "case_file") == "(built-in cases/quickstart.toml)");
  CHECK(nc.dimension_length("time") == 1001);  // 0.02 s at 50 kHz, both ends included
  const auto f = nc.read("normal_contact_force");  // (time, wheel)
  double mean = 0.0;
  for (double v : f) mean += v / double(f.size());
  // the mean wheel load is the static one, P = 120 kN axle load / 2, up to the dynamic part
  CHECK(mean == doctest::Approx(60e3).epsilon(0.05));
  CHECK(nc.attribute("", "model").find("flexible") != std::string::npos);
  CHECK(nc.attribute("", "case_sha256").size() == 64);
}

TEST_CASE("exit codes: invalid input 2, existing output without --overwrite 1, help 0") {
  CHECK(run("check " WTSIM_SOURCE_DIR "/tests/data/bad-unknown-key.toml").exit_code == 2);
  const auto bad = run("run --set wheelset.speed=-5 --progress none -o " + out_path("bad"));
  CHECK(bad.exit_code == 2);
  CHECK(bad.output.find("wheelset.speed = -5.0 is out of range") != std::string::npos);
  CHECK(run("run --no-such-flag").exit_code == 2);
  CHECK(run("--help").exit_code == 0);
  CHECK(run("version --json").output.find("\"git_commit\"") != std::string::npos);
  const auto path = out_path("exists");
  const std::string lumped = WTSIM_SOURCE_DIR "/cases/lumped_quickstart.toml";
  REQUIRE(run("run " + lumped + " --progress none --set solver.end_time=0.001 --overwrite -o " + path).exit_code == 0);
  const auto again = run("run " + lumped + " --progress none --set solver.end_time=0.001 -o " + path);
  CHECK(again.exit_code == 1);
  CHECK(again.output.find("output file exists") != std::string::npos);
}

TEST_CASE("wtsim config --template is a complete case that wtsim check accepts") {
  const auto t = run("config --template");
  REQUIRE(t.exit_code == 0);
  const auto path = (std::filesystem::path(WTSIM_BINARY_DIR) / "cli_template.toml").string();
  FILE* f = std::fopen(path.c_str(), "w");
  std::fputs(t.output.c_str(), f);
  std::fclose(f);
  const auto c = run("check " + path + " --json");
  CHECK(c.exit_code == 0);
  CHECK(c.output.find("\"implicit_nnz\"") != std::string::npos);
}

TEST_CASE("SIGTERM stops a run cleanly: file flagged interrupted, non-zero exit") {
  const auto path = out_path("sigterm");
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    const int devnull = open("/dev/null", O_WRONLY);
    dup2(devnull, 1);
    dup2(devnull, 2);
    execl(WTSIM_EXE, WTSIM_EXE, "run", WTSIM_SOURCE_DIR "/cases/lumped_quickstart.toml", "--progress", "none", "--overwrite", "-o", path.c_str(), "--set",
          "solver.end_time=1000", "--set", "excitation.type=sinusoid", nullptr);
    _exit(127);
  }
  usleep(1500 * 1000);  // let it start writing
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 1);
  wtsim::io::NetcdfReader nc(path);
  CHECK(nc.attribute("", "run_status") == "interrupted");
  CHECK(nc.dimension_length("time") > 0);
}

}  // namespace test_cli
