#include "cograsp/experiment/experiment.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "cograsp/planning/result.h"
#include "cograsp/planning/trial.h"

namespace cograsp {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Fail(const std::string& source, const std::string& key, const std::string& what) {
  throw ExperimentError(source + ": " + key + ": " + what);
}

// The shortest of %.15g / %.17g that reads back as the same double.
std::string Num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.15g", v);
  if (std::strtod(buf, nullptr) != v) std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

std::string Short(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

// A scalar or a list of scalars, converted with @p convert.
template <typename T>
std::vector<T> ListOf(const YAML::Node& node, const std::string& source, const std::string& key,
                      const std::function<T(const YAML::Node&)>& convert) {
  std::vector<T> out;
  try {
    if (node.IsSequence()) {
      for (const auto& item : node) out.push_back(convert(item));
    } else if (node.IsScalar()) {
      out.push_back(convert(node));
    } else {
      Fail(source, key, "expected a value or a list");
    }
  } catch (const YAML::Exception& e) {
    Fail(source, key, "bad value (" + std::string(e.what()) + ")");
  }
  if (out.empty()) Fail(source, key, "empty list");
  return out;
}

std::vector<double> Doubles(const YAML::Node& n, const std::string& src, const std::string& key) {
  return ListOf<double>(n, src, key, [](const YAML::Node& x) { return x.as<double>(); });
}

std::vector<std::string> Strings(const YAML::Node& n, const std::string& src,
                                 const std::string& key) {
  return ListOf<std::string>(n, src, key, [](const YAML::Node& x) { return x.as<std::string>(); });
}

std::vector<int> Ints(const YAML::Node& n, const std::string& src, const std::string& key) {
  return ListOf<int>(n, src, key, [](const YAML::Node& x) { return x.as<int>(); });
}

std::set<std::string> TaskNames(const std::string& tasks_path, const std::string& source) {
  std::set<std::string> names;
  try {
    const YAML::Node root = YAML::LoadFile(tasks_path);
    for (const auto& t : root["tasks"]) names.insert(t["name"].as<std::string>());
  } catch (const std::exception& e) {
    Fail(source, "experiment.tasks", tasks_path + ": " + e.what());
  }
  return names;
}

struct Context {
  std::string source;
  std::set<std::string> tasks;
  const std::map<std::string, std::string>* hands = nullptr;
};

std::string ResolveExisting(const Context& c, const std::string& key, const std::string& path) {
  const std::string resolved = ResolveConfigPath(path, c.source);
  if (!fs::exists(resolved)) Fail(c.source, key, "no such file: " + path);
  return fs::absolute(resolved).lexically_normal().string();
}

void CheckPositive(const Context& c, const std::string& key, const std::vector<double>& v,
                   double lo, double hi, bool lo_open) {
  for (double x : v) {
    if ((lo_open ? !(x > lo) : !(x >= lo)) || !(x <= hi)) {
      Fail(c.source, key, "value " + Short(x) + " outside " + (lo_open ? "(" : "[") + Short(lo) +
                              ", " + Short(hi) + "]");
    }
  }
}

// Applies the keys of @p node (a map) to @p grid; @p prefix names them in errors.
// Keys in @p skip are handled by the caller.
void ApplyGridKeys(const Context& c, const YAML::Node& node, const std::string& prefix,
                   const std::set<std::string>& skip, ExperimentGrid* g) {
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const std::string full = prefix + key;
    const YAML::Node& v = kv.second;
    if (skip.count(key)) continue;
    if (key == "objects") {
      g->objects.clear();
      for (const auto& p : Strings(v, c.source, full)) g->objects.push_back(ResolveExisting(c, full, p));
    } else if (key == "metrics") {
      g->metrics = Strings(v, c.source, full);
      for (const auto& m : g->metrics) {
        if (m != "NTS" && !c.tasks.count(m)) Fail(c.source, full, "unknown metric '" + m + "'");
      }
    } else if (key == "methods") {
      g->methods = Strings(v, c.source, full);
      for (const auto& m : g->methods) {
        if (m != "DI" && m != "DA" && m != "DE") Fail(c.source, full, "unknown method '" + m + "'");
      }
    } else if (key == "ps") {
      g->ps = Doubles(v, c.source, full);
      CheckPositive(c, full, g->ps, 0.0, 1.0, true);
    } else if (key == "sigma_position") {
      g->sigma_position = Doubles(v, c.source, full);
      CheckPositive(c, full, g->sigma_position, 0.0, 1.0, false);
    } else if (key == "sigma_rotation_deg") {
      g->sigma_rotation_deg = Doubles(v, c.source, full);
      CheckPositive(c, full, g->sigma_rotation_deg, 0.0, 180.0, false);
    } else if (key == "observation_models") {
      g->observation_models = Strings(v, c.source, full);
      for (const auto& m : g->observation_models) {
        if (m != "pose" && m != "contacts") Fail(c.source, full, "unknown model '" + m + "'");
      }
    } else if (key == "hypotheses") {
      g->hypotheses = Ints(v, c.source, full);
      for (int n : g->hypotheses) {
        if (n < 1 || n > 5000) Fail(c.source, full, "value " + std::to_string(n) + " outside [1, 5000]");
      }
    } else if (key == "teams") {
      if (!v.IsSequence() || v.size() == 0) Fail(c.source, full, "expected a list of teams");
      g->teams.clear();
      for (const auto& team : v) {
        std::vector<std::string> names = Strings(team, c.source, full);
        if (names.size() < 2) Fail(c.source, full, "a team needs at least two hands");
        for (const auto& h : names) {
          if (!c.hands->count(h)) Fail(c.source, full, "unknown hand '" + h + "' (not in experiment.hands)");
        }
        g->teams.push_back(names);
      }
    } else if (key == "repetitions") {
      try {
        g->repetitions = v.as<int>();
      } catch (const YAML::Exception&) {
        Fail(c.source, full, "expected an integer");
      }
      if (g->repetitions < 1 || g->repetitions > 100000) Fail(c.source, full, "must be >= 1");
    } else if (key == "preplanner") {
      g->preplanner = v.as<std::string>("");
      if (g->preplanner != "primitive" && g->preplanner != "trajectory") {
        Fail(c.source, full, "unknown pre-planner '" + g->preplanner + "'");
      }
    } else if (key == "sigma_contact") {
      g->sigma_contact = v.as<double>(-1.0);
      if (!(g->sigma_contact >= 0.0)) Fail(c.source, full, "must be a number >= 0");
    } else if (key == "monte_carlo_samples") {
      g->monte_carlo_samples = v.as<int>(0);
      if (g->monte_carlo_samples < 1) Fail(c.source, full, "must be an integer >= 1");
    } else if (key == "estimate_correlation") {
      try {
        g->estimate_correlation = v.as<bool>();
      } catch (const YAML::Exception&) {
        Fail(c.source, full, "expected true or false");
      }
    } else {
      Fail(c.source, full, "unknown key");
    }
  }
}

void CheckGridComplete(const Context& c, const std::string& prefix, const ExperimentGrid& g) {
  if (g.objects.empty()) Fail(c.source, prefix + "objects", "missing");
  if (g.metrics.empty()) Fail(c.source, prefix + "metrics", "missing");
  if (g.methods.empty()) Fail(c.source, prefix + "methods", "missing");
  if (g.teams.empty()) Fail(c.source, prefix + "teams", "missing");
}

const std::set<std::string> kSweepParameters = {"ps",          "sigma_position",
                                                "sigma_rotation_deg", "observation_model",
                                                "hypotheses",  "agents", "team"};

// Sets the swept parameter of @p g to one value.
void ApplySweepValue(const Context& c, const std::string& key, const std::string& parameter,
                     const YAML::Node& value, ExperimentGrid* g, std::string* label) {
  try {
    if (parameter == "ps" || parameter == "sigma_position" || parameter == "sigma_rotation_deg") {
      const double x = value.as<double>();
      if (parameter == "ps") {
        CheckPositive(c, key, {x}, 0.0, 1.0, true);
        g->ps = {x};
      } else if (parameter == "sigma_position") {
        CheckPositive(c, key, {x}, 0.0, 1.0, false);
        g->sigma_position = {x};
      } else {
        CheckPositive(c, key, {x}, 0.0, 180.0, false);
        g->sigma_rotation_deg = {x};
      }
      *label = parameter + "=" + Short(x);
    } else if (parameter == "observation_model") {
      const std::string m = value.as<std::string>();
      if (m != "pose" && m != "contacts") Fail(c.source, key, "unknown model '" + m + "'");
      g->observation_models = {m};
      *label = m;
    } else if (parameter == "hypotheses") {
      const int n = value.as<int>();
      if (n < 1 || n > 5000) Fail(c.source, key, "value outside [1, 5000]");
      g->hypotheses = {n};
      *label = "N=" + std::to_string(n);
    } else if (parameter == "agents") {
      const int n = value.as<int>();
      if (n < 2 || n > 8) Fail(c.source, key, "number of agents outside [2, 8]");
      std::vector<std::string> team;
      for (int k = 0; k < n; ++k) team.push_back(g->teams[0][static_cast<std::size_t>(k) % g->teams[0].size()]);
      g->teams = {team};
      *label = "M=" + std::to_string(n);
    } else {  // team
      std::vector<std::string> names = Strings(value, c.source, key);
      if (names.size() < 2) Fail(c.source, key, "a team needs at least two hands");
      for (const auto& h : names) {
        if (!c.hands->count(h)) Fail(c.source, key, "unknown hand '" + h + "'");
      }
      g->teams = {names};
      std::string joined;
      for (const auto& h : names) joined += (joined.empty() ? "" : "+") + h;
      *label = joined;
    }
  } catch (const YAML::Exception& e) {
    Fail(c.source, key, "bad value (" + std::string(e.what()) + ")");
  }
}

SweepSpec ParseSweep(const Context& c, const YAML::Node& node, int index,
                     const ExperimentGrid& main) {
  const std::string prefix = "sweeps[" + std::to_string(index) + "].";
  if (!node.IsMap()) Fail(c.source, prefix.substr(0, prefix.size() - 1), "expected a map");
  SweepSpec s;
  s.grid = main;
  if (!node["name"]) Fail(c.source, prefix + "name", "missing");
  s.name = node["name"].as<std::string>();
  for (char ch : s.name) {
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_') {
      Fail(c.source, prefix + "name", "use letters, digits and '_' only");
    }
  }
  if (!node["parameter"]) Fail(c.source, prefix + "parameter", "missing");
  s.parameter = node["parameter"].as<std::string>();
  if (!kSweepParameters.count(s.parameter)) {
    Fail(c.source, prefix + "parameter", "unknown parameter '" + s.parameter + "'");
  }
  ApplyGridKeys(c, node, prefix, {"name", "parameter", "values"}, &s.grid);
  CheckGridComplete(c, prefix, s.grid);
  const YAML::Node values = node["values"];
  if (!values || !values.IsSequence() || values.size() == 0) {
    Fail(c.source, prefix + "values", "expected a non-empty list");
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    ExperimentGrid probe = s.grid;
    std::string label;
    ApplySweepValue(c, prefix + "values[" + std::to_string(i) + "]", s.parameter, values[i], &probe,
                    &label);
    s.values.emplace_back();
    // Keep the value as JSON (number, string or list of strings).
    if (values[i].IsSequence()) {
      nlohmann::json list = nlohmann::json::array();
      for (const auto& x : values[i]) list.push_back(x.as<std::string>());
      s.values.back() = list;
    } else if (s.parameter == "observation_model") {
      s.values.back() = values[i].as<std::string>();
    } else if (s.parameter == "hypotheses" || s.parameter == "agents") {
      s.values.back() = values[i].as<int>();
    } else {
      s.values.back() = values[i].as<double>();
    }
    s.labels.push_back(label);
  }
  return s;
}

