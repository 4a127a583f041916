// The coupled model's fused right-hand side (CoupledModel::full_rhs: each rail's rows of J·y, its
// pad and contact forces in one fork side, the wheelset rows after the join) against the
// unfused explicit_rhs + J·y (the column-wise product): the same terms summed in another order,
// so equal to round-off; and bitwise the same on one and on two threads.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "io/case_file.hpp"
#include "io/model_factory.hpp"
#include "model/system/coupled_model.hpp"
#include "model/system/row_compressed_operator.hpp"

namespace test_coupled_full_rhs {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {

std::unique_ptr<system::SimulationModel> small_model(const std::string& wheelset, int threads, const std::string& support = "discrete") {
  const std::string text = R"([wheelset]
model = ")" + wheelset + R"("
f_max = 3000.0
[track]
model = "flexible"
support = ")" + support + R"("
window_length = 24.0
rail.section = "timoshenko"
rail.f_max = 2500.0
[contact]
normal = "ekp"
[excitation]
type = "random"
rails = "independent"
)";
  auto c = io::parse_case_text(text, "full-rhs-test", {"solver.threads=" + std::to_string(threads)});
  return io::build_model(c);
}

}  // namespace

TEST_CASE("coupled model: full_rhs = explicit_rhs + J y to round-off, bitwise on one and two threads") {
  for (const auto& [wheelset, support] : {std::pair<std::string, std::string>{"rigid", "discrete"}, {"flexible", "discrete"},
                                           {"flexible", "continuous"}}) {
    CAPTURE(wheelset);
    CAPTURE(support);
    auto one = small_model(wheelset, 1, support), two = small_model(wheelset, 2, support);
    auto* m = dynamic_cast<system::CoupledModel*>(one.get());
    REQUIRE(m != nullptr);
    REQUIRE(two->fork_join()->threads() == 2);
    std::vector<double> y = m->static_equilibrium(0.0);
    // a dynamic state: velocities of every coordinate, small enough to keep both wheels in contact
    for (std::size_t i = 0; i < y.size(); ++i) y[i] += 1e-9 * std::sin(0.7 * double(i)) + (i % 2 ? 1e-4 : 0.0) * std::cos(1.3 * double(i));
    const std::size_t n = y.size();
    const system::CscMatrix& J = m->implicit_operator();
    // the compressed part in rows; a continuous support adds its structured part itself
    const auto rows = system::RowCompressedOperator::from_csc(m->compressed_implicit_operator());
    const double t = 1.3e-3;
    std::vector<double> fused1(n, -1.0), fused2(n, -2.0), fe(n), reference(n, 0.0);
    REQUIRE(one->full_rhs(t, y.data(), fused1.data(), rows));
    REQUIRE(two->full_rhs(t, y.data(), fused2.data(), rows));
    CHECK(std::memcmp(fused1.data(), fused2.data(), n * sizeof(double)) == 0);
    one->explicit_rhs(t, y.data(), fe.data());
    reference = fe;
    J.multiply_add(y.data(), reference.data());
    // Both sum, per row, the terms of J·y (k_J of them) and those of f_E (a few per row: the pad
    // force's rail part and sleeper part, point loads, one contact term per probe pass), in
    // another order; each order is within γ_k Σ|terms| of the exact sum (k terms,
    // γ_k = k u / (1 − k u)), so 2 γ_k Σ|terms| with k = k_J + 16 bounds the difference. Σ|terms|:
    // Σ|J_rc y_c| + the pad force's rail part (sleepers held at zero) and sleeper part (the
    // rest; the two nearly cancel: the pad is compressed between rail and sleeper) + the contact
    // and load part (f_E less the pads).
    std::vector<double> pads(n, 0.0), rail_part(n, 0.0), rail_only = y;
    auto& track = const_cast<system::TrackSystem&>(m->track());  // (non-const only for its force scratch)
    track.add_support_forces(t, y.data(), pads.data());
    for (int r = 0; r < 2; ++r)
      std::fill(rail_only.begin() + std::ptrdiff_t(m->track().sleeper_offset(r)), rail_only.begin() + std::ptrdiff_t(m->track().rail_end(r)), 0.0);
    track.add_support_forces(t, rail_only.data(), rail_part.data());
    std::vector<double> scale(n, 0.0);
    for (std::size_t r = 0; r < n; ++r)
      scale[r] = std::abs(rail_part[r]) + std::abs(pads[r] - rail_part[r]) + std::abs(fe[r] - pads[r]);
    // J's terms: those of its compressed part, and a continuous support's structured terms one
    // by one (J sums some of them into one entry: the rail's −ω² and the pad's −K on a q̈
    // diagonal, the layer's −K/μ and V²k²)
    std::vector<int> terms(n, 16);
    const system::CscMatrix& C = m->compressed_implicit_operator();
    for (int c = 0; c < C.cols; ++c)
      for (int k = C.col_ptr[std::size_t(c)]; k < C.col_ptr[std::size_t(c) + 1]; ++k) {
        const auto r = std::size_t(C.row_index[std::size_t(k)]);
        scale[r] += std::abs(C.values[std::size_t(k)] * y[std::size_t(c)]);
        ++terms[r];
      }
    for (int r = 0; r < 2; ++r) {
      const support::ContinuousSupport* cs = m->track().continuous_support(r);
      if (cs == nullptr) continue;
      for (const system::Triplet& e : cs->structured_triplets(m->track().speed(), int(m->track().q_offset(r)), int(m->track().sleeper_offset(r)))) {
        scale[std::size_t(e.row)] += std::abs(e.value * y[std::size_t(e.col)]);
        ++terms[std::size_t(e.row)];
      }
    }
    CHECK((support == "continuous") == (C.nnz() < J.nnz()));
    const double u = std::numeric_limits<double>::epsilon() / 2;
    double worst = 0.0, largest = 0.0;
    for (std::size_t r = 0; r < n; ++r) {
      const double bound = 2.0 * terms[r] * u / (1.0 - terms[r] * u) * scale[r];
      const double diff = std::abs(fused1[r] - reference[r]);
      CHECK_MESSAGE(diff <= bound, "row " << r << " (" << m->state_name(r) << "): " << fused1[r] << " vs " << reference[r]);
      worst = std::max(worst, diff / std::max(bound, 1e-300));
      largest = std::max(largest, std::abs(reference[r]));
    }
    CHECK(largest > 0.0);
    MESSAGE("largest difference / bound: " << worst);
    // a model-side contact force is there (not a trivially zero f_E)
    CHECK(std::abs(fe[m->wheelset_v_offset()]) + std::abs(fe[m->wheelset_v_offset() + 1]) + std::abs(fe[m->wheelset_v_offset() + 2]) > 0.0);
  }
}

}  // namespace test_coupled_full_rhs
