#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "cograsp/quality/quality.h"
#include "hull.h"
#include "quality_test_util.h"

namespace cograsp {
// This file's own namespace: the suite compiles the quality unit tests as one unity
// build (cmake/CograspHelpers.cmake), where file-local names must not clash.
namespace epsilon_test {
namespace {

using test::BoxPairContacts;
using test::BruteForceEpsilon;
using test::ClpRayT;
using test::CrossPolytope;
using test::RandomGraspWrenches;
using test::RandomSphereContacts;

// Contacts of a box grasp: a grid of k x k contacts on each of the given faces of the box
// [-0.1, 0.1]^3 (inward normals), mu 0.5. Many coplanar contacts: qhull's hard case.
std::vector<Contact> BoxGridContacts(const std::vector<int>& faces, int k) {
  std::vector<Contact> contacts;
  for (int face : faces) {  // 0..5 = +x, -x, +y, -y, +z, -z
    const int axis = face / 2;
    const double side = face % 2 == 0 ? 1.0 : -1.0;
    for (int a = 0; a < k; ++a) {
      for (int b = 0; b < k; ++b) {
        Contact c;
        c.position = Eigen::Vector3d::Zero();
        c.position(axis) = 0.1 * side;
        c.position((axis + 1) % 3) = k == 1 ? 0.0 : -0.05 + 0.1 * a / (k - 1);
        c.position((axis + 2) % 3) = k == 1 ? 0.0 : -0.05 + 0.1 * b / (k - 1);
        c.normal = Eigen::Vector3d::Zero();
        c.normal(axis) = -side;
        c.friction = 0.5;
        contacts.push_back(c);
      }
    }
  }
  return contacts;
}

WrenchFrame Frame(double max_radius) {
  WrenchFrame frame;
  frame.max_radius = max_radius;
  return frame;
}

TEST(ComputeEpsilon, CrossPolytopeClosedForm) {
  // co{+-a e_i} = {|x|_1 <= a}: facets x.s = a with s in {-1,1}^6, distance a / sqrt(6).
  for (double a : {0.5, 1.0, 3.0}) {
    const EpsilonResult result = ComputeEpsilon(CrossPolytope(a));
    EXPECT_TRUE(result.force_closure);
    EXPECT_NEAR(result.epsilon, a / std::sqrt(6.0), 1e-12 * a);
  }
}

TEST(ComputeEpsilon, HypercubeClosedForm) {
  // The 64 vertices of [-a, a]^6: facets x_i = +-a, epsilon = a.
  WrenchMatrix w(6, 64);
  for (int v = 0; v < 64; ++v) {
    for (int i = 0; i < 6; ++i) w(i, v) = (v >> i) & 1 ? 0.7 : -0.7;
  }
  const EpsilonResult result = ComputeEpsilon(w);
  EXPECT_TRUE(result.force_closure);
  EXPECT_NEAR(result.epsilon, 0.7, 1e-12);
}

TEST(ComputeEpsilon, MatchesBruteForceFacetEnumeration) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> gauss(0.0, 1.0);
  int closures = 0;
  for (int trial = 0; trial < 30; ++trial) {
    WrenchMatrix w(6, 11);
    for (int j = 0; j < 11; ++j) {
      for (int i = 0; i < 6; ++i) w(i, j) = gauss(rng) + (trial % 3 == 0 ? 0.8 : 0.0);
    }
    const double expected = BruteForceEpsilon(w);
    const EpsilonResult result = ComputeEpsilon(w);
    EXPECT_EQ(result.force_closure, expected > 0.0) << "trial " << trial;
    EXPECT_NEAR(result.epsilon, expected, 1e-10) << "trial " << trial;
    closures += result.force_closure;
  }
  // Both outcomes occur, so the test checks closure detection too.
  EXPECT_GT(closures, 3);
  EXPECT_LT(closures, 27);
}

// An independent certificate by Clp: the ball of radius epsilon lies inside co(W) iff the
// ray-shooting LP along every direction u reaches at least epsilon; it is tight along the
// normal of the nearest facet.
TEST(ComputeEpsilon, ActiveSetEqualsFullHull) {
  // ComputeEpsilon works on hulls of growing subsets; the full hull is the reference.
  std::mt19937_64 rng(13);
  for (int trial = 0; trial < 12; ++trial) {
    const WrenchMatrix w = RandomGraspWrenches(3 + trial, &rng);
    const EpsilonResult active = ComputeEpsilon(w);
    const EpsilonResult full = internal::EpsilonByFullHull(w);
    EXPECT_EQ(active.force_closure, full.force_closure) << trial;
    EXPECT_NEAR(active.epsilon, full.epsilon, 1e-9 * std::max(1e-3, full.epsilon)) << trial;
  }
}

TEST(ComputeEpsilon, BallCertificateByClpOnRandomGrasps) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (int contacts : {5, 6, 10}) {
    const WrenchMatrix w = RandomGraspWrenches(contacts, &rng);
    const EpsilonResult result = ComputeEpsilon(w);
    ASSERT_TRUE(result.force_closure) << contacts;
    for (int d = 0; d < 20; ++d) {
      Eigen::Matrix<double, 6, 1> u;
      for (int i = 0; i < 6; ++i) u(i) = gauss(rng);
      u.normalize();
      EXPECT_GE(ClpRayT(w, u), result.epsilon * (1 - 1e-9));
    }
    const HullFacets hull = ComputeHullFacets(w);
    Eigen::Index nearest = 0;
    hull.offsets.minCoeff(&nearest);
    EXPECT_NEAR(ClpRayT(w, hull.normals.col(nearest)), result.epsilon, 1e-8 * result.epsilon);
  }
}

TEST(ComputeEpsilon, InvariantUnderRigidMotionOfContactsAndCentre) {
  std::mt19937_64 rng(3);
  std::vector<Contact> contacts = RandomSphereContacts(5, &rng);
  for (Contact& c : contacts) c.tangent = DefaultTangent(c.normal);
  WrenchFrame frame = Frame(0.12);
  frame.center = Eigen::Vector3d(0.01, -0.02, 0.005);
  const double before = ComputeEpsilon(PrimitiveWrenches(contacts, frame)).epsilon;
  ASSERT_GT(before, 0.0);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(0.4, -1.0, 2.5);
  for (Contact& c : contacts) {
    c.position = R * c.position + t;
    c.normal = R * c.normal;
    c.tangent = R * *c.tangent;
  }
  frame.center = R * frame.center + t;
  const double after = ComputeEpsilon(PrimitiveWrenches(contacts, frame)).epsilon;
  EXPECT_NEAR(after, before, 1e-10 * before);
}

TEST(ComputeEpsilon, MaxRadiusScaling) {
  std::mt19937_64 rng(5);
  std::vector<Contact> contacts = RandomSphereContacts(5, &rng);
  const double base = ComputeEpsilon(PrimitiveWrenches(contacts, Frame(0.1))).epsilon;
  ASSERT_GT(base, 0.0);
  // Scaling the whole grasp (positions, centre, R_max) leaves every wrench unchanged.
  std::vector<Contact> scaled = contacts;
  for (Contact& c : scaled) c.position *= 3.0;
  EXPECT_NEAR(ComputeEpsilon(PrimitiveWrenches(scaled, Frame(0.3))).epsilon, base, 1e-10);
  // Only R_max grows by s > 1: torques shrink by 1/s, so co(W_s) = D co(W) with
  // D = diag(1,1,1,1/s,1/s,1/s) and eps/s <= eps_s <= eps.
  for (double s : {2.0, 5.0}) {
    const double eps_s = ComputeEpsilon(PrimitiveWrenches(contacts, Frame(0.1 * s))).epsilon;
    EXPECT_LE(eps_s, base * (1 + 1e-12));
    EXPECT_GE(eps_s, base / s * (1 - 1e-12));
    EXPECT_LT(eps_s, base * (1 - 1e-6));  // torque-limited grasp: strictly smaller
  }
}

TEST(ComputeEpsilon, MonotoneUnderAddingWrenches) {
  std::mt19937_64 rng(9);
  WrenchMatrix w = RandomGraspWrenches(4, &rng);
  double previous = ComputeEpsilon(w).epsilon;
  for (int step = 0; step < 4; ++step) {
    w = UniteWrenches(w, RandomGraspWrenches(1, &rng));
    const double now = ComputeEpsilon(w).epsilon;
    EXPECT_GE(now, previous * (1 - 1e-12));
    previous = now;
  }
  // Duplicating every wrench changes nothing.
  EXPECT_NEAR(ComputeEpsilon(UniteWrenches(w, w)).epsilon, previous, 1e-12);
}

TEST(ComputeEpsilon, NotForceClosureCases) {
  // All contacts on one face: every force pushes along -z.
  const WrenchMatrix one_face = PrimitiveWrenches(BoxGridContacts({4}, 3), Frame(0.2));
  EXPECT_FALSE(ComputeEpsilon(one_face).force_closure);
  EXPECT_EQ(ComputeEpsilon(one_face).epsilon, 0.0);
  // Too few wrenches to span R^6 (6 columns) and none at all.
  EXPECT_FALSE(ComputeEpsilon(CrossPolytope(1.0).leftCols(6)).force_closure);
  EXPECT_FALSE(ComputeEpsilon(WrenchMatrix(6, 0)).force_closure);
  // Coplanar frictionless contacts (plane z = 0, in-plane normals): rank 3.
  std::vector<Contact> planar;
  for (int i = 0; i < 6; ++i) {
    Contact c;
    const double angle = 2 * M_PI * i / 6;
    c.position = 0.1 * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0);
    c.normal = -c.position.normalized();
    c.friction = 0.0;
    c.cone_edges = 1;
    planar.push_back(c);
  }
  EXPECT_FALSE(ComputeEpsilon(PrimitiveWrenches(planar, Frame(0.1))).force_closure);
  // Origin on the boundary: the cross-polytope shifted so that 0 lies on a facet.
  WrenchMatrix shifted = CrossPolytope(1.0);
  shifted.colwise() += Eigen::Matrix<double, 6, 1>::Constant(1.0 / 6.0);
  EXPECT_FALSE(ComputeEpsilon(shifted).force_closure);
}

