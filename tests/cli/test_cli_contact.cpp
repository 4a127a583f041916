// `wtsim geometry` and `wtsim contact` as scripts call them: the JSON keys are a contract,
// bad input exits with 2 and a message, approach <= 0 is not an error.
#include <doctest/doctest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "io/netcdf_reader.hpp"
#include "tests/cli/run_wtsim.hpp"

namespace test_cli_contact {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

namespace {
using wtsim::test::run_wtsim;
std::string out_path(const std::string& name) {
  return (std::filesystem::path(WTSIM_BINARY_DIR) / ("cli_" + name + ".nc")).string();
}
double json_number(const std::string& json, const std::string& key) {
  const auto k = json.find("\"" + key + "\":");
  REQUIRE(k != std::string::npos);
  return std::stod(json.substr(k + key.size() + 3));
}
}  // namespace

TEST_CASE("wtsim contact --json has every contracted key, the load is met") {
  const auto r = run_wtsim("contact --load 60e3 --creepage 0.001,0.001,0 --json");
  CAPTURE(r.output);
  REQUIRE(r.exit_code == 0);
  for (const char* key : {"normal_force", "approach", "contact_angle", "rolling_radius", "contact_y_wheel",
                          "contact_y_rail", "patch_length", "patch_width", "patch_area", "max_pressure", "ellipse_a",
                          "ellipse_b", "creep_force_longitudinal", "creep_force_lateral", "spin_moment", "wear_number",
                          "adhesion_fraction", "n_patches", "solve_time_us"})
    CHECK(r.output.find(std::string("\"") + key + "\":") != std::string::npos);
  CHECK(json_number(r.output, "normal_force") == doctest::Approx(60e3).epsilon(1e-8));
  CHECK(json_number(r.output, "n_patches") >= 1);
  // creep forces oppose positive creepages (forces on the wheel) and stay below μN
  CHECK(json_number(r.output, "creep_force_longitudinal") < 0.0);
  CHECK(json_number(r.output, "creep_force_longitudinal") > -0.3 * 60e3);
  // Hertz at the same geometry and load
  const auto h = run_wtsim("contact --load 60e3 --normal hertz --json");
  REQUIRE(h.exit_code == 0);
  CHECK(json_number(h.output, "normal_force") == doctest::Approx(60e3).epsilon(1e-10));
}

TEST_CASE("wtsim contact: approach <= 0 gives zero forces, bad input exits 2 with a message") {
  const auto r = run_wtsim("contact --approach -1e-5 --json");
  REQUIRE(r.exit_code == 0);
  CHECK(json_number(r.output, "normal_force") == 0.0);
  CHECK(json_number(r.output, "n_patches") == 0.0);
  const std::pair<const char*, const char*> bad[] = {
      {"contact --load -5", "--load: -5 is out of range: expected in (0, 500000] N"},
      {"contact --load 6e4 --friction 0", "(the range of the case key contact.friction_coefficient)"},
      {"contact --load 6e4 --creepage nan,0,0", "creepages must be finite"},
      {"contact --load 6e4 --shift 0.05", "--shift: 0.05 is out of range"},
      {"contact --load 6e4 --approach 1e-5", "give exactly one of --load N, --vertical-load N or --approach DELTA"},
      {"contact --load 6e4 --inclination 1/0", "division by zero"},
      {"geometry --range 0.01:-0.01:0.001", "--range"},
      {"geometry --wheel-profile /nonexistent.prw", "/nonexistent.prw"},
  };
  for (const auto& [args, message] : bad) {
    CAPTURE(args);
    const auto b = run_wtsim(args);
    CHECK(b.exit_code == 2);
    CHECK(b.output.find(message) != std::string::npos);
  }
}

TEST_CASE("wtsim contact --patch and --strip-study write NetCDF files") {
  const auto patch = out_path("patch");
  REQUIRE(run_wtsim("contact --load 60e3 --creepage 0.001,0.001,0 --overwrite --patch " + patch).exit_code == 0);
  wtsim::io::NetcdfReader p(patch);
  CHECK(p.dimension_length("strip") == 19);
  CHECK(p.attribute("pressure", "units") == "Pa");
  const auto study = out_path("strip_study");
  const auto s = run_wtsim("contact --strip-study --overwrite -o " + study);
  REQUIRE(s.exit_code == 0);
  wtsim::io::NetcdfReader n(study);
  const auto strips = n.read("strips");
  REQUIRE(strips.size() == 25);  // 5, 7, …, 53 (paper Fig. 7)
  const auto wn = n.read("wear_number_per_area");
  // plateau: from 15 strips on, within 2 % of the 53-strip value (paper: converged from ~15)
  for (std::size_t i = 5; i < wn.size(); ++i) CHECK(std::abs(wn[i] / wn.back() - 1.0) < 0.02);
}

TEST_CASE("wtsim geometry: summary with conicity, table file with dimensions and units") {
  const auto table = out_path("table");
  const auto r = run_wtsim("geometry --json --overwrite -o " + table);
  CAPTURE(r.output);
  REQUIRE(r.exit_code == 0);
  const double c3 = json_number(r.output, "equivalent_conicity_3mm");
  CHECK(c3 > 0.15);  // published range for new S1002 / UIC60 1:40 / 1435 mm (issue #3): 0.15–0.2
  CHECK(c3 < 0.20);
  wtsim::io::NetcdfReader t(table);
  CHECK(t.dimension_length("dy") == 241);
  CHECK(t.read_strings("wheel") == std::vector<std::string>{"left", "right"});
  CHECK(t.attribute("contact_angle", "units") == "rad");
  CHECK(t.dimension_names("separation") == std::vector<std::string>{"dy", "wheel", "s"});
}

// Issue #15: the track-axes forces (force on the wheel, +Y left, +Z up) for both contact
// references, and --vertical-load prescribing the track-vertical force instead of N.
TEST_CASE("wtsim contact --json: lateral_force_track / vertical_force_track, both references, --vertical-load") {
  // the normal model's energy: its track force is N along the patch normal (the strip law adds −dU/dΔy)
  const auto r = run_wtsim(
      "contact --side right --shift 1e-3 --vertical-load 60e3 --zero-roll --reference patch --normal-energy model --json");
  CAPTURE(r.output);
  REQUIRE(r.exit_code == 0);
  for (const char* key : {"lateral_force_track", "vertical_force_track", "longitudinal_force_track",
                          "lateral_potential_force", "contact_angle_point", "contact_angle_patch", "reference_offset_patch",
                          "normal_resultant_lateral_point", "normal_resultant_vertical_point",
                          "normal_resultant_lateral_patch", "normal_resultant_vertical_patch", "rolling_spin_point",
                          "rolling_spin_patch", "contact_reference", "lateral_potential_force_included"})
    CHECK(r.output.find(std::string("\"") + key + "\":") != std::string::npos);
  CHECK(json_number(r.output, "vertical_force_track") == doctest::Approx(60e3).epsilon(1e-9));
  // frictionless, no potential force: the track force is N along the patch normal (right wheel:
  // the normal leans toward +Y, the track centre)
  const double gamma = json_number(r.output, "contact_angle_patch");
  CHECK(json_number(r.output, "lateral_force_track") / json_number(r.output, "vertical_force_track") ==
        doctest::Approx(std::tan(gamma)).epsilon(1e-12));
  CHECK(json_number(r.output, "normal_resultant_lateral_patch") == doctest::Approx(json_number(r.output, "lateral_force_track")));
  const auto bad = run_wtsim("contact --reference centre --load 60e3");
  CHECK(bad.exit_code == 2);
  CHECK(bad.output.find("--reference") != std::string::npos);
}

}  // namespace test_cli_contact
