#pragma once
/// Sweep files (TOML, not case files): a base case, shared overrides, axes combined as a grid
/// or zipped, and an optional number of random-roughness realisations. Parsed and validated
/// like case files (file:line:column, key, range, unit), then expanded into members whose
/// resolved cases are all validated before anything runs.
///
///   [sweep]
///   base = "../quickstart.toml"     # relative to the sweep file
///   mode = "grid"                   # grid | zip
///   seeds = 4                       # realisations: excitation.random.seed = seed_start … +3
///   [sweep.set]                     # overrides shared by all members (case keys)
///   solver.end_time = 0.1
///   [[sweep.axis]]
///   key = "wheelset.speed"          # a case key
///   name = "speed"                  # coordinate name in sweep.nc (default: last key part)
///   values = [27.8, 41.7]           # or start/stop/num [+ spacing = "log"]
#include <cstddef>
#include <string>
#include <vector>

#include "io/case_file.hpp"

namespace wtsim::runner {

struct SweepAxis {
  std::string key;   ///< case key, e.g. "wheelset.speed"
  std::string name;  ///< coordinate name, e.g. "speed"
  std::vector<io::ParameterValue> values;
  std::string where;  ///< "file:line:column" of the [[sweep.axis]] entry, for messages
};

struct SweepDefinition {
  std::string path;         ///< the sweep file as given
  std::string text;         ///< its raw text
  std::string sha256;       ///< of the raw text
  std::string name;         ///< [sweep] name, default: file stem without ".sweep"
  std::string base_path;    ///< base case, resolved against the sweep file's directory
  std::string mode = "grid";
  long long seeds = 0;      ///< 0: no realization dimension
  long long seed_start = 1;
  std::string output_dir;   ///< [sweep] output_dir resolved against the sweep file ("" = unset)
  std::vector<std::string> set;  ///< "key=value" overrides shared by all members, file order
  std::vector<SweepAxis> axes;

  /// Members without the realisations: product (grid) or common length (zip) of the axes.
  [[nodiscard]] std::size_t combination_count() const;
  [[nodiscard]] std::size_t realization_count() const { return seeds > 0 ? std::size_t(seeds) : 1; }
  [[nodiscard]] std::size_t member_count() const { return combination_count() * realization_count(); }
};

/// Reads and validates the sweep file itself (not yet the members). Throws io::InputError
/// with every problem found (unknown keys, empty axes, zip length mismatch, bad spacing, …).
SweepDefinition load_sweep(const std::string& path);

/// The member limit without --force.
constexpr std::size_t max_members_without_force = 100000;

struct SweepMember {
  std::size_t index = 0;        ///< 0 … member_count−1, stable (row-major over axes, realisation last)
  std::size_t combination = 0;  ///< index over the axes only
  std::size_t realization = 0;  ///< 0 … seeds−1 (0 without seeds)
  std::vector<io::ParameterValue> values;  ///< one per axis
  long long seed = 0;           ///< excitation.random.seed when seeds are swept
  std::vector<std::string> overrides;      ///< sweep.set then the axis values (then the seed)
  std::string case_sha256;      ///< of the resolved case
  std::string output_path;      ///< absolute path of the member's NetCDF file
  double simulated_time = 0.0;  ///< s: run-in + end_time
  double records = 0.0;         ///< output records
};

/// The overrides of member `index` (sweep.set, axis values, seed) and its place in the grid.
SweepMember member_layout(const SweepDefinition& sweep, std::size_t index);

/// Resolves the case of one member (base + overrides); errors name the member and its axes.
io::CaseParameters resolve_member_case(const SweepDefinition& sweep, const SweepMember& member);

/// Directory of the sweep's outputs: `dir_option` if given, else [sweep] output_dir, else
/// <name> in the current directory; always absolute.
std::string sweep_directory(const SweepDefinition& sweep, const std::string& dir_option);

/// Every member, each resolved and validated as a case (schema, ranges, integrator options).
/// All problems are collected into one io::InputError naming member and axis. Refuses more
/// than max_members_without_force members unless `force`.
std::vector<SweepMember> expand_sweep(const SweepDefinition& sweep, const std::string& directory, bool force);

/// The model-level checks of `wtsim check` (io::validate_case: model build, cross-key and
/// plausibility constraints, static solve, output size) on every member of an expanded sweep;
/// all problems in one io::InputError naming member and axis values.
void validate_member_models(const SweepDefinition& sweep, const std::vector<SweepMember>& members);

/// "speed = 27.78, pad = 1e8, seed = 3": the swept values of a member, for messages.
std::string describe_member(const SweepDefinition& sweep, const SweepMember& member);

}  // namespace wtsim::runner
