#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "model/fe/polygon_mesher.hpp"
#include "model/rail/cyclic_rail_basis.hpp"
#include "model/rail/rail_point_probe.hpp"
#include "model/rail/safe_section.hpp"
#include "model/rail/timoshenko_section.hpp"
#include "tests/rail/uic60_beam_properties.hpp"
#include "tests/fe/test_shapes.hpp"

namespace test_cyclic_rail_basis {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {

std::shared_ptr<const rail::SectionModel> small_safe() {
  return std::make_shared<rail::SafeSection>(fe::mesh_polygon(test::rectangle(0.05, 0.1), 0.02), fe::IsotropicMaterial{});
}

std::shared_ptr<const rail::SectionModel> uic60_beam() {
  auto p = test::uic60_beam_properties();
  p.z_ref = 0.0809;
  return std::make_shared<rail::TimoshenkoSection>(p, fe::IsotropicMaterial{});
}

// D̃_ab = ∫ρΦ_a·∂Φ_b/∂x dV and ∫ρΦ_a·Φ_b dV evaluated independently: section mass matrix in
// (y, z), periodic trapezoid rule in x (exact for trigonometric polynomials of degree < nx)
// and central differences for ∂/∂x (relative error (kδ)²/6 ≈ 1e-12).
void check_convective_matrices(const rail::CyclicRailBasis& b) {
  const int nm = b.mode_count(), nd = b.section().dof_count();
  const Eigen::SparseMatrix<double> m = b.section().mass_matrix();
  const double len = b.window().length;
  const int nx = 64;
  REQUIRE(2 * b.modes().back().n < nx);
  Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(nm, nm), d = Eigen::MatrixXd::Zero(nm, nm), a = Eigen::MatrixXd::Zero(nm, nm);
  Eigen::MatrixXd phi(nd, nm), dphi(nd, nm);
  Eigen::VectorXd p1(nd), p2(nd);
  const double delta = 1e-6 * len;
  for (int ix = 0; ix < nx; ++ix) {
    const double x = len * ix / nx;
    for (int i = 0; i < nm; ++i) {
      b.mode_dofs_at(i, x, phi.col(i));
      b.mode_dofs_at(i, x + delta, p1);
      b.mode_dofs_at(i, x - delta, p2);
      dphi.col(i) = (p1 - p2) / (2 * delta);
    }
    const Eigen::MatrixXd mphi = m * phi, mdphi = m * dphi;
    mass += (len / nx) * phi.transpose() * mphi;
    d += (len / nx) * phi.transpose() * mdphi;
    a += (len / nx) * dphi.transpose() * mdphi;
  }
  Eigen::MatrixXd d_basis = Eigen::MatrixXd::Zero(nm, nm), a_basis = Eigen::MatrixXd::Zero(nm, nm);
  for (const auto& t : b.convective_d_triplets()) d_basis(t.row, t.col) += t.value;
  for (const auto& t : b.convective_a_triplets()) a_basis(t.row, t.col) += t.value;
  const double kmax = b.modes().back().wavenumber;
  CHECK((mass - Eigen::MatrixXd::Identity(nm, nm)).cwiseAbs().maxCoeff() < 1e-9);
  CHECK((d - d_basis).cwiseAbs().maxCoeff() < 1e-7 * kmax);
  CHECK((a - a_basis).cwiseAbs().maxCoeff() < 1e-7 * kmax * kmax);
  // structure: D̃ skew, Ã symmetric PSD, both 2×2 block diagonal per (n, j)
  CHECK((d_basis + d_basis.transpose()).norm() == 0.0);
  CHECK((a_basis - a_basis.transpose()).norm() == 0.0);
  CHECK(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a_basis).eigenvalues().minCoeff() >= 0.0);
  for (const auto& t : b.convective_d_triplets()) CHECK(b.modes()[t.row].pair == b.modes()[t.col].pair);
  for (const auto& t : b.convective_a_triplets()) CHECK(t.row == t.col);
}

}  // namespace

