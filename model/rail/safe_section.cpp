#include "model/rail/safe_section.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/OrderingMethods>
#include <Spectra/SymEigsSolver.h>

#include "model/fe/quadrature.hpp"
#include "model/fe/tri6.hpp"

namespace wtsim::rail {
namespace {

// Factorisations run on matrices already in AMD order, so no ordering per call.
using Ldlt = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>>;

/// Shift-invert operator of the standard-form problem: with M = L Lᵀ and C = L⁻¹ K L⁻ᵀ,
/// (C − σI)⁻¹ w = Lᵀ (K − σM)⁻¹ L w. Euclidean inner products then replace the M-products of
/// the generalized Lanczos (which dominated its cost). Spectra op interface.
class StandardShiftInvert {
 public:
  using Scalar = double;
  StandardShiftInvert(const Ldlt& ldlt, const Eigen::SparseMatrix<double>& l) : ldlt_(ldlt), l_(l), tmp_(l.rows()) {}
  [[nodiscard]] Eigen::Index rows() const { return l_.rows(); }
  [[nodiscard]] Eigen::Index cols() const { return l_.rows(); }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, rows());
    tmp_.noalias() = l_ * x;
    tmp_ = ldlt_.solve(tmp_);
    y.noalias() = l_.transpose() * tmp_;
  }

 private:
  const Ldlt& ldlt_;
  const Eigen::SparseMatrix<double>& l_;
  mutable Eigen::VectorXd tmp_;
};

void check_k(double k, double omega_max) {
  if (!std::isfinite(k) || k < 0.0)
    throw std::invalid_argument("SAFE section: wavenumber k = " + std::to_string(k) + " 1/m, expected finite >= 0");
  if (!(omega_max > 0.0) || !std::isfinite(omega_max))
    throw std::invalid_argument("SAFE section: omega_max = " + std::to_string(omega_max) + " rad/s, expected > 0");
}

SectionModes sorted_modes(const Eigen::VectorXd& lambda, const Eigen::MatrixXd& vectors, const Eigen::SparseMatrix<double>& m,
                          double omega_max, int expected) {
  std::vector<int> idx(static_cast<std::size_t>(lambda.size()));
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](int a, int b) { return lambda(a) < lambda(b); });
  const double lmax = omega_max * omega_max;
  std::vector<int> keep;
  for (int i : idx) {
    if (lambda(i) < lmax && static_cast<int>(keep.size()) < expected) keep.push_back(i);
  }
  if (static_cast<int>(keep.size()) != expected) {
    // never lose a mode silently (e.g. a missed copy of a multiple eigenvalue)
    throw std::runtime_error("SAFE section: eigen-solve returned " + std::to_string(keep.size()) + " modes below omega_max, but " +
                             std::to_string(expected) + " exist (Sylvester count)");
  }
  SectionModes out;
  out.omega.resize(static_cast<Eigen::Index>(keep.size()));
  out.shapes.resize(vectors.rows(), static_cast<Eigen::Index>(keep.size()));
  for (std::size_t c = 0; c < keep.size(); ++c) {
    const Eigen::Index ci = static_cast<Eigen::Index>(c);
    // rigid-body eigenvalues come out as ±round-off; they are zero frequencies
    out.omega(ci) = std::sqrt(std::max(lambda(keep[c]), 0.0));
    Eigen::VectorXd u = vectors.col(keep[c]);
    u /= std::sqrt(u.dot(m * u));
    out.shapes.col(ci) = u;
  }
  return out;
}

}  // namespace

SafeSection::SafeSection(fe::SectionMesh mesh, const fe::IsotropicMaterial& material, SafeSectionOptions options)
    : mesh_(std::move(mesh)), material_(material), options_(options) {
  if (mesh_.element_count() == 0) throw std::invalid_argument("SAFE section: the cross-section mesh has no elements");
  for (int e = 0; e < mesh_.element_count(); ++e) {
    const auto x = mesh_.element_nodes(e);
    for (const auto& gp : fe::triangle_rule(4)) {
      const fe::Tri6Point tp = fe::tri6_point(x, gp.xi, gp.eta);
      gauss_.push_back({e, gp.weight * tp.det_j, tp.n, tp.dn_dy, tp.dn_dz});
    }
  }
}

