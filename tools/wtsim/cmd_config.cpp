// `wtsim config --template` (complete commented case file) and `wtsim config --show CASE`.
#include <iostream>
#include <memory>

#include "io/case_file.hpp"
#include "io/json.hpp"
#include "io/option_schema.hpp"
#include "tools/wtsim/case_options.hpp"
#include "tools/wtsim/commands.hpp"

namespace wtsim::cli {
namespace {

void write_spec(io::JsonWriter& w, const io::ParameterSpec& p) {
  w.key("type").value(io::type_name(p.type));
  w.key("unit").value(p.unit);
  w.key("allowed").value(io::admissible_range(p));
  for (const auto& [name, bound] : {std::pair{"min", p.min}, std::pair{"max", p.max}}) {
    if (!bound) continue;
    w.key(name).begin_object().key("value").value(bound->value).key("inclusive").value(bound->inclusive).end_object();
  }
  if (!p.choices.empty()) {
    w.key("choices").begin_array();
    for (const auto& c : p.choices) w.value(c);
    w.end_array();
  }
}

/// Machine-readable schema (the bad-input corpus generates its out-of-range cases from it).
void print_schema_json(std::ostream& os) {
  io::JsonWriter w(os);
  w.begin_object().key("parameters").begin_array();
  for (const auto& p : io::case_schema()) {
    w.begin_object().key("key").value(p.key);
    write_spec(w, p);
    w.key("default").value(io::format_value(p.default_value));
    w.end_object();
  }
  w.end_array().key("options").begin_array();
  for (const auto& o : io::command_option_schema()) {
    w.begin_object().key("command").value(o.command).key("option").value(o.option).key("case_key").value(o.case_key);
    write_spec(w, o.spec);
    w.end_object();
  }
  w.end_array().end_object();
  os << "\n";
}

}  // namespace

Command add_config_command(CLI::App& app) {
  auto* sub = app.add_subcommand("config", "Case-file helpers: --template (commented case with every key), --show, --reference");
  struct Args {
    bool template_ = false;
    CaseOptions c;
    bool show = false;
    bool reference = false;
    bool schema = false;
  };
  auto a = std::make_shared<Args>();
  sub->add_flag("--template", a->template_, "Print a complete, commented case file with all defaults");
  sub->add_flag("--show", a->show, "Print the resolved case (defaults filled in, overrides applied) as canonical TOML");
  sub->add_flag("--reference", a->reference, "Print the case-file reference (Markdown, as in docs/case-files.md)");
  sub->add_flag("--schema", a->schema,
                "Print the case keys and the ranged subcommand options (type, unit, default, bounds) as JSON");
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
            if (a->schema) {
              print_schema_json(std::cout);
              return 0;
            }
            if (a->show) {
              std::cout << a->c.load().canonical_toml();
              return 0;
            }
            std::cerr << "wtsim config: give --template, --show [CASE], --reference or --schema\n";
            return 2;
          }};
}

}  // namespace wtsim::cli
