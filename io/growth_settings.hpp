#pragma once
/// The growth part of a case (growth.*, [[growth.traffic]], wear.*; docs/growth.md) as the
/// settings of `wtsim grow`, validated against the rest of the case.
#include <string>
#include <vector>

#include "io/case_file.hpp"
#include "model/wear/wear_grid.hpp"
#include "model/wear/wear_law.hpp"

namespace wtsim::io {

/// One simulated passage of a generation (an entry with `passages` = n gives n of them).
struct TrafficPassage {
  int entry = 0;                     ///< index of its [[growth.traffic]] entry
  int repeat = 0;                    ///< 0 … passages−1 within the entry
  double speed = 0.0;                ///< m s-1
  double axle_load = 0.0;            ///< N
  double friction_coefficient = 0.0; ///< 1
  double longitudinal_creepage = 0.0;///< 1
  double drive_torque = 0.0;         ///< N m about +Y (> 0 traction)
  double phase = 0.0;                ///< start position in the sleeper bay, fraction of the bay
  double axles = 0.0;                ///< axles it stands for (adaptive update: its share of the mix)
};

struct GrowthSettings {
  wear::WearGridSpec grid;
  wear::WearLawParameters law;
  int rail = 0;  ///< 0 left, 1 right
  int generations = 1;
  bool adaptive = true;
  double max_update = 0.0;               ///< m
  double max_update_rms_fraction = 0.0;  ///< 1
  double max_axles = 0.0, max_tonnage = 0.0;  ///< 0 = no limit (axles, t)
  double roughness_limit = 0.0;          ///< dB re 1 µm, 0 = no limit
  double run_out_distance = 0.0;         ///< m
  bool keep_passage_outputs = false;
  std::vector<TrafficPassage> passages;
  double patch_semi_axis_x = 0.0;        ///< largest Hertz estimate of a over the traffic, m
  double patch_semi_axis_y = 0.0;        ///< largest Hertz estimate of b over the traffic, m
  /// Material X range that every passage's roughness must cover (run-in and run-out included), m.
  double x_min = 0.0, x_max = 0.0;
};

/// True if the case has traffic ([[growth.traffic]] entries): `wtsim check` then validates it
/// as a growth case too.
bool is_growth_case(const CaseParameters& c);

/// Validates and converts; throws InputError pointing at the offending key.
GrowthSettings growth_settings(const CaseParameters& c);

}  // namespace wtsim::io
