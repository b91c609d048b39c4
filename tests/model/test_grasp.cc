#include "cograsp/model/grasp.h"

#include <cmath>
#include <map>
#include <set>
#include <thread>
#include <tuple>

#include <gtest/gtest.h>

#include "cograsp/model/collision.h"
#include "cograsp/quality/quality.h"
#include "cograsp/test_support/meshes.h"
#include "cograsp/test_support/support.h"

namespace cograsp {
// This file's own namespace: the suite compiles the model unit tests as one unity
// build (cmake/CograspHelpers.cmake), where file-local names must not clash.
namespace grasp_test {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

Isometry3d PalmDown(const Vector3d& position, double yaw = 0.0) {
  Isometry3d X = Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(yaw, Vector3d::UnitZ()) *
                Eigen::AngleAxisd(M_PI, Vector3d::UnitX())).toRotationMatrix();
  X.translation() = position;
  return X;
}

// Signed distance to an axis-aligned box of half extents h at the origin.
double BoxSdf(const Vector3d& p, const Vector3d& h) {
  const Vector3d q = p.cwiseAbs() - h;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

// Inward normal of the box face a surface point lies on (+-e_i), or zero on an edge.
Vector3d BoxFaceInwardNormal(const Vector3d& p, const Vector3d& h) {
  Vector3d n = Vector3d::Zero();
  int faces = 0;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(std::abs(p[i]) - h[i]) < 1e-6) {
      n[i] = p[i] > 0 ? -1.0 : 1.0;
      ++faces;
    }
  }
  return faces == 1 ? n : Vector3d::Zero();
}

// Deepest penetration of any link box into the object box (dense samples of each
// link box, independent of the library's contact samples).
double MaxPenetration(const Hand& hand, const HandState& state, const Vector3d& h) {
  const std::vector<Isometry3d> X_OL = hand.LinkPoses(state);
  double deepest = 0.0;
  const int n = 21;
  for (size_t l = 0; l < hand.links().size(); ++l) {
    for (const LinkGeometry& g : hand.links()[l].geometries) {
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          for (int k = 0; k < n; ++k) {
            const Vector3d u(i / (n - 1.0) - 0.5, j / (n - 1.0) - 0.5, k / (n - 1.0) - 0.5);
            const Vector3d p = X_OL[l] * g.X_LG * Vector3d(u.cwiseProduct(g.size));
            deepest = std::max(deepest, -BoxSdf(p, h));
          }
        }
      }
    }
  }
  return deepest;
}

class GraspTest : public ::testing::Test {
 protected:
  Object MakeBox(const Vector3d& size) {
    const std::string yaml = dir_.Write(
        "box" + std::to_string(count_++) + ".yaml",
        "mesh: " + test::ConfigPath("objects/box.obj") + "\nscale: [" + std::to_string(size.x()) +
            ", " + std::to_string(size.y()) + ", " + std::to_string(size.z()) + "]\n");
    return LoadObject(yaml);
  }
  test::ScratchDir dir_;
  int count_ = 0;
  const Hand barrett = LoadHand(test::ConfigPath("hands/barrett_bh8_280.yaml"));
  const Hand jaw = LoadHand(test::ConfigPath("hands/parallel_jaw.yaml"));
};

