// Process-level tests of the distributed system (issue: agent and referee
// processes over Fast DDS). Every test uses its own DDS domain.
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "process.h"

namespace cograsp::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

const std::string kSource = COGRASP_SOURCE_DIR;
const std::string kBarrett = kSource + "/config/hands/barrett_bh8_280.yaml";
const std::string kJaw = kSource + "/config/hands/parallel_jaw.yaml";

struct TrialOptions {
  std::string id = "t";
  std::string method = "DE";
  std::vector<std::pair<std::string, std::string>> agents = {{"a1", kBarrett}, {"a2", kBarrett}};
  int hypotheses = 12;
  int rings = 2;
  int samples_per_ring = 6;
  std::string preplanner;  // "" = a small trajectory sampler.
};

std::string TrialText(const TrialOptions& o) {
  std::string agents;
  for (const auto& [id, hand] : o.agents) agents += "    - {id: " + id + ", hand: " + hand + "}\n";
  return "trial:\n  id: " + o.id + "\n  object: " + kSource + "/config/objects/box.yaml\n" +
         "  metric: T3\n  method: " + o.method + "\n  ps: 0.5\n  seed: 11\n  hypotheses: " +
         std::to_string(o.hypotheses) + "\n  preplanner: " +
         (o.preplanner.empty() ? "{kind: trajectory, rings: " + std::to_string(o.rings) +
                                     ", samples_per_ring: " + std::to_string(o.samples_per_ring) + ", standoffs: [0]" +
                                     ", rolls: 2}"
                               : o.preplanner) + "\n" +
         "  monte_carlo_samples: 8\n"
         "  observation: {model: pose, sigma_position: 0.005, sigma_rotation_deg: 2.0}\n"
         "  timeouts: {discovery: 15, preplan: 60, turn: 30}\n  agents:\n" + agents;
}

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::vector<nlohmann::json> ReadLines(const std::string& path) {
  std::vector<nlohmann::json> lines;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

// A referee and agents on one domain, all killed at the end of the test.
class Team {
 public:
  Team(std::string dir, int domain) : dir_(std::move(dir)), domain_(domain) {}

  Process& StartAgent(const std::string& id, const std::string& hand, const std::string& tag = "") {
    agents_.push_back(std::make_unique<Process>(
        std::vector<std::string>{COGRASP_AGENT, "--id", id, "--hand", hand, "--domain",
                                 std::to_string(domain_), "--idle-timeout", "120"},
        dir_ + "/agent-" + id + tag + ".log"));
    return *agents_.back();
  }

  Process& StartReferee(const std::vector<std::string>& trials, const std::string& tag = "") {
    std::vector<std::string> argv{COGRASP_REFEREE, "--results", dir_ + "/results", "--domain",
                                  std::to_string(domain_), "--trial"};
    argv.insert(argv.end(), trials.begin(), trials.end());
    referees_.push_back(std::make_unique<Process>(argv, dir_ + "/referee" + tag + ".log"));
    return *referees_.back();
  }

  std::string results() const { return dir_ + "/results"; }

 private:
  std::string dir_;
  int domain_;
  std::vector<std::unique_ptr<Process>> agents_, referees_;
};

// Runs @p trial in one process with cograsp-plan; its result.json.
nlohmann::json InProcess(const std::string& dir, const std::string& trial) {
  const auto code = RunToEnd({COGRASP_PLAN, "--trial", trial, "--out", dir + "/plan"},
                             dir + "/plan.log", seconds(300));
  EXPECT_EQ(code, 0);
  return ReadJson(dir + "/plan/result.json");
}

void ExpectSameAnswer(const nlohmann::json& dds, const nlohmann::json& local) {
  EXPECT_EQ(dds["status"], "ok") << dds.dump();
  for (const char* key : {"choices", "go", "go_quality", "achieved_quality", "achieved_epsilon",
                          "go_epsilon", "percent_from_go"}) {
    EXPECT_EQ(dds[key], local[key]) << key;
  }
}

// Runs one trial over DDS with the given agents; returns its result.json.
nlohmann::json RunDds(const std::string& dir, int domain, const std::string& trial,
                      const std::vector<std::pair<std::string, std::string>>& agents,
                      int expected_code = 0) {
  Team team(dir, domain);
  for (const auto& [id, hand] : agents) team.StartAgent(id, hand);
  Process& referee = team.StartReferee({trial});
  EXPECT_EQ(referee.Wait(seconds(240)), expected_code) << referee.Log();
  return ReadJson(team.results() + "/" + ReadLines(team.results() + "/results.jsonl")
                                               .back()["trial"].get<std::string>() +
                  "/result.json");
}

TEST(DdsTrial, TwoAgentsGiveTheSameAnswerAsOneProcess) {
  const std::string dir = FreshDirectory("two");
  TrialOptions o;
  o.id = "two";
  const std::string trial = WriteFile(dir + "/two.yaml", TrialText(o));
  const nlohmann::json dds = RunDds(dir, 61, trial, o.agents);
  ExpectSameAnswer(dds, InProcess(dir, trial));
  // Per-agent timings and message latencies are recorded.
  EXPECT_GT(dds["agents"][0]["preplan_seconds"].get<double>(), 0.0);
  EXPECT_TRUE(dds["latencies"]["a2"]["observation_s"].is_number());
  EXPECT_EQ(dds["runner"], "dds");
}

TEST(DdsTrial, ThreeAgents) {
  const std::string dir = FreshDirectory("three");
  TrialOptions o;
  o.id = "three";
  o.hypotheses = 8;
  o.agents = {{"a1", kBarrett}, {"a2", kBarrett}, {"a3", kBarrett}};
  const std::string trial = WriteFile(dir + "/three.yaml", TrialText(o));
  const nlohmann::json dds = RunDds(dir, 62, trial, o.agents);
  EXPECT_EQ(dds["go"].size(), 3u);
  ExpectSameAnswer(dds, InProcess(dir, trial));
}

TEST(DdsTrial, BarrettAndParallelJaw) {
  const std::string dir = FreshDirectory("mixed");
  TrialOptions o;
  o.id = "mixed";
  o.method = "DA";
  o.preplanner = "primitive";
  o.agents = {{"a1", kBarrett}, {"a2", kJaw}};
  const std::string trial = WriteFile(dir + "/mixed.yaml", TrialText(o));
  const nlohmann::json dds = RunDds(dir, 63, trial, o.agents);
  EXPECT_NE(dds["agents"][0]["hand"], dds["agents"][1]["hand"]);
  ExpectSameAnswer(dds, InProcess(dir, trial));
}

TEST(DdsTrial, KilledAgentAbortsTheTrialAndARestartedOneServesTheNext) {
  const std::string dir = FreshDirectory("kill");
  TrialOptions first, second;
  first.id = "doomed";
  first.rings = 40;  // a pre-planning of seconds, to kill the agent in it.
  first.samples_per_ring = 40;
  second.id = "after";
  const std::string t1 = WriteFile(dir + "/doomed.yaml", TrialText(first));
  const std::string t2 = WriteFile(dir + "/after.yaml", TrialText(second));
  Team team(dir, 64);
  team.StartAgent("a1", kBarrett);
  Process& a2 = team.StartAgent("a2", kBarrett);
  Process& referee = team.StartReferee({t1, t2});
  // Kill a2 while it pre-plans, once the referee knows it (discovery is per
  // endpoint, so a2 may hear the spec before the referee hears a2).
  ASSERT_TRUE(a2.WaitForLog("trial doomed: pre-planning", seconds(60))) << a2.Log();
  ASSERT_TRUE(referee.WaitForLog("trial doomed: agent a2 is here", seconds(30))) << referee.Log();
  a2.Signal(SIGKILL);
  const auto killed = std::chrono::steady_clock::now();
  // The verdict on the first trial: aborted, naming the agent.
  std::vector<nlohmann::json> lines;
  while (lines.empty() && std::chrono::steady_clock::now() - killed < seconds(30)) {
    std::this_thread::sleep_for(milliseconds(50));
    if (std::filesystem::exists(team.results() + "/results.jsonl")) {
      lines = ReadLines(team.results() + "/results.jsonl");
    }
  }
  const double verdict_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
  ASSERT_EQ(lines.size(), 1u) << referee.Log();
  EXPECT_EQ(lines[0]["trial"], "doomed");
  EXPECT_EQ(lines[0]["status"], "aborted");
  EXPECT_NE(lines[0]["reason"].get<std::string>().find("agent a2 lost"), std::string::npos)
      << lines[0]["reason"];
  std::cerr << "kill -> verdict: " << verdict_s << " s (lease 2 s)\n";
  EXPECT_LT(verdict_s, 10.0);  // no hang: the lease is 2 s.
  EXPECT_TRUE(std::filesystem::exists(team.results() + "/doomed/result.json"));
  // A restarted a2 serves the next trial.
  team.StartAgent("a2", kBarrett, "-restarted");
  EXPECT_EQ(referee.Wait(seconds(180)), 3) << referee.Log();  // 3: one trial aborted.
  lines = ReadLines(team.results() + "/results.jsonl");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1]["trial"], "after");
  EXPECT_EQ(lines[1]["status"], "ok") << lines[1].dump();
}

