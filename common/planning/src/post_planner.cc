#include <stdexcept>

#include "cograsp/planning/strategy.h"
#include "post_planners.h"

namespace cograsp {

const char* ToString(Method method) {
  switch (method) {
    case Method::kDI:
      return "DI";
    case Method::kDA:
      return "DA";
    case Method::kDE:
      return "DE";
  }
  return "unknown";
}

Method ParseMethod(const std::string& text) {
  if (text == "DI") return Method::kDI;
  if (text == "DA") return Method::kDA;
  if (text == "DE") return Method::kDE;
  throw std::invalid_argument("unknown method '" + text + "' (expected DI, DA or DE)");
}

PostPlanningDecision BestResponse(const PostPlanningProblem& problem) {
  const TupleChoice c = ArgMaxTuple(*problem.oracle, 1, problem.expectation.search);
  PostPlanningDecision d;
  d.index = c.tuple.at(0);
  d.score = c.quality.rho;
  d.evaluations = c.evaluations;
  return d;
}

PostPlanningDecision ExpectationDecision(const PostPlanningProblem& problem, FutureModel model) {
  if (problem.later_agents == 0) return BestResponse(problem);
  ExpectationOptions options = problem.expectation;
  options.model = model;
  const ExpectationChoice c = ChooseByExpectation(*problem.oracle, problem.later_agents, options);
  PostPlanningDecision d;
  d.index = c.index;
  d.score = c.expected_quality;
  d.evaluations = c.evaluations;
  d.exact = c.exact;
  d.samples = c.samples;
  d.error_bound = c.error_bound;
  return d;
}

std::unique_ptr<PostPlanner> MakePostPlanner(Method method) {
  switch (method) {
    case Method::kDI:
      return MakeIndependentPlanner();
    case Method::kDA:
      return MakeAveragePlanner();
    case Method::kDE:
      return MakeExpectationPlanner();
  }
  throw std::invalid_argument("MakePostPlanner: unknown method");
}

}  // namespace cograsp