// DESIGN §5.2: GraspIt!'s Barrett on a 250 x 100 x 100 mm box, palm 150 mm above its
// centre facing down: two contacts per distal link on the +-y faces at z ~ 47 mm.
TEST_F(GraspTest, BarrettAcrossTheGraspItBoxGivesSixDistalContacts) {
  const Vector3d h(0.125, 0.05, 0.05);
  const Object box = MakeBox(2 * h);
  const GraspResult r = AutoGrasp(barrett, box, PalmDown(Vector3d(0, 0, 0.15)));
  ASSERT_EQ(r.status, GraspStatus::kOk);
  ASSERT_EQ(r.contacts.size(), 6u);
  std::map<std::string, int> per_link;
  for (const HandContact& c : r.contacts) {
    ++per_link[c.link];
    EXPECT_NEAR(std::abs(c.contact.position.y()), 0.05, 1e-9);
    EXPECT_NEAR(c.contact.position.z(), 0.047, 0.002);
    EXPECT_TRUE(c.contact.normal.isApprox(BoxFaceInwardNormal(c.contact.position, h), 1e-9));
    EXPECT_DOUBLE_EQ(c.contact.friction, 0.4);
  }
  EXPECT_EQ(per_link["f1_distal"], 2);
  EXPECT_EQ(per_link["f2_distal"], 2);
  EXPECT_EQ(per_link["f3_distal"], 2);
  // The two points of a distal link are the ends of its 0.02 m wide edge.
  for (const std::string link : {"f1_distal", "f3_distal"}) {
    std::vector<Vector3d> p;
    for (const HandContact& c : r.contacts) {
      if (c.link == link) p.push_back(c.contact.position);
    }
    EXPECT_NEAR((p[0] - p[1]).norm(), 0.02, 1e-6) << link;
  }
}

// GraspIt! reports eps = 0.0619 for that grasp. Our box fingers touch with the full
// 0.02 m finger width; GraspIt's curved Barrett links touch at slightly different
// points, so we accept 10 % (we get 0.0582, 6 % lower).
TEST_F(GraspTest, GraspItBoxEpsilonIsCloseToGraspIts) {
  const Object box = MakeBox(Vector3d(0.25, 0.10, 0.10));
  const GraspResult r = AutoGrasp(barrett, box, PalmDown(Vector3d(0, 0, 0.15)));
  const EpsilonResult eps = ComputeEpsilon(PrimitiveWrenches(r.Contacts(), box.frame()));
  EXPECT_TRUE(eps.force_closure);
  EXPECT_NEAR(eps.epsilon, 0.0619, 0.1 * 0.0619);
}

TEST_F(GraspTest, ContactsLieOnTheSurfaceAndNoLinkPenetrates) {
  const Vector3d h(0.2, 0.05, 0.05);
  const Object box = LoadObject(test::ConfigPath("objects/box.yaml"));
  int checked = 0;
  for (const double x : {-0.1, 0.0, 0.07}) {
    for (const double height : {0.11, 0.13, 0.15, 0.17}) {
      for (const double yaw : {0.0, 0.3, M_PI / 2}) {
        for (const Hand* hand : {&barrett, &jaw}) {
          const GraspResult r = AutoGrasp(*hand, box, PalmDown(Vector3d(x, 0, height), yaw));
          if (r.status == GraspStatus::kStartInCollision) continue;
          ++checked;
          EXPECT_LE(MaxPenetration(*hand, r.state, h), 1e-4) << x << " " << height << " " << yaw;
          for (const HandContact& c : r.contacts) {
            EXPECT_LE(std::abs(BoxSdf(c.contact.position, h)), 5e-4);
            const Vector3d n = BoxFaceInwardNormal(c.contact.position, h);
            if (n.norm() > 0) {
              EXPECT_TRUE(c.contact.normal.isApprox(n, 1e-6));
            }
            // Fingers close in front of the palm.
            EXPECT_GT((r.state.X_OP.inverse() * c.contact.position).z(), 0.0);
          }
        }
      }
    }
  }
  EXPECT_GT(checked, 50);
}

TEST_F(GraspTest, BarrettGraspAcrossTheShippedBoxIsForceClosure) {
  const Object box = LoadObject(test::ConfigPath("objects/box.yaml"));
  for (const double x : {-0.12, 0.0, 0.12}) {
    const GraspResult r = AutoGrasp(barrett, box, PalmDown(Vector3d(x, 0, 0.15)));
    ASSERT_EQ(r.status, GraspStatus::kOk);
    const EpsilonResult eps = ComputeEpsilon(PrimitiveWrenches(r.Contacts(), box.frame()));
    EXPECT_TRUE(eps.force_closure) << x;
    EXPECT_GT(eps.epsilon, 0.0);
  }
}

