#include "model/contact/contact_geometry_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "model/contact/contact_geometry_conicity.hpp"
#include "model/core/simd_clones.hpp"

namespace wtsim::contact {

namespace {

using geometry::ProfileCurve;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string range_message(double dy, double lo, double hi) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(4);
  os << "contact geometry table: wheelset lateral displacement " << dy * 1e3 << " mm is outside the table range ["
     << lo * 1e3 << ", " << hi * 1e3 << "] mm";
  return os.str();
}

void check_option(const char* name, double v, double lo, double hi, double scale, const char* unit) {
  if (!(v >= lo && v <= hi)) {
    std::ostringstream os;
    os << "contact table option " << name << " = " << v * scale << " " << unit << " is outside [" << lo * scale << ", "
       << hi * scale << "] " << unit;
    throw std::invalid_argument(os.str());
  }
}

struct Pt {
  double y, z;
};

/// Everything about one side that does not depend on the wheelset position.
struct SideGeometry {
  const ProfileCurve* wheel = nullptr;
  const ProfileCurve* rail = nullptr;
  double sigma = 1.0;      // +1 left, −1 right: local "toward field side" → track Y
  double rail_angle = 0;   // rad, rotation of the rail about +X (inward cant)
  double rail_y0 = 0, rail_z0 = 0;  // rail origin (crown) in the track frame
  std::vector<double> wheel_s_coarse, wheel_f_coarse;  // m
  std::vector<double> wheel_s_fine, wheel_f_fine;      // m
  std::vector<double> rail_y_fine;                     // m, local
  std::vector<Pt> rail_track_fine;                     // track frame
  std::optional<ProfileCurve> rail_track;              // Z(Y) in the track frame

  Pt rail_to_track(double yr, double depth) const {
    const double yl = sigma * yr, zl = -depth;
    const double c = std::cos(rail_angle), s = std::sin(rail_angle);
    return {yl * c - zl * s + rail_y0, yl * s + zl * c + rail_z0};
  }
  double track_to_rail_y(Pt p) const {
    const double yl = p.y - rail_y0, zl = p.z - rail_z0;
    const double c = std::cos(rail_angle), s = std::sin(rail_angle);
    return sigma * (yl * c + zl * s);
  }
};

struct Pose {
  // cos/sin of the roll once per pose: the scans evaluate thousands of wheel points per pose
  Pose(double dy_, double phi_, double zw_, double r0_, double b_)
      : dy(dy_), phi(phi_), zw(zw_), r0(r0_), b(b_), cos_phi(std::cos(phi_)), sin_phi(std::sin(phi_)) {}
  double dy, phi, zw, r0, b;
  double cos_phi, sin_phi;
};

Pt wheel_to_track(const SideGeometry& g, const Pose& p, double s, double f) {
  const double yw = g.sigma * (p.b + s), zw = -(p.r0 + f);
  const double c = p.cos_phi, sn = p.sin_phi;
  return {yw * c - zw * sn + p.dy, yw * sn + zw * c + p.r0 + p.zw};
}

std::vector<double> uniform(double a, double b, double h) {
  const std::size_t n = static_cast<std::size_t>(std::ceil((b - a) / h)) + 1;
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = (i + 1 == n) ? b : a + (b - a) * static_cast<double>(i) / static_cast<double>(n - 1);
  return v;
}

SideGeometry make_side(const ProfileCurve& wheel, const ProfileCurve& rail, double sigma,
                       const geometry::WheelRailSetup& setup, const ContactTableOptions& o) {
  SideGeometry g;
  g.wheel = &wheel;
  g.rail = &rail;
  g.sigma = sigma;
  g.rail_angle = sigma * setup.cant_angle();  // left rail turns its top toward −Y, right toward +Y
  g.wheel_s_coarse = uniform(wheel.y_min(), wheel.y_max(), o.search_spacing);
  g.wheel_s_fine = uniform(wheel.y_min(), wheel.y_max(), o.sample_spacing);
  for (double s : g.wheel_s_coarse) g.wheel_f_coarse.push_back(wheel.height(s));
  for (double s : g.wheel_s_fine) g.wheel_f_fine.push_back(wheel.height(s));
  g.rail_y_fine = uniform(rail.y_min(), rail.y_max(), o.sample_spacing);

  // Top of the canted rail, then the gauge point gauge_measuring_depth below it on the gauge side.
  double ztop = -std::numeric_limits<double>::infinity();
  std::size_t itop = 0;
  for (std::size_t i = 0; i < g.rail_y_fine.size(); ++i) {
    const Pt p = g.rail_to_track(g.rail_y_fine[i], rail.height(g.rail_y_fine[i]));
    if (p.z > ztop) {
      ztop = p.z;
      itop = i;
    }
  }
  auto z_at = [&](double yr) { return g.rail_to_track(yr, rail.height(yr)).z; };
  const double ztarget = ztop - setup.gauge_measuring_depth;
  // gauge side = smaller local y (toward the track centre)
  std::size_t i = itop;
  while (i > 0 && z_at(g.rail_y_fine[i]) > ztarget) --i;
  if (z_at(g.rail_y_fine[i]) > ztarget) {
    std::ostringstream os;
    os << "rail profile does not reach " << setup.gauge_measuring_depth * 1e3
       << " mm below the top on the gauge side: cannot place the rail at the gauge";
    throw std::invalid_argument(os.str());
  }
  double lo = g.rail_y_fine[i], hi = g.rail_y_fine[std::min(i + 1, itop)];
  for (int it = 0; it < 200 && hi - lo > 1e-14; ++it) {
    const double mid = 0.5 * (lo + hi);
    (z_at(mid) > ztarget ? hi : lo) = mid;
  }
  const double ygauge_track = g.rail_to_track(0.5 * (lo + hi), rail.height(0.5 * (lo + hi))).y;
  g.rail_y0 = sigma * 0.5 * setup.gauge - ygauge_track;
  g.rail_z0 = -ztop;

  std::vector<double> ys, zs;
  for (double yr : g.rail_y_fine) {
    const Pt p = g.rail_to_track(yr, rail.height(yr));
    g.rail_track_fine.push_back(p);
    ys.push_back(p.y);
    zs.push_back(p.z);
  }
  if (sigma < 0) {
    std::reverse(ys.begin(), ys.end());
    std::reverse(zs.begin(), zs.end());
  }
  try {
    g.rail_track.emplace(std::move(ys), std::move(zs));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("canted rail profile is not single-valued in the track frame: ") + e.what());
  }
  return g;
}

