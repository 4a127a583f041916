#pragma once
/// Forces of discrete rail pads on a cyclic rail in the moving frame (paper §2.2.2 eq. 27–32)
/// and their reactions on the sleepers. docs/support.md §2–3.
///
/// Pad s covers the footprint x ∈ [x_s − ℓ/2, x_s + ℓ/2] (x_s = X_s − V t, moving frame) times
/// the rail-foot bottom. Per unit area the traction on the rail is
///   t = −κ_s [β (w − d_s) + η (w_mat − ḋ_s)],  β = diag(β_x, β_y, β_z), η likewise (N/m³, N s/m³),
/// w the rail displacement at the foot bottom, w_mat = ẇ − V∂w/∂x its material velocity, d_s the
/// rigid translation of sleeper s; β, η = Table 1 per-support values / footprint area.
/// The integrals are exact: closed form in x for the cos/sin harmonics (sinc of the footprint),
/// and across the foot width the exact Gram matrix of the section's foot-bottom interpolation.
///
/// In harmonic form (two-sided index m, field g(x) = Σ G(m) e^{ik_m x}) the footprint integral is
/// a convolution in the harmonic index with the kernel
///   K(Δ) = ℓ sinc(Δ k_1 ℓ/2) Σ_s κ_s e^{iΔ k_1 x_s}.
/// Fast path (uniform pads, x_s = x_0 + s d, S = L/d): K(Δ) = S ℓ sinc(Δk_1ℓ/2) e^{iΔk_1x_0} if
/// Δ ≡ 0 (mod S), else 0 — only harmonics congruent modulo the number of bays couple.
/// Since e^{iΔk_1x_0} = e^{ik_m x_0} e^{−ik_n x_0}, in the rotated coordinates Z̃_n = e^{ik_n x_0} Z_n
/// (Z = q_c − i q_s) the uniform pad operator is time-invariant and block diagonal over the
/// classes {n ≡ ±r (mod S)}, r = 0 … S/2: the fast path builds these real blocks once (by
/// probing the congruent convolution, one unit input per class at a time) and per call only
/// rotates each pair by k_n x_0, multiplies the small blocks and rotates back; the sleeper
/// coupling is a length-S DFT over the sleepers (SleeperDft). Rotated to x_0 = 0 the pads are
/// symmetric about a sleeper, so cos and sin families do not couple (one block per parity), and
/// for 0 < r < S/2 the sin block is D K_cos D (D = ±1): one stored block serves both families
/// (RotatedPadBlocks, which also holds the tiled SIMD product).
/// General path: K(Δ) for every Δ (any factors κ_s, positions, voided pads). No allocation
/// in add_forces().
#include <complex>
#include <memory>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "model/rail/cyclic_rail_basis.hpp"
#include "model/support/foot_line.hpp"
#include "model/support/rotated_pad_blocks.hpp"
#include "model/support/sleeper_dft.hpp"
#include "model/support/support_parameters.hpp"

namespace wtsim::support {

enum class PadEvaluation {
  automatic,              ///< fast if the track is uniform, general otherwise
  fast,                   ///< time-invariant class blocks in rotated coordinates (uniform track)
  congruent_convolution,  ///< convolution over congruent harmonics at the foot points (uniform track)
  general,                ///< full convolution from per-pad kernels (any track)
};

class DiscretePadForce {
 public:
  /// Sleeper s at material position X_s = first_sleeper_x + s·d + offset_s (m). Throws
  /// std::invalid_argument on invalid parameters, or for `fast` with a non-uniform track.
  DiscretePadForce(const rail::CyclicRailBasis& basis, const SupportParameters& parameters,
                   const SleeperVariations& variations = {}, PadEvaluation evaluation = PadEvaluation::automatic,
                   double first_sleeper_x = 0.0);

  [[nodiscard]] int sleeper_count() const { return sleepers_; }
  [[nodiscard]] int mode_count() const { return modes_; }
  [[nodiscard]] bool uses_fast_path() const { return blocks_; }
  /// doubles stored in the fast-path class blocks (cost measure)
  [[nodiscard]] long block_entries() const;
  [[nodiscard]] const FootLine& foot_line() const { return foot_; }
  /// material position X_s of sleeper s, m
  [[nodiscard]] double sleeper_position(int s) const { return sleeper_x_[static_cast<std::size_t>(s)]; }
  /// per-area pad stiffness / damping in direction c (0 x, 1 y, 2 z), N/m³ and N s/m³
  [[nodiscard]] double pad_stiffness_per_area(int c) const { return beta_[c]; }
  [[nodiscard]] double pad_damping_per_area(int c) const { return eta_[c]; }

