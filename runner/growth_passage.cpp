#include "runner/growth_passage.hpp"

#include <cmath>

#include "io/growth_settings.hpp"
#include "io/input_error.hpp"
#include "io/netcdf_dataset.hpp"
#include "io/netcdf_reader.hpp"
#include "model/system/coupled_model.hpp"
#include "model/wear/wear_grid.hpp"

namespace wtsim::runner {
namespace {

// Summary scalars, in file order (variable name, units, long name).
struct SummaryField {
  const char* name;
  const char* units;
  const char* long_name;
  double PassageSummary::*member;
};
constexpr SummaryField summary_fields[] = {
    {"worn_volume_grid", "m3", "worn volume on the grid (sum of depth x cell area)", &PassageSummary::worn_volume_grid},
    {"worn_volume_sampled", "m3", "time integral of the wear law's volume rate (all records)",
     &PassageSummary::worn_volume_sampled},
    {"worn_volume_outside", "m3", "worn volume deposited outside the grid", &PassageSummary::worn_volume_outside},
    {"worn_volume_grid_opposite", "m3", "worn volume on the grid of the opposite rail",
     &PassageSummary::worn_volume_grid_opposite},
    {"normal_force_mean", "N", "mean normal contact force of the recorded wheel", &PassageSummary::normal_force_mean},
    {"normal_force_rms", "N", "rms of the normal contact force about its mean", &PassageSummary::normal_force_rms},
    {"contact_losses", "1", "contact-loss events of the recorded wheel", &PassageSummary::contact_losses},
    {"wall_time", "s", "wall-clock time of the passage", &PassageSummary::wall_time},
};

}  // namespace

PassageSummary run_growth_passage(const io::CaseParameters& c, const std::string& wear_path, const std::string& run_path,
                                  io::ProgressMode progress) {
  const io::GrowthSettings g = io::growth_settings(c);
  // each rail carries its own wear: grid = growth.rail, opposite = the other rail
  wear::WearGrid grid(g.grid), opposite(g.grid);
  const double speed = c.real("wheelset.speed");
  const double distance_per_record = speed / c.real("output.rate");
  const int wheel = g.rail;
  PassageSummary summary;
  // the patch's wear volume per distance rolled at each record, against the contact X: the
  // reference for where in the patch the wear falls (bench/growth_physics.py)
  std::vector<double> sample_x, sample_rate;

  RunOptions o;
  o.output_path = run_path;
  o.overwrite = true;  // task outputs are rewritten when a generation is rerun (resume)
  o.progress = progress;
  o.command_line = "wtsim grow-passage";
  o.record_observer = [&](system::SimulationModel& model, double t, const double* y) {
    auto& coupled = dynamic_cast<system::CoupledModel&>(model);  // growth needs the flexible track (checked)
    // each wheel's coupling keeps the patch of its own last evaluation
    const auto& other = coupled.contact_state(1 - wheel, t, y);
    if (other.normal_force > 0.0)
      opposite.deposit(coupled.coupling(1 - wheel).patch(), speed * t, other.rail_y, distance_per_record, speed, g.law);
    const auto& state = coupled.contact_state(wheel, t, y);
    if (!(state.normal_force > 0.0)) return;
    // the material point under the contact is X = V t (DESIGN.md §1); the cells sit at x, s from it
    const double volume = grid.deposit(coupled.coupling(wheel).patch(), speed * t, state.rail_y,
                                       distance_per_record, speed, g.law);
    summary.worn_volume_sampled += volume;
    sample_x.push_back(speed * t);
    sample_rate.push_back(volume / distance_per_record);
  };
  const RunResult r = run_case(c, o);
  summary.status = r.status;
  summary.wall_time = r.wall_time;
  summary.worn_volume_grid = grid.volume_in_grid();
  summary.worn_volume_outside = grid.volume_outside();
  summary.worn_volume_grid_opposite = opposite.volume_in_grid();
  const std::string label = std::string("normal_contact_force[") + (wheel == 0 ? "left" : "right") + "]";
  for (const auto& ch : r.channels)
    if (ch.name == label) {
      summary.normal_force_mean = ch.mean;
      summary.normal_force_rms = std::sqrt(std::max(0.0, ch.rms * ch.rms - ch.mean * ch.mean));
    }
  const std::string loss = std::string(wheel == 0 ? "left" : "right") + " wheel: contact loss";
  if (const auto it = r.event_counts.find(loss); it != r.event_counts.end()) summary.contact_losses = double(it->second);

  io::NetcdfDataset nc(wear_path, true, "wtsim growth passage wear, case " + c.text("case.name"));
  std::vector<double> x(grid.spec().nx()), s(grid.spec().ns());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = grid.spec().x_centre(i);
  for (std::size_t j = 0; j < s.size(); ++j) s[j] = grid.spec().s_centre(j);
  nc.add_coordinate("x", x, "m", "material track coordinate X of the cell centre");
  nc.add_coordinate("s", s, "m", "rail profile coordinate of the cell centre (crown = 0, + field side)");
  nc.add_variable("wear_depth", {"x", "s"}, grid.depth(), "m", "worn depth of one passage (growth.rail)");
  nc.add_variable("wear_depth_opposite", {"x", "s"}, opposite.depth(), "m",
                  "worn depth of one passage on the opposite rail");
  nc.add_coordinate("sample_x", sample_x, "m", "contact point X = V t of the wear samples in contact");
  nc.add_variable("patch_wear_rate", {"sample_x"}, sample_rate, "m2",
                  "worn volume of the whole patch per distance rolled, at the contact point X");
  nc.add_dimension("scalar", 1);
  for (const auto& f : summary_fields) nc.add_variable(f.name, {"scalar"}, {summary.*(f.member)}, f.units, f.long_name);
  nc.set_attribute("run_status", summary.status);
  nc.set_attribute("case_toml", c.canonical_toml());
  nc.set_attribute("case_sha256", c.sha256());
  nc.close();
  return summary;
}

PassageSummary read_passage_wear(const std::string& wear_path, std::vector<double>& depth,
                                 std::vector<double>& depth_opposite) {
  const io::NetcdfReader nc(wear_path);
  PassageSummary s;
  depth = nc.read("wear_depth");
  depth_opposite = nc.read("wear_depth_opposite");
  for (const auto& f : summary_fields) s.*(f.member) = nc.read(f.name).at(0);
  s.status = nc.attribute("", "run_status");
  return s;
}

}  // namespace wtsim::runner
