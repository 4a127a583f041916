#include "model/wheelset/modal_integrals.hpp"

#include <numbers>
#include <vector>

#include "model/fe/axisymmetric_modes.hpp"

namespace wtsim::wheelset {
namespace {
constexpr double pi = std::numbers::pi;
}  // namespace

Eigen::MatrixXd node_major_shapes(const WheelsetModalBasis& b) {
  const int S = static_cast<int>(b.shapes.cols());
  Eigen::MatrixXd node_major(3 * S, b.mesh.node_count());
  for (int a = 0; a < b.mesh.node_count(); ++a)
    for (int c = 0; c < S; ++c)
      for (int k = 0; k < 3; ++k) node_major(3 * c + k, a) = b.shapes(3 * a + k, c);
  return node_major;
}

// Gyroscopic G, centrifugal A, spin f and gravity integrals over the half-section (mirrored),
// per (n, symmetry) group: with the shapes' (R, T, Y) at the quadrature points as rows of
// R_g, T_g, Y_g (modes × points) and W the point weights, every integral is a product R_g W T_gᵀ
// etc. — formed for blocks of points as matrix products (a point-by-point double loop over the
// modes of a group cost 1.7e9 instructions, a seventh of a cached run's set-up).
WheelsetModalIntegrals modal_integrals(const WheelsetModalBasis& b, const Eigen::MatrixXd& node_major) {
  const int m = b.size(), S = static_cast<int>(b.shapes.cols());
  WheelsetModalIntegrals out;
  Eigen::MatrixXd& G_ = out.gyroscopic;
  Eigen::MatrixXd& A_ = out.convective;
  Eigen::VectorXd& f_ = out.centrifugal_load;
  Eigen::VectorXd& gravity_ = out.gravity_shape_sum;
  G_.setZero(m, m);
  A_.setZero(m, m);
  f_.setZero(m);
  gravity_.setZero(m);
  const double rho = b.material.density;
  const auto groups = shape_groups(b);
  // per group: RR, TT, YY, RT (= R W Tᵀ), and the weighted row sums of R, T and R·r
  struct Sums {
    Eigen::MatrixXd rr, tt, yy, rt;
    Eigen::VectorXd r, t, rr_radius;
  };
  std::vector<Sums> sums(groups.size());
  for (std::size_t k = 0; k < groups.size(); ++k) {
    const auto ng = static_cast<Eigen::Index>(groups[k].cols.size());
    sums[k] = {Eigen::MatrixXd::Zero(ng, ng), Eigen::MatrixXd::Zero(ng, ng), Eigen::MatrixXd::Zero(ng, ng),
               Eigen::MatrixXd::Zero(ng, ng), Eigen::VectorXd::Zero(ng), Eigen::VectorXd::Zero(ng), Eigen::VectorXd::Zero(ng)};
  }
  constexpr Eigen::Index block = 256;  // quadrature points per product
  Eigen::MatrixXd rty(3 * S, block);   // (R, T, Y) of every shape column, interleaved, per point
  Eigen::VectorXd weight(block), radius(block);
  Eigen::MatrixXd Rg, Tg, Yg;
  Eigen::Index filled = 0;
  const auto flush = [&] {
    if (filled == 0) return;
    using Strided = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::Stride<Eigen::Dynamic, 3>>;
    const Strided R(rty.data(), S, filled, Eigen::Stride<Eigen::Dynamic, 3>(3 * S, 3));
    const Strided T(rty.data() + 1, S, filled, Eigen::Stride<Eigen::Dynamic, 3>(3 * S, 3));
    const Strided Y(rty.data() + 2, S, filled, Eigen::Stride<Eigen::Dynamic, 3>(3 * S, 3));
    const auto w = weight.head(filled);
    for (std::size_t k = 0; k < groups.size(); ++k) {
      const auto& cols = groups[k].cols;
      const auto ng = static_cast<Eigen::Index>(cols.size());
      Rg.resize(ng, filled), Tg.resize(ng, filled), Yg.resize(ng, filled);
      for (Eigen::Index i = 0; i < ng; ++i) {
        Rg.row(i) = R.row(cols[static_cast<std::size_t>(i)]);
        Tg.row(i) = T.row(cols[static_cast<std::size_t>(i)]);
        Yg.row(i) = Y.row(cols[static_cast<std::size_t>(i)]);
      }
      Sums& sk = sums[k];
      const Eigen::MatrixXd RW = Rg * w.asDiagonal(), TW = Tg * w.asDiagonal();
      sk.rr.noalias() += RW * Rg.transpose();
      sk.tt.noalias() += TW * Tg.transpose();
      sk.yy.noalias() += Yg * w.asDiagonal() * Yg.transpose();
      sk.rt.noalias() += RW * Tg.transpose();
      sk.r.noalias() += RW.rowwise().sum();
      sk.t.noalias() += TW.rowwise().sum();
      sk.rr_radius.noalias() += RW * radius.head(filled);
    }
    filled = 0;
  };
  std::vector<fe::ElementSample> samples;
  for (int e = 0; e < b.mesh.element_count(); ++e) {
    fe::element_samples(b.mesh, e, samples);
    const auto& conn = b.mesh.elements[static_cast<std::size_t>(e)];
    for (const auto& smp : samples) {
      auto col = rty.col(filled);
      col.setZero();
      for (int a = 0; a < smp.nodes; ++a) col += smp.N[a] * node_major.col(conn[static_cast<std::size_t>(a)]);
      weight[filled] = 2.0 * rho * smp.weight;  // mirrored half-section
      radius[filled] = smp.r;
      if (++filled == block) flush();
    }
  }
  flush();
  for (std::size_t k = 0; k < groups.size(); ++k) {
    const auto& grp = groups[k];
    const Sums& sk = sums[k];
    const int n = grp.n, ng = static_cast<int>(grp.cols.size());
    for (int i = 0; i < ng; ++i) {
      const int ci_cos = grp.cos_mode[static_cast<std::size_t>(i)], ci_sin = grp.sin_mode[static_cast<std::size_t>(i)];
      if (n == 0) {
        if (ci_cos >= 0 && grp.symmetry > 0) f_[ci_cos] += 2 * pi * sk.rr_radius[i];
      } else if (n == 1 && grp.symmetry > 0) {
        gravity_[ci_cos] += sk.r[i] - sk.t[i];  // × (−g π): FlexibleWheelset
      }
      for (int j = 0; j < ng; ++j) {
        const int cj_cos = grp.cos_mode[static_cast<std::size_t>(j)], cj_sin = grp.sin_mode[static_cast<std::size_t>(j)];
        if (n == 0) {
          if (ci_cos >= 0 && cj_sin >= 0) {  // G(ra, tor) = ∫ρ (R,0,Y)·(T,0,0)
            const double v = 2 * pi * sk.rt(i, j);
            G_(ci_cos, cj_sin) += v;
            G_(cj_sin, ci_cos) -= v;
          }
          if (ci_cos >= 0 && cj_cos >= 0) A_(ci_cos, cj_cos) += 2 * pi * sk.rr(i, j);
          if (ci_sin >= 0 && cj_sin >= 0) A_(ci_sin, cj_sin) += 2 * pi * sk.tt(i, j);
        } else {
          // n (R_i R_j + T_i T_j + Y_i Y_j) + R_i T_j + T_i R_j
          const double v = pi * (n * (sk.rr(i, j) + sk.tt(i, j) + sk.yy(i, j)) + sk.rt(i, j) + sk.rt(j, i));
          G_(ci_cos, cj_sin) += v;
          G_(cj_sin, ci_cos) -= v;
          // (n T_i + R_i)(n T_j + R_j) + (n R_i + T_i)(n R_j + T_j) + n² Y_i Y_j
          const double a = pi * ((n * n + 1.0) * (sk.rr(i, j) + sk.tt(i, j)) + 2.0 * n * (sk.rt(i, j) + sk.rt(j, i)) +
                                 n * n * sk.yy(i, j));
          A_(ci_cos, cj_cos) += a;
          A_(ci_sin, cj_sin) += a;
        }
      }
    }
  }
  return out;
}

}  // namespace wtsim::wheelset
