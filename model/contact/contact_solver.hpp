#pragma once
/// One wheel–rail contact evaluation: normal problem (EKP on the undeformed gap, or Hertz) plus
/// FASTSIM on the same strip/cell grid. Owns its workspace (sized at construction), so an
/// evaluation in the time integrator's right-hand side does not allocate.
#include "model/contact/contact_gap.hpp"
#include "model/contact/contact_patch.hpp"
#include "model/contact/ekp.hpp"
#include "model/contact/fastsim.hpp"
#include "model/contact/hertz.hpp"

namespace wtsim::contact {

struct ContactSolverSettings {
  double youngs_modulus = 0.0;             ///< E, Pa, required
  double poisson_ratio = -1.0;             ///< ν, required, in [0, 0.5)
  int strips = 19;                         ///< strips per patch (paper §2.3.2: 19)
  int cells_per_strip = 20;                ///< cells per strip along x
  int max_patches = 4;                     ///< capacity for separate patches of one contact
  double virtual_penetration_factor = 0.5; ///< EKP ε (paper: 0.5)
  FlexibilityModel flexibility = FlexibilityModel::three_flexibilities;
};

class WheelRailContactSolver {
 public:
  explicit WheelRailContactSolver(const ContactSolverSettings& settings);

  /// EKP + FASTSIM at approach δ, m, wheelset yaw ψ, rad. The returned field stays valid until
  /// the next call. δ ≤ 0: all zero, n_patches = 0.
  const ContactPatchField& evaluate_ekp(const ContactGapView& gap, double approach, double yaw, WheelSide side,
                                        const Creepages& creepages, double friction_coefficient);
  /// EKP + FASTSIM at a prescribed normal load, N (> 0), for statics and single-contact queries.
  const ContactPatchField& evaluate_ekp_for_load(const ContactGapView& gap, double normal_force, double yaw,
                                                 WheelSide side, const Creepages& creepages,
                                                 double friction_coefficient);
  /// Hertz + FASTSIM on the Hertz ellipse.
  const ContactPatchField& evaluate_hertz(const HertzSolution& hertz, WheelSide side, const Creepages& creepages,
                                          double friction_coefficient);

  /// The two halves of an evaluation, for callers that place the tangential problem at a
  /// reference found from the normal solution (contact_reference.hpp): normal problem only
  /// (tangential results cleared), then FASTSIM with the spin pole at gap coordinate
  /// `spin_pole_s`, m.
  const ContactPatchField& solve_normal_ekp(const ContactGapView& gap, double approach, double yaw, WheelSide side);
  const ContactPatchField& solve_normal_hertz(const HertzSolution& hertz, WheelSide side);
  /// Scale the normal pressure of the last normal solve (ContactPatchField::scale_normal_pressure).
  const ContactPatchField& scale_normal_pressure(double factor) {
    field_.scale_normal_pressure(factor);
    return field_;
  }
  const ContactPatchField& solve_tangential(const Creepages& creepages, double friction_coefficient,
                                            double spin_pole_s);

  [[nodiscard]] const ContactPatchField& field() const { return field_; }
  [[nodiscard]] const EkpNormalSolver& normal_solver() const { return ekp_; }
  [[nodiscard]] const Fastsim& tangential_solver() const { return fastsim_; }

 private:
  EkpNormalSolver ekp_;
  Fastsim fastsim_;
  ContactPatchField field_;
};

}  // namespace wtsim::contact
