#include "cograsp/quality/report.h"

#include <random>

#include <gtest/gtest.h>

#include "quality_test_util.h"

namespace cograsp {
// This file's own namespace: the suite compiles the quality unit tests as one unity
// build (cmake/CograspHelpers.cmake), where file-local names must not clash.
namespace report_test {
namespace {

TaskLibrary Standard() {
  return LoadTaskLibrary(std::string(COGRASP_SOURCE_DIR) + "/config/tasks.yaml");
}

TEST(EvaluateGrasp, ClosureMatchesTheSingleFunctions) {
  std::mt19937_64 rng(61);
  const TaskLibrary tasks = Standard();
  const std::vector<Task> requested = {tasks[4], tasks[0]};
  int closures = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const WrenchMatrix w = test::RandomGraspWrenches(4 + trial, &rng);
    const QualityReport report = EvaluateGrasp(w, requested);
    const EpsilonResult eps = ComputeEpsilon(w);
    EXPECT_EQ(report.epsilon.force_closure, eps.force_closure);
    EXPECT_EQ(report.epsilon.epsilon, eps.epsilon);
    ASSERT_EQ(report.tasks.size(), 2u);
    EXPECT_EQ(report.tasks[0].first, "T5");
    EXPECT_EQ(report.tasks[1].first, "T1");
    for (std::size_t t = 0; t < 2; ++t) {
      const TaskQuality& q = report.tasks[t].second;
      if (eps.force_closure) {
        ++closures;
        EXPECT_NEAR(q.rho, TaskRhoLp(w, requested[t]), 1e-12);
        EXPECT_GT(q.rho, 0.0);
        EXPECT_EQ(q.signed_quality, q.rho);
      } else {
        EXPECT_EQ(q.rho, 0.0);
        EXPECT_NEAR(q.signed_quality, -TaskDistancePlus(w, requested[t]), 1e-15);
      }
    }
  }
  EXPECT_GT(closures, 0);
}

TEST(EvaluateGrasp, NonClosureIsZeroWithNegativeSigned) {
  // One contact on the top of a box, and its wrenches only.
  Contact c;
  c.position = Eigen::Vector3d(0, 0.05, 0);
  c.normal = -Eigen::Vector3d::UnitY();
  const WrenchMatrix w = PrimitiveWrenches(c, WrenchFrame{});
  const QualityReport report = EvaluateGrasp(w, Standard());
  EXPECT_FALSE(report.epsilon.force_closure);
  EXPECT_EQ(report.epsilon.epsilon, 0.0);
  for (const auto& [name, q] : report.tasks) {
    EXPECT_EQ(q.rho, 0.0) << name;
    EXPECT_LT(q.signed_quality, 0.0) << name;
    EXPECT_NEAR(-q.signed_quality, test::ClpDistancePlus(w, FindTask(Standard(), name)), 1e-9);
  }
}

TEST(ToJson, Layout) {
  QualityReport report;
  report.epsilon.force_closure = true;
  report.epsilon.epsilon = 0.125;
  report.tasks.push_back({"T2", TaskQuality{0.25, 0.25}});
  report.tasks.push_back({"lift", TaskQuality{0.0, -0.5}});
  const nlohmann::json json = ToJson(report);
  EXPECT_EQ(json, nlohmann::json::parse(R"({"force_closure": true, "epsilon": 0.125,
      "tasks": {"T2": {"rho": 0.25, "signed": 0.25}, "lift": {"rho": 0.0, "signed": -0.5}}})"));
}

}  // namespace
}  // namespace report_test
}  // namespace cograsp
