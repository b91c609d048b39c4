#include "dense_simplex.h"

#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "quality_test_util.h"

namespace cograsp {
namespace internal {
namespace {

using test::ClpSolveEquality;

TEST(DenseSimplex, RandomFeasibleLpsMatchClp) {
  std::mt19937_64 rng(51);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.1, 2.0);
  for (int trial = 0; trial < 40; ++trial) {
    const int m = 2 + trial % 6;
    const int n = m + 3 + trial;
    Eigen::MatrixXd A(m, n);
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < n; ++j) A(i, j) = gauss(rng);
    }
    Eigen::VectorXd x0(n), c(n);
    for (int j = 0; j < n; ++j) {
      x0(j) = j % 3 == 0 ? uniform(rng) : 0.0;  // sparse: degenerate vertices
      c(j) = uniform(rng);
    }
    const Eigen::VectorXd b = A * x0;
    DenseSimplex simplex(A, c);
    ASSERT_EQ(simplex.Solve(b), SimplexStatus::kOptimal) << trial;
    double expected = 0.0;
    ASSERT_TRUE(ClpSolveEquality(A, b, c, &expected));
    EXPECT_NEAR(simplex.objective(), expected, 1e-9 * (1 + std::abs(expected))) << trial;
    const Eigen::VectorXd x = simplex.solution();
    EXPECT_GE(x.minCoeff(), 0.0);
    EXPECT_LT((A * x - b).norm(), 1e-9 * (1 + b.norm()));
    EXPECT_NEAR(c.dot(x), simplex.objective(), 1e-12 * (1 + std::abs(expected)));
  }
}

TEST(DenseSimplex, WarmStartedSequenceMatchesClp) {
  // Same A and c, many right-hand sides (the pattern of the rho LPs), some infeasible.
  std::mt19937_64 rng(53);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const int m = 6;
  const int n = 40;
  Eigen::MatrixXd A(m, n);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j) A(i, j) = gauss(rng) + (i == 0 ? 1.5 : 0.0);  // row 0 mostly > 0
  }
  const Eigen::VectorXd c = Eigen::VectorXd::Ones(n);
  DenseSimplex simplex(A, c);
  int infeasible = 0;
  for (int k = 0; k < 60; ++k) {
    Eigen::VectorXd b(m);
    for (int i = 0; i < m; ++i) b(i) = gauss(rng);
    double expected = 0.0;
    bool clp_infeasible = false;
    const bool clp_optimal = ClpSolveEquality(A, b, c, &expected, &clp_infeasible);
    const SimplexStatus status = simplex.Solve(b);
    if (clp_optimal) {
      ASSERT_EQ(status, SimplexStatus::kOptimal) << k;
      EXPECT_NEAR(simplex.objective(), expected, 1e-9 * (1 + expected)) << k;
    } else {
      ASSERT_TRUE(clp_infeasible);
      EXPECT_EQ(status, SimplexStatus::kInfeasible) << k;
      ++infeasible;
    }
  }
  EXPECT_GT(infeasible, 0);
  EXPECT_LT(infeasible, 60);
}

TEST(DenseSimplex, SuggestedBasisOfARelatedLpMatchesClp) {
  // A second LP whose last columns differ from the first's (the pattern of pairs sharing
  // one hand): it starts from the first LP's optimal basis. Also bases that are invalid
  // (repeated or out-of-range columns, singular) fall back to the cold start.
  std::mt19937_64 rng(57);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const int m = 6;
  const int n = 48;
  int from_suggestion = 0;
  for (int trial = 0; trial < 30; ++trial) {
    Eigen::MatrixXd A(m, n);
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < n; ++j) A(i, j) = gauss(rng) + (i == 0 ? 0.5 : 0.0);
    }
    const Eigen::VectorXd c = Eigen::VectorXd::Ones(n);
    Eigen::VectorXd b(m);
    for (int i = 0; i < m; ++i) b(i) = gauss(rng) + (i == 0 ? 2.0 : 0.0);
    DenseSimplex first(A, c);
    if (first.Solve(b) != SimplexStatus::kOptimal || !first.has_basis()) continue;
    std::vector<int> basis = first.basis();
    Eigen::MatrixXd A2 = A;
    for (int i = 0; i < m; ++i) {
      for (int j = n / 2; j < n; ++j) A2(i, j) = gauss(rng) + (i == 0 ? 0.5 : 0.0);
    }
    std::vector<std::vector<int>> suggestions = {basis};
    std::vector<int> repeated = basis;
    repeated[1] = repeated[0];
    std::vector<int> out_of_range = basis;
    out_of_range[0] = n;
    suggestions.push_back(repeated);
    suggestions.push_back(out_of_range);
    suggestions.push_back({0, 1, 2});
    double expected = 0.0;
    bool clp_infeasible = false;
    const bool clp_optimal = ClpSolveEquality(A2, b, c, &expected, &clp_infeasible);
    for (const std::vector<int>& suggestion : suggestions) {
      DenseSimplex second(A2, c);
      second.SuggestBasis(suggestion);
      const SimplexStatus status = second.Solve(b);
      if (clp_optimal) {
        ASSERT_EQ(status, SimplexStatus::kOptimal) << trial;
        EXPECT_NEAR(second.objective(), expected, 1e-9 * (1 + std::abs(expected))) << trial;
        // The warm sequence goes on from the result.
        const Eigen::VectorXd b2 = b + 0.1 * Eigen::VectorXd::Unit(m, trial % m);
        double expected2 = 0.0;
        if (ClpSolveEquality(A2, b2, c, &expected2)) {
          ASSERT_EQ(second.Solve(b2), SimplexStatus::kOptimal);
          EXPECT_NEAR(second.objective(), expected2, 1e-9 * (1 + std::abs(expected2)));
        }
      } else {
        ASSERT_TRUE(clp_infeasible);
        EXPECT_EQ(status, SimplexStatus::kInfeasible) << trial;
      }
    }
    from_suggestion += clp_optimal;
  }
  EXPECT_GT(from_suggestion, 10);
}

