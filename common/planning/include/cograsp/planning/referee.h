#pragma once
/// @file The referee's verdict (complete information): the global optimum GO
/// over every agent's hypotheses with true hands, and the score of what the
/// agents chose (computed by ScoreRecord in trial_session.h).

#include <string>
#include <vector>

#include "cograsp/planning/hypothesis.h"
#include "cograsp/planning/metric.h"
#include "cograsp/planning/strategy.h"
#include "cograsp/planning/worker_pool.h"

namespace cograsp {

/// The referee's verdict on one trial.
struct RefereeVerdict {
  TupleChoice go;                  ///< GO tuple (exact), its quality, work done.
  JointQuality achieved;           ///< true joint quality of the agents' choices.
  double achieved_epsilon = 0.0;   ///< epsilon of the chosen joint grasp (0 if infeasible).
  double go_epsilon = 0.0;         ///< epsilon of the GO joint grasp.
  double percent_from_go = 0.0;    ///< 100 (achieved - GO) / GO; 0 when GO is 0.
  long pairs_evaluated = 0;        ///< distinct joint grasps GO and the score evaluated.
  long pairs_total = 0;            ///< tuples in GO's search space.
};

/// Epsilon of the joint grasp @p tuple with true hands (0 if hands collide).
double JointEpsilon(const std::vector<const HypothesisSet*>& sets, const Tuple& tuple);

}  // namespace cograsp
