#include "cograsp/experiment/experiment.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "cograsp/config/config_reader.h"
#include "cograsp/planning/result.h"
#include "cograsp/planning/trial.h"
#include "cograsp/quality/task.h"

namespace cograsp {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void ThrowExperimentError(const std::string& message) {
  throw ExperimentError(message);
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

std::string TeamLabel(const std::vector<std::string>& team) {
  std::string s;
  for (const auto& h : team) s += (s.empty() ? "" : "+") + h;
  return s;
}

// @p text made a safe id (safe_id.h): other characters become '_', '=' is dropped, and
// a text over 64 characters keeps its first 47 and appends '-' and a 16-digit hash.
std::string MakeTrialId(const std::string& text) {
  std::string id;
  for (char ch : text) {
    if (ch == '=') continue;
    const bool keep =
        std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' || ch == '_';
    id += keep && static_cast<unsigned char>(ch) < 128 ? ch : '_';
  }
  if (id.empty() || !std::isalnum(static_cast<unsigned char>(id[0]))) id = "t" + id;
  if (id.size() <= 64) return id;
  char hash[17];
  std::snprintf(hash, sizeof(hash), "%016llx",
                static_cast<unsigned long long>(std::hash<std::string>()(text)));
  return id.substr(0, 47) + "-" + hash;
}

struct Context {
  ConfigReader reader;
  std::set<std::string> tasks;
  const std::map<std::string, std::string>* hands = nullptr;
};

// A scalar or a list of scalars, converted with @p convert.
template <typename T, typename Convert>
std::vector<T> ListOf(const ConfigReader& r, const YAML::Node& node, const std::string& key,
                      const Convert& convert) {
  std::vector<T> out;
  const std::vector<YAML::Node> items = r.ScalarOrList(node, key);
  for (std::size_t i = 0; i < items.size(); ++i) out.push_back(convert(items[i], key));
  return out;
}

std::vector<double> Doubles(const ConfigReader& r, const YAML::Node& n, const std::string& key,
                            const Range& range) {
  return ListOf<double>(
      r, n, key, [&](const YAML::Node& x, const std::string& k) { return r.Number(x, k, range); });
}

std::vector<std::string> Strings(const ConfigReader& r, const YAML::Node& n,
                                 const std::string& key) {
  return ListOf<std::string>(r, n, key, [&](const YAML::Node& x, const std::string& k) {
    return r.Scalar<std::string>(x, k);
  });
}

std::vector<std::string> Choices(const ConfigReader& r, const YAML::Node& n, const std::string& key,
                                 const std::string& noun, const std::vector<std::string>& choices) {
  return ListOf<std::string>(r, n, key, [&](const YAML::Node& x, const std::string& k) {
    return r.Choice(x, k, noun, choices);
  });
}

std::vector<int> Ints(const ConfigReader& r, const YAML::Node& n, const std::string& key,
                      const Range& range) {
  return ListOf<int>(
      r, n, key, [&](const YAML::Node& x, const std::string& k) { return r.Integer(x, k, range); });
}

const std::vector<std::string> kMethods = {"DI", "DA", "DE"};
const std::vector<std::string> kModels = {"pose", "contacts"};
const std::vector<std::string> kPreplanners = {"primitive", "trajectory"};
const Range kPs = Range::LeftOpen(0.0, 1.0);
const Range kSigmaPosition = Range::Closed(0.0, 1.0);
const Range kSigmaRotation = Range::Closed(0.0, 180.0);
const Range kHypotheses = Range::Closed(1, 5000);

std::set<std::string> TaskNames(const ConfigReader& r, const std::string& tasks_path) {
  std::set<std::string> names;
  try {
    for (const Task& task : LoadTaskLibrary(tasks_path)) names.insert(task.name);
  } catch (const std::exception& e) {
    r.Fail("experiment.tasks", e.what());
  }
  return names;
}

std::string ResolveExisting(const Context& c, const std::string& key, const std::string& path) {
  return fs::absolute(c.reader.ExistingFile(path, key)).lexically_normal().string();
}

std::vector<std::string> Team(const Context& c, const YAML::Node& node, const std::string& key) {
  std::vector<std::string> names = Strings(c.reader, node, key);
  if (names.size() < 2) c.reader.Fail(key, "a team needs at least two hands");
  for (const auto& h : names) {
    if (!c.hands->count(h))
      c.reader.Fail(key, "unknown hand '" + h + "' (not in experiment.hands)");
  }
  return names;
}

// Applies the keys of @p node (a map) to @p grid; @p prefix names them in errors.
// Keys in @p skip are handled by the caller.
void ApplyGridKey(const Context& c, const std::string& key, const std::string& full,
                  const YAML::Node& v, ExperimentGrid* g) {
  const ConfigReader& r = c.reader;
  if (key == "objects") {
    g->objects.clear();
    for (const auto& p : Strings(r, v, full)) g->objects.push_back(ResolveExisting(c, full, p));
  } else if (key == "metrics") {
    g->metrics = Strings(r, v, full);
    for (const auto& m : g->metrics) {
      if (m != "NTS" && !c.tasks.count(m)) r.Fail(full, "unknown metric '" + m + "'");
    }
  } else if (key == "methods") {
    g->methods = Choices(r, v, full, "method", kMethods);
  } else if (key == "ps") {
    g->ps = Doubles(r, v, full, kPs);
  } else if (key == "sigma_position") {
    g->sigma_position = Doubles(r, v, full, kSigmaPosition);
  } else if (key == "sigma_rotation_deg") {
    g->sigma_rotation_deg = Doubles(r, v, full, kSigmaRotation);
  } else if (key == "observation_models") {
    g->observation_models = Choices(r, v, full, "model", kModels);
  } else if (key == "hypotheses") {
    g->hypotheses = Ints(r, v, full, kHypotheses);
  } else if (key == "teams") {
    if (!v.IsSequence() || v.size() == 0) r.Fail(full, "expected a list of teams");
    g->teams.clear();
    for (const auto& team : v) g->teams.push_back(Team(c, team, full));
  } else if (key == "repetitions") {
    g->repetitions = r.Integer(v, full, Range::Closed(1, 100000));
  } else if (key == "preplanner") {
    if (v.IsMap()) {
      g->preplanner_by_object.clear();
      for (const auto& kv : v) {
        const std::string name = r.Id(kv.first, full);
        const std::string kind = r.Choice(kv.second, full + "." + name, "pre-planner", kPreplanners);
        if (name == "default") {
          g->preplanner = kind;
        } else {
          g->preplanner_by_object[name] = kind;
        }
      }
    } else {
      g->preplanner = r.Choice(v, full, "pre-planner", kPreplanners);
      g->preplanner_by_object.clear();
    }
  } else if (key == "preplan_seed") {
    g->preplan_seed = r.Choice(v, full, "pre-planning seed", {"per_agent", "shared"});
  } else if (key == "sampling_jitter") {
    g->sampling_jitter = r.Scalar<bool>(v, full);
  } else if (key == "placement") {
    r.CheckKeys(v, full, {"yaw_deg", "offset_m"});
    g->placement_yaw_deg =
        r.Number(v["yaw_deg"], full + ".yaw_deg", g->placement_yaw_deg, Range::Closed(0.0, 180.0));
    g->placement_offset_m =
        r.Number(v["offset_m"], full + ".offset_m", g->placement_offset_m, Range::Closed(0.0, 1.0));
  } else if (key == "sigma_contact") {
    g->sigma_contact = r.Number(v, full, Range::AtLeast(0.0));
  } else if (key == "monte_carlo_samples") {
    g->monte_carlo_samples = r.Integer(v, full, Range::AtLeast(1));
  } else if (key == "estimate_correlation") {
    g->estimate_correlation = r.Scalar<bool>(v, full);
  } else {
    r.Fail(full, "unknown key");
  }
}

// Applies the keys of @p node (a map) to @p grid; @p prefix names them in errors.
// Keys in @p skip are handled by the caller.
void ApplyGridKeys(const Context& c, const YAML::Node& node, const std::string& prefix,
                   const std::set<std::string>& skip, ExperimentGrid* g) {
  c.reader.RequireMap(node, prefix.substr(0, prefix.size() - 1));
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    if (!skip.count(key)) ApplyGridKey(c, key, prefix + key, kv.second, g);
  }
}

void CheckGridComplete(const Context& c, const std::string& prefix, const ExperimentGrid& g) {
  if (g.objects.empty()) c.reader.Fail(prefix + "objects", "missing");
  if (g.metrics.empty()) c.reader.Fail(prefix + "metrics", "missing");
  if (g.methods.empty()) c.reader.Fail(prefix + "methods", "missing");
  if (g.teams.empty()) c.reader.Fail(prefix + "teams", "missing");
  for (const auto& [name, kind] : g.preplanner_by_object) {
    bool found = false;
    for (const auto& o : g.objects) found = found || ObjectNameOf(o) == name;
    if (!found && prefix == "experiment.") {
      c.reader.Fail(prefix + "preplanner." + name, "not an object of experiment.objects");
    }
  }
}

// Sets the swept parameter of @p g to one value; @p label describes it.
void ApplySweepValue(const Context& c, const std::string& key, const std::string& parameter,
                     const YAML::Node& value, ExperimentGrid* g, std::string* label) {
  const ConfigReader& r = c.reader;
  if (parameter == "ps") {
    g->ps = {r.Number(value, key, kPs)};
    *label = parameter + "=" + Short(g->ps[0]);
  } else if (parameter == "sigma_position") {
    g->sigma_position = {r.Number(value, key, kSigmaPosition)};
    *label = parameter + "=" + Short(g->sigma_position[0]);
  } else if (parameter == "sigma_rotation_deg") {
    g->sigma_rotation_deg = {r.Number(value, key, kSigmaRotation)};
    *label = parameter + "=" + Short(g->sigma_rotation_deg[0]);
  } else if (parameter == "observation_model") {
    g->observation_models = {r.Choice(value, key, "model", kModels)};
    *label = g->observation_models[0];
  } else if (parameter == "hypotheses") {
    g->hypotheses = {r.Integer(value, key, kHypotheses)};
    *label = "N=" + std::to_string(g->hypotheses[0]);
  } else if (parameter == "agents") {
    const int n = r.Integer(value, key, Range::Closed(2, 8));
    std::vector<std::string> team;
    for (int k = 0; k < n; ++k) {
      team.push_back(g->teams[0][static_cast<std::size_t>(k) % g->teams[0].size()]);
    }
    g->teams = {team};
    *label = "M=" + std::to_string(n);
  } else {  // team
    g->teams = {Team(c, value, key)};
    *label = TeamLabel(g->teams[0]);
  }
}

// The value of a sweep kept as JSON (number, string or list of strings).
nlohmann::json SweepValueJson(const std::string& parameter, const YAML::Node& value) {
  if (value.IsSequence()) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& x : value) list.push_back(x.Scalar());
    return list;
  }
  if (parameter == "observation_model") return value.Scalar();
  if (parameter == "hypotheses" || parameter == "agents") return value.as<int>();
  return value.as<double>();
}

