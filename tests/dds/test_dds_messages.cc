// Every message type survives CDR serialisation through its generated
// PubSubType with every field intact, and carries ROS 2 style names.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "cograsp/dds/cdr.h"
#include "cograsp/dds/topics.h"

namespace cograsp {
namespace dds {
namespace {

msg::Pose MakePose(double offset) {
  msg::Pose pose;
  pose.position({offset + 0.1, offset - 0.2, offset * 3.0});
  pose.orientation({0.5, -0.5, 0.5, -0.5});
  return pose;
}

msg::Contact MakeContact(double offset, const std::string& link) {
  msg::Contact contact;
  contact.position({offset, 2 * offset, -offset});
  contact.normal({0.0, -1.0, 0.0});
  contact.link(link);
  return contact;
}

template <class T>
T RoundTrip(const T& message) {
  const auto bytes = ToCdr(message);
  EXPECT_GT(bytes.size(), 4u);
  auto back = FromCdr<T>(bytes);
  EXPECT_TRUE(back.has_value());
  return back.value_or(T());
}

TEST(DdsMessages, TrialSpecRoundTrip) {
  msg::TrialSpec spec;
  spec.trial_id("box_de_7");
  spec.attempt(2);
  spec.object_id("box");
  spec.object_checksum("sha256:abc");
  spec.object_path("config/objects/box.obj");
  spec.pose_wo(MakePose(1.0));
  spec.metric("lift");
  spec.tasks_path("config/tasks.yaml");
  spec.tasks_checksum("0123456789abcdef");
  spec.method("DE");
  spec.p_success(0.35);
  msg::AgentSlot first;
  first.agent_id("a1");
  first.hand_id("barrett");
  first.hand_checksum("sha256:111");
  msg::AgentSlot second = first;
  second.agent_id("a2");
  second.hand_id("parallel_jaw");
  spec.agents({first, second});
  msg::ObservationModel model;
  model.kind("contacts");
  model.sigma_position_m(0.005);
  model.sigma_rotation_deg(2.0);
  model.sigma_contact_m(0.002);
  spec.observation(model);
  spec.seed(18446744073709551557ull);
  spec.num_hypotheses(250);
  msg::PreplannerParams preplanner;
  preplanner.kind("trajectory");
  preplanner.rings(6);
  preplanner.samples_per_ring(16);
  preplanner.rolls(4);
  spec.preplanner(preplanner);
  spec.monte_carlo_samples(64);
  spec.prune(false);
  msg::TrialTimeouts timeouts;
  timeouts.discovery_s(30);
  timeouts.preplan_s(120);
  timeouts.turn_s(10.5);
  spec.timeouts(timeouts);
  EXPECT_EQ(RoundTrip(spec), spec);
  EXPECT_EQ(RoundTrip(spec).agents().at(1).hand_id(), "parallel_jaw");
  EXPECT_EQ(RoundTrip(spec).seed(), 18446744073709551557ull);
  EXPECT_EQ(RoundTrip(spec).preplanner().samples_per_ring(), 16u);
  EXPECT_FALSE(RoundTrip(spec).prune());
}

TEST(DdsMessages, AgentStatusRoundTrip) {
  msg::AgentStatus status;
  status.agent_id("a2");
  status.hand_id("parallel_jaw");
  status.hand_checksum("sha256:222");
  status.state(msg::AGENT_FAILED);
  status.trial_id("t1");
  status.attempt(1);
  status.started_ms(1765872000123);
  status.message("hand file differs from the trial");
  msg::HeardParticipant heard;
  heard.participant({1, 15, 1, 2, 3, 4, 5, 6, 7, 8, 9, 255});
  status.heard({heard, msg::HeardParticipant()});
  EXPECT_EQ(RoundTrip(status), status);
  EXPECT_EQ(RoundTrip(status).state(), msg::AGENT_FAILED);
  ASSERT_EQ(RoundTrip(status).heard().size(), 2u);
  EXPECT_EQ(RoundTrip(status).heard()[0].participant()[11], 255);
  EXPECT_EQ(RoundTrip(status).started_ms(), 1765872000123);
  msg::DecisionReport report;
  report.choice(17);
  report.score(0.125);
  report.evaluations(123456789012);
  report.exact(false);
  report.monte_carlo_samples(64);
  report.hypotheses(60);
  report.candidates(240);
  report.preplan_s(1.5);
  report.decide_s(0.25);
  report.has_observation_latency(true);
  report.observation_latency_s(0.0004);
  status.state(msg::AGENT_EXECUTED);
  status.report(report);
  status.message("");
  EXPECT_EQ(RoundTrip(status), status);
  EXPECT_EQ(RoundTrip(status).report().evaluations(), 123456789012);
}

TEST(DdsMessages, HypothesesRoundTrip) {
  msg::Hypotheses set;
  set.trial_id("t1");
  set.attempt(0);
  set.agent_id("a1");
  set.hand_id("barrett");
  std::vector<msg::Hypothesis> hypotheses;
  for (int i = 0; i < 300; ++i) {  // more than the generator's nominal bound of 100
    msg::Hypothesis hypothesis;
    hypothesis.pose_op(MakePose(0.01 * i));
    hypothesis.joints({0.1 * i, 0.2, 0.3, 1.0 / (i + 1)});
    hypothesis.quality_nts(0.001 * i);
    hypothesis.quality_ts(-0.5 + 0.002 * i);
    hypotheses.push_back(hypothesis);
  }
  set.hypotheses(hypotheses);
  set.preplan_s(1.25);
  const msg::Hypotheses back = RoundTrip(set);
  EXPECT_EQ(back, set);
  ASSERT_EQ(back.hypotheses().size(), 300u);
  EXPECT_DOUBLE_EQ(back.hypotheses()[299].joints()[3], 1.0 / 300);
}

TEST(DdsMessages, ExecutedGraspRoundTrip) {
  msg::ExecutedGrasp grasp;
  grasp.trial_id("t1");
  grasp.attempt(3);
  grasp.agent_id("a1");
  grasp.hypothesis_index(42);
  grasp.pose_op(MakePose(-2.0));
  grasp.joints({0.5, 0.6});
  grasp.contacts({MakeContact(0.01, "finger1_link2"), MakeContact(0.02, "palm")});
  grasp.postplan_s(0.031);
  EXPECT_EQ(RoundTrip(grasp), grasp);
  EXPECT_EQ(RoundTrip(grasp).contacts().at(0).link(), "finger1_link2");
}

TEST(DdsMessages, ObservationRoundTrip) {
  msg::Observation observation;
  observation.trial_id("t1");
  observation.attempt(0);
  observation.observed_agent("a1");
  observation.recipient("a3");
  observation.pose_op(MakePose(0.5));
  observation.has_contacts(true);
  observation.contacts({MakeContact(-0.03, "jaw_left")});
  EXPECT_EQ(RoundTrip(observation), observation);
  msg::Observation pose_only = observation;
  pose_only.has_contacts(false);
  pose_only.contacts({});
  EXPECT_EQ(RoundTrip(pose_only), pose_only);
  EXPECT_NE(RoundTrip(pose_only), observation);
}

TEST(DdsMessages, TrialResultRoundTrip) {
  msg::TrialResult result;
  result.trial_id("t1");
  result.attempt(0);
  result.status("aborted");
  result.reason("agent a2 lost liveliness");
  result.agent_ids({"a1", "a2"});
  result.choices({3, 17});
  result.go_choices({5, 17});
  result.quality_ts(0.12);
  result.quality_nts(0.03);
  result.go_quality_ts(0.2);
  result.go_quality_nts(0.04);
  result.go_is_bound(true);
  result.percent_from_go(40.0);
  result.wall_time_s(2.5);
  msg::AgentTiming timing;
  timing.agent_id("a1");
  timing.preplan_s(1.0);
  timing.postplan_s(0.2);
  timing.observation_latency_s(0.0007);
  result.timings({timing});
  EXPECT_EQ(RoundTrip(result), result);
}

TEST(DdsMessages, CorruptBytesDoNotParse) {
  msg::ExecutedGrasp grasp;
  grasp.contacts({MakeContact(0.01, "palm")});
  auto bytes = ToCdr(grasp);
  bytes.resize(bytes.size() / 2);  // truncated payload
  EXPECT_FALSE(FromCdr<msg::ExecutedGrasp>(bytes).has_value());
}

// A payload whose boolean byte is neither 0 nor 1, made by serialising the message
// with the flag true and false and setting the one byte that differs to 2.
template <class T>
std::vector<std::uint8_t> BadBool(T message, void (T::*set)(bool)) {
  (message.*set)(true);
  auto bytes = ToCdr(message);
  (message.*set)(false);
  const auto other = ToCdr(message);
  EXPECT_EQ(bytes.size(), other.size());
  int differing = 0;
  for (std::size_t k = 0; k < bytes.size() && k < other.size(); ++k) {
    if (bytes[k] != other[k]) {
      bytes[k] = 2;
      ++differing;
    }
  }
  EXPECT_EQ(differing, 1);
  return bytes;
}

// The generated PubSubType throws on such a byte (fastcdr's BadParamException),
// which on Fast DDS's receive thread would end the process; ours refuses it.
template <class T, class Generated>
void ExpectBadBoolRefused(const T& message, void (T::*set)(bool)) {
  const auto bytes = BadBool(message, set);
  EXPECT_FALSE(FromCdr<T>(bytes).has_value());
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::copy(bytes.begin(), bytes.end(), payload.data);
  payload.length = static_cast<std::uint32_t>(bytes.size());
  Generated generated;
  T out;
  EXPECT_ANY_THROW(generated.deserialize(&payload, &out));
}

TEST(DdsMessages, ABooleanByteOtherThanZeroOrOneIsRefusedNotThrown) {
  msg::Observation observation;
  observation.trial_id("t1");
  observation.contacts({MakeContact(0.01, "palm")});
  ExpectBadBoolRefused<msg::Observation, msg::ObservationPubSubType>(
      observation, &msg::Observation::has_contacts);
  msg::TrialSpec spec;
  spec.trial_id("t1");
  ExpectBadBoolRefused<msg::TrialSpec, msg::TrialSpecPubSubType>(spec, &msg::TrialSpec::prune);
  msg::TrialResult result;
  result.trial_id("t1");
  ExpectBadBoolRefused<msg::TrialResult, msg::TrialResultPubSubType>(
      result, &msg::TrialResult::go_is_bound);
}

TEST(DdsMessages, Ros2TypeAndTopicNames) {
  EXPECT_EQ(std::string(msg::TrialSpecPubSubType().getName()), "cograsp::msg::dds_::TrialSpec_");
  EXPECT_EQ(std::string(msg::AgentStatusPubSubType().getName()),
            "cograsp::msg::dds_::AgentStatus_");
  EXPECT_EQ(std::string(msg::ObservationPubSubType().getName()),
            "cograsp::msg::dds_::Observation_");
  for (const char* topic : {kTrialSpecTopic, kAgentStatusTopic, kHypothesesTopic,
                            kExecutedGraspTopic, kObservationTopic, kTrialResultTopic}) {
    EXPECT_EQ(std::string(topic).rfind("rt/cograsp/", 0), 0u) << topic;
  }
}

TEST(DdsMessages, KeysAreDefinedWhereTheDesignKeysTopics) {
  EXPECT_TRUE(msg::ObservationPubSubType().m_isGetKeyDefined);
  EXPECT_TRUE(msg::AgentStatusPubSubType().m_isGetKeyDefined);
  EXPECT_TRUE(msg::HypothesesPubSubType().m_isGetKeyDefined);
  EXPECT_FALSE(msg::TrialSpecPubSubType().m_isGetKeyDefined);
}

}  // namespace
}  // namespace dds
}  // namespace cograsp