TEST(ComputeEpsilon, StructuredSetsDoNotCrashAndAgreeWithCertificate) {
  // Box grasps with grids of coplanar contacts on opposite faces (exact qhull struggles).
  for (int k : {1, 2, 3}) {
    const WrenchMatrix w = PrimitiveWrenches(BoxGridContacts({0, 1, 2, 3}, k), Frame(0.2));
    EpsilonResult result;
    ASSERT_NO_THROW(result = ComputeEpsilon(w));
    ASSERT_TRUE(result.force_closure) << k;
    // Tight along the nearest facet normal, never below epsilon along random rays.
    const HullFacets hull = ComputeHullFacets(w);
    Eigen::Index nearest = 0;
    hull.offsets.minCoeff(&nearest);
    EXPECT_NEAR(ClpRayT(w, hull.normals.col(nearest)), result.epsilon, 1e-7 * result.epsilon);
    std::mt19937_64 rng(k);
    std::normal_distribution<double> gauss(0.0, 1.0);
    for (int d = 0; d < 10; ++d) {
      Eigen::Matrix<double, 6, 1> u;
      for (int i = 0; i < 6; ++i) u(i) = gauss(rng);
      EXPECT_GE(ClpRayT(w, u.normalized()), result.epsilon * (1 - 1e-7));
    }
  }
  // Near-duplicate points (1e-13 apart) and exactly repeated points.
  WrenchMatrix w = CrossPolytope(1.0);
  WrenchMatrix noisy = w;
  noisy.row(0).array() += 1e-13;
  EXPECT_NEAR(ComputeEpsilon(UniteWrenches(UniteWrenches(w, w), noisy)).epsilon,
              1.0 / std::sqrt(6.0), 1e-9);
}

