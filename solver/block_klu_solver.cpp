#include "solver/block_klu_solver.hpp"

#include <klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <cstring>
#include <memory>
#include <new>
#include <vector>

#include "solver/diagonal_blocks.hpp"

namespace wtsim::solver::detail {
namespace {

// Below this reciprocal condition estimate the pivot order of the first factorisation is no
// longer trusted and the block is factorised anew (the threshold SUNDIALS' KLU module uses).
constexpr double refactor_rcond_limit = 1e-12;

struct Block {
  std::int64_t begin = 0, size = 0;
  std::vector<SuiteSparse_long> col_ptr, row_index;  // local CSC pattern
  std::vector<double> values;
  std::vector<std::int64_t> source;  // index of each local value in the full matrix
  klu_l_common common{};
  klu_l_symbolic* symbolic = nullptr;
  klu_l_numeric* numeric = nullptr;

  ~Block() {
    if (numeric) klu_l_free_numeric(&numeric, &common);
    if (symbolic) klu_l_free_symbolic(&symbolic, &common);
  }
  int factor() {
    if (numeric && klu_l_refactor(col_ptr.data(), row_index.data(), values.data(), symbolic, numeric, &common) == 1 &&
        klu_l_rcond(symbolic, numeric, &common) == 1 && common.rcond >= refactor_rcond_limit)
      return 0;
    if (numeric) klu_l_free_numeric(&numeric, &common);
    numeric = klu_l_factor(col_ptr.data(), row_index.data(), values.data(), symbolic, &common);
    return numeric ? 0 : 1;  // > 0: recoverable for SUNDIALS (singular for this γ)
  }
  int solve(double* x) { return klu_l_solve(symbolic, numeric, size, 1, x, &common) == 1 ? 0 : 1; }
};

struct Content {
  core::ForkJoin* fork_join = nullptr;
  std::vector<std::unique_ptr<Block>> blocks;
  std::array<std::vector<int>, 2> side;
  sunindextype last_flag = 0;
};

Content& content(SUNLinearSolver S) { return *static_cast<Content*>(S->content); }

// Pattern of each diagonal block (first setup): local CSC with rows relative to the block.
int analyse(Content& c, SUNMatrix A) {
  const sunindextype n = SUNSparseMatrix_Columns(A);
  const sunindextype* colptr = SUNSparseMatrix_IndexPointers(A);
  const sunindextype* rowidx = SUNSparseMatrix_IndexValues(A);
  const DiagonalBlocks found = find_diagonal_blocks(n, colptr, rowidx);
  c.side = found.side;
  for (std::size_t b = 0; b < found.begin.size(); ++b) {
    auto blk = std::make_unique<Block>();
    blk->begin = found.begin[b];
    blk->size = found.end[b] - found.begin[b];
    blk->col_ptr.push_back(0);
    for (sunindextype col = found.begin[b]; col < found.end[b]; ++col) {
      for (sunindextype k = colptr[col]; k < colptr[col + 1]; ++k) {
        blk->row_index.push_back(rowidx[k] - blk->begin);
        blk->source.push_back(k);
      }
      blk->col_ptr.push_back(SuiteSparse_long(blk->row_index.size()));
    }
    blk->values.resize(blk->source.size());
    if (klu_l_defaults(&blk->common) != 1) return -1;
    // No block-triangular pre-ordering: a rail block falls apart into one small strongly
    // connected piece per harmonic (~4 × 7 unknowns), and KLU's per-piece bookkeeping in the
    // solve cost more than the arithmetic (measured: the solves take 30 % less time without it,
    // same results); AMD on the whole block keeps the fill inside the pieces anyway.
    blk->common.btf = 0;
    blk->symbolic = klu_l_analyze(blk->size, blk->col_ptr.data(), blk->row_index.data(), &blk->common);
    if (!blk->symbolic) return -1;
    c.blocks.push_back(std::move(blk));
  }
  return 0;
}

template <class PerBlock>
int for_each_block(Content& c, const PerBlock& per_block) {
  int flags[2] = {0, 0};
  auto run_side = [&](int s) {
    for (int b : c.side[std::size_t(s)]) {
      const int f = per_block(*c.blocks[std::size_t(b)]);
      if (f != 0 && flags[s] == 0) flags[s] = f;
    }
  };
  if (c.fork_join)
    c.fork_join->run([&] { run_side(0); }, [&] { run_side(1); });
  else
    run_side(0), run_side(1);
  return flags[0] != 0 ? flags[0] : flags[1];
}

SUNLinearSolver_Type get_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID get_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int initialize(SUNLinearSolver S) {
  content(S).last_flag = 0;
  return 0;
}

int setup(SUNLinearSolver S, SUNMatrix A) {
  Content& c = content(S);
  if (SUNMatGetID(A) != SUNMATRIX_SPARSE || SUNSparseMatrix_SparseType(A) != CSC_MAT) return c.last_flag = -1;
  if (c.blocks.empty() && analyse(c, A) != 0) return c.last_flag = -1;
  const double* data = SUNSparseMatrix_Data(A);
  return c.last_flag = for_each_block(c, [&](Block& b) {
    for (std::size_t k = 0; k < b.values.size(); ++k) b.values[k] = data[b.source[k]];
    return b.factor();
  });
}

int solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, realtype) {
  Content& c = content(S);
  double* xd = N_VGetArrayPointer(x);
  const double* bd = N_VGetArrayPointer(b);
  return c.last_flag = for_each_block(c, [&](Block& blk) {
    if (xd != bd) std::memcpy(xd + blk.begin, bd + blk.begin, std::size_t(blk.size) * sizeof(double));
    return blk.solve(xd + blk.begin);
  });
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

SUNLinearSolver make_block_klu_solver(SUNContext context, core::ForkJoin* fork_join) {
  SUNLinearSolver S = SUNLinSolNewEmpty(context);
  if (!S) return nullptr;
  S->content = new (std::nothrow) Content{};
  if (!S->content) {
    SUNLinSolFreeEmpty(S);
    return nullptr;
  }
  content(S).fork_join = (fork_join != nullptr && fork_join->threads() > 1) ? fork_join : nullptr;
  S->ops->gettype = get_type;
  S->ops->getid = get_id;
  S->ops->initialize = initialize;
  S->ops->setup = setup;
  S->ops->solve = solve;
  S->ops->lastflag = last_flag;
  S->ops->free = free_solver;
  return S;
}

}  // namespace wtsim::solver::detail
