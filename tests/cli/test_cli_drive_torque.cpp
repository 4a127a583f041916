// wheelset.drive_torque (rigid and flexible wheelset: the torque acts on the spin angle or on the
// rigid rotation mode) and the prescribed contact.longitudinal_creepage (the rolling start solves
// the torque that holds it): in the steady rolling state the torque is balanced by
// the contact moments about the axle (the spin equation I_p β̈ = M_y + T at rest): Σ F_X r = T up
// to the axle component of the spin moments, |M_spin sin γ| per wheel (γ the contact angle), and
// to the lever: rolling_radius is the undeformed geometry's, the loaded wheel centre is closer to
// the contact by at most the approach |w_wheel − w_rail|.
// The creepage that carries the force lies on FASTSIM's creep curve, whose slope at vanishing
// creepage is Kalker's linear theory F = G a b C11 |ξ| (FASTSIM's flexibility is derived from
// C11) and which bends below it at finite creepage and with spin: |ξ| ≥ F / (G a b C11).
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>

#include "io/netcdf_reader.hpp"
#include "model/contact/kalker_coefficients.hpp"
#include "tests/cli/run_wtsim.hpp"
#include "tests/cli/small_growth_case.hpp"

namespace test_cli_drive_torque {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

namespace fs = std::filesystem;

namespace {

// The small growth case of the CLI tests without its growth part, on a smooth rail, with the
// wheelset model and a traction input (`drive_torque = T` or `longitudinal_creepage = xi`).
std::string with_traction(const std::string& wheelset_model, const std::string& traction) {
  const bool torque = traction.rfind("drive_torque", 0) == 0;
  // the flexible wheelset's longitudinal rigid-body mode needs a primary suspension to take the
  // tractive force (10 MN/m per journal); the rigid wheelset has no longitudinal coordinate
  const std::string suspension = wheelset_model == "flexible" ? "\nsuspension.longitudinal_stiffness = 1e7" : "";
  std::string s = wtsim::test::small_growth_case({{"model = \"rigid\"", (torque ? traction : "") + suspension},
                                                  // the normal model's energy: with the strip-law default the
                                                  // flexible wheelset's rolling start with a torque does not
                                                  // converge yet (falls back to the static start, issue #15)
                                                  {"[contact]", "normal_energy = \"model\"" + (torque ? "" : "\n" + traction)},
                                                  {"[solver]", "end_time = 0.01"}});
  s = s.substr(0, s.find("[growth]"));
  s.replace(s.find("model = \"rigid\""), 15, "model = \"" + wheelset_model + "\"");
  s.replace(s.find("type = \"random\""), 15, "type = \"none\"");
  s.replace(s.find("run_in_distance = 0.05"), 22, "run_in_distance = 0.0");
  return s + "[output]\nrate = 10000\n";
}

const double poisson = 0.28, youngs = 2.1e11, mu = 0.3;  // the case's contact defaults

// Runs the case; checks Σ F_X r = T (the run's torque, attribute drive_torque) at the first and
// last record and that the creepage lies on the creep curve; returns the first record's mean
// longitudinal creepage of the two wheels.
double check_steady_traction(const std::string& name, const std::string& text) {
  const auto dir = fs::path(WTSIM_BINARY_DIR) / "cli_drive_torque";
  fs::create_directories(dir);
  const auto case_path = (dir / (name + ".toml")).string(), out = (dir / (name + ".nc")).string();
  std::ofstream(case_path) << text;
  const auto r = wtsim::test::run_wtsim("run " + case_path + " --progress none --overwrite -o " + out);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const wtsim::io::NetcdfReader nc(out);
  const double torque = std::stod(nc.attribute("", "drive_torque"));
  const double shear = youngs / (2.0 * (1.0 + poisson));
  const auto fx = nc.read("longitudinal_force"), radius = nc.read("rolling_radius");  // [time][wheel]
  const auto xi = nc.read("longitudinal_creepage"), normal = nc.read("normal_contact_force");
  const auto a = nc.read("contact_semi_axis_longitudinal"), b = nc.read("contact_semi_axis_lateral");
  const auto spin_moment = nc.read("spin_moment"), angle = nc.read("contact_angle");
  const auto w_wheel = nc.read("wheel_displacement_vertical"), w_rail = nc.read("rail_displacement_vertical");
  const std::size_t last = fx.size() - 2;  // last record, left wheel (right at last + 1)
  for (const std::size_t t : {std::size_t(0), last}) {
    const double moment = fx[t] * radius[t] + fx[t + 1] * radius[t + 1];
    double bound = 1e-6 * std::abs(torque);  // the static solve's residual
    for (const std::size_t k : {t, t + 1})
      bound += std::abs(spin_moment[k] * std::sin(angle[k])) + std::abs(fx[k] * (w_wheel[k] - w_rail[k]));
    MESSAGE(name << ": T = " << torque << " N m: sum F_X r = " << moment << " N m, bound on the difference " << bound
                 << " N m");
    CHECK(std::abs(moment - torque) <= bound);
    CHECK(std::abs(moment - torque) <= 2e-3 * std::abs(torque));
    CHECK(fx[t] * torque > 0.0);  // traction pushes the wheels forward, braking back
  }
  for (const std::size_t w : {std::size_t(0), std::size_t(1)}) {
    const std::size_t k = last + w;
    const double c11 = wtsim::contact::kalker_coefficients(a[k] / b[k], poisson).c11;
    const double stiffness = shear * a[k] * b[k] * c11;  // N per unit creepage, Kalker linear theory
    const double xi_linear = std::abs(fx[k]) / stiffness;
    MESSAGE(name << ": T = " << torque << " N m, wheel " << w << ": xi " << xi[k] << ", linear theory " << xi_linear
                 << " (F / mu N = " << std::abs(fx[k]) / (mu * normal[k]) << ")");
    CHECK(xi[k] * torque < 0.0);  // traction: negative creepage (contact.longitudinal_creepage convention)
    CHECK(std::abs(xi[k]) >= xi_linear * (1.0 - 1e-3));  // 1e-3: the C11 table interpolation
  }
  return 0.5 * (xi[0] + xi[1]);
}

}  // namespace

TEST_CASE("drive torque: steady creep force = T / rolling radius, creepage on the creep curve") {
  // traction and braking at 10 % of the adhesion limit μ N r0 = 0.3 · 120 kN · 0.46 m, on the
  // rigid wheelset's spin angle and on the flexible wheelset's rigid rotation mode
  for (const std::string model : {"rigid", "flexible"})
    for (const double torque : {1656.0, -1656.0}) {
      INFO(model << " wheelset, torque " << torque << " N m");
      (void)check_steady_traction(model + "_torque", with_traction(model, "drive_torque = " + std::to_string(torque)));
    }
  // beyond the adhesion limit there is no steady rolling state: an input error
  const auto dir = fs::path(WTSIM_BINARY_DIR) / "cli_drive_torque";
  const auto bad = (dir / "too_much.toml").string();
  std::ofstream(bad) << with_traction("flexible", "drive_torque = 20000.0");
  const auto r = wtsim::test::run_wtsim("check " + bad);
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("wheelset.drive_torque") != std::string::npos);
  // the flexible wheelset without a longitudinal suspension would roll away with the tractive force
  std::string free = with_traction("flexible", "drive_torque = 1656.0");
  free.replace(free.find("suspension.longitudinal_stiffness = 1e7"), 39, "");
  std::ofstream(bad) << free;
  const auto f = wtsim::test::run_wtsim("check " + bad);
  INFO(f.output);
  CHECK(f.exit_code == 2);
  CHECK(f.output.find("longitudinal_stiffness") != std::string::npos);
}

