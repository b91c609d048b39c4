#include "cograsp/model/collision.h"

#include <cmath>

#include <gtest/gtest.h>

#include "cograsp/test_support/support.h"

namespace cograsp {
// This file's own namespace: the suite compiles the model unit tests as one unity
// build (cmake/CograspHelpers.cmake), where file-local names must not clash.
namespace collision_test {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

Isometry3d PalmDown(const Vector3d& position) {
  Isometry3d X = Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(M_PI, Vector3d::UnitX()).toRotationMatrix();
  X.translation() = position;
  return X;
}

class CollisionTest : public ::testing::Test {
 protected:
  const Object box = LoadObject(test::ConfigPath("objects/box.yaml"));
  const Hand barrett = LoadHand(test::ConfigPath("hands/barrett_bh8_280.yaml"));
  const Hand jaw = LoadHand(test::ConfigPath("hands/parallel_jaw.yaml"));
};

TEST_F(CollisionTest, JawAboveTheBoxHasTheAnalyticDistance) {
  // Palm facing down at height h, jaws along the box's long axis x (over its top):
  // the open jaws reach 0.08 below the palm face, the box top is at z = 0.05.
  const Isometry3d turn(Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitZ()));
  for (const double h : {0.2, 0.15, 0.131}) {
    const HandState s = jaw.MakeState(turn * PalmDown(Vector3d(0, -0.05, h)));
    EXPECT_NEAR(HandObjectDistance(jaw, s, box), h - 0.05 - 0.08, 1e-6) << h;
    EXPECT_FALSE(HandCollidesWithObject(jaw, s, box));
  }
  const HandState low = jaw.MakeState(turn * PalmDown(Vector3d(0, -0.05, 0.125)));
  EXPECT_TRUE(HandCollidesWithObject(jaw, low, box));
  EXPECT_LE(HandObjectDistance(jaw, low, box), 0.0);
}

TEST_F(CollisionTest, HandWhollyInsideTheObjectCollides) {
  test::ScratchDir dir;
  const Object big = LoadObject(dir.Write("big.yaml",
      "mesh: " + test::ConfigPath("objects/box.obj") + "\nscale: 2\n"));
  const HandState s = barrett.MakeState(Isometry3d::Identity());
  EXPECT_TRUE(HandCollidesWithObject(barrett, s, big));
  EXPECT_LT(HandObjectDistance(barrett, s, big), 0.0);
}

TEST_F(CollisionTest, TwoHandsAtTheSamePoseCollide) {
  const HandState a = barrett.MakeState(PalmDown(Vector3d(0.1, 0, 0.15)));
  EXPECT_TRUE(HandsCollide(barrett, a, barrett, a));
  EXPECT_EQ(HandsDistance(barrett, a, barrett, a), 0.0);
  const HandState j = jaw.MakeState(PalmDown(Vector3d(0.1, 0, 0.15)));
  EXPECT_TRUE(HandsCollide(barrett, a, jaw, j));
}

TEST_F(CollisionTest, HandsSideBySideHaveTheAnalyticGap) {
  // Shifted along palm x: the palm boxes (0.089 wide) are the closest parts, the
  // fingers (|x| <= 0.035 at spread 0) are farther in.
  for (const double dx : {0.3, 0.12, 0.09}) {
    const HandState a = barrett.MakeState(PalmDown(Vector3d(-dx / 2, 0, 0.15)));
    const HandState b = barrett.MakeState(PalmDown(Vector3d(dx / 2, 0, 0.15)));
    EXPECT_FALSE(HandsCollide(barrett, a, barrett, b)) << dx;
    EXPECT_NEAR(HandsDistance(barrett, a, barrett, b), dx - 0.089, 1e-6) << dx;
  }
  const HandState a = barrett.MakeState(PalmDown(Vector3d(-0.04, 0, 0.15)));
  const HandState b = barrett.MakeState(PalmDown(Vector3d(0.04, 0, 0.15)));
  EXPECT_TRUE(HandsCollide(barrett, a, barrett, b));
}

}  // namespace
}  // namespace collision_test
}  // namespace cograsp
