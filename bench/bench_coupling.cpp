// Cost of one wheel–rail contact evaluation of the coupled model and of the parts added for
// the lateral potential force (wheel_rail_coupling.hpp, step 6), at the static state of a case
// (default: the paper's full model cases/paper/fig12_random_solid_discrete.toml; set
// WTSIM_BENCH_CASE to another case file; WTSIM_CACHE_DIR reuses the modal bases).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "io/case_file.hpp"
#include "io/model_factory.hpp"
#include "model/geometry/s1002_wheel.hpp"
#include "model/geometry/uic60_rail.hpp"
#include "model/system/contact_potential_gradient.hpp"
#include "model/system/coupled_model.hpp"

using namespace wtsim;

namespace {

struct Fixture {
  io::CaseParameters c;
  std::unique_ptr<system::SimulationModel> owner;
  system::CoupledModel* m = nullptr;
  std::vector<double> y;
};

Fixture& fixture() {
  static Fixture f = [] {
    const char* path = std::getenv("WTSIM_BENCH_CASE");
    Fixture x;
    x.c = io::load_case(path != nullptr ? path : "cases/paper/fig12_random_solid_discrete.toml");
    x.owner = io::build_model(x.c);
    x.m = dynamic_cast<system::CoupledModel*>(x.owner.get());
    if (x.m == nullptr) throw std::runtime_error("bench_coupling: the case is not a coupled (flexible track) model");
    x.y = x.m->static_equilibrium(0.0);
    return x;
  }();
  return f;
}

// the whole contact of the left wheel (kinematics, normal + tangential problem, potential force)
void BM_contact_evaluate(benchmark::State& state) {
  auto& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(f.m->contact_state(0, 0.0, f.y.data()).normal_force);
}
BENCHMARK(BM_contact_evaluate)->Unit(benchmark::kMicrosecond);

// the full right-hand side (both contacts, pads, loads) for scale
void BM_explicit_rhs(benchmark::State& state) {
  auto& f = fixture();
  std::vector<double> ydot(f.y.size());
  for (auto _ : state) {
    f.m->explicit_rhs(0.0, f.y.data(), ydot.data());
    benchmark::DoNotOptimize(ydot.data());
  }
}
BENCHMARK(BM_explicit_rhs)->Unit(benchmark::kMicrosecond);

// ∂U/∂Δy at fixed δ: one table lookup and one EKP normal solve (or two Hertz constants), on the
// default S1002/UIC60 1:40 table at the left wheel's static Δy, δ and N of the case
void BM_potential_gradient(benchmark::State& state) {
  auto& f = fixture();
  const auto& s = f.m->contact_state(0, 0.0, f.y.data());
  static const contact::ContactGeometryTable table_object(geometry::make_s1002_profile(),
                                                          geometry::make_uic60_head_profile(), geometry::WheelRailSetup{});
  const auto* table = &table_object;
  contact::ContactSolverSettings cs;
  cs.youngs_modulus = 2.1e11;
  cs.poisson_ratio = 0.28;  // 19 strips × 20 cells (the paper's)
  system::ContactPotentialGradient g(*table, contact::WheelSide::left, cs);
  auto ws = table->make_workspace();
  contact::ContactSample sample;
  table->lookup(contact::WheelSide::left, s.lateral_shift, ws, sample);
  const bool ekp = state.range(0) != 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(ekp ? g.ekp(s.lateral_shift, sample, s.approach, s.normal_force)
                                 : g.hertz(sample, s.approach));
}
BENCHMARK(BM_potential_gradient)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

// one more rail point displacement (kinematics) and one more rail point force (apply_forces)
void BM_rail_point(benchmark::State& state) {
  auto& f = fixture();
  const auto& tr = f.m->track();
  const auto probe = tr.make_probe(0, 0.0, -2e-4);
  std::vector<double> ydot(f.y.size(), 0.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(tr.displacement(0, probe, 0.0, f.y.data()));
    tr.add_point_force(0, probe, 0.0, Eigen::Vector3d(0.0, 1.0, 0.0), ydot.data());
    benchmark::DoNotOptimize(ydot.data());
  }
}
BENCHMARK(BM_rail_point)->Unit(benchmark::kMicrosecond);

// one more wheel point displacement (kinematics) and two point forces (apply_forces)
void BM_wheel_point(benchmark::State& state) {
  auto& f = fixture();
  const auto& ws = f.m->wheelset();
  wheelset::PointKinematics k(ws.dof_count());
  ws.evaluate_point({0.46 - 2e-4, 0.75, 0.0}, k);
  std::vector<double> ydot(f.y.size(), 0.0);
  const double* q = f.y.data() + f.m->wheelset_q_offset();
  for (auto _ : state) {
    benchmark::DoNotOptimize(k.displacement(q));
    k.add_acceleration(Eigen::Vector3d(0.0, 1.0, 0.0), ydot.data() + f.m->wheelset_v_offset());
    k.add_acceleration(Eigen::Vector3d(0.0, 1.0, 0.0), ydot.data() + f.m->wheelset_v_offset());
    benchmark::DoNotOptimize(ydot.data());
  }
}
BENCHMARK(BM_wheel_point)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
