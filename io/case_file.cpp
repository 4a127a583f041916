#include "io/case_file.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "io/input_error.hpp"
#include "io/input_file.hpp"
#include "io/sha256.hpp"
#include "quickstart_case_text.hpp"

namespace wtsim::io {
namespace {
std::string article(ParameterType t) { return (t == ParameterType::integer ? "an " : "a ") + type_name(t); }
}  // namespace

std::string SourceLocation::str() const {
  if (file.empty()) return "(default)";
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

const ParameterValue& CaseParameters::value(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) throw std::logic_error("case parameter '" + key + "' is not in the schema");
  return it->second;
}
double CaseParameters::real(const std::string& key) const { return std::get<double>(value(key)); }
long long CaseParameters::integer(const std::string& key) const { return std::get<long long>(value(key)); }
bool CaseParameters::boolean(const std::string& key) const { return std::get<bool>(value(key)); }
const std::string& CaseParameters::text(const std::string& key) const { return std::get<std::string>(value(key)); }
bool CaseParameters::is_set(const std::string& key) const { return locations_.count(key) != 0; }
SourceLocation CaseParameters::location(const std::string& key) const {
  const auto it = locations_.find(key);
  return it == locations_.end() ? SourceLocation{} : it->second;
}

double TableEntry::real(const std::string& leaf) const { return std::get<double>(values.at(leaf)); }
long long TableEntry::integer(const std::string& leaf) const { return std::get<long long>(values.at(leaf)); }

const std::vector<TableEntry>& CaseParameters::table_array(const std::string& section) const {
  static const std::vector<TableEntry> none;
  const auto it = table_arrays_.find(section);
  return it == table_arrays_.end() ? none : it->second;
}

void CaseParameters::reject_entry(const TableEntry& e, const std::string& leaf, const std::string& problem) const {
  const auto it = e.locations.find(leaf);
  const std::string where = it != e.locations.end() ? it->second.str()
                                                    : (source_file.empty() ? "(default case)" : source_file);
  throw InputError(where + ": error: [[" + e.section + "]] entry " + std::to_string(e.index + 1) + ": " + leaf +
                   " = " + format_value(e.values.at(leaf)) + ": " + problem);
}

void CaseParameters::reject(const std::string& key, const std::string& problem) const {
  const auto loc = location(key);
  std::string where = loc.file.empty() ? (source_file.empty() ? "(default case)" : source_file) : loc.str();
  throw InputError(where + ": error: " + key + " = " + format_value(value(key)) + ": " + problem);
}

std::string CaseParameters::canonical_toml() const {
  // group by section (everything before the last dot); std::map keeps keys sorted
  std::map<std::string, std::map<std::string, std::string>> sections;
  for (const auto& [key, v] : values_) {
    if (!table_array_of(key).empty()) continue;  // per entry, below
    const auto dot = key.rfind('.');
    sections[key.substr(0, dot)][key.substr(dot + 1)] = format_value(v);
  }
  std::string out;
  for (const auto& [section, entries] : sections) {
    out += "[" + section + "]\n";
    for (const auto& [k, v] : entries) out += k + " = " + v + "\n";
  }
  for (const auto& [section, list] : table_arrays_)
    for (const auto& e : list) {
      out += "[[" + section + "]]\n";
      for (const auto& [k, v] : e.values) out += k + " = " + format_value(v) + "\n";
    }
  return out;
}

std::string CaseParameters::sha256() const { return sha256_hex(canonical_toml()); }

/// Accumulates values and every validation error before throwing once.
class CaseBuilder {
 public:
  CaseBuilder(std::string name, std::string_view text) : name_(std::move(name)) {
    std::istringstream in{std::string(text)};
    for (std::string line; std::getline(in, line);) lines_.push_back(line);
    for (const auto& p : case_schema()) result_.values_[p.key] = p.default_value;
    result_.source_text = std::string(text);
  }