TEST_F(GraspTest, ParallelJawPadsGiveAreaContactCorners) {
  // Jaws across the 0.10 m width, palm 0.10 above the centre: each pad overlaps the
  // side face over x in [-0.01, 0.01], z in [0.02, 0.05].
  const Vector3d h(0.2, 0.05, 0.05);
  const Object box = LoadObject(test::ConfigPath("objects/box.yaml"));
  const GraspResult r = AutoGrasp(jaw, box, PalmDown(Vector3d(0, 0, 0.10)));
  ASSERT_EQ(r.status, GraspStatus::kOk);
  ASSERT_EQ(r.contacts.size(), 8u);
  for (const HandContact& c : r.contacts) {
    EXPECT_NEAR(std::abs(c.contact.position.y()), 0.05, 1e-9);
    EXPECT_NEAR(std::abs(c.contact.position.x()), 0.01, 1e-9);
    EXPECT_GE(c.contact.position.z(), 0.02 - 1e-9);
    EXPECT_LE(c.contact.position.z(), 0.05 + 1e-9);
    EXPECT_TRUE(c.contact.normal.isApprox(BoxFaceInwardNormal(c.contact.position, h), 1e-9));
    EXPECT_DOUBLE_EQ(c.contact.friction, 0.5);
  }
  // Both jaws moved in by 5 mm (pads were at |y| = 0.055), within the freeze distance.
  EXPECT_NEAR(r.state.joints[0], 0.005, 1.5e-4);
  EXPECT_NEAR(r.state.joints[1], 0.005, 1.5e-4);
  const EpsilonResult eps = ComputeEpsilon(PrimitiveWrenches(r.Contacts(), box.frame()));
  EXPECT_TRUE(eps.force_closure);
}

TEST_F(GraspTest, BreakawayLetsTheDistalCloseAfterTheProximalStops) {
  // A 0.02 m square bar along x, 0.04 m from the knuckles of fingers 1 and 2 at
  // 60 deg in their flexion plane: only the proximal links can reach it (every
  // distal point is >= 0.06 m from the knuckle), so they stop on it and the distal
  // joints break away and close on to their limit.
  const Object bar = MakeBox(Vector3d(0.3, 0.02, 0.02));
  Isometry3d X_OP = Isometry3d::Identity();
  X_OP.translation() = -Vector3d(0, 0.05 + 0.04 * std::cos(M_PI / 3), -0.001 + 0.04 * std::sin(M_PI / 3));
  const GraspResult r = AutoGrasp(barrett, bar, X_OP);
  ASSERT_EQ(r.status, GraspStatus::kOk);
  for (int f = 1; f <= 2; ++f) {
    const std::string name = "f" + std::to_string(f);
    const double proximal = r.state.joints[barrett.FindJoint(name + "_proximal_joint")];
    const double distal = r.state.joints[barrett.FindJoint(name + "_distal_joint")];
    EXPECT_LT(proximal, 1.2) << name;                 // stopped by the bar
    EXPECT_NEAR(distal, 2.513 / 3, 1e-9) << name;     // kept closing to its limit
    bool proximal_contact = false;
    for (const HandContact& c : r.contacts) {
      proximal_contact |= c.link == name + "_proximal";
      EXPECT_NE(c.link, name + "_distal");
    }
    EXPECT_TRUE(proximal_contact) << name;
  }
  EXPECT_LE(MaxPenetration(barrett, r.state, Vector3d(0.15, 0.01, 0.01)), 1e-4);
}

