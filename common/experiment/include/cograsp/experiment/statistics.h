#pragma once
/// @file Statistics of experiments: means, Student-t confidence intervals,
/// exact binomial sign tests and correlations. The distributions (incomplete beta,
/// Student's t, the binomial tail for n > 62) come from Boost.Math.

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

/// Pearson correlation; 0 when either sample is constant or n < 2.
/// @throws std::invalid_argument when the sizes differ.
double PearsonCorrelation(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace cograsp
