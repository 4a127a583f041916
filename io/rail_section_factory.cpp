#include "io/rail_section_factory.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "io/input_error.hpp"
#include "io/input_file.hpp"
#include "io/sha256.hpp"
#include "model/fe/polygon_mesher.hpp"
#include "model/geometry/polygon_properties.hpp"
#include "model/geometry/uic60_rail.hpp"
#include "model/rail/beam_properties_from_mesh.hpp"
#include "model/rail/cyclic_window.hpp"
#include "model/rail/safe_section.hpp"
#include "model/rail/timoshenko_section.hpp"
#include "model/support/static_decay.hpp"

namespace wtsim::io {
namespace {

std::vector<Eigen::Vector2d> read_outline_file(const std::string& path) {
  std::ifstream in = open_input_file(path, "rail outline file (track.rail.profile)");
  std::vector<Eigen::Vector2d> pts;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (const auto h = line.find('#'); h != std::string::npos) line.resize(h);
    for (char& ch : line)
      if (ch == ',' || ch == '\t' || ch == ';') ch = ' ';
    std::istringstream ls(line);
    double y, z;
    std::string extra;
    if (!(ls >> y)) continue;
    if (!(ls >> z) || (ls >> extra) || !std::isfinite(y) || !std::isfinite(z))
      throw InputError(path + ":" + std::to_string(number) + ": error: expected two finite numbers y z (mm)");
    pts.emplace_back(y * 1e-3, z * 1e-3);
  }
  if (pts.size() > 1 && (pts.front() - pts.back()).norm() < 1e-9) pts.pop_back();  // closing point given twice
  if (pts.size() < 3) throw InputError(path + ": error: a closed outline needs at least 3 points");
  std::vector<double> y, z;
  for (const auto& p : pts) {
    y.push_back(p.x());
    z.push_back(p.y());
  }
  if (geometry::polygon_self_intersects(y, z))
    throw InputError(path + ": error: the rail outline intersects itself (track.rail.profile)");
  if (fe::polygon_signed_area(pts) < 0) std::reverse(pts.begin(), pts.end());  // make it counter-clockwise
  return pts;
}


}  // namespace

std::vector<Eigen::Vector2d> rail_outline(const CaseParameters& c) {
  const auto& profile = c.text("track.rail.profile");
  if (profile != "uic60") return read_outline_file(profile);
  const auto o = geometry::uic60_outline(std::min(4e-3, c.real("track.rail.mesh_size_head")));
  std::vector<Eigen::Vector2d> pts;
  for (std::size_t i = 0; i < o.y.size(); ++i) pts.emplace_back(o.y[i], o.z[i]);
  return pts;
}

namespace {
/// The cyclic window must be long enough that the wheel does not load its own periodic images
/// (model/support/static_decay.hpp): refuse when they change the static deflection by more
/// than 50 %, warn above 1 %. The slower of the vertical and lateral decays decides.
void check_window_against_decay(const CaseParameters& c, const fe::SectionMesh& mesh, const fe::IsotropicMaterial& mat) {
  const auto number = [](double v) {
    std::ostringstream os;
    os.precision(3);
    os << v;
    return os.str();
  };
  const auto bp = rail::beam_properties_from_mesh(mesh, c.real("track.rail.shear_coefficient_vertical"),
                                                  c.real("track.rail.shear_coefficient_lateral"));
  const double bay = c.real("track.sleeper_spacing");
  const double beta = std::min(
      support::static_decay_wavenumber(c.real("track.pad.vertical_stiffness"), c.real("track.ballast.vertical_stiffness"),
                                       bay, mat.youngs_modulus, bp.i_vertical),
      support::static_decay_wavenumber(c.real("track.pad.lateral_stiffness"), c.real("track.ballast.lateral_stiffness"),
                                       bay, mat.youngs_modulus, bp.i_lateral));
  const double length = c.real("track.window_length");
  const double error = support::periodic_image_error(beta, length);
  const auto bound = [&](double tol) { return number(support::minimum_window_length(beta, tol)); };
  const std::string why = "the static rail deflection decays as exp(-beta x) with beta = " + number(beta) +
                          " 1/m (pads, ballast, rail bending), so the load's periodic images change it by up to " +
                          number(100.0 * error) + " %";
  if (error > 0.5)
    c.reject("track.window_length", "the window is too short: " + why + "; use at least " + bound(0.5) + " m (" +
                                        bound(0.01) + " m for 1 %)");
  if (error > 0.01)
    std::cerr << "warning: track.window_length = " << number(length) << " m: " << why << "; use at least " << bound(0.01)
              << " m for 1 %\n";
}
}  // namespace

