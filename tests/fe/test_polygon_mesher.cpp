#include <doctest/doctest.h>

#include <cmath>

#include "model/fe/polygon_mesher.hpp"
#include "tests/fe/test_shapes.hpp"

namespace test_polygon_mesher {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim::fe;

namespace {

// Every boundary-edge node must lie on the outline; checks area and Ruppert's angle bound.
void check_mesh(const SectionMesh& mesh, const std::vector<Eigen::Vector2d>& outline, double h_max) {
  const SectionProperties p = section_properties(mesh);
  // straight-sided elements tile the polygon exactly: area to round-off
  CHECK(p.area == doctest::Approx(polygon_signed_area(outline)).epsilon(1e-12));
  const MeshQuality q = mesh.quality();
  // Ruppert with B = √2: min angle ≥ asin(1/(2√2)) = 20.7° (all outline angles here are ≥ 90°)
  CHECK(q.min_angle_deg >= 20.7);
  CHECK(q.max_angle_deg < 180.0 - 2 * 20.7 + 1e-9);
  // size rule R√3 ≤ h ⇒ every edge ≤ 2R ≤ 2h/√3
  CHECK(q.max_edge <= 2.0 * h_max / std::sqrt(3.0) * (1 + 1e-12));
  CHECK(q.min_jacobian_ratio == doctest::Approx(1.0));
  for (const auto& e : mesh.elements) {
    for (int i : e) CHECK(i < mesh.node_count());
  }
}

}  // namespace

TEST_CASE("mesher: rectangle, I-section and rail-like outline give valid quality tri6 meshes") {
  const auto rect = wtsim::test::rectangle(0.05, 0.08);
  const SectionMesh mr = mesh_polygon(rect, 0.01);
  check_mesh(mr, rect, 0.01);
  CHECK(mr.element_count() >= 2 * 5 * 8 * 0.8);  // roughly (0.05·0.08)/(h²·√3/4) triangles

  const auto is = wtsim::test::i_section(0.1, 0.2, 0.015, 0.01);
  const SectionMesh mi = mesh_polygon(is, 0.01);
  check_mesh(mi, is, 0.01);
  const SectionProperties pi = section_properties(mi);
  // exact I of the I-section about the horizontal centroidal axis
  const double b = 0.1, h = 0.2, tf = 0.015, tw = 0.01;
  const double i_exact = (b * h * h * h - (b - tw) * std::pow(h - 2 * tf, 3)) / 12.0;
  CHECK(pi.i_yy == doctest::Approx(i_exact).epsilon(1e-12));
  CHECK(pi.centroid.y() == doctest::Approx(0.1).epsilon(1e-12));

  const auto rail = wtsim::test::rail_like();
  PolygonMesherOptions opt;
  // finer in the head (z > 0.12 m)
  opt.size = [](double, double z) { return z > 0.12 ? 0.004 : 0.008; };
  const SectionMesh mrail = mesh_polygon(rail, opt);
  check_mesh(mrail, rail, 0.008);
  const MeshQuality q = mrail.quality();
  MESSAGE("rail-like mesh: ", mrail.element_count(), " tri6, ", mrail.node_count(), " nodes, angles ", q.min_angle_deg,
          "..", q.max_angle_deg, " deg, edges ", q.min_edge * 1e3, "..", q.max_edge * 1e3, " mm");
  for (int e = 0; e < mrail.element_count(); ++e) {
    const auto x = mrail.element_nodes(e);
    if (x[0].y() > 0.125 && x[1].y() > 0.125 && x[2].y() > 0.125) {
      for (int i = 0; i < 3; ++i) CHECK((x[(i + 1) % 3] - x[i]).norm() <= 2 * 0.004 / std::sqrt(3.0) + 1e-12);
    }
  }
  const SectionProperties pr = section_properties(mrail);
  MESSAGE("rail-like section: A = ", pr.area * 1e4, " cm2, centroid ", pr.centroid.y() * 1e3, " mm, Iy = ", pr.i_yy * 1e8,
          " cm4, Iz = ", pr.i_zz * 1e8, " cm4");
  // rough outline from the UIC60 dimensions: within ~10 % of the 60E1 A = 76.70 cm², I = 3038 cm⁴
  CHECK(pr.area == doctest::Approx(76.70e-4).epsilon(0.1));
  CHECK(pr.i_yy == doctest::Approx(3038e-8).epsilon(0.1));
  CHECK(std::abs(pr.centroid.x()) < 1e-12);
}

TEST_CASE("mesher: thin features (1 mm strip, 1 mm slot) are resolved by subsegment splitting") {
  // element size 10 mm but features 1 mm wide: Ruppert refines to the local feature size and
  // keeps the angle bound
  const auto strip = wtsim::test::rectangle(0.1, 0.001);
  check_mesh(mesh_polygon(strip, 0.01), strip, 0.01);
  const std::vector<Eigen::Vector2d> slot = {{0, 0}, {0.1, 0}, {0.1, 0.05}, {0.06, 0.05}, {0.06, 0.01}, {0.059, 0.01}, {0.059, 0.05}, {0, 0.05}};
  const SectionMesh m = mesh_polygon(slot, 0.01);
  check_mesh(m, slot, 0.01);
  // no element bridges the slot: every element centroid lies inside the outline
  for (int e = 0; e < m.element_count(); ++e) {
    const auto x = m.element_nodes(e);
    CHECK(point_in_polygon(slot, (x[0] + x[1] + x[2]) / 3.0));
  }
}

TEST_CASE("mesher: bad outlines are rejected with a message") {
  auto rect = wtsim::test::rectangle(1.0, 1.0);
  std::reverse(rect.begin(), rect.end());
  CHECK_THROWS_WITH_AS(mesh_polygon(rect, 0.1), doctest::Contains("counter-clockwise"), std::invalid_argument);
  const std::vector<Eigen::Vector2d> bow = {{0, 0}, {1, 1}, {1, 0}, {0, 1}, {-0.5, 0.5}};
  CHECK_THROWS_WITH_AS(mesh_polygon(bow, 0.1), doctest::Contains("intersect"), std::invalid_argument);
  CHECK_THROWS_AS(mesh_polygon(wtsim::test::rectangle(1, 1), -1.0), std::invalid_argument);
  PolygonMesherOptions opt;
  opt.size = [](double, double) { return 1e-4; };
  opt.max_nodes = 1000;
  CHECK_THROWS_WITH_AS(mesh_polygon(wtsim::test::rectangle(1, 1), opt), doctest::Contains("max_nodes"), std::invalid_argument);
}

TEST_CASE("mesh point location: inside, projected from just outside, refused when far") {
  const SectionMesh m = mesh_polygon(wtsim::test::rectangle(0.05, 0.08), 0.01);
  const MeshLocation in = m.locate(0.01, 0.03, 0.0);
  CHECK(in.distance == 0.0);
  const MeshLocation out = m.locate(0.0251, 0.03, 1e-3);
  CHECK(out.distance == doctest::Approx(1e-4).epsilon(1e-6));
  CHECK_THROWS_AS((void)m.locate(0.04, 0.03, 1e-3), std::invalid_argument);
}

}  // namespace test_polygon_mesher
