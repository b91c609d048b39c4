#pragma once
/// @file What the trials of one process share, keyed by content: loaded files,
/// closed grasps, hypothesis sets, the first agent's decision and GO. A
/// TrialSession, an agent process and the experiment runner each inject one.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "cograsp/model/hand.h"
#include "cograsp/model/object.h"
#include "cograsp/planning/engine.h"
#include "cograsp/planning/hypothesis.h"
#include "cograsp/planning/metric.h"
#include "cograsp/planning/preplan_cache.h"
#include "cograsp/planning/preplanner.h"
#include "cograsp/planning/strategy.h"
#include "cograsp/planning/trial.h"

namespace cograsp {

/// FNV-1a 64 of @p bytes, as 16 hex digits.
std::string BytesChecksum(const std::string& bytes);

/// FNV-1a 64 of a file's bytes, as 16 hex digits.
/// @throws std::runtime_error "PATH: cannot read the file".
std::string FileChecksum(const std::string& path);

/// Loads the trial's object, rethrowing errors as "TRIAL: trial.object: ...".
Object LoadTrialObject(const TrialSpec& spec);

/// Loads agent @p k's hand, rethrowing errors as "TRIAL: trial.agents[k].hand: ...".
Hand LoadTrialHand(const TrialSpec& spec, int k);

/// Everything one agent's hypothesis set depends on: equal keys, equal sets.
struct HypothesisKey {
  std::string object_checksum;  ///< Object::checksum() (the mesh in the object frame).
  std::string hand_checksum;    ///< Hand::checksum() (URDF and YAML bytes).
  std::string preplanner;       ///< PrePlanner::signature(): kind and every parameter.
  std::uint64_t seed = 0;       ///< the agent's pre-planning seed; 0 when the sampler ignores it.
  std::string metric;           ///< "NTS" or a task name.
  std::string tasks_checksum;   ///< FileChecksum of the task library; "" for NTS.
  int hypotheses = 0;           ///< N kept.

  /// Field by field, in declaration order.
  auto tie() const {
    return std::tie(object_checksum, hand_checksum, preplanner, seed, metric, tasks_checksum,
                    hypotheses);
  }
  bool operator<(const HypothesisKey& o) const { return tie() < o.tie(); }    ///< map order.
  bool operator==(const HypothesisKey& o) const { return tie() == o.tie(); }  ///< same set.
};

/// The first agent's decision depends only on its own set and the strategy's
/// options (it has observed nothing); the rollout seed matters only when two or
/// more agents follow it.
struct FirstDecisionKey {
  HypothesisKey set;              ///< the first agent's hypotheses.
  Method method = Method::kDE;    ///< DI | DA | DE.
  double ps = 0.0;                ///< P_S.
  int monte_carlo_samples = 0;    ///< rollouts per candidate.
  int agents = 0;                 ///< team size.
  bool prune = true;              ///< branch and bound.
  std::uint64_t rollout_seed = 0; ///< 0 unless agents > 2.

  /// Field by field, in declaration order.
  auto tie() const {
    return std::tie(set, method, ps, monte_carlo_samples, agents, prune, rollout_seed);
  }
  bool operator<(const FirstDecisionKey& o) const { return tie() < o.tie(); }  ///< map order.
};

/// GO depends on every agent's set (which includes the metric) and on pruning
/// only through the work counted.
struct GoKey {
  std::vector<HypothesisKey> sets;  ///< turn order.
  bool prune = true;                ///< branch and bound.
  bool operator<(const GoKey& o) const {  ///< map order.
    return std::tie(sets, prune) < std::tie(o.sets, o.prune);
  }
};

/// GO and its epsilon, as the referee computed them.
struct GoEntry {
  TupleChoice go;           ///< the optimum tuple, its quality and work.
  double go_epsilon = 0.0;  ///< epsilon of the GO joint grasp.
};

/// The shared state of many trials in one process. Every entry is keyed by what
/// it depends on, so reuse never changes a result. Thread-safe.
class TrialCache {
 public:
  /// The trial's object, loaded once per path. @throws TrialError naming the field.
  const Object& ObjectOf(const TrialSpec& spec);
  /// Agent @p k's hand, loaded once per path. @throws TrialError naming the field.
  const Hand& HandOf(const TrialSpec& spec, int k);
  /// The metric @p name of the library at @p tasks_path, built once.
  /// @throws std::runtime_error naming the library or the task.
  const GraspMetric& Metric(const std::string& name, const std::string& tasks_path);
  /// FileChecksum of @p tasks_path, computed once.
  const std::string& TasksChecksum(const std::string& tasks_path);
  /// Task names of the library at @p tasks_path, in file order.
  const std::vector<std::string>& TaskNames(const std::string& tasks_path);

  /// The set of @p key, computed with @p compute when absent.
  std::shared_ptr<const HypothesisSet> Hypotheses(const HypothesisKey& key,
                                                  const std::function<HypothesisSet()>& compute);
  /// Closed grasps shared by sets that differ only in metric or N.
  PreplanCache* closed_grasps() { return &closed_; }

  /// A memoized first decision, if any.
  std::optional<PostPlanningDecision> FirstDecision(const FirstDecisionKey& key) const;
  /// Keeps a first decision.
  void KeepFirstDecision(const FirstDecisionKey& key, const PostPlanningDecision& d);
  /// A memoized GO, if any.
  std::optional<GoEntry> Go(const GoKey& key) const;
  /// Keeps a GO.
  void KeepGo(const GoKey& key, const GoEntry& entry);

  /// Hypothesis sets held.
  std::size_t hypothesis_sets() const;

 private:
  mutable std::mutex mutex_;
  PreplanCache closed_;
  std::map<std::string, std::unique_ptr<Object>> objects_;
  std::map<std::string, std::unique_ptr<Hand>> hands_;
  std::map<std::pair<std::string, std::string>, std::unique_ptr<GraspMetric>> metrics_;
  std::map<std::string, std::string> tasks_checksums_;
  std::map<std::string, std::vector<std::string>> task_names_;
  std::map<HypothesisKey, std::shared_ptr<const HypothesisSet>> sets_;
  std::map<FirstDecisionKey, PostPlanningDecision> first_decisions_;
  std::map<GoKey, GoEntry> go_;
};

/// The key of agent @p k's hypotheses in @p spec.
HypothesisKey MakeHypothesisKey(const TrialSpec& spec, int k, const Object& object,
                                const Hand& hand, TrialCache* cache);

}  // namespace cograsp
