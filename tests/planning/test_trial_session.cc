// Whole trials in one process: determinism, the last agent's best response,
// three agents, and a heterogeneous team.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "cograsp/planning/engine.h"
#include "cograsp/planning/trial_session.h"
#include "cograsp/planning/matrices.h"
#include "cograsp/test_support/support.h"

namespace cograsp {
namespace {

// Writes a trial file into this process's own scratch directory (ctest runs tests in parallel).
std::string WriteTrial(const std::string& name, const std::string& body) {
  static const test::ScratchDir scratch("cograsp_in_process_trial");
  return scratch.Write(name + ".yaml", body);
}

std::string TrialText(const std::string& id, const std::string& method, const std::string& agents,
                      const std::string& observation, int n = 16) {
  return "trial:\n  id: " + id + "\n  object: " COGRASP_SOURCE_DIR "/config/objects/box.yaml\n" +
         "  metric: T3\n  method: " + method + "\n  ps: 0.5\n  seed: 5\n  hypotheses: " +
         std::to_string(n) +
         "\n  preplanner: {kind: trajectory, rings: 3, samples_per_ring: 8, rolls: 2}\n" +
         "  monte_carlo_samples: 8\n  observation: " + observation + "\n  agents:\n" + agents;
}

const std::string kBarrett = COGRASP_SOURCE_DIR "/config/hands/barrett_bh8_280.yaml";
const std::string kJaw = COGRASP_SOURCE_DIR "/config/hands/parallel_jaw.yaml";

std::string Agents(const std::vector<std::pair<std::string, std::string>>& agents) {
  std::string s;
  for (const auto& [id, hand] : agents) s += "    - {id: " + id + ", hand: " + hand + "}\n";
  return s;
}

TEST(TrialSession, SameSpecSameResult) {
  const std::string path = WriteTrial(
      "det", TrialText("det", "DE", Agents({{"a1", kBarrett}, {"a2", kBarrett}}),
                       "{model: pose, sigma_position: 0.005, sigma_rotation_deg: 2.0}"));
  TrialSession first(LoadTrial(path)), second(LoadTrial(path));
  const nlohmann::json a = ToJson(first.Run()), b = ToJson(second.Run());
  EXPECT_EQ(a["choices"], b["choices"]);
  EXPECT_EQ(a["go"], b["go"]);
  EXPECT_EQ(a["go_quality"], b["go_quality"]);
  EXPECT_EQ(a["achieved_quality"], b["achieved_quality"]);
  EXPECT_LE(a["achieved_quality"].get<double>(), a["go_quality"].get<double>());
}

TEST(TrialSession, NoiselessSecondAgentMaximisesRowOfQT) {
  for (const std::string method : {"DI", "DA", "DE"}) {
    const std::string path = WriteTrial(
        "row" + method, TrialText("row", method, Agents({{"a1", kBarrett}, {"a2", kBarrett}}),
                                  "{model: pose, sigma_position: 0, sigma_rotation_deg: 0}"));
    TrialSession trial(LoadTrial(path));
    const TrialRecord r = trial.Run();
    const auto sets = trial.hypothesis_sets();
    TrueHandsOracle qt({sets[0], sets[1]}, trial.metric(), nullptr);
    const QualityMatrix m = EvaluateAllPairs(qt);
    const int c1 = trial.choices()[0];
    int best = 0;
    for (int j = 1; j < m.cols; ++j) {
      if (RanksAbove(m.at(c1, j), m.at(c1, best))) best = j;
    }
    EXPECT_EQ(trial.choices()[1], best) << method;
    EXPECT_EQ(r.verdict.achieved.rho, m.at(c1, best).rho) << method;
    // GO is the maximum of the whole matrix.
    for (double v : [&] {
           std::vector<double> all;
           for (const auto& q : m.values) all.push_back(q.rho);
           return all;
         }()) {
      EXPECT_LE(v, r.verdict.go.quality.rho);
    }
  }
}

TEST(TrialSession, ThreeAgents) {
  const std::string path = WriteTrial(
      "three", TrialText("three", "DE",
                         Agents({{"a1", kBarrett}, {"a2", kBarrett}, {"a3", kBarrett}}),
                         "{model: pose, sigma_position: 0.005, sigma_rotation_deg: 2.0}", 8));
  TrialSession trial(LoadTrial(path));
  const TrialRecord r = trial.Run();
  ASSERT_EQ(r.agents.size(), 3u);
  EXPECT_FALSE(r.agents[0].decision.exact);  // two agents after a1: Monte Carlo.
  EXPECT_EQ(r.agents[0].decision.samples, 8);
  EXPECT_TRUE(r.agents[1].decision.exact);   // one agent after a2: exact.
  EXPECT_EQ(r.verdict.go.tuple.size(), 3u);
  EXPECT_EQ(r.verdict.pairs_total, 8 * 8 * 8);
  EXPECT_LE(r.verdict.achieved.rho, r.verdict.go.quality.rho);
}

TEST(TrialSession, HeterogeneousTeamAndContactsModel) {
  const std::string path = WriteTrial(
      "mixed", TrialText("mixed", "DA", Agents({{"a1", kBarrett}, {"a2", kJaw}}),
                         "{model: contacts, sigma_position: 0.005, sigma_rotation_deg: 2.0, "
                         "sigma_contact: 0.002}"));
  TrialSession trial(LoadTrial(path));
  const TrialRecord r = trial.Run();
  EXPECT_EQ(r.agents[0].hand, "barrett_bh8_280");
  EXPECT_NE(r.agents[1].hand, r.agents[0].hand);
  EXPECT_GT(r.agents[1].hypotheses, 0);
  EXPECT_LE(r.verdict.achieved.rho, r.verdict.go.quality.rho);
  const nlohmann::json j = ToJson(r);
  for (const char* key : {"trial", "status", "method", "metric", "choices", "go", "go_quality",
                          "achieved_quality", "percent_from_go", "achieved_epsilon",
                          "pairs_evaluated", "seconds"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
}

}  // namespace
}  // namespace cograsp
