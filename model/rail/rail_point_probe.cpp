#include "model/rail/rail_point_probe.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "model/core/simd_clones.hpp"
#include "model/rail/cyclic_rail_basis.hpp"
#include "model/rail/rail_cant.hpp"

namespace wtsim::rail {

RailPointProbe::RailPointProbe(const CyclicRailBasis& basis, double y, double z, double cant_angle) {
  if (!std::isfinite(cant_angle)) throw std::invalid_argument("rail point probe: cant angle must be finite");
  const PointInterpolation interp = basis.section().interpolate(y, z);
  const Eigen::MatrixXd& shapes = basis.pair_shapes();
  k1_ = 2.0 * std::numbers::pi / basis.window().length;
  mode_count_ = basis.mode_count();
  for (int p = 0; p < basis.pair_count(); ++p) {
    const int first = basis.pair_first_mode(p);
    const RailMode& m = basis.modes()[static_cast<std::size_t>(first)];
    if (groups_.empty() || groups_.back().n != m.n) groups_.push_back({m.n, m.wavenumber, p, p, first});
    groups_.back().pair_end = p + 1;
    double a[3] = {0.0, 0.0, 0.0};
    for (int c = 0; c < 3; ++c) {
      for (const auto& [dof, w] : interp.terms[static_cast<std::size_t>(c)]) a[c] += w * shapes(dof, p);
    }
    ax_.push_back(a[0]);
    // stored in track components, so every evaluation (and its transpose) is in track axes
    const Eigen::Vector2d t = section_to_track({a[1], a[2]}, cant_angle);
    ay_.push_back(t.x());
    az_.push_back(t.y());
  }
}

void RailPointProbe::assign_interpolated(const RailPointProbe& a, const RailPointProbe& b, double w) {
  if (a.ax_.size() != b.ax_.size() || a.mode_count_ != b.mode_count_ || a.k1_ != b.k1_)
    throw std::invalid_argument("rail point probe: interpolation between probes of different bases");
  if (groups_.size() != a.groups_.size()) groups_ = a.groups_;
  k1_ = a.k1_;
  mode_count_ = a.mode_count_;
  ax_.resize(a.ax_.size());
  ay_.resize(a.ay_.size());
  az_.resize(a.az_.size());
  const double wa = 1.0 - w;
  for (std::size_t i = 0; i < ax_.size(); ++i) {
    ax_[i] = wa * a.ax_[i] + w * b.ax_[i];
    ay_[i] = wa * a.ay_[i] + w * b.ay_[i];
    az_[i] = wa * a.az_[i] + w * b.az_[i];
  }
  // a common binding carries over: Φ(x0) is linear in the shape values
  bound_ = a.bound_ && b.bound_ && a.bound_x_ == b.bound_x_;
  if (!bound_) return;
  bound_x_ = a.bound_x_;
  phi_.resize(a.phi_.size());
  for (std::size_t i = 0; i < phi_.size(); ++i) phi_[i] = wa * a.phi_[i] + w * b.phi_[i];
  k_prev_ = a.k_prev_;  // no allocation once sized
  k_next_ = a.k_next_;
}

void RailPointProbe::bind(double x) {
  if (!std::isfinite(x)) throw std::invalid_argument("rail point probe: the bound axial position must be finite");
  const std::size_t m = static_cast<std::size_t>(mode_count_);
  std::vector<double> values(3 * m);  // mode-major (m, c)
  mode_values(x, values);
  phi_.assign(3 * m, 0.0);
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t c = 0; c < 3; ++c) phi_[c * m + i] = values[3 * i + c];
  // q̇ − V ∂w/∂x = Σ (q̇_c − V k q_s) Φ^c + (q̇_s + V k q_c) Φ^s (material_velocity())
  k_prev_.assign(m, 0.0);
  k_next_.assign(m, 0.0);
  for (const Group& g : groups_) {
    if (g.n == 0) continue;
    for (int i = g.pair_begin, j = g.mode_begin; i < g.pair_end; ++i, j += 2) {
      k_next_[static_cast<std::size_t>(j)] = -g.k;
      k_prev_[static_cast<std::size_t>(j + 1)] = g.k;
    }
  }
  bound_x_ = x;
  bound_ = true;
}

template <typename F>
void RailPointProbe::for_each_group(double x, F&& f) const {
  const double c1 = std::cos(k1_ * x), s1 = std::sin(k1_ * x);
  double c = 1.0, s = 0.0;
  int n = 0;
  for (const Group& g : groups_) {
    while (n < g.n) {
      const double cn = c * c1 - s * s1;
      s = s * c1 + c * s1;
      c = cn;
      ++n;
    }
    f(g, c, s);
  }
}

namespace {
void check_size(std::size_t size, int n, const char* what) {
  if (static_cast<int>(size) != n)
    throw std::invalid_argument(std::string("rail point probe: ") + what + " has " + std::to_string(size) + " entries, expected " +
                                std::to_string(n) + " (mode count)");
}
}  // namespace

