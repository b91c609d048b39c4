#include "cograsp/model/grasp.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "cograsp/model/collision.h"
#include "cograsp/quality/quality.h"
#include "cograsp/test_support/support.h"

namespace cograsp {
namespace {

Eigen::Isometry3d PalmDown(double height) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0, 0, height);
  return X;
}

TEST(Explore, GraspItBox) {
  test::ScratchDir dir;
  const std::string yaml = dir.Write("graspit_box.yaml",
      "mesh: " + test::ConfigPath("objects/box.obj") + "\nscale: [0.25, 0.10, 0.10]\n");
  const Object box = LoadObject(yaml);
  const Hand hand = LoadHand(test::ConfigPath("hands/barrett_bh8_280.yaml"));
  const GraspResult r = AutoGrasp(hand, box, PalmDown(0.15));
  std::printf("status %s\n", ToString(r.status).c_str());
  for (size_t j = 0; j < hand.joints().size(); ++j) std::printf("%s %.4f\n", hand.joints()[j].name.c_str(), r.state.joints[j]);
  for (const auto& c : r.contacts) {
    std::printf("%s p %.4f %.4f %.4f n %.3f %.3f %.3f\n", c.link.c_str(), c.contact.position.x(), c.contact.position.y(), c.contact.position.z(), c.contact.normal.x(), c.contact.normal.y(), c.contact.normal.z());
  }
  const auto eps = ComputeEpsilon(PrimitiveWrenches(r.Contacts(), box.frame()));
  std::printf("fc %d eps %.4f\n", eps.force_closure, eps.epsilon);
}

}  // namespace
}  // namespace cograsp
