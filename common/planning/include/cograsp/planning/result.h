#pragma once
/// @file The typed trial record and its views: result.json, a results.jsonl
/// line (docs/schema/trial_record.schema.json), the journal that reads them
/// back, and the CSV files beside them.

#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cograsp/planning/hypothesis.h"
#include "cograsp/planning/referee.h"
#include "cograsp/planning/strategy.h"
#include "cograsp/planning/trial.h"

namespace cograsp {

/// What one agent did in a trial.
struct AgentRecord {
  std::string id;                  ///< agent id.
  std::string hand;                ///< hand name.
  int choice = -1;                 ///< chosen hypothesis index.
  PostPlanningDecision decision;   ///< its score and work.
  int hypotheses = 0;              ///< hypotheses kept.
  int force_closure = 0;           ///< of those, single-hand force closure (epsilon > 0).
  int candidates = 0;              ///< approaches the pre-planner tried.
  double preplan_seconds = 0.0;    ///< pre-planning wall time.
  double decide_seconds = 0.0;     ///< post-planning wall time.
};

/// The version of the record's JSON layout (docs/schema/trial_record.schema.json).
constexpr int kTrialRecordSchemaVersion = 2;

/// The quality under one task of an epsilon (NTS) trial's grasps.
struct TaskQualityRecord {
  double go = 0.0;        ///< rho of the GO tuple under the task.
  double achieved = 0.0;  ///< rho of the chosen tuple under the task.
};

/// What a trial took from an earlier trial of the same process (TrialCache).
struct ReuseRecord {
  bool go = false;              ///< GO was memoized.
  bool first_decision = false;  ///< the first agent's decision was memoized.
};

/// One trial attempt's outcome: result.json, a results.jsonl line, the DDS
/// TrialResult and the report are views of it.
struct TrialRecord {
  int schema_version = kTrialRecordSchemaVersion;  ///< JSON layout version.
  std::string trial;            ///< trial id.
  int attempt = 1;              ///< 1 + earlier records of this id in the journal.
  std::string status = "ok";    ///< "ok" or "aborted".
  std::string reason;           ///< why it was aborted (empty when ok).
  std::string method;           ///< DI | DA | DE.
  std::string metric;           ///< task name or NTS.
  std::string object;           ///< object name.
  double ps = 0.5;              ///< P_S.
  std::uint64_t seed = 0;       ///< trial seed.
  ObjectPlacement placement;    ///< the object's drawn placement (PlacementOf).
  std::vector<AgentRecord> agents;  ///< in turn order.
  RefereeVerdict verdict;       ///< GO and the score (when ok).
  /// NTS trials: the GO and chosen tuples under every task of the library.
  std::map<std::string, TaskQualityRecord> task_qualities;
  ReuseRecord reused;           ///< memoized parts (experiment runner).
  double seconds = 0.0;         ///< wall time of the whole trial.
  /// Keys of other layers: "experiment" tags, DDS latencies, "runner", "q1_qt".
  nlohmann::json extra = nlohmann::json::object();

  bool ok() const { return status == "ok"; }  ///< status is "ok".
};

/// force_closure / hypotheses of @p a; 0 when it kept none.
double ForceClosureFraction(const AgentRecord& a);

/// The result.json object (docs/schema/trial_record.schema.json).
nlohmann::json ToJson(const TrialRecord& record);

/// The record of a result.json object or results.jsonl line; keys it does not
/// know go to `extra`. @throws std::runtime_error naming the key that is wrong.
TrialRecord TrialRecordFromJson(const nlohmann::json& j);

/// A line of progress or a warning.
using JournalLog = std::function<void(const std::string&)>;

/// A results.jsonl file: one record per trial attempt, appended with one
/// write. One rule for "done": the trial has an ok record. Aborted trials run
/// again on resume, and the new record's attempt counts the earlier ones.
class ResultsJournal {
 public:
  /// Reads @p path (missing file: empty). A line that is not a record (e.g. a
  /// torn last line) is dropped and reported through @p warn; a torn last
  /// line is terminated so the next record starts on its own line.
  explicit ResultsJournal(std::string path, const JournalLog& warn = {});
  /// As above; the records of @p earlier (read-only journals, e.g. the
  /// experiment's own when this is one shard's) also count for done() and the
  /// attempt numbers, but are not in records().
  ResultsJournal(std::string path, const std::vector<std::string>& earlier, const JournalLog& warn);

  /// True when @p trial has an ok record.
  bool done(const std::string& trial) const { return done_.count(trial) > 0; }
  /// Ids of trials with an ok record.
  const std::set<std::string>& done_ids() const { return done_; }
  /// The attempt number the next record of @p trial gets.
  int NextAttempt(const std::string& trial) const;
  /// Sets @p record's attempt and appends it.
  void Append(TrialRecord* record);
  /// Every record read or appended, in file order.
  const std::vector<TrialRecord>& records() const { return records_; }
  /// The last ok record of each trial id.
  std::map<std::string, const TrialRecord*> LastOk() const;
  /// Lines dropped while reading.
  int bad_lines() const { return bad_lines_; }
  /// The file.
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::vector<TrialRecord> records_;
  std::set<std::string> done_;
  std::map<std::string, int> attempts_;
  int bad_lines_ = 0;
};

/// Writes @p value to @p path atomically (temporary file, fsync, rename).
/// @throws std::runtime_error naming the file.
void WriteJsonFile(const std::string& path, const nlohmann::json& value);

/// Appends @p value as one line to @p path with a single write(2) on an
/// O_APPEND descriptor, then fsync: concurrent or interrupted writers never
/// leave a torn line. @throws std::runtime_error naming the file.
void AppendJsonLine(const std::string& path, const nlohmann::json& value);

/// index, x, y, z, qw, qx, qy, qz, rho, signed, epsilon, contacts — one row per hypothesis.
void WriteHypothesesCsv(const std::string& path, const HypothesisSet& set);

}  // namespace cograsp