// Bound forms (bind()): the sums over the modes with the stored values Φ_m(x0), in q's order.
namespace {
using core::at4;
using core::Vec4;

// e_m = q̇_m + V (k_prev_m q_{m−1} + k_next_m q_{m+1}): the modal coefficients of the material
// velocity ẇ − V ∂w/∂x on the mode values (formed where it is used, never stored)
struct ConvectedRate {
  const double* qdot;
  const double* k_prev;
  const double* k_next;
  double speed;  // m/s
  [[nodiscard]] double at(const double* q, int i, int m) const {
    const double prev = i > 0 ? k_prev[i] * q[i - 1] : 0.0, next = i + 1 < m ? k_next[i] * q[i + 1] : 0.0;
    return qdot[i] + speed * (prev + next);
  }
};

// out[j] = Σ_i rows[j][i] q_i (j < D), out[D + j] = Σ_i rows[D + j][i] e_i (j < V), over the m
// modes. Each sum has U accumulators of 4 lanes (blocks of 4U modes), so that the add chains
// are independent (U chosen for ≥ 6 chains in flight); e is formed once per block for all
// velocity sums. The convected rate reads q at i ± 1, so with V > 0 the blocks cover
// [1, m − 1). Reduction: accumulators in order, lanes (l0 + l1) + (l2 + l3), then the modes
// left over (head, tail) in order: a fixed order, the same for the generic and AVX2 copies.
template <int D, int V>
[[gnu::always_inline]] inline void point_sums(const double* const* rows, const double* q, const ConvectedRate& rate, int m,
                                              double* out) {
  constexpr int K = D + V;
  constexpr int U = K >= 6 ? 1 : K >= 3 ? 2 : 4;
  Vec4 acc[U][K];
  for (int u = 0; u < U; ++u)
    for (int j = 0; j < K; ++j) acc[u][j] = Vec4{0.0, 0.0, 0.0, 0.0};
  const int lo = V > 0 ? 1 : 0;
  const int span = m - lo - (V > 0 ? 1 : 0);
  const int hi = span > 0 ? lo + span / (4 * U) * (4 * U) : lo;
  const double v = rate.speed;
  const Vec4 speed{v, v, v, v};
  for (int k = lo; k < hi; k += 4 * U) {
#pragma GCC unroll 4
    for (int u = 0; u < U; ++u) {
      const int i = k + 4 * u;
      const Vec4 qi = at4(q + i);
#pragma GCC unroll 16
      for (int j = 0; j < D; ++j) acc[u][j] += at4(rows[j] + i) * qi;
      if constexpr (V > 0) {
        const Vec4 e = at4(rate.qdot + i) + speed * (at4(rate.k_prev + i) * at4(q + i - 1) + at4(rate.k_next + i) * at4(q + i + 1));
#pragma GCC unroll 16
        for (int j = 0; j < V; ++j) acc[u][D + j] += at4(rows[D + j] + i) * e;
      }
    }
  }
  for (int j = 0; j < K; ++j) {
    Vec4 a = acc[0][j];
    for (int u = 1; u < U; ++u) a += acc[u][j];
    double s = (a[0] + a[1]) + (a[2] + a[3]);
    const auto term = [&](int i) { return rows[j][i] * (j < D ? q[i] : rate.at(q, i, m)); };
    for (int i = 0; i < std::min(lo, m); ++i) s += term(i);
    for (int i = std::max(hi, lo); i < m; ++i) s += term(i);
    out[j] = s;
  }
}

// one generic and one AVX2 copy per shape of sum (target_clones wants plain functions)
using SumsFn = void (*)(const double* const*, const double*, const ConvectedRate&, int, double*);
#define WTSIM_POINT_SUMS(D, V)                                                                             \
  WTSIM_AVX2_CLONES void point_sums_##D##_##V(const double* const* rows, const double* q, const ConvectedRate& rate, \
                                               int m, double* out) {                                       \
    point_sums<D, V>(rows, q, rate, m, out);                                                               \
  }
WTSIM_POINT_SUMS(1, 0)
WTSIM_POINT_SUMS(3, 0)
WTSIM_POINT_SUMS(6, 0)
WTSIM_POINT_SUMS(9, 0)
WTSIM_POINT_SUMS(12, 0)
WTSIM_POINT_SUMS(15, 0)
WTSIM_POINT_SUMS(0, 3)
WTSIM_POINT_SUMS(0, 6)
WTSIM_POINT_SUMS(0, 9)
WTSIM_POINT_SUMS(0, 12)
WTSIM_POINT_SUMS(0, 15)
WTSIM_POINT_SUMS(6, 6)
#undef WTSIM_POINT_SUMS

// sums of 3 N displacement components or 3 N velocity components (N = 1 … max_batch probes)
constexpr SumsFn displacement_sums[] = {nullptr, point_sums_3_0, point_sums_6_0, point_sums_9_0, point_sums_12_0, point_sums_15_0};
constexpr SumsFn velocity_sums[] = {nullptr, point_sums_0_3, point_sums_0_6, point_sums_0_9, point_sums_0_12, point_sums_0_15};

