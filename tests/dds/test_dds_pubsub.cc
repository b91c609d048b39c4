// Writers and readers on real DDS participants in one process (default
// transport), and the WaitSet over them. Each test uses its own domain id
// (150..159, 165..166, 175..179).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

#include "cograsp/dds/participant.h"
#include "cograsp/dds/qos.h"
#include "cograsp/dds/reader.h"
#include "cograsp/dds/waitset.h"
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

// The first writer loss of @p reader within @p timeout (taking its samples meanwhile).
template <class T>
std::optional<WriterLost<T>> LossWithin(const Participant& participant, Reader<T>& reader,
                                        std::chrono::milliseconds timeout) {
  WaitSet waits(participant, reader);
  waits.AttachLosses(reader);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    reader.TakeAll();
    if (auto lost = reader.TakeWriterLost()) return lost;
    const auto left =
        std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return std::nullopt;
    waits.Wait(left);
  }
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
  WaitSet waits(subscriber_side, reader);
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
  // Five instances (keyed by agent): TakeAll returns them in order of arrival.
  std::vector<Sample<msg::ExecutedGrasp>> all;
  while (all.size() < 5) {
    ASSERT_TRUE(waits.Wait(kWait)) << "only " << all.size() << " of 5 arrived";
    for (auto& sample : reader.TakeAll()) all.push_back(std::move(sample));
  }
  ASSERT_EQ(all.size(), 5u);
  for (unsigned index = 0; index < 5; ++index) {
    const Sample<msg::ExecutedGrasp>* sample = &all[index];
    EXPECT_EQ(sample->data.hypothesis_index(), index * 7);
    EXPECT_EQ(sample->data.agent_id(), "a" + std::to_string(index));
    EXPECT_DOUBLE_EQ(sample->data.joints().at(0), 0.1 * index);
    EXPECT_EQ(sample->meta.writer, writer.handle());
    EXPECT_LE(sample->meta.source_time, sample->meta.reception_time + 1s);
  }
  EXPECT_FALSE(reader.Take().has_value());  // nothing else arrived
  EXPECT_FALSE(TakeWithin(waits, reader, 10ms).has_value());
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
  WaitSet waits(agent, reader);
  auto received = TakeWithin(waits, reader, kWait);
  ASSERT_TRUE(received.has_value());
  EXPECT_EQ(*received, spec);  // keep-last 1: the current trial only
  EXPECT_FALSE(TakeWithin(waits, reader, 200ms).has_value());
}

TEST(DdsPubSub, KeyedObservationInstancesAllArrive) {
  Participant agent(OnDomain(152));
  Participant other(OnDomain(152));
  Writer<msg::Observation> writer(agent, ReliableQos());
  Reader<msg::Observation> reader(other, ReliableQos());
  WaitSet waits(other, reader);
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
    auto observation = TakeWithin(waits, reader, kWait);
    ASSERT_TRUE(observation.has_value()) << "only " << received.size() << " arrived";
    const double x = std::stoi(observation->observed_agent().substr(1)) +
                     0.1 * std::stoi(observation->recipient().substr(1));
    EXPECT_DOUBLE_EQ(observation->pose_op().position()[0], x);
    received.insert(observation->observed_agent() + ">" + observation->recipient());
  }
  EXPECT_EQ(received, expected);
}

TEST(DdsPubSub, TakeAllTakesEverySampleInOrderAndResetsTheCondition) {
  Participant participant(OnDomain(153));
  Writer<msg::Observation> writer(participant, ReliableQos());
  Reader<msg::Observation> reader(participant, ReliableQos());
  WaitSet waits(participant, reader);
  ASSERT_TRUE(writer.WaitForReaders(1, kWait));
  EXPECT_FALSE(waits.Wait(0ms));  // nothing yet: a zero wait only looks
  ASSERT_TRUE(writer.Write(MakeObservation("a1", "a2", 1.0)));
  ASSERT_TRUE(writer.Write(MakeObservation("a1", "a3", 2.0)));
  ASSERT_TRUE(writer.Write(MakeObservation("a2", "a3", 3.0)));
  std::vector<Sample<msg::Observation>> all;
  while (all.size() < 3) {
    ASSERT_TRUE(waits.Wait(kWait)) << "only " << all.size() << " of 3 arrived";
    for (auto& sample : reader.TakeAll()) all.push_back(std::move(sample));
  }
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].data.recipient(), "a2");
  EXPECT_EQ(all[1].data.recipient(), "a3");
  EXPECT_EQ(all[2].data.observed_agent(), "a2");
  // Everything taken: the condition is reset and a wait times out.
  EXPECT_FALSE(reader.sample_condition().get_trigger_value());
  EXPECT_FALSE(waits.Wait(50ms));
  EXPECT_TRUE(reader.TakeAll().empty());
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