  void read_table(const toml::table& table, const std::string& prefix) {
    for (auto&& [k, node] : table) {
      const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      const auto& region = k.source();
      if (is_table_array(key)) {
        read_table_array(key, node, region);
        continue;
      }
      if (const auto* sub = node.as_table()) {
        if (const ParameterSpec* spec = find_parameter(key)) {  // an inline table where a value belongs
          set_from_node(*spec, node, {name_, int(node.source().begin.line), int(node.source().begin.column)});
          continue;
        }
        if (!is_section(key)) {
          unknown(key, region);
          continue;
        }
        read_table(*sub, key);
        continue;
      }
      const ParameterSpec* spec = find_parameter(key);
      if (!spec) {
        if (is_section(key))
          error(region, "'" + key + "' is a section (table), not a value");
        else
          unknown(key, region);
        continue;
      }
      set_from_node(*spec, node, {name_, int(node.source().begin.line), int(node.source().begin.column)});
    }
  }

  void apply_override(const std::string& assignment, int index) {
    const SourceLocation where{"--set", index, 1};
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0) {
      errors_.push_back("--set '" + assignment + "': error: expected key=value");
      return;
    }
    std::string key = assignment.substr(0, eq), raw = assignment.substr(eq + 1);
    const ParameterSpec* spec = find_parameter(key);
    if (spec && !table_array_of(key).empty()) {
      errors_.push_back("--set '" + assignment + "': error: '" + key + "' is a key of each [[" + table_array_of(key) +
                        "]] entry; set it in the case file");
      return;
    }
    if (!spec) {
      errors_.push_back("--set '" + assignment + "': error: " + unknown_key_message(key));
      return;
    }
    toml::table parsed;
    try {
      parsed = toml::parse("v = " + raw);
    } catch (const toml::parse_error&) {
      if (spec->type == ParameterType::string) {  // bare words are fine for text values
        set_value(*spec, raw, where, "--set '" + assignment + "'");
        return;
      }
      errors_.push_back("--set '" + assignment + "': error: '" + raw + "' is not a valid TOML value; expected " +
                        article(spec->type) + " " + admissible_range(*spec));
      return;
    }
    set_from_node(*spec, *parsed.get("v"), where, "--set '" + assignment + "'");
    result_.overrides.push_back(assignment);
  }

  CaseParameters finish() {
    resolve_sinusoid_height();
    if (!errors_.empty()) {
      std::string msg;
      for (const auto& e : errors_) msg += e + "\n";
      msg += std::to_string(errors_.size()) + (errors_.size() == 1 ? " error" : " errors") + " in " +
             (name_.empty() ? "the case" : name_);
      throw InputError(msg);
    }
    return std::move(result_);
  }

  void parse_error(const toml::parse_error& e) {
    error(e.source(), "TOML syntax: " + std::string(e.description()));
  }
  CaseParameters& result() { return result_; }

 private:
  /// excitation.sinusoid.amplitude a and .peak_to_peak 2a are one quantity, given either way
  /// (sources quote either): the one not set follows the one set, so the resolved case (canonical
  /// TOML, sha256, output attributes) holds both, consistently. Both set must agree.
  void resolve_sinusoid_height() {
    const std::string a = "excitation.sinusoid.amplitude", d = "excitation.sinusoid.peak_to_peak";
    auto& v = result_.values_;
    const bool a_set = result_.locations_.count(a) != 0, d_set = result_.locations_.count(d) != 0;
    const double amplitude = std::get<double>(v[a]), depth = std::get<double>(v[d]);
    if (a_set && d_set) {
      if (std::abs(2.0 * amplitude - depth) > 1e-12 * depth)
        errors_.push_back(result_.locations_[d].str() + ": error: " + d + " = " + format_value(v[d]) + " and " + a +
                          " = " + format_value(v[a]) + " disagree (peak_to_peak = 2 x amplitude); give one of them");
      return;
    }
    if (d_set)
      v[a] = 0.5 * depth;
    else
      v[d] = 2.0 * amplitude;
  }

  static bool is_table_array(const std::string& key) {
    const auto& secs = table_array_sections();
    return std::find(secs.begin(), secs.end(), key) != secs.end();
  }

