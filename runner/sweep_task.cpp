#include "runner/sweep_task.hpp"

#include <filesystem>

#include "io/input_error.hpp"
#include "runner/member_output.hpp"

namespace wtsim::runner {

SweepTaskResult run_sweep_task(const std::string& manifest_path, std::size_t index, io::ProgressMode progress) {
  const SweepManifest m = read_manifest(manifest_path);
  if (index >= m.members.size())
    throw io::InputError("--index " + std::to_string(index) + ": error: the manifest " + manifest_path + " has " +
                         std::to_string(m.members.size()) + " members (index 0 … " +
                         std::to_string(m.members.size() - 1) + ")");
  const SweepMember& member = m.members[index];
  const SweepDefinition sweep = definition_of(m);
  SweepTaskResult r{resolve_member_case(sweep, member), std::nullopt};
  if (r.case_parameters.sha256() != member.case_sha256)
    throw io::InputError(manifest_path + ": error: member " + std::to_string(index) +
                         ": the resolved case no longer matches the manifest (case_sha256 " +
                         member.case_sha256.substr(0, 12) + "… planned, " + r.case_parameters.sha256().substr(0, 12) +
                         "… now); the base case " + m.base_path + " changed: plan the sweep again");
  if (inspect_member_output(member.output_path, member.case_sha256).complete) return r;

  std::filesystem::create_directories(std::filesystem::path(member.output_path).parent_path());
  RunOptions o;
  o.output_path = member.output_path;
  o.overwrite = true;  // an incomplete earlier attempt (failed, interrupted, killed) is replaced
  o.progress = progress;
  o.command_line = "wtsim sweep task " + manifest_path + " --index " + std::to_string(index);
  o.provenance = {{"sweep_name", m.name},
                  {"sweep_file", m.sweep_file},
                  {"sweep_sha256", m.sweep_sha256},
                  {"sweep_manifest", std::filesystem::absolute(manifest_path).string()},
                  {"sweep_member_index", std::to_string(index)},
                  {"sweep_member_values", describe_member(sweep, member)}};
  r.run = run_case(r.case_parameters, o);
  return r;
}

}  // namespace wtsim::runner
