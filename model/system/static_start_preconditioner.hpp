#pragma once
/// Preconditioner of the coupled model's static / rolling start (CoupledModel::start_state):
/// the track and the wheelset are linear, only the two contacts are not. So the Newton steps'
/// Jacobian is approximated by
///   A + U Wᵀ,
/// A the exact static stiffness of the linear parts (the implicit operator's position columns
/// and, for discrete support, the pads at t0, probed — the pads are linear in the state), and
/// U Wᵀ the contacts' linearised stiffness and creep damping (contact_linearisation.hpp, rank 3
/// per wheel), refreshed at every Newton iterate and inverted with A by Woodbury
/// (BlockPreconditioner). A is block diagonal:
/// - discrete support with uniform pads: the pads couple only rail harmonics n ≡ ±c (mod S)
///   (DiscretePadForce) and, with the sleeper displacements in a discrete Fourier basis over the
///   S sleepers, mode class c only with the sleeper pattern of wavenumber index c: one block per
///   class (≈ modes / (S/2) + 6 unknowns), probed by perturbing one mode of every class at once;
/// - continuous support: the operator's blocks per harmonic (modes + layer coordinates);
/// - the wheelset (modal stiffness, stress stiffening, suspension) and its spin rate.
/// With it GMRES needs a few products per Newton step instead of 50–80 (the diagonal
/// preconditioner), or thousands for the continuous layer's negative moving-frame stiffnesses.
#include <functional>
#include <memory>
#include <vector>

#include "model/system/block_preconditioner.hpp"
#include "model/system/low_rank_operator.hpp"
#include "model/system/static_equilibrium_solver.hpp"
#include "model/system/track_system.hpp"

namespace wtsim::system {

class CoupledStaticPreconditioner final : public StaticPreconditioner {
 public:
  /// L ← the explicit part linearised at (t, y) (CoupledModel::linearise_explicit_part)
  using Linearise = std::function<void(double t, const double* y, LowRankOperator& L)>;

  /// `J`: the coupled model's implicit operator (state_size square, track rows first);
  /// `pairs`: the static problem's unknowns. Returns nullptr when A has no usable block
  /// structure (a discrete rail with non-uniform pads, or not all of a rail's sleepers among the
  /// unknowns): the caller keeps the diagonal preconditioner.
  /// `stiffness_diagonal`: the solver's D (−∂R_i/∂x_i, contacts included): unknowns without
  /// stiffness of their own (the wheelset's rigid motions, held only by the contacts) get −D_i on
  /// A's diagonal so that A can be factorised.
  static std::unique_ptr<CoupledStaticPreconditioner> make(TrackSystem& track, const CscMatrix& J,
                                                           const std::vector<PositionVelocityPair>& pairs,
                                                           const std::vector<double>& stiffness_diagonal, double t0,
                                                           Linearise linearise);

  void update(double t0, const std::vector<double>& y) override;
  void solve(const double* in, double* out) const override { blocks_.solve(in, out); }
  [[nodiscard]] const BlockPreconditioner& blocks() const { return blocks_; }

 private:
  CoupledStaticPreconditioner(BlockPreconditioner blocks, std::vector<long> position_pair, std::vector<long> velocity_pair,
                              Linearise linearise);
  BlockPreconditioner blocks_;
  std::vector<long> position_pair_, velocity_pair_;  // state index → pair index (−1: not an unknown)
  Linearise linearise_;
  LowRankOperator low_rank_;
};

}  // namespace wtsim::system
