#include "cograsp/experiment/statistics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <boost/math/special_functions/beta.hpp>

namespace cograsp {

double Mean(const std::vector<double>& x) {
  if (x.empty()) return 0.0;
  double sum = 0.0;
  for (double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

double SampleStdDev(const std::vector<double>& x) {
  if (x.size() < 2) return 0.0;
  const double m = Mean(x);
  double ss = 0.0;
  for (double v : x) ss += (v - m) * (v - m);
  return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

double RegularizedIncompleteBeta(double a, double b, double x) {
  if (!(a > 0.0) || !(b > 0.0) || !(x >= 0.0) || !(x <= 1.0)) {
    throw std::invalid_argument("RegularizedIncompleteBeta: need a, b > 0 and x in [0, 1]");
  }
  return boost::math::ibeta(a, b, x);
}

double StudentTCdf(double t, double dof) {
  if (!(dof > 0.0)) throw std::invalid_argument("StudentTCdf: dof must be > 0");
  return boost::math::cdf(boost::math::students_t(dof), t);
}

double StudentTQuantile(double p, double dof) {
  if (!(p > 0.0 && p < 1.0) || !(dof > 0.0)) {
    throw std::invalid_argument("StudentTQuantile: need 0 < p < 1 and dof > 0");
  }
  return boost::math::quantile(boost::math::students_t(dof), p);
}

MeanInterval TInterval(const std::vector<double>& x, double level) {
  MeanInterval r;
  r.n = static_cast<int>(x.size());
  r.mean = Mean(x);
  if (r.n < 2) return r;
  const double t = StudentTQuantile(0.5 * (1.0 + level), r.n - 1.0);
  r.half_width = t * SampleStdDev(x) / std::sqrt(static_cast<double>(r.n));
  return r;
}

double BinomialTwoSidedP(int n, int k) {
  if (n < 0 || k < 0 || k > n) throw std::invalid_argument("BinomialTwoSidedP: need 0 <= k <= n");
  if (n == 0) return 1.0;
  const int tail = std::min(k, n - k);
  if (n <= 62) {
    // Exact: sum_i C(n, i) in integers (C(62, 31) < 2^63), one rounding at the end.
    unsigned long long c = 1, sum = 0;
    for (int i = 0; i <= tail; ++i) {
      sum += c;
      c = c * static_cast<unsigned long long>(n - i) / static_cast<unsigned long long>(i + 1);
    }
    return std::min(1.0, std::ldexp(static_cast<double>(sum), 1 - n));
  }
  // P(X <= tail) for X ~ Binomial(n, 1/2).
  const boost::math::binomial fair(n, 0.5);
  return std::min(1.0, 2.0 * boost::math::cdf(fair, tail));
}

SignTest PairedSignTest(const std::vector<double>& a, const std::vector<double>& b,
                        double tolerance) {
  if (a.size() != b.size()) throw std::invalid_argument("PairedSignTest: sizes differ");
  SignTest r;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double scale = std::max({1.0, std::fabs(a[i]), std::fabs(b[i])});
    if (std::fabs(a[i] - b[i]) <= tolerance * scale) {
      ++r.ties;
    } else if (a[i] > b[i]) {
      ++r.a_better;
    } else {
      ++r.b_better;
    }
  }
  r.p_value = BinomialTwoSidedP(r.a_better + r.b_better, r.a_better);
  return r;
}

UnitSignTest SignTestOverUnits(const std::vector<CasePairs>& cases, double tolerance) {
  UnitSignTest r;
  std::vector<double> a, b;
  for (const CasePairs& c : cases) {
    if (c.a.size() != c.b.size()) throw std::invalid_argument("SignTestOverUnits: sizes differ");
    if (c.a.empty()) continue;
    if (c.a.size() == 1) {
      a.push_back(c.a[0]);
      b.push_back(c.b[0]);
      ++r.single_runs;
    } else if (c.independent_repetitions) {
      a.insert(a.end(), c.a.begin(), c.a.end());
      b.insert(b.end(), c.b.begin(), c.b.end());
      r.repetition_units += static_cast<int>(c.a.size());
    } else {
      a.push_back(Mean(c.a));
      b.push_back(Mean(c.b));
      ++r.case_units;
    }
  }
  r.test = PairedSignTest(a, b, tolerance);
  if (r.repetition_units > 0) {
    r.unit = std::to_string(r.repetition_units) + " repetitions (independent scenes)";
  }
  if (r.case_units > 0) {
    if (!r.unit.empty()) r.unit += " + ";
    r.unit += std::to_string(r.case_units) + " case means (repetitions copy one scene)";
  }
  if (r.single_runs > 0) {
    if (!r.unit.empty()) r.unit += " + ";
    r.unit += std::to_string(r.single_runs) + " cases (one run each)";
  }
  if (r.unit.empty()) r.unit = "no units";
  return r;
}

MeanInterval IntervalOverUnits(const std::vector<double>& repetitions, bool independent,
                               double level) {
  if (independent) return TInterval(repetitions, level);
  MeanInterval m;
  if (repetitions.empty()) return m;
  m.mean = Mean(repetitions);
  m.n = 1;
  return m;
}

double PearsonCorrelation(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("PearsonCorrelation: sizes differ");
  if (x.size() < 2) return 0.0;
  const double mx = Mean(x), my = Mean(y);
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (sxx <= 0.0 || syy <= 0.0) return 0.0;
  return sxy / std::sqrt(sxx * syy);
}

}  // namespace cograsp
