// The low-rank (Woodbury) update of the block-KLU solve of I − γJ (solver/low_rank_update.hpp)
// and the implicit treatment of a model's linearised explicit part in the IMEX integrator.
#include <doctest/doctest.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <random>

#include "solver/block_klu_solver.hpp"
#include "solver/integrator.hpp"
#include "solver/low_rank_update.hpp"
#include "solver/sundials_handles.hpp"
#include "tests/solver/linear_test_system.hpp"

namespace test_low_rank_update {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

namespace {

using wtsim::system::LowRankOperator;

/// L = U Wᵀ from dense factors, stored sparse by rows (zero rows left out).
LowRankOperator low_rank_from(const Eigen::MatrixXd& U, const Eigen::MatrixXd& W) {
  LowRankOperator L;
  L.begin_columns(int(U.cols()));
  for (Eigen::Index i = 0; i < U.rows(); ++i) {
    const Eigen::VectorXd u = U.row(i).transpose(), w = W.row(i).transpose();
    if (u.squaredNorm() > 0) L.add_u(std::size_t(i), u.data(), int(U.cols()));
    if (w.squaredNorm() > 0) L.add_w(std::size_t(i), w.data(), int(W.cols()));
  }
  return L;
}

/// The same L with its columns in two blocks that share rows (as the two contacts share the
/// wheelset rows): rows repeat in the sparse storage.
LowRankOperator low_rank_in_two_blocks(const Eigen::MatrixXd& U, const Eigen::MatrixXd& W) {
  LowRankOperator L;
  const int half = int(U.cols()) / 2;
  for (int block = 0; block < 2; ++block) {
    L.begin_columns(half);
    for (Eigen::Index i = 0; i < U.rows(); ++i) {
      const Eigen::VectorXd u = U.row(i).segment(block * half, half).transpose();
      const Eigen::VectorXd w = W.row(i).segment(block * half, half).transpose();
      if (u.squaredNorm() > 0) L.add_u(std::size_t(i), u.data(), half);
      if (w.squaredNorm() > 0) L.add_w(std::size_t(i), w.data(), half);
    }
  }
  return L;
}

}  // namespace

TEST_CASE("low-rank update: (I − γJ − γUWᵀ) x = b solved by Woodbury on the block-KLU factors agrees with a dense LU to round-off") {
  // J: two independent blocks (as rails and wheelset), well conditioned; U, W of rank 6 touching
  // both blocks on some rows only (as the contact maps do).
  const int n = 60, r = 6;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if ((i < 25) == (j < 25) && (i == j || uni(rng) > 0.7)) J(i, j) = (i == j ? -3.0 : 0.0) + uni(rng);
  Eigen::MatrixXd U = Eigen::MatrixXd::Zero(n, r), W = Eigen::MatrixXd::Zero(n, r);
  for (int i = 0; i < n; ++i)
    if (i % 3 != 0)
      for (int j = 0; j < r; ++j) U(i, j) = uni(rng), W(i, j) = 0.3 * uni(rng);
  const double gamma = 0.37;
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n, n) - gamma * J;
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) b[i] = uni(rng);

  wtsim::solver::ContextPtr context;
  SUNContext raw = nullptr;
  REQUIRE(wtsim::solver::compat::create_context(&raw) == 0);
  context.reset(raw);
  int nnz = 0;
  for (int c = 0; c < n; ++c)
    for (int i = 0; i < n; ++i) nnz += (A(i, c) != 0.0 || i == c);
  wtsim::solver::MatrixPtr matrix(SUNSparseMatrix(n, n, nnz, CSC_MAT, context.get()));
  sunindextype* colptr = SUNSparseMatrix_IndexPointers(matrix.get());
  sunindextype* rowidx = SUNSparseMatrix_IndexValues(matrix.get());
  double* data = SUNSparseMatrix_Data(matrix.get());
  int k = 0;
  for (int c = 0; c < n; ++c) {
    colptr[c] = k;
    for (int i = 0; i < n; ++i)
      if (A(i, c) != 0.0 || i == c) rowidx[k] = i, data[k++] = A(i, c);
  }
  colptr[n] = k;
  wtsim::solver::VectorPtr x(N_VNew_Serial(n, context.get())), rhs(N_VNew_Serial(n, context.get()));
  std::copy(b.data(), b.data() + n, N_VGetArrayPointer(rhs.get()));

  LowRankOperator L;  // rank 0 first: the plain solve
  wtsim::solver::LinearSolverPtr solver(wtsim::solver::detail::make_low_rank_update_solver(
      context.get(), wtsim::solver::detail::make_block_klu_solver(context.get(), nullptr), &L,
      [gamma] { return gamma; }, x.get()));
  REQUIRE(solver);
  REQUIRE(SUNLinSolInitialize(solver.get()) == 0);
  REQUIRE(SUNLinSolSetup(solver.get(), matrix.get()) == 0);
  const auto solve = [&] {
    REQUIRE(SUNLinSolSolve(solver.get(), matrix.get(), x.get(), rhs.get(), 0.0) == 0);
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(x.get()), n));
  };
  // Round-off bound: backward-stable solves err by ≈ cond · n ε relative; cond(A) ≈ 10 here.
  const Eigen::VectorXd plain = A.partialPivLu().solve(b);
  CHECK((solve() - plain).norm() <= 1e-12 * plain.norm());

  L = low_rank_in_two_blocks(U, W);
  wtsim::solver::detail::low_rank_changed(solver.get());
  const Eigen::MatrixXd M = A - gamma * U * W.transpose();
  const Eigen::VectorXd exact = M.partialPivLu().solve(b);
  const Eigen::VectorXd woodbury = solve();
  CAPTURE((woodbury - exact).norm() / exact.norm());
  CHECK((woodbury - exact).norm() <= 1e-12 * exact.norm());
  CHECK((woodbury - plain).norm() > 1e-3 * plain.norm());  // the update really changes the solution
  // A second right-hand side reuses Z and S; a new L is picked up after low_rank_changed().
  b = b.reverse().eval();
  std::copy(b.data(), b.data() + n, N_VGetArrayPointer(rhs.get()));
  CHECK((solve() - M.partialPivLu().solve(b)).norm() <= 1e-12 * b.norm() * 10);
  L = low_rank_from(2.0 * U, W);  // one block, no repeated rows
  wtsim::solver::detail::low_rank_changed(solver.get());
  const Eigen::MatrixXd M2 = A - 2.0 * gamma * U * W.transpose();
  CHECK((solve() - M2.partialPivLu().solve(b)).norm() <= 1e-12 * M2.partialPivLu().solve(b).norm());
}

