// The growth file survives a SIGKILL at any point of its updates (io/growth_output.hpp: every
// change is made on a copy that is renamed over the file): a child process writes generations
// of a large record as fast as it can and is killed after delays spread over creation, writes
// and renames; after every kill the file opens, and its complete generations read back intact.
#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <string>

#include "io/growth_output.hpp"
#include "io/netcdf_reader.hpp"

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
    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      try {
        wtsim::io::GrowthOutput out(path, layout(), true);
        out.set_attribute("run_status", "running");
        for (std::size_t g = 0;; ++g) out.write(g, record(g));
      } catch (...) {
      }
      _exit(3);
    }
    usleep(useconds_t(5000 + 25000 * trial));  // 5 ms … 0.6 s: creation, attribute, writes, renames
    kill(pid, SIGKILL);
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
  }
  CHECK(killed_with_generations > 0);  // the delays reached the generation writes
}
