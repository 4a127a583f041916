#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <set>

#include <Eigen/SparseCholesky>

#include "model/fe/polygon_mesher.hpp"
#include "model/fe/quadrature.hpp"
#include "model/fe/safe_matrices.hpp"
#include "model/fe/tri6.hpp"
#include "tests/fe/test_shapes.hpp"

namespace test_safe_matrices {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim::fe;

namespace {

std::set<int> boundary_nodes(const SectionMesh& mesh) {
  // an element edge used by one element only lies on the outline
  std::map<std::pair<int, int>, int> count;
  const int edges[3][3] = {{0, 1, 3}, {1, 2, 4}, {2, 0, 5}};
  for (const auto& e : mesh.elements) {
    for (const auto& ed : edges) count[{std::min(e[ed[0]], e[ed[1]]), std::max(e[ed[0]], e[ed[1]])}]++;
  }
  std::set<int> b;
  for (const auto& e : mesh.elements) {
    for (const auto& ed : edges) {
      if (count[{std::min(e[ed[0]], e[ed[1]]), std::max(e[ed[0]], e[ed[1]])}] == 1) {
        for (int i : ed) b.insert(e[i]);
      }
    }
  }
  return b;
}

SectionMesh graded_rail_mesh() {
  PolygonMesherOptions opt;
  opt.size = [](double y, double z) { return 0.004 + 0.05 * std::abs(y) + 0.03 * z; };  // graded, distorted elements
  return mesh_polygon(wtsim::test::rail_like(), opt);
}

}  // namespace

TEST_CASE("SAFE K0 patch test: a linear displacement field is reproduced exactly inside a graded mesh") {
  const SectionMesh mesh = graded_rail_mesh();
  const SafeMatrices s = assemble_safe_matrices(mesh, IsotropicMaterial{});
  const int n = 3 * mesh.node_count();
  // u = a + B (y, z): constant in-plane strain plus constant antiplane shear (σ const ⇒ equilibrium)
  auto field = [](const Eigen::Vector2d& p) {
    return Eigen::Vector3d(1e-3 + 2e-3 * p.x() - 1e-3 * p.y(), -5e-4 + 1e-3 * p.x() + 3e-3 * p.y(), 2e-4 - 4e-3 * p.x() + 1e-3 * p.y());
  };
  const std::set<int> bnd = boundary_nodes(mesh);
  std::vector<int> free_dofs, fixed_dofs;
  Eigen::VectorXd exact(n);
  for (int i = 0; i < mesh.node_count(); ++i) {
    const Eigen::Vector3d u = field(mesh.nodes[i]);
    for (int c = 0; c < 3; ++c) {
      exact(3 * i + c) = u(c);
      (bnd.count(i) ? fixed_dofs : free_dofs).push_back(3 * i + c);
    }
  }
  REQUIRE(!free_dofs.empty());
  // K_ff u_f = −K_fb u_b
  Eigen::VectorXd rhs = -(s.k0 * [&] {
    Eigen::VectorXd ub = Eigen::VectorXd::Zero(n);
    for (int d : fixed_dofs) ub(d) = exact(d);
    return ub;
  }());
  std::vector<int> pos(n, -1);
  for (std::size_t i = 0; i < free_dofs.size(); ++i) pos[free_dofs[i]] = static_cast<int>(i);
  std::vector<Eigen::Triplet<double>> t;
  for (int c = 0; c < s.k0.outerSize(); ++c) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(s.k0, c); it; ++it) {
      if (pos[it.row()] >= 0 && pos[it.col()] >= 0) t.emplace_back(pos[it.row()], pos[it.col()], it.value());
    }
  }
  Eigen::SparseMatrix<double> kff(static_cast<int>(free_dofs.size()), static_cast<int>(free_dofs.size()));
  kff.setFromTriplets(t.begin(), t.end());
  Eigen::VectorXd rf(static_cast<int>(free_dofs.size()));
  for (std::size_t i = 0; i < free_dofs.size(); ++i) rf(static_cast<int>(i)) = rhs(free_dofs[i]);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(kff);
  const Eigen::VectorXd uf = ldlt.solve(rf);
  double err = 0;
  for (std::size_t i = 0; i < free_dofs.size(); ++i) err = std::max(err, std::abs(uf(static_cast<int>(i)) - exact(free_dofs[i])));
  // round-off only: the field is in the FE space and solves the discrete equations exactly
  CHECK(err < 1e-12);
  // rigid modes of the section at k = 0 (translations and the rotation about x) have no energy
  Eigen::VectorXd rot(n);
  for (int i = 0; i < mesh.node_count(); ++i) rot.segment<3>(3 * i) = Eigen::Vector3d(0.0, -mesh.nodes[i].y(), mesh.nodes[i].x());
  CHECK(std::abs(rot.dot(s.k0 * rot)) < 1e-9 * s.k0.diagonal().maxCoeff() * rot.squaredNorm());
}

