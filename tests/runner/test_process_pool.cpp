#include <doctest/doctest.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <chrono>
#include <filesystem>
#include <fstream>

#include "runner/process_pool.hpp"

namespace test_process_pool {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

namespace fs = std::filesystem;
using namespace wtsim::runner;

namespace {
ProcessTask shell_task(const std::string& label, const std::string& script, const fs::path& dir) {
  return {label, {"/bin/sh", "-c", script}, (dir / (label + ".log")).string()};
}
fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("wtsim_pool_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST_CASE("process pool: exit codes, signals and log tails come back per task") {
  const auto dir = fresh_dir("codes");
  std::vector<ProcessTask> tasks = {
      shell_task("ok", "echo fine; exit 0", dir),
      shell_task("fails", "echo first line; echo 'member failed: bad thing' >&2; exit 3", dir),
      shell_task("killed", "kill -9 $$", dir),
      {"missing", {"/nonexistent/wtsim"}, (dir / "missing.log").string()},
  };
  std::vector<std::size_t> order;
  const auto out = run_process_pool(tasks, 2, [&](std::size_t i, const ProcessOutcome&) { order.push_back(i); });
  REQUIRE(out.size() == 4);
  CHECK(out[0].succeeded());
  CHECK(out[1].exit_code == 3);
  CHECK(out[1].message.find("member failed: bad thing") != std::string::npos);
  CHECK(out[2].signal == 9);
  CHECK_FALSE(out[3].succeeded());
  CHECK(out[3].exit_code == 127);
  CHECK(out[3].message.find("cannot execute") != std::string::npos);
  CHECK(order.size() == 4);
  fs::remove_all(dir);
}

TEST_CASE("process pool: never more than `jobs` tasks at once") {
  // Each task appends +1 when it starts and -1 when it ends to one shared file (O_APPEND lines
  // are atomic); the running maximum of the prefix sums is the observed concurrency.
  const auto dir = fresh_dir("jobs");
  const auto trace = (dir / "trace").string();
  std::vector<ProcessTask> tasks;
  for (int i = 0; i < 6; ++i)
    tasks.push_back(shell_task("t" + std::to_string(i), "echo 1 >> " + trace + "; sleep 0.15; echo -1 >> " + trace, dir));
  const auto out = run_process_pool(tasks, 2);
  for (const auto& o : out) CHECK(o.succeeded());
  std::ifstream in(trace);
  int level = 0, peak = 0, lines = 0;
  for (int d; in >> d; ++lines) peak = std::max(peak, level += d);
  CHECK(lines == 12);
  CHECK(peak == 2);
  fs::remove_all(dir);
}

TEST_CASE("process pool: a stop request terminates running tasks and starts no new ones") {
  const auto dir = fresh_dir("stop");
  std::vector<ProcessTask> tasks;
  for (int i = 0; i < 4; ++i) tasks.push_back(shell_task("s" + std::to_string(i), "sleep 30", dir));
  const auto t0 = std::chrono::steady_clock::now();
  const auto out = run_process_pool(tasks, 2, {}, [&] {
    return std::chrono::steady_clock::now() - t0 > std::chrono::milliseconds(200);
  });
  CHECK(out[0].signal == SIGTERM);
  CHECK(out[1].signal == SIGTERM);
  CHECK_FALSE(out[2].started);
  CHECK(out[3].message == "not started (stopped)");
  fs::remove_all(dir);
}

}  // namespace test_process_pool