  /// [[section]] entries: each table's keys are validated like single values (same messages),
  /// stored per entry with the schema defaults filled in.
  void read_table_array(const std::string& section, const toml::node& node, const toml::source_region& region) {
    const auto* array = node.as_array();
    if (array == nullptr || !array->is_array_of_tables()) {
      error(region, "'" + section + "' must be given as an array of tables: [[" + section + "]]");
      return;
    }
    auto& list = result_.table_arrays_[section];
    for (std::size_t i = 0; i < array->size(); ++i) {
      const auto& table = *array->get(i)->as_table();
      TableEntry entry;
      entry.section = section;
      entry.index = int(i);
      for (const auto& p : case_schema())
        if (table_array_of(p.key) == section) entry.values[p.key.substr(section.size() + 1)] = p.default_value;
      for (auto&& [k, value] : table) {
        const std::string key = section + "." + std::string(k.str());
        const ParameterSpec* spec = find_parameter(key);
        if (!spec || value.is_table() || value.is_array()) {
          unknown(key, k.source());
          continue;
        }
        const SourceLocation where{name_, int(value.source().begin.line), int(value.source().begin.column)};
        const std::size_t before = errors_.size();
        set_from_node(*spec, value, where);
        if (errors_.size() != before) continue;
        const std::string leaf(k.str());
        entry.values[leaf] = result_.values_[key];
        entry.locations[leaf] = where;
        result_.values_[key] = spec->default_value;  // the single value stays the default
        result_.locations_.erase(key);
      }
      list.push_back(std::move(entry));
    }
  }

  static bool is_section(const std::string& key) {
    for (const auto& p : case_schema())
      if (p.key.rfind(key + ".", 0) == 0) return true;
    return false;
  }

  /// A section given a value ("solver = 5") is not an unknown key; a suggestion never repeats
  /// the key itself.
  static std::string unknown_key_message(const std::string& key) {
    if (is_section(key)) {
      std::string first;
      for (const auto& p : case_schema())
        if (p.key.rfind(key + ".", 0) == 0) {
          first = p.key;
          break;
        }
      return "'" + key + "' is a section, not a value: set one of its keys, e.g. " + first;
    }
    std::string msg = "unknown key '" + key + "'";
    for (const auto& near : similar_keys(key))
      if (near != key) {
        msg += " (did you mean '" + near + "'?)";
        break;
      }
    return msg;
  }

  void unknown(const std::string& key, const toml::source_region& region) { error(region, unknown_key_message(key)); }

  void error(const toml::source_region& region, const std::string& msg) {
    const int line = int(region.begin.line), col = int(region.begin.column);
    std::string text = name_ + ":" + std::to_string(line) + ":" + std::to_string(col) + ": error: " + msg;
    if (line >= 1 && std::size_t(line) <= lines_.size()) {
      const std::string num = std::to_string(line);
      text += "\n " + num + " | " + lines_[line - 1] + "\n " + std::string(num.size(), ' ') + " | " +
              std::string(std::max(col - 1, 0), ' ') + "^";
    }
    errors_.push_back(text);
  }

  void set_from_node(const ParameterSpec& spec, const toml::node& node, const SourceLocation& where,
                     const std::string& origin = "") {
    ParameterValue v;
    bool ok = true;
    switch (spec.type) {
      case ParameterType::real:
        if (auto f = node.value_exact<double>())
          v = *f;
        else if (auto i = node.value_exact<int64_t>())
          v = double(*i);
        else
          ok = false;
        break;
      case ParameterType::integer:
        if (auto i = node.value_exact<int64_t>())
          v = static_cast<long long>(*i);
        else
          ok = false;
        break;
      case ParameterType::boolean:
        if (auto b = node.value_exact<bool>())
          v = *b;
        else
          ok = false;
        break;
      case ParameterType::string:
        if (auto s = node.value_exact<std::string>())
          v = *s;
        else
          ok = false;
        break;
    }
    if (!ok) {
      std::ostringstream shown;
      node.visit([&](auto&& n) { shown << n; });
      report(spec, where, origin,
             spec.key + " = " + shown.str() + ": expected " + article(spec.type) + " " + admissible_range(spec) +
                 // a bounded range already ends with the unit
                 (spec.unit.empty() || spec.unit == "1" || spec.min || spec.max ? "" : " (unit " + spec.unit + ")"));
      return;
    }
    set_value(spec, v, where, origin);
  }

  void set_value(const ParameterSpec& spec, const ParameterValue& v, const SourceLocation& where,
                 const std::string& origin) {
    if (const std::string problem = range_problem(spec, v); !problem.empty()) {
      report(spec, where, origin, spec.key + " = " + format_value(v) + " " + problem);
      return;
    }
    result_.values_[spec.key] = v;
    result_.locations_[spec.key] = where;
  }

