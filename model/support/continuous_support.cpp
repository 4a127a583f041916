#include "model/support/continuous_support.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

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
}

std::string ContinuousSupport::layer_dof_name(int i) const {
  static const char* comp[3] = {"x", "y", "z"};
  const auto u = static_cast<std::size_t>(i);
  return "layer(n=" + std::to_string(layer_n_[u]) + "," + (layer_family_[u] == 0 ? "cos" : "sin") + ")." + comp[layer_component_[u]];
}

// Per harmonic, with X = [q; a]: M Ẍ = −(K X + C (Ẋ − V 𝒟 X)) for the support forces, plus for
// the layer its material inertia: μ(ä − 2V G ȧ − V²k² a) on the left, i.e. ä += 2V G ȧ + V²k² a.
std::vector<system::Triplet> ContinuousSupport::implicit_triplets(double speed, int rail_offset, int layer_offset) const {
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
      // layer kinematics and material inertia
      t.push_back({disp_col(i), vel_col(i), 1.0});
      for (int j = nr; j < nt; ++j)
        if (h.convective(i, j) != 0.0) t.push_back({pos_row(i), vel_col(j), 2.0 * speed * h.convective(i, j)});
      const double kk = h.n == 0 ? 0.0 : h.convective(nr, nr + 3);  // k_n
      if (kk != 0.0) t.push_back({pos_row(i), disp_col(i), speed * speed * kk * kk});
    }
  }
  return t;
}

}  // namespace wtsim::support