TEST(ComputeEpsilon, ConcurrentCallsGiveTheSameResults) {
  std::mt19937_64 rng(21);
  std::vector<WrenchMatrix> sets;
  for (int i = 0; i < 8; ++i) sets.push_back(RandomGraspWrenches(6, &rng));
  std::vector<double> serial;
  for (const WrenchMatrix& w : sets) serial.push_back(ComputeEpsilon(w).epsilon);
  std::vector<double> a(sets.size()), b(sets.size());
  std::thread t1([&] {
    for (std::size_t i = 0; i < sets.size(); ++i) a[i] = ComputeEpsilon(sets[i]).epsilon;
  });
  std::thread t2([&] {
    for (std::size_t i = 0; i < sets.size(); ++i) b[i] = ComputeEpsilon(sets[i]).epsilon;
  });
  t1.join();
  t2.join();
  EXPECT_EQ(a, serial);
  EXPECT_EQ(b, serial);
}

// A 3-contact Barrett set from the trajectory pre-planner on which a joggled subset hull
// had facets the subset itself exceeded (the active set then added no point).
WrenchMatrix JoggleRegressionSet() {
  const double w[24][6] = {{0.40000000000000002, 0.70710678118654746, -0.70710678118654746, 0,
                            -0.073913691596315279, -0.073913691596315279},
                           {0.28284271247461906, 0.50710678118654751, -0.90710678118654742,
                            0.094280904158206294, -0.14910054477463586, -0.053955313401074019},
                           {2.4492935982947065e-17, 0.42426406871192845, -0.98994949366116647,
                            0.13333333333333333, -0.23547243405633031, -0.10091675745271297},
                           {-0.28284271247461901, 0.50710678118654751, -0.90710678118654742,
                            0.094280904158206294, -0.28243387810796922, -0.18728864673440734},
                           {-0.40000000000000002, 0.70710678118654746, -0.70710678118654746, 0,
                            -0.26247549991272795, -0.26247549991272795},
                           {-0.28284271247461906, 0.90710678118654742, -0.50710678118654751,
                            -0.094280904158206294, -0.18728864673440737, -0.28243387810796922},
                           {-7.347880794884119e-17, 0.98994949366116647, -0.42426406871192845,
                            -0.13333333333333333, -0.10091675745271299, -0.23547243405633034},
                           {0.28284271247461895, 0.90710678118654753, -0.5071067811865474,
                            -0.094280904158206363, -0.053955313401074026, -0.14910054477463594},
                           {0.40000000000000002, 0.70710678118654746, -0.70710678118654746, 0,
                            0.050835288272568016, 0.050835288272568016},
                           {0.28284271247461906, 0.50710678118654751, -0.90710678118654742,
                            0.094280904158206294, 0.010932774938804011, 0.035509326623252686},
                           {2.4492935982947065e-17, 0.42426406871192845, -0.98994949366116647,
                            0.13333333333333333, -0.060823862239893646, -0.02606736953138299},
                           {-0.28284271247461901, 0.50710678118654751, -0.90710678118654742,
                            0.094280904158206294, -0.12240055839452933, -0.097824006710080652},
                           {-0.40000000000000002, 0.70710678118654746, -0.70710678118654746, 0,
                            -0.13772652004384467, -0.13772652004384467},
                           {-0.28284271247461906, 0.90710678118654742, -0.50710678118654751,
                            -0.094280904158206294, -0.097824006710080652, -0.12240055839452933},
                           {-7.347880794884119e-17, 0.98994949366116647, -0.42426406871192845,
                            -0.13333333333333333, -0.02606736953138301, -0.060823862239893674},
                           {0.28284271247461895, 0.90710678118654753, -0.5071067811865474,
                            -0.094280904158206363, 0.035509326623252672, 0.01093277493880398},
                           {0.40000000000000002, -0.70710678118654746, 0.70710678118654746, 0,
                            0.050163540288010448, 0.050163540288010448},
                           {0.28284271247461906, -0.50710678118654751, 0.90710678118654742,
                            0.094280904158206294, 0.1186328362486075, 0.036922719310492742},
                           {2.4492935982947065e-17, -0.42426406871192845, 0.98994949366116647,
                            0.13333333333333333, 0.20222222222470354, 0.086666666667730069},
                           {-0.28284271247461901, -0.50710678118654751, 0.90710678118654742,
                            0.094280904158206294, 0.25196616958194085, 0.17025605264382609},
                           {-0.40000000000000002, -0.70710678118654746, 0.70710678118654746, 0,
                            0.23872534860442315, 0.23872534860442315},
                           {-0.28284271247461906, -0.90710678118654742, 0.50710678118654751,
                            -0.094280904158206294, 0.17025605264382609, 0.25196616958194085},
                           {-7.347880794884119e-17, -0.98994949366116647, 0.42426406871192845,
                            -0.13333333333333333, 0.086666666667730083, 0.20222222222470357},
                           {0.28284271247461895, -0.90710678118654753, 0.5071067811865474,
                            -0.094280904158206363, 0.036922719310492756, 0.11863283624860753}};
  WrenchMatrix W(6, 24);
  for (int j = 0; j < 24; ++j) {
    for (int i = 0; i < 6; ++i) W(i, j) = w[j][i];
  }
  return W;
}

