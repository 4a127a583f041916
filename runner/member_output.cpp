#include "runner/member_output.hpp"

#include <filesystem>


namespace wtsim::runner {

MemberOutputState inspect_member_output(const std::string& path, const std::string& expected_case_sha256,
                                        std::unique_ptr<io::NetcdfReader>* keep_open) {
  MemberOutputState s;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    s.run_status = "missing";
    return s;
  }
  s.exists = true;
  try {
    auto reader = std::make_unique<io::NetcdfReader>(path);
    const io::NetcdfReader& nc = *reader;
    s.run_status = nc.attribute("", "run_status");
    const std::string sha = nc.attribute("", "case_sha256");
    try {
      s.wall_time = std::stod(nc.attribute("", "wall_time_s"));
    } catch (const std::exception&) {  // a run killed before the end has none
    }
    if (sha != expected_case_sha256) {
      s.run_status = "case changed (file written for case_sha256 " + sha.substr(0, 12) + "…)";
      return s;
    }
    s.complete = s.run_status == "completed";
    if (s.complete && keep_open) *keep_open = std::move(reader);
  } catch (const std::exception& e) {
    s.run_status = std::string("unreadable: ") + e.what();
  }
  return s;
}

}  // namespace wtsim::runner
