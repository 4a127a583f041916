#include "runner/slurm_array.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "io/input_error.hpp"

namespace wtsim::runner {
namespace fs = std::filesystem;
namespace {

std::string header(const SlurmOptions& o, const std::string& job_name) {
  std::string s = "#!/bin/bash\n";
  s += "#SBATCH --job-name=" + job_name + "\n";
  if (!o.partition.empty()) s += "#SBATCH --partition=" + o.partition + "\n";
  if (!o.time_limit.empty()) s += "#SBATCH --time=" + o.time_limit + "\n";
  s += "#SBATCH --cpus-per-task=" + std::to_string(o.cpus_per_task) + "\n";
  if (!o.memory.empty()) s += "#SBATCH --mem=" + o.memory + "\n";
  if (!o.work_dir.empty()) s += "#SBATCH --chdir=" + o.work_dir + "\n";
  return s;
}

void write_file(const std::string& path, const std::string& text, bool executable) {
  std::error_code ec;
  fs::create_directories(fs::path(path).parent_path(), ec);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out || !(out << text) || !out.flush())
    throw io::InputError(path + ": error: cannot write the Slurm script (directory not writable?)");
  out.close();
  if (executable)
    fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                    fs::perm_options::add, ec);
}

std::string replace_all(std::string s, const std::string& what, const std::string& with) {
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + with.size())) s.replace(p, what.size(), with);
  return s;
}

/// Appends a word to a command line, space-separated.
void append_word(std::string& line, const std::string& word) {
  if (!line.empty()) line += ' ';
  line += word;
}

}  // namespace

std::pair<int, std::string> capture_command(const std::string& command) {
  std::string out;
  FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (!p) return {-1, "cannot run: " + command};
  std::array<char, 4096> buf{};
  while (const std::size_t n = std::fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int status = ::pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

std::string shell_quote(const std::string& word) {
  if (!word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./=:,+@%") ==
                           std::string::npos)
    return word;
  std::string quoted = "'";
  quoted += replace_all(word, "'", "'\\''");
  quoted += '\'';
  return quoted;
}

std::size_t cluster_max_array_size() {
  const auto [rc, out] = capture_command("scontrol show config");
  if (rc == 0) {
    const auto p = out.find("MaxArraySize");
    if (p != std::string::npos) {
      const auto eq = out.find('=', p);
      if (eq != std::string::npos) {
        try {
          const long long n = std::stoll(out.substr(eq + 1));
          if (n > 0) return std::size_t(n);
        } catch (const std::exception&) {
        }
      }
    }
  }
  return 1001;
}

std::vector<SlurmArrayScript> write_array_scripts(const SlurmOptions& options, std::size_t task_count,
                                                  const std::string& command_template, const std::string& script_stem) {
  if (task_count == 0) return {};
  if (options.cpus_per_task < 1) throw io::InputError("--cpus-per-task: error: expected an integer >= 1");
  if (options.max_concurrent < 0) throw io::InputError("--max-concurrent: error: expected an integer >= 0");
  const std::size_t max_size = options.max_array_size > 0 ? options.max_array_size : cluster_max_array_size();
  // array indices must stay below MaxArraySize
  const std::size_t chunk = std::max<std::size_t>(max_size - 1, 1);
  std::vector<SlurmArrayScript> scripts;
  const std::string log_dir = options.log_dir.empty() ? "." : options.log_dir;
  std::error_code ec;
  fs::create_directories(log_dir, ec);
  for (std::size_t first = 0, k = 0; first < task_count; first += chunk, ++k) {
    const std::size_t count = std::min(chunk, task_count - first);
    SlurmArrayScript s{script_stem + "_" + std::to_string(k) + ".sbatch", first, count};
    std::string text = header(options, options.job_name);
    text += "#SBATCH --array=0-" + std::to_string(count - 1) +
            (options.max_concurrent > 0 ? std::string("%") + std::to_string(options.max_concurrent) : std::string()) + "\n";
    text += "#SBATCH --requeue\n";
    text += "#SBATCH --signal=B:TERM@" + std::to_string(options.signal_seconds) + "\n";
    text += "#SBATCH --output=" + log_dir + "/" + options.job_name + "_%A_%a.out\n";
    text += "# tasks " + std::to_string(first) + " … " + std::to_string(first + count - 1) + " of " +
            std::to_string(task_count) + " (written by wtsim)\n";
    text += "export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}\n";
    const std::string index = first == 0 ? "$SLURM_ARRAY_TASK_ID" : "$((SLURM_ARRAY_TASK_ID + " + std::to_string(first) + "))";
    // exec: the batch shell becomes the task, so --signal=B:TERM reaches it
    text += "exec " + replace_all(command_template, "{index}", index) + "\n";
    write_file(s.path, text, true);
    scripts.push_back(s);
  }
  return scripts;
}

std::vector<SlurmArrayScript> write_task_list_scripts(const SlurmOptions& options,
                                                      const std::vector<std::vector<std::string>>& tasks,
                                                      const std::string& script_stem,
                                                      const std::vector<std::string>& log_paths) {
  std::string list;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    std::string line;
    for (const auto& w : tasks[i]) append_word(line, shell_quote(w));
    if (i < log_paths.size() && !log_paths[i].empty()) line += " > " + shell_quote(log_paths[i]) + " 2>&1";
    list += line + "\n";
  }
  const std::string list_path = fs::absolute(script_stem + ".tasks").string();
  write_file(list_path, list, false);
  // bash -c keeps the quoting of the line; exec so that the signal reaches the task
  return write_array_scripts(options, tasks.size(),
                             "bash -c \"exec $(sed -n \"$(({index} + 1))p\" " + shell_quote(list_path) + ")\"",
                             script_stem);
}

void write_single_job_script(const SlurmOptions& options, const std::vector<std::string>& argv,
                             const std::string& script_path) {
  std::string text = header(options, options.job_name);
  const std::string log_dir = options.log_dir.empty() ? "." : options.log_dir;
  text += "#SBATCH --output=" + log_dir + "/" + options.job_name + "_%j.out\n";
  std::string line;
  for (const auto& w : argv) append_word(line, shell_quote(w));
  text += "exec " + line + "\n";
  write_file(script_path, text, true);
}

std::string submit_sbatch(const std::string& script, const std::vector<std::string>& extra_arguments) {
  std::string cmd = "sbatch --parsable";
  for (const auto& a : extra_arguments) append_word(cmd, shell_quote(a));
  append_word(cmd, shell_quote(script));
  const auto [rc, out] = capture_command(cmd);
  if (rc != 0) throw std::runtime_error("sbatch failed (" + cmd + "): " + out);
  std::string id = out.substr(0, out.find_first_of(";\n"));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw std::runtime_error("sbatch printed no job id: " + out);
  return id;
}

}  // namespace wtsim::runner
