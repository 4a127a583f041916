// Discrete pad forces: closed-form harmonic evaluation vs an independent per-pad quadrature,
// fast vs general path, bad input, state names.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "model/fe/quadrature.hpp"
#include "model/support/discrete_pad_force.hpp"
#include "model/system/track_system.hpp"
#include "tests/support/support_test_setup.hpp"

namespace test_discrete_pads {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {

struct State {
  std::vector<double> q, qd, d, v;
};

State random_state(int modes, int sleepers, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State s;
  for (int i = 0; i < modes; ++i) s.q.push_back(1e-5 * u(gen));
  for (int i = 0; i < modes; ++i) s.qd.push_back(1e-2 * u(gen));
  for (int i = 0; i < 3 * sleepers; ++i) s.d.push_back(1e-4 * u(gen));
  for (int i = 0; i < 3 * sleepers; ++i) s.v.push_back(1e-1 * u(gen));
  return s;
}

// Independent reference: per pad, composite Gauss–Legendre in x over the footprint (16 panels ×
// 5 points: the integrand is a trigonometric polynomial with wavenumbers ≤ 2k_max ≈ 40 1/m, so
// k·panel ≈ 0.4 and the 10th-order rule is exact to rounding), mode values from CyclicRailBasis::mode_dofs_at and the
// section interpolation at the foot points, ∂Φ/∂x by central differences (h = 1e-6 m:
// truncation (kh)²/6 ≈ 1e-10, rounding 1e-16/h ≈ 1e-10 relative).
void reference_forces(const rail::CyclicRailBasis& b, const support::DiscretePadForce& pads, const support::SupportParameters& par,
                      const support::SleeperVariations& var, double t, double V, const State& st, std::vector<double>& Q,
                      std::vector<double>& R) {
  const int nm = b.mode_count(), ns = pads.sleeper_count(), nd = b.section().dof_count();
  const support::FootLine& foot = pads.foot_line();
  const int nf = foot.size();
  std::vector<rail::PointInterpolation> ip;
  for (const auto& p : foot.points) ip.push_back(b.section().interpolate(p.x(), p.y()));
  Q.assign(static_cast<std::size_t>(nm), 0.0);
  R.assign(static_cast<std::size_t>(3 * ns), 0.0);
  const auto& gl5 = fe::gauss_legendre(5);
  std::vector<fe::QuadraturePoint1> gl;  // on [−1, 1]
  for (int panel = 0; panel < 16; ++panel)
    for (const auto& g : gl5) gl.push_back({-1.0 + (panel + 0.5 + 0.5 * g.s) / 8.0, g.weight / 16.0});
  const double l = par.footprint_length, h = 1e-6;
  Eigen::VectorXd dofs(nd), dp(nd), dm(nd);
  // phi(a, c, i) at x
  auto foot_values = [&](double x, Eigen::MatrixXd& phi) {
    phi.resize(nm, 3 * nf);
    for (int a = 0; a < nm; ++a) {
      b.mode_dofs_at(a, x, dofs);
      for (int c = 0; c < 3; ++c)
        for (int i = 0; i < nf; ++i) {
          double s = 0;
          for (const auto& [dof, w] : ip[static_cast<std::size_t>(i)].terms[static_cast<std::size_t>(c)]) s += w * dofs(dof);
          phi(a, c * nf + i) = s;
        }
    }
  };
  Eigen::Map<const Eigen::VectorXd> q(st.q.data(), nm), qd(st.qd.data(), nm);
  Eigen::MatrixXd phi, php, phm;
  for (int s = 0; s < ns; ++s) {
    const double xs = pads.sleeper_position(s) - V * t;
    const double kk = var.pad_stiffness_factor.empty() ? 1.0 : var.pad_stiffness_factor[static_cast<std::size_t>(s)];
    const double kc = var.pad_damping_factor.empty() ? 1.0 : var.pad_damping_factor[static_cast<std::size_t>(s)];
    for (const auto& g : gl) {
      const double x = xs + 0.5 * l * g.s, w = 0.5 * l * g.weight;
      foot_values(x, phi);
      foot_values(x + h, php);
      foot_values(x - h, phm);
      const Eigen::VectorXd u = phi.transpose() * q;
      const Eigen::VectorXd vel = phi.transpose() * qd - V * (php - phm).transpose() * q / (2 * h);
      Eigen::VectorXd f(3 * nf);
      for (int c = 0; c < 3; ++c)
        for (int i = 0; i < nf; ++i) {
          const double dd = st.d[static_cast<std::size_t>(3 * s + c)], vv = st.v[static_cast<std::size_t>(3 * s + c)];
          f(c * nf + i) = -(kk * pads.pad_stiffness_per_area(c) * (u(c * nf + i) - dd) + kc * pads.pad_damping_per_area(c) * (vel(c * nf + i) - vv));
        }
      Eigen::VectorXd bf(3 * nf);
      for (int c = 0; c < 3; ++c) bf.segment(c * nf, nf) = foot.gram * f.segment(c * nf, nf);
      const Eigen::VectorXd qa = phi * bf;
      for (int a = 0; a < nm; ++a) Q[static_cast<std::size_t>(a)] += w * qa(a);
      for (int c = 0; c < 3; ++c) R[static_cast<std::size_t>(3 * s + c)] -= w * bf.segment(c * nf, nf).sum();
    }
  }
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}
double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

void check_against_reference(const rail::CyclicRailBasis& b, const support::SupportParameters& par, const support::SleeperVariations& var,
                             support::PadEvaluation ev) {
  support::DiscretePadForce pads(b, par, var, ev, 0.13);
  const State st = random_state(b.mode_count(), pads.sleeper_count(), 7);
  const double t = 0.0123, V = 83.3;
  std::vector<double> Q(static_cast<std::size_t>(b.mode_count()), 0.0), R(static_cast<std::size_t>(3 * pads.sleeper_count()), 0.0);
  pads.add_forces(t, V, st.q, st.qd, st.d, st.v, Q, R);
  std::vector<double> Qr, Rr;
  reference_forces(b, pads, par, var, t, V, st, Qr, Rr);
  const double eq = max_diff(Q, Qr) / max_abs(Qr), er = max_diff(R, Rr) / max_abs(Rr);
  MESSAGE("closed form vs per-pad quadrature: modal force rel. error " << eq << ", sleeper reaction " << er);
  CHECK(eq < 1e-8);
  CHECK(er < 1e-8);
}

}  // namespace

TEST_CASE("discrete pads: closed-form harmonic evaluation equals per-pad quadrature (beam section)") {
  const auto b = test::make_basis(test::uic60_beam_section(), 6.0, 4000.0);
  support::SupportParameters par;
  SUBCASE("uniform track, fast path (class blocks)") { check_against_reference(*b, par, {}, support::PadEvaluation::fast); }
  SUBCASE("uniform track, congruent convolution") {
    check_against_reference(*b, par, {}, support::PadEvaluation::congruent_convolution);
  }
  SUBCASE("irregular track, general path") {
    support::SleeperVariations var;
    var.pad_stiffness_factor = {1.0, 0.5, 1.0, 2.0, 1.0, 1.0, 1.0, 0.7, 1.0, 1.0};
    var.pad_damping_factor = {1.0, 1.0, 0.3, 1.0, 1.0, 1.0, 1.0, 1.0, 1.5, 1.0};
    var.position_offset = {0.0, 0.02, -0.03, 0.0, 0.01, 0.0, 0.0, 0.0, 0.05, 0.0};
    var.set_hanging({5}, 10);
    check_against_reference(*b, par, var, support::PadEvaluation::general);
  }
}

TEST_CASE("discrete pads: closed-form evaluation equals per-pad quadrature (SAFE UIC60, foot-bottom edges)") {
  const auto b = test::make_basis(test::uic60_safe_section(), 3.0, 2500.0);
  support::SupportParameters par;
  support::DiscretePadForce pads(*b, par);
  // the flat foot bottom of the 60E1 outline ends at the R2 corners: width just under 150 mm
  MESSAGE("foot line: " << pads.foot_line().size() << " points, width " << pads.foot_line().width() << " m");
  CHECK(pads.foot_line().width() == doctest::Approx(0.146).epsilon(0.02));
  check_against_reference(*b, par, {}, support::PadEvaluation::fast);
}

TEST_CASE("discrete pads: fast and general paths agree to rounding on uniform track") {
  for (auto section : {std::shared_ptr<const rail::SectionModel>(test::uic60_beam_section()),
                       std::shared_ptr<const rail::SectionModel>(test::uic60_safe_section())}) {
    const auto b = test::make_basis(section, 12.0, 3000.0);
    support::SupportParameters par;
    support::DiscretePadForce fast(*b, par, {}, support::PadEvaluation::fast, 0.21);
    support::DiscretePadForce conv(*b, par, {}, support::PadEvaluation::congruent_convolution, 0.21);
    support::DiscretePadForce general(*b, par, {}, support::PadEvaluation::general, 0.21);
    CHECK(fast.uses_fast_path());
    const State st = random_state(b->mode_count(), fast.sleeper_count(), 3);
    for (double t : {0.0, 0.0037, 1.91}) {
      std::vector<double> Qf(st.q.size(), 0.0), Qc(st.q.size(), 0.0), Qg(st.q.size(), 0.0), Rf(st.d.size(), 0.0), Rc(st.d.size(), 0.0),
          Rg(st.d.size(), 0.0);
      fast.add_forces(t, 83.3, st.q, st.qd, st.d, st.v, Qf, Rf);
      conv.add_forces(t, 83.3, st.q, st.qd, st.d, st.v, Qc, Rc);
      general.add_forces(t, 83.3, st.q, st.qd, st.d, st.v, Qg, Rg);
      const double eq = max_diff(Qf, Qg) / max_abs(Qg), er = max_diff(Rf, Rg) / max_abs(Rg);
      const double cq = max_diff(Qc, Qg) / max_abs(Qg), cr = max_diff(Rc, Rg) / max_abs(Rg);
      MESSAGE(section->description().substr(0, 30) << " t = " << t << ": fast vs general " << eq << " / " << er << ", congruent vs general "
              << cq << " / " << cr);
      // the paths sum the same terms in a different order; the phases k·x_0 grow with t
      // (x_0 = −159 m at t = 1.91 s: rounding of k x_0 ≈ 1e-16·k_max·159 ≈ 1e-13)
      CHECK(eq < 1e-11);
      CHECK(er < 1e-11);
      CHECK(cq < 1e-11);
      CHECK(cr < 1e-11);
    }
  }
}

TEST_CASE("discrete pads: bad input throws with the quantity named") {
  const auto b = test::make_basis(test::uic60_beam_section(), 6.0, 2000.0);
  support::SupportParameters par;
  auto throws_with = [&](const support::SupportParameters& p, const support::SleeperVariations& v, const char* what) {
    bool thrown = false;
    try {
      support::DiscretePadForce f(*b, p, v);
    } catch (const std::invalid_argument& e) {
      thrown = std::string(e.what()).find(what) != std::string::npos;
      if (!thrown) MESSAGE(e.what());
    }
    CHECK_MESSAGE(thrown, what);
  };
  support::SupportParameters p = par;
  p.pad_vertical.stiffness = 0.0;
  throws_with(p, {}, "pad vertical stiffness");
  p = par;
  p.ballast_lateral.stiffness = -1.0;
  throws_with(p, {}, "ballast lateral stiffness");
  p = par;
  p.sleeper_mass = 0.0;
  throws_with(p, {}, "sleeper mass");
  p = par;
  p.footprint_length = 0.7;
  throws_with(p, {}, "longer than the sleeper bay");
  support::SleeperVariations v;
  CHECK_THROWS_WITH_AS(v.set_hanging({10}, 10), doctest::Contains("outside the window"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(v.set_hanging({-1}, 10), doctest::Contains("outside the window"), std::invalid_argument);
  v.pad_stiffness_factor = {1.0, 1.0};
  throws_with(par, v, "pad_stiffness_factor has 2 entries");
  v = {};
  v.position_offset.assign(10, 0.0);
  v.position_offset[3] = 0.5;
  throws_with(par, v, "overlap");
  v = {};
  v.set_hanging({2}, 10);
  CHECK_THROWS_WITH_AS(support::DiscretePadForce(*b, par, v, support::PadEvaluation::fast), doctest::Contains("uniform track"),
                       std::invalid_argument);
}

TEST_CASE("track system: state names and layout") {
  const auto b = test::make_basis(test::uic60_beam_section(), 6.0, 2000.0);
  system::TrackRailSetup left;
  left.basis = b;
  system::TrackRailSetup right = left;
  right.name = "right";
  system::TrackSystem track({left, right}, 83.3);
  const int nm = b->mode_count();
  CHECK(track.size() == static_cast<std::size_t>(2 * (2 * nm + 60)));
  const rail::RailMode& m = b->modes()[5];
  CHECK(track.state_name(5) == "rail.left.mode(n=" + std::to_string(m.n) + "," + (m.family == rail::ModeFamily::Cos ? "cos" : "sin") +
                                   ",j=" + std::to_string(m.j) + ").q");
  CHECK(track.state_name(static_cast<std::size_t>(nm + 5)).ends_with(").qdot"));
  CHECK(track.state_name(track.sleeper_offset(1) + 3 * 7 + 2) == "rail.right.sleeper[7].z");
  CHECK(track.state_name(track.sleeper_velocity_offset(0) + 3 * 9 + 1) == "rail.left.sleeper[9].vy");
  // sleepers are material: x_s = X_s − V t wraps round the window
  CHECK(track.sleeper_x(0, 0, 0.0) == doctest::Approx(0.0));
  CHECK(track.sleeper_x(0, 0, 0.01) == doctest::Approx(6.0 - 0.833));
  CHECK(track.sleeper_x(0, 3, 6.0 / 83.3) == doctest::Approx(1.8).epsilon(1e-9));
}

}  // namespace test_discrete_pads
