// `wtsim sweep` end to end on 6 short lumped members: plan, run on the local pool (resume,
// failure listing, rerun), collect, provenance, and the bad-input exit codes.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "io/netcdf_reader.hpp"
#include "tests/cli/run_wtsim.hpp"

namespace test_cli_sweep {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

namespace fs = std::filesystem;
using wtsim::test::run_wtsim;

namespace {
const std::string sweep_file = std::string(WTSIM_SOURCE_DIR) + "/tests/data/sweeps/lumped_speeds.sweep.toml";

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("wtsim_cli_sweep_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

double rms(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v * v;
  return std::sqrt(s / double(x.size()));
}
}  // namespace

TEST_CASE("wtsim sweep: plan, run --jobs 2, resume, collect, provenance") {
  const auto dir = fresh_dir("run");
  const std::string d = " --dir " + (dir / "sw").string();

  const auto plan = run_wtsim("sweep plan " + sweep_file + d + " -o " + (dir / "manifest.json").string());
  INFO(plan.output);
  REQUIRE(plan.exit_code == 0);
  CHECK(plan.output.find("6 members (6 cases, grid)") != std::string::npos);
  CHECK(plan.output.find("estimated run time:") != std::string::npos);
  CHECK(plan.output.find("estimated disk size:") != std::string::npos);
  CHECK(fs::exists(dir / "manifest.json"));
  CHECK(!fs::exists(dir / "sw"));  // plan runs and writes nothing else

  const auto run = run_wtsim("sweep run " + sweep_file + d + " --jobs 2");
  INFO(run.output);
  REQUIRE(run.exit_code == 0);
  CHECK(run.output.find("[6/6]") != std::string::npos);
  CHECK(run.output.find("6 completed now, 0 failed") != std::string::npos);
  for (int i = 0; i < 6; ++i) CHECK(fs::exists(dir / "sw/members" / ("member_00000" + std::to_string(i) + ".nc")));

  // resumable: complete members are skipped, a damaged one is rerun
  const auto again = run_wtsim("sweep run " + sweep_file + d + " --jobs 2");
  CHECK(again.exit_code == 0);
  CHECK(again.output.find("6 complete (skipped), 0 to run") != std::string::npos);
  std::ofstream(dir / "sw/members/member_000004.nc") << "not a netcdf file";
  const auto repair = run_wtsim("sweep run " + sweep_file + d + " --jobs 2");
  CHECK(repair.exit_code == 0);
  CHECK(repair.output.find("5 complete (skipped), 1 to run") != std::string::npos);

  // provenance of a member
  {
    const wtsim::io::NetcdfReader nc((dir / "sw/members/member_000003.nc").string());
    CHECK(nc.attribute("", "run_status") == "completed");
    CHECK(nc.attribute("", "sweep_member_index") == "3");
    CHECK(nc.attribute("", "sweep_sha256").size() == 64);
    CHECK(nc.attribute("", "sweep_member_values") == "speed = 60.0, pad_stiffness = 5e+08");
    CHECK(nc.attribute("", "case_toml").find("vertical_stiffness = 5e+08") != std::string::npos);
    CHECK(nc.attribute("", "case_sha256").size() == 64);
    CHECK(!nc.attribute("", "wtsim_version").empty());
    CHECK(nc.attribute("", "library_versions").find("netCDF") != std::string::npos);
    CHECK(!nc.attribute("", "git_commit").empty());
  }

  const std::string out = (dir / "sweep.nc").string();
  const auto col = run_wtsim("sweep collect " + sweep_file + d + " -o " + out + " --time-series");
  INFO(col.output);
  REQUIRE(col.exit_code == 0);
  CHECK(col.output.find("collected 6 of 6 members") != std::string::npos);
  const wtsim::io::NetcdfReader nc(out);
  CHECK(nc.read("speed") == std::vector<double>{40.0, 60.0, 80.0});
  CHECK(nc.read("pad_stiffness") == std::vector<double>{2e8, 5e8});
  CHECK(nc.dimension_length("case") == 6);
  CHECK(nc.dimension_names("normal_contact_force_rms") == std::vector<std::string>{"speed", "pad_stiffness"});
  CHECK(nc.dimension_names("normal_contact_force_band_level") ==
        std::vector<std::string>{"speed", "pad_stiffness", "band"});
  // the collected summary is the member's own rms (member 3 = speed 60, pad 5e8)
  const wtsim::io::NetcdfReader member((dir / "sw/members/member_000003.nc").string());
  const double own = rms(member.read("normal_contact_force"));
  CHECK(nc.read("normal_contact_force_rms")[3] == doctest::Approx(own).epsilon(1e-12));
  CHECK(nc.read("normal_contact_force")[3 * member.read("time").size()] == member.read("normal_contact_force")[0]);
  CHECK(nc.read_strings("case_status") == std::vector<std::string>(6, "completed"));
  CHECK(nc.read("case_speed") == std::vector<double>{40, 40, 60, 60, 80, 80});
  // the static load is removed by the band analysis; a 60 m/s member must have finite levels
  for (double v : nc.read("normal_contact_force_band_level")) CHECK(std::isfinite(v));
}

TEST_CASE("wtsim sweep: a failing member is listed with its message, exit 1, and a rerun completes it") {
  const auto dir = fresh_dir("fail");
  const std::string d = " --dir " + (dir / "sw").string();
  fs::create_directories(dir / "sw/members/member_000002.nc");  // the member cannot write its file
  const auto run = run_wtsim("sweep run " + sweep_file + d + " --jobs 2");
  INFO(run.output);
  CHECK(run.exit_code == 1);
  CHECK(run.output.find("5 completed now, 1 failed") != std::string::npos);
  CHECK(run.output.find("member 2 (speed = 60.0, pad_stiffness = 2e+08)") != std::string::npos);
  CHECK(run.output.find("exit code 2") != std::string::npos);  // the member refuses a directory as its output (input error)
  // collect reports the missing member and still writes the others
  const auto col = run_wtsim("sweep collect " + sweep_file + d + " -o " + (dir / "partial.nc").string());
  CHECK(col.exit_code == 0);
  CHECK(col.output.find("collected 5 of 6 members") != std::string::npos);
  fs::remove_all(dir / "sw/members/member_000002.nc");
  const auto rerun = run_wtsim("sweep run " + sweep_file + d + " --jobs 2");
  CHECK(rerun.exit_code == 0);
  CHECK(rerun.output.find("5 complete (skipped), 1 to run") != std::string::npos);
}

TEST_CASE("wtsim sweep: bad input exits 2 and runs nothing") {
  const auto dir = fresh_dir("bad");
  SUBCASE("only member 7 breaks a model-level constraint (checked like wtsim check, every member)") {
    // in range key by key, but the lumped track carries Hertz contact only (io::build_model),
    // and member 7 alone asks for EKP: the plan must name member 7, its values and the key
    const fs::path bad = dir / "member7.sweep.toml";
    std::ofstream(bad) << "[sweep]\nbase = \"" << WTSIM_SOURCE_DIR << "/cases/lumped_quickstart.toml\"\nmode = \"zip\"\n"
                       << "[sweep.set]\nsolver.end_time = 0.002\n"
                       << "[[sweep.axis]]\nkey = \"wheelset.speed\"\nstart = 20.0\nstop = 65.0\nnum = 10\n"
                       << "[[sweep.axis]]\nkey = \"contact.normal\"\nvalues = [\"hertz\", \"hertz\", \"hertz\", "
                       << "\"hertz\", \"hertz\", \"hertz\", \"hertz\", \"ekp\", \"hertz\", \"hertz\"]\n";
    const fs::path out = dir / "member7";
    for (const std::string cmd : {"plan", "run", "slurm"}) {
      CAPTURE(cmd);
      const auto r = run_wtsim("sweep " + cmd + " " + bad.string() + " --dir " + out.string() +
                                (cmd == "plan" ? " --no-calibrate" : ""));
      CHECK(r.exit_code == 2);
      CHECK(r.output.find("member 7 (axis 'wheelset.speed' = 55.0, axis 'contact.normal' = \"ekp\")") !=
            std::string::npos);
      CHECK(r.output.find("contact.normal") != std::string::npos);
      CHECK(r.output.find("1 of 10 members invalid") != std::string::npos);
      CHECK(r.output.find("member 6") == std::string::npos);
      CHECK(!fs::exists(out));  // no manifest, no member file, no script
    }
  }
  SUBCASE("manifest no longer matches the sweep file") {
    const fs::path copy = dir / "s.sweep.toml";
    std::string text;
    {
      std::ifstream in(sweep_file);
      text.assign(std::istreambuf_iterator<char>(in), {});
    }
    const std::string base = "base = \"" + std::string(WTSIM_SOURCE_DIR) + "/cases/lumped_quickstart.toml\"";
    text.replace(text.find("base = "), text.find('\n', text.find("base = ")) - text.find("base = "), base);
    std::ofstream(copy) << text;
    const std::string d = " --dir " + (dir / "sw").string();
    REQUIRE(run_wtsim("sweep run " + copy.string() + d + " --jobs 2").exit_code == 0);
    const auto before = fs::last_write_time(dir / "sw/members/member_000000.nc");
    std::ofstream(copy, std::ios::app) << "# edited\n";
    const auto r = run_wtsim("sweep run " + copy.string() + d + " --jobs 2");
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("manifest does not match the sweep file") != std::string::npos);
    CHECK(fs::last_write_time(dir / "sw/members/member_000000.nc") == before);
    CHECK(run_wtsim("sweep collect " + copy.string() + d + " -o " + (dir / "x.nc").string()).exit_code == 2);
    CHECK(!fs::exists(dir / "x.nc"));
    // --replan accepts the edited file; nothing needs rerunning (same member cases)
    const auto re = run_wtsim("sweep run " + copy.string() + d + " --jobs 2 --replan");
    CHECK(re.exit_code == 0);
    CHECK(re.output.find("6 complete (skipped)") != std::string::npos);
  }
  SUBCASE("output directory cannot be written") {
    const auto r = run_wtsim("sweep run " + sweep_file + " --dir /proc/wtsim_sweep --jobs 1");
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("cannot be created or written") != std::string::npos);
    const auto c = run_wtsim("sweep collect " + sweep_file + " --dir " + dir.string() + " -o /proc/x/sweep.nc");
    CHECK(c.exit_code == 2);
  }
  SUBCASE("task index out of range, missing manifest") {
    REQUIRE(run_wtsim("sweep plan " + sweep_file + " --no-calibrate --dir " + dir.string() + " -o " +
                      (dir / "m.json").string())
                .exit_code == 0);
    const auto r = run_wtsim("sweep task " + (dir / "m.json").string() + " --index 6");
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("has 6 members (index 0 … 5)") != std::string::npos);
    CHECK(run_wtsim("sweep task " + (dir / "none.json").string() + " --index 0").exit_code == 2);
  }
  SUBCASE("too many members without --force") {
    const fs::path big = dir / "big.sweep.toml";
    std::ofstream(big) << "[sweep]\nbase = \"" << WTSIM_SOURCE_DIR << "/cases/lumped_quickstart.toml\"\n"
                       << "[[sweep.axis]]\nkey = \"wheelset.speed\"\nstart = 10.0\nstop = 80.0\nnum = 400\n"
                       << "[[sweep.axis]]\nkey = \"track.pad.vertical_stiffness\"\nstart = 1e8\nstop = 1e9\nnum = 300\n";
    const auto r = run_wtsim("sweep plan " + big.string() + " --dir " + dir.string());
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("120000 members, more than 100000; pass --force") != std::string::npos);
  }
}

}  // namespace test_cli_sweep
