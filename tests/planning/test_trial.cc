// Trial files: a valid file loads with every field; each bad input names its key.
#include <gtest/gtest.h>

#include "cograsp/planning/trial.h"

namespace cograsp {
namespace {

const char* kValid = R"(
trial:
  id: t1
  object: config/objects/box.yaml
  metric: T3
  method: DA
  ps: 0.25
  seed: 7
  hypotheses: 12
  preplanner: {kind: trajectory, rings: 2, samples_per_ring: 4, rolls: 2}
  observation: {model: contacts, sigma_position: 0.001, sigma_rotation_deg: 1.0, sigma_contact: 0.002}
  monte_carlo_samples: 16
  timeouts: {discovery: 5, preplan: 50, turn: 9}
  agents:
    - {id: a1, hand: config/hands/barrett_bh8_280.yaml}
    - {id: a2, hand: config/hands/parallel_jaw.yaml}
)";

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// The one-line message of parsing @p text, or "" if it parses.
std::string ErrorOf(const std::string& text) {
  try {
    ParseTrial(text, "t.yaml");
  } catch (const TrialError& e) {
    return e.what();
  }
  return "";
}

TEST(Trial, ValidFileLoadsEveryField) {
  const TrialSpec t = ParseTrial(kValid, "t.yaml");
  EXPECT_EQ(t.id, "t1");
  EXPECT_EQ(t.metric, "T3");
  EXPECT_EQ(t.method, Method::kDA);
  EXPECT_DOUBLE_EQ(t.ps, 0.25);
  EXPECT_EQ(t.seed, 7u);
  EXPECT_EQ(t.hypotheses, 12);
  EXPECT_EQ(t.preplanner.kind, "trajectory");
  EXPECT_EQ(t.preplanner.rings, 2);
  EXPECT_EQ(t.observation.model, ObservationModel::kContacts);
  EXPECT_DOUBLE_EQ(t.observation.sigma_contact, 0.002);
  EXPECT_EQ(t.monte_carlo_samples, 16);
  EXPECT_DOUBLE_EQ(t.timeouts.turn, 9.0);
  ASSERT_EQ(t.agents.size(), 2u);
  EXPECT_EQ(t.agents[1].id, "a2");
  EXPECT_FALSE(t.metric_is_epsilon());
}

TEST(Trial, ShippedTrialsLoad) {
  const TrialSpec t = LoadTrial("config/trials/box-T3-DE.yaml");
  EXPECT_EQ(t.id, "box-T3-DE");
  EXPECT_EQ(t.method, Method::kDE);
  EXPECT_EQ(t.observation.model, ObservationModel::kPose);
  for (const char* f : {"aeroplane-T1-DA", "box-NTS-DI", "box-T4-DE-three", "box-T3-DE-mixed"}) {
    const TrialSpec s = LoadTrial(std::string("config/trials/") + f + ".yaml");
    EXPECT_EQ(s.id, f);
  }
  EXPECT_TRUE(LoadTrial("config/trials/box-NTS-DI.yaml").metric_is_epsilon());
  EXPECT_EQ(LoadTrial("config/trials/box-T4-DE-three.yaml").agents.size(), 3u);
}

TEST(Trial, EachBadInputNamesItsKey) {
  struct Case {
    std::string from, to, expected;
  };
  const std::vector<Case> cases = {
      {"  seed: 7", "  seed: 7\n  colour: red", "t.yaml: trial.colour: unknown key"},
      {"config/objects/box.yaml", "config/objects/nothing.yaml", "t.yaml: trial.object: no such file"},
      {"method: DA", "method: XX", "t.yaml: trial.method: unknown method 'XX'"},
      {"metric: T3", "metric: T9", "t.yaml: trial.metric: unknown task 'T9'"},
      {"ps: 0.25", "ps: 0", "t.yaml: trial.ps: must be in (0, 1]"},
      {"ps: 0.25", "ps: 1.5", "t.yaml: trial.ps: must be in (0, 1]"},
      {"ps: 0.25", "ps: .nan", "t.yaml: trial.ps: not a finite number"},
      {"id: a2", "id: a1", "t.yaml: trial.agents[1].id: duplicate agent id 'a1'"},
      {"id: a2", "id: watch", "t.yaml: trial.agents[1].id: 'watch' is reserved"},
      {"id: a2", "id: referee", "t.yaml: trial.agents[1].id: 'referee' is reserved"},
      {"config/hands/parallel_jaw.yaml", "config/hands/none.yaml", "t.yaml: trial.agents[1].hand: no such file"},
      {"    - {id: a2, hand: config/hands/parallel_jaw.yaml}\n", "", "t.yaml: trial.agents: at least two agents"},
      {"model: contacts", "model: telepathy", "t.yaml: trial.observation.model: unknown model"},
      {"kind: trajectory", "kind: magic", "t.yaml: trial.preplanner: unknown pre-planner 'magic'"},
      {"hypotheses: 12", "hypotheses: 0", "t.yaml: trial.hypotheses: must be >= 1"},
      {"hypotheses: 12", "hypotheses: many", "t.yaml: trial.hypotheses: cannot read 'many'"},
      {"  id: t1\n", "", "t.yaml: trial.id: missing"},
      {"sigma_position: 0.001", "sigma_position: -1",
       "t.yaml: trial.observation.sigma_position: must be >= 0, got -1"},
  };
  for (const Case& c : cases) {
    const std::string error = ErrorOf(Replace(kValid, c.from, c.to));
    EXPECT_EQ(error.rfind(c.expected, 0), 0u) << "got: " << error << "\nwanted: " << c.expected;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
}

// Ids become file names: each must match [A-Za-z0-9][A-Za-z0-9_.-]{0,63}.
TEST(Trial, UnsafeIdsAreRefusedNamingTheField) {
  struct Case {
    std::string from, to, field;
  };
  const std::string too_long(65, 'x');
  const std::vector<Case> cases = {
      {"id: t1", "id: ../../x", "trial.id"},
      {"id: t1", "id: '..'", "trial.id"},
      {"id: t1", "id: '.'", "trial.id"},
      {"id: t1", "id: ''", "trial.id"},
      {"id: t1", "id: " + too_long, "trial.id"},
      {"id: t1", "id: caf\xc3\xa9", "trial.id"},
      {"id: a2", "id: ../../escape", "trial.agents[1].id"},
      {"id: a1", "id: a/1", "trial.agents[0].id"},
      {"id: a2", "id: ''", "trial.agents[1].id"},
  };
  for (const Case& c : cases) {
    const std::string error = ErrorOf(Replace(kValid, c.from, c.to));
    const std::string expected = "t.yaml: " + c.field + ": '";
    EXPECT_EQ(error.rfind(expected, 0), 0u) << "got: " << error << "\nwanted: " << expected;
    EXPECT_NE(error.find("is not a valid id"), std::string::npos) << error;
  }
  EXPECT_EQ(ParseTrial(Replace(kValid, "id: t1", "id: " + std::string(64, 'x')), "t.yaml").id,
            std::string(64, 'x'));
}

TEST(Trial, MalformedYamlNamesTheLine) {
  const std::string error = ErrorOf("trial:\n  id: [unclosed\n");
  EXPECT_EQ(error.rfind("t.yaml:", 0), 0u) << error;
  EXPECT_NE(error.find("malformed YAML"), std::string::npos) << error;
}

TEST(Trial, DerivedSeedsAreDistinctAndStable) {
  EXPECT_EQ(DeriveSeed(42, kSeedObservation, 0, 1), DeriveSeed(42, kSeedObservation, 0, 1));
  EXPECT_NE(DeriveSeed(42, kSeedObservation, 0, 1), DeriveSeed(42, kSeedObservation, 1, 0));
  EXPECT_NE(DeriveSeed(42, kSeedObservation, 0, 1), DeriveSeed(43, kSeedObservation, 0, 1));
  EXPECT_NE(DeriveSeed(42, kSeedPreplan, 0), DeriveSeed(42, kSeedRollouts, 0));
}

}  // namespace
}  // namespace cograsp
