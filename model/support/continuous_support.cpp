#include "model/support/continuous_support.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "model/core/simd_clones.hpp"
#include "model/support/foot_line.hpp"

namespace wtsim::support {

ContinuousSupport::ContinuousSupport(const rail::CyclicRailBasis& basis, const SupportParameters& parameters,
                                     double cant_angle) {
  const rail::CyclicWindow& win = basis.window();
  parameters.validate(win.bay);
  modes_ = basis.mode_count();
  const double L = win.length, d = win.bay;
  const FootLine foot = make_foot_line(basis.section(), parameters);
  const int nf = foot.size();
  const double width = foot.width();
  const SpringDamper pads[3] = {parameters.pad_longitudinal, parameters.pad_lateral, parameters.pad_vertical};
  // ballast per unit length in the seat (section) axes: Rᵀ diag R, y–z coupled when canted
  const Eigen::Matrix3d ballast_k =
      seat_axes_tensor({parameters.ballast_longitudinal.stiffness, parameters.ballast_lateral.stiffness,
                        parameters.ballast_vertical.stiffness}, cant_angle) / d;
  const Eigen::Matrix3d ballast_c =
      seat_axes_tensor({parameters.ballast_longitudinal.damping, parameters.ballast_lateral.damping,
                        parameters.ballast_vertical.damping}, cant_angle) / d;
  double beta[3], eta[3];
  for (int c = 0; c < 3; ++c) {
    beta[c] = pads[c].stiffness / (d * width);
    eta[c] = pads[c].damping / (d * width);
  }
  // foot values of every pair (a-scaled), per component
  std::vector<rail::PointInterpolation> interp;
  for (const auto& p : foot.points) interp.push_back(basis.section().interpolate(p.x(), p.y()));
  const Eigen::MatrixXd& shapes = basis.pair_shapes();
  auto foot_values = [&](int pair, int c) {
    Eigen::VectorXd v(nf);
    for (int i = 0; i < nf; ++i) {
      double s = 0.0;
      for (const auto& [dof, w] : interp[static_cast<std::size_t>(i)].terms[static_cast<std::size_t>(c)]) s += w * shapes(dof, pair);
      v(i) = s;
    }
    return v;
  };
  const Eigen::VectorXd b = foot.gram.rowwise().sum();

  // group pairs by harmonic
  std::vector<std::vector<int>> pairs_of_n;
  for (int p = 0; p < basis.pair_count(); ++p) {
    const int n = basis.modes()[static_cast<std::size_t>(basis.pair_first_mode(p))].n;
    if (static_cast<int>(pairs_of_n.size()) <= n) pairs_of_n.resize(static_cast<std::size_t>(n + 1));
    pairs_of_n[static_cast<std::size_t>(n)].push_back(p);
  }
  for (int n = 0; n < static_cast<int>(pairs_of_n.size()); ++n) {
    const auto& pl = pairs_of_n[static_cast<std::size_t>(n)];
    if (pl.empty()) continue;
    Harmonic h;
    h.n = n;
    const int fam = n == 0 ? 1 : 2;
    for (int p : pl)
      for (int f = 0; f < fam; ++f) h.rail_modes.push_back(basis.pair_first_mode(p) + f);
    for (int f = 0; f < fam; ++f)
      for (int c = 0; c < 3; ++c) {
        h.layer_dofs.push_back(static_cast<int>(layer_n_.size()));
        layer_n_.push_back(n);
        layer_family_.push_back(f);
        layer_component_.push_back(c);
      }
    const int nr = static_cast<int>(h.rail_modes.size()), nl = static_cast<int>(h.layer_dofs.size()), nt = nr + nl;
    h.stiffness = Eigen::MatrixXd::Zero(nt, nt);
    h.damping = Eigen::MatrixXd::Zero(nt, nt);
    h.convective = Eigen::MatrixXd::Zero(nt, nt);
    h.mass = Eigen::VectorXd::Ones(nt);
    const double axial = n == 0 ? L : 0.5 * L;                              // ∫ cos² (or 1) over the window
    const double mixed = n == 0 ? std::sqrt(L) : std::sqrt(0.5 * L);         // ∫ (a-scaled cos) ψ
    const double k = win.wavenumber(n);
    for (int c = 0; c < 3; ++c) {
      std::vector<Eigen::VectorXd> vals;
      for (int p : pl) vals.push_back(foot_values(p, c));
      for (std::size_t i = 0; i < pl.size(); ++i) {
        // rail–rail, same family: ∫ Φ_i Φ_j = (s_iᵀ B s_j) · ∫cos²
        for (std::size_t j = 0; j < pl.size(); ++j) {
          const double g = vals[i].dot(foot.gram * vals[j]) * axial;
          for (int f = 0; f < fam; ++f) {
            const auto r = static_cast<Eigen::Index>(fam * i + f), s = static_cast<Eigen::Index>(fam * j + f);
            h.stiffness(r, s) += beta[c] * g;
            h.damping(r, s) += eta[c] * g;
          }
        }
        // rail–layer: transverse cos↔cos, sin↔sin; axial (u_x = s sin in the cos family) cos↔sin, sin↔−cos
        const double bs = b.dot(vals[i]) * mixed;
        for (int f = 0; f < fam; ++f) {
          int lf = f;
          double sign = 1.0;
          if (c == 0 && n > 0) {
            lf = 1 - f;
            sign = f == 0 ? 1.0 : -1.0;
          }
          const auto r = static_cast<Eigen::Index>(fam * i + f), l = static_cast<Eigen::Index>(nr + 3 * lf + c);
          h.stiffness(r, l) -= beta[c] * sign * bs;
          h.stiffness(l, r) -= beta[c] * sign * bs;
          h.damping(r, l) -= eta[c] * sign * bs;
          h.damping(l, r) -= eta[c] * sign * bs;
        }
      }
      for (int f = 0; f < fam; ++f) {
        const auto l = static_cast<Eigen::Index>(nr + 3 * f + c);
        h.stiffness(l, l) += beta[c] * width + ballast_k(c, c);
        h.damping(l, l) += eta[c] * width + ballast_c(c, c);
        h.mass(l) = parameters.sleeper_mass / d;
        for (int c2 = 0; c2 < 3; ++c2) {  // cant: lateral–vertical ballast coupling, same family
          if (c2 == c) continue;
          const auto l2 = static_cast<Eigen::Index>(nr + 3 * f + c2);
          h.stiffness(l, l2) += ballast_k(c, c2);
          h.damping(l, l2) += ballast_c(c, c2);
        }
      }
    }
    if (n > 0) {
      // (𝒟X)_cos = k X_sin, (𝒟X)_sin = −k X_cos for every rail pair and layer component
      for (int i = 0; i < nr; i += 2) {
        h.convective(i, i + 1) = k;
        h.convective(i + 1, i) = -k;
      }
      for (int c = 0; c < 3; ++c) {
        h.convective(nr + c, nr + 3 + c) = k;
        h.convective(nr + 3 + c, nr + c) = -k;
      }
    }
    harmonics_.push_back(std::move(h));
  }
  build_structured();
}

// Generalised coordinates of each harmonic (see the header): local index of the real and the
// imaginary part in the harmonic's [rail; layer] order, and K, C of one family. The maps are
// checked against the harmonic's full matrices, entry by entry, so that add_implicit_product
// applies exactly structured_triplets' pad and ballast terms (the layer's inertia terms it adds
// as they are).
void ContinuousSupport::build_structured() {
  for (const Harmonic& h : harmonics_) {
    const int nr = static_cast<int>(h.rail_modes.size()), nt = static_cast<int>(h.mass.size());
    const bool complex = h.n > 0;
    const int fam = complex ? 2 : 1, pairs = nr / fam, m = pairs + 3;
    std::vector<int> re_local(static_cast<std::size_t>(m)), im_local(static_cast<std::size_t>(m), -1);
    std::vector<double> im_sign(static_cast<std::size_t>(m), 1.0);
    for (int j = 0; j < pairs; ++j) {
      re_local[static_cast<std::size_t>(j)] = fam * j;
      if (complex) im_local[static_cast<std::size_t>(j)] = fam * j + 1;
    }
    for (int c = 0; c < 3; ++c) {
      const auto j = static_cast<std::size_t>(pairs + c);
      if (!complex) {
        re_local[j] = nr + c;
      } else if (c == 0) {  // axial: α' = −i (a_cos + i a_sin) = a_sin − i a_cos
        re_local[j] = nr + 3;
        im_local[j] = nr;
        im_sign[j] = -1.0;
      } else {
        re_local[j] = nr + c;
        im_local[j] = nr + 3 + c;
      }
    }
    // every entry of the full matrices must be reproduced by the complex form
    std::vector<int> part_of(static_cast<std::size_t>(nt), -1), coordinate_of(static_cast<std::size_t>(nt), -1);
    std::vector<double> sign_of(static_cast<std::size_t>(nt), 1.0);
    for (int j = 0; j < m; ++j) {
      const auto u = static_cast<std::size_t>(j);
      part_of[static_cast<std::size_t>(re_local[u])] = 0;
      coordinate_of[static_cast<std::size_t>(re_local[u])] = j;
      if (im_local[u] >= 0) {
        part_of[static_cast<std::size_t>(im_local[u])] = 1;
        coordinate_of[static_cast<std::size_t>(im_local[u])] = j;
        sign_of[static_cast<std::size_t>(im_local[u])] = im_sign[u];
      }
    }
    for (int a = 0; a < nt; ++a)
      for (int b = 0; b < nt; ++b) {
        const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
        const auto i = static_cast<Eigen::Index>(re_local[static_cast<std::size_t>(coordinate_of[ua])]);
        const auto j = static_cast<Eigen::Index>(re_local[static_cast<std::size_t>(coordinate_of[ub])]);
        const bool same_part = part_of[ua] == part_of[ub];
        const double s = sign_of[ua] * sign_of[ub];
        const bool ok = same_part ? h.stiffness(a, b) == s * h.stiffness(i, j) && h.damping(a, b) == s * h.damping(i, j) &&
                                        h.mass(a) == h.mass(i)
                                  : h.stiffness(a, b) == 0.0 && h.damping(a, b) == 0.0;
        if (!ok) throw std::logic_error("continuous support: harmonic " + std::to_string(h.n) + " has no cos/sin pair structure");
      }
    // the product reads the harmonic's coordinates as contiguous runs (see the header)
    for (int a = 0; a < nr; ++a)
      if (h.rail_modes[static_cast<std::size_t>(a)] != h.rail_modes.front() + a)
        throw std::logic_error("continuous support: harmonic " + std::to_string(h.n) + " modes are not contiguous");
    for (int a = 0; a < static_cast<int>(h.layer_dofs.size()); ++a)
      if (h.layer_dofs[static_cast<std::size_t>(a)] != h.layer_dofs.front() + a)
        throw std::logic_error("continuous support: harmonic " + std::to_string(h.n) + " layer is not contiguous");
    StructuredHarmonic sh;
    sh.pairs = pairs;
    sh.m = m;
    sh.padded = (m + 3) / 4 * 4;
    sh.complex = complex;
    sh.k = complex ? h.convective(nr, nr + 3) : 0.0;
    sh.value_offset = product_values_.size();
    sh.first_mode = h.rail_modes.front();
    sh.layer_first = h.layer_dofs.front();
    product_values_.resize(product_values_.size() + static_cast<std::size_t>(sh.padded) * static_cast<std::size_t>(2 * m), 0.0);
    double* values = product_values_.data() + sh.value_offset;
    for (int jc = 0; jc < m; ++jc)
      for (int ir = 0; ir < m; ++ir) {
        const auto a = static_cast<Eigen::Index>(re_local[static_cast<std::size_t>(ir)]), b = static_cast<Eigen::Index>(re_local[static_cast<std::size_t>(jc)]);
        const double scale = -1.0 / h.mass(a);
        values[static_cast<std::size_t>(jc) * static_cast<std::size_t>(sh.padded) + static_cast<std::size_t>(ir)] = scale * h.stiffness(a, b);
        values[static_cast<std::size_t>(m + jc) * static_cast<std::size_t>(sh.padded) + static_cast<std::size_t>(ir)] = scale * h.damping(a, b);
      }
    structured_.push_back(sh);
  }
  std::sort(structured_.begin(), structured_.end(),
            [](const StructuredHarmonic& a, const StructuredHarmonic& b) { return a.first_mode < b.first_mode; });
}

namespace {

using core::at4;
using core::Vec4;

// The state and right-hand side of one rail in its own layout [q; q̇; a; ȧ]
struct RailState {
  const double *q, *qdot, *a, *adot;
  double *qddot, *addot;
};

// Rows [i0, i0 + 4·Tiles) of F = A [Z; W] for one harmonic, added to the rail's q̈ and ä rows.
// The columns of A are read one after the other, each times the real and the imaginary part of
// its coordinate taken straight from the state (pairs interleave cos, sin; the layer's x pair is
// turned by −i) and, for C's columns, of the material rate W = Ż + i V k Z formed on the fly:
// each stored value feeds two multiply–adds, and no coordinate is copied.
template <int Tiles, bool Complex>
inline __attribute__((always_inline)) void harmonic_rows(const double* values, int padded, int pairs, int m, int f, int l, double vk,
                                                         int i0, const RailState& s) {
  Vec4 re[Tiles], im[Tiles];
  for (int t = 0; t < Tiles; ++t) re[t] = im[t] = Vec4{0.0, 0.0, 0.0, 0.0};
  const double* column = values + i0;
  auto add_column = [&](double x, double y) {
    for (int t = 0; t < Tiles; ++t) {
      const Vec4 v = at4(column + 4 * t);
      re[t] += v * x;
      if constexpr (Complex) im[t] += v * y;
    }
    column += padded;
  };
  if constexpr (Complex) {
    for (int j = 0; j < pairs; ++j) add_column(s.q[f + 2 * j], s.q[f + 2 * j + 1]);
    add_column(s.a[l + 3], -s.a[l]);
    for (int c = 1; c < 3; ++c) add_column(s.a[l + c], s.a[l + 3 + c]);
    for (int j = 0; j < pairs; ++j) {
      const double z_re = s.q[f + 2 * j], z_im = s.q[f + 2 * j + 1];
      add_column(s.qdot[f + 2 * j] - vk * z_im, s.qdot[f + 2 * j + 1] + vk * z_re);
    }
    {
      const double z_re = s.a[l + 3], z_im = -s.a[l];
      add_column(s.adot[l + 3] - vk * z_im, -s.adot[l] + vk * z_re);
    }
    for (int c = 1; c < 3; ++c) {
      const double z_re = s.a[l + c], z_im = s.a[l + 3 + c];
      add_column(s.adot[l + c] - vk * z_im, s.adot[l + 3 + c] + vk * z_re);
    }
  } else {
    for (int j = 0; j < pairs; ++j) add_column(s.q[f + j], 0.0);
    for (int c = 0; c < 3; ++c) add_column(s.a[l + c], 0.0);
    for (int j = 0; j < pairs; ++j) add_column(s.qdot[f + j], 0.0);
    for (int c = 0; c < 3; ++c) add_column(s.adot[l + c], 0.0);
  }
  double f_re[4 * Tiles], f_im[4 * Tiles];
  for (int t = 0; t < Tiles; ++t) {
    at4(f_re + 4 * t) = re[t];
    at4(f_im + 4 * t) = im[t];
  }
  const int rows = std::min(4 * Tiles, m - i0);
  for (int r = 0; r < rows; ++r) {
    const int i = i0 + r;
    if (i < pairs) {
      if constexpr (Complex) {
        s.qddot[f + 2 * i] += f_re[r];
        s.qddot[f + 2 * i + 1] += f_im[r];
      } else {
        s.qddot[f + i] += f_re[r];
      }
    } else if constexpr (Complex) {
      const int c = i - pairs;
      if (c == 0) {  // back from α' = (a_sin, −a_cos)
        s.addot[l + 3] += f_re[r];
        s.addot[l] -= f_im[r];
      } else {
        s.addot[l + c] += f_re[r];
        s.addot[l + 3 + c] += f_im[r];
      }
    } else {
      s.addot[l + i - pairs] += f_re[r];
    }
  }
}

template <bool Complex>
inline __attribute__((always_inline)) void harmonic_all_rows(const double* values, int padded, int pairs, int m, int f, int l,
                                                             double vk, const RailState& s) {
  for (int i0 = 0; i0 < padded;) {
    const int tiles = std::min(4, (padded - i0) / 4);
    switch (tiles) {
      case 4: harmonic_rows<4, Complex>(values, padded, pairs, m, f, l, vk, i0, s); break;
      case 3: harmonic_rows<3, Complex>(values, padded, pairs, m, f, l, vk, i0, s); break;
      case 2: harmonic_rows<2, Complex>(values, padded, pairs, m, f, l, vk, i0, s); break;
      default: harmonic_rows<1, Complex>(values, padded, pairs, m, f, l, vk, i0, s); break;
    }
    i0 += 4 * tiles;
  }
}

}  // namespace

// one function for all harmonics of the call, compiled twice (AVX2 and generic)
WTSIM_AVX2_CLONES void ContinuousSupport::apply_structured(const StructuredHarmonic* begin, const StructuredHarmonic* end,
                                                           const double* y, double* d, double speed) const {
  const int nlayer = layer_dof_count();
  const RailState s{y, y + modes_, y + 2 * modes_, y + 2 * modes_ + nlayer, d + modes_, d + 2 * modes_ + nlayer};
  for (const StructuredHarmonic* h = begin; h != end; ++h) {
    const double* values = product_values_.data() + h->value_offset;
    const int l = h->layer_first;
    const double vk = speed * h->k;
    if (!h->complex) {
      harmonic_all_rows<false>(values, h->padded, h->pairs, h->m, h->first_mode, l, vk, s);
      continue;
    }
    harmonic_all_rows<true>(values, h->padded, h->pairs, h->m, h->first_mode, l, vk, s);
    // the layer's material inertia: ä += 2 V 𝒟 ȧ + V² k² a (structured_triplets)
    for (int c = 0; c < 3; ++c) {
      const int cos = l + c, sin = cos + 3;
      s.addot[cos] += 2.0 * vk * s.adot[sin] + vk * vk * s.a[cos];
      s.addot[sin] += -2.0 * vk * s.adot[cos] + vk * vk * s.a[sin];
    }
  }
}

void ContinuousSupport::add_implicit_product(double speed, const double* y, double* d, std::int64_t row_begin,
                                             std::int64_t row_end) const {
  const auto by_first_row = [&](const StructuredHarmonic& h, std::int64_t r) { return modes_ + h.first_mode < r; };
  const auto* begin = structured_.data();
  const auto* first = std::lower_bound(begin, begin + structured_.size(), row_begin, by_first_row);
  const auto* last = std::lower_bound(first, begin + structured_.size(), row_end, by_first_row);
  if (first != last) apply_structured(first, last, y, d, speed);
}

std::vector<system::Triplet> ContinuousSupport::kinematic_triplets(int layer_offset) const {
  std::vector<system::Triplet> t;
  const int nlayer = layer_dof_count();
  for (int i = 0; i < nlayer; ++i) t.push_back({layer_offset + i, layer_offset + nlayer + i, 1.0});
  return t;
}

std::string ContinuousSupport::layer_dof_name(int i) const {
  static const char* comp[3] = {"x", "y", "z"};
  const auto u = static_cast<std::size_t>(i);
  return "layer(n=" + std::to_string(layer_n_[u]) + "," + (layer_family_[u] == 0 ? "cos" : "sin") + ")." + comp[layer_component_[u]];
}

// Per harmonic, with X = [q; a]: M Ẍ = −(K X + C (Ẋ − V 𝒟 X)) for the support forces, plus for
// the layer its material inertia: μ(ä − 2V G ȧ − V²k² a) on the left, i.e. ä += 2V G ȧ + V²k² a.
std::vector<system::Triplet> ContinuousSupport::structured_triplets(double speed, int rail_offset, int layer_offset) const {
  std::vector<system::Triplet> t;
  const int nlayer = layer_dof_count();
  for (const Harmonic& h : harmonics_) {
    const int nr = static_cast<int>(h.rail_modes.size()), nt = static_cast<int>(h.mass.size());
    auto pos_row = [&](int i) { return i < nr ? rail_offset + modes_ + h.rail_modes[static_cast<std::size_t>(i)]  // q̈ row
                                              : layer_offset + nlayer + h.layer_dofs[static_cast<std::size_t>(i - nr)]; };
    auto disp_col = [&](int i) { return i < nr ? rail_offset + h.rail_modes[static_cast<std::size_t>(i)] : layer_offset + h.layer_dofs[static_cast<std::size_t>(i - nr)]; };
    auto vel_col = [&](int i) { return i < nr ? rail_offset + modes_ + h.rail_modes[static_cast<std::size_t>(i)]
                                              : layer_offset + nlayer + h.layer_dofs[static_cast<std::size_t>(i - nr)]; };
    const Eigen::MatrixXd kd = h.stiffness - speed * h.damping * h.convective;  // K − V C 𝒟
    for (int i = 0; i < nt; ++i) {
      const double inv_m = 1.0 / h.mass(i);
      for (int j = 0; j < nt; ++j) {
        if (kd(i, j) != 0.0) t.push_back({pos_row(i), disp_col(j), -inv_m * kd(i, j)});
        if (h.damping(i, j) != 0.0) t.push_back({pos_row(i), vel_col(j), -inv_m * h.damping(i, j)});
      }
    }
    for (int i = nr; i < nt; ++i) {
      // layer material inertia (its kinematic rows: kinematic_triplets)
      for (int j = nr; j < nt; ++j)
        if (h.convective(i, j) != 0.0) t.push_back({pos_row(i), vel_col(j), 2.0 * speed * h.convective(i, j)});
      const double kk = h.n == 0 ? 0.0 : h.convective(nr, nr + 3);  // k_n
      if (kk != 0.0) t.push_back({pos_row(i), disp_col(i), speed * speed * kk * kk});
    }
  }
  return t;
}

}  // namespace wtsim::support
