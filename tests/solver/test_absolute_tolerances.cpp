// Per-component absolute tolerances (solver.absolute_tolerance_rate): the state names of every
// model split its state into displacement-type and rate-type halves, [q; q̇] per subsystem.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "io/case_file.hpp"
#include "io/model_factory.hpp"
#include "solver/absolute_tolerances.hpp"
#include "solver/integrator.hpp"
#include "tests/solver/linear_test_system.hpp"

using namespace wtsim;

namespace {

// Each subsystem's rates are the second half of its block (track: modes q then q̇, sleepers
// positions then velocities or layer dofs then rates; wheelset q then rates).
void check_halves(const system::FirstOrderSystem& m) {
  const std::vector<double> atol = solver::absolute_tolerances(m, 1e-8, 1e-5);
  REQUIRE(atol.size() == m.size());
  std::size_t rates = 0;
  for (std::size_t i = 0; i < atol.size(); ++i) {
    CAPTURE(m.state_name(i));
    CHECK((atol[i] == 1e-8 || atol[i] == 1e-5));
    rates += atol[i] == 1e-5;
  }
  CHECK(2 * rates == m.size());
}

std::unique_ptr<system::FirstOrderSystem> small_model(const std::string& support, const std::string& wheelset) {
  const std::string text = "[wheelset]\nmodel = \"" + wheelset + R"("
[track]
model = "flexible"
support = ")" + support + R"("
window_length = 12.0
rail.section = "timoshenko"
rail.f_max = 1500.0
)";
  auto c = io::parse_case_text(text, "atol-test", {});
  return io::build_model(c);
}

}  // namespace

TEST_CASE("absolute tolerances: rate states named by every model") {
  CHECK(solver::is_rate_state("rail.left.mode(n=3,cos,j=0).qdot"));
  CHECK_FALSE(solver::is_rate_state("rail.left.mode(n=3,cos,j=0).q"));
  CHECK(solver::is_rate_state("rail.left.sleeper[7].vz"));
  CHECK_FALSE(solver::is_rate_state("rail.left.sleeper[7].z"));
  CHECK(solver::is_rate_state("wheelset.lateral.rate"));
  CHECK(solver::is_rate_state("track.rail.velocity"));
  SUBCASE("rigid wheelset, discrete support") { check_halves(*small_model("discrete", "rigid")); }
  SUBCASE("rigid wheelset, continuous support") { check_halves(*small_model("continuous", "rigid")); }
  SUBCASE("lumped vertical model") {
    auto c = io::parse_case_text("[track]\nmodel = \"lumped\"\n", "atol-lumped", {});
    check_halves(*io::build_model(c));
  }
}

TEST_CASE("absolute tolerances: a model whose names do not split in halves is refused") {
  test::LinearTestSystem sys(test::oscillator(10.0, 0.1), Eigen::MatrixXd::Zero(2, 2));
  CHECK_THROWS_AS((void)solver::absolute_tolerances(sys, 1e-8, 1e-5), std::invalid_argument);
  solver::IntegratorOptions o;
  o.method = solver::Method::erk;
  o.table = "DORMAND_PRINCE_7_4_5";
  o.absolute_tolerance_rate = 1e-5;
  const std::vector<double> y0 = {1.0, 0.0};
  CHECK_THROWS_AS((void)solver::make_integrator(sys, o, 0.0, y0), std::invalid_argument);
  o.absolute_tolerance_rate = 0.0;  // one scalar: no names needed
  CHECK_NOTHROW((void)solver::make_integrator(sys, o, 0.0, y0));
}
