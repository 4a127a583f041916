#include "model/rail/rail_point_probe.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>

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
  return {{dlx, dly, dlz}, {dux, duy, duz}, {vx, vy, vz}, lower_vx, upper_vx};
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
  dispatch_batch(probes.size() + 1, [&](auto n) {
    add_modal_forces_n<decltype(n)::value, true>(point, all, x, all_forces, modal_forces.data());
  });
}

}  // namespace wtsim::rail