// f_i += Σ_p Φ_p,i · F_p for P point forces: rows[3p + c] = Φ_p component c, F[3p + c]. Every
// output is independent (4 lanes); per output the terms are added in the same order in the
// blocks and the tail.
template <int P>
[[gnu::always_inline]] inline void point_forces(const double* const* rows, const double* F, int m, double* f) {
  Vec4 fv[3 * P];
  for (int j = 0; j < 3 * P; ++j) fv[j] = Vec4{F[j], F[j], F[j], F[j]};
  const int m4 = m & ~3;
  for (int i = 0; i < m4; i += 4) {
    Vec4 t = (at4(rows[0] + i) * fv[0] + at4(rows[1] + i) * fv[1]) + at4(rows[2] + i) * fv[2];
#pragma GCC unroll 8
    for (int p = 1; p < P; ++p)
      t += (at4(rows[3 * p] + i) * fv[3 * p] + at4(rows[3 * p + 1] + i) * fv[3 * p + 1]) + at4(rows[3 * p + 2] + i) * fv[3 * p + 2];
    at4(f + i) += t;
  }
  for (int i = m4; i < m; ++i) {
    double t = (rows[0][i] * F[0] + rows[1][i] * F[1]) + rows[2][i] * F[2];
    for (int p = 1; p < P; ++p) t += (rows[3 * p][i] * F[3 * p] + rows[3 * p + 1][i] * F[3 * p + 1]) + rows[3 * p + 2][i] * F[3 * p + 2];
    f[i] += t;
  }
}

using ForcesFn = void (*)(const double* const*, const double*, int, double*);
#define WTSIM_POINT_FORCES(P)                                                                             \
  WTSIM_AVX2_CLONES void point_forces_##P(const double* const* rows, const double* F, int m, double* f) { \
    point_forces<P>(rows, F, m, f);                                                                       \
  }
WTSIM_POINT_FORCES(1)
WTSIM_POINT_FORCES(2)
WTSIM_POINT_FORCES(3)
WTSIM_POINT_FORCES(4)
WTSIM_POINT_FORCES(5)
WTSIM_POINT_FORCES(6)
#undef WTSIM_POINT_FORCES
constexpr ForcesFn forces_of[] = {nullptr, point_forces_1, point_forces_2, point_forces_3, point_forces_4, point_forces_5, point_forces_6};
constexpr int max_force_entries = RailPointProbe::max_batch + 1;  // the point between counts as its two ends
}  // namespace

bool RailPointProbe::all_bound(std::span<const RailPointProbe* const> probes, double x) {
  for (const RailPointProbe* p : probes)
    if (!p->bound_at(x)) return false;
  return true;
}

template <int N>
void RailPointProbe::bound_displacements(const RailPointProbe* const* probes, const double* q, Eigen::Vector3d* out) {
  const std::size_t m = static_cast<std::size_t>(probes[0]->mode_count_);
  const double* rows[3 * N];
  for (int p = 0; p < N; ++p)
    for (std::size_t c = 0; c < 3; ++c) rows[3 * p + int(c)] = probes[p]->phi_.data() + c * m;
  double sums[3 * N];
  displacement_sums[N](rows, q, ConvectedRate{}, int(m), sums);
  for (int p = 0; p < N; ++p) out[p] = {sums[3 * p], sums[3 * p + 1], sums[3 * p + 2]};
}

template <int N>
void RailPointProbe::bound_material_velocities(const RailPointProbe* const* probes, const double* q, const double* qdot,
                                               double speed, Eigen::Vector3d* out) {
  const RailPointProbe& first = *probes[0];
  const std::size_t m = static_cast<std::size_t>(first.mode_count_);
  const double* rows[3 * N];
  for (int p = 0; p < N; ++p)
    for (std::size_t c = 0; c < 3; ++c) rows[3 * p + int(c)] = probes[p]->phi_.data() + c * m;
  double sums[3 * N];
  velocity_sums[N](rows, q, {qdot, first.k_prev_.data(), first.k_next_.data(), speed}, int(m), sums);
  for (int p = 0; p < N; ++p) out[p] = {sums[3 * p], sums[3 * p + 1], sums[3 * p + 2]};
}

void RailPointProbe::bound_add_modal_forces(const RailPointProbe* const* probes, const Eigen::Vector3d* forces,
                                            std::size_t count, double* modal_forces) {
  // forces on the same probe are summed first (the spin couple acts on the contact point's ends)
  const RailPointProbe* distinct[max_force_entries] = {};
  double F[3 * max_force_entries] = {};
  int n = 0;
  for (std::size_t i = 0; i < count; ++i) {
    int k = 0;
    while (k < n && distinct[k] != probes[i]) ++k;
    if (k == n) {
      distinct[n++] = probes[i];
      F[3 * k] = F[3 * k + 1] = F[3 * k + 2] = 0.0;
    }
    for (int c = 0; c < 3; ++c) F[3 * k + c] += forces[i][c];
  }
  if (n == 0) return;
  const std::size_t m = static_cast<std::size_t>(distinct[0]->mode_count_);
  const double* rows[3 * max_force_entries];
  for (int p = 0; p < n; ++p)
    for (std::size_t c = 0; c < 3; ++c) rows[3 * p + int(c)] = distinct[p]->phi_.data() + c * m;
  forces_of[n](rows, F, int(m), modal_forces);
}

