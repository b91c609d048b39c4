#include "cograsp/planning/trial_session.h"

#include <chrono>
#include <stdexcept>

#include "cograsp/planning/engine.h"
#include "cograsp/planning/referee.h"

namespace cograsp {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// GO over @p sets, from the cache when every set's key matches an earlier trial's.
GoEntry FindGo(const std::vector<const HypothesisSet*>& sets, const std::vector<HypothesisKey>& keys,
               const GraspMetric& metric, bool prune, TrueHandsOracle* oracle, TrialCache* cache,
               bool* reused) {
  const GoKey key{keys, prune};
  const bool memo = cache && keys.size() == sets.size();
  if (memo) {
    if (const auto hit = cache->Go(key)) {
      *reused = true;
      return *hit;
    }
  }
  *reused = false;
  SearchOptions options;
  options.prune = prune;
  GoEntry e;
  e.go = ArgMaxTuple(*oracle, static_cast<int>(sets.size()), options);
  e.go_epsilon = metric.is_epsilon() ? e.go.quality.rho : JointEpsilon(sets, e.go.tuple);
  if (memo) cache->KeepGo(key, e);
  return e;
}

// The GO and chosen tuples of an epsilon trial under every task of its library.
std::map<std::string, TaskQualityRecord> TaskQualities(const TrialSpec& spec,
                                                 const std::vector<const HypothesisSet*>& sets,
                                                 const Tuple& go, const Tuple& choices,
                                                 WorkerPool* pool, TrialCache* cache) {
  std::map<std::string, TaskQualityRecord> out;
  for (const std::string& task : cache->TaskNames(spec.tasks_path)) {
    TrueHandsOracle oracle(sets, cache->Metric(task, spec.tasks_path), pool);
    out[task] = {oracle.Evaluate(go).rho, oracle.Evaluate(choices).rho};
  }
  return out;
}

}  // namespace

ProgressFn ThrottledProgress(const std::string& label, const LogFn& log) {
  if (!log) return {};
  auto last = std::make_shared<Clock::time_point>(Clock::now());
  return [label, log, last](int done, int total) {
    if (done < total && SecondsSince(*last) < 1.0) return;
    *last = Clock::now();
    log(label + ": " + std::to_string(done) + "/" + std::to_string(total));
  };
}

TrialRecord StartRecord(const TrialSpec& spec, const Object& object,
                        const std::vector<const Hand*>& hands) {
  TrialRecord record;
  record.trial = spec.id;
  record.method = ToString(spec.method);
  record.metric = spec.metric;
  record.object = object.name();
  record.ps = spec.ps;
  record.seed = spec.seed;
  record.placement = PlacementOf(spec);
  for (std::size_t k = 0; k < spec.agents.size(); ++k) {
    AgentRecord a;
    a.id = spec.agents[k].id;
    a.hand = hands.at(k)->name();
    record.agents.push_back(a);
  }
  return record;
}

void ScoreRecord(const TrialSpec& spec, const std::vector<const HypothesisSet*>& sets,
                 const std::vector<HypothesisKey>& keys, const std::vector<int>& choices,
                 const GraspMetric& metric, WorkerPool* pool, TrialCache* cache,
                 TrialRecord* record) {
  TrueHandsOracle oracle(sets, metric, pool);
  const GoEntry go = FindGo(sets, keys, metric, spec.prune, &oracle, cache, &record->reused.go);
  RefereeVerdict& v = record->verdict;
  v.go = go.go;
  v.go_epsilon = go.go_epsilon;
  v.achieved = oracle.Evaluate(choices);
  v.pairs_evaluated = record->reused.go ? v.go.evaluations : oracle.evaluated();
  v.pairs_total = v.go.candidates;
  v.achieved_epsilon = metric.is_epsilon() ? v.achieved.rho : JointEpsilon(sets, choices);
  v.percent_from_go = 0.0;
  if (v.go.quality.rho > 0.0) {
    v.percent_from_go = 100.0 * (v.achieved.rho - v.go.quality.rho) / v.go.quality.rho;
  }
  for (std::size_t k = 0; k < record->agents.size(); ++k) record->agents[k].choice = choices.at(k);
  if (metric.is_epsilon() && cache) {
    record->task_qualities = TaskQualities(spec, sets, v.go.tuple, choices, pool, cache);
  }
}

