// The integrators' linear combination (solver/parallel_vector_ops.hpp): bitwise the serial
// left-to-right sum c_0 x_0 + c_1 x_1 + … per entry, for every term count (including more terms
// than one register pass takes), lengths with partial tiles, z aliasing X[0], one and two
// threads. On an AVX2 machine this checks the AVX2 copy (model/core/simd_clones.hpp) against
// the generic arithmetic of this file.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

#include <nvector/nvector_serial.h>

#include "model/core/fork_join.hpp"
#include "solver/parallel_vector_ops.hpp"
#include "solver/sundials_compat.hpp"
#include "solver/sundials_handles.hpp"

namespace test_vector_ops {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {
// the serial order, written out; volatile keeps the compiler from reordering or fusing it
double serial_sum(const std::vector<double>& c, const std::vector<std::vector<double>>& x, std::size_t j) {
  volatile double acc = c[0] * x[0][j];
  for (std::size_t i = 1; i < c.size(); ++i) {
    volatile double term = c[i] * x[i][j];
    acc = acc + term;
  }
  return acc;
}
}  // namespace

TEST_CASE("vector ops: linear combination is bitwise the serial sum (all term counts, tails, aliasing, threads)") {
  solver::ContextPtr context;
  SUNContext raw = nullptr;
  REQUIRE(solver::compat::create_context(&raw) == 0);
  context.reset(raw);
  std::mt19937 rng(11);
  std::normal_distribution<double> nd;
  core::ForkJoin two(2);
  for (int threads : {1, 2}) {
    solver::detail::VectorOpsScope scope(threads == 2 ? &two : nullptr);
    for (long n : {1L, 15L, 16L, 17L, 4095L, 9001L}) {
      for (int nvec : {1, 2, 3, 7, 8, 32, 33, 70}) {
        std::vector<std::vector<double>> x(static_cast<std::size_t>(nvec), std::vector<double>(static_cast<std::size_t>(n)));
        std::vector<double> c(static_cast<std::size_t>(nvec));
        // widely varying magnitudes: a different summation order shows in the last bits
        for (auto& v : x)
          for (double& e : v) e = nd(rng) * std::pow(10.0, double(int(rng() % 13)) - 6.0);
        for (double& e : c) e = nd(rng) * std::pow(10.0, double(int(rng() % 7)) - 3.0);
        std::vector<N_Vector> X;
        for (auto& v : x) X.push_back(N_VMake_Serial(n, v.data(), context.get()));
        for (N_Vector v : X) solver::detail::install_parallel_vector_ops(v);
        std::vector<double> expected(static_cast<std::size_t>(n));
        for (std::size_t j = 0; j < expected.size(); ++j) expected[j] = serial_sum(c, x, j);
        std::vector<double> zdata(static_cast<std::size_t>(n), std::nan(""));
        N_Vector z = N_VMake_Serial(n, zdata.data(), context.get());
        REQUIRE(solver::detail::blocked_linear_combination(nvec, c.data(), X.data(), z) == 0);
        CHECK_MESSAGE(zdata == expected, "n = " << n << ", nvec = " << nvec << ", threads = " << threads);
        // z = X[0] (SUNDIALS allows it)
        REQUIRE(solver::detail::blocked_linear_combination(nvec, c.data(), X.data(), X[0]) == 0);
        CHECK_MESSAGE(x[0] == expected, "aliased, n = " << n << ", nvec = " << nvec << ", threads = " << threads);
        N_VDestroy(z);
        for (N_Vector v : X) N_VDestroy(v);
      }
    }
  }
}

}  // namespace test_vector_ops
