#pragma once
// Internal: the referee's replay page, RESULTS/<trial>/replay.html, written
// after result.json and results.jsonl (common/replay draws it).

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cograsp/model/hand.h"
#include "cograsp/model/object.h"
#include "cograsp/planning/hypothesis.h"
#include "cograsp/planning/result.h"
#include "cograsp/planning/trial.h"
#include "cograsp/planning/worker_pool.h"

namespace cograsp {

class GraspMetric;

/// What the referee knew of one trial when it ended (ok or aborted). Pointers
/// are not owned and must outlive WriteRefereeReplay.
struct RefereeTrace {
  const TrialSpec* spec = nullptr;
  const Object* object = nullptr;
  const std::vector<Hand>* hands = nullptr;  ///< true hands, in turn order.
  const GraspMetric* metric = nullptr;
  WorkerPool* pool = nullptr;                ///< for the heatmap of two agents.
  /// Per agent id: its hypotheses rebuilt with its true hand (absent: none arrived).
  std::map<std::string, const HypothesisSet*> sets;
  /// Per agent id: the hypothesis it executed (absent: it did not execute).
  std::map<std::string, int> executed;
  /// Per agent id: the last AgentStatus state the referee saw (e.g. "EXECUTED")
  /// and its message.
  std::map<std::string, std::pair<std::string, std::string>> states;
  /// Per agent id: reception minus source time of its Hypotheses / ExecutedGrasp.
  std::map<std::string, double> hypotheses_latency, executed_latency;
};

/// The name of an msg::AgentState value as the page shows it ("PREPLANNING").
std::string AgentStateName(int state);

/// Writes the replay page of @p record (as recorded in result.json) to @p path:
/// every agent with the hypotheses that arrived and the grasp it executed, the
/// observations later agents received (redrawn from the seed), GO and, for two
/// agents of an ok trial, the true-hands heatmap; the timeline from what the
/// referee measured. Never throws: returns false after logging a warning
/// through @p warn (no viewer in this build, a file error, bad data).
bool WriteRefereeReplay(const std::string& path, const RefereeTrace& trace,
                        const TrialRecord& record,
                        const std::function<void(const std::string&)>& warn);

}  // namespace cograsp
