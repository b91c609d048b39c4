// A status writer in a child process: SIGKILL is detected as lost liveliness
// within the lease (plus margin) and mapped to the agent id; SIGTERM is a
// clean shutdown that unmatches without any liveliness loss. Domains 160..164.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "cograsp/dds/participant.h"
#include "cograsp/dds/qos.h"
#include "cograsp/dds/reader.h"
#include "cograsp/dds/waitset.h"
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
  return {"status", std::to_string(domain_id), "default", agent_id, std::to_string(kLease.count())};
}

// Another run of these tests (another worktree, another engineer) may have
// status writers on the same domain at the same moment: each test looks only
// at the samples of its own peers (message "pid N") and at their writers'
// losses. Without that filter the first sample could be a stranger's, whose
// writer is then the one expected to be lost (the rare failure of
// KilledAgentIsDetectedAndNamed: a status writer of another process on
// domain 160 made it wait for a loss that never came, or report the
// stranger's unmatching).
std::function<bool(const msg::AgentStatus&)> FromPeer(const PeerProcess& peer) {
  const std::string message = "pid " + std::to_string(peer.pid());
  return [message](const msg::AgentStatus& s) { return s.message() == message; };
}

// The first sample of each of @p peers, waiting on @p waits up to @p timeout;
// other samples (strangers', repeats) are dropped. Empty unless all arrived.
std::vector<Sample<msg::AgentStatus>> FirstFrom(WaitSet& waits, Reader<msg::AgentStatus>& reader,
                                                const std::vector<const PeerProcess*>& peers,
                                                std::chrono::milliseconds timeout) {
  std::vector<std::optional<Sample<msg::AgentStatus>>> found(peers.size());
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    for (auto& sample : reader.TakeAll()) {
      for (std::size_t i = 0; i < peers.size(); ++i) {
        if (!found[i] && FromPeer(*peers[i])(sample.data)) found[i] = sample;
      }
    }
    std::vector<Sample<msg::AgentStatus>> all;
    for (const auto& f : found) {
      if (f) all.push_back(*f);
    }
    if (all.size() == peers.size()) return all;
    const auto left =
        std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return {};
    waits.Wait(left);
  }
}

// The first loss of @p writer within @p timeout; other writers' losses are
// skipped. Samples are taken meanwhile (so that a loss names its writer's
// last sample, and the wait does not return at once for them).
std::optional<WriterLost<msg::AgentStatus>> LossOf(WaitSet& waits, Reader<msg::AgentStatus>& reader,
                                                   const WriterHandle& writer,
                                                   std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    reader.TakeAll();
    while (auto lost = reader.TakeWriterLost()) {
      if (lost->writer == writer) return lost;
    }
    const auto left =
        std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return std::nullopt;
    waits.Wait(left);
  }
}

// A wait set for samples and losses of @p reader.
std::unique_ptr<WaitSet> SamplesAndLosses(const Participant& participant,
                                          const Reader<msg::AgentStatus>& reader) {
  auto waits = std::make_unique<WaitSet>(participant, reader);
  waits->AttachLosses(reader);
  return waits;
}

