#include "model/system/static_equilibrium_solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <stdexcept>

#include <Eigen/Core>

#include "model/system/row_compressed_operator.hpp"

namespace wtsim::system {
namespace {

using Vector = Eigen::VectorXd;

class Residual {
 public:
  Residual(FirstOrderSystem& s, double t0, const std::vector<PositionVelocityPair>& pairs, std::vector<double>& y)
      : s_(s), J_(RowCompressedOperator::from_csc(s.compressed_implicit_operator())), t0_(t0), pairs_(pairs), y_(y), ydot_(y.size()),
        fe_(y.size()) {}
  /// y ← the state with the unknowns x
  void set(const Vector& x) {
    for (std::size_t i = 0; i < pairs_.size(); ++i) y_[pairs_[i].position] = x[Eigen::Index(i)];
  }
  /// R(x): accelerations at positions x, velocities zero.
  Vector operator()(const Vector& x) {
    set(x);
    J_.apply_rows(0, std::int64_t(ydot_.size()), y_.data(), ydot_.data(), true);
    s_.add_structured_product(0, std::int64_t(ydot_.size()), y_.data(), ydot_.data());
    std::fill(fe_.begin(), fe_.end(), 0.0);
    s_.explicit_rhs(t0_, y_.data(), fe_.data());
    Vector r(Eigen::Index(pairs_.size()));
    for (std::size_t i = 0; i < pairs_.size(); ++i) r[Eigen::Index(i)] = ydot_[pairs_[i].velocity] + fe_[pairs_[i].velocity];
    ++evaluations;
    return r;
  }
  long evaluations = 0;

 private:
  FirstOrderSystem& s_;
  RowCompressedOperator J_;  // J's compressed part (+ the model's structured part)
  double t0_;
  const std::vector<PositionVelocityPair>& pairs_;
  std::vector<double>& y_;
  std::vector<double> ydot_, fe_;
};

/// Restarted GMRES for A z = b with A given as a function (right preconditioning is folded
/// into A by the caller). Returns z; `relative_tolerance` on ‖b − A z‖ / ‖b‖.
template <typename Apply>
Vector gmres(Apply&& A, const Vector& b, int m, int max_iterations, double relative_tolerance) {
  const Eigen::Index n = b.size();
  Vector z = Vector::Zero(n);
  const double b_norm = b.norm();
  if (b_norm == 0.0) return z;
  int iterations = 0;
  while (iterations < max_iterations) {
    Vector r = b - (z.isZero() ? Vector::Zero(n) : A(z));
    double beta = r.norm();
    if (beta <= relative_tolerance * b_norm) break;
    Eigen::MatrixXd V(n, m + 1);
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(m + 1, m);
    Vector cs = Vector::Zero(m), sn = Vector::Zero(m), g = Vector::Zero(m + 1);
    V.col(0) = r / beta;
    g[0] = beta;
    int k = 0;
    for (; k < m && iterations < max_iterations; ++k, ++iterations) {
      Vector w = A(Vector(V.col(k)));
      for (int i = 0; i <= k; ++i) {  // modified Gram–Schmidt
        H(i, k) = w.dot(V.col(i));
        w -= H(i, k) * V.col(i);
      }
      H(k + 1, k) = w.norm();
      if (H(k + 1, k) > 0.0) V.col(k + 1) = w / H(k + 1, k);
      for (int i = 0; i < k; ++i) {  // previous Givens rotations
        const double t = cs[i] * H(i, k) + sn[i] * H(i + 1, k);
        H(i + 1, k) = -sn[i] * H(i, k) + cs[i] * H(i + 1, k);
        H(i, k) = t;
      }
      const double d = std::hypot(H(k, k), H(k + 1, k));
      cs[k] = d > 0 ? H(k, k) / d : 1.0;
      sn[k] = d > 0 ? H(k + 1, k) / d : 0.0;
      H(k, k) = d;
      H(k + 1, k) = 0.0;
      g[k + 1] = -sn[k] * g[k];
      g[k] = cs[k] * g[k];
      if (std::abs(g[k + 1]) <= relative_tolerance * b_norm || H(k, k) == 0.0) {
        ++k;
        ++iterations;
        break;
      }
    }
    // back substitution on the k × k upper triangle
    Vector c = g.head(k);
    for (int i = k - 1; i >= 0; --i) {
      for (int j = i + 1; j < k; ++j) c[i] -= H(i, j) * c[j];
      c[i] = H(i, i) != 0.0 ? c[i] / H(i, i) : 0.0;
    }
    z += V.leftCols(k) * c;
    if (std::abs(g[k]) <= relative_tolerance * b_norm) break;
  }
  return z;
}

}  // namespace

std::string StaticSolveReport::summary() const {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s after %d Newton iterations, %ld residual evaluations, residual %.3g m (from %.3g m), %d "
                "unstiffened coordinates held", converged ? "converged" : "NOT converged", newton_iterations,
                residual_evaluations, final_residual, initial_residual, held_coordinates);
  return note.empty() ? std::string(buf) : std::string(buf) + "; " + note;
}