/// Vertical gap G(S) of one wheel along its profile (coarse samples) and its minima.
struct GapScan {
  std::vector<double> s, g;  // valid samples only (wheel point above the rail's Y range)
  std::size_t imin = 0;
};

void scan_gap(const SideGeometry& g, const Pose& p, GapScan& out) {
  out.s.clear();
  out.g.clear();
  const ProfileCurve& rt = *g.rail_track;
  std::size_t hint = 0;
  for (std::size_t i = 0; i < g.wheel_s_coarse.size(); ++i) {
    const Pt q = wheel_to_track(g, p, g.wheel_s_coarse[i], g.wheel_f_coarse[i]);
    if (!rt.contains(q.y)) continue;
    out.s.push_back(g.wheel_s_coarse[i]);
    out.g.push_back(q.z - rt.evaluate(q.y, hint).z);
  }
  if (out.g.size() < 3) throw std::runtime_error("contact geometry: wheel and rail profiles do not overlap laterally");
  out.imin = static_cast<std::size_t>(std::min_element(out.g.begin(), out.g.end()) - out.g.begin());
}

double gap_at(const SideGeometry& g, const Pose& p, double s) {
  const Pt q = wheel_to_track(g, p, s, g.wheel->height(s));
  return q.z - g.rail_track->height(q.y);
}

/// dG/dS: the common-tangent condition dG/dS = 0 (evaluated from the profile slopes, so the
/// minimum is located to round-off, not to the ~sqrt(eps) of a search on G itself).
double gap_slope(const SideGeometry& g, const Pose& p, double s) {
  const auto wl = g.wheel->evaluate(s);
  const Pt q = wheel_to_track(g, p, s, wl.z);
  const double c = p.cos_phi, sn = p.sin_phi;
  const double dy = g.sigma * c + wl.dz * sn, dz = g.sigma * sn - wl.dz * c;
  return dz - g.rail_track->slope(q.y) * dy;
}

/// Refinement of a minimum of G bracketed by samples i−1, i+1: bisection on dG/dS when it
/// changes sign in the bracket, golden section on G otherwise.
double refine_min(const SideGeometry& g, const Pose& p, const GapScan& sc, std::size_t i, double& gmin) {
  double a = sc.s[i > 0 ? i - 1 : i], b = sc.s[std::min(i + 1, sc.s.size() - 1)];
  if (gap_slope(g, p, a) < 0 && gap_slope(g, p, b) > 0) {
    for (int it = 0; it < 100 && b - a > 1e-15; ++it) {
      const double m = 0.5 * (a + b);
      (gap_slope(g, p, m) < 0 ? a : b) = m;
    }
    const double s = 0.5 * (a + b);
    gmin = gap_at(g, p, s);
    return s;
  }
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - r * (b - a), d = a + r * (b - a);
  double fc = gap_at(g, p, c), fd = gap_at(g, p, d);
  for (int it = 0; it < 80 && b - a > 1e-13; ++it) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - r * (b - a);
      fc = gap_at(g, p, c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + r * (b - a);
      fd = gap_at(g, p, d);
    }
  }
  const double s = 0.5 * (a + b);
  gmin = gap_at(g, p, s);
  return s;
}

