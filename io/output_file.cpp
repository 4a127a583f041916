#include "io/output_file.hpp"

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "io/input_error.hpp"
#include "io/netcdf_writer.hpp"

namespace wtsim::io {
namespace {
std::string directory_of(const std::string& path) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return dir.empty() ? "." : dir;
}
}  // namespace

void check_output_path(const std::string& path, bool overwrite, const std::vector<std::string>& inputs) {
  if (path.empty()) throw InputError("error: empty output file name");
  const auto fail = [&](const std::string& reason) { throw InputError(path + ": error: cannot write the output file: " + reason); };
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) fail("it is a directory (give a file name)");
  if (!path.empty() && path.back() == '/') fail("the name ends with '/' (give a file name)");
  const std::string dir = directory_of(path);
  struct stat dst {};
  if (::stat(dir.c_str(), &dst) != 0) fail("its directory " + dir + " does not exist (" + std::strerror(errno) + ")");
  if (!S_ISDIR(dst.st_mode)) fail(dir + " is not a directory");
  if (exists) {
    for (const auto& in : inputs) {
      std::error_code ec;
      if (!in.empty() && std::filesystem::equivalent(path, in, ec))
        fail("it is the input file " + in + " (refusing to replace an input; choose another -o)");
    }
    if (!overwrite) throw OutputError(path + ": output file exists (use --overwrite to replace it)");
  }
  if (::access(dir.c_str(), W_OK) != 0) fail("no write permission in " + dir + " (" + std::strerror(errno) + ")");
}

WritableSpace writable_space(const std::string& path) {
  WritableSpace space{UINT64_MAX, ENOSPC};
  struct statvfs vfs {};
  if (::statvfs(directory_of(path).c_str(), &vfs) == 0)
    space.bytes = std::uint64_t(::geteuid() == 0 ? vfs.f_bfree : vfs.f_bavail) * std::uint64_t(vfs.f_frsize);
  struct rlimit limit {};
  if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    struct stat st {};
    const std::uint64_t size = ::stat(path.c_str(), &st) == 0 ? std::uint64_t(st.st_size) : 0;
    const std::uint64_t cap = std::uint64_t(limit.rlim_cur);
    const std::uint64_t left = cap > size ? cap - size : 0;
    if (left < space.bytes) space = {left, EFBIG};
  }
  return space;
}

void write_text_file(const std::string& path, bool overwrite, const std::vector<std::string>& inputs,
                     const std::function<void(std::ostream&)>& fill) {
  check_output_path(path, overwrite, inputs);
  errno = 0;
  std::ofstream out(path, std::ios::trunc);
  if (out) {
    fill(out);
    out.close();  // the last buffer is written here: its failure counts too
  }
  if (!out) {
    const int e = errno;
    std::remove(path.c_str());
    throw OutputError(path + ": cannot write the file: " + (e != 0 ? std::strerror(e) : "write error") +
                      " (the incomplete file was removed)");
  }
}

int write_errno(int saved_errno) {
  switch (saved_errno) {
    case ENOSPC: case EFBIG: case EDQUOT: case EIO: case EROFS: case EACCES: case EPERM:
      return saved_errno;
    default:
      return 0;
  }
}

}  // namespace wtsim::io