  /// modal_force (mode_count) += generalized pad forces on the rail; sleeper_force (3·sleepers,
  /// index 3s + c) += pad reactions on the sleepers, N. q, qdot: modal coordinates and their
  /// moving-frame rates; sleeper_displacement / sleeper_velocity: 3·sleepers (m, m/s).
  /// time in s, speed V in m/s.
  void add_forces(double time, double speed, std::span<const double> q, std::span<const double> qdot,
                  std::span<const double> sleeper_displacement, std::span<const double> sleeper_velocity,
                  std::span<double> modal_force, std::span<double> sleeper_force);

 private:
  using Complex = std::complex<double>;
  void synthesise(double speed, std::span<const double> q, std::span<const double> qdot);
  void convolve_fast(double x0);
  void convolve_general(double time, double speed);
  void foot_integrated_field_from_g();
  void rotation_table(double x0);
  void sleeper_terms_fast(std::span<const double> d, std::span<const double> v, std::span<double> sleeper_force);
  void sleeper_terms_general(double time, double speed, std::span<const double> d, std::span<const double> v,
                             std::span<double> sleeper_force);
  void project(std::span<double> modal_force) const;
  void build_blocks();
  void rotate_into_blocks(double speed, std::span<const double> q, std::span<const double> qdot);
  void add_block_forces(std::span<double> modal_force);

  int modes_ = 0, pairs_ = 0, sleepers_ = 0, n_max_ = 0, nf_ = 0, channels_ = 0;
  double length_ = 0.0, bay_ = 0.0, footprint_ = 0.0, k1_ = 0.0, width_ = 0.0;
  bool fast_ = true;     // uniform track: congruent machinery (DFT over sleepers) available
  bool blocks_ = false;  // fast path: class blocks
  double beta_[3] = {0, 0, 0}, eta_[3] = {0, 0, 0};
  FootLine foot_;
  std::vector<double> foot_weight_;       // b_i = Σ_j B_ij, m
  std::vector<int> pair_n_, pair_mode_;   // harmonic and first mode of each pair
  std::vector<int> harmonic_first_pair_;  // n = 0 … n_max + 1: pairs of harmonic n are [first(n), first(n + 1))
  std::vector<double> shape_, shape_b_;   // pairs × channels: s_{c,p,i} and (B s)_{c,p,i}
  std::vector<double> sinc_;              // sinc(Δ k_1 ℓ/2), Δ = 0 … 2 n_max
  std::vector<double> sleeper_x_, kappa_k_, kappa_c_;
  // work buffers (sized once)
  std::vector<Complex> g_k_, g_c_;        // two-sided fields (2 n_max + 1) × channels (stiffness / damping part)
  std::vector<Complex> f_;                // (n_max + 1) × channels: −∫Σ κχ(g − h) e^{−ik_n x}
  std::vector<Complex> kernel_k_, kernel_c_;  // general: K(Δ), Δ = 0 … 2 n_max
  SleeperDft dft_;                        // fast: sleeper coupling
  std::vector<double> h_re_, h_im_, a_re_, a_im_;  // fast: Ĥ(r), Â(r), component-major (3 × (S/2 + 1))
  std::vector<double> h_work_, reaction_work_;     // fast: β d_s + η ḋ_s and pad reactions, component-major (3 × S)
  std::vector<Complex> hs_;               // (n_max + 1) × 3 sleeper term
  std::vector<Complex> e_;                // (n_max + 1) × 3 one-sided foot-integrated field Σ_i b_i W_{c,i}(n)
  std::vector<double> pair_foot_sum_;     // pairs × 3: Σ_i (B s)_{c,p,i}
  // fast path: the class blocks (time-invariant and read-only: copies of the force share them)
  std::shared_ptr<const RotatedPadBlocks> rotated_blocks_;
  /// harmonic n: its modes [first_mode, first_mode + (n > 0 ? 2 : 1)·pairs) in the modal vector, the
  /// slots of their cos (sin) family in the rotated vectors [cos_slot, cos_slot + pairs) (sin_slot …),
  /// and the sign D of its sin family
  struct HarmonicRun {
    int first_mode = 0, pairs = 0, cos_slot = 0, sin_slot = 0;
    double sign = 1.0;
  };
  std::vector<HarmonicRun> runs_;
  std::vector<double> rotated_q_, rotated_v_, rotated_force_;  // q̃, ṽ, Q̃ (work)
  std::vector<double> cos_, sin_;         // fast: cos/sin(k_n x_0), n = 0 … n_max
};

}  // namespace wtsim::support
