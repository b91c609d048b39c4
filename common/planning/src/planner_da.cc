// DA: later agents are assumed to use my hypotheses, each equally likely.
#include "post_planners.h"

namespace cograsp {
namespace {

class AveragePlanner final : public PostPlanner {
 public:
  std::string name() const override { return "DA"; }
  PostPlanningDecision Choose(const PostPlanningProblem& problem) const override {
    return ExpectationDecision(problem, FutureModel::kUniform);
  }
};

}  // namespace

std::unique_ptr<PostPlanner> MakeAveragePlanner() { return std::make_unique<AveragePlanner>(); }

}  // namespace cograsp