const std::vector<std::string> kSweepParameters = {
    "ps",  "sigma_position", "sigma_rotation_deg", "observation_model", "hypotheses", "agents",
    "team"};

SweepSpec ParseSweep(const Context& c, const YAML::Node& node, std::size_t index,
                     const ExperimentGrid& main) {
  const ConfigReader& r = c.reader;
  const std::string key = IndexKey("sweeps", index);
  const std::string prefix = key + ".";
  r.RequireMap(node, key);
  SweepSpec s;
  s.grid = main;
  s.name = r.Id(node["name"], prefix + "name");
  s.parameter = r.Choice(node["parameter"], prefix + "parameter", "parameter", kSweepParameters);
  ApplyGridKeys(c, node, prefix, {"name", "parameter", "values"}, &s.grid);
  CheckGridComplete(c, prefix, s.grid);
  const YAML::Node values = node["values"];
  if (!values || !values.IsSequence() || values.size() == 0) {
    r.Fail(prefix + "values", "expected a non-empty list");
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    ExperimentGrid probe = s.grid;
    std::string label;
    ApplySweepValue(c, IndexKey(prefix + "values", i), s.parameter, values[i], &probe, &label);
    s.values.push_back(SweepValueJson(s.parameter, values[i]));
    s.labels.push_back(label);
  }
  return s;
}

