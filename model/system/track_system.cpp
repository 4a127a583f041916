#include "model/system/track_system.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wtsim::system {

TrackSystem::TrackSystem(std::vector<TrackRailSetup> rails, double speed, std::vector<MovingPointLoad> loads) : speed_(speed) {
  if (!(speed >= 0.0) || !std::isfinite(speed))
    throw std::invalid_argument("track system: speed = " + std::to_string(speed) + " m/s, expected a finite value >= 0");
  if (rails.empty()) throw std::invalid_argument("track system: at least one rail is needed");
  std::vector<Triplet> triplets;
  std::vector<Triplet> structured;  // continuous supports' terms: in J, applied by add_structured_product
  for (auto& setup : rails) {
    if (!setup.basis) throw std::invalid_argument("track system: rail '" + setup.name + "' has no modal basis");
    if (!(std::abs(setup.cant_angle) < 0.2))
      throw std::invalid_argument("track system: rail '" + setup.name + "' cant angle = " + std::to_string(setup.cant_angle) +
                                  " rad, expected |cant| < 0.2 rad");
    Rail r;
    r.offset = size_;
    r.modes = setup.basis->mode_count();
    auto rail_t = setup.basis->implicit_operator_triplets(speed, static_cast<int>(size_));
    triplets.insert(triplets.end(), rail_t.begin(), rail_t.end());
    if (setup.kind == SupportKind::continuous) {
      r.continuous = std::make_unique<support::ContinuousSupport>(*setup.basis, setup.supports, setup.cant_angle);
      const int nl = r.continuous->layer_dof_count();
      const int layer_offset = static_cast<int>(size_) + 2 * r.modes;
      auto t = r.continuous->structured_triplets(speed, static_cast<int>(size_), layer_offset);
      structured.insert(structured.end(), t.begin(), t.end());
      t = r.continuous->kinematic_triplets(layer_offset);
      triplets.insert(triplets.end(), t.begin(), t.end());
      size_ += static_cast<std::size_t>(2 * r.modes + 2 * nl);
      r.end = size_;
      r.setup = std::move(setup);
      rails_.push_back(std::move(r));
      continue;
    }
    // the second rail of a symmetric track has the same pads: copy the first one's (its class
    // blocks are shared) instead of building them again
    const auto same_pads = std::find_if(rails_.begin(), rails_.end(), [&](const Rail& o) {
      return o.pads && o.setup.basis == setup.basis && o.setup.supports == setup.supports &&
             o.setup.variations == setup.variations && o.setup.evaluation == setup.evaluation &&
             o.setup.first_sleeper_x == setup.first_sleeper_x;
    });
    r.pads = same_pads != rails_.end()
                 ? std::make_unique<support::DiscretePadForce>(*same_pads->pads)
                 : std::make_unique<support::DiscretePadForce>(*setup.basis, setup.supports, setup.variations,
                                                               setup.evaluation, setup.first_sleeper_x);
    const int ns = r.pads->sleeper_count();
    r.sleeper_force.assign(static_cast<std::size_t>(3 * ns), 0.0);
    // sleeper rows: ḋ = v, v̇ = (−K_b d − C_b v)/m_s (+ pad reaction, explicit); d in the seat
    // axes, K_b, C_b the track-axis ballast turned into them (diagonal when upright)
    const int d0 = static_cast<int>(size_) + 2 * r.modes, v0 = d0 + 3 * ns;
    const support::SupportParameters& sp = setup.supports;
    const Eigen::Matrix3d kb = support::seat_axes_tensor(
        {sp.ballast_longitudinal.stiffness, sp.ballast_lateral.stiffness, sp.ballast_vertical.stiffness}, setup.cant_angle);
    const Eigen::Matrix3d cb = support::seat_axes_tensor(
        {sp.ballast_longitudinal.damping, sp.ballast_lateral.damping, sp.ballast_vertical.damping}, setup.cant_angle);
    const double ms = sp.sleeper_mass;
    for (int s = 0; s < ns; ++s)
      for (int c = 0; c < 3; ++c) {
        const int i = 3 * s + c;
        triplets.push_back({d0 + i, v0 + i, 1.0});
        triplets.push_back({v0 + i, d0 + i, -kb(c, c) / ms});
        triplets.push_back({v0 + i, v0 + i, -cb(c, c) / ms});
        for (int c2 = 0; c2 < 3; ++c2) {
          if (c2 == c) continue;
          const int j = 3 * s + c2;
          if (kb(c, c2) != 0.0) triplets.push_back({v0 + i, d0 + j, -kb(c, c2) / ms});
          if (cb(c, c2) != 0.0) triplets.push_back({v0 + i, v0 + j, -cb(c, c2) / ms});
        }
      }
    size_ += static_cast<std::size_t>(2 * r.modes + 6 * ns);
    r.end = size_;
    r.setup = std::move(setup);
    rails_.push_back(std::move(r));
  }
  has_structured_ = !structured.empty();
  if (has_structured_) {
    compressed_operator_ = csc_from_triplets(static_cast<int>(size_), static_cast<int>(size_), triplets, true);
    triplets.insert(triplets.end(), structured.begin(), structured.end());
  }
  operator_ = csc_from_triplets(static_cast<int>(size_), static_cast<int>(size_), std::move(triplets), true);
  for (const MovingPointLoad& l : loads) {
    if (l.rail < 0 || l.rail >= rail_count())
      throw std::invalid_argument("track system: point load on rail " + std::to_string(l.rail) + ", expected 0 ... " +
                                  std::to_string(rail_count() - 1));
    loads_.push_back({l, make_probe(l.rail, l.y, l.z)});
  }
}

