#include "solver/block_klu_solver.hpp"

#include <klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <memory>
#include <new>
#include <vector>

#include "solver/diagonal_blocks.hpp"

namespace wtsim::solver::detail {
namespace {

// Below this reciprocal condition estimate the pivot order of the first factorisation is no
// longer trusted and the block is factorised anew (the threshold SUNDIALS' KLU module uses).
constexpr double refactor_rcond_limit = 1e-12;

// One diagonal block of A = I − γJ, solved through the Schur complement on its velocity-like
// unknowns. In a second-order system written in first order, every position row reads
// a_pp x_p + a_pv v_{π(p)} = b_p (ẋ = v: a_pp = 1, a_pv = −γ; rows with a diagonal only count
// too), so x_p = (b_p − a_pv v_π) / a_pp and the velocity rows leave
//   S v = b_V − A_VP w,  S = A_VV − A_VP R,  w_p = b_p / a_pp,  R_{p,π(p)} = a_pv / a_pp,
// a system of half the size (S = I + γD + γ²K for the modal blocks) whose LU has about a quarter
// of the fill of the full block's (the harmonics' blocks are nearly dense). The product A_VP w
// costs back part of that: measured, the solves take ~10 % less time on discrete support and
// the KLU part falls from ~50 % to ~30 % of a continuous-support run.
struct Block {
  // positions: global row, index of a_pp and of a_pv in A's data (−1: diagonal only), partner's
  // velocity number
  std::vector<std::int64_t> position, position_diagonal, position_partner_value;
  std::vector<int> position_partner;
  std::vector<std::int64_t> velocity;  // global rows of the velocity unknowns
  // A_VP by velocity rows (CSR: the solve accumulates each r_v in a register): row pointers,
  // position number and index in A's data of each entry
  std::vector<std::int64_t> avp_row_ptr;
  std::vector<int> avp_position;
  std::vector<std::int64_t> avp_source;
  // S in CSC over the velocity numbers and the recipe for its values:
  //   S[t] = Σ A[direct] − Σ A[avp] · R_p   (t = target index in S's values)
  std::vector<SuiteSparse_long> col_ptr, row_index;
  std::vector<double> values;
  std::vector<int> direct_target, coupled_target, coupled_position;
  std::vector<std::int64_t> direct_source, coupled_source;
  // per setup
  std::vector<double> inverse_diagonal, ratio, avp_value;
  // per solve
  std::vector<double> w, r;
  klu_l_common common{};
  klu_l_symbolic* symbolic = nullptr;
  klu_l_numeric* numeric = nullptr;