TEST(DdsPubSub, OneWaitSetCoversSeveralReaders) {
  Participant agent(OnDomain(176));
  Participant peer(OnDomain(176));
  Reader<msg::TrialSpec> specs(agent, TrialSpecQos());
  Reader<msg::Observation> observations(agent, ReliableQos());
  WaitSet waits(agent, specs, observations);
  Writer<msg::TrialSpec> spec_writer(peer, TrialSpecQos());
  Writer<msg::Observation> observation_writer(peer, ReliableQos());
  ASSERT_TRUE(specs.WaitForWriters(1, kWait));
  ASSERT_TRUE(observations.WaitForWriters(1, kWait));
  // A sample on either reader ends the one wait.
  ASSERT_TRUE(observation_writer.Write(MakeObservation("a1", "a2", 0.5)));
  EXPECT_TRUE(waits.Wait(kWait));
  EXPECT_TRUE(observations.sample_condition().get_trigger_value());
  EXPECT_TRUE(observations.Take().has_value());
  msg::TrialSpec spec;
  spec.trial_id("t1");
  ASSERT_TRUE(spec_writer.Write(spec));
  EXPECT_TRUE(waits.Wait(kWait));
  const auto received = specs.Take();
  ASSERT_TRUE(received.has_value());
  EXPECT_EQ(received->trial_id(), "t1");
}

TEST(DdsPubSub, InterruptFromAnotherThreadEndsTheWait) {
  Participant participant(OnDomain(177));
  Reader<msg::TrialSpec> reader(participant, TrialSpecQos());
  WaitSet waits(participant, reader);
  std::thread interrupter([&] {
    std::this_thread::sleep_for(100ms);
    participant.Interrupt();
  });
  // Nothing is ever written: the wait would last an hour without the interrupt.
  EXPECT_TRUE(waits.Wait(std::chrono::hours(1)));
  interrupter.join();
  EXPECT_TRUE(participant.interrupted());
  EXPECT_TRUE(waits.interrupted());
  EXPECT_FALSE(reader.Take().has_value());
  // Once interrupted, every later wait returns at once, also a new WaitSet's.
  EXPECT_TRUE(waits.Wait(std::chrono::hours(1)));
  WaitSet later(participant);
  EXPECT_TRUE(later.Wait(std::chrono::hours(1)));
}

TEST(DdsPubSub, WaitTimesOutWithoutNews) {
  Participant participant(OnDomain(178));
  Reader<msg::TrialSpec> reader(participant, TrialSpecQos());
  WaitSet waits(participant, reader);
  waits.AttachLosses(reader);
  EXPECT_FALSE(waits.Wait(100ms));
  EXPECT_FALSE(waits.Wait(-5ms));  // a negative time-out counts as zero
  EXPECT_FALSE(participant.interrupted());
}

