// Wheelset models: modal basis of the default 920 mm wheelset (orthonormality, published
// frequency ranges), the Eulerian rotating model (Ω = 0 limit, forward/backward waves against an
// independent co-rotating (Lagrangian) formulation, ω0 ± nΩ), the rigid-body limit against the
// rigid wheelset, loads, suspension, point kinematics and the implicit operator.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "model/fe/axisymmetric_element.hpp"
#include "model/fe/axisymmetric_modes.hpp"
#include "model/geometry/wheelset_section.hpp"
#include "model/system/csc_matrix.hpp"
#include "model/wheelset/flexible_wheelset.hpp"
#include "model/wheelset/modal_basis.hpp"
#include "model/wheelset/modes_listing.hpp"
#include "model/wheelset/rigid_wheelset.hpp"

namespace test_wheelset_models {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;
using namespace wtsim::wheelset;
using cd = std::complex<double>;

namespace {
constexpr double pi = std::numbers::pi;
const double V300 = 300 / 3.6;  // m/s

std::shared_ptr<const WheelsetModalBasis> default_basis(double fmax) {
  const auto section = geometry::build_wheelset_section(geometry::default_wheelset_parameters());
  ModalBasisOptions o;
  o.max_frequency = fmax;
  return std::make_shared<const WheelsetModalBasis>(build_modal_basis(section, o));
}

/// Positive imaginary parts (rad/s, above 1e-3) of the eigenvalues of [[0, I], [−K, −C]].
std::vector<double> first_order_frequencies(const Eigen::MatrixXd& K, const Eigen::MatrixXd& C) {
  const int m = static_cast<int>(K.rows());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(2 * m, 2 * m);
  J.topRightCorner(m, m).setIdentity();
  J.bottomLeftCorner(m, m) = -K;
  J.bottomRightCorner(m, m) = -C;
  Eigen::EigenSolver<Eigen::MatrixXd> es(J);
  std::vector<double> w;
  for (int i = 0; i < 2 * m; ++i)
    if (es.eigenvalues()[i].imag() > 1e-3) w.push_back(es.eigenvalues()[i].imag());
  std::sort(w.begin(), w.end());
  return w;
}

Eigen::MatrixXd sub(const Eigen::MatrixXd& A, const std::vector<int>& idx) {
  Eigen::MatrixXd S(idx.size(), idx.size());
  for (std::size_t i = 0; i < idx.size(); ++i)
    for (std::size_t j = 0; j < idx.size(); ++j) S(i, j) = A(idx[i], idx[j]);
  return S;
}

}  // namespace

TEST_CASE("wheelset modes: orthonormal basis, rigid modes, pairs, and published 920 mm wheelset ranges") {
  const auto b = default_basis(3000.0);
  MESSAGE(b->size() << " modes to 3 kHz in " << b->build_seconds << " s");
  int rigid = 0;
  for (int k = 0; k < b->size(); ++k) rigid += b->is_rigid(k);
  CHECK(rigid == 6);  // axial, spin (n = 0); two translations, two rotations across the axle (n = 1)
  // Mass orthonormality over the whole body by quadrature: same (n, symmetry, family) shapes.
  std::map<std::tuple<int, int, int>, std::vector<int>> cls;
  for (int k = 0; k < b->size(); ++k) cls[{b->harmonic[k], b->symmetry[k], b->family[k]}].push_back(k);
  std::vector<fe::ElementSample> samples;
  double worst = 0;
  for (const auto& [key, idx] : cls) {
    const int n = std::get<0>(key), fam = std::get<2>(key);
    const auto w = fe::harmonic_weights(n, fam ? fe::HarmonicFamily::sin_family : fe::HarmonicFamily::cos_family);
    Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(idx.size(), idx.size());
    for (int e = 0; e < b->mesh.element_count(); ++e) {
      fe::element_samples(b->mesh, e, samples);
      for (const auto& s : samples) {
        std::vector<double> R(idx.size()), T(idx.size()), Y(idx.size());
        for (std::size_t i = 0; i < idx.size(); ++i) interpolate_shape(*b, b->shape[idx[i]], e, s.N, R[i], T[i], Y[i]);
        for (std::size_t i = 0; i < idx.size(); ++i)
          for (std::size_t j = 0; j < idx.size(); ++j)
            gram(i, j) += 2 * b->material.density * s.weight * (w.a * (R[i] * R[j] + Y[i] * Y[j]) + w.b * T[i] * T[j]);
      }
    }
    worst = std::max(worst, (gram - Eigen::MatrixXd::Identity(idx.size(), idx.size())).cwiseAbs().maxCoeff());
  }
  CHECK(worst < 1e-8);
  // Each n ≥ 1 mode comes as a cos/sin pair with one frequency and one shape.
  for (int k = 0; k < b->size(); ++k)
    if (b->harmonic[k] >= 1 && b->family[k] == 0) {
      REQUIRE(k + 1 < b->size());
      CHECK(b->family[k + 1] == 1);
      CHECK(b->shape[k + 1] == b->shape[k]);
    }
  // Published orders of magnitude for 920 mm solid-web wheelsets (facts_profiles_standards.md
  // §4.3, marked unverified [U]): first torsion 60–80 Hz, first axle bending 80–110 Hz, wheel
  // axial 0-nodal-circle modes n = 2: 350–450 Hz, n = 3 ≈ 1.0 kHz, n = 4 ≈ 1.8 kHz, n = 5 ≈ 2.7 kHz,
  // radial modes from ≈ 2 kHz. Our section is generic (not a drawing of the paper's wheelset), so
  // the test accepts ±20 % around the published bands: it catches factor errors (mass
  // normalisation, θ weights, units), not geometry details.
  const auto listing = list_modes(*b);
  auto lowest = [&](const char* type, int n) {
    for (const auto& e : listing)
      if (e.type == type && (n < 0 || e.harmonic == n)) return e.frequency_hz;
    return -1.0;
  };
  const double torsion = lowest("torsion", 0), bending = lowest("axle bending", 1);
  MESSAGE("first torsion " << torsion << " Hz, first axle bending " << bending << " Hz, wheel axial n=2..5: "
                           << lowest("wheel axial", 2) << ", " << lowest("wheel axial", 3) << ", " << lowest("wheel axial", 4)
                           << ", " << lowest("wheel axial", 5) << " Hz, first wheel radial (n>=2) " << lowest("wheel radial", 2));
  CHECK(torsion > 0.8 * 60);
  CHECK(torsion < 1.2 * 80);
  CHECK(bending > 0.8 * 80);
  CHECK(bending < 1.2 * 110);
  CHECK(lowest("wheel axial", 2) > 0.8 * 350);
  CHECK(lowest("wheel axial", 2) < 1.2 * 450);
  CHECK(lowest("wheel axial", 3) == doctest::Approx(1000).epsilon(0.2));
  CHECK(lowest("wheel axial", 4) == doctest::Approx(1800).epsilon(0.2));
  CHECK(lowest("wheel axial", 5) == doctest::Approx(2700).epsilon(0.2));
  CHECK(lowest("wheel radial", 2) > 0.8 * 2000);
}

TEST_CASE("wheelset rotation: Omega = 0 gives the non-rotating modes, forward/backward waves match a co-rotating formulation") {
  const auto b = default_basis(2500.0);
  FlexibleWheelset still(b, {});
  const Eigen::VectorXd w = Eigen::Map<const Eigen::VectorXd>(b->omega.data(), b->size());
  CHECK((still.effective_stiffness() - Eigen::MatrixXd(w.array().square().matrix().asDiagonal())).cwiseAbs().maxCoeff() == 0.0);
  CHECK(still.effective_damping().cwiseAbs().maxCoeff() == 0.0);
  CHECK((still.gyroscopic() + still.gyroscopic().transpose()).cwiseAbs().maxCoeff() < 1e-12);

  FlexibleWheelsetOptions o;
  o.speed = V300;
  FlexibleWheelset fw(b, o);
  const double Om = fw.spin_speed();
  CHECK(Om == doctest::Approx(V300 / 0.46));
  // Co-rotating (Lagrangian) frame: q̈ + 2Ω G_r q̇ + (Λ + Ω²(K_σ − M_c)) q = 0 with the Coriolis
  // matrix G_r = ∫ρ φ_a·(e_Y × φ_b) and the spin softening M_c = ∫ρ (e_Y × φ_a)·(e_Y × φ_b),
  // computed here from the shapes. A body-fixed wave of frequency ω_r travelling forward appears
  // in the fixed frame at ω_r + nΩ, a backward one at |ω_r − nΩ|. The Eulerian model must give
  // the same fixed-frame frequencies (the harmonic basis is closed under rotation: exact).
  std::vector<fe::ElementSample> samples;
  for (int n : {1, 2, 3}) {
    std::vector<int> idx;
    for (int k = 0; k < b->size(); ++k)
      if (b->harmonic[k] == n && b->symmetry[k] == 1) idx.push_back(k);
    const int m = static_cast<int>(idx.size());
    Eigen::MatrixXd Gr = Eigen::MatrixXd::Zero(m, m), Mc = Gr;
    for (int e = 0; e < b->mesh.element_count(); ++e) {
      fe::element_samples(b->mesh, e, samples);
      for (const auto& s : samples) {
        std::vector<double> R(m), T(m), Y(m);
        for (int i = 0; i < m; ++i) interpolate_shape(*b, b->shape[idx[i]], e, s.N, R[i], T[i], Y[i]);
        const double wq = 2 * b->material.density * s.weight * pi;
        for (int i = 0; i < m; ++i)
          for (int j = 0; j < m; ++j) {
            const bool ci = b->family[idx[i]] == 0, cj = b->family[idx[j]] == 0;
            if (ci == cj) Mc(i, j) += wq * (R[i] * R[j] + T[i] * T[j]);
            else Gr(i, j) += (ci ? 1.0 : -1.0) * wq * (R[i] * T[j] + T[i] * R[j]);
          }
      }
    }
    const Eigen::MatrixXd Kr = sub(Eigen::MatrixXd(w.array().square().matrix().asDiagonal()), idx) +
                               Om * Om * (sub(fw.stress_stiffness(), idx) - Mc);
    // Lagrangian eigenpairs with their travelling direction.
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(2 * m, 2 * m);
    J.topRightCorner(m, m).setIdentity();
    J.bottomLeftCorner(m, m) = -Kr;
    J.bottomRightCorner(m, m) = -2 * Om * Gr;
    Eigen::EigenSolver<Eigen::MatrixXd> es(J);
    std::vector<double> lagrangian_fixed;
    for (int l = 0; l < 2 * m; ++l) {
      const cd lam = es.eigenvalues()[l];
      if (lam.imag() <= 1e-3) continue;
      const Eigen::VectorXcd a = es.eigenvectors().col(l).head(m);
      double dir = 0;  // Σ Im(conj(a_c) a_s) over pairs: < 0 forward
      for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j)
          if (b->family[idx[i]] == 0 && b->family[idx[j]] == 1 && b->shape[idx[i]] == b->shape[idx[j]])
            dir += (std::conj(a[i]) * a[j]).imag();
      const double f = dir < 0 ? lam.imag() + n * Om : std::abs(lam.imag() - n * Om);
      if (f > 1e-3) lagrangian_fixed.push_back(f);
    }
    std::sort(lagrangian_fixed.begin(), lagrangian_fixed.end());
    const auto eulerian = first_order_frequencies(sub(fw.effective_stiffness(), idx), sub(fw.effective_damping(), idx));
    REQUIRE(eulerian.size() == lagrangian_fixed.size());
    double worst = 0;
    for (std::size_t i = 0; i < eulerian.size(); ++i) worst = std::max(worst, std::abs(eulerian[i] / lagrangian_fixed[i] - 1));
    MESSAGE("n = " << n << ": " << eulerian.size() << " fixed-frame frequencies, Eulerian vs co-rotating worst relative difference " << worst);
    CHECK(worst < 1e-7);
  }
  // ω0 ± nΩ: wheel axial modes n = 2, 3 split by 2 g Ω with g = G_cs (n minus the small Coriolis
  // term), and the isolated-pair formula ω± = sqrt(k + g²Ω²) ± gΩ, k = ω0² + Ω²(K_σ − A).
  const auto listing = list_modes(*b, &fw);
  int checked = 0;
  for (const auto& e : listing) {
    if (e.type != "wheel axial" || e.harmonic < 2 || e.harmonic > 3 || e.symmetry != "symmetric" || !e.has_split) continue;
    const int c = e.index, s = e.index + 1, n = e.harmonic;
    const double g = fw.gyroscopic()(c, s), k = fw.effective_stiffness()(c, c);
    const double fp = (std::sqrt(k + g * g * Om * Om) + g * Om) / (2 * pi), fm = (std::sqrt(k + g * g * Om * Om) - g * Om) / (2 * pi);
    MESSAGE("n = " << n << " wheel axial " << e.frequency_hz << " Hz: forward " << e.forward_hz << " (pair formula " << fp
                   << "), backward " << e.backward_hz << " (" << fm << "); ω0 ± nΩ = " << e.frequency_hz + n * Om / (2 * pi)
                   << " / " << e.frequency_hz - n * Om / (2 * pi) << " Hz, g = " << g);
    CHECK(std::abs(g - n) < 0.1 * n);  // Coriolis correction of an axial mode: small
    CHECK(e.forward_hz == doctest::Approx(fp).epsilon(5e-3));   // coupling to other shapes of the block: < 0.5 %
    CHECK(e.backward_hz == doctest::Approx(fm).epsilon(5e-3));
    CHECK((e.forward_hz - e.backward_hz) == doctest::Approx(2 * n * Om / (2 * pi)).epsilon(0.1));
    ++checked;
  }
  CHECK(checked >= 2);
}

