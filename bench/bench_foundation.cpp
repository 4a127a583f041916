// Foundation benchmarks: the lumped model end to end (1 s simulated, 100 kHz output, IMEX and
// ERK), one explicit right-hand side, and the NetCDF writer throughput (records/s).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

#include "io/case_file.hpp"
#include "io/model_factory.hpp"
#include "io/netcdf_writer.hpp"
#include "runner/run_driver.hpp"

using namespace wtsim;

namespace {
io::CaseParameters lumped_case(const std::string& method) {
  return io::default_case({"excitation.type=sinusoid", "excitation.sinusoid.amplitude=10e-6", "solver.end_time=1.0",
                           "output.rate=100000.0", "solver.method=" + method, "case.name=bench_lumped"});
}
}  // namespace

static void lumped_run_1s_100kHz(benchmark::State& state, const char* method) {
  const auto c = lumped_case(method);
  runner::RunOptions o;
  o.output_path = (std::filesystem::temp_directory_path() / "wtsim_bench_lumped.nc").string();
  o.overwrite = true;
  o.progress = io::ProgressMode::none;
  o.command_line = "bench";
  double simulated = 0;
  for (auto _ : state) {
    const auto r = runner::run_case(c, o);
    simulated += r.simulated_time;
    state.counters["steps"] = double(r.statistics.steps);
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(lumped_run_1s_100kHz, imex_ark, "imex-ark")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(lumped_run_1s_100kHz, erk, "erk")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(lumped_run_1s_100kHz, cvode_bdf, "cvode-bdf")->Unit(benchmark::kMillisecond)->UseRealTime();

static void lumped_explicit_rhs(benchmark::State& state) {
  auto model = io::build_model(lumped_case("imex-ark"));
  auto y = model->static_equilibrium(0.0);
  std::vector<double> ydot(y.size());
  double t = 0;
  for (auto _ : state) {
    model->explicit_rhs(t, y.data(), ydot.data());
    t += 1e-6;
    benchmark::DoNotOptimize(ydot.data());
  }
}
BENCHMARK(lumped_explicit_rhs);

static void netcdf_writer_records(benchmark::State& state) {
  std::vector<system::OutputChannel> named;
  for (int i = 0; i < 12; ++i) named.push_back({"channel_" + std::to_string(i), "test", "1", "", {}});
  const auto path = (std::filesystem::temp_directory_path() / "wtsim_bench_writer.nc").string();
  std::vector<double> rec(12, 1.0);
  std::size_t records = 0;
  for (auto _ : state) {
    io::NetcdfWriterOptions o;
    o.overwrite = true;
    io::NetcdfTimeSeriesWriter w(path, named, {}, o);
    for (int k = 0; k < 100000; ++k) {
      rec[0] = k;
      w.append(k * 1e-5, rec.data());
    }
    w.close("completed");
    records += 100000;
  }
  state.counters["records_per_s"] = benchmark::Counter(double(records), benchmark::Counter::kIsRate);
}
BENCHMARK(netcdf_writer_records)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
