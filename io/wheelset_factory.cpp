#include "io/wheelset_factory.hpp"

#include <algorithm>

#include <chrono>

#include "io/input_error.hpp"
#include "io/sha256.hpp"
#include "model/geometry/s1002_wheel.hpp"
#include "model/wheelset/modal_integrals.hpp"
#include "model/wheelset/stress_stiffening.hpp"

namespace wtsim::io {
namespace {

/// S1002 as the rim's tread: s = S, h = F (radially outward), extended to the rim faces
/// (vertical flange back, outer tread continued with its end slope).
geometry::TreadProfile s1002_tread(double tape_circle_offset, double rim_width) {
  const auto p = geometry::make_s1002_profile();
  const auto y = p.y_samples(), z = p.z_samples();
  geometry::TreadProfile t;
  const double s_in = -tape_circle_offset, s_out = rim_width - tape_circle_offset;
  if (s_in < y.front() - 1e-12) t.points.push_back({s_in, z.front()});
  for (std::size_t i = 0; i < y.size(); i += 10)  // 0.2 mm spacing is plenty for the mesh
    if (y[i] > s_in && y[i] < s_out) t.points.push_back({y[i], z[i]});
  const double slope = p.slope(y.back());
  if (s_out > y.back()) t.points.push_back({s_out, z.back() + slope * (s_out - y.back())});
  else t.points.push_back({s_out, p.height(s_out)});
  return t;
}

/// K_σ of the basis (model/wheelset/stress_stiffening.hpp) from its own cache entry, keyed by
/// the basis key (K_σ depends on nothing else), or computed and stored (it was 0.6 s of the
/// 1.9 s set-up of a cached run, docs/performance.md).
void attach_stress_stiffness(wheelset::WheelsetModalBasis& basis, const std::string& basis_key,
                             const ModalCacheOptions& cache) {
  const std::string key = basis_key + "stress stiffening per Omega^2, v1\n";
  const auto m = std::size_t(basis.size());
  const std::string path = cache.enabled ? cache_entry_path(cache, "wheelset-stress", key) : "";
  if (cache.enabled) {
    if (auto nc = open_cache_entry(path, key)) {
      try {
        if (nc->dimension_length("mode") == m) {
          const auto flat = nc->read("stress_stiffness");  // (mode, mode), symmetric
          basis.stress_stiffness = Eigen::Map<const Eigen::MatrixXd>(flat.data(), Eigen::Index(m), Eigen::Index(m));
          return;
        }
      } catch (const std::exception&) {
        // unreadable entry: recompute and replace it
      }
    }
  }
  basis.stress_stiffness = wheelset::centrifugal_stress_stiffness(basis);
  if (!cache.enabled) return;
  write_cache_entry(path, "wtsim modal cache: wheelset stress stiffening", key, [&](NetcdfDataset& nc) {
    nc.add_dimension("mode", m);
    nc.add_dimension("mode_column", m);
    const auto& K = basis.stress_stiffness;
    nc.add_variable("stress_stiffness", {"mode", "mode_column"}, std::vector<double>(K.data(), K.data() + K.size()),
                    "s2", "K_sigma per Omega^2 in modal coordinates (column-major; symmetric)");
  });
}


/// G, A, f and the gravity sums of the basis (model/wheelset/modal_integrals.hpp) from their
/// own cache entry, keyed by the basis key and the construction version, or computed and stored
/// (0.38e9 instructions of a cached full-model set-up, docs/performance.md); read back bitwise.
/// Stored plain: inflating 3 MB would cost more than it saves on disk.
void attach_modal_integrals(wheelset::WheelsetModalBasis& basis, const std::string& basis_key,
                            const ModalCacheOptions& cache) {
  const std::string key = basis_key + "modal integrals G, A, f, gravity v" +
                          std::to_string(wheelset::kModalIntegralsVersion) + "\n";
  const int m = basis.size();
  const std::string path = cache.enabled ? cache_entry_path(cache, "wheelset-integrals", key) : "";
  auto& mi = basis.integrals;
  if (cache.enabled) {
    if (auto nc = open_cache_entry(path, key)) {
      try {
        if (nc->dimension_length("mode") == std::size_t(m)) {
          mi.gyroscopic.resize(m, m);
          mi.convective.resize(m, m);
          mi.centrifugal_load.resize(m);
          mi.gravity_shape_sum.resize(m);
          nc->read_into("gyroscopic", {mi.gyroscopic.data(), std::size_t(mi.gyroscopic.size())});
          nc->read_into("convective", {mi.convective.data(), std::size_t(mi.convective.size())});
          nc->read_into("centrifugal_load", {mi.centrifugal_load.data(), std::size_t(m)});
          nc->read_into("gravity_shape_sum", {mi.gravity_shape_sum.data(), std::size_t(m)});
          return;
        }
      } catch (const std::exception& e) {
        note_unusable_cache_entry(path, e.what());  // recomputed and replaced below
      }
    }
  }
  mi = wheelset::modal_integrals(basis, wheelset::node_major_shapes(basis));
  if (!cache.enabled) return;
  write_cache_entry(path, "wtsim modal cache: wheelset modal integrals", key, [&](NetcdfDataset& nc) {
    nc.add_dimension("mode", std::size_t(m));
    nc.add_dimension("mode_column", std::size_t(m));
    const auto flat = [](const auto& x) { return std::vector<double>(x.data(), x.data() + x.size()); };
    nc.add_variable("gyroscopic", {"mode", "mode_column"}, flat(mi.gyroscopic), "1",
                    "G = int rho Phi^T dPhi/dtheta dV in modal coordinates (column-major; skew)", false);
    nc.add_variable("convective", {"mode", "mode_column"}, flat(mi.convective), "1",
                    "A = int rho dPhi/dtheta^T dPhi/dtheta dV in modal coordinates (column-major; symmetric)", false);
    nc.add_variable("centrifugal_load", {"mode"}, flat(mi.centrifugal_load), "m",
                    "f = int rho dPhi/dtheta^T (e_Y x p) dV, centrifugal load per Omega^2", false);
    nc.add_variable("gravity_shape_sum", {"mode"}, flat(mi.gravity_shape_sum), "m",
                    "sum of w (R - T) of the n = 1 symmetric cos modes; weight load = -g pi times it", false);
  });
}

}  // namespace

namespace {
/// The wheelset key whose name ("rim inner radius" for wheelset.section.rim_inner_radius) comes
/// first in a section-validation message: the dimension the message is about.
std::string section_key_named_in(const std::string& message) {
  std::string best = "wheelset.nominal_rolling_radius";  // "nominal radius" is the one spelled otherwise
  std::size_t best_pos = message.find("nominal radius");
  if (best_pos == std::string::npos) best.clear();
  for (const auto& p : case_schema()) {
    if (p.key.rfind("wheelset.", 0) != 0) continue;
    std::string words = p.key.substr(p.key.rfind('.') + 1);
    std::replace(words.begin(), words.end(), '_', ' ');
    if (words == "mesh size") words = "element size";
    if (words == "tread mesh size") words = "tread element size";
    const std::size_t pos = message.find(words);
    if (pos < best_pos) {
      best_pos = pos;
      best = p.key;
    }
  }
  return best;
}
}  // namespace

geometry::WheelsetSectionParameters wheelset_parameters(const CaseParameters& c) {
  auto p = geometry::default_wheelset_parameters();
  p.nominal_radius = c.real("wheelset.nominal_rolling_radius");
  p.axle_body_radius = c.real("wheelset.section.axle_body_radius");
  p.wheel_seat_radius = c.real("wheelset.section.wheel_seat_radius");
  p.journal_radius = c.real("wheelset.section.journal_radius");
  p.axle_bore_radius = c.real("wheelset.section.axle_bore_radius");
  p.hub_length = c.real("wheelset.section.hub_length");
  p.hub_outer_radius = c.real("wheelset.section.hub_outer_radius");
  p.web_thickness = c.real("wheelset.section.web_thickness");
  p.rim_inner_radius = c.real("wheelset.section.rim_inner_radius");
  p.rim_width = c.real("wheelset.section.rim_width");
  p.brake_disc_outer_radius = c.real("wheelset.section.brake_disc_outer_radius");
  p.element_size = c.real("wheelset.mesh_size");
  p.tread_element_size = c.real("wheelset.tread_mesh_size");
  if (c.text("wheelset.tread") == "s1002") p.tread = s1002_tread(p.tape_circle_offset, p.rim_width);
  p.brake_disc_thickness = c.real("wheelset.section.brake_disc_thickness");
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    const std::string key = section_key_named_in(e.what());
    if (key.empty())
      throw InputError((c.source_file.empty() ? std::string("(default case)") : c.source_file) +
                       ": error: inconsistent [wheelset.section] dimensions: " + e.what());
    c.reject(key, std::string("inconsistent wheelset section: ") + e.what());
  }
  try {
    if (p.brake_disc_thickness == 0.0) p = geometry::fit_brake_disc_thickness(p, c.real("wheelset.mass"));
  } catch (const std::invalid_argument& e) {
    c.reject("wheelset.mass", std::string("no brake disc thickness gives this mass: ") + e.what());
  }
  return p;
}

