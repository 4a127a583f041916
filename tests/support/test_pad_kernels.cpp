// Building blocks of the fast pad force: the sleeper DFT and the rotated class-block products
// against direct sums.
#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "model/support/rotated_pad_blocks.hpp"
#include "model/support/sleeper_dft.hpp"

namespace test_pad_kernels {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

TEST_CASE("pad kernels: sleeper DFT equals the direct sums (even and odd sleeper counts)") {
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int S : {1, 2, 3, 7, 10, 80, 81}) {
    const int signals = 3, nr = S / 2 + 1;
    support::SleeperDft dft(S, signals);
    CHECK(dft.residues() == nr);
    std::vector<double> x(static_cast<std::size_t>(signals * S)), re(static_cast<std::size_t>(signals * nr)), im(re.size()), y(x.size());
    for (double& v : x) v = u(gen);
    dft.forward(x.data(), re.data(), im.data());
    std::vector<double> a_re(re.size()), a_im(re.size());
    for (double& v : a_re) v = u(gen);
    for (double& v : a_im) v = u(gen);
    dft.synthesise(a_re.data(), a_im.data(), y.data());
    double err_f = 0.0, err_s = 0.0;
    for (int c = 0; c < signals; ++c) {
      for (int r = 0; r < nr; ++r) {
        std::complex<double> X = 0.0;
        for (int s = 0; s < S; ++s) X += x[static_cast<std::size_t>(c * S + s)] * std::polar(1.0, -2.0 * std::numbers::pi * r * s / S);
        err_f = std::max(err_f, std::abs(X - std::complex<double>(re[static_cast<std::size_t>(c * nr + r)], im[static_cast<std::size_t>(c * nr + r)])));
      }
      for (int s = 0; s < S; ++s) {
        double ys = 0.0;
        for (int r = 0; r < nr; ++r)
          ys += (std::complex<double>(a_re[static_cast<std::size_t>(c * nr + r)], a_im[static_cast<std::size_t>(c * nr + r)]) *
                 std::polar(1.0, 2.0 * std::numbers::pi * r * s / S)).real();
        err_s = std::max(err_s, std::abs(ys - y[static_cast<std::size_t>(c * S + s)]));
      }
    }
    CHECK_MESSAGE(err_f < 1e-12, "S = " << S);
    CHECK_MESSAGE(err_s < 1e-12, "S = " << S);
  }
}

TEST_CASE("pad kernels: rotated pad blocks equal dense products (all tile sizes, both kernels)") {
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (bool fma : {false, true}) {
    support::RotatedPadBlocks blocks(fma);
    std::vector<Eigen::MatrixXd> K, C;
    std::vector<int> columns;
    std::vector<std::size_t> offsets;
    for (int n = 1; n <= 37; ++n)
      for (int cols = 1; cols <= 2; ++cols) {  // n = 1 … 37: whole 16-row tiles and padded last tiles of 4, 8, 12, 16 rows
        K.push_back(Eigen::MatrixXd::NullaryExpr(n, n, [&] { return u(gen); }));
        C.push_back(Eigen::MatrixXd::NullaryExpr(n, n, [&] { return u(gen); }));
        columns.push_back(cols);
        offsets.push_back(blocks.add(K.back(), C.back(), cols));
      }
    std::vector<double> q(blocks.vector_size()), v(q.size()), out(q.size(), 7.0);
    for (double& x : q) x = u(gen);
    for (double& x : v) x = u(gen);
    blocks.apply(q.data(), v.data(), out.data());
    // Round-off bound of an m-term sum in any order (with or without fused multiply-adds):
    // |computed − exact| ≤ γ_m Σ|terms|, γ_m = m u/(1 − m u), u = 2⁻⁵³; here m = 2n terms per
    // output, and the reference (Eigen's product) has the same bound, hence 2γ_{2n}. The zero
    // rows that pad a block's last tile add exact zeros and must not change that.
    double worst = 0.0;  // largest error / bound over all outputs
    for (std::size_t b = 0; b < K.size(); ++b) {
      const Eigen::Index n = K[b].rows();
      const double m = 2.0 * static_cast<double>(n), unit = std::ldexp(1.0, -53), gamma = m * unit / (1.0 - m * unit);
      for (int k = 0; k < columns[b]; ++k) {
        const std::size_t o = offsets[b] + static_cast<std::size_t>(k * n);
        const Eigen::Map<const Eigen::VectorXd> qb(q.data() + o, n), vb(v.data() + o, n), ob(out.data() + o, n);
        const Eigen::VectorXd ref = K[b] * qb + C[b] * vb;
        const Eigen::VectorXd magnitude = K[b].cwiseAbs() * qb.cwiseAbs() + C[b].cwiseAbs() * vb.cwiseAbs();
        for (Eigen::Index i = 0; i < n; ++i) worst = std::max(worst, std::abs(ref(i) - ob(i)) / (2.0 * gamma * magnitude(i)));
      }
    }
    MESSAGE("kernel " << std::string(blocks.uses_fused_multiply_add() ? "AVX2/FMA" : "SSE2") << ": largest error / round-off bound " << worst);
    CHECK(worst <= 1.0);
  }
}

}  // namespace test_pad_kernels
