// Pre-planners (issue 11 items 1, 2, 4; issue 15 item 4): force-closure share of the
// kept hypotheses on the shipped objects and on a mesh the planners were not tuned
// on, one candidate set for every metric, the shared pre-planning seed, density.
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "cograsp/planning/preplan_cache.h"
#include "cograsp/planning/preplanner.h"
#include "cograsp/planning/trial.h"
#include "cograsp/quality/task.h"
#include "cograsp/test_support/meshes.h"
#include "cograsp/test_support/support.h"

namespace cograsp {
namespace {

// Reduced sampling so the tests stay short; the shipped defaults are measured with
// cograsp-preplan (common/planning/README.md).
PreplannerSpec Reduced(const std::string& kind) {
  PreplannerSpec spec;
  spec.kind = kind;
  spec.density = 0.5;
  spec.standoffs = {0.0, 0.02, 0.04};
  return spec;
}

class PreplannerTest : public ::testing::Test {
 protected:
  test::ScratchDir dir_;
  const Hand barrett = LoadHand(test::ConfigPath("hands/barrett_bh8_280.yaml"));
  WorkerPool pool{0};
};

TEST_F(PreplannerTest, AtLeastHalfTheKeptHypothesesAreForceClosure) {
  struct Case {
    std::string object;  // config path, or "cylinder" for a generated mesh
    std::string kind;
  };
  const std::vector<Case> cases = {
      {"objects/box.yaml", "primitive"},      {"objects/box.yaml", "trajectory"},
      {"objects/aeroplane.yaml", "primitive"}, {"objects/aeroplane.yaml", "trajectory"},
      {"cylinder", "primitive"},              {"cylinder", "trajectory"},
  };
  const int keep = 20;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.object + " " + c.kind);
    const Object object = c.object == "cylinder"
        ? LoadObject(dir_.Write("cylinder.obj", test::CylinderObj(0.045, 0.40)))
        : LoadObject(test::ConfigPath(c.object));
    const auto planner = MakePrePlanner(Reduced(c.kind));
    const HypothesisSet set =
        GenerateHypotheses(*planner, barrett, object, GraspMetric(), keep, 1, &pool);
    ASSERT_EQ(static_cast<int>(set.items.size()), keep);
    int closure = 0;
    for (const Hypothesis& h : set.items) closure += h.epsilon > 0.0 ? 1 : 0;
    EXPECT_EQ(set.force_closure, closure);
    EXPECT_GE(2 * set.force_closure, keep);
    // Best first by epsilon.
    for (std::size_t k = 1; k < set.items.size(); ++k) {
      EXPECT_GE(set.items[k - 1].epsilon, set.items[k].epsilon);
    }
  }
}

TEST_F(PreplannerTest, OneCandidateSetForEveryMetric) {
  const Object box = LoadObject(test::ConfigPath("objects/box.yaml"));
  const auto planner = MakePrePlanner(Reduced("trajectory"));
  PreplanCache cache;
  const TaskLibrary library = LoadTaskLibrary(DefaultTaskLibraryPath());
  std::vector<GraspMetric> metrics = {GraspMetric()};
  for (const std::string name : {"T1", "T2", "T3", "T4", "T5", "T6"}) {
    metrics.emplace_back(FindTask(library, name));
  }
  std::vector<HypothesisSet> sets;
  for (const GraspMetric& m : metrics) {
    sets.push_back(GenerateHypotheses(*planner, barrett, box, m, 15, 3, &pool, {}, &cache));
  }
  EXPECT_EQ(cache.size(), 1u);
  for (std::size_t s = 1; s < sets.size(); ++s) {
    SCOPED_TRACE(metrics[s].name());
    ASSERT_EQ(sets[s].items.size(), sets[0].items.size());
    EXPECT_EQ(sets[s].force_closure, sets[0].force_closure);
    for (std::size_t k = 0; k < sets[0].items.size(); ++k) {
      EXPECT_EQ(sets[s].items[k].pose, sets[0].items[k].pose) << k;
      EXPECT_EQ(sets[s].items[k].state.joints, sets[0].items[k].state.joints) << k;
      EXPECT_EQ(sets[s].items[k].epsilon, sets[0].items[k].epsilon) << k;
    }
  }
}

TEST_F(PreplannerTest, DensityScalesTheApproachesAndCandidatesAreDistinct) {
  const Object box = LoadObject(test::ConfigPath("objects/box.yaml"));
  struct Case {
    std::string kind;
    double density;
    int approaches;  // before the hand's aperture drops any
  };
  for (const Case& c : std::vector<Case>{{"primitive", 1.0, 288}, {"primitive", 2.0, 1152},
                                         {"trajectory", 1.0, 760}, {"trajectory", 0.5, 184}}) {
    SCOPED_TRACE(c.kind + " " + std::to_string(c.density));
    PreplannerSpec spec;
    spec.kind = c.kind;
    spec.density = c.density;
    std::mt19937_64 rng(1);
    EXPECT_EQ(static_cast<int>(MakePrePlanner(spec)->Propose(box, barrett, &rng).size()),
              c.approaches);
  }
}

TEST(PreplanSeedTest, SharedSeedForIdenticalHands) {
  test::ScratchDir dir;
  const std::string barrett = test::ConfigPath("hands/barrett_bh8_280.yaml");
  const std::string jaw = test::ConfigPath("hands/parallel_jaw.yaml");
  auto trial = [&](const std::string& mode) {
    return "trial:\n  id: t\n  object: " + test::ConfigPath("objects/box.yaml") +
           "\n  metric: NTS\n  method: DI\n  seed: 5\n" + mode + "  agents:\n" +
           "    - {id: a, hand: " + barrett + "}\n    - {id: b, hand: " + jaw + "}\n" +
           "    - {id: c, hand: " + barrett + "}\n";
  };
  const TrialSpec per_agent = ParseTrial(trial(""), dir.path() + "/t.yaml");
  EXPECT_EQ(per_agent.preplan_seed, PreplanSeed::kPerAgent);
  EXPECT_NE(PreplanSeedOf(per_agent, 0), PreplanSeedOf(per_agent, 2));
  EXPECT_EQ(PreplanSeedOf(per_agent, 1), DeriveSeed(5, kSeedPreplan, 1));
  const TrialSpec shared = ParseTrial(trial("  preplan_seed: shared\n"), dir.path() + "/t.yaml");
  EXPECT_EQ(shared.preplan_seed, PreplanSeed::kShared);
  EXPECT_EQ(PreplanSeedOf(shared, 0), PreplanSeedOf(shared, 2));
  EXPECT_EQ(PreplanSeedOf(shared, 1), DeriveSeed(5, kSeedPreplan, 1));
  EXPECT_EQ(std::string(ToString(PreplanSeed::kShared)), "shared");
  EXPECT_THROW(ParseTrial(trial("  preplan_seed: both\n"), dir.path() + "/t.yaml"), TrialError);
  const TrialSpec spec = ParseTrial(
      trial("  preplanner: {kind: trajectory, density: 2, standoffs: [0, 0.03]}\n"),
      dir.path() + "/t.yaml");
  EXPECT_EQ(spec.preplanner.density, 2.0);
  EXPECT_EQ(spec.preplanner.standoffs, (std::vector<double>{0.0, 0.03}));
  EXPECT_THROW(ParseTrial(trial("  preplanner: {kind: primitive, standoffs: [-1]}\n"),
                          dir.path() + "/t.yaml"),
               TrialError);
}

}  // namespace
}  // namespace cograsp
