// The referee's replay page: a ReplayInput from the referee's rebuilt sets, the
// executed indices and the record, plus the timeline of what it measured.
#include "referee_replay.h"

#include <exception>

#include "cograsp/planning/engine.h"
#include "cograsp/planning/matrices.h"
#include "cograsp/planning/metric.h"
#include "cograsp/protocol/convert.h"
#include "cograsp/replay/replay.h"

namespace cograsp {

std::string AgentStateName(int state) {
  switch (state) {
    case msg::AGENT_STARTING:
      return "STARTING";
    case msg::AGENT_IDLE:
      return "IDLE";
    case msg::AGENT_PREPLANNING:
      return "PREPLANNING";
    case msg::AGENT_READY:
      return "READY";
    case msg::AGENT_POSTPLANNING:
      return "POSTPLANNING";
    case msg::AGENT_EXECUTED:
      return "EXECUTED";
    case msg::AGENT_FAILED:
      return "FAILED";
    case msg::AGENT_SHUTDOWN:
      return "SHUTDOWN";
  }
  return "UNKNOWN";
}

namespace {

// A map entry or null JSON.
template <class Map>
nlohmann::json ValueOr(const Map& map, const std::string& id) {
  const auto it = map.find(id);
  return it == map.end() ? nlohmann::json(nullptr) : nlohmann::json(it->second);
}

ReplayInput RefereeReplayInput(const RefereeTrace& trace, const TrialRecord& record,
                               QualityMatrix* heatmap) {
  const TrialSpec& spec = *trace.spec;
  ReplayInput input;
  input.object = trace.object;
  input.record = ToJson(record);
  input.quality_label =
      trace.metric->is_epsilon() ? std::string("epsilon") : "rho " + trace.metric->name();
  nlohmann::json agents = nlohmann::json::array();
  for (std::size_t k = 0; k < spec.agents.size(); ++k) {
    const std::string& id = spec.agents[k].id;
    ReplayAgent agent;
    agent.id = id;
    agent.hand = k < trace.hands->size() ? &(*trace.hands)[k] : nullptr;
    const auto set = trace.sets.find(id);
    agent.hypotheses = set == trace.sets.end() ? nullptr : set->second;
    const auto executed = trace.executed.find(id);
    // An index outside the rebuilt set (an aborted trial's reason) is not drawn.
    if (executed != trace.executed.end() && agent.hypotheses != nullptr &&
        executed->second >= 0 &&
        executed->second < static_cast<int>(agent.hypotheses->items.size())) {
      agent.choice = executed->second;
    }
    input.agents.push_back(agent);
    const auto state = trace.states.find(id);
    agents.push_back(
        {{"id", id},
         {"state", state == trace.states.end() ? nlohmann::json(nullptr)
                                               : nlohmann::json(state->second.first)},
         {"message", state == trace.states.end() ? std::string() : state->second.second},
         {"hypotheses_s", ValueOr(trace.hypotheses_latency, id)},
         {"executed_s", ValueOr(trace.executed_latency, id)}});
  }
  input.timeline = {{"source", "referee"}, {"agents", agents}};
  AddRedrawnObservations(spec, *trace.object, &input);
  if (record.ok() && record.verdict.go.tuple.size() == input.agents.size()) {
    input.go = record.verdict.go.tuple;
  }
  // Two agents of an ok trial: the full true-hands matrix, as cograsp-plan's page.
  if (record.ok() && input.agents.size() == 2 && input.agents[0].hypotheses != nullptr &&
      input.agents[1].hypotheses != nullptr) {
    TrueHandsOracle oracle({input.agents[0].hypotheses, input.agents[1].hypotheses},
                           *trace.metric, trace.pool);
    *heatmap = EvaluateAllPairs(oracle);
    input.matrix = heatmap;
  }
  return input;
}

}  // namespace

bool WriteRefereeReplay(const std::string& path, const RefereeTrace& trace,
                        const TrialRecord& record,
                        const std::function<void(const std::string&)>& warn) {
  if (!ReplayViewerAvailable()) {
    warn("warning: no replay page for trial " + record.trial + " (built without the viewer)");
    return false;
  }
  try {
    QualityMatrix heatmap;
    WriteReplayHtml(path, BuildReplayJson(RefereeReplayInput(trace, record, &heatmap)));
    return true;
  } catch (const std::exception& e) {
    warn("warning: no replay page for trial " + record.trial + ": " + e.what());
    return false;
  }
}

}  // namespace cograsp
