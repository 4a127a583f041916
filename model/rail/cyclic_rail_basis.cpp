#include "model/rail/cyclic_rail_basis.hpp"

#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <string>
#include <thread>

#include "model/rail/rail_point_probe.hpp"

namespace wtsim::rail {

double RailMode::frequency_hz() const { return omega / (2.0 * std::numbers::pi); }

CyclicRailBasis::CyclicRailBasis(std::shared_ptr<const SectionModel> section, const CyclicRailOptions& options)
    : section_(std::move(section)), options_(options) {
  validate_options();
  estimate_ = estimate_mode_count(*section_, window_, options_.f_max);
  if (estimate_.modes > options_.max_modes) {
    throw std::invalid_argument("rail modal basis: f_max = " + std::to_string(options_.f_max) + " Hz on L = " +
                                std::to_string(window_.length) + " m needs about " + std::to_string(estimate_.modes) +
                                " modes (harmonics n < " + std::to_string(estimate_.harmonic_end) +
                                "), more than max_modes = " + std::to_string(options_.max_modes) +
                                "; lower f_max or the window length");
  }
  const double wmax = 2.0 * std::numbers::pi * options_.f_max;
  const int nh = estimate_.harmonic_end;
  std::vector<SectionModes> per_n(static_cast<std::size_t>(nh));
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    for (int n = next++; n < nh; n = next++) {
      try {
        per_n[static_cast<std::size_t>(n)] = section_->solve(window_.wavenumber(n), wmax);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < options_.threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);

  long pairs = 0, total = 0;
  for (int n = 0; n < nh; ++n) {
    const long m = per_n[static_cast<std::size_t>(n)].omega.size();
    pairs += m;
    total += (n == 0 ? 1 : 2) * m;
  }
  if (total > options_.max_modes) {
    throw std::invalid_argument("rail modal basis: " + std::to_string(total) + " modes below f_max = " +
                                std::to_string(options_.f_max) + " Hz, more than max_modes = " + std::to_string(options_.max_modes));
  }
  pair_shapes_.resize(section_->dof_count(), pairs);
  std::vector<int> harmonic;
  std::vector<double> omega;
  int p = 0;
  for (int n = 0; n < nh; ++n) {
    const SectionModes& sm = per_n[static_cast<std::size_t>(n)];
    // ∫_0^L cos² = ∫_0^L sin² = L/2 (n ≥ 1), ∫_0^L 1 = L (n = 0)
    const double scale = std::sqrt((n == 0 ? 1.0 : 2.0) / window_.length);
    for (int j = 0; j < sm.omega.size(); ++j, ++p) {
      pair_shapes_.col(p) = scale * sm.shapes.col(j);
      harmonic.push_back(n);
      omega.push_back(sm.omega(j));
    }
  }
  build_mode_list(harmonic, omega);
}

CyclicRailBasis::CyclicRailBasis(std::shared_ptr<const SectionModel> section, const CyclicRailOptions& options,
                                 const std::vector<int>& pair_harmonic, const std::vector<double>& pair_omega,
                                 Eigen::MatrixXd pair_shapes)
    : section_(std::move(section)), options_(options), pair_shapes_(std::move(pair_shapes)) {
  validate_options();
  const std::size_t np = pair_harmonic.size();
  if (pair_omega.size() != np || static_cast<std::size_t>(pair_shapes_.cols()) != np || pair_shapes_.rows() != section_->dof_count()) {
    throw std::invalid_argument("rail modal basis restore: " + std::to_string(np) + " harmonics, " + std::to_string(pair_omega.size()) +
                                " frequencies and a " + std::to_string(pair_shapes_.rows()) + " x " + std::to_string(pair_shapes_.cols()) +
                                " shape array do not match (section has " + std::to_string(section_->dof_count()) + " DOFs)");
  }
  const double wmax = 2.0 * std::numbers::pi * options_.f_max;
  for (std::size_t i = 0; i < np; ++i) {
    if (pair_harmonic[i] < 0 || (i > 0 && pair_harmonic[i] < pair_harmonic[i - 1]))
      throw std::invalid_argument("rail modal basis restore: harmonics must be >= 0 and non-decreasing (pair " + std::to_string(i) + ")");
    if (!(pair_omega[i] >= 0.0) || pair_omega[i] > wmax)
      throw std::invalid_argument("rail modal basis restore: omega of pair " + std::to_string(i) + " = " + std::to_string(pair_omega[i]) +
                                  " rad/s, expected in [0, 2 pi f_max]");
  }
  if (!pair_shapes_.allFinite()) throw std::invalid_argument("rail modal basis restore: shape array has non-finite values");
  build_mode_list(pair_harmonic, pair_omega);
  estimate_ = {mode_count(), pair_harmonic.empty() ? 0 : pair_harmonic.back() + 1, true};
  if (mode_count() > options_.max_modes)
    throw std::invalid_argument("rail modal basis restore: " + std::to_string(mode_count()) + " modes, more than max_modes = " +
                                std::to_string(options_.max_modes));
}

void CyclicRailBasis::validate_options() {
  if (!section_) throw std::invalid_argument("cyclic rail basis: no section model given");
  window_ = make_cyclic_window(options_.length, options_.bay);
  if (!(options_.loss_factor >= 0.0) || !std::isfinite(options_.loss_factor))
    throw std::invalid_argument("rail loss factor zeta = " + std::to_string(options_.loss_factor) + ": expected >= 0");
  if (options_.threads < 1) throw std::invalid_argument("cyclic rail basis: threads = " + std::to_string(options_.threads) + ", expected >= 1");
}

void CyclicRailBasis::build_mode_list(const std::vector<int>& pair_harmonic, const std::vector<double>& pair_omega) {
  modes_.clear();
  pair_first_mode_.clear();
  int j = 0;
  for (std::size_t p = 0; p < pair_harmonic.size(); ++p) {
    j = (p > 0 && pair_harmonic[p] == pair_harmonic[p - 1]) ? j + 1 : 0;
    pair_first_mode_.push_back(static_cast<int>(modes_.size()));
    RailMode mode;
    mode.n = pair_harmonic[p];
    mode.j = j;
    mode.pair = static_cast<int>(p);
    mode.wavenumber = window_.wavenumber(mode.n);
    mode.omega = pair_omega[p];
    modes_.push_back(mode);
    if (mode.n > 0) {
      mode.family = ModeFamily::Sin;
      modes_.push_back(mode);
    }
  }
}

std::vector<int> CyclicRailBasis::pair_harmonics() const {
  std::vector<int> h;
  for (int p = 0; p < pair_count(); ++p) h.push_back(modes_[static_cast<std::size_t>(pair_first_mode_[static_cast<std::size_t>(p)])].n);
  return h;
}

std::vector<double> CyclicRailBasis::pair_omegas() const {
  std::vector<double> w;
  for (int p = 0; p < pair_count(); ++p) w.push_back(modes_[static_cast<std::size_t>(pair_first_mode_[static_cast<std::size_t>(p)])].omega);
  return w;
}

double CyclicRailBasis::modal_damping(int mode) const { return 2.0 * options_.loss_factor * modes_[mode].omega; }

void CyclicRailBasis::mode_dofs_at(int mode, double x, Eigen::Ref<Eigen::VectorXd> out) const {
  const RailMode& m = modes_[static_cast<std::size_t>(mode)];
  // transverse-phase DOFs follow a(x), axial-phase DOFs b(x) (see the class comment)
  double a = 1.0, b = 1.0;
  if (m.n > 0) {
    const double kx = m.wavenumber * x;
    a = m.family == ModeFamily::Cos ? std::cos(kx) : std::sin(kx);
    b = m.family == ModeFamily::Cos ? std::sin(kx) : -std::cos(kx);
  }
  const int nd = section_->dof_count();
  if (out.size() != nd) throw std::invalid_argument("mode_dofs_at: output has " + std::to_string(out.size()) + " entries, expected " + std::to_string(nd));
  for (int d = 0; d < nd; ++d) out(d) = pair_shapes_(d, m.pair) * (section_->is_axial_phase_dof(d) ? b : a);
}

std::vector<system::Triplet> CyclicRailBasis::convective_d_triplets() const {
  // D̃_ab = ∫ρ Φ_a·∂Φ_b/∂x: ∂Φ^s/∂x = kΦ^c → D̃_cs = k; ∂Φ^c/∂x = −kΦ^s → D̃_sc = −k
  std::vector<system::Triplet> t;
  for (int p = 0; p < pair_count(); ++p) {
    const int c = pair_first_mode_[static_cast<std::size_t>(p)];
    const RailMode& m = modes_[static_cast<std::size_t>(c)];
    if (m.n == 0) continue;
    t.push_back({c, c + 1, m.wavenumber});
    t.push_back({c + 1, c, -m.wavenumber});
  }
  return t;
}

std::vector<system::Triplet> CyclicRailBasis::convective_a_triplets() const {
  // Ã_ab = ∫ρ ∂Φ_a/∂x·∂Φ_b/∂x = k² δ_ab within the pair (and 0 for n = 0)
  std::vector<system::Triplet> t;
  for (int i = 0; i < mode_count(); ++i) {
    const double k = modes_[static_cast<std::size_t>(i)].wavenumber;
    if (k != 0.0) t.push_back({i, i, k * k});
  }
  return t;
}

std::vector<system::Triplet> CyclicRailBasis::implicit_operator_triplets(double speed, int offset) const {
  if (!std::isfinite(speed)) throw std::invalid_argument("rail operator: speed V is not finite");
  const int nm = mode_count();
  std::vector<system::Triplet> t;
  t.reserve(static_cast<std::size_t>(5 * nm));
  const int q0 = offset, v0 = offset + nm;
  for (int i = 0; i < nm; ++i) {
    const RailMode& m = modes_[static_cast<std::size_t>(i)];
    t.push_back({q0 + i, v0 + i, 1.0});
    t.push_back({v0 + i, q0 + i, -(m.omega * m.omega - speed * speed * m.wavenumber * m.wavenumber)});
    t.push_back({v0 + i, v0 + i, -modal_damping(i)});
  }
  for (const auto& d : convective_d_triplets()) {
    // −(C̃ − 2VD̃) q̇ → +2V D̃ q̇
    t.push_back({v0 + d.row, v0 + d.col, 2.0 * speed * d.value});
    // damping of the material rate: −C̃ (q̇ − V D̃ q) → +V C̃ D̃ q (C̃ diagonal)
    if (options_.damping_on_material_rate) t.push_back({v0 + d.row, q0 + d.col, speed * modal_damping(d.row) * d.value});
  }
  return t;
}

RailPointProbe CyclicRailBasis::probe(double y, double z, double cant_angle) const {
  return RailPointProbe(*this, y, z, cant_angle);
}

}  // namespace wtsim::rail
