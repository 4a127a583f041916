#include "io/input_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "io/input_error.hpp"

namespace wtsim::io {

void require_readable_file(const std::string& path, const std::string& role) {
  const auto fail = [&](const std::string& reason) {
    throw InputError(path + ": error: cannot open the " + role + ": " + reason);
  };
  if (path.empty()) throw InputError("error: empty file name given for the " + role);
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) fail(std::strerror(errno));
  // std::ifstream opens a directory without error and reads it as empty: refuse it here
  if (S_ISDIR(st.st_mode)) fail("it is a directory, not a file");
  if (::access(path.c_str(), R_OK) != 0) fail(std::strerror(errno));
}

std::ifstream open_input_file(const std::string& path, const std::string& role, std::ios::openmode mode) {
  require_readable_file(path, role);
  std::ifstream in(path, mode);
  if (!in) throw InputError(path + ": error: cannot open the " + role + ": " + std::strerror(errno));
  return in;
}

}  // namespace wtsim::io