int TrackSystem::sleeper_count(int rail) const {
  const Rail& r = rails_[static_cast<std::size_t>(rail)];
  return r.pads ? r.pads->sleeper_count() : 0;
}

bool TrackSystem::uniform_pads(int rail) const {
  const Rail& r = rails_[static_cast<std::size_t>(rail)];
  return r.pads && r.pads->uses_fast_path();
}

int TrackSystem::layer_dof_count(int rail) const {
  const Rail& r = rails_[static_cast<std::size_t>(rail)];
  return r.continuous ? r.continuous->layer_dof_count() : 0;
}

std::size_t TrackSystem::qdot_offset(int rail) const {
  const Rail& r = rails_[static_cast<std::size_t>(rail)];
  return r.offset + static_cast<std::size_t>(r.modes);
}
std::size_t TrackSystem::sleeper_offset(int rail) const {
  const Rail& r = rails_[static_cast<std::size_t>(rail)];
  return r.offset + static_cast<std::size_t>(2 * r.modes);
}
std::size_t TrackSystem::sleeper_velocity_offset(int rail) const {
  return sleeper_offset(rail) + static_cast<std::size_t>(3 * sleeper_count(rail) + layer_dof_count(rail));
}

double TrackSystem::sleeper_x(int rail, int s, double t) const {
  const Rail& r = rails_[static_cast<std::size_t>(rail)];
  if (!r.pads) throw std::invalid_argument("track system: rail '" + r.setup.name + "' has continuous support (no sleepers)");
  const double len = r.setup.basis->window().length;
  double x = std::fmod(r.pads->sleeper_position(s) - speed_ * t, len);
  if (x < 0.0) x += len;
  return x;
}