TEST_CASE("wheelset rigid-body limit: the flexible model's rigid modes reproduce the spinning rigid wheelset") {
  const auto section = geometry::build_wheelset_section(geometry::default_wheelset_parameters());
  ModalBasisOptions mo;
  mo.max_frequency = 300.0;
  const auto b = std::make_shared<const WheelsetModalBasis>(build_modal_basis(section, mo));
  FlexibleWheelsetOptions fo;
  fo.speed = V300;
  FlexibleWheelset fw(b, fo);
  RigidWheelset rw(section, {V300, {}, {}});
  CHECK(fw.mass() == doctest::Approx(rw.mass()).epsilon(1e-12));
  CHECK(fw.polar_inertia() == doctest::Approx(rw.polar_inertia()).epsilon(1e-12));
  CHECK(fw.transverse_inertia() == doctest::Approx(rw.transverse_inertia()).epsilon(1e-12));
  std::vector<int> rigid;
  for (int k = 0; k < b->size(); ++k)
    if (b->is_rigid(k)) rigid.push_back(k);
  REQUIRE(rigid.size() == 6);
  const Eigen::MatrixXd K = sub(fw.effective_stiffness(), rigid), C = sub(fw.effective_damping(), rigid);
  // With stress stiffening the centrifugal terms cancel on rigid motions: the rows of K_σ − A
  // of the rigid modes vanish (also their coupling to elastic modes; A itself is O(1) there).
  const Eigen::MatrixXd KsA = fw.stress_stiffness() - fw.convective();
  for (int k : rigid) CHECK(KsA.row(k).cwiseAbs().maxCoeff() < 1e-9);
  CHECK(fw.convective().cwiseAbs().maxCoeff() > 0.1);
  CHECK(K.cwiseAbs().maxCoeff() < 1e-9 * fw.spin_speed() * fw.spin_speed());
  // Nutation of the free spinning body: ω = I_p Ω / I_t.
  const auto wn = first_order_frequencies(K, C);
  REQUIRE(wn.size() == 1);
  CHECK(wn[0] == doctest::Approx(rw.polar_inertia() * fw.spin_speed() / rw.transverse_inertia()).epsilon(1e-9));
  // Dynamic compliance at the left contact point at 3 Hz (near the 5.3 Hz nutation, so sensitive
  // to the sign and size of the gyroscopic coupling). The rigid model has no longitudinal
  // translation: add it analytically (uncoupled, 1/(−m ω²) along X).
  const SpatialPoint contact{0.46, 0.75, pi};
  PointKinematics pf(fw.dof_count()), pr(rw.dof_count());
  fw.evaluate_point(contact, pf);
  rw.evaluate_point(contact, pr);
  const double om = 2 * pi * 3.0;
  Eigen::Matrix<double, 3, 6> Pf;
  for (int i = 0; i < 6; ++i) Pf.col(i) = pf.P.col(rigid[i]);
  const Eigen::MatrixXcd Hf = Pf.cast<cd>() *
                              (K.cast<cd>() - om * om * Eigen::MatrixXcd::Identity(6, 6) + cd(0, om) * C.cast<cd>()).inverse() *
                              Pf.transpose().cast<cd>();
  Eigen::MatrixXcd Hr = pr.P.cast<cd>() *
                        (rw.stiffness_matrix().cast<cd>() - om * om * rw.mass_matrix().cast<cd>() +
                         cd(0, om) * rw.damping_matrix().cast<cd>()).inverse() *
                        pr.P.transpose().cast<cd>();
  Hr(0, 0) += 1.0 / (-rw.mass() * om * om);
  const double err = (Hf - Hr).cwiseAbs().maxCoeff() / Hr.cwiseAbs().maxCoeff();
  MESSAGE("rigid-body limit: contact compliance relative difference " << err << ", nutation " << wn[0] / (2 * pi) << " Hz");
  CHECK(err < 1e-8);
  // Material velocity of rigid motions at the contact point (P' terms) agrees too.
  Eigen::Matrix<double, 3, 6> Pt;
  for (int i = 0; i < 6; ++i) Pt.col(i) = pf.P_theta.col(rigid[i]);
  // Map rigid-model DOF to flexible rigid coordinates by least squares on the displacement at
  // three points, then compare P' (exact rigid fields → exact agreement).
  Eigen::MatrixXd A(9, 6), Bm(9, 5);
  const SpatialPoint pts[3] = {{0.46, 0.75, pi}, {0.3, -0.745, 1.0}, {0.05, 0.2, 2.5}};
  for (int p = 0; p < 3; ++p) {
    fw.evaluate_point(pts[p], pf);
    rw.evaluate_point(pts[p], pr);
    for (int i = 0; i < 6; ++i) A.block(3 * p, i, 3, 1) = pf.P.col(rigid[i]);
    Bm.block(3 * p, 0, 3, 5) = pr.P;
  }
  const Eigen::MatrixXd T = A.colPivHouseholderQr().solve(Bm);  // flexible coordinates per rigid DOF
  CHECK((A * T - Bm).cwiseAbs().maxCoeff() < 1e-10);
  fw.evaluate_point(contact, pf);
  rw.evaluate_point(contact, pr);
  CHECK((Pt * T - pr.P_theta).cwiseAbs().maxCoeff() < 1e-9);
}