namespace {
/// ẍ + ω_s² x + 2ζ_s ω_s ẋ = 0 with the stiff spring and damper in the explicit part, which the
/// system also offers as its linearisation L = E (rank 1: only the velocity row).
class StiffExplicitOscillator : public wtsim::test::LinearTestSystem {
 public:
  StiffExplicitOscillator(double omega_soft, double omega_stiff, double zeta_stiff)
      : LinearTestSystem(wtsim::test::oscillator(omega_soft, 0.0), stiff(omega_stiff, zeta_stiff)),
        E_(stiff(omega_stiff, zeta_stiff)) {}
  bool linearise_explicit_part(double, const double*, LowRankOperator& L) override {
    L = low_rank_from(Eigen::Vector2d(0.0, 1.0), E_.row(1).transpose());
    ++linearisations;
    return true;
  }
  int linearisations = 0;

 private:
  static Eigen::MatrixXd stiff(double w, double z) {
    Eigen::MatrixXd e = Eigen::MatrixXd::Zero(2, 2);
    e(1, 0) = -w * w;
    e(1, 1) = -2 * z * w;
    return e;
  }
  Eigen::MatrixXd E_;
};

Eigen::Vector2d integrate(StiffExplicitOscillator& s, double step, bool implicit, double end, double output) {
  wtsim::solver::IntegratorOptions o;
  o.fixed_step = true;
  o.step = step;
  o.implicit_linearisation = implicit;
  Eigen::Vector2d y(1e-3, 0.0);
  auto integrator = wtsim::solver::make_integrator(s, o, 0.0, std::span<const double>(y.data(), 2));
  for (double t = output; t <= end * (1 + 1e-12); t += output) integrator->advance_to(t, std::span<double>(y.data(), 2));
  return y;
}
}  // namespace

TEST_CASE("implicit linearised explicit part: a step 6× beyond the explicit stability limit stays stable, at small steps both splittings give the exact solution") {
  constexpr double pi = std::numbers::pi;
  const double w_soft = 2 * pi * 100.0, w_stiff = 2 * pi * 5000.0;
  StiffExplicitOscillator s(w_soft, w_stiff, 0.02);
  // ω_s h = 6.3: outside the stability region of the explicit table (|hλ| ≲ 4 on the imaginary
  // axis for ARK436L2SA's ERK), so the explicit contact-like spring blows up ...
  bool blew_up = false;
  try {
    const auto y = integrate(s, 2e-4, false, 0.02, 2e-4);
    blew_up = !(y.norm() < 1.0);
  } catch (const std::exception&) {
    blew_up = true;
  }
  CHECK(blew_up);
  // ... while with L implicit (refreshed and reset at every output) the solution decays (the
  // ESDIRK is L-stable) instead of growing.
  const auto y_implicit = integrate(s, 2e-4, true, 0.02, 2e-4);
  CHECK(y_implicit.norm() <= 1e-3 * w_stiff);
  CHECK(std::abs(y_implicit[0]) <= 1e-3);
  CHECK(s.linearisations == 100);
  // Accuracy at ω_s h = 0.063: both splittings integrate the same ODE; against the exact
  // solution both err by the 4th-order truncation (≈ (ωh)^4 per radian of phase ≈ 1e-5 here).
  const Eigen::VectorXd exact = s.exact(0.01, Eigen::Vector2d(1e-3, 0.0));
  const auto a = integrate(s, 2e-6, false, 0.01, 1e-4), b = integrate(s, 2e-6, true, 0.01, 1e-4);
  CAPTURE(exact.transpose());
  CAPTURE(a.transpose());
  CAPTURE(b.transpose());
  CHECK(std::abs(a[0] - exact[0]) <= 1e-5 * 1e-3);
  CHECK(std::abs(b[0] - exact[0]) <= 1e-5 * 1e-3);
}

}  // namespace test_low_rank_update