double min_gap(const SideGeometry& g, const Pose& p, GapScan& sc, double& s_min) {
  scan_gap(g, p, sc);
  if (sc.imin == 0 || sc.imin + 1 == sc.s.size()) {
    std::ostringstream os;
    os << "contact geometry: the contact point lies at the end of the profiles' overlap (wheel S = "
       << sc.s[sc.imin] * 1e3 << " mm) at dy = " << p.dy * 1e3 << " mm; extend the profiles";
    throw std::runtime_error(os.str());
  }
  double gm = 0;
  s_min = refine_min(g, p, sc, sc.imin, gm);
  return gm;
}

/// Profile point list in the contact frame, walking away from the contact point while s is monotone.
struct FramePoint {
  double s, h, aux;  // aux: wheel S (for the radius) or rail y
};

void walk(const std::vector<Pt>& pts, const std::vector<double>& param, std::size_t k, int dir, Pt p0, Pt t, Pt n,
          double param0, std::vector<FramePoint>& out) {
  out.clear();
  out.push_back({0.0, 0.0, param0});
  const double sign = dir > 0 ? 1.0 : -1.0;
  long i = dir > 0 ? static_cast<long>(k) + 1 : static_cast<long>(k);
  for (; i >= 0 && i < static_cast<long>(pts.size()); i += dir) {
    const Pt q = pts[static_cast<std::size_t>(i)];
    const double s = (q.y - p0.y) * t.y + (q.z - p0.z) * t.z;
    const double h = (q.y - p0.y) * n.y + (q.z - p0.z) * n.z;
    if (!(sign * s > sign * out.back().s)) break;  // the surface turns away (or the list ends)
    out.push_back({s, h, param[static_cast<std::size_t>(i)]});
  }
}

/// Interpolate h and aux at |s| = q along a walk list (ascending |s|), pointer kept in `k`.
bool interp_walk(const std::vector<FramePoint>& w, double sign, double q, std::size_t& k, double& h, double& aux) {
  while (k + 1 < w.size() && sign * w[k + 1].s < q) ++k;
  if (k + 1 >= w.size()) return q <= sign * w.back().s && (h = w.back().h, aux = w.back().aux, true);
  const double a = sign * w[k].s, b = sign * w[k + 1].s;
  const double u = (q - a) / (b - a);
  h = (1 - u) * w[k].h + u * w[k + 1].h;
  aux = (1 - u) * w[k].aux + u * w[k + 1].aux;
  return true;
}

// out[j] = Σ_r W[r] column[rows[r] · n + j], j < n: one interpolated row of a per-s column (the
// lookup's hot loop; the two clones round identically).
WTSIM_AVX2_CLONES void combine_rows_n(const double* r0, const double* r1, const double* r2, const double* r3,
                                      double w0, double w1, double w2, double w3, std::size_t n,
                                      double* __restrict out) {
  for (std::size_t j = 0; j < n; ++j) out[j] = w0 * r0[j] + w1 * r1[j] + w2 * r2[j] + w3 * r3[j];
}
void combine_rows(const std::vector<double>& column, std::size_t n, const std::size_t (&rows)[4], const double (&W)[4],
                  double* out) {
  const double* c = column.data();
  combine_rows_n(c + rows[0] * n, c + rows[1] * n, c + rows[2] * n, c + rows[3] * n, W[0], W[1], W[2], W[3], n, out);
}

std::size_t bracket_index(const std::vector<double>& v, double x) {
  auto it = std::upper_bound(v.begin(), v.end(), x);
  std::size_t i = static_cast<std::size_t>(it - v.begin());
  return i == 0 ? 0 : std::min(i - 1, v.size() - 2);
}

}  // namespace

OutOfTableRange::OutOfTableRange(double dy, double lo, double hi)
    : std::runtime_error(range_message(dy, lo, hi)), value(dy), lower(lo), upper(hi) {}

void ContactTableOptions::validate() const {
  check_option("dy_min", dy_min, -0.05, 0.0, 1e3, "mm");
  check_option("dy_max", dy_max, 0.0, 0.05, 1e3, "mm");
  check_option("dy_step", dy_step, 1e-6, 1e-3, 1e3, "mm");
  check_option("gap_half_width", gap_half_width, 1e-3, 0.05, 1e3, "mm");
  check_option("gap_step", gap_step, 1e-6, 1e-3, 1e3, "mm");
  check_option("search_spacing", search_spacing, 1e-6, 0.5e-3, 1e3, "mm");
  check_option("sample_spacing", sample_spacing, 1e-6, 0.1e-3, 1e3, "mm");
  check_option("second_contact_gap", second_contact_gap, 0.0, 0.01, 1e3, "mm");
  check_option("second_contact_prominence", second_contact_prominence, 0.0, 1e-3, 1e3, "mm");
  check_option("jump_threshold", jump_threshold, 1e-5, 0.05, 1e3, "mm");
  check_option("flange_contact_angle", flange_contact_angle, 0.0, 1.5, 1.0, "rad");
  const double n = (dy_max - dy_min) / dy_step;
  if (std::abs(n - std::round(n)) > 1e-6 || n < 1) {
    std::ostringstream os;
    os << "contact table options: (dy_max - dy_min) / dy_step = " << n << " must be a positive integer";
    throw std::invalid_argument(os.str());
  }
  const double m = gap_half_width / gap_step;
  if (std::abs(m - std::round(m)) > 1e-6) {
    std::ostringstream os;
    os << "contact table options: gap_half_width / gap_step = " << m << " must be an integer";
    throw std::invalid_argument(os.str());
  }
}