TEST_CASE("wheelset loads, suspension, point kinematics and the implicit operator") {
  const auto section = geometry::build_wheelset_section(geometry::default_wheelset_parameters());
  ModalBasisOptions mo;
  mo.max_frequency = 1200.0;
  const auto b = std::make_shared<const WheelsetModalBasis>(build_modal_basis(section, mo));
  FlexibleWheelsetOptions fo;
  fo.speed = V300;
  fo.loss_factor = 0.02;
  FlexibleWheelset fw(b, fo);
  const int m = fw.dof_count();
  // Centre acceleration from the constant loads: the rigid part is −axle load / mass vertically.
  PointKinematics centre(m);
  fw.evaluate_point({0.0, 0.0, 0.0}, centre);
  Eigen::VectorXd a_rigid = Eigen::VectorXd::Zero(m);
  for (int k = 0; k < m; ++k)
    if (b->is_rigid(k)) a_rigid[k] = fw.constant_acceleration()[k];
  const Eigen::Vector3d acc = centre.P * a_rigid;
  CHECK(acc.z() == doctest::Approx(-120e3 / 1375.0).epsilon(1e-9));
  CHECK(std::abs(acc.x()) < 1e-9);
  CHECK(std::abs(acc.y()) < 1e-9);
  RigidWheelset rw(section, {V300, {}, {}});
  CHECK(rw.constant_acceleration()[RigidWheelset::vertical] == doctest::Approx(-120e3 / 1375.0));
  CHECK_THROWS_WITH_AS(FlexibleWheelset(b, {V300, 0.0, true, {1e3, 9.81}, {}}), doctest::Contains("below the wheelset weight"),
                       std::invalid_argument);

  // Mirror: the field is continuous across the mid-plane.
  PointKinematics p1(m), p2(m);
  fw.evaluate_point({0.05, 1e-7, 0.7}, p1);
  fw.evaluate_point({0.05, -1e-7, 0.7}, p2);
  CHECK((p1.P - p2.P).cwiseAbs().maxCoeff() < 1e-4 * p1.P.cwiseAbs().maxCoeff());
  // Point force → generalized force is the transpose: virtual work F·(P δq) = (PᵀF)·δq.
  std::mt19937 rng(3);
  std::normal_distribution<double> nd;
  Eigen::VectorXd dq(m), Q = Eigen::VectorXd::Zero(m);
  for (int k = 0; k < m; ++k) dq[k] = nd(rng);
  const Eigen::Vector3d F(1e3, -2e4, 6e4);
  fw.evaluate_point({0.46, 0.75, pi}, p1);
  p1.add_generalized_force(F, Q.data());
  CHECK(F.dot(p1.displacement(dq.data())) == doctest::Approx(Q.dot(dq)).epsilon(1e-12));
  CHECK_THROWS_AS(fw.evaluate_point({0.6, 0.75, pi}, p1), std::out_of_range);

  // Implicit operator: J y = [q̇; −K_eff q − C_eff q̇], block structure per (n, symmetry).
  std::vector<system::Triplet> t;
  fw.append_implicit_triplets(0, m, t);
  const auto J = system::csc_from_triplets(2 * m, 2 * m, t, true);
  Eigen::VectorXd y(2 * m), jy = Eigen::VectorXd::Zero(2 * m);
  for (int i = 0; i < 2 * m; ++i) y[i] = nd(rng);
  J.multiply_add(y.data(), jy.data());
  CHECK((jy.head(m) - y.tail(m)).cwiseAbs().maxCoeff() == 0.0);
  const Eigen::VectorXd ref = -fw.effective_stiffness() * y.head(m) - fw.effective_damping() * y.tail(m);
  CHECK((jy.tail(m) - ref).cwiseAbs().maxCoeff() < 1e-12 * ref.cwiseAbs().maxCoeff());
  for (const auto& e : t)
    if (e.row >= m) {
      const int i = e.row - m, j = e.col % m;
      CHECK((b->harmonic[i] == b->harmonic[j] && b->symmetry[i] == b->symmetry[j]));
    }
  // Modal damping: loss factor η gives C_kk = η ω_k.
  const int k_el = 10;
  CHECK(fw.effective_damping()(k_el, k_el) == doctest::Approx(0.02 * b->omega[k_el]));

  // Primary suspension: rigid vertical bounce at sqrt(2 k_z / m); the flexible wheelset, whose
  // axle bends a little between the journals, slightly below (within 1 %).
  PrimarySuspension s;
  s.vertical_stiffness = 1e6;
  const double bounce = std::sqrt(2 * s.vertical_stiffness / 1375.0);
  RigidWheelset rs(section, {0.0, {}, s});
  Eigen::Matrix<double, 5, 5> Kr = rs.mass_matrix().inverse() * rs.stiffness_matrix();
  CHECK(Kr(RigidWheelset::vertical, RigidWheelset::vertical) == doctest::Approx(bounce * bounce));
  FlexibleWheelset fs(b, {0.0, 0.0, true, {}, s});
  const auto wf = first_order_frequencies(fs.effective_stiffness(), fs.effective_damping());
  REQUIRE(!wf.empty());
  MESSAGE("suspension bounce: rigid " << bounce / (2 * pi) << " Hz, flexible lowest " << wf[0] / (2 * pi) << " Hz");
  CHECK(wf[0] <= bounce * (1 + 1e-9));
  CHECK(wf[0] > 0.99 * bounce);
}

