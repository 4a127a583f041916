// `wtsim grow CASE.toml -o growth.nc [--generations N] [--jobs N] [--resume growth.nc]`: the
// corrugation-growth loop (runner/growth_loop.hpp, docs/growth.md); and the hidden task
// `wtsim grow-passage PASSAGE.toml --wear W.nc --output RUN.nc` that runs one passage of a
// generation (the loop starts it as a child process; on a cluster it is an array task).
#include <iostream>
#include <memory>

#include "runner/growth_loop.hpp"
#include "runner/growth_passage.hpp"
#include "tools/wtsim/case_options.hpp"
#include "tools/wtsim/commands.hpp"

namespace wtsim::cli {

Command add_grow_command(CLI::App& app) {
  auto* sub = app.add_subcommand("grow", "Long-run corrugation growth: wear fed back over generations of traffic");
  struct Args {
    CaseOptions c;
    std::string output, resume, progress = "auto";
    int generations = 0, jobs = 0;
    bool overwrite = false;
  };
  auto a = std::make_shared<Args>();
  a->c.add_to(sub, true);
  sub->add_option("-o,--output", a->output, "Growth NetCDF file")->required();
  sub->add_option("--generations", a->generations, "Total generations to reach (default: growth.generations)")
      ->check(CLI::Range(1, 100000));
  sub->add_option("--jobs", a->jobs, "Passages run at the same time (default: the number of cores)")
      ->check(CLI::Range(1, 1024));
  sub->add_option("--resume", a->resume, "Continue from the last complete generation of this growth file");
  sub->add_option("--progress", a->progress, "Progress display on stderr")
      ->check(CLI::IsMember({"auto", "bar", "log", "none"}));
  sub->add_flag("--overwrite", a->overwrite, "Replace an existing output file");
  return {sub, [a] {
            const auto c = a->c.load();
            runner::GrowthOptions o;
            o.output_path = a->output;
            o.resume_path = a->resume;
            o.generations = a->generations;
            o.jobs = a->jobs;
            o.overwrite = a->overwrite;
            o.progress = io::parse_progress_mode(a->progress);
            o.command_line = "wtsim grow " + a->c.case_file + " -o " + a->output;
            for (const auto& s : a->c.overrides) o.command_line += " --set " + s;
            if (a->generations > 0) o.command_line += " --generations " + std::to_string(a->generations);
            if (!a->resume.empty()) o.command_line += " --resume " + a->resume;
            const auto r = runner::run_growth(c, o);
            std::cout << "growth: " << r.generations - 1 << " generations after the initial one, "
                      << r.cumulative_axles << " axles, stop: " << r.stop_reason << ", " << r.wall_time << " s -> "
                      << a->output << "\n";
            if (r.status == "completed") return 0;
            std::cerr << "wtsim grow: " << r.status << "\n";
            return 1;
          }};
}

Command add_grow_passage_command(CLI::App& app) {
  auto* sub = app.add_subcommand("grow-passage", "Task of `wtsim grow`: one passage of a generation");
  sub->group("");  // hidden: started by `wtsim grow` (or as a cluster array task)
  struct Args {
    std::string case_file, wear, output, progress = "none";
  };
  auto a = std::make_shared<Args>();
  sub->add_option("PASSAGE", a->case_file, "Resolved passage case (written by wtsim grow)")->required();
  sub->add_option("--wear", a->wear, "Wear grid output (NetCDF)")->required();
  sub->add_option("--output", a->output, "The passage's run output (NetCDF)")->required();
  sub->add_option("--progress", a->progress, "Progress display on stderr")
      ->check(CLI::IsMember({"auto", "bar", "log", "none"}));
  return {sub, [a] {
            const auto c = io::load_case(a->case_file);
            const auto s = runner::run_growth_passage(c, a->wear, a->output, io::parse_progress_mode(a->progress));
            std::cout << "passage: " << s.status << ", worn volume " << s.worn_volume_grid << " m3 on the grid ("
                      << s.worn_volume_sampled << " m3 sampled, " << s.worn_volume_outside << " m3 outside), "
                      << s.wall_time << " s\n";
            return s.status == "completed" ? 0 : 1;
          }};
}

}  // namespace wtsim::cli
