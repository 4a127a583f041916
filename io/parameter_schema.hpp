#pragma once
/// The case-file schema: one table that is the single source of truth for every parameter
/// (key, type, SI unit, default, bounds, description). It drives parsing, validation, the
/// template (`wtsim config --template`), `wtsim check`, `--set` overrides and the NetCDF
/// attributes of the resolved case.
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace wtsim::io {

enum class ParameterType { real, integer, boolean, string };
using ParameterValue = std::variant<double, long long, bool, std::string>;

struct Bound {
  double value;
  bool inclusive;
};

struct ParameterSpec {
  std::string key;          ///< dotted path, e.g. "track.pad.vertical_stiffness"
  ParameterType type;
  std::string unit;         ///< UDUNITS-style SI unit ("N m-1"); "1" for dimensionless; "" for text
  ParameterValue default_value;
  std::optional<Bound> min;
  std::optional<Bound> max;
  std::vector<std::string> choices;  ///< allowed values of a string parameter (empty: free text)
  std::string description;
};

/// All case parameters, grouped by section in a stable order.
const std::vector<ParameterSpec>& case_schema();
/// nullptr if the key is not in the schema.
const ParameterSpec* find_parameter(const std::string& key);
/// Closest schema keys to an unknown key (edit distance), for "did you mean …".
std::vector<std::string> similar_keys(const std::string& key, std::size_t max_count = 3);

std::string type_name(ParameterType t);
/// Human description of the admissible range, e.g. "> 0 N m-1", "in [0, 0.5) 1", "one of a, b".
std::string admissible_range(const ParameterSpec& spec);
/// "" if v is admissible for spec (type already matched), else the problem, e.g.
/// "is out of range: expected in (0, 1]" (NaN is always out of range).
std::string range_problem(const ParameterSpec& spec, const ParameterValue& v);
/// Canonical text of a value (numbers with 17 significant digits, strings quoted).
std::string format_value(const ParameterValue& v);

}  // namespace wtsim::io