// An object Reset to another LP (other size, after warm solves of the first) solves it as a
// new object does: the same status, objective and pivots, for warm solves after it too.
TEST(DenseSimplex, ResetEqualsANewObject) {
  std::mt19937_64 rng(71);
  const WrenchMatrix first = test::RandomGraspWrenches(9, &rng);
  const WrenchMatrix second = test::RandomGraspWrenches(14, &rng);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Eigen::VectorXd> rhs;
  for (int k = 0; k < 6; ++k) {
    Eigen::VectorXd b(6);
    for (int i = 0; i < 6; ++i) b(i) = gauss(rng);
    rhs.push_back(b);
  }
  DenseSimplex reused(first, Eigen::VectorXd::Ones(first.cols()));
  for (const Eigen::VectorXd& b : rhs) reused.Solve(b);
  reused.Reset(second, Eigen::VectorXd::Ones(second.cols()));
  EXPECT_FALSE(reused.has_basis());
  EXPECT_EQ(reused.pivots(), 0);
  DenseSimplex fresh(second, Eigen::VectorXd::Ones(second.cols()));
  for (const Eigen::VectorXd& b : rhs) {
    const SimplexStatus status = fresh.Solve(b);
    EXPECT_EQ(reused.Solve(b), status);
    if (status == SimplexStatus::kOptimal) {
      EXPECT_EQ(reused.objective(), fresh.objective());
    }
    EXPECT_EQ(reused.pivots(), fresh.pivots());
  }
}

// The primal pricing rule, against a plain scan: Dantzig takes the first column with the
// least reduced cost below -tol, Bland the first below -tol; none (-1) if all are above.
// Ties, NaNs and lengths that are not a multiple of four included.
TEST(DenseSimplex, PrimalEnterIsTheFirstLeastReducedCost) {
  std::mt19937_64 rng(77);
  std::uniform_int_distribution<int> pick(0, 5);
  const double tol = 1e-9;
  const double values[6] = {-2.0, -1.0, -1e-10, 0.0, 3.0, std::numeric_limits<double>::quiet_NaN()};
  int dantzig_found = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const int n = 1 + trial % 23;
    std::vector<double> d(n);
    for (double& value : d) value = values[pick(rng)];
    int expected = -1;
    int expected_bland = -1;
    double best = -tol;
    for (int j = 0; j < n; ++j) {
      if (d[j] < -tol && expected_bland < 0) expected_bland = j;
      if (d[j] < best) {
        best = d[j];
        expected = j;
      }
    }
    ASSERT_EQ(PrimalEnter(d.data(), n, tol, false), expected) << "trial " << trial;
    ASSERT_EQ(PrimalEnter(d.data(), n, tol, true), expected_bland) << "trial " << trial;
    if (expected >= 0 && expected != expected_bland) ++dantzig_found;
  }
  EXPECT_GT(dantzig_found, 100);  // the two rules differ often enough to be told apart
}

TEST(DenseSimplex, BealeCyclingExample) {
  // Beale's example (cycles under textbook Dantzig pricing from the slack basis).
  Eigen::MatrixXd A(3, 7);
  A << 1, 0, 0, 0.25, -8, -1, 9, 0, 1, 0, 0.5, -12, -0.5, 3, 0, 0, 1, 0, 0, 1, 0;
  Eigen::VectorXd b(3);
  b << 0, 0, 1;
  Eigen::VectorXd c(7);
  c << 0, 0, 0, -0.75, 20, -0.5, 6;
  DenseSimplex simplex(A, c);
  ASSERT_EQ(simplex.Solve(b), SimplexStatus::kOptimal);
  double expected = 0.0;
  ASSERT_TRUE(ClpSolveEquality(A, b, c, &expected));
  EXPECT_NEAR(simplex.objective(), expected, 1e-12);
  EXPECT_NEAR(expected, -1.25, 1e-12);
}

TEST(DenseSimplex, InfeasibleUnboundedAndRedundantRows) {
  Eigen::MatrixXd A(2, 3);
  A << 1, 1, 1, 1, 1, 1;  // redundant rows
  Eigen::VectorXd c(3);
  c << 1, 2, 3;
  DenseSimplex consistent(A, c);
  ASSERT_EQ(consistent.Solve(Eigen::Vector2d(2, 2)), SimplexStatus::kOptimal);
  EXPECT_NEAR(consistent.objective(), 2.0, 1e-12);
  DenseSimplex inconsistent(A, c);
  EXPECT_EQ(inconsistent.Solve(Eigen::Vector2d(1, 2)), SimplexStatus::kInfeasible);
  DenseSimplex negative(A, c);
  EXPECT_EQ(negative.Solve(Eigen::Vector2d(-1, -1)), SimplexStatus::kInfeasible);
  Eigen::MatrixXd B(1, 2);
  B << 1, -1;
  DenseSimplex unbounded(B, Eigen::Vector2d(0, -1));
  EXPECT_EQ(unbounded.Solve(Eigen::VectorXd::Ones(1)), SimplexStatus::kUnbounded);
}

}  // namespace
}  // namespace internal
}  // namespace cograsp
