#pragma once
/// The modal cache: computed modal bases stored as NetCDF files named by the SHA-256 of a
/// canonical text of every input that affects them ("key"), reused when the key matches.
/// Entries are written under a temporary name and renamed, so a concurrent reader never sees a
/// half-written file. The cache is only an optimisation: an unreadable entry is rebuilt with a
/// one-line note, and a cache that cannot be written (no permission, disk full) gives one
/// warning and the run goes on without it.
#include <functional>
#include <memory>
#include <string>

#include "io/netcdf_dataset.hpp"
#include "io/netcdf_reader.hpp"

namespace wtsim::io {

/// Process-wide default of ModalCacheOptions::enabled (`wtsim --no-cache` sets it false).
void set_modal_cache_enabled_by_default(bool enabled);
bool modal_cache_enabled_by_default();

struct ModalCacheOptions {
  bool enabled = modal_cache_enabled_by_default();
  std::string directory;  ///< "" → $WTSIM_CACHE_DIR, else $XDG_CACHE_HOME/wtsim, else ~/.cache/wtsim
};

std::string default_cache_directory();
/// <directory>/<kind>-<first 32 hex digits of sha256(key)>.nc
std::string cache_entry_path(const ModalCacheOptions& options, const std::string& kind, const std::string& key);
/// The entry opened for reading if it exists and was written for exactly this key, else null
/// (after a note on stderr when the file exists but cannot be read).
std::unique_ptr<NetcdfReader> open_cache_entry(const std::string& path, const std::string& key);
/// Notes on stderr that an entry that opened could not be used (missing or inconsistent
/// variables) and is rebuilt.
void note_unusable_cache_entry(const std::string& path, const std::string& reason);
/// Writes an entry atomically: `fill` adds the variables to a dataset whose key attribute is set.
/// Never throws for file-system problems: returns false after a warning on stderr.
bool write_cache_entry(const std::string& path, const std::string& title, const std::string& key,
                       const std::function<void(NetcdfDataset&)>& fill);
/// %.17g: the exact text of a number for cache keys.
std::string key_number(double v);

}  // namespace wtsim::io