namespace {
// Shapes stored plain (read back on every run; deflating them saved little and cost the
// inflate); an entry written deflated by an older wtsim is rewritten once.
void write_wheelset_cache_entry(const std::string& path, const std::string& key, const wheelset::WheelsetModalBasis& b) {
  write_cache_entry(path, "wtsim modal cache: flexible wheelset basis", key, [&](NetcdfDataset& nc) {
    const auto to_double = [](const std::vector<int>& v) { return std::vector<double>(v.begin(), v.end()); };
    nc.add_dimension("mode", b.omega.size());
    nc.add_variable("mode_omega", {"mode"}, b.omega, "rad s-1", "natural angular frequency (0: rigid)");
    nc.add_variable("mode_harmonic", {"mode"}, to_double(b.harmonic), "1", "circumferential harmonic n");
    nc.add_variable("mode_family", {"mode"}, to_double(b.family), "1", "0 = cos, 1 = sin");
    nc.add_variable("mode_symmetry", {"mode"}, to_double(b.symmetry), "1", "+1 symmetric, -1 antisymmetric");
    nc.add_variable("mode_shape", {"mode"}, to_double(b.shape), "1", "column of shapes");
    nc.add_dimension("shape", std::size_t(b.shapes.cols()));
    nc.add_dimension("shape_dof", std::size_t(b.shapes.rows()));
    // (dof, shape) column-major = (shape, dof) row-major
    nc.add_variable("shapes", {"shape", "shape_dof"}, std::vector<double>(b.shapes.data(), b.shapes.data() + b.shapes.size()),
                    "1", "nodal amplitudes (U_r, U_theta, U_y)", false);
  });
}
}  // namespace

