#include "model/system/static_start_preconditioner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace wtsim::system {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Orthonormal real Fourier basis over S sleepers, columns in the order c = 0 (cos), then
/// cos, sin for 0 < c < S/2, then c = S/2 (cos, S even): column a has class index[a].
struct SleeperFourierBasis {
  Eigen::MatrixXd F;          // S × S, F(s, a)
  std::vector<int> class_of;  // per column: c
  std::vector<int> parity;    // per column: 0 cos, 1 sin
  explicit SleeperFourierBasis(int S) : F(S, S) {
    for (int c = 0; 2 * c <= S; ++c)
      for (int p = 0; p < 2; ++p) {
        const bool edge = c == 0 || 2 * c == S;
        if (p == 1 && edge) continue;
        const double norm = edge ? std::sqrt(1.0 / S) : std::sqrt(2.0 / S);
        const int a = int(class_of.size());
        for (int s = 0; s < S; ++s) {
          const double phase = 2.0 * kPi * double(c) * double(s) / double(S);
          F(s, a) = norm * (p == 0 ? std::cos(phase) : std::sin(phase));
        }
        class_of.push_back(c);
        parity.push_back(p);
      }
  }
};

/// One discrete rail with uniform pads, as the probing sees it.
struct ProbedRail {
  int rail = 0, sleepers = 0;
  std::vector<std::vector<std::size_t>> class_modes;  // class c → pair indices of its modes
  std::vector<std::size_t> sleeper_pairs;              // pair index of sleeper (s, comp) at 3s + comp
  std::vector<std::vector<int>> class_columns;         // class c → Fourier columns a
  SleeperFourierBasis fourier;
  ProbedRail(int r, int S) : rail(r), sleepers(S), fourier(S) {}
  /// transformed unknown (pair index slot) of Fourier column a, component comp
  [[nodiscard]] std::size_t slot(int a, int comp) const { return sleeper_pairs[std::size_t(3 * a + comp)]; }
};

}  // namespace

CoupledStaticPreconditioner::CoupledStaticPreconditioner(BlockPreconditioner blocks, std::vector<long> position_pair,
                                                         std::vector<long> velocity_pair,
                                                         Linearise linearise)
    : blocks_(std::move(blocks)),
      position_pair_(std::move(position_pair)),
      velocity_pair_(std::move(velocity_pair)),
      linearise_(std::move(linearise)) {}

