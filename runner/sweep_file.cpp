#include "runner/sweep_file.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "io/case_validation.hpp"
#include "io/input_error.hpp"
#include "io/model_factory.hpp"
#include "io/sha256.hpp"

namespace wtsim::runner {
namespace fs = std::filesystem;
namespace {

/// Names used by sweep.nc for its own dimensions and variables; an axis may not take them.
const std::set<std::string> reserved_names = {"case",   "realization", "seed",    "wheel",      "band",      "time",
                                              "member", "status",      "records", "run_time",   "band_centre", "band_lower",
                                              "band_upper", "contact_loss_count", "file", "sha256"};  // case_file, case_sha256

class SweepParser {
 public:
  explicit SweepParser(SweepDefinition& s) : s_(s) {}

  void parse(const toml::table& root) {
    for (auto&& [k, node] : root) {
      if (k.str() != "sweep") {
        error(k.source(), "unknown section '" + std::string(k.str()) + "' (a sweep file has only [sweep])");
        continue;
      }
      if (const auto* t = node.as_table())
        parse_sweep(*t);
      else
        error(k.source(), "'sweep' must be a table: [sweep]");
    }
    if (s_.base_path.empty()) error_at(s_.path + ":1:1", "[sweep] base = \"CASE.toml\" is required");
  }

  void finish() const {
    if (errors_.empty()) return;
    std::string msg;
    for (const auto& e : errors_) msg += e + "\n";
    msg += std::to_string(errors_.size()) + (errors_.size() == 1 ? " error" : " errors") + " in " + s_.path;
    throw io::InputError(msg);
  }

  void error(const toml::source_region& r, const std::string& msg) { error_at(where(r), msg); }
  void error_at(const std::string& at, const std::string& msg) { errors_.push_back(at + ": error: " + msg); }

 private:
  std::string where(const toml::source_region& r) const {
    return s_.path + ":" + std::to_string(r.begin.line) + ":" + std::to_string(r.begin.column);
  }

  void parse_sweep(const toml::table& t) {
    for (auto&& [k, node] : t) {
      const std::string key(k.str());
      if (key == "base") {
        if (auto v = node.value_exact<std::string>(); v && !v->empty()) {
          const fs::path p(*v);
          s_.base_path = (p.is_absolute() ? p : fs::path(s_.path).parent_path() / p).lexically_normal().string();
          if (!fs::is_regular_file(s_.base_path))
            error(node.source(), "base = \"" + *v + "\": no such case file (" + s_.base_path + ")");
        } else {
          error(node.source(), "base: expected a case-file path (text, relative to the sweep file)");
        }
      } else if (key == "name") {
        if (auto v = node.value_exact<std::string>(); v && valid_name(*v))
          s_.name = *v;
        else
          error(node.source(), "name: expected text of letters, digits, '_' or '-'");
      } else if (key == "mode") {
        const auto v = node.value_exact<std::string>();
        if (v && (*v == "grid" || *v == "zip"))
          s_.mode = *v;
        else
          error(node.source(), "mode: expected \"grid\" or \"zip\"");
      } else if (key == "seeds" || key == "seed_start") {
        const auto v = node.value_exact<int64_t>();
        const long long lo = key == "seeds" ? 0 : 0;
        if (!v || *v < lo || *v > 2147483647LL) {
          error(node.source(), key + ": expected an integer in [0, 2147483647]" +
                                   std::string(key == "seeds" ? " (realisations of the random roughness)" : ""));
          continue;
        }
        (key == "seeds" ? s_.seeds : s_.seed_start) = *v;
      } else if (key == "output_dir") {
        if (auto v = node.value_exact<std::string>(); v && !v->empty()) {
          const fs::path p(*v);
          s_.output_dir = (p.is_absolute() ? p : fs::path(s_.path).parent_path() / p).lexically_normal().string();
        } else {
          error(node.source(), "output_dir: expected a directory path (text, relative to the sweep file)");
        }
      } else if (key == "set") {
        if (const auto* st = node.as_table())
          parse_set(*st, "");
        else
          error(node.source(), "set: expected a table: [sweep.set]");
      } else if (key == "axis") {
        const auto* arr = node.as_array();
        if (!arr || !arr->is_array_of_tables()) {
          error(node.source(), "axis: expected [[sweep.axis]] tables");
          continue;
        }
        for (const auto& a : *arr) parse_axis(*a.as_table());
      } else {
        error(k.source(), "unknown key '" + key +
                              "' in [sweep] (expected base, name, mode, seeds, seed_start, output_dir, set, axis)");
      }
    }
    if (s_.seeds > 0 && s_.seed_start + s_.seeds - 1 > 2147483647LL)
      error_at(s_.path, "seed_start + seeds - 1 exceeds the largest seed 2147483647");
    if (s_.axes.empty() && s_.seeds == 0)
      error_at(s_.path + ":1:1", "no [[sweep.axis]] and no seeds: nothing to sweep");
    if (s_.mode == "zip" && !s_.axes.empty()) {
      for (const auto& a : s_.axes)
        if (!a.values.empty() && a.values.size() != s_.axes.front().values.size())
          error_at(a.where, "zip axes need equal lengths: '" + a.key + "' has " + std::to_string(a.values.size()) +
                                " values, '" + s_.axes.front().key + "' has " +
                                std::to_string(s_.axes.front().values.size()));
    }
  }

