// `wtsim receptance CASE.toml [--point head|web|foot] [--direction vertical|lateral]
//  [--f MIN:MAX:N] [--position mid-span|above-sleeper] [--json] [-o FILE.nc]`: point receptance
// of the stationary supported track (V = 0) from the modal model, transfer receptances along
// the rail and the EN 15461 decay rates compared with the ISO 3095 lower limits.
#include <cmath>
#include <complex>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "io/input_error.hpp"
#include "io/json.hpp"
#include "io/netcdf_dataset.hpp"
#include "io/rail_section_factory.hpp"
#include "io/support_factory.hpp"
#include "model/system/receptance.hpp"
#include "tools/wtsim/case_options.hpp"
#include "tools/wtsim/commands.hpp"

namespace wtsim::cli {
namespace {

struct Args {
  CaseOptions c;
  std::string point = "head", direction = "vertical", range = "20:6000:300", position = "mid-span", output, cache_dir;
  bool json = false, overwrite = false, no_cache = false;
};

/// Section points of the paper's Fig. 15 on a UIC60-like section (rail frame, crown at z = 0),
/// just inside the surface: railhead crown / head side, web surface, foot top.
system::ReceptancePoint section_point(const std::string& point, const std::string& direction) {
  const auto dir = direction == "lateral" ? system::ReceptanceDirection::lateral : system::ReceptanceDirection::vertical;
  if (point == "head") return dir == system::ReceptanceDirection::vertical ? system::ReceptancePoint{0.0, -0.001, dir}
                                                                          : system::ReceptancePoint{0.0355, -0.02, dir};
  if (point == "web") return {0.0075, -0.09, dir};
  return {0.05, -0.165, dir};
}

std::vector<double> log_frequencies(const std::string& text) {
  std::stringstream ss(text);
  double lo = 0, hi = 0;
  long n = 0;
  char c1 = 0, c2 = 0;
  if (!(ss >> lo >> c1 >> hi >> c2 >> n) || c1 != ':' || c2 != ':' || !(lo > 0) || !(hi > lo) || n < 2 || n > 100000)
    throw io::InputError("--f '" + text + "': error: expected MIN:MAX:N with 0 < MIN < MAX (Hz) and N >= 2");
  std::vector<double> f(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) f[std::size_t(i)] = lo * std::pow(hi / lo, double(i) / double(n - 1));
  return f;
}

int run_receptance(const Args& a) {
  const auto freqs = log_frequencies(a.range);  // before the (slow) modal basis
  const auto c = a.c.load();
  if (c.text("track.support") != "discrete")
    c.reject("track.support", "wtsim receptance computes the discretely supported track (set track.support = \"discrete\")");
  io::ModalCacheOptions cache{!a.no_cache, a.cache_dir};
  const auto rail = io::rail_basis(c, cache);
  const auto params = io::support_parameters(c);
  const auto variations = io::sleeper_variations(c, rail.basis->window().bays);
  if (!variations.uniform())
    throw io::InputError("wtsim receptance: the frequency-domain solution is for uniform track; remove "
                         "track.hanging_sleeper / track.sleeper_variations_file");
  const double d = c.real("track.sleeper_spacing");
  const system::TrackReceptance track(rail.basis, params, 0.0);
  const auto pt = section_point(a.point, a.direction);
  const double x0 = a.position == "mid-span" ? 0.5 * d : 0.0;
  const auto point = track.compute(freqs, x0, pt, {x0}, pt);
  // decay rates at the railhead, vertical and lateral, from transfer receptances (EN 15461)
  std::vector<double> bands;
  for (double fc : {100.0, 125.0, 160.0, 200.0, 250.0, 315.0, 400.0, 500.0, 630.0, 800.0, 1000.0, 1250.0, 1600.0, 2000.0,
                    2500.0, 3150.0, 4000.0, 5000.0})
    if (fc <= rail.basis->options().f_max / 1.3) bands.push_back(fc);
  const auto distances = system::en15461_distances(d, 0.45 * rail.basis->window().length);
  const auto dr_v = system::decay_rate(track, x0, section_point("head", "vertical"), bands, distances);
  const auto dr_l = system::decay_rate(track, x0, section_point("head", "lateral"), bands, distances);

  std::vector<double> mag, phase, re, im;
  for (const auto& v : point.values) {
    mag.push_back(std::abs(v));
    phase.push_back(std::arg(v));
    re.push_back(v.real());
    im.push_back(v.imag());
  }
  if (!a.output.empty()) {
    io::NetcdfDataset nc(a.output, a.overwrite, "wtsim track receptance (V = 0)");
    nc.set_attribute("point", a.point);
    nc.set_attribute("direction", a.direction);
    nc.set_attribute("position", a.position);
    nc.set_attribute("section", rail.basis->section().description());
    nc.set_attribute("case_toml", c.canonical_toml());
    nc.add_coordinate("frequency", freqs, "Hz", "frequency");
    nc.add_variable("receptance_magnitude", {"frequency"}, mag, "m N-1", "point receptance magnitude");
    nc.add_variable("receptance_phase", {"frequency"}, phase, "rad", "point receptance phase");
    nc.add_variable("receptance_real", {"frequency"}, re, "m N-1", "point receptance, real part");
    nc.add_variable("receptance_imag", {"frequency"}, im, "m N-1", "point receptance, imaginary part");
    nc.add_coordinate("band", dr_v.band_centre, "Hz", "one-third-octave band centre");
    nc.add_variable("decay_rate_vertical", {"band"}, dr_v.decay_rate, "dB m-1", "vertical track decay rate (EN 15461)");
    nc.add_variable("decay_rate_lateral", {"band"}, dr_l.decay_rate, "dB m-1", "lateral track decay rate (EN 15461)");
    nc.add_variable("iso3095_limit_vertical", {"band"}, dr_v.iso3095_limit, "dB m-1", "ISO 3095 lower limit, vertical");
    nc.add_variable("iso3095_limit_lateral", {"band"}, dr_l.iso3095_limit, "dB m-1", "ISO 3095 lower limit, lateral");
    nc.close();
  }
  // the largest peak of the point receptance above 300 Hz (the pinned-pinned region)
  std::size_t peak = 0;
  for (std::size_t i = 0; i < freqs.size(); ++i)
    if (freqs[i] > 300.0 && (peak == 0 || mag[i] > mag[peak])) peak = i;
  if (a.json) {
    io::JsonWriter w(std::cout);
    w.begin_object();
    w.key("point").value(a.point);
    w.key("direction").value(a.direction);
    w.key("position").value(a.position);
    w.key("modes").value(rail.basis->mode_count());
    w.key("peak_frequency_above_300hz").value(freqs[peak]);
    w.key("frequency").begin_array();
    for (double v : freqs) w.value(v);
    w.end_array();
    w.key("magnitude").begin_array();
    for (double v : mag) w.value(v);
    w.end_array();
    w.key("phase").begin_array();
    for (double v : phase) w.value(v);
    w.end_array();
    w.key("decay_bands").begin_array();
    for (double v : dr_v.band_centre) w.value(v);
    w.end_array();
    w.key("decay_rate_vertical").begin_array();
    for (double v : dr_v.decay_rate) w.value(v);
    w.end_array();
    w.key("decay_rate_lateral").begin_array();
    for (double v : dr_l.decay_rate) w.value(v);
    w.end_array();
    w.end_object();
    std::cout << "\n";
    return 0;
  }
  std::cout << "track receptance (V = 0): " << a.point << " " << a.direction << " at " << a.position << ", "
            << rail.basis->mode_count() << " rail modes, " << track.class_count() << " harmonic classes\n"
            << "  largest peak above 300 Hz: " << freqs[peak] << " Hz, " << mag[peak] << " m/N\n"
            << "  band [Hz]  DR vertical  (ISO min)  DR lateral  (ISO min)  [dB/m]\n";
  for (std::size_t b = 0; b < dr_v.band_centre.size(); ++b)
    std::printf("  %8g  %11.2f  %9.2f  %10.2f  %9.2f\n", dr_v.band_centre[b], dr_v.decay_rate[b], dr_v.iso3095_limit[b],
                dr_l.decay_rate[b], dr_l.iso3095_limit[b]);
  if (!a.output.empty()) std::cout << "  written to " << a.output << "\n";
  return 0;
}

}  // namespace

Command add_receptance_command(CLI::App& app) {
  auto* sub = app.add_subcommand("receptance", "Receptance and decay rates of the stationary supported track (modal)");
  auto a = std::make_shared<Args>();
  a->c.add_to(sub, false);
  sub->add_option("--point", a->point, "head, web or foot")->check(CLI::IsMember({"head", "web", "foot"}))->capture_default_str();
  sub->add_option("--direction", a->direction, "vertical or lateral")
      ->check(CLI::IsMember({"vertical", "lateral"}))
      ->capture_default_str();
  sub->add_option("--f", a->range, "Frequencies MIN:MAX:N (Hz, log-spaced)")->capture_default_str();
  sub->add_option("--position", a->position, "mid-span or above-sleeper")
      ->check(CLI::IsMember({"mid-span", "above-sleeper"}))
      ->capture_default_str();
  sub->add_flag("--json", a->json, "Print one JSON object");
  sub->add_option("-o,--output", a->output, "Write receptance and decay rates (NetCDF)");
  sub->add_flag("--overwrite", a->overwrite, "Replace an existing output file");
  sub->add_flag("--no-cache", a->no_cache, "Neither read nor write the modal cache");
  sub->add_option("--cache-dir", a->cache_dir, "Modal cache directory");
  return {sub, [a] { return run_receptance(*a); }};
}

}  // namespace wtsim::cli
