#include "io/growth_settings.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "io/input_error.hpp"
#include "io/wear_law_settings.hpp"
#include "model/contact/hertz.hpp"

namespace wtsim::io {
namespace {

// UIC60 crown radius for the Hertz estimate of the patch size (the checks below need only its
// order of magnitude: the run itself uses the contact geometry table).
constexpr double rail_crown_radius = 0.3;  // m
constexpr double min_patch_lengths = 10.0;  // section at least this many patch lengths 2a
constexpr double min_cells_per_semi_axis = 4.0;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

bool is_growth_case(const CaseParameters& c) { return !c.table_array("growth.traffic").empty(); }

GrowthSettings growth_settings(const CaseParameters& c) {
  GrowthSettings g;
  if (c.text("track.model") != "flexible")
    c.reject("track.model", "corrugation growth needs the flexible track (FASTSIM contact cells carry the wear)");
  if (c.text("contact.tangential") != "fastsim")
    c.reject("contact.tangential", "corrugation growth needs FASTSIM tangential contact (wear comes from its cells)");
  g.law = wear_law_parameters(c);
  g.rail = c.text("growth.rail") == "left" ? 0 : 1;
  g.generations = int(c.integer("growth.generations"));
  g.adaptive = c.text("growth.update") == "adaptive";
  g.max_update = c.real("growth.max_update");
  g.max_update_rms_fraction = c.real("growth.max_update_rms_fraction");
  if (g.adaptive && g.max_update == 0.0 && g.max_update_rms_fraction == 0.0)
    c.reject("growth.max_update", "the adaptive update needs growth.max_update > 0 m or growth.max_update_rms_fraction > 0");
  g.max_axles = c.real("growth.max_axles");
  g.max_tonnage = c.real("growth.max_tonnage");
  g.roughness_limit = c.real("growth.roughness_limit");
  g.run_out_distance = c.real("growth.run_out_distance");
  g.keep_passage_outputs = c.boolean("growth.keep_passage_outputs");

  // ---- traffic
  const auto& entries = c.table_array("growth.traffic");
  if (entries.empty())
    throw InputError((c.source_file.empty() ? std::string("(default case)") : c.source_file) +
                     ": error: a growth case needs at least one [[growth.traffic]] entry (speed, axle_load, "
                     "friction_coefficient, longitudinal_creepage, torque, phase, axles, passages)");
  int total = 0;
  for (const auto& e : entries) total += int(e.integer("passages"));
  int k = 0;
  for (const auto& e : entries) {
    const int n = int(e.integer("passages"));
    for (int j = 0; j < n; ++j, ++k) {
      TrafficPassage p;
      p.entry = e.index;
      p.repeat = j;
      p.speed = e.real("speed") > 0.0 ? e.real("speed") : c.real("wheelset.speed");
      p.axle_load = e.real("axle_load") > 0.0 ? e.real("axle_load") : c.real("wheelset.axle_load");
      p.friction_coefficient =
          e.real("friction_coefficient") > 0.0 ? e.real("friction_coefficient") : c.real("contact.friction_coefficient");
      p.longitudinal_creepage = e.real("longitudinal_creepage");
      // given phase: the entry's passages spread from it over the bay; otherwise all passages of
      // the generation are spread uniformly over the bay
      p.phase = e.real("phase") >= 0.0 ? std::fmod(e.real("phase") + double(j) / n, 1.0) : double(k) / total;
      p.axles = e.real("axles") / n;
      p.drive_torque = e.real("torque");
      if (p.drive_torque != 0.0) {
        // beyond the adhesion limit there is no steady rolling state: the wheelset spins up
        const double limit = p.friction_coefficient * p.axle_load * c.real("wheelset.nominal_rolling_radius");
        if (!(std::abs(p.drive_torque) < limit))
          c.reject_entry(e, "torque", "|torque| must stay below the adhesion limit mu N r0 = " + num(limit) +
                                      " N m (no steady rolling state beyond it)");
      }
      if ((p.longitudinal_creepage != 0.0 || p.drive_torque != 0.0) && c.text("wheelset.model") == "flexible" &&
          !(c.real("wheelset.suspension.longitudinal_stiffness") > 0.0))  // as wheelset.drive_torque
        c.reject_entry(e, p.drive_torque != 0.0 ? "torque" : "longitudinal_creepage",
                       "traction/braking on the flexible wheelset needs a longitudinal primary suspension "
                       "(wheelset.suspension.longitudinal_stiffness > 0) to take the tractive force");
      if (p.longitudinal_creepage != 0.0 && p.drive_torque != 0.0)
        c.reject_entry(e, "longitudinal_creepage", "give traction/braking either as torque or as longitudinal_creepage, not both");
      if (p.longitudinal_creepage != 0.0 && c.text("solver.start") != "rolling")
        c.reject_entry(e, "longitudinal_creepage",
                       "a prescribed creepage needs solver.start = \"rolling\" (the rolling start solves its torque)");
      g.passages.push_back(p);
    }
  }

  // ---- patch size (Hertz estimate over the traffic) for the grid and section checks
  const double r0 = c.real("wheelset.nominal_rolling_radius");
  const contact::HertzContact hertz(0.5 / r0, 0.5 / rail_crown_radius, c.real("contact.youngs_modulus"),
                                    c.real("contact.poisson_ratio"));
  double a_min = HUGE_VAL, b_min = HUGE_VAL;
  for (const auto& p : g.passages) {
    const auto h = hertz.from_load(0.5 * p.axle_load);
    g.patch_semi_axis_x = std::max(g.patch_semi_axis_x, h.semi_axis_x);
    g.patch_semi_axis_y = std::max(g.patch_semi_axis_y, h.semi_axis_y);
    a_min = std::min(a_min, h.semi_axis_x);
    b_min = std::min(b_min, h.semi_axis_y);
  }

  // ---- grid
  g.grid.x_start = c.real("growth.section_start");
  g.grid.x_end = c.real("growth.section_end");
  g.grid.dx = c.real("growth.dx");
  g.grid.ds = c.real("growth.ds");
  g.grid.s_min = c.real("growth.lateral_min");
  g.grid.s_max = c.real("growth.lateral_max");
  const double patch_length = 2.0 * g.patch_semi_axis_x;
  if (!(g.grid.x_end - g.grid.x_start >= min_patch_lengths * patch_length))
    c.reject("growth.section_end", "the growth section [" + num(g.grid.x_start) + ", " + num(g.grid.x_end) +
                                       "] m must be at least " + num(min_patch_lengths) + " patch lengths (" +
                                       num(min_patch_lengths * patch_length) + " m) long");
  if (g.grid.dx > a_min / min_cells_per_semi_axis)
    c.reject("growth.dx", "coarser than the contact patch: need <= a/" + num(min_cells_per_semi_axis) + " = " +
                              num(a_min / min_cells_per_semi_axis) + " m (Hertz semi-axis a = " + num(a_min) + " m)");
  if (g.grid.ds > b_min / min_cells_per_semi_axis)
    c.reject("growth.ds", "coarser than the contact patch: need <= b/" + num(min_cells_per_semi_axis) + " = " +
                              num(b_min / min_cells_per_semi_axis) + " m (Hertz semi-axis b = " + num(b_min) + " m)");
  if (!(g.grid.s_max - g.grid.s_min >= 2.0 * g.patch_semi_axis_y))
    c.reject("growth.lateral_max", "the lateral band [" + num(g.grid.s_min) + ", " + num(g.grid.s_max) +
                                       "] m is narrower than the contact patch (2b = " +
                                       num(2.0 * g.patch_semi_axis_y) + " m)");
  const double bay = c.real("track.sleeper_spacing");
  g.x_min = -(c.real("solver.run_in_distance") + bay) - 0.05;
  g.x_max = g.grid.x_end + g.run_out_distance + 0.05;
  return g;
}

}  // namespace wtsim::io
