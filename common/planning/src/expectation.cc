// DA / DE expectations over later agents (DESIGN §6).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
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
    return std::accumulate(bounds.begin(), bounds.end(), 0.0) / static_cast<double>(bounds.size());
  }
  return ExpectedGeometric(std::move(bounds), options.success_probability);
}

// Keeps the row with the best (rho, signed), lower index on ties.
struct BestRow {
  int index = -1;
  RowValue value;
  void Offer(int i, const RowValue& v) {
    const bool better =
        index < 0 || v.rho > value.rho ||
        (v.rho == value.rho && v.signed_quality > value.signed_quality) ||
        (v.rho == value.rho && v.signed_quality == value.signed_quality && i < index);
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

// The order of a ranking: RanksAbove, then the lower index.
bool RankedBefore(const std::pair<JointQuality, int>& a, const std::pair<JointQuality, int>& b) {
  if (RanksAbove(a.first, b.first)) return true;
  if (RanksAbove(b.first, a.first)) return false;
  return a.second < b.second;
}

// The completions of one prefix by one more own hypothesis, ranked lazily: At(rank)
// is the rank-th best of all of them (RankedBefore), exactly, from as few
// evaluations as the bounds allow. A completion whose pair with a prefix entry the
// oracle reports incompatible is a collision, known without evaluation. The others
// are taken in decreasing order of their bounds, starting from the oracle's table
// bounds (UpperBoundsOfNext), until every unevaluated one is bounded below the
// rank-th best known: the first of them whose bound is still only the table's gets,
// with the next ones (kTightenBatch in all, in parallel), the oracle's vertex bound
// (VertexUpperBounds: one LP of Q's vertices, near the value, for a fraction of an
// evaluation) and is put back in order; the first that holds a vertex bound is
// evaluated, with the next ones that hold one (kRankingBatch in all). Every rollout
// through the same prefix asks the same object, so each completion is bounded and
// evaluated at most once per decision. Which completions are bounded or evaluated
// depends only on values and bounds, never on timing, so the rankings (and the
// evaluation counts) are the same for every thread count. (Refined bounds,
// TighterUpperBounds, are not used here: on the team benchmark they cost as much
// as the evaluations they would save.)
class LazyRanking {
 public:
  LazyRanking(const JointQualityOracle& oracle, Tuple prefix, const SearchOptions& search,
              long* evaluations)
      : oracle_(oracle), prefix_(std::move(prefix)), search_(search), evaluations_(evaluations) {
    const int slot = static_cast<int>(prefix_.size());
    n_ = oracle_.SlotSize(slot);
    if (search_.prune) {
      oracle_.UpperBoundsOfNext(prefix_, &bound_);
    } else {
      bound_.assign(static_cast<std::size_t>(n_), std::numeric_limits<double>::infinity());
    }
    tightened_.assign(static_cast<std::size_t>(n_), !search_.prune);
    for (int j = 0; j < n_; ++j) {
      bool fits = true;
      for (int a = 0; a < slot && fits; ++a) {
        fits = oracle_.Compatible(a, prefix_[static_cast<std::size_t>(a)], slot, j);
      }
      if (fits) {
        pending_.push_back(j);
      } else {
        Insert(InfeasibleQuality(), j);
      }
    }
    SortPending();
  }

  int size() const { return n_; }

  // The rank-th best completion (its index and quality); index -1 when rank >= size().
  std::pair<int, JointQuality> At(int rank) {
    if (rank >= n_) return {-1, JointQuality{}};
    const std::size_t r = static_cast<std::size_t>(rank);
    while (true) {
      if (known_.size() > r) {
        const JointQuality& t = known_[r].first;
        // Everything unevaluated has rho <= its bound < the rank-th best known.
        if (pending_.empty() || CannotReach(bound_[Index(pending_.front())], t)) break;
      }
      EvaluateNext();
    }
    return {known_[r].second, known_[r].first};
  }

  // An upper bound on At(rank).second.rho: the rank-th largest of the exact values
  // known and the bounds of the others (0 when rank >= size()).
  double UpperOfRank(int rank) const {
    if (rank >= n_) return 0.0;
    std::vector<double> v;
    v.reserve(static_cast<std::size_t>(n_));
    for (const auto& k : known_) v.push_back(k.first.rho);
    for (int j : pending_) v.push_back(bound_[Index(j)]);
    const auto nth = v.begin() + rank;
    std::nth_element(v.begin(), nth, v.end(), std::greater<double>());
    return std::max(0.0, *nth);
  }

 private:
  static std::size_t Index(int j) { return static_cast<std::size_t>(j); }

  void Insert(const JointQuality& q, int j) {
    const std::pair<JointQuality, int> item{q, j};
    known_.insert(std::upper_bound(known_.begin(), known_.end(), item, RankedBefore), item);
  }

  // Decreasing bound, then increasing index.
  void SortPending() {
    std::stable_sort(pending_.begin(), pending_.end(),
                     [&](int a, int b) { return bound_[Index(a)] > bound_[Index(b)]; });
  }

  // The next step in bound order: when the first unevaluated completion has only
  // its table bound, vertex bounds for it and the next completions without one;
  // else the exact values of it and the next completions that hold a vertex bound.
  void EvaluateNext() {
    const auto completion = [&](int j) {
      Tuple t = prefix_;
      t.push_back(j);
      return t;
    };
    if (!tightened_[Index(pending_.front())]) {
      std::vector<int> chosen;
      for (int j : pending_) {
        if (chosen.size() >= static_cast<std::size_t>(kTightenBatch)) break;
        if (!tightened_[Index(j)]) chosen.push_back(j);
      }
      std::vector<Tuple> batch;
      for (int j : chosen) batch.push_back(completion(j));
      const std::vector<double> bounds = oracle_.VertexUpperBounds(batch);
      for (std::size_t k = 0; k < chosen.size(); ++k) {
        const std::size_t j = Index(chosen[k]);
        bound_[j] = std::min(bound_[j], bounds[k]);
        tightened_[j] = true;
      }
      SortPending();
      return;
    }
    const std::size_t limit =
        static_cast<std::size_t>(std::max(1, std::min(search_.batch, kRankingBatch)));
    std::size_t count = 0;
    while (count < pending_.size() && count < limit && tightened_[Index(pending_[count])]) ++count;
    std::vector<Tuple> batch;
    for (std::size_t k = 0; k < count; ++k) batch.push_back(completion(pending_[k]));
    const std::vector<JointQuality> values = oracle_.EvaluateBatch(batch);
    *evaluations_ += static_cast<long>(batch.size());
    for (std::size_t k = 0; k < count; ++k) Insert(values[k], pending_[k]);
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(count));
  }

  // Completions evaluated together: enough for two cores, few enough that a
  // ranking stops soon after its rank is known.
  static constexpr int kRankingBatch = 4;
  // Completions given vertex bounds together (each costs a fraction of an evaluation).
  static constexpr int kTightenBatch = 16;

  const JointQualityOracle& oracle_;
  Tuple prefix_;
  SearchOptions search_;
  long* evaluations_;
  int n_ = 0;
  std::vector<double> bound_;                        // per completion.
  std::vector<bool> tightened_;                      // bound_ holds a vertex bound.
  std::vector<int> pending_;                         // unevaluated, in bound order.
  std::vector<std::pair<JointQuality, int>> known_;  // evaluated or known, RankedBefore.
};

// DE rollouts with two or more later agents. Rollout d of candidate i walks
// prefix {i}: later agent l takes the d[l]-th best completion of the prefix so far
// (none if d[l] >= N: the rollout fails, value 0); the value is the final tuple's.
// Each prefix's ranking is one LazyRanking shared by every rollout through it.
// Exactly the same estimates as evaluating every rollout in full, summed in draw
// order; a candidate is skipped only when an upper bound on its estimate (the
// final rankings' UpperOfRank, averaged) cannot reach the best estimate so far.
ExpectationChoice GeometricMonteCarlo(const JointQualityOracle& oracle, int later,
                                      const std::vector<std::vector<int>>& draws,
                                      const ExpectationOptions& options) {
  const int n = oracle.SlotSize(0);
  ExpectationChoice choice;
  std::map<Tuple, std::unique_ptr<LazyRanking>> rankings;
  auto ranking = [&](const Tuple& prefix) -> LazyRanking& {
    auto& slot = rankings[prefix];
    if (!slot) {
      slot = std::make_unique<LazyRanking>(oracle, prefix, options.search, &choice.evaluations);
    }
    return *slot;
  };
  // Walks every rollout of candidate i up to its last later agent: the ranking that
  // agent chooses from, per rollout (null when an earlier agent found nothing).
  auto last_rankings = [&](int i) {
    std::vector<LazyRanking*> last(draws.size(), nullptr);
    for (std::size_t s = 0; s < draws.size(); ++s) {
      Tuple prefix{i};
      bool failed = false;
      for (int l = 0; l + 1 < later && !failed; ++l) {
        const int j = ranking(prefix).At(draws[s][static_cast<std::size_t>(l)]).first;
        if (j < 0) failed = true;
        prefix.push_back(j);
      }
      if (!failed) last[s] = &ranking(prefix);
    }
    return last;
  };
  const std::size_t final_rank = static_cast<std::size_t>(later - 1);
  const double samples = static_cast<double>(draws.size());
  auto upper_bound = [&](const std::vector<LazyRanking*>& last) {
    double sum = 0.0;
    for (std::size_t s = 0; s < draws.size(); ++s) {
      if (last[s]) sum += last[s]->UpperOfRank(draws[s][final_rank]);
    }
    return sum / samples;
  };
  // Candidates in decreasing quality of the first later agent's best response
  // (then by index): good candidates early make the bound prune more.
  std::vector<std::pair<double, int>> order;
  for (int i = 0; i < n; ++i) {
    order.emplace_back(options.search.prune ? ranking({i}).At(0).second.rho : 0.0, i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  BestRow best;
  // The estimate of candidate i, unless its bound shows it cannot reach the best.
  auto consider = [&](int i) {
    const std::vector<LazyRanking*> mine = last_rankings(i);
    if (options.search.prune && best.index >= 0 &&
        CannotReachScore(upper_bound(mine), best.value.rho)) {
      return;
    }
    // The final rankings by decreasing number of rollouts (then first use), each
    // resolved before the bound is checked again.
    std::vector<std::pair<int, LazyRanking*>> uses;
    for (LazyRanking* r : mine) {
      if (!r) continue;
      auto it =
          std::find_if(uses.begin(), uses.end(), [&](const auto& u) { return u.second == r; });
      if (it == uses.end()) {
        uses.emplace_back(1, r);
      } else {
        ++it->first;
      }
    }
    std::stable_sort(uses.begin(), uses.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    bool pruned = false;
    for (const auto& use : uses) {
      for (std::size_t s = 0; s < draws.size(); ++s) {
        if (mine[s] == use.second) use.second->At(draws[s][final_rank]);
      }
      if (options.search.prune && best.index >= 0 &&
          CannotReachScore(upper_bound(mine), best.value.rho)) {
        pruned = true;
        break;
      }
    }
    if (pruned) return;
    RowValue sum;
    for (std::size_t s = 0; s < draws.size(); ++s) {
      if (!mine[s]) continue;
      const auto [j, q] = mine[s]->At(draws[s][final_rank]);
      if (j < 0) continue;  // no later hypothesis worked: quality 0.
      sum.rho += q.rho;
      sum.signed_quality += q.status == JointStatus::kCollision ? 0.0 : q.signed_quality;
    }
    best.Offer(i, {sum.rho / samples, sum.signed_quality / samples});
  };
  for (const auto& entry : order) {
    const int i = entry.second;
    consider(i);
    // Every prefix that starts with i served candidate i only.
    rankings.erase(rankings.lower_bound(Tuple{i}), rankings.lower_bound(Tuple{i + 1}));
  }
  choice.index = best.index;
  choice.expected_quality = best.value.rho;
  return choice;
}

// DA rollouts with two or more later agents: each later agent uses a uniformly
// drawn own hypothesis; the value is that tuple's.
ExpectationChoice UniformMonteCarlo(const JointQualityOracle& oracle,
                                    const std::vector<std::vector<int>>& draws) {
  const int n = oracle.SlotSize(0);
  ExpectationChoice choice;
  BestRow best;
  for (int i = 0; i < n; ++i) {
    RowValue sum;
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
    const double s = static_cast<double>(draws.size());
    best.Offer(i, {sum.rho / s, sum.signed_quality / s});
  }
  choice.index = best.index;
  choice.expected_quality = best.value.rho;
  return choice;
}

// Monte Carlo expectation when two or more agents remain.
ExpectationChoice MonteCarlo(const JointQualityOracle& oracle, int later,
                             const ExpectationOptions& options) {
  const auto draws = DrawRollouts(options, later, oracle.SlotSize(1));
  ExpectationChoice choice = options.model == FutureModel::kUniform
                                 ? UniformMonteCarlo(oracle, draws)
                                 : GeometricMonteCarlo(oracle, later, draws, options);
  choice.exact = false;
  choice.samples = options.monte_carlo_samples;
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
