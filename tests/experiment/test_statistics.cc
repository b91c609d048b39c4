#include "cograsp/experiment/statistics.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace cograsp {
namespace {

TEST(Statistics, MeanAndStdDevByHand) {
  // 2, 4, 4, 4, 5, 5, 7, 9: mean 5, sum of squares 32, s = sqrt(32 / 7).
  const std::vector<double> x = {2, 4, 4, 4, 5, 5, 7, 9};
  EXPECT_DOUBLE_EQ(Mean(x), 5.0);
  EXPECT_NEAR(SampleStdDev(x), std::sqrt(32.0 / 7.0), 1e-14);
  EXPECT_EQ(Mean({}), 0.0);
  EXPECT_EQ(SampleStdDev({3.0}), 0.0);
}

TEST(Statistics, StudentQuantilesMatchTables) {
  EXPECT_NEAR(StudentTQuantile(0.975, 9), 2.2621571628, 1e-9);
  EXPECT_NEAR(StudentTQuantile(0.975, 1), 12.7062047362, 1e-8);  // tan(pi (0.975 - 1/2))
  EXPECT_NEAR(StudentTQuantile(0.975, 1), std::tan(M_PI * 0.475), 1e-8);
  EXPECT_NEAR(StudentTQuantile(0.95, 2), 2.9199855804, 1e-9);  // 2 / sqrt(... ) closed form below
  // dof 2 has the closed form t = (2p - 1) sqrt(2 / (1 - (2p - 1)^2)).
  const double a = 2 * 0.95 - 1;
  EXPECT_NEAR(StudentTQuantile(0.95, 2), a * std::sqrt(2.0 / (1 - a * a)), 1e-10);
  EXPECT_NEAR(StudentTQuantile(0.975, 30), 2.0422724563, 1e-9);
  EXPECT_NEAR(StudentTQuantile(0.025, 9), -2.2621571628, 1e-9);
  EXPECT_EQ(StudentTQuantile(0.5, 4), 0.0);
  // Large dof tends to the normal quantile 1.959963985.
  EXPECT_NEAR(StudentTQuantile(0.975, 1e7), 1.959963985, 1e-6);
  EXPECT_THROW(StudentTQuantile(1.0, 3), std::invalid_argument);
  EXPECT_THROW(StudentTQuantile(0.9, 0), std::invalid_argument);
}

TEST(Statistics, TCdfIsTheInverse) {
  for (double dof : {1.0, 3.0, 9.0, 50.0}) {
    for (double p : {0.6, 0.9, 0.975, 0.999}) {
      EXPECT_NEAR(StudentTCdf(StudentTQuantile(p, dof), dof), p, 1e-12);
    }
  }
  // dof 1 is Cauchy: F(1) = 3/4.
  EXPECT_NEAR(StudentTCdf(1.0, 1.0), 0.75, 1e-14);
}

TEST(Statistics, IncompleteBetaClosedForms) {
  // I_x(1, 1) = x; I_x(a, 1) = x^a; I_x(1, b) = 1 - (1 - x)^b.
  EXPECT_NEAR(RegularizedIncompleteBeta(1, 1, 0.3), 0.3, 1e-14);
  EXPECT_NEAR(RegularizedIncompleteBeta(2.5, 1, 0.4), std::pow(0.4, 2.5), 1e-14);
  EXPECT_NEAR(RegularizedIncompleteBeta(1, 3, 0.8), 1 - std::pow(0.2, 3), 1e-14);
}

TEST(Statistics, TIntervalByHand) {
  // 1..10: mean 5.5, s = sqrt(82.5 / 9), half width t_{0.975,9} s / sqrt(10).
  std::vector<double> x;
  for (int i = 1; i <= 10; ++i) x.push_back(i);
  const MeanInterval m = TInterval(x);
  EXPECT_EQ(m.n, 10);
  EXPECT_DOUBLE_EQ(m.mean, 5.5);
  EXPECT_NEAR(m.half_width, 2.2621571628 * std::sqrt(82.5 / 9.0) / std::sqrt(10.0), 1e-9);
  EXPECT_EQ(TInterval({4.0}).half_width, 0.0);
  EXPECT_EQ(TInterval({2.0, 2.0, 2.0}).half_width, 0.0);
}

TEST(Statistics, ExactBinomialSignTest) {
  EXPECT_DOUBLE_EQ(BinomialTwoSidedP(10, 9), 0.021484375);  // 2 * 11 / 1024
  EXPECT_DOUBLE_EQ(BinomialTwoSidedP(10, 1), 0.021484375);
  EXPECT_DOUBLE_EQ(BinomialTwoSidedP(4, 0), 0.125);  // the paper's DE vs GO
  EXPECT_DOUBLE_EQ(BinomialTwoSidedP(12, 12), 2.0 / 4096.0);
  EXPECT_DOUBLE_EQ(BinomialTwoSidedP(10, 5), 1.0);
  EXPECT_DOUBLE_EQ(BinomialTwoSidedP(0, 0), 1.0);
  EXPECT_NEAR(BinomialTwoSidedP(20, 5), 2.0 * 21700.0 / 1048576.0, 1e-15);  // sum C(20, 0..5)
  EXPECT_THROW(BinomialTwoSidedP(3, 4), std::invalid_argument);
}

TEST(Statistics, KnownValuesTable) {
  struct Case {
    const char* what;
    double value, expected, tolerance;
  };
  // Expected values: the closed forms of the t distribution for 1, 2, 4 and 9 degrees of
  // freedom; exact sums of binomial coefficients (Python fractions).
  const std::vector<Case> cases = {
      {"t_{0.975,9}", StudentTQuantile(0.975, 9), 2.262157162798205, 1e-12},
      {"t_{0.9,1} = tan(0.4 pi)", StudentTQuantile(0.9, 1), 3.077683537175253, 1e-12},
      {"t_{0.99,2}", StudentTQuantile(0.99, 2), 6.964556734283267, 1e-11},
      {"t_{0.995,4}", StudentTQuantile(0.995, 4), 4.604094871349992, 1e-10},
      {"sign test n=100 k=40", BinomialTwoSidedP(100, 40), 0.056887933640980784, 1e-15},
      {"sign test n=200 k=110", BinomialTwoSidedP(200, 110), 0.17896403953325127, 1e-14},
      {"I_0.5(3, 3)", RegularizedIncompleteBeta(3, 3, 0.5), 0.5, 1e-15},
  };
  for (const Case& c : cases) EXPECT_NEAR(c.value, c.expected, c.tolerance) << c.what;
}

TEST(Statistics, PairedSignTestDropsTies) {
  const std::vector<double> a = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 0.5};
  const std::vector<double> b = {0, 1, 2, 3, 4, 5, 6, 7, 8, 10, 11, 1.0};
  const SignTest s = PairedSignTest(a, b);
  EXPECT_EQ(s.a_better, 9);
  EXPECT_EQ(s.b_better, 1);
  EXPECT_EQ(s.ties, 2);
  EXPECT_DOUBLE_EQ(s.p_value, 0.021484375);
  EXPECT_THROW(PairedSignTest({1.0}, {}), std::invalid_argument);
}

