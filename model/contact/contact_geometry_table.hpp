#pragma once
/// Precomputed wheel–rail contact geometry table over the wheelset lateral displacement Δy
/// (paper §2.3): for each row and each wheel the contact point, contact angle, rolling radius,
/// curvatures and the undeformed gap around the contact point (ContactGapView, for EKP), plus
/// second (flange) contact detection and contact-point jumps.
///
/// Conventions (DESIGN.md §1): track frame Y lateral (+left), Z up. Wheel 0 = left (+Y), 1 = right.
/// Δy > 0 shifts the wheelset to the left (toward the left rail: left flange contact at Δy > 0).
/// Rigid wheelset with zero yaw: for each Δy the roll angle φ (rad, positive = left side up,
/// rotation about +X) and the vertical displacement are solved so that both wheels touch their
/// rails (minimum vertical gap zero on both sides). Rigid, straight rails canted inward.
///
/// Profiles are given in their own frames (SIMPACK convention, see s1002_wheel.hpp / uic60_rail.hpp):
/// wheel y = S toward the field side, z = F toward the flange tip; rail y toward the field side
/// (uncanted rail frame, origin at the crown), z = depth (down). The right-hand profiles use the
/// same local convention (they are mirrored into the track frame).
///
/// Contact search: the vertical wheel–rail gap G(S) along the wheel profile is minimised (coarse
/// samples, then bisection on dG/dS = 0, the common-tangent condition). A second contact is another local minimum of G with G < second_contact_gap and a
/// prominence (rise of G between the two minima) >= second_contact_prominence.
#include <optional>
#include <span>
#include <stdexcept>
#include <vector>

#include "model/contact/contact_gap.hpp"
#include "model/contact/wheel_side.hpp"
#include "model/geometry/profile_curve.hpp"
#include "model/geometry/wheel_rail_setup.hpp"