void ParseReport(const Context& c, const YAML::Node& node, ExperimentSpec* spec) {
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const std::string full = "report." + key;
    if (key == "heatmaps") {
      if (!kv.second.IsSequence()) Fail(c.source, full, "expected a list of {object, metric}");
      for (const auto& h : kv.second) {
        if (!h.IsMap() || !h["object"] || !h["metric"] || h.size() != 2) {
          Fail(c.source, full, "each entry is {object: NAME, metric: TASK}");
        }
        spec->heatmaps.push_back({h["object"].as<std::string>(), h["metric"].as<std::string>()});
      }
    } else if (key == "heatmap_method") {
      spec->heatmap_method = kv.second.as<std::string>("");
      if (spec->heatmap_method != "DI" && spec->heatmap_method != "DA" &&
          spec->heatmap_method != "DE") {
        Fail(c.source, full, "unknown method");
      }
    } else if (key == "reference") {
      spec->reference_path = ResolveExisting(c, full, kv.second.as<std::string>());
    } else {
      Fail(c.source, full, "unknown key");
    }
  }
}

std::string Sanitize(std::string s) {
  for (char& ch : s) {
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '.' && ch != '=' && ch != '+' &&
        ch != '-' && ch != '_') {
      ch = '_';
    }
  }
  return s;
}

