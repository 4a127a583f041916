#include "model/wheelset/modal_basis.hpp"

#include <algorithm>
#include <map>
#include <chrono>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

#include "model/fe/axisymmetric_modes.hpp"
#include "model/geometry/wheelset_section.hpp"

namespace wtsim::wheelset {

void ModalBasisOptions::validate() const {
  if (!(max_frequency > 0.0))
    throw std::invalid_argument("modal basis: max frequency must be > 0 Hz, got " + std::to_string(max_frequency));
  if (max_harmonic < 1) throw std::invalid_argument("modal basis: max harmonic must be >= 1");
  if (!(rigid_frequency_limit > 0.0 && rigid_frequency_limit < max_frequency))
    throw std::invalid_argument("modal basis: rigid frequency limit must be in (0, max frequency) Hz");
}

double WheelsetModalBasis::frequency_hz(int k) const { return omega[k] / (2 * std::numbers::pi); }

void WheelsetModalBasis::validate() const {
  const std::size_t m = omega.size();
  if (harmonic.size() != m || family.size() != m || symmetry.size() != m || shape.size() != m)
    throw std::invalid_argument("modal basis: per-mode arrays differ in length");
  if (shapes.rows() != 3 * mesh.node_count()) throw std::invalid_argument("modal basis: shape rows != 3 x node count");
  std::vector<int> families_of_shape(static_cast<std::size_t>(shapes.cols()), 0);  // bit 0: cos, bit 1: sin
  for (std::size_t k = 0; k < m; ++k) {
    if (shape[k] < 0 || shape[k] >= shapes.cols()) throw std::invalid_argument("modal basis: shape index out of range");
    if (harmonic[k] < 0 || (family[k] != 0 && family[k] != 1) || (symmetry[k] != 1 && symmetry[k] != -1))
      throw std::invalid_argument("modal basis: bad harmonic/family/symmetry for mode " + std::to_string(k));
    if (!(omega[k] >= 0.0) || !std::isfinite(omega[k]))
      throw std::invalid_argument("modal basis: frequency of mode " + std::to_string(k) + " must be finite and >= 0");
    if (harmonic[k] >= 1) families_of_shape[shape[k]] |= 1 << family[k];
  }
  // Each n ≥ 1 shape must appear as a complete cos/sin pair (the rotating model needs both).
  for (std::size_t k = 0; k < m; ++k)
    if (harmonic[k] >= 1 && families_of_shape[shape[k]] != 3)
      throw std::invalid_argument("modal basis: mode " + std::to_string(k) + " (n >= 1) lacks its cos/sin partner");
}

std::vector<ShapeGroup> shape_groups(const WheelsetModalBasis& b) {
  std::map<std::pair<int, int>, ShapeGroup> groups;
  for (int k = 0; k < b.size(); ++k) {
    auto& g = groups[{b.harmonic[k], b.symmetry[k]}];
    g.n = b.harmonic[k], g.symmetry = b.symmetry[k];
    auto it = std::find(g.cols.begin(), g.cols.end(), b.shape[k]);
    std::size_t pos = it - g.cols.begin();
    if (it == g.cols.end()) g.cols.push_back(b.shape[k]), g.cos_mode.push_back(-1), g.sin_mode.push_back(-1);
    (b.family[k] == 0 ? g.cos_mode : g.sin_mode)[pos] = k;
  }
  std::vector<ShapeGroup> out;
  for (auto& [key, g] : groups) out.push_back(std::move(g));
  return out;
}

void interpolate_shape(const WheelsetModalBasis& b, int col, int e, const double* N, double& R, double& T, double& Y) {
  R = T = Y = 0;
  const auto& conn = b.mesh.elements[e];
  const int nn = fe::AxisymmetricMesh::nodes_of(b.mesh.types[e]);
  const double* s = b.shapes.col(col).data();
  for (int a = 0; a < nn; ++a) {
    const double* u = s + 3 * conn[a];
    R += N[a] * u[0], T += N[a] * u[1], Y += N[a] * u[2];
  }
}

WheelsetModalBasis build_modal_basis(const geometry::WheelsetSection& section, const ModalBasisOptions& options) {
  options.validate();
  const auto t0 = std::chrono::steady_clock::now();
  const double two_pi = 2 * std::numbers::pi;
  const double w2max = std::pow(two_pi * options.max_frequency, 2);
  struct Entry {
    double omega;
    int n, family, symmetry;
    int col;
  };
  std::vector<Entry> entries;
  std::vector<Eigen::VectorXd> cols;
  for (int n = 0; n <= options.max_harmonic; ++n) {
    int found = 0;
    for (auto sym : {fe::MidPlaneSymmetry::symmetric, fe::MidPlaneSymmetry::antisymmetric})
      for (int fam = 0; fam < (n == 0 ? 2 : 1); ++fam) {
        const fe::HarmonicProblem p{n, fam ? fe::HarmonicFamily::sin_family : fe::HarmonicFamily::cos_family, sym};
        const auto modes = fe::solve_harmonic_modes(section.mesh, section.material, p, w2max, 2.0);
        for (std::size_t k = 0; k < modes.omega2.size(); ++k) {
          double w = std::sqrt(std::max(modes.omega2[k], 0.0));
          if (w < two_pi * options.rigid_frequency_limit) w = 0.0;
          const int col = static_cast<int>(cols.size());
          cols.push_back(modes.shapes.col(static_cast<Eigen::Index>(k)));
          const int s = static_cast<int>(sym);
          if (n == 0) entries.push_back({w, 0, fam, s, col});
          else entries.push_back({w, n, 0, s, col}), entries.push_back({w, n, 1, s, col});
          ++found;
        }
      }
    if (found == 0) break;
    if (n == options.max_harmonic)
      throw std::runtime_error("modal basis: harmonic n = " + std::to_string(n) + " still has modes below " +
                               std::to_string(options.max_frequency) + " Hz; raise max_harmonic");
  }
  std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    if (a.omega != b.omega) return a.omega < b.omega;
    if (a.col != b.col) return a.col < b.col;
    return a.family < b.family;
  });
  WheelsetModalBasis b;
  b.mesh = section.mesh;
  b.material = section.material;
  b.nominal_radius = section.nominal_radius;
  b.journal_centre_y = section.journal_centre_y;
  b.journal_inner_radius = section.journal_inner_radius;
  b.shapes.resize(3 * section.mesh.node_count(), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t c = 0; c < cols.size(); ++c) b.shapes.col(static_cast<Eigen::Index>(c)) = cols[c];
  for (const auto& e : entries) {
    b.omega.push_back(e.omega);
    b.harmonic.push_back(e.n);
    b.family.push_back(e.family);
    b.symmetry.push_back(e.symmetry);
    b.shape.push_back(e.col);
  }
  b.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return b;
}

}  // namespace wtsim::wheelset
