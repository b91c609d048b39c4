// A participant of another DDS vendor takes part from the types alone. Two
// Cyclone DDS programs, built from idl/*.idl by Cyclone's idlc and not linked
// to cograsp, stand in for cograsp's own nodes:
// - a reader of the referee's TrialResult of a run_trial.sh trial: its typed
//   fields equal cograsp-plan's result for the same trial;
// - an announcer that publishes a TrialSpec filled from typed fields (a
//   name=value file this test writes) to two cograsp-agent processes, without
//   a referee, and prints their AgentStatus, Hypotheses and ExecutedGrasp:
//   the hypotheses and executed grasps equal cograsp-plan's for the same
//   trial, and a spec with a wrong object checksum makes both agents fail.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cograsp/model/hand.h"
#include "cograsp/model/object.h"
#include "cograsp/planning/trial.h"
#include "cograsp/planning/trial_cache.h"
#include "process.h"

namespace cograsp::testing {
namespace {

using std::chrono::seconds;

const std::string kSource = COGRASP_SOURCE_DIR;
const std::string kBarrett = kSource + "/config/hands/barrett_bh8_280.yaml";

// A small two-agent trial (as in test_dds_trials).
std::string TrialText(const std::string& id = "cyclone") {
  return "trial:\n  id: " + id + "\n  object: " + kSource + "/config/objects/box.yaml\n" +
         "  metric: T3\n  method: DE\n  ps: 0.5\n  seed: 11\n  hypotheses: 12\n"
         "  preplanner: {kind: trajectory, rings: 2, samples_per_ring: 6, rolls: 2}\n"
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
  EXPECT_EQ(RunToEnd({"bash", kSource + "/launch_scripts/run_trial.sh", "--domain", domain, "--out",
                      dir + "/dds", trial},
                     run, seconds(240), SIGTERM, seconds(10)),
            0);
  ASSERT_EQ(reader.Wait(seconds(120)), 0) << reader.Log();
  const nlohmann::json got = ReaderLine(reader.Log());

  ASSERT_EQ(RunToEnd({COGRASP_PLAN, "--trial", trial, "--out", dir + "/plan"}, dir + "/plan.log",
                     seconds(300)),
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

// The announcer's domain (CycloneReaderSees... uses 70).
const std::string kAnnounceDomain = "71";

std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// Every typed field of TrialSpec for @p trial_path, one "name=value" line
// each, as the Cyclone announcer reads them. The values are the trial file's
// (its defaults filled in by cograsp's trial loader); checksums and names come
// from cograsp's hand and object loaders. @p object_checksum overrides the
// object's checksum when not empty.
std::string SpecFields(const std::string& trial_path, const std::string& object_checksum = "") {
  const TrialSpec t = LoadTrial(trial_path);
  const Object object = LoadObject(t.object_path);
  std::ostringstream f;
  f << "trial_id=" << t.id << "\nattempt=0\nobject_id=" << object.name()
    << "\nobject_checksum=" << (object_checksum.empty() ? object.checksum() : object_checksum)
    << "\nobject_path="
    << t.object_path
    // The drawn placement of a trial without placement ranges: the nominal pose.
    << "\npose_wo.position=0 0 0\npose_wo.orientation=1 0 0 0"
    << "\nplacement_yaw_deg=" << Number(t.placement.yaw_deg)
    << "\nplacement_offset_m=" << Number(t.placement.offset_m) << "\nmetric=" << t.metric
    << "\ntasks_path=" << t.tasks_path << "\ntasks_checksum=" << FileChecksum(t.tasks_path)
    << "\nmethod=" << ToString(t.method) << "\np_success=" << Number(t.ps)
    << "\nobservation.kind=" << ToString(t.observation.model)
    << "\nobservation.sigma_position_m=" << Number(t.observation.sigma_position)
    << "\nobservation.sigma_rotation_deg=" << Number(t.observation.sigma_rotation_deg)
    << "\nobservation.sigma_contact_m=" << Number(t.observation.sigma_contact)
    << "\nseed=" << t.seed << "\nnum_hypotheses=" << t.hypotheses
    << "\npreplanner.kind=" << t.preplanner.kind << "\npreplanner.rings=" << t.preplanner.rings
    << "\npreplanner.samples_per_ring=" << t.preplanner.samples_per_ring
    << "\npreplanner.rolls=" << t.preplanner.rolls
    << "\npreplanner.density=" << Number(t.preplanner.density) << "\npreplanner.standoffs_m=";
  for (std::size_t k = 0; k < t.preplanner.standoffs.size(); ++k) {
    f << (k ? " " : "") << Number(t.preplanner.standoffs[k]);
  }
  f << "\npreplanner.jitter=" << (t.preplanner.jitter ? 1 : 0)
    << "\nmonte_carlo_samples=" << t.monte_carlo_samples << "\nprune=" << (t.prune ? 1 : 0)
    << "\ntimeouts.discovery_s=" << Number(t.timeouts.discovery)
    << "\ntimeouts.preplan_s=" << Number(t.timeouts.preplan)
    << "\ntimeouts.turn_s=" << Number(t.timeouts.turn) << "\n";
  for (std::size_t k = 0; k < t.agents.size(); ++k) {
    const Hand hand = LoadHand(t.agents[k].hand_path);
    const std::string slot = "agents[" + std::to_string(k) + "].";
    f << slot << "agent_id=" << t.agents[k].id << "\n"
      << slot << "hand_id=" << hand.name() << "\n"
      << slot << "hand_checksum=" << hand.checksum() << "\n"
      << slot << "preplan_seed_agent=" << PreplanSeedAgent(t, static_cast<int>(k)) << "\n";
  }
  return f.str();
}

// The JSON lines the announcer printed, by topic and agent: the last sample of
// each topic and agent for @p trial_id.
std::map<std::string, std::map<std::string, nlohmann::json>> AnnouncerSamples(
    const std::string& log, const std::string& trial_id) {
  std::map<std::string, std::map<std::string, nlohmann::json>> found;
  std::istringstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] != '{') continue;
    const nlohmann::json j = nlohmann::json::parse(line);
    if (j["trial_id"] == trial_id) found[j["topic"]][j["agent_id"]] = j;
  }
  return found;
}

// Every state each agent published for @p trial_id, in order.
std::map<std::string, std::vector<std::string>> StatesOf(const std::string& log,
                                                         const std::string& trial_id) {
  std::map<std::string, std::vector<std::string>> states;
  std::istringstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] != '{') continue;
    const nlohmann::json j = nlohmann::json::parse(line);
    if (j["topic"] == "agent_status" && j["trial_id"] == trial_id) {
      states[j["agent_id"]].push_back(j["state"]);
    }
  }
  return states;
}

