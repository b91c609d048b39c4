#pragma once
/// @file
/// The DDS Security handshakes of one participant with the remote participants
/// it discovered, for telling a stalled handshake from a slow or refused one.

#include <array>
#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace cograsp {
namespace dds {

/// A remote participant's GUID prefix.
using ParticipantKey = std::array<std::uint8_t, 12>;

/// A handshake pending this long is taken as stalled: Fast DDS 2.9.1 sometimes
/// leaves one pending for good, and only a new participant starts it afresh
/// (docs/security.md). Handshakes take well under 2 s, up to about 5 s on a
/// loaded 2-core machine; a slow one taken for a stall costs one rejoin.
constexpr std::chrono::milliseconds kHandshakeStall{8000};
/// How many times a process joins the domain again as a new participant.
constexpr int kMaxRejoins = 2;
/// While a rejoin is allowed, a process looks for a stalled handshake this
/// often (a stall wakes no wait).
constexpr std::chrono::milliseconds kStallCheck{1000};

/// The one log line of a rejoin: "DDS Security handshake with NAMES pending for
/// 8 s; rejoining the domain as a new participant (REJOIN of 2)".
std::string RejoinLine(const std::vector<std::string>& stalled, int rejoin);

/// What a participant knows of its handshake with each remote participant:
/// discovered (with its announced name and when), then authorised or refused,
/// until it leaves. Fast DDS 2.9 reports the discovery of a secure remote
/// participant before its handshake; a handshake that neither succeeds nor is
/// refused stays pending. Not thread-safe (the participant guards it).
class HandshakeTable {
 public:
  using Clock = std::chrono::steady_clock;

  /// A remote participant announced itself as @p name; its handshake starts.
  /// Nothing changes for a participant already known (a repeated announcement).
  void Discovered(const ParticipantKey& peer, const std::string& name, Clock::time_point at);
  /// The handshake with @p peer succeeded (also before its discovery is known).
  void Authorized(const ParticipantKey& peer);
  /// The handshake with @p peer failed: it is not allowed in.
  void Refused(const ParticipantKey& peer);
  /// @p peer left (removed or dropped): forgotten.
  void Removed(const ParticipantKey& peer);
  /// Names of the peers whose name starts with @p prefix, discovered at
  /// @p now - @p age or earlier, whose handshake is still pending; sorted.
  std::vector<std::string> Stalled(Clock::time_point now, Clock::duration age,
                                   const std::string& prefix) const;

 private:
  enum class State { kPending, kAuthorized, kRefused };
  struct Peer {
    std::string name;
    Clock::time_point discovered;
    bool known = false;  // discovered (else only its handshake's end is known)
    State state = State::kPending;
  };
  std::map<ParticipantKey, Peer> peers_;
};

}  // namespace dds
}  // namespace cograsp