std::string TrackSystem::state_name(std::size_t i) const {
  if (i >= size_) throw std::out_of_range("track system: state index " + std::to_string(i) + " >= size " + std::to_string(size_));
  for (int ri = 0; ri < rail_count(); ++ri) {
    const Rail& r = rails_[static_cast<std::size_t>(ri)];
    const int extra = r.pads ? 6 * r.pads->sleeper_count() : 2 * r.continuous->layer_dof_count();
    const std::size_t end = r.offset + static_cast<std::size_t>(2 * r.modes + extra);
    if (i >= end) continue;
    const std::string base = "rail." + r.setup.name + ".";
    std::size_t k = i - r.offset;
    if (k < static_cast<std::size_t>(2 * r.modes)) {
      const bool rate = k >= static_cast<std::size_t>(r.modes);
      const rail::RailMode& m = r.setup.basis->modes()[k % static_cast<std::size_t>(r.modes)];
      return base + "mode(n=" + std::to_string(m.n) + "," + (m.family == rail::ModeFamily::Cos ? "cos" : "sin") +
             ",j=" + std::to_string(m.j) + ")." + (rate ? "qdot" : "q");
    }
    k -= static_cast<std::size_t>(2 * r.modes);
    if (r.continuous) {
      const auto nl = static_cast<std::size_t>(r.continuous->layer_dof_count());
      return base + r.continuous->layer_dof_name(static_cast<int>(k % nl)) + (k >= nl ? ".rate" : "");
    }
    const std::size_t ns3 = static_cast<std::size_t>(3 * r.pads->sleeper_count());
    const bool vel = k >= ns3;
    k %= ns3;
    static const char* comp[3] = {"x", "y", "z"};
    return base + "sleeper[" + std::to_string(k / 3) + "]." + (vel ? "v" : "") + comp[k % 3];
  }
  return {};
}

rail::RailPointProbe TrackSystem::make_probe(int rail, double y, double z) const {
  return basis(rail).probe(y, z, cant_angle(rail));
}

Eigen::Vector3d TrackSystem::displacement(int rail, const rail::RailPointProbe& probe, double x, const double* y) const {
  const Rail& r = rails_[static_cast<std::size_t>(rail)];
  return probe.displacement(x, {y + r.offset, static_cast<std::size_t>(r.modes)});
}

Eigen::Vector3d TrackSystem::material_velocity(int rail, const rail::RailPointProbe& probe, double x, const double* y) const {
  const Rail& r = rails_[static_cast<std::size_t>(rail)];
  const std::size_t m = static_cast<std::size_t>(r.modes);
  return probe.material_velocity(x, {y + r.offset, m}, {y + r.offset + m, m}, speed_);
}

void TrackSystem::add_point_force(int rail, const rail::RailPointProbe& probe, double x, const Eigen::Vector3d& force,
                                  double* ydot) const {
  const Rail& r = rails_[static_cast<std::size_t>(rail)];
  const std::size_t m = static_cast<std::size_t>(r.modes);
  probe.add_modal_forces(x, force, {ydot + r.offset + m, m});
}

void TrackSystem::displacements(int rail, std::span<const rail::RailPointProbe* const> probes, double x, const double* y,
                                std::span<Eigen::Vector3d> out) const {
  const Rail& r = rails_[static_cast<std::size_t>(rail)];
  rail::RailPointProbe::displacements(probes, x, {y + r.offset, static_cast<std::size_t>(r.modes)}, out);
}

void TrackSystem::material_velocities(int rail, std::span<const rail::RailPointProbe* const> probes, double x, const double* y,
                                      std::span<Eigen::Vector3d> out) const {
  const Rail& r = rails_[static_cast<std::size_t>(rail)];
  const std::size_t m = static_cast<std::size_t>(r.modes);
  rail::RailPointProbe::material_velocities(probes, x, {y + r.offset, m}, {y + r.offset + m, m}, speed_, out);
}

void TrackSystem::add_point_forces(int rail, std::span<const rail::RailPointProbe* const> probes, double x,
                                   std::span<const Eigen::Vector3d> forces, double* ydot) const {
  const Rail& r = rails_[static_cast<std::size_t>(rail)];
  const std::size_t m = static_cast<std::size_t>(r.modes);
  rail::RailPointProbe::add_modal_forces(probes, x, forces, {ydot + r.offset + m, m});
}

double TrackSystem::lateral_displacement(int rail, const rail::RailPointProbe& probe, double x, const double* y) const {
  const Rail& r = rails_[static_cast<std::size_t>(rail)];
  return probe.lateral_displacement(x, {y + r.offset, static_cast<std::size_t>(r.modes)});
}

Eigen::Vector3d TrackSystem::material_velocity_between(int rail, const rail::RailPointProbe::Between& point, double x,
                                                       const double* y, double& lower_axial, double& upper_axial) const {
  const Rail& r = rails_[static_cast<std::size_t>(rail)];
  const std::size_t m = static_cast<std::size_t>(r.modes);
  return rail::RailPointProbe::material_velocity_between(point, x, {y + r.offset, m}, {y + r.offset + m, m}, speed_,
                                                         lower_axial, upper_axial);
}

