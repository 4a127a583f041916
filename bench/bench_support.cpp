// Cost of the discrete-support force (pads on 80 sleepers of a 48 m cyclic window) on the real
// UIC60 (60E1) SAFE section at f_max = 7 kHz (~2500 modes per rail): fast congruent-harmonic
// path vs the general (per-pad kernel, full convolution) path; for scale, the implicit-operator
// product J·y of the two-rail track (part of every right-hand side).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include "model/fe/polygon_mesher.hpp"
#include "model/fe/quadrature.hpp"
#include "model/geometry/uic60_rail.hpp"
#include "model/rail/cyclic_rail_basis.hpp"
#include "model/rail/safe_section.hpp"
#include "model/support/discrete_pad_force.hpp"
#include "model/support/rotated_pad_blocks.hpp"
#include "model/support/continuous_support.hpp"
#include "model/system/row_compressed_operator.hpp"
#include "model/system/track_system.hpp"

using namespace wtsim;

namespace {

std::shared_ptr<const rail::CyclicRailBasis> basis() {
  static std::shared_ptr<const rail::CyclicRailBasis> b = [] {
    const geometry::RailOutline o = geometry::uic60_outline(0.004);
    std::vector<Eigen::Vector2d> poly;
    for (std::size_t i = 0; i < o.y.size(); ++i) poly.emplace_back(o.y[i], o.z[i]);
    fe::PolygonMesherOptions opt;
    opt.size = [](double, double z) { return z > -0.05 ? 0.012 : 0.016; };
    auto section = std::make_shared<rail::SafeSection>(fe::mesh_polygon(poly, opt), fe::IsotropicMaterial{});
    rail::CyclicRailOptions ro;
    ro.length = 48.0;
    ro.bay = 0.6;
    ro.f_max = 7000.0;
    return std::make_shared<rail::CyclicRailBasis>(section, ro);
  }();
  return b;
}

struct Inputs {
  std::vector<double> q, qd, d, v, Q, R;
};
Inputs inputs(int modes, int sleepers) {
  std::mt19937 gen(1);
  std::uniform_real_distribution<double> u(-1, 1);
  Inputs in;
  for (int i = 0; i < modes; ++i) {
    in.q.push_back(1e-6 * u(gen));
    in.qd.push_back(1e-3 * u(gen));
  }
  for (int i = 0; i < 3 * sleepers; ++i) {
    in.d.push_back(1e-6 * u(gen));
    in.v.push_back(1e-3 * u(gen));
  }
  in.Q.assign(static_cast<std::size_t>(modes), 0.0);
  in.R.assign(static_cast<std::size_t>(3 * sleepers), 0.0);
  return in;
}

void run(benchmark::State& state, support::PadEvaluation ev) {
  const auto b = basis();
  support::DiscretePadForce pads(*b, support::SupportParameters{}, {}, ev);
  Inputs in = inputs(b->mode_count(), pads.sleeper_count());
  double t = 0.0;
  for (auto _ : state) {
    pads.add_forces(t, 83.3, in.q, in.qd, in.d, in.v, in.Q, in.R);
    benchmark::DoNotOptimize(in.Q.data());
    t += 1e-5;
  }
  state.counters["modes"] = b->mode_count();
  state.counters["foot_points"] = pads.foot_line().size();
  state.counters["harmonics"] = b->modes().back().n + 1;
  state.counters["block_entries"] = static_cast<double>(pads.block_entries());
}

void BM_pad_force_fast_one_rail(benchmark::State& state) { run(state, support::PadEvaluation::fast); }

// Baseline: direct per-pad quadrature. For every pad, composite Gauss–Legendre in x over the
// footprint (4 panels × 5 points: exact to ~1e-12 for wavenumbers up to 2k_max), the rail field
// at every foot point from all modes, the traction, and its projection back onto all modes.
void BM_pad_force_per_pad_quadrature_one_rail(benchmark::State& state) {
  const auto b = basis();
  const support::SupportParameters par;
  support::DiscretePadForce pads(*b, par);
  const support::FootLine& foot = pads.foot_line();
  const int nf = foot.size(), np = b->pair_count(), nm = b->mode_count(), ns = pads.sleeper_count();
  // foot values per pair and component (a-scaled), and B times them
  std::vector<double> sh(static_cast<std::size_t>(np * 3 * nf)), shb(sh.size());
  std::vector<int> pn(static_cast<std::size_t>(np)), pm(static_cast<std::size_t>(np));
  std::vector<rail::PointInterpolation> ip;
  for (const auto& p : foot.points) ip.push_back(b->section().interpolate(p.x(), p.y()));
  for (int p = 0; p < np; ++p) {
    pm[static_cast<std::size_t>(p)] = b->pair_first_mode(p);
    pn[static_cast<std::size_t>(p)] = b->modes()[static_cast<std::size_t>(pm[static_cast<std::size_t>(p)])].n;
    for (int c = 0; c < 3; ++c) {
      Eigen::VectorXd v(nf);
      for (int i = 0; i < nf; ++i) {
        double a = 0;
        for (const auto& [dof, w] : ip[static_cast<std::size_t>(i)].terms[static_cast<std::size_t>(c)]) a += w * b->pair_shapes()(dof, p);
        v(i) = a;
      }
      const Eigen::VectorXd bv = foot.gram * v;
      for (int i = 0; i < nf; ++i) {
        sh[static_cast<std::size_t>((p * 3 + c) * nf + i)] = v(i);
        shb[static_cast<std::size_t>((p * 3 + c) * nf + i)] = bv(i);
      }
    }
  }
  std::vector<fe::QuadraturePoint1> gl;
  for (int panel = 0; panel < 4; ++panel)
    for (const auto& g : fe::gauss_legendre(5)) gl.push_back({-1.0 + (panel + 0.5 + 0.5 * g.s) / 2.0, g.weight / 4.0});
  Inputs in = inputs(nm, ns);
  std::vector<double> u(static_cast<std::size_t>(3 * nf)), vel(u.size()), f(u.size());
  const double V = 83.3, l = par.footprint_length, k1 = 2 * std::numbers::pi / b->window().length;
  double t = 0.0;
  for (auto _ : state) {
    for (int s = 0; s < ns; ++s) {
      const double xs = pads.sleeper_position(s) - V * t;
      for (const auto& g : gl) {
        const double x = xs + 0.5 * l * g.s, w = 0.5 * l * g.weight;
        std::fill(u.begin(), u.end(), 0.0);
        std::fill(vel.begin(), vel.end(), 0.0);
        for (int p = 0; p < np; ++p) {
          const int n = pn[static_cast<std::size_t>(p)], m0 = pm[static_cast<std::size_t>(p)];
          const double k = n * k1, co = std::cos(k * x), si = std::sin(k * x);
          const double qc = in.q[static_cast<std::size_t>(m0)], qs = n ? in.q[static_cast<std::size_t>(m0 + 1)] : 0.0;
          const double vc = in.qd[static_cast<std::size_t>(m0)] - V * k * qs, vs = (n ? in.qd[static_cast<std::size_t>(m0 + 1)] : 0.0) + V * k * qc;
          const double tr = qc * co + qs * si, ax = n ? qc * si - qs * co : qc;
          const double tv = vc * co + vs * si, av = n ? vc * si - vs * co : vc;
          const double* a = sh.data() + static_cast<std::size_t>(p * 3 * nf);
          for (int i = 0; i < nf; ++i) {
            u[static_cast<std::size_t>(i)] += a[i] * ax;
            vel[static_cast<std::size_t>(i)] += a[i] * av;
          }
          for (int i = nf; i < 3 * nf; ++i) {
            u[static_cast<std::size_t>(i)] += a[i] * tr;
            vel[static_cast<std::size_t>(i)] += a[i] * tv;
          }
        }
        for (int c = 0; c < 3; ++c)
          for (int i = 0; i < nf; ++i) {
            const auto j = static_cast<std::size_t>(c * nf + i), sc = static_cast<std::size_t>(3 * s + c);
            f[j] = -w * (pads.pad_stiffness_per_area(c) * (u[j] - in.d[sc]) + pads.pad_damping_per_area(c) * (vel[j] - in.v[sc]));
          }
        for (int p = 0; p < np; ++p) {
          const int n = pn[static_cast<std::size_t>(p)], m0 = pm[static_cast<std::size_t>(p)];
          const double k = n * k1, co = std::cos(k * x), si = std::sin(k * x);
          const double* a = shb.data() + static_cast<std::size_t>(p * 3 * nf);
          double fx = 0.0, ft = 0.0;
          for (int i = 0; i < nf; ++i) fx += a[i] * f[static_cast<std::size_t>(i)];
          for (int i = nf; i < 3 * nf; ++i) ft += a[i] * f[static_cast<std::size_t>(i)];
          if (n == 0) {
            in.Q[static_cast<std::size_t>(m0)] += fx + ft;
          } else {
            in.Q[static_cast<std::size_t>(m0)] += fx * si + ft * co;
            in.Q[static_cast<std::size_t>(m0 + 1)] += -fx * co + ft * si;
          }
        }
      }
    }
    benchmark::DoNotOptimize(in.Q.data());
    t += 1e-5;
  }
}
void BM_pad_force_general_one_rail(benchmark::State& state) { run(state, support::PadEvaluation::general); }

void BM_track_implicit_product_two_rails(benchmark::State& state) {
  system::TrackRailSetup left;
  left.basis = basis();
  system::TrackRailSetup right = left;
  right.name = "right";
  system::TrackSystem track({left, right}, 83.3);
  std::vector<double> y(track.size(), 1e-6), out(track.size(), 0.0);
  for (auto _ : state) {
    track.implicit_operator().multiply_add(y.data(), out.data());
    benchmark::DoNotOptimize(out.data());
  }
}

// Continuous support's share of J·y on one rail (48 m, 7 kHz SAFE): its support terms as the
// dense panels of compressed rows (RowCompressedOperator of structured_triplets: the product
// before the complex per-harmonic form) against ContinuousSupport::add_implicit_product.
struct ContinuousProductSetup {
  support::ContinuousSupport support{*basis(), support::SupportParameters{}, 0.0};
  int modes = basis()->mode_count();
  int n = 2 * modes + 2 * support.layer_dof_count();
  std::vector<double> y, out;
  ContinuousProductSetup() : y(std::size_t(n)), out(std::size_t(n), 0.0) {
    for (int i = 0; i < n; ++i) y[std::size_t(i)] = 1e-6 * std::sin(0.37 * i);
  }
};

void BM_continuous_support_panels_one_rail(benchmark::State& state) {
  ContinuousProductSetup s;
  const auto rows = system::RowCompressedOperator::from_csc(
      system::csc_from_triplets(s.n, s.n, s.support.structured_triplets(83.3, 0, 2 * s.modes), true));
  for (auto _ : state) {
    rows.apply_rows(0, s.n, s.y.data(), s.out.data(), true);
    benchmark::DoNotOptimize(s.out.data());
  }
  state.counters["stored_values"] = static_cast<double>(rows.panel_entries() + std::int64_t(rows.values.size()));
}

void BM_continuous_support_structured_one_rail(benchmark::State& state) {
  ContinuousProductSetup s;
  for (auto _ : state) {
    s.support.add_implicit_product(83.3, s.y.data(), s.out.data(), 0, s.n);
    benchmark::DoNotOptimize(s.out.data());
  }
  state.counters["stored_values"] = static_cast<double>(s.support.product_values());
  state.counters["harmonics"] = basis()->modes().back().n + 1;
}

void BM_track_support_forces_two_rails(benchmark::State& state) {
  system::TrackRailSetup left;
  left.basis = basis();
  system::TrackRailSetup right = left;
  right.name = "right";
  system::TrackSystem track({left, right}, 83.3);
  std::vector<double> y(track.size(), 1e-6), out(track.size(), 0.0);
  double t = 0.0;
  for (auto _ : state) {
    track.add_support_forces(t, y.data(), out.data());
    benchmark::DoNotOptimize(out.data());
    t += 1e-5;
  }
}

// What bounds the class-block product (docs/performance.md, "Discrete pad forces"): the block
// sizes of the full model's rails (60E1 SAFE, 48 m, 80 bays, 7 kHz: per rail 14 × 31, 16 × 32,
// 9 × 33 mirrored blocks on two right-hand sides, one 32 and two 16 on one; 82 350 doubles, one
// copy shared by both rails) with random coefficients; and blocks of 32 on two right-hand sides
// only, Arg of them (Arg 0: the full model's sizes), so that the time per coefficient can be read from the data in L1/L2 (few
// blocks) to beyond L2 (40 blocks: 656 KB).
support::RotatedPadBlocks class_blocks(int blocks_of_32) {
  std::mt19937 gen(1);
  std::uniform_real_distribution<double> u(-1, 1);
  support::RotatedPadBlocks b;
  const auto add = [&](int n, int columns) {
    b.add(Eigen::MatrixXd::NullaryExpr(n, n, [&] { return u(gen); }), Eigen::MatrixXd::NullaryExpr(n, n, [&] { return u(gen); }), columns);
  };
  if (blocks_of_32 > 0) {
    for (int i = 0; i < blocks_of_32; ++i) add(32, 2);
    return b;
  }
  add(32, 1);
  add(16, 1);
  add(16, 1);
  for (int i = 0; i < 14; ++i) add(31, 2);
  for (int i = 0; i < 16; ++i) add(32, 2);
  for (int i = 0; i < 9; ++i) add(33, 2);
  return b;
}

void BM_pad_class_blocks(benchmark::State& state) {
  const support::RotatedPadBlocks b = class_blocks(static_cast<int>(state.range(0)));
  std::vector<double> q(b.vector_size(), 1e-6), v(q.size(), 1e-3), out(q.size(), 0.0);
  for (auto _ : state) {
    b.apply(q.data(), v.data(), out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["coefficients"] = static_cast<double>(b.stored_coefficients());
  state.counters["bytes"] = 8.0 * static_cast<double>(b.stored_coefficients());
}

}  // namespace

BENCHMARK(BM_pad_force_fast_one_rail)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_pad_force_general_one_rail)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_pad_force_per_pad_quadrature_one_rail)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_track_support_forces_two_rails)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_track_implicit_product_two_rails)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_continuous_support_panels_one_rail)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_continuous_support_structured_one_rail)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_pad_class_blocks)->Arg(0)->Arg(2)->Arg(10)->Arg(40)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
