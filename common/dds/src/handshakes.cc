#include "cograsp/dds/handshakes.h"

#include <algorithm>

namespace cograsp {
namespace dds {

void HandshakeTable::Discovered(const ParticipantKey& peer, const std::string& name,
                                Clock::time_point at) {
  Peer& p = peers_[peer];
  if (p.known) return;
  p.known = true;
  p.name = name;
  p.discovered = at;
}

void HandshakeTable::Authorized(const ParticipantKey& peer) {
  peers_[peer].state = State::kAuthorized;
}

void HandshakeTable::Refused(const ParticipantKey& peer) { peers_[peer].state = State::kRefused; }

void HandshakeTable::Removed(const ParticipantKey& peer) { peers_.erase(peer); }

std::vector<std::string> HandshakeTable::Stalled(Clock::time_point now, Clock::duration age,
                                                 const std::string& prefix) const {
  std::vector<std::string> names;
  for (const auto& [key, p] : peers_) {
    if (!p.known || p.state != State::kPending || now - p.discovered < age) continue;
    if (p.name.compare(0, prefix.size(), prefix) != 0) continue;
    names.push_back(p.name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string RejoinLine(const std::vector<std::string>& stalled, int rejoin) {
  std::string names;
  for (const std::string& name : stalled) names += (names.empty() ? "" : ", ") + name;
  return "DDS Security handshake with " + names + " pending for " +
         std::to_string(kHandshakeStall.count() / 1000) + " s; rejoining the domain as a new " +
         "participant (" + std::to_string(rejoin) + " of " + std::to_string(kMaxRejoins) + ")";
}

}  // namespace dds
}  // namespace cograsp