ContactGeometryTable::ContactGeometryTable(const ProfileCurve& wheel, const ProfileCurve& rail,
                                           const geometry::WheelRailSetup& setup, const ContactTableOptions& options)
    : ContactGeometryTable(wheel, wheel, rail, rail, setup, options) {}

ContactGeometryTable::ContactGeometryTable(const ProfileCurve& wheel_left, const ProfileCurve& wheel_right,
                                           const ProfileCurve& rail_left, const ProfileCurve& rail_right,
                                           const geometry::WheelRailSetup& setup, const ContactTableOptions& options)
    : setup_(setup), options_(options) {
  setup_.validate();
  options_.validate();
  const ProfileCurve* wheels[2] = {&wheel_left, &wheel_right};
  const ProfileCurve* rails[2] = {&rail_left, &rail_right};
  build(wheels, rails);
}

ContactGeometryTable::ContactGeometryTable(const geometry::WheelRailSetup& setup, const ContactTableOptions& options,
                                           ContactTableColumns columns)
    : setup_(setup), options_(options) {
  setup_.validate();
  options_.validate();
  const std::size_t nrows = static_cast<std::size_t>(std::llround((options_.dy_max - options_.dy_min) / options_.dy_step)) + 1;
  const std::size_t ns = static_cast<std::size_t>(2 * std::lround(options_.gap_half_width / options_.gap_step) + 1);
  const auto require = [&](const char* name, std::size_t size, std::size_t expected) {
    if (size != expected) {
      std::ostringstream os;
      os << "contact table column " << name << " has " << size << " entries, expected " << expected;
      throw std::invalid_argument(os.str());
    }
  };
  require("dy", columns.dy.size(), nrows);
  require("roll", columns.roll.size(), nrows);
  require("vertical", columns.vertical.size(), nrows);
  require("delta_r", columns.delta_r.size(), nrows);
  require("s", columns.s.size(), ns);
  for (auto& side : columns.side)
    ContactTableSide::for_each_column(side, [&](const char* name, const auto& column, bool per_s) {
      require(name, column.size(), per_s ? nrows * ns : nrows);
    });
  dy_ = std::move(columns.dy);
  roll_ = std::move(columns.roll);
  vertical_ = std::move(columns.vertical);
  delta_r_ = std::move(columns.delta_r);
  s_ = std::move(columns.s);
  for (int w = 0; w < 2; ++w) {
    side_[w] = std::move(columns.side[w]);
    rail_y0_[w] = columns.rail_origin_y[w];
  }
}