FigureCase ParseHeatmap(const ConfigReader& r, const YAML::Node& node, const std::string& key) {
  r.CheckKeys(node, key, {"object", "metric"});
  return {r.Scalar<std::string>(node["object"], key + ".object"),
          r.Scalar<std::string>(node["metric"], key + ".metric")};
}

void ParseReport(const Context& c, const YAML::Node& node, ExperimentSpec* spec) {
  const ConfigReader& r = c.reader;
  r.CheckKeys(node, "report", {"heatmaps", "heatmap_method", "reference"});
  if (const YAML::Node heatmaps = node["heatmaps"]) {
    if (!heatmaps.IsSequence()) r.Fail("report.heatmaps", "expected a list of {object, metric}");
    for (std::size_t i = 0; i < heatmaps.size(); ++i) {
      spec->heatmaps.push_back(ParseHeatmap(r, heatmaps[i], IndexKey("report.heatmaps", i)));
    }
  }
  if (node["heatmap_method"]) {
    spec->heatmap_method =
        r.Choice(node["heatmap_method"], "report.heatmap_method", "method", kMethods);
  }
  if (node["reference"]) {
    spec->reference_path = ResolveExisting(
        c, "report.reference", r.Scalar<std::string>(node["reference"], "report.reference"));
  }
}

