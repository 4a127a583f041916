// Verification of the coupled wheelset–track model (track.model = "flexible", issue #8):
// static start, sleeper passing, energy conservation, integrator agreement, Hertz vs EKP,
// time-step convergence. Small but complete models: two Timoshenko rails in a 24 m cyclic
// window with modes to 2.5 kHz, rigid wheelset, S1002/UIC60 contact at 300 km/h.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cmath>
#include <complex>
#include <functional>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "io/case_file.hpp"
#include "io/model_factory.hpp"
#include "model/geometry/s1002_wheel.hpp"
#include "model/system/coupled_model.hpp"
#include "model/wheelset/rigid_wheelset.hpp"
#include "solver/integrator.hpp"

namespace test_coupled_model {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double speed = 83.33333333333333;  // m/s (300 km/h)
constexpr double bay = 0.6;                  // m, sleeper spacing (paper Table 1)
constexpr double wheel_load = 60e3;          // N, half the 120 kN axle load

/// Rigid wheelset on two Timoshenko rails, 24 m window (40 bays), modes to 2.5 kHz,
/// continuous support, no roughness, Hertz + FASTSIM; `extra` TOML lines override.
std::string case_text(const std::string& extra) {
  return R"([wheelset]
model = "rigid"
speed = 83.33333333333333
[track]
model = "flexible"
support = "continuous"
window_length = 24.0
rail.section = "timoshenko"
rail.f_max = 2500.0
[contact]
normal = "hertz"
tangential = "fastsim"
[excitation]
type = "none"
[solver]
end_time = 0.05
)" + extra;
}

struct Built {
  io::CaseParameters c;
  std::unique_ptr<system::SimulationModel> owner;
  system::CoupledModel* m = nullptr;
};

Built build(const std::vector<std::string>& overrides) {
  Built b{io::parse_case_text(case_text(""), "coupled-test", overrides), nullptr, nullptr};
  b.owner = io::build_model(b.c);
  b.m = dynamic_cast<system::CoupledModel*>(b.owner.get());
  REQUIRE(b.m != nullptr);
  return b;
}

/// Samples of the per-wheel contact state at t_k = k dt, k = 0 … n.
struct Record {
  std::vector<double> t;
  std::vector<double> normal[2], vertical[2], lateral[2], approach[2];
  solver::SolverStatistics stats;
};

Record integrate(Built& b, const solver::IntegratorOptions& o, std::vector<double> y, double dt, int n) {
  Record r;
  auto integ = solver::make_integrator(*b.m, o, 0.0, y);
  for (int k = 0; k <= n; ++k) {
    const double t = k * dt;
    if (k > 0) integ->advance_to(t, y);
    r.t.push_back(t);
    for (int w = 0; w < 2; ++w) {
      const auto& s = b.m->contact_state(w, t, y.data());
      r.normal[w].push_back(s.normal_force);
      r.vertical[w].push_back(s.force_track.z());
      r.lateral[w].push_back(s.force_track.y());
      r.approach[w].push_back(s.approach);
    }
  }
  r.stats = integ->statistics();
  return r;
}

/// |complex amplitude| of the component at f of samples x over the whole record (drop the
/// last sample: the record spans a whole number of periods with n + 1 points).
double fourier_amplitude(const std::vector<double>& x, double dt, double f, std::size_t first = 0) {
  std::complex<double> s = 0.0;
  const std::size_t n = x.size() - 1 - first;
  for (std::size_t k = 0; k < n; ++k) s += x[first + k] * std::exp(std::complex<double>(0.0, -2 * pi * f * double(k) * dt));
  return 2.0 * std::abs(s) / double(n);
}

