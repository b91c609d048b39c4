#include "cograsp/model/pose.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

namespace cograsp {
namespace {

TEST(Pose, ParsesAndNormalisesTheQuaternion) {
  const Eigen::Isometry3d X = ParsePoseString("0.1 -0.2 0.3  2 0 0 0");
  EXPECT_TRUE(X.translation().isApprox(Eigen::Vector3d(0.1, -0.2, 0.3)));
  EXPECT_TRUE(X.linear().isApprox(Eigen::Matrix3d::Identity()));
  const Eigen::Isometry3d Y = ParsePoseString("0 0 0 0 1 0 0");  // 180 deg about x
  EXPECT_TRUE((Y * Eigen::Vector3d::UnitZ()).isApprox(-Eigen::Vector3d::UnitZ()));
}

TEST(Pose, RejectsBadStrings) {
  EXPECT_THROW(ParsePoseString("0 0 0 1 0 0"), std::invalid_argument);
  EXPECT_THROW(ParsePoseString("0 0 0 1 0 0 0 0"), std::invalid_argument);
  EXPECT_THROW(ParsePoseString("0 0 zero 1 0 0 0"), std::invalid_argument);
  EXPECT_THROW(ParsePoseString("0 0 0 0 0 0 0"), std::invalid_argument);
  EXPECT_THROW(ParsePoseString("0 0 nan 1 0 0 0"), std::invalid_argument);
  EXPECT_THROW(ParsePoseString("0 0 1e400 1 0 0 0"), std::invalid_argument);
}

TEST(Pose, YamlRpyEqualsTheQuaternionForm) {
  const YAML::Node rpy = YAML::Load("{position: [1, 2, 3], rpy: [0.3, -0.2, 1.1]}");
  const Eigen::Isometry3d A = ReadPose(rpy, "f.yaml", "pose");
  const Eigen::Quaterniond q(Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  const YAML::Node quat = YAML::Load("{position: [1, 2, 3], orientation: [" +
                                     std::to_string(q.w()) + ", " + std::to_string(q.x()) + ", " +
                                     std::to_string(q.y()) + ", " + std::to_string(q.z()) + "]}");
  const Eigen::Isometry3d B = ReadPose(quat, "f.yaml", "pose");
  EXPECT_TRUE(A.matrix().isApprox(B.matrix(), 1e-6));
  const Eigen::Vector4d wxyz = QuaternionWxyz(A);
  EXPECT_NEAR(std::abs(wxyz.dot(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()))), 1.0, 1e-12);
}

TEST(Pose, YamlErrorsNameFileAndField) {
  try {
    ReadPose(YAML::Load("{position: [1, 2]}"), "f.yaml", "palm.pose");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "f.yaml: palm.pose.position: expected a list of 3 numbers");
  }
  EXPECT_THROW(ReadPose(YAML::Load("{orientation: [0, 0, 0, 0]}"), "f", "p"), std::runtime_error);
  EXPECT_THROW(ReadPose(YAML::Load("{orientation: [1, 0, 0]}"), "f", "p"), std::runtime_error);
  EXPECT_THROW(ReadPose(YAML::Load("{position: [a, 0, 0]}"), "f", "p"), std::runtime_error);
}

}  // namespace
}  // namespace cograsp
