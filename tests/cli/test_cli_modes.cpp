// `wtsim modes --component rail` and `wtsim mesh rail` as scripts call them.
#include <doctest/doctest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/netcdf_reader.hpp"
#include "tests/cli/run_wtsim.hpp"

namespace test_cli_modes {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

namespace {
int run_wtsim(const std::string& args, std::string& out) {
  const auto r = wtsim::test::run_wtsim(args);
  out = r.output;
  return r.exit_code;
}
std::string in_build(const std::string& name) { return (std::filesystem::path(WTSIM_BINARY_DIR) / name).string(); }
const std::string small = " --set track.rail.f_max=3000 --set track.window_length=6 --set track.rail.mesh_size_head=0.012"
                          " --set track.rail.mesh_size=0.016";
}  // namespace

TEST_CASE("wtsim modes --component rail: JSON summary and NetCDF with dispersion and shapes") {
  std::string out;
  const auto nc_path = in_build("cli_modes.nc");
  REQUIRE(run_wtsim("modes --component rail --json --no-cache --overwrite -o " + nc_path + small, out) == 0);
  CAPTURE(out);
  for (const char* key : {"\"mode_count\":", "\"section_dofs\":", "\"modes\":[", "\"frequency\":", "\"from_cache\":false"})
    CHECK(out.find(key) != std::string::npos);
  wtsim::io::NetcdfReader nc(nc_path);
  CHECK(nc.attribute("mode_frequency", "units") == "Hz");
  CHECK(nc.dimension_names("dispersion_frequency") == std::vector<std::string>{"wavenumber", "branch"});
  CHECK(nc.dimension_length("shape") > 0);
  // Timoshenko section from the same case
  REQUIRE(run_wtsim("modes --json --no-cache --set track.rail.section=timoshenko" + small, out) == 0);
  CHECK(out.find("Timoshenko") != std::string::npos);
}

TEST_CASE("wtsim modes: bad rail input is refused with exit code 2 and a message naming the key") {
  std::string out;
  const auto bowtie = in_build("cli_bowtie.txt");
  std::ofstream(bowtie) << "0 0\n10 10\n10 0\n0 10\n";
  CHECK(run_wtsim("modes --no-cache --set track.rail.profile=" + bowtie, out) == 2);
  CHECK(out.find("intersects itself") != std::string::npos);
  CHECK(run_wtsim("modes --no-cache --set track.window_length=47.9", out) == 2);
  CHECK(out.find("nearest valid L = 48 m (80 bays)") != std::string::npos);
  CHECK(run_wtsim("modes --no-cache --set track.rail.f_max=40000", out) == 2);
  CHECK(out.find("needs about") != std::string::npos);
}

TEST_CASE("wtsim mesh rail --export writes an Abaqus deck with C3D15 elements and node sets") {
  std::string out;
  const auto inp = in_build("cli_rail.inp");
  REQUIRE(run_wtsim("mesh rail --length 0.6 --axial-elements 4 --export " + inp + small, out) == 0);
  std::ifstream in(inp);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text.find("*ELEMENT, TYPE=C3D15, ELSET=EALL") != std::string::npos);
  CHECK(text.find("*NSET, NSET=END_X0") != std::string::npos);
  CHECK(text.find("*NSET, NSET=END_XL") != std::string::npos);
  CHECK(run_wtsim("mesh rail --axial-elements 0 --export " + inp, out) == 2);
}

}  // namespace test_cli_modes