double rms_dynamic(const std::vector<double>& x, std::size_t first) {
  double mean = 0;
  for (std::size_t k = first; k < x.size(); ++k) mean += x[k];
  mean /= double(x.size() - first);
  double s = 0;
  for (std::size_t k = first; k < x.size(); ++k) s += (x[k] - mean) * (x[k] - mean);
  return std::sqrt(s / double(x.size() - first));
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TEST_CASE("coupled model: static start carries half the axle load per wheel and stays steady on continuous support") {
  const auto t0 = std::chrono::steady_clock::now();
  auto b = build({});
  auto y = b.m->static_equilibrium(0.0);
  const auto& rep = b.m->static_report();
  MESSAGE("static solve: " << rep.summary());
  REQUIRE(rep.converged);
  // The Newton–Krylov solve stops when every acceleration residual divided by its diagonal
  // stiffness is ≤ 1e-12 m (StaticSolveOptions::displacement_tolerance). For the wheelset bounce
  // coordinate the diagonal is the contact stiffness k_c/m (k_c = Σ dN/dδ = Σ 3N/(2δ) for Hertz),
  // so |ΣF_z − P| ≤ k_c·1e-12 m; roll gives the same bound on the left/right difference. k_c ≈
  // 3e9 N/m → a few mN; 10× margin for the finite-difference diagonal.
  double kc = 0.0;
  for (int w = 0; w < 2; ++w) {
    const auto& s = b.m->contact_state(w, 0.0, y.data());
    kc += 1.5 * s.normal_force / s.approach;
  }
  const double tol = 10.0 * kc * 1e-12;
  for (int w = 0; w < 2; ++w) {
    const auto& s = b.m->contact_state(w, 0.0, y.data());
    MESSAGE("wheel " << w << ": F_z = " << s.force_track.z() << " N (error " << s.force_track.z() - wheel_load
                     << " N, bound " << tol << " N), N = " << s.normal_force << " N, delta = " << s.approach * 1e6
                     << " um, gamma = " << s.contact_angle << " rad, dy = " << s.lateral_shift * 1e6 << " um");
    CHECK(std::abs(s.force_track.z() - wheel_load) < tol);
  }
  // Continuous support, no roughness: the moving-frame problem is time-invariant and the start
  // (solver.start = "rolling", the default) is its steady rolling state, so the contact forces
  // must stay at their t = 0 values. Issue #8/#15 criterion: < 0.1 % of N over 20 ms, for the
  // normal and the lateral force (track Y).
  auto steadiness = [&](Built& bb, const std::vector<double>& y0) {
    const auto r = integrate(bb, io::integrator_options(bb.c), y0, 1e-4, 200);
    double worst_n = 0.0, worst_l = 0.0;
    for (int w = 0; w < 2; ++w)
      for (std::size_t k = 0; k < r.normal[w].size(); ++k) {
        worst_n = std::max(worst_n, std::abs(r.normal[w][k] - r.normal[w][0]) / r.normal[w][0]);
        worst_l = std::max(worst_l, std::abs(r.lateral[w][k] - r.lateral[w][0]) / r.normal[w][0]);
      }
    return std::pair{worst_n, worst_l};
  };
  const auto [worst, worst_lateral] = steadiness(b, y);
  auto bs = build({"solver.start=\"static\""});
  const auto ys = bs.m->static_equilibrium(0.0);
  const auto [static_n, static_l] = steadiness(bs, ys);
  MESSAGE("continuous support, no roughness, 20 ms: rolling start max |N - N0|/N0 = " << worst << ", |Fy - Fy0|/N0 = "
          << worst_lateral << " (" << rep.summary() << "); static start " << static_n << ", " << static_l << " ("
          << bs.m->static_report().summary() << "), " << seconds_since(t0) << " s");
  CHECK(worst < 1e-3);
  CHECK(worst_lateral < 1e-3);
}

TEST_CASE("coupled model: sleeper passing gives a dominant V/d component on discrete support only") {
  const auto t0 = std::chrono::steady_clock::now();
  const double fs = speed / bay;  // 138.9 Hz
  const double period = 1.0 / fs;
  const int per_period = 72;      // samples per sleeper period (0.1 ms)
  const int periods = 5;
  const double dt = period / per_period;
  double amp[2] = {0, 0};
  for (int discrete = 0; discrete < 2; ++discrete) {
    auto b = build({std::string("track.support=") + (discrete ? "discrete" : "continuous")});
    auto y = b.m->static_equilibrium(0.0);
    const auto r = integrate(b, io::integrator_options(b.c), y, dt, periods * per_period);
    // skip the first period (start-up from the frozen-sleeper static state), then 4 whole periods
    const std::size_t first = per_period;
    amp[discrete] = fourier_amplitude(r.normal[0], dt, fs, first);
    double other = 0.0;  // largest other harmonic of 1/(4 periods) below 2 kHz
    for (int j = 1; j * fs / 4 < 2000.0; ++j)
      if (j != 4) other = std::max(other, fourier_amplitude(r.normal[0], dt, j * fs / 4, first));
    MESSAGE(std::string(discrete ? "discrete" : "continuous") << " support: |N| at V/d = " << amp[discrete]
            << " N, largest other component " << other << " N, rms " << rms_dynamic(r.normal[0], first) << " N");
    if (discrete) CHECK(amp[discrete] > other);
  }
  MESSAGE("sleeper-passing amplitude ratio discrete/continuous = " << amp[1] / amp[0] << " (" << seconds_since(t0) << " s)");
  CHECK(amp[1] > 100.0 * amp[0]);
}

namespace {

/// Energy of the coupled model with y = [q; q̇] pairs (TrackSystem + wheelset layout):
///   H = ½ q̇ᵀ M q̇ + ½ qᵀ K q + Σ_w (2/5) N_w δ_w − Q0ᵀ q,
/// M diagonal (unit modal rail mass, m_s/d for the smeared sleeper layer, the rigid
/// wheelset's mass matrix), K = −M J_{q̈,q} (contains K̃ − V²Ã of the rails and the layer's
/// −V²k² term), Q0 = M × the wheelset's constant acceleration. The gyroscopic part −M J_{q̈,q̇}
/// is skew and does no work. (2/5) N δ = (2/5) C_H δ^{5/2} is the Hertz potential.
class EnergyForm {
 public:
  EnergyForm(system::CoupledModel& m, const io::CaseParameters& c) : m_(m) {
    const auto& tr = m.track();
    const double layer_mass = c.real("track.sleeper.mass") / c.real("track.sleeper_spacing");
    for (int r = 0; r < tr.rail_count(); ++r) {
      const std::size_t nm = tr.qdot_offset(r) - tr.q_offset(r);
      for (std::size_t i = 0; i < nm; ++i) add(tr.q_offset(r) + i, tr.qdot_offset(r) + i, 1.0);
      REQUIRE(tr.sleeper_count(r) == 0);  // continuous support only (discrete pads are time-varying)
      for (int i = 0; i < tr.layer_dof_count(r); ++i)
        add(tr.sleeper_offset(r) + std::size_t(i), tr.sleeper_velocity_offset(r) + std::size_t(i), layer_mass);
    }
    const auto* ws = dynamic_cast<const wheelset::RigidWheelset*>(&m.wheelset());
    REQUIRE(ws != nullptr);
    for (int i = 0; i < ws->dof_count(); ++i) {
      add(m.wheelset_q_offset() + std::size_t(i), m.wheelset_v_offset() + std::size_t(i), ws->mass_matrix()(i, i));
      load_.push_back({m.wheelset_q_offset() + std::size_t(i), ws->mass_matrix()(i, i) * ws->constant_acceleration()[i]});
    }
    REQUIRE(pos_.size() * 2 == m.size());
    // split J: position rows must be exactly q̇; velocity rows give K (q columns) and G (q̇ columns)
    std::vector<long> row_of(m.size(), -1);
    std::vector<int> is_vel(m.size(), 0);
    for (std::size_t i = 0; i < pos_.size(); ++i) row_of[vel_[i]] = long(i), row_of[pos_[i]] = long(i), is_vel[vel_[i]] = 1;
    const auto& J = m.implicit_operator();
    double kmax = 0.0;
    for (int col = 0; col < J.cols; ++col)
      for (int k = J.col_ptr[std::size_t(col)]; k < J.col_ptr[std::size_t(col) + 1]; ++k) {
        const std::size_t row = std::size_t(J.row_index[std::size_t(k)]);
        const double v = J.values[std::size_t(k)];
        const std::size_t i = std::size_t(row_of[row]), j = std::size_t(row_of[std::size_t(col)]);
        if (!is_vel[row]) {
          if (v != 0.0 && !(is_vel[std::size_t(col)] && i == j && v == 1.0)) ++bad_position_rows;
          continue;
        }
        const double kij = -mass_[i] * v;
        if (is_vel[std::size_t(col)]) {
          gyro_.push_back({i, j, kij});
        } else {
          stiff_.push_back({i, j, kij});
          kmax = std::max(kmax, std::abs(kij));
        }
      }
    // symmetry of K and skewness of G (damping off): compare with the transposed entries
    std::map<std::pair<std::size_t, std::size_t>, double> ks, gs;
    double gmax = 0.0;
    for (const auto& x : stiff_) ks[{x.i, x.j}] += x.v;
    for (const auto& x : gyro_) gs[{x.i, x.j}] += x.v, gmax = std::max(gmax, std::abs(x.v));
    auto at = [](const auto& map, std::size_t i, std::size_t j) {
      const auto it = map.find({i, j});
      return it == map.end() ? 0.0 : it->second;
    };
    for (const auto& [ij, v] : ks) asymmetry = std::max(asymmetry, std::abs(v - at(ks, ij.second, ij.first)) / kmax);
    for (const auto& [ij, v] : gs)
      symmetric_gyro = std::max(symmetric_gyro, std::abs(v + at(gs, ij.second, ij.first)) / std::max(gmax, 1e-300));
  }

  [[nodiscard]] double operator()(double t, const std::vector<double>& y) const {
    double T = 0, V = 0, L = 0, U = 0;
    for (std::size_t i = 0; i < pos_.size(); ++i) T += 0.5 * mass_[i] * y[vel_[i]] * y[vel_[i]];
    for (const auto& x : stiff_) V += 0.5 * y[pos_[x.i]] * x.v * y[pos_[x.j]];
    for (const auto& l : load_) L -= l.second * y[l.first];
    for (int w = 0; w < 2; ++w) {
      const auto& s = m_.contact_state(w, t, y.data());
      U += s.contact_energy;  // (2/5) N δ, or the strip law's stored energy
    }
    return T + V + L + U;
  }
  /// Σ_i M_i q̇_i a_i: the power of accelerations `a` (rows of a right-hand side) at velocities y.
  [[nodiscard]] double power(const std::vector<double>& y, const std::vector<double>& a) const {
    double P = 0;
    for (std::size_t i = 0; i < pos_.size(); ++i) P += mass_[i] * y[vel_[i]] * a[vel_[i]];
    return P;
  }
  [[nodiscard]] double kinetic(const std::vector<double>& y) const {
    double T = 0;
    for (std::size_t i = 0; i < pos_.size(); ++i) T += 0.5 * mass_[i] * y[vel_[i]] * y[vel_[i]];
    return T;
  }

  int bad_position_rows = 0;
  double asymmetry = 0.0, symmetric_gyro = 0.0;

 private:
  struct Entry {
    std::size_t i, j;
    double v;
  };
  void add(std::size_t p, std::size_t v, double m) { pos_.push_back(p), vel_.push_back(v), mass_.push_back(m); }
  system::CoupledModel& m_;
  std::vector<std::size_t> pos_, vel_;
  std::vector<double> mass_;
  std::vector<Entry> stiff_, gyro_;
  std::vector<std::pair<std::size_t, double>> load_;
};

// The energy checks use the conservative coupling: the point reference with the lateral potential
// force, whose contact forces are exactly −∂U/∂q of the model's contact energy U(δ, Δy). The
// default patch reference is closer to the full 3D contact solution (docs/verification.md) but its
// resultant direction is not the Δy-gradient of that U (test "... patch reference ..." below).
/// no damping anywhere, frictionless; every other contact key at its default
std::vector<std::string> undamped_frictionless() {
  return {"track.pad.vertical_damping=0", "track.pad.lateral_damping=0", "track.pad.longitudinal_damping=0",
          "track.ballast.vertical_damping=0", "track.ballast.lateral_damping=0",
          "track.ballast.longitudinal_damping=0", "track.rail.loss_factor=0", "contact.tangential=none"};
}

/// undamped, frictionless, the normal model's energy with the point reference and the lateral
/// potential force: the conservative coupling of the normal model
std::vector<std::string> undamped() {
  auto ov = undamped_frictionless();
  for (const char* o : {"contact.reference=point", "contact.lateral_potential_force=true", "contact.normal_energy=model"})
    ov.push_back(o);
  return ov;
}

struct EnergyDrift {
  double worst = 0.0;      ///< max |H − H0|/E over the outputs
  std::string statistics;  ///< the integrator's summary
};

/// Integrates y from t = 0 to steps·dt with options `o`, and returns the largest |H(t_k) − H0|/E
/// over the outputs t_k = k dt, E the kinetic energy of y at the start (the energy tests'
/// measure). `each_output(t_k, y)` sees every output state.
EnergyDrift max_energy_drift(system::CoupledModel& m, const EnergyForm& H, const solver::IntegratorOptions& o,
                             std::vector<double>& y, double dt, int steps,
                             const std::function<void(double, const std::vector<double>&)>& each_output = {}) {
  const double E = H.kinetic(y), H0 = H(0.0, y);
  auto integ = solver::make_integrator(m, o, 0.0, y);
  EnergyDrift d;
  for (int k = 1; k <= steps; ++k) {
    integ->advance_to(k * dt, y);
    d.worst = std::max(d.worst, std::abs(H(k * dt, y) - H0) / E);
    if (each_output) each_output(k * dt, y);
  }
  d.statistics = integ->statistics().summary();
  return d;
}

}  // namespace

TEST_CASE("coupled model: J is a conservative operator and the wheel side of the contact is a potential force") {
  const auto t0 = std::chrono::steady_clock::now();
  auto b = build(undamped());
  EnergyForm H(*b.m, b.c);
  MESSAGE("J: position rows other than q-dot: " << H.bad_position_rows << ", K = -M J_qq asymmetry " << H.asymmetry
          << ", symmetric part of G = -M J_qv " << H.symmetric_gyro);
  CHECK(H.bad_position_rows == 0);
  CHECK(H.asymmetry < 1e-12);     // round-off of M × (−J) entries
  CHECK(H.symmetric_gyro < 1e-12);
  // Power balance of the contact at a moving state (static state + wheelset bounce 0.02 m/s,
  // 1 ms later): the power of the contact forces on the wheelset and on the rails must equal
  // −dU/dt of the contact potential U = Σ (2/5) N δ when the wheelset / rail coordinates move
  // with their velocities (central differences, ε = 1e-7 s: truncation ~ ε² d³U/dt³ ≪ 1e-6 relative).
  auto y = b.m->static_equilibrium(0.0);
  y[b.m->wheelset_v_offset() + wheelset::RigidWheelset::vertical] += 0.02;
  solver::IntegratorOptions o;
  o.relative_tolerance = 1e-8;
  o.absolute_tolerance = 1e-13;
  auto integ = solver::make_integrator(*b.m, o, 0.0, y);
  const double t = 1e-3;
  integ->advance_to(t, y);
  std::vector<double> fe(y.size(), 0.0);
  b.m->explicit_rhs(t, y.data(), fe.data());
  const auto* ws = dynamic_cast<const wheelset::RigidWheelset*>(&b.m->wheelset());
  const std::size_t wq = b.m->wheelset_q_offset(), wv = b.m->wheelset_v_offset();
  const auto& tr = b.m->track();
  double P_ws = 0, P_rail = 0;
  for (int i = 0; i < ws->dof_count(); ++i)
    P_ws += ws->mass_matrix()(i, i) * y[wv + std::size_t(i)] * (fe[wv + std::size_t(i)] - ws->constant_acceleration()[i]);
  const double eps = 1e-7;
  auto wp = y, wm = y, rp = y, rm = y;
  for (int i = 0; i < ws->dof_count(); ++i)
    wp[wq + std::size_t(i)] += eps * y[wv + std::size_t(i)], wm[wq + std::size_t(i)] -= eps * y[wv + std::size_t(i)];
  for (int r = 0; r < 2; ++r)
    for (std::size_t i = 0; i < tr.qdot_offset(r) - tr.q_offset(r); ++i) {
      P_rail += y[tr.qdot_offset(r) + i] * fe[tr.qdot_offset(r) + i];
      rp[tr.q_offset(r) + i] += eps * y[tr.qdot_offset(r) + i], rm[tr.q_offset(r) + i] -= eps * y[tr.qdot_offset(r) + i];
    }
  auto U = [&](const std::vector<double>& yy, int w) {
    const auto& s = b.m->contact_state(w, t, yy.data());
    return s.approach > 0 ? 0.4 * s.normal_force * s.approach : 0.0;
  };
  double dU_ws = 0, dU_rail = 0, lateral_power = 0;
  for (int w = 0; w < 2; ++w) {
    dU_ws += (U(wp, w) - U(wm, w)) / (2 * eps);
    dU_rail += (U(rp, w) - U(rm, w)) / (2 * eps);
    // The lateral potential force F_dy = -dU/d(dy) (wheel_rail_coupling.hpp, step 6) against a
    // central difference of U in a lateral shift h of the wheelset, which moves dy by h and the
    // contact point rigidly: dU/dq_lat = -(F_y of the contact solver) - F_dy. Error bound: the
    // round-off of U (the approach is a difference of ~1e-4 m displacements: ~1e-19 m, i.e.
    // N·1e-19 m of U) over h, plus the O((h/0.1 mm)²) truncation inside a table row, plus the
    // coupling's own central difference of C_H (1e-8 relative).
    const double h = 1e-9;
    auto lp = y, lm = y;
    lp[wq + wheelset::RigidWheelset::lateral] += h, lm[wq + wheelset::RigidWheelset::lateral] -= h;
    const auto& s = b.m->contact_state(w, t, y.data());
    const double F_dy = s.potential_lateral_force, N = s.normal_force, F_contact_y = s.force_track.y() - F_dy;
    const double dU_dy = (U(lp, w) - U(lm, w)) / (2 * h) + F_contact_y;
    const double ddy_dt =
        (b.m->contact_state(w, t, rp.data()).lateral_shift - b.m->contact_state(w, t, rm.data()).lateral_shift) / (2 * eps);
    lateral_power += F_dy * ddy_dt;
    MESSAGE("wheel " << w << ": dy = " << s.lateral_shift * 1e6 << " um, dU/d(dy) from U " << dU_dy
            << " N, lateral potential force " << F_dy << " N (d delta/d dy = " << s.approach_slope
            << "), d(dy)/dt from rail motion " << ddy_dt * 1e3 << " mm/s");
    CHECK(std::abs(dU_dy + F_dy) < N * 1e-19 / h + 1e-6 * std::abs(F_dy));
  }
  MESSAGE("contact power on the wheelset " << P_ws << " W vs -dU/dt " << -dU_ws << " W; on the rails " << P_rail
          << " W vs -dU/dt " << -dU_rail << " W: mismatch " << P_rail + dU_rail << " W (the lateral potential force "
          << "does " << lateral_power << " W through the rail's dy motion) (" << seconds_since(t0) << " s)");
  // Both sides exact to the central difference: truncation eps²/6 d³U/dt³ ≲ (ω eps)²/6 |dU/dt|
  // with ω = 2π × 2.5 kHz, the highest rail mode: 4e-7 relative.
  const double fd_bound = std::pow(2 * pi * 2500.0 * eps, 2) / 6.0;
  CHECK(std::abs(P_ws + dU_ws) < fd_bound * std::abs(P_ws));
  CHECK(std::abs(P_rail + dU_rail) < fd_bound * std::abs(P_rail));
}

// The normal contact is a potential force (wheel_rail_coupling.hpp, step 6: the lateral force
// −dU/dΔy of the contact energy U(δ, Δy) at the Δy reference points), the rest of the undamped
// model is conservative (previous test), so H is constant up to the integrator's error: with rtol
// 1e-8 the local error per step in each state component is ≲ 1e-8 of its size, which is worth
// ≲ 1e-8 of the energy stored in it; over the record the accumulated error must stay ≲ 1e-5 E
// (E the kinetic energy of the perturbation, ~1000 steps at 1e-8). With rail modal damping (on
// the moving-frame rate: −q̇ᵀ C̃ q̇ ≤ 0) H must not rise by more than that between outputs.
// Both integrators the cases use: IMEX ARK436L2SA and the explicit Dormand-Prince pair (the
// paper cases' choice, docs/performance.md), which takes the linear part into its explicit stages.
TEST_CASE("coupled model: energy is conserved without damping and decreases with rail damping") {
  const auto t0 = std::chrono::steady_clock::now();
  const double v0 = 0.02;  // m/s bounce of the wheelset (laterally symmetric)
  const double dt = 2e-4;
  const int n = 10;  // 2 ms
  for (int pass = 0; pass < 4; ++pass) {
    const int damped = pass % 2;
    solver::IntegratorOptions o;
    o.relative_tolerance = 1e-8;
    o.absolute_tolerance = 1e-13;
    if (pass >= 2) {
      o.method = solver::Method::erk;
      o.table = "DORMAND_PRINCE_7_4_5";
    }
    auto ov = undamped();
    if (damped) ov.push_back("track.rail.loss_factor=0.012");
    auto b = build(ov);
    EnergyForm H(*b.m, b.c);
    auto y = b.m->static_equilibrium(0.0);
    const double H_static = H(0.0, y);
    y[b.m->wheelset_v_offset() + wheelset::RigidWheelset::vertical] += v0;
    const double E = H.kinetic(y);
    const double H0 = H(0.0, y);
    double rise = 0.0, prev = H0;
    const auto drift = max_energy_drift(*b.m, H, o, y, dt, n, [&](double t, const std::vector<double>& yk) {
      const double h = H(t, yk);
      rise = std::max(rise, (h - prev) / E);
      prev = h;
    });
    const double worst = drift.worst;
    const std::string label = std::string(pass >= 2 ? "erk, " : "imex-ark, ") + (damped ? "rail loss factor 0.012" : "undamped");
    MESSAGE(label << ": E = " << E << " J, H0 - H_static = "
            << H0 - H_static << " J, max |H - H0|/E = " << worst << ", largest increase of H per " << dt * 1e3
            << " ms " << rise << " E over " << n * dt * 1e3 << " ms (" << drift.statistics << ", "
            << seconds_since(t0) << " s)");
    if (!damped)
      CHECK(worst < 1e-5);
    else
      CHECK(rise < 1e-5);
  }
}

// The chosen defaults (contact.normal_energy = "strip_law", contact.reference = "patch",
// contact.lateral_potential_force = false) are conservative by construction: the strip law's
// normal force and lateral potential force are the derivatives of the one stored U(δ, Δy)
// (tests/contact/test_strip_law_energy.cpp), applied where δ and Δy are measured; the patch
// reference then only places the creep forces (frictionless here). So H must stay constant to the
// same integrator-truncation bound as the point + potential coupling above (rtol 1e-8 per step
// over 10 outputs: 1e-5 E). Only damping and friction are switched off; every contact key but
// contact.normal (both models) is at its default.
TEST_CASE("coupled model: energy is conserved with the default coupling (strip-law normal energy, patch reference)") {
  const auto t0 = std::chrono::steady_clock::now();
  for (const char* normal : {"hertz", "ekp"}) {
    auto ov = undamped_frictionless();
    ov.push_back(std::string("contact.normal=") + normal);
    auto b = build(ov);
    EnergyForm H(*b.m, b.c);
    auto y = b.m->static_equilibrium(0.0);
    MESSAGE("static start: " << b.m->static_report().summary());
    // the start settles laterally off-centre (Δy differs per wheel), so check the vertical balance
    double vertical = 0.0;
    for (int w = 0; w < 2; ++w) {
      const auto& s = b.m->contact_state(w, 0.0, y.data());
      CHECK(s.potential_lateral_force != 0.0);  // the energy's lateral gradient is applied
      vertical += s.force_track.z();
    }
    CHECK(std::abs(vertical - 2 * wheel_load) < 0.062);  // the static-start bound of the first test, both wheels
    y[b.m->wheelset_v_offset() + wheelset::RigidWheelset::vertical] += 0.02;
    solver::IntegratorOptions o;
    o.relative_tolerance = 1e-8;
    o.absolute_tolerance = 1e-13;
    const auto drift = max_energy_drift(*b.m, H, o, y, 2e-4, 10);
    MESSAGE("strip law, " << std::string(normal) << ", patch reference: max |H - H0|/E over 2 ms = " << drift.worst
                          << " (" << drift.statistics << ", " << seconds_since(t0) << " s)");
    CHECK(drift.worst < 1e-5);
  }
}

// contact.lateral_potential_force = false is the paper's coupling (N n and creep forces only):
// the potential force is absent, and the energy drift measured before it existed (1.2e-2 E in
// 2 ms, docs/verification.md) comes back — far above the 1e-5 E the conservative coupling keeps.
TEST_CASE("coupled model: without the lateral potential force (the paper's coupling) energy is not conserved") {
  solver::IntegratorOptions o;
  o.relative_tolerance = 1e-8;
  o.absolute_tolerance = 1e-13;
  auto ov = undamped();
  ov.push_back("contact.lateral_potential_force=false");
  auto b = build(ov);
  EnergyForm H(*b.m, b.c);
  auto y = b.m->static_equilibrium(0.0);
  for (int w = 0; w < 2; ++w) {
    const auto& s = b.m->contact_state(w, 0.0, y.data());
    CHECK(s.potential_lateral_force == 0.0);
    CHECK(std::abs(s.force_track.z() - wheel_load) < 0.031);  // the static-start bound of the first test
  }
  y[b.m->wheelset_v_offset() + wheelset::RigidWheelset::vertical] += 0.02;
  const double worst = max_energy_drift(*b.m, H, o, y, 2e-4, 10).worst;
  MESSAGE("paper coupling: max |H - H0|/E over 2 ms = " << worst);
  CHECK(worst > 1e-3);
}

// The normal model's patch coupling (contact.normal_energy = "model", contact.reference = "patch",
// no lateral potential force; the default before the strip law) is not conservative, and this is
// why, exactly: H (the energy of the conservative point + potential-force coupling, whose force is
// −∇H: tests above) changes along that model's trajectory at the
// rate dH/dt = Σ M q̇ (a_patch − a_conservative), the power of the difference of the two contact
// forces at the same state (the implicit parts are identical). That difference is the lateral
// force the patch resultant adds beyond N n, N sin(γ_ref − γ), minus the potential force −dU/dΔy
// that the energy U(δ, Δy) of the normal model requires: the patch direction is not the Δy-gradient
// of the Hertz (or EKP) energy. Checked: H − H0 equals the integral of that power (trapezoid on
// 10 µs samples: relative error (2π f_max dt)²/12 = 2e-3 of ∫|P| dt, plus the integrator's 1e-5 E).
TEST_CASE("coupled model: the normal model's patch coupling's energy drift is the work of its non-potential lateral force") {
  const auto t0 = std::chrono::steady_clock::now();
  auto ov = undamped();  // point + potential force: conservative
  auto conservative = build(ov);
  ov.push_back("contact.reference=patch");
  ov.push_back("contact.lateral_potential_force=false");
  auto b = build(ov);  // the defaults of contact.reference / contact.lateral_potential_force, the normal model's energy
  EnergyForm H(*b.m, b.c);
  auto y = b.m->static_equilibrium(0.0);
  for (int w = 0; w < 2; ++w) {
    const auto s = b.m->contact_state(w, 0.0, y.data());
    const auto c = conservative.m->contact_state(w, 0.0, y.data());
    // track Y: the patch resultant's lateral force beyond that of N n (the same N, δ at this state)
    const double patch_lateral = s.force_track.y() - (c.force_track.y() - c.potential_lateral_force);
    MESSAGE("wheel " << w << " at the static state: gamma_ref - gamma = " << (s.contact_angle - s.geometric_contact_angle) * 1e3
                     << " mrad, lateral force beyond N n: patch " << patch_lateral
                     << " N, energy-consistent (potential force -dU/d(dy)) " << c.potential_lateral_force << " N");
  }
  y[b.m->wheelset_v_offset() + wheelset::RigidWheelset::vertical] += 0.02;
  const double E = H.kinetic(y), H0 = H(0.0, y);
  solver::IntegratorOptions o;
  o.relative_tolerance = 1e-8;
  o.absolute_tolerance = 1e-13;
  auto integ = solver::make_integrator(*b.m, o, 0.0, y);
  std::vector<double> fa(y.size()), fc(y.size());
  auto difference_power = [&](double t) {
    std::fill(fa.begin(), fa.end(), 0.0);
    std::fill(fc.begin(), fc.end(), 0.0);
    b.m->explicit_rhs(t, y.data(), fa.data());
    conservative.m->explicit_rhs(t, y.data(), fc.data());
    for (std::size_t i = 0; i < fa.size(); ++i) fa[i] -= fc[i];
    return H.power(y, fa);
  };
  const double dt = 1e-5;
  const int n = 200;  // 2 ms, as the energy tests
  double P_prev = difference_power(0.0), W = 0.0, W_abs = 0.0, worst = 0.0, drift = 0.0;
  for (int k = 1; k <= n; ++k) {
    integ->advance_to(k * dt, y);
    const double P = difference_power(k * dt);
    W += 0.5 * (P + P_prev) * dt;
    W_abs += 0.5 * (std::abs(P) + std::abs(P_prev)) * dt;
    P_prev = P;
    const double dH = H(k * dt, y) - H0;
    drift = std::max(drift, std::abs(dH) / E);
    worst = std::max(worst, std::abs(dH - W));
  }
  const double bound = 1e-5 * E + 2e-3 * W_abs;
  MESSAGE("normal-model patch coupling: max |H - H0|/E over 2 ms = " << drift << "; H(2 ms) - H0 = " << H(n * dt, y) - H0
          << " J, work of the non-potential force " << W << " J, largest |H - H0 - W| = " << worst << " J (bound "
          << bound << " J, E = " << E << " J) (" << seconds_since(t0) << " s)");
  CHECK(drift > 1e-4);  // not conservative ...
  CHECK(worst < bound);  // ... by exactly the work of the non-potential force
}

TEST_CASE("coupled model: energy stays constant over a wheel revolution with the contact sweeping across table rows") {
  // The same check on a smaller track (3 m window, modes to 800 Hz) over a whole wheel revolution
  // (2π r0 / V = 34.7 ms), with a lateral wheelset velocity as well (5 mm/s, no creep forces:
  // the wheelset oscillates on the gravitational stiffness), so that Δy crosses a row of the
  // contact table, where the force −dU/dΔy has a kink. Δy stays below the S1002/UIC60 contact
  // jump at |Δy| ≈ 0.2–0.3 mm, across which U is discontinuous (the table switches to the
  // nearer row) and H jumps.
  const auto t0 = std::chrono::steady_clock::now();
  const double revolution = 2 * pi * 0.46 / speed;
  const int revolutions = 1;  // ~8700 steps per revolution at rtol 1e-8: several are not affordable here
  solver::IntegratorOptions o;
  o.relative_tolerance = 1e-8;
  o.absolute_tolerance = 1e-13;
  auto ov = undamped();
  ov.push_back("track.window_length=3.0");
  ov.push_back("track.rail.f_max=800.0");
  auto b = build(ov);
  EnergyForm H(*b.m, b.c);
  auto y = b.m->static_equilibrium(0.0);
  y[b.m->wheelset_v_offset() + wheelset::RigidWheelset::vertical] += 0.02;
  y[b.m->wheelset_v_offset() + wheelset::RigidWheelset::lateral] += 0.005;
  const double E = H.kinetic(y);
  const int per_revolution = 20;
  const double dt = revolution / per_revolution;
  double dy_min = HUGE_VAL, dy_max = -HUGE_VAL;
  const auto drift = max_energy_drift(*b.m, H, o, y, dt, revolutions * per_revolution,
                                      [&](double t, const std::vector<double>& yk) {
                                        const double dy = b.m->contact_state(0, t, yk.data()).lateral_shift;
                                        dy_min = std::min(dy_min, dy), dy_max = std::max(dy_max, dy);
                                      });
  const double worst = drift.worst;
  const double row = contact::ContactTableOptions{}.dy_step;  // the case builds the default table rows
  REQUIRE(std::floor(dy_min / row) != std::floor(dy_max / row));  // a row boundary was crossed
  MESSAGE("undamped, " << revolutions << " wheel revolutions (" << revolutions * revolution * 1e3 << " ms): E = " << E
          << " J, max |H - H0|/E = " << worst << ", left dy in [" << dy_min * 1e6 << ", " << dy_max * 1e6 << "] um ("
          << drift.statistics << ", " << seconds_since(t0) << " s)");
  CHECK(worst < 1e-5);
}

namespace {

// Short roughness case: 0.06 m / 1 µm corrugation (1389 Hz at 300 km/h, near the P1 resonance of
// the wheel on the contact spring and the rail), starting at r(0) = 0 from the static state.
std::vector<std::string> corrugation(double amplitude = 1e-6) {
  return {"excitation.type=sinusoid", "excitation.sinusoid.wavelength=0.06",
          "excitation.sinusoid.amplitude=" + std::to_string(amplitude)};
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::abs(a[k] - b[k]));
  return d;
}

}  // namespace

