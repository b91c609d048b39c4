// Unit: which agents hear which (common/protocol hearing.h): HeardAgents, one
// sequence of events per case, and FirstUnheard, one team of statuses per case.
#include "cograsp/protocol/hearing.h"

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "cograsp/protocol/wire_check.h"

namespace cograsp {
namespace {

using Id = HeardAgents::ParticipantId;

// The participant numbered @p n (in its last two bytes).
Id P(int n) {
  Id id{};
  id[10] = static_cast<std::uint8_t>(n / 256);
  id[11] = static_cast<std::uint8_t>(n % 256);
  return id;
}

std::vector<Id> Listed(const HeardAgents& heard) {
  std::vector<Id> ids;
  for (const msg::HeardParticipant& h : heard.List()) ids.push_back(h.participant());
  return ids;
}

struct Event {
  int participant;
  std::optional<msg::AgentState> state;  // a status; none: its writer left
  bool changes;                          // what the call returns
};

struct HeardCase {
  const char* what;
  std::vector<Event> events;
  std::vector<int> listed;
};

TEST(HeardAgents, TableOfEventSequences) {
  const std::vector<HeardCase> cases = {
      {"nothing heard", {}, {}},
      {"a status adds its participant", {{2, msg::AGENT_STARTING, true}}, {2}},
      {"the same participant again changes nothing",
       {{2, msg::AGENT_STARTING, true}, {2, msg::AGENT_IDLE, false}},
       {2}},
      {"sorted by participant",
       {{3, msg::AGENT_IDLE, true}, {1, msg::AGENT_READY, true}, {2, msg::AGENT_FAILED, true}},
       {1, 2, 3}},
      {"SHUTDOWN forgets it",
       {{2, msg::AGENT_IDLE, true}, {3, msg::AGENT_IDLE, true}, {2, msg::AGENT_SHUTDOWN, true}},
       {3}},
      {"SHUTDOWN of one never heard changes nothing", {{2, msg::AGENT_SHUTDOWN, false}}, {}},
      {"a writer that left is forgotten",
       {{2, msg::AGENT_IDLE, true}, {2, std::nullopt, true}, {2, std::nullopt, false}},
       {}},
      {"a rejoined agent: the old participant shut down, the new one heard",
       {{2, msg::AGENT_IDLE, true}, {2, msg::AGENT_SHUTDOWN, true}, {5, msg::AGENT_STARTING, true}},
       {5}},
  };
  for (const HeardCase& c : cases) {
    HeardAgents heard;
    for (const Event& e : c.events) {
      const bool changed =
          e.state ? heard.Status(P(e.participant), *e.state) : heard.Left(P(e.participant));
      EXPECT_EQ(changed, e.changes) << c.what << ", participant " << e.participant;
    }
    std::vector<Id> expected;
    for (int n : c.listed) expected.push_back(P(n));
    EXPECT_EQ(Listed(heard), expected) << c.what;
  }
}

TEST(HeardAgents, ListsAtMostTheWireLimitTheLowestFirst) {
  HeardAgents heard;
  const int many = static_cast<int>(wire::kMaxHeard) + 3;
  for (int n = many; n > 0; --n) heard.Status(P(n), msg::AGENT_IDLE);
  const std::vector<Id> listed = Listed(heard);
  ASSERT_EQ(listed.size(), wire::kMaxHeard);
  EXPECT_EQ(listed.front(), P(1));
  EXPECT_EQ(listed.back(), P(static_cast<int>(wire::kMaxHeard)));
}

// An agent's status: published from participant @p self, hearing @p heard.
msg::AgentStatus Status(int self, const std::vector<int>& heard) {
  msg::AgentStatus s;
  s.participant(P(self));
  std::vector<msg::HeardParticipant> list;
  for (int n : heard) {
    list.emplace_back();
    list.back().participant(P(n));
  }
  s.heard(list);
  return s;
}

struct TeamCase {
  const char* what;
  std::vector<std::string> team;
  std::map<std::string, msg::AgentStatus> statuses;
  std::optional<std::pair<std::string, std::string>> unheard;
};

TEST(FirstUnheard, TableOfTeams) {
  using Pair = std::pair<std::string, std::string>;
  const std::vector<TeamCase> cases = {
      {"two that hear each other",
       {"a1", "a2"},
       {{"a1", Status(1, {2})}, {"a2", Status(2, {1})}},
       std::nullopt},
      {"an agent alone needs to hear no one", {"a1"}, {{"a1", Status(1, {})}}, std::nullopt},
      {"a stalled pair: neither hears the other",
       {"a1", "a2"},
       {{"a1", Status(1, {})}, {"a2", Status(2, {})}},
       Pair{"a1", "a2"}},
      {"only the later agent is deaf",
       {"a1", "a2"},
       {{"a1", Status(1, {2})}, {"a2", Status(2, {})}},
       Pair{"a2", "a1"}},
      {"turn order, not names",
       {"b", "a"},
       {{"a", Status(1, {})}, {"b", Status(2, {})}},
       Pair{"b", "a"}},
      {"a rejoined agent's old participant does not count",
       {"a1", "a2"},
       {{"a1", Status(1, {2})}, {"a2", Status(7, {1})}},
       Pair{"a1", "a2"}},
      {"agents outside the team are not asked for",
       {"a1", "a2"},
       {{"a1", Status(1, {2})}, {"a2", Status(2, {1})}, {"x", Status(9, {})}},
       std::nullopt},
      {"extra participants heard do no harm",
       {"a1", "a2"},
       {{"a1", Status(1, {2, 8, 9})}, {"a2", Status(2, {1, 3})}},
       std::nullopt},
      {"an agent without a status is skipped",
       {"a1", "a2", "a3"},
       {{"a1", Status(1, {3})}, {"a3", Status(3, {1})}},
       std::nullopt},
      {"three: the first listener missing someone",
       {"a1", "a2", "a3"},
       {{"a1", Status(1, {2, 3})}, {"a2", Status(2, {1})}, {"a3", Status(3, {1, 2})}},
       Pair{"a2", "a3"}},
  };
  for (const TeamCase& c : cases) EXPECT_EQ(FirstUnheard(c.team, c.statuses), c.unheard) << c.what;
}

}  // namespace
}  // namespace cograsp