// cograsp-plan's hypotheses of one agent (DIR/hypotheses/ID.csv): per row
// index, x, y, z, qw, qx, qy, qz, rho, signed, epsilon, contacts.
std::vector<std::vector<double>> PlanHypotheses(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::vector<double>> rows;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

void ExpectPose(const nlohmann::json& got, const std::vector<double>& row,
                const std::string& what) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(got["position"][i].get<double>(), row[1 + i], 1e-12) << what << " position " << i;
  }
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(got["orientation"][i].get<double>(), row[4 + i], 1e-12)
        << what << " orientation " << i;
  }
}

TEST(CycloneInterop, ACycloneAnnouncerRunsATrialOnTwoAgents) {
  const std::string dir = FreshDirectory("cyclone_announce");
  const std::string trial = WriteFile(dir + "/cyclone_typed.yaml", TrialText("cyclone_typed"));
  const std::string spec = WriteFile(dir + "/spec.txt", SpecFields(trial));
  Process a1({COGRASP_AGENT, "--id", "a1", "--hand", kBarrett, "--domain", kAnnounceDomain,
              "--idle-timeout", "120"},
             dir + "/a1.log");
  Process a2({COGRASP_AGENT, "--id", "a2", "--hand", kBarrett, "--domain", kAnnounceDomain,
              "--idle-timeout", "120"},
             dir + "/a2.log");
  Process announcer({CYCLONE_ANNOUNCER, kAnnounceDomain, spec, "120"}, dir + "/announcer.log");
  ASSERT_EQ(announcer.Wait(seconds(150)), 0) << announcer.Log() << a1.Log() << a2.Log();
  const std::string log = announcer.Log();
  auto got = AnnouncerSamples(log, "cyclone_typed");
  const auto states = StatesOf(log, "cyclone_typed");

  ASSERT_EQ(RunToEnd({COGRASP_PLAN, "--trial", trial, "--out", dir + "/plan"}, dir + "/plan.log",
                     seconds(300)),
            0);
  const nlohmann::json plan = ReadJson(dir + "/plan/result.json");
  for (const std::string id : {"a1", "a2"}) {
    SCOPED_TRACE(id);
    ASSERT_EQ(got["hypotheses"].count(id), 1u) << log;
    ASSERT_EQ(got["executed_grasp"].count(id), 1u) << log;
    ASSERT_EQ(got["agent_status"].count(id), 1u) << log;
    const nlohmann::json& status = got["agent_status"][id];
    const nlohmann::json& hypotheses = got["hypotheses"][id];
    const nlohmann::json& executed = got["executed_grasp"][id];
    const std::vector<std::vector<double>> rows =
        PlanHypotheses(dir + "/plan/hypotheses/" + id + ".csv");

    // States in turn order, ending in EXECUTED.
    ASSERT_FALSE(states.at(id).empty());
    EXPECT_EQ(states.at(id).back(), "AGENT_EXECUTED");
    EXPECT_EQ(status["state"], "AGENT_EXECUTED");
    EXPECT_EQ(status["attempt"], 0);
    EXPECT_EQ(status["hand_id"], "barrett_bh8_280");

    // The hypotheses: N of them, each cograsp-plan's (qualities as the same
    // doubles; the pose to 1e-12, as cograsp-plan writes it from the palm
    // transform rebuilt from the pose the agent sends).
    EXPECT_EQ(hypotheses["count"], 12);
    EXPECT_EQ(status["report"]["hypotheses"], 12);
    ASSERT_EQ(rows.size(), 12u);
    ASSERT_EQ(hypotheses["hypotheses"].size(), rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const nlohmann::json& h = hypotheses["hypotheses"][k];
      const std::string what = "hypothesis " + std::to_string(k);
      ExpectPose(h, rows[k], what);
      EXPECT_EQ(h["quality_ts"].get<double>(), rows[k][8]) << what;
      EXPECT_EQ(h["quality_nts"].get<double>(), rows[k][10]) << what;
    }

    // The executed grasp: cograsp-plan's choice, at that hypothesis's pose.
    const int choice = plan["choices"][id].get<int>();
    EXPECT_EQ(executed["hypothesis_index"], choice);
    EXPECT_EQ(status["report"]["choice"], choice);
    ASSERT_GE(choice, 0);
    ASSERT_LT(choice, 12);
    ExpectPose(executed, rows[static_cast<std::size_t>(choice)], "executed grasp");
    EXPECT_EQ(executed["position"],
              hypotheses["hypotheses"][static_cast<std::size_t>(choice)]["position"]);
    EXPECT_EQ(executed["orientation"],
              hypotheses["hypotheses"][static_cast<std::size_t>(choice)]["orientation"]);
    EXPECT_EQ(executed["joints"],
              hypotheses["hypotheses"][static_cast<std::size_t>(choice)]["joints"]);
  }

  // The same agents refuse a spec whose object checksum is not the object's:
  // each publishes AGENT_FAILED naming the checksum, and nothing is executed.
  const std::string wrong =
      WriteFile(dir + "/wrong_checksum.txt",
                SpecFields(WriteFile(dir + "/cyclone_wrong.yaml", TrialText("cyclone_wrong")),
                           "0123456789abcdef"));
  Process refused({CYCLONE_ANNOUNCER, kAnnounceDomain, wrong, "60"}, dir + "/refused.log");
  ASSERT_EQ(refused.Wait(seconds(90)), 3) << refused.Log() << a1.Log() << a2.Log();
  got = AnnouncerSamples(refused.Log(), "cyclone_wrong");
  EXPECT_EQ(got["executed_grasp"].size(), 0u);
  EXPECT_EQ(got["hypotheses"].size(), 0u);
  for (const std::string id : {"a1", "a2"}) {
    ASSERT_EQ(got["agent_status"].count(id), 1u) << refused.Log();
    EXPECT_EQ(got["agent_status"][id]["state"], "AGENT_FAILED") << refused.Log();
    EXPECT_NE(got["agent_status"][id]["message"].get<std::string>().find("checksum"),
              std::string::npos)
        << refused.Log();
  }
}

}  // namespace
}  // namespace cograsp::testing