void ParseHands(const Context& c, const YAML::Node& hands, ExperimentSpec* spec) {
  if (!hands || !hands.IsMap() || hands.size() == 0) {
    c.reader.Fail("experiment.hands", "missing: a map of hand name -> hand YAML");
  }
  for (const auto& h : hands) {
    const std::string key = "experiment.hands." + h.first.Scalar();
    const std::string name = c.reader.Id(h.first, key);
    spec->hands[name] = ResolveExisting(c, key, c.reader.Scalar<std::string>(h.second, key));
  }
}

void ParseSweeps(const Context& c, const YAML::Node& sweeps, ExperimentSpec* spec) {
  if (!sweeps) return;
  if (!sweeps.IsSequence()) c.reader.Fail("sweeps", "expected a list");
  std::set<std::string> names;
  for (std::size_t i = 0; i < sweeps.size(); ++i) {
    spec->sweeps.push_back(ParseSweep(c, sweeps[i], i, spec->main));
    if (!names.insert(spec->sweeps.back().name).second) {
      c.reader.Fail(IndexKey("sweeps", i) + ".name", "duplicate name");
    }
  }
}

std::string TasksPath(const ConfigReader& r, const YAML::Node& e) {
  if (!e["tasks"]) return DefaultTaskLibraryPath();
  const std::string path = r.ExistingFile(e["tasks"], "experiment.tasks");
  return fs::absolute(path).lexically_normal().string();
}

}  // namespace

std::string ExperimentGrid::PreplannerOf(const std::string& object_path) const {
  const auto it = preplanner_by_object.find(ObjectNameOf(object_path));
  return it == preplanner_by_object.end() ? preplanner : it->second;
}

bool ExperimentGrid::IndependentScenes(const std::string& object_path) const {
  return PreplannerOf(object_path) == "trajectory" || sampling_jitter ||
         placement_yaw_deg > 0.0 || placement_offset_m > 0.0;
}

std::uint64_t RepetitionSeed(std::uint64_t base_seed, int rep) {
  return DeriveSeed(base_seed, 100, static_cast<std::uint64_t>(rep));
}

