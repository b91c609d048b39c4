#include "cograsp/test_support/process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace cograsp::test {
namespace {

using Clock = std::chrono::steady_clock;

// argv[0] as execve wants it: a path as given, a bare name looked up in PATH.
std::string ResolveProgram(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return name;  // execve fails: exit code 127.
}

// The test's environment with @p extra set.
std::vector<std::string> Environment(const std::vector<std::pair<std::string, std::string>>& extra) {
  std::vector<std::string> env;
  for (char** e = environ; e && *e; ++e) {
    bool replaced = false;
    for (const auto& [key, value] : extra) {
      replaced = replaced || std::strncmp(*e, (key + "=").c_str(), key.size() + 1) == 0;
    }
    if (!replaced) env.emplace_back(*e);
  }
  for (const auto& [key, value] : extra) env.push_back(key + "=" + value);
  return env;
}

// Null-terminated pointers into @p strings (which must outlive them).
std::vector<char*> CStrings(std::vector<std::string>& strings) {
  std::vector<char*> pointers;
  for (std::string& s : strings) pointers.push_back(s.data());
  pointers.push_back(nullptr);
  return pointers;
}

// In the child after fork: only async-signal-safe calls (the test may run threads).
[[noreturn]] void ExecChild(const ChildOptions& options, int log_fd, int pipe_write,
                            const char* program, char** argv, char** envp) {
  if (options.own_group) ::setpgid(0, 0);
  if (log_fd >= 0) {
    ::dup2(log_fd, STDOUT_FILENO);
    ::dup2(log_fd, STDERR_FILENO);
  } else if (pipe_write >= 0) {
    ::dup2(pipe_write, STDOUT_FILENO);
  }
  ::execve(program, argv, envp);
  ::_exit(127);
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

ChildProcess::ChildProcess(std::vector<std::string> argv, std::string log_path)
    : ChildProcess(std::move(argv), [&] {
        ChildOptions options;
        options.log_path = std::move(log_path);
        return options;
      }()) {}

ChildProcess::ChildProcess(std::vector<std::string> argv, ChildOptions options)
    : options_(std::move(options)) {
  if (argv.empty()) throw std::runtime_error("ChildProcess: no program given");
  const std::string program = ResolveProgram(argv[0]);
  std::vector<std::string> env = Environment(options_.env);
  std::vector<char*> c_argv = CStrings(argv);
  std::vector<char*> c_env = CStrings(env);
  int log_fd = -1;
  int pipe_fds[2] = {-1, -1};
  if (!options_.log_path.empty()) {
    log_fd = ::open(options_.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log_fd < 0) throw std::runtime_error(options_.log_path + ": cannot open for " + argv[0] + "'s output");
  } else if (options_.pipe_stdout && ::pipe2(pipe_fds, O_CLOEXEC) != 0) {
    throw std::runtime_error(argv[0] + ": pipe failed");
  }
  pid_ = ::fork();
  if (pid_ == 0) ExecChild(options_, log_fd, pipe_fds[1], program.c_str(), c_argv.data(), c_env.data());
  if (options_.own_group && pid_ > 0) ::setpgid(pid_, pid_);  // either side may win the race.
  if (log_fd >= 0) ::close(log_fd);
  if (pipe_fds[1] >= 0) ::close(pipe_fds[1]);
  pipe_fd_ = pipe_fds[0];
  if (pid_ < 0) throw std::runtime_error(argv[0] + ": fork failed");
}

ChildProcess::~ChildProcess() {
  if (running()) {
    Signal(SIGKILL);
    Wait(std::chrono::milliseconds(5000));
  }
  if (pipe_fd_ >= 0) ::close(pipe_fd_);
}

void ChildProcess::Signal(int signal) const {
  if (pid_ <= 0 || code_) return;
  ::kill(options_.own_group ? -pid_ : pid_, signal);
}

std::optional<int> ChildProcess::Wait(std::chrono::milliseconds timeout) {
  const auto until = Clock::now() + timeout;
  while (!code_ && pid_ > 0) {
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      wait_status_ = status;
      code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      break;
    }
    if (Clock::now() >= until) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return code_;
}

bool ChildProcess::running() { return !Wait(std::chrono::milliseconds(0)).has_value(); }

std::string ChildProcess::Log() const {
  return options_.log_path.empty() ? piped_ : ReadFile(options_.log_path);
}

bool ChildProcess::WaitForLog(const std::string& text, std::chrono::milliseconds timeout) {
  return options_.log_path.empty() ? WaitForPipe(text, timeout) : WaitForLogFile(text, timeout);
}

bool ChildProcess::WaitForLogFile(const std::string& text, std::chrono::milliseconds timeout) {
  const auto until = Clock::now() + timeout;
  for (;;) {
    if (Log().find(text) != std::string::npos) return true;
    if (!running() || Clock::now() >= until) return Log().find(text) != std::string::npos;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

bool ChildProcess::WaitForPipe(const std::string& text, std::chrono::milliseconds timeout) {
  const auto until = Clock::now() + timeout;
  while (piped_.find(text) == std::string::npos && pipe_fd_ >= 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now());
    if (left.count() <= 0) break;
    pollfd fd{pipe_fd_, POLLIN, 0};
    if (::poll(&fd, 1, static_cast<int>(left.count())) <= 0) break;
    char buffer[256];
    const ssize_t got = ::read(pipe_fd_, buffer, sizeof(buffer));
    if (got <= 0) {  // end of output: the child closed its stdout.
      ::close(pipe_fd_);
      pipe_fd_ = -1;
      break;
    }
    piped_.append(buffer, static_cast<std::size_t>(got));
  }
  return piped_.find(text) != std::string::npos;
}

std::optional<int> RunToEnd(const std::vector<std::string>& argv, const ChildOptions& options,
                            std::chrono::milliseconds timeout, int timeout_signal,
                            std::chrono::milliseconds grace) {
  ChildProcess child(argv, options);
  if (const auto code = child.Wait(timeout)) return code;
  child.Signal(timeout_signal);
  child.Wait(grace);
  return std::nullopt;  // the destructor kills what is left.
}

std::optional<int> RunToEnd(const std::vector<std::string>& argv, const std::string& log_path,
                            std::chrono::milliseconds timeout) {
  ChildOptions options;
  options.log_path = log_path;
  return RunToEnd(argv, options, timeout, SIGKILL, std::chrono::milliseconds(5000));
}

}  // namespace cograsp::test
