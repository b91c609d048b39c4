#pragma once
// The plain computation of DE with two or more later agents, shared by the tests
// that compare the fast rollouts with it.
#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include "cograsp/planning/strategy.h"

namespace cograsp {
namespace testing_de {

// DE with two or more later agents, computed the plain way: every rollout in full,
// each later agent's ranking by evaluating and sorting every completion (RanksAbove,
// then the lower index). The draws follow the documented rule: one mt19937_64
// seeded with the seed; per rollout, per later agent, a geometric rank with
// success probability P_S (0 when P_S = 1); a rank >= N fails (value 0).
struct ReferenceDe {
  int index = -1;
  double rho = 0.0;
  double signed_quality = 0.0;
  long evaluations = 0;
};

inline ReferenceDe BruteForceDe(const JointQualityOracle& oracle, int later,
                                const ExpectationOptions& o) {
  std::mt19937_64 rng(o.seed);
  std::vector<std::vector<int>> draws(static_cast<std::size_t>(o.monte_carlo_samples));
  for (auto& d : draws) {
    for (int l = 0; l < later; ++l) {
      if (o.success_probability >= 1.0) {
        d.push_back(0);
      } else {
        std::geometric_distribution<int> rank(o.success_probability);
        d.push_back(rank(rng));
      }
    }
  }
  ReferenceDe best;
  for (int i = 0; i < oracle.SlotSize(0); ++i) {
    double rho = 0.0, signed_quality = 0.0;
    for (const auto& d : draws) {
      Tuple prefix{i};
      JointQuality last;
      bool failed = false;
      for (int rank : d) {
        const int n = oracle.SlotSize(static_cast<int>(prefix.size()));
        if (rank >= n) {
          failed = true;
          break;
        }
        std::vector<std::pair<JointQuality, int>> all;
        for (int j = 0; j < n; ++j) {
          Tuple t = prefix;
          t.push_back(j);
          all.emplace_back(oracle.Evaluate(t), j);
          ++best.evaluations;
        }
        std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) {
          if (a.first.rho != b.first.rho) return a.first.rho > b.first.rho;
          if (a.first.signed_quality != b.first.signed_quality) {
            return a.first.signed_quality > b.first.signed_quality;
          }
          return a.second < b.second;
        });
        prefix.push_back(all[static_cast<std::size_t>(rank)].second);
        last = all[static_cast<std::size_t>(rank)].first;
      }
      if (failed) continue;
      rho += last.rho;
      signed_quality += last.status == JointStatus::kCollision ? 0.0 : last.signed_quality;
    }
    const double s = static_cast<double>(draws.size());
    rho /= s;
    signed_quality /= s;
    const bool better = best.index < 0 || rho > best.rho ||
                        (rho == best.rho && signed_quality > best.signed_quality);
    if (better) {
      best.index = i;
      best.rho = rho;
      best.signed_quality = signed_quality;
    }
  }
  return best;
}

}  // namespace testing_de
}  // namespace cograsp