TEST(Statistics, Pearson) {
  EXPECT_NEAR(PearsonCorrelation({1, 2, 3}, {2, 4, 6}), 1.0, 1e-15);
  EXPECT_NEAR(PearsonCorrelation({1, 2, 3}, {3, 2, 1}), -1.0, 1e-15);
  // x = 1,2,3,4; y = 1,3,2,4: sxy = 4, sxx = syy = 5 -> 0.8.
  EXPECT_NEAR(PearsonCorrelation({1, 2, 3, 4}, {1, 3, 2, 4}), 0.8, 1e-15);
  EXPECT_EQ(PearsonCorrelation({1, 1, 1}, {1, 2, 3}), 0.0);
}

// The paper's 12 cases (2 objects x 6 tasks) with 10 repetitions each, A better
// than B in every repetition: the unit decides n and p (issue 11 item 3).
std::vector<CasePairs> TwelveCases(bool box_independent, bool aeroplane_independent) {
  std::vector<CasePairs> cases;
  for (int object = 0; object < 2; ++object) {
    for (int task = 0; task < 6; ++task) {
      CasePairs c;
      c.independent_repetitions = object == 0 ? box_independent : aeroplane_independent;
      for (int r = 0; r < 10; ++r) {
        c.a.push_back(1.0 + 0.01 * r + task);
        c.b.push_back(0.5 + task);
      }
      cases.push_back(c);
    }
  }
  return cases;
}