const SafeSection::Solver& SafeSection::solver() const {
  std::call_once(lazy_->once, [&] { lazy_->solver = std::make_unique<const Solver>(build_solver()); });
  return *lazy_->solver;
}

SafeSection::Solver SafeSection::build_solver() const {
  Solver sv;
  sv.mats = fe::assemble_safe_matrices(mesh_, material_);
  const auto same = [](const Eigen::SparseMatrix<double>& a, const Eigen::SparseMatrix<double>& b) {
    return a.nonZeros() == b.nonZeros() &&
           std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1, b.outerIndexPtr()) &&
           std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), b.innerIndexPtr());
  };
  const auto& mats = sv.mats;
  if (!same(mats.k0, mats.k1) || !same(mats.k0, mats.k2) || !same(mats.k0, mats.m))
    throw std::logic_error("SAFE section: matrices do not share one sparsity pattern");
  // fill-reducing order from the common pattern, once
  Eigen::AMDOrdering<int> amd;
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> pinv;
  amd(mats.k0, pinv);
  sv.perm = pinv.inverse();
  const auto twist = [&](const Eigen::SparseMatrix<double>& a) {
    Eigen::SparseMatrix<double> b = sv.perm * a * sv.perm.transpose();
    b.makeCompressed();
    return b;
  };
  sv.permuted = {twist(mats.k0), twist(mats.k1), twist(mats.k2), twist(mats.m)};
  const auto& permuted = sv.permuted;
  if (!same(permuted.k0, permuted.k1) || !same(permuted.k0, permuted.k2) || !same(permuted.k0, permuted.m))
    throw std::logic_error("SAFE section: permuted matrices do not share one sparsity pattern");
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>> mllt(permuted.m);
  if (mllt.info() != Eigen::Success) throw std::runtime_error("SAFE section: mass matrix is not positive definite");
  sv.mass_factor = mllt.matrixL();
  return sv;
}

double SafeSection::rayleigh_quotient(double k, const Eigen::Ref<const Eigen::VectorXd>& u) const {
  const double lam = material_.lame_lambda(), mu = material_.shear_modulus();
  double energy = 0.0;
  for (const GaussPoint& g : gauss_) {
    const auto& el = mesh_.elements[static_cast<std::size_t>(g.element)];
    // strain amplitudes of the cos family (see safe_matrices.hpp)
    double exx = 0, eyy = 0, ezz = 0, gyz = 0, gxz = 0, gxy = 0;
    for (int i = 0; i < 6; ++i) {
      const int d = 3 * el[static_cast<std::size_t>(i)];
      const double ux = u(d), uy = u(d + 1), uz = u(d + 2);
      exx += k * g.n[i] * ux;
      eyy += g.dn_dy[i] * uy;
      ezz += g.dn_dz[i] * uz;
      gyz += g.dn_dz[i] * uy + g.dn_dy[i] * uz;
      gxz += g.dn_dz[i] * ux - k * g.n[i] * uz;
      gxy += g.dn_dy[i] * ux - k * g.n[i] * uy;
    }
    const double tr = exx + eyy + ezz;
    energy += g.weight * (lam * tr * tr + 2 * mu * (exx * exx + eyy * eyy + ezz * ezz) + mu * (gyz * gyz + gxz * gxz + gxy * gxy));
  }
  return energy / u.dot(solver().mats.m * u);
}

Eigen::SparseMatrix<double> SafeSection::shifted(double k, double sigma, bool permuted) const {
  const fe::SafeMatrices& src = permuted ? solver().permuted : solver().mats;
  Eigen::SparseMatrix<double> a = src.k0;
  double* v = a.valuePtr();
  const double* v1 = src.k1.valuePtr();
  const double* v2 = src.k2.valuePtr();
  const double* vm = src.m.valuePtr();
  for (Eigen::Index i = 0; i < a.nonZeros(); ++i) v[i] += k * v1[i] + k * k * v2[i] - sigma * vm[i];
  return a;
}

Eigen::SparseMatrix<double> SafeSection::stiffness_matrix(double k) const { return shifted(k, 0.0, false); }

int SafeSection::count_modes_below(double k, double omega_max) const {
  check_k(k, omega_max);
  Ldlt ldlt(shifted(k, omega_max * omega_max, true));
  if (ldlt.info() != Eigen::Success)
    throw std::runtime_error("SAFE section: LDL^T of K(k) - omega_max^2 M failed at k = " + std::to_string(k));
  // Sylvester: P(K − σM)Pᵀ = L D Lᵀ is a congruence, so #negative pivots = #eigenvalues < σ
  return static_cast<int>((ldlt.vectorD().array() < 0.0).count());
}

