#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "cograsp/quality/quality.h"
#include "quality_test_util.h"

namespace cograsp {
namespace {

using test::CrossPolytope;
using test::RandomGraspWrenches;
using test::RelativeDifference;

// Every point lies below every facet, and every facet touches at least 6 points.
void ExpectSupportingFacets(const HullFacets& hull, const WrenchMatrix& w, double tol) {
  ASSERT_TRUE(hull.full_dimensional);
  ASSERT_EQ(hull.normals.cols(), hull.offsets.size());
  const Eigen::MatrixXd slack =
      (hull.normals.transpose() * w).colwise() - hull.offsets;  // <= 0
  EXPECT_LE(slack.maxCoeff(), tol);
  for (Eigen::Index j = 0; j < slack.rows(); ++j) {
    EXPECT_NEAR(hull.normals.col(j).norm(), 1.0, 1e-12);
    EXPECT_GE((slack.row(j).array() > -tol).count(), 6) << "facet " << j;
  }
}

TEST(ComputeHullFacets, CrossPolytopeHas64Facets) {
  const double a = 1.5;
  const WrenchMatrix w = CrossPolytope(a);
  const HullFacets hull = ComputeHullFacets(w);
  ASSERT_EQ(hull.offsets.size(), 64);
  for (int j = 0; j < 64; ++j) {
    EXPECT_NEAR(hull.offsets(j), a / std::sqrt(6.0), 1e-12);
    EXPECT_NEAR(hull.normals.col(j).cwiseAbs().minCoeff(), 1 / std::sqrt(6.0), 1e-12);
  }
  ExpectSupportingFacets(hull, w, 1e-12);
}

TEST(ComputeHullFacets, RandomGraspsGiveSupportingFacets) {
  std::mt19937_64 rng(41);
  for (int contacts : {3, 6, 10}) {
    const WrenchMatrix w = RandomGraspWrenches(contacts, &rng);
    ExpectSupportingFacets(ComputeHullFacets(w), w, 1e-9);
  }
}

TEST(ComputeHullFacets, LowerDimensionalSetIsFlagged) {
  WrenchMatrix w = CrossPolytope(1.0);
  w.row(5).setZero();  // all points in the hyperplane x_6 = 0
  const HullFacets hull = ComputeHullFacets(w);
  EXPECT_FALSE(hull.full_dimensional);
  EXPECT_EQ(TaskRhoFromHull(hull, MakeCustomTask("q", WrenchMatrix(6, 0), 0.2)), 0.0);
  EXPECT_FALSE(ComputeEpsilon(w).force_closure);
}

TEST(TaskRhoFromHull, AgreesWithLpRoute) {
  const TaskLibrary tasks =
      LoadTaskLibrary(std::string(COGRASP_SOURCE_DIR) + "/config/tasks.yaml");
  std::mt19937_64 rng(43);
  for (int trial = 0; trial < 12; ++trial) {
    const WrenchMatrix w = RandomGraspWrenches(5 + trial % 6, &rng);
    const HullFacets hull = ComputeHullFacets(w);
    // epsilon is the nearest facet.
    EXPECT_NEAR(ComputeEpsilon(w).epsilon, std::max(0.0, hull.offsets.minCoeff()), 1e-12);
    for (const Task& task : tasks) {
      const double lp = TaskRhoLp(w, task);
      EXPECT_LT(RelativeDifference(TaskRhoFromHull(hull, task), lp), 1e-9) << task.name;
    }
  }
  // Closed form on the cross-polytope: a / max |q|_1.
  const HullFacets cross = ComputeHullFacets(CrossPolytope(1.0));
  EXPECT_NEAR(TaskRhoFromHull(cross, tasks[0]), 0.5, 1e-12);
  EXPECT_NEAR(TaskRhoFromHull(cross, tasks[5]), 1.0 / 3.0, 1e-12);
}

TEST(SupportFunction, ValuesAndBounds) {
  const WrenchMatrix w = CrossPolytope(2.0);
  Eigen::Matrix<double, 6, Eigen::Dynamic> u(6, 2);
  u.col(0) = Eigen::Matrix<double, 6, 1>::Unit(3);
  u.col(1) = Eigen::Matrix<double, 6, 1>::Constant(1 / std::sqrt(6.0));
  const Eigen::VectorXd h = SupportFunction(w, u);
  EXPECT_DOUBLE_EQ(h(0), 2.0);
  EXPECT_NEAR(h(1), 2.0 / std::sqrt(6.0), 1e-15);
  // epsilon <= h_W(u) for every unit u; union: h_{W1 u W2} = max(h_W1, h_W2).
  std::mt19937_64 rng(47);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const WrenchMatrix w1 = RandomGraspWrenches(4, &rng);
  const WrenchMatrix w2 = RandomGraspWrenches(4, &rng);
  const WrenchMatrix both = UniteWrenches(w1, w2);
  Eigen::Matrix<double, 6, Eigen::Dynamic> dirs(6, 50);
  for (int j = 0; j < 50; ++j) {
    for (int i = 0; i < 6; ++i) dirs(i, j) = gauss(rng);
    dirs.col(j).normalize();
  }
  const double eps = ComputeEpsilon(both).epsilon;
  const Eigen::VectorXd h_both = SupportFunction(both, dirs);
  EXPECT_GE(h_both.minCoeff(), eps);
  EXPECT_EQ(h_both, SupportFunction(w1, dirs).cwiseMax(SupportFunction(w2, dirs)));
}

}  // namespace
}  // namespace cograsp
