#pragma once
/// @file Statistics of experiments: means, Student-t confidence intervals,
/// exact binomial sign tests and correlations. The distributions (incomplete beta,
/// Student's t, the binomial tail for n > 62) come from Boost.Math.

#include <string>
#include <vector>

namespace cograsp {

/// Arithmetic mean; 0 for an empty sample.
double Mean(const std::vector<double>& x);

/// Sample standard deviation (n - 1 in the denominator); 0 when n < 2.
double SampleStdDev(const std::vector<double>& x);

/// Regularised incomplete beta function I_x(a, b), a, b > 0, x in [0, 1].
double RegularizedIncompleteBeta(double a, double b, double x);

/// Cumulative distribution function of Student's t with @p dof degrees of freedom.
double StudentTCdf(double t, double dof);

/// The @p p quantile (0 < p < 1) of Student's t with @p dof > 0 degrees of
/// freedom, e.g. StudentTQuantile(0.975, 9) = 2.2621571628 (to 1e-9).
double StudentTQuantile(double p, double dof);

/// A mean with a two-sided confidence interval mean ± half_width.
struct MeanInterval {
  double mean = 0.0;        ///< sample mean.
  double half_width = 0.0;  ///< t_{(1+level)/2, n-1} s / sqrt(n); 0 when n < 2.
  int n = 0;                ///< sample size.
};

/// Mean and t-based interval at @p level (default 95 %).
MeanInterval TInterval(const std::vector<double>& x, double level = 0.95);

/// Two-sided exact binomial test of k successes in n trials at p = 1/2:
/// min(1, 2 P(X <= min(k, n - k))). 1 when n = 0.
double BinomialTwoSidedP(int n, int k);

/// Outcome of a paired sign test of a against b.
struct SignTest {
  int a_better = 0;   ///< pairs with a > b.
  int b_better = 0;   ///< pairs with a < b.
  int ties = 0;       ///< pairs equal within the tolerance (dropped).
  double p_value = 1.0;  ///< two-sided exact binomial p over the untied pairs.
};

/// Paired sign test; a pair ties when |a - b| <= tolerance * max(1, |a|, |b|).
/// @throws std::invalid_argument when the sizes differ.
SignTest PairedSignTest(const std::vector<double>& a, const std::vector<double>& b,
                        double tolerance = 1e-9);

/// Paired values of one case (object, task) over its repetitions.
struct CasePairs {
  std::vector<double> a;  ///< per repetition.
  std::vector<double> b;  ///< per repetition, same length.
  /// True when the repetitions are independent scenes (issue 11 item 3); false when
  /// they are copies of one scene (only the observation noise differs).
  bool independent_repetitions = false;
};

/// A sign test over independent units, and what those units are.
struct UnitSignTest {
  SignTest test;             ///< over the units.
  int repetition_units = 0;  ///< repetitions of cases whose repetitions are independent.
  int case_units = 0;        ///< case means of cases whose repetitions are copies.
  int single_runs = 0;       ///< cases run once (their one run is the unit).
  /// E.g. "120 repetitions (independent scenes)", "12 case means (repetitions
  /// copy one scene)", "12 cases (one run each)", or several joined by " + ".
  std::string unit;
};

/// Paired sign test over the independent units of @p cases: each repetition of a
/// case with independent repetitions is a unit; a case whose repetitions are copies
/// is one unit, its mean; a case run once is one unit whatever its kind. @throws std::invalid_argument when a case's sizes differ.
UnitSignTest SignTestOverUnits(const std::vector<CasePairs>& cases, double tolerance = 1e-9);

/// Mean and interval of one case's repetitions over its independent units: the
/// TInterval when they are independent, else one unit (the mean, n = 1, no interval).
MeanInterval IntervalOverUnits(const std::vector<double>& repetitions, bool independent,
                               double level = 0.95);

/// Pearson correlation; 0 when either sample is constant or n < 2.
/// @throws std::invalid_argument when the sizes differ.
double PearsonCorrelation(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace cograsp
