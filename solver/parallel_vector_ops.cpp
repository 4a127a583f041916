#include "solver/parallel_vector_ops.hpp"

#include <algorithm>
#include <cmath>

#include <nvector/nvector_serial.h>

#include "model/core/simd_clones.hpp"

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

// z = Σ_i c_i x_i over [s, e) for at most max_terms terms, in tiles of 16 entries whose partial
// sums stay in registers across all the terms (the tile is read from every x_i before z is
// written, so z may alias any x_i). Per entry the sum is c_0 x_0 + c_1 x_1 + … left to right,
// the serial order: the AVX2 clone and the generic copy round identically. The tile is written
// with GCC vector types (element-wise IEEE operations, 2 SSE2 or 1 AVX register each): left to
// itself the vectoriser would vectorise across the terms with gathers instead.
// (core::Vec4: element-wise IEEE operations on 4 doubles.)
constexpr int max_terms = 32;
using core::at4;
using core::Vec4;

WTSIM_AVX2_CLONES
void linear_combination_range(int nvec, const realtype* c, const realtype* const* x, realtype* zd, sunindextype s, sunindextype e) {
  constexpr sunindextype tile = 16;
  sunindextype j = s;
  for (; j + tile <= e; j += tile) {
    const Vec4 c0 = {c[0], c[0], c[0], c[0]};
    const realtype* x0 = x[0] + j;
    Vec4 a0 = c0 * at4(x0), a1 = c0 * at4(x0 + 4), a2 = c0 * at4(x0 + 8), a3 = c0 * at4(x0 + 12);
    for (int i = 1; i < nvec; ++i) {
      const Vec4 ci = {c[i], c[i], c[i], c[i]};
      const realtype* xi = x[i] + j;
      a0 += ci * at4(xi);
      a1 += ci * at4(xi + 4);
      a2 += ci * at4(xi + 8);
      a3 += ci * at4(xi + 12);
    }
    at4(zd + j) = a0;
    at4(zd + j + 4) = a1;
    at4(zd + j + 8) = a2;
    at4(zd + j + 12) = a3;
  }
  for (; j < e; ++j) {
    realtype acc = c[0] * x[0][j];
    for (int i = 1; i < nvec; ++i) acc += c[i] * x[i][j];
    zd[j] = acc;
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
  // terms in chunks of max_terms; a later chunk starts from 1·z (exact), which continues the
  // same left-to-right sum
  const realtype* x[max_terms];
  realtype coef[max_terms];
  for (int first = 0; first < nvec;) {
    int n = 0;
    if (first > 0) {
      x[0] = zd;
      coef[0] = 1.0;
      n = 1;
    }
    for (; n < max_terms && first < nvec; ++n, ++first) {
      x[n] = data(X[first]);
      coef[n] = c[first];
    }
    for_halves(length(z), [&](sunindextype s, sunindextype e) { linear_combination_range(n, coef, x, zd, s, e); });
  }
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
