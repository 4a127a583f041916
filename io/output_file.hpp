#pragma once
/// Output paths and the space left for them. Every writer (NetCDF run output, small NetCDF
/// datasets, modal cache entries, mesh exports) checks its path here before creating anything,
/// so that a wrong -o says what is wrong with it (directory, missing directory, an input file)
/// instead of the library's "Permission denied".
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace wtsim::io {

/// InputError if `path` is empty, a directory, in a directory that does not exist (or is not a
/// directory), or the same file as one of `inputs`; OutputError if it exists and !overwrite.
void check_output_path(const std::string& path, bool overwrite, const std::vector<std::string>& inputs = {});

struct WritableSpace {
  std::uint64_t bytes;  ///< how much a file at the path can still grow
  int limit_errno;      ///< what writing more would fail with: ENOSPC or EFBIG (file-size limit)
};
/// Space a file at `path` can still grow by: the free space of its file system (including the
/// root reserve when running as root) and the process file-size limit (RLIMIT_FSIZE) minus the
/// file's current size, whichever is smaller.
WritableSpace writable_space(const std::string& path);

/// Writes a text file through `fill` after check_output_path; a failed write (disk full, file
/// too large) removes the incomplete file and throws OutputError naming the path and errno text.
void write_text_file(const std::string& path, bool overwrite, const std::vector<std::string>& inputs,
                     const std::function<void(std::ostream&)>& fill);

/// errno of a failed write when it names the real cause (ENOSPC, EFBIG, EDQUOT, EIO, EROFS,
/// EACCES, EPERM), else 0. NetCDF reports those as "HDF error" or "Permission denied".
int write_errno(int saved_errno);

}  // namespace wtsim::io
