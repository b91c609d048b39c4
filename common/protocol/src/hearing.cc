#include "cograsp/protocol/hearing.h"

#include <algorithm>

#include "cograsp/protocol/wire_check.h"

namespace cograsp {

bool HeardAgents::Status(const ParticipantId& participant, msg::AgentState state) {
  if (state == msg::AGENT_SHUTDOWN) return participants_.erase(participant) > 0;
  return participants_.insert(participant).second;
}

bool HeardAgents::Left(const ParticipantId& participant) {
  return participants_.erase(participant) > 0;
}

std::vector<msg::HeardParticipant> HeardAgents::List() const {
  std::vector<msg::HeardParticipant> list;
  for (const ParticipantId& participant : participants_) {
    if (list.size() == wire::kMaxHeard) break;
    list.emplace_back();
    list.back().participant(participant);
  }
  return list;
}

std::optional<std::pair<std::string, std::string>> FirstUnheard(
    const std::vector<std::string>& team, const std::map<std::string, msg::AgentStatus>& statuses) {
  for (const std::string& listener : team) {
    const auto heard = statuses.find(listener);
    if (heard == statuses.end()) continue;
    const std::vector<msg::HeardParticipant>& list = heard->second.heard();
    for (const std::string& speaker : team) {
      const auto spoken = statuses.find(speaker);
      if (speaker == listener || spoken == statuses.end()) continue;
      const bool hears = std::any_of(list.begin(), list.end(), [&](const msg::HeardParticipant& h) {
        return h.participant() == spoken->second.participant();
      });
      if (!hears) return std::make_pair(listener, speaker);
    }
  }
  return std::nullopt;
}

}  // namespace cograsp
