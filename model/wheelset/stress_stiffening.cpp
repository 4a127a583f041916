#include "model/wheelset/stress_stiffening.hpp"

#include <Eigen/SparseCholesky>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "model/fe/axisymmetric_modes.hpp"

namespace wtsim::wheelset {
namespace {
constexpr double pi = std::numbers::pi;
}  // namespace

Eigen::MatrixXd centrifugal_stress_stiffness(const WheelsetModalBasis& b) {
  const int m = b.size();
  Eigen::MatrixXd Ks = Eigen::MatrixXd::Zero(m, m);
  const auto& mesh = b.mesh;
  // Centrifugal prestress per Ω²: n = 0 radial–axial, symmetric about the mid-plane (which also
  // removes the axial rigid translation), body force ρ r e_r.
  const fe::HarmonicProblem p0{0, fe::HarmonicFamily::cos_family, fe::MidPlaneSymmetry::symmetric};
  const auto map = fe::make_harmonic_dof_map(mesh, p0);
  const auto mats = fe::assemble_harmonic_matrices(mesh, b.material, p0, map);
  Eigen::VectorXd F = Eigen::VectorXd::Zero(map.count);
  std::vector<fe::ElementSample> samples;
  for (int e = 0; e < mesh.element_count(); ++e) {
    fe::element_samples(mesh, e, samples);
    for (const auto& s : samples)
      for (int a = 0; a < s.nodes; ++a) {
        const int gi = 3 * mesh.elements[e][a];
        if (map.index[gi] >= 0) F[map.index[gi]] += map.coeff[gi] * 2 * pi * s.weight * b.material.density * s.r * s.N[a];
      }
  }
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(mats.K);
  if (ldlt.info() != Eigen::Success) throw std::runtime_error("flexible wheelset: centrifugal prestress solve failed");
  const Eigen::VectorXd x = ldlt.solve(F);
  std::vector<double> nodal(3 * mesh.node_count(), 0.0);
  for (int i = 0; i < 3 * mesh.node_count(); ++i)
    if (map.index[i] >= 0) nodal[i] = map.coeff[i] * x[map.index[i]];
  std::vector<std::vector<fe::AxisymmetricStress>> stress(mesh.element_count());
  for (int e = 0; e < mesh.element_count(); ++e) fe::axisymmetric_n0_stress(mesh, e, b.material, nodal.data(), stress[e]);

  const auto groups = shape_groups(b);
  fe::ElementMatrix Kg;
  Eigen::Matrix<double, 24, Eigen::Dynamic> phi;
  for (const auto& grp : groups) {
    const int ng = static_cast<int>(grp.cols.size());
    // n = 0: radial–axial shapes with cos-family weights, torsional ones with sin-family weights
    // (no cross terms, see the derivation); n ≥ 1: one computation serves both families.
    for (int fam = 0; fam < (grp.n == 0 ? 2 : 1); ++fam) {
      std::vector<int> sel;
      for (int i = 0; i < ng; ++i)
        if (grp.n > 0 || (fam == 0 ? grp.cos_mode[i] : grp.sin_mode[i]) >= 0) sel.push_back(i);
      if (sel.empty()) continue;
      const auto w = fe::harmonic_weights(grp.n, fam ? fe::HarmonicFamily::sin_family : fe::HarmonicFamily::cos_family);
      Eigen::MatrixXd Kgrp = Eigen::MatrixXd::Zero(sel.size(), sel.size());
      phi.resize(24, static_cast<Eigen::Index>(sel.size()));
      for (int e = 0; e < mesh.element_count(); ++e) {
        fe::axisymmetric_geometric_stiffness(mesh, e, grp.n, w, stress[e].data(), Kg);
        const int nd = 3 * fe::AxisymmetricMesh::nodes_of(mesh.types[e]);
        phi.setZero();
        for (std::size_t c = 0; c < sel.size(); ++c)
          for (int i = 0; i < nd; ++i) phi(i, c) = b.shapes(3 * mesh.elements[e][i / 3] + i % 3, grp.cols[sel[c]]);
        Kgrp.noalias() += 2.0 * phi.topRows(nd).transpose() * Kg.topLeftCorner(nd, nd) * phi.topRows(nd);
      }
      for (std::size_t i = 0; i < sel.size(); ++i)
        for (std::size_t j = 0; j < sel.size(); ++j) {
          if (grp.n == 0) {
            const auto& idx = fam == 0 ? grp.cos_mode : grp.sin_mode;
            Ks(idx[sel[i]], idx[sel[j]]) = Kgrp(i, j);
          } else {
            Ks(grp.cos_mode[sel[i]], grp.cos_mode[sel[j]]) = Kgrp(i, j);
            Ks(grp.sin_mode[sel[i]], grp.sin_mode[sel[j]]) = Kgrp(i, j);
          }
        }
    }
  }
  return Ks;
}

}  // namespace wtsim::wheelset
