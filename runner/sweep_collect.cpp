#include "runner/sweep_collect.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>

#include "io/input_error.hpp"
#include "io/netcdf_dataset.hpp"
#include "io/netcdf_reader.hpp"
#include "model/spectrum/spectrum.hpp"
#include "runner/member_output.hpp"

namespace wtsim::runner {
namespace fs = std::filesystem;
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// A time-series variable of the member files: (time) or (time, wheel).
struct Channel {
  std::string name, units, long_name;
  std::size_t width = 1;  ///< 1, or the number of wheels
  bool per_wheel = false;
  bool bands = false;     ///< a main channel: 1/3-octave band levels too
  std::vector<double> min, max, rms;  ///< [member][wheel]
  std::vector<double> level;          ///< [member][wheel][band], dB
  std::vector<double> series;         ///< [member][time][wheel], with --time-series
};

/// Contact forces and rail vibration: the channels whose spectra a sweep usually compares.
bool is_main_channel(const std::string& name) {
  return name == "normal_contact_force" || name == "vertical_force" || name == "lateral_force" ||
         name.rfind("rail_normal_velocity_", 0) == 0;
}

/// The summarised channels of a member file (skipping time itself, the trivial wheel position
/// and channels with other label dimensions such as modal amplitudes).
std::vector<Channel> channels_of(const io::NetcdfReader& nc, std::vector<std::string>& wheel_labels) {
  std::vector<Channel> out;
  for (const auto& name : nc.variable_names()) {
    if (name == "time" || name == "wheel_position") continue;
    const auto dims = nc.dimension_names(name);
    if (dims.empty() || dims[0] != "time") continue;
    if (dims.size() > 2 || (dims.size() == 2 && dims[1] != "wheel")) continue;
    Channel c;
    c.name = name;
    c.units = nc.attribute(name, "units");
    c.long_name = nc.attribute(name, "long_name");
    c.per_wheel = dims.size() == 2;
    if (c.per_wheel) {
      wheel_labels = nc.read_strings("wheel");
      c.width = wheel_labels.size();
    }
    c.bands = is_main_channel(name);
    out.push_back(std::move(c));
  }
  return out;
}

std::string text_of(const io::ParameterValue& v) {
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  if (const auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  return io::format_value(v);
}

double number_of(const io::ParameterValue& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* i = std::get_if<long long>(&v)) return double(*i);
  return nan;
}

bool is_numeric(const SweepAxis& a) {
  return !a.values.empty() && (std::holds_alternative<double>(a.values[0]) || std::holds_alternative<long long>(a.values[0]));
}

/// An axis as a coordinate: numeric values with the key's unit, or labels.
void add_axis_coordinate(io::NetcdfDataset& out, const SweepAxis& axis, const std::string& dimension) {
  const auto* spec = io::find_parameter(axis.key);
  const std::string long_name = axis.key + ": " + (spec ? spec->description : std::string());
  if (is_numeric(axis)) {
    std::vector<double> v;
    for (const auto& x : axis.values) v.push_back(number_of(x));
    if (dimension == axis.name)
      out.add_coordinate(axis.name, v, spec ? spec->unit : "1", long_name);
    else
      out.add_variable(axis.name, {dimension}, v, spec ? spec->unit : "1", long_name);
  } else {
    std::vector<std::string> v;
    for (const auto& x : axis.values) v.push_back(text_of(x));
    if (dimension == axis.name)
      out.add_labels(axis.name, v, long_name);
    else
      out.add_string_variable(axis.name, {dimension}, v, long_name);
  }
}

}  // namespace

long count_events(const std::string& event_counts, const std::string& event, const std::string& prefix) {
  long total = 0;
  std::size_t start = 0;
  while (start < event_counts.size()) {
    const std::size_t end = std::min(event_counts.find("; ", start), event_counts.size());
    const std::string item = event_counts.substr(start, end - start);
    const std::size_t colon = item.rfind(": ");
    if (colon != std::string::npos) {
      const std::string name = item.substr(0, colon);
      if (name.find(event) != std::string::npos && name.rfind(prefix, 0) == 0) {
        try {
          total += std::stol(item.substr(colon + 2));
        } catch (const std::exception&) {
        }
      }
    }
    start = end + 2;
  }
  return total;
}