  void report(const ParameterSpec&, const SourceLocation& where, const std::string& origin, const std::string& msg) {
    if (!origin.empty()) {
      errors_.push_back(origin + ": error: " + msg);
      return;
    }
    toml::source_region r;
    r.begin.line = toml::source_index(where.line);
    r.begin.column = toml::source_index(where.column);
    error(r, msg);
  }

  std::string name_;
  std::vector<std::string> lines_;
  std::vector<std::string> errors_;
  CaseParameters result_;
};

CaseParameters parse_case_text(std::string_view text, const std::string& name,
                               const std::vector<std::string>& overrides) {
  CaseBuilder b(name, text);
  try {
    const toml::table t = toml::parse(text, name);
    b.read_table(t, "");
  } catch (const toml::parse_error& e) {
    b.parse_error(e);
  }
  for (std::size_t i = 0; i < overrides.size(); ++i) b.apply_override(overrides[i], int(i + 1));
  b.result().source_file = name;
  return b.finish();
}

CaseParameters load_case(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in = open_input_file(path, "case file", std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_case_text(ss.str(), path, overrides);
}

std::vector<std::string> case_input_files(const CaseParameters& c) {
  std::vector<std::string> files;
  if (!c.source_file.empty()) files.push_back(c.source_file);
  for (const auto& p : case_schema()) {
    if (p.type != ParameterType::string) continue;
    const std::string& value = c.text(p.key);
    std::error_code ec;
    if (!value.empty() && std::filesystem::is_regular_file(value, ec)) files.push_back(value);
  }
  return files;
}

CaseParameters quickstart_case(const std::vector<std::string>& overrides) {
  return parse_case_text(quickstart_case_text, quickstart_case_name, overrides);
}

CaseParameters default_case(const std::vector<std::string>& overrides) {
  CaseParameters c = parse_case_text("", "", overrides);
  c.source_file.clear();
  return c;
}

std::string case_template() {
  std::string out =
      "# wtsim case file: every parameter with its default. SI units throughout.\n"
      "# Remove what you do not change; unknown keys and out-of-range values are errors.\n";
  // TOML allows a table header once: gather the keys of each section (first-appearance order)
  std::vector<std::string> sections;
  for (const auto& p : case_schema()) {
    const std::string sec = p.key.substr(0, p.key.rfind('.'));
    if (std::find(sections.begin(), sections.end(), sec) == sections.end()) sections.push_back(sec);
  }
  for (const auto& sec : sections) {
    // a table array is shown as one commented-out entry: a case has none unless it says so
    const bool array = table_array_of(sec + ".x") == sec;
    const std::string off = array ? "# " : "";
    out += array ? "\n# [[" + sec + "]]   (one entry per kind; uncomment to use)\n" : "\n[" + sec + "]\n";
    for (const auto& p : case_schema()) {
      const auto dot = p.key.rfind('.');
      if (p.key.substr(0, dot) != sec) continue;
      out += "# " + p.description + "\n#   " + type_name(p.type);
      if (!p.unit.empty() && p.unit != "1") out += ", unit " + p.unit;
      out += ", " + admissible_range(p) + "\n";
      out += off + p.key.substr(dot + 1) + " = " + format_value(p.default_value) + "\n";
    }
  }
  return out;
}

std::string case_reference_markdown() {
  std::string out =
      "# Case-file reference\n\n"
      "Generated by `wtsim config --reference` from the parameter schema (io/parameter_schema.cpp);\n"
      "a test keeps this page identical to it. Case files are TOML; every key is optional (the\n"
      "default applies), unknown keys and out-of-range values are errors. SI units throughout.\n"
      "Any key can be overridden on the command line with `--set key=value`.\n";
  std::string section;
  for (const auto& p : case_schema()) {
    const auto dot = p.key.find('.');
    const std::string sec = p.key.substr(0, dot);
    if (sec != section) {
      out += "\n## [" + sec + "]\n\n| key | type | unit | default | allowed | description |\n|---|---|---|---|---|---|\n";
      section = sec;
    }
    std::string allowed = admissible_range(p);
    out += "| `" + p.key.substr(dot + 1) + "` | " + type_name(p.type) + " | " + (p.unit.empty() ? "" : p.unit) +
           " | `" + format_value(p.default_value) + "` | " + allowed + " | " + p.description + " |\n";
  }
  return out;
}

}  // namespace wtsim::io