// Epsilon must end on that set and equal the full hull's.
TEST(Epsilon, ActiveSetEndsWhenJoggleAddsNoPoint) {
  const WrenchMatrix W = JoggleRegressionSet();
  const EpsilonResult full = internal::EpsilonByFullHull(W);
  for (const EpsilonResult& result : {internal::EpsilonByActiveSet(W), ComputeEpsilon(W)}) {
    EXPECT_TRUE(result.force_closure);
    EXPECT_NEAR(result.epsilon, full.epsilon, 1e-9);
    EXPECT_NEAR(result.epsilon, 0.0160021, 1e-6);
  }
}

// Six contacts on the coordinate axes at +-0.1, inward normals, mu 0.5: symmetric friction
// cones, every wrench set symmetric under the octahedral group.
std::vector<Contact> AxisContacts() {
  std::vector<Contact> contacts;
  for (int axis = 0; axis < 3; ++axis) {
    for (double side : {1.0, -1.0}) {
      Contact c;
      c.position = Eigen::Vector3d::Zero();
      c.position(axis) = 0.1 * side;
      c.normal = -c.position.normalized();
      c.friction = 0.5;
      contacts.push_back(c);
    }
  }
  return contacts;
}

// Contacts on a sphere with exact inward normals: cospherical, every normal through 0.
std::vector<Contact> CosphericalContacts(int num_contacts, std::mt19937_64* rng) {
  std::vector<Contact> contacts = test::RandomSphereContacts(num_contacts, rng);
  for (Contact& c : contacts) c.normal = -c.position.normalized();
  return contacts;
}