TEST(DdsPubSub, NoWakeUpIsLostWhileSamplesArriveBetweenTakeAndWait) {
  // A writer thread writes at full speed, with short seeded pauses, while the
  // reader takes and waits: a sample arriving between a take and the next
  // wait must end that wait (a lost wake-up would leave the wait to time out
  // with samples untaken).
  Participant publisher_side(OnDomain(179));
  Participant subscriber_side(OnDomain(179));
  // TrialSpec is unkeyed: one instance, so every take is in write order.
  Writer<msg::TrialSpec> writer(publisher_side, "rt/cograsp/test_wake_ups", ReliableQos());
  Reader<msg::TrialSpec> reader(subscriber_side, "rt/cograsp/test_wake_ups", ReliableQos());
  WaitSet waits(subscriber_side, reader);
  ASSERT_TRUE(writer.WaitForReaders(1, kWait));
  constexpr int kSamples = 2000;
  std::thread producer([&] {
    std::mt19937 random(20261216);
    std::uniform_int_distribution<int> pause_us(0, 200);
    for (int i = 0; i < kSamples; ++i) {
      msg::TrialSpec spec;
      spec.trial_id(std::to_string(i));
      if (!writer.Write(spec)) return;
      if (i % 7 == 0) std::this_thread::sleep_for(std::chrono::microseconds(pause_us(random)));
    }
  });
  int received = 0;
  bool in_order = true;
  bool timed_out = false;
  while (received < kSamples) {
    for (auto& sample : reader.TakeAll()) {
      if (in_order && sample.data.trial_id() != std::to_string(received)) {
        ADD_FAILURE() << "sample " << received << " is " << sample.data.trial_id();
      }
      in_order = in_order && sample.data.trial_id() == std::to_string(received);
      ++received;
    }
    if (received == kSamples) break;
    if (!waits.Wait(kWait)) {
      timed_out = true;
      break;
    }
  }
  producer.join();
  EXPECT_FALSE(timed_out) << "a wait timed out after " << received << " samples";
  EXPECT_EQ(received, kSamples);
  EXPECT_TRUE(in_order);
}

TEST(DdsPubSub, ReaderDeletedBeforeItsWaitSetLeavesTheSet) {
  Participant participant(OnDomain(165));
  Writer<msg::TrialResult> writer(participant, ResultQos());
  auto reader = std::make_unique<Reader<msg::TrialResult>>(participant, ResultQos());
  Reader<msg::TrialResult> other(participant, ResultQos());
  WaitSet waits(participant, *reader, other);
  ASSERT_TRUE(writer.WaitForReaders(2, kWait));
  msg::TrialResult result;
  result.trial_id("r");
  ASSERT_TRUE(writer.Write(result));
  ASSERT_TRUE(TakeWithin(waits, other, kWait).has_value());
  // `reader` still holds its sample, so its condition is triggered; deleting
  // it takes the condition out of the set, and the set keeps working.
  reader.reset();
  EXPECT_FALSE(waits.Wait(50ms));
  ASSERT_TRUE(writer.Write(result));
  EXPECT_TRUE(TakeWithin(waits, other, kWait).has_value());
}

TEST(DdsPubSub, OnlyOneThreadWaitsOnAWaitSet) {
  Participant participant(OnDomain(166));
  WaitSet waits(participant);
  // Whichever thread comes second while the other waits is refused (it would
  // otherwise steal the other's wake-ups). The main thread keeps trying
  // short waits until one overlaps the long one.
  std::atomic<bool> refused{false};
  std::thread waiter([&] {
    try {
      waits.Wait(std::chrono::hours(1));
    } catch (const std::logic_error&) {
      refused = true;
    }
  });
  for (int i = 0; i < 2000 && !refused; ++i) {
    try {
      waits.Wait(1ms);
    } catch (const std::logic_error&) {
      refused = true;
    }
  }
  participant.Interrupt();
  waiter.join();
  EXPECT_TRUE(refused);
}

TEST(DdsPubSub, InterruptWakesEveryWaitAtOnce) {
  Participant participant(OnDomain(156));
  Reader<msg::TrialSpec> reader(participant, TrialSpecQos());
  Writer<msg::TrialSpec> writer(participant, TrialSpecQos());
  WaitSet waits(participant, reader);
  std::thread interrupter([&] {
    std::this_thread::sleep_for(100ms);
    participant.Interrupt();
  });
  // No spec is ever written and no second reader exists: both waits would
  // last an hour without the interrupt.
  EXPECT_FALSE(TakeWithin(waits, reader, std::chrono::hours(1)).has_value());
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
    WaitSet waits(referee, reader);
    ASSERT_TRUE(TakeWithin(waits, reader, kWait).has_value());
  }
  auto lost = LossWithin(referee, reader, kWait);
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
  auto waits = std::make_unique<WaitSet>(*subscriber_side, *reader);
  publisher_side.reset();
  subscriber_side.reset();
  msg::TrialResult result;
  result.trial_id("orphan");
  result.percent_from_go(12.5);
  ASSERT_TRUE(writer->Write(result));
  auto received = TakeWithin(*waits, *reader, kWait);
  ASSERT_TRUE(received.has_value());
  EXPECT_DOUBLE_EQ(received->percent_from_go(), 12.5);
  waits.reset();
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
