#include "cograsp/planning/referee.h"

#include "cograsp/planning/engine.h"

namespace cograsp {

double JointEpsilon(const std::vector<const HypothesisSet*>& sets, const Tuple& tuple) {
  static const GraspMetric epsilon;  // NTS: stateless after construction.
  TrueHandsOracle oracle(sets, epsilon, nullptr);
  return oracle.Evaluate(tuple).rho;
}

RefereeVerdict ScoreTrial(const std::vector<const HypothesisSet*>& sets,
                          const std::vector<int>& choices, const GraspMetric& metric,
                          WorkerPool* pool, bool prune) {
  TrueHandsOracle oracle(sets, metric, pool);
  SearchOptions options;
  options.prune = prune;
  RefereeVerdict v;
  v.go = ArgMaxTuple(oracle, static_cast<int>(sets.size()), options);
  v.achieved = oracle.Evaluate(choices);
  v.pairs_evaluated = oracle.evaluated();
  v.pairs_total = v.go.candidates;
  v.achieved_epsilon = metric.is_epsilon() ? v.achieved.rho : JointEpsilon(sets, choices);
  v.go_epsilon = metric.is_epsilon() ? v.go.quality.rho : JointEpsilon(sets, v.go.tuple);
  if (v.go.quality.rho > 0.0) {
    v.percent_from_go = 100.0 * (v.achieved.rho - v.go.quality.rho) / v.go.quality.rho;
  }
  return v;
}

}  // namespace cograsp
