#pragma once
/// @file A whole trial in one process (cograsp-plan): every agent pre-plans and
/// decides in turn with its own AgentPlanner, observations pass between them as
/// they would over DDS, and the referee scores the result.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cograsp/model/hand.h"
#include "cograsp/model/object.h"
#include "cograsp/planning/agent_planner.h"
#include "cograsp/planning/metric.h"
#include "cograsp/planning/result.h"
#include "cograsp/planning/trial.h"
#include "cograsp/planning/worker_pool.h"

namespace cograsp {

/// A line of progress for the user (stderr in the tools).
using LogFn = std::function<void(const std::string&)>;

/// Loads a trial's object, hands and metric, runs it, and keeps everything for export.
class InProcessTrial {
 public:
  /// @throws std::runtime_error naming the file and field on bad input.
  /// @p cache (optional, not owned) shares pre-planning between trials.
  explicit InProcessTrial(TrialSpec spec, int threads = 0, PreplanCache* cache = nullptr);

  /// Runs every agent's turn and the referee. Call once.
  TrialRecord Run(const LogFn& log = {});

  const TrialSpec& spec() const { return spec_; }             ///< the trial.
  const Object& object() const { return *object_; }           ///< the object.
  const GraspMetric& metric() const { return metric_; }       ///< the metric.
  const std::vector<Hand>& hands() const { return hands_; }   ///< one per agent.
  WorkerPool* pool() { return &pool_; }                       ///< the worker threads.
  /// Each agent's hypotheses with its own (true) hand, after Run.
  std::vector<const HypothesisSet*> hypothesis_sets() const;
  /// The chosen hypothesis of each agent, after Run.
  const std::vector<int>& choices() const { return choices_; }
  /// The verdict, after Run.
  const RefereeVerdict& verdict() const { return verdict_; }

 private:
  TrialSpec spec_;
  std::unique_ptr<Object> object_;
  std::vector<Hand> hands_;
  GraspMetric metric_;
  WorkerPool pool_;
  PreplanCache* cache_;
  std::vector<std::unique_ptr<AgentPlanner>> agents_;
  std::vector<int> choices_;
  RefereeVerdict verdict_;
};

/// Loads an object, rethrowing errors as "TRIAL: trial.object: ...".
Object LoadTrialObject(const TrialSpec& spec);

/// Loads agent @p k's hand, rethrowing errors as "TRIAL: trial.agents[k].hand: ...".
Hand LoadTrialHand(const TrialSpec& spec, int k);

/// A progress callback that logs "label: done/total" at most about once a second.
ProgressFn ThrottledProgress(const std::string& label, const LogFn& log);

}  // namespace cograsp