TEST_CASE("coupled model: IMEX, ERK and CVODE BDF agree on the normal force within their tolerances") {
  const auto t0 = std::chrono::steady_clock::now();
  const double rtol = 1e-7, atol = 1e-12;
  const double dt = 5e-5;
  const int n = 100;  // 5 ms
  Record rec[3];
  const char* names[3] = {"imex-ark", "erk", "cvode-bdf"};
  double kH = 0, z0 = 0;
  for (int i = 0; i < 3; ++i) {
    auto ov = corrugation();
    ov.push_back(std::string("solver.method=") + names[i]);
    auto b = build(ov);
    auto o = io::integrator_options(b.c);
    o.relative_tolerance = rtol;
    o.absolute_tolerance = atol;
    auto y = b.m->static_equilibrium(0.0);
    const auto& s = b.m->contact_state(0, 0.0, y.data());
    kH = 1.5 * s.normal_force / s.approach;
    z0 = std::abs(y[b.m->wheelset_q_offset() + wheelset::RigidWheelset::vertical]);
    rec[i] = integrate(b, o, y, dt, n);
    MESSAGE(std::string(names[i]) << ": " << rec[i].stats.summary());
  }
  double dyn = 0;
  for (double N : rec[0].normal[0]) dyn = std::max(dyn, std::abs(N - rec[0].normal[0][0]));
  // Error budget: the controllers keep each step's local error below rtol·|y_i| + atol per
  // component; on the contact that is an approach error of the size of the wheelset position
  // (|z_w|, the static settlement), worth e_N = k_H (rtol |z_w| + atol) of normal force
  // (k_H = dN/dδ = 3N/(2δ)). The response is damped and bounded, so the global difference of
  // two methods must stay within a few such step errors; one e_N is asserted (the controllers
  // work well inside their tolerance).
  for (int i = 1; i < 3; ++i) {
    const double d = std::max(max_difference(rec[0].normal[0], rec[i].normal[0]),
                              max_difference(rec[0].normal[1], rec[i].normal[1]));
    const double bound = kH * (rtol * z0 + atol);
    MESSAGE("imex-ark vs " << std::string(names[i]) << ": max |dN| = " << d << " N (" << d / dyn
            << " of the dynamic force range " << dyn << " N), bound k_H (rtol |z_w| + atol) = " << bound << " N");
    CHECK(d < bound);
  }
  MESSAGE("integrator comparison: " << seconds_since(t0) << " s");
}