TEST(DdsTrial, AgentsFinishTheirTurnsWhenTheRefereeVanishes) {
  const std::string dir = FreshDirectory("noref");
  TrialOptions first, second;
  first.id = "orphan";
  second.id = "adopted";
  const std::string t1 = WriteFile(dir + "/orphan.yaml", TrialText(first));
  const std::string t2 = WriteFile(dir + "/adopted.yaml", TrialText(second));
  Team team(dir, 65);
  Process& a1 = team.StartAgent("a1", kBarrett);
  Process& a2 = team.StartAgent("a2", kBarrett);
  Process& referee = team.StartReferee({t1}, "-1");
  ASSERT_TRUE(referee.WaitForLog("trial orphan: announced", seconds(60))) << referee.Log();
  ASSERT_TRUE(a1.WaitForLog("trial orphan: pre-planning", seconds(60))) << a1.Log();
  referee.Signal(SIGKILL);
  ASSERT_TRUE(a2.WaitForLog("trial orphan: executed hypothesis", seconds(120))) << a2.Log();
  EXPECT_NE(a1.Log().find("trial orphan: executed hypothesis"), std::string::npos);
  // A new referee announces the next trial; the same agents serve it.
  Process& again = team.StartReferee({t2}, "-2");
  EXPECT_EQ(again.Wait(seconds(180)), 0) << again.Log();
  const auto lines = ReadLines(team.results() + "/results.jsonl");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0]["trial"], "adopted");
  EXPECT_EQ(lines[0]["status"], "ok");
}

