#pragma once
/// Admissible ranges of the numeric and choice options of the subcommands. An option that means
/// the same as a case key (`wtsim contact --friction` ↔ contact.friction_coefficient) takes that
/// key's entry of io/parameter_schema.cpp, so the two can never disagree; options without a case
/// key are specified here. The CLI binds every such option through this table
/// (tools/wtsim/ranged_option.hpp) and `wtsim config --schema` lists it.
#include <string>
#include <vector>

#include "io/parameter_schema.hpp"

namespace wtsim::io {

struct CommandOptionSpec {
  std::string command;   ///< subcommand name, e.g. "contact"
  std::string option;    ///< long option name with dashes, e.g. "--friction"
  std::string case_key;  ///< the case key it shares its range with ("" for a command-only option)
  ParameterSpec spec;    ///< type, unit, bounds (for a shared option: the case key's spec)
};

const std::vector<CommandOptionSpec>& command_option_schema();
/// The entry of `command option`; std::logic_error if there is none (a programming error).
const CommandOptionSpec& command_option(const std::string& command, const std::string& option);

}  // namespace wtsim::io
