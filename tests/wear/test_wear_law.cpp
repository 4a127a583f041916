// Wear laws against hand-computed values on either side of each regime boundary.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "model/wear/wear_law.hpp"

namespace test_wear_law {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim::wear;

namespace {
// Tγ/A in N/mm² → work density in Pa (N/m² per m rolled)
double pa(double n_per_mm2) { return n_per_mm2 * 1e6; }
CellWearInput cell(double work_n_per_mm2, double pressure = 1e9, double traction = 3e8, double speed = 80.0) {
  return {pa(work_n_per_mm2), pressure, traction, speed};
}
}  // namespace

TEST_CASE("usfd wear function: the three regimes on either side of 10.4 and 77.2 N/mm2") {
  const UsfdCoefficients c;
  CHECK(usfd_rate(c, 10.3) == doctest::Approx(5.3 * 10.3).epsilon(1e-14));   // 54.59
  CHECK(usfd_rate(c, 10.5) == doctest::Approx(55.0).epsilon(1e-14));
  CHECK(usfd_rate(c, 77.1) == doctest::Approx(55.0).epsilon(1e-14));
  CHECK(usfd_rate(c, 77.3) == doctest::Approx(61.9 * 77.3 - 4778.7).epsilon(1e-12));  // 6.17
  CHECK(usfd_rate(c, 100.0) == doctest::Approx(1411.3).epsilon(1e-12));
  CHECK(usfd_rate(c, 0.0) == 0.0);
  CHECK(usfd_rate(c, -1.0) == 0.0);

  // depth per metre rolled: rate [µg m-1 mm-2] · 1e-3 [kg m-1 m-2 per µg m-1 mm-2] / ρ
  WearLawParameters p;
  CHECK(depth_per_distance(p, cell(10.3)) == doctest::Approx(54.59e-3 / 7800.0).epsilon(1e-13));
  CHECK(depth_per_distance(p, cell(50.0)) == doctest::Approx(55.0e-3 / 7800.0).epsilon(1e-13));
  p.calibration = 2.5;
  CHECK(depth_per_distance(p, cell(50.0)) == doctest::Approx(2.5 * 55.0e-3 / 7800.0).epsilon(1e-13));
}

TEST_CASE("archard wear with the Jendel map: each velocity and pressure region") {
  WearLawParameters p;
  p.model = WearModel::archard;
  const auto& a = p.archard;
  const double V = 80.0, traction = 3e8, H = a.hardness;
  const double p_low = 0.5 * H;  // below the seizure bound 0.8 H
  // sliding velocity v = V w / |τ| → w = v |τ| / V; depth per rolling distance = k p/H · v/V
  const auto at_velocity = [&](double v, double pressure) {
    CellWearInput in{v * traction / V, pressure, traction, V};
    return depth_per_distance(p, in);
  };
  CHECK(at_velocity(0.19, p_low) == doctest::Approx(5e-4 * 0.5 * 0.19 / V).epsilon(1e-12));
  CHECK(at_velocity(0.21, p_low) == doctest::Approx(35e-4 * 0.5 * 0.21 / V).epsilon(1e-12));
  CHECK(at_velocity(0.69, p_low) == doctest::Approx(35e-4 * 0.5 * 0.69 / V).epsilon(1e-12));
  CHECK(at_velocity(0.71, p_low) == doctest::Approx(5e-4 * 0.5 * 0.71 / V).epsilon(1e-12));
  // pressure either side of 0.8 H at a mild sliding velocity
  CHECK(at_velocity(0.1, 0.79 * H) == doctest::Approx(5e-4 * 0.79 * 0.1 / V).epsilon(1e-12));
  CHECK(at_velocity(0.1, 0.81 * H) == doctest::Approx(350e-4 * 0.81 * 0.1 / V).epsilon(1e-12));
  CHECK(archard_coefficient(a, 0.5, 0.81 * H) == 350e-4);
  // adhesion (no work) and zero traction do not wear
  CHECK(depth_per_distance(p, {0.0, p_low, traction, V}) == 0.0);
  CHECK(depth_per_distance(p, {1e3, p_low, 0.0, V}) == 0.0);
}

TEST_CASE("frictional-work wear: k_E w / rho, equal to the USFD mild regime") {
  WearLawParameters p;
  p.model = WearModel::frictional_work;
  CHECK(depth_per_distance(p, cell(3.0)) == doctest::Approx(5.3e-9 * 3e6 / 7800.0).epsilon(1e-13));
  WearLawParameters u;  // usfd below 10.4 N/mm²: the same slope in SI units
  CHECK(depth_per_distance(p, cell(3.0)) == doctest::Approx(depth_per_distance(u, cell(3.0))).epsilon(1e-13));
}

TEST_CASE("wear law coefficients: negative, NaN and inconsistent values are rejected") {
  CHECK(parse_wear_model("usfd") == WearModel::usfd);
  CHECK_THROWS_AS(parse_wear_model("usdf"), std::invalid_argument);
  WearLawParameters p;
  CHECK_NOTHROW(validate(p));
  auto bad = p;
  bad.usfd.k1 = -1.0;
  CHECK_THROWS_WITH_AS(validate(bad), doctest::Contains("wear.usfd.k1"), std::invalid_argument);
  bad = p;
  bad.archard.hardness = std::nan("");
  CHECK_THROWS_WITH_AS(validate(bad), doctest::Contains("wear.archard.hardness"), std::invalid_argument);
  bad = p;
  bad.usfd.bound_severe = 5.0;  // below bound_mild
  CHECK_THROWS_WITH_AS(validate(bad), doctest::Contains("wear.usfd.bound_severe"), std::invalid_argument);
  bad = p;
  bad.archard.velocity_high = 0.1;
  CHECK_THROWS_WITH_AS(validate(bad), doctest::Contains("wear.archard.velocity_high"), std::invalid_argument);
  bad = p;
  bad.density = 0.0;
  CHECK_THROWS_AS(validate(bad), std::invalid_argument);
}

}  // namespace test_wear_law
