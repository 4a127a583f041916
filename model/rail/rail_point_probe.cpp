#include "model/rail/rail_point_probe.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "model/core/simd_clones.hpp"
#include "model/rail/cyclic_rail_basis.hpp"
#include "model/rail/rail_cant.hpp"

namespace wtsim::rail {

using core::at4;
using core::Vec4;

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
    // stored in track components, so every evaluation (and its transpose) is in track axes
    const Eigen::Vector2d t = section_to_track({a[1], a[2]}, cant_angle);
    a_.insert(a_.end(), {a[0], t.x(), t.y(), 0.0});
  }
}

void RailPointProbe::assign_interpolated(const RailPointProbe& a, const RailPointProbe& b, double w) {
  if (a.a_.size() != b.a_.size() || a.mode_count_ != b.mode_count_ || a.k1_ != b.k1_)
    throw std::invalid_argument("rail point probe: interpolation between probes of different bases");
  if (groups_.size() != a.groups_.size()) groups_ = a.groups_;
  k1_ = a.k1_;
  mode_count_ = a.mode_count_;
  a_.resize(a.a_.size());
  const double wa = 1.0 - w;
  for (std::size_t i = 0; i < a_.size(); ++i) a_[i] = wa * a.a_[i] + w * b.a_[i];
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

// Mode values (cos family Φ^c, sin family Φ^s) of pair i at x, with c = cos k x, s = sin k x:
//   Φ^c = (a_x s, a_y c, a_z c),  Φ^s = (−a_x c, a_y s, a_z s);  n = 0: Φ = (a_x, a_y, a_z).
// So Σ q_c Φ^c + q_s Φ^s = (a_x (q_c s − q_s c), a_y (q_c c + q_s s), a_z (q_c c + q_s s)).

Eigen::Vector3d RailPointProbe::displacement(double x, std::span<const double> q) const {
  check_size(q.size(), mode_count_, "q");
  const RailPointProbe* self = this;
  Eigen::Vector3d u;
  displacements_n<1>(&self, x, q.data(), &u);
  return u;
}

Eigen::Vector3d RailPointProbe::velocity(double x, std::span<const double> qdot) const { return displacement(x, qdot); }

Eigen::Vector3d RailPointProbe::slope(double x, std::span<const double> q) const {
  check_size(q.size(), mode_count_, "q");
  // ∂Φ^c/∂x = −kΦ^s, ∂Φ^s/∂x = kΦ^c ⇒ ∂w/∂x = Σ k (q_s Φ^c − q_c Φ^s)
  //   = k (a_x (q_s s + q_c c), a_y (q_s c − q_c s), a_z (q_s c − q_c s))
  Vec4 d = Vec4{};
  const double* a = a_.data();
  for_each_group(x, [&](const Group& g, double c, double s) {
    if (g.n == 0) return;
    const double* qq = q.data() + g.mode_begin;
    Vec4 sum = Vec4{};
    for (int i = g.pair_begin, j = 0; i < g.pair_end; ++i, j += 2) {
      const double t1 = qq[j] * c + qq[j + 1] * s, t2 = qq[j + 1] * c - qq[j] * s;
      sum += at4(a + 4 * i) * Vec4{t1, t2, t2, 0.0};
    }
    d += Vec4{g.k, g.k, g.k, g.k} * sum;
  });
  return {d[0], d[1], d[2]};
}

Eigen::Vector3d RailPointProbe::material_velocity(double x, std::span<const double> q, std::span<const double> qdot,
                                                  double speed) const {
  check_size(q.size(), mode_count_, "q");
  check_size(qdot.size(), mode_count_, "qdot");
  // ẇ − V∂w/∂x = Σ (q̇_c − Vk q_s) Φ^c + (q̇_s + Vk q_c) Φ^s
  const RailPointProbe* self = this;
  Eigen::Vector3d v;
  material_velocities_n<1>(&self, x, q.data(), qdot.data(), speed, &v);
  return v;
}

void RailPointProbe::add_modal_forces(double x, const Eigen::Vector3d& force, std::span<double> modal_forces) const {
  check_size(modal_forces.size(), mode_count_, "modal force vector");
  const double fx = force.x(), fy = force.y(), fz = force.z();
  for_each_group(x, [&](const Group& g, double c, double s) {
    if (g.n == 0) {
      for (int i = g.pair_begin, m = g.mode_begin; i < g.pair_end; ++i, ++m)
        modal_forces[m] += a_[4 * i] * fx + a_[4 * i + 1] * fy + a_[4 * i + 2] * fz;
      return;
    }
    double* ff = modal_forces.data() + g.mode_begin;
    for (int i = g.pair_begin, j = 0; i < g.pair_end; ++i, j += 2) {
      const double ex = a_[4 * i] * fx, et = a_[4 * i + 1] * fy + a_[4 * i + 2] * fz;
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
        out[3 * m] = a_[4 * i];
        out[3 * m + 1] = a_[4 * i + 1];
        out[3 * m + 2] = a_[4 * i + 2];
      }
      return;
    }
    for (int i = g.pair_begin, m = g.mode_begin; i < g.pair_end; ++i, m += 2) {
      const double* a = a_.data() + 4 * i;
      out[3 * m] = a[0] * s;
      out[3 * m + 1] = a[1] * c;
      out[3 * m + 2] = a[2] * c;
      out[3 * m + 3] = -a[0] * c;
      out[3 * m + 4] = a[1] * s;
      out[3 * m + 5] = a[2] * s;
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
WTSIM_AVX2_CLONES void RailPointProbe::displacements_n(const RailPointProbe* const* probes, double x, const double* q,
                                                     Eigen::Vector3d* out) {
  const double* a[N];
  Vec4 u[N];
  for (int p = 0; p < N; ++p) {
    a[p] = probes[p]->a_.data();
    u[p] = Vec4{};
  }
  probes[0]->for_each_group(x, [&](const Group& g, double c, double s) {
    if (g.n == 0) {
      for (int i = g.pair_begin, m = g.mode_begin; i < g.pair_end; ++i, ++m)
        for (int p = 0; p < N; ++p) u[p] += at4(a[p] + 4 * i) * Vec4{q[m], q[m], q[m], q[m]};
      return;
    }
    const double* qq = q + g.mode_begin;
    for (int i = g.pair_begin, j = 0; i < g.pair_end; ++i, j += 2) {
      const double t1 = qq[j] * c + qq[j + 1] * s, t2 = qq[j] * s - qq[j + 1] * c;
      const Vec4 t{t2, t1, t1, 0.0};  // (u_x, u_y, u_z) terms of the pair
      for (int p = 0; p < N; ++p) u[p] += at4(a[p] + 4 * i) * t;
    }
  });
  for (int p = 0; p < N; ++p) out[p] = {u[p][0], u[p][1], u[p][2]};
}

template <int N>
WTSIM_AVX2_CLONES void RailPointProbe::material_velocities_n(const RailPointProbe* const* probes, double x, const double* q,
                                                           const double* qdot, double speed, Eigen::Vector3d* out) {
  const double* a[N];
  Vec4 v[N];
  for (int p = 0; p < N; ++p) {
    a[p] = probes[p]->a_.data();
    v[p] = Vec4{};
  }
  probes[0]->for_each_group(x, [&](const Group& g, double c, double s) {
    if (g.n == 0) {
      for (int i = g.pair_begin, m = g.mode_begin; i < g.pair_end; ++i, ++m)
        for (int p = 0; p < N; ++p) v[p] += at4(a[p] + 4 * i) * Vec4{qdot[m], qdot[m], qdot[m], qdot[m]};
      return;
    }
    const double vk = speed * g.k;
    const double* qq = q + g.mode_begin;
    const double* dd = qdot + g.mode_begin;
    for (int i = g.pair_begin, j = 0; i < g.pair_end; ++i, j += 2) {
      const double ec = dd[j] - vk * qq[j + 1], es = dd[j + 1] + vk * qq[j];
      const double t1 = ec * c + es * s, t2 = ec * s - es * c;
      const Vec4 t{t2, t1, t1, 0.0};
      for (int p = 0; p < N; ++p) v[p] += at4(a[p] + 4 * i) * t;
    }
  });
  for (int p = 0; p < N; ++p) out[p] = {v[p][0], v[p][1], v[p][2]};
}

template <int N>
void RailPointProbe::add_modal_forces_n(const RailPointProbe* const* probes, double x, const Eigen::Vector3d* forces,
                                        double* modal_forces) {
  const double* a[N];
  double fx[N], fy[N], fz[N];
  for (int p = 0; p < N; ++p) {
    a[p] = probes[p]->a_.data();
    fx[p] = forces[p].x(), fy[p] = forces[p].y(), fz[p] = forces[p].z();
  }
  probes[0]->for_each_group(x, [&](const Group& g, double c, double s) {
    if (g.n == 0) {
      for (int i = g.pair_begin, m = g.mode_begin; i < g.pair_end; ++i, ++m) {
        double f = modal_forces[m];
        for (int p = 0; p < N; ++p) f += a[p][4 * i] * fx[p] + a[p][4 * i + 1] * fy[p] + a[p][4 * i + 2] * fz[p];
        modal_forces[m] = f;
      }
      return;
    }
    double* ff = modal_forces + g.mode_begin;
    for (int i = g.pair_begin, j = 0; i < g.pair_end; ++i, j += 2) {
      double fc = ff[j], fs = ff[j + 1];
      for (int p = 0; p < N; ++p) {
        const double ex = a[p][4 * i] * fx[p], et = a[p][4 * i + 1] * fy[p] + a[p][4 * i + 2] * fz[p];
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
  dispatch_batch(probes.size(), [&](auto n) { displacements_n<decltype(n)::value>(probes.data(), x, q.data(), out.data()); });
}

void RailPointProbe::material_velocities(std::span<const RailPointProbe* const> probes, double x, std::span<const double> q,
                                         std::span<const double> qdot, double speed, std::span<Eigen::Vector3d> out) {
  check_batch(probes);
  check_size(q.size(), probes[0]->mode_count_, "q");
  check_size(qdot.size(), probes[0]->mode_count_, "qdot");
  check_size(out.size(), static_cast<int>(probes.size()), "batch output (one per probe)");
  dispatch_batch(probes.size(), [&](auto n) {
    material_velocities_n<decltype(n)::value>(probes.data(), x, q.data(), qdot.data(), speed, out.data());
  });
}

void RailPointProbe::add_modal_forces(std::span<const RailPointProbe* const> probes, double x,
                                      std::span<const Eigen::Vector3d> forces, std::span<double> modal_forces) {
  check_batch(probes);
  check_size(modal_forces.size(), probes[0]->mode_count_, "modal force vector");
  check_size(forces.size(), static_cast<int>(probes.size()), "batch forces (one per probe)");
  dispatch_batch(probes.size(),
                 [&](auto n) { add_modal_forces_n<decltype(n)::value>(probes.data(), x, forces.data(), modal_forces.data()); });
}

}  // namespace wtsim::rail
