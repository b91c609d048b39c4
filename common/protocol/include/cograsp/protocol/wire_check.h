#pragma once
/// @file What a node accepts from the wire. Every sample a cograsp-agent or
/// cograsp-referee takes passes three checks, in this order, before it may
/// change anything:
///
/// 1. `CheckSample(sample)`: the sample alone. Every number finite, every
///    quaternion of unit length (within kUnitQuaternionTolerance), every
///    contact normal of unit length (within kUnitNormalTolerance), every
///    sequence and text within the limits below, every id matching the
///    safe-id pattern (cograsp/config/safe_id.h), every enum in range.
/// 2. `CheckForTrial(sample, trial, ...)`: the sample against the trial the
///    node runs or serves: the same trial id and attempt, agents of the trial,
///    sequences no longer than the trial allows (N hypotheses, the hand's
///    joints), an observation of an earlier agent by a later one.
/// 3. `SampleLedger`: the sample against what the node accepted before.
///    - Senders (`FromAgent`): a status must come from the participant it
///      names (`AgentStatus.participant`, the GUID prefix of its publisher),
///      so a copy of a real status republished by another participant is
///      refused whichever of the two arrives first, and binds nothing. A
///      status of one agent process (agent id and started_ms) must come from
///      the participant of that process's first accepted status, and a
///      Hypotheses, ExecutedGrasp or Observation claiming agent X from a
///      participant X's statuses came from (once any status of X arrived).
///      This is consistency, not authentication: a participant that names
///      itself in a status of another agent's process before that process's
///      own status arrives is bound instead; only DDS Security keeps such a
///      participant out.
///    - Duplicates (`Admit`): the first sample of a key wins (Hypotheses and
///      ExecutedGrasp per trial, attempt and agent; Observation per trial,
///      attempt, observed agent and recipient; TrialSpec and TrialResult per
///      trial and attempt), e.g. a sample delivered again after its writer
///      re-matched; and an agent's status never goes back (see Admit).
///
/// A refused sample is dropped with one log line, `DroppedLine(...)`, naming
/// the topic, the id its sender claims (MessageTraits<T>::Sender) and the
/// reason; it changes nothing else. The limits are part of the DDS contract:
/// common/dds/README.md ("Wire limits") and the IDL comments list them.

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "cograsp/msg/AgentStatus.h"
#include "cograsp/msg/ExecutedGrasp.h"
#include "cograsp/msg/Hypotheses.h"
#include "cograsp/msg/Observation.h"
#include "cograsp/msg/TrialResult.h"
#include "cograsp/msg/TrialSpec.h"
#include "cograsp/dds/endpoint.h"
#include "cograsp/dds/topics.h"