StaticSolveReport solve_static_equilibrium(FirstOrderSystem& system, double t0, const std::vector<PositionVelocityPair>& pairs,
                                           const std::vector<double>& stiffness_diagonal, std::vector<double>& y,
                                           const StaticSolveOptions& options, StaticPreconditioner* preconditioner) {
  if (stiffness_diagonal.size() != pairs.size())
    throw std::invalid_argument("static equilibrium: one diagonal entry per position is needed");
  const Eigen::Index n = Eigen::Index(pairs.size());
  // Preconditioner: 1/diag, signed (a negative moving-frame stiffness keeps its sign, so the
  // preconditioned Jacobian stays ≈ −I); zero or non-finite entries get the median |stiffness|.
  std::vector<double> positive;
  for (double d : stiffness_diagonal)
    if (d != 0.0 && std::isfinite(d)) positive.push_back(std::abs(d));
  if (positive.empty()) throw std::invalid_argument("static equilibrium: no stiffness at all");
  std::nth_element(positive.begin(), positive.begin() + long(positive.size() / 2), positive.end());
  const double floor = positive[positive.size() / 2];
  Vector inv_diag(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double d = stiffness_diagonal[std::size_t(i)];
    inv_diag[i] = 1.0 / (d != 0.0 && std::isfinite(d) ? d : floor);
  }
  Residual R(system, t0, pairs, y);
  Vector x(n);
  for (Eigen::Index i = 0; i < n; ++i) x[i] = y[pairs[std::size_t(i)].position];
  Vector r = R(x);
  auto measure = [&](const Vector& res) { return (res.cwiseProduct(inv_diag)).lpNorm<Eigen::Infinity>(); };
  StaticSolveReport report;
  report.initial_residual = report.final_residual = measure(r);
  for (int it = 0; it < options.max_newton_iterations; ++it) {
    if (report.final_residual <= options.displacement_tolerance) {
      report.converged = true;
      break;
    }
    report.newton_iterations = it + 1;
    if (preconditioner) {
      R.set(x);
      preconditioner->update(t0, y);
    }
    // Δx = P z with P = D⁻¹ (diagonal) or the caller's approximate inverse of J_R
    auto precondition = [&](const Vector& z) {
      if (!preconditioner) return Vector(z.cwiseProduct(inv_diag));
      Vector dx(n);
      preconditioner->solve(z.data(), dx.data());
      return dx;
    };
    // J_R (P z) ≈ (R(x + h P z) − R(x)) / h;  solve (J_R + λ D) Δx = −R.
    const double x_scale = std::max(x.lpNorm<Eigen::Infinity>(), 1e-6);
    auto apply = [&](const Vector& z) {
      const Vector dx = precondition(z);
      const double dn = dx.lpNorm<Eigen::Infinity>();
      if (dn == 0.0) return Vector(Vector::Zero(n));
      const double h = 1e-7 * x_scale / dn;
      // + λ D Δx (Levenberg–Marquardt; = λ z with the diagonal P): bounds the step along
      // directions the forces do not fix (e.g. a longitudinal drift rate and a spin rate of a
      // free wheelset act alike)
      const Vector shift = preconditioner ? Vector(dx.cwiseQuotient(inv_diag)) : z;
      return Vector((R(x + h * dx) - r) / h + options.regularisation * shift);
    };
    const Vector z = gmres(apply, Vector(-r), options.krylov_dimension, options.max_krylov_iterations,
                           options.krylov_tolerance);
    const Vector dx = precondition(z);
    if (preconditioner && !dx.allFinite()) {  // a bad approximate inverse: this step again, diagonally
      preconditioner = nullptr;
      --it;
      continue;
    }
    if (std::getenv("WTSIM_DEBUG_STATIC")) {
      Eigen::Index imax;
      dx.cwiseAbs().maxCoeff(&imax);
      Eigen::Index rmax;
      r.cwiseProduct(inv_diag).cwiseAbs().maxCoeff(&rmax);
      std::fprintf(stderr, "static: it %d residual %.3e (at %s) step max %.3e at %s, evals %ld\n", it,
                   report.final_residual, system.state_name(pairs[std::size_t(rmax)].position).c_str(), dx[imax],
                   system.state_name(pairs[std::size_t(imax)].position).c_str(), R.evaluations);
    }
    // backtracking on the preconditioned residual
    double step = 1.0;
    const double before = report.final_residual;
    for (int ls = 0; ls < 12; ++ls, step *= 0.5) {
      const Vector trial = x + step * dx;
      Vector rt;
      try {
        rt = R(trial);
      } catch (const RecoverableError&) {  // e.g. outside the contact table: shorter step
        continue;
      }
      const double m = measure(rt);
      if (m < before || ls == 11) {
        x = trial;
        r = rt;
        report.final_residual = m;
        break;
      }
    }
  }
  if (report.final_residual <= options.displacement_tolerance) report.converged = true;
  R(x);  // leave y at the solution
  report.residual_evaluations = R.evaluations;
  return report;
}

}  // namespace wtsim::system