namespace wtsim::contact {

/// Δy outside the table range during a lookup.
class OutOfTableRange : public std::runtime_error {
 public:
  OutOfTableRange(double dy, double dy_min, double dy_max);
  double value;  ///< m
  double lower;  ///< m
  double upper;  ///< m
};


struct ContactTableOptions {
  double dy_min = -12.0e-3;  ///< m, first row
  double dy_max = 12.0e-3;   ///< m, last row ((dy_max − dy_min)/dy_step must be an integer)
  double dy_step = 0.1e-3;   ///< m
  double gap_half_width = 25.0e-3;  ///< m, the gap s-grid spans [−w, w]
  double gap_step = 0.1e-3;         ///< m, s-grid spacing
  double search_spacing = 0.1e-3;   ///< m, coarse sampling of the wheel profile for the minimum search
  double sample_spacing = 0.02e-3;  ///< m, fine sampling of both profiles for the gap function
  double second_contact_gap = 0.3e-3;         ///< m, max vertical gap of a second local minimum to count as a second contact
  double second_contact_prominence = 1.0e-6;  ///< m, min rise of the gap between the two minima
  double jump_threshold = 1.0e-3;   ///< m, lateral move of the rail contact point between adjacent rows flagged as a jump
  double flange_contact_angle = 0.7;  ///< rad, contacts with a larger angle count as flange contacts (summary)
  /// true: the roll φ makes both wheels touch (a free wheelset); false: φ = 0 (a wheelset held
  /// level, as in single-wheel contact references; then only the minimum gap of the two wheels
  /// is zero — each wheel's contact point and gap do not depend on the vertical position)
  bool solve_roll = true;
  /// Throws std::invalid_argument (name, value, range, unit).
  void validate() const;
};

/// Per-wheel table columns, one entry per row (row i ↔ dy[i]). Unset second-contact entries are
/// NaN (a CF-style fill value; has_second says where they are defined).
struct ContactTableSide {
  std::vector<double> wheel_y;         ///< m, contact point on the wheel profile (S, + toward field side)
  std::vector<double> rail_y;          ///< m, on the rail profile (uncanted rail frame, + toward field side)
  std::vector<double> track_y;         ///< m, track-frame Y of the contact point
  std::vector<double> track_z;         ///< m, track-frame Z (0 = top of the canted rail)
  std::vector<double> contact_angle;   ///< rad, normal vs Z, + toward the gauge side (ContactGapView)
  std::vector<double> rolling_radius;  ///< m
  /// 1/m, wheel + rail along x at the contact point (rail straight: wheel only, cos(γ − σφ)/r).
  /// Hertz: A = longitudinal_curvature / 2, B = transverse_curvature / 2.
  std::vector<double> longitudinal_curvature;
  std::vector<double> transverse_curvature;        ///< 1/m, wheel + rail across (= d²separation/ds² at s = 0)
  std::vector<double> wheel_transverse_curvature;  ///< 1/m, wheel profile, + when convex toward the rail
  std::vector<double> rail_transverse_curvature;   ///< 1/m, rail profile, + when convex toward the wheel
  std::vector<int> contact_jump;  ///< 1 if the contact point jumped between rows i−1 and i
  std::vector<int> has_second;    ///< 1 if a second contact exists in row i
  std::vector<double> second_wheel_y;          ///< m
  std::vector<double> second_rail_y;           ///< m
  std::vector<double> second_s;                ///< m, position in the primary contact's tangent coordinate s
  std::vector<double> second_gap;              ///< m, vertical gap at the second contact
  std::vector<double> second_contact_angle;    ///< rad
  std::vector<double> second_rolling_radius;   ///< m
  std::vector<double> gap_valid_s_min;  ///< m, the gap is geometric in [s_min, s_max]; beyond, a surface turns away from the tangent plane and the separation is continued with unit slope
  std::vector<double> gap_valid_s_max;  ///< m
  std::vector<double> separation;               ///< m, row-major [row * n_s + j]
  std::vector<double> longitudinal_curvature_s; ///< 1/m, row-major [row * n_s + j]
  /// −, row-major [row * n_s + j]: slope dh/ds of the mid-surface between the undeformed wheel
  /// and rail surfaces (height h along the contact normal n, s along the tangent toward the field
  /// side) — the deformed interface of two bodies with equal elastic constants; its normal is
  /// inclined by atan(slope) toward the gauge side from n (ContactGapView::surface_slope)
  std::vector<double> surface_slope;

