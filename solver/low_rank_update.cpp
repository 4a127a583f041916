#include "solver/low_rank_update.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <new>
#include <vector>

#include "solver/sundials_handles.hpp"

namespace wtsim::solver::detail {
namespace {

struct Content {
  LinearSolverPtr inner;
  const system::LowRankOperator* L = nullptr;
  std::function<double()> gamma;
  double gamma_of_A = 0.0;     ///< γ of the factored A
  bool current = false;        ///< Z, S up to date with A and L
  bool factored = false;       ///< the inner solver holds the factors of A for gamma_of_A
  VectorPtr rhs, solution;     ///< work vectors for the r inner solves
  std::vector<std::size_t> z_rows;  ///< rows where some column of Z is non-zero
  std::vector<double> z;            ///< Z on z_rows, row-major (k·r + j)
  Eigen::PartialPivLU<Eigen::MatrixXd> s_lu;
  std::vector<double> c;
  Eigen::VectorXd d;
  sunindextype last_flag = 0;
};

Content& content(SUNLinearSolver S) { return *static_cast<Content*>(S->content); }

SUNLinearSolver_Type get_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID get_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }

int initialize(SUNLinearSolver S) {
  Content& c = content(S);
  c.current = false;
  c.factored = false;
  return c.last_flag = SUNLinSolInitialize(c.inner.get());
}

// J is constant, so A = I − γJ changes only with γ: a setup at the same γ (the integrator asks
// for one after every reset, i.e. at every refresh of L) keeps the factors of A and Z.
int setup(SUNLinearSolver S, SUNMatrix A) {
  Content& c = content(S);
  const double gamma = c.gamma();
  if (c.factored && gamma == c.gamma_of_A) return c.last_flag = 0;
  c.gamma_of_A = gamma;
  c.current = false;
  c.factored = false;
  c.last_flag = SUNLinSolSetup(c.inner.get(), A);
  c.factored = c.last_flag == 0;
  return c.last_flag;
}

// Z = A⁻¹ U by r inner solves, S = I_r − γ Wᵀ Z, factored.
int update_factors(Content& c, SUNMatrix A) {
  const auto& L = *c.L;
  const int r = L.rank;
  const auto n = std::size_t(N_VGetLength(c.rhs.get()));
  double* b = N_VGetArrayPointer(c.rhs.get());
  const double* x = N_VGetArrayPointer(c.solution.get());
  std::vector<double> Z(n * std::size_t(r));  // column-major during the solves
  for (int j = 0; j < r; ++j) {
    std::fill(b, b + n, 0.0);
    for (std::size_t k = 0; k < L.u_rows.size(); ++k) b[L.u_rows[k]] += L.u[k * std::size_t(r) + std::size_t(j)];  // rows may repeat
    const int flag = SUNLinSolSolve(c.inner.get(), A, c.solution.get(), c.rhs.get(), 0.0);
    if (flag != 0) return flag;
    std::copy(x, x + n, Z.begin() + std::ptrdiff_t(std::size_t(j) * n));
  }
  c.z_rows.clear();
  c.z.clear();
  for (std::size_t i = 0; i < n; ++i) {
    bool nonzero = false;
    for (int j = 0; j < r && !nonzero; ++j) nonzero = Z[std::size_t(j) * n + i] != 0.0;
    if (!nonzero) continue;
    c.z_rows.push_back(i);
    for (int j = 0; j < r; ++j) c.z.push_back(Z[std::size_t(j) * n + i]);
  }
  Eigen::MatrixXd Sm = Eigen::MatrixXd::Identity(r, r);
  c.c.assign(std::size_t(r), 0.0);
  for (int j = 0; j < r; ++j) {
    L.project(Z.data() + std::size_t(j) * n, c.c.data());
    for (int i = 0; i < r; ++i) Sm(i, j) -= c.gamma_of_A * c.c[std::size_t(i)];
  }
  c.s_lu.compute(Sm);
  c.d.resize(r);
  c.current = true;
  return 0;
}

int solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, realtype tol) {
  Content& c = content(S);
  int flag = SUNLinSolSolve(c.inner.get(), A, x, b, tol);
  if (flag != 0 || c.L == nullptr || c.L->rank == 0) return c.last_flag = flag;
  if (!c.current && (flag = update_factors(c, A)) != 0) return c.last_flag = flag;
  const int r = c.L->rank;
  double* xd = N_VGetArrayPointer(x);
  c.L->project(xd, c.c.data());  // Wᵀ x₀
  for (int j = 0; j < r; ++j) c.d[j] = c.gamma_of_A * c.c[std::size_t(j)];
  c.d = c.s_lu.solve(c.d).eval();
  for (std::size_t k = 0; k < c.z_rows.size(); ++k) {
    const double* zk = c.z.data() + k * std::size_t(r);
    double s = 0.0;
    for (int j = 0; j < r; ++j) s += zk[j] * c.d[j];
    xd[c.z_rows[k]] += s;
  }
  return c.last_flag = 0;
}

sunindextype last_flag(SUNLinearSolver S) { return content(S).last_flag; }

int free_solver(SUNLinearSolver S) {
  if (!S) return 0;
  delete static_cast<Content*>(S->content);
  S->content = nullptr;
  SUNLinSolFreeEmpty(S);
  return 0;
}

}  // namespace

SUNLinearSolver make_low_rank_update_solver(SUNContext context, SUNLinearSolver inner,
                                            const system::LowRankOperator* low_rank, std::function<double()> gamma,
                                            N_Vector template_vector) {
  LinearSolverPtr owned(inner);
  SUNLinearSolver S = SUNLinSolNewEmpty(context);
  if (!S) return nullptr;
  auto* c = new (std::nothrow) Content{};
  if (!c) {
    SUNLinSolFreeEmpty(S);
    return nullptr;
  }
  c->inner = std::move(owned);
  c->L = low_rank;
  c->gamma = std::move(gamma);
  c->rhs.reset(N_VClone(template_vector));
  c->solution.reset(N_VClone(template_vector));
  S->content = c;
  if (!c->rhs || !c->solution) {
    free_solver(S);
    return nullptr;
  }
  S->ops->gettype = get_type;
  S->ops->getid = get_id;
  S->ops->initialize = initialize;
  S->ops->setup = setup;
  S->ops->solve = solve;
  S->ops->lastflag = last_flag;
  S->ops->free = free_solver;
  return S;
}

void low_rank_changed(SUNLinearSolver S) { content(S).current = false; }

}  // namespace wtsim::solver::detail
