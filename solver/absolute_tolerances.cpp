#include "solver/absolute_tolerances.hpp"

#include <stdexcept>
#include <string>

namespace wtsim::solver {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

bool is_rate_state(const std::string& name) {
  // the names of model/system/track_system.cpp, coupled_model.cpp, lumped_vertical_model.cpp
  return ends_with(name, ".qdot") || ends_with(name, ".rate") || ends_with(name, ".velocity") ||
         ends_with(name, "].vx") || ends_with(name, "].vy") || ends_with(name, "].vz");
}

std::vector<double> absolute_tolerances(const system::FirstOrderSystem& system, double displacement_tolerance,
                                        double rate_tolerance) {
  const std::size_t n = system.size();
  std::vector<double> atol(n, displacement_tolerance);
  std::size_t rates = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (is_rate_state(system.state_name(i))) {
      atol[i] = rate_tolerance;
      ++rates;
    }
  if (2 * rates != n)
    throw std::invalid_argument("solver.absolute_tolerance_rate: the model's state names mark " + std::to_string(rates) +
                                " of " + std::to_string(n) +
                                " components as rates, not half of them; cannot tell displacements from rates "
                                "(set solver.absolute_tolerance_rate = 0)");
  return atol;
}

}  // namespace wtsim::solver