  /// Calls f(name, column, per_s) for every column above (std::vector<double> or
  /// std::vector<int>; per_s: row-major over (row, s) rather than one entry per row):
  /// the contact-table cache (io/contact_table_cache.cpp) stores and restores exactly these, so
  /// a new column must be listed here (the static_assert below counts them).
  template <class Self, class F>
  static void for_each_column(Self& side, F&& f) {
    f("wheel_y", side.wheel_y, false);
    f("rail_y", side.rail_y, false);
    f("track_y", side.track_y, false);
    f("track_z", side.track_z, false);
    f("contact_angle", side.contact_angle, false);
    f("rolling_radius", side.rolling_radius, false);
    f("longitudinal_curvature", side.longitudinal_curvature, false);
    f("transverse_curvature", side.transverse_curvature, false);
    f("wheel_transverse_curvature", side.wheel_transverse_curvature, false);
    f("rail_transverse_curvature", side.rail_transverse_curvature, false);
    f("contact_jump", side.contact_jump, false);
    f("has_second", side.has_second, false);
    f("second_wheel_y", side.second_wheel_y, false);
    f("second_rail_y", side.second_rail_y, false);
    f("second_s", side.second_s, false);
    f("second_gap", side.second_gap, false);
    f("second_contact_angle", side.second_contact_angle, false);
    f("second_rolling_radius", side.second_rolling_radius, false);
    f("gap_valid_s_min", side.gap_valid_s_min, false);
    f("gap_valid_s_max", side.gap_valid_s_max, false);
    f("separation", side.separation, true);
    f("longitudinal_curvature_s", side.longitudinal_curvature_s, true);
    f("surface_slope", side.surface_slope, true);
  }
  static constexpr int column_count = 23;
};
static_assert(sizeof(ContactTableSide) == ContactTableSide::column_count * sizeof(std::vector<double>),
              "a column was added to ContactTableSide: list it in for_each_column");

/// Every array of a built table: what the contact-table cache stores, and what the restoring
/// constructor takes back (row i <-> dy[i]; the per-s columns are row-major [row * s.size() + j]).
struct ContactTableColumns {
  std::vector<double> dy, roll, vertical, delta_r, s;  ///< m, rad, m, m, m
  ContactTableSide side[2];
  double rail_origin_y[2] = {0.0, 0.0};  ///< m
};

/// Interpolated contact of one wheel; `gap` spans point into the workspace and the table.
struct ContactSample {
  ContactGapView gap;
  double wheel_y = 0.0;  ///< m
  double rail_y = 0.0;   ///< m
  double track_y = 0.0;  ///< m
  double longitudinal_curvature = 0.0;  ///< 1/m at s = 0
  bool has_second = false;
  double second_s = 0.0;    ///< m (only if has_second)
  double second_gap = 0.0;  ///< m
  double second_contact_angle = 0.0;  ///< rad
  /// The sample is a C¹ cubic in Δy between two rows (constant across a flagged jump, where the
  /// nearer row is used): its derivatives d/dΔy at Δy, per m of Δy (0 across a jump, continuous
  /// elsewhere), and the Δy interval of that piece.
  struct Slopes {
    double contact_angle = 0.0;           ///< rad/m
    double wheel_y = 0.0, rail_y = 0.0;   ///< m/m
    double longitudinal_curvature = 0.0;  ///< 1/m²
    double transverse_curvature = 0.0;    ///< 1/m²
  } slope;
  double piece_lower = 0.0, piece_upper = 0.0;  ///< m
  bool piece_constant = false;  ///< true across a flagged jump (the nearer row is used)
};

/// Cubic Hermite basis on u ∈ [0, 1]: v(u) = h00 v0 + h10 m0 + h01 v1 + h11 m1, with the end
/// tangents m per unit of u (the table's interpolation in Δy between two rows).
struct HermiteBasis {
  double h00, h10, h01, h11;
};
inline HermiteBasis hermite_basis(double u) {
  const double u2 = u * u, u3 = u2 * u;
  return {2 * u3 - 3 * u2 + 1, u3 - 2 * u2 + u, -2 * u3 + 3 * u2, u3 - u2};
}

/// Preallocated buffers for lookups (one per concurrent caller); make with table.make_workspace().
struct ContactLookupWorkspace {
  std::vector<double> separation;
  std::vector<double> longitudinal_curvature;
  std::vector<double> surface_slope;
};

struct ContactTableSummary {
  /// equivalent conicity at 2 / 3 / 4 mm amplitude (harmonic linearisation, see
  /// contact_geometry_conicity.hpp); empty if the table range does not cover ±amplitude
  std::optional<double> conicity_2mm;
  std::optional<double> conicity_3mm;
  std::optional<double> conicity_4mm;
  std::optional<double> flange_contact_onset_left;   ///< m, smallest Δy ≥ 0 with a left contact angle ≥ flange_contact_angle (primary or second contact)
  std::optional<double> flange_contact_onset_right;  ///< m, largest Δy ≤ 0 with such a right contact
  std::optional<double> second_contact_onset_left;   ///< m, smallest Δy ≥ 0 with a left second contact
  std::optional<double> second_contact_onset_right;  ///< m, largest Δy ≤ 0 with a right second contact
  int jumps_left = 0;   ///< number of flagged contact-point jumps
  int jumps_right = 0;
};

/// Version of the table construction (build()): part of the contact-table cache key, so bump it
/// whenever a change to the construction changes any column, or cached tables stay stale.
inline constexpr int kContactTableConstructionVersion = 1;

class ContactGeometryTable {
 public:
  /// Same wheel and rail profile on both sides (mirrored).
  ContactGeometryTable(const geometry::ProfileCurve& wheel, const geometry::ProfileCurve& rail,
                       const geometry::WheelRailSetup& setup, const ContactTableOptions& options = {});
  /// Individual profiles per side (all in their local convention).
  ContactGeometryTable(const geometry::ProfileCurve& wheel_left, const geometry::ProfileCurve& wheel_right,
                       const geometry::ProfileCurve& rail_left, const geometry::ProfileCurve& rail_right,
                       const geometry::WheelRailSetup& setup, const ContactTableOptions& options = {});

