#include "cograsp/planning/referee.h"

#include "cograsp/planning/engine.h"

namespace cograsp {

double JointEpsilon(const std::vector<const HypothesisSet*>& sets, const Tuple& tuple) {
  static const GraspMetric epsilon;  // NTS: stateless after construction.
  TrueHandsOracle oracle(sets, epsilon, nullptr);
  return oracle.Evaluate(tuple).rho;
}

}  // namespace cograsp
