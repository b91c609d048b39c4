#include "cograsp/planning/agent_planner.h"

#include <stdexcept>

#include "cograsp/planning/engine.h"
#include "cograsp/planning/observation.h"

namespace cograsp {

ObservedGrasp ObserveExecutedGrasp(const TrialSpec& trial, const Object& object,
                                   const Hypothesis& executed, int observed, int recipient) {
  std::mt19937_64 rng = ObservationStream(trial.seed, observed, recipient);
  ObservedGrasp seen;
  seen.observed_agent = observed;
  seen.recipient_agent = recipient;
  seen.pose = ToPoseVector(SampleObservedPose(executed.state.X_OP, trial.observation, &rng));
  if (trial.observation.model == ObservationModel::kContacts) {
    seen.contacts = SampleObservedContacts(executed.contacts, object, trial.observation, &rng);
  }
  return seen;
}

AgentPlanner::AgentPlanner(const TrialSpec& trial, int agent_index, const Hand& hand,
                           const Object& object, const GraspMetric& metric, WorkerPool* pool)
    : trial_(trial),
      index_(agent_index),
      hand_(hand),
      object_(object),
      metric_(metric),
      pool_(pool),
      context_(static_cast<std::size_t>(agent_index)) {
  if (agent_index < 0 || agent_index >= static_cast<int>(trial.agents.size())) {
    throw std::out_of_range("AgentPlanner: agent index outside the trial");
  }
}

const HypothesisSet& AgentPlanner::Preplan(const ProgressFn& progress, TrialCache* cache) {
  const std::unique_ptr<PrePlanner> planner = MakePrePlanner(TrialPreplanner(trial_));
  const std::uint64_t seed = PreplanSeedOf(trial_, index_);
  auto compute = [&] {
    return GenerateHypotheses(*planner, hand_, object_, metric_, trial_.hypotheses, seed, pool_,
                              progress, cache ? cache->closed_grasps() : nullptr);
  };
  if (cache) {
    key_ = MakeHypothesisKey(trial_, index_, object_, hand_, cache);
    hypotheses_ = cache->Hypotheses(*key_, compute);
  } else {
    hypotheses_ = std::make_shared<const HypothesisSet>(compute());
  }
  if (hypotheses_->items.empty()) {
    throw std::runtime_error("agent " + trial_.agents[static_cast<std::size_t>(index_)].id +
                             ": no grasp hypothesis touches the object (" +
                             std::to_string(hypotheses_->candidates) + " approaches tried)");
  }
  return *hypotheses_;
}

void AgentPlanner::AddObservation(const ObservedGrasp& seen) {
  if (seen.observed_agent < 0 || seen.observed_agent >= index_) {
    throw std::invalid_argument("AgentPlanner: observation of an agent that is not earlier");
  }
  Hypothesis h = GraspAtObservedPose(hand_, object_, FromPoseVector(seen.pose), metric_);
  if (trial_.observation.model == ObservationModel::kContacts) {
    std::vector<std::string> links(seen.contacts.size(), "observed");
    h = MakeHypothesis(hand_, object_, h.state, seen.contacts, links, metric_);
  }
  context_[static_cast<std::size_t>(seen.observed_agent)] = std::move(h);
}

std::vector<int> AgentPlanner::MissingObservations() const {
  std::vector<int> missing;
  for (int l = 0; l < index_; ++l) {
    if (!context_[static_cast<std::size_t>(l)]) missing.push_back(l);
  }
  return missing;
}

PostPlanningDecision AgentPlanner::Decide(TrialCache* cache, bool* reused) const {
  if (hypotheses_->items.empty()) throw std::logic_error("AgentPlanner: Decide before Preplan");
  if (!MissingObservations().empty()) {
    throw std::logic_error("AgentPlanner: Decide before every earlier agent was observed");
  }
  if (reused) *reused = false;
  const int m = static_cast<int>(trial_.agents.size());
  const std::uint64_t rollout_seed =
      DeriveSeed(trial_.seed, kSeedRollouts, static_cast<std::uint64_t>(index_));
  std::optional<FirstDecisionKey> memo;
  if (cache && key_ && index_ == 0) {
    memo = FirstDecisionKey{*key_, trial_.method, trial_.ps, trial_.monte_carlo_samples, m,
                            trial_.prune, m > 2 ? rollout_seed : 0};
    if (const auto d = cache->FirstDecision(*memo)) {
      if (reused) *reused = true;
      return *d;
    }
  }
  std::vector<const Hypothesis*> context;
  for (const auto& c : context_) context.push_back(&*c);
  OwnHandOracle oracle(hypotheses_.get(), context, metric_, pool_);
  PostPlanningProblem problem;
  problem.oracle = &oracle;
  problem.later_agents = m - 1 - index_;
  problem.expectation.success_probability = trial_.ps;
  problem.expectation.monte_carlo_samples = trial_.monte_carlo_samples;
  problem.expectation.seed = rollout_seed;
  problem.expectation.search.prune = trial_.prune;
  PostPlanningDecision d = MakePostPlanner(trial_.method)->Choose(problem);
  d.evaluations = oracle.evaluated();
  if (memo) cache->KeepFirstDecision(*memo, d);
  return d;
}

}  // namespace cograsp