TEST_CASE("wheelset modes listing: labels and forward/backward columns") {
  const auto b = default_basis(800.0);
  FlexibleWheelsetOptions o;
  o.speed = V300;
  FlexibleWheelset fw(b, o);
  const auto listing = list_modes(*b, &fw);
  const std::string text = format_mode_listing(listing);
  MESSAGE("\n" << text);
  CHECK(text.find("rigid spin") != std::string::npos);
  CHECK(text.find("torsion") != std::string::npos);
  CHECK(text.find("axle bending") != std::string::npos);
  CHECK(text.find("wheel axial") != std::string::npos);
  for (const auto& e : listing)
    if (e.harmonic >= 1 && !b->is_rigid(e.index)) {
      CHECK(e.has_split);
      CHECK(e.forward_hz > e.frequency_hz);
      CHECK(e.backward_hz < e.frequency_hz);
    }
}

TEST_CASE("wheelset from a user outline: tri6 section, modal basis, rotating model and rigid limit") {
  // Half-section: solid axle r ≤ 0.08 to y = 1.0, a plain disc wheel 0.06 thick out to 0.45 at y = 0.75.
  const geometry::SectionOutline outline{{0.0, 0.08, 0.08, 0.45, 0.45, 0.08, 0.08, 0.0},
                                         {0.0, 0.0, 0.72, 0.72, 0.78, 0.78, 1.0, 1.0}};
  const fe::AxisymmetricMaterial steel{};
  const auto section = geometry::build_outline_section(outline, steel, 0.03, 0.45, 0.95);
  ModalBasisOptions mo;
  mo.max_frequency = 600.0;
  const auto b = std::make_shared<const WheelsetModalBasis>(build_modal_basis(section, mo));
  int rigid = 0;
  for (int k = 0; k < b->size(); ++k) rigid += b->is_rigid(k);
  CHECK(rigid == 6);
  FlexibleWheelsetOptions fo;
  fo.speed = V300;
  fo.loads.axle_load = 2e4;
  FlexibleWheelset fw(b, fo);
  const auto mp = geometry::section_mass_properties(section.mesh, steel.density, true);
  CHECK(fw.mass() == doctest::Approx(mp.mass).epsilon(1e-12));
  std::vector<int> idx;
  for (int k = 0; k < b->size(); ++k)
    if (b->is_rigid(k)) idx.push_back(k);
  const auto wn = first_order_frequencies(sub(fw.effective_stiffness(), idx), sub(fw.effective_damping(), idx));
  REQUIRE(wn.size() == 1);
  CHECK(wn[0] == doctest::Approx(mp.polar_inertia * fw.spin_speed() / mp.transverse_inertia).epsilon(1e-9));
  const auto listing = list_modes(*b, &fw);
  CHECK(listing.size() >= 8);
}

