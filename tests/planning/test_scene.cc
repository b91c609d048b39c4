// Independent repetitions (issue 11 item 3): seeded sampling of the primitive
// pre-planner and the object's random placement, both drawn from seeds in the trial
// spec; a new seed is a new scene, so GO varies between repetitions.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cograsp/planning/preplanner.h"
#include "cograsp/planning/trial.h"
#include "cograsp/planning/trial_session.h"
#include "cograsp/test_support/support.h"

namespace cograsp {
namespace {

const std::string kBox = COGRASP_SOURCE_DIR "/config/objects/box.yaml";
const std::string kBarrett = COGRASP_SOURCE_DIR "/config/hands/barrett_bh8_280.yaml";

// A two-Barrett trial on the box with @p extra lines under trial:.
std::string TrialText(std::uint64_t seed, const std::string& extra, int n = 8) {
  return "trial:\n  id: scene\n  object: " + kBox + "\n  metric: T3\n  method: DE\n  seed: " +
         std::to_string(seed) + "\n  hypotheses: " + std::to_string(n) + "\n" + extra +
         "  observation: {sigma_position: 0, sigma_rotation_deg: 0}\n  agents:\n"
         "    - {id: a1, hand: " + kBarrett + "}\n    - {id: a2, hand: " + kBarrett + "}\n";
}

TrialSpec Parse(std::uint64_t seed, const std::string& extra) {
  static const test::ScratchDir scratch("cograsp_scene");
  return ParseTrial(TrialText(seed, extra), scratch.path() + "/scene.yaml");
}

TEST(Placement, NominalWithoutRanges) {
  const TrialSpec t = Parse(3, "");
  EXPECT_FALSE(t.placement.random());
  const ObjectPlacement p = PlacementOf(t);
  EXPECT_EQ(p.yaw, 0.0);
  EXPECT_EQ(p.offset, (std::array<double, 3>{0.0, 0.0, 0.0}));
  EXPECT_TRUE(PlacementPose(TrialPreplanner(t), Eigen::Vector3d(0.1, 0.2, 0.3)).isApprox(
      Eigen::Isometry3d::Identity(), 0.0));
}

TEST(Placement, SameSeedSamePlacementWithinRanges) {
  struct Case {
    double yaw_deg, offset_m;
  };
  for (const Case c : {Case{10.0, 0.01}, Case{180.0, 0.0}, Case{0.0, 0.05}}) {
    const std::string extra = "  placement: {yaw_deg: " + std::to_string(c.yaw_deg) +
                              ", offset_m: " + std::to_string(c.offset_m) + "}\n";
    std::vector<double> yaws;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
      const ObjectPlacement p = PlacementOf(Parse(seed, extra));
      const ObjectPlacement again = PlacementOf(Parse(seed, extra));
      EXPECT_EQ(p.yaw, again.yaw);
      EXPECT_EQ(p.offset, again.offset);
      EXPECT_LE(std::abs(p.yaw), c.yaw_deg * M_PI / 180.0 + 1e-15);
      EXPECT_LE(std::abs(p.offset[0]), c.offset_m);
      EXPECT_EQ(p.offset[1], 0.0);  // horizontal only: gravity is -Y
      EXPECT_LE(std::abs(p.offset[2]), c.offset_m);
      if (c.yaw_deg == 0.0) {
        EXPECT_EQ(p.yaw, 0.0);
      }
      if (c.offset_m == 0.0) {
        EXPECT_EQ(p.offset[0], 0.0);
      }
      yaws.push_back(p.yaw);
    }
    if (c.yaw_deg > 0.0) {
      // 40 draws of U(-a, a) spread over the range, and differ between seeds.
      EXPECT_LT(*std::min_element(yaws.begin(), yaws.end()), -0.5 * c.yaw_deg * M_PI / 180.0);
      EXPECT_GT(*std::max_element(yaws.begin(), yaws.end()), 0.5 * c.yaw_deg * M_PI / 180.0);
    }
  }
}

TEST(Placement, PoseTurnsAboutUpThroughTheCentroid) {
  PreplannerSpec spec;
  spec.placement_yaw = M_PI / 2.0;
  spec.placement_offset = {0.01, 0.0, -0.02};
  const Eigen::Vector3d c(0.1, 0.2, 0.3);
  const Eigen::Isometry3d X_SO = PlacementPose(spec, c);
  EXPECT_TRUE((X_SO * c).isApprox(c + Eigen::Vector3d(0.01, 0.0, -0.02), 1e-15));
  // +x of the object turns onto -z of the sampling frame (right hand about +Y).
  EXPECT_TRUE((X_SO.linear() * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitZ(), 1e-15));
  EXPECT_TRUE((X_SO.linear() * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitY(), 1e-15));
}

TEST(Placement, CandidatesAreTheNominalPatternSeenFromThePlacedObject) {
  const Object box = LoadObject(kBox);
  const Hand barrett = LoadHand(kBarrett);
  PreplannerSpec nominal;
  PreplannerSpec placed = nominal;
  placed.placement_yaw = 0.1;
  placed.placement_offset = {0.005, 0.0, -0.008};
  std::mt19937_64 rng_a(1), rng_b(1);
  const auto a = MakePrePlanner(nominal)->Propose(box, barrett, &rng_a);
  const auto b = MakePrePlanner(placed)->Propose(box, barrett, &rng_b);
  ASSERT_EQ(a.size(), b.size());
  const Eigen::Isometry3d X_OS = PlacementPose(placed, box.center()).inverse();
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_TRUE(b[k].X_OP_start.isApprox(X_OS * a[k].X_OP_start, 1e-12)) << k;
  }
  EXPECT_NE(MakePrePlanner(nominal)->signature(), MakePrePlanner(placed)->signature());
}