WheelsetBasisBuild wheelset_basis(const CaseParameters& c, const ModalCacheOptions& cache) {
  const auto t0 = std::chrono::steady_clock::now();
  WheelsetBasisBuild r;
  const auto p = wheelset_parameters(c);
  r.section = geometry::build_wheelset_section(p);
  wheelset::ModalBasisOptions mo;
  mo.max_frequency = c.real("wheelset.f_max");
  // every input of the basis: the mesh (nodes, elements), material, f_max
  std::string key = "wtsim wheelset basis v1\nf_max = " + key_number(mo.max_frequency) + "\nE = " +
                    key_number(r.section.material.youngs_modulus) + "\nnu = " + key_number(r.section.material.poisson_ratio) +
                    "\nrho = " + key_number(r.section.material.density) + "\n";
  std::string mesh_text;
  for (std::size_t i = 0; i < r.section.mesh.r.size(); ++i)
    mesh_text += key_number(r.section.mesh.r[i]) + " " + key_number(r.section.mesh.y[i]) + "\n";
  for (const auto& e : r.section.mesh.elements)
    for (int v : e) mesh_text += std::to_string(v) + " ";
  key += "mesh_sha256 = " + sha256_hex(mesh_text) + "\n";
  std::shared_ptr<wheelset::WheelsetModalBasis> basis;  // completed below, then shared as const
  if (cache.enabled) {
    r.cache_file = cache_entry_path(cache, "wheelset", key);
    if (auto nc = open_cache_entry(r.cache_file, key)) {
      try {
        auto b = std::make_shared<wheelset::WheelsetModalBasis>();
        b->mesh = r.section.mesh;
        b->material = r.section.material;
        b->nominal_radius = r.section.nominal_radius;
        b->journal_centre_y = r.section.journal_centre_y;
        b->journal_inner_radius = r.section.journal_inner_radius;
        b->omega = nc->read("mode_omega");
        const auto to_int = [](const std::vector<double>& v) { return std::vector<int>(v.begin(), v.end()); };
        b->harmonic = to_int(nc->read("mode_harmonic"));
        b->family = to_int(nc->read("mode_family"));
        b->symmetry = to_int(nc->read("mode_symmetry"));
        b->shape = to_int(nc->read("mode_shape"));
        const auto shape_count = nc->dimension_length("shape"), dofs = nc->dimension_length("shape_dof");
        b->shapes.resize(Eigen::Index(dofs), Eigen::Index(shape_count));  // (shape, dof) row-major on file
        nc->read_into("shapes", {b->shapes.data(), std::size_t(b->shapes.size())});
        b->validate();
        basis = b;
        r.from_cache = true;
        if (nc->deflated("shapes")) {
          nc.reset();
          write_wheelset_cache_entry(r.cache_file, key, *basis);
        }
      } catch (const std::exception& e) {
        basis.reset();  // unreadable or inconsistent entry: rebuild and replace it
        note_unusable_cache_entry(r.cache_file, e.what());
      }
    }
  }
  if (!basis) {
    try {
      basis = std::make_shared<wheelset::WheelsetModalBasis>(wheelset::build_modal_basis(r.section, mo));
    } catch (const std::invalid_argument& e) {
      c.reject("wheelset.f_max", e.what());
    }
    if (cache.enabled) write_wheelset_cache_entry(r.cache_file, key, *basis);
  }
  if (c.boolean("wheelset.stress_stiffening")) attach_stress_stiffness(*basis, key, cache);
  attach_modal_integrals(*basis, key, cache);
  r.basis = basis;
  r.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

namespace {
wheelset::PrimarySuspension suspension(const CaseParameters& c) {
  wheelset::PrimarySuspension s;
  s.vertical_stiffness = c.real("wheelset.suspension.vertical_stiffness");
  s.lateral_stiffness = c.real("wheelset.suspension.lateral_stiffness");
  s.longitudinal_stiffness = c.real("wheelset.suspension.longitudinal_stiffness");
  s.vertical_damping = c.real("wheelset.suspension.vertical_damping");
  s.lateral_damping = c.real("wheelset.suspension.lateral_damping");
  s.longitudinal_damping = c.real("wheelset.suspension.longitudinal_damping");
  return s;
}
}  // namespace

wheelset::FlexibleWheelsetOptions flexible_wheelset_options(const CaseParameters& c) {
  wheelset::FlexibleWheelsetOptions o;
  o.speed = c.real("wheelset.speed");
  o.loss_factor = c.real("wheelset.loss_factor");
  o.stress_stiffening = c.boolean("wheelset.stress_stiffening");
  o.loads.axle_load = c.real("wheelset.axle_load");
  o.suspension = suspension(c);
  return o;
}

wheelset::RigidWheelsetOptions rigid_wheelset_options(const CaseParameters& c) {
  wheelset::RigidWheelsetOptions o;
  o.speed = c.real("wheelset.speed");
  o.loads.axle_load = c.real("wheelset.axle_load");
  o.suspension = suspension(c);
  return o;
}

}  // namespace wtsim::io
