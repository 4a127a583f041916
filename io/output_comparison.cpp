#include "io/output_comparison.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <iterator>
#include <memory>
#include <set>

#include "io/input_error.hpp"
#include "io/netcdf_reader.hpp"
#include "model/spectrum/spectrum.hpp"

namespace wtsim::io {
namespace {

std::string optional_attribute(const NetcdfReader& nc, const std::string& variable, const std::string& name) {
  try {
    return nc.attribute(variable, name);
  } catch (const std::exception&) {
    return "";
  }
}

/// Time-series variables: first dimension "time" (the coordinate itself excluded).
std::vector<std::string> time_series_names(const NetcdfReader& nc) {
  std::vector<std::string> out;
  for (const auto& name : nc.variable_names()) {
    if (name == "time") continue;
    const auto dims = nc.dimension_names(name);
    if (!dims.empty() && dims[0] == "time") out.push_back(name);
  }
  return out;
}

/// One file's variable as columns: values[column][record], with a label per column.
struct SeriesTable {
  std::vector<std::string> dimensions;  ///< trailing dimensions (after time)
  std::vector<std::string> labels;      ///< per column: "wheel=left", "point=3", or "" (scalar series)
  std::vector<std::vector<double>> columns;
  std::string units;
};

SeriesTable read_series(const NetcdfReader& nc, const std::string& name) {
  SeriesTable s;
  const auto dims = nc.dimension_names(name);
  const auto shape = nc.shape(name);
  s.dimensions.assign(dims.begin() + 1, dims.end());
  s.units = optional_attribute(nc, name, "units");
  std::size_t width = 1;
  for (std::size_t d = 1; d < shape.size(); ++d) width *= shape[d];
  // Column labels: a string coordinate names the column (wheel=left); otherwise the index of
  // every trailing dimension (mode=12, or cell=3,strip=4 for higher ranks).
  std::vector<std::string> coordinate;
  if (dims.size() == 2 && nc.has_variable(dims[1])) {
    try {
      coordinate = nc.read_strings(dims[1]);
    } catch (const std::exception&) {
      coordinate.clear();  // a numeric coordinate: label by index
    }
  }
  for (std::size_t c = 0; c < width; ++c) {
    if (dims.size() == 1) {
      s.labels.emplace_back();
    } else if (coordinate.size() == width) {
      s.labels.push_back(dims[1] + "=" + coordinate[c]);
    } else {
      std::string label;
      std::size_t rest = c;
      for (std::size_t d = shape.size() - 1; d >= 1; --d) {
        label = dims[d] + "=" + std::to_string(rest % shape[d]) + (label.empty() ? "" : "," + label);
        rest /= shape[d];
      }
      s.labels.push_back(label);
    }
  }
  const auto data = nc.read(name);
  const std::size_t records = shape[0];
  s.columns.assign(width, std::vector<double>(records));
  for (std::size_t i = 0; i < records; ++i)
    for (std::size_t c = 0; c < width; ++c) s.columns[c][i] = data[i * width + c];
  return s;
}

void check_time(const std::vector<double>& t, const std::string& file) {
  if (t.size() < 2)
    throw InputError(file + ": error: 'time' has " + std::to_string(t.size()) + " records (need at least 2 to compare)");
  for (std::size_t i = 1; i < t.size(); ++i)
    if (!(t[i] > t[i - 1]))
      throw InputError(file + ": error: 'time' is not strictly increasing at record " + std::to_string(i) + " (" +
                       std::to_string(t[i]) + " s after " + std::to_string(t[i - 1]) + " s)");
}

/// Where a fine series is read on the common grid: x(t_k) = (1 − w) x[i] + w x[i+1].
struct InterpolationWeights {
  std::vector<std::size_t> index;
  std::vector<double> weight;
};

InterpolationWeights interpolation_onto(const std::vector<double>& fine_time, const std::vector<double>& grid) {
  InterpolationWeights w;
  w.index.reserve(grid.size());
  w.weight.reserve(grid.size());
  std::size_t i = 0;
  for (double t : grid) {
    while (i + 2 < fine_time.size() && fine_time[i + 1] <= t) ++i;
    const double span = fine_time[i + 1] - fine_time[i];
    w.index.push_back(i);
    w.weight.push_back(std::clamp((t - fine_time[i]) / span, 0.0, 1.0));  // ends clamped within tolerance
  }
  return w;
}

std::vector<double> sample(const std::vector<double>& x, const InterpolationWeights& w) {
  std::vector<double> out(w.index.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    const std::size_t i = w.index[k];
    out[k] = w.weight[k] == 0.0 ? x[i] : (1.0 - w.weight[k]) * x[i] + w.weight[k] * x[i + 1];
  }
  return out;
}

std::vector<double> pick(const std::vector<double>& x, const std::vector<std::size_t>& rows) {
  std::vector<double> out(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) out[k] = x[rows[k]];
  return out;
}

void check_finite(const std::vector<double>& x, const std::vector<double>& t, const std::string& file,
                  const std::string& channel) {
  for (std::size_t k = 0; k < x.size(); ++k)
    if (!std::isfinite(x[k]))
      throw InputError(file + ": error: channel " + channel + " is not finite at t = " + std::to_string(t[k]) +
                       " s (a failed run? cannot compare)");
}

/// Band levels on a uniform grid, or nothing when the overlap is too short or not uniform.
struct BandSetup {
  bool enabled = false;
  double sample_rate = 0.0;
  std::vector<spectrum::Band> bands;
};

BandSetup band_setup(const std::vector<double>& grid, const ComparisonOptions& o) {
  BandSetup s;
  if (grid.size() < 64) return s;
  const double dt = (grid.back() - grid.front()) / double(grid.size() - 1);
  for (std::size_t i = 1; i < grid.size(); ++i)
    if (std::abs(grid[i] - grid[i - 1] - dt) > 1e-6 * dt) return s;  // Welch needs uniform samples
  s.sample_rate = 1.0 / dt;
  const std::size_t segment = std::max<std::size_t>(16, std::bit_floor(grid.size() / 8));
  const double resolution = s.sample_rate / double(segment);
  const double fmin = o.band_fmin > 0.0 ? o.band_fmin : std::max(10.0, 4.0 * resolution);
  const double fmax = o.band_fmax > 0.0 ? o.band_fmax : s.sample_rate / 2.0 / 1.13;  // upper edge below Nyquist
  if (!(fmin < fmax)) return s;
  s.bands = spectrum::standard_bands(spectrum::BandType::third_octave, fmin, fmax);
  s.enabled = !s.bands.empty();
  return s;
}

std::vector<double> band_levels(const std::vector<double>& x, const BandSetup& s) {
  const auto psd = spectrum::welch_psd(x, s.sample_rate);
  const auto power = spectrum::band_powers(psd, s.bands);
  std::vector<double> level(power.size());
  for (std::size_t b = 0; b < power.size(); ++b) level[b] = spectrum::level_db(power[b], 1.0);
  return level;
}

ChannelComparison compare_channel(const std::vector<double>& a, const std::vector<double>& b,
                                  const std::vector<double>& grid, const BandSetup& bands) {
  ChannelComparison c;
  const double n = double(b.size());
  double mean = 0.0;
  for (double v : b) mean += v;
  mean /= n;
  double dyn = 0.0, err2 = 0.0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    dyn += (b[k] - mean) * (b[k] - mean);
    const double e = a[k] - b[k];
    err2 += e * e;
    if (std::abs(e) > c.max_error) {
      c.max_error = std::abs(e);
      c.max_error_time = grid[k];
    }
  }
  c.reference_mean = mean;
  c.reference_dynamic_rms = std::sqrt(dyn / n);
  c.rms_error = std::sqrt(err2 / n);
  if (c.reference_dynamic_rms > 0.0) {
    c.rms_relative = c.rms_error / c.reference_dynamic_rms;
    c.max_relative = c.max_error / c.reference_dynamic_rms;
  }
  if (bands.enabled) {
    const auto la = band_levels(a, bands), lb = band_levels(b, bands);
    for (std::size_t i = 0; i < bands.bands.size(); ++i) {
      BandDifference d;
      d.nominal = bands.bands[i].nominal;
      if (std::isfinite(la[i]) && std::isfinite(lb[i])) d.difference_db = la[i] - lb[i];
      c.bands.push_back(d);
    }
  }
  return c;
}

std::string joined(const std::set<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

/// The variables to compare; throws when the two files do not carry the same channels.
std::vector<std::string> selected_variables(const NetcdfReader& a, const NetcdfReader& b, const std::string& file_a,
                                            const std::string& file_b, const ComparisonOptions& o) {
  const auto names_a = time_series_names(a), names_b = time_series_names(b);
  const std::set<std::string> set_a(names_a.begin(), names_a.end()), set_b(names_b.begin(), names_b.end());
  if (o.variables.empty()) {
    std::set<std::string> only_a, only_b;
    std::set_difference(set_a.begin(), set_a.end(), set_b.begin(), set_b.end(), std::inserter(only_a, only_a.end()));
    std::set_difference(set_b.begin(), set_b.end(), set_a.begin(), set_a.end(), std::inserter(only_b, only_b.end()));
    if (!only_a.empty() || !only_b.empty())
      throw InputError("compare: error: the files have different channels" +
                       (only_a.empty() ? std::string() : "; only in " + file_a + ": " + joined(only_a)) +
                       (only_b.empty() ? std::string() : "; only in " + file_b + ": " + joined(only_b)) +
                       " (select common ones with --vars)");
    if (names_b.empty()) throw InputError(file_b + ": error: no time-series variables to compare");
    return names_b;
  }
  for (const auto& v : o.variables) {
    if (!set_a.count(v))
      throw InputError(file_a + ": error: no time-series variable '" + v + "' (--vars; the file has: " + joined(set_a) + ")");
    if (!set_b.count(v))
      throw InputError(file_b + ": error: no time-series variable '" + v + "' (--vars; the file has: " + joined(set_b) + ")");
  }
  return o.variables;
}

}  // namespace

std::optional<double> ChannelComparison::max_abs_band_difference_db() const {
  std::optional<double> worst;
  for (const auto& b : bands)
    if (b.difference_db && (!worst || std::abs(*b.difference_db) > *worst)) worst = std::abs(*b.difference_db);
  return worst;
}

ComparisonResult compare_outputs(const std::string& file_a, const std::string& file_b, const ComparisonOptions& o) {
  if (o.band_fmin < 0.0 || o.band_fmax < 0.0 || (o.band_fmin > 0.0 && o.band_fmax > 0.0 && o.band_fmin >= o.band_fmax))
    throw InputError("compare: error: --fmin " + std::to_string(o.band_fmin) + " / --fmax " +
                     std::to_string(o.band_fmax) + ": expected 0 <= fmin < fmax (Hz)");
  const auto open = [](const std::string& path) {
    try {
      return std::make_unique<NetcdfReader>(path);
    } catch (const std::exception& e) {  // a missing or unreadable file is an input error
      throw InputError(std::string("compare: error: ") + e.what());
    }
  };
  const auto file_reader_a = open(file_a), file_reader_b = open(file_b);
  const NetcdfReader &a = *file_reader_a, &b = *file_reader_b;
  ComparisonResult r;
  r.file_a = file_a;
  r.file_b = file_b;
  r.run_status_a = optional_attribute(a, "", "run_status");
  r.run_status_b = optional_attribute(b, "", "run_status");
  for (const auto* f : {&a, &b})
    if (!f->has_variable("time")) throw InputError((f == &a ? file_a : file_b) + ": error: no 'time' variable");
  const auto ta = a.read("time"), tb = b.read("time");
  check_time(ta, file_a);
  check_time(tb, file_b);

  // Time alignment: overlap of the two records, common grid = the coarser file's samples in it.
  auto& al = r.alignment;
  al.a_start = ta.front();
  al.a_end = ta.back();
  al.b_start = tb.front();
  al.b_end = tb.back();
  al.a_interval = (al.a_end - al.a_start) / double(ta.size() - 1);
  al.b_interval = (al.b_end - al.b_start) / double(tb.size() - 1);
  al.start_offset = al.a_start - al.b_start;
  al.end_offset = al.a_end - al.b_end;
  al.overlap_start = std::max(al.a_start, al.b_start);
  al.overlap_end = std::min(al.a_end, al.b_end);
  const double tolerance = 1e-9 * std::min(al.a_interval, al.b_interval);  // round-off of written times
  al.same_grid = ta.size() == tb.size();
  for (std::size_t i = 0; al.same_grid && i < ta.size(); ++i) al.same_grid = std::abs(ta[i] - tb[i]) <= tolerance;
  al.grid = al.a_interval > al.b_interval * (1.0 + 1e-9) ? 'A' : 'B';
  const auto& coarse = al.grid == 'A' ? ta : tb;
  const auto& fine = al.grid == 'A' ? tb : ta;
  std::vector<std::size_t> rows;
  std::vector<double> grid;
  for (std::size_t i = 0; i < coarse.size(); ++i)
    if (coarse[i] >= al.overlap_start - tolerance && coarse[i] <= al.overlap_end + tolerance) {
      rows.push_back(i);
      grid.push_back(coarse[i]);
    }
  al.samples = grid.size();
  if (al.samples < 2)
    throw InputError("compare: error: no time overlap: " + file_a + " covers [" + std::to_string(al.a_start) + ", " +
                     std::to_string(al.a_end) + "] s, " + file_b + " covers [" + std::to_string(al.b_start) + ", " +
                     std::to_string(al.b_end) + "] s (need at least 2 common samples)");
  const auto weights = interpolation_onto(fine, grid);
  const auto bands = band_setup(grid, o);

  for (const auto& name : selected_variables(a, b, file_a, file_b, o)) {
    const auto sa = read_series(a, name), sb = read_series(b, name);
    if (sa.dimensions != sb.dimensions || sa.labels != sb.labels)
      throw InputError("compare: error: variable '" + name + "' has different columns in the two files (" +
                       std::to_string(sa.labels.size()) + " in " + file_a + ", " + std::to_string(sb.labels.size()) +
                       " in " + file_b + "; labels or dimensions differ)");
    if (sa.units != sb.units)
      throw InputError("compare: error: variable '" + name + "' has units '" + sa.units + "' in " + file_a + " but '" +
                       sb.units + "' in " + file_b);
    for (std::size_t c = 0; c < sa.columns.size(); ++c) {
      const auto& xa = sa.columns[c];
      const auto& xb = sb.columns[c];
      const auto on_grid_a = al.grid == 'A' ? pick(xa, rows) : sample(xa, weights);
      const auto on_grid_b = al.grid == 'B' ? pick(xb, rows) : sample(xb, weights);
      const std::string channel = sa.labels[c].empty() ? name : name + "[" + sa.labels[c] + "]";
      check_finite(on_grid_a, grid, file_a, channel);
      check_finite(on_grid_b, grid, file_b, channel);
      auto cc = compare_channel(on_grid_a, on_grid_b, grid, bands);
      cc.variable = name;
      cc.label = sa.labels[c];
      cc.units = sa.units;
      r.channels.push_back(std::move(cc));
    }
  }
  return r;
}

}  // namespace wtsim::io
