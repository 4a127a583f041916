#include "model/contact/contact_solver.hpp"

#include "model/contact/hertz_patch.hpp"

namespace wtsim::contact {

WheelRailContactSolver::WheelRailContactSolver(const ContactSolverSettings& s)
    : ekp_(EkpSettings{s.youngs_modulus, s.poisson_ratio, s.virtual_penetration_factor}),
      fastsim_(FastsimSettings{s.youngs_modulus, s.poisson_ratio, s.flexibility}),
      field_(s.max_patches, s.strips, s.cells_per_strip) {}

const ContactPatchField& WheelRailContactSolver::evaluate_ekp(const ContactGapView& gap, double approach, double yaw,
                                                              WheelSide side, const Creepages& creepages, double mu) {
  ekp_.solve(gap, approach, yaw, side, field_);
  fastsim_.solve(creepages, mu, field_);
  return field_;
}

const ContactPatchField& WheelRailContactSolver::evaluate_ekp_for_load(const ContactGapView& gap, double normal_force,
                                                                       double yaw, WheelSide side,
                                                                       const Creepages& creepages, double mu) {
  ekp_.solve_for_load(gap, normal_force, yaw, side, field_);
  fastsim_.solve(creepages, mu, field_);
  return field_;
}

const ContactPatchField& WheelRailContactSolver::evaluate_hertz(const HertzSolution& hertz, WheelSide side,
                                                                const Creepages& creepages, double mu) {
  fill_hertz_patch(hertz, side, field_);
  fastsim_.solve(creepages, mu, field_);
  return field_;
}

const ContactPatchField& WheelRailContactSolver::solve_normal_ekp(const ContactGapView& gap, double approach,
                                                                  double yaw, WheelSide side) {
  ekp_.solve(gap, approach, yaw, side, field_);
  return field_;
}

const ContactPatchField& WheelRailContactSolver::solve_normal_hertz(const HertzSolution& hertz, WheelSide side) {
  fill_hertz_patch(hertz, side, field_);  // clears the tangential results
  return field_;
}

const ContactPatchField& WheelRailContactSolver::solve_tangential(const Creepages& creepages, double mu,
                                                                  double spin_pole_s) {
  fastsim_.solve(creepages, mu, field_, spin_pole_s);
  return field_;
}

}  // namespace wtsim::contact