TEST_CASE("wheelset mesh convergence: first torsion, axle bending and n = 2 wheel mode with h = 40, 20, 10 mm") {
  // The sharp web–hub / web–rim corners are stress singularities, so the rate is far below the
  // O(h^4) of smooth problems (see the cylinder test); the test requires convergence (smaller
  // change at each halving) and the default 20 mm mesh within 1 % of the 10 mm one.
  const fe::HarmonicProblem problems[3] = {{0, fe::HarmonicFamily::sin_family, fe::MidPlaneSymmetry::antisymmetric},
                                           {1, fe::HarmonicFamily::cos_family, fe::MidPlaneSymmetry::symmetric},
                                           {2, fe::HarmonicFamily::cos_family, fe::MidPlaneSymmetry::symmetric}};
  const std::string names[3] = {"torsion", "axle bending", "wheel n = 2"};
  double f[3][3];
  const double hs[3] = {0.04, 0.02, 0.01};
  for (int i = 0; i < 3; ++i) {
    auto p = geometry::default_wheelset_parameters();
    p.element_size = hs[i], p.tread_element_size = hs[i] / 2.5;
    const auto s = geometry::build_wheelset_section(p);
    for (int j = 0; j < 3; ++j) {
      const auto m = fe::solve_harmonic_modes(s.mesh, s.material, problems[j], std::pow(2 * pi * 500, 2), 2.0);
      double lowest = 0;
      for (double w2 : m.omega2)
        if (w2 > std::pow(2 * pi, 2)) {
          lowest = std::sqrt(w2) / (2 * pi);
          break;
        }
      f[j][i] = lowest;
    }
  }
  for (int j = 0; j < 3; ++j) {
    MESSAGE(names[j] << ": " << f[j][0] << " / " << f[j][1] << " / " << f[j][2] << " Hz at h = 40 / 20 / 10 mm");
    CHECK(std::abs(f[j][1] - f[j][2]) < std::abs(f[j][0] - f[j][1]));
    CHECK(f[j][1] == doctest::Approx(f[j][2]).epsilon(0.01));
  }
}