TEST_F(GraspTest, StatusesForCollisionAndEmptySpace) {
  const Object box = LoadObject(test::ConfigPath("objects/box.yaml"));
  const GraspResult inside = AutoGrasp(barrett, box, PalmDown(Vector3d(0, 0, 0.03)));
  EXPECT_EQ(inside.status, GraspStatus::kStartInCollision);
  EXPECT_TRUE(inside.contacts.empty());
  const GraspResult far = AutoGrasp(barrett, box, PalmDown(Vector3d(0, 0, 1.0)));
  EXPECT_EQ(far.status, GraspStatus::kNoContact);
  EXPECT_TRUE(far.contacts.empty());
  // Every flexing finger closed to its limit in free space.
  EXPECT_NEAR(far.state.joints[barrett.FindJoint("f1_proximal_joint")], 2.513, 1e-9);
  EXPECT_NEAR(far.state.joints[barrett.FindJoint("f3_distal_joint")], 2.513 / 3, 1e-9);
  EXPECT_EQ(ToString(GraspStatus::kOk), "ok");
  EXPECT_EQ(ToString(GraspStatus::kStartInCollision), "start_in_collision");
  EXPECT_EQ(ToString(GraspStatus::kNoContact), "no_contact");
}

TEST_F(GraspTest, ApproachStopsAtFirstContact) {
  const Object box = LoadObject(test::ConfigPath("objects/box.yaml"));
  GraspOptions options;
  const Isometry3d start = PalmDown(Vector3d(0.05, 0.0, 0.40));
  const GraspResult r = ApproachAndGrasp(barrett, box, start, options);
  ASSERT_EQ(r.status, GraspStatus::kOk);
  // The palm moved straight down (its approach axis) until a link touched: the
  // open hand at the final palm pose is within the contact distance (no back-off).
  // Across the 0.10 m width the proximal links land on the box's edges 9 mm before
  // the palm reaches the face, and closing pushes them into the edges, so they stay.
  EXPECT_TRUE(r.state.X_OP.linear().isApprox(start.linear()));
  EXPECT_NEAR(r.state.X_OP.translation().x(), 0.05, 1e-12);
  EXPECT_LT(r.state.X_OP.translation().z(), 0.40);
  const HandState open = barrett.MakeState(r.state.X_OP);
  EXPECT_LE(HandObjectDistance(barrett, open, box), options.contact_distance);
  EXPECT_GE(HandObjectDistance(barrett, open, box), 0.0);
  std::set<std::string> links;
  for (const HandContact& c : r.contacts) links.insert(c.link);
  EXPECT_TRUE(links.count("f1_proximal") && links.count("f2_proximal") && links.count("f3_proximal"));
  // Pointing away from the object: nothing is hit.
  const GraspResult away = ApproachAndGrasp(barrett, box, PalmDown(Vector3d(0, 0, -0.3)), options);
  EXPECT_EQ(away.status, GraspStatus::kNoContact);
}

// Stand-offs back off from the one contact pose along the approach axis.
TEST_F(GraspTest, StandoffsBackOffFromTheContactPose) {
  const Object box = LoadObject(test::ConfigPath("objects/box.yaml"));
  const Isometry3d start = PalmDown(Vector3d(0.0, 0.0, 0.40));
  const std::vector<double> standoffs = {0.0, 0.01, 0.02, 0.04};
  const std::vector<GraspResult> r = ApproachAndGraspAtStandoffs(barrett, box, start, standoffs);
  ASSERT_EQ(r.size(), standoffs.size());
  const double z0 = r[0].state.X_OP.translation().z();
  EXPECT_LE(HandObjectDistance(barrett, barrett.MakeState(r[0].state.X_OP), box), 2e-4);
  for (size_t k = 0; k < r.size(); ++k) {
    EXPECT_NEAR(r[k].state.X_OP.translation().z(), z0 + standoffs[k], 1e-12) << k;
  }
  // From 2 cm above the edges the distal links wrap the sides: force closure.
  const EpsilonResult eps = ComputeEpsilon(PrimitiveWrenches(r[2].Contacts(), box.frame()));
  EXPECT_TRUE(eps.force_closure);
  const std::vector<GraspResult> none =
      ApproachAndGraspAtStandoffs(barrett, box, PalmDown(Vector3d(0, 0, -0.3)), standoffs);
  ASSERT_EQ(none.size(), standoffs.size());
  for (const GraspResult& g : none) EXPECT_EQ(g.status, GraspStatus::kNoContact);
}

