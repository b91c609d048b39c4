#pragma once
/// @file Conversions between the planning library's types and the DDS messages
/// of DESIGN §8. Numbers cross as they are (poses as the 7 numbers of a
/// PoseVector, joints and contacts as doubles), so that both ends rebuild the
/// very same hypotheses.

#include <cstdint>
#include <map>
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

/// The trial spec message: every option of @p spec that changes a result, as
/// typed fields, with the object's and task library's checksums.
/// @p hands: each agent's expected hand (turn order).
/// @throws std::runtime_error when the task library cannot be read.
msg::TrialSpec ToTrialSpecMessage(const TrialSpec& spec, std::uint32_t attempt,
                                  const Object& object, const std::vector<Hand>& hands);

/// The TrialSpec a spec message announces, from its typed fields alone. The
/// object and task library are found locally (LocalConfigPath) and the task
/// library is verified against tasks_checksum (the object's checksum needs the
/// loaded mesh: the caller verifies it). Hand paths come from @p hand_paths
/// (agent id -> local hand file); other agents' hand_path stays "".
/// source is "trial spec 'ID'". Every field is validated as ParseTrial does.
/// @throws TrialError "trial spec 'ID': FIELD: problem".
TrialSpec FromTrialSpecMessage(const msg::TrialSpec& message,
                               const std::map<std::string, std::string>& hand_paths = {});

/// Where a file the referee named by @p path is on this machine: @p path if it
/// exists; else the part from its last "config/" found through the config
/// search path (cograsp/config/config_path.h); else @p path unchanged.
std::string LocalConfigPath(const std::string& path);

/// The decision report of an agent's AGENT_EXECUTED status.
msg::DecisionReport ToDecisionReport(const PostPlanningDecision& decision, int hypotheses,
                                     int candidates, double preplan_seconds,
                                     double decide_seconds,
                                     const std::vector<double>& observation_latencies);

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

/// The trial result message: the record's typed fields. go_is_bound is false:
/// the referee computes GO exactly (ArgMaxTuple, with or without pruning).
/// @p observation_latencies: agent id -> median latency of the observations it
/// received (agents absent from it report 0).
msg::TrialResult ToTrialResultMessage(
    const TrialRecord& record, std::uint32_t attempt,
    const std::map<std::string, double>& observation_latencies = {});

/// The turn index of @p agent_id in @p spec, or -1.
int AgentIndex(const TrialSpec& spec, const std::string& agent_id);

}  // namespace cograsp
