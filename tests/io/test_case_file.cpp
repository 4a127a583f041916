// Case files: every validation rule has a fixture tests/data/bad-*.toml whose first line
// "# expect: …" is the exact error line the parser must produce; plus round trips of the
// template, the canonical text and --set overrides.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/case_file.hpp"
#include "io/input_error.hpp"
#include "io/model_factory.hpp"

namespace test_case_file {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim::io;
namespace fs = std::filesystem;

namespace {
std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
/// Parses, builds the model and the integrator options (cross-parameter rules live there).
void load_and_build(const std::string& text, const std::string& name, const std::vector<std::string>& overrides = {}) {
  const auto c = parse_case_text(text, name, overrides);
  (void)build_model(c);
  (void)integrator_options(c);
}
}  // namespace

TEST_CASE("every bad-*.toml fixture fails with its exact message") {
  int fixtures = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(WTSIM_SOURCE_DIR) / "tests" / "data")) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("bad-", 0) != 0 || entry.path().extension() != ".toml") continue;
    ++fixtures;
    CAPTURE(name);
    const std::string text = read_file(entry.path());
    const std::string first = text.substr(0, text.find('\n'));
    REQUIRE(first.rfind("# expect: ", 0) == 0);
    const std::string expected = first.substr(10);
    try {
      load_and_build(text, name);
      FAIL("no error for " << name);
    } catch (const InputError& e) {
      const std::string msg = e.what();
      CAPTURE(msg);
      bool found = false;
      std::istringstream lines(msg);
      for (std::string line; std::getline(lines, line);)
        found = found || (expected.back() == ':' ? line.rfind(expected, 0) == 0 : line == expected);
      CHECK(found);
    }
  }
  CHECK(fixtures >= 12);
}

TEST_CASE("error messages show the offending line with a caret") {
  try {
    (void)parse_case_text("[wheelset]\nspeed = 500.0\n", "x.toml");
    FAIL("expected an error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) ==
          "x.toml:2:9: error: wheelset.speed = 500.0 is out of range: expected in (0, 150] m s-1\n"
          " 2 | speed = 500.0\n"
          "   |         ^\n"
          "1 error in x.toml");
  }
}

TEST_CASE("--set overrides: values in TOML syntax, bare words for text, errors name the argument") {
  const auto c = parse_case_text("", "t.toml", {"wheelset.speed=30", "excitation.type=sinusoid", "case.name=\"a b\""});
  CHECK(c.real("wheelset.speed") == 30.0);
  CHECK(c.text("excitation.type") == "sinusoid");
  CHECK(c.text("case.name") == "a b");
  CHECK(c.is_set("wheelset.speed"));
  CHECK_FALSE(c.is_set("wheelset.mass"));
  CHECK_THROWS_WITH_AS(parse_case_text("", "t.toml", {"wheelset.sped=30"}),
                       doctest::Contains("--set 'wheelset.sped=30': error: unknown key 'wheelset.sped' (did you mean "
                                         "'wheelset.speed'?)"),
                       InputError);
  CHECK_THROWS_WITH_AS(parse_case_text("", "t.toml", {"wheelset.speed=fast"}),
                       doctest::Contains("--set 'wheelset.speed=fast': error: 'fast' is not a valid TOML value"),
                       InputError);
  CHECK_THROWS_WITH_AS(parse_case_text("", "t.toml", {"solver.end_time"}), doctest::Contains("expected key=value"),
                       InputError);
}

TEST_CASE("the template parses back to the defaults, the canonical text and its hash are stable") {
  const auto from_template = parse_case_text(case_template(), "template.toml");
  const auto defaults = default_case();
  CHECK(from_template.canonical_toml() == defaults.canonical_toml());
  CHECK(from_template.sha256() == defaults.sha256());
  // key order and formatting of the input do not matter, values do
  const auto a = parse_case_text("[wheelset]\nspeed = 30\nmass = 1375.0\n", "a");
  const auto b = parse_case_text("[wheelset]\nmass = 1375\n", "b", {"wheelset.speed=30.0"});
  CHECK(a.canonical_toml() == b.canonical_toml());
  CHECK(a.sha256() != defaults.sha256());
  // the canonical text is itself a valid case with the same content
  CHECK(parse_case_text(a.canonical_toml(), "c").sha256() == a.sha256());
}

TEST_CASE("missing case file is an input error naming the path") {
  CHECK_THROWS_WITH_AS(load_case("/nonexistent/x.toml"),
                       doctest::Contains("/nonexistent/x.toml: error: cannot open the case file: No such file or directory"), InputError);
}

TEST_CASE("docs/case-files.md is the current schema reference") {
  // Regenerate with: build/wtsim config --reference > docs/case-files.md
  CHECK(read_file(fs::path(WTSIM_SOURCE_DIR) / "docs" / "case-files.md") == case_reference_markdown());
}

TEST_CASE("the corrugation as amplitude or as peak to peak: the one not given follows, both must agree") {
  const auto depth = parse_case_text("[excitation]\nsinusoid.peak_to_peak = 48.6e-6\n", "depth.toml");
  CHECK(depth.real("excitation.sinusoid.amplitude") == doctest::Approx(24.3e-6).epsilon(1e-14));
  const auto amplitude = parse_case_text("[excitation]\nsinusoid.amplitude = 48.6e-6\n", "amplitude.toml");
  CHECK(amplitude.real("excitation.sinusoid.peak_to_peak") == doctest::Approx(97.2e-6).epsilon(1e-14));
  // the resolved case holds both, so its canonical text parses back to the same case
  const auto again = parse_case_text(depth.canonical_toml(), "canonical.toml");
  CHECK(again.real("excitation.sinusoid.amplitude") == depth.real("excitation.sinusoid.amplitude"));
  CHECK(again.sha256() == depth.sha256());
  CHECK_THROWS_AS(parse_case_text("[excitation]\nsinusoid.amplitude = 20e-6\n", "x.toml",
                                  {"excitation.sinusoid.peak_to_peak=50e-6"}),
                  InputError);
}

}  // namespace test_case_file
