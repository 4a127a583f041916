// RailPointProbe bound to one axial position (bind()): every pass at that x — displacements,
// lateral displacement, material velocities, the contact pass between two probes and the point
// forces, single and batched — against the straightforward sums over the mode values Φ_m(x0)
// (mode_values(), summed in long double). A double sum of m products in any order is within
// γ_m Σ|terms| of the exact one (γ_m ≤ (m + 1) ε here); the material velocity's modal rate
// e = q̇ − V D q adds 3 roundings per term. Both a SAFE and a Timoshenko basis (their probes
// share the code); mode counts with and without a tail beyond the 4-wide blocks.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "model/fe/polygon_mesher.hpp"
#include "model/rail/cyclic_rail_basis.hpp"
#include "model/rail/rail_point_probe.hpp"
#include "model/rail/safe_section.hpp"
#include "model/rail/timoshenko_section.hpp"
#include "tests/fe/test_shapes.hpp"
#include "tests/rail/uic60_beam_properties.hpp"

namespace test_rail_point_probe_bound {  // file scope of its own: test files share unity batches

using namespace wtsim;
using rail::RailPointProbe;

namespace {
constexpr double eps = std::numeric_limits<double>::epsilon();

struct Basis {
  const char* name;
  std::unique_ptr<rail::CyclicRailBasis> basis;
  double y_a, z_a, y_b, z_b, y_c, z_c;  // three section points
};

std::vector<Basis> bases() {
  std::vector<Basis> out;
  rail::CyclicRailOptions o;
  o.length = 1.2;
  o.f_max = 20000.0;
  out.push_back({"SAFE", std::make_unique<rail::CyclicRailBasis>(
                             std::make_shared<rail::SafeSection>(fe::mesh_polygon(test::rectangle(0.05, 0.1), 0.02),
                                                                 fe::IsotropicMaterial{}),
                             o),
                 0.013, 0.087, 0.016, 0.088, 0.0, 0.099});
  auto p = test::uic60_beam_properties();
  p.z_ref = 0.0809;
  rail::CyclicRailOptions t;
  t.length = 6.0;
  t.f_max = 3000.0;
  out.push_back({"Timoshenko",
                 std::make_unique<rail::CyclicRailBasis>(std::make_shared<rail::TimoshenkoSection>(p, fe::IsotropicMaterial{}), t),
                 0.01, 0.0, 0.02, -0.01, 0.0, 0.0809});
  return out;
}

// Φ(x0) of a probe, mode-major (m, c), from the recurrence
std::vector<double> values(const RailPointProbe& p, double x) {
  std::vector<double> v(3 * std::size_t(p.mode_count()));
  p.mode_values(x, v);
  return v;
}

// partner of mode m in its (cos, sin) pair and the coefficient of its q in e_m = q̇_m + V c q_partner:
// from the mode list (the probe's own tables are not used by the reference)
struct Convection {
  std::vector<int> partner;
  std::vector<double> coefficient;
};
Convection convection(const rail::CyclicRailBasis& b) {
  const int nm = b.mode_count();
  Convection c{std::vector<int>(std::size_t(nm), -1), std::vector<double>(std::size_t(nm), 0.0)};
  for (int p = 0; p < b.pair_count(); ++p) {
    const int m = b.pair_first_mode(p);
    const rail::RailMode& mode = b.modes()[std::size_t(m)];
    if (mode.n == 0) continue;
    // ẇ − V∂w/∂x = Σ (q̇_c − V k q_s) Φ^c + (q̇_s + V k q_c) Φ^s
    c.partner[std::size_t(m)] = m + 1, c.coefficient[std::size_t(m)] = -mode.wavenumber;
    c.partner[std::size_t(m + 1)] = m, c.coefficient[std::size_t(m + 1)] = mode.wavenumber;
  }
  return c;
}

struct Reference {
  Eigen::Vector3d value, bound;
};
// Σ_m Φ_m q_m
Reference displacement(const std::vector<double>& phi, const std::vector<double>& q) {
  Reference r{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  const std::size_t nm = q.size();
  for (int c = 0; c < 3; ++c) {
    long double s = 0, mag = 0;
    for (std::size_t m = 0; m < nm; ++m) {
      s += (long double)phi[3 * m + c] * q[m];
      mag += std::abs((long double)phi[3 * m + c] * q[m]);
    }
    r.value[c] = double(s);
    r.bound[c] = (nm + 1) * eps * double(mag);
  }
  return r;
}
// Σ_m Φ_m (q̇_m + V c_m q_partner)
Reference material_velocity(const std::vector<double>& phi, const Convection& cv, const std::vector<double>& q,
                            const std::vector<double>& qd, double speed) {
  Reference r{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  const std::size_t nm = q.size();
  for (int c = 0; c < 3; ++c) {
    long double s = 0, mag = 0;
    for (std::size_t m = 0; m < nm; ++m) {
      const long double conv = cv.partner[m] < 0 ? 0.0L : (long double)speed * cv.coefficient[m] * q[std::size_t(cv.partner[m])];
      s += (long double)phi[3 * m + c] * (qd[m] + conv);
      mag += std::abs((long double)phi[3 * m + c]) * (std::abs((long double)qd[m]) + std::abs(conv));
    }
    r.value[c] = double(s);
    r.bound[c] = (nm + 4) * eps * double(mag);
  }
  return r;
}

void check_within(const Eigen::Vector3d& got, const Reference& ref) {
  for (int c = 0; c < 3; ++c) {
    CAPTURE(c);
    CHECK(std::abs(got[c] - ref.value[c]) <= ref.bound[c]);
  }
}
}  // namespace

TEST_CASE("bound rail point probe: every pass at its x agrees with the direct sums over Φ(x0) to round-off") {
  for (const Basis& B : bases()) {
    CAPTURE(B.name);
    const rail::CyclicRailBasis& b = *B.basis;
    const int nm = b.mode_count();
    CAPTURE(nm);
    const double x0 = 0.31 * b.window().length;
    RailPointProbe lower = b.probe(B.y_a, B.z_a), upper = b.probe(B.y_b, B.z_b), crown = b.probe(B.y_c, B.z_c);
    const RailPointProbe unbound_lower = lower;
    for (RailPointProbe* p : {&lower, &upper, &crown}) {
      CHECK(!p->bound_at(x0));
      p->bind(x0);
      CHECK(p->bound_at(x0));
      CHECK(!p->bound_at(x0 + 1e-9));
    }
    std::mt19937 rng(17);
    std::normal_distribution<double> nd;
    // q, q̇ exactly nm long: a read beyond them is caught by the sanitizer build
    const std::size_t size = static_cast<std::size_t>(nm);
    std::vector<double> q(size), qd(size), base(size);
    for (int i = 0; i < nm; ++i) q[std::size_t(i)] = nd(rng), qd[std::size_t(i)] = 300.0 * nd(rng), base[std::size_t(i)] = nd(rng);
    const double speed = 83.3;
    const Convection cv = convection(b);
    const std::vector<double> pl = values(lower, x0), pu = values(upper, x0), pc = values(crown, x0);

    // single probes
    const Reference dl = displacement(pl, q), vl = material_velocity(pl, cv, q, qd, speed);
    check_within(lower.displacement(x0, q), dl);
    check_within(lower.material_velocity(x0, q, qd, speed), vl);
    const Reference dc = displacement(pc, q);
    CHECK(std::abs(crown.lateral_displacement(x0, q) - dc.value.y()) <= dc.bound.y());
    // another x: the recurrence, bitwise the unbound probe's
    CHECK(lower.displacement(0.7, q) == unbound_lower.displacement(0.7, q));
    CHECK(lower.material_velocity(0.7, q, qd, speed) == unbound_lower.material_velocity(0.7, q, qd, speed));

    // batches of up to max_batch probes (repeats allowed)
    const RailPointProbe* pool[RailPointProbe::max_batch] = {&lower, &upper, &crown, &upper, &lower};
    const std::vector<double>* pool_phi[RailPointProbe::max_batch] = {&pl, &pu, &pc, &pu, &pl};
    for (std::size_t n = 1; n <= std::size_t(RailPointProbe::max_batch); ++n) {
      CAPTURE(n);
      std::vector<Eigen::Vector3d> u(n), v(n);
      RailPointProbe::displacements({pool, n}, x0, q, u);
      RailPointProbe::material_velocities({pool, n}, x0, q, qd, speed, v);
      for (std::size_t i = 0; i < n; ++i) {
        check_within(u[i], displacement(*pool_phi[i], q));
        check_within(v[i], material_velocity(*pool_phi[i], cv, q, qd, speed));
      }
    }

    // the contact pass between two probes
    const Reference du = displacement(pu, q), vu = material_velocity(pu, cv, q, qd, speed);
    for (double w : {0.0, 0.37, 1.0}) {
      CAPTURE(w);
      const RailPointProbe::Between point{&lower, &upper, w};
      std::vector<double> pw(pl.size());
      for (std::size_t i = 0; i < pw.size(); ++i) pw[i] = (1.0 - w) * pl[i] + w * pu[i];
      Reference vw = material_velocity(pw, cv, q, qd, speed);
      vw.bound += 4 * eps * (vl.value.cwiseAbs() + vu.value.cwiseAbs());  // formed from the two ends' sums
      const auto k = RailPointProbe::kinematics_between(point, x0, q, qd, speed);
      check_within(k.lower_displacement, dl);
      check_within(k.upper_displacement, du);
      check_within(k.lower_velocity, vl);
      check_within(k.upper_velocity, vu);
      check_within(k.material_velocity, vw);
      CHECK(k.lower_axial_velocity == k.lower_velocity.x());
      CHECK(k.upper_axial_velocity == k.upper_velocity.x());
      double lower_vx = 0.0, upper_vx = 0.0;
      const Eigen::Vector3d v = RailPointProbe::material_velocity_between(point, x0, q, qd, speed, lower_vx, upper_vx);
      CHECK(v == k.material_velocity);  // the same velocity sums with or without the displacements
      CHECK(lower_vx == k.lower_axial_velocity);
      CHECK(upper_vx == k.upper_axial_velocity);
      // the interpolated probe carries the binding
      RailPointProbe interpolated = unbound_lower;
      interpolated.assign_interpolated(lower, upper, w);
      CHECK(interpolated.bound_at(x0));
      check_within(interpolated.material_velocity(x0, q, qd, speed), material_velocity(pw, cv, q, qd, speed));

      // point forces: the point between, then the spin couple on its ends and the crown's force;
      // f_m += Σ_p Φ_p,m·F_p, each output a sum of ≤ 3 (2 + entries) products
      const Eigen::Vector3d fp(1.3e3, -0.4e3, 2.2e4);
      const Eigen::Vector3d others_f[3] = {{0.7e2, 0.0, 0.0}, {-0.7e2, 0.0, 0.0}, {0.0, 0.9e3, 0.0}};
      const RailPointProbe* others[3] = {&upper, &lower, &crown};
      const std::vector<double>* others_phi[3] = {&pu, &pl, &pc};
      for (std::size_t count = 0; count <= 3; ++count) {
        CAPTURE(count);
        std::vector<double> f = base;
        RailPointProbe::add_modal_forces(point, fp, {others, count}, x0, {others_f, count}, f);
        for (std::size_t m = 0; m < std::size_t(nm); ++m) {
          long double s = base[m], mag = std::abs((long double)base[m]);
          for (int c = 0; c < 3; ++c) {
            const long double t = (long double)pw[3 * m + c] * fp[c];
            s += t;
            mag += std::abs((long double)pl[3 * m + c] * fp[c]) + std::abs((long double)pu[3 * m + c] * fp[c]);
            for (std::size_t i = 0; i < count; ++i) {
              const long double ti = (long double)(*others_phi[i])[3 * m + c] * others_f[i][c];
              s += ti;
              mag += std::abs(ti);
            }
          }
          CHECK(std::abs(f[m] - double(s)) <= (3 * (2 + count) + 4) * eps * double(mag));
        }
        // the batch form without a point between: the same sums
        std::vector<double> g = base, h = base;
        if (count > 0) {
          RailPointProbe::add_modal_forces({others, count}, x0, {others_f, count}, g);
          for (std::size_t i = 0; i < count; ++i) others[i]->add_modal_forces(x0, others_f[i], h);
          for (std::size_t m = 0; m < std::size_t(nm); ++m) {
            long double mag = std::abs((long double)base[m]);
            for (std::size_t i = 0; i < count; ++i)
              for (int c = 0; c < 3; ++c) mag += std::abs((long double)(*others_phi[i])[3 * m + c] * others_f[i][c]);
            CHECK(std::abs(g[m] - h[m]) <= 2 * (3 * count + 2) * eps * double(mag));
          }
        }
      }
    }
    // ends bound at different x: the interpolation is unbound (recurrence at every x)
    RailPointProbe elsewhere = b.probe(B.y_b, B.z_b);
    elsewhere.bind(0.5 * x0);
    RailPointProbe interpolated = unbound_lower;
    interpolated.assign_interpolated(lower, elsewhere, 0.5);
    CHECK(!interpolated.bound_at(x0));
    CHECK(!interpolated.bound_at(0.5 * x0));
    CHECK_THROWS_AS(lower.bind(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  }
}

}  // namespace test_rail_point_probe_bound
