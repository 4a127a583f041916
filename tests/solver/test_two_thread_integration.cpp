// Integration on the model's fork–join: the block KLU solve of I − γJ, the split J·y and the
// split vector operations give bitwise the same solution with one and with two threads, and
// the solution is right (a bank of damped oscillators with a closed-form solution).
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "model/core/fork_join.hpp"
#include "model/system/first_order_system.hpp"
#include "solver/integrator.hpp"

namespace test_two_thread_integration {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {

/// Two independent banks of n oscillators each (so J has two big diagonal blocks, and the state
/// is long enough — 4n ≥ 8192 — for the vector operations to split), y = [x_1..x_n, v_1..v_n]
/// per bank: ẍ + 2ζω ẋ + ω² x = −ε ẋ, stiffness and 2ζω damping implicit, ε explicit.
class OscillatorBanks final : public system::FirstOrderSystem {
 public:
  OscillatorBanks(int n, int threads) : n_(n), fork_join_(threads) {
    std::vector<system::Triplet> t;
    for (int bank = 0; bank < 2; ++bank)
      for (int i = 0; i < n; ++i) {
        const int x = bank * 2 * n + i, v = x + n;
        const double w = omega(bank, i);
        t.push_back({x, v, 1.0});
        t.push_back({v, x, -w * w});
        t.push_back({v, v, -2.0 * zeta * w});
      }
    J_ = system::csc_from_triplets(4 * n, 4 * n, t, true);
  }
  static constexpr double zeta = 0.01, epsilon = 5.0;  // 1/s
  [[nodiscard]] double omega(int bank, int i) const { return 2 * M_PI * (50.0 + 400.0 * (i + 0.5 * bank) / n_); }
  std::size_t size() const override { return std::size_t(4 * n_); }
  std::string state_name(std::size_t i) const override { return "bank.y" + std::to_string(i); }
  const system::CscMatrix& implicit_operator() const override { return J_; }
  void explicit_rhs(double, const double* y, double* ydot) override {
    auto bank = [&](int b) {
      const int x0 = b * 2 * n_, v0 = x0 + n_;
      for (int i = 0; i < n_; ++i) ydot[x0 + i] = 0.0, ydot[v0 + i] = -epsilon * y[v0 + i];
    };
    fork_join_.run([&] { bank(0); }, [&] { bank(1); });
  }
  core::ForkJoin* fork_join() override { return &fork_join_; }
  /// x(t) from x(0) = 1, ẋ(0) = 0
  [[nodiscard]] double exact_x(int bank, int i, double t) const {
    const double w = omega(bank, i), s = 0.5 * (2.0 * zeta * w + epsilon), wd = std::sqrt(w * w - s * s);
    return std::exp(-s * t) * (std::cos(wd * t) + s / wd * std::sin(wd * t));
  }
  [[nodiscard]] std::vector<double> initial() const {
    std::vector<double> y(size(), 0.0);
    for (int b = 0; b < 2; ++b)
      for (int i = 0; i < n_; ++i) y[std::size_t(b * 2 * n_ + i)] = 1.0;
    return y;
  }
  int n_;

 private:
  core::ForkJoin fork_join_;
  system::CscMatrix J_;
};

std::vector<double> run(solver::Method method, bool fixed, int threads, double t_end) {
  OscillatorBanks sys(2100, threads);
  solver::IntegratorOptions o;
  o.method = method;
  if (method == solver::Method::erk) o.table = "DORMAND_PRINCE_7_4_5";
  o.relative_tolerance = 1e-8;
  o.absolute_tolerance = 1e-12;
  o.fixed_step = fixed;
  o.step = 2e-6;
  auto y = sys.initial();
  auto integ = solver::make_integrator(sys, o, 0.0, y);
  integ->advance_to(t_end, y);
  // error against the closed form, appended for the caller
  double err = 0.0;
  for (int b = 0; b < 2; ++b)
    for (int i = 0; i < sys.n_; ++i)
      err = std::max(err, std::abs(y[std::size_t(b * 2 * sys.n_ + i)] - sys.exact_x(b, i, t_end)));
  y.push_back(err);
  return y;
}

}  // namespace

TEST_CASE("two-thread integration is bitwise the one-thread integration, and right") {
  const double t_end = 4e-3;  // 0.2–1.8 periods of the 50–450 Hz oscillators
  struct Case {
    const char* name;
    solver::Method method;
    bool fixed;
    double bound;  // on max |x − exact|, x ~ 1
  };
  // Adaptive, rtol 1e-8: local errors ≤ rtol |x| per step, a few hundred steps → global ≲ 1e-6.
  // Fixed 2 µs, 4th-order ARK436: (ω h)^4 ω t / 720-ish with ω h ≤ 5.7e-3 → ~1e-10; 1e-8 bound.
  for (const Case& c : {Case{"imex-ark", solver::Method::imex_ark, false, 1e-6},
                        Case{"imex-ark", solver::Method::imex_ark, true, 1e-8},
                        Case{"erk", solver::Method::erk, false, 1e-6},
                        Case{"cvode-bdf", solver::Method::cvode_bdf, false, 1e-5}}) {
    const auto one = run(c.method, c.fixed, 1, t_end);
    const auto two = run(c.method, c.fixed, 2, t_end);
    const double err = one.back();
    const std::string label = std::string(c.name) + (c.fixed ? " fixed" : " adaptive");
    MESSAGE(label << ": max |x - exact| = " << err);
    CHECK(err < c.bound);
    bool identical = one.size() == two.size();
    for (std::size_t i = 0; identical && i < one.size(); ++i) identical = one[i] == two[i];
    CHECK(identical);
  }
}

}  // namespace test_two_thread_integration
