#pragma once
/// @file
/// Topic names (ROS 2 convention: "rt/" prefix) and the type traits that tie
/// each generated message type to its PubSubType and default topic.

#include <exception>
#include <string>

#include <cograsp/msg/AgentStatusPubSubTypes.h>
#include <cograsp/msg/ExecutedGraspPubSubTypes.h>
#include <cograsp/msg/HypothesesPubSubTypes.h>
#include <cograsp/msg/ObservationPubSubTypes.h>
#include <cograsp/msg/TrialResultPubSubTypes.h>
#include <cograsp/msg/TrialSpecPubSubTypes.h>

namespace cograsp {
namespace dds {

/// Referee -> all: the trial being announced.
inline constexpr const char* kTrialSpecTopic = "rt/cograsp/trial_spec";
/// Agent -> all: agent state, with a liveliness lease.
inline constexpr const char* kAgentStatusTopic = "rt/cograsp/agent_status";
/// Agent -> referee: hypothesis set (for GO only).
inline constexpr const char* kHypothesesTopic = "rt/cograsp/hypotheses";
/// Agent -> referee: the true executed grasp (agents never read it).
inline constexpr const char* kExecutedGraspTopic = "rt/cograsp/executed_grasp";
/// Agent -> later agents: one noisy observation per recipient.
inline constexpr const char* kObservationTopic = "rt/cograsp/observation";
/// Referee -> all: scored trial.
inline constexpr const char* kTrialResultTopic = "rt/cograsp/trial_result";

/// A generated PubSubType whose deserialize refuses a malformed payload instead of
/// throwing: the generated code catches only fastcdr's NotEnoughMemoryException,
/// so a hostile sample with, e.g., a boolean byte other than 0 or 1 (fastcdr's
/// BadParamException) or a sequence length that cannot be allocated would escape
/// into Fast DDS's receive thread and end the process. Fast DDS drops a sample
/// whose deserialize returns false.
template <class Generated>
class GuardedPubSubType : public Generated {
 public:
  /// Generated::deserialize; false on any exception.
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return Generated::deserialize(payload, data);
    } catch (const std::exception&) {  // fastcdr's exceptions derive from it
      return false;
    }
  }
};

/// Maps a generated message type to its PubSubType and default topic name.
template <class T>
struct MessageTraits;

/// Trial spec traits.
template <>
struct MessageTraits<msg::TrialSpec> {
  /// Generated (de)serialiser.
  using PubSubType = GuardedPubSubType<msg::TrialSpecPubSubType>;
  /// Default topic.
  static constexpr const char* kTopic = kTrialSpecTopic;
  /// Identity the sample claims to come from: with DDS Security its writer
  /// must publish in exactly this partition, else the reader drops it.
  static std::string Sender(const msg::TrialSpec&) { return "referee"; }
};

/// Agent status traits.
template <>
struct MessageTraits<msg::AgentStatus> {
  /// Generated (de)serialiser.
  using PubSubType = GuardedPubSubType<msg::AgentStatusPubSubType>;
  /// Default topic.
  static constexpr const char* kTopic = kAgentStatusTopic;
  /// Identity the sample claims to come from: with DDS Security its writer
  /// must publish in exactly this partition, else the reader drops it.
  static std::string Sender(const msg::AgentStatus& m) { return m.agent_id(); }
};

/// Hypotheses traits.
template <>
struct MessageTraits<msg::Hypotheses> {
  /// Generated (de)serialiser.
  using PubSubType = GuardedPubSubType<msg::HypothesesPubSubType>;
  /// Default topic.
  static constexpr const char* kTopic = kHypothesesTopic;
  /// Identity the sample claims to come from: with DDS Security its writer
  /// must publish in exactly this partition, else the reader drops it.
  static std::string Sender(const msg::Hypotheses& m) { return m.agent_id(); }
};

/// Executed grasp traits.
template <>
struct MessageTraits<msg::ExecutedGrasp> {
  /// Generated (de)serialiser.
  using PubSubType = GuardedPubSubType<msg::ExecutedGraspPubSubType>;
  /// Default topic.
  static constexpr const char* kTopic = kExecutedGraspTopic;
  /// Identity the sample claims to come from: with DDS Security its writer
  /// must publish in exactly this partition, else the reader drops it.
  static std::string Sender(const msg::ExecutedGrasp& m) { return m.agent_id(); }
};

/// Observation traits.
template <>
struct MessageTraits<msg::Observation> {
  /// Generated (de)serialiser.
  using PubSubType = GuardedPubSubType<msg::ObservationPubSubType>;
  /// Default topic.
  static constexpr const char* kTopic = kObservationTopic;
  /// Identity the sample claims to come from: with DDS Security its writer
  /// must publish in exactly this partition, else the reader drops it.
  static std::string Sender(const msg::Observation& m) { return m.observed_agent(); }
};

/// Trial result traits.
template <>
struct MessageTraits<msg::TrialResult> {
  /// Generated (de)serialiser.
  using PubSubType = GuardedPubSubType<msg::TrialResultPubSubType>;
  /// Default topic.
  static constexpr const char* kTopic = kTrialResultTopic;
  /// Identity the sample claims to come from: with DDS Security its writer
  /// must publish in exactly this partition, else the reader drops it.
  static std::string Sender(const msg::TrialResult&) { return "referee"; }
};

}  // namespace dds
}  // namespace cograsp
