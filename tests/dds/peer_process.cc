#include "peer_process.h"

namespace cograsp {
namespace dds {
namespace testing {
namespace {

test::ChildOptions PipedStdout() {
  test::ChildOptions options;
  options.pipe_stdout = true;
  return options;
}

std::vector<std::string> PeerCommand(const std::vector<std::string>& args) {
  std::vector<std::string> argv{DDS_TEST_PEER};
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

}  // namespace

PeerProcess::PeerProcess(const std::vector<std::string>& args, std::chrono::milliseconds timeout)
    : child_(PeerCommand(args), PipedStdout()) {
  ready_ = child_.WaitForLog("ready\n", timeout);
}

int PeerProcess::Wait(std::chrono::milliseconds timeout) {
  return child_.Wait(timeout) ? child_.wait_status() : -1;
}

}  // namespace testing
}  // namespace dds
}  // namespace cograsp
