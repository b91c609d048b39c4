#include "cograsp/planning/trial.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "cograsp/quality/task.h"

namespace cograsp {
namespace {

namespace fs = std::filesystem;

// Reads YAML values under a dotted key path, with errors that name the key.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& problem) const {
    throw TrialError(source_ + ": " + key + ": " + problem);
  }

  void CheckKeys(const YAML::Node& map, const std::string& key,
                 const std::set<std::string>& allowed) const {
    if (!map.IsMap()) Fail(key, "expected a mapping");
    for (const auto& kv : map) {
      const std::string name = kv.first.as<std::string>();
      if (!allowed.count(name)) Fail(key + "." + name, "unknown key");
    }
  }

  template <typename T>
  T Get(const YAML::Node& map, const std::string& parent, const std::string& name,
        const T& fallback, bool required = false) const {
    const std::string key = parent + "." + name;
    const YAML::Node node = map[name];
    if (!node) {
      if (required) Fail(key, "missing");
      return fallback;
    }
    if (!node.IsScalar()) Fail(key, "expected a scalar");
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      Fail(key, "cannot read '" + node.Scalar() + "'");
    }
  }

  double GetFinite(const YAML::Node& map, const std::string& parent, const std::string& name,
                   double fallback, bool required = false) const {
    const double v = Get<double>(map, parent, name, fallback, required);
    if (!std::isfinite(v)) Fail(parent + "." + name, "not a finite number");
    return v;
  }

  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

ObservationSpec ParseObservation(const Reader& r, const YAML::Node& node) {
  ObservationSpec o;
  if (!node) return o;
  const std::string key = "trial.observation";
  r.CheckKeys(node, key, {"model", "sigma_position", "sigma_rotation_deg", "sigma_contact"});
  const std::string model = r.Get<std::string>(node, key, "model", "pose");
  if (model == "pose") {
    o.model = ObservationModel::kPose;
  } else if (model == "contacts") {
    o.model = ObservationModel::kContacts;
  } else {
    r.Fail(key + ".model", "unknown model '" + model + "' (expected pose or contacts)");
  }
  o.sigma_position = r.GetFinite(node, key, "sigma_position", o.sigma_position);
  o.sigma_rotation_deg = r.GetFinite(node, key, "sigma_rotation_deg", o.sigma_rotation_deg);
  o.sigma_contact = r.GetFinite(node, key, "sigma_contact", o.sigma_contact);
  if (o.sigma_position < 0) r.Fail(key + ".sigma_position", "negative");
  if (o.sigma_rotation_deg < 0) r.Fail(key + ".sigma_rotation_deg", "negative");
  if (o.sigma_contact < 0) r.Fail(key + ".sigma_contact", "negative");
  return o;
}

PreplannerSpec ParsePreplanner(const Reader& r, const YAML::Node& trial) {
  PreplannerSpec p;
  const YAML::Node node = trial["preplanner"];
  if (!node) return p;
  const std::string key = "trial.preplanner";
  if (node.IsScalar()) {
    p.kind = node.as<std::string>();
  } else {
    r.CheckKeys(node, key,
                {"kind", "rings", "samples_per_ring", "rolls", "standoffs", "density"});
    p.kind = r.Get<std::string>(node, key, "kind", p.kind, true);
    p.rings = r.Get<int>(node, key, "rings", p.rings);
    p.samples_per_ring = r.Get<int>(node, key, "samples_per_ring", p.samples_per_ring);
    p.rolls = r.Get<int>(node, key, "rolls", p.rolls);
    p.density = r.GetFinite(node, key, "density", p.density);
    if (!(p.density > 0.0)) r.Fail(key + ".density", "must be > 0");
    if (const YAML::Node s = node["standoffs"]) {
      if (!s.IsSequence() || s.size() == 0) r.Fail(key + ".standoffs", "expected a non-empty list");
      p.standoffs.clear();
      for (std::size_t k = 0; k < s.size(); ++k) {
        const std::string item = key + ".standoffs[" + std::to_string(k) + "]";
        double d = 0.0;
        try {
          d = s[k].as<double>();
        } catch (const YAML::Exception&) {
          r.Fail(item, "expected a number");
        }
        if (!std::isfinite(d) || d < 0.0) r.Fail(item, "must be a finite distance >= 0");
        p.standoffs.push_back(d);
      }
    }
    if (p.rings < 1) r.Fail(key + ".rings", "must be >= 1");
    if (p.samples_per_ring < 1) r.Fail(key + ".samples_per_ring", "must be >= 1");
    if (p.rolls < 1) r.Fail(key + ".rolls", "must be >= 1");
  }
  if (p.kind != "primitive" && p.kind != "trajectory") {
    r.Fail(key, "unknown pre-planner '" + p.kind + "' (expected primitive or trajectory)");
  }
  return p;
}

