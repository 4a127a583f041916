// `wtsim grow` end to end: bad growth input exits 2; a run killed mid-generation and resumed
// gives bitwise the same variables as an uninterrupted run; the file after a kill is readable.
#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "io/netcdf_reader.hpp"
#include "tests/cli/run_wtsim.hpp"
#include "tests/cli/small_growth_case.hpp"

namespace test_cli_grow {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

namespace fs = std::filesystem;

namespace {

fs::path work_dir() {
  const auto d = fs::path(WTSIM_BINARY_DIR) / "cli_grow";
  fs::create_directories(d);
  return d;
}

const std::string small_case = wtsim::test::small_growth_case();

std::string write_case(const std::string& name, const std::string& text) {
  const auto p = (work_dir() / name).string();
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST_CASE("wtsim grow: bad growth input is rejected with exit code 2") {
  const std::string base = small_case;
  // check_too: `wtsim check` rejects it as well (a case without traffic is not a growth case for
  // check, only for grow)
  const auto bad = [&](const std::string& name, const std::string& text, const std::string& expected,
                       bool check_too = true) {
    const auto path = write_case(name, text);
    const auto r = wtsim::test::run_wtsim("grow " + path + " --progress none --overwrite -o " +
                                          (work_dir() / (name + ".nc")).string());
    INFO(name << ": " << r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find(expected) != std::string::npos);
    if (check_too) CHECK(wtsim::test::run_wtsim("check " + path).exit_code == 2);
  };
  bad("unknown_model.toml", base + "[wear]\nmodel = \"usdf\"\n", "wear.model");
  bad("negative_coefficient.toml", base + "[wear]\nusfd.k1 = -5.3\n", "wear.usfd.k1");
  bad("bounds.toml", base + "[wear]\nusfd.bound_severe = 5.0\n", "wear.usfd.bound_severe");
  bad("zero_axles.toml", base + "[[growth.traffic]]\naxles = 0.0\n", "axles");
  bad("short_section.toml",
      std::string(small_case).replace(std::string(small_case).find("section_end = 0.25"), 18, "section_end = 0.12"),
      "patch lengths");
  bad("coarse_grid.toml", std::string(small_case).replace(std::string(small_case).find("lateral_min"), 0, "dx = 2e-3\n"),
      "growth.dx");
  bad("no_traffic.toml", std::string(small_case).substr(0, std::string(small_case).find("[[growth.traffic]]")),
      "[[growth.traffic]]", false);
  {  // traction on the flexible wheelset needs a longitudinal suspension to take the force
    std::string flexible = small_case;
    flexible.replace(flexible.find("model = \"rigid\""), 15, "model = \"flexible\"");
    flexible.insert(flexible.find("axles = 1000.0"), "torque = 1000.0\n");
    bad("flexible_traction.toml", flexible, "longitudinal_stiffness");
  }
  bad("traffic_as_table.toml",
      std::string(small_case).substr(0, std::string(small_case).find("[[growth.traffic]]")) + "[growth.traffic]\naxles = 1.0\n",
      "array of tables");
}

TEST_CASE("wtsim grow: killed mid-generation, --resume gives bitwise the same file content") {
  const auto c = write_case("resume.toml", small_case);
  const auto full = (work_dir() / "full.nc").string(), cut = (work_dir() / "cut.nc").string();
  const auto r = wtsim::test::run_wtsim("grow " + c + " --generations 3 --jobs 2 --progress none --overwrite -o " + full);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);

  fs::remove_all(cut + ".work");
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    setpgid(0, 0);  // the test kills the loop and its passages together
    const int devnull = open("/dev/null", O_WRONLY);
    dup2(devnull, 1);
    dup2(devnull, 2);
    execl(WTSIM_EXE, WTSIM_EXE, "grow", c.c_str(), "--generations", "3", "--jobs", "2", "--progress", "none",
          "--overwrite", "-o", cut.c_str(), nullptr);
    _exit(127);
  }
  // generation 2's passages have started once their logs exist: generation 1 is complete
  const auto started = fs::path(cut + ".work") / "g00002_p1.log";
  for (int i = 0; i < 6000 && !fs::exists(started); ++i) usleep(20 * 1000);
  REQUIRE(fs::exists(started));
  // kill while the passages run and the loop waits for them: the loop may still be syncing
  // generation 1 when the first logs appear (a kill inside an HDF5 write is not covered)
  usleep(1500 * 1000);
  kill(-pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  {
    const wtsim::io::NetcdfReader nc(cut);  // readable after SIGKILL, with the completed generations
    const auto done = nc.read("generation_complete");
    REQUIRE(done.size() >= 2);
    CHECK(done[0] == 1.0);
    CHECK(done[1] == 1.0);
  }
  const auto resumed =
      wtsim::test::run_wtsim("grow " + c + " --generations 3 --jobs 1 --progress none -o " + cut + " --resume " + cut);
  INFO(resumed.output);
  REQUIRE(resumed.exit_code == 0);
  {
  const wtsim::io::NetcdfReader a(full), b(cut);
  for (const char* v : {"roughness", "roughness_map", "lateral_weight", "generation_axles", "cumulative_axles",
                        "cumulative_tonnage", "mean_worn_depth", "roughness_rms", "roughness_level", "growth_rate",
                        "passage_axles", "passage_phase", "passage_worn_volume", "passage_normal_force_mean",
                        "passage_normal_force_rms", "passage_contact_losses", "generation_complete", "x", "s",
                        "wavelength", "iso3095_limit"}) {
    INFO(v);
    const auto va = a.read(v), vb = b.read(v);
    REQUIRE(va.size() == vb.size());
    CHECK(std::memcmp(va.data(), vb.data(), va.size() * sizeof(double)) == 0);  // bitwise
  }
  CHECK(a.read("generation_complete").size() == 4);  // generation 0 (initial) + 3
  // passage_wall_time is the only per-generation variable that differs (timing)
  }  // readers closed: HDF5 would refuse to open the file for writing below

  // a different case cannot resume this file
  const auto other = write_case("other.toml", std::string(small_case) + "[wear]\ncalibration = 2.0\n");
  const auto wrong = wtsim::test::run_wtsim("grow " + other + " --generations 4 --progress none -o " + cut +
                                            " --resume " + cut);
  CHECK(wrong.exit_code == 2);
  CHECK(wrong.output.find("different case") != std::string::npos);
}

TEST_CASE("wtsim grow --slurm: writes the driver job (the loop with --passages-on-slurm), option misuse exits 2") {
  // the driver path end to end on a real Slurm is tests/runner/slurm_cluster.sh (label slurm)
  const auto c = write_case("slurm.toml", small_case);
  const auto out = (work_dir() / "slurm_driver.nc").string();
  std::error_code ec;
  fs::remove_all(out + ".work", ec);
  const auto r = wtsim::test::run_wtsim("grow " + c + " -o " + out + " --generations 3 --set contact.friction_coefficient=0.3" +
                                        " --slurm --partition debug --time 00:20:00 --max-concurrent 4");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const std::string script = out + ".work/slurm/driver.sbatch";
  CHECK(r.output.find("submit with: sbatch " + script) != std::string::npos);
  std::ifstream in(script);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text.find("#SBATCH --partition=debug\n") != std::string::npos);
  CHECK(text.find("#SBATCH --cpus-per-task=1\n") != std::string::npos);
  CHECK(text.find("#SBATCH --time") == std::string::npos);  // --time is per passage, not the driver's
  CHECK(text.find(" grow " + c + " --set contact.friction_coefficient=0.3 -o " + out + " --passages-on-slurm") !=
        std::string::npos);
  CHECK(text.find("--generations 3") != std::string::npos);
  CHECK(text.find("--time 00:20:00") != std::string::npos);
  CHECK(text.find("--max-concurrent 4") != std::string::npos);
  CHECK(!fs::exists(out));  // nothing run

  const auto submit_alone = wtsim::test::run_wtsim("grow " + c + " -o " + out + " --submit");
  CHECK(submit_alone.exit_code == 2);
  CHECK(submit_alone.output.find("--submit: error: needs --slurm") != std::string::npos);
  const auto both = wtsim::test::run_wtsim("grow " + c + " -o " + out + " --slurm --passages-on-slurm");
  CHECK(both.exit_code == 2);
}

}  // namespace test_cli_grow