  ~Block() {
    if (numeric) klu_l_free_numeric(&numeric, &common);
    if (symbolic) klu_l_free_symbolic(&symbolic, &common);
  }
  int factor(const double* a) {
    for (std::size_t p = 0; p < position.size(); ++p) {
      const double d = a[position_diagonal[p]];
      if (d == 0.0) return 1;  // not a position row for this γ: recoverable (SUNDIALS retries)
      inverse_diagonal[p] = 1.0 / d;
      ratio[p] = position_partner_value[p] >= 0 ? a[position_partner_value[p]] / d : 0.0;
    }
    for (std::size_t k = 0; k < avp_source.size(); ++k) avp_value[k] = a[avp_source[k]];
    std::fill(values.begin(), values.end(), 0.0);
    for (std::size_t k = 0; k < direct_source.size(); ++k) values[std::size_t(direct_target[k])] += a[direct_source[k]];
    for (std::size_t k = 0; k < coupled_source.size(); ++k)
      values[std::size_t(coupled_target[k])] -= a[coupled_source[k]] * ratio[std::size_t(coupled_position[k])];
    if (velocity.empty()) return 0;
    if (numeric && klu_l_refactor(col_ptr.data(), row_index.data(), values.data(), symbolic, numeric, &common) == 1 &&
        klu_l_rcond(symbolic, numeric, &common) == 1 && common.rcond >= refactor_rcond_limit)
      return 0;
    if (numeric) klu_l_free_numeric(&numeric, &common);
    numeric = klu_l_factor(col_ptr.data(), row_index.data(), values.data(), symbolic, &common);
    return numeric ? 0 : 1;  // > 0: recoverable for SUNDIALS (singular for this γ)
  }
  // x = A⁻¹ b on this block's rows (x and b may be the same array)
  int solve(const double* b, double* x) {
    for (std::size_t p = 0; p < position.size(); ++p) w[p] = b[position[p]] * inverse_diagonal[p];
    for (std::size_t v = 0; v < velocity.size(); ++v) {
      double rv = b[velocity[v]];
      for (std::int64_t k = avp_row_ptr[v]; k < avp_row_ptr[v + 1]; ++k)
        rv -= avp_value[std::size_t(k)] * w[std::size_t(avp_position[std::size_t(k)])];
      r[v] = rv;
    }
    if (!velocity.empty() && klu_l_solve(symbolic, numeric, std::int64_t(velocity.size()), 1, r.data(), &common) != 1)
      return 1;
    for (std::size_t v = 0; v < velocity.size(); ++v) x[velocity[v]] = r[v];
    for (std::size_t p = 0; p < position.size(); ++p)
      x[position[p]] = w[p] - (position_partner[p] >= 0 ? ratio[p] * r[std::size_t(position_partner[p])] : 0.0);
    return 0;
  }
};

struct Content {
  core::ForkJoin* fork_join = nullptr;
  std::vector<std::unique_ptr<Block>> blocks;
  std::array<std::vector<int>, 2> side;
  sunindextype last_flag = 0;
};

Content& content(SUNLinearSolver S) { return *static_cast<Content*>(S->content); }

// Splits each diagonal block into positions and velocities (first setup; the pattern is fixed):
// a row is a position if besides its diagonal it has at most one entry, in a column that is not a
// position already (rows in index order, so a sleeper's displacement row claims its velocity
// before the velocity row, with two entries too, could claim the displacement).
int analyse(Content& c, SUNMatrix A) {
  const sunindextype n = SUNSparseMatrix_Columns(A);
  const sunindextype* colptr = SUNSparseMatrix_IndexPointers(A);
  const sunindextype* rowidx = SUNSparseMatrix_IndexValues(A);
  // row-wise view of the pattern: entries per row (column, index into the data)
  std::vector<std::int64_t> row_count(std::size_t(n), 0), diagonal(std::size_t(n), -1), other_col(std::size_t(n), -1),
      other_src(std::size_t(n), -1);
  for (sunindextype col = 0; col < n; ++col)
    for (sunindextype k = colptr[col]; k < colptr[col + 1]; ++k) {
      const auto row = std::size_t(rowidx[k]);
      ++row_count[row];
      if (sunindextype(row) == col)
        diagonal[row] = k;
      else
        other_col[row] = col, other_src[row] = k;
    }
  std::vector<signed char> kind(std::size_t(n), 0);  // 1 position, 2 velocity (claimed), 0 velocity
  for (sunindextype i = 0; i < n; ++i) {
    const auto u = std::size_t(i);
    if (diagonal[u] < 0 || kind[u] != 0) continue;
    if (row_count[u] == 1) {
      kind[u] = 1;
    } else if (row_count[u] == 2 && kind[std::size_t(other_col[u])] != 1) {
      kind[u] = 1;
      kind[std::size_t(other_col[u])] = 2;
    }
  }
  const DiagonalBlocks found = find_diagonal_blocks(n, colptr, rowidx);
  c.side = found.side;
  std::vector<int> number(std::size_t(n), -1);  // position or velocity number within its block
  for (std::size_t b = 0; b < found.begin.size(); ++b) {
    auto blk = std::make_unique<Block>();
    for (std::int64_t i = found.begin[b]; i < found.end[b]; ++i) {
      auto& list = kind[std::size_t(i)] == 1 ? blk->position : blk->velocity;
      number[std::size_t(i)] = int(list.size());
      list.push_back(i);
    }
    for (std::int64_t p : blk->position) {
      blk->position_diagonal.push_back(diagonal[std::size_t(p)]);
      const bool paired = row_count[std::size_t(p)] == 2;
      blk->position_partner_value.push_back(paired ? other_src[std::size_t(p)] : -1);
      blk->position_partner.push_back(paired ? number[std::size_t(other_col[std::size_t(p)])] : -1);
    }
    // S's entries, column by column over the velocity numbers: A_VV directly, A_VP through the
    // position's partner column
    const std::size_t nv = blk->velocity.size();
    std::vector<std::vector<std::pair<int, int>>> entries(nv);  // per S column: (S row, recipe id)
    std::vector<std::vector<std::pair<int, std::int64_t>>> avp(nv);  // per velocity row: (position, source)
    std::vector<std::int64_t> recipe_source;
    std::vector<int> recipe_position;  // −1: direct
    for (std::int64_t col = found.begin[b]; col < found.end[b]; ++col) {
      const bool col_is_position = kind[std::size_t(col)] == 1;
      const int cn = number[std::size_t(col)];
      for (sunindextype k = colptr[col]; k < colptr[col + 1]; ++k) {
        const auto row = std::size_t(rowidx[k]);
        if (kind[row] == 1) continue;  // position rows are eliminated
        const int rn = number[row];
        if (!col_is_position) {
          entries[std::size_t(cn)].push_back({rn, int(recipe_source.size())});
          recipe_source.push_back(k), recipe_position.push_back(-1);
          continue;
        }
        avp[std::size_t(rn)].push_back({cn, k});
        const int partner = blk->position_partner[std::size_t(cn)];
        if (partner < 0) continue;
        entries[std::size_t(partner)].push_back({rn, int(recipe_source.size())});
        recipe_source.push_back(k), recipe_position.push_back(cn);
      }
    }
    blk->avp_row_ptr.push_back(0);
    for (const auto& row : avp) {
      for (const auto& [position, source] : row) blk->avp_position.push_back(position), blk->avp_source.push_back(source);
      blk->avp_row_ptr.push_back(std::int64_t(blk->avp_source.size()));
    }
    blk->col_ptr.push_back(0);
    for (std::size_t col = 0; col < nv; ++col) {
      auto& e = entries[col];
      std::stable_sort(e.begin(), e.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
      for (std::size_t k = 0; k < e.size(); ++k) {
        if (k == 0 || e[k].first != e[k - 1].first) blk->row_index.push_back(e[k].first);
        const int target = int(blk->row_index.size()) - 1;
        const auto id = std::size_t(e[k].second);
        if (recipe_position[id] < 0)
          blk->direct_target.push_back(target), blk->direct_source.push_back(recipe_source[id]);
        else
          blk->coupled_target.push_back(target), blk->coupled_source.push_back(recipe_source[id]),
              blk->coupled_position.push_back(recipe_position[id]);
      }
      blk->col_ptr.push_back(SuiteSparse_long(blk->row_index.size()));
    }
    blk->values.assign(blk->row_index.size(), 0.0);
    blk->inverse_diagonal.assign(blk->position.size(), 0.0);
    blk->ratio.assign(blk->position.size(), 0.0);
    blk->avp_value.assign(blk->avp_source.size(), 0.0);
    blk->w.assign(blk->position.size(), 0.0);
    blk->r.assign(nv, 0.0);
    if (klu_l_defaults(&blk->common) != 1) return -1;
    // No block-triangular pre-ordering: a rail block falls apart into one small strongly
    // connected piece per harmonic, and KLU's per-piece bookkeeping in the solve cost more than
    // the arithmetic (measured on the full blocks: 30 % less solve time without it, same
    // results); AMD on the whole block keeps the fill inside the pieces anyway.
    blk->common.btf = 0;
    if (nv > 0) {
      blk->symbolic = klu_l_analyze(std::int64_t(nv), blk->col_ptr.data(), blk->row_index.data(), &blk->common);
      if (!blk->symbolic) return -1;
    }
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
  core::run_pair(c.fork_join, [&] { run_side(0); }, [&] { run_side(1); });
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
  return c.last_flag = for_each_block(c, [&](Block& b) { return b.factor(data); });
}

int solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, realtype) {
  Content& c = content(S);
  double* xd = N_VGetArrayPointer(x);
  const double* bd = N_VGetArrayPointer(b);
  return c.last_flag = for_each_block(c, [&](Block& blk) { return blk.solve(bd, xd); });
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