// Mode values (cos family Φ^c, sin family Φ^s) of pair i at x, with c = cos k x, s = sin k x:
//   Φ^c = (a_x s, a_y c, a_z c),  Φ^s = (−a_x c, a_y s, a_z s);  n = 0: Φ = (a_x, a_y, a_z).
// So Σ q_c Φ^c + q_s Φ^s = (a_x (q_c s − q_s c), a_y (q_c c + q_s s), a_z (q_c c + q_s s)).

Eigen::Vector3d RailPointProbe::displacement(double x, std::span<const double> q) const {
  check_size(q.size(), mode_count_, "q");
  if (bound_at(x)) {
    const RailPointProbe* self = this;
    Eigen::Vector3d u;
    bound_displacements<1>(&self, q.data(), &u);
    return u;
  }
  double ux = 0, uy = 0, uz = 0;
  for_each_group(x, [&](const Group& g, double c, double s) {
    if (g.n == 0) {
      for (int i = g.pair_begin, m = g.mode_begin; i < g.pair_end; ++i, ++m) {
        ux += ax_[i] * q[m];
        uy += ay_[i] * q[m];
        uz += az_[i] * q[m];
      }
      return;
    }
    const double* qq = q.data() + g.mode_begin;
    for (int i = g.pair_begin, j = 0; i < g.pair_end; ++i, j += 2) {
      const double t1 = qq[j] * c + qq[j + 1] * s, t2 = qq[j] * s - qq[j + 1] * c;
      ux += ax_[i] * t2;
      uy += ay_[i] * t1;
      uz += az_[i] * t1;
    }
  });
  return {ux, uy, uz};
}

Eigen::Vector3d RailPointProbe::velocity(double x, std::span<const double> qdot) const { return displacement(x, qdot); }

Eigen::Vector3d RailPointProbe::slope(double x, std::span<const double> q) const {
  check_size(q.size(), mode_count_, "q");
  // ∂Φ^c/∂x = −kΦ^s, ∂Φ^s/∂x = kΦ^c ⇒ ∂w/∂x = Σ k (q_s Φ^c − q_c Φ^s)
  //   = k (a_x (q_s s + q_c c), a_y (q_s c − q_c s), a_z (q_s c − q_c s))
  double dx = 0, dy = 0, dz = 0;
  for_each_group(x, [&](const Group& g, double c, double s) {
    if (g.n == 0) return;
    const double* qq = q.data() + g.mode_begin;
    double sx = 0, sy = 0, sz = 0;
    for (int i = g.pair_begin, j = 0; i < g.pair_end; ++i, j += 2) {
      const double t1 = qq[j] * c + qq[j + 1] * s, t2 = qq[j + 1] * c - qq[j] * s;
      sx += ax_[i] * t1;
      sy += ay_[i] * t2;
      sz += az_[i] * t2;
    }
    dx += g.k * sx;
    dy += g.k * sy;
    dz += g.k * sz;
  });
  return {dx, dy, dz};
}

Eigen::Vector3d RailPointProbe::material_velocity(double x, std::span<const double> q, std::span<const double> qdot,
                                                  double speed) const {
  check_size(q.size(), mode_count_, "q");
  check_size(qdot.size(), mode_count_, "qdot");
  if (bound_at(x)) {
    const RailPointProbe* self = this;
    Eigen::Vector3d v;
    bound_material_velocities<1>(&self, q.data(), qdot.data(), speed, &v);
    return v;
  }
  // ẇ − V∂w/∂x = Σ (q̇_c − Vk q_s) Φ^c + (q̇_s + Vk q_c) Φ^s
  double vx = 0, vy = 0, vz = 0;
  for_each_group(x, [&](const Group& g, double c, double s) {
    if (g.n == 0) {
      for (int i = g.pair_begin, m = g.mode_begin; i < g.pair_end; ++i, ++m) {
        vx += ax_[i] * qdot[m];
        vy += ay_[i] * qdot[m];
        vz += az_[i] * qdot[m];
      }
      return;
    }
    const double vk = speed * g.k;
    const double* qq = q.data() + g.mode_begin;
    const double* dd = qdot.data() + g.mode_begin;
    for (int i = g.pair_begin, j = 0; i < g.pair_end; ++i, j += 2) {
      const double ec = dd[j] - vk * qq[j + 1], es = dd[j + 1] + vk * qq[j];
      const double t1 = ec * c + es * s, t2 = ec * s - es * c;
      vx += ax_[i] * t2;
      vy += ay_[i] * t1;
      vz += az_[i] * t1;
    }
  });
  return {vx, vy, vz};
}

