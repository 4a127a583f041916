#pragma once
/// Real DFT over the S sleepers of a uniform track (docs/support.md §2, sleeper coupling):
///   forward:   X(r) = Σ_s x_s e^{−2πi rs/S},           r = 0 … S/2
///   synthesis: y_s  = Re Σ_{r ≤ S/2} A(r) e^{2πi rs/S}, s = 0 … S − 1
/// for a few signals at once (component-major, signal c at c·S resp. c·(S/2 + 1)).
/// Both fold the sleepers s and S − s (cos even, sin odd in s), so they work on the S/2 + 1
/// residues and half the sleepers with one precomputed (S/2 + 1)² cos and sin table, and the
/// inner loops accumulate independent outputs (vectorised, no serial reduction). S is small
/// (tens to ~100); an FFT would not pay. Both loops have an AVX2 copy chosen at load time
/// (model/core/simd_clones.hpp, bitwise equal). No allocation after construction.
#include <vector>

namespace wtsim::support {

class SleeperDft {
 public:
  SleeperDft() = default;
  SleeperDft(int sleepers, int signals);

  [[nodiscard]] int sleepers() const { return sleepers_; }
  /// S/2 + 1
  [[nodiscard]] int residues() const { return residues_; }

  /// x: signals × S; re, im: signals × residues()
  void forward(const double* x, double* re, double* im);
  /// re, im: signals × residues(); y: signals × S (overwritten)
  void synthesise(const double* re, const double* im, double* y);

 private:
  int sleepers_ = 0, residues_ = 0, signals_ = 0;
  std::vector<double> cos_, sin_;    // cos/sin(2π ab/S), a, b = 0 … S/2 (symmetric in a, b)
  std::vector<double> even_, odd_;   // work: signals × residues()
};

}  // namespace wtsim::support
