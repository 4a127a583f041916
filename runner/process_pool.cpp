#include "runner/process_pool.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace wtsim::runner {
namespace {

using Clock = std::chrono::steady_clock;

/// fork + execv with stdout/stderr redirected; returns the child pid or -1 (errno set).
pid_t spawn(const ProcessTask& task) {
  std::vector<char*> args;
  for (const auto& a : task.argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const char* log = task.log_path.empty() ? "/dev/null" : task.log_path.c_str();
  const int fd = ::open(log, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return -1;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    ::signal(SIGPIPE, SIG_DFL);
    ::execv(args[0], args.data());
    const std::string msg = std::string("cannot execute ") + args[0] + ": " + std::strerror(errno) + "\n";
    [[maybe_unused]] auto n = ::write(STDERR_FILENO, msg.data(), msg.size());
    ::_exit(127);
  }
  const int saved = errno;
  ::close(fd);
  errno = saved;
  return pid;
}

}  // namespace

std::string log_tail(const std::string& path, std::size_t max_lines) {
  if (path.empty()) return {};
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    lines.push_back(line);
    if (lines.size() > max_lines) lines.erase(lines.begin());
  }
  std::string out;
  for (const auto& l : lines) out += (out.empty() ? "" : "\n") + l;
  return out;
}

std::vector<ProcessOutcome> run_process_pool(const std::vector<ProcessTask>& tasks, int jobs,
                                             const TaskFinished& on_finished,
                                             const std::function<bool()>& stop_requested) {
  if (jobs < 1) throw std::invalid_argument("process pool: jobs must be >= 1");
  std::vector<ProcessOutcome> outcomes(tasks.size());
  struct Running {
    pid_t pid;
    std::size_t index;
    Clock::time_point start;
  };
  std::vector<Running> running;
  std::size_t next = 0;
  bool stopping = false;

  auto finish = [&](std::size_t i) {
    if (on_finished) on_finished(i, outcomes[i]);
  };

  while (next < tasks.size() || !running.empty()) {
    if (!stopping && stop_requested && stop_requested()) {
      stopping = true;
      for (const auto& r : running) ::kill(r.pid, SIGTERM);
    }
    while (!stopping && next < tasks.size() && static_cast<int>(running.size()) < jobs) {
      const std::size_t i = next++;
      const pid_t pid = spawn(tasks[i]);
      if (pid < 0) {
        outcomes[i].message = "cannot start: " + std::string(std::strerror(errno)) +
                              (tasks[i].log_path.empty() ? "" : " (log " + tasks[i].log_path + ")");
        finish(i);
        continue;
      }
      outcomes[i].started = true;
      running.push_back({pid, i, Clock::now()});
    }
    if (stopping && running.empty()) break;
    if (running.empty()) continue;

    int status = 0;
    const pid_t done = ::waitpid(-1, &status, WNOHANG);
    if (done == 0 || (done < 0 && errno == EINTR)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    if (done < 0) throw std::runtime_error(std::string("process pool: waitpid: ") + std::strerror(errno));
    const auto it = std::find_if(running.begin(), running.end(), [&](const Running& r) { return r.pid == done; });
    if (it == running.end()) continue;  // not one of ours
    ProcessOutcome& o = outcomes[it->index];
    o.wall_time = std::chrono::duration<double>(Clock::now() - it->start).count();
    if (WIFEXITED(status)) o.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) o.signal = WTERMSIG(status);
    if (!o.succeeded()) o.message = log_tail(tasks[it->index].log_path);
    const std::size_t index = it->index;
    running.erase(it);
    finish(index);
  }
  for (std::size_t i = next; i < tasks.size(); ++i) outcomes[i].message = "not started (stopped)";
  return outcomes;
}

std::string self_executable_path() {
  std::vector<char> buf(4096);
  const ssize_t n = ::readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  if (n <= 0) throw std::runtime_error("cannot resolve /proc/self/exe");
  return std::string(buf.data(), static_cast<std::size_t>(n));
}

int available_cores() {
  const long n = ::sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? static_cast<int>(n) : 1;
}

}  // namespace wtsim::runner