std::string TeamLabel(const std::vector<std::string>& team) {
  std::string s;
  for (const auto& h : team) s += (s.empty() ? "" : "+") + h;
  return s;
}

}  // namespace

std::uint64_t RepetitionSeed(std::uint64_t base_seed, int rep) {
  return DeriveSeed(base_seed, 100, static_cast<std::uint64_t>(rep));
}

std::string ObjectNameOf(const std::string& object_path) {
  return fs::path(object_path).stem().string();
}

ExperimentSpec ParseExperiment(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ExperimentError(source + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap()) throw ExperimentError(source + ": expected a map with key 'experiment'");
  ExperimentSpec spec;
  spec.source = source;
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key != "experiment" && key != "sweeps" && key != "report") Fail(source, key, "unknown key");
  }
  const YAML::Node e = root["experiment"];
  if (!e || !e.IsMap()) Fail(source, "experiment", "missing or not a map");
  Context c;
  c.source = source;
  c.hands = &spec.hands;
  spec.tasks_path = ResolveConfigPath(e["tasks"] ? e["tasks"].as<std::string>() : "config/tasks.yaml", source);
  if (!fs::exists(spec.tasks_path)) Fail(source, "experiment.tasks", "no such file: " + spec.tasks_path);
  spec.tasks_path = fs::absolute(spec.tasks_path).lexically_normal().string();
  c.tasks = TaskNames(spec.tasks_path, source);
  if (!e["name"]) Fail(source, "experiment.name", "missing");
  spec.name = Sanitize(e["name"].as<std::string>());
  if (e["base_seed"]) {
    try {
      spec.base_seed = e["base_seed"].as<std::uint64_t>();
    } catch (const YAML::Exception&) {
      Fail(source, "experiment.base_seed", "expected a non-negative integer");
    }
  }
  if (e["run_main"]) spec.run_main = e["run_main"].as<bool>(true);
  const YAML::Node hands = e["hands"];
  if (!hands || !hands.IsMap() || hands.size() == 0) {
    Fail(source, "experiment.hands", "missing: a map of hand name -> hand YAML");
  }
  for (const auto& h : hands) {
    const std::string name = h.first.as<std::string>();
    spec.hands[name] = ResolveExisting(c, "experiment.hands." + name, h.second.as<std::string>());
  }
  ApplyGridKeys(c, e, "experiment.", {"name", "base_seed", "hands", "tasks", "run_main"}, &spec.main);
  CheckGridComplete(c, "experiment.", spec.main);
  if (root["sweeps"]) {
    if (!root["sweeps"].IsSequence()) Fail(source, "sweeps", "expected a list");
    std::set<std::string> names;
    int i = 0;
    for (const auto& s : root["sweeps"]) {
      spec.sweeps.push_back(ParseSweep(c, s, i, spec.main));
      if (!names.insert(spec.sweeps.back().name).second) {
        Fail(source, "sweeps[" + std::to_string(i) + "].name", "duplicate name");
      }
      ++i;
    }
  }
  if (root["report"]) ParseReport(c, root["report"], &spec);
  return spec;
}

