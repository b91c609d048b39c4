// A status writer in a child process: SIGKILL is detected as lost liveliness
// within the lease (plus margin) and mapped to the agent id; SIGTERM is a
// clean shutdown that unmatches without any liveliness loss. Domains 160..164.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <iostream>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "cograsp/dds/participant.h"
#include "cograsp/dds/qos.h"
#include "cograsp/dds/reader.h"
#include "peer_process.h"

namespace cograsp {
namespace dds {
namespace {

using namespace std::chrono_literals;
using testing::PeerProcess;

constexpr auto kStartWait = 30s;  // child start-up and discovery, no-hang bound
constexpr std::chrono::milliseconds kLease = kDefaultStatusLease;  // 2 s
// Lease plus a generous margin: the bound on detecting the loss (no-hang check,
// not a speed test).
constexpr auto kLossBound = kLease + 5s;

ParticipantOptions Referee(int domain_id) {
  ParticipantOptions options;
  options.domain_id = domain_id;
  options.name = "test_dds_liveliness";
  return options;
}

std::vector<std::string> StatusPeer(int domain_id, const std::string& agent_id) {
  return {"status", std::to_string(domain_id), "default", agent_id,
          std::to_string(kLease.count())};
}

TEST(DdsLiveliness, KilledAgentIsDetectedAndNamed) {
  Participant referee(Referee(160));
  Reader<msg::AgentStatus> reader(referee, StatusQos(kLease));
  PeerProcess peer(StatusPeer(160, "agent_k"), kStartWait);
  ASSERT_TRUE(peer.ready());
  auto status = reader.TakeSample(kStartWait);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->data.agent_id(), "agent_k");
  EXPECT_EQ(status->data.state(), msg::AGENT_READY);
  EXPECT_EQ(reader.liveliness_lost_count(), 0u);

  peer.Signal(SIGKILL);
  const int exit_status = peer.Wait(10s);
  ASSERT_TRUE(WIFSIGNALED(exit_status));
  const auto killed_at = std::chrono::steady_clock::now();
  auto lost = reader.TakeWriterLost(kLossBound);
  ASSERT_TRUE(lost.has_value()) << "no loss within lease + 5 s";
  const auto detected_after = std::chrono::steady_clock::now() - killed_at;
  EXPECT_EQ(lost->kind, WriterLossKind::kLivelinessLost);
  EXPECT_EQ(lost->writer, status->meta.writer);
  ASSERT_TRUE(lost->last_sample.has_value());
  EXPECT_EQ(lost->last_sample->agent_id(), "agent_k");
  EXPECT_EQ(reader.liveliness_lost_count(), 1u);
  std::cout << "liveliness loss detected "
            << std::chrono::duration_cast<std::chrono::milliseconds>(detected_after).count()
            << " ms after SIGKILL (lease " << kLease.count() << " ms)\n";
}

TEST(DdsLiveliness, CallbackNamesTheKilledAgentAmongLiveOnes) {
  Participant referee(Referee(161));
  Reader<msg::AgentStatus> reader(referee, StatusQos(kLease));
  std::mutex mutex;
  std::vector<std::string> lost_agents;
  reader.OnWriterLost([&](const WriterLost<msg::AgentStatus>& loss) {
    if (loss.kind != WriterLossKind::kLivelinessLost || !loss.last_sample) return;
    std::lock_guard<std::mutex> lock(mutex);
    lost_agents.push_back(loss.last_sample->agent_id());
  });
  PeerProcess survivor(StatusPeer(161, "a1"), kStartWait);
  PeerProcess victim(StatusPeer(161, "a2"), kStartWait);
  ASSERT_TRUE(survivor.ready() && victim.ready());
  std::set<std::string> seen;
  while (seen.size() < 2) {
    auto status = reader.Take(kStartWait);
    ASSERT_TRUE(status.has_value());
    seen.insert(status->agent_id());
  }
  victim.Signal(SIGKILL);
  auto lost = reader.TakeWriterLost(kLossBound);
  ASSERT_TRUE(lost.has_value());
  // Stay a few leases longer: the survivor must never be reported.
  std::this_thread::sleep_for(3 * kLease);
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_EQ(lost_agents, std::vector<std::string>{"a2"});
}

TEST(DdsLiveliness, SigtermIsACleanShutdown) {
  Participant referee(Referee(162));
  Reader<msg::AgentStatus> reader(referee, StatusQos(kLease));
  PeerProcess peer(StatusPeer(162, "agent_t"), kStartWait);
  ASSERT_TRUE(peer.ready());
  ASSERT_TRUE(reader.Take(kStartWait).has_value());
  peer.Signal(SIGTERM);
  const int exit_status = peer.Wait(30s);
  ASSERT_TRUE(WIFEXITED(exit_status)) << "peer did not exit on SIGTERM";
  EXPECT_EQ(WEXITSTATUS(exit_status), 0);
  auto lost = reader.TakeWriterLost(kLossBound);
  ASSERT_TRUE(lost.has_value());
  EXPECT_EQ(lost->kind, WriterLossKind::kUnmatched);  // deleted, not dead
  ASSERT_TRUE(lost->last_sample.has_value());
  EXPECT_EQ(lost->last_sample->agent_id(), "agent_t");
  EXPECT_EQ(reader.liveliness_lost_count(), 0u);
}

}  // namespace
}  // namespace dds
}  // namespace cograsp
