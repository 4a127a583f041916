#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include "model/fe/polygon_mesher.hpp"
#include "model/fe/quadrature.hpp"
#include "model/fe/tri6.hpp"
#include "model/rail/safe_section.hpp"
#include "tests/fe/test_shapes.hpp"

namespace test_safe_vs_3d {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {

struct ShiftInvert {  // y = (K − σM)⁻¹ x from a Cholesky factorisation (Spectra op interface)
  using Scalar = double;
  const Eigen::SimplicialLLT<Eigen::SparseMatrix<double>>& llt;
  Eigen::Index n;
  [[nodiscard]] Eigen::Index rows() const { return n; }
  [[nodiscard]] Eigen::Index cols() const { return n; }
  void set_shift(double) {}
  void perform_op(const double* x, double* y) const {
    Eigen::Map<Eigen::VectorXd>(y, n) = llt.solve(Eigen::Map<const Eigen::VectorXd>(x, n));
  }
};

// Lowest `count` eigenfrequencies (rad/s) of a full 3D FE model of the section extruded over
// length L with periodic ends: 18-node prisms (tri6 × 3-node line), standard 3D small-strain
// B-matrix, full Gauss quadrature (6-point triangle × 3-point line). Written independently of
// the SAFE assembly (no K0/K1/K2 reuse).
std::vector<double> periodic_3d_frequencies(const fe::SectionMesh& mesh, const fe::IsotropicMaterial& mat, double length,
                                            int axial_elements, int count) {
  const int n2 = mesh.node_count();
  const int layers = 2 * axial_elements;
  const int ndof = 3 * n2 * layers;
  const double hx = length / axial_elements;
  const Eigen::Matrix<double, 6, 6> c = mat.voigt_matrix();
  std::vector<Eigen::Triplet<double>> tk, tm;
  const auto& gl = fe::gauss_legendre(3);
  for (int e = 0; e < mesh.element_count(); ++e) {
    const auto x = mesh.element_nodes(e);
    for (int a = 0; a < axial_elements; ++a) {
      Eigen::Matrix<double, 54, 54> ke = Eigen::Matrix<double, 54, 54>::Zero(), me = Eigen::Matrix<double, 54, 54>::Zero();
      for (const auto& gt : fe::triangle_rule(4)) {
        const fe::Tri6Point tp = fe::tri6_point(x, gt.xi, gt.eta);
        for (const auto& g1 : gl) {
          const double z = g1.s;
          const double l[3] = {0.5 * z * (z - 1), 1 - z * z, 0.5 * z * (z + 1)};
          const double dl[3] = {(z - 0.5) * 2 / hx, -2 * z * 2 / hx, (z + 0.5) * 2 / hx};
          const double w = gt.weight * tp.det_j * g1.weight * hx / 2;
          Eigen::Matrix<double, 6, 54> b = Eigen::Matrix<double, 6, 54>::Zero();
          Eigen::Matrix<double, 18, 1> nn;
          for (int ia = 0; ia < 3; ++ia) {
            for (int i = 0; i < 6; ++i) {
              const int loc = ia * 6 + i;
              const double dx = tp.n[i] * dl[ia], dy = tp.dn_dy[i] * l[ia], dz = tp.dn_dz[i] * l[ia];
              nn(loc) = tp.n[i] * l[ia];
              const int ux = 3 * loc, uy = ux + 1, uz = ux + 2;
              b(0, ux) = dx;                    // ε_xx
              b(1, uy) = dy;                    // ε_yy
              b(2, uz) = dz;                    // ε_zz
              b(3, uy) = dz, b(3, uz) = dy;     // γ_yz
              b(4, ux) = dz, b(4, uz) = dx;     // γ_xz
              b(5, ux) = dy, b(5, uy) = dx;     // γ_xy
            }
          }
          ke.noalias() += w * b.transpose() * c * b;
          for (int p = 0; p < 18; ++p)
            for (int q = 0; q < 18; ++q)
              for (int d = 0; d < 3; ++d) me(3 * p + d, 3 * q + d) += w * mat.density * nn(p) * nn(q);
        }
      }
      int gdof[54];
      for (int ia = 0; ia < 3; ++ia) {
        const int layer = (2 * a + ia) % layers;  // periodic: the last layer is the first
        for (int i = 0; i < 6; ++i)
          for (int d = 0; d < 3; ++d) gdof[3 * (ia * 6 + i) + d] = 3 * (layer * n2 + mesh.elements[e][i]) + d;
      }
      for (int p = 0; p < 54; ++p)
        for (int q = 0; q < 54; ++q) {
          tk.emplace_back(gdof[p], gdof[q], ke(p, q));
          tm.emplace_back(gdof[p], gdof[q], me(p, q));
        }
    }
  }
  Eigen::SparseMatrix<double> k(ndof, ndof), m(ndof, ndof);
  k.setFromTriplets(tk.begin(), tk.end());
  m.setFromTriplets(tm.begin(), tm.end());
  using BOp = Spectra::SparseSymMatProd<double>;
  const double sigma = -1e4;  // below the rigid-body modes: K − σM is positive definite
  const Eigen::SparseMatrix<double> shifted = k - sigma * m;
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>> llt(shifted);
  REQUIRE(llt.info() == Eigen::Success);
  ShiftInvert op{llt, ndof};
  BOp bop(m);
  Spectra::SymGEigsShiftSolver<ShiftInvert, BOp, Spectra::GEigsMode::ShiftInvert> eig(op, bop, count, 3 * count, sigma);
  eig.init();
  eig.compute(Spectra::SortRule::LargestMagn, 1000, 1e-12);
  REQUIRE(eig.info() == Spectra::CompInfo::Successful);
  std::vector<double> w;
  for (int i = 0; i < count; ++i) w.push_back(std::sqrt(std::max(eig.eigenvalues()(i), 0.0)));
  std::sort(w.begin(), w.end());
  return w;
}

}  // namespace

TEST_CASE("SAFE section modes at k = 2πn/L match a full 3D periodic FE model, with h⁴ axial convergence") {
  const fe::IsotropicMaterial mat{};
  const fe::SectionMesh mesh = fe::mesh_polygon(test::i_section(0.06, 0.08, 0.015, 0.012), 0.02);
  const rail::SafeSection safe(mesh, mat);
  const double length = 0.6;
  const int count = 24;
  // SAFE reference: every harmonic n ≥ 1 gives a cos/sin pair, n = 0 single modes
  std::vector<double> ref;
  for (int n = 0; n <= 12; ++n) {
    const auto m = safe.solve(2 * std::numbers::pi * n / length, 2 * std::numbers::pi * 30000.0);
    for (int j = 0; j < m.omega.size(); ++j) {
      ref.push_back(m.omega(j));
      if (n > 0) ref.push_back(m.omega(j));
    }
  }
  std::sort(ref.begin(), ref.end());
  REQUIRE(ref.size() > static_cast<std::size_t>(count));
  double max_err[2] = {0, 0};
  std::vector<double> errs[2];
  const int axial[2] = {6, 12};
  for (int r = 0; r < 2; ++r) {
    const auto w3d = periodic_3d_frequencies(mesh, mat, length, axial[r], count);
    for (int i = 0; i < count; ++i) {
      if (ref[static_cast<std::size_t>(i)] < 1.0) {  // the 4 rigid-body modes of n = 0
        CHECK(w3d[static_cast<std::size_t>(i)] < 1.0);
        continue;
      }
      const double err = w3d[static_cast<std::size_t>(i)] / ref[static_cast<std::size_t>(i)] - 1;
      // the 3D space is a subspace of the SAFE one (exact in x): Rayleigh–Ritz upper bounds
      CHECK(err > -1e-9);
      max_err[r] = std::max(max_err[r], err);
      errs[r].push_back(err);
    }
    MESSAGE(axial[r], " axial elements: max relative frequency error over the lowest ", count, " modes = ", max_err[r],
            " (highest mode ", ref[count - 1] / (2 * std::numbers::pi), " Hz)");
  }
  // every mode converges (per-mode error ratio well above 1; the h⁴ asymptote is 16)
  // (n = 0 modes are constant in x, exactly represented: error at round-off level in both)
  for (std::size_t i = 0; i < errs[0].size(); ++i) {
    if (errs[0][i] > 1e-9) CHECK(errs[0][i] > 4.0 * errs[1][i]);
    else CHECK(std::abs(errs[1][i]) < 1e-9);
  }
  // quadratic axial elements: eigenvalue error O(h⁴) ⇒ ratio → 16 when h is halved
  CHECK(max_err[0] / max_err[1] > 10.0);
}

}  // namespace test_safe_vs_3d
