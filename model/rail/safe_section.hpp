#pragma once
/// Solid rail cross-section (SAFE, 2.5D): tri6 mesh with 3 displacement DOFs per node.
/// Section eigenpairs at each k from a sparse shift-invert Lanczos (Spectra
/// SymGEigsShiftSolver with an Eigen SimplicialLDLT of K(k) − σM, σ < 0); the exact number of
/// wanted modes comes first from Sylvester's inertia of K(k) − ω_max² M (count of negative
/// pivots of its LDLᵀ). Small sections (≤ dense_limit DOFs) are solved densely.
#include <array>
#include <memory>
#include <mutex>
#include <vector>

#include "model/fe/elasticity.hpp"
#include "model/fe/safe_matrices.hpp"
#include "model/fe/section_mesh.hpp"
#include "model/rail/section_model.hpp"

namespace wtsim::rail {

struct SafeSectionOptions {
  double probe_tolerance = 1e-4;  ///< m, how far outside the mesh a probe point may lie (projected)
  int dense_limit = 300;          ///< DOFs up to which the dense generalized eigen-solver is used
};

class SafeSection final : public SectionModel {
 public:
  SafeSection(fe::SectionMesh mesh, const fe::IsotropicMaterial& material, SafeSectionOptions options = {});

  [[nodiscard]] int dof_count() const override { return 3 * mesh_.node_count(); }
  [[nodiscard]] int count_modes_below(double k, double omega_max) const override;
  [[nodiscard]] SectionModes solve(double k, double omega_max) const override;
  [[nodiscard]] PointInterpolation interpolate(double y, double z) const override;
  [[nodiscard]] Eigen::SparseMatrix<double> mass_matrix() const override { return solver().mats.m; }
  [[nodiscard]] Eigen::SparseMatrix<double> stiffness_matrix(double k) const override;
  [[nodiscard]] bool is_axial_phase_dof(int dof) const override { return dof % 3 == 0; }
  [[nodiscard]] std::string description() const override;

  [[nodiscard]] const fe::SectionMesh& mesh() const { return mesh_; }
  [[nodiscard]] const fe::IsotropicMaterial& material() const { return material_; }
  [[nodiscard]] const fe::SafeMatrices& matrices() const { return solver().mats; }

  /// Rayleigh quotient Uᵀ K(k) U / Uᵀ M U (rad²/s²) with the strain energy summed element by
  /// element from strains (no cancellation): accurate even for the near-rigid low-k bending
  /// modes whose eigenvalues the global solve only gets to ≈ ε·λ_max absolutely.
  [[nodiscard]] double rayleigh_quotient(double k, const Eigen::Ref<const Eigen::VectorXd>& u) const;

 private:
  [[nodiscard]] SectionModes refined(double k, SectionModes modes) const;
  /// K(k) − σ M with the shared sparsity pattern, in the original (`permuted` = false) or the
  /// fill-reducing (AMD, computed once) DOF order used by the factorisations
  [[nodiscard]] Eigen::SparseMatrix<double> shifted(double k, double sigma, bool permuted) const;

  fe::SectionMesh mesh_;
  fe::IsotropicMaterial material_;
  SafeSectionOptions options_;
  // The FE matrices and their factorisation data are built on first use: a run whose rail basis
  // comes from the modal cache needs only the mesh (probes, foot line), not the ≈ 0.35e9
  // instructions of assembly, ordering and mass factorisation. Shared by copies; thread-safe.
  struct Solver {
    fe::SafeMatrices mats;
    fe::SafeMatrices permuted;  // P·(K0, K1, K2, M)·Pᵀ
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> perm;
    Eigen::SparseMatrix<double> mass_factor;  // L with P M Pᵀ = L Lᵀ (standard-form transformation)
  };
  struct LazySolver {
    std::once_flag once;
    std::unique_ptr<const Solver> solver;
  };
  [[nodiscard]] const Solver& solver() const;
  [[nodiscard]] Solver build_solver() const;
  std::shared_ptr<LazySolver> lazy_ = std::make_shared<LazySolver>();
  struct GaussPoint {
    int element;
    double weight;  // quadrature weight × det J, m²
    std::array<double, 6> n, dn_dy, dn_dz;
  };
  std::vector<GaussPoint> gauss_;
};

}  // namespace wtsim::rail
