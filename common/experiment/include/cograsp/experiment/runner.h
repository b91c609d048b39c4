#pragma once
/// @file Running many trials in one process, resumably: results.jsonl is read
/// back (a torn last line is dropped with a warning), trials already done are
/// skipped, and every new record is appended with one write.

#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cograsp/experiment/experiment.h"
#include "cograsp/model/hand.h"
#include "cograsp/model/object.h"
#include "cograsp/planning/engine.h"
#include "cograsp/planning/metric.h"
#include "cograsp/planning/preplanner.h"
#include "cograsp/planning/result.h"
#include "cograsp/planning/strategy.h"
#include "cograsp/planning/trial.h"
#include "cograsp/planning/worker_pool.h"

namespace cograsp {

/// A line of progress or a warning (stderr in the tools).
using ExperimentLog = std::function<void(const std::string&)>;

/// The records of a results.jsonl file.
struct ResultsFile {
  std::vector<nlohmann::json> records;  ///< every well-formed line, in file order.
  std::set<std::string> done;           ///< ids of records with status "ok".
  int bad_lines = 0;                    ///< lines that were not JSON objects (dropped).
};

/// Reads @p path (missing file: empty). A line that does not parse (e.g. a torn
/// last line) is dropped and reported through @p warn.
ResultsFile ReadResults(const std::string& path, const ExperimentLog& warn = {});

/// If @p path does not end with a newline (torn last line), appends one, so
/// that the next appended record starts on its own line.
void TerminateLastLine(const std::string& path);

/// Runs trials in one process with one PreplanCache, sharing what does not
/// depend on the repetition: hypothesis sets (per object, hand, pre-planner,
/// metric, N and, when the sampler is seeded, seed), the first agent's decision
/// (it has observed nothing: per set, method, P_S) and GO (per sets and metric).
/// Every value is the one InProcessTrial computes (tests compare them).
class ExperimentRunner {
 public:
  /// @p threads for the worker pool (0 = all cores).
  explicit ExperimentRunner(int threads = 0);

  /// Runs one trial; returns its result.json object (planning README schema)
  /// plus "experiment" (= @p tags), "memoized" {go, first_decision}, and for NTS
  /// trials "task_qualities" {task: {go, achieved}} (the rho of the epsilon-planned
  /// GO and chosen grasps under every task of the library); with
  /// tags.estimate_correlation, "q1_qt" (how well agent 1's own-hand matrix
  /// predicts the true one). @throws std::runtime_error on bad input.
  nlohmann::json Run(const TrialSpec& spec, const nlohmann::json& tags = nlohmann::json::object());

  /// The rho under every task of the library of the tuples @p go and @p choices
  /// of @p spec's hypothesis sets ({task: {go, achieved}}): what an epsilon (NTS)
  /// trial's grasps are worth for each task. Rebuilds (and keeps) the sets.
  nlohmann::json TaskQualities(const TrialSpec& spec, const Tuple& go, const Tuple& choices);

 private:
  void PrepareSets(const TrialSpec& spec, std::vector<const HypothesisSet*>* sets,
                   std::vector<const Hand*>* hands, std::vector<std::string>* keys,
                   TrialRecord* record);
  const Object& ObjectFor(const TrialSpec& spec);
  const Hand& HandFor(const TrialSpec& spec, int k);
  const GraspMetric& MetricFor(const std::string& name, const std::string& tasks_path);
  std::vector<std::string> TaskNames(const std::string& tasks_path);

  WorkerPool pool_;
  PreplanCache cache_;
  std::map<std::string, std::unique_ptr<Object>> objects_;
  std::map<std::string, std::unique_ptr<Hand>> hands_;
  std::map<std::string, std::unique_ptr<GraspMetric>> metrics_;
  std::map<std::string, std::unique_ptr<HypothesisSet>> sets_;
  std::map<std::string, PostPlanningDecision> first_decisions_;
  struct GoEntry {
    TupleChoice go;
    double go_epsilon = 0.0;
  };
  std::map<std::string, GoEntry> go_;
};

/// What a batch did.
struct BatchSummary {
  int total = 0;      ///< trials planned.
  int skipped = 0;    ///< already in results.jsonl.
  int run = 0;        ///< evaluated now.
  int failed = 0;     ///< threw (logged, recorded as aborted).
  double seconds = 0.0;  ///< wall time.
};

/// For every ok NTS record of @p trials in @p results_path without
/// "task_qualities" (e.g. from a DDS run), appends the record again with them
/// (the last ok record of an id wins). Returns the number appended.
int AugmentResults(const std::vector<PlannedTrial>& trials, const std::string& results_path,
                   int threads, const ExperimentLog& log);

/// Runs every trial of @p trials not yet in @p results_path (appending each
/// record as it finishes), logging progress (done / total, elapsed, time left).
BatchSummary RunBatch(const std::vector<PlannedTrial>& trials, const std::string& results_path,
                      int threads, const ExperimentLog& log);

}  // namespace cograsp
