#pragma once
/// Opening user input files (case files, profile, roughness, outline and sleeper files): a
/// path that is missing, a directory or unreadable is an InputError that says which, naming
/// the file and its role, never an empty read that silently falls back to defaults.
#include <fstream>
#include <string>

namespace wtsim::io {

/// Throws InputError "<path>: error: cannot open the <role>: <reason>" unless `path` is a
/// readable regular file (or a character device / pipe such as /dev/stdin).
void require_readable_file(const std::string& path, const std::string& role);
/// require_readable_file, then the opened stream.
std::ifstream open_input_file(const std::string& path, const std::string& role,
                              std::ios::openmode mode = std::ios::in);

}  // namespace wtsim::io
