#pragma once
/// Free–free modal basis of the (non-rotating) flexible wheelset from the axisymmetric-harmonic
/// FE of its half-section, mirrored about the mid-plane.
///
/// Every mode has a harmonic number n, a family (cos / sin, see axisymmetric_element.hpp for
/// the field convention; for n = 0 "cos" is radial–axial and "sin" torsional) and a mirror
/// symmetry about the mid-plane y = 0 (+1 symmetric, −1 antisymmetric). For n ≥ 1 the cos and
/// sin modes of one (n, symmetry, radial shape) share the same nodal amplitudes and frequency.
/// Shapes are mass-normalised over the whole (mirrored) body: ∫ρ φ_iᵀ φ_j dV = δ_ij. Rigid-body
/// modes (frequency below rigid_frequency_limit) are kept with ω = 0: n = 0 axial translation
/// (antisymmetric) and spin (symmetric); n = 1 translations across the axle (symmetric) and
/// rotations about axes across the axle (antisymmetric).
///
/// The object is plain arrays (mesh, frequencies, indices, nodal shapes) so that it can be
/// serialised and rebuilt without recomputation.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "model/fe/axisymmetric_mesh.hpp"
#include "model/fe/axisymmetric_element.hpp"

namespace wtsim::geometry {
struct WheelsetSection;
}

namespace wtsim::wheelset {

struct ModalBasisOptions {
  double max_frequency = 7000.0;          ///< keep modes with f ≤ this, Hz
  int max_harmonic = 60;                  ///< stop at this n even if modes remain below max_frequency
  double rigid_frequency_limit = 1.0;     ///< numerical modes below this are rigid (ω set to 0), Hz
  void validate() const;
};

/// The basis' modal integrals over the (mirrored) body that do not depend on the speed or the
/// loads (modal_integrals.hpp; the terms of flexible_wheelset.hpp's equation of motion), carried
/// with the basis so that the modal cache can store them; all empty when not (yet) computed.
struct WheelsetModalIntegrals {
  Eigen::MatrixXd gyroscopic;        ///< G = ∫ρ Φᵀ Φ' dV (skew), modes × modes
  Eigen::MatrixXd convective;        ///< A = ∫ρ Φ'ᵀ Φ' dV, modes × modes
  Eigen::VectorXd centrifugal_load;  ///< f = ∫ρ Φ'ᵀ (e_Y × p) dV, per Ω², m (n = 0 radial modes)
  /// Σ w (R − T) over the quadrature points (w = 2ρ × weight) of the n = 1 symmetric cos modes,
  /// 0 elsewhere: the weight's generalized force per unit modal coordinate is −g π times it.
  Eigen::VectorXd gravity_shape_sum;
  [[nodiscard]] bool sized(int modes) const {
    return gyroscopic.rows() == modes && gyroscopic.cols() == modes && convective.rows() == modes &&
           convective.cols() == modes && centrifugal_load.size() == modes && gravity_shape_sum.size() == modes;
  }
};

struct WheelsetModalBasis {
  // --- geometry (half-section, y ≥ 0) ---
  fe::AxisymmetricMesh mesh;
  fe::AxisymmetricMaterial material;
  double nominal_radius = 0.46;   ///< r0, m
  double journal_centre_y = 1.0;  ///< m
  double journal_inner_radius = 0.0;  ///< innermost material radius at the journal, m (0: solid axle)
  // --- modes (one entry per modal coordinate) ---
  std::vector<double> omega;      ///< natural angular frequency, rad/s (0 for rigid modes)
  std::vector<int> harmonic;      ///< n
  std::vector<int> family;        ///< 0 = cos, 1 = sin
  std::vector<int> symmetry;      ///< +1 symmetric, −1 antisymmetric about the mid-plane
  std::vector<int> shape;         ///< column of `shapes` (shared by a cos/sin pair)
  /// Nodal amplitudes (U_r, U_θ, U_y) of the half-section nodes, 3·node_count × shape count.
  Eigen::MatrixXd shapes;
  double build_seconds = 0;       ///< wall time of the modal solve, s
  /// K_σ per Ω² of these modes (stress_stiffening.hpp), carried with the basis so that the
  /// modal cache can store it; 0 × 0 when not (yet) computed.
  Eigen::MatrixXd stress_stiffness;
  /// G, A, f and the gravity sums of these modes (modal_integrals.hpp), carried like K_σ.
  WheelsetModalIntegrals integrals;

  [[nodiscard]] int size() const { return static_cast<int>(omega.size()); }
  [[nodiscard]] double frequency_hz(int k) const;
  [[nodiscard]] bool is_rigid(int k) const { return omega[k] == 0.0; }
  /// Consistency of the arrays (sizes, index ranges); throws std::invalid_argument.
  void validate() const;
};

/// Solves the harmonics n = 0, 1, … for both mirror symmetries until a harmonic has no mode
/// below max_frequency. Modes are ordered by frequency; a cos/sin pair is adjacent (cos first).
WheelsetModalBasis build_modal_basis(const geometry::WheelsetSection& section, const ModalBasisOptions& options);

/// Shape columns of one (n, symmetry) group and the modal indices that use them.
struct ShapeGroup {
  int n = 0, symmetry = 1;
  std::vector<int> cols;
  std::vector<int> cos_mode, sin_mode;  ///< per col; −1 if absent (n = 0 uses one of them)
};
/// The (n, symmetry) groups of a basis, ordered by (n, symmetry).
std::vector<ShapeGroup> shape_groups(const WheelsetModalBasis& b);

/// Nodal amplitudes (R, T, Y) of shape column `col` interpolated at element e, local (ξ, η).
void interpolate_shape(const WheelsetModalBasis& b, int col, int e, const double* N, double& R, double& T, double& Y);

}  // namespace wtsim::wheelset
