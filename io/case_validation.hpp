#pragma once
/// The validation `wtsim check` performs on a resolved case, as one function so that every
/// caller (check, the members of a sweep at plan time) runs exactly the same checks: the growth
/// settings of a growth case, the model build (cross-key and plausibility constraints of the
/// factories), the integrator options, the static solve and the output size against the free
/// space. Throws InputError (exit 2) naming the key at fault.
#include <memory>
#include <string>

#include "io/case_file.hpp"
#include "io/case_plausibility.hpp"
#include "io/growth_settings.hpp"
#include "model/system/simulation_model.hpp"
#include "solver/integrator.hpp"

namespace wtsim::io {

struct CaseValidation {
  std::unique_ptr<system::SimulationModel> model;
  solver::IntegratorOptions integrator;
  OutputSizeEstimate output_size;
  bool growth = false;  ///< a growth case (wtsim grow): growth_settings is filled
  GrowthSettings growth_settings;
};

/// `output_path`: where the run would write (its file system must hold the output).
CaseValidation validate_case(const CaseParameters& c, const std::string& output_path);

}  // namespace wtsim::io
