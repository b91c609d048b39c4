#pragma once
/// @file Conversions between the planning library's types and the DDS messages
/// of DESIGN §8. Numbers cross as they are (poses as the 7 numbers of a
/// PoseVector, joints and contacts as doubles), so that both ends rebuild the
/// very same hypotheses.

#include <cstdint>
#include <string>
#include <vector>

#include "cograsp/msg/AgentStatus.h"
#include "cograsp/msg/ExecutedGrasp.h"
#include "cograsp/msg/Hypotheses.h"
#include "cograsp/msg/Observation.h"
#include "cograsp/msg/TrialResult.h"
#include "cograsp/msg/TrialSpec.h"
#include "cograsp/planning/agent_planner.h"
#include "cograsp/planning/result.h"
#include "cograsp/planning/trial.h"
#include "cograsp/planning/worker_pool.h"

namespace cograsp {

/// The trial spec message: the trial's fields for readers (ROS 2 tools) and,
/// in options_json, the trial file's text and path, from which agents rebuild
/// the identical TrialSpec. @p hands: each agent's expected hand (turn order).
msg::TrialSpec ToTrialSpecMessage(const TrialSpec& spec, const std::string& yaml_text,
                                  std::uint32_t attempt, const Object& object,
                                  const std::vector<Hand>& hands);

/// The TrialSpec a spec message carries (ParseTrial of its text).
/// @throws TrialError naming the message's trial.
TrialSpec FromTrialSpecMessage(const msg::TrialSpec& message);

/// An agent's hypotheses as published for the referee.
msg::Hypotheses ToHypothesesMessage(const std::string& trial_id, std::uint32_t attempt,
                                    const std::string& agent_id, const HypothesisSet& set,
                                    double preplan_seconds);

/// The referee's copy of an agent's hypotheses, rebuilt with the true hand:
/// contacts, wrenches, support tables and single-hand quality (spread over
/// @p pool's threads if given; the same result either way). The single-hand
/// epsilon of a task metric, which scoring never uses, is the agent's
/// (`quality_nts`) rather than a hull per hypothesis.
/// @throws std::invalid_argument on malformed numbers (naming the field).
HypothesisSet FromHypothesesMessage(const msg::Hypotheses& message, const Hand& hand,
                                    const Object& object, const GraspMetric& metric,
                                    WorkerPool* pool = nullptr);

/// The executed grasp (ground truth for the referee).
msg::ExecutedGrasp ToExecutedGraspMessage(const std::string& trial_id, std::uint32_t attempt,
                                          const std::string& agent_id, int index,
                                          const Hypothesis& executed, double postplan_seconds);

/// An observation for one later agent.
msg::Observation ToObservationMessage(const std::string& trial_id, std::uint32_t attempt,
                                      const TrialSpec& spec, const ObservedGrasp& seen);

/// The ObservedGrasp an observation message carries (agent ids mapped to turn indices).
/// @throws std::invalid_argument for an unknown agent id or malformed numbers.
ObservedGrasp FromObservationMessage(const msg::Observation& message, const TrialSpec& spec);

/// The trial result message (the record's JSON included in full).
msg::TrialResult ToTrialResultMessage(const TrialRecord& record, std::uint32_t attempt,
                                      const nlohmann::json& record_json);

/// The turn index of @p agent_id in @p spec, or -1.
int AgentIndex(const TrialSpec& spec, const std::string& agent_id);

}  // namespace cograsp
