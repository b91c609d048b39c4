#pragma once
/// @file Trial records (result.json, results.jsonl) and the CSV files beside them.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cograsp/planning/hypothesis.h"
#include "cograsp/planning/referee.h"
#include "cograsp/planning/strategy.h"

namespace cograsp {

/// What one agent did in a trial.
struct AgentRecord {
  std::string id;                  ///< agent id.
  std::string hand;                ///< hand name.
  int choice = -1;                 ///< chosen hypothesis index.
  PostPlanningDecision decision;   ///< its score and work.
  int hypotheses = 0;              ///< hypotheses kept.
  int candidates = 0;              ///< approaches the pre-planner tried.
  double preplan_seconds = 0.0;    ///< pre-planning wall time.
  double decide_seconds = 0.0;     ///< post-planning wall time.
};

/// One trial's outcome, as result.json holds it.
struct TrialRecord {
  std::string trial;            ///< trial id.
  std::string status = "ok";    ///< "ok" or "aborted".
  std::string reason;           ///< why it was aborted (empty when ok).
  std::string method;           ///< DI | DA | DE.
  std::string metric;           ///< task name or NTS.
  std::string object;           ///< object name.
  double ps = 0.5;              ///< P_S.
  std::uint64_t seed = 0;       ///< trial seed.
  std::vector<AgentRecord> agents;  ///< in turn order.
  RefereeVerdict verdict;       ///< GO and the score (when ok).
  double seconds = 0.0;         ///< wall time of the whole trial.
  nlohmann::json extra = nlohmann::json::object();  ///< e.g. latencies of a DDS run.
};

/// The result.json object (schema in common/planning/README.md).
nlohmann::json ToJson(const TrialRecord& record);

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