void RailPointProbe::add_modal_forces(double x, const Eigen::Vector3d& force, std::span<double> modal_forces) const {
  check_size(modal_forces.size(), mode_count_, "modal force vector");
  if (bound_at(x)) {
    const RailPointProbe* self = this;
    bound_add_modal_forces(&self, &force, 1, modal_forces.data());
    return;
  }
  const double fx = force.x(), fy = force.y(), fz = force.z();
  for_each_group(x, [&](const Group& g, double c, double s) {
    if (g.n == 0) {
      for (int i = g.pair_begin, m = g.mode_begin; i < g.pair_end; ++i, ++m) modal_forces[m] += ax_[i] * fx + ay_[i] * fy + az_[i] * fz;
      return;
    }
    double* ff = modal_forces.data() + g.mode_begin;
    for (int i = g.pair_begin, j = 0; i < g.pair_end; ++i, j += 2) {
      const double ex = ax_[i] * fx, et = ay_[i] * fy + az_[i] * fz;
      ff[j] += ex * s + et * c;      // Φ^c·F
      ff[j + 1] += -ex * c + et * s;  // Φ^s·F
    }
  });
}

void RailPointProbe::mode_values(double x, std::span<double> out) const {
  check_size(out.size(), 3 * mode_count_, "mode value buffer (3 per mode)");
  for_each_group(x, [&](const Group& g, double c, double s) {
    if (g.n == 0) {
      for (int i = g.pair_begin, m = g.mode_begin; i < g.pair_end; ++i, ++m) {
        out[3 * m] = ax_[i];
        out[3 * m + 1] = ay_[i];
        out[3 * m + 2] = az_[i];
      }
      return;
    }
    for (int i = g.pair_begin, m = g.mode_begin; i < g.pair_end; ++i, m += 2) {
      out[3 * m] = ax_[i] * s;
      out[3 * m + 1] = ay_[i] * c;
      out[3 * m + 2] = az_[i] * c;
      out[3 * m + 3] = -ax_[i] * c;
      out[3 * m + 4] = ay_[i] * s;
      out[3 * m + 5] = az_[i] * s;
    }
  });
}

// Batched evaluations: the loops of displacement(), material_velocity() and add_modal_forces()
// with the probe loop innermost. Every accumulator receives the same terms in the same order as
// in the single-probe loop (no reassociation), so the batch is bitwise the single calls.
void RailPointProbe::check_batch(std::span<const RailPointProbe* const> probes) {
  if (probes.empty() || probes.size() > static_cast<std::size_t>(max_batch))
    throw std::invalid_argument("rail point probe: a batch of " + std::to_string(probes.size()) + " probes, expected 1 ... " +
                                std::to_string(max_batch));
  const RailPointProbe& first = *probes[0];
  for (const RailPointProbe* p : probes)
    if (p->mode_count_ != first.mode_count_ || p->k1_ != first.k1_ || p->groups_.size() != first.groups_.size())
      throw std::invalid_argument("rail point probe: a batch mixes probes of different bases");
}

template <int N>
void RailPointProbe::displacements_n(const RailPointProbe* const* probes, double x, const double* q, Eigen::Vector3d* out) {
  const double* ax[N];
  const double* ay[N];
  const double* az[N];
  double ux[N], uy[N], uz[N];
  for (int p = 0; p < N; ++p) {
    ax[p] = probes[p]->ax_.data(), ay[p] = probes[p]->ay_.data(), az[p] = probes[p]->az_.data();
    ux[p] = uy[p] = uz[p] = 0.0;
  }
  probes[0]->for_each_group(x, [&](const Group& g, double c, double s) {
    if (g.n == 0) {
      for (int i = g.pair_begin, m = g.mode_begin; i < g.pair_end; ++i, ++m)
        for (int p = 0; p < N; ++p) {
          ux[p] += ax[p][i] * q[m];
          uy[p] += ay[p][i] * q[m];
          uz[p] += az[p][i] * q[m];
        }
      return;
    }
    const double* qq = q + g.mode_begin;
    for (int i = g.pair_begin, j = 0; i < g.pair_end; ++i, j += 2) {
      const double t1 = qq[j] * c + qq[j + 1] * s, t2 = qq[j] * s - qq[j + 1] * c;
      for (int p = 0; p < N; ++p) {
        ux[p] += ax[p][i] * t2;
        uy[p] += ay[p][i] * t1;
        uz[p] += az[p][i] * t1;
      }
    }
  });
  for (int p = 0; p < N; ++p) out[p] = {ux[p], uy[p], uz[p]};
}

template <int N>
void RailPointProbe::material_velocities_n(const RailPointProbe* const* probes, double x, const double* q, const double* qdot,
                                           double speed, Eigen::Vector3d* out) {
  const double* ax[N];
  const double* ay[N];
  const double* az[N];
  double vx[N], vy[N], vz[N];
  for (int p = 0; p < N; ++p) {
    ax[p] = probes[p]->ax_.data(), ay[p] = probes[p]->ay_.data(), az[p] = probes[p]->az_.data();
    vx[p] = vy[p] = vz[p] = 0.0;
  }
  probes[0]->for_each_group(x, [&](const Group& g, double c, double s) {
    if (g.n == 0) {
      for (int i = g.pair_begin, m = g.mode_begin; i < g.pair_end; ++i, ++m)
        for (int p = 0; p < N; ++p) {
          vx[p] += ax[p][i] * qdot[m];
          vy[p] += ay[p][i] * qdot[m];
          vz[p] += az[p][i] * qdot[m];
        }
      return;
    }
    const double vk = speed * g.k;
    const double* qq = q + g.mode_begin;
    const double* dd = qdot + g.mode_begin;
    for (int i = g.pair_begin, j = 0; i < g.pair_end; ++i, j += 2) {
      const double ec = dd[j] - vk * qq[j + 1], es = dd[j + 1] + vk * qq[j];
      const double t1 = ec * c + es * s, t2 = ec * s - es * c;
      for (int p = 0; p < N; ++p) {
        vx[p] += ax[p][i] * t2;
        vy[p] += ay[p][i] * t1;
        vz[p] += az[p][i] * t1;
      }
    }
  });
  for (int p = 0; p < N; ++p) out[p] = {vx[p], vy[p], vz[p]};
}