SectionModes SafeSection::solve(double k, double omega_max) const {
  const int wanted = count_modes_below(k, omega_max);
  const int n = dof_count();
  if (wanted == 0) return {Eigen::VectorXd(0), Eigen::MatrixXd(n, 0)};
  if (n <= options_.dense_limit || 3 * wanted >= n) {
    const fe::SafeMatrices& mats = solver().mats;
    const Eigen::MatrixXd kd(stiffness_matrix(k)), md(mats.m);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(kd, md);
    if (es.info() != Eigen::Success) throw std::runtime_error("SAFE section: dense eigen-solve failed at k = " + std::to_string(k));
    return refined(k, sorted_modes(es.eigenvalues(), es.eigenvectors(), mats.m, omega_max, wanted));
  }
  // σ below the spectrum keeps K − σM positive definite (rigid modes at k = 0 included)
  const double sigma = -1e-2 * omega_max * omega_max;
  Ldlt ldlt(shifted(k, sigma, true));
  if (ldlt.info() != Eigen::Success) throw std::runtime_error("SAFE section: LDL^T for shift-invert failed at k = " + std::to_string(k));
  StandardShiftInvert op(ldlt, solver().mass_factor);
  const int ncv = std::min(n, std::max(2 * wanted + 1, wanted + 24));
  Spectra::SymEigsSolver<StandardShiftInvert> eig(op, wanted, ncv);
  eig.init();
  const int nconv = static_cast<int>(eig.compute(Spectra::SortRule::LargestMagn, 2000, 1e-11));
  if (eig.info() != Spectra::CompInfo::Successful || nconv < wanted) {
    throw std::runtime_error("SAFE section: shift-invert Lanczos converged " + std::to_string(nconv) + " of " +
                             std::to_string(wanted) + " modes at k = " + std::to_string(k) + " 1/m");
  }
  // ν = 1/(λ − σ); eigenvectors z = L⁻ᵀ w, then back to the mesh DOF order
  const Eigen::VectorXd lambda = (1.0 / eig.eigenvalues().array() + sigma).matrix();
  const Eigen::MatrixXd z = solver().mass_factor.transpose().triangularView<Eigen::Upper>().solve(eig.eigenvectors());
  const Eigen::MatrixXd vectors = solver().perm.transpose() * z;
  return refined(k, sorted_modes(lambda, vectors, solver().mats.m, omega_max, wanted));
}
SectionModes SafeSection::refined(double k, SectionModes modes) const {
  // eigenvalues from the global factorisation carry an absolute error ≈ ε·λ_max; the
  // element-wise Rayleigh quotient of the (accurate) eigenvector removes it
  for (Eigen::Index i = 0; i < modes.omega.size(); ++i) modes.omega(i) = std::sqrt(rayleigh_quotient(k, modes.shapes.col(i)));
  // keep ascending order (refinement only moves eigenvalues by round-off-level amounts)
  for (Eigen::Index i = 1; i < modes.omega.size(); ++i) {
    for (Eigen::Index j = i; j > 0 && modes.omega(j) < modes.omega(j - 1); --j) {
      std::swap(modes.omega(j), modes.omega(j - 1));
      modes.shapes.col(j).swap(modes.shapes.col(j - 1));
    }
  }
  return modes;
}

PointInterpolation SafeSection::interpolate(double y, double z) const {
  const fe::MeshLocation loc = mesh_.locate(y, z, options_.probe_tolerance);
  const fe::Tri6Shape s = fe::tri6_shape(loc.xi, loc.eta);
  PointInterpolation p;
  for (int c = 0; c < 3; ++c) {
    for (int i = 0; i < 6; ++i) p.terms[c].emplace_back(3 * mesh_.elements[loc.element][i] + c, s.n[i]);
  }
  return p;
}

std::string SafeSection::description() const {
  return "SAFE solid section: " + std::to_string(mesh_.element_count()) + " tri6 elements, " +
         std::to_string(mesh_.node_count()) + " nodes, " + std::to_string(dof_count()) + " DOFs";
}

}  // namespace wtsim::rail
