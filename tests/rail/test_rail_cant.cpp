// Canted rail section (issue #15 finding 2, docs/rail.md §11): the section model stays in its own
// axes, turned by the cant θ about +X (pivot: the crown) relative to the track axes; probes report
// track-axis vectors, pads act in the section axes, the ballast along the track axes.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <string>

#include "model/contact/contact_geometry_table.hpp"
#include "model/contact/creepage.hpp"
#include "model/geometry/s1002_wheel.hpp"
#include "model/geometry/uic60_rail.hpp"
#include "model/rail/rail_cant.hpp"
#include "model/rail/rail_point_probe.hpp"
#include "model/system/track_system.hpp"
#include "tests/support/support_test_setup.hpp"
#include "tests/support/track_steady_state.hpp"

namespace test_rail_cant {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {

const double kCant = std::atan(1.0 / 40.0);  // rad, 1:40

// Modal static flexibility Σ φ_m φ_mᵀ / ω_m² (3×3, track axes) at a probe and x, over the modes
// with n ≥ 1 (n = 0 holds the free rail's rigid-body modes).
Eigen::Matrix3d modal_flexibility(const rail::CyclicRailBasis& b, const rail::RailPointProbe& p, double x) {
  std::vector<double> v(static_cast<std::size_t>(3 * b.mode_count()));
  p.mode_values(x, v);
  Eigen::Matrix3d g = Eigen::Matrix3d::Zero();
  for (int m = 0; m < b.mode_count(); ++m) {
    const rail::RailMode& mode = b.modes()[static_cast<std::size_t>(m)];
    if (mode.n == 0) continue;
    const Eigen::Vector3d phi(v[3 * static_cast<std::size_t>(m)], v[3 * static_cast<std::size_t>(m) + 1],
                              v[3 * static_cast<std::size_t>(m) + 2]);
    g += phi * phi.transpose() / (mode.omega * mode.omega);
  }
  return g;
}

struct CrownResponse {
  Eigen::Vector2d displacement;  // m, track (Y, Z), crown
  double roll = 0.0;             // rad about +X, from two head points 40 mm apart
  std::vector<double> state;
};

Eigen::Vector3d to3(const Eigen::Vector2d& v) { return {0.0, v.x(), v.y()}; }

// Static (V = 0) response of one continuously supported rail to a crown force (track axes).
CrownResponse static_crown_response(const std::shared_ptr<const rail::CyclicRailBasis>& b, const support::SupportParameters& par,
                                    double cant, const Eigen::Vector2d& force) {
  system::TrackRailSetup rail;
  rail.kind = system::SupportKind::continuous;
  rail.basis = b;
  rail.supports = par;
  rail.cant_angle = cant;
  system::MovingPointLoad load;
  load.x = 0.3;
  load.force = to3(force);
  system::TrackSystem track({rail}, 0.0, {load});
  CrownResponse r;
  r.state = test::moving_frame_steady_state(track);
  r.displacement = track.displacement(0, track.make_probe(0, 0.0, 0.0), 0.3, r.state.data()).tail<2>();
  // rotation about X: u = φ e_x × p ⇒ φ = (ΔP_Y Δu_Z − ΔP_Z Δu_Y) / |ΔP|², points in track axes
  const Eigen::Vector2d p1(0.0, -0.005), p2(0.0, -0.045);
  const Eigen::Vector2d u1 = track.displacement(0, track.make_probe(0, p1.x(), p1.y()), 0.3, r.state.data()).tail<2>();
  const Eigen::Vector2d u2 = track.displacement(0, track.make_probe(0, p2.x(), p2.y()), 0.3, r.state.data()).tail<2>();
  const Eigen::Vector2d dp = rail::section_to_track(p1 - p2, cant), du = u1 - u2;
  r.roll = (dp.x() * du.y() - dp.y() * du.x()) / dp.squaredNorm();
  return r;
}

}  // namespace

TEST_CASE("rail cant: canted probes on the upright SAFE basis equal upright probes on a basis of the rotated mesh") {
  // Isotropic elasticity is rotation invariant, so a SAFE section meshed at the cant (node
  // coordinates turned about the crown, DOFs along track axes) is the same body: its modal
  // flexibility at the turned point must equal the canted probe's on the upright basis.
  const auto upright = test::uic60_safe_section(0.03);
  fe::SectionMesh turned_mesh = upright->mesh();
  const double theta = 5.0 * kCant;  // larger than 1:40 so that a wrong sign or axis shows clearly
  for (auto& p : turned_mesh.nodes) p = rail::section_to_track(p, theta);
  const auto turned = std::make_shared<rail::SafeSection>(turned_mesh, fe::IsotropicMaterial{});
  const auto bu = test::make_basis(upright, 2.4, 3000.0), bt = test::make_basis(turned, 2.4, 3000.0);
  REQUIRE(bu->mode_count() == bt->mode_count());
  const Eigen::Vector2d p(0.012, -0.008);  // head, section coordinates
  const Eigen::Vector2d pt = rail::section_to_track(p, theta);
  const double x = 0.37;
  const Eigen::Matrix3d g_canted = modal_flexibility(*bu, bu->probe(p.x(), p.y(), theta), x);
  const Eigen::Matrix3d g_turned = modal_flexibility(*bt, bt->probe(pt.x(), pt.y()), x);
  const Eigen::Matrix3d g_plain = modal_flexibility(*bu, bu->probe(p.x(), p.y()), x);
  const double err = (g_canted - g_turned).norm() / g_turned.norm();
  MESSAGE("rail cant, SAFE: |G_canted probe − G_turned mesh| / |G| = " << err << " (upright probe: "
          << (g_plain - g_turned).norm() / g_turned.norm() << "); " << bu->mode_count() << " modes");
  // the two bases are the same eigenproblem in rotated DOFs: agreement to the eigen-solver's
  // round-off (Rayleigh-refined ω relative 1e-12, shapes of the lowest modes ~1e-9)
  CHECK(err < 1e-7);
  CHECK((g_plain - g_turned).norm() / g_turned.norm() > 1e-2);  // the rotation matters at 5:40
}

TEST_CASE("rail cant: a vertical wheel load on the canted rail gives the rotated upright response (SAFE and Timoshenko)") {
  // With an isotropic ballast the whole canted support (pads along the canted foot, sleeper
  // layer, ballast) is the upright one turned by θ, so for F = (0, −P) in track axes the crown
  // displacement is u = R G Rᵀ F and the roll φ = rᵀ Rᵀ F, with G (2×2) and r from two unit
  // loads on the upright rail. G_YY ≫ G_ZZ, so a purely vertical load moves the crown laterally
  // toward the gauge side by u_Y/u_Z = [R G Rᵀ e_Z]_Y / [R G Rᵀ e_Z]_Z ≈ θ (G_YY/G_ZZ − 1) — not a
  // small effect.
  const double P = 60e3;
  support::SupportParameters iso;
  iso.ballast_lateral = iso.ballast_vertical;
  const std::shared_ptr<const rail::CyclicRailBasis> bases[2] = {test::make_basis(test::uic60_beam_section(), 14.4, 6000.0),
                                                                 test::make_basis(test::uic60_safe_section(), 14.4, 3000.0)};
  const std::string names[2] = {"Timoshenko", "SAFE"};
  for (int k = 0; k < 2; ++k) {
    const auto& b = bases[k];
    const CrownResponse uy = static_crown_response(b, iso, 0.0, {1.0, 0.0});
    const CrownResponse uz = static_crown_response(b, iso, 0.0, {0.0, 1.0});
    Eigen::Matrix2d G;
    G.col(0) = uy.displacement;
    G.col(1) = uz.displacement;
    const Eigen::RowVector2d r(uy.roll, uz.roll);
    for (double sign : {1.0, -1.0}) {  // left (+θ) and right (−θ) rail
      const double theta = sign * kCant;
      const Eigen::Vector2d F(0.0, -P);
      const Eigen::Vector2d Fs = rail::track_to_section(F, theta);
      const Eigen::Vector2d u_expected = rail::section_to_track(G * Fs, theta);
      const double roll_expected = r * Fs;
      const CrownResponse c = static_crown_response(b, iso, theta, F);
      MESSAGE("rail cant " << (sign > 0 ? "+" : "-") << "1:40, " << names[k] << ", 60 kN vertical: crown u_Y/u_Z = "
                           << c.displacement.x() / c.displacement.y() << " (closed form " << u_expected.x() / u_expected.y()
                           << ", θ(G_YY/G_ZZ − 1) = " << theta * (G(0, 0) / G(1, 1) - 1.0) << "), u_Z = " << c.displacement.y()
                           << " m, roll " << c.roll << " rad (closed form " << roll_expected << ")");
      // same linear system, different load vector: round-off of the sparse LU only
      CHECK((c.displacement - u_expected).norm() < 1e-9 * u_expected.norm());
      CHECK(std::abs(c.roll - roll_expected) < 1e-9 * std::abs(roll_expected) + 1e-15);
      // a downward load leans the inward-canted rail further in: the crown moves to the gauge
      // side, −Y on the left rail (θ > 0), +Y on the right one
      CHECK(c.displacement.x() * sign < 0.0);
      CHECK(std::abs(c.displacement.x()) > 0.5 * std::abs(theta * (G(0, 0) - G(1, 1)) * P));
    }
  }
}

TEST_CASE("rail cant: the ballast acts along the track axes (continuous and discrete support)") {
  // Table 1 ballast is anisotropic (lateral 8e6, vertical 8e7 N/m): expressed in the canted seat
  // axes it couples y and z. Checked against track-axis statics: under a vertical load the total
  // ballast reaction, computed here as diag(k) (R a) in track axes, must equal the load with no
  // lateral part — a wrong sign or transpose of the rotation would leave 2θ(k_z − k_y)/k_z ≈ 4.5 %.
  const support::SupportParameters par;
  const double P = 60e3, theta = -kCant;  // right rail
  const auto b = test::make_basis(test::uic60_beam_section(), 14.4, 6000.0);
  {
    system::TrackRailSetup rail;
    rail.name = "right";
    rail.kind = system::SupportKind::continuous;
    rail.basis = b;
    rail.cant_angle = theta;
    system::MovingPointLoad load;
    load.x = 0.3;
    load.force = {0.0, 0.0, -P};
    system::TrackSystem track({rail}, 0.0, {load});
    const std::vector<double> y = test::moving_frame_steady_state(track);
    // n = 0 layer coordinates (cos family): components x, y, z; ψ_0 = √(1/L), ∫ψ_0 dx = √L
    const std::size_t a0 = track.sleeper_offset(0);
    REQUIRE(track.state_name(a0 + 1) == "rail.right.layer(n=0,cos).y");
    const Eigen::Vector2d a_track = rail::section_to_track({y[a0 + 1], y[a0 + 2]}, theta);
    const double scale = std::sqrt(b->window().length) / b->window().bay;
    // force of the ballast on the track (track axes): −diag(k) (R a) ∫ψ_0, must balance the load
    const Eigen::Vector2d support(-par.ballast_lateral.stiffness * a_track.x() * scale,
                                  -par.ballast_vertical.stiffness * a_track.y() * scale);
    MESSAGE("rail cant, continuous support: ballast force on the track in track axes (" << support.x() << ", "
                                                                                        << support.y() << ") N for a 60 kN vertical load");
    CHECK(std::abs(support.x()) < 1e-8 * P);
    CHECK(support.y() == doctest::Approx(P).epsilon(1e-8));
  }
  {
    system::TrackRailSetup rail;
    rail.basis = b;
    rail.cant_angle = theta;
    system::TrackSystem track({rail}, 0.0);
    const Eigen::SparseMatrix<double> J = test::to_eigen(track.implicit_operator());
    Eigen::VectorXd y = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(track.size()));
    const std::size_t d0 = track.sleeper_offset(0), v0 = track.sleeper_velocity_offset(0);
    const Eigen::Vector2d d_seat = rail::track_to_section({0.0, 1e-3}, theta);  // sleeper 3: 1 mm down-up, track Z
    y(static_cast<Eigen::Index>(d0 + 3 * 3 + 1)) = d_seat.x();
    y(static_cast<Eigen::Index>(d0 + 3 * 3 + 2)) = d_seat.y();
    const Eigen::VectorXd ydot = J * y;
    const double ms = par.sleeper_mass;
    const Eigen::Vector2d f_track = rail::section_to_track(
        {ms * ydot(static_cast<Eigen::Index>(v0 + 3 * 3 + 1)), ms * ydot(static_cast<Eigen::Index>(v0 + 3 * 3 + 2))}, theta);
    CHECK(std::abs(f_track.x()) < 1e-12 * par.ballast_vertical.stiffness * 1e-3);
    CHECK(f_track.y() == doctest::Approx(-par.ballast_vertical.stiffness * 1e-3).epsilon(1e-12));
  }
}