void ContactGeometryTable::build(const ProfileCurve* wheels[2], const ProfileCurve* rails[2]) {
  const ContactTableOptions& o = options_;
  const std::size_t nrows = static_cast<std::size_t>(std::llround((o.dy_max - o.dy_min) / o.dy_step)) + 1;
  const long j0 = std::lround(o.gap_half_width / o.gap_step);
  const std::size_t ns = static_cast<std::size_t>(2 * j0 + 1);
  s_.resize(ns);
  for (std::size_t j = 0; j < ns; ++j) s_[j] = static_cast<double>(static_cast<long>(j) - j0) * o.gap_step;
  dy_.resize(nrows);
  for (std::size_t i = 0; i < nrows; ++i) {
    dy_[i] = (i + 1 == nrows) ? o.dy_max : o.dy_min + static_cast<double>(i) * o.dy_step;
    if (std::abs(dy_[i]) < 1e-15) dy_[i] = 0.0;
  }
  roll_.assign(nrows, 0.0);
  vertical_.assign(nrows, 0.0);
  delta_r_.assign(nrows, 0.0);

  SideGeometry geo[2] = {make_side(*wheels[0], *rails[0], 1.0, setup_, o),
                         make_side(*wheels[1], *rails[1], -1.0, setup_, o)};
  for (int w = 0; w < 2; ++w) {
    rail_y0_[w] = geo[w].rail_y0;
    ContactTableSide& c = side_[w];
    for (auto* v : {&c.wheel_y, &c.rail_y, &c.track_y, &c.track_z, &c.contact_angle, &c.rolling_radius,
                    &c.longitudinal_curvature, &c.transverse_curvature, &c.wheel_transverse_curvature,
                    &c.rail_transverse_curvature, &c.second_wheel_y, &c.second_rail_y, &c.second_s, &c.second_gap,
                    &c.second_contact_angle, &c.second_rolling_radius, &c.gap_valid_s_min, &c.gap_valid_s_max})
      v->assign(nrows, kNaN);
    c.contact_jump.assign(nrows, 0);
    c.has_second.assign(nrows, 0);
    c.separation.assign(nrows * ns, 0.0);
    c.longitudinal_curvature_s.assign(nrows * ns, 0.0);
    c.surface_slope.assign(nrows * ns, 0.0);
  }
  std::vector<double> mid_height(ns);

  const double r0 = setup_.nominal_rolling_radius, b = setup_.tape_circle_half_distance();
  GapScan scan[2];
  std::vector<Pt> wheel_pts;
  std::vector<FramePoint> fw, bw, fr, br;
  double phi_guess = 0.0;

  for (std::size_t row = 0; row < nrows; ++row) {
    const double dy = dy_[row];
    // Roll: both wheels touch, f(φ) = m_L(φ) − m_R(φ) = 0 (increasing in φ: left side rises).
    auto f = [&](double phi) {
      double sl, sr;
      const Pose p{dy, phi, 0.0, r0, b};
      return min_gap(geo[0], p, scan[0], sl) - min_gap(geo[1], p, scan[1], sr);
    };
    double a = phi_guess - 0.01, bb = phi_guess + 0.01;
    double fa = o.solve_roll ? f(a) : -1.0, fb = o.solve_roll ? f(bb) : 1.0;
    if (!o.solve_roll) a = bb = 0.0;  // roll held at zero: φ = (a + bb)/2 = 0 below
    for (int k = 0; k < 10 && fa > 0; ++k) { a -= 0.02; fa = f(a); }
    for (int k = 0; k < 10 && fb < 0; ++k) { bb += 0.02; fb = f(bb); }
    if (!(fa <= 0 && fb >= 0)) throw std::runtime_error("contact geometry: cannot bracket the wheelset roll angle");
    double phi = 0.5 * (a + bb);
    int side_kept = 0;
    for (int it = 0; it < (o.solve_roll ? 200 : 0); ++it) {  // Illinois false position
      phi = (a * fb - bb * fa) / (fb - fa);
      const double fp = f(phi);
      if (std::abs(fp) < 1e-14 || bb - a < 1e-15) break;
      if ((fp < 0) == (fa < 0)) {
        a = phi; fa = fp;
        if (side_kept == -1) fb *= 0.5;
        side_kept = -1;
      } else {
        bb = phi; fb = fp;
        if (side_kept == 1) fa *= 0.5;
        side_kept = 1;
      }
    }
    phi_guess = phi;
    double sc[2], gmin[2];
    {
      const Pose p{dy, phi, 0.0, r0, b};
      gmin[0] = min_gap(geo[0], p, scan[0], sc[0]);
      gmin[1] = min_gap(geo[1], p, scan[1], sc[1]);
    }
    const double zw = -0.5 * (gmin[0] + gmin[1]);
    roll_[row] = phi;
    vertical_[row] = zw;
    const Pose level_pose{dy, phi, zw, r0, b};

    for (int w = 0; w < 2; ++w) {
      const SideGeometry& g = geo[w];
      // roll held at zero: each wheel touches its rail at its own vertical position
      const Pose pose = o.solve_roll ? level_pose : Pose{dy, phi, -gmin[w], r0, b};
      ContactTableSide& c = side_[w];
      const double sgm = g.sigma;
      const double S = sc[w];
      const Pt P = wheel_to_track(g, pose, S, g.wheel->height(S));
      const double zr_slope = g.rail_track->slope(P.y);
      const double gamma = std::atan(sgm * zr_slope);
      const Pt prail{P.y, g.rail_track->height(P.y)};
      const double yr = g.track_to_rail_y(prail);
      const double rho = r0 + g.wheel->height(S);
      const double cos_delta = std::cos(gamma - sgm * phi);  // normal vs wheel radial direction
      c.wheel_y[row] = S;
      c.rail_y[row] = yr;
      c.track_y[row] = P.y;
      c.track_z[row] = P.z;
      c.contact_angle[row] = gamma;
      c.rolling_radius[row] = rho;
      c.longitudinal_curvature[row] = cos_delta / rho;
      c.wheel_transverse_curvature[row] = -g.wheel->curvature(S);
      c.rail_transverse_curvature[row] = g.rail->curvature(yr);
      c.transverse_curvature[row] = c.wheel_transverse_curvature[row] + c.rail_transverse_curvature[row];
      if (row > 0 && std::abs(yr - c.rail_y[row - 1]) > o.jump_threshold) c.contact_jump[row] = 1;

      // Contact frame: normal from rail into wheel, tangent toward the field side.
      const Pt n{-sgm * std::sin(gamma), std::cos(gamma)};
      const Pt t{sgm * std::cos(gamma), std::sin(gamma)};

      // Second contact: another local minimum of the vertical gap (final pose).
      {
        GapScan& s2 = scan[w];
        scan_gap(g, pose, s2);
        double best = std::numeric_limits<double>::infinity();
        std::size_t ibest = 0;
        for (std::size_t i = 1; i + 1 < s2.g.size(); ++i) {
          if (!(s2.g[i] < s2.g[i - 1] && s2.g[i] <= s2.g[i + 1])) continue;
          if (std::abs(s2.s[i] - S) < 2 * o.search_spacing) continue;  // the primary contact itself
          const std::size_t lo = std::min(i, s2.imin), hi = std::max(i, s2.imin);
          const double ridge = *std::max_element(s2.g.begin() + static_cast<long>(lo), s2.g.begin() + static_cast<long>(hi) + 1);
          if (ridge - s2.g[i] < o.second_contact_prominence) continue;
          if (s2.g[i] < best) {
            best = s2.g[i];
            ibest = i;
          }
        }
        if (best < o.second_contact_gap) {
          double g2 = 0;
          const double S2 = refine_min(g, pose, s2, ibest, g2);
          if (g2 < o.second_contact_gap) {
            const Pt Q = wheel_to_track(g, pose, S2, g.wheel->height(S2));
            c.has_second[row] = 1;
            c.second_wheel_y[row] = S2;
            c.second_rail_y[row] = g.track_to_rail_y({Q.y, g.rail_track->height(Q.y)});
            c.second_s[row] = (Q.y - P.y) * t.y + (Q.z - P.z) * t.z;
            c.second_gap[row] = std::max(g2, 0.0);
            c.second_contact_angle[row] = std::atan(sgm * g.rail_track->slope(Q.y));
            c.second_rolling_radius[row] = r0 + g.wheel->height(S2);
          }
        }
      }

      // Gap on the s-grid.
      wheel_pts.resize(g.wheel_s_fine.size());
      for (std::size_t i = 0; i < wheel_pts.size(); ++i) wheel_pts[i] = wheel_to_track(g, pose, g.wheel_s_fine[i], g.wheel_f_fine[i]);
      const std::size_t kw = bracket_index(g.wheel_s_fine, S);
      const std::size_t kr = bracket_index(g.rail_y_fine, yr);
      walk(wheel_pts, g.wheel_s_fine, kw, +1, P, t, n, S, fw);
      walk(wheel_pts, g.wheel_s_fine, kw, -1, P, t, n, S, bw);
      walk(g.rail_track_fine, g.rail_y_fine, kr, +1, P, t, n, yr, fr);
      walk(g.rail_track_fine, g.rail_y_fine, kr, -1, P, t, n, yr, br);
      // The rail start point is the rail point under P (vertical gap ~1e-14 m).
      fr[0].h = br[0].h = (prail.y - P.y) * n.y + (prail.z - P.z) * n.z;
      double* sep = c.separation.data() + row * ns;
      double* kx = c.longitudinal_curvature_s.data() + row * ns;
      std::fill(mid_height.begin(), mid_height.end(), kNaN);
      const std::size_t jz = static_cast<std::size_t>(j0);
      for (int dir = -1; dir <= 1; dir += 2) {
        const double sign = dir;
        const std::vector<FramePoint>& ww = dir > 0 ? fw : bw;
        const std::vector<FramePoint>& rr = dir > 0 ? fr : br;
        std::size_t kww = 0, krr = 0;
        bool valid = true;
        double last_s = 0, last_sep = 0, last_kx = cos_delta / rho;
        for (long j = static_cast<long>(jz); j >= 0 && j < static_cast<long>(ns); j += dir) {
          const double sj = s_[static_cast<std::size_t>(j)];
          double hw = 0, hr = 0, sw = 0, aux_r = 0;
          if (valid) valid = interp_walk(ww, sign, sign * sj, kww, hw, sw) && interp_walk(rr, sign, sign * sj, krr, hr, aux_r);
          if (valid) {
            double d = (j == static_cast<long>(jz)) ? 0.0 : hw - hr;
            if (d < 0) {
              if (d < -1e-7) {
                std::ostringstream os;
                os << "contact geometry: negative separation " << d * 1e3 << " mm at s = " << sj * 1e3
                   << " mm, dy = " << dy * 1e3 << " mm (profiles overlap)";
                throw std::logic_error(os.str());
              }
              d = 0.0;
            }
            sep[j] = d;
            mid_height[static_cast<std::size_t>(j)] = j == static_cast<long>(jz) ? 0.0 : 0.5 * (hw + hr);
            kx[j] = cos_delta / (r0 + g.wheel->height(sw));
            last_s = sj;
            last_sep = d;
            last_kx = kx[j];
          } else {
            sep[j] = last_sep + std::abs(sj - last_s);
            kx[j] = last_kx;
          }
        }
        (dir > 0 ? c.gap_valid_s_max : c.gap_valid_s_min)[row] = last_s;
      }
      // Slope of the mid-surface (central differences on the s-grid; one-sided at the ends of the
      // geometric range, the last value continued beyond it, where no patch reaches).
      double* slope = c.surface_slope.data() + row * ns;
      for (std::size_t j = 0; j < ns; ++j) {
        const std::size_t lo = j > 0 && std::isfinite(mid_height[j - 1]) ? j - 1 : j;
        const std::size_t hi = j + 1 < ns && std::isfinite(mid_height[j + 1]) ? j + 1 : j;
        slope[j] = std::isfinite(mid_height[j]) && hi > lo ? (mid_height[hi] - mid_height[lo]) / (s_[hi] - s_[lo]) : kNaN;
      }
      for (std::size_t j = jz + 1; j < ns; ++j)
        if (!std::isfinite(slope[j])) slope[j] = slope[j - 1];
      for (std::size_t j = jz; j-- > 0;)
        if (!std::isfinite(slope[j])) slope[j] = slope[j + 1];
    }
    delta_r_[row] = side_[0].rolling_radius[row] - side_[1].rolling_radius[row];
  }
}

