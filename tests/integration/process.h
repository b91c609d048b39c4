#pragma once
// A child process for process-level tests: started with fork/exec, its stdout
// and stderr in a log file, killed (SIGKILL) if still running at destruction.

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace cograsp::testing {

/// One child process.
class Process {
 public:
  /// Starts @p argv[0] with @p argv; output goes to @p log_path.
  Process(std::vector<std::string> argv, std::string log_path);
  ~Process();
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  /// Sends @p signal.
  void Signal(int signal) const;
  /// Waits up to @p timeout for the exit; the exit code (128+N for signal N), or
  /// nullopt on time-out.
  std::optional<int> Wait(std::chrono::milliseconds timeout);
  /// True while it runs.
  bool running();
  /// The log so far.
  std::string Log() const;
  /// Waits until the log contains @p text; false on time-out or exit.
  bool WaitForLog(const std::string& text, std::chrono::milliseconds timeout);

 private:
  pid_t pid_ = -1;
  std::string log_path_;
  std::optional<int> code_;
};

/// Runs a command to completion (at most @p timeout); its exit code or nullopt.
std::optional<int> RunToEnd(const std::vector<std::string>& argv, const std::string& log_path,
                            std::chrono::milliseconds timeout);

/// A fresh empty directory under the system temporary directory.
std::string FreshDirectory(const std::string& name);

/// Writes @p text to @p path and returns the path.
std::string WriteFile(const std::string& path, const std::string& text);

}  // namespace cograsp::testing
