#include "tools/wtsim/ranged_option.hpp"

#include <cerrno>
#include <cstdlib>

#include "io/option_schema.hpp"

namespace wtsim::cli {
namespace {

std::string long_name(const std::string& flags) {
  const auto comma = flags.rfind(',');
  return comma == std::string::npos ? flags : flags.substr(comma + 1);
}

/// CLI11 prefixes the message with the option name: "--friction: 1e9 is out of range: ...".
CLI::Validator range_validator(const io::CommandOptionSpec& o) {
  const io::ParameterSpec spec = o.spec;
  // admissible_range ends with the unit
  const std::string suffix = o.case_key.empty() ? "" : " (the range of the case key " + o.case_key + ")";
  return CLI::Validator(
      [spec, suffix](std::string& text) -> std::string {
        const char* begin = text.c_str();
        char* end = nullptr;
        errno = 0;
        const bool integer = spec.type == io::ParameterType::integer;
        io::ParameterValue v;
        if (integer) {
          const long long i = std::strtoll(begin, &end, 10);
          v = i;
        } else {
          v = std::strtod(begin, &end);
        }
        if (text.empty() || end != begin + text.size() || errno == ERANGE)
          return "'" + text + "' is not " + (integer ? "an integer" : "a number") + ": expected " +
                 io::admissible_range(spec) + suffix;
        if (const std::string problem = io::range_problem(spec, v); !problem.empty())
          return text + " " + problem + suffix;
        return "";
      },
      io::admissible_range(spec));
}

template <class T>
CLI::Option* add(CLI::App* sub, const std::string& flags, T& value, const std::string& help) {
  const auto& o = io::command_option(sub->get_name(), long_name(flags));
  // the validator runs before conversion, so a rejected value never reaches `value`
  return sub->add_option(flags, value, help)->check(range_validator(o));
}

}  // namespace

CLI::Option* add_ranged_option(CLI::App* sub, const std::string& flags, double& value, const std::string& help) {
  return add(sub, flags, value, help);
}
CLI::Option* add_ranged_option(CLI::App* sub, const std::string& flags, int& value, const std::string& help) {
  return add(sub, flags, value, help);
}
CLI::Option* add_ranged_option(CLI::App* sub, const std::string& flags, std::size_t& value, const std::string& help) {
  return add(sub, flags, value, help);
}

}  // namespace wtsim::cli