ContactLookupWorkspace ContactGeometryTable::make_workspace(bool with_surface_slope) const {
  ContactLookupWorkspace ws;
  ws.separation.assign(s_.size(), 0.0);
  ws.longitudinal_curvature.assign(s_.size(), 0.0);
  if (with_surface_slope) ws.surface_slope.assign(s_.size(), 0.0);
  return ws;
}

ContactGeometryTable::TangentWeights ContactGeometryTable::row_tangent(WheelSide w, std::size_t i) const {
  const auto& jump = side_[static_cast<int>(w)].contact_jump;
  const std::size_t n = dy_.size();
  if ((i > 0 && jump[i]) || (i + 1 < n && jump[i + 1])) return {};
  if (i == 0) return {0.0, -1.0, 1.0};
  if (i + 1 == n) return {-1.0, 1.0, 0.0};
  return {-0.5, 0.0, 0.5};
}

void ContactGeometryTable::lookup(WheelSide w, double dy, ContactLookupWorkspace& ws, ContactSample& out) const {
  if (!(dy >= dy_.front() && dy <= dy_.back())) throw OutOfTableRange(dy, dy_.front(), dy_.back());
  if (ws.separation.size() != s_.size() || ws.longitudinal_curvature.size() != s_.size() ||
      (!ws.surface_slope.empty() && ws.surface_slope.size() != s_.size())) {
    throw std::invalid_argument("contact table lookup: workspace does not match the table's s-grid (use make_workspace())");
  }
  const ContactTableSide& c = side_[static_cast<int>(w)];
  const double x = std::clamp(std::floor((dy - dy_.front()) / options_.dy_step), 0.0, static_cast<double>(dy_.size() - 2));
  const std::size_t i0 = static_cast<std::size_t>(x);
  const std::size_t i1 = i0 + 1;
  const double step = dy_[i1] - dy_[i0];
  double u = (dy - dy_[i0]) / step;
  u = std::clamp(u, 0.0, 1.0);
  out.piece_constant = c.contact_jump[i1] != 0;
  if (out.piece_constant) u = (u < 0.5) ? 0.0 : 1.0;
  // Cubic Hermite on rows i0 − 1 … i1 + 1: value weights W and d/dΔy weights D (per m).
  //   v(u) = h00 v0 + h10 Δ m0 + h01 v1 + h11 Δ m1,  Δ m = the row tangent's combination.
  double W[4] = {0.0, 1.0 - u, u, 0.0}, D[4] = {0.0, 0.0, 0.0, 0.0};
  if (!out.piece_constant) {
    const double u2 = u * u;
    const auto [h00, h10, h01, h11] = hermite_basis(u);
    const double d00 = (6 * u2 - 6 * u) / step, d10 = (3 * u2 - 4 * u + 1) / step, d01 = -d00,
                 d11 = (3 * u2 - 2 * u) / step;
    const TangentWeights t0 = row_tangent(w, i0), t1 = row_tangent(w, i1);
    W[0] = h10 * t0.wm;
    W[1] = h00 + h10 * t0.w0 + h11 * t1.wm;
    W[2] = h01 + h10 * t0.wp + h11 * t1.w0;
    W[3] = h11 * t1.wp;
    D[0] = d10 * t0.wm;
    D[1] = d00 + d10 * t0.w0 + d11 * t1.wm;
    D[2] = d01 + d10 * t0.wp + d11 * t1.w0;
    D[3] = d11 * t1.wp;
  }
  // rows outside the table carry zero weight (one-sided tangents there)
  const std::size_t im = i0 > 0 ? i0 - 1 : i0, i2 = i1 + 1 < dy_.size() ? i1 + 1 : i1;
  auto cub = [&](const std::vector<double>& v) { return W[0] * v[im] + W[1] * v[i0] + W[2] * v[i1] + W[3] * v[i2]; };
  auto der = [&](const std::vector<double>& v) { return D[0] * v[im] + D[1] * v[i0] + D[2] * v[i1] + D[3] * v[i2]; };
  auto lin = [&](const std::vector<double>& v) { return (1.0 - u) * v[i0] + u * v[i1]; };
  const std::size_t rows[4] = {im, i0, i1, i2};
  combine_rows(c.separation, s_.size(), rows, W, ws.separation.data());
  combine_rows(c.longitudinal_curvature_s, s_.size(), rows, W, ws.longitudinal_curvature.data());
  if (!ws.surface_slope.empty()) combine_rows(c.surface_slope, s_.size(), rows, W, ws.surface_slope.data());
  out.gap.contact_angle = cub(c.contact_angle);
  out.gap.rolling_radius = cub(c.rolling_radius);
  out.gap.s = s_;
  out.gap.separation = ws.separation;
  out.gap.longitudinal_curvature = ws.longitudinal_curvature;
  out.gap.surface_slope = ws.surface_slope;
  out.gap.transverse_curvature = cub(c.transverse_curvature);
  out.wheel_y = cub(c.wheel_y);
  out.rail_y = cub(c.rail_y);
  out.track_y = cub(c.track_y);
  out.longitudinal_curvature = cub(c.longitudinal_curvature);
  const std::size_t inear = (u < 0.5) ? i0 : i1;
  out.has_second = c.has_second[inear] != 0;
  if (out.has_second) {
    const bool both = c.has_second[i0] && c.has_second[i1];
    out.second_s = both ? lin(c.second_s) : c.second_s[inear];
    out.second_gap = both ? lin(c.second_gap) : c.second_gap[inear];
    out.second_contact_angle = both ? lin(c.second_contact_angle) : c.second_contact_angle[inear];
  } else {
    out.second_s = out.second_gap = out.second_contact_angle = 0.0;
  }
  out.slope.contact_angle = der(c.contact_angle);
  out.slope.wheel_y = der(c.wheel_y);
  out.slope.rail_y = der(c.rail_y);
  out.slope.longitudinal_curvature = der(c.longitudinal_curvature);
  out.slope.transverse_curvature = der(c.transverse_curvature);
  if (!out.piece_constant) {
    out.piece_lower = dy_[i0], out.piece_upper = dy_[i1];
  } else if (u < 0.5) {
    out.piece_lower = dy_[i0], out.piece_upper = 0.5 * (dy_[i0] + dy_[i1]);
  } else {
    out.piece_lower = 0.5 * (dy_[i0] + dy_[i1]), out.piece_upper = dy_[i1];
  }
}

