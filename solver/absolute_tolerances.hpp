#pragma once
/// Absolute tolerances per state component: one value for the displacement-type states and one
/// for the rate-type states. Every model's state is [q; q̇] per subsystem, and q̇ is larger than q
/// by the frequency of the motion (m s-1 against m; modal m kg^0.5 s-1 against m kg^0.5), so one
/// scalar on both controls the displacements far more loosely than the rates.
#include <vector>

#include "model/system/first_order_system.hpp"

namespace wtsim::solver {

/// True if the model names state component `name` as a rate (the time derivative of another
/// component): modal ".qdot", wheelset and layer ".rate", lumped ".velocity", sleeper "].vx/.vy/.vz".
[[nodiscard]] bool is_rate_state(const std::string& name);

/// atol_i = displacement_tolerance for displacement-type states, rate_tolerance for rate-type
/// ones (is_rate_state). Throws std::invalid_argument if the names do not split the state into
/// two halves (a model whose names this does not know).
[[nodiscard]] std::vector<double> absolute_tolerances(const system::FirstOrderSystem& system,
                                                      double displacement_tolerance, double rate_tolerance);

}  // namespace wtsim::solver