rail::RailPointProbe::BetweenKinematics TrackSystem::kinematics_between(int rail, const rail::RailPointProbe::Between& point,
                                                                        double x, const double* y) const {
  const Rail& r = rails_[static_cast<std::size_t>(rail)];
  const std::size_t m = static_cast<std::size_t>(r.modes);
  return rail::RailPointProbe::kinematics_between(point, x, {y + r.offset, m}, {y + r.offset + m, m}, speed_);
}

void TrackSystem::add_point_forces(int rail, const rail::RailPointProbe::Between& point, const Eigen::Vector3d& point_force,
                                   std::span<const rail::RailPointProbe* const> probes, double x,
                                   std::span<const Eigen::Vector3d> forces, double* ydot) const {
  const Rail& r = rails_[static_cast<std::size_t>(rail)];
  const std::size_t m = static_cast<std::size_t>(r.modes);
  rail::RailPointProbe::add_modal_forces(point, point_force, probes, x, forces, {ydot + r.offset + m, m});
}

std::size_t TrackSystem::rail_end(int rail) const { return rails_[static_cast<std::size_t>(rail)].end; }

void TrackSystem::add_structured_product(std::int64_t r0, std::int64_t r1, const double* y, double* d) const {
  for (const Rail& r : rails_) {
    const auto begin = std::int64_t(r.offset), end = std::int64_t(r.end);
    if (!r.continuous || r1 <= begin || r0 >= end) continue;
    r.continuous->add_implicit_product(speed_, y + r.offset, d + r.offset, std::max(r0, begin) - begin, std::min(r1, end) - begin);
  }
}

void TrackSystem::add_pad_forces(Rail& r, double t, const double* y, double* ydot) {
  if (!r.pads) return;  // continuous support lives in J
  const std::size_t m = static_cast<std::size_t>(r.modes);
  const std::size_t ns3 = static_cast<std::size_t>(3 * r.pads->sleeper_count());
  const double* q = y + r.offset;
  const double* d = q + 2 * m;
  std::fill(r.sleeper_force.begin(), r.sleeper_force.end(), 0.0);
  r.pads->add_forces(t, speed_, {q, m}, {q + m, m}, {d, ns3}, {d + ns3, ns3}, {ydot + r.offset + m, m}, r.sleeper_force);
  const double inv_mass = 1.0 / r.setup.supports.sleeper_mass;
  double* a = ydot + r.offset + 2 * m + ns3;
  for (std::size_t i = 0; i < ns3; ++i) a[i] += inv_mass * r.sleeper_force[i];
}

void TrackSystem::add_support_forces(double t, const double* y, double* ydot) {
  for (Rail& r : rails_) add_pad_forces(r, t, y, ydot);
}

void TrackSystem::explicit_rhs_of_rail(int rail, double t, const double* y, double* ydot) {
  Rail& r = rails_[static_cast<std::size_t>(rail)];
  std::fill(ydot + r.offset, ydot + r.end, 0.0);
  add_pad_forces(r, t, y, ydot);
}

void TrackSystem::add_explicit_of_rail(int rail, double t, const double* y, double* ydot) {
  add_pad_forces(rails_[static_cast<std::size_t>(rail)], t, y, ydot);
}

void TrackSystem::add_point_loads(double* ydot) const {
  for (const Load& l : loads_) add_point_force(l.load.rail, l.probe, l.load.x, l.load.force, ydot);
}

void TrackSystem::add_point_loads_of_rail(int rail, double* ydot) const {
  for (const Load& l : loads_)
    if (l.load.rail == rail) add_point_force(l.load.rail, l.probe, l.load.x, l.load.force, ydot);
}

void TrackSystem::explicit_rhs(double t, const double* y, double* ydot) {
  for (int r = 0; r < rail_count(); ++r) explicit_rhs_of_rail(r, t, y, ydot);
  add_point_loads(ydot);
}

}  // namespace wtsim::system