std::vector<AgentSpec> ParseAgents(const Reader& r, const YAML::Node& node) {
  if (!node) r.Fail("trial.agents", "missing");
  if (!node.IsSequence()) r.Fail("trial.agents", "expected a list");
  std::vector<AgentSpec> agents;
  std::set<std::string> ids;
  for (std::size_t k = 0; k < node.size(); ++k) {
    const std::string key = "trial.agents[" + std::to_string(k) + "]";
    r.CheckKeys(node[k], key, {"id", "hand"});
    AgentSpec a;
    a.id = r.Get<std::string>(node[k], key, "id", "", true);
    const std::string hand = r.Get<std::string>(node[k], key, "hand", "", true);
    if (a.id.empty()) r.Fail(key + ".id", "empty");
    if (!ids.insert(a.id).second) r.Fail(key + ".id", "duplicate agent id '" + a.id + "'");
    a.hand_path = ResolveConfigPath(hand, r.source());
    if (!fs::exists(a.hand_path)) r.Fail(key + ".hand", "no such file '" + hand + "'");
    agents.push_back(std::move(a));
  }
  if (agents.size() < 2) r.Fail("trial.agents", "at least two agents are needed");
  return agents;
}

TimeoutSpec ParseTimeouts(const Reader& r, const YAML::Node& node) {
  TimeoutSpec t;
  if (!node) return t;
  const std::string key = "trial.timeouts";
  r.CheckKeys(node, key, {"discovery", "preplan", "turn"});
  t.discovery = r.GetFinite(node, key, "discovery", t.discovery);
  t.preplan = r.GetFinite(node, key, "preplan", t.preplan);
  t.turn = r.GetFinite(node, key, "turn", t.turn);
  if (t.discovery <= 0) r.Fail(key + ".discovery", "must be > 0");
  if (t.preplan <= 0) r.Fail(key + ".preplan", "must be > 0");
  if (t.turn <= 0) r.Fail(key + ".turn", "must be > 0");
  return t;
}

void CheckMetric(const Reader& r, const TrialSpec& t) {
  if (t.metric_is_epsilon()) return;
  TaskLibrary library;
  try {
    library = LoadTaskLibrary(t.tasks_path);
  } catch (const std::exception& e) {
    r.Fail("trial.tasks", e.what());
  }
  for (const Task& task : library) {
    if (task.name == t.metric) return;
  }
  r.Fail("trial.metric", "unknown task '" + t.metric + "' (not NTS nor in " + t.tasks_path + ")");
}

}  // namespace

const char* ToString(ObservationModel model) {
  return model == ObservationModel::kPose ? "pose" : "contacts";
}

std::string ResolveConfigPath(const std::string& path, const std::string& anchor_file) {
  if (path.empty()) return path;
  const fs::path p(path);
  if (p.is_absolute() || fs::exists(p)) return path;
  const fs::path beside = fs::path(anchor_file).parent_path() / p;
  if (fs::exists(beside)) return beside.string();
#ifdef COGRASP_SOURCE_DIR
  const fs::path in_tree = fs::path(COGRASP_SOURCE_DIR) / p;
  if (fs::exists(in_tree)) return in_tree.string();
#endif
  return path;
}