TEST_CASE("coupled model: Hertz and EKP give nearly the same vertical force (paper Fig. 9a)") {
  const auto t0 = std::chrono::steady_clock::now();
  const double dt = 5e-5;
  const int n = 160;  // 8 ms
  const std::size_t first = 40;  // skip the first 2 ms (start-up of the corrugation response)
  Record rec[2];
  for (int e = 0; e < 2; ++e) {
    auto ov = corrugation(5e-6);
    ov.push_back(std::string("contact.normal=") + (e ? "ekp" : "hertz"));
    auto b = build(ov);
    auto y = b.m->static_equilibrium(0.0);
    rec[e] = integrate(b, io::integrator_options(b.c), y, dt, n);
  }
  const double vz[2] = {rms_dynamic(rec[0].vertical[0], first), rms_dynamic(rec[1].vertical[0], first)};
  const double vy[2] = {rms_dynamic(rec[0].lateral[0], first), rms_dynamic(rec[1].lateral[0], first)};
  double mean_y[2] = {0, 0};
  for (int e = 0; e < 2; ++e) {
    for (std::size_t k = first; k < rec[e].lateral[0].size(); ++k) mean_y[e] += rec[e].lateral[0][k];
    mean_y[e] /= double(rec[e].lateral[0].size() - first);
  }
  MESSAGE("rms dynamic vertical force: Hertz " << vz[0] << " N, EKP " << vz[1] << " N, ratio EKP/Hertz "
          << vz[1] / vz[0]);
  MESSAGE("lateral force (left wheel): mean Hertz " << mean_y[0] << " N, EKP " << mean_y[1] << " N; rms dynamic Hertz "
          << vy[0] << " N, EKP " << vy[1] << " N, ratio EKP/Hertz " << vy[1] / vy[0] << " (" << seconds_since(t0)
          << " s)");
  // EKP reproduces Hertz for elliptic contacts (contact.md: +0.35 % in N(δ) for the S1002/UIC60
  // patch); the linearised contact stiffness differs by less than that, so the dynamic
  // vertical force differs by far less than the 15 % allowed here (the issue's bound; EKP's
  // non-elliptic pressure and the virtual penetration change the patch, not N(δ) much).
  CHECK(std::abs(vz[1] / vz[0] - 1.0) < 0.15);
}

