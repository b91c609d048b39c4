#include "cograsp/planning/in_process_trial.h"

#include <chrono>
#include <stdexcept>

#include "cograsp/planning/referee.h"

namespace cograsp {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

Object LoadTrialObject(const TrialSpec& spec) {
  try {
    return LoadObject(spec.object_path);
  } catch (const std::exception& e) {
    throw TrialError(spec.source + ": trial.object: " + e.what());
  }
}

Hand LoadTrialHand(const TrialSpec& spec, int k) {
  try {
    return LoadHand(spec.agents.at(static_cast<std::size_t>(k)).hand_path);
  } catch (const std::exception& e) {
    throw TrialError(spec.source + ": trial.agents[" + std::to_string(k) + "].hand: " + e.what());
  }
}

ProgressFn ThrottledProgress(const std::string& label, const LogFn& log) {
  if (!log) return {};
  auto last = std::make_shared<Clock::time_point>(Clock::now());
  return [label, log, last](int done, int total) {
    if (done < total && SecondsSince(*last) < 1.0) return;
    *last = Clock::now();
    log(label + ": " + std::to_string(done) + "/" + std::to_string(total));
  };
}

InProcessTrial::InProcessTrial(TrialSpec spec, int threads, PreplanCache* cache)
    : spec_(std::move(spec)), pool_(threads), cache_(cache) {
  object_ = std::make_unique<Object>(LoadTrialObject(spec_));
  for (int k = 0; k < static_cast<int>(spec_.agents.size()); ++k) {
    hands_.push_back(LoadTrialHand(spec_, k));
  }
  try {
    metric_ = MakeMetric(spec_.metric, spec_.tasks_path);
  } catch (const std::exception& e) {
    throw TrialError(spec_.source + ": trial.metric: " + e.what());
  }
}

std::vector<const HypothesisSet*> InProcessTrial::hypothesis_sets() const {
  std::vector<const HypothesisSet*> sets;
  for (const auto& a : agents_) sets.push_back(&a->hypotheses());
  return sets;
}

TrialRecord InProcessTrial::Run(const LogFn& log) {
  const Clock::time_point t0 = Clock::now();
  const int m = static_cast<int>(spec_.agents.size());
  TrialRecord record;
  record.trial = spec_.id;
  record.method = ToString(spec_.method);
  record.metric = spec_.metric;
  record.object = object_->name();
  record.ps = spec_.ps;
  record.seed = spec_.seed;
  record.agents.resize(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k) {
    AgentRecord& a = record.agents[static_cast<std::size_t>(k)];
    a.id = spec_.agents[static_cast<std::size_t>(k)].id;
    a.hand = hands_[static_cast<std::size_t>(k)].name();
    agents_.push_back(std::make_unique<AgentPlanner>(spec_, k, hands_[static_cast<std::size_t>(k)],
                                                     *object_, metric_, &pool_));
    const Clock::time_point tp = Clock::now();
    const HypothesisSet& set = agents_.back()->Preplan(ThrottledProgress(a.id + " pre-planning", log), cache_);
    a.preplan_seconds = SecondsSince(tp);
    a.hypotheses = static_cast<int>(set.items.size());
    a.candidates = set.candidates;
    if (log) {
      log(a.id + ": kept " + std::to_string(a.hypotheses) + " of " + std::to_string(set.closed) +
          " closed grasps (" + std::to_string(set.candidates) + " approaches)");
    }
  }
  // Turns: agent k decides, executes hypothesis choices_[k]; later agents observe it.
  for (int k = 0; k < m; ++k) {
    AgentRecord& a = record.agents[static_cast<std::size_t>(k)];
    const Clock::time_point td = Clock::now();
    a.decision = agents_[static_cast<std::size_t>(k)]->Decide();
    a.decide_seconds = SecondsSince(td);
    a.choice = a.decision.index;
    choices_.push_back(a.choice);
    if (log) {
      log(a.id + ": " + record.method + " chose hypothesis " + std::to_string(a.choice) +
          " (score " + std::to_string(a.decision.score) + ", " +
          std::to_string(a.decision.evaluations) + " joint grasps evaluated)");
    }
    const Hypothesis& executed =
        agents_[static_cast<std::size_t>(k)]->hypotheses().items[static_cast<std::size_t>(a.choice)];
    for (int later = k + 1; later < m; ++later) {
      agents_[static_cast<std::size_t>(later)]->AddObservation(
          ObserveExecutedGrasp(spec_, *object_, executed, k, later));
    }
  }
  if (log) log("referee: computing GO over " + std::to_string(m) + " agents");
  verdict_ = ScoreTrial(hypothesis_sets(), choices_, metric_, &pool_, spec_.prune);
  record.verdict = verdict_;
  record.seconds = SecondsSince(t0);
  return record;
}

}  // namespace cograsp
