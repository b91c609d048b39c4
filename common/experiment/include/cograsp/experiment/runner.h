#pragma once
/// @file Running many trials in one process, resumably: the ResultsJournal of
/// results.jsonl says which trials are done (an ok record); the others run, and
/// every new record is appended with one write.

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cograsp/experiment/experiment.h"
#include "cograsp/planning/result.h"
#include "cograsp/planning/trial.h"
#include "cograsp/planning/trial_cache.h"
#include "cograsp/planning/worker_pool.h"

namespace cograsp {

/// A line of progress or a warning (stderr in the tools).
using ExperimentLog = std::function<void(const std::string&)>;

/// Runs trials in one process as TrialSessions sharing one TrialCache: loaded
/// files, hypothesis sets (by HypothesisKey), the first agent's decision and GO
/// are computed once. Every value is the one a lone TrialSession computes.
class ExperimentRunner {
 public:
  /// @p threads for the worker pool (0 = all cores).
  explicit ExperimentRunner(int threads = 0);

  /// Runs one trial; its record carries @p tags as "experiment", and with
  /// tags.estimate_correlation, "q1_qt" (how well agent 1's own-hand matrix
  /// predicts the true one). @throws std::runtime_error on bad input.
  TrialRecord Run(const TrialSpec& spec, const nlohmann::json& tags = nlohmann::json::object());

  /// The shared cache (tests look at it).
  const TrialCache& cache() const { return cache_; }

 private:
  WorkerPool pool_;
  TrialCache cache_;
};

/// What a batch did.
struct BatchSummary {
  int total = 0;      ///< trials planned.
  int skipped = 0;    ///< already in results.jsonl.
  int run = 0;        ///< evaluated now.
  int failed = 0;     ///< threw (logged, recorded as aborted).
  double seconds = 0.0;  ///< wall time.
};

/// Runs every trial of @p trials not done in @p results_path nor in the
/// read-only journals @p earlier (appending each record to @p results_path as
/// it finishes; aborted trials run again as a new attempt), logging progress
/// (done / total, elapsed, time left).
BatchSummary RunBatch(const std::vector<PlannedTrial>& trials, const std::string& results_path,
                      int threads, const ExperimentLog& log,
                      const std::vector<std::string>& earlier = {});

}  // namespace cograsp