ExperimentSpec LoadExperiment(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ExperimentError(path + ": cannot read the file");
  std::stringstream text;
  text << in.rdbuf();
  return ParseExperiment(text.str(), path);
}

std::vector<PlannedTrial> ExpandGrid(const ExperimentSpec& spec, const ExperimentGrid& g,
                                     const std::string& block, const std::string& parameter,
                                     const nlohmann::json& value, const std::string& label) {
  std::vector<PlannedTrial> out;
  for (const auto& object : g.objects)
  for (const auto& metric : g.metrics)
  for (const auto& team : g.teams)
  for (int n : g.hypotheses)
  for (const auto& model : g.observation_models)
  for (double sp : g.sigma_position)
  for (double sr : g.sigma_rotation_deg)
  for (double ps : g.ps)
  for (const auto& method : g.methods)
  for (int rep = 0; rep < g.repetitions; ++rep) {
    PlannedTrial t;
    t.seed = RepetitionSeed(spec.base_seed, rep);
    std::string id = spec.name + "-" + block;
    if (!label.empty()) id += "-" + label;
    id += "-" + ObjectNameOf(object) + "-" + metric + "-" + method;
    if (g.teams.size() > 1) id += "-" + TeamLabel(team);
    if (g.hypotheses.size() > 1) id += "-N=" + std::to_string(n);
    if (g.observation_models.size() > 1) id += "-" + model;
    if (g.sigma_position.size() > 1) id += "-sp=" + Short(sp);
    if (g.sigma_rotation_deg.size() > 1) id += "-sr=" + Short(sr);
    if (g.ps.size() > 1) id += "-ps=" + Short(ps);
    id += "-r" + std::to_string(rep);
    t.id = Sanitize(id);
    std::ostringstream y;
    y << "# generated by cograsp-experiment from " << spec.source << "\n"
      << "trial:\n"
      << "  id: " << t.id << "\n"
      << "  object: " << object << "\n"
      << "  metric: " << metric << "\n"
      << "  method: " << method << "\n"
      << "  ps: " << Num(ps) << "\n"
      << "  seed: " << t.seed << "\n"
      << "  hypotheses: " << n << "\n"
      << "  preplanner: " << g.preplanner << "\n"
      << "  observation: {model: " << model << ", sigma_position: " << Num(sp)
      << ", sigma_rotation_deg: " << Num(sr) << ", sigma_contact: " << Num(g.sigma_contact) << "}\n"
      << "  monte_carlo_samples: " << g.monte_carlo_samples << "\n"
      << "  tasks: " << spec.tasks_path << "\n"
      << "  agents:\n";
    for (std::size_t k = 0; k < team.size(); ++k) {
      y << "    - {id: a" << k + 1 << ", hand: " << spec.hands.at(team[k]) << "}\n";
    }
    t.yaml = y.str();
    t.tags = {{"block", block},
              {"object", ObjectNameOf(object)},
              {"metric", metric},
              {"method", method},
              {"rep", rep},
              {"team", TeamLabel(team)},
              {"agents", static_cast<int>(team.size())},
              {"hypotheses", n},
              {"observation_model", model},
              {"sigma_position", sp},
              {"sigma_rotation_deg", sr},
              {"ps", ps},
              {"estimate_correlation", g.estimate_correlation}};
    if (!parameter.empty()) {
      t.tags["parameter"] = parameter;
      t.tags["value"] = value;
      t.tags["label"] = label;
    }
    out.push_back(std::move(t));
  }
  return out;
}

