#pragma once
/// @file Which agents hear which. An agent lists in every status the
/// participants of the other agents whose statuses it receives
/// (AgentStatus.heard); under DDS Security the referee announces a trial only
/// once every agent of it hears every other agent's current participant, so
/// that a handshake between two agents that stalled (docs/security.md,
/// "Stalled handshakes") is found, and repaired by the agents' rejoin, before
/// any agent holds a sample of the trial.

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "cograsp/msg/AgentStatus.h"

namespace cograsp {

/// The participants of the other agents an agent hears: added by any status
/// but SHUTDOWN, forgotten by SHUTDOWN or when the status writer left.
class HeardAgents {
 public:
  /// A GUID prefix.
  using ParticipantId = std::array<std::uint8_t, 12>;

  /// A status in @p state of another agent, published from @p participant.
  /// True when the list changed.
  bool Status(const ParticipantId& participant, msg::AgentState state);
  /// The status writer of @p participant left the domain (unmatched). True
  /// when the list changed.
  bool Left(const ParticipantId& participant);
  /// AgentStatus.heard: the participants in byte order, at most
  /// wire::kMaxHeard (the lowest).
  std::vector<msg::HeardParticipant> List() const;

 private:
  std::set<ParticipantId> participants_;
};

/// The first agent of @p team (turn order) whose latest status in @p statuses
/// does not list the participant of another agent's latest status, with that
/// other agent (the first in turn order), as (listener, speaker); nothing when
/// every agent of the team hears every other. Agents without a status are
/// skipped (the referee waits for their presence first).
std::optional<std::pair<std::string, std::string>> FirstUnheard(
    const std::vector<std::string>& team, const std::map<std::string, msg::AgentStatus>& statuses);

}  // namespace cograsp