  static bool valid_name(const std::string& n) {
    if (n.empty() || std::isdigit(static_cast<unsigned char>(n[0]))) return false;
    return std::all_of(n.begin(), n.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; });
  }

  /// A case key known to the schema, or an error with a suggestion.
  const io::ParameterSpec* case_key(const std::string& key, const toml::source_region& r, const std::string& what) {
    const auto* spec = io::find_parameter(key);
    if (spec) return spec;
    std::string msg = what + ": unknown case key '" + key + "'";
    const auto near = io::similar_keys(key);
    if (!near.empty()) msg += " (did you mean '" + near.front() + "'?)";
    error(r, msg);
    return nullptr;
  }

  /// A TOML value converted to the key's type (integers accepted for real keys).
  bool convert(const io::ParameterSpec& spec, const toml::node& node, io::ParameterValue& out) {
    switch (spec.type) {
      case io::ParameterType::real:
        if (auto f = node.value_exact<double>()) return out = *f, true;
        if (auto i = node.value_exact<int64_t>()) return out = double(*i), true;
        return false;
      case io::ParameterType::integer:
        if (auto i = node.value_exact<int64_t>()) return out = static_cast<long long>(*i), true;
        return false;
      case io::ParameterType::boolean:
        if (auto b = node.value_exact<bool>()) return out = *b, true;
        return false;
      case io::ParameterType::string:
        if (auto s = node.value_exact<std::string>()) return out = *s, true;
        return false;
    }
    return false;
  }

  std::string expected(const io::ParameterSpec& spec) const {
    return "expected " + io::type_name(spec.type) + " " + io::admissible_range(spec);  // the range names the unit
  }

  void parse_set(const toml::table& t, const std::string& prefix) {
    for (auto&& [k, node] : t) {
      const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      if (const auto* sub = node.as_table()) {
        parse_set(*sub, key);
        continue;
      }
      const auto* spec = case_key(key, k.source(), "[sweep.set]");
      if (!spec) continue;
      io::ParameterValue v;
      if (!convert(*spec, node, v)) {
        error(node.source(), "[sweep.set] " + key + ": " + expected(*spec));
        continue;
      }
      s_.set.push_back(key + "=" + io::format_value(v));
    }
  }