TEST_CASE("cyclic window: L must be a whole number of sleeper bays") {
  CHECK(rail::make_cyclic_window(48.0, 0.6).bays == 80);
  CHECK_THROWS_WITH_AS(rail::make_cyclic_window(48.2, 0.6), doctest::Contains("nearest valid L = 48 m (80 bays)"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(rail::make_cyclic_window(48.35, 0.6), doctest::Contains("nearest valid L = 48.6 m"),
                       std::invalid_argument);
  CHECK_THROWS_AS(rail::make_cyclic_window(-1.0, 0.6), std::invalid_argument);
}

TEST_CASE("cyclic basis: mass-normalised modes, D skew and A = k^2 per (n, j) block, verified by quadrature") {
  rail::CyclicRailOptions o;
  o.length = 1.2;
  o.f_max = 20000.0;
  const rail::CyclicRailBasis safe(small_safe(), o);
  MESSAGE("SAFE basis: ", safe.mode_count(), " modes, harmonics n < ", safe.estimate().harmonic_end);
  REQUIRE(safe.mode_count() > 20);
  check_convective_matrices(safe);
  o.length = 6.0;
  o.f_max = 3000.0;
  const rail::CyclicRailBasis beam(uic60_beam(), o);
  MESSAGE("Timoshenko basis: ", beam.mode_count(), " modes");
  check_convective_matrices(beam);
  // the mode list: cos/sin pairs share n, j and ω; frequencies ≤ f_max
  for (int i = 0; i < beam.mode_count(); ++i) {
    const auto& m = beam.modes()[i];
    CHECK(m.frequency_hz() <= o.f_max);
    if (m.family == rail::ModeFamily::Sin) {
      CHECK(beam.modes()[i - 1].family == rail::ModeFamily::Cos);
      CHECK(beam.modes()[i - 1].omega == m.omega);
    }
  }
}

TEST_CASE("cyclic basis: mode count estimate matches the built basis, and huge bases are refused") {
  rail::CyclicRailOptions o;
  o.length = 1.2;
  o.f_max = 20000.0;
  const rail::CyclicRailBasis safe(small_safe(), o);
  CHECK(safe.estimate().exact);
  CHECK(safe.estimate().modes == safe.mode_count());
  // sampled estimate (n_end > 65): trapezoid over a step function; each of the 6 beam branches
  // ends once, costing at most ½Δn harmonics × 2 families of error
  o.length = 48.0;
  o.f_max = 10000.0;
  const rail::CyclicRailBasis beam(uic60_beam(), o);
  REQUIRE(!beam.estimate().exact);
  const double dn = (beam.estimate().harmonic_end - 2) / 32.0;
  MESSAGE("Timoshenko 48 m to 10 kHz: ", beam.mode_count(), " modes, estimate ", beam.estimate().modes);
  CHECK(std::abs(beam.estimate().modes - beam.mode_count()) <= 6 * dn);
  o.max_modes = 100;
  CHECK_THROWS_WITH_AS(rail::CyclicRailBasis(uic60_beam(), o), doctest::Contains("needs about"), std::invalid_argument);
}

TEST_CASE("moving frame: a free wave of wavenumber k has frequencies w(k) +/- V k (first-order operator eigenvalues)") {
  for (bool material_rate : {false, true}) {
    rail::CyclicRailOptions o;
    o.length = 6.0;
    o.f_max = 3000.0;
    o.loss_factor = material_rate ? 0.012 : 0.0;
    o.damping_on_material_rate = material_rate;
    const rail::CyclicRailBasis b(uic60_beam(), o);
    const double v = 80.0;
    const int nm = b.mode_count();
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(2 * nm, 2 * nm);
    for (const auto& t : b.implicit_operator_triplets(v)) j(t.row, t.col) += t.value;
    for (int p = 0; p < b.pair_count(); ++p) {
      const int c = b.pair_first_mode(p);
      const auto& m = b.modes()[c];
      if (m.n == 0) continue;
      // the operator is block diagonal per pair: extract the 4×4 block [q_c, q_s, q̇_c, q̇_s]
      const int idx[4] = {c, c + 1, nm + c, nm + c + 1};
      Eigen::Matrix4d blk;
      for (int r = 0; r < 4; ++r)
        for (int s = 0; s < 4; ++s) blk(r, s) = j(idx[r], idx[s]);
      const Eigen::Vector4cd ev = Eigen::EigenSolver<Eigen::Matrix4d>(blk).eigenvalues();
      // z = q_c + i q_s obeys z̈ + (c + 2iVk) ż + (ω² − V²k² [+ iVck]) z = 0; with damping on the
      // material rate λ = μ − iVk, μ the damped rest-frame roots −ζω ± iω√(1−ζ²)
      const double zeta = o.loss_factor, w = m.omega, k = m.wavenumber;
      const double wd = w * std::sqrt(1 - zeta * zeta);
      std::vector<double> expected = {wd - v * k, -wd - v * k, wd + v * k, -wd + v * k}, got;
      for (int r = 0; r < 4; ++r) {
        got.push_back(ev(r).imag());
        CHECK(ev(r).real() == doctest::Approx(-zeta * w).epsilon(1e-9).scale(w));
      }
      std::sort(expected.begin(), expected.end());
      std::sort(got.begin(), got.end());
      for (int r = 0; r < 4; ++r) CHECK(got[r] == doctest::Approx(expected[r]).epsilon(1e-10).scale(w));
    }
  }
}

TEST_CASE("point probe: displacement, slope, material velocity and the transposed point force") {
  rail::CyclicRailOptions o;
  o.length = 1.2;
  o.f_max = 20000.0;
  const rail::CyclicRailBasis b(small_safe(), o);
  const double y = 0.013, z = 0.087;
  const rail::RailPointProbe probe = b.probe(y, z);
  const int nm = b.mode_count();
  std::mt19937 rng(7);
  std::normal_distribution<double> nd;
  std::vector<double> q(nm), qd(nm);
  for (int i = 0; i < nm; ++i) {
    q[i] = nd(rng);
    qd[i] = nd(rng);
  }
  const rail::PointInterpolation interp = b.section().interpolate(y, z);
  Eigen::VectorXd dofs(b.section().dof_count());
  for (double x : {0.0, 0.31, 0.77, 1.19}) {
    // reference: sum of mode DOF vectors, interpolated at the point
    Eigen::Vector3d ref = Eigen::Vector3d::Zero();
    for (int m = 0; m < nm; ++m) {
      b.mode_dofs_at(m, x, dofs);
      for (int c = 0; c < 3; ++c)
        for (const auto& [d, w] : interp.terms[c]) ref(c) += q[m] * w * dofs(d);
    }
    const Eigen::Vector3d u = probe.displacement(x, q);
    CHECK((u - ref).norm() < 1e-12 * ref.norm());
    std::vector<double> values(3 * nm);
    probe.mode_values(x, values);
    Eigen::Vector3d from_values = Eigen::Vector3d::Zero();
    for (int m = 0; m < nm; ++m)
      for (int c = 0; c < 3; ++c) from_values(c) += q[m] * values[3 * m + c];
    CHECK((from_values - ref).norm() < 1e-12 * ref.norm());
    // slope against a central difference of the displacement (error (kδ)²/6)
    const double h = 1e-5;
    const Eigen::Vector3d fd = (probe.displacement(x + h, q) - probe.displacement(x - h, q)) / (2 * h);
    CHECK((probe.slope(x, q) - fd).norm() < 1e-6 * fd.norm());
    const double v = 70.0;
    CHECK((probe.material_velocity(x, q, qd, v) - (probe.velocity(x, qd) - v * probe.slope(x, q))).norm() <
          1e-12 * probe.material_velocity(x, q, qd, v).norm());
    // transpose: F·w(q) = f(F)·q
    const Eigen::Vector3d f(1.3, -0.4, 2.2);
    std::vector<double> modal(nm, 0.0);
    probe.add_modal_forces(x, f, modal);
    double dot = 0;
    for (int m = 0; m < nm; ++m) dot += modal[m] * q[m];
    CHECK(dot == doctest::Approx(f.dot(u)).epsilon(1e-12));
  }
  CHECK_THROWS_AS(b.probe(0.2, 0.05), std::invalid_argument);
  std::vector<double> wrong(3);
  CHECK_THROWS_AS((void)probe.displacement(0.0, wrong), std::invalid_argument);
}

TEST_CASE("point probe batches: displacements, material velocities and point forces bitwise equal to the single calls") {
  rail::CyclicRailOptions o;
  o.length = 1.2;
  o.f_max = 20000.0;
  const rail::CyclicRailBasis b(small_safe(), o);
  const std::vector<rail::RailPointProbe> probes = {b.probe(0.013, 0.087), b.probe(-0.01, 0.06), b.probe(0.02, 0.02),
                                                     b.probe(0.0, 0.099)};
  const int nm = b.mode_count();
  std::mt19937 rng(11);
  std::normal_distribution<double> nd;
  std::vector<double> q(nm), qd(nm), base(nm);
  for (int i = 0; i < nm; ++i) q[i] = nd(rng), qd[i] = nd(rng), base[i] = nd(rng);
  const double speed = 83.3;
  for (std::size_t count = 1; count <= probes.size(); ++count) {
    std::vector<const rail::RailPointProbe*> batch;
    for (std::size_t i = 0; i < count; ++i) batch.push_back(&probes[i]);
    for (double x : {0.0, 0.31, 1.19}) {
      std::vector<Eigen::Vector3d> u(count), v(count), forces(count);
      rail::RailPointProbe::displacements(batch, x, q, u);
      rail::RailPointProbe::material_velocities(batch, x, q, qd, speed, v);
      std::vector<double> batched = base, single = base;
      for (std::size_t i = 0; i < count; ++i) {
        // exact equality: the batch adds the same terms in the same order
        CHECK(u[i] == probes[i].displacement(x, q));
        CHECK(v[i] == probes[i].material_velocity(x, q, qd, speed));
        forces[i] = Eigen::Vector3d(1.3 - double(i), -0.4 * double(i), 2.2 + double(i));
        probes[i].add_modal_forces(x, forces[i], single);
      }
      rail::RailPointProbe::add_modal_forces(batch, x, forces, batched);
      CHECK(batched == single);
    }
  }
  // bad batches: empty, too many, wrong output size, probes of another basis
  std::vector<Eigen::Vector3d> out(1);
  CHECK_THROWS_AS(rail::RailPointProbe::displacements({}, 0.0, q, out), std::invalid_argument);
  const std::size_t too_many = rail::RailPointProbe::max_batch + 1;
  std::vector<const rail::RailPointProbe*> many(too_many, &probes[0]);
  std::vector<Eigen::Vector3d> out_many(too_many);
  CHECK_THROWS_AS(rail::RailPointProbe::displacements(many, 0.0, q, out_many), std::invalid_argument);
  const rail::RailPointProbe* two[2] = {&probes[0], &probes[1]};
  CHECK_THROWS_AS(rail::RailPointProbe::displacements(two, 0.0, q, out), std::invalid_argument);
  rail::CyclicRailOptions other = o;
  other.length = 2.4;
  const rail::CyclicRailBasis b2(small_safe(), other);
  const rail::RailPointProbe foreign = b2.probe(0.013, 0.087);
  const rail::RailPointProbe* mixed[2] = {&probes[0], &foreign};
  std::vector<Eigen::Vector3d> out2(2);
  CHECK_THROWS_AS(rail::RailPointProbe::displacements(mixed, 0.0, q, out2), std::invalid_argument);
}

TEST_CASE("point probe between two probes, contact pass and lateral displacement: bitwise the interpolated probe's calls") {
  rail::CyclicRailOptions o;
  o.length = 1.2;
  o.f_max = 20000.0;
  const rail::CyclicRailBasis b(small_safe(), o);
  const rail::RailPointProbe lower = b.probe(0.013, 0.087), upper = b.probe(0.016, 0.088), crown = b.probe(0.0, 0.099);
  const int nm = b.mode_count();
  std::mt19937 rng(12);
  std::normal_distribution<double> nd;
  std::vector<double> q(nm), qd(nm), base(nm);
  for (int i = 0; i < nm; ++i) q[i] = nd(rng), qd[i] = nd(rng), base[i] = nd(rng);
  const double speed = 83.3;
  rail::RailPointProbe interpolated = lower;
  for (double w : {0.0, 0.37, 1.0}) {
    interpolated.assign_interpolated(lower, upper, w);
    const rail::RailPointProbe::Between point{&lower, &upper, w};
    for (double x : {0.0, 0.31, 1.19}) {
      CHECK(crown.lateral_displacement(x, q) == crown.displacement(x, q).y());
      double lower_vx = 0.0, upper_vx = 0.0;
      const Eigen::Vector3d v = rail::RailPointProbe::material_velocity_between(point, x, q, qd, speed, lower_vx, upper_vx);
      CHECK(v == interpolated.material_velocity(x, q, qd, speed));
      CHECK(lower_vx == lower.material_velocity(x, q, qd, speed).x());
      CHECK(upper_vx == upper.material_velocity(x, q, qd, speed).x());
      // the contact pass: the ends' displacements and the point's velocity together
      const auto k = rail::RailPointProbe::kinematics_between(point, x, q, qd, speed);
      CHECK(k.lower_displacement == lower.displacement(x, q));
      CHECK(k.upper_displacement == upper.displacement(x, q));
      CHECK(k.material_velocity == v);
      CHECK(k.lower_axial_velocity == lower_vx);
      CHECK(k.upper_axial_velocity == upper_vx);
      // the point first, then the plain probes: the batch with the interpolated probe first
      const Eigen::Vector3d fp(1.3, -0.4, 2.2);
      const std::vector<Eigen::Vector3d> forces = {{0.7, 0.0, 0.0}, {-0.7, 0.0, 0.0}, {0.0, 0.9, 0.0}};
      for (std::size_t count = 0; count <= forces.size(); ++count) {
        const std::vector<const rail::RailPointProbe*> all = {&interpolated, &upper, &lower, &crown};
        std::vector<Eigen::Vector3d> all_forces = {fp};
        all_forces.insert(all_forces.end(), forces.begin(), forces.begin() + static_cast<std::ptrdiff_t>(count));
        std::vector<double> between = base, batched = base;
        rail::RailPointProbe::add_modal_forces(point, fp, {all.data() + 1, count}, x, {forces.data(), count}, between);
        rail::RailPointProbe::add_modal_forces({all.data(), count + 1}, x, all_forces, batched);
        CHECK(between == batched);
      }
    }
  }
  // bad input: a missing end, too many probes after the point, a foreign end
  double a = 0.0, c = 0.0;
  CHECK_THROWS_AS(rail::RailPointProbe::material_velocity_between({&lower, nullptr, 0.5}, 0.0, q, qd, speed, a, c),
                  std::invalid_argument);
  const rail::RailPointProbe* five[5] = {&lower, &lower, &lower, &lower, &lower};  // 1 + 5 > max_batch
  const Eigen::Vector3d f5[5];
  std::vector<double> out(base);
  CHECK_THROWS_AS(rail::RailPointProbe::add_modal_forces({&lower, &upper, 0.5}, Eigen::Vector3d::Zero(), five, 0.0, f5, out),
                  std::invalid_argument);
  rail::CyclicRailOptions other = o;
  other.length = 2.4;
  const rail::CyclicRailBasis b2(small_safe(), other);
  const rail::RailPointProbe foreign = b2.probe(0.013, 0.087);
  CHECK_THROWS_AS(rail::RailPointProbe::material_velocity_between({&lower, &foreign, 0.5}, 0.0, q, qd, speed, a, c),
                  std::invalid_argument);
}

TEST_CASE("cyclic basis: restored from its plain arrays it gives the same operator and probe values") {
  rail::CyclicRailOptions o;
  o.length = 1.2;
  o.f_max = 20000.0;
  const auto section = small_safe();
  const rail::CyclicRailBasis b(section, o);
  const rail::CyclicRailBasis r(section, o, b.pair_harmonics(), b.pair_omegas(), b.pair_shapes());
  REQUIRE(r.mode_count() == b.mode_count());
  for (int i = 0; i < b.mode_count(); ++i) {
    CHECK(r.modes()[i].n == b.modes()[i].n);
    CHECK(r.modes()[i].j == b.modes()[i].j);
    CHECK(r.modes()[i].family == b.modes()[i].family);
    CHECK(r.modes()[i].omega == b.modes()[i].omega);
  }
  const auto tb = b.implicit_operator_triplets(50.0), tr = r.implicit_operator_triplets(50.0);
  REQUIRE(tb.size() == tr.size());
  for (std::size_t i = 0; i < tb.size(); ++i) CHECK((tb[i].row == tr[i].row && tb[i].col == tr[i].col && tb[i].value == tr[i].value));
  std::vector<double> q(b.mode_count(), 1.0);
  CHECK((b.probe(0.0, 0.05).displacement(0.3, q) - r.probe(0.0, 0.05).displacement(0.3, q)).norm() == 0.0);
  auto bad = b.pair_harmonics();
  std::reverse(bad.begin(), bad.end());
  CHECK_THROWS_WITH_AS(rail::CyclicRailBasis(section, o, bad, b.pair_omegas(), b.pair_shapes()), doctest::Contains("non-decreasing"),
                       std::invalid_argument);
}

TEST_CASE("rail-like SAFE section: the mode count below f_max is non-increasing in k (harmonic cut-off assumption)") {
  // The basis stops at the first harmonic without a section mode below f_max; that is exact only
  // if no branch comes back below f_max at larger k (no backward-wave dip across the cut). Checked
  // on the rail-like section at the bench's f_max = 10 kHz up to 1.3× the end harmonic.
  fe::PolygonMesherOptions opt;
  opt.size = [](double, double z) { return z > 0.12 ? 0.012 : 0.016; };
  const rail::SafeSection s(fe::mesh_polygon(test::rail_like(), opt), fe::IsotropicMaterial{});
  const rail::CyclicWindow w = rail::make_cyclic_window(48.0, 0.6);
  const double wmax = 2 * std::numbers::pi * 10000.0;
  const rail::ModeCountEstimate est = rail::estimate_mode_count(s, w, 10000.0);
  MESSAGE("rail-like section, 48 m, 10 kHz: estimated ", est.modes, " modes, harmonics n < ", est.harmonic_end);
  int prev = s.count_modes_below(0.0, wmax);
  for (int n = 1; n < est.harmonic_end * 13 / 10; ++n) {
    const int c = s.count_modes_below(w.wavenumber(n), wmax);
    CHECK(c <= prev);
    if (n >= est.harmonic_end) CHECK(c == 0);
    prev = c;
  }
}

}  // namespace test_cyclic_rail_basis