template <int N, bool Between0>
void RailPointProbe::add_modal_forces_n(const Between& point, const RailPointProbe* const* probes, double x,
                                        const Eigen::Vector3d* forces, double* modal_forces) {
  const double* ax[N];
  const double* ay[N];
  const double* az[N];
  double fx[N], fy[N], fz[N];
  for (int p = 0; p < N; ++p) {
    const RailPointProbe* probe = Between0 && p == 0 ? point.lower : probes[p];
    ax[p] = probe->ax_.data(), ay[p] = probe->ay_.data(), az[p] = probe->az_.data();
    fx[p] = forces[p].x(), fy[p] = forces[p].y(), fz[p] = forces[p].z();
  }
  // entry 0 between two probes: its values (1 − w) a + w b as assign_interpolated() forms them
  const double* bx = Between0 ? point.upper->ax_.data() : nullptr;
  const double* by = Between0 ? point.upper->ay_.data() : nullptr;
  const double* bz = Between0 ? point.upper->az_.data() : nullptr;
  const double w = point.weight, wa = 1.0 - w;
  const RailPointProbe& first = Between0 ? *point.lower : *probes[0];
  first.for_each_group(x, [&](const Group& g, double c, double s) {
    if (g.n == 0) {
      for (int i = g.pair_begin, m = g.mode_begin; i < g.pair_end; ++i, ++m) {
        double f = modal_forces[m];
        int p = 0;
        if constexpr (Between0) {
          const double vx = wa * ax[0][i] + w * bx[i], vy = wa * ay[0][i] + w * by[i], vz = wa * az[0][i] + w * bz[i];
          f += vx * fx[0] + vy * fy[0] + vz * fz[0];
          p = 1;
        }
        for (; p < N; ++p) f += ax[p][i] * fx[p] + ay[p][i] * fy[p] + az[p][i] * fz[p];
        modal_forces[m] = f;
      }
      return;
    }
    double* ff = modal_forces + g.mode_begin;
    for (int i = g.pair_begin, j = 0; i < g.pair_end; ++i, j += 2) {
      double fc = ff[j], fs = ff[j + 1];
      int p = 0;
      if constexpr (Between0) {
        const double vx = wa * ax[0][i] + w * bx[i], vy = wa * ay[0][i] + w * by[i], vz = wa * az[0][i] + w * bz[i];
        const double ex = vx * fx[0], et = vy * fy[0] + vz * fz[0];
        fc += ex * s + et * c;
        fs += -ex * c + et * s;
        p = 1;
      }
      for (; p < N; ++p) {
        const double ex = ax[p][i] * fx[p], et = ay[p][i] * fy[p] + az[p][i] * fz[p];
        fc += ex * s + et * c;   // Φ^c·F
        fs += -ex * c + et * s;  // Φ^s·F
      }
      ff[j] = fc;
      ff[j + 1] = fs;
    }
  });
}

namespace {
// calls body(std::integral_constant<int, N>) for N = count (1 … max_batch, checked before)
template <typename Body>
void dispatch_batch(std::size_t count, Body&& body) {
  switch (count) {
    case 1: body(std::integral_constant<int, 1>{}); break;
    case 2: body(std::integral_constant<int, 2>{}); break;
    case 3: body(std::integral_constant<int, 3>{}); break;
    case 4: body(std::integral_constant<int, 4>{}); break;
    default: body(std::integral_constant<int, 5>{}); break;
  }
}
}  // namespace

void RailPointProbe::displacements(std::span<const RailPointProbe* const> probes, double x, std::span<const double> q,
                                   std::span<Eigen::Vector3d> out) {
  check_batch(probes);
  check_size(q.size(), probes[0]->mode_count_, "q");
  check_size(out.size(), static_cast<int>(probes.size()), "batch output (one per probe)");
  if (all_bound(probes, x))
    dispatch_batch(probes.size(), [&](auto n) { bound_displacements<decltype(n)::value>(probes.data(), q.data(), out.data()); });
  else
    dispatch_batch(probes.size(), [&](auto n) { displacements_n<decltype(n)::value>(probes.data(), x, q.data(), out.data()); });
}

