#pragma once
/// NetCDF status codes as user-facing errors, and closing a file after a write failure.
/// NetCDF reports a full disk as "NetCDF: HDF error" (and a failed create as "Permission
/// denied" whatever the cause); the errno left by the failing write system call says what
/// really happened ("No space left on device", "File too large"), so it is reported instead.
#include <string>

namespace wtsim::io {

/// Throws OutputError "<path>: <what>: <reason>" if status != NC_NOERR. `saved_errno` is errno
/// read right after the NetCDF call.
void check_netcdf(int status, int saved_errno, const std::string& path, const std::string& what);
/// The reason text check_netcdf would use.
std::string netcdf_error_text(int status, int saved_errno);

/// Closes a NetCDF file after a failed write, ignoring further errors. When the close itself
/// fails HDF5 keeps the file open and its exit handler would crash on it (segfault at exit):
/// that is recorded so that the process can end without running the handler.
void close_after_failure(int ncid);
/// True after close_after_failure could not close a file (see exit_process).
bool netcdf_file_left_open();
/// Ends the process with `code`: flushes stdio, then std::_Exit if a file was left open, else
/// std::exit (normal library clean-up).
[[noreturn]] void exit_process(int code);

}  // namespace wtsim::io
