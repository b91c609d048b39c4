#pragma once
/// @file Experiment files (config/experiments/*.yaml): the study as a product
/// of parameter lists plus named one-parameter sweeps, and its expansion into
/// trials with deterministic ids and seeds.

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cograsp/config/config_error.h"

namespace cograsp {

/// A bad experiment file: the message is one line, "FILE: key: problem".
class ExperimentError : public ConfigError {
 public:
  using ConfigError::ConfigError;
};

/// The parameter lists of one block (the main study, or a sweep after its overrides).
struct ExperimentGrid {
  std::vector<std::string> objects;            ///< object YAML paths (resolved).
  std::vector<std::string> metrics;            ///< "NTS" and/or task names.
  std::vector<std::string> methods;            ///< "DI", "DA", "DE".
  std::vector<double> ps = {0.5};              ///< P_S values.
  std::vector<double> sigma_position = {0.005};       ///< sigma_p, metres.
  std::vector<double> sigma_rotation_deg = {2.0};     ///< sigma_r, degrees.
  std::vector<std::string> observation_models = {"pose"};  ///< "pose", "contacts".
  std::vector<int> hypotheses = {60};          ///< N per agent.
  std::vector<std::vector<std::string>> teams; ///< hand names per team, in turn order.
  int repetitions = 1;                         ///< independent seeds per case.
  std::string preplanner = "primitive";        ///< pre-planner kind (objects not in the map).
  /// Pre-planner kind per object name (file stem): `preplanner: {box: trajectory,
  /// aeroplane: primitive}` (a "default" key sets `preplanner`).
  std::map<std::string, std::string> preplanner_by_object;
  std::string preplan_seed = "per_agent";      ///< "per_agent" or "shared" (trial.preplan_seed).
  bool sampling_jitter = false;                ///< trial.preplanner.jitter (seeded grids).
  double placement_yaw_deg = 0.0;              ///< trial.placement.yaw_deg (half-range).
  double placement_offset_m = 0.0;             ///< trial.placement.offset_m (half-range).

  /// The pre-planner kind of the object at @p object_path.
  std::string PreplannerOf(const std::string& object_path) const;
  /// True when the repetitions of a case on @p object_path are independent scenes:
  /// the hypotheses depend on the repetition's seed (trajectory pre-planner, seeded
  /// sampling, or a random placement). False: they are copies of one scene that
  /// differ only in the observation-noise draws.
  bool IndependentScenes(const std::string& object_path) const;
  double sigma_contact = 0.003;                ///< sigma_c (contacts model), metres.
  int monte_carlo_samples = 64;                ///< rollouts for 3+ agents.
  bool estimate_correlation = false;           ///< also compute corr(Q_1, Q_T) rows.
};

/// A named experiment varying one parameter of the main grid.
struct SweepSpec {
  std::string name;        ///< id part and section title.
  std::string parameter;   ///< ps | sigma_position | sigma_rotation_deg |
                           ///< observation_model | hypotheses | agents | team.
  std::vector<nlohmann::json> values;  ///< the values, as written.
  std::vector<std::string> labels;     ///< a short label per value.
  ExperimentGrid grid;     ///< the main grid with the sweep's overrides.
};

/// A case to draw as a Fig. 5 heatmap (and export as .glb scenes).
struct FigureCase {
  std::string object;  ///< object name (file stem).
  std::string metric;  ///< task name (or NTS).
};

/// A whole experiment file.
struct ExperimentSpec {
  std::string source;              ///< the file.
  std::string name;                ///< prefix of every trial id.
  std::uint64_t base_seed = 1;     ///< repetition r has seed DeriveSeed(base, 100, r).
  std::map<std::string, std::string> hands;  ///< hand name -> resolved YAML path.
  std::string tasks_path;          ///< task library (resolved).
  bool run_main = true;            ///< false: only the sweeps.
  ExperimentGrid main;             ///< the main study (Tables I-IV).
  std::vector<SweepSpec> sweeps;   ///< beyond the paper.
  std::vector<FigureCase> heatmaps;   ///< Fig. 5 cases.
  std::string heatmap_method = "DE";  ///< method whose choice the heatmaps mark.
  std::string reference_path;      ///< paper_reference.yaml (may be empty).
};

/// One trial of an experiment.
struct PlannedTrial {
  std::string id;           ///< deterministic, unique, file-name safe.
  std::uint64_t seed = 0;   ///< from base seed and repetition.
  std::string yaml;         ///< the trial file's text (common/planning/README.md).
  nlohmann::json tags;      ///< block ("main" or sweep name), object, metric,
                            ///< method, rep, parameter, value, label, team, ...
};

/// Loads and validates an experiment. @throws ExperimentError naming file and key.
ExperimentSpec LoadExperiment(const std::string& path);

/// Parses from text; @p source anchors relative paths and names errors.
ExperimentSpec ParseExperiment(const std::string& yaml_text, const std::string& source);

/// Every trial, main block first, then each sweep, in a fixed order.
std::vector<PlannedTrial> ExpandExperiment(const ExperimentSpec& spec);

/// The trials of one block of the grid (used by ExpandExperiment).
std::vector<PlannedTrial> ExpandGrid(const ExperimentSpec& spec, const ExperimentGrid& grid,
                                     const std::string& block, const std::string& parameter,
                                     const nlohmann::json& value, const std::string& label);

/// The seed of repetition @p rep (shared by every case of that repetition, so
/// methods are compared on the same noise draws: paired tests).
std::uint64_t RepetitionSeed(std::uint64_t base_seed, int rep);

/// The object name used in ids and reports: the file stem ("box").
std::string ObjectNameOf(const std::string& object_path);

/// Writes every trial as DIR/<id>.yaml and DIR/index.jsonl (id, file, seed, tags).
void WriteTrialFiles(const std::vector<PlannedTrial>& trials, const std::string& dir);

}  // namespace cograsp
