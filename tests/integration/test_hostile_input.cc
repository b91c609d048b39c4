// Hostile input over the wire (issue 12 item 3), with real processes: while
// a trial runs, a plain Fast DDS participant (hostile_peer) publishes every
// kind of sample the agent and the referee must drop (common/protocol
// wire_check.h): NaN and infinite values, non-unit quaternions, sequences over
// the documented limits, unknown trials and agents, duplicates and statuses
// out of order (here: copies of real samples and statuses from another
// participant). Each is dropped with one log line naming the topic, the
// claimed sender and the reason; the trial's result equals cograsp-plan's,
// the next trial too, and both agents are still alive.
// Malformed payloads (not valid CDR of their type: a boolean byte other than 0
// or 1, an unknown encapsulation, a payload cut short) from another plain
// participant on every topic are dropped at deserialisation: the trial gives
// cograsp-plan's answer and no node ends.
// Domains 91 and 92 belong to these tests.
#include <chrono>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "process.h"

namespace cograsp::testing {
namespace {

using std::chrono::seconds;

const std::string kSource = COGRASP_SOURCE_DIR;
const std::string kBarrett = kSource + "/config/hands/barrett_bh8_280.yaml";
constexpr int kDomain = 91;
constexpr int kMalformedDomain = 92;

std::string TrialText(const std::string& id, int rings = 2) {
  return "trial:\n  id: " + id + "\n  object: " + kSource + "/config/objects/box.yaml\n" +
         "  metric: T3\n  method: DE\n  ps: 0.5\n  seed: 11\n  hypotheses: 12\n"
         "  preplanner: {kind: trajectory, rings: " +
         std::to_string(rings) +
         ", samples_per_ring: 6, standoffs: [0], rolls: 2}\n"
         "  monte_carlo_samples: 8\n"
         "  observation: {model: pose, sigma_position: 0.005, sigma_rotation_deg: 2.0}\n"
         "  timeouts: {discovery: 15, preplan: 60, turn: 30}\n  agents:\n"
         "    - {id: a1, hand: " +
         kBarrett + "}\n    - {id: a2, hand: " + kBarrett + "}\n";
}

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

nlohmann::json InProcess(const std::string& dir, const std::string& trial, const std::string& id) {
  const auto code = RunToEnd({COGRASP_PLAN, "--trial", trial, "--out", dir + "/plan-" + id},
                             dir + "/plan-" + id + ".log", seconds(300));
  EXPECT_EQ(code, 0);
  return ReadJson(dir + "/plan-" + id + "/result.json");
}

void ExpectSameAnswer(const nlohmann::json& dds, const nlohmann::json& local) {
  EXPECT_EQ(dds["status"], "ok") << dds.dump();
  for (const char* key : {"choices", "go", "go_quality", "achieved_quality", "achieved_epsilon",
                          "go_epsilon", "percent_from_go"}) {
    EXPECT_EQ(dds[key], local[key]) << key;
  }
}

// "dropped a sample on TOPIC claiming sender 'SENDER': REASON..."
std::string Dropped(const std::string& topic, const std::string& sender,
                    const std::string& reason) {
  return "dropped a sample on rt/cograsp/" + topic + " claiming sender '" + sender + "': " + reason;
}

// True if @p log drops a sample on @p topic claiming @p sender for @p reason,
// or as a sample of trial 'hostile' once the node ran or served the next one.
bool LoggedEither(const std::string& log, const std::string& topic, const std::string& sender,
                  const std::string& reason) {
  return log.find(Dropped(topic, sender, reason)) != std::string::npos ||
         log.find(Dropped(topic, sender, "unknown trial 'hostile' (this node runs 'calm')")) !=
             std::string::npos;
}

// The lines every agent must log (it reads specs, statuses and results).
std::vector<std::string> EveryAgentDrops() {
  return {
      Dropped("trial_spec", "referee", "p_success: NaN"),
      Dropped("trial_spec", "referee", "agents: 33 entries (limit 32)"),
      Dropped("trial_spec", "referee", "pose_wo.orientation: quaternion of norm 2"),
      Dropped("trial_spec", "referee", "duplicate: the spec of trial 'hostile'"),
      Dropped("trial_result", "referee", "quality_ts: NaN"),
      Dropped("agent_status", "a2", "report.score: NaN"),
      Dropped("agent_status", "a2", "state: 99 is not an AgentState"),
      Dropped("agent_status", "../../x", "agent_id: '../../x' is not a valid id"),
      Dropped("agent_status", "a1", "sender: a status naming participant "),
      Dropped("agent_status", "a2", "sender: a status naming participant "),
  };
}

TEST(HostileInput, EveryKindIsDroppedWithOneLineAndChangesNoResult) {
  const std::string dir = FreshDirectory("hostile");
  const std::string hostile = WriteFile(dir + "/hostile.yaml", TrialText("hostile"));
  const std::string calm = WriteFile(dir + "/calm.yaml", TrialText("calm"));
  const std::string domain = std::to_string(kDomain);
  const auto agent = [&](const std::string& id) {
    return std::vector<std::string>{
        COGRASP_AGENT, "--id", id, "--hand", kBarrett, "--domain", domain, "--idle-timeout", "120"};
  };
  Process peer({HOSTILE_PEER, domain, "hostile"}, dir + "/peer.log");
  ASSERT_TRUE(peer.WaitForLog("ready", seconds(30))) << peer.Log();
  Process a1(agent("a1"), dir + "/agent-a1.log");
  Process a2(agent("a2"), dir + "/agent-a2.log");
  Process referee({COGRASP_REFEREE, "--results", dir + "/results", "--domain", domain, "--trial",
                   hostile, calm},
                  dir + "/referee.log");
  ASSERT_EQ(referee.Wait(seconds(240)), 0) << referee.Log();

  // Both trials: cograsp-plan's answer.
  ExpectSameAnswer(ReadJson(dir + "/results/hostile/result.json"),
                   InProcess(dir, hostile, "hostile"));
  ExpectSameAnswer(ReadJson(dir + "/results/calm/result.json"), InProcess(dir, calm, "calm"));

  // Every injection went out.
  for (const char* kind :
       {"spec-duplicate", "hypotheses-duplicate-a1", "hypotheses-duplicate-a2",
        "executed-duplicate-a1", "executed-duplicate-a2", "observation-duplicate-a2",
        "observation-out-of-order", "status-out-of-order-a1", "status-out-of-order-a2"}) {
    EXPECT_TRUE(peer.WaitForLog(std::string("sent ") + kind, seconds(30))) << kind << "\n"
                                                                           << peer.Log();
  }

  // The referee: one line per hostile sample it reads.
  const std::string referee_log = referee.Log();
  std::vector<std::string> referee_drops = {
      Dropped("hypotheses", "a2", "hypotheses[0].pose_op.position[0]: NaN"),
      Dropped("hypotheses", "a2", "hypotheses[0].pose_op.orientation: quaternion of norm 2"),
      Dropped("hypotheses", "a2", "hypotheses: 13 entries (the trial's N is 12)"),
      Dropped("hypotheses", "a2", "unknown trial 'ghost'"),
      Dropped("hypotheses", "a9", "unknown agent 'a9'"),
      Dropped("executed_grasp", "a1", "joints[0]: infinite"),
      Dropped("executed_grasp", "a1", "pose_op.orientation: quaternion of norm 0.5"),
      Dropped("executed_grasp", "a1", "contacts: 1025 contacts (limit 1024)"),
      Dropped("executed_grasp", "a1", "unknown trial 'ghost'"),
      Dropped("executed_grasp", "a9", "unknown agent 'a9'"),
      Dropped("agent_status", "a2", "report.score: NaN"),
      Dropped("agent_status", "a2", "state: 99 is not an AgentState"),
      Dropped("agent_status", "../../x", "agent_id: '../../x' is not a valid id"),
      Dropped("agent_status", "a1", "sender: a status naming participant "),
      Dropped("agent_status", "a2", "sender: a status naming participant "),
  };
  for (const std::string& line : referee_drops) {
    EXPECT_NE(referee_log.find(line), std::string::npos) << line << "\n" << referee_log;
  }
  // A copy of a real sample, sent when the peer saw the original, comes from
  // a participant that is not the agent's while the trial runs; if the peer
  // was slow and the copy came after the trial (the referee takes it in the
  // next one), it is a sample of a trial the referee no longer runs.
  for (const char* topic : {"hypotheses", "executed_grasp"}) {
    for (const char* id : {"a1", "a2"}) {
      EXPECT_TRUE(LoggedEither(referee_log, topic, id, "sender: participant "))
          << topic << " " << id << "\n"
          << referee_log;
    }
  }

  // The agents: what every agent reads, and the observations addressed to each.
  std::vector<std::string> a1_drops = EveryAgentDrops();
  std::vector<std::string> a2_drops = EveryAgentDrops();
  for (const std::string& line : {
           Dropped("observation", "a1", "pose_op.position[1]: NaN"),
           Dropped("observation", "a1", "pose_op.orientation: quaternion of norm 1.41421356"),
           Dropped("observation", "a1", "contacts: 1025 contacts (limit 1024)"),
           Dropped("observation", "a1", "has_contacts: true but the trial observes poses"),
           Dropped("observation", "a1", "unknown trial 'ghost'"),
           Dropped("observation", "a9", "unknown agent 'a9'"),
       }) {
    a2_drops.push_back(line);
  }
  for (auto& [process, lines] : std::vector<std::pair<Process*, std::vector<std::string>>>{
           {&a1, a1_drops}, {&a2, a2_drops}}) {
    for (const std::string& line : lines) {
      EXPECT_TRUE(process->WaitForLog(line, seconds(30))) << line << "\n" << process->Log();
    }
  }
  // Sent when the peer saw the agent serve the trial or the original sample:
  // normally taken in that trial; a slow peer's copy may reach the agent once
  // it serves the next one (then: a sample of another trial). The agents are
  // idle by now, so what was sent has been taken.
  EXPECT_TRUE(LoggedEither(a1.Log(), "observation", "a2",
                           "out of order: agent 'a2' (turn 2) does not act before 'a1'"))
      << a1.Log();
  EXPECT_TRUE(LoggedEither(a2.Log(), "observation", "a1", "sender: participant ")) << a2.Log();
  // No node took a hostile sample into a decision or crashed: both agents
  // still serve (the referee exited 0 above).
  EXPECT_TRUE(a1.running()) << a1.Log();
  EXPECT_TRUE(a2.running()) << a2.Log();
}

TEST(HostileInput, MalformedPayloadsEndNoNodeAndChangeNoResult) {
  const std::string dir = FreshDirectory("malformed");
  // 16 rings: the agents pre-plan for a few seconds, while the referee (which
  // lives only as long as the trial) is sent malformed samples.
  const std::string trial = WriteFile(dir + "/spoilt.yaml", TrialText("spoilt", 16));
  const std::string domain = std::to_string(kMalformedDomain);
  const auto agent = [&](const std::string& id) {
    return std::vector<std::string>{
        COGRASP_AGENT, "--id", id, "--hand", kBarrett, "--domain", domain, "--idle-timeout", "120"};
  };
  Process peer({HOSTILE_PEER, domain, "--malformed"}, dir + "/peer.log");
  ASSERT_TRUE(peer.WaitForLog("ready", seconds(30))) << peer.Log();
  Process a1(agent("a1"), dir + "/agent-a1.log");
  Process a2(agent("a2"), dir + "/agent-a2.log");
  // Every topic's malformed samples reach every node that reads the topic
  // (acknowledged at the RTPS level, before deserialisation) before the trial
  // is announced: the agents read specs, statuses, observations and results.
  for (const char* topic : {"trial_spec", "agent_status", "observation", "trial_result"}) {
    EXPECT_TRUE(peer.WaitForLog(
        std::string("malformed rt/cograsp/") + topic + ": acknowledged by 2 readers", seconds(60)))
        << topic << "\n"
        << peer.Log();
  }
  Process referee(
      {COGRASP_REFEREE, "--results", dir + "/results", "--domain", domain, "--trial", trial},
      dir + "/referee.log");
  // The referee reads statuses, hypotheses and executed grasps.
  EXPECT_TRUE(
      peer.WaitForLog("malformed rt/cograsp/agent_status: acknowledged by 3 readers", seconds(60)))
      << peer.Log();
  for (const char* topic : {"hypotheses", "executed_grasp"}) {
    EXPECT_TRUE(peer.WaitForLog(
        std::string("malformed rt/cograsp/") + topic + ": acknowledged by 1 readers", seconds(60)))
        << topic << "\n"
        << peer.Log();
  }
  ASSERT_EQ(referee.Wait(seconds(240)), 0) << referee.Log();
  ExpectSameAnswer(ReadJson(dir + "/results/spoilt/result.json"), InProcess(dir, trial, "spoilt"));
  // The spoilt samples kept coming during the whole trial; the agents still serve.
  EXPECT_TRUE(peer.running()) << peer.Log();
  EXPECT_EQ(peer.Log().find("could not send"), std::string::npos) << peer.Log();
  EXPECT_TRUE(a1.running()) << a1.Log();
  EXPECT_TRUE(a2.running()) << a2.Log();
}

}  // namespace
}  // namespace cograsp::testing
