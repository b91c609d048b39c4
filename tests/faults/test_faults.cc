// Network-fault suite (issue 6, docs/faults.md): the referee and every agent on
// its own network namespace, joined by a bridge, driven by
// launch_scripts/fault_trial.sh. Loss, partitions and kills are injected while
// trials run; results are compared with cograsp-plan's in-process answer of the
// same trial file. Needs root and `ip netns`; skips with a message otherwise.
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cograsp/test_support/process.h"

namespace cograsp::testing {
namespace {

namespace fs = std::filesystem;

const std::string kSource = COGRASP_SOURCE_DIR;
const std::string kBarrett = kSource + "/config/hands/barrett_bh8_280.yaml";
const std::string kHarness = kSource + "/launch_scripts/fault_trial.sh";
const std::string kMakeKeystore = kSource + "/launch_scripts/make_keystore.sh";

// The build tree holding cograsp-agent (…/agent/cograsp-agent).
std::string BuildDir() { return fs::path(COGRASP_AGENT).parent_path().parent_path().string(); }

// Runs @p argv to its end as the leader of its own process group, stdout and
// stderr in @p log; after @p timeout SIGTERM to the whole group (as timeout(1)
// does: the harness then removes its namespaces), SIGKILL 30 s later. Its exit
// code (128+N for signal N), 124 on time-out.
int RunLogged(const std::vector<std::string>& argv, const std::string& log,
              std::chrono::seconds timeout,
              const std::vector<std::pair<std::string, std::string>>& env = {}) {
  test::ChildOptions options;
  options.log_path = log;
  options.env = env;
  options.own_group = true;
  const auto code = test::RunToEnd(argv, options, timeout, SIGTERM, std::chrono::seconds(30));
  return code ? *code : 124;
}

// The words of @p text, split at spaces (fault options hold no quotes).
std::vector<std::string> Words(const std::string& text) {
  std::vector<std::string> words;
  std::istringstream in(text);
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Why the suite cannot run here, or "" when it can.
std::string Unavailable() {
  if (geteuid() != 0) return "not root (network namespaces need root)";
  const std::string probe =
      (fs::temp_directory_path() / ("cograsp-faults-probe-" + std::to_string(getpid()) + ".txt"))
          .string();
  const int code = RunLogged({"bash", "-c", "source \"$1\" && cg_available", "probe",
                              kSource + "/launch_scripts/lib/netns.sh"},
                             probe, std::chrono::seconds(60));
  const std::string output = ReadText(probe);
  fs::remove(probe);
  if (code != 0) return "network namespaces unavailable: " + output;
  return "";
}

#define SKIP_UNLESS_NETNS()                                            \
  do {                                                                 \
    const std::string why = Unavailable();                             \
    if (!why.empty()) GTEST_SKIP() << "faults suite skipped: " << why; \
  } while (0)

// A small trial: the box, T3, two agents, 10 hypotheses from a small
// trajectory sampler (6 + seed % 3 samples per ring, so that consecutive
// trials never share pre-planning through the agents' cache and each
// pre-plans for ~0.5 s; one stand-off, so that a closing per approach keeps the
// timing the fault scenarios are built around), safe time-outs: under 50 % loss Fast DDS's endpoint
// discovery can take ~20 s, so the first trial's discovery and turns may wait
// that long (docs/faults.md); they only cost time when something is wrong.
struct TrialOptions {
  std::string id;
  int seed = 11;
  std::string method = "DE";
  std::vector<std::pair<std::string, std::string>> agents = {{"a1", kBarrett}, {"a2", kBarrett}};
  int rings = 2;  // more rings: a longer pre-planning, for faults timed into it.
  // Under DDS Security and loss, endpoint matching takes longer still (see
  // SecureLoss30PercentSameAnswers): such trials get longer time-outs.
  std::string timeouts = "{discovery: 40, preplan: 30, turn: 40}";
};

// Rings that make pre-planning last seconds, so that a partition started 0.3 s
// into the trial falls inside it.
constexpr int kLongPreplanRings = 40;

std::string TrialText(const TrialOptions& o) {
  std::string agents;
  for (const auto& [id, hand] : o.agents) agents += "    - {id: " + id + ", hand: " + hand + "}\n";
  return "trial:\n  id: " + o.id + "\n  object: " + kSource + "/config/objects/box.yaml\n" +
         "  metric: T3\n  method: " + o.method + "\n  ps: 0.5\n  seed: " + std::to_string(o.seed) +
         "\n  hypotheses: 10\n"
         "  preplanner: {kind: trajectory, rings: " +
         std::to_string(o.rings) + ", samples_per_ring: " + std::to_string(6 + o.seed % 3) +
         ", rolls: 2, standoffs: [0]}\n"
         "  monte_carlo_samples: 8\n"
         "  observation: {model: pose, sigma_position: 0.005, sigma_rotation_deg: 2.0}\n"
         "  timeouts: " +
         o.timeouts + "\n  agents:\n" + agents;
}

std::vector<nlohmann::json> ReadLines(const std::string& path) {
  std::vector<nlohmann::json> lines;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    // A torn line would throw here and fail the test.
    lines.push_back(nlohmann::json::parse(line));
  }
  return lines;
}

// One scenario: a fresh directory with trial files, harness runs, reference answers.
class FaultScenario {
 public:
  explicit FaultScenario(const std::string& name) {
    dir_ = (fs::temp_directory_path() / ("cograsp-faults-" + name + "-" + std::to_string(getpid())))
               .string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }

  /// Writes the trial file of @p o; its path.
  std::string AddTrial(const TrialOptions& o) {
    const std::string path = dir_ + "/" + o.id + ".yaml";
    std::ofstream(path) << TrialText(o);
    trials_.push_back(path);
    ids_.push_back(o.id);
    return path;
  }

  /// From now on the harness runs with DDS Security (`--security`): a keystore
  /// with the referee and @p agents is made here, by make_keystore.sh.
  void Secure(const std::vector<std::string>& agents) {
    keystore_ = dir_ + "/keystore";
    std::vector<std::string> argv{"bash", kMakeKeystore, keystore_, "referee"};
    argv.insert(argv.end(), agents.begin(), agents.end());
    const std::string log = dir_ + "/keystore.log";
    ASSERT_EQ(RunLogged(argv, log, std::chrono::seconds(120)), 0) << ReadText(log);
  }

  /// Runs the harness over every trial with @p faults; prints its report; the exit code.
  int Run(const std::string& faults, const std::string& out = "run") {
    std::vector<std::string> argv{"bash", kHarness, "--out", dir_ + "/" + out, "--timeout", "240"};
    for (const std::string& t : trials_) argv.insert(argv.end(), {"--trial", t});
    for (const std::string& word : Words(faults)) argv.push_back(word);
    if (!keystore_.empty()) argv.insert(argv.end(), {"--security", keystore_});
    std::cout << "[scenario] fault_trial.sh ... " << faults << std::endl;
    const int code = RunLogged(argv, dir_ + "/" + out + ".log", std::chrono::seconds(300),
                               {{"COGRASP_BUILD", BuildDir()}});
    log_ = ReadText(dir_ + "/" + out + ".log");
    std::cout << log_ << "[scenario] exit code " << code << std::endl;
    ExpectNothingLeft();
    if (!keystore_.empty()) {
      EXPECT_NE(log_.find("DDS Security with keystore " + keystore_), std::string::npos);
    }
    return code;
  }

  /// The harness output of the last Run.
  const std::string& log() const { return log_; }
  /// A log file of the last run (e.g. "agent-a1.log").
  std::string ProcessLog(const std::string& name, const std::string& out = "run") const {
    return ReadText(dir_ + "/" + out + "/logs/" + name);
  }
  /// results.jsonl of a run, line by line (throws on a torn line).
  std::vector<nlohmann::json> Results(const std::string& out = "run") const {
    return ReadLines(dir_ + "/" + out + "/results.jsonl");
  }
  /// The line of @p trial in @p lines; fails when it is not there exactly once.
  static nlohmann::json Line(const std::vector<nlohmann::json>& lines, const std::string& trial) {
    nlohmann::json found;
    int count = 0;
    for (const auto& j : lines) {
      if (j.value("trial", "") == trial) {
        found = j;
        ++count;
      }
    }
    EXPECT_EQ(count, 1) << "trial " << trial << " in results.jsonl";
    return found;
  }