struct NamedSet {
  std::string name;
  WrenchMatrix wrenches;
};

// Random, structured and qhull-hard sets, as the grasp planner produces them.
std::vector<NamedSet> ComparisonSets() {
  std::vector<NamedSet> sets;
  for (int contacts : {3, 4, 5, 6, 8, 10, 14}) {
    for (int seed = 0; seed < 4; ++seed) {
      std::mt19937_64 rng(100 * contacts + seed);
      sets.push_back({"sphere-" + std::to_string(contacts) + "-" + std::to_string(seed),
                      RandomGraspWrenches(contacts, &rng)});
    }
  }
  for (int contacts : {4, 6, 10}) {
    std::mt19937_64 rng(contacts);
    sets.push_back({"cospherical-" + std::to_string(contacts),
                    PrimitiveWrenches(CosphericalContacts(contacts, &rng), Frame(0.1))});
  }
  for (int k : {1, 2, 3}) {
    sets.push_back({"box-grid-4-faces-" + std::to_string(k),
                    PrimitiveWrenches(BoxGridContacts({0, 1, 2, 3}, k), Frame(0.2))});
  }
  sets.push_back({"box-grid-6-faces-2",
                  PrimitiveWrenches(BoxGridContacts({0, 1, 2, 3, 4, 5}, 2), Frame(0.2))});
  for (int contacts : {6, 10, 14}) {
    sets.push_back({"box-pairs-" + std::to_string(contacts),
                    PrimitiveWrenches(BoxPairContacts(contacts), Frame(0.1436))});
  }
  // Degenerate variants of the box grasp: every wrench twice; contacts in a row at one
  // height on each face (the middle ones on segments between others, colinear wrenches);
  // and the 14-contact set with its columns in reverse order (other ties broken first).
  const WrenchMatrix box10 = PrimitiveWrenches(BoxPairContacts(10), Frame(0.1436));
  sets.push_back({"box-pairs-10-twice", UniteWrenches(box10, box10)});
  std::vector<Contact> row = BoxPairContacts(14);
  for (Contact& c : row) c.position.z() = 0.03;
  sets.push_back({"box-pairs-14-one-row", PrimitiveWrenches(row, Frame(0.1436))});
  const WrenchMatrix box14 = PrimitiveWrenches(BoxPairContacts(14), Frame(0.1436));
  sets.push_back({"box-pairs-14-reversed", box14.rowwise().reverse()});
  sets.push_back({"axis-cones", PrimitiveWrenches(AxisContacts(), Frame(0.1))});
  sets.push_back({"joggle-regression", JoggleRegressionSet()});
  return sets;
}

