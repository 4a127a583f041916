// `wtsim spectrum OUT.nc --var NAME [--select wheel=left] [--bands third-octave|octave|narrow]
//  [--fmin F] [--fmax F] [--reference X] [--window hann] [--json] [-o spec.nc]`:
// band levels (IEC 61260 base-10, PSD integrated over exact band edges) or a narrow-band PSD.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "io/output_file.hpp"
#include "io/input_error.hpp"
#include "io/json.hpp"
#include "io/parameter_schema.hpp"
#include "io/netcdf_dataset.hpp"
#include "io/netcdf_reader.hpp"
#include "model/spectrum/spectrum.hpp"
#include "tools/wtsim/commands.hpp"
#include "tools/wtsim/ranged_option.hpp"

namespace wtsim::cli {
namespace {

struct Args {
  std::string file, var, select, bands = "third-octave", window = "hann", output;
  double fmin = 0.0, fmax = 0.0, reference = 0.0;
  std::size_t segment = 0;
  bool json = false, overwrite = false;
};

std::vector<double> select_series(const io::NetcdfReader& nc, const Args& a, std::string& label) {
  if (!nc.has_variable(a.var)) throw io::InputError(a.file + ": error: no variable '" + a.var + "' (--var)");
  const auto dims = nc.dimension_names(a.var);
  if (dims.empty() || dims[0] != "time")
    throw io::InputError(a.file + ": error: variable '" + a.var + "' is not a time series");
  const auto data = nc.read(a.var);
  const auto shape = nc.shape(a.var);
  if (dims.size() == 1) {
    if (!a.select.empty())
      throw io::InputError("--select '" + a.select + "': error: variable '" + a.var + "' has no label dimension");
    return data;
  }
  if (dims.size() != 2) throw io::InputError("--var " + a.var + ": error: only (time) or (time, label) variables");
  std::size_t column = 0;
  const auto labels = nc.read_strings(dims[1]);
  if (!a.select.empty()) {
    const auto eq = a.select.find('=');
    if (eq == std::string::npos || a.select.substr(0, eq) != dims[1])
      throw io::InputError("--select '" + a.select + "': error: expected " + dims[1] + "=LABEL");
    const std::string want = a.select.substr(eq + 1);
    const auto it = std::find(labels.begin(), labels.end(), want);
    if (it == labels.end()) {
      std::string known;
      for (const auto& l : labels) known += (known.empty() ? "" : ", ") + l;
      throw io::InputError("--select '" + a.select + "': error: no " + dims[1] + " '" + want + "' in " + a.file +
                           " (expected one of " + known + ")");
    }
    column = std::size_t(it - labels.begin());
  }
  label = dims[1] + "=" + labels[column];
  std::vector<double> out(shape[0]);
  for (std::size_t i = 0; i < shape[0]; ++i) out[i] = data[i * shape[1] + column];
  return out;
}

/// A run that did not complete holds only the records written before it stopped: say so.
void note_run_status(const io::NetcdfReader& nc, const std::string& file) {
  std::string status;
  try {
    status = nc.attribute("", "run_status");
  } catch (const std::exception&) {
    return;  // not a run output (e.g. a roughness file): nothing to report
  }
  if (status == "completed") return;
  std::cerr << file << ": warning: run_status is '" << status << "'"
            << (status == "running" ? " (the run is still going or was killed)" : "")
            << ": the spectrum covers only the records written so far\n";
}

int run_spectrum(const Args& a) {
  if (!a.output.empty()) io::check_output_path(a.output, a.overwrite, {a.file});
  io::NetcdfReader nc(a.file);
  note_run_status(nc, a.file);
  std::string label;
  const auto x = select_series(nc, a, label);
  const auto t = nc.read("time");
  if (t.size() < 64) throw io::InputError(a.file + ": error: too few records for a spectrum (" + std::to_string(t.size()) + ")");
  const double dt = (t.back() - t.front()) / double(t.size() - 1);
  for (std::size_t i = 1; i < t.size(); ++i)
    if (std::abs(t[i] - t[i - 1] - dt) > 1e-6 * dt) throw io::InputError(a.file + ": error: time is not uniformly sampled");
  const double fs = 1.0 / dt;
  if (a.segment > t.size())
    throw io::InputError("--segment " + std::to_string(a.segment) + ": error: longer than the " +
                         std::to_string(t.size()) + " records of " + a.file);
  if (a.fmax > fs / 2.0)
    throw io::InputError("--fmax " + io::format_value(a.fmax) + ": error: above the Nyquist frequency " +
                         io::format_value(fs / 2.0) + " Hz of " + a.file);
  const std::string units = nc.attribute(a.var, "units");
  const double ref = a.reference > 0.0 ? a.reference : spectrum::default_level_reference(units);
  spectrum::WelchOptions wo;
  wo.segment_length = a.segment;
  wo.window = spectrum::parse_window(a.window);
  const auto psd = spectrum::welch_psd(x, fs, wo);
  const double rms = std::sqrt(psd.total_power());
  const auto range = spectrum::default_band_range(fs, psd.resolution);
  const double fmax = a.fmax > 0.0 ? a.fmax : range.fmax;
  const double fmin = a.fmin > 0.0 ? a.fmin : range.fmin;
  if (!(fmin < fmax))
    throw io::InputError("--fmin " + io::format_value(fmin) + " Hz / --fmax " + io::format_value(fmax) +
                         " Hz: error: need fmin < fmax");
  std::string case_name;
  try {
    case_name = nc.attribute("", "case_name");
  } catch (const std::exception&) {
  }

  if (a.bands == "narrow") {
    if (a.reference > 0.0)
      throw io::InputError("--reference: error: a narrow-band PSD has no dB reference (it is for --bands "
                           "third-octave or octave)");
    std::vector<double> f, d;
    for (std::size_t k = 0; k < psd.frequency.size(); ++k)
      if (psd.frequency[k] >= fmin && psd.frequency[k] <= fmax) {
        f.push_back(psd.frequency[k]);
        d.push_back(psd.density[k]);
      }
    if (!a.output.empty()) {
      io::NetcdfDataset out(a.output, a.overwrite, "wtsim narrow-band spectrum of " + a.var);
      out.set_attribute("source_file", a.file);
      out.set_attribute("case_name", case_name);
      out.set_attribute("variable", a.var + (label.empty() ? "" : " " + label));
      out.add_coordinate("frequency", f, "Hz", "frequency");
      out.add_variable("psd", {"frequency"}, d, units == "1" ? "Hz-1" : "(" + units + ")2 Hz-1",
                       "one-sided power spectral density (Welch, " + a.window + ")");
      out.close();
    }
    if (a.json) {
      io::JsonWriter w(std::cout);
      w.begin_object();
      w.key("variable").value(a.var);
      w.key("units").value(units);
      w.key("rms").value(rms);
      w.key("resolution_hz").value(psd.resolution);
      w.key("frequency").begin_array();
      for (double v : f) w.value(v);
      w.end_array();
      w.key("psd").begin_array();
      for (double v : d) w.value(v);
      w.end_array();
      w.end_object();
      std::cout << "\n";
    } else {
      std::cout << a.var << " " << label << ": rms " << rms << " " << units << ", " << f.size()
                << " PSD lines, resolution " << psd.resolution << " Hz\n";
    }
    return 0;
  }

  const auto type = spectrum::parse_band_type(a.bands);
  const auto bands = spectrum::standard_bands(type, fmin, fmax);
  const auto power = spectrum::band_powers(psd, bands);
  std::vector<double> nominal, centre, lower, upper, level;
  for (std::size_t b = 0; b < bands.size(); ++b) {
    nominal.push_back(bands[b].nominal);
    centre.push_back(bands[b].centre);
    lower.push_back(bands[b].lower);
    upper.push_back(bands[b].upper);
    level.push_back(spectrum::level_db(power[b], ref));
  }
  const std::string ref_text = "dB re " + io::format_value(ref) + " " + units;
  if (!a.output.empty()) {
    io::NetcdfDataset out(a.output, a.overwrite, "wtsim " + a.bands + " band spectrum of " + a.var);
    out.set_attribute("source_file", a.file);
    out.set_attribute("case_name", case_name);
    out.set_attribute("variable", a.var + (label.empty() ? "" : " " + label));
    out.set_attribute("reference", ref);
    out.set_attribute("method", "Welch PSD (" + a.window + ", 50 % overlap) integrated over exact IEC 61260 band edges");
    out.add_coordinate("band", centre, "Hz", "exact band centre frequency");
    out.add_variable("nominal_frequency", {"band"}, nominal, "Hz", "nominal band centre frequency");
    out.add_variable("band_lower", {"band"}, lower, "Hz", "lower band edge");
    out.add_variable("band_upper", {"band"}, upper, "Hz", "upper band edge");
    out.add_variable("level", {"band"}, level, "dB", "band level, " + ref_text);
    out.add_variable("power", {"band"}, power, units == "1" ? "1" : "(" + units + ")2", "band power (mean square)");
    out.close();
  }
  if (a.json) {
    io::JsonWriter w(std::cout);
    w.begin_object();
    w.key("variable").value(a.var);
    w.key("select").value(label);
    w.key("units").value(units);
    w.key("reference").value(ref);
    w.key("level_reference").value(ref_text);
    w.key("rms").value(rms);
    w.key("sample_rate").value(fs);
    w.key("bands").begin_array();
    for (std::size_t b = 0; b < bands.size(); ++b) {
      w.begin_object();
      w.key("nominal").value(nominal[b]);
      w.key("centre").value(centre[b]);
      w.key("lower").value(lower[b]);
      w.key("upper").value(upper[b]);
      w.key("level_db").value(level[b]);
      w.key("power").value(power[b]);
      w.end_object();
    }
    w.end_array();
    w.end_object();
    std::cout << "\n";
    return 0;
  }
  std::cout << a.var << (label.empty() ? "" : " [" + label + "]") << ": " << a.bands << " bands, " << ref_text
            << ", rms " << rms << " " << units << " (fs " << fs << " Hz, " << psd.segments << " segments)\n";
  for (std::size_t b = 0; b < bands.size(); ++b)
    std::printf("  %8g Hz  %8.2f dB\n", nominal[b], level[b]);
  return 0;
}

}  // namespace

Command add_spectrum_command(CLI::App& app) {
  auto* sub = app.add_subcommand("spectrum", "Band levels (1/3-octave, octave) or narrow-band PSD of an output variable");
  auto a = std::make_shared<Args>();
  sub->add_option("FILE", a->file, "wtsim output NetCDF file")->required();
  sub->add_option("--var", a->var, "Variable name, e.g. normal_contact_force")->required();
  sub->add_option("--select", a->select, "For labelled variables: DIM=LABEL, e.g. wheel=left");
  sub->add_option("--bands", a->bands, "third-octave, octave or narrow")
      ->check(CLI::IsMember({"third-octave", "octave", "narrow"}))
      ->capture_default_str();
  add_ranged_option(sub, "--fmin", a->fmin, "Lowest band (nominal centre), Hz (default max(10 Hz, 4 PSD lines))");
  add_ranged_option(sub, "--fmax", a->fmax, "Highest band (nominal centre), Hz (default below Nyquist)");
  add_ranged_option(sub, "--reference", a->reference,
                  "dB reference in the variable's unit (default: 1 N, 1e-9 m/s, 1e-6 m, 1e-6 m/s2, else 1)");
  sub->add_option("--window", a->window, "hann or rectangular")
      ->check(CLI::IsMember({"hann", "rectangular"}))
      ->capture_default_str();
  add_ranged_option(sub, "--segment", a->segment, "Welch segment length, samples (default: largest power of 2 <= n/8)");
  sub->add_flag("--json", a->json, "Print one JSON object");
  sub->add_option("-o,--output", a->output, "Write the spectrum to this NetCDF file");
  sub->add_flag("--overwrite", a->overwrite, "Replace an existing output file");
  return {sub, [a] { return run_spectrum(*a); }};
}

}  // namespace wtsim::cli
