#include "solver/erk_tables.hpp"

#include <algorithm>

namespace wtsim::solver {
namespace {

/// Row-major s × s from the rows below the diagonal (row i has i entries).
std::vector<double> lower(int s, std::initializer_list<std::initializer_list<double>> rows) {
  std::vector<double> a(std::size_t(s * s), 0.0);
  int i = 1;
  for (const auto& row : rows) {
    int j = 0;
    for (double v : row) a[std::size_t(i * s + j++)] = v;
    ++i;
  }
  return a;
}

/// A 5(4) pair whose last stage is the solution (FSAL: b = the last row of a, c_s = 1), given
/// by c and the rows of a below the diagonal; the embedded weights d are set by the caller.
ButcherTableau fsal_5_4(const char* name, std::vector<double> c,
                        std::initializer_list<std::initializer_list<double>> rows) {
  ButcherTableau t;
  t.name = name;
  t.stages = int(c.size());
  t.order = 5;
  t.embedded_order = 4;
  t.a = lower(t.stages, rows);
  const auto s = std::size_t(t.stages);
  t.b.assign(t.a.begin() + std::ptrdiff_t((s - 1) * s), t.a.end());
  t.c = std::move(c);
  return t;
}

std::vector<double> minus(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> r(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) r[i] = x[i] - y[i];
  return r;
}

/// Ch. Tsitouras, "Runge–Kutta pairs of order 5(4) satisfying only the first column simplifying
/// assumption", Comput. Math. Appl. 62 (2011) 770–775, Table 1 (16-digit decimals): 7 stages,
/// FSAL (the last row of a is b, c_7 = 1), so 6 evaluations per accepted step like
/// Dormand–Prince, with smaller principal error coefficients. The paper gives the difference
/// b − b̂ (its "b̂" column); the embedded order-4 weights are b minus it.
ButcherTableau tsitouras() {
  ButcherTableau t =
      fsal_5_4("TSITOURAS_7_4_5", {0.0, 0.161, 0.327, 0.9, 0.9800255409045097, 1.0, 1.0},
               {{0.161},
                {-0.008480655492356989, 0.335480655492357},
                {2.897153057105493, -6.359448489975075, 4.3622954328695815},
                {5.325864828439257, -11.748883564062828, 7.4955393428898365, -0.09249506636175525},
                {5.86145544294642, -12.92096931784711, 8.159367898576159, -0.071584973281401, -0.028269050394068383},
                {0.09646076681806523, 0.01, 0.4798896504144996, 1.379008574103742, -3.290069515436081,
                 2.324710524099774}});
  const std::vector<double> b_minus_bhat = {-0.00178001105222577714, -0.0008164344596567469, 0.007880878010261995,
                                            -0.1447110071732629,     0.5823571654525552,     -0.45808210592918697,
                                            1.0 / 66.0};
  t.d = minus(t.b, b_minus_bhat);
  return t;
}

/// P. Bogacki, L. F. Shampine, "An efficient Runge–Kutta (4,5) pair", Comput. Math. Appl. 32
/// (1996) 15–28: 8 stages, FSAL (7 evaluations per accepted step), rational coefficients. The
/// paper controls the step with two order-4 estimates (the second one costs up to three more
/// stages per step and is meant to catch a failed first estimate); ARKODE takes one embedding,
/// so this is the pair with its first (8-stage, FSAL) estimate only.
ButcherTableau bogacki_shampine() {
  ButcherTableau t = fsal_5_4(
      "BOGACKI_SHAMPINE_8_4_5", {0.0, 1.0 / 6, 2.0 / 9, 3.0 / 7, 2.0 / 3, 3.0 / 4, 1.0, 1.0},
      {{1.0 / 6},
       {2.0 / 27, 4.0 / 27},
       {183.0 / 1372, -162.0 / 343, 1053.0 / 1372},
       {68.0 / 297, -4.0 / 11, 42.0 / 143, 1960.0 / 3861},
       {597.0 / 22528, 81.0 / 352, 63099.0 / 585728, 58653.0 / 366080, 4617.0 / 20480},
       {174197.0 / 959244, -30942.0 / 79937, 8152137.0 / 19744439, 666106.0 / 1039181, -29421.0 / 29068,
        482048.0 / 414219},
       {587.0 / 8064, 0.0, 4440339.0 / 15491840, 24353.0 / 124800, 387.0 / 44800, 2152.0 / 5985, 7267.0 / 94080}});
  t.d = {2479.0 / 34992, 0.0,           123.0 / 416,       612941.0 / 3411720,
         43.0 / 1440,    2272.0 / 6561, 79937.0 / 1113912, 3293.0 / 556956};
  return t;
}

}  // namespace

std::span<const ButcherTableau> user_erk_tables() {
  static const std::vector<ButcherTableau> tables = {tsitouras(), bogacki_shampine()};
  return tables;
}

const ButcherTableau* find_user_erk_table(const std::string& name) {
  const auto t = user_erk_tables();
  const auto it = std::find_if(t.begin(), t.end(), [&](const ButcherTableau& x) { return x.name == name; });
  return it == t.end() ? nullptr : &*it;
}

}  // namespace wtsim::solver
