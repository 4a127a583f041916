// Axisymmetric-harmonic elements against closed-form and independent references: plane-strain
// breathing and torsional modes of a thick cylinder (exact Bessel-function frequency equations),
// in-plane modes of a thin ring (thin-ring theory), out-of-plane modes of a free annular disc
// (exact Kirchhoff solution), a slender free-free shaft (n = 1) against Timoshenko beam theory
// (independent Ritz solution), tri6 against quad8, and the convergence order.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "model/fe/axisymmetric_modes.hpp"
#include "model/geometry/wheelset_section.hpp"
#include "tests/wheelset/rectangle_section.hpp"

namespace test_axisymmetric_elements {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {
constexpr double pi = std::numbers::pi;
const fe::AxisymmetricMaterial steel{2.1e11, 0.3, 7850.0};

/// Roots of f on [a, b] found by a sign-change scan with `steps` intervals and bisection.
std::vector<double> roots(const std::function<double(double)>& f, double a, double b, int steps) {
  std::vector<double> out;
  double x0 = a, f0 = f(a);
  for (int i = 1; i <= steps; ++i) {
    const double x1 = a + (b - a) * i / steps, f1 = f(x1);
    if (f0 * f1 < 0) {
      double lo = x0, hi = x1, flo = f0;
      for (int it = 0; it < 100; ++it) {
        const double mid = 0.5 * (lo + hi), fm = f(mid);
        if (flo * fm <= 0) hi = mid;
        else lo = mid, flo = fm;
      }
      out.push_back(0.5 * (lo + hi));
    }
    x0 = x1, f0 = f1;
  }
  return out;
}

std::vector<double> frequencies_hz(const fe::HarmonicModes& m, double min_hz = 1.0) {
  std::vector<double> f;
  for (double w2 : m.omega2)
    if (w2 > std::pow(2 * pi * min_hz, 2)) f.push_back(std::sqrt(w2) / (2 * pi));
  return f;
}

/// Plane-strain radial modes: n = 0 radial–axial problem with U_y = 0 everywhere.
std::vector<double> plane_strain_breathing_hz(const fe::AxisymmetricMesh& mesh, double fmax) {
  const fe::HarmonicProblem p{0, fe::HarmonicFamily::cos_family, fe::MidPlaneSymmetry::none};
  auto map = fe::make_harmonic_dof_map(mesh, p);
  int next = 0;
  for (std::size_t i = 0; i < map.index.size(); ++i) {
    if (i % 3 == 2) map.index[i] = -1;
    else if (map.index[i] >= 0) map.index[i] = next++;
  }
  map.count = next;
  const auto mats = fe::assemble_harmonic_matrices(mesh, steel, p, map);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(mats.K), Eigen::MatrixXd(mats.M));
  std::vector<double> f;
  for (int k = 0; k < es.eigenvalues().size(); ++k) {
    const double hz = std::sqrt(std::max(es.eigenvalues()[k], 0.0)) / (2 * pi);
    if (hz > 1.0 && hz < fmax) f.push_back(hz);
  }
  return f;
}

/// Exact plane-strain frequencies of a free thick cylinder a ≤ r ≤ b (Bessel functions):
/// breathing u_r = A J1(kr) + B Y1(kr), k = ω/c_L, σ_rr = (λ+2μ) k Z0 − 2μ Z1/r = 0;
/// torsion u_θ = A J1(kr) + B Y1(kr), k = ω/c_T, τ_rθ = μ (k Z0 − 2 Z1/r) = 0.
std::vector<double> thick_cylinder_exact_hz(double a, double b, bool torsion, double fmax) {
  const double E = steel.youngs_modulus, nu = steel.poisson_ratio, rho = steel.density;
  const double lam = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  const double c = torsion ? std::sqrt(mu / rho) : std::sqrt((lam + 2 * mu) / rho);
  const double p = torsion ? 1.0 : lam + 2 * mu, q = torsion ? 2.0 : 2 * mu;
  auto det = [&](double f) {
    const double k = 2 * pi * f / c;
    auto s = [&](double r, bool y) {
      const double z0 = y ? std::cyl_neumann(0.0, k * r) : std::cyl_bessel_j(0.0, k * r);
      const double z1 = y ? std::cyl_neumann(1.0, k * r) : std::cyl_bessel_j(1.0, k * r);
      return p * k * z0 - q * z1 / r;
    };
    return s(a, false) * s(b, true) - s(a, true) * s(b, false);
  };
  return roots(det, 50.0, fmax, 4000);
}

}  // namespace

