#include "io/case_plausibility.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "io/input_error.hpp"

namespace wtsim::io {
namespace {
std::string three_digits(double v) {
  std::ostringstream os;
  os.precision(3);
  os << v;
  return os.str();
}
}  // namespace

std::string default_output_file(const CaseParameters& c) {
  const auto& name = c.text("case.name");
  if (name.empty() || name == "." || name == ".." || name.find_first_of("/\\") != std::string::npos)
    c.reject("case.name", "the default output file is <case.name>.nc in the working directory: give a plain file "
                          "name (no '/' or '\\', not '.' or '..'); write elsewhere with output.file or -o");
  return name + ".nc";
}

void check_case_plausibility(const CaseParameters& c) {
  (void)default_output_file(c);  // case.name is also the NetCDF title: plain even with output.file set
  const double end_time = c.real("solver.end_time"), rate = c.real("output.rate");
  if (end_time * rate < 1.0 - 1e-9)
    c.reject("output.rate", "the output interval 1/output.rate = " + three_digits(1.0 / rate) +
                                " s is longer than solver.end_time = " + three_digits(end_time) +
                                " s: the run would record only t = 0 (raise output.rate or solver.end_time)");
  // the run-in is simulated time too: at a crawl it is longer than any run may be
  const double speed = c.real("wheelset.speed"), run_in = c.real("solver.run_in_distance");
  const double longest_run = find_parameter("solver.end_time")->max->value;
  if (run_in / speed > longest_run)
    c.reject("solver.run_in_distance", "at wheelset.speed = " + three_digits(speed) + " m/s the run-in takes " +
                                           three_digits(run_in / speed) + " s, longer than the longest run (" +
                                           three_digits(longest_run) + " s): shorten the run-in or raise the speed");
  // traction/braking: a torque on the wheelset's spin coordinate, below the adhesion limit, or a
  // prescribed creepage whose torque the rolling start solves
  const double torque = c.real("wheelset.drive_torque"), creepage = c.real("contact.longitudinal_creepage");
  if (torque != 0.0) {
    if (c.text("track.model") != "flexible")
      c.reject("wheelset.drive_torque", "a driving torque needs track.model = \"flexible\" (the wheelset's spin "
                                        "coordinate carries it)");
    const double limit = c.real("contact.friction_coefficient") * c.real("wheelset.axle_load") *
                         c.real("wheelset.nominal_rolling_radius");
    if (!(std::abs(torque) < limit))
      c.reject("wheelset.drive_torque", "|" + three_digits(torque) + "| N m must stay below the adhesion limit mu N r0 = " +
                                            three_digits(limit) + " N m (no steady rolling state beyond it)");
    if (creepage != 0.0)
      c.reject("contact.longitudinal_creepage", "give traction/braking either as wheelset.drive_torque or as a prescribed "
                                                "creepage, not both");
  }
  // the flexible wheelset has a free longitudinal rigid-body mode (the rigid one has none): the
  // net tractive force must be taken by the primary suspension, or the wheelset accelerates
  // along the track and relaxes the creepage within milliseconds
  if ((torque != 0.0 || creepage != 0.0) && c.text("wheelset.model") == "flexible" &&
      !(c.real("wheelset.suspension.longitudinal_stiffness") > 0.0))
    c.reject(torque != 0.0 ? "wheelset.drive_torque" : "contact.longitudinal_creepage",
             "traction/braking on the flexible wheelset needs a longitudinal primary suspension "
             "(wheelset.suspension.longitudinal_stiffness > 0) to take the tractive force (its longitudinal "
             "rigid-body mode is free otherwise)");
  if (creepage != 0.0) {
    if (c.text("track.model") != "flexible")
      c.reject("contact.longitudinal_creepage", "a prescribed creepage needs track.model = \"flexible\"");
    if (c.text("solver.start") != "rolling")
      c.reject("contact.longitudinal_creepage", "a prescribed creepage needs solver.start = \"rolling\" (the rolling start "
                                                "solves the torque that holds it)");
  }
  // the shortest roughness wavelength passes the contact at V / lambda: above the output
  // Nyquist frequency the recorded response is aliased
  const auto& type = c.text("excitation.type");
  std::string key;
  if (type == "sinusoid") key = "excitation.sinusoid.wavelength";
  if (type == "random") key = "excitation.random.wavelength_min";
  if (!key.empty()) {
    const double frequency = speed / c.real(key);
    if (frequency > 0.5 * rate)
      c.reject(key, "at wheelset.speed = " + three_digits(speed) + " m/s this wavelength excites " +
                        three_digits(frequency) + " Hz, above half the output.rate = " + three_digits(rate) +
                        " Hz (the response would be aliased): use a longer wavelength or raise output.rate");
  }
}

OutputSizeEstimate estimate_output_size(const CaseParameters& c, const system::SimulationModel& model) {
  std::size_t values = 0;
  for (const auto& ch : model.output_channels()) values += ch.count();
  OutputSizeEstimate e;
  e.records = static_cast<long long>(std::floor(c.real("solver.end_time") * c.real("output.rate") + 1e-9)) + 1;
  e.bytes = double(e.records) * double(values + 1) * 8.0;
  return e;
}

void check_output_space(const CaseParameters& c, const OutputSizeEstimate& size, const std::string& output_path) {
  namespace fs = std::filesystem;
  fs::path dir = fs::path(output_path).parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  const auto space = fs::space(dir, ec);
  if (ec) return;  // a missing directory is reported when the file is created
  if (size.bytes > double(space.available))
    c.reject("output.rate", "the output would take up to " + three_digits(size.bytes / 1e9) + " GB (" +
                                std::to_string(size.records) + " records) but " + dir.string() + " has " +
                                three_digits(double(space.available) / 1e9) +
                                " GB free: lower output.rate or solver.end_time, or write elsewhere (-o)");
}

}  // namespace wtsim::io