TEST_CASE("wheelset with a hollow axle: bore, mass fit, journal loads and springs on the bore circle") {
  auto p = geometry::default_wheelset_parameters();
  p.axle_bore_radius = 0.03;  // Ø 60 mm bore
  p = geometry::fit_brake_disc_thickness(p, 1375.0);
  const auto section = geometry::build_wheelset_section(p);
  for (int e = 0; e < section.mesh.element_count(); ++e)
    for (int k = 0; k < 8; ++k) CHECK(section.mesh.r[section.mesh.elements[e][k]] >= 0.03 - 1e-12);
  const auto mp = geometry::section_mass_properties(section.mesh, 7850, true);
  CHECK(mp.mass == doctest::Approx(1375.0).epsilon(1e-10));
  ModalBasisOptions mo;
  mo.max_frequency = 400.0;
  const auto b = std::make_shared<const WheelsetModalBasis>(build_modal_basis(section, mo));
  PrimarySuspension s;
  s.vertical_stiffness = 1e6;
  FlexibleWheelset fw(b, {0.0, 0.0, true, {}, s});
  // The rigid part of the constant acceleration at the centre is −axle load / mass.
  PointKinematics c(fw.dof_count());
  fw.evaluate_point({0.031, 0.0, 0.0}, c);  // just inside the bore wall at the mid-plane
  Eigen::VectorXd a = Eigen::VectorXd::Zero(fw.dof_count());
  for (int k = 0; k < b->size(); ++k)
    if (b->is_rigid(k) && b->harmonic[k] == 1 && b->symmetry[k] == 1) a[k] = fw.constant_acceleration()[k];
  CHECK((c.P * a).z() == doctest::Approx(-120e3 / 1375.0).epsilon(1e-9));
  const auto wf = first_order_frequencies(fw.effective_stiffness(), fw.effective_damping());
  REQUIRE(!wf.empty());
  CHECK(wf[0] == doctest::Approx(std::sqrt(2e6 / 1375.0)).epsilon(0.01));
  CHECK_THROWS_WITH_AS(geometry::build_wheelset_section([&] {
                         auto q = p;
                         q.axle_bore_radius = 0.06;
                         return q;
                       }()),
                       doctest::Contains("axle bore radius"), std::invalid_argument);
}

}  // namespace test_wheelset_models
