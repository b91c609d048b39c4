#pragma once
// Internal: the strategies behind MakePostPlanner, one file each, and the two
// decision rules they are made of.

#include <memory>

#include "cograsp/planning/strategy.h"

namespace cograsp {

/// The agent maximises the joint quality with its context (slot 0 alone).
PostPlanningDecision BestResponse(const PostPlanningProblem& problem);

/// Expectation over later agents under @p model; best response when none remain.
PostPlanningDecision ExpectationDecision(const PostPlanningProblem& problem, FutureModel model);

std::unique_ptr<PostPlanner> MakeIndependentPlanner();   // DI
std::unique_ptr<PostPlanner> MakeAveragePlanner();       // DA
std::unique_ptr<PostPlanner> MakeExpectationPlanner();   // DE

}  // namespace cograsp
