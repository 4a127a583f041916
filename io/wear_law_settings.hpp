#pragma once
/// The wear law of a case: the wear.* keys (io/parameter_schema.cpp) as model parameters.
#include "io/case_file.hpp"
#include "model/wear/wear_law.hpp"

namespace wtsim::io {

/// Throws InputError naming the key for coefficients that are inconsistent with each other
/// (single values are range-checked by the schema already).
wear::WearLawParameters wear_law_parameters(const CaseParameters& c);

}  // namespace wtsim::io
