// DE: later agents pick well, but each hypothesis works only with probability P_S.
#include "post_planners.h"

namespace cograsp {
namespace {

class ExpectationPlanner final : public PostPlanner {
 public:
  std::string name() const override { return "DE"; }
  PostPlanningDecision Choose(const PostPlanningProblem& problem) const override {
    return ExpectationDecision(problem, FutureModel::kGeometric);
  }
};

}  // namespace

std::unique_ptr<PostPlanner> MakeExpectationPlanner() {
  return std::make_unique<ExpectationPlanner>();
}

}  // namespace cograsp
