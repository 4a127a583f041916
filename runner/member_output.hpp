#pragma once
/// Is a sweep member's output file complete? "Complete" = the file opens, run_status is
/// "completed" and its case_sha256 is the one the manifest planned. Resumable runs skip
/// complete members and rerun everything else (missing, running/killed, interrupted, failed,
/// or written for another case).
#include <memory>
#include <string>

#include "io/netcdf_reader.hpp"

namespace wtsim::runner {

struct MemberOutputState {
  bool exists = false;
  bool complete = false;
  std::string run_status;  ///< as in the file; "missing" / "unreadable: …" / "case changed"
  double wall_time = 0.0;  ///< s, wall_time_s attribute (0 if absent)
};

/// `keep_open`: receives the open file of a complete member (collect reads it without opening
/// it again: HDF5 opens dominate collecting many small members).
MemberOutputState inspect_member_output(const std::string& path, const std::string& expected_case_sha256,
                                        std::unique_ptr<io::NetcdfReader>* keep_open = nullptr);

}  // namespace wtsim::runner