CollectReport collect_sweep(const SweepManifest& m, const std::string& output_path, const CollectOptions& options) {
  const fs::path parent = fs::absolute(output_path).parent_path();
  if (!fs::is_directory(parent) || ::access(parent.c_str(), W_OK) != 0)
    throw io::InputError(output_path + ": error: cannot write the collected file: directory " + parent.string() +
                         " does not exist or is not writable");
  if (!options.overwrite && fs::exists(output_path))
    throw io::InputError(output_path + ": error: output file exists (use --overwrite to replace it)");
  const std::size_t n = m.members.size();
  CollectReport report;
  report.members = n;

  // one pass, each file opened once; the first complete member defines channels, time axis and bands
  std::vector<MemberOutputState> states(n);
  std::size_t reference = n;
  std::vector<Channel> channels;
  std::vector<std::string> wheels;
  std::vector<double> time;
  std::vector<spectrum::Band> bands;
  std::vector<double> run_time(n, nan), records(n, 0.0), contact_loss;
  std::vector<std::string> status(n);
  std::size_t nw = 1;
  bool series = options.time_series;
  const auto set_up = [&](const io::NetcdfReader& nc, std::size_t i) {
    reference = i;
    channels = channels_of(nc, wheels);
    time = nc.read("time");
    const double sample_rate = time.size() >= 2 ? double(time.size() - 1) / (time.back() - time.front()) : 0.0;
    if (time.size() >= 64) {
      const auto psd = spectrum::welch_psd(std::vector<double>(time.size(), 0.0), sample_rate);
      const auto range = spectrum::default_band_range(sample_rate, psd.resolution);
      bands = spectrum::standard_bands(spectrum::BandType::third_octave, range.fmin, range.fmax);
    } else {
      report.notes.push_back("fewer than 64 records per member: no band levels");
    }
    for (auto& c : channels) {
      c.min.assign(n * c.width, nan);
      c.max.assign(n * c.width, nan);
      c.rms.assign(n * c.width, nan);
      if (c.bands) c.level.assign(n * c.width * bands.size(), nan);
    }
    nw = std::max<std::size_t>(wheels.size(), 1);
    contact_loss.assign(n * nw, nan);
  };

  for (std::size_t i = 0; i < n; ++i) {
    std::unique_ptr<io::NetcdfReader> reader;
    states[i] = inspect_member_output(m.members[i].output_path, m.members[i].case_sha256, &reader);
    status[i] = states[i].run_status;
    if (states[i].exists && states[i].wall_time > 0.0) run_time[i] = states[i].wall_time;
    if (!states[i].complete) {
      report.incomplete.emplace_back(i, states[i].run_status);
      continue;
    }
    ++report.complete;
    const io::NetcdfReader& nc = *reader;
    if (reference == n) set_up(nc, i);
    const auto t = nc.read("time");
    records[i] = double(t.size());
    const bool same_time = t.size() == time.size() && std::equal(t.begin(), t.end(), time.begin(), [](double a, double b) {
                             return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
                           });
    if (series && !same_time) {
      series = false;
      report.notes.push_back("member " + std::to_string(i) + " has another time axis than member " +
                             std::to_string(reference) + ": full time series not written");
    }
    const double fs = t.size() >= 2 ? double(t.size() - 1) / (t.back() - t.front()) : 0.0;
    for (auto& c : channels) {
      if (!nc.has_variable(c.name)) continue;
      const auto data = nc.read(c.name);
      if (data.size() != t.size() * c.width) continue;
      const std::size_t nt = t.size();
      for (std::size_t w = 0; w < c.width; ++w) {
        double lo = HUGE_VAL, hi = -HUGE_VAL, sq = 0.0;
        std::vector<double> x(nt);
        for (std::size_t k = 0; k < nt; ++k) {
          x[k] = data[k * c.width + w];
          lo = std::min(lo, x[k]);
          hi = std::max(hi, x[k]);
          sq += x[k] * x[k];
        }
        c.min[i * c.width + w] = lo;
        c.max[i * c.width + w] = hi;
        c.rms[i * c.width + w] = std::sqrt(sq / double(std::max<std::size_t>(nt, 1)));
        if (c.bands && !bands.empty() && nt >= 64) {
          const auto psd = spectrum::welch_psd(x, fs);
          const auto power = spectrum::band_powers(psd, bands);
          const double ref = spectrum::default_level_reference(c.units);
          for (std::size_t b = 0; b < bands.size(); ++b)
            if (bands[b].upper < fs / 2.0)  // a member sampled more slowly has no level there
              c.level[(i * c.width + w) * bands.size() + b] = spectrum::level_db(power[b], ref);
        }
      }
    }
    std::string events;
    try {
      events = nc.attribute("", "event_counts");
    } catch (const std::exception&) {
    }
    for (std::size_t w = 0; w < nw; ++w)
      contact_loss[i * nw + w] =
          double(count_events(events, "contact loss", wheels.empty() ? "" : wheels[w] + " wheel"));
  }
  if (reference == n) {
    series = false;
    contact_loss.assign(n, nan);
  }
  if (series) {  // second pass: the full time series (only once all members are known to fit)
    for (auto& c : channels) c.series.assign(n * time.size() * c.width, nan);
    for (std::size_t i = 0; i < n; ++i) {
      if (!states[i].complete) continue;
      const io::NetcdfReader nc(m.members[i].output_path);
      for (auto& c : channels) {
        if (!nc.has_variable(c.name)) continue;
        const auto data = nc.read(c.name);
        if (data.size() == time.size() * c.width)
          std::copy(data.begin(), data.end(), c.series.begin() + std::ptrdiff_t(i * time.size() * c.width));
      }
    }
  }

  // ---- write ----
  io::NetcdfDataset out(output_path, options.overwrite, "wtsim sweep " + m.name + ": summaries of " + std::to_string(n) + " members");
  out.set_attribute("sweep_name", m.name);
  out.set_attribute("sweep_file", m.sweep_file);
  out.set_attribute("sweep_sha256", m.sweep_sha256);
  out.set_attribute("base_case", m.base_path);
  out.set_attribute("sweep_mode", m.mode);
  out.set_attribute("members", double(n));
  out.set_attribute("members_complete", double(report.complete));
  std::vector<std::string> study;  // dimensions of the per-member summaries
  std::string coordinates;         // non-index coordinates on them (CF `coordinates`)
  if (m.mode == "zip" && !m.axes.empty()) {
    study.push_back(m.axes.front().name);
    for (const auto& a : m.axes) {
      add_axis_coordinate(out, a, study.front());
      if (a.name == study.front()) continue;
      if (!coordinates.empty()) coordinates += ' ';
      coordinates += a.name;
    }
  } else {
    for (const auto& a : m.axes) {
      study.push_back(a.name);
      add_axis_coordinate(out, a, a.name);
    }
  }
  if (m.seeds > 0) {
    std::vector<double> r, seed;
    for (long long k = 0; k < m.seeds; ++k) r.push_back(double(k)), seed.push_back(double(m.seed_start + k));
    out.add_coordinate("realization", r, "1", "realisation of the random roughness (index)");
    out.add_variable("seed", {"realization"}, seed, "1", "excitation.random.seed of the realisation");
    study.push_back("realization");
    coordinates += coordinates.empty() ? "seed" : " seed";
  }
  const auto with = [&](std::vector<std::string> tail) {
    std::vector<std::string> d = study;
    d.insert(d.end(), tail.begin(), tail.end());
    return d;
  };
  const auto add = [&](const std::string& name, const std::vector<std::string>& dims, const std::vector<double>& data,
                       const std::string& units, const std::string& long_name) {
    out.add_variable(name, dims, data, units, long_name);
    if (!coordinates.empty()) out.set_variable_attribute(name, "coordinates", coordinates);
  };
  if (!wheels.empty()) out.add_labels("wheel", wheels, "wheel (left = +Y)");
  if (!bands.empty()) {
    std::vector<double> nominal, centre, lower, upper;
    for (const auto& b : bands) {
      nominal.push_back(b.nominal);
      centre.push_back(b.centre);
      lower.push_back(b.lower);
      upper.push_back(b.upper);
    }
    out.add_coordinate("band", nominal, "Hz", "nominal 1/3-octave band centre (IEC 61260-1 base 10)");
    out.add_variable("band_centre", {"band"}, centre, "Hz", "exact band centre frequency");
    out.add_variable("band_lower", {"band"}, lower, "Hz", "lower band edge");
    out.add_variable("band_upper", {"band"}, upper, "Hz", "upper band edge");
  }
  std::vector<double> member_index(n);
  for (std::size_t i = 0; i < n; ++i) member_index[i] = double(i);
  add("member", study, member_index, "1", "member index (manifest order, the case coordinate)");
  out.add_string_variable("status", study, status, "member status: completed | missing | running | interrupted | failed: …");
  if (!coordinates.empty()) out.set_variable_attribute("status", "coordinates", coordinates);
  add("run_time", study, run_time, "s", "wall-clock time of the member's run");
  add("records", study, records, "1", "output records of the member");
  add("contact_loss_count", wheels.empty() ? study : with({"wheel"}), contact_loss, "1",
      "number of contact losses (approach falling through zero), run-in excluded");
  for (const auto& c : channels) {
    const auto dims = c.per_wheel ? with({"wheel"}) : study;
    add(c.name + "_min", dims, c.min, c.units, "minimum of " + c.long_name);
    add(c.name + "_max", dims, c.max, c.units, "maximum of " + c.long_name);
    add(c.name + "_rms", dims, c.rms, c.units, "rms of " + c.long_name);
    if (c.bands && !bands.empty()) {
      const double ref = spectrum::default_level_reference(c.units);
      add(c.name + "_band_level", c.per_wheel ? with({"wheel", "band"}) : with({"band"}), c.level, "dB",
          "1/3-octave band level of " + c.long_name + ", dB re " + io::format_value(ref) + " " + c.units +
              " (Welch PSD, Hann, integrated over exact band edges)");
    }
  }
  if (series) {
    out.add_coordinate("time", time, "s", "time");
    for (const auto& c : channels)
      add(c.name, c.per_wheel ? with({"time", "wheel"}) : with({"time"}), c.series, c.units, c.long_name);
  }

  // the flat member list: one row per run; the swept values (case_<axis>, case_seed,
  // case_realization) are coordinates on `case`, named in the `coordinates` attribute of the
  // case variables (CF), so xarray lists them under Coordinates and
  // ds.sel(<axis>=ds.case_<axis>, …, realization=ds.case_realization) maps every study variable
  // onto `case` (docs/sweeps.md)
  out.add_coordinate("case", member_index, "1", "sweep member index (manifest order)");
  std::string case_coordinates;
  for (std::size_t k = 0; k < m.axes.size(); ++k) {
    const auto& a = m.axes[k];
    const auto* spec = io::find_parameter(a.key);
    if (is_numeric(a)) {
      std::vector<double> v;
      for (const auto& mem : m.members) v.push_back(number_of(mem.values[k]));
      out.add_variable("case_" + a.name, {"case"}, v, spec ? spec->unit : "1", a.key + " of the member");
    } else {
      std::vector<std::string> v;
      for (const auto& mem : m.members) v.push_back(text_of(mem.values[k]));
      out.add_string_variable("case_" + a.name, {"case"}, v, a.key + " of the member");
    }
    case_coordinates += (case_coordinates.empty() ? "case_" : " case_") + a.name;
  }
  if (m.seeds > 0) {
    std::vector<double> seed, realization;
    for (const auto& mem : m.members) seed.push_back(double(mem.seed)), realization.push_back(double(mem.realization));
    out.add_variable("case_seed", {"case"}, seed, "1", "excitation.random.seed of the member");
    out.add_variable("case_realization", {"case"}, realization, "1", "realization (index) of the member");
    case_coordinates += case_coordinates.empty() ? "case_seed case_realization" : " case_seed case_realization";
  }
  std::vector<std::string> files, hashes;
  for (const auto& mem : m.members) files.push_back(mem.output_path), hashes.push_back(mem.case_sha256);
  out.add_string_variable("case_file", {"case"}, files, "member output file");
  out.add_string_variable("case_sha256", {"case"}, hashes, "sha256 of the member's resolved case");
  out.add_string_variable("case_status", {"case"}, status, "member status");
  out.add_variable("case_run_time", {"case"}, run_time, "s", "wall-clock time of the member's run");
  if (!case_coordinates.empty())
    for (const char* v : {"case_file", "case_sha256", "case_status", "case_run_time"})
      out.set_variable_attribute(v, "coordinates", case_coordinates);
  out.close();
  return report;
}

}  // namespace wtsim::runner
