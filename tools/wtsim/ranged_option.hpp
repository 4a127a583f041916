#pragma once
// Numeric subcommand options checked against io/option_schema.cpp (the case key's range where
// the option means the same thing): a value outside the range, NaN, inf or a non-number is an
// input error (exit 2) naming the option, the value, the range and the unit — never replaced.
#include <CLI/CLI.hpp>

#include <string>

namespace wtsim::cli {

/// `name` is the option's long name ("--friction"); `flags` may add short names ("-n,--name").
CLI::Option* add_ranged_option(CLI::App* sub, const std::string& flags, double& value, const std::string& help);
CLI::Option* add_ranged_option(CLI::App* sub, const std::string& flags, int& value, const std::string& help);
CLI::Option* add_ranged_option(CLI::App* sub, const std::string& flags, std::size_t& value, const std::string& help);

}  // namespace wtsim::cli
