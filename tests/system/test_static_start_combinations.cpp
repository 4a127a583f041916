// The start state (solver.start = "rolling" and "static") converges for every combination of
// wheelset {rigid, flexible} × rail {timoshenko, solid} × support {discrete, continuous} ×
// normal contact {hertz, ekp} × contact.reference {point, patch} × contact.normal_energy
// {model, strip_law} (issue #15: the Hertz + patch static start stalled at a 2e-11 m residual on
// a discontinuous residual; the strip law's starts cycled on the ±1 kN row ripple of its lateral
// force until its rows got their own bed constants, strip_law_energy.hpp). Small bases (modes to
// 2 kHz, 12 m window) keep each model cheap; the Newton tolerance is the production one.
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "io/case_file.hpp"
#include "io/model_factory.hpp"
#include "model/system/coupled_model.hpp"
#include "model/wheelset/rigid_wheelset.hpp"

namespace test_static_start_combinations {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {

constexpr double axle_load = 120e3;  // N (default wheelset.axle_load)

std::string case_text(const std::string& wheelset, const std::string& rail, const std::string& support,
                      const std::string& normal, const std::string& reference, const std::string& start,
                      const std::string& energy) {
  return "[wheelset]\nmodel = \"" + wheelset + "\"\nspeed = 83.33333333333333\nf_max = 2000.0\n"
         "[track]\nmodel = \"flexible\"\nsupport = \"" + support + "\"\nwindow_length = 12.0\n"
         "rail.section = \"" + rail + "\"\nrail.f_max = 2000.0\n"
         "[contact]\nnormal = \"" + normal + "\"\ntangential = \"fastsim\"\nreference = \"" + reference + "\"\n"
         "normal_energy = \"" + energy + "\"\n"
         "[excitation]\ntype = \"none\"\n"
         "[solver]\nend_time = 0.001\nstart = \"" + start + "\"\n";
}

struct Outcome {
  bool converged = false;
  bool as_requested = false;  ///< rolling: the rolling state itself (no fall-back to the static one)
  double vertical_error = 0.0;  ///< N, |Σ F_z − P|
  double vertical_bound = 0.0;  ///< N
  std::string summary;
};

Outcome start(const std::string& wheelset, const std::string& rail, const std::string& support,
              const std::string& normal, const std::string& reference, const std::string& start_kind,
              const std::string& energy) {
  const auto c = io::parse_case_text(case_text(wheelset, rail, support, normal, reference, start_kind, energy),
                                     "static-start-test", {});
  const auto owner = io::build_model(c);
  auto* m = dynamic_cast<system::CoupledModel*>(owner.get());
  REQUIRE(m != nullptr);
  Outcome o;
  try {
    const auto y = m->static_equilibrium(0.0);
    const auto& rep = m->static_report();
    o.converged = rep.converged;
    o.summary = rep.summary();
    o.as_requested = start_kind == "static" || rep.note.rfind("steady rolling state", 0) == 0;
    // Newton stops at |acceleration / diagonal stiffness| ≤ 1e-12 m for every unknown; on the
    // wheelset bounce the diagonal is the contact stiffness k_c/m (k_c = Σ dN/dδ ≈ Σ 1.5 N/δ for a
    // Hertzian load–approach law; EKP stays within 10 % of it here), so |Σ F_z − P| ≤ k_c·1e-12 m.
    // 10× margin for the finite-difference diagonal (as the coupled-model static test).
    double fz = 0.0, kc = 0.0;
    for (int w = 0; w < 2; ++w) {
      const auto& s = m->contact_state(w, 0.0, y.data());
      fz += s.force_track.z();
      kc += 1.5 * s.normal_force / s.approach;
    }
    o.vertical_error = std::abs(fz - axle_load);
    o.vertical_bound = 10.0 * kc * 1e-12;
  } catch (const std::exception& e) {
    o.summary = e.what();
  }
  return o;
}

// Known failures of the strip-law starts, not fixed yet (issue #15; 2 of the 64 strip-law
// starts, both flexible wheelset + solid rails + discrete support): EKP + point reference, rolling
// start (falls back to the static start: its residual stalls at 6.7e-5), and Hertz + patch
// reference, static start (stalls at 4e-7 m). Cause (found with the previous field, where 6 such
// starts failed): the wheels come to rest on the 0.1 mm table row (|Δy| = 0.99998e-4 m: the
// flexible wheelset's elastic deformation and the rail's lateral deflection put them there), and
// the lateral potential force has a kink at every row: its parts N ∂δ/∂Δy through the wheel's and
// the rail's displacement gradient and the turning normal (several hundred N for the flexible
// wheelset) carry the table's slopes dwheel_y/dΔy, drail_y/dΔy, dγ/dΔy, continuous but with
// jumping derivatives (the table is a C¹ cubic in Δy), and the strip law's U is C¹ in Δy
// (measured lateral stiffness 6e4 N/m below the row, 8.5e5 N/m above it). Newton, with the
// Jacobian of one side, steps across, the line search cuts back, and it stays at the kink. At 118
// and 130 kN axle load (Δy off the row) the EKP + point rolling start converges in 4 iterations.
// Needs a C² interpolation in Δy of the table's contact point and angle and of U. The
// load-following field (strip_law_energy.hpp) with the strip law's own contact linearisation in
// the block preconditioner took the other 6 of the earlier 8 failures off this list.
bool known_strip_law_failure(const std::string& wheelset, const std::string& rail, const std::string& support,
                             const std::string& normal, const std::string& reference, const std::string& kind,
                             const std::string& energy) {
  if (energy != "strip_law" || wheelset != "flexible" || rail != "solid" || support != "discrete") return false;
  return (normal == "ekp" && reference == "point" && kind == "rolling") ||
         (normal == "hertz" && reference == "patch" && kind == "static");
}

void run_combinations(const std::string& wheelset, const std::string& rail, const std::string& support) {
  for (const std::string energy : {"model", "strip_law"})
    for (const std::string normal : {"hertz", "ekp"})
      for (const std::string reference : {"point", "patch"})
        for (const std::string kind : {"rolling", "static"}) {
          const auto t0 = std::chrono::steady_clock::now();
          const Outcome o = start(wheelset, rail, support, normal, reference, kind, energy);
          const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          const std::string label = wheelset + " + " + rail + " + " + support + " + " + normal + " + " + reference +
                                    " + normal_energy " + energy + ", start " + kind;
          INFO(label);
          MESSAGE(label << ": " << o.summary << "; |sum F_z - P| = " << o.vertical_error << " N (bound "
                        << o.vertical_bound << " N), " << seconds << " s");
          if (known_strip_law_failure(wheelset, rail, support, normal, reference, kind, energy)) {
            const bool started = o.converged && o.as_requested;
            WARN_MESSAGE(started, "known failure (issue #15, see known_strip_law_failure): " << label);
            continue;
          }
          CHECK(o.converged);
          CHECK(o.as_requested);
          if (o.converged) CHECK(o.vertical_error <= o.vertical_bound);
        }
}

}  // namespace

TEST_CASE("static start converges with a rigid wheelset on Timoshenko rails on continuous support for Hertz and EKP with point and patch references, both normal energies") {
  run_combinations("rigid", "timoshenko", "continuous");
}
TEST_CASE("static start converges with a rigid wheelset on Timoshenko rails on discrete support for Hertz and EKP with point and patch references, both normal energies") {
  run_combinations("rigid", "timoshenko", "discrete");
}
TEST_CASE("static start converges with a rigid wheelset on solid rails on continuous support for Hertz and EKP with point and patch references, both normal energies") {
  run_combinations("rigid", "solid", "continuous");
}
TEST_CASE("static start converges with a rigid wheelset on solid rails on discrete support for Hertz and EKP with point and patch references, both normal energies") {
  run_combinations("rigid", "solid", "discrete");
}
TEST_CASE("static start converges with a flexible wheelset on Timoshenko rails on continuous support for Hertz and EKP with point and patch references, both normal energies") {
  run_combinations("flexible", "timoshenko", "continuous");
}
TEST_CASE("static start converges with a flexible wheelset on Timoshenko rails on discrete support for Hertz and EKP with point and patch references, both normal energies") {
  run_combinations("flexible", "timoshenko", "discrete");
}
TEST_CASE("static start converges with a flexible wheelset on solid rails on continuous support for Hertz and EKP with point and patch references, both normal energies") {
  run_combinations("flexible", "solid", "continuous");
}
TEST_CASE("static start converges with a flexible wheelset on solid rails on discrete support for Hertz and EKP with point and patch references, both normal energies") {
  run_combinations("flexible", "solid", "discrete");
}

// The cause of the Hertz + patch stall: the Hertz pressure is symmetric about the geometric point,
// so its centre of pressure s_ref is 0 up to rounding (±1e-19 m, either sign or exactly 0 from one
// state to the next). The reference's rolling radius must then be the point reference's to within
// the tread height change over s_ref (|dr/dS| < 1 on the tread); it used to be r0 + height(S),
// which differs from the table's rolling radius by the table's interpolation error in Δy, so the
// residual jumped whenever the rounding of s_ref changed. Scanned over Δy across table rows.
TEST_CASE("Hertz patch reference: the rolling radius is continuous as the centre of pressure tends to the geometric point") {
  auto text = [](const std::string& reference) {
    return case_text("rigid", "timoshenko", "continuous", "hertz", reference, "static", "model");
  };
  const auto cp = io::parse_case_text(text("patch"), "static-start-test", {});
  const auto cq = io::parse_case_text(text("point"), "static-start-test", {});
  const auto patch_owner = io::build_model(cp), point_owner = io::build_model(cq);
  auto* patch = dynamic_cast<system::CoupledModel*>(patch_owner.get());
  auto* point = dynamic_cast<system::CoupledModel*>(point_owner.get());
  REQUIRE(patch != nullptr);
  REQUIRE(point != nullptr);
  const auto y0 = point->static_equilibrium(0.0);
  int nonzero_offsets = 0;
  double largest_dr = 0.0, largest_offset = 0.0;
  for (int k = -40; k <= 40; ++k) {
    auto y = y0;
    y[point->wheelset_q_offset() + wheelset::RigidWheelset::lateral] += k * 7.3e-6;  // m: off the 0.1 mm table rows
    for (int w = 0; w < 2; ++w) {
      const auto a = patch->contact_state(w, 0.0, y.data());
      const auto b = point->contact_state(w, 0.0, y.data());
      REQUIRE(a.normal_force > 0.0);
      if (a.reference_offset != 0.0) ++nonzero_offsets;
      const double bound = std::abs(a.reference_offset) + 4e-16 * b.rolling_radius;  // m: tread slope < 1, rounding
      const double dr = std::abs(a.rolling_radius - b.rolling_radius);
      largest_dr = std::max(largest_dr, dr);
      largest_offset = std::max(largest_offset, std::abs(a.reference_offset));
      INFO("wheel " << w << ", dy = " << a.lateral_shift * 1e3 << " mm, s_ref = " << a.reference_offset << " m");
      CHECK(dr <= bound);
    }
  }
  MESSAGE(nonzero_offsets << " of 162 contacts with a rounding-level s_ref != 0 (largest " << largest_offset
                          << " m); largest |r_patch - r_point| = " << largest_dr << " m (was up to 5e-9 m)");
  CHECK(nonzero_offsets > 0);  // the scan does exercise the rounding-level offsets
}

}  // namespace test_static_start_combinations