TEST(DdsLiveliness, KilledAgentIsDetectedAndNamed) {
  Participant referee(Referee(160));
  Reader<msg::AgentStatus> reader(referee, StatusQos(kLease));
  auto waits = SamplesAndLosses(referee, reader);
  PeerProcess peer(StatusPeer(160, "agent_k"), kStartWait);
  ASSERT_TRUE(peer.ready());
  const auto statuses = FirstFrom(*waits, reader, {&peer}, kStartWait);
  ASSERT_EQ(statuses.size(), 1u);
  const Sample<msg::AgentStatus>* status = &statuses[0];
  EXPECT_EQ(status->data.agent_id(), "agent_k");
  EXPECT_EQ(status->data.state(), msg::AGENT_READY);
  const std::size_t losses_before = reader.liveliness_lost_count();

  peer.Signal(SIGKILL);
  const int exit_status = peer.Wait(10s);
  ASSERT_TRUE(WIFSIGNALED(exit_status));
  const auto killed_at = std::chrono::steady_clock::now();
  auto lost = LossOf(*waits, reader, status->meta.writer, kLossBound);
  ASSERT_TRUE(lost.has_value()) << "no loss within lease + 5 s";
  const auto detected_after = std::chrono::steady_clock::now() - killed_at;
  EXPECT_EQ(lost->kind, WriterLossKind::kLivelinessLost);
  ASSERT_TRUE(lost->last_sample.has_value());
  EXPECT_EQ(lost->last_sample->agent_id(), "agent_k");
  EXPECT_GE(reader.liveliness_lost_count(), losses_before + 1);
  std::cout << "liveliness loss detected "
            << std::chrono::duration_cast<std::chrono::milliseconds>(detected_after).count()
            << " ms after SIGKILL (lease " << kLease.count() << " ms)\n";
}

TEST(DdsLiveliness, CallbackNamesTheKilledAgentAmongLiveOnes) {
  Participant referee(Referee(161));
  Reader<msg::AgentStatus> reader(referee, StatusQos(kLease));
  std::mutex mutex;
  std::vector<std::string> lost_agents;
  std::set<std::string> ours;  // the peers' "pid N" messages, guarded by mutex
  reader.OnWriterLost([&](const WriterLost<msg::AgentStatus>& loss) {
    if (loss.kind != WriterLossKind::kLivelinessLost || !loss.last_sample) return;
    std::lock_guard<std::mutex> lock(mutex);
    if (ours.count(loss.last_sample->message()))
      lost_agents.push_back(loss.last_sample->agent_id());
  });
  PeerProcess survivor(StatusPeer(161, "a1"), kStartWait);
  PeerProcess victim(StatusPeer(161, "a2"), kStartWait);
  ASSERT_TRUE(survivor.ready() && victim.ready());
  {
    std::lock_guard<std::mutex> lock(mutex);
    ours = {"pid " + std::to_string(survivor.pid()), "pid " + std::to_string(victim.pid())};
  }
  auto waits = SamplesAndLosses(referee, reader);
  const auto statuses = FirstFrom(*waits, reader, {&survivor, &victim}, kStartWait);
  ASSERT_EQ(statuses.size(), 2u);
  victim.Signal(SIGKILL);
  auto lost = LossOf(*waits, reader, statuses[1].meta.writer, kLossBound);
  ASSERT_TRUE(lost.has_value());
  // Stay a few leases longer: the survivor must never be reported.
  std::this_thread::sleep_for(3 * kLease);
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_EQ(lost_agents, std::vector<std::string>{"a2"});
}

TEST(DdsLiveliness, SigtermIsACleanShutdown) {
  Participant referee(Referee(162));
  Reader<msg::AgentStatus> reader(referee, StatusQos(kLease));
  auto waits = SamplesAndLosses(referee, reader);
  PeerProcess peer(StatusPeer(162, "agent_t"), kStartWait);
  ASSERT_TRUE(peer.ready());
  const auto statuses = FirstFrom(*waits, reader, {&peer}, kStartWait);
  ASSERT_EQ(statuses.size(), 1u);
  const Sample<msg::AgentStatus>* status = &statuses[0];
  peer.Signal(SIGTERM);
  const int exit_status = peer.Wait(30s);
  ASSERT_TRUE(WIFEXITED(exit_status)) << "peer did not exit on SIGTERM";
  EXPECT_EQ(WEXITSTATUS(exit_status), 0);
  auto lost = LossOf(*waits, reader, status->meta.writer, kLossBound);
  ASSERT_TRUE(lost.has_value());
  EXPECT_EQ(lost->kind, WriterLossKind::kUnmatched);  // deleted, not dead
  ASSERT_TRUE(lost->last_sample.has_value());
  EXPECT_EQ(lost->last_sample->agent_id(), "agent_t");
}

}  // namespace
}  // namespace dds
}  // namespace cograsp
