// `wtsim contact --shift` over the whole lateral range of the contact geometry table, on both
// wheels, in the single-contact, --patch and --strip-study modes (issue #17: every non-zero
// shift used to fail), and its agreement with the coupled model's own table lookups.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "io/case_file.hpp"
#include "io/model_factory.hpp"
#include "io/netcdf_reader.hpp"
#include "io/wheelset_factory.hpp"
#include "model/contact/contact_geometry_table.hpp"
#include "model/system/coupled_model.hpp"
#include "tests/cli/run_wtsim.hpp"

namespace test_cli_contact_shift {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

namespace {
using wtsim::test::run_wtsim;

double json_number(const std::string& json, const std::string& key) {
  const auto k = json.find("\"" + key + "\":");
  REQUIRE(k != std::string::npos);
  return std::stod(json.substr(k + key.size() + 3));
}

std::string shift_text(double shift) {
  std::ostringstream os;
  os.precision(17);
  os << shift;
  return os.str();
}
}  // namespace

TEST_CASE("wtsim contact --shift: every shift of the table range, both wheels, meets the load") {
  const wtsim::contact::ContactTableOptions table;  // the range --shift accepts
  for (const char* side : {"left", "right"}) {
    for (double shift : {table.dy_min, -0.008, -0.004, -0.001, 0.001, 0.004, 0.008, table.dy_max}) {
      CAPTURE(side);
      CAPTURE(shift);
      const auto r = run_wtsim("contact --load 60e3 --side " + std::string(side) + " --shift " + shift_text(shift) + " --json");
      CAPTURE(r.output);
      REQUIRE(r.exit_code == 0);
      CHECK(json_number(r.output, "normal_force") == doctest::Approx(60e3).epsilon(1e-8));
      CHECK(json_number(r.output, "n_patches") >= 1);
      CHECK(json_number(r.output, "shift") == doctest::Approx(shift).epsilon(1e-15));
      // toward the flange the contact angle grows: flange contact at the gauge-side end
      if (shift == table.dy_max) CHECK(json_number(r.output, "contact_angle") > 0.5);
    }
    // just outside the table: an input error naming the option and its range
    const auto out = run_wtsim("contact --load 60e3 --side " + std::string(side) + " --shift " + shift_text(table.dy_max + 1e-4));
    CHECK(out.exit_code == 2);
    CHECK(out.output.find("--shift") != std::string::npos);
    CHECK(out.output.find("out of range") != std::string::npos);
  }
}

TEST_CASE("wtsim contact --shift: patch maps and strip study at both ends of the range") {
  const wtsim::contact::ContactTableOptions table;
  for (const char* side : {"left", "right"}) {
    for (double shift : {table.dy_min, table.dy_max}) {
      CAPTURE(side);
      CAPTURE(shift);
      const std::string args = " --side " + std::string(side) + " --shift " + shift_text(shift);
      const auto patch = (std::filesystem::path(WTSIM_BINARY_DIR) / ("cli_shift_patch_" + std::string(side) + ".nc")).string();
      const auto p = run_wtsim("contact --load 60e3" + args + " --patch " + patch + " --overwrite");
      CAPTURE(p.output);
      REQUIRE(p.exit_code == 0);
      const wtsim::io::NetcdfReader nc(patch);
      CHECK(nc.has_variable("pressure"));
      const auto s = run_wtsim("contact --strip-study" + args + " --json");
      CAPTURE(s.output);
      REQUIRE(s.exit_code == 0);
      CHECK(s.output.find("\"wear_number_per_area\":[") != std::string::npos);
      CHECK(s.output.find("null") == std::string::npos);  // no NaN (written as null)
    }
  }
}

// A rigid wheelset on cheap flexible rails (only the contact matters) with the given [contact] keys.
wtsim::io::CaseParameters rigid_wheelset_case(const std::string& contact_keys, const std::string& name) {
  return wtsim::io::parse_case_text("[wheelset]\nmodel = \"rigid\"\n[track]\nmodel = \"flexible\"\n"
                                    "support = \"continuous\"\nwindow_length = 24.0\nrail.section = \"timoshenko\"\n"
                                    "rail.f_max = 1500.0\n[contact]\n" + contact_keys,
                                    name);
}

// `wtsim contact` options that place the wheelset on the case's track as the coupled model does.
std::string track_geometry_options(const wtsim::io::CaseParameters& c) {
  const auto section = wtsim::io::wheelset_parameters(c);
  const double back_to_back = 2.0 * (section.tape_circle_y - section.tape_circle_offset);
  return " --gauge " + shift_text(c.real("track.gauge")) + " --back-to-back " + shift_text(back_to_back);
}

// The state y with the wheelset moved vertically so that wheel w has the approach `target` (m):
// δ is linear in the wheelset's z, so one secant step is exact; z does not change the lateral shift.
std::vector<double> at_approach(wtsim::system::CoupledModel& m, std::vector<double> y, int w, std::size_t vertical,
                                double target) {
  const double dz = 1e-5;
  const double d0 = m.contact_state(w, 0.0, y.data()).approach;
  y[vertical] += dz;
  const double d1 = m.contact_state(w, 0.0, y.data()).approach;
  y[vertical] += (target - d1) * dz / (d1 - d0);
  return y;
}

TEST_CASE("wtsim contact --shift agrees with the coupled model's contact geometry and normal problem at the same shift") {
  // rigid wheelset on cheap flexible rails: only the contact geometry matters here; the normal
  // model's energy on both sides (the EKP normal problem is what is compared)
  const auto c = rigid_wheelset_case("normal = \"ekp\"\nreference = \"point\"\nnormal_energy = \"model\"\n",
                                     "contact-shift-test");
  // reference = "point": the coupled state then reports the geometric contact point, as `wtsim contact` does
  auto owner = wtsim::io::build_model(c);
  auto* m = dynamic_cast<wtsim::system::CoupledModel*>(owner.get());
  REQUIRE(m != nullptr);
  const std::string setup = track_geometry_options(c);
  auto y = m->static_equilibrium(0.0);
  const std::size_t lateral = m->wheelset_q_offset() + 0;   // rigid wheelset DOF 0: lateral y
  const std::size_t vertical = m->wheelset_q_offset() + 1;  // DOF 1: vertical z
  const double y0 = y[lateral];
  const double static_approach[2] = {m->contact_state(0, 0.0, y.data()).approach,
                                     m->contact_state(1, 0.0, y.data()).approach};
  for (double wheelset_shift : {-0.009, -0.003, 0.002, 0.007}) {
    y[lateral] = y0 + wheelset_shift;
    for (int w = 0; w < 2; ++w) {
      // a lateral shift alone lifts the wheel off or presses it in (the rolling radius changes):
      // move the wheelset vertically back to this wheel's static approach
      const auto yw = at_approach(*m, y, w, vertical, static_approach[w]);
      const auto st = m->contact_state(w, 0.0, yw.data());
      CHECK(st.approach == doctest::Approx(static_approach[w]).epsilon(1e-9));
      // --shift is toward the queried wheel: Δy for the left wheel, −Δy for the right one
      const double shift = w == 0 ? st.lateral_shift : -st.lateral_shift;
      CAPTURE(w);
      CAPTURE(shift);
      const auto r = run_wtsim("contact --load 60e3 --side " + std::string(w == 0 ? "left" : "right") + " --shift " +
                               shift_text(shift) + setup + " --normal-energy model --json");
      CAPTURE(r.output);
      REQUIRE(r.exit_code == 0);
      // same table, same lookup: equal to the printed precision (17 digits)
      CHECK(json_number(r.output, "contact_angle") == doctest::Approx(st.contact_angle).epsilon(1e-12));
      CHECK(json_number(r.output, "rolling_radius") == doctest::Approx(st.rolling_radius).epsilon(1e-12));
      CHECK(json_number(r.output, "contact_y_wheel") == doctest::Approx(st.wheel_y).epsilon(1e-12).scale(1e-3));
      CHECK(json_number(r.output, "contact_y_rail") == doctest::Approx(st.rail_y).epsilon(1e-12).scale(1e-3));
      // the normal problem at the coupled model's approach δ of this state: the same EKP solve
      // on the same table gap, so the normal force and the equivalent semi-axes agree to the
      // printed precision too (no interpolation between them: both look up the same row pair)
      REQUIRE(st.approach > 0.0);
      const auto n = run_wtsim("contact --approach " + shift_text(st.approach) + " --side " +
                               std::string(w == 0 ? "left" : "right") + " --shift " + shift_text(shift) + setup + " --normal-energy model --json");
      CAPTURE(n.output);
      REQUIRE(n.exit_code == 0);
      CHECK(json_number(n.output, "normal_force") == doctest::Approx(st.normal_force).epsilon(1e-10));
      CHECK(json_number(n.output, "ellipse_a") == doctest::Approx(st.semi_axis_x).epsilon(1e-10));
      CHECK(json_number(n.output, "ellipse_b") == doctest::Approx(st.semi_axis_y).epsilon(1e-10));
      CHECK(json_number(n.output, "contact_angle") == doctest::Approx(st.geometric_contact_angle).epsilon(1e-12));
    }
  }
}

// Issue #15: "the coupled model must use the same lateral resultant as the static command". With
// the strip-law energy both evaluate one field U(δ, Δy) (model/contact/strip_law_energy.hpp)
// calibrated at the same load (the coupled model at half the axle load: the static command's
// --strip-law-calibration-load). For the coupled model's own wheel states (static start, then the
// wheelset shifted laterally and moved back vertically to the static approach; frictionless), the
// static command at that Δy and δ must give the coupled model's track-axes force on the wheel:
// N along the geometric normal plus −∂U/∂Δy|δ. The coupled force also carries the potential
// force's elastic parts (rail and wheel gradients, normal turning: −N ∂δ/∂Δy of the deformed
// rails, docs/model.md step 6), which rigid bodies do not have: they are taken out by their own
// output channels, and their size is reported.
TEST_CASE("wtsim contact --normal-energy strip_law gives the coupled model's lateral and vertical resultant") {
  const auto c = rigid_wheelset_case("normal = \"ekp\"\ntangential = \"none\"\nnormal_energy = \"strip_law\"\n",
                                     "contact-strip-law-test");
  auto owner = wtsim::io::build_model(c);
  auto* m = dynamic_cast<wtsim::system::CoupledModel*>(owner.get());
  REQUIRE(m != nullptr);
  const std::string setup = track_geometry_options(c) + " --normal-energy strip_law --strip-law-calibration-load " +
                            shift_text(0.5 * c.real("wheelset.axle_load"));
  auto y = m->static_equilibrium(0.0);
  const std::size_t lateral = m->wheelset_q_offset() + 0;   // rigid wheelset DOF 0: lateral y
  const std::size_t vertical = m->wheelset_q_offset() + 1;  // DOF 1: vertical z
  const double y0 = y[lateral];
  const double static_approach[2] = {m->contact_state(0, 0.0, y.data()).approach,
                                     m->contact_state(1, 0.0, y.data()).approach};
  // through the tread and across the contact jumps near ±0.25 mm, and toward the flange
  for (double wheelset_shift : {0.0, -0.0025, -0.0003, 0.00027, 0.0011, 0.004}) {
    y[lateral] = y0 + wheelset_shift;
    for (int w = 0; w < 2; ++w) {
      const auto yw = at_approach(*m, y, w, vertical, static_approach[w]);  // back to its static approach
      const auto st = m->contact_state(w, 0.0, yw.data());
      REQUIRE(st.approach > 0.0);
      const double shift = w == 0 ? st.lateral_shift : -st.lateral_shift;
      const auto r = run_wtsim("contact --approach " + shift_text(st.approach) + " --side " +
                               std::string(w == 0 ? "left" : "right") + " --shift " + shift_text(shift) + setup +
                               " --json");
      CAPTURE(w);
      CAPTURE(shift);
      CAPTURE(r.output);
      REQUIRE(r.exit_code == 0);
      const double elastic = st.potential_force_rail_gradient + st.potential_force_wheel_gradient + st.potential_force_turning;
      const double fy = json_number(r.output, "lateral_force_track"), fz = json_number(r.output, "vertical_force_track");
      MESSAGE("wheel " << w << ", shift " << shift * 1e3 << " mm: static Fy " << fy << " N, coupled "
                       << st.force_track.y() - elastic << " N (+ elastic parts " << elastic << " N), Fz " << fz
                       << " / " << st.force_track.z() << " N");
      // one field, one lookup: equal to the printed precision (17 digits) up to the round-off of
      // the calibration (two EKP load solves to 1e-13)
      CHECK(json_number(r.output, "normal_force") == doctest::Approx(st.normal_force).epsilon(1e-9));
      CHECK(fy == doctest::Approx(st.force_track.y() - elastic).epsilon(1e-9).scale(1e-3 * st.normal_force));
      CHECK(fz == doctest::Approx(st.force_track.z()).epsilon(1e-9));
      CHECK(json_number(r.output, "lateral_potential_force") ==
            doctest::Approx(st.potential_force_stiffness).epsilon(1e-9).scale(1e-3 * st.normal_force));
      // the elastic parts are small against the resultant's lateral part (Fy/Fz ≈ 0.02 … 0.1)
      CHECK(std::abs(elastic) < 0.05 * std::abs(fy) + 0.002 * st.normal_force);
    }
  }
}

}  // namespace test_cli_contact_shift