  void parse_axis(const toml::table& t) {
    SweepAxis axis;
    axis.where = where(t.source());
    const std::string label = "axis " + std::to_string(s_.axes.size() + 1);
    const toml::node* values = nullptr;
    const toml::node *start = nullptr, *stop = nullptr, *num = nullptr, *spacing = nullptr;
    const io::ParameterSpec* spec = nullptr;
    for (auto&& [k, node] : t) {
      const std::string key(k.str());
      if (key == "key") {
        const auto v = node.value_exact<std::string>();
        if (!v) {
          error(node.source(), label + ": key: expected a case key (text), e.g. \"wheelset.speed\"");
          continue;
        }
        axis.key = *v;
        spec = case_key(*v, node.source(), label);
      } else if (key == "name") {
        const auto v = node.value_exact<std::string>();
        if (!v || !valid_name(*v) || v->find('-') != std::string::npos)
          error(node.source(), label + ": name: expected an identifier (letters, digits, '_')");
        else
          axis.name = *v;
      } else if (key == "values") {
        values = &node;
      } else if (key == "start") {
        start = &node;
      } else if (key == "stop") {
        stop = &node;
      } else if (key == "num") {
        num = &node;
      } else if (key == "spacing") {
        spacing = &node;
      } else {
        error(k.source(), label + ": unknown key '" + key + "' (expected key, name, values, start, stop, num, spacing)");
      }
    }
    if (axis.key.empty()) error_at(axis.where, label + ": key = \"section.parameter\" is required");
    if (axis.name.empty() && !axis.key.empty()) axis.name = axis.key.substr(axis.key.rfind('.') + 1);
    if (reserved_names.count(axis.name))
      error_at(axis.where, label + ": name '" + axis.name + "' is reserved in sweep.nc; set name = \"...\"");
    for (const auto& other : s_.axes) {
      if (other.key == axis.key) error_at(axis.where, label + ": key '" + axis.key + "' is already swept by another axis");
      if (other.name == axis.name) error_at(axis.where, label + ": name '" + axis.name + "' is used by another axis");
    }
    if (s_.seeds > 0 && axis.key == "excitation.random.seed")
      error_at(axis.where, label + ": excitation.random.seed is swept by seeds = " + std::to_string(s_.seeds));
    if (spec) {
      if (values && (start || stop || num || spacing))
        error_at(axis.where, label + " (" + axis.key + "): give either values or start/stop/num, not both");
      else if (values)
        read_values(axis, *spec, *values, label);
      else if (start || stop || num)
        read_range(axis, *spec, start, stop, num, spacing, label);
      else
        error_at(axis.where, label + " (" + axis.key + "): values = [...] or start/stop/num is required");
    }
    s_.axes.push_back(std::move(axis));
  }

  void read_values(SweepAxis& axis, const io::ParameterSpec& spec, const toml::node& node, const std::string& label) {
    const auto* arr = node.as_array();
    if (!arr) return error(node.source(), label + " (" + axis.key + "): values: expected an array");
    if (arr->empty()) return error(node.source(), label + " (" + axis.key + "): values is empty (an axis needs at least one value)");
    for (const auto& el : *arr) {
      io::ParameterValue v;
      if (!convert(spec, el, v)) {
        std::ostringstream shown;
        el.visit([&](auto&& n) { shown << n; });
        error(el.source(), label + " (" + axis.key + "): value " + shown.str() + ": " + expected(spec));
        continue;
      }
      axis.values.push_back(v);
    }
  }

  void read_range(SweepAxis& axis, const io::ParameterSpec& spec, const toml::node* start, const toml::node* stop,
                  const toml::node* num, const toml::node* spacing, const std::string& label) {
    const std::string what = label + " (" + axis.key + ")";
    if (spec.type != io::ParameterType::real)
      return error_at(axis.where, what + ": start/stop/num needs a real-valued key; use values = [...]");
    if (!start || !stop || !num) return error_at(axis.where, what + ": start, stop and num are all required");
    auto number = [](const toml::node* n) -> std::optional<double> {
      if (auto f = n->value_exact<double>()) return *f;
      if (auto i = n->value_exact<int64_t>()) return double(*i);
      return std::nullopt;
    };
    const auto a = number(start), b = number(stop);
    const auto n = num->value_exact<int64_t>();
    bool log = false;
    if (spacing) {
      const auto sp = spacing->value_exact<std::string>();
      if (!sp || (*sp != "linear" && *sp != "log"))
        return error(spacing->source(), what + ": spacing: expected \"linear\" or \"log\"");
      log = *sp == "log";
    }
    if (!a) return error(start->source(), what + ": start: expected a number (unit " + spec.unit + ")");
    if (!b) return error(stop->source(), what + ": stop: expected a number (unit " + spec.unit + ")");
    if (!n || *n < 1 || *n > 1000000) return error(num->source(), what + ": num: expected an integer in [1, 1000000]");
    if (log && !(*a > 0.0 && *b > 0.0)) return error_at(axis.where, what + ": spacing = \"log\" needs start > 0 and stop > 0");
    for (int64_t i = 0; i < *n; ++i) {
      const double f = *n == 1 ? 0.0 : double(i) / double(*n - 1);
      // end points exact, so that ds.sel(name=stop) finds the value the user wrote
      double x = i == 0 ? *a : i == *n - 1 ? *b : log ? *a * std::pow(*b / *a, f) : *a + f * (*b - *a);
      axis.values.emplace_back(x);
    }
  }

