#pragma once
/// Continuous (smeared) support of a cyclic rail in the moving frame: the pad, the sleeper mass
/// and the ballast of the discrete track spread uniformly along x (per unit length: pad K/d over
/// the foot width, sleeper mass m_s/d, ballast K_b/d). Time-invariant and block diagonal per
/// harmonic n; part of the implicit operator. docs/support.md §4.
///
/// Extra DOFs: a smeared sleeper layer s_c(x, t) (c = x, y, z) with orthonormal axial functions
/// ψ^c_n = √(2/L) cos k_n x, ψ^s_n = √(2/L) sin k_n x (n = 0: √(1/L)), coordinates a. The layer is
/// material (moves at −V in the moving frame): its material velocity is ȧ − V G a and its
/// material acceleration ä − 2V G ȧ − V²k² a, G = [[0, k], [−k, 0]] per (cos, sin) pair — the
/// same map as the rail's D̃. Pad: energy ½∫∫ β̄ (w_foot − s)², dissipation on the material-rate
/// difference, β̄ = K_pad/(d · width), η̄ = C_pad/(d · width).
#include <string>
#include <vector>

#include "model/rail/cyclic_rail_basis.hpp"
#include "model/support/support_parameters.hpp"
#include "model/system/csc_matrix.hpp"

namespace wtsim::support {

class ContinuousSupport {
 public:
  /// cant_angle: rad, rail seat cant (support_parameters.hpp): pad and layer in the section axes,
  /// ballast along the track axes. Throws std::invalid_argument on invalid parameters.
  ContinuousSupport(const rail::CyclicRailBasis& basis, const SupportParameters& parameters, double cant_angle = 0.0);

  /// number of sleeper-layer coordinates a (the state carries a and ȧ: 2× this)
  [[nodiscard]] int layer_dof_count() const { return static_cast<int>(layer_n_.size()); }
  /// name of layer coordinate i, e.g. "layer(n=3,cos).z"
  [[nodiscard]] std::string layer_dof_name(int i) const;

  /// Triplets of the implicit operator for the state [q; q̇] at rail_offset (modes each) and
  /// [a; ȧ] at layer_offset: the support's terms in the q̈ rows (added to the rail's own) and the
  /// complete layer rows (ȧ = ȧ; ä = …). speed V in m/s.
  [[nodiscard]] std::vector<system::Triplet> implicit_triplets(double speed, int rail_offset, int layer_offset) const;

 private:
  struct Harmonic {
    int n = 0;
    std::vector<int> rail_modes;   // modes of harmonic n (basis order)
    std::vector<int> layer_dofs;   // layer coordinates of harmonic n
    Eigen::MatrixXd stiffness, damping;  // pad (+ ballast on the layer), local [rail; layer]
    Eigen::MatrixXd convective;          // 𝒟: material derivative map (rail D̃, layer G)
    Eigen::VectorXd mass;                // 1 (rail), m_s/d (layer)
  };
  std::vector<Harmonic> harmonics_;
  std::vector<int> layer_n_, layer_family_, layer_component_;
  int modes_ = 0;
};

}  // namespace wtsim::support