TEST_CASE("rail cant: the contact normal of the 1:40 contact table agrees with the canted section's head normal") {
  // The table turns the rail profile inward by 1:40 about the crown; the section point of the
  // contact is (σ rail_y, −depth(rail_y)) and its outward head normal in section axes
  // (σ depth', 1)/√(1 + depth'²). Turned by the rail's cant it must be the table's normal
  // (−σ sin γ, cos γ); on the upright section it is off by the whole cant (1.43°).
  contact::ContactTableOptions o;
  o.dy_min = -4e-3;
  o.dy_max = 6e-3;
  o.dy_step = 0.5e-3;
  const geometry::ProfileCurve head = geometry::make_uic60_head_profile();
  const contact::ContactGeometryTable table(geometry::make_s1002_profile(), head, {}, o);
  double worst_canted = 0.0, worst_upright = 1e9;
  for (const contact::WheelSide side : {contact::WheelSide::left, contact::WheelSide::right}) {
    const double sigma = contact::lateral_sign(side);
    const double theta = rail::inward_cant_angle(sigma, 1.0 / 40.0);
    const auto& col = table.side(side);
    for (std::size_t i = 0; i < col.rail_y.size(); ++i) {
      const double ry = col.rail_y[i], slope = head.slope(ry);
      const Eigen::Vector2d n_section = Eigen::Vector2d(sigma * slope, 1.0).normalized();
      const Eigen::Vector3d n_table = contact::contact_frame(col.contact_angle[i], side).normal;
      const Eigen::Vector2d nt(n_table.y(), n_table.z());
      auto angle = [&](const Eigen::Vector2d& n) { return std::abs(std::atan2(n.x() * nt.y() - n.y() * nt.x(), n.dot(nt))); };
      worst_canted = std::max(worst_canted, angle(rail::section_to_track(n_section, theta)));
      worst_upright = std::min(worst_upright, angle(n_section));
    }
  }
  const double deg = 180.0 / std::numbers::pi;
  MESSAGE("rail cant: contact normal vs section head normal over Δy = −4…6 mm, both wheels: canted section max "
          << worst_canted * deg << "°, upright section min " << worst_upright * deg << "° (cant " << kCant * deg << "°)");
  // the table's γ at its rows is the canted profile slope, cant − atan(depth'), to 8e-9 rad
  // (docs/geometry.md); 1e-6 rad leaves room for the profile's spline evaluation
  CHECK(worst_canted < 1e-6);
  CHECK(worst_upright == doctest::Approx(kCant).epsilon(0.05));
}

}  // namespace test_rail_cant
