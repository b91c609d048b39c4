#pragma once
/// @file Every table of the experiment report, computed from the typed records before any is
/// formatted. Formatting (report.md, figures) reads these structs only, so the parts of the
/// report can be formatted in any order and any number of times.
///
/// Missing numbers are NaN (a case without records, an interval of no sample); the formatter
/// writes them as "n/a".

#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cograsp/experiment/experiment.h"
#include "cograsp/experiment/paper_reference.h"
#include "cograsp/experiment/statistics.h"
#include "cograsp/planning/result.h"

namespace cograsp {

/// Table I cell: the increase (%) of one object and task, per repetition, and its interval.
struct IncreaseCell {
  std::vector<double> samples;  ///< finite per-repetition increases, in repetition order.
  /// IntervalOverUnits(samples, independent): the t-interval over the repetitions when they
  /// are independent scenes, else one unit (the case mean, n = 1, no interval).
  MeanInterval interval;
};

/// The tasks of one object with the largest and smallest mean Table I increase ("" if none).
struct ExtremeTasks {
  std::string largest;
  std::string smallest;
};

/// A row of Tables II and III (approach GO or a method) for one object and task; each value
/// over the object's independent units (IntervalOverUnits, as IncreaseCell::interval).
struct DetailRow {
  std::string approach;     ///< "GO", "DI", "DA" or "DE".
  MeanInterval task_ts;     ///< rho_T planned with T.
  MeanInterval task_nts;    ///< rho_T planned with epsilon.
  MeanInterval epsilon_nts; ///< epsilon planned with epsilon.
  MeanInterval epsilon_ts;  ///< epsilon of the T-planned grasp.
};

/// A paired sign test over independent units (SignTestOverUnits, issue 11 item 3).
struct SignTestRow {
  std::string comparison;  ///< "DA vs DI", ...
  /// false: over the independent units of the cases (each repetition of a case whose
  /// repetitions are independent scenes; the mean of a case whose repetitions copy one
  /// scene; the run of a case run once). true: the same comparison over one mean per case
  /// (as in the paper), a second row present only when some repetitions are units.
  bool per_case_means = false;
  /// The test and its units; units.unit names them for the report's unit column, e.g.
  /// "120 repetitions (independent scenes)" or "12 case means (one per case, as in the paper)".
  UnitSignTest units;
  int pairs = 0;  ///< units compared (the n column): A better + B better + ties.
};

/// The Fig. 5 case of one object and metric: the trial to re-run and the record to compare.
struct HeatmapCase {
  std::string object;
  std::string metric;
  std::optional<PlannedTrial> trial;  ///< repetition 0 of the heatmap method; none: not planned.
  /// GO rho and achieved rho of that trial's record, when it has an ok record.
  std::optional<std::pair<double, double>> recorded;
};

/// A row of the comparison with the paper: one object and task (or "avg").
struct ComparisonRow {
  std::string object;
  std::string task;
  std::optional<double> paper_increase;   ///< Table I of the paper.
  double ours_increase = NAN;             ///< mean of our Table I samples.
  std::vector<std::optional<double>> paper_decrease;  ///< Table IV of the paper, per method.
  std::vector<double> ours_decrease;      ///< our Table IV mean, per method (NaN: none).
};

/// What the comparison finds for one object of the paper's Table I.
struct ComparisonFinding {
  std::string object;
  ExtremeTasks paper;
  ExtremeTasks ours;
  /// (average % from GO, method), largest first.
  std::vector<std::pair<double, std::string>> paper_order, ours_order;
};

/// One number of the paper's Table II or III beside ours.
struct PaperValue {
  std::optional<double> paper;  ///< as printed.
  MeanInterval ours;            ///< over the object's independent units (as DetailRow).
  double difference = NAN;      ///< ours.mean - paper; NaN when either is missing.
};

/// One approach's row of the comparison with the paper's Table II or III.
struct DetailComparisonRow {
  std::string approach;  ///< "GO", "DI", "DA" or "DE".
  PaperValue epsilon;    ///< ε planned with ε (the paper's "No task" row).
  PaperValue task_ts;    ///< ρ_T planned with T ("ρ / TS").
  PaperValue task_nts;   ///< ρ_T planned with ε ("ρ / NTS").
};

/// One case of the paper's Table II or III (its object and task) beside ours.
struct DetailComparison {
  std::string table;   ///< "II" (the paper's largest Table I increase) or "III" (smallest).
  std::string object;
  std::string task;    ///< the paper's task for this object.
  /// Our own task for the same table (our largest or smallest Table I increase; "" if none).
  std::string ours_task;
  std::vector<DetailComparisonRow> rows;  ///< GO, then each method of the experiment.
};

/// The comparison with the paper's Tables I-IV (config/experiments/paper_reference.yaml).
struct ComparisonTable {
  std::string reference_path;
  std::vector<ComparisonRow> rows;  ///< Tables I and IV.
  std::vector<ComparisonFinding> findings;
  /// Tables II and III: the paper's cases of the objects both have, Table II first.
  std::vector<DetailComparison> details;
};

/// Tables I-IV, the sign tests, the Fig. 5 cases and the comparison of the main study.
struct MainStudyTables {
  std::vector<std::string> objects, tasks, methods;
  int repetitions = 0;
  std::uint64_t base_seed = 0;
  bool has_nts = false;  ///< without NTS trials Tables I-III are not available.
  /// Per object: its repetitions are independent scenes (ExperimentGrid::IndependentScenes),
  /// so each repetition is a unit of the intervals and sign tests; false: they copy one scene
  /// (only the observation noise differs) and the case mean is the unit.
  std::map<std::string, bool> independent;
  bool Independent(const std::string& object) const {
    const auto it = independent.find(object);
    return it != independent.end() && it->second;
  }
  /// Table I, object -> task (empty without NTS trials).
  std::map<std::string, std::map<std::string, IncreaseCell>> increase;
  /// Table I's Avg column, object -> interval of the per-repetition means over tasks.
  std::map<std::string, MeanInterval> increase_average;
  /// Tables II and III: object -> its extreme tasks.
  std::map<std::string, ExtremeTasks> extremes;
  /// Rows GO and each method, object -> task, for the tasks of `extremes`.
  std::map<std::string, std::map<std::string, std::vector<DetailRow>>> details;
  /// Table IV: object -> method -> interval per task, then Avg.
  std::map<std::string, std::map<std::string, std::vector<MeanInterval>>> decrease;
  std::vector<SignTestRow> sign_tests;
  std::string heatmap_method;
  std::vector<HeatmapCase> heatmaps;
  std::optional<ComparisonTable> comparison;  ///< when a reference is given.
};

/// One value of a sweep.
struct SweepRow {
  std::string label;
  double x = 0.0;  ///< the value on the plot's axis (its index for non-numeric parameters).
  /// Per method of the sweep: the TInterval pooled over the sweep's objects and metrics; its
  /// units are the trials of objects whose repetitions are independent scenes and the case
  /// means (over repetitions) of the others, so n counts units, not trials.
  std::vector<MeanInterval> percent_from_go;
  MeanInterval correlation;  ///< corr(best row of Q_1, of Q_T), with estimate_correlation.
  int trials = 0;            ///< records counted (over all methods).
  int go_zero = 0;           ///< of them with GO = 0.
};

/// The table and plots of one sweep.
struct SweepTable {
  std::string name;
  std::string parameter;
  std::vector<std::string> methods;
  bool estimate_correlation = false;
  bool numeric = true;  ///< a line plot over the value; else a bar chart over the labels.
  /// Per object of the sweep: its repetitions are independent scenes (trials are units).
  std::map<std::string, bool> independent;
  std::vector<SweepRow> rows;
  /// The sweep's figures are drawn: a bar chart always; a line plot only when some method has
  /// a value (a partial run's sweep without records yet has none, and draws nothing). A line
  /// plot draws a line only for the methods with values.
  bool plotted = true;
};

/// Every table of the report.
struct ReportTables {
  std::string name;     ///< experiment name.
  std::string source;   ///< experiment file.
  int planned = 0;      ///< trials the experiment plans.
  int found = 0;        ///< of them with an ok record.
  int missing = 0;      ///< of them without.
  int bad_lines = 0;    ///< unreadable lines of results.jsonl.
  std::optional<MainStudyTables> main;  ///< when the experiment runs the main study.
  std::vector<SweepTable> sweeps;
};

/// Computes every table from @p results, matched to @p plan by trial id (the last ok record
/// of an id wins), and the comparison with @p reference when given (the experiment's
/// report.reference, read by LoadPaperReference). Reads its arguments only.
ReportTables ComputeReportTables(const ExperimentSpec& spec, const std::vector<PlannedTrial>& plan,
                                 const ResultsJournal& results,
                                 const std::optional<PaperReference>& reference = std::nullopt);

}  // namespace cograsp
