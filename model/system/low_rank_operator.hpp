#pragma once
/// A low-rank linear operator L = U Wᵀ on the state (n × n, rank r ≪ n), with both factors
/// sparse by rows: the form in which a model hands the solver the stiff linearised part of its
/// explicit forces (the contact's normal stiffness and creep damping, contact_linearisation.hpp),
/// so that the IMEX integrator can treat L implicitly — ẏ = (J + L) y + (f_E − L y) — through a
/// low-rank update of its constant factorisation of I − γJ (solver/low_rank_update.hpp).
#include <cstddef>
#include <vector>

namespace wtsim::system {

struct LowRankOperator {
  int rank = 0;
  /// U(u_rows[k], j) = u[k·rank + j]; W(w_rows[k], j) = w[k·rank + j]
  std::vector<std::size_t> u_rows, w_rows;
  std::vector<double> u, w;

  void clear();
  /// Appends one rank-1 block: rows and values of a new column j = rank of U and of W are added
  /// by the caller through add_u / add_w after begin_columns(count).
  void begin_columns(int count);
  /// U(row, rank − count + j) = values[j], j < count (the columns of the last begin_columns)
  void add_u(std::size_t row, const double* values, int count);
  void add_w(std::size_t row, const double* values, int count);
  /// c = Wᵀ y (length rank)
  void project(const double* y, double* c) const;
  /// out += scale · U c
  void add_range(const double* c, double scale, double* out) const;
  /// out += scale · U Wᵀ y (work: rank doubles)
  void apply(const double* y, double scale, double* out, double* work) const;
};

}  // namespace wtsim::system
