// The growth file survives a SIGKILL at any point of its updates (io/growth_output.hpp: every
// change is made on a shadow copy that is renamed over the file; the replaced version is the next
// shadow): a child process writes generations of a large record as fast as it can and is killed
// after delays spread over creation, writes, catch-ups of the shadow and renames; after every
// kill the file opens, its complete generations read back intact, and a resumed writer appends
// to it.
#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <string>

#include "io/growth_output.hpp"
#include "io/netcdf_reader.hpp"

namespace test_growth_output_kill {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

namespace fs = std::filesystem;

namespace {

wtsim::io::GrowthFileLayout layout() {
  wtsim::io::GrowthFileLayout l;
  for (int i = 0; i < 4000; ++i) l.x.push_back(1e-3 * i);
  for (int j = 0; j < 20; ++j) l.s.push_back(1e-3 * j);
  l.wavelength = {0.01, 0.02};
  l.iso3095_limit = {0.0, 1.0};
  l.passage_labels = {"p1"};
  l.variables = {{"roughness_map", "m", "r(X, s)", {"x", "s"}}, {"cumulative_axles", "1", "axles", {}}};
  return l;
}

// generation g: roughness_map = g + 1e-6 k (k the cell index), cumulative_axles = g
wtsim::io::GenerationRecord record(std::size_t g) {
  wtsim::io::GenerationRecord r;
  auto& map = r["roughness_map"];
  for (std::size_t k = 0; k < 4000 * 20; ++k) map.push_back(double(g) + 1e-6 * double(k));
  r["cumulative_axles"] = {double(g)};
  return r;
}

}  // namespace

TEST_CASE("growth file: readable with every complete generation intact after a SIGKILL at any point") {
  const auto dir = fs::path(WTSIM_BINARY_DIR) / "growth_output_kill";
  fs::create_directories(dir);
  const std::string path = (dir / "growth.nc").string();
  int killed_with_generations = 0;
  for (int trial = 0; trial < 24; ++trial) {
    fs::remove(path);
    fs::remove(path + ".partial");
    fs::remove(path + ".previous");
    int progress[2];
    REQUIRE(pipe(progress) == 0);
    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      close(progress[0]);
      try {
        wtsim::io::GrowthOutput out(path, layout(), true);
        out.set_attribute("run_status", "running");
        for (std::size_t g = 0;; ++g) {
          out.write(g, record(g));
          if (write(progress[1], "g", 1) != 1) break;  // one byte per completed generation
        }
      } catch (...) {
      }
      _exit(3);
    }
    close(progress[1]);
    // kill after trial % 4 completed generations (0: during the creation) plus a delay spread
    // over an update (0 … 23 × 4 ms): creation, attribute, writes, catch-ups of the shadow and
    // renames, whatever the machine's load
    char byte = 0;
    for (int g = 0; g < trial % 4; ++g) REQUIRE(read(progress[0], &byte, 1) == 1);
    usleep(useconds_t(4000 * trial));
    kill(pid, SIGKILL);
    close(progress[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    INFO("trial " << trial);
    CHECK(WIFSIGNALED(status));  // the child never ends by itself: it was killed mid-work
    if (!fs::exists(path)) continue;  // killed before the created file was renamed into place
    // the file itself opens (an interrupted creation or update is only ever the .partial copy)
    {
      const wtsim::io::NetcdfReader nc(path);
      const auto done = nc.read("generation_complete");
      const auto axles = nc.read("cumulative_axles");
      const auto map = nc.read("roughness_map");
      std::size_t complete = 0;
      while (complete < done.size() && done[complete] == 1.0) ++complete;
      for (std::size_t g = 0; g < complete; ++g) {
        CHECK(axles[g] == double(g));
        CHECK(map[g * 80000 + 12345] == double(g) + 1e-6 * 12345.0);
      }
      if (complete > 0) ++killed_with_generations;
    }
    // a resumed writer (its first update copies the file: the shadow a killed process left is not
    // trusted) appends two more generations, the second on the kept shadow: all read back intact
    {
      std::size_t complete = 0;
      {
        wtsim::io::GrowthOutput out(path, layout());
        complete = out.completed_generations();
        out.write(complete, record(complete));
        out.write(complete + 1, record(complete + 1));
        out.set_attribute("run_status", "completed");
      }
      CHECK_FALSE(fs::exists(path + ".partial"));  // a clean end removes the shadow
      const wtsim::io::NetcdfReader nc(path);
      const auto done = nc.read("generation_complete");
      const auto axles = nc.read("cumulative_axles");
      const auto map = nc.read("roughness_map");
      REQUIRE(done.size() == complete + 2);
      for (std::size_t g = 0; g < complete + 2; ++g) {
        CHECK(done[g] == 1.0);
        CHECK(axles[g] == double(g));
        CHECK(map[g * 80000 + 12345] == double(g) + 1e-6 * 12345.0);
      }
      CHECK(nc.attribute("", "run_status") == "completed");
    }
  }
  CHECK(killed_with_generations > 0);  // the delays reached the generation writes
}

}  // namespace test_growth_output_kill
