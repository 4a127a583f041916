#include "io/netcdf_status.hpp"

#include <netcdf.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "io/netcdf_writer.hpp"
#include "io/output_file.hpp"

namespace wtsim::io {
namespace {
std::atomic<bool> left_open{false};
}  // namespace

std::string netcdf_error_text(int status, int saved_errno) {
  const int e = write_errno(saved_errno);
  if (e != 0) return std::strerror(e);
  return nc_strerror(status);
}

void check_netcdf(int status, int saved_errno, const std::string& path, const std::string& what) {
  if (status != NC_NOERR) throw OutputError(path + ": " + what + ": " + netcdf_error_text(status, saved_errno));
}

void close_after_failure(int ncid) {
  if (ncid < 0) return;
  if (nc_close(ncid) != NC_NOERR) left_open = true;
}

bool netcdf_file_left_open() { return left_open; }

void exit_process(int code) {
  std::fflush(nullptr);
  if (left_open) std::_Exit(code);
  std::exit(code);
}

}  // namespace wtsim::io