  /// cograsp-plan's in-process result of @p trial (cached per scenario).
  const nlohmann::json& Reference(const std::string& trial) {
    auto it = reference_.find(trial);
    if (it != reference_.end()) return it->second;
    const std::string out = dir_ + "/plan-" + trial;
    const int code =
        RunLogged({COGRASP_PLAN, "--trial", dir_ + "/" + trial + ".yaml", "--out", out},
                  out + ".log", std::chrono::seconds(300));
    EXPECT_EQ(code, 0) << ReadText(out + ".log");
    return reference_[trial] = nlohmann::json::parse(ReadText(out + "/result.json"));
  }

  /// The trial ended ok with the in-process answer, digit for digit.
  void ExpectSameAsInProcess(const nlohmann::json& result) {
    const std::string trial = result.value("trial", "");
    ASSERT_EQ(result.value("status", ""), "ok") << result.dump();
    const nlohmann::json& local = Reference(trial);
    for (const char* key : {"choices", "go", "go_quality", "achieved_quality", "achieved_epsilon",
                            "go_epsilon", "percent_from_go"}) {
      EXPECT_EQ(result[key], local[key]) << "trial " << trial << ", " << key;
    }
  }

  const std::vector<std::string>& ids() const { return ids_; }

 private:
  // The run's namespaces (cg<pid>-*) are gone after the harness returns.
  void ExpectNothingLeft() const {
    std::smatch m;
    if (!std::regex_search(log_, m, std::regex("run (cg[0-9]+):"))) {
      ADD_FAILURE() << "no run prefix in the harness output";
      return;
    }
    const std::string listing = dir_ + "/netns.txt";
    RunLogged({"ip", "netns", "list"}, listing, std::chrono::seconds(30));
    const std::string namespaces = ReadText(listing);
    EXPECT_EQ(namespaces.find(m[1].str() + "-"), std::string::npos) << "namespaces left behind:\n"
                                                                    << namespaces;
  }

