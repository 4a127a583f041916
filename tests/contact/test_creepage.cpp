#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "model/contact/creepage.hpp"

namespace test_creepage {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim::contact;

TEST_CASE("Contact frame: right-handed, normal from rail into wheel, lateral toward +Y") {
  const double g = 0.4;
  for (const auto side : {WheelSide::left, WheelSide::right}) {
    const auto f = contact_frame(g, side);
    CHECK(f.longitudinal.cross(f.lateral).dot(f.normal) == doctest::Approx(1.0));
    CHECK(f.lateral.norm() == doctest::Approx(1.0));
    CHECK(f.normal.z() == doctest::Approx(std::cos(g)));
    CHECK(f.lateral.y() == doctest::Approx(std::cos(g)));
    // Positive contact angle leans the normal toward the track centre (gauge side).
    CHECK(f.normal.y() * lateral_sign(side) < 0.0);
  }
  const auto f = contact_frame(g, WheelSide::left);
  const Eigen::Vector3d v = f.to_track(1.0, 2.0, 3.0);
  CHECK(v.dot(f.lateral) == doctest::Approx(2.0));
}

TEST_CASE("Creepages: pure rolling gives the geometric spin, slips give xi and eta") {
  const double V = 50.0, r = 0.46, g = 0.05;
  CreepageKinematics k;
  k.rolling_speed = V;
  k.contact_angle = g;
  k.wheel_angular_velocity = Eigen::Vector3d(0.0, V / r, 0.0);  // rolling forward in +X
  k.side = WheelSide::left;
  auto c = creepages(k);
  CHECK(c.longitudinal == 0.0);
  CHECK(c.lateral == 0.0);
  CHECK(c.spin == doctest::Approx(-std::sin(g) / r));
  k.side = WheelSide::right;
  CHECK(creepages(k).spin == doctest::Approx(std::sin(g) / r));
  // Longitudinal slip of 0.2 %, lateral wheel velocity 0.1 m/s, yaw rate 0.05 rad/s.
  k.relative_velocity = Eigen::Vector3d(0.002 * V, 0.1, 0.0);
  k.wheel_angular_velocity = Eigen::Vector3d(0.0, V / r, 0.05);
  c = creepages(k);
  CHECK(c.longitudinal == doctest::Approx(0.002));
  CHECK(c.lateral == doctest::Approx(0.1 * std::cos(g) / V));
  CHECK(c.spin == doctest::Approx((std::sin(g) * V / r + 0.05 * std::cos(g)) / V));
  // Rail angular velocity is subtracted.
  k.rail_angular_velocity = k.wheel_angular_velocity;
  CHECK(creepages(k).spin == doctest::Approx(0.0));
}

TEST_CASE("Creepages: bad kinematics throw") {
  CreepageKinematics k;
  k.rolling_speed = 0.0;
  CHECK_THROWS_WITH_AS(creepages(k), doctest::Contains("rolling speed must be finite and > 0 m/s"), std::invalid_argument);
  k.rolling_speed = 10.0;
  k.relative_velocity.x() = NAN;
  CHECK_THROWS_AS(creepages(k), std::invalid_argument);
}

}  // namespace test_creepage
