// Axisymmetric-harmonic model vs a full 3D FE model of the same solid of revolution: the section
// mesh is revolved into 20-node bricks (revolve_section, the mesh export path), a 3D hex20
// stiffness and mass are assembled here (independent element code) and the lowest modes are
// found by sparse shift-invert. Every 3D frequency must match the harmonic model's (n ≥ 1
// double), and the revolved mesh must have the volume of the section.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

#include "model/fe/axisymmetric_modes.hpp"
#include "model/wheelset/revolved_mesh.hpp"
#include "tests/wheelset/rectangle_section.hpp"
#include "tests/wheelset/solid_shapes.hpp"

namespace test_axisymmetric_vs_3d {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {
constexpr double pi = std::numbers::pi;

struct Assembled3D {
  Eigen::SparseMatrix<double> K, M;
  double volume = 0;
};

Assembled3D assemble_hex20(const wheelset::RevolvedMesh& mesh, const fe::AxisymmetricMaterial& mat) {
  const double E = mat.youngs_modulus, nu = mat.poisson_ratio;
  const double lam = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  Eigen::Matrix<double, 6, 6> D = Eigen::Matrix<double, 6, 6>::Zero();
  D.topLeftCorner<3, 3>().setConstant(lam);
  D.topLeftCorner<3, 3>().diagonal().array() += 2 * mu;
  D.bottomRightCorner<3, 3>().diagonal().setConstant(mu);
  const double g = std::sqrt(0.6), gp[3] = {-g, 0, g}, gw[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  std::vector<Eigen::Triplet<double>> tk, tm;
  Assembled3D out;
  for (const auto& el : mesh.elements) {
    REQUIRE(el.size() == 20);
    Eigen::Matrix<double, 60, 60> Ke = Eigen::Matrix<double, 60, 60>::Zero(), Me = Ke;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) {
          double N[20], dN[20][3];
          test::hex20_shapes(gp[i], gp[j], gp[k], N, dN);
          Eigen::Matrix3d J = Eigen::Matrix3d::Zero();  // J(a, b) = ∂x_b/∂ξ_a
          for (int a = 0; a < 20; ++a)
            for (int p = 0; p < 3; ++p)
              for (int q = 0; q < 3; ++q) J(p, q) += dN[a][p] * mesh.nodes[el[a]][q];
          const double det = J.determinant();
          REQUIRE(det > 0);
          const Eigen::Matrix3d Ji = J.inverse();
          const double w = gw[i] * gw[j] * gw[k] * det;
          out.volume += w;
          Eigen::Matrix<double, 6, 60> B = Eigen::Matrix<double, 6, 60>::Zero();
          for (int a = 0; a < 20; ++a) {
            const Eigen::Vector3d d = Ji * Eigen::Vector3d(dN[a][0], dN[a][1], dN[a][2]);
            B(0, 3 * a) = d[0], B(1, 3 * a + 1) = d[1], B(2, 3 * a + 2) = d[2];
            B(3, 3 * a) = d[1], B(3, 3 * a + 1) = d[0];
            B(4, 3 * a + 1) = d[2], B(4, 3 * a + 2) = d[1];
            B(5, 3 * a) = d[2], B(5, 3 * a + 2) = d[0];
            for (int b = 0; b < 20; ++b)
              for (int c = 0; c < 3; ++c) Me(3 * a + c, 3 * b + c) += w * mat.density * N[a] * N[b];
          }
          Ke.noalias() += w * B.transpose() * D * B;
        }
    for (int a = 0; a < 60; ++a)
      for (int b = 0; b < 60; ++b) {
        const int ra = 3 * el[a / 3] + a % 3, cb = 3 * el[b / 3] + b % 3;
        tk.emplace_back(ra, cb, Ke(a, b));
        if (Me(a, b) != 0) tm.emplace_back(ra, cb, Me(a, b));
      }
  }
  const int n = 3 * static_cast<int>(mesh.nodes.size());
  out.K.resize(n, n);
  out.M.resize(n, n);
  out.K.setFromTriplets(tk.begin(), tk.end());
  out.M.setFromTriplets(tm.begin(), tm.end());
  return out;
}

}  // namespace

TEST_CASE("axisymmetric vs 3D: revolved hex20 model of a thick tube has the harmonic model's frequencies") {
  const fe::AxisymmetricMaterial steel{2.1e11, 0.3, 7850.0};
  const double a = 0.06, b = 0.1, half_length = 0.1;
  const auto section = test::rectangle_section(a, b, -half_length, half_length, 2, 4);
  // Harmonic model up to f_cut (multiplicity 2 for n ≥ 1).
  const double f_cut = 16000.0;
  std::vector<std::pair<double, int>> harmonic;  // (Hz, n)
  for (int n = 0; n <= 8; ++n)
    for (int fam = 0; fam < (n == 0 ? 2 : 1); ++fam) {
      const auto m = fe::solve_harmonic_modes(section, steel,
                                              {n, fam ? fe::HarmonicFamily::sin_family : fe::HarmonicFamily::cos_family,
                                               fe::MidPlaneSymmetry::none},
                                              std::pow(2 * pi * f_cut, 2), 1.0);
      for (double w2 : m.omega2)
        for (int copy = 0; copy < (n == 0 ? 1 : 2); ++copy) harmonic.push_back({std::sqrt(std::max(w2, 0.0)) / (2 * pi), n});
    }
  std::sort(harmonic.begin(), harmonic.end());
  REQUIRE(harmonic.size() > 20);
  const int count = static_cast<int>(harmonic.size());
  std::vector<double> worst_n0, worst_n13;
  wheelset::RevolvedMesh mesh24;
  for (int segments : {24, 48}) {
    const auto mesh3d = wheelset::revolve_section(section, segments, false);
    if (segments == 24) mesh24 = mesh3d;
    CHECK(mesh3d.hex_count() == segments * section.element_count());
    const auto sys = assemble_hex20(mesh3d, steel);
    // Tube volume; the quadratic arcs over dθ ≤ 15° differ from the circle by < 1e-5 relative.
    CHECK(sys.volume == doctest::Approx(pi * (b * b - a * a) * 2 * half_length).epsilon(1e-5));
    Eigen::VectorXd values;
    Eigen::MatrixXd vectors;
    fe::shift_invert_lowest(sys.K, sys.M, count + 4, -1e4, values, vectors);
    int rigid = 0, compared = 0;
    double w0 = 0, w13 = 0;
    for (int k = 0; k < count; ++k) {
      const double f3 = std::sqrt(std::max(values[k], 0.0)) / (2 * pi);
      const auto [fa, n] = harmonic[k];
      if (fa < 1.0) {
        ++rigid;
        CHECK(f3 < 1.0);
        continue;
      }
      const double rel = std::abs(f3 / fa - 1);
      if (n == 0) w0 = std::max(w0, rel);
      else if (n <= 3) w13 = std::max(w13, rel), ++compared;
      CHECK(rel < 2e-2);  // every mode, including the few n ≥ 4 ones below f_cut
    }
    MESSAGE(segments << " segments (3D DOF " << sys.K.rows() << "): worst relative difference n = 0: " << w0
                     << ", n = 1..3 (" << compared << " modes): " << w13);
    CHECK(rigid == 6);
    CHECK(compared >= 10);
    worst_n0.push_back(w0), worst_n13.push_back(w13);
  }
  // The difference is the circumferential interpolation error of the quadratic bricks (their
  // Cartesian DOFs interpolate cos/sin((n±1)θ) fields), O(dθ^4): halving dθ must divide it by
  // ≈ 16 (require > 8). n = 0 modes vary least around the circumference (Cartesian components
  // like cos θ): their difference must stay below that of n = 1…3.
  CHECK(worst_n0[0] < worst_n13[0]);
  CHECK(worst_n0[1] < 1e-4);
  CHECK(worst_n13[0] / worst_n13[1] > 8.0);
  CHECK(worst_n13[1] < 3e-4);
  const auto& mesh3d = mesh24;

  // Export: the Abaqus text has every node and element once.
  std::ostringstream inp;
  wheelset::write_abaqus_inp(inp, mesh3d, steel.youngs_modulus, steel.poisson_ratio, steel.density, {"tube"});
  const std::string text = inp.str();
  CHECK(text.find("*ELEMENT, TYPE=C3D20, ELSET=TUBE") != std::string::npos);
  std::string last_node = std::to_string(mesh3d.nodes.size());  // (GCC 12 warns on "\n" + to_string)
  last_node.insert(0, 1, '\n');
  last_node += ", ";
  CHECK(text.find(last_node) != std::string::npos);
}

}  // namespace test_axisymmetric_vs_3d
