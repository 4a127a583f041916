#pragma once
/// Compressed sparse column matrix with a fixed pattern: the format in which the model hands
/// its linear, constant implicit operator to the solver layer (DESIGN.md §4).
#include <cstddef>
#include <vector>

namespace wtsim::system {

struct Triplet {
  int row;
  int col;
  double value;
};

struct CscMatrix {
  int rows = 0;
  int cols = 0;
  std::vector<int> col_ptr;    ///< length cols+1
  std::vector<int> row_index;  ///< length nnz, sorted within each column
  std::vector<double> values;  ///< length nnz

  [[nodiscard]] std::size_t nnz() const { return values.size(); }
  /// y += A x  (x length cols, y length rows)
  void multiply_add(const double* x, double* y) const;
  /// y += A(:, c0:c1) x(c0:c1): the product restricted to the columns [c0, c1)
  void multiply_add_columns(int c0, int c1, const double* x, double* y) const;
  /// Value at (row, col), 0 if not stored.
  [[nodiscard]] double coeff(int row, int col) const;
};

/// Builds a CSC matrix from triplets; duplicates are summed. With `with_diagonal` every
/// diagonal entry is stored (possibly 0) so that the solver can form M - gamma*J in place.
CscMatrix csc_from_triplets(int rows, int cols, std::vector<Triplet> triplets, bool with_diagonal);

}  // namespace wtsim::system