TEST_CASE("axisymmetric: thick cylinder plane-strain breathing and torsion vs Bessel solution, O(h^4) convergence") {
  const double a = 0.1, b = 0.2, fmax = 45000;
  const auto exact_b = thick_cylinder_exact_hz(a, b, false, fmax);
  const auto exact_t = thick_cylinder_exact_hz(a, b, true, fmax);
  REQUIRE(exact_b.size() >= 2);
  REQUIRE(exact_t.size() >= 2);
  std::vector<double> err_coarse, err_fine;
  for (int nr : {2, 4, 8}) {
    // Short slice: modes varying along y are far above the radial ones (c_T π / L ≈ 160 kHz).
    const auto mesh = test::rectangle_section(a, b, 0.0, 0.01, nr, 1);
    const auto fb = plane_strain_breathing_hz(mesh, fmax);
    const auto ft = frequencies_hz(fe::solve_harmonic_modes(
        mesh, steel, {0, fe::HarmonicFamily::sin_family, fe::MidPlaneSymmetry::none}, std::pow(2 * pi * 40000, 2), 1.0));
    REQUIRE(fb.size() >= 2);
    REQUIRE(ft.size() >= 2);
    double worst = 0;
    for (int k = 0; k < 2; ++k) {
      worst = std::max(worst, std::abs(fb[k] / exact_b[k] - 1));
      worst = std::max(worst, std::abs(ft[k] / exact_t[k] - 1));
      // Conforming Rayleigh–Ritz: never below the exact value.
      CHECK(fb[k] >= exact_b[k] * (1 - 1e-9));
      CHECK(ft[k] >= exact_t[k] * (1 - 1e-9));
    }
    MESSAGE("nr = " << nr << ": breathing " << fb[0] << " / " << exact_b[0] << " Hz, torsion " << ft[0] << " / "
                    << exact_t[0] << " Hz, worst relative error " << worst);
    // Accuracy target at h = 12.5 mm (k h ≤ 0.8 for the second modes): 0.1 %; the O(h^4) rate
    // below is the sharper check.
    if (nr == 8) CHECK(worst < 1e-3);
    err_coarse.push_back(worst);
  }
  // Halving h must divide the eigenvalue error by ≈ 2^4 = 16 (quadratic elements); require ≥ 8.
  CHECK(err_coarse[0] / err_coarse[1] > 8.0);
  CHECK(err_coarse[1] / err_coarse[2] > 8.0);
}

TEST_CASE("axisymmetric: thin ring extensional (n = 0) and in-plane bending (n = 2, 3) vs thin-ring theory") {
  const double R = 0.5, t = 0.01;  // square section t × t, t/R = 0.02
  const auto mesh = test::rectangle_section(R - t / 2, R + t / 2, -t / 2, t / 2, 2, 2);
  const double E = steel.youngs_modulus, rho = steel.density;
  // Thin-ring theory: ω² = (EI/(ρ A R⁴)) n²(n²−1)²/(n²+1) in plane; ω = sqrt(E/ρ)/R for n = 0.
  // Its error is O((t/R)²) = 4e-4; the FE error with 2×2 quad8 is far smaller: tolerance 0.3 %.
  const double EI_rhoA = E * t * t / 12.0 / rho;
  for (int n : {2, 3}) {
    const auto modes = fe::solve_harmonic_modes(mesh, steel, {n, fe::HarmonicFamily::cos_family, fe::MidPlaneSymmetry::none},
                                                std::pow(2 * pi * 2000, 2), 1.0);
    // The in-plane mode is the one whose kinetic energy is mostly in u_r, u_θ.
    double best_f = 0, best_share = 0;
    for (int k = 0; k < modes.shapes.cols(); ++k) {
      double inplane = 0, axial = 0;
      for (int i = 0; i < mesh.node_count(); ++i)
        inplane += std::pow(modes.shapes(3 * i, k), 2) + std::pow(modes.shapes(3 * i + 1, k), 2),
            axial += std::pow(modes.shapes(3 * i + 2, k), 2);
      const double share = inplane / (inplane + axial);
      if (share > best_share) best_share = share, best_f = std::sqrt(modes.omega2[k]) / (2 * pi);
    }
    const double nn = n * n;
    const double exact = std::sqrt(EI_rhoA / std::pow(R, 4) * nn * (nn - 1) * (nn - 1) / (nn + 1)) / (2 * pi);
    MESSAGE("ring n = " << n << ": FE " << best_f << " Hz, thin ring " << exact << " Hz");
    CHECK(best_share > 0.9);
    CHECK(best_f == doctest::Approx(exact).epsilon(3e-3));
  }
  const auto m0 = fe::solve_harmonic_modes(mesh, steel, {0, fe::HarmonicFamily::cos_family, fe::MidPlaneSymmetry::none},
                                           std::pow(2 * pi * 3000, 2), 1.0);
  // n = 0 has the section-rotation mode (≈ ext / √2) below the extensional one: pick the mode
  // whose kinetic energy is mostly radial.
  double f_ext = 0, best = 0;
  for (int k = 0; k < m0.shapes.cols(); ++k) {
    double radial = 0, all = 0;
    for (int i = 0; i < mesh.node_count(); ++i)
      radial += std::pow(m0.shapes(3 * i, k), 2), all += std::pow(m0.shapes(3 * i, k), 2) + std::pow(m0.shapes(3 * i + 2, k), 2);
    if (radial / all > best) best = radial / all, f_ext = std::sqrt(m0.omega2[k]) / (2 * pi);
  }
  const double ext = std::sqrt(E / rho) / R / (2 * pi);
  MESSAGE("ring n = 0 extensional: FE " << f_ext << " Hz, thin ring " << ext << " Hz");
  CHECK(best > 0.9);
  CHECK(f_ext == doctest::Approx(ext).epsilon(3e-3));
}

