#include "cograsp/experiment/runner.h"

#include <chrono>
#include <cmath>
#include <cstdio>


#include "cograsp/experiment/statistics.h"
#include "cograsp/planning/engine.h"
#include "cograsp/planning/matrices.h"
#include "cograsp/planning/trial_session.h"

namespace cograsp {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string Duration(double s) {
  char buf[32];
  const long t = std::lround(s);
  std::snprintf(buf, sizeof(buf), "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  return buf;
}

// How well the first agent's own-hand matrix Q_1 predicts the true one Q_T:
// the correlation of their row maxima, and of their entries when both are N x N.
nlohmann::json OwnAndTrueCorrelation(TrialSession& session) {
  const auto sets = session.hypothesis_sets();
  const QualityMatrix qt =
      EvaluateAllPairs(TrueHandsOracle({sets[0], sets[1]}, session.metric(), session.pool()));
  const QualityMatrix q1 = EvaluateAllPairs(OwnHandOracle(sets[0], {}, session.metric(), session.pool()));
  nlohmann::json c = {{"row_best_correlation", PearsonCorrelation(RowMaxima(q1), RowMaxima(qt))}};
  if (q1.rows == qt.rows && q1.cols == qt.cols) {
    std::vector<double> a, b;
    for (std::size_t i = 0; i < qt.values.size(); ++i) {
      a.push_back(q1.values[i].rho);
      b.push_back(qt.values[i].rho);
    }
    c["entry_correlation"] = PearsonCorrelation(a, b);
  }
  return c;
}

TrialRecord AbortedRecord(const PlannedTrial& t, const std::string& why) {
  TrialRecord r;
  r.trial = t.id;
  r.status = "aborted";
  r.reason = why;
  r.extra["experiment"] = t.tags;
  return r;
}

}  // namespace

ExperimentRunner::ExperimentRunner(int threads) : pool_(threads) {}

TrialRecord ExperimentRunner::Run(const TrialSpec& spec, const nlohmann::json& tags) {
  const Clock::time_point t0 = Clock::now();
  TrialSession session(spec, &cache_, &pool_);
  TrialRecord record = session.Run();
  record.extra["experiment"] = tags;
  if (tags.value("estimate_correlation", false)) {
    record.extra["q1_qt"] = OwnAndTrueCorrelation(session);
  }
  record.seconds = SecondsSince(t0);
  return record;
}

BatchSummary RunBatch(const std::vector<PlannedTrial>& trials, const std::string& results_path,
                      int threads, const ExperimentLog& log,
                      const std::vector<std::string>& earlier) {
  const Clock::time_point t0 = Clock::now();
  BatchSummary s;
  s.total = static_cast<int>(trials.size());
  ResultsJournal journal(results_path, earlier, log);
  std::vector<const PlannedTrial*> todo;
  for (const auto& t : trials) {
    if (journal.done(t.id)) {
      ++s.skipped;
    } else {
      todo.push_back(&t);
    }
  }
  if (log) {
    log(std::to_string(s.total) + " trials: " + std::to_string(s.skipped) + " already in " +
        results_path + ", " + std::to_string(todo.size()) + " to run");
  }
  ExperimentRunner runner(threads);
  for (std::size_t i = 0; i < todo.size(); ++i) {
    const PlannedTrial& t = *todo[i];
    TrialRecord record;
    try {
      record = runner.Run(ParseTrial(t.yaml, t.id + ".yaml"), t.tags);
    } catch (const std::exception& e) {
      ++s.failed;
      record = AbortedRecord(t, e.what());
      if (log) log("trial " + t.id + " failed: " + e.what());
    }
    journal.Append(&record);
    ++s.run;
    if (log) {
      const double elapsed = SecondsSince(t0);
      const double left = elapsed / static_cast<double>(i + 1) * static_cast<double>(todo.size() - i - 1);
      char q[96] = "";
      if (record.ok()) {
        std::snprintf(q, sizeof(q), "achieved %.5g, GO %.5g", record.verdict.achieved.rho,
                      record.verdict.go.quality.rho);
      }
      log("[" + std::to_string(s.skipped + static_cast<int>(i) + 1) + "/" + std::to_string(s.total) +
          "] " + t.id + ": " + q + "  elapsed " + Duration(elapsed) + ", left ~" + Duration(left));
    }
  }
  s.seconds = SecondsSince(t0);
  return s;
}

}  // namespace cograsp
