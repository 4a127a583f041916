#include "runner/sweep_manifest.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/input_error.hpp"

namespace wtsim::runner {
namespace fs = std::filesystem;
using nlohmann::json;
namespace {

constexpr const char* format_tag = "wtsim sweep manifest 1";

json to_json(const io::ParameterValue& v) {
  return std::visit([](const auto& x) { return json(x); }, v);
}

/// A swept value read back with the type of its key: integers written for real keys (e.g.
/// 100000.0 → 100000) come back as reals.
io::ParameterValue value_from_json(const std::string& key, const json& j) {
  const auto* spec = io::find_parameter(key);
  const bool real = spec && spec->type == io::ParameterType::real;
  if (j.is_boolean()) return j.get<bool>();
  if (j.is_number_integer() && !real) return static_cast<long long>(j.get<int64_t>());
  if (j.is_number()) return j.get<double>();
  return j.get<std::string>();
}

}  // namespace

std::string SweepManifest::log_path(std::size_t index) const {
  char file[32];
  std::snprintf(file, sizeof file, "member_%06zu.log", index);
  return (fs::path(directory) / "logs" / file).string();
}

SweepManifest make_manifest(const SweepDefinition& sweep, const std::vector<SweepMember>& members,
                            const std::string& directory) {
  SweepManifest m;
  m.sweep_file = fs::absolute(sweep.path).lexically_normal().string();
  m.sweep_sha256 = sweep.sha256;
  m.name = sweep.name;
  m.base_path = fs::absolute(sweep.base_path).lexically_normal().string();
  m.mode = sweep.mode;
  m.directory = directory;
  m.seeds = sweep.seeds;
  m.seed_start = sweep.seed_start;
  m.axes = sweep.axes;
  for (auto& a : m.axes) a.where.clear();
  m.members = members;
  return m;
}

void write_manifest(const SweepManifest& m, const std::string& path) {
  json j;
  j["format"] = format_tag;
  j["sweep_file"] = m.sweep_file;
  j["sweep_sha256"] = m.sweep_sha256;
  j["name"] = m.name;
  j["base"] = m.base_path;
  j["mode"] = m.mode;
  j["directory"] = m.directory;
  j["seeds"] = m.seeds;
  j["seed_start"] = m.seed_start;
  j["axes"] = json::array();
  for (const auto& a : m.axes) {
    json values = json::array();
    for (const auto& v : a.values) values.push_back(to_json(v));
    j["axes"].push_back({{"key", a.key}, {"name", a.name}, {"values", values}});
  }
  j["member_count"] = m.members.size();
  j["members"] = json::array();
  for (const auto& mem : m.members) {
    json e;
    e["index"] = mem.index;
    json values = json::object();
    for (std::size_t k = 0; k < m.axes.size(); ++k) values[m.axes[k].name] = to_json(mem.values[k]);
    e["values"] = values;
    if (m.seeds > 0) {
      e["realization"] = mem.realization;
      e["seed"] = mem.seed;
    }
    e["overrides"] = mem.overrides;
    e["case_sha256"] = mem.case_sha256;
    e["output"] = mem.output_path;
    e["simulated_time_s"] = mem.simulated_time;
    e["records"] = mem.records;
    j["members"].push_back(std::move(e));
  }
  std::error_code ec;
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty()) fs::create_directories(parent, ec);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw io::InputError(path + ": error: cannot write the manifest (directory not writable?)");
    out << j.dump(1) << "\n";
    if (!out.flush()) throw io::InputError(path + ": error: cannot write the manifest");
  }
  fs::rename(tmp, path, ec);  // atomic: a task never reads half a manifest
  if (ec) throw io::InputError(path + ": error: cannot write the manifest: " + ec.message());
}

SweepManifest read_manifest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw io::InputError(path + ": error: cannot open the sweep manifest");
  json j;
  try {
    j = json::parse(in);
    if (j.value("format", "") != format_tag) throw io::InputError(path + ": error: not a wtsim sweep manifest");
    SweepManifest m;
    m.sweep_file = j.at("sweep_file").get<std::string>();
    m.sweep_sha256 = j.at("sweep_sha256").get<std::string>();
    m.name = j.at("name").get<std::string>();
    m.base_path = j.at("base").get<std::string>();
    m.mode = j.at("mode").get<std::string>();
    m.directory = j.at("directory").get<std::string>();
    m.seeds = j.at("seeds").get<long long>();
    m.seed_start = j.at("seed_start").get<long long>();
    for (const auto& a : j.at("axes")) {
      SweepAxis axis;
      axis.key = a.at("key").get<std::string>();
      axis.name = a.at("name").get<std::string>();
      for (const auto& v : a.at("values")) axis.values.push_back(value_from_json(axis.key, v));
      m.axes.push_back(std::move(axis));
    }
    for (const auto& e : j.at("members")) {
      SweepMember mem;
      mem.index = e.at("index").get<std::size_t>();
      for (const auto& a : m.axes) mem.values.push_back(value_from_json(a.key, e.at("values").at(a.name)));
      if (m.seeds > 0) {
        mem.realization = e.at("realization").get<std::size_t>();
        mem.seed = e.at("seed").get<long long>();
      }
      mem.combination = mem.index / std::size_t(m.seeds > 0 ? m.seeds : 1);
      mem.overrides = e.at("overrides").get<std::vector<std::string>>();
      mem.case_sha256 = e.at("case_sha256").get<std::string>();
      mem.output_path = e.at("output").get<std::string>();
      mem.simulated_time = e.at("simulated_time_s").get<double>();
      mem.records = e.at("records").get<double>();
      if (mem.index != m.members.size()) throw io::InputError(path + ": error: members out of order");
      m.members.push_back(std::move(mem));
    }
    return m;
  } catch (const json::exception& e) {
    throw io::InputError(path + ": error: malformed sweep manifest: " + e.what());
  }
}

SweepDefinition definition_of(const SweepManifest& m) {
  SweepDefinition s;
  s.path = m.sweep_file;
  s.sha256 = m.sweep_sha256;
  s.name = m.name;
  s.base_path = m.base_path;
  s.mode = m.mode;
  s.seeds = m.seeds;
  s.seed_start = m.seed_start;
  s.axes = m.axes;
  return s;
}

void check_manifest_matches(const SweepManifest& existing, const SweepManifest& current, const std::string& path) {
  const std::string how = "; use another --dir, or --replan to replace the manifest (outputs of the old plan are then rerun)";
  if (existing.sweep_sha256 != current.sweep_sha256)
    throw io::InputError(path + ": error: manifest does not match the sweep file " + current.sweep_file +
                         " (sweep_sha256 " + existing.sweep_sha256.substr(0, 12) + "… planned, " +
                         current.sweep_sha256.substr(0, 12) + "… now): the sweep file changed after planning" + how);
  if (existing.members.size() != current.members.size())
    throw io::InputError(path + ": error: manifest has " + std::to_string(existing.members.size()) +
                         " members, the sweep now has " + std::to_string(current.members.size()) + how);
  for (std::size_t i = 0; i < current.members.size(); ++i)
    if (existing.members[i].case_sha256 != current.members[i].case_sha256 ||
        existing.members[i].output_path != current.members[i].output_path)
      throw io::InputError(path + ": error: member " + std::to_string(i) +
                           ": its resolved case no longer matches the manifest (case_sha256 " +
                           existing.members[i].case_sha256.substr(0, 12) + "… planned, " +
                           current.members[i].case_sha256.substr(0, 12) + "… now): the base case " +
                           current.base_path + " or a file it uses changed" + how);
}

}  // namespace wtsim::runner
