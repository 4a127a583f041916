#include "model/system/wheel_rail_coupling.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "model/contact/hertz.hpp"

namespace wtsim::system {
namespace {

constexpr double pi = std::numbers::pi;
// Surface points are evaluated this far inside the body: the FE surfaces (wheel tread, rail
// head) are polygonal approximations of the profiles, and a point just outside the mesh would
// be rejected. The displacement gradient over 0.2 mm is negligible.
constexpr double inside_offset = 2e-4;  // m

std::pair<double, double> column_range(const std::vector<double>& v) {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (double x : v)
    if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
  return {lo, hi};
}

}  // namespace

double RoughnessLateralExtent::weight(double rail_y) const {
  if (!(width > 0.0)) return 1.0;
  const double outside = std::abs(rail_y - centre) - 0.5 * width;
  if (outside <= 0.0) return 1.0;
  if (outside >= taper) return 0.0;
  return 0.5 * (1.0 + std::cos(pi * outside / taper));
}

double RoughnessLateralExtent::weight_slope(double rail_y) const {
  if (!(width > 0.0)) return 0.0;
  const double outside = std::abs(rail_y - centre) - 0.5 * width;
  if (outside <= 0.0 || outside >= taper) return 0.0;
  return -0.5 * pi / taper * std::sin(pi * outside / taper) * (rail_y >= centre ? 1.0 : -1.0);
}

WheelRailCoupling::WheelRailCoupling(const WheelRailCouplingSettings& settings,
                                     std::shared_ptr<const contact::ContactGeometryTable> table,
                                     const TrackSystem& track, const wheelset::WheelsetModel& wheelset,
                                     std::shared_ptr<const geometry::ProfileCurve> wheel_tread,
                                     std::shared_ptr<const geometry::ProfileCurve> rail_head,
                                     std::shared_ptr<const excitation::Roughness> roughness)
    : settings_(settings),
      table_(std::move(table)),
      track_(track),
      wheelset_(wheelset),
      wheel_tread_(std::move(wheel_tread)),
      rail_head_(std::move(rail_head)),
      roughness_(std::move(roughness)),
      sigma_(contact::lateral_sign(settings.side)),
      tape_half_distance_(table_->setup().tape_circle_half_distance()),
      r0_(table_->setup().nominal_rolling_radius),
      wheel_ref_top_(wheelset.dof_count()),
      wheel_ref_bottom_(wheelset.dof_count()),
      rail_crown_(track.make_probe(settings.rail, 0.0, -inside_offset)),
      rail_grid_(track.basis(settings.rail), *rail_head_, settings.side, column_range(table_->side(settings.side).rail_y),
                 2e-3, settings.grid_step, track.cant_angle(settings.rail)),
      rail_point_(rail_grid_.make_work_probe()),
      wheel_geometric_(wheelset.dof_count()),
      rail_geometric_(rail_grid_.make_work_probe()),
      rigid_path_(*table_, settings.side),
      potential_(*table_, settings.side, settings.solver),
      lookup_ws_(table_->make_workspace(settings.reference == contact::ContactReference::patch)),  // the slope: patch reference only
      solver_(settings.solver) {
  if (!(settings.speed > 0.0))
    throw std::invalid_argument("wheel-rail coupling: the speed must be > 0 m/s (got " + std::to_string(settings.speed) + ")");
  // the contact sits at a fixed x of the moving frame: its rail probes store their mode values there
  rail_crown_.bind(settings.contact_x);
  rail_grid_.bind(settings.contact_x);
  if (!(settings.friction_coefficient > 0.0))
    throw std::invalid_argument("wheel-rail coupling: the friction coefficient must be > 0");
  // Δy reference: the tape circle at the top and the bottom of the wheel (roll moves them
  // laterally by ∓φ r0, so their mean is the lateral motion of the wheel centre).
  const double y_wheel = sigma_ * tape_half_distance_;
  wheelset.evaluate_point({r0_ - inside_offset, y_wheel, 0.0}, wheel_ref_top_);
  wheelset.evaluate_point({r0_ - inside_offset, y_wheel, pi}, wheel_ref_bottom_);
  // Contact points across the tread over the range the table visits.
  auto [w_lo, w_hi] = column_range(table_->side(settings.side).wheel_y);
  w_lo = std::max(w_lo - 2e-3, wheel_tread_->y_min());
  w_hi = std::min(w_hi + 2e-3, wheel_tread_->y_max());
  const int intervals = std::max(1, int(std::ceil((w_hi - w_lo) / settings.grid_step)));
  wheel_y0_ = w_lo;
  wheel_step_ = (w_hi - w_lo) / intervals;
  for (int i = 0; i <= intervals; ++i) {
    const double S = wheel_y0_ + i * wheel_step_;
    const double r = r0_ + wheel_tread_->height(S);
    wheel_grid_.emplace_back(wheelset.dof_count());
    try {
      wheelset.evaluate_point({r - inside_offset, sigma_ * (tape_half_distance_ + S), pi}, wheel_grid_.back());
    } catch (const std::out_of_range& e) {
      throw std::invalid_argument("wheel-rail coupling: the contact point at wheel profile S = " +
                                  std::to_string(S * 1e3) + " mm (radius " + std::to_string(r * 1e3) +
                                  " mm) is not on the wheelset mesh; wheel profile of the contact and tread of the "
                                  "wheelset model differ (" + e.what() + ")");
    }
  }
  wheel_ref_top_rows_ = wheelset::PackedPointMap(wheel_ref_top_);
  wheel_ref_bottom_rows_ = wheelset::PackedPointMap(wheel_ref_bottom_);
  wheel_grid_rows_.reserve(wheel_grid_.size());
  for (const auto& g : wheel_grid_) wheel_grid_rows_.emplace_back(g);
  wheel_geometric_ = wheel_grid_.front();
  if (settings.strip_law_energy) {
    // bed constant: the strip law's N equals the normal model's at the calibration load, Δy = 0
    const double load = settings.strip_law_calibration_load;
    if (!(load > 0.0))
      throw std::invalid_argument("wheel-rail coupling: the strip-law calibration load must be > 0 N");
    const double approach0 = approach_for_normal_load(load);  // looks up Δy = 0 into sample_
    const double k = contact::strip_law_bed_constant(sample_.gap, approach0, load,
                                                     settings.solver.virtual_penetration_factor);
    strip_law_ = std::make_unique<contact::StripLawEnergyField>(*table_, settings.side, k,
                                                                settings.solver.virtual_penetration_factor, load);
  }
}

WheelRailCoupling::WheelBracket WheelRailCoupling::wheel_bracket(double wheel_y) const {
  const double x = (wheel_y - wheel_y0_) / wheel_step_;
  const double u = std::clamp(x, 0.0, double(wheel_grid_.size() - 1));
  const std::size_t i = std::min(std::size_t(u), wheel_grid_.size() - 2);
  return {i, u - double(i), x == u};
}

Eigen::Matrix<double, 3, Eigen::Dynamic> WheelRailCoupling::wheel_contact_map() const {
  const auto& a = wheel_grid_[reference_wheel_.lower];
  const auto& b = wheel_grid_[reference_wheel_.lower + 1];
  return (1.0 - reference_wheel_.weight) * a.P + reference_wheel_.weight * b.P;
}

void WheelRailCoupling::kinematics(double t, const double* y, bool with_rail_velocity) {
  const double* q = y + settings_.wheelset_q_offset;
  const int rail = settings_.rail;
  const double x = settings_.contact_x;
  auto& s = state_;
  // 1. relative lateral displacement
  const double wheel_lateral =
      0.5 * (wheel_ref_top_rows_.lateral_displacement(q) + wheel_ref_bottom_rows_.lateral_displacement(q));
  const double rail_lateral = track_.lateral_displacement(rail, rail_crown_, x, y);
  s.lateral_shift = wheel_lateral - rail_lateral;
  // 2. geometry
  try {
    table_->lookup(settings_.side, s.lateral_shift, lookup_ws_, sample_);
  } catch (const contact::OutOfTableRange& e) {
    throw RecoverableError(std::string(settings_.side == contact::WheelSide::left ? "left" : "right") +
                           " wheel: relative lateral displacement " + std::to_string(e.value * 1e3) +
                           " mm outside the contact table [" + std::to_string(e.lower * 1e3) + ", " +
                           std::to_string(e.upper * 1e3) + "] mm");
  }
  s.geometric_contact_angle = s.contact_angle = sample_.gap.contact_angle;
  s.reference_offset = 0.0;
  s.rolling_radius = sample_.gap.rolling_radius;
  s.wheel_y = sample_.wheel_y;
  s.rail_y = sample_.rail_y;
  s.track_y = sample_.track_y;
  // 3. surface displacements at the geometric point, from the two grid neighbours, whose
  // difference is the derivative along the profile of the (piecewise-linear) sampled
  // displacement (step 6)
  const WheelBracket wb = wheel_bracket(sample_.wheel_y);  // the wheel point itself is placed at the reference
  const RailheadProbes::Bracket rb = rail_grid_.bracket(sample_.rail_y);
  Eigen::Vector3d uw0, uw1;
  wheelset::PackedPointMap::displacements(wheel_grid_rows_[wb.lower], wheel_grid_rows_[wb.lower + 1], q, uw0, uw1);
  Eigen::Vector3d ur[2];
  geometric_rail_ = rb;
  geometric_rail_velocity_valid_ = with_rail_velocity;
  if (with_rail_velocity) {  // and the material velocity at the geometric point, for a reference there (step 5)
    geometric_rail_kinematics_ = track_.kinematics_between(rail, {rb.lower, rb.upper, rb.weight}, x, y);
    ur[0] = geometric_rail_kinematics_.lower_displacement;
    ur[1] = geometric_rail_kinematics_.upper_displacement;
  } else {
    const rail::RailPointProbe* rail_neighbours[2] = {rb.lower, rb.upper};
    track_.displacements(rail, rail_neighbours, x, y, ur);  // one pass over the rail modes for both
  }
  const Eigen::Vector3d &ur0 = ur[0], &ur1 = ur[1];
  if (strip_law_) {  // the strip law's normal force acts where δ is measured
    wheel_geometric_.P = (1.0 - wb.weight) * wheel_grid_[wb.lower].P + wb.weight * wheel_grid_[wb.lower + 1].P;
    rail_geometric_.assign_interpolated(*rb.lower, *rb.upper, rb.weight);
  }
  s.wheel_displacement = (1.0 - wb.weight) * uw0 + wb.weight * uw1;
  s.rail_displacement = (1.0 - rb.weight) * ur0 + rb.weight * ur1;
  const Eigen::Vector3d duw_dS = wb.inside ? Eigen::Vector3d((uw1 - uw0) / wheel_step_) : Eigen::Vector3d::Zero();
  const Eigen::Vector3d dur_dR = rb.inside ? Eigen::Vector3d((ur1 - ur0) / rail_grid_.step()) : Eigen::Vector3d::Zero();
  // 4. approach along the normal from the rigid contact configuration of the table
  frame_ = contact::contact_frame(s.contact_angle, settings_.side);
  const Eigen::Vector3d u_rigid = rigid_path_.displacement(s.lateral_shift);
  const double X = settings_.speed * t;
  const double r = roughness_->height(X);
  s.roughness = settings_.roughness_extent.weight(s.rail_y) * r;
  const Eigen::Vector3d separation = u_rigid - (s.wheel_displacement - s.rail_displacement);
  s.approach = frame_.normal.dot(separation) + s.roughness * frame_.normal.z();
  // dδ/dΔy at fixed modal state (step 6): the normal turns with γ (dn/dγ = −σ e_lateral), the
  // sampled points move along the profiles, the roughness band weight moves with rail_y.
  // n·du_g/dΔy = 0 by construction of the rigid path (rigid_contact_path.hpp).
  const auto& sl = sample_.slope;
  const Eigen::Vector3d dn_dgamma = -sigma_ * frame_.lateral;
  s.approach_slope_wheel = -sl.wheel_y * frame_.normal.dot(duw_dS);
  s.approach_slope_rail = sl.rail_y * frame_.normal.dot(dur_dR);
  s.approach_slope = sl.contact_angle * (dn_dgamma.dot(separation) + s.roughness * dn_dgamma.z()) +
                     s.approach_slope_wheel + s.approach_slope_rail +
                     sl.rail_y * settings_.roughness_extent.weight_slope(s.rail_y) * r * frame_.normal.z();
}

void WheelRailCoupling::place_reference(const contact::ContactReferencePoint& ref, const double* y) {
  const double* q = y + settings_.wheelset_q_offset;
  const double* qdot = y + settings_.wheelset_v_offset;
  auto& s = state_;
  s.contact_angle = ref.contact_angle;
  s.reference_offset = ref.s;
  // profile coordinates of the point s_ref along the tangent: dS = ds / sqrt(1 + F'²) (first
  // order in s_ref; the tangent is the common tangent of both profiles at the geometric point)
  const double fw = wheel_tread_->slope(s.wheel_y), fr = rail_head_->slope(s.rail_y);
  wheel_dS_ds_ = 1.0 / std::sqrt(1.0 + fw * fw);
  rail_dR_ds_ = 1.0 / std::sqrt(1.0 + fr * fr);
  if (ref.s != 0.0) {
    // The rolling radius moves by the tread height change along s_ref, added to the table's
    // value: replacing it by r0 + height(S) would jump by the table's interpolation error as
    // s_ref → 0 (a Hertz patch gives s_ref = ±1e-19 m of rounding), a discontinuous residual
    // that stalled the static start.
    const double geometric_wheel_y = s.wheel_y;
    s.wheel_y += ref.s * wheel_dS_ds_;
    s.rail_y += ref.s * rail_dR_ds_;
    s.track_y += sigma_ * ref.s * std::cos(s.geometric_contact_angle);
    s.rolling_radius += wheel_tread_->height(s.wheel_y) - wheel_tread_->height(geometric_wheel_y);
  }
  reference_wheel_ = wheel_bracket(s.wheel_y);
  reference_rail_ = rail_grid_.bracket(s.rail_y);  // the rail point: between the two, formed in each pass
  reference_frame_ = contact::contact_frame(s.contact_angle, settings_.side);
  const double omega = wheelset_.spin_speed();
  const int rail = settings_.rail;
  const double x = settings_.contact_x;
  // the wheel point is the interpolation between its grid neighbours (weight w of the upper
  // one): so are its displacement map and its velocity; their difference gives the elastic spin
  const auto& wheel_lower = wheel_grid_rows_[reference_wheel_.lower];
  const auto& wheel_upper = wheel_grid_rows_[reference_wheel_.lower + 1];
  const Eigen::Vector3d vw0 = wheel_lower.material_velocity(q, qdot, omega);
  const Eigen::Vector3d vw1 = wheel_upper.material_velocity(q, qdot, omega);
  const double w = reference_wheel_.weight;
  const Eigen::Vector3d v_wheel =
      ((1.0 - w) * vw0 + w * vw1) + Eigen::Vector3d(-omega * s.rolling_radius, 0.0, 0.0);  // Ω e_Y × (0, Y, −r)
  // the contact point and, for the elastic spin, the axial velocities of its two grid neighbours
  // in one pass over the rail modes
  const bool neighbours = reference_wheel_.inside && reference_rail_.inside;
  double rail_lower_vx = 0.0, rail_upper_vx = 0.0;
  Eigen::Vector3d v_rail;
  const auto& gk = geometric_rail_kinematics_;
  if (geometric_rail_velocity_valid_ && reference_rail_.lower == geometric_rail_.lower &&
      reference_rail_.weight == geometric_rail_.weight) {  // the reference is the geometric point: from kinematics()' pass
    v_rail = gk.material_velocity;
    rail_lower_vx = gk.lower_axial_velocity;
    rail_upper_vx = gk.upper_axial_velocity;
  } else if (geometric_rail_velocity_valid_ && reference_rail_.lower == geometric_rail_.lower &&
             std::isfinite(gk.lower_velocity.x())) {  // the same two grid probes (bound): interpolate their velocities
    const double wr = reference_rail_.weight;
    v_rail = (1.0 - wr) * gk.lower_velocity + wr * gk.upper_velocity;
    rail_lower_vx = gk.lower_axial_velocity;
    rail_upper_vx = gk.upper_axial_velocity;
  } else {
    v_rail = track_.material_velocity_between(rail, rail_contact_point(), x, y, rail_lower_vx, rail_upper_vx);
  }
  v_rail += Eigen::Vector3d(-settings_.speed, 0.0, 0.0);
  relative_velocity_ = v_wheel - v_rail;
  // elastic rotation rates about n of the two surface neighbourhoods, −∂v_x/∂y (step 7)
  elastic_spin_rate_ = 0.0;
  if (neighbours) {
    const double dvw = vw1.x() - vw0.x();
    const double dvr = rail_upper_vx - rail_lower_vx;
    elastic_spin_rate_ = -sigma_ * (wheel_dS_ds_ * dvw / wheel_step_ - rail_dR_ds_ * dvr / rail_grid_.step());
  }
}

double WheelRailCoupling::approach(double t, const double* y) {
  kinematics(t, y);
  return state_.approach;
}

contact::Creepages WheelRailCoupling::creepages_for(const Eigen::Vector3d& relative_velocity) const {
  contact::CreepageKinematics ck;
  ck.rolling_speed = settings_.speed;
  ck.relative_velocity = relative_velocity;
  ck.wheel_angular_velocity = Eigen::Vector3d(0.0, wheelset_.spin_speed(), 0.0);
  ck.contact_angle = state_.contact_angle;  // of the reference (place_reference)
  ck.side = settings_.side;
  contact::Creepages c = contact::creepages(ck);
  c.spin += elastic_spin_rate_ / settings_.speed;  // elastic rotation rates about n (step 7)
  return c;
}

const contact::ContactPatchField& WheelRailCoupling::solve_normal(double approach) {
  if (settings_.normal == NormalContactModel::ekp)
    return solver_.solve_normal_ekp(sample_.gap, approach, 0.0, settings_.side);
  const double A = 0.5 * sample_.longitudinal_curvature, B = 0.5 * sample_.gap.transverse_curvature;
  if (!(A > 0.0) || !(B > 0.0))
    throw std::runtime_error("Hertz contact needs positive relative curvatures at the contact point (A = " +
                             std::to_string(A) + " 1/m, B = " + std::to_string(B) +
                             " 1/m at Δy = " + std::to_string(state_.lateral_shift * 1e3) +
                             " mm); use contact.normal = \"ekp\" for conformal contact");
  const contact::HertzContact hertz(A, B, settings_.solver.youngs_modulus, settings_.solver.poisson_ratio);
  return solver_.solve_normal_hertz(hertz.from_approach(approach), settings_.side);
}

const contact::ContactPatchField& WheelRailCoupling::solve_patch(double approach, const contact::Creepages& creepages) {
  return solve_tangential_after_normal(solve_normal(approach), approach, creepages);
}

const contact::ContactPatchField& WheelRailCoupling::solve_tangential_after_normal(const contact::ContactPatchField& field,
                                                                                    double approach,
                                                                                    const contact::Creepages& creepages) {
  if (strip_law_ && field.n_patches > 0) {  // the normal model's patch shape at the strip law's N
    const double n = strip_law_->evaluate(approach, state_.lateral_shift).normal_force;
    solver_.scale_normal_pressure(std::max(n, 0.0) / field.normal_force);
  }
  if (!settings_.tangential || field.n_patches == 0) return field;
  // spin pole at the reference of the last evaluate() (held fixed, like the geometry)
  return solver_.solve_tangential(creepages, settings_.friction_coefficient, state_.reference_offset);
}

const WheelRailContactState& WheelRailCoupling::evaluate(double t, const double* y, double* ydot) {
  kinematics(t, y, true);
  auto& s = state_;
  // 5. normal problem at the geometric approach, then the reference and the tangential problem
  const contact::ContactPatchField& normal = solve_normal(s.approach);
  const auto ref = contact::contact_reference(settings_.reference, sample_.gap, normal);
  place_reference(ref, y);
  s.creepages = creepages_for(relative_velocity_);
  // the solver still holds that normal solution (placing the reference solves nothing), so only
  // the tangential problem is left: solve_patch would repeat the same normal solve
  const contact::ContactPatchField* field = &solve_tangential_after_normal(normal, s.approach, s.creepages);
  s.normal_force = field->normal_force;
  s.longitudinal_force = field->fx;
  s.lateral_force = field->fy;
  s.spin_moment = field->mz;
  s.wear_number = field->wear_number;
  s.area = field->area;
  s.patches = field->n_patches;
  s.max_pressure = 0;
  s.semi_axis_x = s.semi_axis_y = 0;
  s.adhesion_fraction = 0;
  for (int p = 0; p < field->n_patches; ++p) {
    const auto& ps = field->patches[std::size_t(p)];
    if (ps.max_pressure > s.max_pressure) {
      s.max_pressure = ps.max_pressure;
      s.semi_axis_x = ps.equivalent_semi_axis_x;
      s.semi_axis_y = ps.equivalent_semi_axis_y;
      s.adhesion_fraction = ps.adhesion_fraction;
    }
  }
  if (!settings_.tangential) {
    s.longitudinal_force = s.lateral_force = s.spin_moment = s.wear_number = 0.0;
    s.adhesion_fraction = 1.0;
  }
  contact_force_ = track_force(*field);
  normal_force_geometric_.setZero();
  contact::StripLawEnergyField::Value strip{};
  if (strip_law_) {
    // N and ∂U/∂Δy of the stored energy (even where the normal model's patch is empty); the
    // normal force along the geometric normal at the geometric points, the creep forces at the
    // reference (contact_force_)
    if (s.approach > 0.0) strip = strip_law_->evaluate(s.approach, s.lateral_shift);
    s.normal_force = std::max(strip.normal_force, 0.0);
    contact_force_ = reference_frame_.to_track(settings_.tangential ? field->fx : 0.0,
                                               settings_.tangential ? field->fy : 0.0, 0.0);
    normal_force_geometric_ = frame_.to_track(0.0, 0.0, s.normal_force);
    s.contact_energy = strip.energy;
  } else {
    s.contact_energy = s.approach > 0.0 ? 0.4 * s.normal_force * s.approach : 0.0;  // U ≈ (2/5) N δ
  }
  // 6. lateral potential force: −dU/dΔy = −(∂U/∂Δy|_δ + N dδ/dΔy), by parts
  s.potential_lateral_force = s.potential_force_stiffness = s.potential_force_rail_gradient =
      s.potential_force_wheel_gradient = s.potential_force_turning = 0.0;
  if ((settings_.lateral_potential_force || strip_law_) && s.normal_force > 0.0) {
    const double dU_dy_at_delta = strip_law_ ? strip.lateral_slope
                                  : settings_.normal == NormalContactModel::ekp
                                      ? potential_.ekp(s.lateral_shift, sample_, s.approach, s.normal_force)
                                      : potential_.hertz(sample_, s.approach);
    s.potential_force_stiffness = -dU_dy_at_delta;
    s.potential_force_rail_gradient = -s.normal_force * s.approach_slope_rail;
    s.potential_force_wheel_gradient = -s.normal_force * s.approach_slope_wheel;
    s.potential_force_turning =
        -s.normal_force * (s.approach_slope - s.approach_slope_rail - s.approach_slope_wheel);
    s.potential_lateral_force = -(dU_dy_at_delta + s.normal_force * s.approach_slope);
  }
  s.force_track = contact_force_ + normal_force_geometric_ + Eigen::Vector3d(0.0, s.potential_lateral_force, 0.0);
  if (ydot != nullptr) apply_forces(ydot);
  return s;
}

Eigen::Vector3d WheelRailCoupling::track_force(const contact::ContactPatchField& field) const {
  if (strip_law_)  // N (scaled to the strip law) along the geometric normal, creep forces at the reference
    return frame_.to_track(0.0, 0.0, field.normal_force) +
           reference_frame_.to_track(settings_.tangential ? field.fx : 0.0, settings_.tangential ? field.fy : 0.0, 0.0);
  if (!settings_.tangential) return reference_frame_.to_track(0.0, 0.0, field.normal_force);
  return reference_frame_.to_track(field.fx, field.fy, field.normal_force);
}

void WheelRailCoupling::apply_forces(double* ydot, double* wheelset_qddot) const {
  const auto& s = state_;
  if (!(s.normal_force > 0.0)) return;
  double* qddot = wheelset_qddot != nullptr ? wheelset_qddot : ydot + settings_.wheelset_v_offset;
  // the rail's point forces (contact, strip-law normal force, spin couple, potential force) in
  // one pass over its modes, in that order
  RailForces rail_forces;  // after the contact force at the rail point (first in the pass)
  if (strip_law_) {
    wheel_geometric_.add_acceleration(normal_force_geometric_, qddot);
    rail_forces.add(rail_geometric_, -normal_force_geometric_);
  }
  // the contact force at the interpolated wheel point is (1 − w) F at its lower grid neighbour
  // and w F at the upper one; the spin couple acts on the same two points: one pass for all
  const double w = reference_wheel_.weight;
  Eigen::Vector3d force_lower = (1.0 - w) * contact_force_, force_upper = w * contact_force_;
  if (s.spin_moment != 0.0) {
    const double fw = normal_moment_couple(s.spin_moment, rail_forces);
    force_lower.x() += fw;
    force_upper.x() -= fw;
  }
  wheelset::PackedPointMap::add_accelerations(wheel_grid_rows_[reference_wheel_.lower], force_lower,
                                              wheel_grid_rows_[reference_wheel_.lower + 1], force_upper, qddot);
  if (s.potential_lateral_force != 0.0) {
    // the potential force acts on Δy = mean of the two tape-circle points − rail crown
    const Eigen::Vector3d half(0.0, 0.5 * s.potential_lateral_force, 0.0);
    wheelset::PackedPointMap::add_accelerations(wheel_ref_top_rows_, half, wheel_ref_bottom_rows_, half, qddot);
    rail_forces.add(rail_crown_, Eigen::Vector3d(0.0, -s.potential_lateral_force, 0.0));
  }
  track_.add_point_forces(settings_.rail, rail_contact_point(), -contact_force_, {rail_forces.probes, rail_forces.count},
                          settings_.contact_x, {rail_forces.forces, rail_forces.count}, ydot);
}

const rail::RailPointProbe& WheelRailCoupling::rail_contact_probe() const {
  if (reference_rail_.lower != nullptr)  // else no evaluation yet: the grid's first probe
    rail_point_.assign_interpolated(*reference_rail_.lower, *reference_rail_.upper, reference_rail_.weight);
  return rail_point_;
}

void WheelRailCoupling::add_normal_moment(double moment, double* ydot) const {
  RailForces rail_forces;
  if (const double fw = normal_moment_couple(moment, rail_forces); fw != 0.0)
    wheelset::PackedPointMap::add_accelerations(wheel_grid_rows_[reference_wheel_.lower], Eigen::Vector3d(fw, 0.0, 0.0),
                                                wheel_grid_rows_[reference_wheel_.lower + 1],
                                                Eigen::Vector3d(-fw, 0.0, 0.0), ydot + settings_.wheelset_v_offset);
  if (rail_forces.count > 0)
    track_.add_point_forces(settings_.rail, {rail_forces.probes, rail_forces.count}, settings_.contact_x,
                            {rail_forces.forces, rail_forces.count}, ydot);
}

double WheelRailCoupling::normal_moment_couple(double moment, RailForces& rail_forces) const {
  if (!reference_wheel_.inside || !reference_rail_.inside) return 0.0;
  // Couple of longitudinal forces between the grid neighbours (profile coordinates S, R; y = σ s,
  // ∂/∂y = σ (dS/ds) ∂/∂S): generalized force M (−∂P_x/∂y) = the rotation about n times M.
  const double fw = sigma_ * moment * wheel_dS_ds_ / wheel_step_;  // −fw on the upper, +fw on the lower point
  const double fr = sigma_ * moment * rail_dR_ds_ / rail_grid_.step();  // −moment on the rail
  rail_forces.add(*reference_rail_.upper, Eigen::Vector3d(fr, 0.0, 0.0));
  rail_forces.add(*reference_rail_.lower, Eigen::Vector3d(-fr, 0.0, 0.0));
  return fw;
}

Eigen::RowVectorXd WheelRailCoupling::wheel_normal_rotation_map() const {
  const auto& w0 = wheel_grid_[reference_wheel_.lower];
  const auto& w1 = wheel_grid_[reference_wheel_.lower + 1];
  return -sigma_ * wheel_dS_ds_ / wheel_step_ * (w1.P.row(0) - w0.P.row(0));
}

Eigen::MatrixXd WheelRailCoupling::wheelset_position_functionals() const {
  // the same brackets as kinematics() (geometric point) and place_reference() (reference point)
  const WheelBracket geometric = wheel_bracket(sample_.wheel_y);
  const auto& g0 = wheel_grid_[geometric.lower];
  const auto& g1 = wheel_grid_[geometric.lower + 1];
  const auto& r0 = wheel_grid_[reference_wheel_.lower];
  const auto& r1 = wheel_grid_[reference_wheel_.lower + 1];
  Eigen::MatrixXd B(14, wheel_ref_top_.P.cols());
  B.row(0) = wheel_ref_top_.P.row(1);
  B.row(1) = wheel_ref_bottom_.P.row(1);
  B.middleRows(2, 3) = g0.P;
  B.middleRows(5, 3) = g1.P;
  B.middleRows(8, 3) = r0.P_theta;
  B.middleRows(11, 3) = r1.P_theta;
  return B;
}

double WheelRailCoupling::approach_for_normal_load(double normal_force) {
  table_->lookup(settings_.side, 0.0, lookup_ws_, sample_);
  if (settings_.normal == NormalContactModel::ekp) {
    return solver_.evaluate_ekp_for_load(sample_.gap, normal_force, 0.0, settings_.side, contact::Creepages{},
                                         settings_.friction_coefficient)
        .approach;
  }
  const contact::HertzContact hertz(0.5 * sample_.longitudinal_curvature, 0.5 * sample_.gap.transverse_curvature,
                                    settings_.solver.youngs_modulus, settings_.solver.poisson_ratio);
  return hertz.from_load(normal_force).approach;
}

}  // namespace wtsim::system