TEST_CASE("prescribed longitudinal creepage: the rolling start solves the torque that holds it") {
  // traction and braking creepage of the order of the torque test's (1.4e-4 there); the start
  // holds ξ0 to 1e-4 |ξ0| (CoupledModel::hold_prescribed_creepage), the run keeps the torque,
  // which the creep forces balance (check_steady_traction)
  for (const std::string model : {"rigid", "flexible"})
    for (const double xi0 : {-2e-4, 2e-4}) {
      INFO(model << " wheelset, creepage " << xi0);
      const double xi = check_steady_traction(model + "_creepage",
                                              with_traction(model, "longitudinal_creepage = " + std::to_string(xi0)));
      MESSAGE(model << ": prescribed creepage " << xi0 << ", at the start " << xi);
      CHECK(std::abs(xi - xi0) <= 1e-4 * std::abs(xi0) + 1e-9);
    }
  // the torque is solved by the rolling start only; both inputs at once are ambiguous
  const auto dir = fs::path(WTSIM_BINARY_DIR) / "cli_drive_torque";
  const auto edited = [](std::string text, const std::string& table, const std::string& line) {
    return text.insert(text.find(table + "\n") + table.size() + 1, line + "\n");
  };
  const std::string creepage = with_traction("rigid", "longitudinal_creepage = -2e-4");
  for (const auto& [name, text, key] :
       {std::tuple{"static_start", edited(creepage, "[solver]", "start = \"static\""), "contact.longitudinal_creepage"},
        std::tuple{"both", edited(creepage, "[wheelset]", "drive_torque = 100.0"), "contact.longitudinal_creepage"}}) {
    const auto bad = (dir / (std::string(name) + ".toml")).string();
    std::ofstream(bad) << text;
    const auto r = wtsim::test::run_wtsim("check " + bad);
    INFO(name << ": " << r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find(key) != std::string::npos);
  }
}

}  // namespace test_cli_drive_torque
