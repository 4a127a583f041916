// Cost of the kill-safe growth file update (docs/performance.md "Corrugation growth"): appends
// generations of the size of a growth case through the writer of `wtsim grow`
// (io::GrowthOutput with runner::growth_file_variables()), without running passages, and
// prints the wall time of each append and the file size.
//
// usage: bench_growth_file [--generations 100] [--nx 12000] [--ns 40] [--passages 4] [--bands 19]
//                          [--dir DIR] [--every 10]
// The defaults are case (a) (cases/growth/a_pinned_pinned_discrete_300.toml: 6 m section at
// dx = 0.5 mm, 40 mm lateral band at ds = 1 mm, 4 passages). The roughness values are smooth in s
// and random in X with a small per-cell wear pattern (what the loop writes), so deflate sees
// data like the loop's. Output: one line per --every generations, then the totals.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

#include "io/growth_output.hpp"
#include "runner/growth_loop.hpp"

namespace {

std::size_t option(int argc, char** argv, const std::string& name, std::size_t fallback) {
  for (int i = 1; i + 1 < argc; ++i)
    if (argv[i] == name) return std::size_t(std::stoul(argv[i + 1]));
  return fallback;
}

std::string text_option(int argc, char** argv, const std::string& name, const std::string& fallback) {
  for (int i = 1; i + 1 < argc; ++i)
    if (argv[i] == name) return argv[i + 1];
  return fallback;
}

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const std::size_t generations = option(argc, argv, "--generations", 100), nx = option(argc, argv, "--nx", 12000),
                    ns = option(argc, argv, "--ns", 40), np = option(argc, argv, "--passages", 4),
                    bands = option(argc, argv, "--bands", 19), every = option(argc, argv, "--every", 10);
  const fs::path dir = text_option(argc, argv, "--dir", (fs::temp_directory_path() / "wtsim_growth_file_bench").string());
  fs::create_directories(dir);
  const std::string path = (dir / "growth.nc").string();

  wtsim::io::GrowthFileLayout layout;
  for (std::size_t i = 0; i < nx; ++i) layout.x.push_back(1.0 + (double(i) + 0.5) * 5e-4);
  for (std::size_t j = 0; j < ns; ++j) layout.s.push_back(-0.02 + (double(j) + 0.5) * 1e-3);
  for (std::size_t b = 0; b < bands; ++b) layout.wavelength.push_back(0.2 * std::pow(10.0, -0.1 * double(b)));
  layout.iso3095_limit.assign(bands, wtsim::io::growth_output_fill);
  for (std::size_t p = 0; p < np; ++p) layout.passage_labels.push_back("traffic 1 passage " + std::to_string(p + 1));
  layout.variables = wtsim::runner::growth_file_variables();

  std::mt19937_64 random(1);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> line(nx);
  for (auto& r : line) r = 1e-6 * normal(random);

  using clock = std::chrono::steady_clock;
  const auto t_all = clock::now();
  wtsim::io::GrowthOutput out(path, layout, true);
  out.set_attributes({{"case_toml", std::string(20000, 'x')}, {"run_status", "running"}});
  double total = 0.0, worst = 0.0;
  for (std::size_t g = 0; g <= generations; ++g) {
    wtsim::io::GenerationRecord record;
    for (const auto& v : layout.variables) {
      std::size_t n = 1;
      for (const auto& d : v.dimensions) n *= d == "x" ? nx : d == "s" ? ns : d == "passage" ? np : bands;
      std::vector<double> data(n);
      if (v.dimensions == std::vector<std::string>{"x", "s"})
        for (std::size_t i = 0; i < nx; ++i)
          for (std::size_t j = 0; j < ns; ++j)  // the line plus the lateral wear pattern of g generations
            data[i * ns + j] = line[i] - 1e-9 * double(g) * std::exp(-std::pow((layout.s[j] + 1e-3 * normal(random)) / 0.006, 2));
      else if (v.dimensions == std::vector<std::string>{"x"})
        for (std::size_t i = 0; i < nx; ++i) data[i] = line[i] - 1e-10 * double(g) * normal(random);
      else
        for (auto& d : data) d = normal(random);
      record[v.name] = std::move(data);
    }
    const auto t0 = clock::now();
    out.write(g, record);
    const double dt = std::chrono::duration<double>(clock::now() - t0).count();
    total += dt;
    worst = std::max(worst, dt);
    if (g % every == 0 || g == generations)
      std::printf("generation %4zu: append %.3f s, file %.1f MB, appends so far %.1f s\n", g, dt,
                  double(fs::file_size(path)) / 1e6, total);
  }
  out.set_attribute("run_status", "completed");
  out.close();
  const double all = std::chrono::duration<double>(clock::now() - t_all).count();
  std::printf("total: %zu appends %.1f s (largest %.3f s, mean %.3f s), file %.1f MB, whole program %.1f s\n",
              generations + 1, total, worst, total / double(generations + 1), double(fs::file_size(path)) / 1e6, all);
  fs::remove_all(dir);
  return 0;
}
