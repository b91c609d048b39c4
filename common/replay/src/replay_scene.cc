// The scene JSON of a replay page (schema in common/replay/README.md) and the
// adapter that fills its input from a cograsp-plan trial.
#include <cmath>
#include <map>
#include <stdexcept>

#include "cograsp/model/scene_export.h"
#include "cograsp/planning/agent_planner.h"
#include "cograsp/planning/engine.h"
#include "cograsp/planning/trial_session.h"
#include "cograsp/planning/result.h"
#include "cograsp/replay/replay.h"

namespace cograsp {
namespace {

using nlohmann::json;

// Positions to 10 micrometres and unit quantities to 1e-5 keep the page small;
// the viewer draws in single precision anyway.
double Round(double x) {
  if (!std::isfinite(x)) return 0.0;
  return std::round(x * 1e5) / 1e5;
}

// A quality value as JSON: null for -infinity (collision's signed quality).
json Quality(double x) { return std::isfinite(x) ? json(Round(x)) : json(nullptr); }

json Vec3(const Eigen::Vector3d& v) { return {Round(v.x()), Round(v.y()), Round(v.z())}; }

json Pose(const Eigen::Isometry3d& X) {
  const PoseVector v = ToPoseVector(X);
  json out = json::array();
  for (int i = 0; i < 7; ++i) out.push_back(Round(v[i]));
  return out;
}

json Mesh(const TriangleMesh& mesh) {
  json vertices = json::array(), triangles = json::array();
  for (int v = 0; v < mesh.vertices.cols(); ++v) {
    for (int r = 0; r < 3; ++r) vertices.push_back(Round(mesh.vertices(r, v)));
  }
  for (int t = 0; t < mesh.triangles.cols(); ++t) {
    for (int r = 0; r < 3; ++r) triangles.push_back(mesh.triangles(r, t));
  }
  return {{"vertices", vertices}, {"triangles", triangles}};
}

const char* StatusName(JointStatus status) {
  switch (status) {
    case JointStatus::kOk:
      return "ok";
    case JointStatus::kCollision:
      return "collision";
    case JointStatus::kNotClosure:
      break;
  }
  return "not_closure";
}

// The links of a hand that have geometry, each as a mesh in its own frame L.
struct HandGeometry {
  std::vector<int> links;  // indices into Hand::links()
  json value;
};

HandGeometry DescribeHand(const Hand& hand) {
  HandGeometry out;
  json links = json::array();
  for (int l = 0; l < static_cast<int>(hand.links().size()); ++l) {
    if (hand.links()[static_cast<std::size_t>(l)].geometries.empty()) continue;
    out.links.push_back(l);
    json link = Mesh(LinkSurface(hand, l));
    link["name"] = hand.links()[static_cast<std::size_t>(l)].name;
    links.push_back(link);
  }
  out.value = {{"name", hand.name()}, {"links", links}};
  return out;
}

// X_OL of every link with geometry, in HandGeometry order.
json LinkPoses(const Hand& hand, const HandGeometry& geometry, const HandState& state) {
  const std::vector<Eigen::Isometry3d> X_OL = hand.LinkPoses(state);
  json out = json::array();
  for (int l : geometry.links) out.push_back(Pose(X_OL[static_cast<std::size_t>(l)]));
  return out;
}

json DescribeHypothesis(const Hand& hand, const HandGeometry& geometry, const Hypothesis& h) {
  json contacts = json::array();
  for (std::size_t c = 0; c < h.contacts.size(); ++c) {
    contacts.push_back({{"p", Vec3(h.contacts[c].position)},
                        {"n", Vec3(h.contacts[c].normal)},
                        {"mu", Round(h.contacts[c].friction)},
                        {"link", c < h.contact_links.size() ? h.contact_links[c] : ""}});
  }
  return {{"X_OP", Pose(h.state.X_OP)},
          {"X_OL", LinkPoses(hand, geometry, h.state)},
          {"rho", Quality(h.single.rho)},
          {"signed", Quality(h.single.signed_quality)},
          {"status", StatusName(h.single.status)},
          {"epsilon", Quality(h.epsilon)},
          {"contacts", contacts}};
}

void CheckIndex(int index, std::size_t size, const std::string& what) {
  if (index < -1 || index >= static_cast<int>(size)) {
    throw std::invalid_argument("replay: " + what + " " + std::to_string(index) + " out of " +
                                std::to_string(size) + " hypotheses");
  }
}

}  // namespace

json BuildReplayJson(const ReplayInput& input) {
  if (input.object == nullptr) throw std::invalid_argument("replay: no object");
  json scene;
  scene["format"] = "cograsp-replay/1";
  scene["record"] = input.record;
  scene["quality_label"] = input.quality_label;
  json object = Mesh(input.object->mesh());
  object["name"] = input.object->name();
  object["center"] = Vec3(input.object->center());
  object["max_radius"] = Round(input.object->max_radius());
  scene["object"] = object;

  // Hands are described once per hand name (mixed hands: one entry each).
  std::map<std::string, int> hand_index;
  std::vector<HandGeometry> geometries;
  json hands = json::array();
  json agents = json::array();
  for (std::size_t k = 0; k < input.agents.size(); ++k) {
    const ReplayAgent& agent = input.agents[k];
    json a = {{"id", agent.id}, {"choice", agent.choice}, {"hand", nullptr},
              {"hypotheses", json::array()}, {"observations", json::array()}};
    if (agent.hand != nullptr) {
      auto [it, added] = hand_index.emplace(agent.hand->name(), static_cast<int>(hands.size()));
      if (added) {
        geometries.push_back(DescribeHand(*agent.hand));
        hands.push_back(geometries.back().value);
      }
      a["hand"] = it->second;
      const HandGeometry& geometry = geometries[static_cast<std::size_t>(it->second)];
      if (agent.hypotheses != nullptr) {
        CheckIndex(agent.choice, agent.hypotheses->items.size(), "agent " + agent.id + " choice");
        for (const Hypothesis& h : agent.hypotheses->items) {
          a["hypotheses"].push_back(DescribeHypothesis(*agent.hand, geometry, h));
        }
      }
      a["candidates"] = agent.hypotheses ? agent.hypotheses->candidates : 0;
    }
    agents.push_back(a);
  }
  // Observations are drawn with the observed agent's hand at the observed pose and
  // the joints it executed with: the ghost of what the later agent believed.
  for (std::size_t k = 0; k < input.agents.size(); ++k) {
    for (const ReplayObservation& seen : input.agents[k].observations) {
      if (seen.observed_agent < 0 || seen.observed_agent >= static_cast<int>(input.agents.size())) {
        continue;
      }
      const ReplayAgent& observed = input.agents[static_cast<std::size_t>(seen.observed_agent)];
      json o = {{"of", seen.observed_agent}, {"X_OP", Pose(FromPoseVector(seen.pose))}};
      if (observed.hand != nullptr && observed.hypotheses != nullptr && observed.choice >= 0) {
        HandState state = observed.hypotheses->items[static_cast<std::size_t>(observed.choice)].state;
        state.X_OP = FromPoseVector(seen.pose);
        const int h = agents[static_cast<std::size_t>(seen.observed_agent)]["hand"].get<int>();
        o["X_OL"] = LinkPoses(*observed.hand, geometries[static_cast<std::size_t>(h)], state);
      }
      agents[k]["observations"].push_back(o);
    }
  }
  scene["hands"] = hands;
  if (!input.timeline.is_null()) scene["timeline"] = input.timeline;
  scene["agents"] = agents;

  scene["go"] = nullptr;
  if (!input.go.empty()) {
    if (input.go.size() != input.agents.size()) {
      throw std::invalid_argument("replay: GO tuple has " + std::to_string(input.go.size()) +
                                  " entries for " + std::to_string(input.agents.size()) +
                                  " agents");
    }
    for (std::size_t k = 0; k < input.go.size(); ++k) {
      const HypothesisSet* set = input.agents[k].hypotheses;
      CheckIndex(input.go[k], set ? set->items.size() : 0, "GO index of " + input.agents[k].id);
    }
    scene["go"] = {{"tuple", input.go}};
  }

  scene["matrix"] = nullptr;
  if (input.matrix != nullptr && input.matrix->rows > 0 && input.matrix->cols > 0) {
    json rho = json::array(), status = json::array(), signed_quality = json::array();
    for (const JointQuality& q : input.matrix->values) {
      rho.push_back(Quality(q.rho));
      signed_quality.push_back(Quality(q.signed_quality));
      status.push_back(StatusName(q.status));
    }
    scene["matrix"] = {{"rows", input.matrix->rows}, {"cols", input.matrix->cols},
                       {"row_agent", 0},           {"col_agent", 1},
                       {"rho", rho},               {"signed", signed_quality},
                       {"status", status}};
  }
  return scene;
}

void AddRedrawnObservations(const TrialSpec& spec, const Object& object, ReplayInput* input) {
  // Each (observed, recipient) pair has its own stream of the trial seed, so
  // this is the very pose the agent received, in-process or over DDS.
  for (std::size_t k = 0; k < input->agents.size(); ++k) {
    const ReplayAgent& executed = input->agents[k];
    if (executed.choice < 0 || executed.hypotheses == nullptr) continue;
    const Hypothesis& h = executed.hypotheses->items[static_cast<std::size_t>(executed.choice)];
    for (std::size_t later = k + 1; later < input->agents.size(); ++later) {
      const ObservedGrasp seen =
          ObserveExecutedGrasp(spec, object, h, static_cast<int>(k), static_cast<int>(later));
      input->agents[later].observations.push_back({static_cast<int>(k), seen.pose});
    }
  }
}

ReplayInput ReplayInputFromTrial(const TrialSession& trial, const TrialRecord& record,
                                 const QualityMatrix* matrix) {
  ReplayInput input;
  input.object = &trial.object();
  input.matrix = matrix;
  input.record = ToJson(record);
  input.quality_label =
      trial.metric().is_epsilon() ? std::string("epsilon") : "rho " + trial.metric().name();
  const auto sets = trial.hypothesis_sets();
  const std::vector<int>& choices = trial.choices();
  for (std::size_t k = 0; k < trial.spec().agents.size(); ++k) {
    ReplayAgent agent;
    agent.id = trial.spec().agents[k].id;
    agent.hand = k < trial.hands().size() ? trial.hands()[k] : nullptr;
    agent.hypotheses = k < sets.size() ? sets[k] : nullptr;
    agent.choice = k < choices.size() ? choices[k] : -1;
    input.agents.push_back(agent);
  }
  // The observations Run passed on, redrawn.
  AddRedrawnObservations(trial.spec(), trial.object(), &input);
  if (record.status == "ok" && trial.verdict().go.tuple.size() == input.agents.size()) {
    input.go = trial.verdict().go.tuple;
  }
  return input;
}

void WriteTrialReplay(TrialSession& trial, const TrialRecord& record, const std::string& path,
                      const QualityMatrix* qt) {
  QualityMatrix own;
  const auto sets = trial.hypothesis_sets();
  if (qt == nullptr && sets.size() == 2 && record.status == "ok") {
    TrueHandsOracle oracle({sets[0], sets[1]}, trial.metric(), trial.pool());
    own = EvaluateAllPairs(oracle);
    qt = &own;
  }
  WriteReplayHtml(path, BuildReplayJson(ReplayInputFromTrial(trial, record, qt)));
}

}  // namespace cograsp
