#include "cograsp/model/hand.h"

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "cograsp/test_support/support.h"

namespace cograsp {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

constexpr double kDeg = M_PI / 180.0;

// Standard DH link transform Rz(theta) Tz(d) Tx(a) Rx(alpha), written out directly.
Isometry3d Dh(double theta, double d, double a, double alpha) {
  Isometry3d X = Isometry3d::Identity();
  X.rotate(Eigen::AngleAxisd(theta, Vector3d::UnitZ()));
  X.translate(Vector3d(a, 0, d));
  X.rotate(Eigen::AngleAxisd(alpha, Vector3d::UnitX()));
  return X;
}

Isometry3d T(double x, double y, double z) {
  Isometry3d X = Isometry3d::Identity();
  X.translation() = Vector3d(x, y, z);
  return X;
}

Isometry3d R(const Vector3d& axis, double angle) {
  Isometry3d X = Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  return X;
}

// Fingertip (end of the distal link) of finger @p f in the palm frame, from the DH
// figures of DESIGN §5.1.
Vector3d DhFingertip(int f, double spread, double flex) {
  Isometry3d X;
  if (f == 1) {
    X = T(0.025, 0, -0.001) * R(Vector3d::UnitY(), M_PI) * Dh(spread + 90 * kDeg, 0, 0.050, -90 * kDeg);
  } else if (f == 2) {
    X = T(-0.025, 0, -0.001) * Dh(spread + 90 * kDeg, 0, 0.050, 90 * kDeg);
  } else {
    X = T(0, -0.050, -0.001) * R(Vector3d::UnitY(), -90 * kDeg) * R(Vector3d::UnitZ(), -90 * kDeg);
  }
  X = X * Dh(flex + 5 * kDeg, 0, 0.070, 0) * Dh(flex / 3 + 40 * kDeg, 0, 0.055, 0);
  return X.translation();
}

Hand Barrett() { return LoadHand(test::ConfigPath("hands/barrett_bh8_280.yaml")); }

TEST(Hand, BarrettStructure) {
  const Hand hand = Barrett();
  EXPECT_EQ(hand.name(), "barrett_bh8_280");
  EXPECT_EQ(hand.joints().size(), 8u);
  ASSERT_EQ(hand.dofs().size(), 4u);
  EXPECT_FALSE(hand.dofs()[0].closes);
  for (int d = 1; d <= 3; ++d) {
    EXPECT_TRUE(hand.dofs()[d].closes);
    EXPECT_NEAR(hand.dofs()[d].closed, 2.513, 1e-12);
    EXPECT_EQ(hand.dofs()[d].joints.size(), 2u);  // proximal and its mimicking distal
  }
  EXPECT_EQ(hand.dofs()[0].joints.size(), 2u);    // both spread joints
  EXPECT_DOUBLE_EQ(hand.friction(), 0.4);
  EXPECT_TRUE(hand.approach_axis().isApprox(Vector3d::UnitZ()));
  EXPECT_TRUE(hand.thumb_axis().isApprox(-Vector3d::UnitY()));
  EXPECT_EQ(hand.checksum().size(), 16u);
  const Eigen::VectorXd q = hand.JointsFromDofs(Eigen::Vector4d(0.5, 0.9, 1.2, 3.0));
  EXPECT_DOUBLE_EQ(q[hand.FindJoint("f2_spread")], 0.5);
  EXPECT_NEAR(q[hand.FindJoint("f1_distal_joint")], 0.3, 1e-12);
  EXPECT_NEAR(q[hand.FindJoint("f2_distal_joint")], 0.4, 1e-12);
  EXPECT_NEAR(q[hand.FindJoint("f3_proximal_joint")], 2.513, 1e-12);  // clamped to the limit
  EXPECT_NEAR(q[hand.FindJoint("f3_distal_joint")], 2.513 / 3, 1e-9);
}

TEST(Hand, BarrettForwardKinematicsMatchesTheDhFigures) {
  const Hand hand = Barrett();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> spread(0, M_PI), flex(0, 2.513);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Vector4d dofs(spread(rng), flex(rng), flex(rng), flex(rng));
    HandState state;
    state.X_OP = R(Vector3d(1, 2, 3).normalized(), 0.7) * T(0.1, -0.2, 0.3);
    state.joints = hand.JointsFromDofs(dofs);
    const std::vector<Isometry3d> X_OL = hand.LinkPoses(state);
    for (int f = 1; f <= 3; ++f) {
      const int distal = hand.FindLink("f" + std::to_string(f) + "_distal");
      const Vector3d tip_O = X_OL[distal] * Vector3d(0.055, 0, 0);
      const Vector3d expected = state.X_OP * DhFingertip(f, f == 3 ? 0.0 : dofs[0], dofs[f]);
      EXPECT_LT((tip_O - expected).norm(), 1e-9) << "finger " << f << " trial " << trial;
    }
  }
}

