#pragma once
/// From a validated case to the objects a run needs: the model (with its physical
/// parameters converted from the case keys) and the integrator options. Constraints between
/// parameters are checked here and reported as InputError pointing at the case file.
#include <memory>

#include "io/case_file.hpp"
#include "model/excitation/roughness.hpp"
#include "model/system/simulation_model.hpp"
#include "solver/integrator.hpp"

namespace wtsim::io {

std::unique_ptr<system::SimulationModel> build_model(const CaseParameters& c);
solver::IntegratorOptions integrator_options(const CaseParameters& c);
/// The rail roughness of the case over the distance the run covers (run-in included).
/// `right_rail`: the right rail's roughness when excitation.rails = "independent".
std::shared_ptr<const excitation::Roughness> build_roughness(const CaseParameters& c, bool right_rail = false);

}  // namespace wtsim::io