namespace {

/// Free–free Timoshenko beam by a Ritz method with Legendre polynomials for w and ψ
/// (spectral convergence, independent of the FE code), ascending elastic frequencies in Hz.
std::vector<double> timoshenko_free_free_hz(double L, double EI, double kGA, double rhoA, double rhoI, int count) {
  const int K = 24, G = 60;
  // Gauss–Legendre nodes on [−1, 1] by Newton iteration.
  std::vector<double> xg(G), wg(G);
  for (int i = 0; i < G; ++i) {
    double x = std::cos(pi * (i + 0.75) / (G + 0.5)), dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = x;
      for (int k = 2; k <= G; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1, p1 = p2;
      }
      dp = G * (x * p1 - p0) / (x * x - 1);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-15) break;
    }
    xg[i] = x, wg[i] = 2 / ((1 - x * x) * dp * dp);
  }
  Eigen::MatrixXd Km = Eigen::MatrixXd::Zero(2 * K, 2 * K), Mm = Km;
  const double J = L / 2;  // dx = J dξ
  for (int g = 0; g < G; ++g) {
    Eigen::VectorXd P(K), dP(K);
    const double x = xg[g];
    P[0] = 1, P[1] = x, dP[0] = 0, dP[1] = 1;
    for (int k = 2; k < K; ++k) {
      P[k] = ((2 * k - 1) * x * P[k - 1] - (k - 1) * P[k - 2]) / k;
      dP[k] = dP[k - 2] + (2 * k - 1) * P[k - 1];
    }
    dP /= J;  // d/dx
    const double w = wg[g] * J;
    // q = [a (w), b (ψ)]; strains: w' − ψ, ψ'.
    Eigen::VectorXd shear(2 * K), bend(2 * K), wv(2 * K), psi(2 * K);
    shear << dP, -P;
    bend << Eigen::VectorXd::Zero(K), dP;
    wv << P, Eigen::VectorXd::Zero(K);
    psi << Eigen::VectorXd::Zero(K), P;
    Km += w * (kGA * shear * shear.transpose() + EI * bend * bend.transpose());
    Mm += w * (rhoA * wv * wv.transpose() + rhoI * psi * psi.transpose());
  }
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Km, Mm);
  std::vector<double> f;
  for (int k = 0; k < 2 * K && static_cast<int>(f.size()) < count; ++k)
    if (es.eigenvalues()[k] > 1.0) f.push_back(std::sqrt(es.eigenvalues()[k]) / (2 * pi));
  return f;
}

}  // namespace