TEST(Hand, OpenFingersPointOutAndCloseInFrontOfThePalm) {
  const Hand hand = Barrett();
  for (const double flex : {0.0, 0.6, 1.2, 1.8}) {
    HandState state;
    state.joints = hand.JointsFromDofs(Eigen::Vector4d(0, flex, flex, flex));
    const std::vector<Isometry3d> X = hand.LinkPoses(state);
    for (int f = 1; f <= 3; ++f) {
      const Vector3d tip = X[hand.FindLink("f" + std::to_string(f) + "_distal")] * Vector3d(0.055, 0, 0);
      EXPECT_GT(tip.z(), 0.0) << "finger " << f << " flex " << flex;  // in front of the palm face
      // Fingers 1, 2 sit on +y, the thumb on -y; closing moves tips toward y = 0.
      if (flex == 0.0) {
        EXPECT_GT(std::abs(tip.y()), 0.1);
      }
    }
  }
}

TEST(Hand, ParallelJawMimicsAndMirrors) {
  const Hand hand = LoadHand(test::ConfigPath("hands/parallel_jaw.yaml"));
  EXPECT_EQ(hand.joints().size(), 2u);
  ASSERT_EQ(hand.dofs().size(), 1u);
  HandState state;
  state.joints = hand.JointsFromDofs(Eigen::VectorXd::Constant(1, 0.02));
  const std::vector<Isometry3d> X = hand.LinkPoses(state);
  EXPECT_TRUE(X[hand.FindLink("jaw_left")].translation().isApprox(Vector3d(0, 0.04, 0.04)));
  EXPECT_TRUE(X[hand.FindLink("jaw_right")].translation().isApprox(Vector3d(0, -0.04, 0.04)));
  EXPECT_NE(hand.checksum(), Barrett().checksum());
}

TEST(Hand, PreshapesSetTheirDofs) {
  const Hand hand = Barrett();
  EXPECT_NEAR(hand.PreshapeDofs("t_shape")[0], M_PI / 2, 1e-9);
  EXPECT_DOUBLE_EQ(hand.PreshapeDofs("")[1], 0.0);
  const HandState s = hand.MakeState(Isometry3d::Identity(), "spherical");
  EXPECT_NEAR(s.joints[hand.FindJoint("f2_spread")], M_PI / 3, 1e-9);
  EXPECT_THROW(hand.PreshapeDofs("fist"), std::out_of_range);
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes a copy of the Barrett YAML with @p from replaced by @p to, pointing at the
// shipped URDF, and expects LoadHand to throw naming every part of @p parts.
void ExpectHandError(const test::ScratchDir& dir, const std::string& from, const std::string& to,
                     const std::vector<std::string>& parts) {
  std::string yaml = ReadText(test::ConfigPath("hands/barrett_bh8_280.yaml"));
  const size_t at = yaml.find("urdf: barrett_bh8_280.urdf");
  yaml.replace(at, std::string("urdf: barrett_bh8_280.urdf").size(),
               "urdf: " + test::ConfigPath("hands/barrett_bh8_280.urdf"));
  const size_t where = yaml.find(from);
  ASSERT_NE(where, std::string::npos) << from;
  yaml.replace(where, from.size(), to);
  const std::string path = dir.Write("hand.yaml", yaml);
  try {
    LoadHand(path);
    ADD_FAILURE() << "no error after replacing " << from;
  } catch (const std::runtime_error& e) {
    for (const std::string& part : parts) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what() << " lacks " << part;
    }
  }
}

TEST(Hand, BadSidecarsNameFileAndField) {
  test::ScratchDir dir;
  ExpectHandError(dir, "friction: 0.4", "friction: -1", {"hand.yaml", "friction"});
  ExpectHandError(dir, "friction: 0.4", "friction: lots", {"hand.yaml", "friction"});
  ExpectHandError(dir, "joint: f2_proximal_joint", "joint: f9_joint", {"hand.yaml", "dofs[2].joint"});
  ExpectHandError(dir, "joint: f2_proximal_joint", "joint: f2_distal_joint",
                  {"hand.yaml", "dofs[2].joint", "mimics"});
  ExpectHandError(dir, "close_to: upper, freeze: chain}\n  - {name: f3",
                  "close_to: up, freeze: chain}\n  - {name: f3", {"hand.yaml", "close_to"});
  ExpectHandError(dir, "t_shape: {spread: 1.5707963268}", "t_shape: {spread: 4}",
                  {"hand.yaml", "preshapes.t_shape.spread", "limits"});
  ExpectHandError(dir, "t_shape: {spread: 1.5707963268}", "t_shape: {wrist: 1}",
                  {"hand.yaml", "preshapes.t_shape.wrist"});
  ExpectHandError(dir, "link: palm", "link: wrist", {"hand.yaml", "palm.link"});
  ExpectHandError(dir, "approach_axis: [0, 0, 1]", "approach_axis: [0, 0, 0]",
                  {"hand.yaml", "approach_axis"});
  ExpectHandError(dir, "thumb_axis: [0, -1, 0]", "thumb_axis: [0, 0, 2]", {"hand.yaml", "thumb_axis"});
  ExpectHandError(dir, "name: barrett_bh8_280", "nme: x", {"hand.yaml", "nme", "unknown key"});
  ExpectHandError(dir, "dofs:", "dofz:", {"hand.yaml"});
}