// Deepest penetration of any link into a general object, by its signed distance
// (MeshDistanceField, checked against analytic distances in test_mesh.cc).
double MaxPenetration(const Hand& hand, const HandState& state, const Object& object) {
  const std::vector<Isometry3d> X_OL = hand.LinkPoses(state);
  double deepest = 0.0;
  const int n = 11;
  for (size_t l = 0; l < hand.links().size(); ++l) {
    for (const LinkGeometry& g : hand.links()[l].geometries) {
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          for (int k = 0; k < n; ++k) {
            const Vector3d u(i / (n - 1.0) - 0.5, j / (n - 1.0) - 0.5, k / (n - 1.0) - 0.5);
            const Vector3d p = X_OL[l] * g.X_LG * Vector3d(u.cwiseProduct(g.size));
            deepest = std::max(deepest, -object.ClosestPoint(p).signed_distance);
          }
        }
      }
    }
  }
  return deepest;
}

// A palm pose facing -@p approach_from (palm +z toward the object), palm x along
// @p palm_x, starting @p distance from the origin.
Isometry3d Facing(const Vector3d& approach_from, const Vector3d& palm_x, double distance) {
  const Vector3d z = -approach_from.normalized();
  const Vector3d x = (palm_x - palm_x.dot(z) * z).normalized();
  Isometry3d X = Isometry3d::Identity();
  X.linear() << x, z.cross(x), z;
  X.translation() = distance * approach_from.normalized();
  return X;
}

// DESIGN §5.3 / issue 11 item 0: approach-then-auto-grasp ends in contact. Each
// case approaches from far and closes the two_opposite_one preshape; the link that
// ended the approach is still within the contact distance, and a power grasp
// (palm in contact, fingers wrapped) is force closure.
TEST_F(GraspTest, ApproachEndsInContactAndPowerGraspsAreForceClosure) {
  struct Case {
    std::string name;
    std::string mesh;      // OBJ text, or "" for the shipped box
    Vector3d from;         // approach from this side
    Vector3d palm_x;       // palm x axis (fingers flex across it)
    std::string touching;  // the link that must end the approach
    int min_fingers;       // fingers (distinct f1/f2/f3) in contact
    bool force_closure;    // expected single-hand force closure
  };
  const std::vector<Case> cases = {
      {"cylinder r40 side-on", test::CylinderObj(0.04, 0.30), Vector3d::UnitX(), Vector3d::UnitZ(),
       "palm", 3, true},
      {"cylinder r40 side-on from -y, rolled", test::CylinderObj(0.04, 0.30), -Vector3d::UnitY(),
       -Vector3d::UnitZ(), "palm", 3, true},
      {"cylinder r30 side-on", test::CylinderObj(0.03, 0.30), Vector3d(1, 1, 0), Vector3d::UnitZ(),
       "palm", 3, true},
      {"cylinder r50 side-on", test::CylinderObj(0.05, 0.30), Vector3d::UnitY(), Vector3d::UnitZ(),
       "palm", 3, true},
      {"ellipsoid 60x45 side-on", test::EllipsoidObj(0.045, 0.06, 0.15), Vector3d::UnitX(),
       Vector3d::UnitZ(), "palm", 3, true},
      // Across the box's 0.10 m width the proximal links land on its edges first
      // and stay there; only stand-offs (the pre-planners') give closure here.
      {"box top, across", "", Vector3d::UnitZ(), Vector3d::UnitX(), "f1_proximal", 3, false},
  };
  GraspOptions options;
  options.preshape = "two_opposite_one";
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const Object object = c.mesh.empty() ? LoadObject(test::ConfigPath("objects/box.yaml"))
                                         : LoadObject(dir_.Write("o" + std::to_string(count_++) + ".obj", c.mesh));
    const GraspResult r = ApproachAndGrasp(barrett, object, Facing(c.from, c.palm_x, 0.4), options);
    ASSERT_EQ(r.status, GraspStatus::kOk);
    const std::vector<Isometry3d> X_OL = barrett.LinkPoses(r.state);
    const int link = barrett.FindLink(c.touching);
    EXPECT_LE(LinkObjectDistance(barrett.links()[link], X_OL[link], object).distance,
              options.contact_distance);
    std::set<char> fingers;
    bool touching_contact = false;
    for (const HandContact& hc : r.contacts) {
      if (hc.link.size() > 1 && hc.link[0] == 'f') fingers.insert(hc.link[1]);
      touching_contact |= hc.link == c.touching;
    }
    EXPECT_TRUE(touching_contact);
    EXPECT_GE(static_cast<int>(fingers.size()), c.min_fingers);
    EXPECT_LE(MaxPenetration(barrett, r.state, object), 1e-4);
    const EpsilonResult eps = ComputeEpsilon(PrimitiveWrenches(r.Contacts(), object.frame()));
    EXPECT_EQ(eps.force_closure, c.force_closure);
    EXPECT_EQ(eps.epsilon > 0.0, c.force_closure);
  }
}

