// The flexible wheelset's gyroscopic, convective and spin-load integrals are formed as blocked
// matrix products over the quadrature points (FlexibleWheelset::compute_modal_integrals); here
// they are checked against the plain point-by-point double sum over the modes of each group.
#include <doctest/doctest.h>

#include <numbers>

#include "io/case_file.hpp"
#include "io/modal_cache.hpp"
#include "io/wheelset_factory.hpp"
#include "model/fe/axisymmetric_element.hpp"
#include "model/wheelset/flexible_wheelset.hpp"
#include "model/wheelset/modal_basis.hpp"

namespace test_modal_integrals_blocked {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

TEST_CASE("flexible wheelset: blocked modal integrals equal the point-by-point sums to round-off") {
  const auto c = io::default_case({"wheelset.model=flexible", "wheelset.f_max=3000", "wheelset.mesh_size=0.04",
                                   "wheelset.tread_mesh_size=0.02"});
  const auto built = io::wheelset_basis(c, io::ModalCacheOptions{false, ""});
  const auto& b = *built.basis;
  const wheelset::FlexibleWheelset ws(built.basis, io::flexible_wheelset_options(c));
  const int m = b.size(), S = static_cast<int>(b.shapes.cols());
  const double pi = std::numbers::pi, rho = b.material.density;
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(m, m), A = Eigen::MatrixXd::Zero(m, m);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(m);
  const auto groups = wheelset::shape_groups(b);
  Eigen::VectorXd R(S), T(S), Y(S);
  std::vector<fe::ElementSample> samples;
  for (int e = 0; e < b.mesh.element_count(); ++e) {
    fe::element_samples(b.mesh, e, samples);
    for (const auto& s : samples) {
      for (int k = 0; k < S; ++k) wheelset::interpolate_shape(b, k, e, s.N, R[k], T[k], Y[k]);
      const double w = 2.0 * rho * s.weight;  // mirrored half-section
      for (const auto& g : groups) {
        const int n = g.n, ng = static_cast<int>(g.cols.size());
        for (int i = 0; i < ng; ++i) {
          const int ci = g.cols[i];
          if (n == 0 && g.cos_mode[i] >= 0 && g.symmetry > 0) f[g.cos_mode[i]] += w * 2 * pi * R[ci] * s.r;
          for (int j = 0; j < ng; ++j) {
            const int cj = g.cols[j];
            if (n == 0) {
              if (g.cos_mode[i] >= 0 && g.sin_mode[j] >= 0) {
                G(g.cos_mode[i], g.sin_mode[j]) += w * 2 * pi * R[ci] * T[cj];
                G(g.sin_mode[j], g.cos_mode[i]) -= w * 2 * pi * R[ci] * T[cj];
              }
              if (g.cos_mode[i] >= 0 && g.cos_mode[j] >= 0) A(g.cos_mode[i], g.cos_mode[j]) += w * 2 * pi * R[ci] * R[cj];
              if (g.sin_mode[i] >= 0 && g.sin_mode[j] >= 0) A(g.sin_mode[i], g.sin_mode[j]) += w * 2 * pi * T[ci] * T[cj];
            } else {
              const double v = w * pi * (n * (R[ci] * R[cj] + T[ci] * T[cj] + Y[ci] * Y[cj]) + R[ci] * T[cj] + T[ci] * R[cj]);
              G(g.cos_mode[i], g.sin_mode[j]) += v;
              G(g.sin_mode[j], g.cos_mode[i]) -= v;
              const double a = w * pi * ((n * T[ci] + R[ci]) * (n * T[cj] + R[cj]) + (n * R[ci] + T[ci]) * (n * R[cj] + T[cj]) +
                                         n * n * Y[ci] * Y[cj]);
              A(g.cos_mode[i], g.cos_mode[j]) += a;
              A(g.sin_mode[i], g.sin_mode[j]) += a;
            }
          }
        }
      }
    }
  }
  REQUIRE(G.cwiseAbs().maxCoeff() > 0.0);
  REQUIRE(A.cwiseAbs().maxCoeff() > 0.0);
  // the sums differ only in their order: round-off of ~1e-16 per term over a few thousand points
  CHECK((ws.gyroscopic() - G).cwiseAbs().maxCoeff() <= 1e-12 * G.cwiseAbs().maxCoeff());
  CHECK((ws.convective() - A).cwiseAbs().maxCoeff() <= 1e-12 * A.cwiseAbs().maxCoeff());
  CHECK((ws.centrifugal_load() - f).cwiseAbs().maxCoeff() <= 1e-12 * std::max(f.cwiseAbs().maxCoeff(), 1e-300));
}

}  // namespace test_modal_integrals_blocked