std::vector<PlannedTrial> ExpandExperiment(const ExperimentSpec& spec) {
  std::vector<PlannedTrial> all;
  if (spec.run_main) all = ExpandGrid(spec, spec.main, "main", "", nullptr, "");
  for (const auto& s : spec.sweeps) {
    for (std::size_t i = 0; i < s.values.size(); ++i) {
      Context c;
      c.source = spec.source;
      c.hands = &spec.hands;
      ExperimentGrid g = s.grid;
      std::string label;
      ApplySweepValue(c, "sweeps." + s.name, s.parameter, YAML::Load(s.values[i].dump()), &g, &label);
      auto part = ExpandGrid(spec, g, s.name, s.parameter, s.values[i], s.labels[i]);
      all.insert(all.end(), part.begin(), part.end());
    }
  }
  std::set<std::string> ids;
  for (const auto& t : all) {
    if (!ids.insert(t.id).second) throw ExperimentError(spec.source + ": duplicate trial id " + t.id);
  }
  return all;
}

void WriteTrialFiles(const std::vector<PlannedTrial>& trials, const std::string& dir) {
  fs::create_directories(dir);
  std::string index;
  for (const auto& t : trials) {
    const std::string file = (fs::path(dir) / (t.id + ".yaml")).string();
    std::ofstream out(file);
    out << t.yaml;
    if (!out) throw std::runtime_error(file + ": cannot write");
    index += nlohmann::json({{"id", t.id}, {"file", file}, {"seed", t.seed}, {"tags", t.tags}}).dump() + "\n";
  }
  const std::string index_path = (fs::path(dir) / "index.jsonl").string();
  std::ofstream out(index_path);
  out << index;
  if (!out) throw std::runtime_error(index_path + ": cannot write");
}

}  // namespace cograsp