TrialSession::TrialSession(TrialSpec spec, TrialCache* cache, WorkerPool* pool)
    : spec_(std::move(spec)), cache_(cache), pool_(pool) {
  if (!cache_) {
    own_cache_ = std::make_unique<TrialCache>();
    cache_ = own_cache_.get();
  }
  if (!pool_) {
    own_pool_ = std::make_unique<WorkerPool>(0);
    pool_ = own_pool_.get();
  }
  object_ = &cache_->ObjectOf(spec_);
  for (int k = 0; k < static_cast<int>(spec_.agents.size()); ++k) {
    hands_.push_back(&cache_->HandOf(spec_, k));
  }
  try {
    metric_ = &cache_->Metric(spec_.metric, spec_.tasks_path);
  } catch (const std::exception& e) {
    throw TrialError(spec_.source + ": trial.metric: " + e.what());
  }
}

TrialSession::TrialSession(TrialSpec spec, int threads)
    : TrialSession(std::move(spec), nullptr, nullptr) {
  own_pool_ = std::make_unique<WorkerPool>(threads);
  pool_ = own_pool_.get();
}

std::vector<const HypothesisSet*> TrialSession::hypothesis_sets() const {
  std::vector<const HypothesisSet*> sets;
  for (const auto& a : agents_) sets.push_back(&a->hypotheses());
  return sets;
}

void TrialSession::Preplan(const LogFn& log) {
  for (int k = 0; k < static_cast<int>(spec_.agents.size()); ++k) {
    AgentRecord& a = record_.agents[static_cast<std::size_t>(k)];
    agents_.push_back(std::make_unique<AgentPlanner>(spec_, k, *hands_[static_cast<std::size_t>(k)],
                                                     *object_, *metric_, pool_));
    const Clock::time_point tp = Clock::now();
    const HypothesisSet& set =
        agents_.back()->Preplan(ThrottledProgress(a.id + " pre-planning", log), cache_);
    keys_.push_back(MakeHypothesisKey(spec_, k, *object_, *hands_[static_cast<std::size_t>(k)], cache_));
    a.preplan_seconds = SecondsSince(tp);
    a.hypotheses = static_cast<int>(set.items.size());
    a.force_closure = set.force_closure;
    a.candidates = set.candidates;
    if (log) {
      log(a.id + ": kept " + std::to_string(a.hypotheses) + " (" + std::to_string(a.force_closure) +
          " force closure) of " + std::to_string(set.closed) +
          " closed grasps (" + std::to_string(set.candidates) + " approaches)");
    }
  }
}

// Agent k decides and executes choices_[k]; every later agent observes it.
void TrialSession::Turns(const LogFn& log) {
  const int m = static_cast<int>(spec_.agents.size());
  for (int k = 0; k < m; ++k) {
    AgentRecord& a = record_.agents[static_cast<std::size_t>(k)];
    AgentPlanner& agent = *agents_[static_cast<std::size_t>(k)];
    const Clock::time_point td = Clock::now();
    bool reused = false;
    a.decision = agent.Decide(cache_, &reused);
    if (k == 0) record_.reused.first_decision = reused;
    a.decide_seconds = SecondsSince(td);
    a.choice = a.decision.index;
    choices_.push_back(a.choice);
    if (log) {
      log(a.id + ": " + record_.method + " chose hypothesis " + std::to_string(a.choice) +
          " (score " + std::to_string(a.decision.score) + ", " +
          std::to_string(a.decision.evaluations) + " joint grasps evaluated)");
    }
    const Hypothesis& executed = agent.hypotheses().items[static_cast<std::size_t>(a.choice)];
    for (int later = k + 1; later < m; ++later) {
      agents_[static_cast<std::size_t>(later)]->AddObservation(
          ObserveExecutedGrasp(spec_, *object_, executed, k, later));
    }
  }
}

TrialRecord TrialSession::Run(const LogFn& log) {
  const Clock::time_point t0 = Clock::now();
  record_ = StartRecord(spec_, *object_, hands_);
  Preplan(log);
  Turns(log);
  if (log) log("referee: computing GO over " + std::to_string(spec_.agents.size()) + " agents");
  ScoreRecord(spec_, hypothesis_sets(), keys_, choices_, *metric_, pool_, cache_, &record_);
  record_.seconds = SecondsSince(t0);
  return record_;
}

}  // namespace cograsp
