// Contact filter of the wear accumulation in a real coupled passage (issue 14 verification):
// one passage over a small multi-sine roughness (10–200 mm); the wear per unit length
// deposited on the grid, D(X), against the worn volume per distance of the whole patch
// sampled at the contact point, A(X = V t). If the patch's longitudinal wear distribution q(x)
// kept its shape, D = q ∗ A exactly, so |D(k)/A(k)| = |Q(k)|, the Fourier transform of the
// patch's own (time-averaged) wear distribution — the analytic filter of the patch the run had.
#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <vector>

#include "io/case_file.hpp"
#include "io/growth_settings.hpp"
#include "model/system/coupled_model.hpp"
#include "model/wear/wear_grid.hpp"
#include "runner/run_driver.hpp"

namespace test_contact_filter {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {
constexpr double pi = std::numbers::pi;

/// Amplitude of the e^{ikX} component of f over the samples (X_i, f_i), complex.
std::complex<double> component(const std::vector<double>& X, const std::vector<double>& f, double k, double x0,
                               double x1) {
  std::complex<double> sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < X.size(); ++i)
    if (X[i] >= x0 && X[i] < x1) sum += f[i] * std::exp(std::complex<double>(0.0, -k * X[i])), ++n;
  return 2.0 * sum / double(n);
}
}  // namespace