std::string ObjectNameOf(const std::string& object_path) {
  return fs::path(object_path).stem().string();
}

ExperimentSpec ParseExperiment(const std::string& yaml_text, const std::string& source) {
  const ConfigReader r(source, ThrowExperimentError);
  const YAML::Node root = r.Parse(yaml_text);
  r.CheckKeys(root, "", {"experiment", "sweeps", "report"});
  const YAML::Node e = root["experiment"];
  r.RequireMap(e, "experiment");
  ExperimentSpec spec;
  spec.source = source;
  Context c{r, {}, &spec.hands};
  spec.tasks_path = TasksPath(r, e);
  c.tasks = TaskNames(r, spec.tasks_path);
  spec.name = r.Id(e["name"], "experiment.name");
  spec.base_seed = r.Scalar<std::uint64_t>(e["base_seed"], "experiment.base_seed", spec.base_seed);
  spec.run_main = r.Scalar<bool>(e["run_main"], "experiment.run_main", spec.run_main);
  ParseHands(c, e["hands"], &spec);
  ApplyGridKeys(c, e, "experiment.", {"name", "base_seed", "hands", "tasks", "run_main"},
                &spec.main);
  CheckGridComplete(c, "experiment.", spec.main);
  ParseSweeps(c, root["sweeps"], &spec);
  if (root["report"]) ParseReport(c, root["report"], &spec);
  return spec;
}

ExperimentSpec LoadExperiment(const std::string& path) {
  return ParseExperiment(ConfigReader(path, ThrowExperimentError).ReadText(), path);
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
                      t.id = MakeTrialId(id);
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
                        << "  preplanner: ";
                      if (g.sampling_jitter) {
                        y << "{kind: " << g.PreplannerOf(object) << ", jitter: true}\n";
                      } else {
                        y << g.PreplannerOf(object) << "\n";
                      }
                      y << "  preplan_seed: " << g.preplan_seed << "\n";
                      if (g.placement_yaw_deg > 0.0 || g.placement_offset_m > 0.0) {
                        y << "  placement: {yaw_deg: " << Num(g.placement_yaw_deg)
                          << ", offset_m: " << Num(g.placement_offset_m) << "}\n";
                      }
                      y
                        << "  observation: {model: " << model << ", sigma_position: " << Num(sp)
                        << ", sigma_rotation_deg: " << Num(sr)
                        << ", sigma_contact: " << Num(g.sigma_contact) << "}\n"
                        << "  monte_carlo_samples: " << g.monte_carlo_samples << "\n"
                        << "  tasks: " << spec.tasks_path << "\n"
                        << "  agents:\n";
                      for (std::size_t k = 0; k < team.size(); ++k) {
                        y << "    - {id: a" << k + 1 << ", hand: " << spec.hands.at(team[k])
                          << "}\n";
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
                                {"estimate_correlation", g.estimate_correlation},
                                {"preplanner", g.PreplannerOf(object)},
                                {"independent_scenes", g.IndependentScenes(object)}};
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
      const Context c{ConfigReader(spec.source, ThrowExperimentError), {}, &spec.hands};
      ExperimentGrid g = s.grid;
      std::string label;
      ApplySweepValue(c, "sweeps." + s.name, s.parameter, YAML::Load(s.values[i].dump()), &g,
                      &label);
      auto part = ExpandGrid(spec, g, s.name, s.parameter, s.values[i], s.labels[i]);
      all.insert(all.end(), part.begin(), part.end());
    }
  }
  std::set<std::string> ids;
  for (const auto& t : all) {
    if (!ids.insert(t.id).second)
      throw ExperimentError(spec.source + ": duplicate trial id " + t.id);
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
    index +=
        nlohmann::json({{"id", t.id}, {"file", file}, {"seed", t.seed}, {"tags", t.tags}}).dump() +
        "\n";
  }
  const std::string index_path = (fs::path(dir) / "index.jsonl").string();
  std::ofstream out(index_path);
  out << index;
  if (!out) throw std::runtime_error(index_path + ": cannot write");
}

}  // namespace cograsp
