#include "cograsp/planning/trial.h"

#include <cmath>
#include <random>
#include <set>

#include <yaml-cpp/yaml.h>

#include "cograsp/config/config_path.h"
#include "cograsp/config/config_reader.h"
#include "cograsp/quality/task.h"

namespace cograsp {
namespace {

const std::string kTrial = "trial";

[[noreturn]] void ThrowTrialError(const std::string& message) { throw TrialError(message); }

ObservationSpec ParseObservation(const ConfigReader& r, const YAML::Node& node) {
  ObservationSpec o;
  if (!node) return o;
  const std::string key = JoinKey(kTrial, "observation");
  r.CheckKeys(node, key, {"model", "sigma_position", "sigma_rotation_deg", "sigma_contact"});
  o.model = r.Enum<ObservationModel>(node["model"], JoinKey(key, "model"), "model",
                   {{"pose", ObservationModel::kPose}, {"contacts", ObservationModel::kContacts}},
                   o.model);
  const Range non_negative = Range::AtLeast(0.0);
  o.sigma_position = r.Number(node["sigma_position"], JoinKey(key, "sigma_position"),
                              o.sigma_position, non_negative);
  o.sigma_rotation_deg = r.Number(node["sigma_rotation_deg"], JoinKey(key, "sigma_rotation_deg"),
                                  o.sigma_rotation_deg, non_negative);
  o.sigma_contact =
      r.Number(node["sigma_contact"], JoinKey(key, "sigma_contact"), o.sigma_contact, non_negative);
  return o;
}

PreplannerSpec ParsePreplanner(const ConfigReader& r, const YAML::Node& node) {
  PreplannerSpec p;
  if (!node) return p;
  const std::string key = JoinKey(kTrial, "preplanner");
  const std::vector<std::string> kinds = {"primitive", "trajectory"};
  if (node.IsScalar()) {
    p.kind = r.Choice(node, key, "pre-planner", kinds);
    return p;
  }
  r.CheckKeys(node, key,
              {"kind", "rings", "samples_per_ring", "rolls", "standoffs", "density", "jitter"});
  p.kind = r.Choice(node["kind"], key, "pre-planner", kinds);
  const Range positive = Range::AtLeast(1);
  p.rings = r.Integer(node["rings"], JoinKey(key, "rings"), p.rings, positive);
  p.samples_per_ring = r.Integer(node["samples_per_ring"], JoinKey(key, "samples_per_ring"),
                                 p.samples_per_ring, positive);
  p.rolls = r.Integer(node["rolls"], JoinKey(key, "rolls"), p.rolls, positive);
  p.density = r.Number(node["density"], JoinKey(key, "density"), p.density, Range::Above(0.0));
  p.jitter = r.Scalar<bool>(node["jitter"], JoinKey(key, "jitter"), p.jitter);
  if (const YAML::Node standoffs = node["standoffs"]) {
    const std::string skey = JoinKey(key, "standoffs");
    p.standoffs.clear();
    const std::vector<YAML::Node> items = r.ScalarOrList(standoffs, skey);
    for (std::size_t k = 0; k < items.size(); ++k) {
      p.standoffs.push_back(
          r.Number(items[k], skey + "[" + std::to_string(k) + "]", Range::AtLeast(0.0)));
    }
  }
  return p;
}

PlacementSpec ParsePlacement(const ConfigReader& r, const YAML::Node& node) {
  PlacementSpec p;
  if (!node) return p;
  const std::string key = JoinKey(kTrial, "placement");
  r.CheckKeys(node, key, {"yaw_deg", "offset_m"});
  p.yaw_deg = r.Number(node["yaw_deg"], JoinKey(key, "yaw_deg"), p.yaw_deg, Range::Closed(0.0, 180.0));
  p.offset_m = r.Number(node["offset_m"], JoinKey(key, "offset_m"), p.offset_m, Range::Closed(0.0, 1.0));
  return p;
}

AgentSpec ParseAgent(const ConfigReader& r, const YAML::Node& node, const std::string& key) {
  r.CheckKeys(node, key, {"id", "hand"});
  AgentSpec a;
  a.id = r.Id(node["id"], JoinKey(key, "id"));
  a.hand_path = r.ExistingFile(node["hand"], JoinKey(key, "hand"));
  return a;
}

std::vector<AgentSpec> ParseAgents(const ConfigReader& r, const YAML::Node& node) {
  const std::string key = JoinKey(kTrial, "agents");
  if (!node) r.Fail(key, "missing");
  if (!node.IsSequence()) r.Fail(key, "expected a list");
  std::vector<AgentSpec> agents;
  std::set<std::string> ids;
  for (std::size_t k = 0; k < node.size(); ++k) {
    agents.push_back(ParseAgent(r, node[k], IndexKey(key, k)));
    const std::string& id = agents.back().id;
    if (id == "referee" || id == "watch") {
      r.Fail(JoinKey(IndexKey(key, k), "id"),
             "'" + id + "' is reserved (the referee's and the live view's DDS Security enclaves)");
    }
    if (!ids.insert(agents.back().id).second) {
      r.Fail(JoinKey(IndexKey(key, k), "id"), "duplicate agent id '" + agents.back().id + "'");
    }
  }
  if (agents.size() < 2) r.Fail(key, "at least two agents are needed");
  return agents;
}

TimeoutSpec ParseTimeouts(const ConfigReader& r, const YAML::Node& node) {
  TimeoutSpec t;
  if (!node) return t;
  const std::string key = JoinKey(kTrial, "timeouts");
  r.CheckKeys(node, key, {"discovery", "preplan", "turn"});
  const Range positive = Range::Above(0.0);
  t.discovery = r.Number(node["discovery"], JoinKey(key, "discovery"), t.discovery, positive);
  t.preplan = r.Number(node["preplan"], JoinKey(key, "preplan"), t.preplan, positive);
  t.turn = r.Number(node["turn"], JoinKey(key, "turn"), t.turn, positive);
  return t;
}

Method ReadMethod(const ConfigReader& r, const YAML::Node& node) {
  return r.Enum<Method>(node, JoinKey(kTrial, "method"), "method",
                {{"DI", Method::kDI}, {"DA", Method::kDA}, {"DE", Method::kDE}});
}

void CheckMetric(const ConfigReader& r, const TrialSpec& t) {
  if (t.metric_is_epsilon()) return;
  TaskLibrary library;
  try {
    library = LoadTaskLibrary(t.tasks_path);
  } catch (const std::exception& e) {
    r.Fail(JoinKey(kTrial, "tasks"), e.what());
  }
  for (const Task& task : library) {
    if (task.name == t.metric) return;
  }
  r.Fail(JoinKey(kTrial, "metric"),
         "unknown task '" + t.metric + "' (not NTS nor in " + t.tasks_path + ")");
}

const std::set<std::string> kTrialKeys = {"id",
                                          "object",
                                          "metric",
                                          "method",
                                          "ps",
                                          "seed",
                                          "hypotheses",
                                          "preplanner",
                                          "observation",
                                          "placement",
                                          "agents",
                                          "monte_carlo_samples",
                                          "prune",
                                          "preplan_seed",
                                          "tasks",
                                          "timeouts"};

// The scalar fields of trial: (id, object, metric, method, numbers, tasks).
void ParseScalars(const ConfigReader& r, const YAML::Node& n, TrialSpec* t) {
  t->id = r.Id(n["id"], JoinKey(kTrial, "id"));
  t->object_path = r.ExistingFile(n["object"], JoinKey(kTrial, "object"));
  t->metric = r.Scalar<std::string>(n["metric"], JoinKey(kTrial, "metric"));
  t->method = ReadMethod(r, n["method"]);
  t->ps = r.Number(n["ps"], JoinKey(kTrial, "ps"), t->ps, Range::LeftOpen(0.0, 1.0));
  t->seed = r.Scalar<std::uint64_t>(n["seed"], JoinKey(kTrial, "seed"));
  t->hypotheses =
      r.Integer(n["hypotheses"], JoinKey(kTrial, "hypotheses"), t->hypotheses, Range::AtLeast(1));
  t->monte_carlo_samples =
      r.Integer(n["monte_carlo_samples"], JoinKey(kTrial, "monte_carlo_samples"),
                t->monte_carlo_samples, Range::AtLeast(1));
  t->prune = r.Scalar<bool>(n["prune"], JoinKey(kTrial, "prune"), t->prune);
  const std::string tasks = r.Scalar<std::string>(n["tasks"], JoinKey(kTrial, "tasks"), "");
  t->tasks_path = tasks.empty() ? DefaultTaskLibraryPath() : ResolveConfigPath(tasks, r.source());
}

}  // namespace

const char* ToString(ObservationModel model) {
  return model == ObservationModel::kPose ? "pose" : "contacts";
}

const char* ToString(PreplanSeed mode) {
  return mode == PreplanSeed::kShared ? "shared" : "per_agent";
}

ObjectPlacement PlacementOf(const TrialSpec& trial) {
  ObjectPlacement p;
  if (!trial.placement.random()) return p;
  std::mt19937_64 rng(DeriveSeed(trial.seed, kSeedPlacement, 0));
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  // Always three draws, in this order, so that one range being 0 does not shift the others.
  const double yaw = unit(rng), x = unit(rng), z = unit(rng);
  p.yaw = yaw * trial.placement.yaw_deg * M_PI / 180.0;
  p.offset = {x * trial.placement.offset_m, 0.0, z * trial.placement.offset_m};
  return p;
}

PreplannerSpec TrialPreplanner(const TrialSpec& trial) {
  PreplannerSpec spec = trial.preplanner;
  const ObjectPlacement p = PlacementOf(trial);
  spec.placement_yaw = p.yaw;
  spec.placement_offset = p.offset;
  return spec;
}

std::uint64_t PreplanSeedOf(const TrialSpec& trial, int agent_index) {
  return DeriveSeed(trial.seed, kSeedPreplan,
                    static_cast<std::uint64_t>(PreplanSeedAgent(trial, agent_index)));
}

int PreplanSeedAgent(const TrialSpec& trial, int agent_index) {
  std::size_t k = static_cast<std::size_t>(agent_index);
  if (k < trial.agents.size() && trial.agents[k].preplan_seed_agent >= 0) {
    return trial.agents[k].preplan_seed_agent;
  }
  if (trial.preplan_seed == PreplanSeed::kShared && k < trial.agents.size()) {
    for (std::size_t first = 0; first < k; ++first) {
      if (trial.agents[first].hand_path == trial.agents[k].hand_path) {
        k = first;
        break;
      }
    }
  }
  return static_cast<int>(k);
}

std::uint64_t DeriveSeed(std::uint64_t trial_seed, std::uint64_t purpose, std::uint64_t a,
                         std::uint64_t b) {
  auto mix = [](std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  return mix(mix(mix(mix(trial_seed) ^ purpose) ^ a) ^ b);
}

TrialSpec ParseTrial(const std::string& yaml_text, const std::string& source) {
  const ConfigReader r(source, ThrowTrialError);
  const YAML::Node root = r.Parse(yaml_text);
  if (!root.IsMap() || !root[kTrial]) r.Fail(kTrial, "missing (the file must hold trial: ...)");
  r.CheckKeys(root, "", {kTrial});
  const YAML::Node n = root[kTrial];
  r.CheckKeys(n, kTrial, kTrialKeys);
  TrialSpec t;
  t.source = source;
  ParseScalars(r, n, &t);
  t.preplanner = ParsePreplanner(r, n["preplanner"]);
  t.preplan_seed = r.Enum(n["preplan_seed"], JoinKey(kTrial, "preplan_seed"), "pre-planning seed",
                           std::vector<std::pair<std::string, PreplanSeed>>{
                               {"per_agent", PreplanSeed::kPerAgent}, {"shared", PreplanSeed::kShared}},
                           PreplanSeed::kPerAgent);
  t.observation = ParseObservation(r, n["observation"]);
  t.placement = ParsePlacement(r, n["placement"]);
  t.agents = ParseAgents(r, n["agents"]);
  t.timeouts = ParseTimeouts(r, n["timeouts"]);
  CheckMetric(r, t);
  return t;
}

std::string ReadTrialText(const std::string& path) {
  return ConfigReader(path, ThrowTrialError).ReadText();
}

TrialSpec LoadTrial(const std::string& path) { return ParseTrial(ReadTrialText(path), path); }

}  // namespace cograsp