TEST_CASE("coupled model: fixed-step IMEX ARK436 converges at about its order") {
  const auto t0 = std::chrono::steady_clock::now();
  const double T = 2e-3, dt_out = 1e-4;
  const double h0 = 2e-5;
  std::vector<double> N[3];
  for (int l = 0; l < 3; ++l) {
    auto ov = corrugation();
    // Hertz's N(δ) is analytic; the strip law's (the default normal energy) is piecewise linear
    // between the δ at which s-grid points enter the patch (trapezoid rule on the gap grid), and
    // that kink caps the observed order of any method (measured 1.3 with it)
    ov.push_back("contact.normal_energy=model");
    const double h = h0 / double(1 << l);
    ov.push_back("solver.step_control=fixed");
    ov.push_back("solver.fixed_step=" + std::to_string(h));
    auto b = build(ov);
    auto o = io::integrator_options(b.c);
    REQUIRE(o.fixed_step);
    auto y = b.m->static_equilibrium(0.0);
    const auto r = integrate(b, o, y, dt_out, int(std::round(T / dt_out)));
    N[l] = r.normal[0];
  }
  const double d1 = max_difference(N[0], N[1]), d2 = max_difference(N[1], N[2]);
  const double order = std::log2(d1 / d2);
  MESSAGE("fixed steps " << h0 << ", " << h0 / 2 << ", " << h0 / 4 << " s: max |N_h - N_h/2| = " << d1
          << " N, |N_h/2 - N_h/4| = " << d2 << " N, observed order " << order << " (" << seconds_since(t0) << " s)");
  // ARK436L2SA is order 4 (explicit and implicit tables); stage order 2 would show ~2 if the
  // implicitly treated stiff rail/support modes dominated the force error.
  CHECK(order > 3.3);
  CHECK(order < 4.7);
}