TEST_F(GraspTest, BarrettHoldsTheAeroplaneByWingAndFuselage) {
  const Object plane = LoadObject(test::ConfigPath("objects/aeroplane.yaml"));
  // Up is +y. Pinch each wing from its leading edge (palm facing -x, fingers above
  // and thumb below), and wrap the fuselage from above (palm facing -y).
  const Isometry3d wing(Eigen::AngleAxisd(-M_PI / 2, Vector3d::UnitY()));
  const Isometry3d top(Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitX()));
  const std::vector<Isometry3d> starts = {
      Eigen::Translation3d(0.3, 0, 0.25) * wing, Eigen::Translation3d(0.3, 0, -0.25) * wing,
      Eigen::Translation3d(0.18, 0.3, 0) * top, Eigen::Translation3d(-0.12, 0.3, 0) * top};
  for (const Isometry3d& start : starts) {
    const GraspResult r = ApproachAndGrasp(barrett, plane, start);
    ASSERT_EQ(r.status, GraspStatus::kOk) << start.translation().transpose();
    EXPECT_LE(MaxPenetration(barrett, r.state, plane), 1e-4);
    for (const HandContact& c : r.contacts) {
      EXPECT_LE(std::abs(plane.ClosestPoint(c.contact.position).signed_distance), 5e-4);
      EXPECT_GT((r.state.X_OP.inverse() * c.contact.position).z(), 0.0);
    }
    const EpsilonResult eps = ComputeEpsilon(PrimitiveWrenches(r.Contacts(), plane.frame()));
    EXPECT_TRUE(eps.force_closure) << start.translation().transpose();
  }
}

// Approach from rings of 16 directions around the aeroplane's three axes, 4 rolls:
// whatever the grasp, no link ends inside the surface by more than 0.1 mm and every
// contact is on the surface. (FCL's GST_INDEP solver once let a finger sink 2 mm here.)
TEST_F(GraspTest, NoPenetrationFromAnyDirectionOnTheAeroplane) {
  const Object plane = LoadObject(test::ConfigPath("objects/aeroplane.yaml"));
  int grasps = 0;
  for (int axis = 0; axis < 3; ++axis) {
    for (int k = 0; k < 16; ++k) {
      Vector3d dir = Vector3d::Zero();
      dir[(axis + 1) % 3] = std::cos(2 * M_PI * k / 16);
      dir[(axis + 2) % 3] = std::sin(2 * M_PI * k / 16);
      const Vector3d z = -dir, a = Vector3d::Unit(axis);
      const Vector3d x = (a - a.dot(z) * z).normalized();
      for (const double roll : {0.0, M_PI / 4, M_PI / 2, 3 * M_PI / 4}) {
        Isometry3d X = Isometry3d::Identity();
        X.linear() << x, z.cross(x), z;
        X.linear() = X.linear() * Eigen::AngleAxisd(roll, Vector3d::UnitZ()).toRotationMatrix();
        X.translation() = plane.center() + (plane.max_radius() + 0.15) * dir;
        const GraspResult r = ApproachAndGrasp(barrett, plane, X);
        if (r.status != GraspStatus::kOk) continue;
        ++grasps;
        EXPECT_LE(MaxPenetration(barrett, r.state, plane), 1e-4) << axis << " " << k << " " << roll;
        for (const HandContact& c : r.contacts) {
          EXPECT_LE(std::abs(plane.ClosestPoint(c.contact.position).signed_distance), 5e-4);
        }
      }
    }
  }
  EXPECT_GT(grasps, 100);
}

