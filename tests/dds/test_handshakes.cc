// Unit: HandshakeTable, one sequence of handshake events per case.
#include "cograsp/dds/handshakes.h"

#include <chrono>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace cograsp {
namespace dds {
namespace {

using Clock = HandshakeTable::Clock;
using std::chrono::seconds;

enum class Kind { kDiscovered, kAuthorized, kRefused, kRemoved };

struct Event {
  Kind kind;
  int peer;          // the last byte of the peer's GUID prefix
  std::string name;  // for kDiscovered
  int at_s = 0;      // for kDiscovered, seconds after the start
};

struct Case {
  const char* what;
  std::vector<Event> events;
  int now_s;
  std::vector<std::string> stalled;  // at now_s, age 6 s, prefix "cograsp-agent-"
};

ParticipantKey Key(int peer) {
  ParticipantKey key{};
  key[11] = static_cast<std::uint8_t>(peer);
  return key;
}

TEST(HandshakeTable, TableOfEventSequences) {
  const std::vector<Case> cases = {
      {"pending past the age",
       {{Kind::kDiscovered, 1, "cograsp-agent-a1", 0}},
       6,
       {"cograsp-agent-a1"}},
      {"pending, younger than the age", {{Kind::kDiscovered, 1, "cograsp-agent-a1", 1}}, 6, {}},
      {"authorised",
       {{Kind::kDiscovered, 1, "cograsp-agent-a1", 0}, {Kind::kAuthorized, 1, ""}},
       30,
       {}},
      {"refused (an outsider) is not a stall",
       {{Kind::kDiscovered, 1, "cograsp-agent-a1", 0}, {Kind::kRefused, 1, ""}},
       30,
       {}},
      {"authorised before its discovery is reported",
       {{Kind::kAuthorized, 1, ""}, {Kind::kDiscovered, 1, "cograsp-agent-a1", 0}},
       30,
       {}},
      {"removed", {{Kind::kDiscovered, 1, "cograsp-agent-a1", 0}, {Kind::kRemoved, 1, ""}}, 30, {}},
      {"rediscovered after leaving counts from the new discovery",
       {{Kind::kDiscovered, 1, "cograsp-agent-a1", 0},
        {Kind::kRemoved, 1, ""},
        {Kind::kDiscovered, 1, "cograsp-agent-a1", 10}},
       12,
       {}},
      {"a repeated announcement keeps the first time",
       {{Kind::kDiscovered, 1, "cograsp-agent-a1", 0},
        {Kind::kDiscovered, 1, "cograsp-agent-a1", 5}},
       6,
       {"cograsp-agent-a1"}},
      {"other names are not asked for",
       {{Kind::kDiscovered, 1, "cograsp-watch", 0}, {Kind::kDiscovered, 2, "spy", 0}},
       30,
       {}},
      {"several, sorted by name",
       {{Kind::kDiscovered, 1, "cograsp-agent-b", 0},
        {Kind::kDiscovered, 2, "cograsp-agent-a", 0},
        {Kind::kDiscovered, 3, "cograsp-agent-c", 0},
        {Kind::kAuthorized, 3, ""}},
       6,
       {"cograsp-agent-a", "cograsp-agent-b"}},
  };
  const Clock::time_point start = Clock::now();
  for (const Case& c : cases) {
    HandshakeTable table;
    for (const Event& e : c.events) {
      switch (e.kind) {
        case Kind::kDiscovered:
          table.Discovered(Key(e.peer), e.name, start + seconds(e.at_s));
          break;
        case Kind::kAuthorized:
          table.Authorized(Key(e.peer));
          break;
        case Kind::kRefused:
          table.Refused(Key(e.peer));
          break;
        case Kind::kRemoved:
          table.Removed(Key(e.peer));
          break;
      }
    }
    EXPECT_EQ(table.Stalled(start + seconds(c.now_s), seconds(6), "cograsp-agent-"), c.stalled)
        << c.what;
  }
}

TEST(HandshakeTable, RejoinLineNamesThePeersAndTheCount) {
  EXPECT_EQ(RejoinLine({"cograsp-agent-a1", "cograsp-agent-a2"}, 1),
            "DDS Security handshake with cograsp-agent-a1, cograsp-agent-a2 pending for 8 s; "
            "rejoining the domain as a new participant (1 of 2)");
}

}  // namespace
}  // namespace dds
}  // namespace cograsp
