#include "io/modal_cache.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "io/sha256.hpp"

namespace wtsim::io {
namespace {
bool cache_enabled_default = true;
}  // namespace

void set_modal_cache_enabled_by_default(bool enabled) { cache_enabled_default = enabled; }
bool modal_cache_enabled_by_default() { return cache_enabled_default; }

std::string default_cache_directory() {
  if (const char* d = std::getenv("WTSIM_CACHE_DIR"); d && *d) return d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/wtsim";
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.cache/wtsim";
  return ".wtsim-cache";
}

std::string cache_entry_path(const ModalCacheOptions& options, const std::string& kind, const std::string& key) {
  const std::string dir = options.directory.empty() ? default_cache_directory() : options.directory;
  return dir + "/" + kind + "-" + sha256_hex(key).substr(0, 32) + ".nc";
}

std::unique_ptr<NetcdfReader> open_cache_entry(const std::string& path, const std::string& key) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return nullptr;
  try {
    auto nc = std::make_unique<NetcdfReader>(path);
    if (nc->attribute("", "cache_key") == key) return nc;
    // another key with the same 128-bit hash prefix: practically never; rebuilt silently
  } catch (const std::exception& e) {
    note_unusable_cache_entry(path, e.what());
  }
  return nullptr;
}

void note_unusable_cache_entry(const std::string& path, const std::string& reason) {
  std::fprintf(stderr, "note: modal cache entry %s is unreadable (%s); rebuilding it\n", path.c_str(), reason.c_str());
}

bool write_cache_entry(const std::string& path, const std::string& title, const std::string& key,
                       const std::function<void(NetcdfDataset&)>& fill) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  const std::string tmp = path + ".partial." + std::to_string(::getpid());
  try {
    std::filesystem::create_directories(dir);
    {
      NetcdfDataset nc(tmp, true, title);
      nc.set_attribute("cache_key", key);
      fill(nc);
      nc.close();
    }
    std::filesystem::rename(tmp, path);
    return true;
  } catch (const std::exception& e) {  // no permission, not a directory, disk full, …
    std::fprintf(stderr, "warning: modal cache not written (%s); going on without it (--no-cache or WTSIM_CACHE_DIR)\n",
                 e.what());
  }
  std::error_code ec;
  std::filesystem::remove(tmp, ec);
  return false;
}

std::string key_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace wtsim::io
