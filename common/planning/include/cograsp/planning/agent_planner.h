#pragma once
/// @file One agent's side of a trial: what it can compute with its own hand and
/// the observations it receives. The in-process tool and the agent process run
/// exactly this code.

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "cograsp/model/hand.h"
#include "cograsp/model/object.h"
#include "cograsp/planning/hypothesis.h"
#include "cograsp/planning/metric.h"
#include "cograsp/planning/preplanner.h"
#include "cograsp/planning/strategy.h"
#include "cograsp/planning/trial.h"
#include "cograsp/planning/trial_cache.h"
#include "cograsp/planning/worker_pool.h"

namespace cograsp {

/// What one agent tells a later agent about its executed grasp (DESIGN §7):
/// a noisy palm pose, and noisy contacts under the contacts model.
struct ObservedGrasp {
  int observed_agent = -1;   ///< turn index of the agent observed.
  int recipient_agent = -1;  ///< turn index of the agent it is for.
  PoseVector pose = PoseVector::Zero();  ///< observed palm pose, as messages carry it.
  std::vector<Contact> contacts;  ///< contacts model only: noisy contacts on the surface.
};

/// Draws the observation of an executed grasp for @p recipient (DESIGN §7),
/// from the stream of (observed, recipient) of the trial seed.
ObservedGrasp ObserveExecutedGrasp(const TrialSpec& trial, const Object& object,
                                   const Hypothesis& executed, int observed, int recipient);

/// One agent: pre-plans with its own hand, collects observations of the agents
/// before it, then decides with the trial's strategy.
class AgentPlanner {
 public:
  /// @p hand, @p object, @p metric and @p pool must outlive the planner.
  AgentPlanner(const TrialSpec& trial, int agent_index, const Hand& hand, const Object& object,
               const GraspMetric& metric, WorkerPool* pool);

  /// Generates and keeps the hypotheses (deterministic from the trial seed);
  /// they come from @p cache when it holds a set of the same HypothesisKey.
  /// @throws std::runtime_error when no hypothesis touches the object.
  const HypothesisSet& Preplan(const ProgressFn& progress = {}, TrialCache* cache = nullptr);

  /// The hypotheses (after Preplan).
  const HypothesisSet& hypotheses() const { return *hypotheses_; }

  /// Takes the observation of an earlier agent; its grasp is re-created with
  /// this agent's own hand (pose model) or from the observed contacts.
  void AddObservation(const ObservedGrasp& seen);

  /// Turn indices of earlier agents not observed yet.
  std::vector<int> MissingObservations() const;

  /// The decision (after Preplan and every earlier observation). The first
  /// agent's decision comes from @p cache when a trial with the same
  /// FirstDecisionKey made it; @p reused tells whether it did.
  PostPlanningDecision Decide(TrialCache* cache = nullptr, bool* reused = nullptr) const;

  /// This agent's index in the turn order.
  int index() const { return index_; }

 private:
  const TrialSpec& trial_;
  int index_;
  const Hand& hand_;
  const Object& object_;
  const GraspMetric& metric_;
  WorkerPool* pool_;
  std::shared_ptr<const HypothesisSet> hypotheses_ = std::make_shared<HypothesisSet>();
  std::optional<HypothesisKey> key_;  // set by Preplan when a cache is given.
  std::vector<std::optional<Hypothesis>> context_;  // per earlier agent.
};

}  // namespace cograsp