// Issue #15, finding 3: the parts of the lateral potential force −dU/dΔy (wheel_rail_coupling.hpp
// step 6) at the static state for contact probe grids of 0.5, 1 and 2 mm. The contact stiffness
// part is a property of the table (grid-independent by construction, up to the static solution's
// own dependence on the grid); the elastic-gradient parts are derivatives of the sampled
// displacement field: for the Timoshenko section the field across the head is the beam's rigid
// section motion, so the piecewise-linear samples on the curved head are exact to O(step κ_head)
// (κ = 1/0.3 m: ≤ 0.7 % at 2 mm). A part that changes by more would be a discretisation artefact.
TEST_CASE("coupled model: lateral potential force parts do not depend on the probe grid step (Timoshenko, EKP)") {
  const auto t0 = std::chrono::steady_clock::now();
  const double steps[] = {0.5e-3, 1e-3, 2e-3};
  double parts[3][4] = {};
  for (int k = 0; k < 3; ++k) {
    auto b = build({"contact.normal=ekp", "contact.reference=point", "contact.lateral_potential_force=true",
                    "contact.probe_grid_step=" + std::to_string(steps[k])});
    const auto y = b.m->static_equilibrium(0.0);
    const auto& s = b.m->contact_state(0, 0.0, y.data());
    const double p[4] = {s.potential_force_stiffness, s.potential_force_rail_gradient, s.potential_force_wheel_gradient,
                         s.potential_force_turning};
    std::copy(p, p + 4, parts[k]);
    CHECK(s.potential_lateral_force == doctest::Approx(p[0] + p[1] + p[2] + p[3]).epsilon(1e-12));
    MESSAGE("grid " << steps[k] * 1e3 << " mm: stiffness " << p[0] << " N, rail gradient " << p[1]
                    << " N, wheel gradient " << p[2] << " N, turning " << p[3] << " N (dy = " << s.lateral_shift * 1e6
                    << " um)");
  }
  const double total = std::abs(parts[1][0]) + std::abs(parts[1][1]) + std::abs(parts[1][2]) + std::abs(parts[1][3]);
  for (int part = 0; part < 4; ++part)
    for (int k : {0, 2})
      CHECK(std::abs(parts[k][part] - parts[1][part]) <= 0.007 * std::abs(parts[1][part]) + 1e-6 * total);
  MESSAGE("(" << seconds_since(t0) << " s)");
}

