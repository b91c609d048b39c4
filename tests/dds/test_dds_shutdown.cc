// ShutdownSignal turns SIGINT/SIGTERM into a waitable flag and runs callbacks.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <stdexcept>
#include <thread>

#include "cograsp/dds/participant.h"
#include "cograsp/dds/shutdown.h"

namespace cograsp {
namespace dds {
namespace {

using namespace std::chrono_literals;

TEST(DdsShutdown, NotRequestedUntilASignalArrives) {
  ShutdownSignal shutdown;
  EXPECT_FALSE(shutdown.requested());
  EXPECT_FALSE(shutdown.WaitFor(20ms));
  EXPECT_EQ(shutdown.signal_number(), 0);
}

TEST(DdsShutdown, SigtermRequestsShutdownAndRunsCallbacks) {
  ShutdownSignal shutdown;
  std::atomic<int> calls{0};
  auto registration = shutdown.OnRequest([&] { ++calls; });
  ASSERT_EQ(std::raise(SIGTERM), 0);  // would kill the process without the handler
  EXPECT_TRUE(shutdown.WaitFor(10s));
  EXPECT_TRUE(shutdown.requested());
  EXPECT_EQ(shutdown.signal_number(), SIGTERM);
  EXPECT_EQ(calls.load(), 1);
  ASSERT_EQ(std::raise(SIGINT), 0);  // a second signal runs no callback again
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(calls.load(), 1);
}

TEST(DdsShutdown, RequestWorksWithoutASignal) {
  ShutdownSignal shutdown;
  shutdown.Request();
  EXPECT_TRUE(shutdown.WaitFor(10s));
  EXPECT_EQ(shutdown.signal_number(), 0);
  bool ran = false;  // already requested: runs at once on this thread
  auto registration = shutdown.OnRequest([&] { ran = true; });
  EXPECT_TRUE(ran);
}

TEST(DdsShutdown, UnregisteredCallbackDoesNotRun) {
  ShutdownSignal shutdown;
  std::atomic<int> calls{0};
  { auto registration = shutdown.OnRequest([&] { ++calls; }); }
  shutdown.Request();
  EXPECT_TRUE(shutdown.WaitFor(10s));
  EXPECT_EQ(calls.load(), 0);
}

TEST(DdsShutdown, OnlyOneInstanceAtATime) {
  ShutdownSignal shutdown;
  EXPECT_THROW(ShutdownSignal second, std::logic_error);
}

TEST(DdsShutdown, InstanceCanBeRecreatedAfterDestruction) {
  { ShutdownSignal first; }
  ShutdownSignal second;
  EXPECT_FALSE(second.requested());
}

TEST(DdsTransport, ParsesBothNamesAndRejectsOthers) {
  EXPECT_EQ(ParseTransport("default"), Transport::kDefault);
  EXPECT_EQ(ParseTransport("udp"), Transport::kUdp);
  EXPECT_EQ(ToString(ParseTransport("udp")), "udp");
  EXPECT_EQ(ToString(ParseTransport("default")), "default");
  EXPECT_THROW(ParseTransport("shm"), std::invalid_argument);
  EXPECT_THROW(ParseTransport("UDP"), std::invalid_argument);
}

}  // namespace
}  // namespace dds
}  // namespace cograsp