// A toy hand with one prismatic finger per URDF shape: a sphere tip (+y side), a
// cylinder pad lying along x (-y side) and a 0.02 m mesh cube (+x side), closing on
// a 0.1 m cube centred 0.1 m in front of the palm. Point, line and area contacts.
TEST_F(GraspTest, SphereCylinderAndMeshFingersGivePointLineAndAreaContacts) {
  const std::string finger =
      "<link name='%N'><collision><origin xyz='0 0 0' rpy='%R'/><geometry>%G</geometry>"
      "</collision></link><joint name='%N_joint' type='prismatic'><parent link='palm'/>"
      "<child link='%N'/><origin xyz='%O'/><axis xyz='%A'/>"
      "<limit lower='0' upper='0.1' effort='1' velocity='1'/></joint>";
  auto make = [&](const std::string& name, const std::string& rpy, const std::string& geometry,
                  const std::string& origin, const std::string& axis) {
    std::string f = finger;
    for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
             {"%N", name}, {"%R", rpy}, {"%G", geometry}, {"%O", origin}, {"%A", axis}}) {
      for (size_t at; (at = f.find(key)) != std::string::npos;) f.replace(at, key.size(), value);
    }
    return f;
  };
  const std::string urdf =
      "<robot name='toy'><link name='palm'><collision><origin xyz='0 0 -0.02'/><geometry>"
      "<box size='0.04 0.3 0.04'/></geometry></collision></link>" +
      make("ball", "0 0 0", "<sphere radius='0.01'/>", "0 0.12 0.1", "0 -1 0") +
      make("roller", "0 1.5707963267948966 0", "<cylinder radius='0.01' length='0.04'/>",
           "0 -0.12 0.1", "0 1 0") +
      make("pad", "0 0 0", "<mesh filename='" + test::ConfigPath("objects/box.obj") +
           "' scale='0.02 0.02 0.02'/>", "0.12 0 0.1", "-1 0 0") + "</robot>";
  dir_.Write("toy.urdf", urdf);
  const Hand toy = LoadHand(dir_.Write("toy.yaml",
      "urdf: toy.urdf\nfriction: 0.3\ndofs:\n"
      "  - {name: ball, joint: ball_joint, closes: true}\n"
      "  - {name: roller, joint: roller_joint, closes: true}\n"
      "  - {name: pad, joint: pad_joint, closes: true}\n"));
  const Object cube = LoadObject(dir_.Write("cube.yaml",
      "mesh: " + test::ConfigPath("objects/box.obj") + "\nscale: 0.1\npose: {position: [0, 0, 0.1]}\n"));
  const GraspResult r = AutoGrasp(toy, cube, Isometry3d::Identity());
  ASSERT_EQ(r.status, GraspStatus::kOk);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(r.state.joints[j], 0.06 - 0.5e-4, 0.5e-4) << j;
  std::map<std::string, std::vector<Vector3d>> points;
  for (const HandContact& c : r.contacts) {
    points[c.link].push_back(c.contact.position);
    EXPECT_DOUBLE_EQ(c.contact.friction, 0.3);
  }
  ASSERT_EQ(points["ball"].size(), 1u);
  EXPECT_LT((points["ball"][0] - Vector3d(0, 0.05, 0.1)).norm(), 1e-6);
  ASSERT_EQ(points["roller"].size(), 2u);
  EXPECT_LT(std::abs(std::abs(points["roller"][0].x()) - 0.02), 1e-6);
  EXPECT_NEAR(points["roller"][0].x() + points["roller"][1].x(), 0.0, 1e-6);
  ASSERT_EQ(points["pad"].size(), 4u);
  for (const Vector3d& p : points["pad"]) {
    EXPECT_NEAR(p.x(), 0.05, 1e-9);
    EXPECT_NEAR(std::abs(p.y()), 0.01, 1e-6);
    EXPECT_NEAR(std::abs(p.z() - 0.1), 0.01, 1e-6);
  }
}