ContactTableSummary ContactGeometryTable::summary() const {
  ContactTableSummary s;
  auto conicity = [&](double a) -> std::optional<double> {
    if (-a < dy_.front() || a > dy_.back()) return std::nullopt;
    return equivalent_conicity(dy_, delta_r_, a);
  };
  s.conicity_2mm = conicity(2e-3);
  s.conicity_3mm = conicity(3e-3);
  s.conicity_4mm = conicity(4e-3);
  const double fa = options_.flange_contact_angle;
  auto flange = [&](const ContactTableSide& c, std::size_t i) {
    return c.contact_angle[i] >= fa || (c.has_second[i] && c.second_contact_angle[i] >= fa);
  };
  for (std::size_t i = 0; i < dy_.size(); ++i) {
    if (dy_[i] < 0) continue;
    if (!s.flange_contact_onset_left && flange(side_[0], i)) s.flange_contact_onset_left = dy_[i];
    if (!s.second_contact_onset_left && side_[0].has_second[i]) s.second_contact_onset_left = dy_[i];
  }
  for (std::size_t k = dy_.size(); k-- > 0;) {
    if (dy_[k] > 0) continue;
    if (!s.flange_contact_onset_right && flange(side_[1], k)) s.flange_contact_onset_right = dy_[k];
    if (!s.second_contact_onset_right && side_[1].has_second[k]) s.second_contact_onset_right = dy_[k];
  }
  for (std::size_t i = 0; i < dy_.size(); ++i) {
    s.jumps_left += side_[0].contact_jump[i];
    s.jumps_right += side_[1].contact_jump[i];
  }
  return s;
}

}  // namespace wtsim::contact
