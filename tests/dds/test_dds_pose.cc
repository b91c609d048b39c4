// msg::Pose <-> Eigen::Isometry3d, checked against hand-derived rotations.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "cograsp/dds/pose.h"

namespace cograsp {
namespace dds {
namespace {

TEST(DdsPose, QuarterTurnAboutZIsWrittenScalarFirst) {
  // 90 degrees about +z: q = [cos 45, 0, 0, sin 45]; x axis maps to y.
  Eigen::Isometry3d X_AB = Eigen::Isometry3d::Identity();
  X_AB.linear() << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  X_AB.translation() << 0.1, -0.2, 0.3;
  const msg::Pose pose = ToMsg(X_AB);
  const double half = std::sqrt(0.5);
  EXPECT_NEAR(pose.orientation()[0], half, 1e-12);
  EXPECT_NEAR(pose.orientation()[1], 0.0, 1e-12);
  EXPECT_NEAR(pose.orientation()[2], 0.0, 1e-12);
  EXPECT_NEAR(pose.orientation()[3], half, 1e-12);
  EXPECT_DOUBLE_EQ(pose.position()[0], 0.1);
  EXPECT_DOUBLE_EQ(pose.position()[1], -0.2);
  EXPECT_DOUBLE_EQ(pose.position()[2], 0.3);
}

TEST(DdsPose, MessageToPoseAppliesTheRotation) {
  // 180 degrees about +x: q = [0, 1, 0, 0]; y maps to -y, z to -z.
  msg::Pose pose;
  pose.position({1.0, 2.0, 3.0});
  pose.orientation({0.0, 1.0, 0.0, 0.0});
  const Eigen::Isometry3d X_AB = FromMsg(pose);
  const Eigen::Vector3d p_B(0.0, 1.0, 1.0);
  const Eigen::Vector3d p_A = X_AB * p_B;
  EXPECT_NEAR(p_A.x(), 1.0, 1e-12);
  EXPECT_NEAR(p_A.y(), 1.0, 1e-12);  // 2 - 1
  EXPECT_NEAR(p_A.z(), 2.0, 1e-12);  // 3 - 1
}

TEST(DdsPose, RoundTripKeepsThePose) {
  Eigen::Isometry3d X_AB = Eigen::Isometry3d::Identity();
  X_AB.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  X_AB.translation() << -0.5, 0.25, 2.0;
  const Eigen::Isometry3d back = FromMsg(ToMsg(X_AB));
  EXPECT_TRUE(back.isApprox(X_AB, 1e-12));
}

TEST(DdsPose, ScalarPartIsNonNegative) {
  // Rotation by 3.1 rad about x: q = +-[cos 1.55, sin 1.55, 0, 0]; the message
  // must hold the sign with qw >= 0 whatever the input quaternion's sign.
  for (double sign : {1.0, -1.0}) {
    const Eigen::Quaterniond q(sign * std::cos(1.55), sign * std::sin(1.55), 0.0, 0.0);
    Eigen::Isometry3d X_AB = Eigen::Isometry3d::Identity();
    X_AB.linear() = q.toRotationMatrix();
    const msg::Pose pose = ToMsg(X_AB);
    EXPECT_NEAR(pose.orientation()[0], std::cos(1.55), 1e-12);
    EXPECT_NEAR(pose.orientation()[1], std::sin(1.55), 1e-12);
  }
}

TEST(DdsPose, SevenNumbersAreCopiedBitExactly) {
  Eigen::Matrix<double, 7, 1> v;
  v << 0.1, 1.0 / 3.0, -2.5e-17, 0.6, 0.0, -0.8, 1e-300;  // deliberately not normalised
  const Eigen::Matrix<double, 7, 1> back = ToPoseVector7(ToMsg(v));
  for (int i = 0; i < 7; ++i) EXPECT_EQ(back[i], v[i]) << i;
}

TEST(DdsPose, RejectsNonUnitQuaternionAndNonFinitePosition) {
  msg::Pose pose;
  pose.orientation({0.0, 0.0, 0.0, 0.0});
  EXPECT_THROW(FromMsg(pose, "observation.pose_op"), std::invalid_argument);
  pose.orientation({1.0, 0.0, 0.0, 0.0});
  pose.position({std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0});
  try {
    FromMsg(pose, "observation.pose_op");
    FAIL() << "NaN accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("observation.pose_op.position"), std::string::npos);
  }
}

}  // namespace
}  // namespace dds
}  // namespace cograsp
