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
///
/// Products J·y (every right-hand side) go through the structure of a harmonic instead of its
/// dense rows (add_implicit_product): a cos/sin pair is one complex coordinate z = q_cos + i q_sin
/// (the layer's axial pair turned by −i, since u_x is odd in the cos family), 𝒟 is then the
/// multiplication by −i k, and the support forces of harmonic n are
///   F = −M⁻¹ (K Z + C W),   W = Ż + i V k Z   (the material rate),
/// with K, C the real symmetric (P + 3) × (P + 3) pad/ballast matrices of one family (P pairs,
/// 3 layer components) applied to both parts of Z and W: 4 (P + 3)² multiply–adds per harmonic
/// on (P + 3)² · 2 stored values, where its dense q̈ rows hold (2P + 6) × (4P + 12).
#include <cstdint>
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

  /// The support's triplets of the implicit operator J are structured_triplets +
  /// kinematic_triplets, for the state [q; q̇] at rail_offset (modes each) and [a; ȧ] at
  /// layer_offset. speed V in m/s.
  /// The support's terms in the rail's q̈ rows (added to the rail's own) and the layer's ä rows:
  /// what add_implicit_product applies.
  [[nodiscard]] std::vector<system::Triplet> structured_triplets(double speed, int rail_offset, int layer_offset) const;
  /// The layer's kinematic rows ȧ = ȧ (unit entries: left to the compressed rows of J).
  [[nodiscard]] std::vector<system::Triplet> kinematic_triplets(int layer_offset) const;
  /// d += S y, S = structured_triplets, for the harmonics whose first q̈ row lies in [row_begin,
  /// row_end). y, d and the rows are in the rail's own layout [q; q̇; a; ȧ] (rail_offset 0,
  /// layer_offset 2 · modes). Thread-safe, no allocation. speed V in m/s.
  void add_implicit_product(double speed, const double* y, double* d, std::int64_t row_begin, std::int64_t row_end) const;
  /// values stored for add_implicit_product (padding included)
  [[nodiscard]] std::size_t product_values() const { return product_values_.size(); }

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
  // add_implicit_product's form of a harmonic: generalised coordinates j = 0 … m − 1 (the P
  // pairs, then the layer's x, y, z), each with a real and (n > 0) an imaginary part. The basis
  // orders modes by n, cos before sin, and the layer by n, cos x y z before sin x y z, so a
  // harmonic's coordinates are contiguous in the state: its pairs interleave (re, im) from
  // first_mode, its layer from layer_first. values: [K | C] column-major, rows padded to a
  // multiple of 4, scaled by −1/mass (rail rows 1, layer rows m_s/d).
  struct StructuredHarmonic {
    int pairs = 0, m = 0, padded = 0;
    bool complex = false;
    double k = 0.0;  // k_n, rad/m
    std::size_t value_offset = 0;
    int first_mode = 0;   // rail-local: its q̈ rows start at modes + first_mode (its order)
    int layer_first = 0;  // its layer's cos x among the layer coordinates
  };
  std::vector<StructuredHarmonic> structured_;  // ascending first_mode
  std::vector<double> product_values_;
  void apply_structured(const StructuredHarmonic* begin, const StructuredHarmonic* end, const double* y, double* d,
                        double speed) const;
  void build_structured();
  std::vector<int> layer_n_, layer_family_, layer_component_;
  int modes_ = 0;
};

}  // namespace wtsim::support