RailSectionBuild rail_section(const CaseParameters& c) {
  const auto outline = rail_outline(c);
  double z_min = 1e9, z_max = -1e9;
  for (const auto& p : outline) {
    z_min = std::min(z_min, p.y());
    z_max = std::max(z_max, p.y());
  }
  const double h_head = c.real("track.rail.mesh_size_head"), h = c.real("track.rail.mesh_size");
  const double z_head = z_max - 0.3 * (z_max - z_min);
  fe::PolygonMesherOptions mo;
  mo.size = [=](double, double z) { return z > z_head ? h_head : h; };
  RailSectionBuild b;
  try {
    b.mesh = std::make_shared<const fe::SectionMesh>(fe::mesh_polygon(outline, mo));
  } catch (const std::invalid_argument& e) {
    c.reject("track.rail.profile", std::string("cannot mesh the rail outline: ") + e.what());
  }
  fe::IsotropicMaterial mat;
  mat.youngs_modulus = c.real("track.rail.youngs_modulus");
  mat.poisson_ratio = c.real("track.rail.poisson_ratio");
  mat.density = c.real("track.rail.density");
  std::string key = "wtsim rail basis v1\nsection = " + c.text("track.rail.section") + "\n";
  std::string outline_text;
  for (const auto& p : outline) outline_text += key_number(p.x()) + " " + key_number(p.y()) + "\n";
  key += "outline_sha256 = " + sha256_hex(outline_text) + "\nmesh_size_head = " + key_number(h_head) +
         "\nmesh_size = " + key_number(h) + "\nE = " + key_number(mat.youngs_modulus) + "\nnu = " + key_number(mat.poisson_ratio) +
         "\nrho = " + key_number(mat.density) + "\n";
  if (c.text("track.rail.section") == "solid") {
    b.section = std::make_shared<const rail::SafeSection>(*b.mesh, mat);
  } else {
    const auto bp = rail::beam_properties_from_mesh(*b.mesh, c.real("track.rail.shear_coefficient_vertical"),
                                                    c.real("track.rail.shear_coefficient_lateral"));
    b.section = std::make_shared<const rail::TimoshenkoSection>(bp, mat);
    key += "kappa_vertical = " + key_number(bp.shear_coefficient_vertical) +
           "\nkappa_lateral = " + key_number(bp.shear_coefficient_lateral) + "\n";
  }
  b.options.length = c.real("track.window_length");
  b.options.bay = c.real("track.sleeper_spacing");
  b.options.f_max = c.real("track.rail.f_max");
  b.options.loss_factor = c.real("track.rail.loss_factor");
  try {
    (void)rail::make_cyclic_window(b.options.length, b.options.bay);
  } catch (const std::invalid_argument& e) {
    c.reject("track.window_length", e.what());
  }
  check_window_against_decay(c, *b.mesh, mat);
  key += "L = " + key_number(b.options.length) + "\nbay = " + key_number(b.options.bay) + "\nf_max = " +
         key_number(b.options.f_max) + "\n";
  b.cache_key = key;
  return b;
}

namespace {
// The shapes are stored plain: a deflated 30–50 MB entry took longer to inflate than the rest
// of the model build; an entry written deflated by an older wtsim is rewritten once.
void write_rail_cache_entry(const std::string& path, const std::string& key, const rail::CyclicRailBasis& basis) {
  write_cache_entry(path, "wtsim modal cache: cyclic rail basis", key, [&](NetcdfDataset& nc) {
    const auto n = basis.pair_harmonics();
    const auto& m = basis.pair_shapes();  // (dof, pair) column-major = (pair, dof) row-major
    nc.add_dimension("pair", n.size());
    nc.add_dimension("dof", std::size_t(m.rows()));
    nc.add_variable("pair_harmonic", {"pair"}, std::vector<double>(n.begin(), n.end()), "1", "axial harmonic n");
    nc.add_variable("pair_omega", {"pair"}, basis.pair_omegas(), "rad s-1", "section mode angular frequency");
    nc.add_variable("pair_shape", {"pair", "dof"}, std::vector<double>(m.data(), m.data() + m.size()), "1",
                    "scaled section shape of each (n, j) pair", false);
  });
}
}  // namespace

RailBasisBuild rail_basis(const CaseParameters& c, const ModalCacheOptions& cache) {
  const auto t0 = std::chrono::steady_clock::now();
  RailBasisBuild r;
  r.section = rail_section(c);
  const auto& s = r.section;
  if (cache.enabled) {
    r.cache_file = cache_entry_path(cache, "rail", s.cache_key);
    if (auto nc = open_cache_entry(r.cache_file, s.cache_key)) {
      try {
        const auto harmonics = nc->read("pair_harmonic");
        const auto omegas = nc->read("pair_omega");
        const std::size_t pairs = harmonics.size(), dofs = std::size_t(s.section->dof_count());
        if (nc->shape("pair_shape") == std::vector<std::size_t>{pairs, dofs}) {
          std::vector<int> n(harmonics.begin(), harmonics.end());
          Eigen::MatrixXd m(static_cast<Eigen::Index>(dofs), static_cast<Eigen::Index>(pairs));  // (pair, dof) row-major on file
          nc->read_into("pair_shape", {m.data(), std::size_t(m.size())});
          r.basis = std::make_shared<const rail::CyclicRailBasis>(s.section, s.options, n, omegas, std::move(m));
          r.from_cache = true;
          if (nc->deflated("pair_shape")) {
            nc.reset();
            write_rail_cache_entry(r.cache_file, s.cache_key, *r.basis);
          }
        } else {
          note_unusable_cache_entry(r.cache_file, "pair_shape is not (" + std::to_string(pairs) + ", " + std::to_string(dofs) + ")");
        }
      } catch (const std::exception& e) {
        r.basis.reset();  // unreadable or inconsistent entry: rebuild and replace it
        note_unusable_cache_entry(r.cache_file, e.what());
      }
    }
  }
  if (!r.basis) {
    try {
      r.basis = std::make_shared<const rail::CyclicRailBasis>(s.section, s.options);
    } catch (const std::invalid_argument& e) {
      c.reject("track.rail.f_max", e.what());
    }
    if (cache.enabled) write_rail_cache_entry(r.cache_file, s.cache_key, *r.basis);
  }
  r.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace wtsim::io