// Issue #15, finding 9: the spin moment acts on the wheelset as a couple of longitudinal forces
// across the tread probe grid (wheel_rail_coupling.hpp step 7), whose generalized force is M times
// the rotation about n of the surface neighbourhood. For the rigid wheelset the rotation of each
// coordinate is known: roll e_X, yaw e_Z, spin e_Y, translations none, so the map must be n·axis:
// 0, cos γ, −σ sin γ. The grid difference is exact for the linear rigid field along the chord
// between the two grid points; the chord is off the tangent by ≤ ½ Δ |F''| (Δ = 1 mm grid), the
// whole error bound of the rotational entries.
TEST_CASE("coupled model: the spin moment's generalized force on the rigid wheelset is M n·(rotation axis)") {
  auto b = build({"contact.reference=point"});
  const auto y = b.m->static_equilibrium(0.0);
  const auto tread = geometry::make_s1002_profile();
  for (int w = 0; w < 2; ++w) {
    const auto& s = b.m->contact_state(w, 0.0, y.data());
    const double sigma = w == 0 ? 1.0 : -1.0;
    const Eigen::RowVectorXd R = b.m->coupling(w).wheel_normal_rotation_map();
    const double h = 1e-6, curvature = std::abs(tread.slope(s.wheel_y + h) - tread.slope(s.wheel_y - h)) / (2 * h);
    const double bound = 0.5 * 1e-3 * curvature + 1e-12;
    MESSAGE("wheel " << w << ": gamma " << s.contact_angle << ", rotation map (y, z, roll, yaw, spin) " << R
                     << ", spin moment " << s.spin_moment << " N m, bound " << bound);
    CHECK(std::abs(R[wheelset::RigidWheelset::lateral]) < 1e-12);
    CHECK(std::abs(R[wheelset::RigidWheelset::vertical]) < 1e-12);
    CHECK(std::abs(R[wheelset::RigidWheelset::roll]) < 1e-12);
    CHECK(std::abs(R[wheelset::RigidWheelset::yaw] - std::cos(s.contact_angle)) < bound);
    CHECK(std::abs(R[wheelset::RigidWheelset::spin] + sigma * std::sin(s.contact_angle)) < bound);
    CHECK(std::abs(s.spin_moment) > 0.0);  // the geometric spin −σ sin γ / r loads the couple
  }
}

}  // namespace test_coupled_model
