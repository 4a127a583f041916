// NetCDF output: a written file reopened and checked (dimensions, units, attributes, values),
// and crash safety: a writer killed with SIGKILL leaves a file readable up to the last sync.
#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>

#include "io/netcdf_reader.hpp"
#include "io/netcdf_writer.hpp"

namespace test_netcdf {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {
std::vector<system::OutputChannel> channels() {
  return {{"normal_contact_force", "wheel-rail normal contact force", "N", "wheel", {"left", "right"}},
          {"penetration", "approach", "m", "", {}}};
}
std::string temp_path(const std::string& name) {
  return (std::filesystem::path(WTSIM_BINARY_DIR) / ("test_" + name + ".nc")).string();
}
}  // namespace

TEST_CASE("NetCDF writer: reopened file has CF time, labelled dimensions, units, attributes and values") {
  const auto path = temp_path("writer");
  io::NetcdfWriterOptions o;
  o.chunk_records = 16;  // several chunk flushes plus a partial one
  o.overwrite = true;
  {
    io::NetcdfTimeSeriesWriter w(path, channels(), {{"wheelset_speed", "speed", "m s-1", 83.3}}, o);
    w.set_attribute("case_toml", "[case]\nname = \"x\"\n");
    for (int k = 0; k < 50; ++k) {
      const double rec[3] = {1000.0 + k, 2000.0 + k, 1e-6 * k};
      w.append(1e-4 * k, rec);
    }
    CHECK(w.records_written() == 50);
    w.close("completed");
  }
  io::NetcdfReader r(path);
  CHECK(r.dimension_length("time") == 50);
  CHECK(r.attribute("time", "units") == "s");
  CHECK(r.attribute("", "Conventions") == "CF-1.10");
  CHECK(r.attribute("", "run_status") == "completed");
  CHECK(r.attribute("", "case_toml") == "[case]\nname = \"x\"\n");
  CHECK(r.read_strings("wheel") == std::vector<std::string>{"left", "right"});
  CHECK(r.dimension_names("normal_contact_force") == std::vector<std::string>{"time", "wheel"});
  CHECK(r.attribute("normal_contact_force", "units") == "N");
  CHECK(r.attribute("penetration", "long_name") == "approach");
  const auto f = r.read("normal_contact_force");
  REQUIRE(f.size() == 100);
  CHECK(f[2 * 49] == 1049.0);
  CHECK(f[2 * 49 + 1] == 2049.0);
  CHECK(r.read("time")[49] == doctest::Approx(4.9e-3));
  CHECK(r.read("wheelset_speed")[0] == 83.3);
}

TEST_CASE("NetCDF writer: refuses to overwrite unless asked, a writer not closed marks the file failed") {
  const auto path = temp_path("noclose");
  io::NetcdfWriterOptions o;
  o.overwrite = true;
  { io::NetcdfTimeSeriesWriter w(path, channels(), {}, o); }
  CHECK(io::NetcdfReader(path).attribute("", "run_status").rfind("failed:", 0) == 0);
  o.overwrite = false;
  CHECK_THROWS_WITH_AS(io::NetcdfTimeSeriesWriter(path, channels(), {}, o), doctest::Contains("output file exists"),
                       io::OutputError);
}

TEST_CASE("NetCDF writer killed with SIGKILL: readable up to the last sync") {
  const auto path = temp_path("sigkill");
  std::filesystem::remove(path);
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    // child: 1000 records, explicit sync, then 300 more that only sit in the write buffer
    io::NetcdfWriterOptions o;
    o.chunk_records = 128;
    o.sync_interval = 1e9;  // no timer sync: the explicit sync below is the last one
    o.overwrite = true;
    io::NetcdfTimeSeriesWriter w(path, channels(), {}, o);
    for (int k = 0; k < 1000; ++k) {
      const double rec[3] = {double(k), -double(k), 0.0};
      w.append(k * 1e-3, rec);
    }
    w.flush_and_sync();
    for (int k = 1000; k < 1100; ++k) {
      const double rec[3] = {double(k), -double(k), 0.0};
      w.append(k * 1e-3, rec);
    }
    std::raise(SIGKILL);
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  REQUIRE(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGKILL);
  io::NetcdfReader r(path);
  const std::size_t n = r.dimension_length("time");
  CHECK(n >= 1000);  // every record up to the sync
  const auto f = r.read("normal_contact_force");
  const auto t = r.read("time");
  for (std::size_t k = 0; k < 1000; ++k) {
    REQUIRE(f[2 * k] == double(k));
    REQUIRE(t[k] == doctest::Approx(k * 1e-3));
  }
  CHECK(r.attribute("", "run_status") == "running");  // honest: the run never finished
}

}  // namespace test_netcdf