void RailPointProbe::material_velocities(std::span<const RailPointProbe* const> probes, double x, std::span<const double> q,
                                         std::span<const double> qdot, double speed, std::span<Eigen::Vector3d> out) {
  check_batch(probes);
  check_size(q.size(), probes[0]->mode_count_, "q");
  check_size(qdot.size(), probes[0]->mode_count_, "qdot");
  check_size(out.size(), static_cast<int>(probes.size()), "batch output (one per probe)");
  if (all_bound(probes, x)) {
    dispatch_batch(probes.size(), [&](auto n) {
      bound_material_velocities<decltype(n)::value>(probes.data(), q.data(), qdot.data(), speed, out.data());
    });
    return;
  }
  dispatch_batch(probes.size(), [&](auto n) {
    material_velocities_n<decltype(n)::value>(probes.data(), x, q.data(), qdot.data(), speed, out.data());
  });
}

void RailPointProbe::add_modal_forces(std::span<const RailPointProbe* const> probes, double x,
                                      std::span<const Eigen::Vector3d> forces, std::span<double> modal_forces) {
  check_batch(probes);
  check_size(modal_forces.size(), probes[0]->mode_count_, "modal force vector");
  check_size(forces.size(), static_cast<int>(probes.size()), "batch forces (one per probe)");
  if (all_bound(probes, x)) {
    bound_add_modal_forces(probes.data(), forces.data(), probes.size(), modal_forces.data());
    return;
  }
  dispatch_batch(probes.size(), [&](auto n) {
    add_modal_forces_n<decltype(n)::value, false>(Between{}, probes.data(), x, forces.data(), modal_forces.data());
  });
}

void RailPointProbe::check_between(const Between& point) {
  if (point.lower == nullptr || point.upper == nullptr)
    throw std::invalid_argument("rail point probe: a point between two probes needs both probes");
  const RailPointProbe* ends[2] = {point.lower, point.upper};
  check_batch(ends);
}

double RailPointProbe::lateral_displacement(double x, std::span<const double> q) const {
  check_size(q.size(), mode_count_, "q");
  if (bound_at(x)) {
    const double* row = phi_.data() + mode_count_;
    double uy = 0.0;
    point_sums_1_0(&row, q.data(), ConvectedRate{}, mode_count_, &uy);
    return uy;
  }
  double uy = 0;
  for_each_group(x, [&](const Group& g, double c, double s) {
    if (g.n == 0) {
      for (int i = g.pair_begin, m = g.mode_begin; i < g.pair_end; ++i, ++m) uy += ay_[i] * q[m];
      return;
    }
    const double* qq = q.data() + g.mode_begin;
    for (int i = g.pair_begin, j = 0; i < g.pair_end; ++i, j += 2) uy += ay_[i] * (qq[j] * c + qq[j + 1] * s);
  });
  return uy;
}