namespace cograsp {
namespace wire {

/// A quaternion is of unit length when | |q| - 1 | <= this. Senders write
/// normalised quaternions (dds::ToMsg, planning's PoseVector), whose norm is 1
/// to within a few units of 1e-16; 1e-6 is ten orders above that rounding and
/// far below any rotation that matters (a 1e-6 norm error scales the rotation
/// matrix by 2e-6: 2 micrometres at a metre).
inline constexpr double kUnitQuaternionTolerance = 1e-6;
/// A contact normal is of unit length when | |n| - 1 | <= this (normals come
/// from the object's surface, normalised in double precision).
inline constexpr double kUnitNormalTolerance = 1e-6;
/// Agents of one trial (TrialSpec.agents; TrialResult's per-agent sequences).
inline constexpr std::size_t kMaxAgents = 32;
/// Hypotheses of one agent (also the largest TrialSpec.num_hypotheses); an
/// agent's Hypotheses may hold at most the trial's N.
inline constexpr std::size_t kMaxHypotheses = 10000;
/// Joint values of one hand configuration (the referee also requires exactly
/// as many as the agent's true hand has joints).
inline constexpr std::size_t kMaxJoints = 64;
/// Contacts of one grasp (ExecutedGrasp, Observation).
inline constexpr std::size_t kMaxContacts = 1024;
/// Stand-off distances of a pre-planner (PreplannerParams.standoffs_m): 1 to 16.
inline constexpr std::size_t kMaxStandoffs = 16;
/// Bytes of any free text (paths, checksums, names, messages, reasons).
inline constexpr std::size_t kMaxText = 4096;
/// Participants an AgentStatus lists as heard (AgentStatus.heard; hearing.h):
/// the other agents on the domain, eight trials' worth.
inline constexpr std::size_t kMaxHeard = 256;

/// Why a sample is refused; empty when it is acceptable.
using Problem = std::optional<std::string>;

/// Check 1: the sample alone (see the file comment).
Problem CheckSample(const msg::TrialSpec& m);
Problem CheckSample(const msg::AgentStatus& m);    ///< @copydoc CheckSample(const msg::TrialSpec&)
Problem CheckSample(const msg::Hypotheses& m);     ///< @copydoc CheckSample(const msg::TrialSpec&)
Problem CheckSample(const msg::ExecutedGrasp& m);  ///< @copydoc CheckSample(const msg::TrialSpec&)
Problem CheckSample(const msg::Observation& m);    ///< @copydoc CheckSample(const msg::TrialSpec&)
Problem CheckSample(const msg::TrialResult& m);    ///< @copydoc CheckSample(const msg::TrialSpec&)

/// The trial a node runs (referee) or serves (agent), as check 2 needs it.
struct TrialContext {
  std::string trial_id;
  std::uint32_t attempt = 0;
  std::vector<std::string> agents;   ///< in turn order.
  std::vector<std::size_t> joints;   ///< per agent, its hand's joint count (empty: not known).
  std::size_t num_hypotheses = 0;    ///< N per agent.
  bool contacts_observed = false;    ///< the observation model is "contacts".
};

/// Check 2 for the referee: an agent's hypotheses for the trial it runs, at
/// most N of them, each with its hand's joint count.
Problem CheckForTrial(const msg::Hypotheses& m, const TrialContext& trial);
/// Check 2 for the referee: an executed grasp of an agent of the trial, a
/// hypothesis index below N (and below @p hypotheses_received when that agent's
/// hypotheses are in; pass -1 otherwise), its hand's joint count.
Problem CheckForTrial(const msg::ExecutedGrasp& m, const TrialContext& trial,
                      long hypotheses_received);
/// Check 2 for an agent (@p recipient): an observation addressed to it (callers
/// skip others without a line: they are other agents' mail) of an agent that
/// comes before it in turn order, contacts exactly when the trial observes
/// contacts.
Problem CheckForTrial(const msg::Observation& m, const TrialContext& trial,
                      const std::string& recipient);

/// Check 3: what a node accepted before. One ledger per node, for the
/// process's lifetime (keys carry the trial and attempt).
class SampleLedger {
 public:
  /// Refuses a second Hypotheses of one (trial, attempt, agent); records the first.
  Problem Admit(const msg::Hypotheses& m);
  /// Refuses a second ExecutedGrasp of one (trial, attempt, agent); records the first.
  Problem Admit(const msg::ExecutedGrasp& m);
  /// Refuses a second Observation of one (trial, attempt, observed, recipient).
  Problem Admit(const msg::Observation& m);
  /// Refuses a second TrialSpec of one (trial, attempt).
  Problem Admit(const msg::TrialSpec& m);
  /// Refuses a second TrialResult of one (trial, attempt).
  Problem Admit(const msg::TrialResult& m);
  /// Refuses an AgentStatus that goes back: for one agent process (agent id
  /// and started_ms) and one (trial, attempt) the state never decreases in
  /// AgentState order (STARTING, IDLE, PREPLANNING, READY, POSTPLANNING,
  /// EXECUTED, FAILED, SHUTDOWN), e.g. PREPLANNING after READY is out of
  /// order. The same state again is accepted (a repeated IDLE, a status
  /// delivered again after a writer re-matched).
  Problem Admit(const msg::AgentStatus& m);
  /// The same for the status @p m that @p writer published, which must also be
  /// the participant of the first status of that agent process (agent id and
  /// started_ms); the first one binds the process to its participant.
  Problem Admit(const msg::AgentStatus& m, const dds::WriterHandle& writer);

  /// Refuses a sample claiming agent @p agent_id that @p writer published when
  /// statuses of that agent were admitted, none from the writer's participant
  /// (before its first status, nothing is known to compare with: accepted).
  Problem FromAgent(const std::string& agent_id, const dds::WriterHandle& writer) const;

 private:
  using Key = std::vector<std::string>;
  using ParticipantId = std::array<std::uint8_t, 12>;  // a GUID prefix.
  Problem First(const Key& key, const std::string& what);
  std::set<Key> seen_;
  // agent id -> started_ms of each of its processes -> its participant.
  std::map<std::string, std::map<std::int64_t, ParticipantId>> processes_;
  std::map<std::tuple<std::string, std::int64_t, std::string, std::uint32_t>, int> furthest_;
};

/// The GUID prefix (the participant) of @p writer, as AgentStatus.participant
/// holds it.
std::array<std::uint8_t, 12> ParticipantOf(const dds::WriterHandle& writer);

/// The one log line of a dropped sample:
/// "dropped a sample on TOPIC claiming sender 'SENDER': REASON" (the claimed
/// id is shortened to 64 characters and non-printable bytes are escaped).
std::string DroppedLine(const std::string& topic, const std::string& sender,
                        const std::string& reason);

/// Runs @p checks (callables returning a Problem) in order and stops at the
/// first problem: then calls @p log with the sample's DroppedLine (topic and
/// claimed sender from dds::MessageTraits<T>) and returns false. A ledger's
/// Admit goes last, so that only a sample that passed every other check is
/// recorded.
template <class T, class Log, class... Checks>
bool Accept(const T& sample, const Log& log, Checks&&... checks) {
  Problem found;
  ((found ? void() : void(found = checks())), ...);
  if (!found) return true;
  log(DroppedLine(dds::MessageTraits<T>::kTopic, dds::MessageTraits<T>::Sender(sample), *found));
  return false;
}

}  // namespace wire
}  // namespace cograsp