TEST(Hand, BadUrdfsNameTheFile) {
  test::ScratchDir dir;
  const std::string broken = dir.Write("broken.urdf", "<robot name='x'><link name='a'>");
  const std::string yaml = dir.Write("h.yaml", "urdf: broken.urdf\nfriction: 0.5\ndofs: [{joint: j}]\n");
  EXPECT_THROW(LoadHand(yaml), std::runtime_error);
  const std::string missing = dir.Write("m.yaml", "urdf: none.urdf\nfriction: 0.5\ndofs: [{joint: j}]\n");
  try {
    LoadHand(missing);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("none.urdf: urdf"), std::string::npos) << e.what();
  }
  dir.Write("neg.urdf",
            "<robot name='x'><link name='a'><collision><geometry><box size='1 -1 1'/></geometry>"
            "</collision></link><link name='b'/><joint name='j' type='prismatic'><parent link='a'/>"
            "<child link='b'/><axis xyz='1 0 0'/><limit lower='0' upper='1' effort='1' velocity='1'/>"
            "</joint></robot>");
  EXPECT_THROW(LoadHand(dir.Write("n.yaml", "urdf: neg.urdf\nfriction: 0.5\ndofs: [{joint: j}]\n")),
               std::runtime_error);
  EXPECT_THROW(LoadHand(dir.path() + "/absent.yaml"), std::runtime_error);
}

TEST(Hand, ChecksumCoversTheSidecar) {
  test::ScratchDir dir;
  std::string yaml = ReadText(test::ConfigPath("hands/parallel_jaw.yaml"));
  yaml.replace(yaml.find("urdf: parallel_jaw.urdf"), std::string("urdf: parallel_jaw.urdf").size(),
               "urdf: " + test::ConfigPath("hands/parallel_jaw.urdf"));
  const Hand a = LoadHand(dir.Write("a.yaml", yaml));
  const Hand b = LoadHand(dir.Write("b.yaml", yaml + "# a comment\n"));
  const Hand c = LoadHand(dir.Write("c.yaml", yaml));
  EXPECT_NE(a.checksum(), b.checksum());
  EXPECT_EQ(a.checksum(), c.checksum());
}

// Two hands whose YAML and URDF are the same bytes but whose link mesh (at the
// same relative path) differs are two hands; the same mesh gives one checksum,
// and a hand without meshes keeps the checksum of its YAML and URDF alone.
TEST(Hand, ChecksumCoversLinkMeshes) {
  const std::string urdf =
      "<robot name='m'><link name='palm'><collision><geometry><mesh filename='pad.obj' "
      "scale='0.01 0.01 0.01'/></geometry></collision></link><link name='f'><collision>"
      "<geometry><sphere radius='0.01'/></geometry></collision></link>"
      "<joint name='j' type='prismatic'><parent link='palm'/><child link='f'/>"
      "<axis xyz='1 0 0'/><limit lower='0' upper='0.05' effort='1' velocity='1'/></joint></robot>";
  const std::string yaml = "urdf: m.urdf\nfriction: 0.5\ndofs: [{joint: j, closes: true}]\n";
  const std::string box = ReadText(test::ConfigPath("objects/box.obj"));
  std::string stretched = box;  // the same box with its first vertex moved
  stretched.replace(stretched.find("0.5"), 3, "0.6");
  ASSERT_NE(stretched, box);
  test::ScratchDir one, two, three;
  for (auto* dir : {&one, &two, &three}) dir->Write("m.urdf", urdf);
  one.Write("pad.obj", box);
  two.Write("pad.obj", stretched);
  three.Write("pad.obj", box);
  const Hand a = LoadHand(one.Write("m.yaml", yaml));
  const Hand b = LoadHand(two.Write("m.yaml", yaml));
  const Hand c = LoadHand(three.Write("m.yaml", yaml));
  EXPECT_NE(a.checksum(), b.checksum());
  EXPECT_EQ(a.checksum(), c.checksum());
}

}  // namespace
}  // namespace cograsp