// One pass over the modes for the point between two grid probes: the loop of
// material_velocities_n for the batch {point, upper, lower}, with the point's shape values formed
// per pair and only the axial sums of the two ends; WithEnds adds the loop of
// displacements_n<2>({lower, upper}). Every accumulator receives the same terms in the same order
// as in those loops (results bitwise theirs).
template <bool WithEnds>
RailPointProbe::BetweenKinematics RailPointProbe::between_pass(const Between& point, double x, std::span<const double> q,
                                                               std::span<const double> qdot, double speed) {
  check_between(point);
  check_size(q.size(), point.lower->mode_count_, "q");
  check_size(qdot.size(), point.lower->mode_count_, "qdot");
  if (point.lower->bound_at(x) && point.upper->bound_at(x)) {
    // sums of both ends; the point between is their interpolation (Φ is linear in the shape values)
    const std::size_t m = static_cast<std::size_t>(point.lower->mode_count_);
    const double* l = point.lower->phi_.data();
    const double* u = point.upper->phi_.data();
    const double* rows[12] = {l, l + m, l + 2 * m, u, u + m, u + 2 * m, l, l + m, l + 2 * m, u, u + m, u + 2 * m};
    const ConvectedRate rate{qdot.data(), point.lower->k_prev_.data(), point.lower->k_next_.data(), speed};
    double sums[12];
    BetweenKinematics k;
    if constexpr (WithEnds) {
      point_sums_6_6(rows, q.data(), rate, int(m), sums);
      k.lower_displacement = {sums[0], sums[1], sums[2]};
      k.upper_displacement = {sums[3], sums[4], sums[5]};
    } else {
      point_sums_0_6(rows + 6, q.data(), rate, int(m), sums + 6);
      k.lower_displacement = k.upper_displacement = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    }
    k.lower_velocity = {sums[6], sums[7], sums[8]};
    k.upper_velocity = {sums[9], sums[10], sums[11]};
    k.material_velocity = (1.0 - point.weight) * k.lower_velocity + point.weight * k.upper_velocity;
    k.lower_axial_velocity = k.lower_velocity.x();
    k.upper_axial_velocity = k.upper_velocity.x();
    return k;
  }
  const double *lx = point.lower->ax_.data(), *ly = point.lower->ay_.data(), *lz = point.lower->az_.data();
  const double *ux = point.upper->ax_.data(), *uy = point.upper->ay_.data(), *uz = point.upper->az_.data();
  const double w = point.weight, wa = 1.0 - w;
  double dlx = 0, dly = 0, dlz = 0, dux = 0, duy = 0, duz = 0;  // displacements of the ends
  double vx = 0, vy = 0, vz = 0, lower_vx = 0, upper_vx = 0;
  point.lower->for_each_group(x, [&](const Group& g, double c, double s) {
    if (g.n == 0) {
      for (int i = g.pair_begin, m = g.mode_begin; i < g.pair_end; ++i, ++m) {
        if constexpr (WithEnds) {
          dlx += lx[i] * q[m], dly += ly[i] * q[m], dlz += lz[i] * q[m];
          dux += ux[i] * q[m], duy += uy[i] * q[m], duz += uz[i] * q[m];
        }
        const double ax = wa * lx[i] + w * ux[i], ay = wa * ly[i] + w * uy[i], az = wa * lz[i] + w * uz[i];
        vx += ax * qdot[m];
        vy += ay * qdot[m];
        vz += az * qdot[m];
        upper_vx += ux[i] * qdot[m];
        lower_vx += lx[i] * qdot[m];
      }
      return;
    }
    const double vk = speed * g.k;
    const double* qq = q.data() + g.mode_begin;
    const double* dd = qdot.data() + g.mode_begin;
    for (int i = g.pair_begin, j = 0; i < g.pair_end; ++i, j += 2) {
      if constexpr (WithEnds) {
        const double d1 = qq[j] * c + qq[j + 1] * s, d2 = qq[j] * s - qq[j + 1] * c;
        dlx += lx[i] * d2, dly += ly[i] * d1, dlz += lz[i] * d1;
        dux += ux[i] * d2, duy += uy[i] * d1, duz += uz[i] * d1;
      }
      const double ec = dd[j] - vk * qq[j + 1], es = dd[j + 1] + vk * qq[j];
      const double t1 = ec * c + es * s, t2 = ec * s - es * c;
      const double ax = wa * lx[i] + w * ux[i], ay = wa * ly[i] + w * uy[i], az = wa * lz[i] + w * uz[i];
      vx += ax * t2;
      vy += ay * t1;
      vz += az * t1;
      upper_vx += ux[i] * t2;
      lower_vx += lx[i] * t2;
    }
  });
  BetweenKinematics k;
  k.lower_displacement = {dlx, dly, dlz};
  k.upper_displacement = {dux, duy, duz};
  k.material_velocity = {vx, vy, vz};
  k.lower_axial_velocity = lower_vx;
  k.upper_axial_velocity = upper_vx;
  return k;
}

Eigen::Vector3d RailPointProbe::material_velocity_between(const Between& point, double x, std::span<const double> q,
                                                          std::span<const double> qdot, double speed,
                                                          double& lower_axial, double& upper_axial) {
  const BetweenKinematics k = between_pass<false>(point, x, q, qdot, speed);
  lower_axial = k.lower_axial_velocity;
  upper_axial = k.upper_axial_velocity;
  return k.material_velocity;
}

RailPointProbe::BetweenKinematics RailPointProbe::kinematics_between(const Between& point, double x, std::span<const double> q,
                                                                     std::span<const double> qdot, double speed) {
  return between_pass<true>(point, x, q, qdot, speed);
}

void RailPointProbe::add_modal_forces(const Between& point, const Eigen::Vector3d& point_force,
                                      std::span<const RailPointProbe* const> probes, double x,
                                      std::span<const Eigen::Vector3d> forces, std::span<double> modal_forces) {
  check_between(point);
  if (probes.size() + 1 > static_cast<std::size_t>(max_batch))
    throw std::invalid_argument("rail point probe: a batch of " + std::to_string(probes.size() + 1) + " probes, expected 1 ... " +
                                std::to_string(max_batch));
  check_size(forces.size(), static_cast<int>(probes.size()), "batch forces (one per probe)");
  check_size(modal_forces.size(), point.lower->mode_count_, "modal force vector");
  const RailPointProbe* all[max_batch] = {point.lower};
  Eigen::Vector3d all_forces[max_batch] = {point_force};
  for (std::size_t i = 0; i < probes.size(); ++i) {
    all[i + 1] = probes[i];
    all_forces[i + 1] = forces[i];
  }
  check_batch({all, probes.size() + 1});
  if (point.upper->bound_at(x) && all_bound({all, probes.size() + 1}, x)) {
    // the point between is its two ends with forces (1 − w) F and w F
    const RailPointProbe* entries[max_force_entries] = {point.lower, point.upper};
    Eigen::Vector3d entry_forces[max_force_entries] = {(1.0 - point.weight) * point_force, point.weight * point_force};
    for (std::size_t i = 0; i < probes.size(); ++i) {
      entries[i + 2] = probes[i];
      entry_forces[i + 2] = forces[i];
    }
    bound_add_modal_forces(entries, entry_forces, probes.size() + 2, modal_forces.data());
    return;
  }
  dispatch_batch(probes.size() + 1, [&](auto n) {
    add_modal_forces_n<decltype(n)::value, true>(point, all, x, all_forces, modal_forces.data());
  });
}

}  // namespace wtsim::rail
