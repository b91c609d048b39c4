// DI (the baseline): greedy on what the agent knows — its own single-hand
// quality when first, the joint quality with the observed grasps after that.
#include "post_planners.h"

namespace cograsp {
namespace {

class IndependentPlanner final : public PostPlanner {
 public:
  std::string name() const override { return "DI"; }
  PostPlanningDecision Choose(const PostPlanningProblem& problem) const override {
    return BestResponse(problem);
  }
};

}  // namespace

std::unique_ptr<PostPlanner> MakeIndependentPlanner() {
  return std::make_unique<IndependentPlanner>();
}

}  // namespace cograsp