  /// A table built before, from its columns (the contact-table cache). Throws
  /// std::invalid_argument if the column lengths do not match the options' grids.
  ContactGeometryTable(const geometry::WheelRailSetup& setup, const ContactTableOptions& options,
                       ContactTableColumns columns);

  std::size_t rows() const { return dy_.size(); }
  std::span<const double> dy() const { return dy_; }               ///< m
  std::span<const double> roll() const { return roll_; }           ///< rad, wheelset roll angle
  std::span<const double> vertical() const { return vertical_; }   ///< m, wheelset centre rise vs nominal (axle at r0 above the rail top)
  std::span<const double> delta_r() const { return delta_r_; }     ///< m, r_left − r_right
  std::span<const double> s_grid() const { return s_; }            ///< m, gap grid (ascending, contains 0)
  const ContactTableSide& side(WheelSide w) const { return side_[static_cast<int>(w)]; }
  const geometry::WheelRailSetup& setup() const { return setup_; }
  const ContactTableOptions& options() const { return options_; }
  /// m, track-frame Y of the rail origin (crown) for each side (0 = left)
  double rail_origin_y(WheelSide w) const { return rail_y0_[static_cast<int>(w)]; }

  /// Allocates buffers of the s-grid size (call once, outside the time loop). Without
  /// `with_surface_slope`, lookups leave the sample's gap.surface_slope empty (only the patch
  /// contact reference reads it; one of the three per-s interpolations saved).
  ContactLookupWorkspace make_workspace(bool with_surface_slope = true) const;

  /// Interpolate wheel `w` at Δy (m): cubic Hermite between rows with the tangents of
  /// row_tangent (C¹ in Δy, so the contact energy's gradient, i.e. the lateral potential force,
  /// is continuous); across a row interval flagged as a contact jump the nearer row is used (no
  /// fictitious intermediate contact point). The second-contact entries stay linear / nearer
  /// row. No heap allocation. Throws OutOfTableRange outside [dy_min, dy_max] or for non-finite
  /// Δy, and std::invalid_argument if the workspace does not match the s-grid.
  void lookup(WheelSide w, double dy, ContactLookupWorkspace& ws, ContactSample& out) const;

  /// Tangent weights of row i for wheel `w`: the interpolation's d/dΔy at row i is
  /// (wm v[i−1] + w0 v[i] + wp v[i+1]) / dy_step for any column v. Central difference; one-sided
  /// at the table ends; zero next to a flagged jump (the nearer-row constant continues C¹).
  struct TangentWeights {
    double wm = 0.0, w0 = 0.0, wp = 0.0;
  };
  [[nodiscard]] TangentWeights row_tangent(WheelSide w, std::size_t i) const;

  /// Equivalent conicity at 2/3/4 mm and flange/second-contact onsets.
  ContactTableSummary summary() const;

 private:
  void build(const geometry::ProfileCurve* wheels[2], const geometry::ProfileCurve* rails[2]);

  geometry::WheelRailSetup setup_;
  ContactTableOptions options_;
  std::vector<double> dy_, roll_, vertical_, delta_r_, s_;
  ContactTableSide side_[2];
  double rail_y0_[2] = {0.0, 0.0};
};

}  // namespace wtsim::contact
