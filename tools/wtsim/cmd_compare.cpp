// `wtsim compare A.nc B.nc [--vars V1,V2] [--json] [--fmin F] [--fmax F] [--bands]`: error of run A
// against the reference run B per channel (io/output_comparison.hpp): rms and max of A − B
// relative to B's dynamic rms, 1/3-octave band level differences, time alignment.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "io/json.hpp"
#include "io/output_comparison.hpp"
#include "tools/wtsim/commands.hpp"

namespace wtsim::cli {
namespace {

struct Args {
  std::string file_a, file_b;
  io::ComparisonOptions options;
  bool json = false, show_bands = false;
};

void optional_value(io::JsonWriter& w, const std::optional<double>& v) {
  if (v)
    w.value(*v);
  else
    w.null();
}

void write_json(const io::ComparisonResult& r) {
  io::JsonWriter w(std::cout);
  const auto& al = r.alignment;
  w.begin_object();
  w.key("file_a").value(r.file_a);
  w.key("file_b").value(r.file_b);
  w.key("run_status_a").value(r.run_status_a);
  w.key("run_status_b").value(r.run_status_b);
  w.key("alignment").begin_object();
  w.key("a_start").value(al.a_start);
  w.key("a_end").value(al.a_end);
  w.key("b_start").value(al.b_start);
  w.key("b_end").value(al.b_end);
  w.key("a_interval").value(al.a_interval);
  w.key("b_interval").value(al.b_interval);
  w.key("overlap_start").value(al.overlap_start);
  w.key("overlap_end").value(al.overlap_end);
  w.key("start_offset").value(al.start_offset);
  w.key("end_offset").value(al.end_offset);
  w.key("samples").value(al.samples);
  w.key("grid").value(std::string(1, al.grid));
  w.key("same_grid").value(al.same_grid);
  w.end_object();
  std::optional<double> worst_rms, worst_max;
  w.key("channels").begin_array();
  for (const auto& c : r.channels) {
    w.begin_object();
    w.key("channel").value(c.name());
    w.key("variable").value(c.variable);
    w.key("label").value(c.label);
    w.key("units").value(c.units);
    w.key("reference_mean").value(c.reference_mean);
    w.key("reference_dynamic_rms").value(c.reference_dynamic_rms);
    w.key("rms_error").value(c.rms_error);
    w.key("max_error").value(c.max_error);
    w.key("max_error_time").value(c.max_error_time);
    w.key("rms_relative");
    optional_value(w, c.rms_relative);
    w.key("max_relative");
    optional_value(w, c.max_relative);
    w.key("max_abs_band_difference_db");
    optional_value(w, c.max_abs_band_difference_db());
    w.key("bands").begin_array();
    for (const auto& b : c.bands) {
      w.begin_object();
      w.key("nominal").value(b.nominal);
      w.key("difference_db");
      optional_value(w, b.difference_db);
      w.end_object();
    }
    w.end_array();
    w.end_object();
    if (c.rms_relative && (!worst_rms || *c.rms_relative > *worst_rms)) worst_rms = c.rms_relative;
    if (c.max_relative && (!worst_max || *c.max_relative > *worst_max)) worst_max = c.max_relative;
  }
  w.end_array();
  w.key("max_rms_relative");
  optional_value(w, worst_rms);
  w.key("max_max_relative");
  optional_value(w, worst_max);
  w.end_object();
  std::cout << "\n";
}

std::string text(const std::optional<double>& v, const char* format) {
  if (!v) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, format, *v);
  return buf;
}

void write_table(const io::ComparisonResult& r, bool show_bands) {
  const auto& al = r.alignment;
  std::printf("A = %s\nB = %s (reference)\n", r.file_a.c_str(), r.file_b.c_str());
  std::printf("overlap [%.9g, %.9g] s, %zu samples on %s's grid (interval A %.6g s, B %.6g s%s); "
              "A starts %+.3g s, ends %+.3g s relative to B\n",
              al.overlap_start, al.overlap_end, al.samples, al.grid == 'A' ? "A" : "B", al.a_interval, al.b_interval,
              al.same_grid ? ", same sample times" : "", al.start_offset, al.end_offset);
  std::printf("errors of A - B; relative = divided by B's dynamic rms (rms about its mean)\n");
  std::printf("%-44s %-8s %12s %12s %12s %10s\n", "channel", "units", "B dyn. rms", "rms rel.", "max rel.",
              "max|dL| dB");
  for (const auto& c : r.channels)
    std::printf("%-44s %-8s %12.5g %12s %12s %10s\n", c.name().c_str(), c.units.c_str(), c.reference_dynamic_rms,
                text(c.rms_relative, "%.3e").c_str(), text(c.max_relative, "%.3e").c_str(),
                text(c.max_abs_band_difference_db(), "%.3f").c_str());
  if (!show_bands) return;
  for (const auto& c : r.channels) {
    std::printf("%s: 1/3-octave level difference L_A - L_B (dB)\n", c.name().c_str());
    for (const auto& b : c.bands) std::printf("  %8g Hz  %s\n", b.nominal, text(b.difference_db, "%+.3f").c_str());
  }
}

int run_compare(const Args& a) {
  const auto r = io::compare_outputs(a.file_a, a.file_b, a.options);
  for (const auto& [file, status] : {std::pair{r.file_a, r.run_status_a}, std::pair{r.file_b, r.run_status_b}})
    if (!status.empty() && status != "completed")
      std::cerr << "wtsim compare: warning: " << file << " has run_status '" << status << "'\n";
  if (a.json)
    write_json(r);
  else
    write_table(r, a.show_bands);
  return 0;
}

}  // namespace

Command add_compare_command(CLI::App& app) {
  auto* sub = app.add_subcommand("compare", "Error of run A against reference run B, per output channel");
  auto a = std::make_shared<Args>();
  sub->add_option("A", a->file_a, "wtsim output NetCDF file under test")->required();
  sub->add_option("B", a->file_b, "reference wtsim output NetCDF file")->required();
  sub->add_option("--vars", a->options.variables,
                  "Variables to compare (comma-separated or repeated; default: all time series, which must match)")
      ->delimiter(',');
  sub->add_flag("--json", a->json, "Print one JSON object");
  sub->add_flag("--bands", a->show_bands, "Print every 1/3-octave band difference in the table");
  sub->add_option("--fmin", a->options.band_fmin, "Lowest band centre, Hz (default max(10 Hz, 4 PSD lines))");
  sub->add_option("--fmax", a->options.band_fmax, "Highest band centre, Hz (default below Nyquist)");
  return {sub, [a] { return run_compare(*a); }};
}

}  // namespace wtsim::cli
