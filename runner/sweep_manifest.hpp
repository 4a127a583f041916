#pragma once
/// The sweep manifest (JSON): what `sweep plan -o` writes and what every `sweep task` (local
/// pool or Slurm array task) reads. One entry per member, in index order: swept values, the
/// overrides that make its case from the base, the resolved case's sha256, output and log
/// paths. With the sweep file's sha256 it lets run/slurm/collect detect a sweep file or a
/// base case that changed after planning.
#include <string>
#include <vector>

#include "runner/sweep_file.hpp"

namespace wtsim::runner {

struct SweepManifest {
  std::string sweep_file;    ///< absolute path
  std::string sweep_sha256;
  std::string name, base_path, mode, directory;
  long long seeds = 0, seed_start = 1;
  std::vector<SweepAxis> axes;  ///< key, name, values (where is empty)
  std::vector<SweepMember> members;

  [[nodiscard]] std::string log_path(std::size_t index) const;  ///< <directory>/logs/member_NNNNNN.log
};

/// The manifest of an expanded sweep.
SweepManifest make_manifest(const SweepDefinition& sweep, const std::vector<SweepMember>& members,
                            const std::string& directory);

/// Writes the manifest (creating parent directories); throws io::InputError if the location
/// cannot be written (an input problem: the directory the user chose).
void write_manifest(const SweepManifest& m, const std::string& path);
/// Reads a manifest; throws io::InputError for a missing or malformed file.
SweepManifest read_manifest(const std::string& path);

/// The sweep definition rebuilt from a manifest (for collect/tasks: axes, seeds, paths).
SweepDefinition definition_of(const SweepManifest& m);

/// Throws io::InputError (exit 2) if `existing` was planned from another sweep file text or
/// another base case than `current` (a member's case hash differs): running would mix or
/// overwrite results. The message names the first differing member and how to proceed.
void check_manifest_matches(const SweepManifest& existing, const SweepManifest& current, const std::string& path);

}  // namespace wtsim::runner