TEST(SeededSampling, PrimitiveGridShiftsWithinHalfASpacing) {
  const Object box = LoadObject(kBox);
  const Hand barrett = LoadHand(kBarrett);
  PreplannerSpec fixed;
  PreplannerSpec seeded = fixed;
  seeded.jitter = true;
  EXPECT_FALSE(MakePrePlanner(fixed)->uses_seed());
  EXPECT_TRUE(MakePrePlanner(seeded)->uses_seed());
  std::mt19937_64 r0(7), r1(7), r2(8), r3(99);
  const auto grid = MakePrePlanner(fixed)->Propose(box, barrett, &r0);
  const auto a = MakePrePlanner(seeded)->Propose(box, barrett, &r1);
  const auto again = [&] { std::mt19937_64 r(7); return MakePrePlanner(seeded)->Propose(box, barrett, &r); }();
  const auto b = MakePrePlanner(seeded)->Propose(box, barrett, &r2);
  // Without jitter the seed is not used: another seed, the same grid.
  const auto grid_other_seed = MakePrePlanner(fixed)->Propose(box, barrett, &r3);
  ASSERT_EQ(grid.size(), 288u);  // the shipped box's grid (test_preplanner)
  ASSERT_EQ(a.size(), grid.size());
  ASSERT_EQ(b.size(), grid.size());
  int moved = 0, differ = 0;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    EXPECT_TRUE(grid_other_seed[k].X_OP_start.isApprox(grid[k].X_OP_start, 0.0));
    EXPECT_TRUE(again[k].X_OP_start.isApprox(a[k].X_OP_start, 0.0));
    // Same orientation; the start moves within the face plane by at most half a
    // spacing per axis (box: 0.40 / 10 = 4 cm, 0.10 / 4 = 2.5 cm).
    EXPECT_TRUE(a[k].X_OP_start.linear().isApprox(grid[k].X_OP_start.linear(), 1e-15));
    const Eigen::Vector3d d = a[k].X_OP_start.translation() - grid[k].X_OP_start.translation();
    const Eigen::Vector3d approach = grid[k].X_OP_start.linear() * barrett.approach_axis();
    EXPECT_NEAR(d.dot(approach), 0.0, 1e-12);
    EXPECT_LE(std::abs(d.x()), 0.02 + 1e-12);
    EXPECT_LE(std::abs(d.y()), 0.0125 + 1e-12);
    EXPECT_LE(std::abs(d.z()), 0.0125 + 1e-12);
    moved += d.norm() > 1e-6 ? 1 : 0;
    differ += (a[k].X_OP_start.translation() - b[k].X_OP_start.translation()).norm() > 1e-6;
  }
  EXPECT_EQ(moved, static_cast<int>(grid.size()));
  EXPECT_EQ(differ, static_cast<int>(grid.size()));
  EXPECT_NE(MakePrePlanner(fixed)->signature(), MakePrePlanner(seeded)->signature());
}

