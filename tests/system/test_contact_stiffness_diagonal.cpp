// The wheelset part of the static start's stiffness diagonal by differences along the contact's
// input directions (contact_stiffness_diagonal.hpp) equals the per-coordinate forward
// differences it replaced, for the contact options that read the wheelset differently (EKP and
// Hertz, point and patch reference, the strip-law energy, the lateral potential force).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "io/case_file.hpp"
#include "io/model_factory.hpp"
#include "model/system/contact_stiffness_diagonal.hpp"
#include "model/system/coupled_model.hpp"

namespace test_contact_stiffness_diagonal {  // file scope of its own (unity batches)

using namespace wtsim;

namespace {

std::string case_text(const std::string& normal, const std::string& reference, const std::string& energy,
                      bool potential) {
  return "[wheelset]\nmodel = \"flexible\"\nspeed = 83.33333333333333\nf_max = 2000.0\n"
         "[track]\nmodel = \"flexible\"\nsupport = \"discrete\"\nwindow_length = 12.0\n"
         "rail.section = \"solid\"\nrail.f_max = 2000.0\n"
         "[contact]\nnormal = \"" + normal + "\"\ntangential = \"fastsim\"\nreference = \"" + reference + "\"\n"
         "normal_energy = \"" + energy + "\"\nlateral_potential_force = " + (potential ? "true" : "false") + "\n"
         "[excitation]\ntype = \"none\"\n[solver]\nend_time = 0.001\n";
}

void compare(const std::string& normal, const std::string& reference, const std::string& energy, bool potential) {
  const auto c = io::parse_case_text(case_text(normal, reference, energy, potential), "contact-stiffness-test", {});
  const auto owner = io::build_model(c);
  auto* m = dynamic_cast<system::CoupledModel*>(owner.get());
  REQUIRE(m != nullptr);
  std::vector<double> y = m->static_equilibrium(0.0);  // in contact, the steady spin rate set
  const int nw = m->wheelset().dof_count();
  const std::size_t q0 = m->wheelset_q_offset(), v0 = m->wheelset_v_offset();
  std::vector<double> scratch(y.size());
  for (int w = 0; w < 2; ++w) {
    auto& contact = m->coupling(w);
    std::vector<double> directional(std::size_t(nw), 0.0);
    system::add_contact_stiffness_diagonal(contact, 0.0, y, nw, directional, scratch);
    CHECK(contact.state().normal_force > 0.0);
    // reference: one forward difference per coordinate, the same step
    const auto accelerations = [&] {
      contact.evaluate(0.0, y.data(), nullptr);
      std::fill(scratch.begin(), scratch.end(), 0.0);
      contact.apply_forces(scratch.data());
      return std::vector<double>(scratch.begin() + long(v0), scratch.begin() + long(v0) + nw);
    };
    const std::vector<double> base = accelerations();
    std::vector<double> per_coordinate(static_cast<std::size_t>(nw));
    const double h = 1e-8;
    for (int i = 0; i < nw; ++i) {
      const double qi = y[q0 + std::size_t(i)];
      y[q0 + std::size_t(i)] = qi + h;
      per_coordinate[std::size_t(i)] = -(accelerations()[std::size_t(i)] - base[std::size_t(i)]) / h;
      y[q0 + std::size_t(i)] = qi;
    }
    double largest = 0.0;
    for (double d : per_coordinate) largest = std::max(largest, std::abs(d));
    // Both are forward differences of the same G(q) with steps of norm h, so they agree to the
    // truncation error h |∂²G| / |∂G| ≈ h |P| / δ relative (|P| ≲ 0.5 m per unit coordinate at
    // the tread, δ ≈ 1e-4 m: 5e-5; EKP's strip-wise load law curves more, measured ≤ 1.02e-4 on
    // the patch reference, Hertz ≤ 1.7e-5) plus round-off ε |G| / h (≈ 1e-8 of the largest
    // entry): 3e-4 of each entry plus 1e-6 of the largest. The start's hold test (|D| > 100 s⁻²)
    // is far coarser than the 1e-6 term (≈ 5 s⁻²).
    int worst = 0;
    double worst_excess = -HUGE_VAL;
    for (int i = 0; i < nw; ++i) {
      const double a = directional[std::size_t(i)], b = per_coordinate[std::size_t(i)];
      const double excess = std::abs(a - b) - (3e-4 * std::abs(b) + 1e-6 * largest);
      if (excess > worst_excess) worst_excess = excess, worst = i;
    }
    const std::string label = normal + " " + reference + " " + energy + (potential ? " potential" : "");
    INFO(label << " wheel " << w
                << ": worst coordinate " << m->wheelset().dof_name(worst) << " directional "
                << directional[std::size_t(worst)] << " per coordinate " << per_coordinate[std::size_t(worst)]
                << " (largest |D| " << largest << ")");
    CHECK(worst_excess <= 0.0);
  }
}

}  // namespace

TEST_CASE("contact stiffness diagonal: directional differences equal the per-coordinate ones") {
  compare("ekp", "patch", "model", false);
  compare("hertz", "point", "model", false);
  compare("ekp", "point", "model", true);
  compare("hertz", "patch", "strip_law", false);
}

}  // namespace test_contact_stiffness_diagonal