  SweepDefinition& s_;
  std::vector<std::string> errors_;
};

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw io::InputError(path + ": error: cannot open the sweep file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string value_text(const io::ParameterValue& v) { return io::format_value(v); }

}  // namespace

std::size_t SweepDefinition::combination_count() const {
  if (axes.empty()) return 1;
  if (mode == "zip") return axes.front().values.size();
  std::size_t n = 1;
  for (const auto& a : axes) n *= std::max<std::size_t>(a.values.size(), 1);
  return n;
}

SweepDefinition load_sweep(const std::string& path) {
  SweepDefinition s;
  s.path = path;
  s.text = read_text(path);
  s.sha256 = io::sha256_hex(s.text);
  std::string stem = fs::path(path).filename().string();
  for (const char* ext : {".toml", ".sweep"})
    if (stem.size() > std::strlen(ext) && stem.substr(stem.size() - std::strlen(ext)) == ext)
      stem.resize(stem.size() - std::strlen(ext));
  s.name = stem;
  SweepParser parser(s);
  try {
    parser.parse(toml::parse(s.text, path));
  } catch (const toml::parse_error& e) {
    parser.error(e.source(), "TOML syntax: " + std::string(e.description()));
  }
  parser.finish();
  return s;
}

SweepMember member_layout(const SweepDefinition& sweep, std::size_t index) {
  SweepMember m;
  m.index = index;
  const std::size_t nr = sweep.realization_count();
  m.combination = index / nr;
  m.realization = index % nr;
  m.overrides = sweep.set;
  std::size_t rest = m.combination;
  m.values.resize(sweep.axes.size());
  // row-major: the last axis varies fastest (grid); every axis takes the same position (zip)
  for (std::size_t k = sweep.axes.size(); k-- > 0;) {
    const auto& axis = sweep.axes[k];
    std::size_t pos = m.combination;
    if (sweep.mode == "grid") {
      pos = rest % axis.values.size();
      rest /= axis.values.size();
    }
    m.values[k] = axis.values[pos];
  }
  for (std::size_t k = 0; k < sweep.axes.size(); ++k)
    m.overrides.push_back(sweep.axes[k].key + "=" + value_text(m.values[k]));
  if (sweep.seeds > 0) {
    m.seed = sweep.seed_start + static_cast<long long>(m.realization);
    m.overrides.push_back("excitation.random.seed=" + std::to_string(m.seed));
  }
  return m;
}

std::string describe_member(const SweepDefinition& sweep, const SweepMember& member) {
  std::string out;
  for (std::size_t k = 0; k < sweep.axes.size(); ++k)
    out += (out.empty() ? "" : ", ") + sweep.axes[k].name + " = " + value_text(member.values[k]);
  if (sweep.seeds > 0) out += (out.empty() ? "" : ", ") + std::string("seed = ") + std::to_string(member.seed);
  return out;
}

namespace {

/// An input error of one member, prefixed with the member index and its swept values.
io::InputError member_error(const SweepDefinition& sweep, const SweepMember& member, const io::InputError& e) {
  std::string axes;
  for (std::size_t k = 0; k < sweep.axes.size(); ++k)
    axes += (axes.empty() ? "" : ", ") + std::string("axis '") + sweep.axes[k].key + "' = " + value_text(member.values[k]);
  return io::InputError(sweep.path + ": error: member " + std::to_string(member.index) +
                        (axes.empty() ? "" : " (" + axes + ")") +
                        (sweep.seeds > 0 ? " seed " + std::to_string(member.seed) : "") + ":\n" + e.what());
}

/// Runs `check` on every member; all problems (the first 10 in full) in one InputError.
template <class Members, class Check>
void check_members(const SweepDefinition& sweep, Members& members, const Check& check) {
  std::vector<std::string> problems;
  std::size_t failed = 0;
  for (auto& m : members) {
    try {
      check(m);
    } catch (const io::InputError& e) {
      if (++failed <= 10) problems.push_back(e.what());
    }
  }
  if (failed == 0) return;
  std::string msg;
  for (const auto& p : problems) msg += p + "\n";
  if (failed > problems.size()) msg += "... and " + std::to_string(failed - problems.size()) + " more members\n";
  msg += std::to_string(failed) + " of " + std::to_string(members.size()) + " members invalid in " + sweep.path +
         "; nothing run";
  throw io::InputError(msg);
}

}  // namespace

io::CaseParameters resolve_member_case(const SweepDefinition& sweep, const SweepMember& member) {
  try {
    auto c = io::load_case(sweep.base_path, member.overrides);
    if (sweep.seeds > 0 && c.text("excitation.type") != "random")
      c.reject("excitation.type", "seeds = " + std::to_string(sweep.seeds) +
                                      " sweeps excitation.random.seed, which needs excitation.type = \"random\"");
    (void)io::integrator_options(c);  // constraints between solver keys
    return c;
  } catch (const io::InputError& e) {
    throw member_error(sweep, member, e);
  }
}

std::string sweep_directory(const SweepDefinition& sweep, const std::string& dir_option) {
  const std::string dir = !dir_option.empty() ? dir_option : !sweep.output_dir.empty() ? sweep.output_dir : sweep.name;
  return fs::absolute(dir).lexically_normal().string();
}

std::vector<SweepMember> expand_sweep(const SweepDefinition& sweep, const std::string& directory, bool force) {
  const std::size_t n = sweep.member_count();
  if (n > max_members_without_force && !force)
    throw io::InputError(sweep.path + ": error: the sweep has " + std::to_string(n) + " members, more than " +
                         std::to_string(max_members_without_force) + "; pass --force if that is intended");
  // shared overrides first, so that a bad [sweep.set] is reported once, not per member
  try {
    (void)io::load_case(sweep.base_path, sweep.set);
  } catch (const io::InputError& e) {
    throw io::InputError(sweep.path + ": error: [sweep.set] on base " + sweep.base_path + ":\n" + e.what());
  }
  std::vector<SweepMember> members;
  members.reserve(n);
  char name[32];
  for (std::size_t i = 0; i < n; ++i) {
    members.push_back(member_layout(sweep, i));
    std::snprintf(name, sizeof name, "member_%06zu.nc", i);
    members.back().output_path = (fs::path(directory) / "members" / name).string();
  }
  check_members(sweep, members, [&](SweepMember& m) {
    const auto c = resolve_member_case(sweep, m);
    m.case_sha256 = c.sha256();
    m.simulated_time = c.real("solver.end_time") + c.real("solver.run_in_distance") / c.real("wheelset.speed");
    m.records = std::floor(c.real("solver.end_time") * c.real("output.rate") + 1e-9) + 1;
  });
  return members;
}

void validate_member_models(const SweepDefinition& sweep, const std::vector<SweepMember>& members) {
  check_members(sweep, members, [&](const SweepMember& m) {
    const auto c = resolve_member_case(sweep, m);
    try {
      (void)io::validate_case(c, m.output_path);
    } catch (const io::InputError& e) {
      throw member_error(sweep, m, e);
    }
  });
}

}  // namespace wtsim::runner
