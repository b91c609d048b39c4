// Writers and readers on real DDS participants in one process (default
// transport). Each test uses its own domain id (150..159, 175..177).
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <set>
#include <string>
#include <thread>

#include "cograsp/dds/participant.h"
#include "cograsp/dds/qos.h"
#include "cograsp/dds/reader.h"
#include "cograsp/dds/writer.h"

namespace cograsp {
namespace dds {
namespace {

using namespace std::chrono_literals;
namespace fdds = eprosima::fastdds::dds;

// Generous no-hang bound for every wait (never a speed assertion).
constexpr auto kWait = 20s;

ParticipantOptions OnDomain(int domain_id) {
  ParticipantOptions options;
  options.domain_id = domain_id;
  options.name = "test_dds_pubsub";
  return options;
}

msg::Observation MakeObservation(const std::string& observed, const std::string& recipient,
                                 double x) {
  msg::Observation observation;
  observation.trial_id("t1");
  observation.observed_agent(observed);
  observation.recipient(recipient);
  observation.pose_op().position({x, 0.0, 0.0});
  observation.pose_op().orientation({1.0, 0.0, 0.0, 0.0});
  return observation;
}

TEST(DdsPubSub, WriterAndReaderExchangeSamplesInOrder) {
  Participant publisher_side(OnDomain(150));
  Participant subscriber_side(OnDomain(150));
  Writer<msg::ExecutedGrasp> writer(publisher_side, ReliableQos());
  Reader<msg::ExecutedGrasp> reader(subscriber_side, ReliableQos());
  ASSERT_TRUE(writer.WaitForReaders(1, kWait));
  ASSERT_TRUE(reader.WaitForWriters(1, kWait));
  for (unsigned index = 0; index < 5; ++index) {
    msg::ExecutedGrasp grasp;
    grasp.trial_id("t1");
    grasp.agent_id("a" + std::to_string(index));
    grasp.hypothesis_index(index * 7);
    grasp.joints({0.1 * index});
    ASSERT_TRUE(writer.Write(grasp));
  }
  for (unsigned index = 0; index < 5; ++index) {
    auto sample = reader.TakeSample(kWait);
    ASSERT_TRUE(sample.has_value()) << "sample " << index;
    EXPECT_EQ(sample->data.hypothesis_index(), index * 7);
    EXPECT_EQ(sample->data.agent_id(), "a" + std::to_string(index));
    EXPECT_DOUBLE_EQ(sample->data.joints().at(0), 0.1 * index);
    EXPECT_EQ(sample->meta.writer, writer.handle());
    EXPECT_LE(sample->meta.source_time, sample->meta.reception_time + 1s);
  }
  EXPECT_EQ(reader.pending(), 0u);
  EXPECT_FALSE(reader.Take(10ms).has_value());  // nothing else arrives
}

TEST(DdsPubSub, LateJoinerReceivesTheCurrentTrialSpec) {
  Participant referee(OnDomain(151));
  Writer<msg::TrialSpec> writer(referee, TrialSpecQos());
  msg::TrialSpec old_spec;
  old_spec.trial_id("old");
  ASSERT_TRUE(writer.Write(old_spec));
  msg::TrialSpec spec;
  spec.trial_id("current");
  spec.method("DA");
  spec.num_hypotheses(64);
  ASSERT_TRUE(writer.Write(spec));
  // The agent joins only now.
  Participant agent(OnDomain(151));
  Reader<msg::TrialSpec> reader(agent, TrialSpecQos());
  auto received = reader.Take(kWait);
  ASSERT_TRUE(received.has_value());
  EXPECT_EQ(*received, spec);  // keep-last 1: the current trial only
  EXPECT_FALSE(reader.Take(200ms).has_value());
}

TEST(DdsPubSub, KeyedObservationInstancesAllArrive) {
  Participant agent(OnDomain(152));
  Participant other(OnDomain(152));
  Writer<msg::Observation> writer(agent, ReliableQos());
  Reader<msg::Observation> reader(other, ReliableQos());
  ASSERT_TRUE(writer.WaitForReaders(1, kWait));
  // 4 observed agents x 4 recipients = 16 instances, more than Fast DDS's
  // default of 10 instances per endpoint.
  std::set<std::string> expected;
  for (int observed = 0; observed < 4; ++observed) {
    for (int recipient = 0; recipient < 4; ++recipient) {
      const std::string o = "a" + std::to_string(observed);
      const std::string r = "a" + std::to_string(recipient);
      ASSERT_TRUE(writer.Write(MakeObservation(o, r, observed + 0.1 * recipient)));
      expected.insert(o + ">" + r);
    }
  }
  std::set<std::string> received;
  while (received.size() < expected.size()) {
    auto observation = reader.Take(kWait);
    ASSERT_TRUE(observation.has_value()) << "only " << received.size() << " arrived";
    const double x = std::stoi(observation->observed_agent().substr(1)) +
                     0.1 * std::stoi(observation->recipient().substr(1));
    EXPECT_DOUBLE_EQ(observation->pose_op().position()[0], x);
    received.insert(observation->observed_agent() + ">" + observation->recipient());
  }
  EXPECT_EQ(received, expected);
}

TEST(DdsPubSub, TakeIfLeavesOtherSamplesQueuedInOrder) {
  Participant participant(OnDomain(153));
  Writer<msg::Observation> writer(participant, ReliableQos());
  Reader<msg::Observation> reader(participant, ReliableQos());
  ASSERT_TRUE(writer.WaitForReaders(1, kWait));
  ASSERT_TRUE(writer.Write(MakeObservation("a1", "a2", 1.0)));
  ASSERT_TRUE(writer.Write(MakeObservation("a1", "a3", 2.0)));
  ASSERT_TRUE(writer.Write(MakeObservation("a2", "a3", 3.0)));
  auto for_a3 = [](const msg::Observation& o) { return o.recipient() == "a3"; };
  auto first = reader.TakeIf(for_a3, kWait);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->observed_agent(), "a1");
  auto second = reader.TakeIf(for_a3, kWait);
  ASSERT_TRUE(second.has_value());
  EXPECT_EQ(second->observed_agent(), "a2");
  EXPECT_FALSE(reader.TakeIf(for_a3, 50ms).has_value());
  auto rest = reader.TakeAll();
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_EQ(rest[0].data.recipient(), "a2");
}

TEST(DdsPubSub, TopicsAreSharedByNameWithinAParticipant) {
  Participant participant(OnDomain(154));
  Writer<msg::AgentStatus> writer(participant, StatusQos());
  Reader<msg::AgentStatus> reader(participant, StatusQos());
  Reader<msg::AgentStatus> second_reader(participant, StatusQos());
  EXPECT_EQ(writer.native().get_topic()->get_participant(), &participant.native());
  EXPECT_EQ(reader.native().get_topicdescription(), second_reader.native().get_topicdescription());
  EXPECT_EQ(writer.native().get_topic(), reader.native().get_topicdescription());
  ASSERT_TRUE(writer.WaitForReaders(2, kWait));
  EXPECT_EQ(writer.matched_readers(), 2u);
}

TEST(DdsPubSub, NamedQosIsApplied) {
  Participant participant(OnDomain(155));
  Writer<msg::AgentStatus> status(participant, StatusQos(1500ms));
  Reader<msg::TrialSpec> spec(participant, TrialSpecQos());
  Writer<msg::Observation> observation(participant, ReliableQos());
  const fdds::DataWriterQos status_qos = status.native().get_qos();
  EXPECT_EQ(status_qos.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(status_qos.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(status_qos.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(status_qos.history().depth, kStatusHistoryDepth);
  EXPECT_EQ(status_qos.liveliness().kind, fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS);
  EXPECT_EQ(status_qos.liveliness().lease_duration, eprosima::fastrtps::Duration_t(1, 500000000));
  const fdds::DataReaderQos spec_qos = spec.native().get_qos();
  EXPECT_EQ(spec_qos.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(spec_qos.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  // Readers keep more specs than the writer's current one (qos.cc).
  EXPECT_EQ(spec_qos.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(spec_qos.history().depth, kStatusHistoryDepth);
  Writer<msg::TrialSpec> spec_writer(participant, TrialSpecQos());
  EXPECT_EQ(spec_writer.native().get_qos().history().depth, 1);
  EXPECT_EQ(observation.native().get_qos().history().kind, fdds::KEEP_ALL_HISTORY_QOS);
  // Without an XML profile, writers use kHeartbeatPeriod, not Fast DDS's 3 s.
  EXPECT_EQ(observation.native().get_qos().reliable_writer_qos().times.heartbeatPeriod,
            internal::ToDuration(kHeartbeatPeriod));
  EXPECT_EQ(status_qos.reliable_writer_qos().times.heartbeatPeriod,
            internal::ToDuration(kHeartbeatPeriod));
}

TEST(DdsPubSub, ActivityCountsSamplesOnEveryReaderOfTheParticipant) {
  Participant agent(OnDomain(176));
  Participant peer(OnDomain(176));
  Reader<msg::TrialSpec> specs(agent, TrialSpecQos());
  Reader<msg::Observation> observations(agent, ReliableQos());
  Writer<msg::TrialSpec> spec_writer(peer, TrialSpecQos());
  Writer<msg::Observation> observation_writer(peer, ReliableQos());
  ASSERT_TRUE(specs.WaitForWriters(1, kWait));
  ASSERT_TRUE(observations.WaitForWriters(1, kWait));
  // One wait covers both readers: a sample on either one ends it.
  std::uint64_t seen = agent.activity();
  ASSERT_TRUE(observation_writer.Write(MakeObservation("a1", "a2", 0.5)));
  EXPECT_TRUE(agent.WaitForActivity(seen, kWait));
  EXPECT_GT(agent.activity(), seen);
  EXPECT_TRUE(observations.Take(kWait).has_value());
  seen = agent.activity();
  msg::TrialSpec spec;
  spec.trial_id("t1");
  ASSERT_TRUE(spec_writer.Write(spec));
  EXPECT_TRUE(agent.WaitForActivity(seen, kWait));
  const auto received = specs.Take(kWait);
  ASSERT_TRUE(received.has_value());
  EXPECT_EQ(received->trial_id(), "t1");
}

TEST(DdsPubSub, InterruptEndsWaitForActivity) {
  Participant participant(OnDomain(177));
  Reader<msg::TrialSpec> reader(participant, TrialSpecQos());
  std::thread interrupter([&] {
    std::this_thread::sleep_for(100ms);
    participant.Interrupt();
  });
  // Nothing is ever written: the wait would last an hour without the interrupt.
  EXPECT_TRUE(participant.WaitForActivity(participant.activity(), std::chrono::hours(1)));
  interrupter.join();
  EXPECT_TRUE(participant.interrupted());
  // Once interrupted, every later wait returns at once.
  EXPECT_TRUE(participant.WaitForActivity(participant.activity(), std::chrono::hours(1)));
}

TEST(DdsPubSub, InterruptWakesEveryWaitAtOnce) {
  Participant participant(OnDomain(156));
  Reader<msg::TrialSpec> reader(participant, TrialSpecQos());
  Writer<msg::TrialSpec> writer(participant, TrialSpecQos());
  std::thread interrupter([&] {
    std::this_thread::sleep_for(100ms);
    participant.Interrupt();
  });
  // No spec is ever written and no second reader exists: both waits would
  // last an hour without the interrupt.
  EXPECT_FALSE(reader.Take(std::chrono::hours(1)).has_value());
  EXPECT_FALSE(writer.WaitForReaders(2, std::chrono::hours(1)));
  interrupter.join();
  EXPECT_TRUE(participant.interrupted());
}

TEST(DdsPubSub, DeletedWriterIsReportedAsUnmatched) {
  Participant referee(OnDomain(157));
  Participant agent(OnDomain(157));
  Reader<msg::AgentStatus> reader(referee, StatusQos());
  WriterHandle handle{};
  {
    Writer<msg::AgentStatus> writer(agent, StatusQos());
    handle = writer.handle();
    msg::AgentStatus status;
    status.agent_id("a7");
    ASSERT_TRUE(writer.Write(status));
    ASSERT_TRUE(reader.Take(kWait).has_value());
  }
  auto lost = reader.TakeWriterLost(kWait);
  ASSERT_TRUE(lost.has_value());
  EXPECT_EQ(lost->kind, WriterLossKind::kUnmatched);
  EXPECT_EQ(lost->writer, handle);
  ASSERT_TRUE(lost->last_sample.has_value());
  EXPECT_EQ(lost->last_sample->agent_id(), "a7");
  EXPECT_EQ(reader.liveliness_lost_count(), 0u);
}

TEST(DdsPubSub, LongerOfferedLeaseIsReportedIncompatible) {
  // A writer may only offer a lease <= the lease the reader requests.
  Participant referee(OnDomain(175));
  Participant agent(OnDomain(175));
  Reader<msg::AgentStatus> reader(referee, "rt/cograsp/lease_clash", StatusQos(1000ms));
  Writer<msg::AgentStatus> writer(agent, "rt/cograsp/lease_clash", StatusQos(3000ms));
  const auto deadline = std::chrono::steady_clock::now() + kWait;
  while (reader.incompatible_writers() == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_GE(reader.incompatible_writers(), 1u);
  EXPECT_EQ(reader.matched_writers(), 0u);
  // The compatible way round matches.
  Writer<msg::AgentStatus> shorter(agent, "rt/cograsp/lease_clash", StatusQos(500ms));
  EXPECT_TRUE(reader.WaitForWriters(1, kWait));
}

TEST(DdsPubSub, EndpointsKeepTheirParticipantAlive) {
  // The Participant objects go first; the endpoints must still work and then
  // delete everything cleanly (no dangling entity).
  auto publisher_side = std::make_unique<Participant>(OnDomain(159));
  auto subscriber_side = std::make_unique<Participant>(OnDomain(159));
  auto writer = std::make_unique<Writer<msg::TrialResult>>(*publisher_side, ResultQos());
  auto reader = std::make_unique<Reader<msg::TrialResult>>(*subscriber_side, ResultQos());
  publisher_side.reset();
  subscriber_side.reset();
  msg::TrialResult result;
  result.trial_id("orphan");
  result.percent_from_go(12.5);
  ASSERT_TRUE(writer->Write(result));
  auto received = reader->Take(kWait);
  ASSERT_TRUE(received.has_value());
  EXPECT_DOUBLE_EQ(received->percent_from_go(), 12.5);
  writer.reset();
  reader.reset();
}

TEST(DdsPubSub, ParticipantRejectsBadDomainAndTopicTypeClash) {
  EXPECT_THROW(Participant(OnDomain(-1)), std::invalid_argument);
  EXPECT_THROW(Participant(OnDomain(233)), std::invalid_argument);
  Participant participant(OnDomain(158));
  Writer<msg::TrialSpec> writer(participant, "rt/cograsp/clash", TrialSpecQos());
  EXPECT_THROW(Reader<msg::AgentStatus>(participant, "rt/cograsp/clash", StatusQos()),
               std::runtime_error);
}

}  // namespace
}  // namespace dds
}  // namespace cograsp