TEST(DdsTrial, BadInputsFailClearlyWithoutHanging) {
  const std::string dir = FreshDirectory("bad");
  // A malformed trial: the referee names the file, exits 2.
  const std::string broken = WriteFile(dir + "/broken.yaml", "trial:\n  id: [oops\n");
  {
    Process referee({COGRASP_REFEREE, "--trial", broken, "--results", dir + "/r", "--domain", "66"},
                    dir + "/referee-broken.log");
    EXPECT_EQ(referee.Wait(seconds(30)), 2);
    EXPECT_NE(referee.Log().find(broken), std::string::npos) << referee.Log();
  }
  // A missing hand file: the agent names it, exits 2.
  {
    Process agent({COGRASP_AGENT, "--id", "a1", "--hand", dir + "/nohand.yaml", "--domain", "66"},
                  dir + "/agent-nohand.log");
    EXPECT_EQ(agent.Wait(seconds(30)), 2);
    EXPECT_NE(agent.Log().find("nohand.yaml"), std::string::npos) << agent.Log();
  }
  // Two agents with one id: the second one refuses to run.
  {
    Team team(dir, 67);
    Process& first = team.StartAgent("a1", kBarrett, "-first");
    ASSERT_TRUE(first.WaitForLog("ready on domain", seconds(30)));
    Process& second = team.StartAgent("a1", kBarrett, "-second");
    EXPECT_EQ(second.Wait(seconds(30)), 2);
    EXPECT_NE(second.Log().find("another agent process with id 'a1'"), std::string::npos)
        << second.Log();
    EXPECT_TRUE(first.running());
  }
  // An agent whose hand differs from the trial's: the trial is aborted with the reason.
  {
    TrialOptions o;
    o.id = "mismatch";
    const std::string trial = WriteFile(dir + "/mismatch.yaml", TrialText(o));
    const nlohmann::json r = RunDds(dir, 68, trial, {{"a1", kBarrett}, {"a2", kJaw}}, 3);
    EXPECT_EQ(r["status"], "aborted");
    EXPECT_NE(r["reason"].get<std::string>().find("agent a2 runs hand"), std::string::npos)
        << r["reason"];
  }
}

}  // namespace
}  // namespace cograsp::testing
