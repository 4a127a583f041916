#pragma once
/// A complete model ready to integrate: the first-order system plus what a run needs around
/// it — the static-equilibrium initial state, named output channels evaluated from (t, y), and
/// a per-subsystem DOF summary for `wtsim check`.
#include <string>
#include <vector>

#include "model/system/first_order_system.hpp"

namespace wtsim::system {

/// One output quantity per time record, possibly with a labelled extra dimension
/// (e.g. dimension "wheel" with labels {"left", "right"}).
struct OutputChannel {
  std::string name;       ///< NetCDF variable name, e.g. "normal_contact_force"
  std::string long_name;  ///< plot label
  std::string units;      ///< UDUNITS string, "1" for dimensionless
  std::string dimension;  ///< "" for a scalar per record
  std::vector<std::string> labels;
  [[nodiscard]] std::size_t count() const { return labels.empty() ? 1 : labels.size(); }
};

struct SubsystemInfo {
  std::string name;
  std::size_t offset;     ///< first state index
  std::size_t dof_count;  ///< generalized coordinates (the state holds 2× for [q; q̇])
};

class SimulationModel : public FirstOrderSystem {
 public:
  /// Static equilibrium under the constant loads at t = t0 (length size()).
  [[nodiscard]] virtual std::vector<double> static_equilibrium(double t0) = 0;
  [[nodiscard]] virtual std::vector<OutputChannel> output_channels() const = 0;
  /// Writes all channels, in output_channels() order, flattened (sum of counts values).
  virtual void evaluate_outputs(double t, const double* y, double* out) = 0;
  [[nodiscard]] virtual std::vector<SubsystemInfo> subsystems() const = 0;
  /// Short human description, e.g. "lumped vertical track, rigid wheel, Hertz contact".
  [[nodiscard]] virtual std::string description() const = 0;
  /// Further (name, text) facts for the output file, e.g. the mode counts and frequencies used.
  [[nodiscard]] virtual std::vector<std::pair<std::string, std::string>> attributes() const { return {}; }
};

}  // namespace wtsim::system