TEST(SeededSampling, TrialKeysParseAndAreChecked) {
  const TrialSpec t = Parse(1, "  preplanner: {kind: primitive, jitter: true}\n"
                               "  placement: {yaw_deg: 10, offset_m: 0.01}\n");
  EXPECT_TRUE(t.preplanner.jitter);
  EXPECT_EQ(t.placement.yaw_deg, 10.0);
  EXPECT_EQ(t.placement.offset_m, 0.01);
  const PreplannerSpec p = TrialPreplanner(t);
  EXPECT_EQ(p.placement_yaw, PlacementOf(t).yaw);
  EXPECT_EQ(p.placement_offset, PlacementOf(t).offset);
  EXPECT_FALSE(Parse(1, "").preplanner.jitter);
  for (const std::string bad : {"  placement: {yaw_deg: 200}\n", "  placement: {offset_m: -1}\n",
                                "  placement: {roll_deg: 1}\n",
                                "  preplanner: {kind: primitive, jitter: 2}\n"}) {
    EXPECT_THROW(Parse(1, bad), TrialError) << bad;
  }
}

// Two repetitions: the same spec gives the same GO; a new seed is a new scene and
// GO differs. Primitive at half density with three stand-offs, N = 8: seconds.
TEST(IndependentRepetitions, GoVariesWithTheSeedOnlyWhenTheSceneDoes) {
  const std::string scene =
      "  preplanner: {kind: primitive, density: 0.5, standoffs: [0, 0.02, 0.04], jitter: true}\n"
      "  preplan_seed: shared\n  placement: {yaw_deg: 10, offset_m: 0.01}\n  ps: 1\n";
  const std::string copy =
      "  preplanner: {kind: primitive, density: 0.5, standoffs: [0, 0.02, 0.04]}\n"
      "  preplan_seed: shared\n  ps: 1\n";
  TrialCache cache;
  WorkerPool pool(0);
  auto go = [&](std::uint64_t seed, const std::string& extra) -> double {
    TrialSession trial(Parse(seed, extra), &cache, &pool);
    const TrialRecord r = trial.Run();
    EXPECT_TRUE(r.ok()) << r.reason;
    // Shared seed and identical hands: G1 = G2; with exact observation agent 2
    // realises the row maximum of agent 1's choice, and at P_S = 1 DE picks the GO row.
    const auto sets = trial.hypothesis_sets();
    EXPECT_EQ(sets[0]->items.size(), sets[1]->items.size());
    for (std::size_t k = 0; k < std::min(sets[0]->items.size(), sets[1]->items.size()); ++k) {
      EXPECT_EQ(sets[0]->items[k].pose, sets[1]->items[k].pose) << k;
    }
    EXPECT_EQ(r.verdict.achieved.rho, r.verdict.go.quality.rho);
    return r.verdict.go.quality.rho;
  };
  const double r0 = go(11, scene), r0_again = go(11, scene), r1 = go(12, scene);
  EXPECT_GT(r0, 0.0);
  EXPECT_EQ(r0, r0_again);
  EXPECT_NE(r0, r1);
  // Without seeded sampling and placement the repetitions are copies.
  EXPECT_EQ(go(11, copy), go(12, copy));
}

}  // namespace
}  // namespace cograsp
