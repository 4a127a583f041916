#include "solver/parallel_vector_ops.hpp"

#include <algorithm>
#include <cmath>

#include <nvector/nvector_serial.h>

namespace wtsim::solver::detail {
namespace {

thread_local core::ForkJoin* executor = nullptr;

// Below this length a fork (~0.2 µs) costs more than half of the operation saves.
constexpr sunindextype split_length = 4096;

// The split index depends on n only (not on the thread count): see the header.
sunindextype split_point(sunindextype n) { return n >= split_length ? (n / 2) & ~sunindextype(7) : n; }

// Runs body(begin, end) on [0, mid) and [mid, n).
template <class Body>
void for_halves(sunindextype n, const Body& body) {
  const sunindextype mid = split_point(n);
  if (mid == n)
    body(sunindextype(0), n);
  else
    core::run_pair(executor, [&] { body(sunindextype(0), mid); }, [&] { body(mid, n); });
}

// Σ term(i) over [0, n), the halves' sums (each with four interleaved partial sums) added last.
template <class Term>
realtype reduce_sum(sunindextype n, const Term& term) {
  realtype half_sum[2] = {0.0, 0.0};
  const sunindextype mid = split_point(n);
  auto sum_range = [&](sunindextype b, sunindextype e) {
    realtype s[4] = {0.0, 0.0, 0.0, 0.0};
    sunindextype i = b;
    for (; i + 4 <= e; i += 4) {
      s[0] += term(i);
      s[1] += term(i + 1);
      s[2] += term(i + 2);
      s[3] += term(i + 3);
    }
    for (; i < e; ++i) s[0] += term(i);
    half_sum[b == 0 ? 0 : 1] = (s[0] + s[1]) + (s[2] + s[3]);
  };
  if (mid == n)
    sum_range(0, n);
  else
    core::run_pair(executor, [&] { sum_range(0, mid); }, [&] { sum_range(mid, n); });
  return half_sum[0] + half_sum[1];
}

inline realtype* data(N_Vector v) { return NV_DATA_S(v); }
inline sunindextype length(N_Vector v) { return NV_LENGTH_S(v); }

// z_i = f(x_i) and z_i = f(x_i, y_i), split in halves
template <class F>
void elementwise(N_Vector x, N_Vector z, const F& f) {
  const realtype* xd = data(x);
  realtype* zd = data(z);
  for_halves(length(z), [&](sunindextype s, sunindextype e) {
    for (sunindextype i = s; i < e; ++i) zd[i] = f(xd[i]);
  });
}
template <class F>
void elementwise(N_Vector x, N_Vector y, N_Vector z, const F& f) {
  const realtype *xd = data(x), *yd = data(y);
  realtype* zd = data(z);
  for_halves(length(z), [&](sunindextype s, sunindextype e) {
    for (sunindextype i = s; i < e; ++i) zd[i] = f(xd[i], yd[i]);
  });
}

void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  elementwise(x, y, z, [=](realtype u, realtype v) { return a * u + b * v; });
}
void product(N_Vector x, N_Vector y, N_Vector z) {
  elementwise(x, y, z, [](realtype u, realtype v) { return u * v; });
}
void divide(N_Vector x, N_Vector y, N_Vector z) {
  elementwise(x, y, z, [](realtype u, realtype v) { return u / v; });
}
void absolute(N_Vector x, N_Vector z) { elementwise(x, z, [](realtype u) { return std::abs(u); }); }
void inverse(N_Vector x, N_Vector z) { elementwise(x, z, [](realtype u) { return 1.0 / u; }); }
void add_constant(N_Vector x, realtype b, N_Vector z) { elementwise(x, z, [=](realtype u) { return u + b; }); }

void set_constant(realtype c, N_Vector z) {
  realtype* zd = data(z);
  for_halves(length(z), [&](sunindextype s, sunindextype e) { std::fill(zd + s, zd + e, c); });
}

void scale(realtype c, N_Vector x, N_Vector z) {
  if (c == 1.0) {  // the copy SUNDIALS uses everywhere
    const realtype* xd = data(x);
    realtype* zd = data(z);
    if (xd != zd) for_halves(length(z), [&](sunindextype s, sunindextype e) { std::copy(xd + s, xd + e, zd + s); });
    return;
  }
  elementwise(x, z, [=](realtype u) { return c * u; });
}

realtype weighted_square_sum(N_Vector x, N_Vector w) {
  const realtype *xd = data(x), *wd = data(w);
  return reduce_sum(length(x), [&](sunindextype i) {
    const realtype p = xd[i] * wd[i];
    return p * p;
  });
}

realtype dot_product(N_Vector x, N_Vector y) {
  const realtype *xd = data(x), *yd = data(y);
  return reduce_sum(length(x), [&](sunindextype i) { return xd[i] * yd[i]; });
}

void linear_combination_range(int nvec, const realtype* c, N_Vector* X, realtype* zd, sunindextype s, sunindextype e) {
  constexpr sunindextype block = 256;
  realtype acc[block];
  for (sunindextype j0 = s; j0 < e; j0 += block) {
    const sunindextype m = std::min(block, e - j0);
    const realtype* x0 = data(X[0]) + j0;
    for (sunindextype j = 0; j < m; ++j) acc[j] = c[0] * x0[j];
    for (int i = 1; i < nvec; ++i) {
      const realtype ci = c[i];
      const realtype* xi = data(X[i]) + j0;
      for (sunindextype j = 0; j < m; ++j) acc[j] += ci * xi[j];
    }
    std::copy(acc, acc + m, zd + j0);
  }
}

// Y_i = a_i x + Y_i (or Z_i = a_i x + Y_i): the dense-output and predictor updates.
int scale_add_multi(int nvec, realtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  if (nvec < 1) return -1;
  const realtype* xd = data(x);
  for_halves(length(x), [&](sunindextype s, sunindextype e) {
    for (int k = 0; k < nvec; ++k) {
      const realtype ak = a[k];
      const realtype* yd = data(Y[k]);
      realtype* zd = data(Z[k]);
      for (sunindextype i = s; i < e; ++i) zd[i] = ak * xd[i] + yd[i];
    }
  });
  return 0;
}

}  // namespace

int blocked_linear_combination(int nvec, realtype* c, N_Vector* X, N_Vector z) {
  if (nvec < 1) return -1;
  realtype* zd = data(z);
  for_halves(length(z), [&](sunindextype s, sunindextype e) { linear_combination_range(nvec, c, X, zd, s, e); });
  return 0;
}

realtype wrms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(weighted_square_sum(x, w) / static_cast<realtype>(length(x)));
}

void install_parallel_vector_ops(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = linear_sum;
  ops->nvconst = set_constant;
  ops->nvscale = scale;
  ops->nvprod = product;
  ops->nvdiv = divide;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = add_constant;
  ops->nvdotprod = dot_product;
  ops->nvwrmsnorm = wrms_norm;
  ops->nvwsqrsumlocal = weighted_square_sum;
  ops->nvlinearcombination = blocked_linear_combination;
  ops->nvscaleaddmulti = scale_add_multi;
}

VectorOpsScope::VectorOpsScope(core::ForkJoin* fork_join) : previous_(executor) {
  executor = (fork_join != nullptr && fork_join->threads() > 1) ? fork_join : nullptr;
}

VectorOpsScope::~VectorOpsScope() { executor = previous_; }

}  // namespace wtsim::solver::detail
