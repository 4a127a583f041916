// PackedPointMap (model/wheelset/packed_point_map.*): the row-by-row copy of a wheel point's maps
// gives the same displacement, material velocity and generalised forces as PointKinematics
// (Eigen's products) to round-off — bounded by the classical γ_m Σ|a_k x_k| of a sum of m
// products — for sizes with and without a tail beyond the 4-wide vectors, and its per-row sums
// are the same whichever kernel computes them.
#include <doctest/doctest.h>

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <random>
#include <vector>

#include "model/wheelset/packed_point_map.hpp"
#include "model/wheelset/wheelset_model.hpp"

namespace test_packed_point_map {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim::wheelset;

namespace {
constexpr double eps = std::numeric_limits<double>::epsilon();

PointKinematics random_point(int m, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PointKinematics k(m);
  for (int j = 0; j < m; ++j)
    for (int r = 0; r < 3; ++r) k.P(r, j) = u(rng), k.P_theta(r, j) = u(rng);
  for (int j = 0; j < m; ++j) k.inverse_mass[j] = 0.5 + 0.5 * (u(rng) + 1.0);
  return k;
}

// the error bound of an m-term floating-point sum of products (either summation order)
double bound(int m, const Eigen::VectorXd& magnitudes) { return 2.0 * (m + 1) * eps * magnitudes.sum(); }

}  // namespace

TEST_CASE("packed point map: kinematics and forces agree with PointKinematics to round-off") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int m : {1, 3, 4, 5, 8, 11, 430, 433}) {
    CAPTURE(m);
    const PointKinematics ka = random_point(m, rng);
    PointKinematics kb = random_point(m, rng);
    kb.inverse_mass = ka.inverse_mass;  // two points of one body
    const PackedPointMap a(ka), b(kb);
    REQUIRE(a.dof_count() == m);
    // q and q̇ exactly m long, so a read beyond them is caught by the sanitizer build
    std::vector<double> q(static_cast<std::size_t>(m)), qdot(static_cast<std::size_t>(m));
    for (auto& x : q) x = u(rng);
    for (auto& x : qdot) x = 10.0 * u(rng);
    const Eigen::Map<const Eigen::VectorXd> qm(q.data(), m), vm(qdot.data(), m);
    const double omega = 181.2;

    const Eigen::Vector3d ua = a.displacement(q.data());
    const Eigen::Vector3d ua_ref = ka.displacement(q.data());
    for (int r = 0; r < 3; ++r)
      CHECK(std::abs(ua[r] - ua_ref[r]) <= bound(m, (ka.P.row(r).transpose().array() * qm.array()).abs().matrix()));
    CHECK(a.lateral_displacement(q.data()) == ua.y());  // the same row sum, bitwise
    Eigen::Vector3d u0, u1;
    PackedPointMap::displacements(a, b, q.data(), u0, u1);
    CHECK(u0 == ua);
    CHECK(u1 == b.displacement(q.data()));

    const Eigen::Vector3d va = a.material_velocity(q.data(), qdot.data(), omega);
    const Eigen::Vector3d va_ref = ka.material_velocity(q.data(), qdot.data(), omega);
    for (int r = 0; r < 3; ++r) {
      const Eigen::VectorXd terms = (ka.P.row(r).transpose().array() * vm.array()).abs().matrix() +
                                    omega * (ka.P_theta.row(r).transpose().array() * qm.array()).abs().matrix();
      CHECK(std::abs(va[r] - va_ref[r]) <= bound(m, terms));
    }

    const Eigen::Vector3d Fa(1.2e4, -3.4e3, 6.5e4), Fb(-2.2e3, 7.1e2, 1.9e4);
    std::vector<double> qddot(static_cast<std::size_t>(m));
    for (auto& x : qddot) x = u(rng);
    Eigen::VectorXd expected = Eigen::Map<const Eigen::VectorXd>(qddot.data(), m);
    ka.add_acceleration(Fa, expected.data());
    kb.add_acceleration(Fb, expected.data());
    const Eigen::VectorXd before = Eigen::Map<const Eigen::VectorXd>(qddot.data(), m);
    PackedPointMap::add_accelerations(a, Fa, b, Fb, qddot.data());
    for (int j = 0; j < m; ++j) {
      const double terms = std::abs(before[j]) + ka.inverse_mass[j] * ((ka.P.col(j).cwiseAbs().dot(Fa.cwiseAbs())) +
                                                                       kb.P.col(j).cwiseAbs().dot(Fb.cwiseAbs()));
      CHECK(std::abs(qddot[std::size_t(j)] - expected[j]) <= 16.0 * eps * terms);
    }
  }
}

TEST_CASE("packed point map: a point of another size is rejected") {
  std::mt19937 rng(3);
  const PackedPointMap a(random_point(4, rng)), b(random_point(5, rng));
  std::vector<double> q(5, 0.0), qddot(5, 0.0);
  Eigen::Vector3d u0, u1;
  CHECK_THROWS_AS(PackedPointMap::displacements(a, b, q.data(), u0, u1), std::invalid_argument);
  CHECK_THROWS_AS(PackedPointMap::add_accelerations(a, Eigen::Vector3d::Zero(), b, Eigen::Vector3d::Zero(), qddot.data()),
                  std::invalid_argument);
}

}  // namespace test_packed_point_map
