// Write failures (issue #17 item 1): a file-size limit (RLIMIT_FSIZE, SIGXFSZ ignored so that
// write() returns EFBIG) or a full tmpfs under every writer. Each must exit 1 with the errno
// text and the path, never crash at exit (HDF5's handler on a file it could not close), keep
// the records written before the failure readable and never leave "running"/"completed" on a
// broken file.
#include <doctest/doctest.h>
#include <sys/mount.h>
#include <sys/wait.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <thread>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/netcdf_reader.hpp"

namespace test_cli_write_failures {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

namespace {
namespace fs = std::filesystem;

struct Shell {
  int exit_code;  ///< -1 if killed by a signal (a crash)
  std::string output;
};

/// Runs `sh -c` with SIGXFSZ ignored (inherited through exec) and `ulimit -f` in 512-byte blocks.
Shell run_limited(const std::string& wtsim_args, long fsize_bytes = 0, const std::string& env = "") {
  std::string cmd = "trap '' XFSZ; ";
  if (fsize_bytes > 0) cmd += "ulimit -f " + std::to_string(fsize_bytes / 512) + "; ";
  cmd += env + " exec " WTSIM_EXE " " + wtsim_args;
  FILE* p = popen(("sh -c \"" + cmd + "\" 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(WTSIM_BINARY_DIR) / "write_failures" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

const std::string lumped = WTSIM_SOURCE_DIR "/cases/lumped_quickstart.toml";
// 50 001 records of 13 values at 1 MHz, uncompressed, small chunks: ~5 MB, written in 26 kB blocks
const std::string big_output = " --set output.rate=1e6 --set output.deflate_level=0 --set output.chunk_records=256"
                               " --set solver.run_in_distance=0 --progress none --overwrite";

void check_failed_run_file(const fs::path& file, const std::string& reason) {
  wtsim::io::NetcdfReader nc(file.string());
  const std::string status = nc.attribute("", "run_status");
  CAPTURE(status);
  CHECK(status.rfind("failed", 0) == 0);
  CHECK(status.find(reason) != std::string::npos);
  const auto t = nc.read("time");
  REQUIRE(t.size() > 1000);  // the records before the failure are there and readable
  CHECK(t.size() < 50001);
  CHECK(t.back() == doctest::Approx(double(t.size() - 1) * 1e-6));
  const auto f = nc.read("normal_contact_force");
  REQUIRE(f.size() == t.size());
  CHECK(f.back() > 10e3);  // real data, not fill values
}
}  // namespace

TEST_CASE("wtsim run under a file-size limit: exit 1, 'File too large', readable records, file marked failed") {
  const auto dir = scratch("run_fsize");
  const auto file = dir / "out.nc";
  const auto r = run_limited("run " + lumped + big_output + " -o " + file.string(), 2'500'000);
  CAPTURE(r.output);
  CHECK(r.exit_code == 1);  // not 139: no crash in HDF5's exit handler
  CHECK(r.output.find("File too large") != std::string::npos);
  CHECK(r.output.find(file.string()) != std::string::npos);
  check_failed_run_file(file, "File too large");
}

TEST_CASE("wtsim run on a tmpfs filled during the run: exit 1, 'No space left on device' and the path, no crash (skipped if mount is not allowed)") {
  const auto dir = scratch("run_tmpfs");
  if (mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=12m") != 0) {
    MESSAGE("tmpfs mount not permitted here: variant skipped (" << std::strerror(errno) << ")");
    return;
  }
  const auto file = dir / "out.nc";
  // The run refuses up front an output larger than the free space (io/case_plausibility), so
  // another writer fills the disk while the run writes: a filler thread waits for the first
  // records on disk, then takes every free block. The clean stop with readable records when
  // the run's *own* records reach the limit is tested above with RLIMIT_FSIZE; when another
  // process takes the space at once, HDF5 may be unable to finish the file, and the run must
  // still exit 1 with the errno text and the path, never crash or claim completion.
  std::atomic<bool> run_over{false};
  std::thread filler([&] {
    std::error_code ec;
    while (!run_over && !(fs::exists(file, ec) && fs::file_size(file, ec) > 100'000 && !ec))
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    std::ofstream fill(dir / "fill_during_run", std::ios::binary);
    const std::string block(65536, 'x');
    while (!run_over && fill.write(block.data(), std::streamsize(block.size()))) fill.flush();
  });
  const auto r = run_limited("run " + lumped + big_output + " -o " + file.string());
  run_over = true;
  filler.join();
  CAPTURE(r.output);
  CHECK(r.exit_code == 1);  // not 139 (HDF5 exit handler), not 0
  CHECK(r.output.find("No space left on device") != std::string::npos);
  CHECK(r.output.find(file.string()) != std::string::npos);
  CHECK(r.output.find("completed") == std::string::npos);
  // a full disk before the run says so (not "Permission denied")
  {
    std::ofstream fill(dir / "fill", std::ios::binary);
    const std::string block(65536, 'x');
    while (fill.write(block.data(), std::streamsize(block.size()))) {
    }
  }
  const auto full = run_limited("run " + lumped + " --progress none -o " + (dir / "second.nc").string());
  CAPTURE(full.output);
  // refused before the run by the free-space check (input error), never "Permission denied"
  CHECK(full.exit_code == 2);
  CHECK(full.output.find("GB free") != std::string::npos);
  CHECK(full.output.find("Permission denied") == std::string::npos);
  umount2(dir.c_str(), MNT_DETACH);
}

TEST_CASE("small writers under a file-size limit: exit 1 with the errno text, incomplete file removed, no crash") {
  const auto dir = scratch("small_writers");
  const std::string o = (dir / "x.nc").string();
  const std::string timoshenko = " --no-cache --set track.rail.section=timoshenko --set track.rail.f_max=1500 "
                                 "--set track.window_length=6";
  const std::pair<const char*, std::string> commands[] = {
      {"roughness", "roughness " WTSIM_SOURCE_DIR "/cases/lumped_random_iso3095.toml --overwrite -o " + o},
      {"geometry", "geometry --overwrite -o " + o},
      {"modes", "modes --component rail" + timoshenko + " --overwrite -o " + o},
      {"mesh", "mesh rail --length 0.6 --axial-elements 4 --export " + (dir / "x.inp").string()},
  };
  for (const auto& [name, args] : commands) {
    CAPTURE(name);
    const auto r = run_limited(args, 16384);
    CAPTURE(r.output);
    CHECK(r.exit_code == 1);
    CHECK(r.output.find("File too large") != std::string::npos);
    CHECK(r.output.find(dir.string()) != std::string::npos);
    CHECK_FALSE(fs::exists(o));
    CHECK_FALSE(fs::exists(dir / "x.inp"));
  }
}

TEST_CASE("the modal cache is an optimisation: unwritable directory warns, corrupt entry is rebuilt") {
  const auto dir = scratch("cache");
  const std::string small = " --component rail --json --set track.rail.section=timoshenko --set track.rail.f_max=1500"
                            " --set track.window_length=6";
  {  // the cache directory cannot be created (a regular file is in the way)
    std::ofstream(dir / "not_a_dir") << "x";
    const auto r = run_limited("modes" + small, 0, "WTSIM_CACHE_DIR=" + (dir / "not_a_dir" / "cache").string());
    CAPTURE(r.output);
    CHECK(r.exit_code == 0);
    CHECK(r.output.find("warning: modal cache not written") != std::string::npos);
  }
  const std::string env = "WTSIM_CACHE_DIR=" + (dir / "cache").string();
  const auto first = run_limited("modes" + small, 0, env);
  REQUIRE(first.exit_code == 0);
  fs::path entry;
  for (const auto& e : fs::directory_iterator(dir / "cache")) entry = e.path();
  REQUIRE(!entry.empty());
  std::ofstream(entry, std::ios::trunc) << "not a NetCDF file";
  const auto second = run_limited("modes" + small, 0, env);
  CAPTURE(second.output);
  CHECK(second.exit_code == 0);
  CHECK(second.output.find("note: modal cache entry " + entry.string()) != std::string::npos);
  CHECK(second.output.find("rebuilding it") != std::string::npos);
  const auto third = run_limited("modes" + small, 0, env);
  CHECK(third.output.find("\"from_cache\":true") != std::string::npos);
  CHECK(third.output.find("note:") == std::string::npos);
  // --no-cache (global option, before or after the subcommand) neither reads nor writes it
  const auto none = run_limited("--no-cache modes" + small, 0, env);
  CHECK(none.output.find("\"from_cache\":false") != std::string::npos);
  CHECK(none.output.find("\"cache_file\":\"\"") != std::string::npos);
}

}  // namespace test_cli_write_failures