// ComputeEpsilon (expanding polytope, fallback on a failed certificate) equals the full
// hull to 1e-9 times the scale; so does every certified expanding-polytope result.
TEST(ExpandingPolytope, EqualsFullHullOnRandomAndStructuredSets) {
  int certified = 0;
  const std::vector<NamedSet> sets = ComparisonSets();
  for (const NamedSet& set : sets) {
    const double scale = set.wrenches.colwise().norm().maxCoeff();
    const EpsilonResult full = internal::EpsilonByFullHull(set.wrenches);
    const EpsilonResult computed = ComputeEpsilon(set.wrenches);
    EXPECT_EQ(computed.force_closure, full.force_closure) << set.name;
    EXPECT_NEAR(computed.epsilon, full.epsilon, 1e-9 * scale) << set.name;
    EpsilonResult expanded;
    internal::ExpandingPolytopeStats stats;
    if (internal::EpsilonByExpandingPolytope(set.wrenches, &expanded, &stats)) {
      ++certified;
      EXPECT_EQ(expanded.force_closure, full.force_closure) << set.name;
      EXPECT_NEAR(expanded.epsilon, full.epsilon, 1e-9 * scale) << set.name;
      EXPECT_EQ(expanded.epsilon, computed.epsilon) << set.name;
    } else {
      std::printf("%s: not certified (%s), fallback\n", set.name.c_str(), stats.failure);
    }
  }
  std::printf("expanding polytope certified on %d of %zu sets\n", certified, sets.size());
  // The fallback is for rare degeneracies, not the common case.
  EXPECT_GE(certified, static_cast<int>(sets.size()) * 3 / 4);
}

// Seven wrenches e_1..e_6 and -(1,...,1): the facet through e_1..e_6 is at 1/sqrt(6), the
// six through -(1,...,1) at 1/sqrt(41) (normal (1,...,-6,...,1)).
WrenchMatrix SkewSimplex() {
  WrenchMatrix w = WrenchMatrix::Zero(6, 7);
  w.leftCols(6).setIdentity();
  w.col(6).setConstant(-1.0);
  return w;
}

WrenchMatrix Hypercube(double a) {
  WrenchMatrix w(6, 64);
  for (int v = 0; v < 64; ++v) {
    for (int i = 0; i < 6; ++i) w(i, v) = (v >> i) & 1 ? a : -a;
  }
  return w;
}

struct AnalyticCase {
  std::string name;
  WrenchMatrix wrenches;
  bool force_closure;
  double epsilon;
};

