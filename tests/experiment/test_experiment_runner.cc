#include "cograsp/experiment/runner.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cograsp/planning/engine.h"
#include "cograsp/planning/trial_session.h"
#include "cograsp/planning/result.h"
#include "cograsp/test_support/support.h"

namespace cograsp {
// This file's own namespace: the suite compiles the experiment unit tests as one unity
// build (cmake/CograspHelpers.cmake), where file-local names must not clash.
namespace experiment_runner_test {
namespace {

const std::string kRoot = COGRASP_SOURCE_DIR;

// The runner's memoization is the point here, not the pre-planner: a half-density
// grid (112 box approaches) keeps each trial's pre-planning short.
TrialSpec Trial(const std::string& id, const std::string& metric, const std::string& method,
                std::uint64_t seed, int agents = 2, const std::string& model = "pose") {
  std::string y = "trial:\n  id: " + id + "\n  object: " + kRoot + "/config/objects/box.yaml\n" +
                  "  metric: " + metric + "\n  method: " + method + "\n  ps: 0.5\n  seed: " +
                  std::to_string(seed) + "\n  hypotheses: 8\n  preplanner: {kind: primitive, density: 0.5}\n" +
                  "  observation: {model: " + model + ", sigma_position: 0.01, sigma_rotation_deg: 3}\n" +
                  "  monte_carlo_samples: 8\n  agents:\n";
  for (int k = 0; k < agents; ++k) {
    y += "    - {id: a" + std::to_string(k + 1) + ", hand: " + kRoot + "/config/hands/barrett_bh8_280.yaml}\n";
  }
  return ParseTrial(y, id + ".yaml");
}

// Runs every spec through one memoizing runner and checks that each result is
// exactly what TrialSession gives; returns how many reused a memoized GO.
int ExpectRunnerMatchesTrialSession(const std::vector<TrialSpec>& specs) {
  ExperimentRunner runner(2);
  int memo_go = 0;
  for (const TrialSpec& spec : specs) {
    SCOPED_TRACE(spec.id);
    const nlohmann::json mine = ToJson(runner.Run(spec));
    TrialSession reference(spec, 2);
    const nlohmann::json ref = ToJson(reference.Run());
    EXPECT_EQ(mine["choices"], ref["choices"]);
    EXPECT_EQ(mine["go"], ref["go"]);
    EXPECT_EQ(mine["go_quality"].get<double>(), ref["go_quality"].get<double>());
    EXPECT_EQ(mine["achieved_quality"].get<double>(), ref["achieved_quality"].get<double>());
    EXPECT_EQ(mine["go_epsilon"].get<double>(), ref["go_epsilon"].get<double>());
    EXPECT_EQ(mine["achieved_epsilon"].get<double>(), ref["achieved_epsilon"].get<double>());
    EXPECT_EQ(mine["percent_from_go"].get<double>(), ref["percent_from_go"].get<double>());
    EXPECT_LE(mine["achieved_quality"].get<double>(), mine["go_quality"].get<double>());
    memo_go += mine["memoized"]["go"].get<bool>() ? 1 : 0;
    if (spec.metric == "NTS") {
      // Task qualities of the epsilon-planned grasps, independently.
      const auto sets = reference.hypothesis_sets();
      const GraspMetric t3_metric = MakeMetric("T3", spec.tasks_path);  // outlives the oracle
      TrueHandsOracle t3(sets, t3_metric, nullptr);
      EXPECT_EQ(mine["task_qualities"]["T3"]["go"].get<double>(), t3.Evaluate(reference.verdict().go.tuple).rho);
      EXPECT_EQ(mine["task_qualities"]["T3"]["achieved"].get<double>(), t3.Evaluate(reference.choices()).rho);
      EXPECT_EQ(mine["task_qualities"].size(), 6u);
    } else {
      EXPECT_FALSE(mine.contains("task_qualities"));
    }
  }
  return memo_go;
}

// Every method on two seeds for one metric, two agents.
std::vector<TrialSpec> TwoAgentSpecs(const std::string& metric) {
  std::vector<TrialSpec> specs;
  for (std::uint64_t seed : {11u, 12u}) {
    for (const char* method : {"DI", "DA", "DE"}) {
      specs.push_back(Trial(metric + method + std::to_string(seed), metric, method, seed));
    }
  }
  return specs;
}

// The memoizing runner gives exactly what TrialSession gives, trial after trial
// (split in three tests so that ctest runs them side by side).
TEST(ExperimentRunner, MatchesTrialSessionWithATask) {
  // The primitive pre-planner does not use the seed: GO is shared between trials.
  EXPECT_GT(ExpectRunnerMatchesTrialSession(TwoAgentSpecs("T3")), 0);
}

TEST(ExperimentRunner, MatchesTrialSessionWithEpsilon) {
  EXPECT_GT(ExpectRunnerMatchesTrialSession(TwoAgentSpecs("NTS")), 0);
}

TEST(ExperimentRunner, MatchesTrialSessionWithThreeAgents) {
  ExpectRunnerMatchesTrialSession({Trial("three", "T5", "DE", 5, 3, "contacts"),
                                     Trial("three_again", "T5", "DE", 6, 3, "contacts")});
}

// Two task libraries that both define "T3" (with different wrench sets) must
// not share hypotheses: each trial gives what TrialSession gives for it.
TEST(ExperimentRunner, TaskLibrariesWithTheSameTaskNameDoNotShareHypotheses) {
  const test::ScratchDir scratch("cograsp_two_libraries");
  const std::string other = scratch.path() + "/tasks.yaml";
  {
    std::ofstream out(other);
    out << "tasks:\n  - name: T3\n    force: [1, 0, 0, 0, 0, 0]\n    torque_axes: [tau_x]\n"
        << "    torque: 0.5\n    background: 0.05\n";
  }
  TrialSpec standard = Trial("standard", "T3", "DI", 11);
  TrialSpec custom = Trial("custom", "T3", "DI", 11);
  custom.tasks_path = other;
  ExperimentRunner runner(2);
  runner.Run(standard);
  const nlohmann::json mine = ToJson(runner.Run(custom));
  TrialSession reference(custom, 2);
  const nlohmann::json ref = ToJson(reference.Run());
  EXPECT_EQ(mine["go"], ref["go"]);
  EXPECT_EQ(mine["go_quality"].get<double>(), ref["go_quality"].get<double>());
  EXPECT_EQ(mine["achieved_quality"].get<double>(), ref["achieved_quality"].get<double>());
}

TEST(ExperimentRunner, CorrelationOfOwnAndTrueMatrices) {
  ExperimentRunner runner(2);
  const nlohmann::json r = ToJson(runner.Run(Trial("c", "T3", "DE", 3), {{"estimate_correlation", true}}));
  // Same hand on both agents: Q_1 and Q_T are the same matrix (up to the diagonal,
  // which Q_1 treats as infeasible), so the row-best correlation is high.
  ASSERT_TRUE(r.contains("q1_qt"));
  EXPECT_GT(r["q1_qt"]["row_best_correlation"].get<double>(), 0.5);
  EXPECT_LE(r["q1_qt"]["row_best_correlation"].get<double>(), 1.0 + 1e-12);
}

TEST(ResultsJournal, DropsATornLastLine) {
  const test::ScratchDir scratch("cograsp_results_torn");
  const std::string path = scratch.path() + "/results.jsonl";
  {
    std::ofstream out(path);
    out << R"({"trial": "a", "status": "ok"})" << "\n"
        << R"({"trial": "b", "status": "aborted"})" << "\n"
        << R"({"trial": "c", "sta)";
  }
  std::vector<std::string> warnings;
  ResultsJournal journal(path, [&](const std::string& w) { warnings.push_back(w); });
  EXPECT_EQ(journal.records().size(), 2u);
  EXPECT_EQ(journal.done_ids(), std::set<std::string>({"a"}));
  EXPECT_EQ(journal.bad_lines(), 1);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("line 3"), std::string::npos);
  TrialRecord d;
  d.trial = "d";
  journal.Append(&d);
  const ResultsJournal again(path);
  EXPECT_EQ(again.done_ids(), std::set<std::string>({"a", "d"}));
  EXPECT_EQ(again.bad_lines(), 1);  // the torn line stays, on a line of its own.
  EXPECT_EQ(ResultsJournal(scratch.path() + "/does_not_exist.jsonl").records().size(), 0u);
}

// An aborted trial is not done: it runs again on resume, as attempt 2.
TEST(ResultsJournal, AnAbortedTrialRunsAgainAsTheNextAttempt) {
  const test::ScratchDir scratch("cograsp_results_attempt");
  const std::string path = scratch.path() + "/results.jsonl";
  {
    std::ofstream out(path);
    out << R"({"trial": "x", "status": "aborted", "reason": "agent a2 lost"})" << "\n";
  }
  ResultsJournal journal(path);
  EXPECT_FALSE(journal.done("x"));
  EXPECT_EQ(journal.NextAttempt("x"), 2);
  TrialRecord x;
  x.trial = "x";
  journal.Append(&x);
  EXPECT_EQ(x.attempt, 2);
  const ResultsJournal again(path);
  EXPECT_TRUE(again.done("x"));
  ASSERT_EQ(again.records().size(), 2u);
  EXPECT_EQ(again.records()[1].attempt, 2);
}

// One record per trial attempt: an NTS trial's task qualities are in its only
// record, so results.jsonl has one line per trial (pandas read_json lines=True).
TEST(ExperimentRunner, OneRecordPerTrialWithTaskQualities) {
  const test::ScratchDir scratch("cograsp_one_record");
  const std::string path = scratch.path() + "/results.jsonl";
  std::vector<PlannedTrial> plan;
  for (const char* metric : {"NTS", "T3"}) {
    PlannedTrial t;
    t.id = std::string("one_") + metric;
    t.yaml = "trial:\n  id: " + t.id + "\n  object: " + kRoot + "/config/objects/box.yaml\n" +
             "  metric: " + metric + "\n  method: DI\n  seed: 4\n  hypotheses: 6\n  agents:\n" +
             "    - {id: a1, hand: " + kRoot + "/config/hands/barrett_bh8_280.yaml}\n" +
             "    - {id: a2, hand: " + kRoot + "/config/hands/barrett_bh8_280.yaml}\n";
    t.tags = {{"metric", metric}};
    plan.push_back(t);
  }
  RunBatch(plan, path, 2, {});
  std::ifstream in(path);
  std::vector<nlohmann::json> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0]["trial"], "one_NTS");
  EXPECT_EQ(lines[0]["task_qualities"].size(), 6u);
  EXPECT_FALSE(lines[1].contains("task_qualities"));
  for (const auto& j : lines) {
    EXPECT_EQ(j["schema_version"].get<int>(), kTrialRecordSchemaVersion);
    EXPECT_EQ(j["attempt"].get<int>(), 1);
  }
}

}  // namespace
}  // namespace experiment_runner_test
}  // namespace cograsp