TEST(Statistics, SignTestCountsIndependentUnitsOnly) {
  struct Case {
    bool box, aeroplane;
    int repetition_units, case_units;
    const char* unit;
    double p;
  };
  const std::vector<Case> cases = {
      // Copies of one scene: only the 12 case means are independent (p = 2^-11).
      {false, false, 0, 12, "12 case means (repetitions copy one scene)", 0.00048828125},
      // Independent scenes: every repetition (p = 2 * 2^-120).
      {true, true, 120, 0, "120 repetitions (independent scenes)", std::ldexp(1.0, -119)},
      {true, false, 60, 6,
       "60 repetitions (independent scenes) + 6 case means (repetitions copy one scene)",
       std::ldexp(1.0, -65)},
  };
  for (const Case& c : cases) {
    const UnitSignTest u = SignTestOverUnits(TwelveCases(c.box, c.aeroplane));
    EXPECT_EQ(u.repetition_units, c.repetition_units) << c.unit;
    EXPECT_EQ(u.case_units, c.case_units) << c.unit;
    EXPECT_EQ(u.unit, c.unit);
    EXPECT_EQ(u.test.a_better, c.repetition_units + c.case_units) << c.unit;
    EXPECT_EQ(u.test.b_better, 0) << c.unit;
    EXPECT_NEAR(u.test.p_value / c.p, 1.0, 1e-9) << c.unit;
  }
  // One run per case (the paper's study): each case is a unit, whatever its kind.
  std::vector<CasePairs> single = TwelveCases(true, false);
  for (CasePairs& c : single) c.a.resize(1), c.b.resize(1);
  const UnitSignTest once = SignTestOverUnits(single);
  EXPECT_EQ(once.single_runs, 12);
  EXPECT_EQ(once.repetition_units + once.case_units, 0);
  EXPECT_EQ(once.unit, "12 cases (one run each)");
  EXPECT_NEAR(once.test.p_value, 0.00048828125, 1e-15);
  // A case whose mean ties is one tie, not ten.
  CasePairs tie{{1.0, 2.0, 3.0}, {3.0, 2.0, 1.0}, false};
  const UnitSignTest t = SignTestOverUnits({tie});
  EXPECT_EQ(t.test.ties, 1);
  EXPECT_EQ(SignTestOverUnits({CasePairs{{1.0, 2.0, 3.0}, {3.0, 2.0, 1.0}, true}}).test.ties, 1);
  EXPECT_EQ(SignTestOverUnits({}).unit, "no units");
  EXPECT_THROW(SignTestOverUnits({CasePairs{{1.0}, {}, true}}), std::invalid_argument);
}

TEST(Statistics, IntervalOverUnitsHasNoWidthForCopies) {
  const std::vector<double> x = {1.0, 2.0, 3.0, 4.0};
  const MeanInterval copies = IntervalOverUnits(x, false);
  EXPECT_EQ(copies.n, 1);
  EXPECT_DOUBLE_EQ(copies.mean, 2.5);
  EXPECT_EQ(copies.half_width, 0.0);
  const MeanInterval independent = IntervalOverUnits(x, true);
  EXPECT_EQ(independent.n, 4);
  EXPECT_DOUBLE_EQ(independent.mean, 2.5);
  // t_{0.975, 3} s / sqrt(4), s = sqrt(5 / 3).
  EXPECT_NEAR(independent.half_width, 3.1824463053 * std::sqrt(5.0 / 3.0) / 2.0, 1e-9);
  EXPECT_EQ(IntervalOverUnits({}, false).n, 0);
}

}  // namespace
}  // namespace cograsp
