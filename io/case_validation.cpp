#include "io/case_validation.hpp"

#include "io/model_factory.hpp"

namespace wtsim::io {

CaseValidation validate_case(const CaseParameters& c, const std::string& output_path) {
  CaseValidation v;
  // a growth case (wtsim grow) is also validated as one: traffic, grid, wear law
  v.growth = is_growth_case(c);
  if (v.growth) v.growth_settings = growth_settings(c);
  v.model = build_model(c);
  v.integrator = integrator_options(c);
  (void)v.model->static_equilibrium(0.0);  // exercises the static solve
  v.output_size = estimate_output_size(c, *v.model);
  check_output_space(c, v.output_size, output_path);
  return v;
}

}  // namespace wtsim::io
