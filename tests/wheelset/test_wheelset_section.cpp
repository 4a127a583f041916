// Wheelset half-section: default tread dimensions, mass 1375 kg, mass properties against closed
// forms (cylinder, polygon), validation errors, user outlines and the revolved mesh export.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <functional>
#include <tuple>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "model/geometry/wheelset_section.hpp"
#include "model/wheelset/revolved_mesh.hpp"
#include "tests/wheelset/solid_shapes.hpp"

namespace test_wheelset_section {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;
using geometry::WheelsetSectionParameters;

namespace {
constexpr double pi = std::numbers::pi;

/// Shape function values of a revolved element at local coordinates (C3D20 or C3D15).
void solid_shapes(int nodes, double x, double y, double z, double* N) {
  if (nodes == 20) {
    double dN[20][3];
    test::hex20_shapes(x, y, z, N, dN);
  } else {
    test::wedge15_shapes(x, y, z, N);
  }
}

/// Volume of one revolved element by Gauss quadrature with finite-difference Jacobians;
/// `min_det` returns the smallest Jacobian determinant (must be > 0: valid node order).
double solid_volume(const wheelset::RevolvedMesh& m, const std::vector<int>& el, double& min_det) {
  const int nn = static_cast<int>(el.size());
  const double g = std::sqrt(0.6), gp[3] = {-g, 0, g}, gw[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  std::vector<std::array<double, 3>> pts;  // (ξ, η, weight) in the cross-section of the element
  if (nn == 20) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) pts.push_back({gp[i], gp[j], gw[i] * gw[j]});
  } else {  // Dunavant degree-5 7-point triangle rule (weights sum to 1/2)
    pts.push_back({1.0 / 3, 1.0 / 3, 0.1125});
    for (auto [a, b, w] : {std::tuple{0.059715871789770, 0.470142064105115, 0.066197076394253},
                           std::tuple{0.797426985353087, 0.101286507323456, 0.062969590272414}}) {
      pts.push_back({a, b, w});
      pts.push_back({b, a, w});
      pts.push_back({b, b, w});
    }
  }
  double vol = 0;
  const double h = 1e-6;
  for (const auto& p : pts)
    for (int k = 0; k < 3; ++k) {
      double J[3][3];
      const double at[3] = {p[0], p[1], gp[k]};
      for (int d = 0; d < 3; ++d) {
        double plus[3] = {at[0], at[1], at[2]}, minus[3] = {at[0], at[1], at[2]};
        plus[d] += h, minus[d] -= h;
        double Np[20], Nm[20];
        solid_shapes(nn, plus[0], plus[1], plus[2], Np);
        solid_shapes(nn, minus[0], minus[1], minus[2], Nm);
        for (int c = 0; c < 3; ++c) {
          J[d][c] = 0;
          for (int a = 0; a < nn; ++a) J[d][c] += (Np[a] - Nm[a]) / (2 * h) * m.nodes[el[a]][c];
        }
      }
      const double det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) - J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
                         J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
      min_det = std::min(min_det, det);
      vol += p[2] * gw[k] * det;
    }
  return vol;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("wheelset section: default conical tread has the S1002 flange dimensions and a 1:40 cone") {
  const auto t = geometry::conical_tread_with_flange();
  double hmax = -1;
  for (const auto& p : t.points) hmax = std::max(hmax, p.h);
  // Arc sampled every 0.5 mm on R ≈ 15 mm: sagitta ≤ 0.5²/(8·15) mm ≈ 2 µm.
  CHECK(hmax == doctest::Approx(0.028).epsilon(1e-4));
  CHECK(t.points.front().s == doctest::Approx(-0.070));
  CHECK(t.points.back().s == doctest::Approx(0.065));
  CHECK(t.height(0.0) == doctest::Approx(0.0).epsilon(1e-12));
  CHECK(t.height(0.030) == doctest::Approx(-0.030 / 40).epsilon(1e-9));
  // Flange thickness: flank crosses h = 10 mm at s = −37.5 mm (32.5 mm from the flange back).
  double s10 = 0;
  for (std::size_t i = 1; i < t.points.size(); ++i)
    if (t.points[i - 1].h >= 0.010 && t.points[i].h < 0.010 && t.points[i].s < 0) {
      const auto& a = t.points[i - 1];
      const auto& b = t.points[i];
      s10 = a.s + (b.s - a.s) * (a.h - 0.010) / (a.h - b.h);
    }
  CHECK(s10 - (-0.070) == doctest::Approx(0.0325).epsilon(1e-6));
}

TEST_CASE("wheelset section: default wheelset has 1375 kg through two solid-equivalent brake discs") {
  const auto p = geometry::default_wheelset_parameters();
  const auto s = geometry::build_wheelset_section(p);
  const auto mp = geometry::section_mass_properties(s.mesh, p.material.density, true);
  MESSAGE("brake disc thickness " << p.brake_disc_thickness << " m, mass " << mp.mass << " kg, polar inertia "
                                  << mp.polar_inertia << " kg m^2, transverse inertia " << mp.transverse_inertia
                                  << " kg m^2, " << s.mesh.element_count() << " quad8, " << s.mesh.node_count() << " nodes");
  CHECK(mp.mass == doctest::Approx(1375.0).epsilon(1e-10));
  CHECK(p.brake_disc_thickness > 0.03);
  CHECK(p.brake_disc_thickness < 0.12);
  auto bare = p;
  bare.brake_disc_thickness = 0;
  const double m_bare = geometry::section_mass_properties(geometry::build_wheelset_section(bare).mesh, 7850, true).mass;
  // Disc mass: two annular plates, closed form.
  const double disc = 2 * 7850 * pi * (p.brake_disc_outer_radius * p.brake_disc_outer_radius -
                                       p.axle_body_radius * p.axle_body_radius) * p.brake_disc_thickness;
  CHECK(mp.mass - m_bare == doctest::Approx(disc).epsilon(1e-10));
  // Every element is a proper quad8 with positive Jacobian (element_samples throws otherwise).
  std::vector<fe::ElementSample> q;
  for (int e = 0; e < s.mesh.element_count(); ++e) CHECK_NOTHROW(fe::element_samples(s.mesh, e, q));
}

TEST_CASE("wheelset section: mass properties of a solid cylinder and of a polygon outline match closed forms") {
  const fe::AxisymmetricMaterial steel{2.1e11, 0.3, 7850.0};
  const double R = 0.1, L = 0.6;
  // Half-section outline r ∈ [0, R], y ∈ [0, L/2], mirrored: the whole cylinder.
  const auto cyl = geometry::build_outline_section({{0, R, R, 0}, {0, 0, L / 2, L / 2}}, steel, 0.03, 0.1, 0.25);
  const auto mp = geometry::section_mass_properties(cyl.mesh, steel.density, true);
  const double m = steel.density * pi * R * R * L;
  // Straight-edged tri6 elements and the degree-5 rule integrate r, r³, r y² exactly.
  CHECK(mp.mass == doctest::Approx(m).epsilon(1e-12));
  CHECK(mp.polar_inertia == doctest::Approx(0.5 * m * R * R).epsilon(1e-12));
  CHECK(mp.transverse_inertia == doctest::Approx(m * (R * R / 4 + L * L / 12)).epsilon(1e-12));
  // An L-shaped hollow outline: volume by Pappus (2π × first moment of area, shoelace formula).
  const geometry::SectionOutline L_shape{{0.05, 0.2, 0.2, 0.1, 0.1, 0.05}, {0.0, 0.0, 0.05, 0.05, 0.3, 0.3}};
  const auto ls = geometry::build_outline_section(L_shape, steel, 0.02, 0.2, 0.2);
  double Sr = 0;  // ∫ r dA by Green: ∮ r² / 2 dy ... use ∫ r dA = −∮ r²/2 dy·(−1)
  for (std::size_t i = 0; i < L_shape.r.size(); ++i) {
    const std::size_t j = (i + 1) % L_shape.r.size();
    const double r0 = L_shape.r[i], r1 = L_shape.r[j], y0 = L_shape.y[i], y1 = L_shape.y[j];
    Sr += (r0 * r0 + r0 * r1 + r1 * r1) * (y1 - y0) / 6.0;  // ∮ r²/2 dy along a straight edge
  }
  const double volume = 2 * 2 * pi * std::abs(Sr);  // mirrored
  CHECK(geometry::section_mass_properties(ls.mesh, steel.density, true).mass == doctest::Approx(steel.density * volume).epsilon(1e-12));
}

TEST_CASE("wheelset section: inconsistent dimensions and bad outlines throw clear errors") {
  auto p = geometry::default_wheelset_parameters();
  auto with = [&](auto change) {
    auto q = p;
    change(q);
    return message_of([&] { geometry::build_wheelset_section(q); });
  };
  CHECK(with([](WheelsetSectionParameters& q) { q.hub_outer_radius = 0.40; }).find("hub outer radius") != std::string::npos);
  CHECK(with([](WheelsetSectionParameters& q) { q.web_thickness = 0.0; }).find("web thickness must be > 0") != std::string::npos);
  CHECK(with([](WheelsetSectionParameters& q) { q.web_thickness = -0.01; }).find("web thickness") != std::string::npos);
  CHECK(with([](WheelsetSectionParameters& q) { q.rim_width = 0.150; }).find("tread spans") != std::string::npos);
  CHECK(with([](WheelsetSectionParameters& q) { q.rim_inner_radius = 0.45; }).find("below the rim inner radius") !=
        std::string::npos);
  CHECK(with([](WheelsetSectionParameters& q) { q.web_centre_y = 0.83; }).find("web") != std::string::npos);
  CHECK(with([](WheelsetSectionParameters& q) { q.brake_disc_centre_y = 0.70; }).find("brake disc") != std::string::npos);
  CHECK(message_of([&] { geometry::fit_brake_disc_thickness(p, 900.0); }).find("below the mass without brake discs") !=
        std::string::npos);
  const fe::AxisymmetricMaterial steel{};
  // Bow-tie: edges 0-1 and 2-3 cross.
  CHECK(message_of([&] { geometry::validate_outline({{0, 0.1, 0.1, 0}, {0, 0.1, 0, 0.1}}); }).find("self-intersecting") !=
        std::string::npos);
  CHECK(message_of([&] { geometry::validate_outline({{-0.01, 0.1, 0.1}, {0, 0, 0.1}}); }).find("r = ") != std::string::npos);
  CHECK(message_of([&] { geometry::validate_outline({{0, 0.1}, {0, 0}}); }).find("at least 3 points") != std::string::npos);
  CHECK(message_of([&] { geometry::build_outline_section({{0, 0.1, 0.1, 0}, {0, 0, 0.1, 0.1}}, steel, 0.0, 0.1, 0.1); })
            .find("element size") != std::string::npos);
}

TEST_CASE("wheelset section: revolved export of the whole wheelset (C3D20 + C3D15 on the axle axis)") {
  const auto s = geometry::build_wheelset_section(geometry::default_wheelset_parameters());
  const int segments = 36;
  const auto m = wheelset::revolve_section(s.mesh, segments, true);
  int axis_elements = 0;
  for (int e = 0; e < s.mesh.element_count(); ++e)
    for (int k = 0; k < 4; ++k)
      if (s.mesh.r[s.mesh.elements[e][k]] == 0.0 && s.mesh.r[s.mesh.elements[e][(k + 1) % 4]] == 0.0) ++axis_elements;
  CHECK(m.wedge_count() == 2 * segments * axis_elements);
  CHECK(m.hex_count() == 2 * segments * (s.mesh.element_count() - axis_elements));
  double ymax = 0, rmax = 0;
  for (const auto& n : m.nodes) ymax = std::max(ymax, std::abs(n[1])), rmax = std::max(rmax, std::hypot(n[0], n[2]));
  CHECK(ymax == doctest::Approx(1.095));
  CHECK(rmax == doctest::Approx(0.488).epsilon(1e-4));  // flange tip: r0 + 28 mm
  // Every C3D20/C3D15 has a positive Jacobian (Abaqus node order) and the elements fill the
  // volume of the axisymmetric body: quadratic arcs over 10° deviate from the circle by
  // O(dθ⁴) ≈ 1e-5 relative (plus the curved tread edges, which both meshes share).
  double volume = 0, min_det = 1e300;
  for (const auto& el : m.elements) volume += solid_volume(m, el, min_det);
  CHECK(min_det > 0.0);
  CHECK(volume == doctest::Approx(1375.0 / 7850.0).epsilon(2e-5));
  std::ostringstream out;
  wheelset::write_wheelset_inp(out, s, segments);
  const std::string text = out.str();
  for (const char* key : {"*NODE", "*ELEMENT, TYPE=C3D20, ELSET=RIM", "*ELEMENT, TYPE=C3D15, ELSET=AXLE", "*MATERIAL",
                          "*SOLID SECTION, ELSET=BRAKE_DISC"})
    CHECK(text.find(key) != std::string::npos);
}

}  // namespace test_wheelset_section
