#pragma once
// Child processes for the process-level tests: cograsp::test::ChildProcess
// (tests/support), started with its stdout and stderr in a log file and killed
// (SIGKILL) if still running at destruction; plus scratch files.

#include <string>

#include "cograsp/test_support/process.h"

namespace cograsp::testing {

/// One child process: Process(argv, log_path).
using Process = test::ChildProcess;

/// Runs a command to completion (at most a time-out, then SIGKILL); its exit code or nullopt.
using test::RunToEnd;

/// A fresh empty directory under the system temporary directory.
std::string FreshDirectory(const std::string& name);

/// Writes @p text to @p path and returns the path.
std::string WriteFile(const std::string& path, const std::string& text);

}  // namespace cograsp::testing
