// A participant of another DDS vendor takes part from the types alone: a
// Cyclone DDS reader built from idl/TrialResult.idl by Cyclone's idlc (not
// linked to cograsp) reads the referee's TrialResult of a run_trial.sh trial,
// and its typed fields equal cograsp-plan's result for the same trial.
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "process.h"

namespace cograsp::testing {
namespace {

using std::chrono::seconds;

const std::string kSource = COGRASP_SOURCE_DIR;
const std::string kBarrett = kSource + "/config/hands/barrett_bh8_280.yaml";

// A small two-agent trial (as in test_dds_trials).
std::string TrialText() {
  return "trial:\n  id: cyclone\n  object: " + kSource + "/config/objects/box.yaml\n" +
         "  metric: T3\n  method: DE\n  ps: 0.5\n  seed: 11\n  hypotheses: 12\n"
         "  preplanner: {kind: trajectory, rings: 2, samples_per_ring: 6, rolls: 2}\n"
         "  monte_carlo_samples: 8\n"
         "  observation: {model: pose, sigma_position: 0.005, sigma_rotation_deg: 2.0}\n"
         "  timeouts: {discovery: 15, preplan: 60, turn: 30}\n  agents:\n"
         "    - {id: a1, hand: " + kBarrett + "}\n    - {id: a2, hand: " + kBarrett + "}\n";
}

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// The JSON line the Cyclone reader printed (its log holds stdout and stderr).
nlohmann::json ReaderLine(const std::string& log) {
  std::istringstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '{') return nlohmann::json::parse(line);
  }
  ADD_FAILURE() << "the Cyclone reader printed no sample:\n" << log;
  return nlohmann::json::object();
}

TEST(CycloneInterop, CycloneReaderSeesTheRefereesResultAsCograspPlanComputesIt) {
  const std::string dir = FreshDirectory("cyclone");
  const std::string trial = WriteFile(dir + "/cyclone.yaml", TrialText());
  const std::string domain = "70";

  Process reader({CYCLONE_READER, domain, "120"}, dir + "/cyclone.log");
  test::ChildOptions run;
  run.log_path = dir + "/run_trial.log";
  run.env = {{"COGRASP_BUILD", COGRASP_BUILD_DIR}};
  run.own_group = true;  // the referee and agents it starts go with it
  EXPECT_EQ(RunToEnd({"bash", kSource + "/launch_scripts/run_trial.sh", "--domain", domain,
                      "--out", dir + "/dds", trial},
                     run, seconds(240), SIGTERM, seconds(10)),
            0);
  ASSERT_EQ(reader.Wait(seconds(120)), 0) << reader.Log();
  const nlohmann::json got = ReaderLine(reader.Log());

  ASSERT_EQ(RunToEnd({COGRASP_PLAN, "--trial", trial, "--out", dir + "/plan"},
                     dir + "/plan.log", seconds(300)),
            0);
  const nlohmann::json plan = ReadJson(dir + "/plan/result.json");
  const nlohmann::json dds = ReadJson(dir + "/dds/cyclone/result.json");

  EXPECT_EQ(got["trial_id"], "cyclone");
  EXPECT_EQ(got["status"], "ok");
  EXPECT_EQ(got["reason"], "");
  EXPECT_EQ(got["agent_ids"], nlohmann::json({"a1", "a2"}));
  EXPECT_EQ(got["attempt"], dds["dds_attempt"]);
  EXPECT_EQ(got["choices"], nlohmann::json({plan["choices"]["a1"], plan["choices"]["a2"]}));
  EXPECT_EQ(got["go_choices"], nlohmann::json({plan["go"]["a1"], plan["go"]["a2"]}));
  // Printed with 17 significant digits: parsed back, the very same doubles.
  EXPECT_EQ(got["quality_ts"].get<double>(), plan["achieved_quality"].get<double>());
  EXPECT_EQ(got["quality_nts"].get<double>(), plan["achieved_epsilon"].get<double>());
  EXPECT_EQ(got["go_quality_ts"].get<double>(), plan["go_quality"].get<double>());
  EXPECT_EQ(got["go_quality_nts"].get<double>(), plan["go_epsilon"].get<double>());
  EXPECT_EQ(got["percent_from_go"].get<double>(), plan["percent_from_go"].get<double>());
  EXPECT_EQ(got["go_is_bound"], false);
  ASSERT_EQ(got["timings"].size(), 2u);
  EXPECT_EQ(got["timings"][0]["agent_id"], "a1");
  EXPECT_EQ(got["timings"][0]["preplan_s"].get<double>(),
            dds["agents"][0]["preplan_seconds"].get<double>());
}

}  // namespace
}  // namespace cograsp::testing