TEST_CASE("contact filter: wear deposited on the grid = patch wear distribution x sampled wear rate") {
  const std::vector<double> wavelengths = {0.010, 0.0125, 0.020, 0.025, 0.040, 0.050, 0.100, 0.200};  // m
  const double amplitude = 2e-6;  // m per component: small (force amplitude a few % of the load)
  const auto dir = std::filesystem::path(WTSIM_BINARY_DIR) / "contact_filter";
  std::filesystem::create_directories(dir);
  const auto rough_path = (dir / "multisine.txt").string();
  {
    std::ofstream f(rough_path);
    for (double X = -0.2; X <= 2.0; X += 1e-4) {
      double r = 0.0;
      for (std::size_t i = 0; i < wavelengths.size(); ++i) r += amplitude * std::sin(2 * pi * X / wavelengths[i] + 0.7 * i);
      f << X << " " << r << "\n";
    }
  }
  const double V = 300.0 / 3.6, step = 5e-6;
  const auto c = io::parse_case_text(
      "[wheelset]\nmodel = \"rigid\"\n[track]\nmodel = \"flexible\"\nrail.section = \"timoshenko\"\nsupport = \"continuous\"\n"
      "rail.f_max = 3000.0\nwindow_length = 12.0\n[contact]\nnormal = \"hertz\"\n[excitation]\ntype = \"measured\"\n"
      "measured.file = \"" + rough_path + "\"\n[solver]\nstep_control = \"fixed\"\nfixed_step = 5e-6\nrun_in_distance = 0.1\n"
      "end_time = 0.0212\n[output]\nrate = 200000.0\nrail_velocities = false\n"
      "[growth]\nsection_start = 0.5\nsection_end = 1.7\ndx = 2.5e-4\nds = 1e-3\nlateral_min = -0.02\nlateral_max = 0.02\n"
      "[[growth.traffic]]\naxles = 1.0\n",
      "contact_filter");
  const auto g = io::growth_settings(c);
  wear::WearGrid grid(g.grid);
  std::vector<double> sample_x, sample_volume;             // A(X): worn volume per distance, m²
  const double bin = 1e-4;
  std::vector<double> q(400, 0.0);                         // q(x), x in [−20, 20) mm
  runner::RunOptions o;
  o.output_path = (dir / "run.nc").string();
  o.overwrite = true;
  o.progress = io::ProgressMode::none;
  o.record_observer = [&](system::SimulationModel& model, double t, const double* y) {
    auto& cm = dynamic_cast<system::CoupledModel&>(model);
    const auto& s = cm.contact_state(0, t, y);
    const auto& f = cm.coupling(0).patch();
    const double distance = V * step;
    const double v = grid.deposit(f, V * t, s.rail_y, distance, V, g.law);
    sample_x.push_back(V * t);
    sample_volume.push_back(v / distance);
    if (V * t < 0.6 || V * t > 1.6) return;
    for (int cell = 0; cell < f.n_cells(); ++cell) {  // the patch's wear distribution along x
      const auto i = std::size_t(cell);
      if (!(f.pressure[i] > 0.0)) continue;
      const double d = wear::depth_per_distance(g.law, {f.work_density[i], f.pressure[i],
                                                        std::hypot(f.traction_x[i], f.traction_y[i]), V});
      const long b = long(std::floor((f.cell_x[i] + 0.02) / bin));
      if (b >= 0 && b < long(q.size())) q[std::size_t(b)] += d * f.cell_dx[i] * f.strip_width[i / std::size_t(f.cells_per_strip())];
    }
  };
  const auto r = runner::run_case(c, o);
  REQUIRE(r.status == "completed");
  // D(X): worn volume per unit length on the grid (conservation in the window checked below)
  const auto& spec = grid.spec();
  std::vector<double> X(spec.nx()), D(spec.nx(), 0.0);
  for (std::size_t i = 0; i < X.size(); ++i) {
    X[i] = spec.x_centre(i);
    for (std::size_t j = 0; j < spec.ns(); ++j) D[i] += grid.depth()[i * spec.ns() + j] * spec.ds;
  }
  // the k = 0 component: what the grid holds in the window is what the patch wore there (the
  // patch is ≤ 20 mm long, so ≤ 2 % of the window sees partial transits at its ends)
  CHECK(component(X, D, 0.0, 0.6, 1.6).real() ==
        doctest::Approx(component(sample_x, sample_volume, 0.0, 0.6, 1.6).real()).epsilon(0.02));
  double q_total = 0.0, a_equiv = 0.0;
  for (double v : q) q_total += v;
  REQUIRE(q_total > 0.0);
  double x_lo = HUGE_VAL, x_hi = -HUGE_VAL;
  for (std::size_t b = 0; b < q.size(); ++b)
    if (q[b] > 1e-6 * q_total) x_lo = std::min(x_lo, -0.02 + b * bin), x_hi = std::max(x_hi, -0.02 + (b + 1) * bin);
  a_equiv = 0.5 * (x_hi - x_lo);
  MESSAGE("wear-carrying patch length 2a = " << 2e3 * a_equiv << " mm");
  // Noise floor of the sampled wear rate: FASTSIM cells switching between adhesion and slip make
  // A(X) step from record to record (broadband). Its level in the window is the rms of A's
  // components at whole-cycle wavenumbers between the tones (orthogonal to them).
  double noise = 0.0;
  const std::vector<int> noise_cycles = {7, 13, 17, 33, 45, 60, 70, 90};  // cycles per metre window
  for (int m : noise_cycles) noise += std::norm(component(sample_x, sample_volume, 2 * pi * m, 0.6, 1.6));
  noise = std::sqrt(noise / double(noise_cycles.size()));
  for (double lambda : wavelengths) {
    const double k = 2 * pi / lambda;
    const auto Dk = component(X, D, k, 0.6, 1.6), Ak = component(sample_x, sample_volume, k, 0.6, 1.6);
    std::complex<double> Q = 0.0;
    for (std::size_t b = 0; b < q.size(); ++b)
      Q += q[b] / q_total * std::exp(std::complex<double>(0.0, -k * (-0.02 + (b + 0.5) * bin)));
    const double measured = std::abs(Dk / Ak), analytic = std::abs(Q);
    MESSAGE("lambda " << lambda * 1e3 << " mm: |D/A| = " << measured << " (" << 20 * std::log10(measured)
                      << " dB), patch filter |Q| = " << analytic << " (" << 20 * std::log10(analytic) << " dB)");
    // 3σ of the noise in both projections, plus the 0.01 discretisation bound of the deposit
    // (test "wear grid: the contact filter comes out of the deposit")
    const double tolerance = 3.0 * noise * (1.0 + analytic) / std::abs(Ak) + 0.01;
    MESSAGE("   noise/|A| = " << noise / std::abs(Ak) << ", tolerance " << tolerance);
    CHECK(std::abs(measured - analytic) < tolerance);
  }
}

}  // namespace test_contact_filter
