#include "cograsp/experiment/report_tables.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <utility>

namespace cograsp {
namespace {

using json = nlohmann::json;

// The records of one experiment, indexed by the plan.
class Data {
 public:
  Data(const std::vector<PlannedTrial>& plan, const ResultsJournal& results) {
    const std::map<std::string, const TrialRecord*> by_id = results.LastOk();
    for (const auto& t : plan) {
      auto it = by_id.find(t.id);
      if (it == by_id.end()) {
        ++missing;
        continue;
      }
      const json& tags = t.tags;
      std::string key = Key(tags["block"], tags.value("label", ""), tags["object"], tags["metric"],
                            tags["method"], tags["rep"]);
      items[key] = it->second;
      ++found;
    }
  }
  static std::string Key(const std::string& block, const std::string& label,
                         const std::string& object, const std::string& metric,
                         const std::string& method, int rep) {
    return block + "|" + label + "|" + object + "|" + metric + "|" + method + "|" + std::to_string(rep);
  }
  const TrialRecord* Get(const std::string& block, const std::string& label, const std::string& object,
                  const std::string& metric, const std::string& method, int rep) const {
    auto it = items.find(Key(block, label, object, metric, method, rep));
    return it == items.end() ? nullptr : it->second;
  }
  // Any method's record of (object, metric, rep) in the main block (GO is shared).
  const TrialRecord* AnyMethod(const std::string& object, const std::string& metric, int rep,
                        const std::vector<std::string>& methods) const {
    for (const auto& m : methods) {
      if (const TrialRecord* r = Get("main", "", object, metric, m, rep)) return r;
    }
    return nullptr;
  }
  std::map<std::string, const TrialRecord*> items;
  int found = 0;
  int missing = 0;
};

// The numbers of a record the tables use.
enum class Field { kGoQuality, kGoEpsilon, kAchievedQuality, kAchievedEpsilon, kPercentFromGo };

// A field of @p r; NaN without a record.
double Num(const TrialRecord* r, Field field) {
  if (!r) return NAN;
  const RefereeVerdict& v = r->verdict;
  switch (field) {
    case Field::kGoQuality: return v.go.quality.rho;
    case Field::kGoEpsilon: return v.go_epsilon;
    case Field::kAchievedQuality: return v.achieved.rho;
    case Field::kAchievedEpsilon: return v.achieved_epsilon;
    case Field::kPercentFromGo: return v.percent_from_go;
  }
  return NAN;
}

// The GO ("go") or chosen ("achieved") tuple's rho under @p task of an NTS record.
double TaskQ(const TrialRecord* r, const std::string& task, const char* which) {
  if (!r) return NAN;
  const auto it = r->task_qualities.find(task);
  if (it == r->task_qualities.end()) return NAN;
  return std::string(which) == "go" ? it->second.go : it->second.achieved;
}

// corr(best row of Q_1, of Q_T) of a record the runner estimated it for; NaN otherwise.
// The runner keeps it under the record's "q1_qt" key (runner.h).
double RowBestCorrelation(const TrialRecord& r) {
  if (!r.extra.contains("q1_qt")) return NAN;
  return r.extra["q1_qt"].value("row_best_correlation", NAN);
}

// Keeps finite values.
void Push(std::vector<double>* v, double x) {
  if (std::isfinite(x)) v->push_back(x);
}

std::vector<std::string> Tasks(const ExperimentGrid& g) {
  std::vector<std::string> t;
  for (const auto& m : g.metrics) {
    if (m != "NTS") t.push_back(m);
  }
  return t;
}

std::vector<std::string> ObjectNames(const ExperimentGrid& g) {
  std::vector<std::string> o;
  for (const auto& p : g.objects) o.push_back(ObjectNameOf(p));
  return o;
}

bool Has(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

double Increase(const MainStudyTables& s, const Data& data, const std::string& object,
                const std::string& task, int rep) {
  const TrialRecord* ts = data.AnyMethod(object, task, rep, s.methods);
  const TrialRecord* nts = data.AnyMethod(object, "NTS", rep, s.methods);
  const double go_t = Num(ts, Field::kGoQuality);
  const double go_e = TaskQ(nts, task, "go");
  if (!std::isfinite(go_t) || !std::isfinite(go_e) || go_e <= 0.0) return NAN;
  return 100.0 * (go_t - go_e) / go_e;
}

// Table I: per object and task the increases; Avg over the repetitions with every task. The
// intervals are over the object's independent units.
void ComputeTableI(const Data& data, MainStudyTables* s) {
  if (!s->has_nts) return;
  for (const auto& o : s->objects) {
    const bool independent = s->Independent(o);
    std::vector<double> avg;
    for (int r = 0; r < s->repetitions; ++r) {
      std::vector<double> row;
      for (const auto& t : s->tasks) Push(&row, Increase(*s, data, o, t, r));
      if (row.size() == s->tasks.size() && !row.empty()) avg.push_back(Mean(row));
    }
    for (const auto& t : s->tasks) {
      IncreaseCell& cell = s->increase[o][t];
      for (int r = 0; r < s->repetitions; ++r) Push(&cell.samples, Increase(*s, data, o, t, r));
      cell.interval = IntervalOverUnits(cell.samples, independent);
    }
    s->increase_average[o] = IntervalOverUnits(avg, independent);
  }
}

// The tasks of @p o with the largest and smallest mean increase.
ExtremeTasks Extremes(const MainStudyTables& s, const std::string& o) {
  ExtremeTasks e;
  double hi = -INFINITY, lo = INFINITY;
  const auto it = s.increase.find(o);
  if (it == s.increase.end()) return e;
  for (const auto& t : s.tasks) {
    const auto cell = it->second.find(t);
    if (cell == it->second.end() || cell->second.samples.empty()) continue;
    const double m = Mean(cell->second.samples);
    if (m > hi) hi = m, e.largest = t;
    if (m < lo) lo = m, e.smallest = t;
  }
  return e;
}

// Rows GO, DI, DA, DE for one object and task.
std::vector<DetailRow> Detail(const MainStudyTables& s, const Data& data, const std::string& o,
                              const std::string& t) {
  std::vector<std::string> approaches = {"GO"};
  for (const auto& m : s.methods) approaches.push_back(m);
  std::vector<DetailRow> rows;
  for (const auto& approach : approaches) {
    std::vector<double> ts, nts, eps_nts, eps_ts;
    for (int r = 0; r < s.repetitions; ++r) {
      if (approach == "GO") {
        const TrialRecord* a = data.AnyMethod(o, t, r, s.methods);
        const TrialRecord* b = data.AnyMethod(o, "NTS", r, s.methods);
        Push(&ts, Num(a, Field::kGoQuality));
        Push(&eps_ts, Num(a, Field::kGoEpsilon));
        Push(&nts, TaskQ(b, t, "go"));
        Push(&eps_nts, Num(b, Field::kGoQuality));
      } else {
        const TrialRecord* a = data.Get("main", "", o, t, approach, r);
        const TrialRecord* b = data.Get("main", "", o, "NTS", approach, r);
        Push(&ts, Num(a, Field::kAchievedQuality));
        Push(&eps_ts, Num(a, Field::kAchievedEpsilon));
        Push(&nts, TaskQ(b, t, "achieved"));
        Push(&eps_nts, Num(b, Field::kAchievedQuality));
      }
    }
    const bool ind = s.Independent(o);
    rows.push_back({approach, IntervalOverUnits(ts, ind), IntervalOverUnits(nts, ind),
                    IntervalOverUnits(eps_nts, ind), IntervalOverUnits(eps_ts, ind)});
  }
  return rows;
}

// Tables II and III: each object's extreme tasks and their rows.
void ComputeTablesIIandIII(const Data& data, MainStudyTables* s) {
  if (!s->has_nts) return;
  for (const auto& o : s->objects) {
    const ExtremeTasks e = Extremes(*s, o);
    s->extremes[o] = e;
    for (const std::string& t : {e.largest, e.smallest}) {
      if (!t.empty()) s->details[o][t] = Detail(*s, data, o, t);
    }
  }
}

// Table IV: percent from GO per object, method and task, then Avg (the per-repetition mean
// over tasks); the intervals are over the object's independent units.
void ComputeTableIV(const Data& data, MainStudyTables* s) {
  for (const auto& o : s->objects) {
    const bool independent = s->Independent(o);
    std::vector<std::string> rows = s->tasks;
    rows.push_back("Avg");
    for (const auto& t : rows) {
      for (const auto& m : s->methods) {
        std::vector<double> v;
        for (int r = 0; r < s->repetitions; ++r) {
          if (t == "Avg") {
            std::vector<double> row;
            for (const auto& tt : s->tasks) Push(&row, Num(data.Get("main", "", o, tt, m, r), Field::kPercentFromGo));
            if (row.size() == s->tasks.size() && !row.empty()) v.push_back(Mean(row));
          } else {
            Push(&v, Num(data.Get("main", "", o, t, m, r), Field::kPercentFromGo));
          }
        }
        s->decrease[o][m].push_back(IntervalOverUnits(v, independent));
      }
    }
  }
}

SignTestRow SignRow(const std::string& name, bool per_case_means, const UnitSignTest& units) {
  const SignTest& t = units.test;
  return {name, per_case_means, units, t.a_better + t.b_better + t.ties};
}

// The paired sign tests over independent units; where some repetitions are units, also over
// one mean per case (as in the paper).
void ComputeSignTests(const Data& data, MainStudyTables* s) {
  struct Cmp {
    std::string name;
    std::function<double(const std::string&, const std::string&, int)> a, b;
  };
  auto achieved = [&](const std::string& m) {
    return [&, m](const std::string& o, const std::string& t, int r) {
      return Num(data.Get("main", "", o, t, m, r), Field::kAchievedQuality);
    };
  };
  auto go = [&](const std::string& o, const std::string& t, int r) {
    return Num(data.AnyMethod(o, t, r, s->methods), Field::kGoQuality);
  };
  auto go_eps = [&](const std::string& o, const std::string& t, int r) {
    return TaskQ(data.AnyMethod(o, "NTS", r, s->methods), t, "go");
  };
  const std::vector<std::string>& methods = s->methods;
  std::vector<Cmp> cmps;
  if (s->has_nts) cmps.push_back({"GO with task metric vs GO with ε (Table I)", go, go_eps});
  if (Has(methods, "DA") && Has(methods, "DI")) cmps.push_back({"DA vs DI", achieved("DA"), achieved("DI")});
  if (Has(methods, "DE") && Has(methods, "DI")) cmps.push_back({"DE vs DI", achieved("DE"), achieved("DI")});
  if (Has(methods, "DE") && Has(methods, "DA")) cmps.push_back({"DE vs DA", achieved("DE"), achieved("DA")});
  if (Has(methods, "DE")) cmps.push_back({"DE vs GO", achieved("DE"), go});
  for (const auto& c : cmps) {
    std::vector<CasePairs> cases, means;
    for (const auto& o : s->objects) {
      for (const auto& t : s->tasks) {
        CasePairs pairs;
        pairs.independent_repetitions = s->Independent(o);
        for (int r = 0; r < s->repetitions; ++r) {
          const double x = c.a(o, t, r), y = c.b(o, t, r);
          if (!std::isfinite(x) || !std::isfinite(y)) continue;
          pairs.a.push_back(x), pairs.b.push_back(y);
        }
        cases.push_back(pairs);
        pairs.independent_repetitions = false;  // one unit per case: its mean
        means.push_back(std::move(pairs));
      }
    }
    const UnitSignTest units = SignTestOverUnits(cases);
    s->sign_tests.push_back(SignRow(c.name, false, units));
    if (units.repetition_units > 0) {
      UnitSignTest per_case = SignTestOverUnits(means);
      per_case.unit = std::to_string(per_case.case_units + per_case.single_runs) +
                      " case means (one per case, as in the paper)";
      s->sign_tests.push_back(SignRow(c.name, true, per_case));
    }
  }
}

// The Fig. 5 cases: repetition 0 of the heatmap method, and its record.
void ComputeHeatmapCases(const ExperimentSpec& spec, const std::vector<PlannedTrial>& plan,
                         const Data& data, MainStudyTables* s) {
  s->heatmap_method = spec.heatmap_method;
  for (const auto& c : spec.heatmaps) {
    HeatmapCase h{c.object, c.metric, std::nullopt, std::nullopt};
    for (const auto& p : plan) {
      if (p.tags["block"] == "main" && p.tags["object"] == c.object && p.tags["metric"] == c.metric &&
          p.tags["method"] == spec.heatmap_method && p.tags["rep"] == 0) {
        h.trial = p;
        break;
      }
    }
    if (const TrialRecord* r = data.Get("main", "", c.object, c.metric, spec.heatmap_method, 0)) {
      h.recorded = std::make_pair(Num(r, Field::kGoQuality), Num(r, Field::kAchievedQuality));
    }
    s->heatmaps.push_back(std::move(h));
  }
}

double MeanIncrease(const MainStudyTables& s, const std::string& o, const std::string& t) {
  if (s.increase.count(o) && s.increase.at(o).count(t) && !s.increase.at(o).at(t).samples.empty()) {
    return Mean(s.increase.at(o).at(t).samples);
  }
  return NAN;
}

std::vector<std::pair<double, std::string>> ByDecrease(std::vector<std::pair<double, std::string>> v) {
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  return v;
}

// What the comparison finds for object @p o, which the paper's Table I lists.
ComparisonFinding Finding(const MainStudyTables& s, const PaperReference& ref, const std::string& o) {
  ComparisonFinding f;
  f.object = o;
  double hi = -INFINITY, lo = INFINITY;
  for (const auto& t : s.tasks) {
    const std::optional<double> v = ref.TableI(o, t);
    if (!v) continue;
    if (*v > hi) hi = *v, f.paper.largest = t;
    if (*v < lo) lo = *v, f.paper.smallest = t;
  }
  f.ours = Extremes(s, o);
  std::vector<std::pair<double, std::string>> ours, paper;
  for (const auto& m : s.methods) {
    const auto& col = s.decrease.at(o).at(m);
    if (!col.empty() && col.back().n) ours.push_back({col.back().mean, m});
    if (const auto p = ref.TableIV(o, m, "avg")) paper.push_back({*p, m});
  }
  f.ours_order = ByDecrease(ours);
  f.paper_order = ByDecrease(paper);
  return f;
}

PaperValue Beside(std::optional<double> paper, const MeanInterval& ours) {
  PaperValue v{paper, ours, NAN};
  if (paper && ours.n > 0) v.difference = ours.mean - *paper;
  return v;
}

// The paper's case of @p table ("II" or "III") for object @p o beside our rows of that task.
DetailComparison CompareDetail(const MainStudyTables& s, const Data& data, const std::string& table,
                               const std::map<std::string, PaperDetailCase>& cases,
                               const std::string& o) {
  DetailComparison c;
  c.table = table;
  c.object = o;
  c.task = cases.at(o).task;
  const auto e = s.extremes.find(o);
  if (e != s.extremes.end()) c.ours_task = table == "II" ? e->second.largest : e->second.smallest;
  // A task the experiment does not plan has no records: our columns are n/a.
  for (const DetailRow& ours : Detail(s, data, o, c.task)) {
    const std::optional<PaperDetailRow> p = PaperReference::Row(cases, o, ours.approach);
    DetailComparisonRow row;
    row.approach = ours.approach;
    row.epsilon = Beside(p ? std::optional<double>(p->epsilon) : std::nullopt, ours.epsilon_nts);
    row.task_ts = Beside(p ? std::optional<double>(p->rho_ts) : std::nullopt, ours.task_ts);
    row.task_nts = Beside(p ? std::optional<double>(p->rho_nts) : std::nullopt, ours.task_nts);
    c.rows.push_back(std::move(row));
  }
  return c;
}

// The comparison with the paper's Tables I-IV.
ComparisonTable ComputeComparison(const MainStudyTables& s, const Data& data,
                                  const PaperReference& ref) {
  ComparisonTable c;
  // Shown relative to the working directory when inside it, so that a report
  // made in a checkout names the file as the experiment YAML does.
  std::error_code ec;
  const std::filesystem::path shown = std::filesystem::proximate(ref.source, ec);
  c.reference_path = ec || shown.empty() || *shown.begin() == ".." ? ref.source : shown.string();
  for (const auto& o : s.objects) {
    std::vector<std::string> rows = s.tasks;
    rows.push_back("avg");
    for (std::size_t ti = 0; ti < rows.size(); ++ti) {
      const std::string& t = rows[ti];
      ComparisonRow row;
      row.object = o;
      row.task = t;
      row.paper_increase = ref.TableI(o, t);
      if (t == "avg") {
        std::vector<double> means;
        for (const auto& tt : s.tasks) Push(&means, MeanIncrease(s, o, tt));
        if (!means.empty()) row.ours_increase = Mean(means);
      } else {
        row.ours_increase = MeanIncrease(s, o, t);
      }
      for (const auto& m : s.methods) {
        row.paper_decrease.push_back(ref.TableIV(o, m, t));
        const auto& col = s.decrease.at(o).at(m);
        row.ours_decrease.push_back(ti < col.size() && col[ti].n ? col[ti].mean : NAN);
      }
      c.rows.push_back(std::move(row));
    }
  }
  for (const auto& o : s.objects) {
    if (ref.table1.count(o)) c.findings.push_back(Finding(s, ref, o));
  }
  if (s.has_nts) {
    for (const auto& [table, cases] :
         {std::make_pair("II", &ref.table2), std::make_pair("III", &ref.table3)}) {
      for (const auto& o : s.objects) {
        if (cases->count(o)) c.details.push_back(CompareDetail(s, data, table, *cases, o));
      }
    }
  }
  return c;
}

MainStudyTables ComputeMainStudy(const ExperimentSpec& spec, const std::vector<PlannedTrial>& plan,
                                 const Data& data, const std::optional<PaperReference>& reference) {
  MainStudyTables s;
  s.objects = ObjectNames(spec.main);
  s.tasks = Tasks(spec.main);
  s.methods = spec.main.methods;
  s.repetitions = spec.main.repetitions;
  s.base_seed = spec.base_seed;
  s.has_nts = Has(spec.main.metrics, "NTS");
  for (const auto& p : spec.main.objects) s.independent[ObjectNameOf(p)] = spec.main.IndependentScenes(p);
  ComputeTableI(data, &s);
  ComputeTablesIIandIII(data, &s);
  ComputeTableIV(data, &s);
  ComputeSignTests(data, &s);
  ComputeHeatmapCases(spec, plan, data, &s);
  if (reference) s.comparison = ComputeComparison(s, data, *reference);
  return s;
}

bool NumericParameter(const std::string& p) {
  return p != "team" && p != "observation_model";
}

double XOf(const SweepSpec& s, std::size_t i) {
  if (!NumericParameter(s.parameter)) return static_cast<double>(i);
  if (s.parameter == "sigma_position") return 1000.0 * s.values[i].get<double>();
  return s.values[i].get<double>();
}

// % from GO per method and value, pooled over the sweep's objects, metrics and repetitions;
// the units are trials where repetitions are independent scenes, else case means.
SweepTable ComputeSweep(const SweepSpec& s, const Data& data) {
  SweepTable table;
  table.name = s.name;
  table.parameter = s.parameter;
  table.methods = s.grid.methods;
  table.estimate_correlation = s.grid.estimate_correlation;
  table.numeric = NumericParameter(s.parameter);
  for (const auto& p : s.grid.objects) table.independent[ObjectNameOf(p)] = s.grid.IndependentScenes(p);
  bool any_value = false;
  for (std::size_t v = 0; v < s.values.size(); ++v) {
    SweepRow row;
    row.label = s.labels[v];
    row.x = XOf(s, v);
    std::vector<double> corr;
    for (const std::string& m : s.grid.methods) {
      std::vector<double> x;
      for (const auto& o : ObjectNames(s.grid)) {
        // Units: each trial when repetitions are independent scenes, else the case mean.
        const bool independent = table.independent.at(o);
        for (const auto& t : s.grid.metrics) {
          std::vector<double> case_values;
          for (int r = 0; r < s.grid.repetitions; ++r) {
            const TrialRecord* rec = data.Get(s.name, s.labels[v], o, t, m, r);
            if (!rec) continue;
            ++row.trials;
            if (!(Num(rec, Field::kGoQuality) > 0.0)) ++row.go_zero;
            Push(independent ? &x : &case_values, Num(rec, Field::kPercentFromGo));
            Push(&corr, RowBestCorrelation(*rec));
          }
          if (!case_values.empty()) x.push_back(Mean(case_values));
        }
      }
      row.percent_from_go.push_back(TInterval(x));
      any_value = any_value || !x.empty();
    }
    if (s.grid.estimate_correlation) row.correlation = TInterval(corr);
    table.rows.push_back(std::move(row));
  }
  // A line plot needs a value; a bar chart draws empty bars.
  table.plotted = !table.numeric || any_value;
  return table;
}

}  // namespace

ReportTables ComputeReportTables(const ExperimentSpec& spec, const std::vector<PlannedTrial>& plan,
                                 const ResultsJournal& results,
                                 const std::optional<PaperReference>& reference) {
  const Data data(plan, results);
  ReportTables tables;
  tables.name = spec.name;
  tables.source = spec.source;
  tables.planned = static_cast<int>(plan.size());
  tables.found = data.found;
  tables.missing = data.missing;
  tables.bad_lines = results.bad_lines();
  if (spec.run_main) tables.main = ComputeMainStudy(spec, plan, data, reference);
  for (const auto& s : spec.sweeps) tables.sweeps.push_back(ComputeSweep(s, data));
  return tables;
}

}  // namespace cograsp
