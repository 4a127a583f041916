#include "io/contact_table_output.hpp"

#include <cmath>

#include "io/netcdf_dataset.hpp"

namespace wtsim::io {
namespace {

using contact::ContactTableSide;
using contact::WheelSide;

/// Interleaves the left and right columns (double or int flags) into a (dy, wheel) array.
template <class T>
std::vector<double> per_wheel(const contact::ContactGeometryTable& t, std::vector<T> ContactTableSide::*column) {
  const auto& l = t.side(WheelSide::left).*column;
  const auto& r = t.side(WheelSide::right).*column;
  std::vector<double> out(2 * l.size());
  for (std::size_t i = 0; i < l.size(); ++i) {
    out[2 * i] = double(l[i]);
    out[2 * i + 1] = double(r[i]);
  }
  return out;
}
/// (dy, wheel, s) from the two row-major (dy, s) arrays.
std::vector<double> per_wheel_s(const contact::ContactGeometryTable& t, std::vector<double> ContactTableSide::*column) {
  const auto& l = t.side(WheelSide::left).*column;
  const auto& r = t.side(WheelSide::right).*column;
  const std::size_t ns = t.s_grid().size(), rows = t.rows();
  std::vector<double> out(2 * rows * ns);
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < ns; ++j) {
      out[(2 * i) * ns + j] = l[i * ns + j];
      out[(2 * i + 1) * ns + j] = r[i * ns + j];
    }
  return out;
}
std::vector<double> vec(std::span<const double> s) { return {s.begin(), s.end()}; }

}  // namespace

void write_contact_table(const contact::ContactGeometryTable& t, const geometry::ProfileCurve& wheel,
                         const geometry::ProfileCurve& rail, const std::string& path, bool overwrite,
                         const std::string& description) {
  NetcdfDataset nc(path, overwrite, "wtsim wheel-rail contact geometry table");
  nc.set_attribute("comment", description);
  const auto& st = t.setup();
  nc.set_attribute("gauge_m", st.gauge);
  nc.set_attribute("back_to_back_m", st.back_to_back);
  nc.set_attribute("nominal_rolling_radius_m", st.nominal_rolling_radius);
  nc.set_attribute("rail_inclination", st.rail_inclination);
  const auto s = t.summary();
  const auto put = [&](const char* name, const std::optional<double>& v) {
    nc.set_attribute(name, v ? *v : std::nan(""));
  };
  put("equivalent_conicity_2mm", s.conicity_2mm);
  put("equivalent_conicity_3mm", s.conicity_3mm);
  put("equivalent_conicity_4mm", s.conicity_4mm);
  put("flange_contact_onset_left_m", s.flange_contact_onset_left);
  put("flange_contact_onset_right_m", s.flange_contact_onset_right);

  nc.add_coordinate("dy", vec(t.dy()), "m", "wheelset lateral displacement (positive to the left)");
  nc.add_labels("wheel", {"left", "right"}, "wheel position on the axle");
  nc.add_coordinate("s", vec(t.s_grid()), "m", "lateral coordinate in the contact tangent plane, toward the field side");
  nc.add_variable("roll", {"dy"}, vec(t.roll()), "rad", "wheelset roll angle (left side up positive)");
  nc.add_variable("vertical", {"dy"}, vec(t.vertical()), "m", "wheelset centre rise");
  nc.add_variable("rolling_radius_difference", {"dy"}, vec(t.delta_r()), "m", "r_left - r_right");
  struct Column {
    std::vector<double> ContactTableSide::*member;
    const char* name;
    const char* units;
    const char* long_name;
  };
  const Column columns[] = {
      {&ContactTableSide::wheel_y, "contact_y_wheel", "m", "contact point on the wheel profile from the tape circle, + field side"},
      {&ContactTableSide::rail_y, "contact_y_rail", "m", "contact point on the rail profile from its centre line, + field side"},
      {&ContactTableSide::track_y, "contact_track_y", "m", "track-frame Y of the contact point"},
      {&ContactTableSide::track_z, "contact_track_z", "m", "track-frame Z of the contact point"},
      {&ContactTableSide::contact_angle, "contact_angle", "rad", "contact angle (normal vs Z, + toward the gauge side)"},
      {&ContactTableSide::rolling_radius, "rolling_radius", "m", "wheel rolling radius at the contact point"},
      {&ContactTableSide::longitudinal_curvature, "longitudinal_curvature", "m-1", "relative curvature along the track (Hertz A = half of it)"},
      {&ContactTableSide::transverse_curvature, "transverse_curvature", "m-1", "relative curvature across the track (Hertz B = half of it)"},
      {&ContactTableSide::wheel_transverse_curvature, "wheel_transverse_curvature", "m-1", "wheel profile curvature at the contact"},
      {&ContactTableSide::rail_transverse_curvature, "rail_transverse_curvature", "m-1", "rail profile curvature at the contact"},
      {&ContactTableSide::second_wheel_y, "second_contact_y_wheel", "m", "second contact on the wheel profile (NaN: none)"},
      {&ContactTableSide::second_rail_y, "second_contact_y_rail", "m", "second contact on the rail profile (NaN: none)"},
      {&ContactTableSide::second_gap, "second_contact_gap", "m", "vertical gap at the second contact (NaN: none)"},
      {&ContactTableSide::second_contact_angle, "second_contact_angle", "rad", "contact angle of the second contact (NaN: none)"},
      {&ContactTableSide::gap_valid_s_min, "gap_valid_s_min", "m", "lower end of the geometric part of the gap"},
      {&ContactTableSide::gap_valid_s_max, "gap_valid_s_max", "m", "upper end of the geometric part of the gap"},
  };
  for (const auto& c : columns) nc.add_variable(c.name, {"dy", "wheel"}, per_wheel(t, c.member), c.units, c.long_name);
  nc.add_variable("contact_jump", {"dy", "wheel"}, per_wheel(t, &ContactTableSide::contact_jump), "1",
                  "1 where the contact point jumped from the previous row");
  nc.add_variable("has_second_contact", {"dy", "wheel"}, per_wheel(t, &ContactTableSide::has_second), "1",
                  "1 where a second (e.g. flange) contact exists");
  nc.add_variable("separation", {"dy", "wheel", "s"}, per_wheel_s(t, &ContactTableSide::separation), "m",
                  "undeformed normal gap around the contact point");
  nc.add_variable("longitudinal_curvature_s", {"dy", "wheel", "s"},
                  per_wheel_s(t, &ContactTableSide::longitudinal_curvature_s), "m-1",
                  "curvature along x of the gap at each s");
  nc.add_variable("surface_slope", {"dy", "wheel", "s"}, per_wheel_s(t, &ContactTableSide::surface_slope), "1",
                  "slope dh/ds of the wheel-rail mid-surface (contact interface) in the contact frame");
  nc.add_coordinate("wheel_profile_y", vec(wheel.y_samples()), "m", "wheel profile lateral coordinate (S, + field side)");
  nc.add_variable("wheel_profile_z", {"wheel_profile_y"}, vec(wheel.z_samples()), "m",
                  "wheel profile height F (positive toward the flange tip)");
  nc.add_coordinate("rail_profile_y", vec(rail.y_samples()), "m", "rail profile lateral coordinate (+ field side)");
  nc.add_variable("rail_profile_z", {"rail_profile_y"}, vec(rail.z_samples()), "m",
                  "rail head depth below the crown (positive downward)");
  nc.close();
}

}  // namespace wtsim::io
