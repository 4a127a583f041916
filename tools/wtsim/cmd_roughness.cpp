// `wtsim roughness CASE.toml -o r.nc`: the case's rail roughness over the distance the run
// covers, sampled, and its one-third-octave wavelength spectrum (re-analysis, dB re 1 µm) next
// to the target spectrum — the check that a realisation has the levels it should.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "io/output_file.hpp"
#include "io/model_factory.hpp"
#include "io/netcdf_dataset.hpp"
#include "model/excitation/band_spectrum_roughness.hpp"
#include "model/spectrum/wavelength_bands.hpp"
#include "model/spectrum/spectrum.hpp"
#include "tools/wtsim/case_options.hpp"
#include "tools/wtsim/commands.hpp"

namespace wtsim::cli {

Command add_roughness_command(CLI::App& app) {
  auto* sub = app.add_subcommand("roughness", "Write the case's rail roughness realisation and its 1/3-octave spectrum");
  struct Args {
    CaseOptions c;
    std::string output = "roughness.nc";
    bool overwrite = false;
  };
  auto a = std::make_shared<Args>();
  a->c.add_to(sub, true);
  sub->add_option("-o,--output", a->output, "Output NetCDF file")->capture_default_str();
  sub->add_flag("--overwrite", a->overwrite, "Replace an existing output file");
  return {sub, [a] {
            const auto c = a->c.load();
            io::check_output_path(a->output, a->overwrite, io::case_input_files(c));
            const auto rough = io::build_roughness(c);
            const double x0 = -c.real("solver.run_in_distance");
            const double x1 = c.real("wheelset.speed") * c.real("solver.end_time");
            const double lambda_min = c.text("excitation.type") == "random" ? c.real("excitation.random.wavelength_min")
                                      : c.text("excitation.type") == "sinusoid" ? c.real("excitation.sinusoid.wavelength")
                                                                                : 0.01;
            const double dx = lambda_min / 16.0;
            const std::size_t n = std::size_t((x1 - x0) / dx) + 1;
            std::vector<double> x(n), r(n);
            for (std::size_t i = 0; i < n; ++i) {
              x[i] = x0 + double(i) * dx;
              r[i] = rough->height(x[i]);
            }
            io::NetcdfDataset nc(a->output, a->overwrite, "wtsim rail roughness, case " + c.text("case.name"));
            nc.set_attribute("excitation_type", c.text("excitation.type"));
            nc.set_attribute("case_toml", c.canonical_toml());
            nc.add_coordinate("x", x, "m", "track coordinate X");
            nc.add_variable("roughness", {"x"}, r, "m", "rail roughness (positive = material on the rail head)");
            // re-analysis in wavenumber (cycles per metre) one-third-octave bands; a band of
            // nominal centre n /m is the wavelength band 1/n m
            const auto spec = spectrum::roughness_band_spectrum(r, dx);
            const std::vector<double>& wl = spec.wavelength;
            const std::vector<double>& level = spec.level;
            const double rms = spec.rms;
            std::vector<double> target;
            const auto* random = dynamic_cast<const excitation::BandSpectrumRoughness*>(rough.get());
            for (double nominal : spec.wavenumber_nominal) {
              double t = std::nan("");
              if (random)
                for (const auto& rb : random->bands())
                  if (std::abs(rb.wavelength * nominal - 1.0) < 0.02) t = rb.level;
              target.push_back(t);
            }
            nc.add_coordinate("wavelength", wl, "m", "one-third-octave band (nominal centre wavelength)");
            nc.add_variable("level", {"wavelength"}, level, "dB", "roughness level of the realisation, dB re 1 um");
            nc.add_variable("target_level", {"wavelength"}, target, "dB", "target spectrum level, dB re 1 um (NaN: none)");
            nc.close();
            std::cout << "roughness (" << c.text("excitation.type") << ") over X in [" << x0 << ", " << x1 << "] m, "
                      << n << " samples, rms " << rms * 1e6 << " um -> " << a->output << "\n";
            std::printf("  %10s %10s %10s\n", "lambda [m]", "L [dB]", "target");
            for (std::size_t i = 0; i < wl.size(); ++i) std::printf("  %10.4g %10.2f %10.2f\n", wl[i], level[i], target[i]);
            return 0;
          }};
}

}  // namespace wtsim::cli
