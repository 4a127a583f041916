// `wtsim run [CASE.toml] [-o OUT.nc] [--set key=value]... [--progress auto|bar|log|none] [--overwrite]`
#include <cmath>
#include <iostream>
#include <memory>

#include "io/progress.hpp"
#include "runner/run_driver.hpp"
#include "tools/wtsim/case_options.hpp"
#include "tools/wtsim/commands.hpp"
#include "tools/wtsim/run_case_options.hpp"
#include "tools/wtsim/run_summary.hpp"

namespace wtsim::cli {

Command add_run_command(CLI::App& app) {
  auto* sub = app.add_subcommand("run", "Run a case (no CASE: the built-in default case) and write NetCDF output");
  struct Args {
    CaseOptions c;
    std::string output, progress = "auto";
    bool overwrite = false;
  };
  auto a = std::make_shared<Args>();
  a->c.add_to(sub, false);
  sub->add_option("-o,--output", a->output, "Output NetCDF file (default: output.file or <case.name>.nc)");
  sub->add_option("--progress", a->progress, "Progress display on stderr")
      ->check(CLI::IsMember({"auto", "bar", "log", "none"}));
  sub->add_flag("--overwrite", a->overwrite, "Replace an existing output file");
  return {sub, [a] {
            const auto c = load_run_case(a->c);
            runner::RunOptions o;
            o.output_path = a->output;
            o.overwrite = a->overwrite;
            o.progress = io::parse_progress_mode(a->progress);
            o.command_line = "wtsim run";
            if (!a->c.case_file.empty()) o.command_line += " " + a->c.case_file;
            for (const auto& s : a->c.overrides) o.command_line += " --set " + s;
            if (!a->output.empty()) o.command_line += " -o " + a->output;
            const auto r = runner::run_case(c, o);
            print_run_summary(std::cout, c, r);
            if (r.status == "completed") return 0;
            std::cerr << "wtsim run: " << r.status << "\n";
            return 1;
          }};
}

}  // namespace wtsim::cli