  std::string dir_, log_, keystore_;
  std::vector<std::string> trials_, ids_;
  std::map<std::string, nlohmann::json> reference_;
};

// Time-outs of the trials run under DDS Security and loss.
const char* const kSecureLossTimeouts = "{discovery: 90, preplan: 90, turn: 90}";

// Every trial ends ok with the loss-free in-process answer at this loss rate
// (with DDS Security when @p secure).
void ExpectLossTolerated(const std::string& name, const std::string& rate, bool secure = false) {
  FaultScenario s(name);
  TrialOptions a{"loss-a", 11}, b{"loss-b", 12, "DA"};
  if (secure) {
    s.Secure({"a1", "a2"});
    a.timeouts = b.timeouts = kSecureLossTimeouts;
  }
  s.AddTrial(a);
  s.AddTrial(b);
  EXPECT_EQ(s.Run("--loss " + rate), 0);
  const auto lines = s.Results();
  ASSERT_EQ(lines.size(), 2u);
  for (const auto& id : s.ids()) s.ExpectSameAsInProcess(FaultScenario::Line(lines, id));
  EXPECT_NE(s.log().find("drop " + std::to_string(static_cast<int>(std::stod(rate) * 1000 + 0.5)) +
                         "/1000 of UDP datagrams out"),
            std::string::npos);
}

TEST(Faults, Loss10PercentSameAnswers) {
  SKIP_UNLESS_NETNS();
  ExpectLossTolerated("loss10", "0.1");
}

TEST(Faults, Loss30PercentSameAnswers) {
  SKIP_UNLESS_NETNS();
  ExpectLossTolerated("loss30", "0.3");
}

TEST(Faults, Loss50PercentSameAnswers) {
  SKIP_UNLESS_NETNS();
  ExpectLossTolerated("loss50", "0.5");
}

// Under DDS Security (authentication handshakes, encrypted and signed
// messages, all through the same lossy links) the answers stay the same. The
// first trial is slow: at 30 % loss a2's executed grasp reached the referee
// 36 s after it was written (its secure endpoints were matched that late), so
// these trials have time-outs of 90 s.
TEST(Faults, SecureLoss30PercentSameAnswers) {
  SKIP_UNLESS_NETNS();
  ExpectLossTolerated("secure-loss30", "0.3", true);
}

TEST(Faults, PartitionShorterThanLeaseCompletes) {
  SKIP_UNLESS_NETNS();
  FaultScenario s("partition-short");
  s.AddTrial({"short-a", 13, "DE", {{"a1", kBarrett}, {"a2", kBarrett}}, kLongPreplanRings});
  // Lease 2 s; a2 cut off for 1 s while it pre-plans.
  EXPECT_EQ(s.Run("--lease 2 --partition a2:1@0.3"), 0);
  EXPECT_NE(s.log().find("PARTITION over: a2 reconnected"), std::string::npos);
  const auto lines = s.Results();
  ASSERT_EQ(lines.size(), 1u);
  s.ExpectSameAsInProcess(lines[0]);
}

TEST(Faults, PartitionLongerThanLeaseAbortsThenNextTrialRuns) {
  SKIP_UNLESS_NETNS();
  FaultScenario s("partition-long");
  s.AddTrial({"long-a", 14, "DE", {{"a1", kBarrett}, {"a2", kBarrett}}, kLongPreplanRings});
  s.AddTrial({"long-b", 15});
  // Lease 2 s; a2 cut off for 4 s in the first trial.
  EXPECT_EQ(s.Run("--lease 2 --partition a2:4@0.3"), 3);
  const auto lines = s.Results();
  ASSERT_EQ(lines.size(), 2u);
  const nlohmann::json first = FaultScenario::Line(lines, "long-a");
  EXPECT_EQ(first.value("status", ""), "aborted");
  EXPECT_NE(first.value("reason", "").find("agent a2 lost (liveliness lease of 2000 ms expired)"),
            std::string::npos)
      << first.value("reason", "");
  s.ExpectSameAsInProcess(FaultScenario::Line(lines, "long-b"));
}

// Three trials; @p kill in the second; the first ok before the fault, the third after
// (with DDS Security when @p secure). Returns the scenario for further checks.
std::unique_ptr<FaultScenario> ExpectKillSurvived(
    const std::string& name, const std::string& kill, bool second_ok,
    const std::vector<std::pair<std::string, std::string>>& agents, bool secure = false) {
  auto scenario = std::make_unique<FaultScenario>(name);
  FaultScenario& s = *scenario;
  if (secure) {
    std::vector<std::string> ids;
    for (const auto& agent : agents) ids.push_back(agent.first);
    s.Secure(ids);
  }
  s.AddTrial({"k1", 21, "DE", agents});
  // k2 pre-plans for seconds: the harness arms its hold (for a kill in a turn)
  // when k1 ends, and the agents' turns come right after their pre-planning.
  s.AddTrial({"k2", 22, "DE", agents, kLongPreplanRings});
  s.AddTrial({"k3", 23, "DE", agents});
  const int code = s.Run("--kill " + kill + " --restart --at-trial k2");
  EXPECT_EQ(code, second_ok ? 0 : 3);
  EXPECT_NE(s.log().find("KILL: SIGKILL to"), std::string::npos);
  EXPECT_NE(s.log().find("VERDICT"), std::string::npos);
  const auto lines = s.Results();  // every line parses: none torn.
  EXPECT_EQ(lines.size(), 3u);
  if (lines.size() != 3u) return scenario;
  // Appended in order: the result written before the fault is the first line.
  EXPECT_EQ(lines[0].value("trial", ""), "k1");
  s.ExpectSameAsInProcess(lines[0]);
  const nlohmann::json second = FaultScenario::Line(lines, "k2");
  if (second_ok) {
    s.ExpectSameAsInProcess(second);
  } else {
    EXPECT_EQ(second.value("status", ""), "aborted");
    EXPECT_NE(second.value("reason", "").find("agent a2"), std::string::npos)
        << second.value("reason", "");
  }
  s.ExpectSameAsInProcess(FaultScenario::Line(lines, "k3"));
  return scenario;
}

TEST(Faults, AgentKilledWhilePreplanningAbortsThenRestartedAgentServes) {
  SKIP_UNLESS_NETNS();
  const auto s =
      ExpectKillSurvived("kill-plan", "a2@plan", false, {{"a1", kBarrett}, {"a2", kBarrett}});
  EXPECT_NE(s->log().find("at the kill, agents that had executed in trial k2: none\n"),
            std::string::npos);
}

TEST(Faults, AgentKilledInItsTurnAbortsThenRestartedAgentServes) {
  SKIP_UNLESS_NETNS();
  // The harness kills a2 once a1 has executed, while a2 waits for a1's
  // observation (which it is made to drop until the kill).
  const auto s =
      ExpectKillSurvived("kill-turn", "a2@turn", false, {{"a1", kBarrett}, {"a2", kBarrett}});
  EXPECT_NE(s->log().find("at the kill, agents that had executed in trial k2: a1\n"),
            std::string::npos);
  // a1 only decides once the whole team is READY: a2 had finished pre-planning.
  EXPECT_NE(s->ProcessLog("agent-a1.log").find("trial k2: executed hypothesis"), std::string::npos);
  EXPECT_EQ(s->ProcessLog("agent-a2.log").find("trial k2: executed hypothesis"), std::string::npos);
}

// The same kills under DDS Security: the referee sees the lost liveliness of
// the authenticated a2, names it and aborts; the restarted a2 authenticates
// again (a new participant with the same enclave) and serves the third trial.
TEST(Faults, SecureAgentKilledWhilePreplanningAbortsThenRestartedAgentServes) {
  SKIP_UNLESS_NETNS();
  const auto s = ExpectKillSurvived("secure-kill-plan", "a2@plan", false,
                                    {{"a1", kBarrett}, {"a2", kBarrett}}, true);
  EXPECT_NE(s->log().find("at the kill, agents that had executed in trial k2: none\n"),
            std::string::npos);
  EXPECT_NE(s->log().find("trial k2: aborted: agent a2 lost (liveliness lease of 2000 ms expired)"),
            std::string::npos);
}

// In a2's turn: held a2 still hears a1's discovery and liveliness traffic
// (only user data is held), so a pre-planning longer than the 20 s participant
// lease does not end the match, and a2's READY reaches a1 through the
// authenticated, encrypted channel set up in k1.
TEST(Faults, SecureAgentKilledInItsTurnAbortsThenRestartedAgentServes) {
  SKIP_UNLESS_NETNS();
  const auto s = ExpectKillSurvived("secure-kill-turn", "a2@turn", false,
                                    {{"a1", kBarrett}, {"a2", kBarrett}}, true);
  EXPECT_NE(s->log().find("at the kill, agents that had executed in trial k2: a1\n"),
            std::string::npos);
  EXPECT_NE(s->log().find("trial k2: aborted: agent a2 lost (liveliness lease of 2000 ms expired)"),
            std::string::npos);
  EXPECT_NE(s->ProcessLog("agent-a1.log").find("trial k2: executed hypothesis"), std::string::npos);
  EXPECT_EQ(s->ProcessLog("agent-a2.log").find("trial k2: executed hypothesis"), std::string::npos);
}

TEST(Faults, RefereeKilledAndRestartedResumes) {
  SKIP_UNLESS_NETNS();
  const auto s = ExpectKillSurvived("kill-referee", "referee@turn", true,
                                    {{"a1", kBarrett}, {"a2", kBarrett}});
  // Killed in the turns: the first agent had executed, the second not yet.
  EXPECT_NE(s->log().find("at the kill, agents that had executed in trial k2: a1\n"),
            std::string::npos);
  // The restarted referee kept k1 and ran k2 again.
  EXPECT_NE(s->ProcessLog("referee.log").find("trial k1: already in results.jsonl, skipped"),
            std::string::npos);
}

}  // namespace
}  // namespace cograsp::testing
