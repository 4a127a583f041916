// The real UIC60 (60E1) section as the case builds it (track.rail.profile = "uic60"):
// properties of the mesh vs the standard's section data, SAFE bending vs Timoshenko with the
// same properties at low k, and the modal cache.
#include <doctest/doctest.h>

#include <filesystem>
#include <numbers>

#include "io/case_file.hpp"
#include "io/rail_section_factory.hpp"
#include "model/fe/section_mesh.hpp"
#include "model/rail/beam_properties_from_mesh.hpp"
#include "model/rail/safe_section.hpp"
#include "model/rail/timoshenko_section.hpp"

namespace test_uic60_section {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

TEST_CASE("UIC60 mesh: area, mass per metre and second moments match the 60E1 data within 1 %") {
  const auto c = io::default_case();
  const auto s = io::rail_section(c);
  const auto p = fe::section_properties(*s.mesh);
  // facts_profiles_standards.md §2.2 (EN 13674-1): A = 76.70 cm², 60.21 kg/m, I_y = 3038.3 cm⁴,
  // I_z = 512.3 cm⁴. The mesh area is exact for the polygon, so only the outline matters.
  CHECK(p.area == doctest::Approx(76.70e-4).epsilon(0.01));
  CHECK(p.area * 7850.0 == doctest::Approx(60.21).epsilon(0.01));
  CHECK(p.i_yy == doctest::Approx(3038.3e-8).epsilon(0.01));
  CHECK(p.i_zz == doctest::Approx(512.3e-8).epsilon(0.01));
  CHECK(s.mesh->quality().min_angle_deg > 20.0);
}

TEST_CASE("UIC60 free rail: SAFE bending at low k matches Timoshenko with the section's own properties") {
  const auto c = io::default_case({"track.rail.mesh_size_head=0.012", "track.rail.mesh_size=0.016"});
  const auto s = io::rail_section(c);
  const auto bp = rail::beam_properties_from_mesh(*s.mesh, 0.4, 0.54);
  fe::IsotropicMaterial mat;
  const rail::TimoshenkoSection beam(bp, mat);
  const double k = 0.5;  // rad/m: wavelength 12.6 m, shear and rotary inertia below 0.1 %
  const auto safe = s.section->solve(k, 2 * std::numbers::pi * 200.0);
  const auto tim = beam.solve(k, 2 * std::numbers::pi * 200.0);
  REQUIRE(safe.omega.size() >= 2);
  REQUIRE(tim.omega.size() >= 2);
  // the two lowest branches are lateral and vertical bending in both models; at this k the
  // section deformation (web/foot) is negligible, so they agree to the discretisation error of
  // the coarse section mesh (~0.5 %) — a wrong inertia or density gives several per cent
  CHECK(safe.omega[0] == doctest::Approx(tim.omega[0]).epsilon(0.01));
  CHECK(safe.omega[1] == doctest::Approx(tim.omega[1]).epsilon(0.01));
}

TEST_CASE("modal cache: the second build is read back, identical, and keyed by every input") {
  const auto dir = (std::filesystem::path(WTSIM_BINARY_DIR) / "test_modal_cache").string();
  std::filesystem::remove_all(dir);
  io::ModalCacheOptions cache{true, dir};
  const auto c = io::default_case({"track.rail.f_max=2000", "track.window_length=6", "track.rail.mesh_size_head=0.012",
                                   "track.rail.mesh_size=0.016"});
  const auto first = io::rail_basis(c, cache);
  CHECK_FALSE(first.from_cache);
  CHECK(std::filesystem::exists(first.cache_file));
  const auto second = io::rail_basis(c, cache);
  CHECK(second.from_cache);
  REQUIRE(second.basis->mode_count() == first.basis->mode_count());
  for (int m = 0; m < first.basis->mode_count(); ++m)
    CHECK(second.basis->modes()[m].omega == first.basis->modes()[m].omega);
  // any input that changes the basis changes the key
  const auto other = io::rail_basis(io::default_case({"track.rail.f_max=2500", "track.window_length=6",
                                                      "track.rail.mesh_size_head=0.012", "track.rail.mesh_size=0.016"}),
                                    cache);
  CHECK_FALSE(other.from_cache);
  CHECK(other.cache_file != first.cache_file);
  // the loss factor only scales the damping: same entry
  const auto damped = io::rail_basis(io::default_case({"track.rail.f_max=2000", "track.window_length=6",
                                                       "track.rail.mesh_size_head=0.012", "track.rail.mesh_size=0.016",
                                                       "track.rail.loss_factor=0.05"}),
                                     cache);
  CHECK(damped.from_cache);
  CHECK(damped.basis->modal_damping(10) == doctest::Approx(first.basis->modal_damping(10) * 0.05 / 0.012));
}

}  // namespace test_uic60_section
