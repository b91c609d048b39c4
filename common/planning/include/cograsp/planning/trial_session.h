#pragma once
/// @file The one trial pipeline: load the trial's files, pre-plan every agent,
/// pass each executed grasp's observation to the later agents, decide in turn,
/// score against GO and make the record. cograsp-plan and the experiment runner
/// run a whole TrialSession; the agent and referee processes run its steps
/// (AgentPlanner, StartRecord, ScoreRecord) on either side of DDS.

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
#include "cograsp/planning/trial_cache.h"
#include "cograsp/planning/worker_pool.h"

namespace cograsp {

/// A line of progress for the user.
using LogFn = std::function<void(const std::string&)>;

/// A progress callback that logs "label: done/total" at most about once a second.
ProgressFn ThrottledProgress(const std::string& label, const LogFn& log);

/// The record of @p spec before anything ran: ids, method, metric, object, hands.
TrialRecord StartRecord(const TrialSpec& spec, const Object& object,
                        const std::vector<const Hand*>& hands);

/// The referee's step: scores @p choices against GO over @p sets (true hands)
/// into @p record's verdict and choices; for NTS trials also the task qualities
/// of the library. GO comes from @p cache when @p keys (one per set, or empty
/// for no reuse) match an earlier trial's.
void ScoreRecord(const TrialSpec& spec, const std::vector<const HypothesisSet*>& sets,
                 const std::vector<HypothesisKey>& keys, const std::vector<int>& choices,
                 const GraspMetric& metric, WorkerPool* pool, TrialCache* cache,
                 TrialRecord* record);

/// One whole trial in one process: every agent pre-plans and decides in turn
/// with its own AgentPlanner, observations pass between them as they do over
/// DDS, and the referee's step scores the result.
class TrialSession {
 public:
  /// Loads the object, hands and metric through @p cache (not owned; null: the
  /// session keeps its own). @p pool (not owned; null: one of all cores).
  /// @throws TrialError naming the file and field on bad input.
  TrialSession(TrialSpec spec, TrialCache* cache, WorkerPool* pool);
  /// A session with its own cache and a pool of @p threads (0 = all cores).
  explicit TrialSession(TrialSpec spec, int threads = 0);

  /// Runs every agent's turn and the referee. Call once.
  TrialRecord Run(const LogFn& log = {});

  const TrialSpec& spec() const { return spec_; }                ///< the trial.
  const Object& object() const { return *object_; }              ///< the object.
  const GraspMetric& metric() const { return *metric_; }         ///< the metric.
  const std::vector<const Hand*>& hands() const { return hands_; }  ///< one per agent.
  WorkerPool* pool() { return pool_; }                           ///< the worker threads.
  /// Each agent's hypotheses with its own (true) hand, after Run.
  std::vector<const HypothesisSet*> hypothesis_sets() const;
  /// The chosen hypothesis of each agent, after Run.
  const std::vector<int>& choices() const { return choices_; }
  /// The verdict, after Run.
  const RefereeVerdict& verdict() const { return record_.verdict; }

 private:
  void Preplan(const LogFn& log);
  void Turns(const LogFn& log);

  TrialSpec spec_;
  std::unique_ptr<TrialCache> own_cache_;
  std::unique_ptr<WorkerPool> own_pool_;
  TrialCache* cache_;
  WorkerPool* pool_;
  const Object* object_ = nullptr;
  std::vector<const Hand*> hands_;
  const GraspMetric* metric_ = nullptr;
  std::vector<std::unique_ptr<AgentPlanner>> agents_;
  std::vector<HypothesisKey> keys_;
  std::vector<int> choices_;
  TrialRecord record_;
};

}  // namespace cograsp
