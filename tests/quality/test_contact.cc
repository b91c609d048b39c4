#include "cograsp/quality/contact.h"

#include <cmath>

#include <gtest/gtest.h>

namespace cograsp {
namespace {

TEST(DefaultTangent, UsesXAxisUnlessNormalIsNearlyX) {
  // n = e_z: a = e_x, t1 = e_x.
  EXPECT_TRUE(DefaultTangent(Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX()));
  // n = -e_x: |n_x| >= 0.9, a = e_y, t1 = e_y.
  EXPECT_TRUE(DefaultTangent(-Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY()));
  // n = (1, 1, 0)/sqrt2: a = e_x, t1 = normalize(e_x - n/sqrt2) = (1, -1, 0)/sqrt2.
  const Eigen::Vector3d n = Eigen::Vector3d(1, 1, 0).normalized();
  EXPECT_TRUE(DefaultTangent(n).isApprox(Eigen::Vector3d(1, -1, 0).normalized()));
}

TEST(PrimitiveWrenches, SingleContactColumnsByHand) {
  // Contact at p = (0, 0, 0.1) pushing down (n = -e_z), mu = 0.5, 4 edges, c = 0, R = 0.2.
  Contact contact;
  contact.position = Eigen::Vector3d(0, 0, 0.1);
  contact.normal = -Eigen::Vector3d::UnitZ();
  contact.friction = 0.5;
  contact.cone_edges = 4;
  WrenchFrame frame;
  frame.max_radius = 0.2;
  const WrenchMatrix w = PrimitiveWrenches(contact, frame);
  ASSERT_EQ(w.cols(), 4);
  // t1 = e_x, t2 = n x t1 = -e_z x e_x = -e_y.
  // theta = 0: f = (0.5, 0, -1); tau = p x f / R = (0, 0.05, 0)/0.2 = (0, 0.25, 0).
  // theta = pi/2: f = (0, -0.5, -1); tau = (0.05, 0, 0)/0.2 = (0.25, 0, 0).
  // theta = pi: f = (-0.5, 0, -1); tau = (0, -0.25, 0).
  // theta = 3pi/2: f = (0, 0.5, -1); tau = (-0.25, 0, 0).
  WrenchMatrix expected(6, 4);
  expected << 0.5, 0, -0.5, 0,
              0, -0.5, 0, 0.5,
              -1, -1, -1, -1,
              0, 0.25, 0, -0.25,
              0.25, 0, -0.25, 0,
              0, 0, 0, 0;
  EXPECT_LT((w - expected).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(PrimitiveWrenches, CentreAndGivenTangent) {
  Contact contact;
  contact.position = Eigen::Vector3d(1.0, 0, 0);
  contact.normal = Eigen::Vector3d::UnitY();
  contact.friction = 0.0;
  contact.cone_edges = 1;
  contact.tangent = Eigen::Vector3d(0, 0, 1);
  WrenchFrame frame;
  frame.center = Eigen::Vector3d(0.5, 0, 0);
  frame.max_radius = 0.5;
  const WrenchMatrix w = PrimitiveWrenches(contact, frame);
  // f = e_y, r = (0.5, 0, 0): tau = r x f / R = (0, 0, 0.5)/0.5 = e_z.
  Eigen::Matrix<double, 6, 1> expected;
  expected << 0, 1, 0, 0, 0, 1;
  EXPECT_LT((w.col(0) - expected).norm(), 1e-15);
  // With friction the first edge leans along the given tangent t1 = e_z.
  contact.friction = 0.5;
  contact.cone_edges = 2;
  const WrenchMatrix w2 = PrimitiveWrenches(contact, frame);
  EXPECT_TRUE(w2.col(0).head<3>().isApprox(Eigen::Vector3d(0, 1, 0.5)));
  EXPECT_TRUE(w2.col(1).head<3>().isApprox(Eigen::Vector3d(0, 1, -0.5)));
}

TEST(PrimitiveWrenches, EdgesLieOnTheConeAndSumToMTimesNormal) {
  Contact contact;
  contact.position = Eigen::Vector3d(0.03, -0.02, 0.05);
  contact.normal = Eigen::Vector3d(0.2, -0.7, 0.4).normalized();
  contact.friction = 0.7;
  contact.cone_edges = 8;
  const WrenchMatrix w = PrimitiveWrenches(contact, WrenchFrame{});
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d f = w.col(k).head<3>();
    EXPECT_NEAR(f.dot(contact.normal), 1.0, 1e-14);
    EXPECT_NEAR((f - contact.normal).norm(), 0.7, 1e-14);
    EXPECT_LT((w.col(k).tail<3>() - contact.position.cross(f)).norm(), 1e-15);
    sum += f;
  }
  EXPECT_LT((sum - 8.0 * contact.normal).norm(), 1e-13);
}

TEST(PrimitiveWrenches, ManyContactsAndUnion) {
  // Built in place (no Contact copies: GCC's -Wmaybe-uninitialized misfires on copies of a
  // disengaged std::optional<Eigen::Vector3d> in sanitizer builds).
  std::vector<Contact> contacts(2);
  contacts[0].cone_edges = 3;
  contacts[1].position = Eigen::Vector3d(0, 0.1, 0);
  contacts[1].cone_edges = 5;
  const WrenchMatrix first = PrimitiveWrenches(contacts[0], WrenchFrame{});
  const WrenchMatrix second = PrimitiveWrenches(contacts[1], WrenchFrame{});
  const WrenchMatrix all = PrimitiveWrenches(contacts, WrenchFrame{});
  ASSERT_EQ(all.cols(), 8);
  EXPECT_EQ(all.leftCols(3), first);
  EXPECT_EQ(all.rightCols(5), second);
  EXPECT_EQ(UniteWrenches(first, second), all);
}

}  // namespace
}  // namespace cograsp
