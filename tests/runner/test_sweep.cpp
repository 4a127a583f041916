// Sweep files, member expansion and validation, manifest round trip, Slurm array scripts.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "io/input_error.hpp"
#include "runner/slurm_array.hpp"
#include "runner/slurm_task_runner.hpp"
#include "runner/sweep_collect.hpp"
#include "runner/sweep_file.hpp"
#include "runner/sweep_manifest.hpp"

namespace test_sweep {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

namespace fs = std::filesystem;
using namespace wtsim;
using namespace wtsim::runner;

namespace {
fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("wtsim_sweep_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// A sweep file on the lumped quickstart case (sinusoid) or the random lumped case.
std::string write_sweep(const fs::path& dir, const std::string& body, const std::string& base = "lumped_quickstart.toml") {
  const fs::path p = dir / "test.sweep.toml";
  std::ofstream(p) << "[sweep]\nbase = \"" << (fs::path(WTSIM_SOURCE_DIR) / "cases" / base).string() << "\"\n" << body;
  return p.string();
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST_CASE("sweep file: grid expansion is row-major, realisation fastest, overrides in order") {
  const auto dir = fresh_dir("grid");
  const auto path = write_sweep(dir, R"(
seeds = 2
seed_start = 7
[sweep.set]
solver.end_time = 0.01
[[sweep.axis]]
key = "wheelset.speed"
values = [40, 60.5]
[[sweep.axis]]
key = "track.pad.vertical_stiffness"
name = "pad"
start = 1e8
stop = 1e9
num = 3
spacing = "log"
)",
                                "lumped_random_iso3095.toml");
  const auto s = load_sweep(path);
  CHECK(s.name == "test");
  CHECK(s.axes.size() == 2);
  CHECK(s.axes[0].name == "speed");
  CHECK(std::get<double>(s.axes[0].values[0]) == 40.0);  // integer written for a real key
  CHECK(std::get<double>(s.axes[1].values[1]) == doctest::Approx(std::sqrt(1e8 * 1e9)).epsilon(1e-12));
  CHECK(std::get<double>(s.axes[1].values[2]) == 1e9);  // end points exact
  CHECK(s.member_count() == 2 * 3 * 2);
  const auto members = expand_sweep(s, (dir / "out").string(), false);
  REQUIRE(members.size() == 12);
  // member 5 = speed index 0, pad index 2, realisation 1
  CHECK(std::get<double>(members[5].values[0]) == 40.0);
  CHECK(std::get<double>(members[5].values[1]) == 1e9);
  CHECK(members[5].seed == 8);
  CHECK(members[5].overrides.front() == "solver.end_time=0.01");
  CHECK(members[5].overrides.back() == "excitation.random.seed=8");
  CHECK(members[6].realization == 0);
  CHECK(std::get<double>(members[6].values[0]) == 60.5);
  // every member a different case, outputs named by index
  for (std::size_t i = 1; i < members.size(); ++i) CHECK(members[i].case_sha256 != members[i - 1].case_sha256);
  CHECK(fs::path(members[11].output_path).filename() == "member_000011.nc");
  CHECK(members[0].simulated_time == doctest::Approx(0.01 + 2.0 / 40.0));
}

TEST_CASE("sweep file: zip pairs axes, the case hash equals that of the same case file") {
  const auto dir = fresh_dir("zip");
  const auto path = write_sweep(dir, R"(
mode = "zip"
[[sweep.axis]]
key = "wheelset.speed"
values = [40.0, 60.0, 80.0]
[[sweep.axis]]
key = "excitation.sinusoid.wavelength"
values = [0.04, 0.06, 0.08]
)");
  const auto s = load_sweep(path);
  const auto members = expand_sweep(s, dir.string(), false);
  REQUIRE(members.size() == 3);
  CHECK(std::get<double>(members[2].values[1]) == 0.08);
  const auto direct = io::load_case((fs::path(WTSIM_SOURCE_DIR) / "cases/lumped_quickstart.toml").string(),
                                    {"wheelset.speed=80.0", "excitation.sinusoid.wavelength=0.08"});
  CHECK(members[2].case_sha256 == direct.sha256());
}

TEST_CASE("sweep file: bad input is reported with file, line, key, value and range") {
  const auto dir = fresh_dir("bad");
  SUBCASE("unknown key in [sweep] and unknown case key with a suggestion") {
    const auto e = error_of([&] {
      load_sweep(write_sweep(dir, "mdoe = \"grid\"\n[[sweep.axis]]\nkey = \"wheelset.sped\"\nvalues = [1.0]\n"));
    });
    CHECK(e.find("test.sweep.toml:3:1: error: unknown key 'mdoe'") != std::string::npos);
    CHECK(e.find("unknown case key 'wheelset.sped' (did you mean 'wheelset.speed'?)") != std::string::npos);
  }
  SUBCASE("empty axis") {
    const auto e = error_of([&] { load_sweep(write_sweep(dir, "[[sweep.axis]]\nkey = \"wheelset.speed\"\nvalues = []\n")); });
    CHECK(e.find("values is empty") != std::string::npos);
  }
  SUBCASE("zip axes of different lengths") {
    const auto e = error_of([&] {
      load_sweep(write_sweep(dir, "mode = \"zip\"\n[[sweep.axis]]\nkey = \"wheelset.speed\"\nvalues = [40.0, 50.0]\n"
                                  "[[sweep.axis]]\nkey = \"excitation.sinusoid.wavelength\"\nvalues = [0.04]\n"));
    });
    CHECK(e.find("zip axes need equal lengths: 'excitation.sinusoid.wavelength' has 1 values, 'wheelset.speed' has 2") !=
          std::string::npos);
  }
  SUBCASE("wrong value type names the axis, the key's type, range and unit") {
    const auto e = error_of([&] {
      load_sweep(write_sweep(dir, "[[sweep.axis]]\nkey = \"wheelset.speed\"\nvalues = [40.0, \"fast\"]\n"));
    });
    CHECK(e.find("test.sweep.toml:5:") != std::string::npos);
    CHECK(e.find("axis 1 (wheelset.speed): value 'fast': expected number in (0, 150] m s-1") != std::string::npos);
    CHECK(e.find("m s-1") != std::string::npos);
  }
  SUBCASE("an out-of-range value is caught at plan time naming member and axis") {
    const auto s = load_sweep(write_sweep(dir, "[[sweep.axis]]\nkey = \"wheelset.speed\"\nvalues = [40.0, 200.0]\n"));
    const auto e = error_of([&] { expand_sweep(s, dir.string(), false); });
    CHECK(e.find("member 1 (axis 'wheelset.speed' = 200.0)") != std::string::npos);
    CHECK(e.find("out of range") != std::string::npos);
    CHECK(e.find("1 of 2 members invalid") != std::string::npos);
  }
  SUBCASE("seeds need random roughness") {
    const auto s = load_sweep(write_sweep(dir, "seeds = 3\n"));
    const auto e = error_of([&] { expand_sweep(s, dir.string(), false); });
    CHECK(e.find("needs excitation.type = \"random\"") != std::string::npos);
  }
  SUBCASE("more than 100000 members need --force") {
    const auto s = load_sweep(write_sweep(
        dir, "[[sweep.axis]]\nkey = \"wheelset.speed\"\nstart = 10.0\nstop = 80.0\nnum = 1000\n"
             "[[sweep.axis]]\nkey = \"excitation.sinusoid.wavelength\"\nstart = 0.02\nstop = 0.2\nnum = 101\n"));
    CHECK(s.member_count() == 101000);
    const auto e = error_of([&] { expand_sweep(s, dir.string(), false); });
    CHECK(e.find("101000 members, more than 100000; pass --force") != std::string::npos);
  }
  SUBCASE("nothing to sweep, missing base") {
    const fs::path p = dir / "nobase.sweep.toml";
    std::ofstream(p) << "[sweep]\nmode = \"grid\"\n";
    const auto e = error_of([&] { load_sweep(p.string()); });
    CHECK(e.find("base = \"CASE.toml\" is required") != std::string::npos);
    CHECK(e.find("nothing to sweep") != std::string::npos);
  }
}

TEST_CASE("sweep manifest: round trip and mismatch detection") {
  const auto dir = fresh_dir("manifest");
  const auto path = write_sweep(dir, "[[sweep.axis]]\nkey = \"wheelset.speed\"\nvalues = [40, 60]\n"
                                     "[[sweep.axis]]\nkey = \"contact.normal\"\nvalues = [\"hertz\"]\n");
  const auto s = load_sweep(path);
  const auto m = make_manifest(s, expand_sweep(s, dir.string(), false), dir.string());
  write_manifest(m, (dir / "manifest.json").string());
  const auto back = read_manifest((dir / "manifest.json").string());
  REQUIRE(back.members.size() == 2);
  CHECK(std::get<double>(back.members[0].values[0]) == 40.0);  // integer in JSON, real key
  CHECK(std::get<std::string>(back.members[1].values[1]) == "hertz");
  CHECK(back.members[1].case_sha256 == m.members[1].case_sha256);
  CHECK(back.members[1].overrides == m.members[1].overrides);
  CHECK_NOTHROW(check_manifest_matches(back, m, "manifest.json"));
  auto changed = m;
  changed.sweep_sha256 = "0000";
  CHECK(error_of([&] { check_manifest_matches(back, changed, "manifest.json"); }).find("sweep file changed") !=
        std::string::npos);
  changed = m;
  changed.members[1].case_sha256 = "1111";
  CHECK(error_of([&] { check_manifest_matches(back, changed, "manifest.json"); }).find("member 1") != std::string::npos);
  CHECK(error_of([&] { write_manifest(m, "/proc/wtsim_no/manifest.json"); }).find("cannot write the manifest") !=
        std::string::npos);
}

TEST_CASE("slurm array scripts: chunks below MaxArraySize, throttle, requeue, signal, index offset") {
  const auto dir = fresh_dir("slurm");
  SlurmOptions o;
  o.job_name = "sw";
  o.max_array_size = 4;  // indices 0..3 allowed → chunks of 3
  o.max_concurrent = 2;
  o.partition = "debug";
  o.time_limit = "00:10:00";
  o.memory = "1G";
  o.log_dir = (dir / "logs").string();
  const auto scripts = write_array_scripts(o, 7, "wtsim sweep task m.json --index {index}", (dir / "members").string());
  REQUIRE(scripts.size() == 3);
  CHECK(scripts[2].first == 6);
  CHECK(scripts[2].count == 1);
  const auto first = read(scripts[0].path), last = read(scripts[2].path);
  CHECK(first.find("#SBATCH --array=0-2%2\n") != std::string::npos);
  CHECK(first.find("#SBATCH --requeue\n") != std::string::npos);
  CHECK(first.find("#SBATCH --signal=B:TERM@120\n") != std::string::npos);
  CHECK(first.find("#SBATCH --partition=debug\n#SBATCH --time=00:10:00\n") != std::string::npos);
  CHECK(first.find("#SBATCH --mem=1G\n") != std::string::npos);
  CHECK(first.find("exec wtsim sweep task m.json --index $SLURM_ARRAY_TASK_ID\n") != std::string::npos);
  CHECK(last.find("#SBATCH --array=0-0%2\n") != std::string::npos);
  CHECK(last.find("--index $((SLURM_ARRAY_TASK_ID + 6))\n") != std::string::npos);

  // a generic task list (e.g. the passages of a growth generation): line i+1 runs as task i
  const auto list = write_task_list_scripts(o, {{"/bin/echo", "a b"}, {"/bin/echo", "it's"}}, (dir / "grow").string());
  REQUIRE(list.size() == 1);
  CHECK(read((dir / "grow.tasks").string()) == "/bin/echo 'a b'\n/bin/echo 'it'\\''s'\n");
  // run the script's command line as Slurm would, for task 1
  const std::string text = read(list[0].path);
  const std::string exec_line = text.substr(text.find("exec "));
  const std::string cmd = "SLURM_ARRAY_TASK_ID=1 bash -c " + shell_quote(exec_line);
  FILE* p = popen(cmd.c_str(), "r");
  char buf[64] = {};
  const std::size_t n = fread(buf, 1, sizeof buf - 1, p);
  pclose(p);
  CHECK(std::string(buf, n) == "it's\n");

  // with per-task logs (as the local pool): the task's stdout goes to its log, not to Slurm's
  const std::string log = (dir / "task1.log").string();
  const auto logged = write_task_list_scripts(o, {{"/bin/echo", "a"}, {"/bin/echo", "it's"}}, (dir / "logged").string(),
                                              {"", log});
  const std::string logged_text = read(logged[0].path);
  const std::string logged_cmd = "SLURM_ARRAY_TASK_ID=1 bash -c " + shell_quote(logged_text.substr(logged_text.find("exec ")));
  CHECK(std::system(logged_cmd.c_str()) == 0);
  CHECK(read(log) == "it's\n");
}

TEST_CASE("slurm task runner: finished array tasks from scontrol show job -o") {
  // one line per array task once it started; pending tasks as one range record; other jobs ignored
  const std::string out =
      "JobId=13 ArrayJobId=12 ArrayTaskId=1 JobName=g-passages UserId=root(0) JobState=COMPLETED Reason=None "
      "Requeue=1 Restarts=0 BatchFlag=1 ExitCode=0:0 RunTime=00:01:05 TimeLimit=00:05:00\n"
      "JobId=14 ArrayJobId=12 ArrayTaskId=0 JobName=g-passages JobState=FAILED Reason=NonZeroExitCode "
      "ExitCode=2:0 RunTime=1-00:00:03\n"
      "JobId=15 ArrayJobId=12 ArrayTaskId=4 JobName=g-passages JobState=CANCELLED ExitCode=0:15 RunTime=00:00:01\n"
      "JobId=16 ArrayJobId=12 ArrayTaskId=5 JobName=g-passages JobState=RUNNING ExitCode=0:0 RunTime=00:00:09\n"
      "JobId=12 ArrayJobId=12 ArrayTaskId=6-9%2 JobName=g-passages JobState=PENDING ExitCode=0:0 RunTime=00:00:00\n"
      "JobId=21 ArrayJobId=20 ArrayTaskId=1 JobName=other JobState=COMPLETED ExitCode=0:0 RunTime=00:00:01\n";
  const auto tasks = parse_finished_array_tasks(out, "12");
  REQUIRE(tasks.size() == 3);
  CHECK(tasks[0].first == 1);
  CHECK(tasks[0].second.state == "COMPLETED");
  CHECK(tasks[0].second.exit_code == 0);
  CHECK(tasks[0].second.run_time == 65.0);
  CHECK(tasks[1].first == 0);
  CHECK(tasks[1].second.exit_code == 2);
  CHECK(tasks[1].second.run_time == 86403.0);
  CHECK(tasks[2].first == 4);
  CHECK(tasks[2].second.signal == 15);
}

TEST_CASE("collect: contact-loss counts from the event_counts attribute") {
  const std::string ev = "left wheel: contact loss: 3; left wheel: contact regain: 3; right wheel: contact loss: 12";
  CHECK(count_events(ev, "contact loss", "left wheel") == 3);
  CHECK(count_events(ev, "contact loss", "right wheel") == 12);
  CHECK(count_events(ev, "contact loss") == 15);
  CHECK(count_events("contact loss: 2; contact regain: 2", "contact loss") == 2);
  CHECK(count_events("none", "contact loss") == 0);
}

}  // namespace test_sweep
