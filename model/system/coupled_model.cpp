#include "model/system/coupled_model.hpp"

#include "model/system/contact_linearisation.hpp"
#include "model/system/contact_stiffness_diagonal.hpp"
#include "model/system/row_compressed_operator.hpp"
#include "model/system/static_start_preconditioner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <Eigen/Dense>

namespace wtsim::system {
namespace {
const char* wheel_label(int w) { return w == 0 ? "left" : "right"; }
}  // namespace

CoupledModel::CoupledModel(std::unique_ptr<TrackSystem> track, std::unique_ptr<wheelset::WheelsetModel> wheelset,
                           const CoupledContactSetup& contact, const CoupledOutputOptions& outputs, std::string description)
    : track_(std::move(track)),
      wheelset_(std::move(wheelset)),
      contact_(contact),
      outputs_(outputs),
      description_(std::move(description)) {
  if (track_->rail_count() != 2) throw std::invalid_argument("coupled model: the track must have two rails (left, right)");
  if (!contact_.table || !contact_.wheel_tread || !contact_.rail_head || !contact_.roughness_left ||
      !contact_.roughness_right)
    throw std::invalid_argument("coupled model: contact table, profiles and roughness are required");
  if ((contact_.drive_torque != 0.0 || contact_.prescribed_longitudinal_creepage != 0.0) &&
      !(wheelset_->spin_coordinate() >= 0 && wheelset_->spin_acceleration_per_torque() != 0.0))
    throw std::invalid_argument("coupled model: traction/braking needs a wheelset with a spin coordinate");
  if (contact_.drive_torque != 0.0 && contact_.prescribed_longitudinal_creepage != 0.0)
    throw std::invalid_argument("coupled model: give either a driving torque or a prescribed creepage, not both");
  drive_torque_ = contact_.drive_torque;
  const std::size_t nw = std::size_t(wheelset_->dof_count());
  size_ = track_->size() + 2 * nw;
  // J = track J ⊕ wheelset J (and its compressed part: the track's ⊕ the wheelset's J)
  auto with_wheelset = [&](const CscMatrix& tj) {
    std::vector<Triplet> triplets;
    for (int c = 0; c < tj.cols; ++c)
      for (int k = tj.col_ptr[std::size_t(c)]; k < tj.col_ptr[std::size_t(c) + 1]; ++k)
        triplets.push_back({tj.row_index[std::size_t(k)], c, tj.values[std::size_t(k)]});
    wheelset_->append_implicit_triplets(int(wheelset_q_offset()), int(wheelset_v_offset()), triplets);
    return csc_from_triplets(int(size_), int(size_), std::move(triplets), true);
  };
  operator_ = with_wheelset(track_->implicit_operator());
  has_structured_ = &track_->compressed_implicit_operator() != &track_->implicit_operator();
  if (has_structured_) compressed_operator_ = with_wheelset(track_->compressed_implicit_operator());

  for (int w = 0; w < 2; ++w) {
    WheelRailCouplingSettings s;
    s.side = w == 0 ? contact::WheelSide::left : contact::WheelSide::right;
    s.rail = w;
    s.normal = contact_.normal;
    s.tangential = contact_.tangential;
    s.lateral_potential_force = contact_.lateral_potential_force;
    s.reference = contact_.reference;
    s.strip_law_energy = contact_.strip_law_energy;
    s.strip_law_calibration_load = 0.5 * contact_.axle_load;
    s.grid_step = contact_.probe_grid_step;
    s.solver = contact_.solver;
    s.friction_coefficient = contact_.friction_coefficient;
    s.speed = track_->speed();
    s.contact_x = contact_.contact_x;
    s.wheelset_q_offset = wheelset_q_offset();
    s.wheelset_v_offset = wheelset_v_offset();
    s.roughness_extent = contact_.roughness_extent;
    wheels_.push_back(std::make_unique<WheelRailCoupling>(s, contact_.table, *track_, *wheelset_, contact_.wheel_tread,
                                                          contact_.rail_head,
                                                          w == 0 ? contact_.roughness_left : contact_.roughness_right));
  }
  for (int rail = 0; rail < 2; ++rail) {
    const double mirror = rail == 0 ? 1.0 : -1.0;  // the field side is −y on the right rail
    for (const auto& p : outputs_.rail_points) {
      output_probes_.push_back(track_->make_probe(rail, mirror * p.y, p.z));
      output_probes_.back().bind(contact_.contact_x);  // sampled at the contact's x (output_values)
    }
  }
  for (auto& a : wheel_accelerations_) a.assign(nw, 0.0);
  // full_rhs applies J by row ranges (each rail's, the wheelset's): valid if no entry of J links
  // two of them (true by construction: the rails and the wheelset are coupled only by f_E)
  auto range_of = [&](std::size_t row) {
    for (int r = 0; r < 2; ++r)
      if (row >= track_->q_offset(r) && row < track_->rail_end(r)) return r;
    return row >= wheelset_q_offset() ? 2 : -1;
  };
  // (and the three ranges tile the state, so full_rhs writes every row)
  rails_independent_in_j_ = track_->q_offset(0) == 0 && track_->rail_end(0) == track_->q_offset(1) &&
                            track_->rail_end(1) == wheelset_q_offset();
  for (int c = 0; c < operator_.cols && rails_independent_in_j_; ++c)
    for (int k = operator_.col_ptr[std::size_t(c)]; k < operator_.col_ptr[std::size_t(c) + 1]; ++k)
      if (range_of(std::size_t(operator_.row_index[std::size_t(k)])) != range_of(std::size_t(c)) || range_of(std::size_t(c)) < 0)
        rails_independent_in_j_ = false;
}

std::string CoupledModel::state_name(std::size_t i) const {
  if (i < track_->size()) return track_->state_name(i);
  const std::size_t nw = std::size_t(wheelset_->dof_count());
  const std::size_t k = i - track_->size();
  if (k < nw) return wheelset_->dof_name(int(k));
  if (k < 2 * nw) return wheelset_->dof_name(int(k - nw)) + ".rate";
  throw std::out_of_range("coupled model: state index " + std::to_string(i) + " >= size " + std::to_string(size_));
}

void CoupledModel::explicit_rhs(double t, const double* y, double* ydot) { evaluate_rhs(t, y, ydot, nullptr); }

bool CoupledModel::full_rhs(double t, const double* y, double* ydot, const RowCompressedOperator& rows) {
  if (!rails_independent_in_j_ || rows.row_ptr.size() != size_ + 1) return false;
  evaluate_rhs(t, y, ydot, &rows);
  return true;
}

void CoupledModel::evaluate_rhs(double t, const double* y, double* ydot, const RowCompressedOperator* rows) {
  // Wheel w runs on rail w. Each side writes only its rail's rows and its own wheelset
  // accumulator (side 1 also the wheelset rows of J·y), so the sides touch disjoint memory and
  // run on two threads; the wheelset rows add both contacts afterwards in a fixed order.
  fork_join_->run([&] { rail_and_contact(0, t, y, ydot, rows); }, [&] { rail_and_contact(1, t, y, ydot, rows); });
  add_wheelset_loads(ydot);
}

void CoupledModel::rail_and_contact(int side, double t, const double* y, double* ydot, const RowCompressedOperator* rows) {
  if (rows != nullptr) {  // the rail's rows of J·y first (they replace the zero fill), then f_E onto them
    const auto begin = std::int64_t(track_->q_offset(side)), end = std::int64_t(track_->rail_end(side));
    rows->apply_rows(begin, end, y, ydot, true);
    track_->add_structured_product(begin, end, y, ydot);
    track_->add_explicit_of_rail(side, t, y, ydot);
  } else {
    track_->explicit_rhs_of_rail(side, t, y, ydot);
  }
  track_->add_point_loads_of_rail(side, ydot);
  auto& qddot = wheel_accelerations_[std::size_t(side)];
  std::fill(qddot.begin(), qddot.end(), 0.0);
  WheelRailCoupling& wheel = *wheels_[std::size_t(side)];
  wheel.evaluate(t, y, nullptr);
  wheel.apply_forces(ydot, qddot.data());
  if (side == 1) {  // the wheelset's rows of J·y (one diagonal block), or zero
    if (rows != nullptr)
      rows->apply_rows(std::int64_t(wheelset_q_offset()), std::int64_t(size_), y, ydot, true);
    else
      std::fill(ydot + wheelset_q_offset(), ydot + size_, 0.0);
  }
}

void CoupledModel::add_wheelset_loads(double* ydot) const {
  const auto& a0 = wheelset_->constant_acceleration();
  const std::size_t nw = std::size_t(wheelset_->dof_count());
  double* qddot = ydot + wheelset_v_offset();
  const double* left = wheel_accelerations_[0].data();
  const double* right = wheel_accelerations_[1].data();
  for (std::size_t i = 0; i < nw; ++i) qddot[i] = ((qddot[i] + a0[Eigen::Index(i)]) + left[i]) + right[i];
  if (drive_torque_ != 0.0)  // I β̈ = M_y + T on the spin coordinate
    qddot[std::size_t(wheelset_->spin_coordinate())] += drive_torque_ * wheelset_->spin_acceleration_per_torque();
}

bool CoupledModel::linearise_explicit_part(double t, const double* y, LowRankOperator& L) {
  L.clear();
  linearisation_scratch_.assign(track_->size(), 0.0);
  for (auto& w : wheels_) {
    w->evaluate(t, y, nullptr);
    append_contact_operator(*w, *track_, wheelset_->dof_count(), L, linearisation_scratch_);
  }
  return true;
}

void CoupledModel::event_functions(double t, const double* y, double* g) {
  // the two wheels' kinematics are independent (as in evaluate_rhs): one per thread
  fork_join_->run([&] { g[0] = wheels_[0]->approach(t, y); }, [&] { g[1] = wheels_[1]->approach(t, y); });
}

std::string CoupledModel::event_name(int i, bool rising) const {
  return std::string(wheel_label(i)) + " wheel: " + (rising ? "contact regain" : "contact loss");
}

const WheelRailContactState& CoupledModel::contact_state(int w, double t, const double* y) {
  return wheels_[std::size_t(w)]->evaluate(t, y, nullptr);
}

const contact::ContactPatchField& CoupledModel::contact_patch(int w, double t, const double* y) {
  wheels_[std::size_t(w)]->evaluate(t, y, nullptr);
  return wheels_[std::size_t(w)]->patch();
}

std::vector<PositionVelocityPair> CoupledModel::position_pairs() const {
  std::vector<PositionVelocityPair> pairs;
  for (int r = 0; r < track_->rail_count(); ++r) {
    const std::size_t m = track_->qdot_offset(r) - track_->q_offset(r);
    for (std::size_t i = 0; i < m; ++i) pairs.push_back({track_->q_offset(r) + i, track_->qdot_offset(r) + i});
    const std::size_t extra = std::size_t(3 * track_->sleeper_count(r) + track_->layer_dof_count(r));
    for (std::size_t i = 0; i < extra; ++i)
      pairs.push_back({track_->sleeper_offset(r) + i, track_->sleeper_velocity_offset(r) + i});
  }
  for (std::size_t i = 0; i < std::size_t(wheelset_->dof_count()); ++i)
    pairs.push_back({wheelset_q_offset() + i, wheelset_v_offset() + i});
  return pairs;
}

// The wheelset is lowered onto the rails: the rigid contact configuration of the table at
// Δy = 0 minus the approach that carries half the axle load on each wheel (normal direction),
// realised by the smoothest generalized coordinates that move both contact points that way
// (least squares weighted by the modal stiffness, so mostly the rigid-body modes).
void CoupledModel::initial_wheelset_guess(double t0, std::vector<double>& y) {
  const int nw = wheelset_->dof_count();
  Eigen::MatrixXd P(6, nw);
  Eigen::VectorXd target(6);
  const std::vector<double> zero(size_, 0.0);
  for (int w = 0; w < 2; ++w) {
    auto& c = *wheels_[std::size_t(w)];
    const auto& s = c.evaluate(t0, zero.data(), nullptr);  // geometry at Δy = 0, no deformation
    const double gamma = s.contact_angle;
    const double normal_load = contact_.axle_load * 0.5 / std::cos(gamma);
    const double delta = c.approach_for_normal_load(normal_load);
    // need displacement d of the wheel contact point with n·(u_g − d) = δ: d = u_g − δ n  (u_g: rigid table config)
    const contact::ContactFrame f = contact::contact_frame(gamma, c.settings().side);
    // u_g is implied by s.approach at zero state: s.approach = n·u_g
    const Eigen::Vector3d d = (s.approach - delta) * f.normal;
    P.middleRows(3 * w, 3) = c.wheel_contact_map();
    target.segment(3 * w, 3) = d;
  }
  Eigen::VectorXd weight(nw);
  for (int i = 0; i < nw; ++i) {
    const double k = -operator_.coeff(int(wheelset_v_offset()) + i, int(wheelset_q_offset()) + i);
    weight[i] = 1.0 + std::max(k, 0.0) / 1e4;  // (2π·16 Hz)²: rigid and softest modes are cheap
  }
  // least squares P q ≈ target with a small stiffness-weighted regularisation (a rigid wheelset
  // has fewer coordinates than the 6 conditions; a flexible one many more):
  //   min ‖P q − t‖² + μ ‖diag(√w) q‖²,  i.e. with u = diag(√w) q and B = P diag(1/√w),
  //   u = Σ_k v_k σ_k / (σ_k² + μ) (u_kᵀ t)  over the (≤ 6) singular triplets of B.
  // The SVD of the 6 × nw matrix B is stable for a rank-deficient B (rigid wheelset: σ = 0
  // gives 0) and costs O(36 nw), where a QR of the stacked (6 + nw) × nw problem costs O(nw³).
  const double mu = 1e-8;
  const Eigen::VectorXd inv_sqrt_weight = weight.cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd B = P * inv_sqrt_weight.asDiagonal();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(B, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd sigma = svd.singularValues();
  const Eigen::VectorXd filtered =
      (sigma.array() / (sigma.array().square() + mu)).matrix().cwiseProduct(svd.matrixU().transpose() * target);
  const Eigen::VectorXd q = inv_sqrt_weight.cwiseProduct(svd.matrixV() * filtered);
  for (int i = 0; i < nw; ++i) y[wheelset_q_offset() + std::size_t(i)] = q[i];
}

std::vector<double> CoupledModel::stiffness_diagonal(double t0, const std::vector<PositionVelocityPair>& pairs,
                                                     std::vector<double>& y) {
  std::vector<double> diag(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i)
    diag[i] = -operator_.coeff(int(pairs[i].velocity), int(pairs[i].position));
  // Discrete pads: the diagonal is probed by perturbing several coordinates at once that the pads
  // do not couple with each other: modes of different harmonic classes n mod S (uniform track;
  // DiscretePadForce's block structure) and, in the first round, all sleepers (a pad joins one
  // sleeper to the rail only). Rails are independent. Non-uniform track: one mode per round.
  std::vector<double> ydot(size_, 0.0);
  std::vector<std::vector<std::vector<std::size_t>>> groups;  // [rail][class] -> pair indices
  for (int r = 0; r < 2; ++r) {
    groups.emplace_back();
    if (track_->sleeper_count(r) == 0) continue;
    const int S = track_->sleeper_count(r);
    const bool classes = track_->uniform_pads(r);
    auto& g = groups.back();
    std::vector<std::size_t> sleepers;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const std::size_t p = pairs[i].position;
      if (p < track_->q_offset(r) || p >= track_->sleeper_velocity_offset(r)) continue;
      if (p >= track_->sleeper_offset(r)) {
        sleepers.push_back(i);
        continue;
      }
      const int n = track_->basis(r).modes()[p - track_->q_offset(r)].n;
      const int c = classes ? std::min(n % S, S - n % S) : int(g.size());
      if (std::size_t(c) >= g.size()) g.resize(std::size_t(c) + 1);
      g[std::size_t(c)].push_back(i);
    }
    g.push_back(sleepers);  // all sleepers form one group, probed together in round 0
  }
  std::size_t rounds = 0;
  for (const auto& rail_groups : groups)
    for (const auto& grp : rail_groups) rounds = std::max(rounds, grp.size());
  const double h = 1e-6;
  std::vector<std::size_t> probed;
  for (std::size_t k = 0; k < rounds; ++k) {
    probed.clear();
    for (std::size_t r = 0; r < groups.size(); ++r)
      for (std::size_t gi = 0; gi < groups[r].size(); ++gi) {
        const auto& grp = groups[r][gi];
        const bool sleeper_group = gi + 1 == groups[r].size();
        if (sleeper_group ? k == 0 : k < grp.size()) {
          if (sleeper_group) probed.insert(probed.end(), grp.begin(), grp.end());
          else probed.push_back(grp[k]);
        }
      }
    if (probed.empty()) continue;
    std::fill(ydot.begin(), ydot.end(), 0.0);
    for (std::size_t i : probed) y[pairs[i].position] += h;
    track_->add_support_forces(t0, y.data(), ydot.data());
    for (std::size_t i : probed) {
      y[pairs[i].position] -= h;
      diag[i] -= ydot[pairs[i].velocity] / h;
    }
  }
  // wheelset coordinates: the contacts' stiffness (the wheelset rows of the explicit right-hand
  // side hold nothing else), by differences along the few directions each contact reads
  // (contact_stiffness_diagonal.hpp) instead of one contact evaluation per coordinate
  std::vector<double> contact_diag(std::size_t(wheelset_->dof_count()), 0.0);
  for (auto& w : wheels_) add_contact_stiffness_diagonal(*w, t0, y, wheelset_->dof_count(), contact_diag, ydot);
  for (std::size_t i = 0; i < pairs.size(); ++i)
    if (pairs[i].position >= wheelset_q_offset() && pairs[i].position < wheelset_v_offset()) diag[i] += contact_diag[pairs[i].position - wheelset_q_offset()];
  return diag;
}

std::vector<double> CoupledModel::static_equilibrium(double t0) {
  if (rolling_start_) {
    std::vector<double> y = start_state(t0, true);
    if (static_report_.converged) {
      static_report_.note = "steady rolling state (spin rate " + std::to_string(rolling_spin_rate_) +
                            " per s of the spin coordinate, driving torque " + std::to_string(drive_torque_) + " N m" +
                            (contact_.prescribed_longitudinal_creepage != 0.0
                                 ? " solved for the longitudinal creepage " +
                                       std::to_string(contact_.prescribed_longitudinal_creepage)
                                 : std::string()) +
                            ")";
      return y;
    }
    // e.g. an undamped support, whose layer is singular at its critical wavenumber
    const std::string failed = static_report_.summary();
    if (contact_.prescribed_longitudinal_creepage != 0.0)  // the static start has no spin rate to set
      throw std::runtime_error("steady rolling state for the prescribed longitudinal creepage: " + failed);
    y = start_state(t0, false);
    static_report_.note = "static start: the steady rolling state did not converge (" + failed + ")";
    if (!static_report_.converged)
      throw std::runtime_error("static equilibrium under the axle load: " + static_report_.summary());
    return y;
  }
  if (contact_.prescribed_longitudinal_creepage != 0.0)
    throw std::invalid_argument("a prescribed longitudinal creepage needs the rolling start (solver.start = rolling)");
  std::vector<double> y = start_state(t0, false);
  static_report_.note = "static start (solver.start = static)";
  if (!static_report_.converged)
    throw std::runtime_error("static equilibrium under the axle load: " + static_report_.summary());
  return y;
}

std::vector<double> CoupledModel::start_state(double t0, bool rolling) {
  std::vector<double> y(size_, 0.0);
  initial_wheelset_guess(t0, y);
  const auto all_pairs = position_pairs();
  const auto all_diag = stiffness_diagonal(t0, all_pairs, y);
  // rolling: the steady rolling state in the moving frame (issue #15 finding 8) — every
  // acceleration zero with the velocities zero, except the wheelset's spin perturbation, whose
  // steady *rate* is an unknown (it balances the longitudinal creep forces through the spin
  // moment; held at zero, the wheelset started with ≈ 2.6 kN of longitudinal creep force per
  // wheel that relaxed in ≈ 5 ms and shifted the lateral creep forces with it).
  // Held at zero: coordinates without static stiffness, |K_eff| ≤ 100 s⁻² (1.6 Hz: far below the
  // contact and track stiffnesses per unit mass, far above the finite-difference noise of the
  // contact stiffness) — the wheelset's free rigid motions (lateral, yaw, longitudinal drift:
  // symmetric forces leave them at rest; a longitudinal drift rate acts on the creepages like the
  // spin rate, so only the spin rate is solved for). With `rolling`, track coordinates with a
  // negative moving-frame stiffness K/μ − V²k² (the smeared sleeper layer above its critical
  // wavenumber, n ≳ 35 laterally and n ≳ 130 vertically on 48 m at 300 km/h) are solved too, with
  // their signed diagonal: held at zero they release a layer transient (lateral: 58 Hz, pad
  // damping time 2μ/c ≈ 40 ms).
  std::vector<PositionVelocityPair> pairs;
  std::vector<double> diag;
  for (std::size_t i = 0; i < all_pairs.size(); ++i) {
    const bool track_coordinate = all_pairs[i].position < track_->size();
    const double d = all_diag[i];
    if (rolling && track_coordinate ? std::abs(d) > 100.0 : d > 100.0) pairs.push_back(all_pairs[i]), diag.push_back(d);
  }
  const int spin = wheelset_->spin_coordinate();
  const bool spin_rate = rolling && spin >= 0;
  if (spin_rate) {
    const std::size_t v = wheelset_v_offset() + std::size_t(spin);
    // −∂(spin acceleration)/∂(spin rate) (creep damping over inertia, 1/s) by a finite difference
    // of a rate that changes the creepage by 1e-6
    std::vector<double> base(size_, 0.0), pert(size_, 0.0);
    explicit_rhs(t0, y.data(), base.data());
    const double lever = wheels_[0]->wheel_contact_map().col(spin).norm();  // m per unit coordinate
    const double dv = 1e-6 * track_->speed() / std::max(lever, 1e-12);
    y[v] += dv;
    explicit_rhs(t0, y.data(), pert.data());
    y[v] -= dv;
    pairs.push_back({v, v});
    diag.push_back(-operator_.coeff(int(v), int(v)) - (pert[v] - base[v]) / dv);
  }
  static_report_ = solve_static(t0, pairs, diag, y);
  const int held = int(all_pairs.size() + (spin_rate ? 1 : 0) - pairs.size());
  if (spin_rate && contact_.prescribed_longitudinal_creepage != 0.0 && static_report_.converged) {
    pairs.pop_back(), diag.pop_back();  // the spin rate is set, not solved, from here on
    hold_prescribed_creepage(t0, std::move(pairs), std::move(diag), y);
  }
  static_report_.held_coordinates = held;
  rolling_spin_rate_ = spin_rate ? y[wheelset_v_offset() + std::size_t(spin)] : 0.0;
  return y;
}

StaticSolveReport CoupledModel::solve_static(double t0, const std::vector<PositionVelocityPair>& pairs,
                                             const std::vector<double>& diag, std::vector<double>& y) {
  // the linear track and wheelset exactly, the contacts linearised (static_start_preconditioner.hpp);
  // without a block structure (non-uniform pads) the solver's diagonal preconditioner
  const auto preconditioner = CoupledStaticPreconditioner::make(
      *track_, operator_, pairs, diag, t0, [this](double t, const double* state, LowRankOperator& L) {
        linearise_explicit_part(t, state, L);
      });
  return solve_static_equilibrium(*this, t0, pairs, diag, y, {}, preconditioner.get());
}

double CoupledModel::mean_longitudinal_creepage(double t, const std::vector<double>& y) {
  return 0.5 * (contact_state(0, t, y.data()).creepages.longitudinal + contact_state(1, t, y.data()).creepages.longitudinal);
}

void CoupledModel::hold_prescribed_creepage(double t0, std::vector<PositionVelocityPair> pairs, std::vector<double> diag,
                                            std::vector<double>& y) {
  // A prescribed steady creepage ξ0 is a spin rate, not a load: the creepage is linear in the
  // spin rate (∂ξ/∂β̇ = the wheel's lever / V), the rest of the steady state depends on it only
  // through the creep forces. So: set the rate for ξ0, solve the other coordinates with the rate
  // held, then the torque is what the spin row lacks, T = −β̈ / (β̈ per N m), which makes the
  // state an exact steady rolling state of the run with that torque. The creep forces shift the
  // rest slightly, which moves ξ: a few Newton steps on the rate (ξ is linear in it up to the
  // second-order contact geometry) until |ξ − ξ0| is at the static solve's resolution.
  const double xi0 = contact_.prescribed_longitudinal_creepage;
  const std::size_t v = wheelset_v_offset() + std::size_t(wheelset_->spin_coordinate());
  const double lever = wheels_[0]->wheel_contact_map().col(wheelset_->spin_coordinate()).norm();
  const double dv = 1e-6 * track_->speed() / std::max(lever, 1e-12);
  const double tolerance = 1e-4 * std::abs(xi0) + 1e-9;
  double xi = mean_longitudinal_creepage(t0, y);
  for (int it = 0; it < 6 && std::abs(xi - xi0) > tolerance; ++it) {
    y[v] += dv;
    const double slope = (mean_longitudinal_creepage(t0, y) - xi) / dv;
    y[v] -= dv;
    if (!(slope != 0.0) || !std::isfinite(slope)) break;
    y[v] += (xi0 - xi) / slope;
    const long before = static_report_.residual_evaluations;
    static_report_ = solve_static(t0, pairs, diag, y);
    static_report_.residual_evaluations += before;
    xi = mean_longitudinal_creepage(t0, y);
  }
  if (std::abs(xi - xi0) > tolerance) {
    static_report_.converged = false;
    static_report_.note = "the prescribed longitudinal creepage " + std::to_string(xi0) + " was not reached (" +
                          std::to_string(xi) + ")";
    return;
  }
  std::vector<double> ydot(size_, 0.0), fe(size_, 0.0);
  operator_.multiply_add(y.data(), ydot.data());
  explicit_rhs(t0, y.data(), fe.data());
  drive_torque_ -= (ydot[v] + fe[v]) / wheelset_->spin_acceleration_per_torque();
}

std::vector<OutputChannel> CoupledModel::output_channels() const {
  const std::vector<std::string> wheels = {"left", "right"};
  auto per_wheel = [&](std::string name, std::string long_name, std::string units) {
    return OutputChannel{std::move(name), std::move(long_name), std::move(units), "wheel", wheels};
  };
  std::vector<OutputChannel> ch = {
      {"wheel_position", "track coordinate X = V t of the wheelset", "m", "", {}},
      per_wheel("normal_contact_force", "normal contact force on the wheel (contact frame)", "N"),
      per_wheel("longitudinal_contact_force", "longitudinal creep force on the wheel (contact frame x)", "N"),
      per_wheel("lateral_contact_force", "lateral creep force on the wheel (contact frame y, in the tangent plane)", "N"),
      per_wheel("spin_moment", "spin creep moment on the wheel about the contact normal", "N m"),
      per_wheel("vertical_force", "contact force on the wheel, track Z (up)", "N"),
      per_wheel("lateral_force", "contact force on the wheel, track Y (+left), including lateral_potential_force", "N"),
      per_wheel("longitudinal_force", "contact force on the wheel, track X (travel)", "N"),
      per_wheel("lateral_potential_force",
                "-dU/d(lateral_shift) of the normal contact energy, on the wheel, track Y (part of lateral_force)", "N"),
      per_wheel("lateral_potential_force_stiffness",
                "part of lateral_potential_force from the lateral_shift-dependent contact stiffness", "N"),
      per_wheel("lateral_potential_force_rail_gradient",
                "part of lateral_potential_force from the rail displacement gradient across the head", "N"),
      per_wheel("lateral_potential_force_wheel_gradient",
                "part of lateral_potential_force from the wheel displacement gradient across the tread", "N"),
      per_wheel("lateral_potential_force_turning",
                "part of lateral_potential_force from the turning contact normal and the roughness band", "N"),
      per_wheel("longitudinal_creepage", "longitudinal creepage xi", "1"),
      per_wheel("lateral_creepage", "lateral creepage eta", "1"),
      per_wheel("spin_creepage", "spin creepage phi", "m-1"),
      per_wheel("penetration", "normal approach delta of the undeformed surfaces", "m"),
      per_wheel("lateral_shift", "relative wheel-rail lateral displacement used for the contact table", "m"),
      per_wheel("contact_angle",
                "contact angle of the contact reference (normal vs track Z, + toward the gauge side; contact.reference)",
                "rad"),
      per_wheel("contact_angle_geometric", "contact angle at the geometric (rigid) contact point", "rad"),
      per_wheel("contact_reference_offset",
                "contact reference point from the geometric point along the tangent (+ field side)", "m"),
      per_wheel("rolling_radius", "wheel rolling radius at the contact reference point", "m"),
      per_wheel("contact_position_wheel",
                "contact reference point on the wheel profile (S from the tape circle, + field side)", "m"),
      per_wheel("contact_position_rail", "contact reference point on the rail profile (from the crown, + field side)",
                "m"),
      per_wheel("contact_area", "contact patch area", "m2"),
      per_wheel("contact_semi_axis_longitudinal", "equivalent-ellipse semi-axis along the track", "m"),
      per_wheel("contact_semi_axis_lateral", "equivalent-ellipse semi-axis across the track", "m"),
      per_wheel("max_contact_pressure", "maximum contact pressure", "Pa"),
      per_wheel("adhesion_fraction", "adhesion area / patch area", "1"),
      per_wheel("wear_number", "wear number T gamma = -(Fx xi + Fy eta)", "N"),
      per_wheel("roughness_at_contact", "rail roughness at the contact point", "m"),
      per_wheel("wheel_displacement_vertical", "wheel displacement at the contact, track Z", "m"),
      per_wheel("wheel_displacement_lateral", "wheel displacement at the contact, track Y", "m"),
      per_wheel("rail_displacement_vertical", "rail displacement at the contact, track Z", "m"),
      per_wheel("rail_displacement_lateral", "rail displacement at the contact, track Y", "m"),
  };
  for (const auto& p : outputs_.rail_points)
    ch.push_back(per_wheel("rail_normal_velocity_" + p.name,
                           "rail velocity normal to the surface at the " + p.name + " point under the wheel (outward +)",
                           "m s-1"));
  if (outputs_.modal_amplitudes) {
    std::vector<std::string> labels;
    for (int i = 0; i < wheelset_->dof_count(); ++i) labels.push_back(wheelset_->dof_name(i));
    ch.push_back({"wheelset_modal_coordinate", "wheelset generalized coordinates", "1", "wheelset_dof", labels});
    for (int r = 0; r < 2; ++r) {
      std::vector<std::string> rl;
      const std::size_t m = track_->qdot_offset(r) - track_->q_offset(r);
      for (std::size_t i = 0; i < m; ++i) rl.push_back(track_->state_name(track_->q_offset(r) + i));
      ch.push_back({std::string("rail_modal_coordinate_") + wheel_label(r), "rail modal coordinates (unit modal mass)",
                    "kg1/2 m", std::string("rail_mode_") + wheel_label(r), rl});
    }
  }
  return ch;
}

void CoupledModel::evaluate_outputs(double t, const double* y, double* out) {
  const WheelRailContactState* s[2];
  // each wheel keeps its own state, so both stay valid while the record is filled
  for (int w = 0; w < 2; ++w) s[w] = &wheels_[std::size_t(w)]->evaluate(t, y, nullptr);
  std::size_t k = 0;
  out[k++] = track_->speed() * t;
  auto put = [&](auto getter) {
    for (int w = 0; w < 2; ++w) out[k++] = getter(*s[w]);
  };
  put([](const auto& c) { return c.normal_force; });
  put([](const auto& c) { return c.longitudinal_force; });
  put([](const auto& c) { return c.lateral_force; });
  put([](const auto& c) { return c.spin_moment; });
  put([](const auto& c) { return c.force_track.z(); });
  put([](const auto& c) { return c.force_track.y(); });
  put([](const auto& c) { return c.force_track.x(); });
  put([](const auto& c) { return c.potential_lateral_force; });
  put([](const auto& c) { return c.potential_force_stiffness; });
  put([](const auto& c) { return c.potential_force_rail_gradient; });
  put([](const auto& c) { return c.potential_force_wheel_gradient; });
  put([](const auto& c) { return c.potential_force_turning; });
  put([](const auto& c) { return c.creepages.longitudinal; });
  put([](const auto& c) { return c.creepages.lateral; });
  put([](const auto& c) { return c.creepages.spin; });
  put([](const auto& c) { return c.approach; });
  put([](const auto& c) { return c.lateral_shift; });
  put([](const auto& c) { return c.contact_angle; });
  put([](const auto& c) { return c.geometric_contact_angle; });
  put([](const auto& c) { return c.reference_offset; });
  put([](const auto& c) { return c.rolling_radius; });
  put([](const auto& c) { return c.wheel_y; });
  put([](const auto& c) { return c.rail_y; });
  put([](const auto& c) { return c.area; });
  put([](const auto& c) { return c.semi_axis_x; });
  put([](const auto& c) { return c.semi_axis_y; });
  put([](const auto& c) { return c.max_pressure; });
  put([](const auto& c) { return c.adhesion_fraction; });
  put([](const auto& c) { return c.wear_number; });
  put([](const auto& c) { return c.roughness; });
  put([](const auto& c) { return c.wheel_displacement.z(); });
  put([](const auto& c) { return c.wheel_displacement.y(); });
  put([](const auto& c) { return c.rail_displacement.z(); });
  put([](const auto& c) { return c.rail_displacement.y(); });
  const std::size_t np = outputs_.rail_points.size();
  for (std::size_t p = 0; p < np; ++p) {
    const auto& pt = outputs_.rail_points[p];
    for (int r = 0; r < 2; ++r) {
      const double mirror = r == 0 ? 1.0 : -1.0;
      const Eigen::Vector3d v = track_->material_velocity(r, output_probes_[std::size_t(r) * np + p], contact_.contact_x, y);
      out[k++] = mirror * pt.normal_y * v.y() + pt.normal_z * v.z();
    }
  }
  if (outputs_.modal_amplitudes) {
    for (int i = 0; i < wheelset_->dof_count(); ++i) out[k++] = y[wheelset_q_offset() + std::size_t(i)];
    for (int r = 0; r < 2; ++r)
      for (std::size_t i = track_->q_offset(r); i < track_->qdot_offset(r); ++i) out[k++] = y[i];
  }
}

std::vector<std::pair<std::string, std::string>> CoupledModel::attributes() const {
  auto list = [](const std::vector<double>& hz) {
    std::string s;
    char buf[32];
    for (double f : hz) {
      std::snprintf(buf, sizeof buf, "%s%.1f", s.empty() ? "" : " ", f);
      s += buf;
    }
    return s;
  };
  char torque[64];  // N m: the given torque or the one solved for a prescribed creepage
  std::snprintf(torque, sizeof torque, "%.17g N m", drive_torque_);
  std::vector<double> rail_hz;
  for (double w : track_->basis(0).pair_omegas()) rail_hz.push_back(w / (2.0 * 3.14159265358979323846));
  return {{"rail_mode_count", std::to_string(track_->basis(0).mode_count()) + " per rail"},
          {"rail_mode_frequencies_hz", list(rail_hz) + " (one per (n, j) section shape; n >= 1 shapes are cos/sin pairs)"},
          {"wheelset_mode_count", std::to_string(wheelset_->dof_count())},
          {"wheelset_mode_frequencies_hz",
           outputs_.wheelset_mode_frequencies.empty() ? "rigid wheelset" : list(outputs_.wheelset_mode_frequencies) + " (at rest)"},
          {"static_start", static_report_.summary()},
          {"drive_torque", torque}};
}

std::vector<SubsystemInfo> CoupledModel::subsystems() const {
  std::vector<SubsystemInfo> out;
  for (int r = 0; r < 2; ++r) {
    const std::size_t m = track_->qdot_offset(r) - track_->q_offset(r);
    out.push_back({std::string("rail ") + wheel_label(r) + " (modes)", track_->q_offset(r), m});
    const std::size_t extra = std::size_t(3 * track_->sleeper_count(r) + track_->layer_dof_count(r));
    out.push_back({std::string("rail ") + wheel_label(r) + (track_->sleeper_count(r) > 0 ? " sleepers" : " support layer"),
                   track_->sleeper_offset(r), extra});
  }
  out.push_back({"wheelset", wheelset_q_offset(), std::size_t(wheelset_->dof_count())});
  return out;
}

}  // namespace wtsim::system
