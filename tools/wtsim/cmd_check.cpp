// `wtsim check CASE.toml [--json]`: parse, validate, build the model, run nothing.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>

#include "io/case_validation.hpp"
#include "io/input_error.hpp"
#include "io/json.hpp"
#include "io/model_factory.hpp"
#include "runner/run_driver.hpp"
#include "tools/wtsim/case_options.hpp"
#include "tools/wtsim/commands.hpp"

namespace wtsim::cli {

namespace {
void print_json_failure(const std::string& case_file, const char* kind, const std::string& message) {
  io::JsonWriter w(std::cout);
  w.begin_object();
  w.key("ok").value(false);
  w.key("case_file").value(case_file);
  w.key("error_kind").value(kind);
  w.key("errors").begin_array();
  std::size_t start = 0;
  while (start < message.size()) {
    const std::size_t end = std::min(message.find('\n', start), message.size());
    if (end > start) w.value(message.substr(start, end - start));
    start = end + 1;
  }
  w.end_array();
  w.end_object();
  std::cout << "\n";
}
}  // namespace

Command add_check_command(CLI::App& app) {
  auto* sub = app.add_subcommand("check", "Validate a case and build its model without running it");
  struct Args {
    CaseOptions c;
    bool json = false;
  };
  auto a = std::make_shared<Args>();
  a->c.add_to(sub, true);
  sub->add_flag("--json", a->json, "Print one JSON object");
  const auto check = [a] {
            const auto c = a->c.load();
            const auto v = io::validate_case(c, runner::output_path_for(c, {}));
            const auto& model = v.model;
            const auto& opt = v.integrator;
            const bool growth = v.growth;
            const io::GrowthSettings& gs = v.growth_settings;
            const auto subs = model->subsystems();
            const double records = double(v.output_size.records), bytes = v.output_size.bytes;
            const auto& J = model->implicit_operator();
            if (a->json) {
              io::JsonWriter w(std::cout);
              w.begin_object();
              w.key("ok").value(true);
              w.key("case_file").value(c.source_file);
              w.key("case_sha256").value(c.sha256());
              w.key("model").value(model->description());
              w.key("state_size").value(model->size());
              w.key("subsystems").begin_array();
              for (const auto& s : subs) {
                w.begin_object();
                w.key("name").value(s.name);
                w.key("offset").value(s.offset);
                w.key("dofs").value(s.dof_count);
                w.end_object();
              }
              w.end_array();
              w.key("implicit_nnz").value(J.nnz());
              w.key("integrator").value(solver::method_name(opt.method) + " " + opt.table);
              w.key("output_records").value(static_cast<long long>(records));
              w.key("output_bytes_uncompressed").value(bytes);
              w.key("output_file").value(runner::output_path_for(c, {}));
              if (growth) {
                w.key("growth_passages_per_generation").value(gs.passages.size());
                w.key("growth_grid_cells").value(gs.grid.nx() * gs.grid.ns());
                w.key("wear_model").value(std::string(wear::wear_model_name(gs.law.model)));
              }
              w.key("resolved_case").value(c.canonical_toml());
              w.end_object();
              std::cout << "\n";
              return 0;
            }
            std::cout << "# resolved case (" << (c.source_file.empty() ? "default" : c.source_file)
                      << "), sha256 " << c.sha256() << "\n"
                      << c.canonical_toml() << "\n";
            std::cout << "model: " << model->description() << "\n";
            for (const auto& s : subs)
              std::cout << "  " << s.name << ": " << s.dof_count << " DOF (state offset " << s.offset << ")\n";
            std::cout << "state size " << model->size() << ", implicit operator " << J.rows << "x" << J.cols
                      << " with " << J.nnz() << " nonzeros\n";
            std::cout << "integrator: " << solver::method_name(opt.method) << " " << opt.table
                      << (opt.fixed_step ? ", fixed step " + std::to_string(opt.step) + " s" : ", adaptive") << "\n";
            std::cout << "output: " << runner::output_path_for(c, {}) << ", " << static_cast<long long>(records)
                      << " records, ~" << bytes / 1e6 << " MB before compression\n";
            if (growth)
              std::cout << "growth: " << gs.passages.size() << " passages per generation, wear grid " << gs.grid.nx()
                        << " x " << gs.grid.ns() << " cells over X in [" << gs.grid.x_start << ", " << gs.grid.x_end
                        << "] m, wear law " << wear::wear_model_name(gs.law.model) << ", Hertz patch estimate 2a = "
                        << 2e3 * gs.patch_semi_axis_x << " mm\n";
            std::cout << "case OK\n";
            return 0;
          };
  return {sub, [a, check] {
            if (!a->json) return check();
            // --json: a failed check is a JSON document too (ok = false, one entry per message line)
            try {
              return check();
            } catch (const io::InputError& e) {
              print_json_failure(a->c.case_file, "input", e.what());
              return 2;
            } catch (const std::exception& e) {
              print_json_failure(a->c.case_file, "model", e.what());
              return 1;
            }
          }};
}

}  // namespace wtsim::cli
