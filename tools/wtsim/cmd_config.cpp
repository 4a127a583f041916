// `wtsim config --template` (complete commented case file) and `wtsim config --show CASE`.
#include <iostream>
#include <memory>

#include "io/case_file.hpp"
#include "tools/wtsim/case_options.hpp"
#include "tools/wtsim/commands.hpp"
#include "tools/wtsim/run_case_options.hpp"

namespace wtsim::cli {

Command add_config_command(CLI::App& app) {
  auto* sub = app.add_subcommand("config", "Case-file helpers: --template (commented case with every key), --show, --reference");
  struct Args {
    bool template_ = false;
    CaseOptions c;
    bool show = false;
    bool reference = false;
  };
  auto a = std::make_shared<Args>();
  sub->add_flag("--template", a->template_, "Print a complete, commented case file with all defaults");
  sub->add_flag("--show", a->show, "Print the resolved case (defaults filled in, overrides applied) as canonical TOML");
  sub->add_flag("--reference", a->reference, "Print the case-file reference (Markdown, as in docs/case-files.md)");
  a->c.add_to(sub, false);
  return {sub, [a] {
            if (a->template_) {
              std::cout << io::case_template();
              return 0;
            }
            if (a->reference) {
              std::cout << io::case_reference_markdown();
              return 0;
            }
            if (a->show) {
              std::cout << load_run_case(a->c).canonical_toml();
              return 0;
            }
            std::cerr << "wtsim config: give --template or --show [CASE]\n";
            return 2;
          }};
}

}  // namespace wtsim::cli