const char* ToString(PreplanSeed mode) {
  return mode == PreplanSeed::kShared ? "shared" : "per_agent";
}

std::uint64_t PreplanSeedOf(const TrialSpec& trial, int agent_index) {
  std::size_t k = static_cast<std::size_t>(agent_index);
  if (trial.preplan_seed == PreplanSeed::kShared && k < trial.agents.size()) {
    for (std::size_t first = 0; first < k; ++first) {
      if (trial.agents[first].hand_path == trial.agents[k].hand_path) {
        k = first;
        break;
      }
    }
  }
  return DeriveSeed(trial.seed, kSeedPreplan, static_cast<std::uint64_t>(k));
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
  Reader r(source);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw TrialError(source + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " +
                     e.msg);
  }
  if (!root.IsMap() || !root["trial"]) r.Fail("trial", "missing (the file must hold trial: ...)");
  r.CheckKeys(root, "", {"trial"});
  const YAML::Node n = root["trial"];
  r.CheckKeys(n, "trial",
              {"id", "object", "metric", "method", "ps", "seed", "hypotheses", "preplanner",
               "preplan_seed", "observation", "agents", "monte_carlo_samples", "prune", "tasks", "timeouts"});
  TrialSpec t;
  t.source = source;
  t.id = r.Get<std::string>(n, "trial", "id", "", true);
  if (t.id.empty()) r.Fail("trial.id", "empty");
  const std::string object = r.Get<std::string>(n, "trial", "object", "", true);
  t.object_path = ResolveConfigPath(object, source);
  if (!fs::exists(t.object_path)) r.Fail("trial.object", "no such file '" + object + "'");
  t.metric = r.Get<std::string>(n, "trial", "metric", "", true);
  try {
    t.method = ParseMethod(r.Get<std::string>(n, "trial", "method", "", true));
  } catch (const std::invalid_argument& e) {
    r.Fail("trial.method", e.what());
  }
  t.ps = r.GetFinite(n, "trial", "ps", t.ps);
  if (!(t.ps > 0.0 && t.ps <= 1.0)) r.Fail("trial.ps", "must be in (0, 1]");
  t.seed = r.Get<std::uint64_t>(n, "trial", "seed", 0, true);
  t.hypotheses = r.Get<int>(n, "trial", "hypotheses", t.hypotheses);
  if (t.hypotheses < 1) r.Fail("trial.hypotheses", "must be >= 1");
  t.preplanner = ParsePreplanner(r, n);
  const std::string seed_mode = r.Get<std::string>(n, "trial", "preplan_seed", "per_agent");
  if (seed_mode == "shared") {
    t.preplan_seed = PreplanSeed::kShared;
  } else if (seed_mode != "per_agent") {
    r.Fail("trial.preplan_seed", "unknown '" + seed_mode + "' (expected per_agent or shared)");
  }
  t.observation = ParseObservation(r, n["observation"]);
  t.agents = ParseAgents(r, n["agents"]);
  t.monte_carlo_samples = r.Get<int>(n, "trial", "monte_carlo_samples", t.monte_carlo_samples);
  if (t.monte_carlo_samples < 1) r.Fail("trial.monte_carlo_samples", "must be >= 1");
  t.prune = r.Get<bool>(n, "trial", "prune", t.prune);
  const std::string tasks = r.Get<std::string>(n, "trial", "tasks", "");
  t.tasks_path = tasks.empty() ? DefaultTaskLibraryPath() : ResolveConfigPath(tasks, source);
  t.timeouts = ParseTimeouts(r, n["timeouts"]);
  CheckMetric(r, t);
  return t;
}

std::string ReadTrialText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw TrialError(path + ": cannot read the file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TrialSpec LoadTrial(const std::string& path) { return ParseTrial(ReadTrialText(path), path); }

}  // namespace cograsp