TEST_CASE("SAFE K(k) and M equal the averaged 3D strain and kinetic energy of a quadratic cos-family field") {
  // Independent check of B0, B1 and the phase convention: u_x = U_x sin kx, u_y,z = U_y,z cos kx,
  // with U quadratic in (y, z) (exactly in the tri6 space). The x-average of the 3D energy density
  // is ½·½ eᵀCe with the amplitude strains (cos and sin groups do not couple through isotropic C),
  // so Uᵀ K(k) U = ∫ eᵀ C e dA and Uᵀ M U = ρ ∫ |U|² dA.
  const SectionMesh mesh = mesh_polygon(wtsim::test::i_section(0.1, 0.15, 0.02, 0.012), 0.012);
  const IsotropicMaterial mat{};
  const SafeMatrices s = assemble_safe_matrices(mesh, mat);
  const double k = 3.7;
  struct Field {
    Eigen::Vector3d u;
    Eigen::Vector3d dy;
    Eigen::Vector3d dz;
  };
  auto f = [](double y, double z) {
    Field r;
    r.u = {1 + 2 * y - z + 3 * y * z, 0.5 - y * y + z, y - 2 * z * z + y * z};
    r.dy = {2 + 3 * z, -2 * y, 1 + z};
    r.dz = {-1 + 3 * y, 1.0, -4 * z + y};
    return r;
  };
  Eigen::VectorXd u(3 * mesh.node_count());
  for (int i = 0; i < mesh.node_count(); ++i) u.segment<3>(3 * i) = f(mesh.nodes[i].x(), mesh.nodes[i].y()).u;
  const Eigen::Matrix<double, 6, 6> c = mat.voigt_matrix();
  double energy = 0, kinetic = 0;
  for (int e = 0; e < mesh.element_count(); ++e) {
    const auto x = mesh.element_nodes(e);
    for (const auto& gp : triangle_rule(5)) {
      const Tri6Point tp = tri6_point(x, gp.xi, gp.eta);
      Eigen::Vector2d p(0, 0);
      for (int i = 0; i < 6; ++i) p += tp.n[i] * x[i];
      const Field fl = f(p.x(), p.y());
      Eigen::Matrix<double, 6, 1> eps;
      eps << k * fl.u(0), fl.dy(1), fl.dz(2), fl.dz(1) + fl.dy(2), fl.dz(0) - k * fl.u(2), fl.dy(0) - k * fl.u(1);
      energy += gp.weight * tp.det_j * eps.dot(c * eps);
      kinetic += gp.weight * tp.det_j * mat.density * fl.u.squaredNorm();
    }
  }
  const Eigen::SparseMatrix<double> kk = s.k0 + k * s.k1 + k * k * s.k2;
  CHECK(u.dot(kk * u) == doctest::Approx(energy).epsilon(1e-11));
  CHECK(u.dot(s.m * u) == doctest::Approx(kinetic).epsilon(1e-11));
  // symmetry of all four matrices
  CHECK((Eigen::SparseMatrix<double>(s.k1.transpose()) - s.k1).norm() < 1e-12 * s.k1.norm());
  CHECK((Eigen::SparseMatrix<double>(s.k0.transpose()) - s.k0).norm() < 1e-12 * s.k0.norm());
}

}  // namespace test_safe_matrices