TEST_CASE("axisymmetric: slender free-free shaft, n = 1 bending vs Timoshenko beam theory") {
  const double a = 0.025, L = 1.0;  // slenderness L/a = 40
  const auto mesh = test::rectangle_section(0.0, a, 0.0, L / 2, 2, 25);  // half model, mid-plane at y = 0
  std::vector<double> fe_hz;
  int rigid = 0;
  for (auto sym : {fe::MidPlaneSymmetry::symmetric, fe::MidPlaneSymmetry::antisymmetric}) {
    const auto m = fe::solve_harmonic_modes(mesh, steel, {1, fe::HarmonicFamily::cos_family, sym}, std::pow(2 * pi * 1500, 2), 2.0);
    for (double w2 : m.omega2) {
      if (w2 < std::pow(2 * pi * 1.0, 2)) ++rigid;
      else fe_hz.push_back(std::sqrt(w2) / (2 * pi));
    }
  }
  std::sort(fe_hz.begin(), fe_hz.end());
  CHECK(rigid == 2);  // lateral translation (symmetric) and rotation (antisymmetric)
  const double E = steel.youngs_modulus, nu = steel.poisson_ratio, rho = steel.density, G = E / (2 * (1 + nu));
  const double A = pi * a * a, I = pi * std::pow(a, 4) / 4;
  const double kappa = 6 * (1 + nu) / (7 + 6 * nu);  // Cowper, solid circle
  const auto tim = timoshenko_free_free_hz(L, E * I, kappa * G * A, rho * A, rho * I, 3);
  const double euler_base = std::sqrt(E * I / (rho * A)) / (2 * pi * L * L);
  const double betaL[3] = {4.730040745, 7.853204624, 10.99560784};
  REQUIRE(fe_hz.size() >= 3);
  for (int k = 0; k < 3; ++k) {
    const double euler = betaL[k] * betaL[k] * euler_base;
    MESSAGE("shaft bending " << k + 1 << ": FE " << fe_hz[k] << " Hz, Timoshenko " << tim[k] << " Hz, Euler " << euler << " Hz");
    // 3D elasticity vs Timoshenko with Cowper's κ: difference O((a/L)^4) plus the κ uncertainty
    // (±3 % of a shear correction ≤ 1.5 %): ≤ 0.1 %; the test allows 0.2 %.
    CHECK(fe_hz[k] == doctest::Approx(tim[k]).epsilon(2e-3));
  }
  // The comparison discriminates: the third mode differs from Euler–Bernoulli by more than 1 %.
  CHECK(std::abs(tim[2] / (betaL[2] * betaL[2] * euler_base) - 1) > 0.01);
}

TEST_CASE("axisymmetric: tri6 mesh of a user outline gives the quad8 frequencies (solid cylinder)") {
  const double R = 0.1, H = 0.3;  // half length H of the mirrored cylinder
  const auto tri = geometry::build_outline_section({{0, R, R, 0}, {0, 0, H, H}}, steel, 0.02, R, H);
  const auto quad = test::rectangle_section(0.0, R, 0.0, H, 5, 15);
  REQUIRE(tri.mesh.types.front() == fe::AxisymmetricElementType::tri6);
  double worst = 0;
  int compared = 0;
  for (int n = 0; n <= 2; ++n)
    for (auto sym : {fe::MidPlaneSymmetry::symmetric, fe::MidPlaneSymmetry::antisymmetric})
      for (int fam = 0; fam < (n == 0 ? 2 : 1); ++fam) {
        const fe::HarmonicProblem p{n, fam ? fe::HarmonicFamily::sin_family : fe::HarmonicFamily::cos_family, sym};
        const auto ft = frequencies_hz(fe::solve_harmonic_modes(tri.mesh, steel, p, std::pow(2 * pi * 12000, 2), 2.0));
        const auto fq = frequencies_hz(fe::solve_harmonic_modes(quad, steel, p, std::pow(2 * pi * 12000, 2), 2.0));
        REQUIRE(ft.size() == fq.size());
        for (std::size_t k = 0; k < ft.size(); ++k) worst = std::max(worst, std::abs(ft[k] / fq[k] - 1)), ++compared;
      }
  MESSAGE("tri6 (" << tri.mesh.element_count() << " elements) vs quad8 (" << quad.element_count() << "): " << compared
                   << " modes below 12 kHz, worst relative difference " << worst);
  // Both meshes have h = 20 mm quadratic elements: O(h^4) errors of ≈ 1e-4 each for these modes.
  CHECK(compared >= 15);
  CHECK(worst < 1e-3);
}

