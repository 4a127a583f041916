// Residual flexibility of the rail modes between f_max and a top frequency at the contact point
// (docs/verification.md "Convergence with f_max"). Not a Google Benchmark: a study program.
//
//   build/bench/bench_fmax_residual CASE F_TOP F1,F2,... [y z]
//
// Builds (or reads from the modal cache) the rail basis of CASE with track.rail.f_max = F_TOP and
// prints, for each F_i, the static flexibility carried by the modes with F_i < f ≤ F_TOP
// at the section point (y, z) (default: crown, 0.2 mm inside, where the contact force is
// applied), for a vertical and a lateral point force:
//   ΔR(F_i) = Σ_{F_i < f_m ≤ F_TOP} Φ_m(p)² / ω_m²   (m/N)
// — what raising f_max from F_i to F_TOP adds to the point receptance below F_i.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "io/case_file.hpp"
#include "io/rail_section_factory.hpp"
#include "model/rail/rail_point_probe.hpp"

using namespace wtsim;

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s CASE F_TOP F1,F2,... [y z]\n", argv[0]);
    return 2;
  }
  std::ifstream in(argv[1]);
  std::stringstream text;
  text << in.rdbuf();
  const double f_top = std::stod(argv[2]);
  std::vector<double> rungs;
  std::stringstream list(argv[3]);
  for (std::string s; std::getline(list, s, ',');) rungs.push_back(std::stod(s));
  const double y = argc > 5 ? std::stod(argv[4]) : 0.0, z = argc > 5 ? std::stod(argv[5]) : -2e-4;
  const auto c = io::parse_case_text(text.str(), argv[1], {"track.rail.f_max=" + std::string(argv[2])});
  const auto b = io::rail_basis(c, io::ModalCacheOptions{});
  const auto& basis = *b.basis;
  const auto probe = basis.probe(y, z);
  std::vector<double> phi(std::size_t(3 * basis.mode_count()));
  probe.mode_values(0.0, phi);
  std::printf("# %s, %d modes to %g Hz (%s), point (%g, %g) m\n", b.section.section->description().c_str(),
              basis.mode_count(), f_top, b.from_cache ? "cache" : "built", y, z);
  std::printf("# f_max_Hz modes_below dR_vertical_m/N dR_lateral_m/N dR_vertical*w_c dR_lateral*w_c\n");
  for (double f : rungs) {
    const double wc = 2 * std::numbers::pi * f;
    double rv = 0.0, rl = 0.0;
    int below = 0;
    for (int m = 0; m < basis.mode_count(); ++m) {
      const auto& mode = basis.modes()[std::size_t(m)];
      if (mode.omega <= wc) {
        ++below;
        continue;
      }
      const double w2 = mode.omega * mode.omega;
      rl += phi[std::size_t(3 * m + 1)] * phi[std::size_t(3 * m + 1)] / w2;
      rv += phi[std::size_t(3 * m + 2)] * phi[std::size_t(3 * m + 2)] / w2;
    }
    std::printf("%g %d %.4e %.4e %.4e %.4e\n", f, below, rv, rl, rv * wc, rl * wc);
  }
  return 0;
}
