// DA / DE expectations over later agents (DESIGN §6).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

#include "cograsp/planning/strategy.h"
#include "pruning.h"

namespace cograsp {
namespace {

// Weight of rank k (0-based) under the geometric model: P_S (1-P_S)^k.
std::vector<double> GeometricWeights(int n, double ps) {
  std::vector<double> w(static_cast<std::size_t>(n));
  double p = ps;
  for (int k = 0; k < n; ++k, p *= (1.0 - ps)) w[static_cast<std::size_t>(k)] = p;
  return w;
}

// Expected (rho, signed) of one row under @p model; infeasible entries count 0.
struct RowValue {
  double rho = 0.0;
  double signed_quality = 0.0;
};

RowValue ExpectRow(const std::vector<JointQuality>& row, const ExpectationOptions& options) {
  RowValue v;
  if (row.empty()) return v;
  auto signed_part = [](const JointQuality& q) {
    return q.status == JointStatus::kCollision ? 0.0 : q.signed_quality;
  };
  if (options.model == FutureModel::kUniform) {
    for (const JointQuality& q : row) {
      v.rho += q.rho;
      v.signed_quality += signed_part(q);
    }
    v.rho /= static_cast<double>(row.size());
    v.signed_quality /= static_cast<double>(row.size());
    return v;
  }
  std::vector<JointQuality> sorted = row;
  std::stable_sort(sorted.begin(), sorted.end(), RanksAbove);
  const std::vector<double> w =
      GeometricWeights(static_cast<int>(sorted.size()), options.success_probability);
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    v.rho += w[k] * sorted[k].rho;
    v.signed_quality += w[k] * signed_part(sorted[k]);
  }
  return v;
}

// Upper bound of ExpectRow's rho from per-entry bounds (clamped at 0).
double BoundRow(std::vector<double> bounds, const ExpectationOptions& options) {
  for (double& b : bounds) b = std::max(0.0, b);
  if (bounds.empty()) return 0.0;
  if (options.model == FutureModel::kUniform) {
    return std::accumulate(bounds.begin(), bounds.end(), 0.0) /
           static_cast<double>(bounds.size());
  }
  return ExpectedGeometric(std::move(bounds), options.success_probability);
}

// Keeps the row with the best (rho, signed), lower index on ties.
struct BestRow {
  int index = -1;
  RowValue value;
  void Offer(int i, const RowValue& v) {
    const bool better = index < 0 || v.rho > value.rho ||
                        (v.rho == value.rho && v.signed_quality > value.signed_quality) ||
                        (v.rho == value.rho && v.signed_quality == value.signed_quality &&
                         i < index);
    if (better) {
      index = i;
      value = v;
    }
  }
};

// Exact expectation with one later agent: rows in bound order, pruned.
ExpectationChoice ExactOneLater(const JointQualityOracle& oracle,
                                const ExpectationOptions& options) {
  const int n0 = oracle.SlotSize(0);
  const int n1 = oracle.SlotSize(1);
  std::vector<std::pair<double, int>> order;
  for (int i = 0; i < n0; ++i) {
    double bound = std::numeric_limits<double>::infinity();
    if (options.search.prune) {
      std::vector<double> b(static_cast<std::size_t>(n1));
      for (int j = 0; j < n1; ++j) b[static_cast<std::size_t>(j)] = oracle.UpperBound({i, j});
      bound = BoundRow(std::move(b), options);
    }
    order.emplace_back(bound, i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  BestRow best;
  ExpectationChoice choice;
  for (const auto& [bound, i] : order) {
    if (options.search.prune && best.index >= 0 && CannotReachScore(bound, best.value.rho)) break;
    std::vector<Tuple> row;
    for (int j = 0; j < n1; ++j) row.push_back({i, j});
    const std::vector<JointQuality> values = oracle.EvaluateBatch(row);
    choice.evaluations += n1;
    best.Offer(i, ExpectRow(values, options));
  }
  choice.index = best.index;
  choice.expected_quality = best.value.rho;
  return choice;
}

// Draws a rank k >= 0 with P(k) = P_S (1-P_S)^k (k may exceed any N: failure).
int DrawGeometricRank(double ps, std::mt19937_64* rng) {
  if (ps >= 1.0) return 0;
  std::geometric_distribution<int> rank(ps);
  return rank(*rng);
}

// One rollout's draws: uniform indices (DA) or geometric ranks (DE) per later agent.
std::vector<std::vector<int>> DrawRollouts(const ExpectationOptions& options, int later, int n) {
  std::mt19937_64 rng(options.seed);
  std::uniform_int_distribution<int> uniform(0, n - 1);
  std::vector<std::vector<int>> draws(static_cast<std::size_t>(options.monte_carlo_samples));
  for (auto& d : draws) {
    for (int l = 0; l < later; ++l) {
      d.push_back(options.model == FutureModel::kUniform
                      ? uniform(rng)
                      : DrawGeometricRank(options.success_probability, &rng));
    }
  }
  return draws;
}

// The rank-th best completion of @p prefix by one more own hypothesis, or
// nullopt-like (index -1) when rank >= N. Evaluates in bound order only as far
// as needed to know the rank-th best exactly.
std::pair<int, JointQuality> RankedCompletion(const JointQualityOracle& oracle,
                                              const Tuple& prefix, int rank,
                                              const SearchOptions& search, long* evaluations) {
  const int n = oracle.SlotSize(static_cast<int>(prefix.size()));
  if (rank >= n) return {-1, JointQuality{}};
  std::vector<std::pair<double, int>> order;
  for (int j = 0; j < n; ++j) {
    Tuple t = prefix;
    t.push_back(j);
    order.emplace_back(search.prune ? oracle.UpperBound(t)
                                    : std::numeric_limits<double>::infinity(), j);
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::pair<JointQuality, int>> known;
  auto ranked_before = [](const std::pair<JointQuality, int>& a,
                          const std::pair<JointQuality, int>& b) {
    if (RanksAbove(a.first, b.first)) return true;
    if (RanksAbove(b.first, a.first)) return false;
    return a.second < b.second;
  };
  std::size_t next = 0;
  while (next < order.size()) {
    if (static_cast<int>(known.size()) > rank) {
      std::sort(known.begin(), known.end(), ranked_before);
      // Everything unevaluated has rho <= order[next].first < the rank-th best.
      if (CannotReach(order[next].first, known[static_cast<std::size_t>(rank)].first)) break;
    }
    std::vector<Tuple> batch;
    std::vector<int> ids;
    while (next < order.size() && batch.size() < static_cast<std::size_t>(search.batch)) {
      Tuple t = prefix;
      t.push_back(order[next].second);
      batch.push_back(std::move(t));
      ids.push_back(order[next].second);
      ++next;
    }
    const std::vector<JointQuality> values = oracle.EvaluateBatch(batch);
    *evaluations += static_cast<long>(batch.size());
    for (std::size_t k = 0; k < values.size(); ++k) known.emplace_back(values[k], ids[k]);
  }
  std::sort(known.begin(), known.end(), ranked_before);
  return {known[static_cast<std::size_t>(rank)].second,
          known[static_cast<std::size_t>(rank)].first};
}

// Monte Carlo expectation when two or more agents remain.
ExpectationChoice MonteCarlo(const JointQualityOracle& oracle, int later,
                             const ExpectationOptions& options) {
  const int n = oracle.SlotSize(0);
  const auto draws = DrawRollouts(options, later, oracle.SlotSize(1));
  ExpectationChoice choice;
  choice.exact = false;
  choice.samples = options.monte_carlo_samples;
  BestRow best;
  for (int i = 0; i < n; ++i) {
    RowValue sum;
    if (options.model == FutureModel::kUniform) {
      std::vector<Tuple> tuples;
      for (const auto& d : draws) {
        Tuple t{i};
        t.insert(t.end(), d.begin(), d.end());
        tuples.push_back(std::move(t));
      }
      const auto values = oracle.EvaluateBatch(tuples);
      choice.evaluations += static_cast<long>(tuples.size());
      for (const JointQuality& q : values) {
        sum.rho += q.rho;
        sum.signed_quality += q.status == JointStatus::kCollision ? 0.0 : q.signed_quality;
      }
    } else {
      for (const auto& d : draws) {
        Tuple prefix{i};
        JointQuality last;
        bool failed = false;
        for (int rank : d) {
          auto [j, q] = RankedCompletion(oracle, prefix, rank, options.search, &choice.evaluations);
          if (j < 0) {
            failed = true;
            break;
          }
          prefix.push_back(j);
          last = q;
        }
        if (failed) continue;  // no later hypothesis worked: quality 0.
        sum.rho += last.rho;
        sum.signed_quality += last.status == JointStatus::kCollision ? 0.0 : last.signed_quality;
      }
    }
    const double s = static_cast<double>(draws.size());
    best.Offer(i, {sum.rho / s, sum.signed_quality / s});
  }
  choice.index = best.index;
  choice.expected_quality = best.value.rho;
  const double rho_max = std::max(0.0, oracle.UpperBoundOfCompletions({}, later + 1));
  choice.error_bound = std::isfinite(rho_max)
                           ? rho_max * std::sqrt(std::log(2.0 / kMonteCarloDelta) /
                                                 (2.0 * static_cast<double>(draws.size())))
                           : std::numeric_limits<double>::infinity();
  return choice;
}

}  // namespace

double ExpectedUniform(const std::vector<JointQuality>& row) {
  ExpectationOptions options;
  options.model = FutureModel::kUniform;
  return ExpectRow(row, options).rho;
}

double ExpectedGeometric(std::vector<double> row_rho, double success_probability) {
  std::sort(row_rho.begin(), row_rho.end(), std::greater<double>());
  const std::vector<double> w =
      GeometricWeights(static_cast<int>(row_rho.size()), success_probability);
  double sum = 0.0;
  for (std::size_t k = 0; k < row_rho.size(); ++k) sum += w[k] * row_rho[k];
  return sum;
}

ExpectationChoice ChooseByExpectation(const JointQualityOracle& oracle, int later_agents,
                                      const ExpectationOptions& options) {
  if (later_agents < 1) throw std::invalid_argument("ChooseByExpectation: no later agent");
  if (!(options.success_probability > 0.0 && options.success_probability <= 1.0)) {
    throw std::invalid_argument("ChooseByExpectation: P_S outside (0, 1]");
  }
  if (oracle.SlotSize(0) < 1) throw std::invalid_argument("ChooseByExpectation: no hypothesis");
  if (later_agents == 1) return ExactOneLater(oracle, options);
  if (options.monte_carlo_samples < 1) {
    throw std::invalid_argument("ChooseByExpectation: monte_carlo_samples < 1");
  }
  return MonteCarlo(oracle, later_agents, options);
}

}  // namespace cograsp