// The shipped objects are sized for two Barrett hands at once: side by side on the box
// (closing from 0.15 m as in DESIGN §5.2), one per wing on the aeroplane (approach to
// the leading edge), without the hands touching; their contacts together are force
// closure.
TEST_F(GraspTest, TwoBarrettHandsGraspEachShippedObjectTogether) {
  const Object box = LoadObject(test::ConfigPath("objects/box.yaml"));
  const Object plane = LoadObject(test::ConfigPath("objects/aeroplane.yaml"));
  const Isometry3d wing(Eigen::AngleAxisd(-M_PI / 2, Vector3d::UnitY()));
  const std::vector<std::tuple<const Object*, Isometry3d, Isometry3d, bool>> cases = {
      {&box, PalmDown(Vector3d(-0.1, 0, 0.15)), PalmDown(Vector3d(0.1, 0, 0.15)), false},
      {&plane, Eigen::Translation3d(0.3, 0, 0.25) * wing, Eigen::Translation3d(0.3, 0, -0.25) * wing,
       true}};
  for (const auto& [object, X_a, X_b, approach] : cases) {
    const GraspResult a = approach ? ApproachAndGrasp(barrett, *object, X_a) : AutoGrasp(barrett, *object, X_a);
    const GraspResult b = approach ? ApproachAndGrasp(barrett, *object, X_b) : AutoGrasp(barrett, *object, X_b);
    ASSERT_EQ(a.status, GraspStatus::kOk) << object->name();
    ASSERT_EQ(b.status, GraspStatus::kOk) << object->name();
    EXPECT_FALSE(HandsCollide(barrett, a.state, barrett, b.state)) << object->name();
    EXPECT_GT(HandsDistance(barrett, a.state, barrett, b.state), 0.0);
    std::vector<Contact> both = a.Contacts();
    for (const Contact& c : b.Contacts()) both.push_back(c);
    EXPECT_TRUE(ComputeEpsilon(PrimitiveWrenches(both, object->frame())).force_closure)
        << object->name();
  }
}

TEST_F(GraspTest, TwoThreadsGetTheSameAnswersAsOne) {
  const Object box = LoadObject(test::ConfigPath("objects/box.yaml"));
  std::vector<Isometry3d> poses;
  for (int i = 0; i < 24; ++i) {
    poses.push_back(PalmDown(Vector3d(-0.15 + 0.013 * i, 0.002 * (i % 5), 0.12 + 0.002 * i), 0.1 * i));
  }
  auto run = [&](std::vector<GraspResult>* out) {
    for (const Isometry3d& X : poses) out->push_back(AutoGrasp(barrett, box, X));
  };
  std::vector<GraspResult> serial, a, b;
  run(&serial);
  std::thread ta(run, &a), tb(run, &b);
  ta.join();
  tb.join();
  for (size_t i = 0; i < poses.size(); ++i) {
    for (const std::vector<GraspResult>* other : {&a, &b}) {
      ASSERT_EQ((*other)[i].status, serial[i].status);
      EXPECT_EQ((*other)[i].state.joints, serial[i].state.joints);
      ASSERT_EQ((*other)[i].contacts.size(), serial[i].contacts.size());
      for (size_t c = 0; c < serial[i].contacts.size(); ++c) {
        EXPECT_EQ((*other)[i].contacts[c].contact.position, serial[i].contacts[c].contact.position);
      }
    }
  }
}

}  // namespace
}  // namespace grasp_test
}  // namespace cograsp
