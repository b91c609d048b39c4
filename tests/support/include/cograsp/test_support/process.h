#pragma once
/// @file Child processes for process-level tests: started with fork/exec, their
/// output captured (a log file, or stdout through a pipe), waited for with
/// time-outs, signalled (optionally as a whole process group), and killed with
/// SIGKILL if still running when the object goes.

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cograsp::test {

/// How a child is started.
struct ChildOptions {
  /// stdout and stderr go to this file (created or truncated). Empty: the
  /// child keeps the test's stdout and stderr, unless pipe_stdout.
  std::string log_path;
  /// Without a log file: the child's stdout goes into a pipe that Log() and
  /// WaitForLog() read; its stderr stays the test's.
  bool pipe_stdout = false;
  /// Variables set in the child's environment (added to, or replacing, the test's).
  std::vector<std::pair<std::string, std::string>> env;
  /// The child leads a new process group: Signal() and the final SIGKILL reach
  /// every process it starts.
  bool own_group = false;
};

/// One child process. argv[0] is a path, or a program name looked up in PATH.
class ChildProcess {
 public:
  /// Starts @p argv as @p options say. Throws std::runtime_error (naming the
  /// program or log file) when it cannot be started; an exec failure shows as
  /// exit code 127.
  ChildProcess(std::vector<std::string> argv, ChildOptions options);
  /// Starts @p argv with stdout and stderr in @p log_path.
  ChildProcess(std::vector<std::string> argv, std::string log_path);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// The child's process id (and process group id with own_group).
  pid_t pid() const { return pid_; }
  /// Sends @p signal (to the whole group with own_group); nothing once reaped.
  void Signal(int signal) const;
  /// Waits up to @p timeout for the exit; the exit code (128+N for signal N),
  /// or nullopt on time-out.
  std::optional<int> Wait(std::chrono::milliseconds timeout);
  /// The raw waitpid status of the exit; valid once Wait returned a code.
  int wait_status() const { return wait_status_; }
  /// True while it runs (reaps it when it has exited).
  bool running();
  /// The output so far: the log file, or what WaitForLog read from the pipe.
  std::string Log() const;
  /// Waits until the output contains @p text; false on time-out, or when the
  /// child exited (log file) or closed its stdout (pipe) without writing it.
  bool WaitForLog(const std::string& text, std::chrono::milliseconds timeout);

 private:
  bool WaitForLogFile(const std::string& text, std::chrono::milliseconds timeout);
  bool WaitForPipe(const std::string& text, std::chrono::milliseconds timeout);

  ChildOptions options_;
  pid_t pid_ = -1;
  int pipe_fd_ = -1;
  std::string piped_;
  std::optional<int> code_;
  int wait_status_ = 0;
};

/// Runs @p argv to completion, at most @p timeout: its exit code, or nullopt on
/// time-out. On time-out it sends @p timeout_signal (to the group with
/// own_group), gives the child @p grace to exit, then kills it with SIGKILL.
std::optional<int> RunToEnd(const std::vector<std::string>& argv, const ChildOptions& options,
                            std::chrono::milliseconds timeout, int timeout_signal,
                            std::chrono::milliseconds grace);

/// Runs @p argv to completion with its output in @p log_path, at most
/// @p timeout (then SIGKILL): its exit code or nullopt.
std::optional<int> RunToEnd(const std::vector<std::string>& argv, const std::string& log_path,
                            std::chrono::milliseconds timeout);

}  // namespace cograsp::test
