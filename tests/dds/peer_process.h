#pragma once
// Starts dds_test_peer as a child process for the DDS tests (a
// cograsp::test::ChildProcess with its stdout in a pipe).
#include <chrono>
#include <string>
#include <vector>

#include "cograsp/test_support/process.h"

namespace cograsp {
namespace dds {
namespace testing {

/// A child process running dds_test_peer; killed with SIGKILL if still alive
/// when destroyed. Its stderr stays the test's.
class PeerProcess {
 public:
  /// Starts the peer with `args` and waits (up to `timeout`) for its "ready"
  /// line; ready() tells whether it came.
  PeerProcess(const std::vector<std::string>& args, std::chrono::milliseconds timeout);

  /// True if the peer printed "ready".
  bool ready() const { return ready_; }
  /// The peer's process id (a status peer's AgentStatus.message is "pid N").
  pid_t pid() const { return child_.pid(); }
  /// Sends `signal_number` to the peer.
  void Signal(int signal_number) { child_.Signal(signal_number); }
  /// Waits up to `timeout` for the peer to exit; its exit status (as from
  /// waitpid) or -1 on time-out.
  int Wait(std::chrono::milliseconds timeout);

 private:
  test::ChildProcess child_;
  bool ready_ = false;
};

}  // namespace testing
}  // namespace dds
}  // namespace cograsp