namespace {

/// Kirchhoff free–free annular plate a ≤ r ≤ b, thickness h: frequencies of harmonic n from the
/// exact frequency equation. w = Σ c_i Z_i(kr) cos nθ with Z = J_n, Y_n, I_n, K_n; free edges:
///   M_r ∝ w'' + ν (w'/r − n² w/r²) = 0,
///   V_r ∝ (∇²w)' − (1 − ν) n² (w'/r − w/r²)/r = 0,  ∇²Z = −k² Z (J, Y), +k² Z (I, K);
/// ω = k² sqrt(D/(ρh)), D = E h³ / (12 (1 − ν²)).
std::vector<double> kirchhoff_annular_plate_hz(double a, double b, double h, int n, double fmax) {
  const double E = steel.youngs_modulus, nu = steel.poisson_ratio, rho = steel.density;
  const double D = E * h * h * h / (12 * (1 - nu * nu)), c = std::sqrt(D / (rho * h));
  auto det = [&](double f) {
    const double k = std::sqrt(2 * pi * f / c);
    Eigen::Matrix4d A;
    for (int col = 0; col < 4; ++col)
      for (int edge = 0; edge < 2; ++edge) {
        const double r = edge == 0 ? a : b, x = k * r, nn = n;
        double Z, Zm1;  // Z_n(x), Z_{n−1}(x)
        switch (col) {
          // Order −1 for n = 0: J_{−1} = −J_1, Y_{−1} = −Y_1, I_{−1} = I_1, K_{−1} = K_1.
          case 0: Z = std::cyl_bessel_j(nn, x), Zm1 = n == 0 ? -std::cyl_bessel_j(1.0, x) : std::cyl_bessel_j(nn - 1, x); break;
          case 1: Z = std::cyl_neumann(nn, x), Zm1 = n == 0 ? -std::cyl_neumann(1.0, x) : std::cyl_neumann(nn - 1, x); break;
          case 2: Z = std::cyl_bessel_i(nn, x), Zm1 = std::cyl_bessel_i(std::abs(nn - 1), x); break;
          default: Z = std::cyl_bessel_k(nn, x), Zm1 = std::cyl_bessel_k(std::abs(nn - 1), x); break;
        }
        const bool modified = col >= 2;
        // Z'(x): J, Y, I: Z_{n−1} − n Z/x;  K: −K_{n−1} − n K/x. Z'' from Bessel's equation.
        const double Zp = (col == 3 ? -Zm1 : Zm1) - nn * Z / x;
        const double Zpp = modified ? -Zp / x + (1 + nn * nn / (x * x)) * Z : -Zp / x - (1 - nn * nn / (x * x)) * Z;
        const double w = Z, w1 = k * Zp, w2 = k * k * Zpp, s = modified ? 1.0 : -1.0;
        A(2 * edge, col) = w2 + nu * (w1 / r - nn * nn * w / (r * r));
        A(2 * edge + 1, col) = s * k * k * w1 - (1 - nu) * nn * nn * (w1 / r - w / (r * r)) / r;
      }
    // Column scaling keeps the determinant's sign and avoids overflow of I_n.
    for (int col = 0; col < 4; ++col) A.col(col) /= A.col(col).cwiseAbs().maxCoeff();
    return A.determinant();
  };
  return roots(det, 5.0, fmax, 20000);
}

}  // namespace

TEST_CASE("axisymmetric: free annular disc out-of-plane modes vs Kirchhoff plate theory (exact Bessel solution)") {
  const double a = 0.1, b = 0.3, h = 0.006;  // h/b = 0.02: thin
  const auto mesh = test::rectangle_section(a, b, -h / 2, h / 2, 20, 2);
  for (int n : {0, 2, 3}) {
    // Whole thickness meshed (2 quad8 across), no mid-plane condition.
    const auto exact = kirchhoff_annular_plate_hz(a, b, h, n, 4000.0);
    REQUIRE(!exact.empty());
    const auto m = fe::solve_harmonic_modes(mesh, steel, {n, fe::HarmonicFamily::cos_family, fe::MidPlaneSymmetry::none},
                                            std::pow(2 * pi * 4000, 2), 1.0);
    // FE bending modes: u_y carries most of the kinetic energy.
    std::vector<double> bending;
    for (int k = 0; k < m.shapes.cols(); ++k) {
      double axial = 0, all = 0;
      for (int i = 0; i < mesh.node_count(); ++i)
        for (int c = 0; c < 3; ++c) all += std::pow(m.shapes(3 * i + c, k), 2), axial += c == 2 ? std::pow(m.shapes(3 * i + 2, k), 2) : 0.0;
      if (axial > 0.9 * all && m.omega2[k] > 1.0) bending.push_back(std::sqrt(m.omega2[k]) / (2 * pi));
    }
    REQUIRE(bending.size() >= std::min<std::size_t>(2, exact.size()));
    for (std::size_t k = 0; k < std::min<std::size_t>(2, exact.size()); ++k) {
      MESSAGE("annular disc n = " << n << " mode " << k + 1 << ": FE " << bending[k] << " Hz, Kirchhoff " << exact[k] << " Hz");
      // Kirchhoff neglects shear and rotary inertia: relative error O((k h)²) ≲ 0.5 % here.
      CHECK(bending[k] == doctest::Approx(exact[k]).epsilon(1e-2));
      CHECK(bending[k] <= exact[k] * 1.001);  // 3D elasticity is softer than Kirchhoff (up to FE error)
    }
  }
}

}  // namespace test_axisymmetric_elements
