// cograsp::test::ChildProcess and RunToEnd: exit codes, output capture (log file,
// stdout pipe), environment, process groups and time-outs.
#include "cograsp/test_support/process.h"

#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "cograsp/test_support/support.h"

namespace cograsp::test {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

ChildOptions LogTo(const std::string& path) {
  ChildOptions options;
  options.log_path = path;
  return options;
}

// True while process @p pid exists and is not a zombie.
bool Alive(const std::string& pid) {
  std::ifstream stat("/proc/" + pid + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const auto close = line.rfind(')');
  return close == std::string::npos || line.compare(close + 1, 3, " Z ") != 0;
}

// True once process @p pid has ended (waits up to 10 s for that).
bool Ended(const std::string& pid) {
  for (int i = 0; i < 200 && Alive(pid); ++i) std::this_thread::sleep_for(milliseconds(50));
  return !Alive(pid);
}

TEST(ChildProcess, ExitCodeAndBothStreamsInTheLog) {
  ScratchDir dir("cograsp_process");
  ChildProcess child({"sh", "-c", "echo out; echo err >&2; exit 3"}, dir.path() + "/a.log");
  EXPECT_EQ(child.Wait(seconds(30)), 3);
  EXPECT_TRUE(WIFEXITED(child.wait_status()));
  EXPECT_EQ(child.Log(), "out\nerr\n");
  EXPECT_FALSE(child.running());
}

TEST(ChildProcess, SignalGivesCode128PlusN) {
  ScratchDir dir("cograsp_process");
  ChildProcess child({"sleep", "60"}, dir.path() + "/a.log");
  EXPECT_TRUE(child.running());
  child.Signal(SIGTERM);
  EXPECT_EQ(child.Wait(seconds(30)), 128 + SIGTERM);
  EXPECT_TRUE(WIFSIGNALED(child.wait_status()));
  EXPECT_EQ(WTERMSIG(child.wait_status()), SIGTERM);
}

TEST(ChildProcess, WaitTimesOutWhileItRuns) {
  ScratchDir dir("cograsp_process");
  ChildProcess child({"sleep", "60"}, dir.path() + "/a.log");
  EXPECT_EQ(child.Wait(milliseconds(0)), std::nullopt);
}

TEST(ChildProcess, WaitForLogInAFile) {
  ScratchDir dir("cograsp_process");
  ChildProcess child({"sh", "-c", "echo ready; exec sleep 60"}, dir.path() + "/a.log");
  EXPECT_TRUE(child.WaitForLog("ready\n", seconds(30)));
  ChildProcess quiet({"sh", "-c", "echo other"}, dir.path() + "/b.log");
  EXPECT_FALSE(quiet.WaitForLog("ready", seconds(30)));  // it exits without writing it.
}

TEST(ChildProcess, PipeCapturesStdoutOnly) {
  ChildOptions options;
  options.pipe_stdout = true;
  ChildProcess child({"sh", "-c", "echo ready; echo 'stderr stays the test'\"'\"'s' >&2; exec sleep 60"},
                     options);
  EXPECT_TRUE(child.WaitForLog("ready\n", seconds(30)));
  EXPECT_EQ(child.Log(), "ready\n");
  ChildProcess quiet({"sh", "-c", "echo other"}, options);
  EXPECT_FALSE(quiet.WaitForLog("ready", seconds(30)));  // end of output first.
  EXPECT_EQ(quiet.Log(), "other\n");
}

TEST(ChildProcess, EnvironmentIsAddedAndReplaced) {
  ScratchDir dir("cograsp_process");
  ChildOptions options = LogTo(dir.path() + "/a.log");
  options.env = {{"COGRASP_PROCESS_TEST", "42"}, {"HOME", "/nowhere"}};
  ChildProcess child({"sh", "-c", "echo $COGRASP_PROCESS_TEST $HOME"}, options);
  EXPECT_EQ(child.Wait(seconds(30)), 0);
  EXPECT_EQ(child.Log(), "42 /nowhere\n");
}

TEST(ChildProcess, MissingProgramExits127) {
  ScratchDir dir("cograsp_process");
  ChildProcess child({dir.path() + "/no-such-program"}, dir.path() + "/a.log");
  EXPECT_EQ(child.Wait(seconds(30)), 127);
  ChildProcess unnamed({"cograsp-no-such-program-in-path"}, dir.path() + "/b.log");
  EXPECT_EQ(unnamed.Wait(seconds(30)), 127);
}

TEST(ChildProcess, UnwritableLogThrowsNamingIt) {
  const std::string log = "/nonexistent-dir/child.log";
  try {
    ChildProcess child({"true"}, log);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(log), std::string::npos) << e.what();
  }
}

TEST(ChildProcess, OwnGroupSignalReachesGrandchildren) {
  ScratchDir dir("cograsp_process");
  ChildOptions options = LogTo(dir.path() + "/a.log");
  options.own_group = true;
  ChildProcess child({"sh", "-c", "sleep 60 & echo $!; wait"}, options);
  ASSERT_TRUE(child.WaitForLog("\n", seconds(30)));
  const std::string grandchild = child.Log().substr(0, child.Log().find('\n'));
  ASSERT_TRUE(Alive(grandchild)) << "no sleep process '" << grandchild << "'";
  child.Signal(SIGTERM);
  EXPECT_EQ(child.Wait(seconds(30)), 128 + SIGTERM);
  EXPECT_TRUE(Ended(grandchild)) << "sleep " << grandchild << " survived the group's SIGTERM";
}

TEST(RunToEnd, ExitCodeOrTimeOutWithItsSignal) {
  ScratchDir dir("cograsp_process");
  EXPECT_EQ(RunToEnd({"sh", "-c", "exit 4"}, dir.path() + "/a.log", seconds(30)), 4);
  const ChildOptions options = LogTo(dir.path() + "/b.log");
  const auto code = RunToEnd({"sh", "-c", "trap 'echo got TERM; exit 5' TERM; while :; do sleep 0.1; done"},
                             options, seconds(2), SIGTERM, seconds(30));
  EXPECT_EQ(code, std::nullopt);
  std::ifstream in(options.log_path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "got TERM");
}

}  // namespace
}  // namespace cograsp::test
