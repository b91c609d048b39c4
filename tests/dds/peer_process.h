#pragma once
// Starts dds_test_peer as a child process (fork/exec) for the DDS tests.
#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace cograsp {
namespace dds {
namespace testing {

/// A child process running dds_test_peer; killed with SIGKILL if still alive
/// when destroyed.
class PeerProcess {
 public:
  /// Starts the peer with `args` and waits (up to `timeout`) for its "ready"
  /// line; ready() tells whether it came.
  PeerProcess(const std::vector<std::string>& args, std::chrono::milliseconds timeout);
  ~PeerProcess();
  PeerProcess(const PeerProcess&) = delete;
  PeerProcess& operator=(const PeerProcess&) = delete;

  /// True if the peer printed "ready".
  bool ready() const { return ready_; }
  /// Sends `signal_number` to the peer.
  void Signal(int signal_number);
  /// Waits up to `timeout` for the peer to exit; its exit status (as from
  /// waitpid) or -1 on time-out.
  int Wait(std::chrono::milliseconds timeout);

 private:
  pid_t pid_ = -1;
  bool ready_ = false;
  bool reaped_ = false;
};

}  // namespace testing
}  // namespace dds
}  // namespace cograsp