std::vector<AnalyticCase> AnalyticCases() {
  std::vector<AnalyticCase> cases;
  cases.push_back({"cross-polytope (in closure)", CrossPolytope(2.0), true, 2.0 / std::sqrt(6.0)});
  cases.push_back({"hypercube (32 coplanar vertices per facet)", Hypercube(0.7), true, 0.7});
  cases.push_back({"skew simplex (7 wrenches)", SkewSimplex(), true, 1.0 / std::sqrt(41.0)});
  WrenchMatrix repeated = UniteWrenches(CrossPolytope(1.0), CrossPolytope(1.0));
  WrenchMatrix noisy = CrossPolytope(1.0);
  noisy.row(0).array() += 1e-13;
  cases.push_back({"cross-polytope repeated and 1e-13 apart", UniteWrenches(repeated, noisy), true,
                   1.0 / std::sqrt(6.0)});
  WrenchMatrix boundary = CrossPolytope(1.0);
  boundary.colwise() += Eigen::Matrix<double, 6, 1>::Constant(1.0 / 6.0);
  cases.push_back({"origin on a facet (boundary)", boundary, false, 0.0});
  WrenchMatrix outside = CrossPolytope(1.0);
  outside.row(0).array() += 1.5;
  cases.push_back({"origin outside", outside, false, 0.0});
  WrenchMatrix flat = Hypercube(1.0);
  flat.row(5) *= 1e-12;
  cases.push_back({"flat (thickness 1e-12)", flat, false, 0.0});
  WrenchMatrix affine = Hypercube(1.0);
  affine.row(5).setConstant(0.5);
  cases.push_back({"affine 5-flat spanning R^6", affine, false, 0.0});
  cases.push_back({"six wrenches", CrossPolytope(1.0).leftCols(6), false, 0.0});
  cases.push_back(
      {"one box face", PrimitiveWrenches(BoxGridContacts({4}, 3), Frame(0.2)), false, 0.0});
  return cases;
}

TEST(ExpandingPolytope, AnalyticCases) {
  for (const AnalyticCase& c : AnalyticCases()) {
    const EpsilonResult computed = ComputeEpsilon(c.wrenches);
    EXPECT_EQ(computed.force_closure, c.force_closure) << c.name;
    EXPECT_NEAR(computed.epsilon, c.epsilon, 1e-12) << c.name;
    EpsilonResult expanded;
    internal::ExpandingPolytopeStats stats;
    const bool certified = internal::EpsilonByExpandingPolytope(c.wrenches, &expanded, &stats);
    EXPECT_TRUE(certified) << c.name << ": " << (stats.failure ? stats.failure : "");
    if (certified) {
      EXPECT_EQ(expanded.force_closure, c.force_closure) << c.name;
      EXPECT_NEAR(expanded.epsilon, c.epsilon, 1e-12) << c.name;
    }
  }
}

// The support set the expanding polytope ends with holds the answer: the full hull of
// those wrenches alone has the same epsilon.
TEST(ExpandingPolytope, SupportSetIsSmallAndSpansTheAnswer) {
  for (const NamedSet& set : ComparisonSets()) {
    EpsilonResult expanded;
    internal::ExpandingPolytopeStats stats;
    if (!internal::EpsilonByExpandingPolytope(set.wrenches, &expanded, &stats)) continue;
    if (!expanded.force_closure) continue;
    // The hull of the support set alone has the same epsilon.
    WrenchMatrix subset(6, static_cast<Eigen::Index>(stats.support_set.size()));
    for (std::size_t k = 0; k < stats.support_set.size(); ++k) {
      subset.col(k) = set.wrenches.col(stats.support_set[k]);
    }
    const double scale = set.wrenches.colwise().norm().maxCoeff();
    EXPECT_NEAR(internal::EpsilonByFullHull(subset).epsilon, expanded.epsilon, 1e-9 * scale)
        << set.name;
    EXPECT_LE(subset.cols(), set.wrenches.cols()) << set.name;
  }
}

}  // namespace
}  // namespace epsilon_test
}  // namespace cograsp
