#include "cograsp/experiment/experiment.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "cograsp/planning/trial.h"
#include "cograsp/test_support/support.h"

namespace cograsp {
namespace {

const std::string kSource = std::string(COGRASP_SOURCE_DIR) + "/config/experiments/test.yaml";

const char* kBase = R"(
experiment:
  name: t
  base_seed: 7
  repetitions: 3
  hands: {barrett: config/hands/barrett_bh8_280.yaml, jaw: config/hands/parallel_jaw.yaml}
  objects: [config/objects/box.yaml]
  metrics: [NTS, T3]
  methods: [DI, DA, DE]
  hypotheses: 10
  teams: [[barrett, barrett]]
)";

ExperimentSpec Parse(const std::string& extra = "") { return ParseExperiment(kBase + extra, kSource); }

std::string ErrorOf(const std::string& text) {
  try {
    ParseExperiment(text, kSource);
  } catch (const ExperimentError& e) {
    return e.what();
  }
  return "";
}

TEST(ExperimentFile, ExpansionCountsIdsAndSeeds) {
  const ExperimentSpec spec = Parse();
  const auto trials = ExpandExperiment(spec);
  ASSERT_EQ(trials.size(), 1u * 2 * 3 * 3);  // objects x metrics x methods x reps
  std::set<std::string> ids;
  for (const auto& t : trials) ids.insert(t.id);
  EXPECT_EQ(ids.size(), trials.size());
  EXPECT_TRUE(ids.count("t-main-box-T3-DE-r2"));
  // Seeds: one per repetition, shared by every case of it, independent of the rest.
  for (const auto& t : trials) {
    const int rep = t.tags["rep"].get<int>();
    EXPECT_EQ(t.seed, RepetitionSeed(7, rep));
    EXPECT_EQ(t.seed, DeriveSeed(7, 100, static_cast<std::uint64_t>(rep)));
  }
  EXPECT_NE(RepetitionSeed(7, 0), RepetitionSeed(7, 1));
  EXPECT_NE(RepetitionSeed(7, 0), RepetitionSeed(8, 0));
  // Deterministic: the same file gives the same plan.
  const auto again = ExpandExperiment(Parse());
  for (std::size_t i = 0; i < trials.size(); ++i) {
    EXPECT_EQ(trials[i].id, again[i].id);
    EXPECT_EQ(trials[i].yaml, again[i].yaml);
  }
}

TEST(ExperimentFile, TrialTextIsAValidTrial) {
  const auto trials = ExpandExperiment(Parse());
  const TrialSpec t = ParseTrial(trials.back().yaml, "x.yaml");
  EXPECT_EQ(t.id, trials.back().id);
  EXPECT_EQ(t.seed, trials.back().seed);
  EXPECT_EQ(t.metric, "T3");
  EXPECT_EQ(t.hypotheses, 10);
  EXPECT_EQ(t.agents.size(), 2u);
  EXPECT_DOUBLE_EQ(t.observation.sigma_position, 0.005);
}

TEST(ExperimentFile, SweepsOverrideAndVaryOneParameter) {
  const ExperimentSpec spec = Parse(R"(
sweeps:
  - {name: noise, parameter: sigma_position, values: [0, 0.01, 0.02], metrics: [T3], methods: [DE], repetitions: 2}
  - {name: team, parameter: team, values: [[barrett, barrett], [barrett, jaw]], metrics: [T3], methods: [DI, DE], repetitions: 1}
  - {name: agents, parameter: agents, values: [2, 3, 4], metrics: [T3], methods: [DE], repetitions: 1}
)");
  ASSERT_EQ(spec.sweeps.size(), 3u);
  const auto trials = ExpandExperiment(spec);
  EXPECT_EQ(trials.size(), 18u + 3 * 2 + 2 * 2 + 3);
  int agents4 = 0;
  for (const auto& t : trials) {
    if (t.tags["block"] == "noise") {
      EXPECT_EQ(t.tags["parameter"], "sigma_position");
      const TrialSpec s = ParseTrial(t.yaml, "x.yaml");
      EXPECT_DOUBLE_EQ(s.observation.sigma_position, t.tags["value"].get<double>());
    }
    if (t.tags["block"] == "agents" && t.tags["agents"] == 4) {
      ++agents4;
      EXPECT_EQ(ParseTrial(t.yaml, "x.yaml").agents.size(), 4u);
    }
    if (t.tags["block"] == "team" && t.tags["label"] == "barrett+jaw") {
      const TrialSpec s = ParseTrial(t.yaml, "x.yaml");
      EXPECT_NE(s.agents[1].hand_path.find("parallel_jaw"), std::string::npos);
    }
  }
  EXPECT_EQ(agents4, 1);
}

TEST(ExperimentFile, ErrorsNameFileAndKey) {
  const std::string base = kBase;
  EXPECT_EQ(ErrorOf(base + "  colour: red\n"), kSource + ": experiment.colour: unknown key");
  EXPECT_EQ(ErrorOf(base + "  ps: [0.5, 1.5]\n"), kSource + ": experiment.ps: must be in (0, 1], got 1.5");
  EXPECT_NE(ErrorOf(base + "  ps: fast\n").find(kSource + ": experiment.ps: cannot read 'fast'"), std::string::npos);
  EXPECT_EQ(ErrorOf(std::string(kBase).replace(std::string(kBase).find("[NTS, T3]"), 9, "[NTS, T9]")),
            kSource + ": experiment.metrics: unknown metric 'T9'");
  EXPECT_EQ(ErrorOf(base + "sweeps:\n  - {name: s, parameter: colour, values: [1]}\n"),
            kSource + ": sweeps[0].parameter: unknown parameter 'colour' (expected ps, sigma_position, "
                      "sigma_rotation_deg, observation_model, hypotheses, agents or team)");
  EXPECT_EQ(ErrorOf(base + "sweeps:\n  - {name: s, parameter: ps, values: [0.5, 0]}\n"),
            kSource + ": sweeps[0].values[1]: must be in (0, 1], got 0");
  EXPECT_EQ(ErrorOf(base + "sweeps:\n  - {name: s, parameter: ps, values: [0.5], speed: 3}\n"),
            kSource + ": sweeps[0].speed: unknown key");
  EXPECT_EQ(ErrorOf(base + "report: {heatmap_method: GO}\n"), kSource + ": report.heatmap_method: unknown method 'GO' (expected DI, DA or DE)");
  EXPECT_EQ(ErrorOf(base + "extra: 1\n"), kSource + ": extra: unknown key");
  EXPECT_EQ(ErrorOf(std::string(kBase).replace(std::string(kBase).find("box.yaml"), 8, "nope.yaml")),
            kSource + ": experiment.objects: no such file 'config/objects/nope.yaml'");
  EXPECT_EQ(ErrorOf(std::string(kBase).replace(std::string(kBase).find("[[barrett, barrett]]"), 20, "[[barrett, gripper]]")),
            kSource + ": experiment.teams: unknown hand 'gripper' (not in experiment.hands)");
  // One line each.
  EXPECT_EQ(ErrorOf(base + "  colour: red\n").find('\n'), std::string::npos);
}

TEST(ExperimentFile, ShippedExperimentsParse) {
  for (const char* name : {"paper.yaml", "sweeps.yaml"}) {
    const std::string path = std::string(COGRASP_SOURCE_DIR) + "/config/experiments/" + name;
    const ExperimentSpec spec = LoadExperiment(path);
    EXPECT_FALSE(ExpandExperiment(spec).empty()) << name;
  }
}

// paper.yaml is the paper's set-up; paper_noisy.yaml the noisy, repeated extension
// (issue 11 item 5).
TEST(ExperimentFile, ShippedPaperIsFaithfulAndNoisyIsTheExtension) {
  const std::string dir = std::string(COGRASP_SOURCE_DIR) + "/config/experiments/";
  const ExperimentSpec paper = LoadExperiment(dir + "paper.yaml");
  const auto faithful = ExpandExperiment(paper);
  EXPECT_EQ(faithful.size(), 2u * 7 * 3 * 1);  // objects x (NTS + T1..T6) x methods, one run
  for (const auto& t : faithful) {
    const TrialSpec s = ParseTrial(t.yaml, t.id + ".yaml");
    EXPECT_EQ(s.observation.sigma_position, 0.0) << t.id;
    EXPECT_EQ(s.observation.sigma_rotation_deg, 0.0) << t.id;
    EXPECT_EQ(s.preplan_seed, PreplanSeed::kShared) << t.id;
    EXPECT_EQ(s.preplanner.kind, t.tags["object"] == "box" ? "trajectory" : "primitive") << t.id;
    EXPECT_FALSE(s.placement.random()) << t.id;
    EXPECT_FALSE(s.preplanner.jitter) << t.id;
  }
  const ExperimentSpec noisy = LoadExperiment(dir + "paper_noisy.yaml");
  const auto extension = ExpandExperiment(noisy);
  int main_trials = 0;
  for (const auto& t : extension) {
    const TrialSpec s = ParseTrial(t.yaml, t.id + ".yaml");
    EXPECT_TRUE(t.tags["independent_scenes"].get<bool>()) << t.id;
    EXPECT_TRUE(s.placement.random()) << t.id;
    const std::string block = t.tags["block"];
    main_trials += block == "main";
    // sigma_p and sigma_r are swept separately, the other at 0.
    if (block == "sigma_p") {
      EXPECT_EQ(s.observation.sigma_rotation_deg, 0.0) << t.id;
    }
    if (block == "sigma_r") {
      EXPECT_EQ(s.observation.sigma_position, 0.0) << t.id;
    }
  }
  EXPECT_EQ(main_trials, 2 * 7 * 3 * 10);
  std::set<std::string> sweeps;
  for (const auto& sw : noisy.sweeps) sweeps.insert(sw.parameter);
  EXPECT_EQ(sweeps, (std::set<std::string>{"hypotheses", "ps", "sigma_position", "sigma_rotation_deg"}));
}

// Per-object pre-planner, shared seed, seeded sampling and placement reach the
// trial files; the tag says whether repetitions are independent scenes.
TEST(ExperimentFile, SceneKeysReachTheTrials) {
  const std::string two_objects = std::string(kBase).replace(
      std::string(kBase).find("[config/objects/box.yaml]"), 25,
      "[config/objects/box.yaml, config/objects/aeroplane.yaml]");
  struct Case {
    std::string extra;
    std::string box_kind, aeroplane_kind;
    bool jitter, placement, box_independent, aeroplane_independent;
  };
  const std::vector<Case> cases = {
      {"", "primitive", "primitive", false, false, false, false},
      {"  preplanner: {box: trajectory, aeroplane: primitive}\n", "trajectory", "primitive",
       false, false, true, false},
      {"  preplanner: {default: trajectory, aeroplane: primitive}\n  sampling_jitter: true\n",
       "trajectory", "primitive", true, false, true, true},
      {"  placement: {yaw_deg: 10, offset_m: 0.01}\n  preplan_seed: shared\n", "primitive",
       "primitive", false, true, true, true},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.extra);
    const ExperimentSpec spec = ParseExperiment(two_objects + c.extra, kSource);
    for (const auto& t : ExpandExperiment(spec)) {
      const TrialSpec s = ParseTrial(t.yaml, t.id + ".yaml");
      const bool box = t.tags["object"] == "box";
      EXPECT_EQ(s.preplanner.kind, box ? c.box_kind : c.aeroplane_kind);
      EXPECT_EQ(t.tags["preplanner"], s.preplanner.kind);
      EXPECT_EQ(s.preplanner.jitter, c.jitter);
      EXPECT_EQ(s.placement.random(), c.placement);
      if (c.placement) {
        EXPECT_EQ(s.placement.yaw_deg, 10.0);
        EXPECT_EQ(s.placement.offset_m, 0.01);
        EXPECT_EQ(s.preplan_seed, PreplanSeed::kShared);
      }
      EXPECT_EQ(t.tags["independent_scenes"].get<bool>(),
                box ? c.box_independent : c.aeroplane_independent);
    }
  }
  EXPECT_EQ(ErrorOf(two_objects + "  preplanner: {cube: trajectory}\n"),
            kSource + ": experiment.preplanner.cube: not an object of experiment.objects");
  EXPECT_NE(ErrorOf(two_objects + "  preplanner: {box: grid}\n").find("experiment.preplanner.box"),
            std::string::npos);
  EXPECT_NE(ErrorOf(two_objects + "  placement: {yaw_deg: -1}\n").find("experiment.placement.yaw_deg"),
            std::string::npos);
  EXPECT_NE(ErrorOf(two_objects + "  preplan_seed: all\n").find("experiment.preplan_seed"),
            std::string::npos);
}

TEST(ExperimentFile, WritesTrialFilesAndIndex) {
  const auto trials = ExpandExperiment(Parse());
  const test::ScratchDir scratch("cograsp_experiment_files");
  const std::string dir = scratch.path() + "/trials";
  WriteTrialFiles(trials, dir);
  for (const auto& t : trials) {
    const TrialSpec s = LoadTrial(dir + "/" + t.id + ".yaml");
    EXPECT_EQ(s.id, t.id);
  }
  std::ifstream index(dir + "/index.jsonl");
  int lines = 0;
  for (std::string line; std::getline(index, line);) ++lines;
  EXPECT_EQ(lines, static_cast<int>(trials.size()));
}

}  // namespace
}  // namespace cograsp