std::unique_ptr<CoupledStaticPreconditioner> CoupledStaticPreconditioner::make(TrackSystem& track, const CscMatrix& J,
                                                                               const std::vector<PositionVelocityPair>& pairs,
                                                                               const std::vector<double>& stiffness_diagonal,
                                                                               double t0, Linearise linearise) {
  const std::size_t N = std::size_t(J.rows), n = pairs.size();
  std::vector<long> position_pair(N, -1), velocity_pair(N, -1);
  for (std::size_t i = 0; i < n; ++i) {
    position_pair[pairs[i].position] = long(i);
    velocity_pair[pairs[i].velocity] = long(i);
  }
  // rails whose pad stiffness is probed (discrete support); the others take J's entries
  std::vector<ProbedRail> probed;
  std::vector<bool> probed_unknown(n, false);
  for (int r = 0; r < track.rail_count(); ++r) {
    const int S = track.sleeper_count(r);
    if (S == 0) continue;
    if (!track.uniform_pads(r)) {
      if (std::getenv("WTSIM_DEBUG_STATIC")) std::fprintf(stderr, "static start preconditioner: rail %d not uniform\n", r);
      return nullptr;
    }
    ProbedRail pr(r, S);
    pr.class_modes.resize(std::size_t(S / 2 + 1));
    const auto& modes = track.basis(r).modes();
    for (std::size_t m = 0; m < modes.size(); ++m) {
      const long i = position_pair[track.q_offset(r) + m];
      if (i < 0) continue;
      const int c = std::min(modes[m].n % S, S - modes[m].n % S);
      pr.class_modes[std::size_t(c)].push_back(std::size_t(i));
      probed_unknown[std::size_t(i)] = true;
    }
    for (int k = 0; k < 3 * S; ++k) {
      const long i = position_pair[track.sleeper_offset(r) + std::size_t(k)];
      if (i < 0) return nullptr;  // a sleeper coordinate held: the Fourier basis does not apply
      pr.sleeper_pairs.push_back(std::size_t(i));
      probed_unknown[std::size_t(i)] = true;
    }
    pr.class_columns.resize(std::size_t(S / 2 + 1));
    for (int a = 0; a < S; ++a) pr.class_columns[std::size_t(pr.fourier.class_of[std::size_t(a)])].push_back(a);
    probed.push_back(std::move(pr));
  }

  std::vector<Triplet> entries;
  {  // reserved once: growing it by doubling first-touched ≈ 8 MB more (page faults, system time)
    std::size_t count = 0;
    for (std::size_t j = 0; j < n; ++j)
      if (!probed_unknown[j])
        count += std::size_t(J.col_ptr[pairs[j].position + 1] - J.col_ptr[pairs[j].position]);
    for (const auto& pr : probed)
      for (std::size_t c = 0; c < pr.class_modes.size(); ++c) {
        const std::size_t size = pr.class_modes[c].size() + 3 * pr.class_columns[c].size();
        count += size * size;
      }
    entries.reserve(count + n);
  }
  // J's position columns into the unknowns' acceleration rows (all but the probed rails)
  for (std::size_t j = 0; j < n; ++j) {
    if (probed_unknown[j]) continue;
    const int col = int(pairs[j].position);
    for (int k = J.col_ptr[std::size_t(col)]; k < J.col_ptr[std::size_t(col) + 1]; ++k) {
      const long i = velocity_pair[std::size_t(J.row_index[std::size_t(k)])];
      if (i >= 0) entries.push_back({int(i), int(j), J.values[std::size_t(k)]});
    }
  }

  // Probed rails: A e = J e + pads(e) − pads(0) on the track rows (exact: both are linear).
  // Round k perturbs the k-th mode of every class of every probed rail (classes and rails do
  // not couple); rounds "sleepers" perturb one Fourier column of every class per (component,
  // parity). Each response is read only in the perturbed class: its modes' rows and its
  // Fourier columns' projections of the sleeper rows.
  if (!probed.empty()) {
    std::vector<double> ys(N, 0.0), base(N, 0.0), ydot(N, 0.0);
    track.add_support_forces(t0, ys.data(), base.data());
    const auto respond = [&] {
      std::fill(ydot.begin(), ydot.end(), 0.0);
      J.multiply_add_columns(0, int(track.size()), ys.data(), ydot.data());
      track.add_support_forces(t0, ys.data(), ydot.data());
      for (std::size_t k = 0; k < track.size(); ++k) ydot[k] -= base[k];
    };
    // records the response of class c of rail pr to its perturbed unknown `col`
    Eigen::MatrixXd sleeper_response;
    const auto record = [&](const ProbedRail& pr, const Eigen::MatrixXd& projected, int c, std::size_t col) {
      for (std::size_t i : pr.class_modes[std::size_t(c)]) {
        const double v = ydot[pairs[i].velocity];
        if (v != 0.0) entries.push_back({int(i), int(col), v});
      }
      for (int a : pr.class_columns[std::size_t(c)])
        for (int comp = 0; comp < 3; ++comp) {
          const double v = projected(a, comp);
          if (v != 0.0) entries.push_back({int(pr.slot(a, comp)), int(col), v});
        }
    };
    const auto project_sleepers = [&](const ProbedRail& pr) {
      sleeper_response.resize(pr.sleepers, 3);
      for (int s = 0; s < pr.sleepers; ++s)
        for (int comp = 0; comp < 3; ++comp)
          sleeper_response(s, comp) = ydot[pairs[pr.sleeper_pairs[std::size_t(3 * s + comp)]].velocity];
      return Eigen::MatrixXd(pr.fourier.F.transpose() * sleeper_response);  // (Fourier column, component)
    };
    std::size_t rounds = 0;
    for (const auto& pr : probed)
      for (const auto& cm : pr.class_modes) rounds = std::max(rounds, cm.size());
    for (std::size_t k = 0; k < rounds; ++k) {
      for (const auto& pr : probed)
        for (const auto& cm : pr.class_modes)
          if (k < cm.size()) ys[pairs[cm[k]].position] = 1.0;
      respond();
      for (const auto& pr : probed) {
        const Eigen::MatrixXd projected = project_sleepers(pr);
        for (std::size_t c = 0; c < pr.class_modes.size(); ++c)
          if (k < pr.class_modes[c].size()) {
            ys[pairs[pr.class_modes[c][k]].position] = 0.0;
            record(pr, projected, int(c), pr.class_modes[c][k]);
          }
      }
    }
    for (int comp = 0; comp < 3; ++comp)
      for (int parity = 0; parity < 2; ++parity) {
        for (const auto& pr : probed)
          for (int a = 0; a < pr.sleepers; ++a)
            if (pr.fourier.parity[std::size_t(a)] == parity)
              for (int s = 0; s < pr.sleepers; ++s) ys[pairs[pr.sleeper_pairs[std::size_t(3 * s + comp)]].position] += pr.fourier.F(s, a);
        respond();
        for (const auto& pr : probed) {
          const Eigen::MatrixXd projected = project_sleepers(pr);
          for (int a = 0; a < pr.sleepers; ++a)
            if (pr.fourier.parity[std::size_t(a)] == parity)
              record(pr, projected, pr.fourier.class_of[std::size_t(a)], pr.slot(a, comp));
          for (std::size_t i : pr.sleeper_pairs) ys[pairs[i].position] = 0.0;
        }
      }
  }

  // Unknowns outside the track whose own stiffness is < 1e-3 of D (free rigid motions held by
  // the contacts; the spin rate's creep damping) get −D_i on A's diagonal: A is factorisable and
  // M = A + U Wᵀ counts their contact stiffness twice (a few eigenvalues ≈ 1/2 of the
  // preconditioned operator: a few more GMRES products). Giving the shift back as rank-1 terms
  // made M singular where the linearised contact lacks a stiffness the finite-difference D has
  // (Hertz: the spin rate).
  std::vector<double> own(n, 0.0);
  for (const auto& e : entries)
    if (e.row == e.col) own[std::size_t(e.row)] += e.value;
  for (std::size_t i = 0; i < n; ++i) {
    if (probed_unknown[i] || pairs[i].position < track.size()) continue;
    const double d = stiffness_diagonal[i];
    if (d != 0.0 && std::isfinite(d) && std::abs(own[i]) < 1e-3 * std::abs(d)) entries.push_back({int(i), int(i), -d});
  }
  std::vector<OrthogonalSubspace> subspaces;
  for (const auto& pr : probed) {
    OrthogonalSubspace sub;
    sub.index = pr.sleeper_pairs;
    const int S = pr.sleepers;
    sub.basis = Eigen::MatrixXd::Zero(3 * S, 3 * S);
    for (int s = 0; s < S; ++s)
      for (int a = 0; a < S; ++a)
        for (int comp = 0; comp < 3; ++comp) sub.basis(3 * s + comp, 3 * a + comp) = pr.fourier.F(s, a);
    subspaces.push_back(std::move(sub));
  }
  try {
    BlockPreconditioner blocks(n, entries, std::move(subspaces));
    return std::unique_ptr<CoupledStaticPreconditioner>(new CoupledStaticPreconditioner(
        std::move(blocks), std::move(position_pair), std::move(velocity_pair), std::move(linearise)));
  } catch (const std::invalid_argument& e) {
    if (std::getenv("WTSIM_DEBUG_STATIC")) std::fprintf(stderr, "static start preconditioner: %s\n", e.what());
    return nullptr;  // a singular or unexpectedly large block: keep the diagonal preconditioner
  }
}

void CoupledStaticPreconditioner::update(double t0, const std::vector<double>& y) {
  linearise_(t0, y.data(), low_rank_);
  const Eigen::Index n = Eigen::Index(blocks_.size()), r = low_rank_.rank;
  Eigen::MatrixXd U = Eigen::MatrixXd::Zero(n, r), W = Eigen::MatrixXd::Zero(n, r);
  // ∂R_i/∂x_j = Σ_k U(velocity row of i, k) W(position of j, k): rows outside the unknowns drop
  for (std::size_t k = 0; k < low_rank_.u_rows.size(); ++k) {
    const long i = velocity_pair_[low_rank_.u_rows[k]];
    if (i >= 0)
      for (Eigen::Index j = 0; j < r; ++j) U(i, j) += low_rank_.u[k * std::size_t(r) + std::size_t(j)];
  }
  for (std::size_t k = 0; k < low_rank_.w_rows.size(); ++k) {
    const long i = position_pair_[low_rank_.w_rows[k]];
    if (i >= 0)
      for (Eigen::Index j = 0; j < r; ++j) W(i, j) += low_rank_.w[k * std::size_t(r) + std::size_t(j)];
  }
  blocks_.set_low_rank(U, W);
}

}  // namespace wtsim::system
