#include "cograsp/experiment/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "cograsp/experiment/statistics.h"
#include "cograsp/figures/trial_figures.h"
#include "cograsp/planning/engine.h"
#include "cograsp/planning/trial_session.h"
#include "cograsp/planning/matrices.h"
#include "cograsp/plot/plot.h"

namespace cograsp {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

const std::vector<std::string> kMethods = {"DI", "DA", "DE"};

std::string F(double v, int digits = 4) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

std::string G(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.4g", v);
  return buf;
}

std::string MI(const MeanInterval& m, int digits) {
  if (m.n == 0) return "n/a";
  if (m.n < 2) return F(m.mean, digits);
  return F(m.mean, digits) + " ± " + F(m.half_width, digits);
}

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

struct Study {
  const ExperimentSpec* spec;
  const Data* data;
  std::vector<std::string> objects, tasks, methods;
  int reps = 0;
  bool has_nts = false;
  // Per object: its repetitions are independent scenes (else copies of one scene).
  std::map<std::string, bool> independent;
  bool Independent(const std::string& o) const {
    const auto it = independent.find(o);
    return it != independent.end() && it->second;
  }
  // The unit of an object's intervals, for the tables' captions.
  std::string UnitsText() const {
    if (reps == 1) return "one run per case: each case is one unit, no interval";
    std::string text;
    for (const auto& o : objects) {
      text += (text.empty() ? "" : "; ") + o + ": " +
              (Independent(o) ? "over " + std::to_string(reps) + " repetitions (independent scenes)"
                              : std::string("one unit per case (its ") + std::to_string(reps) +
                                    " repetitions copy one scene: mean only, no interval)");
    }
    return text;
  }
  // Table I values per object and task: per-rep increases.
  std::map<std::string, std::map<std::string, std::vector<double>>> increase;
};

double Increase(const Study& s, const std::string& object, const std::string& task, int rep) {
  const TrialRecord* ts = s.data->AnyMethod(object, task, rep, s.methods);
  const TrialRecord* nts = s.data->AnyMethod(object, "NTS", rep, s.methods);
  const double go_t = Num(ts, Field::kGoQuality);
  const double go_e = TaskQ(nts, task, "go");
  if (!std::isfinite(go_t) || !std::isfinite(go_e) || go_e <= 0.0) return NAN;
  return 100.0 * (go_t - go_e) / go_e;
}

void TableI(Study* s, std::ostream& md) {
  md << "## Table I: increase in TS quality of GO, task metric instead of ε\n\n"
     << "Per object and task: 100 (ρ_T(GO_T) − ρ_T(GO_ε)) / ρ_T(GO_ε), where GO_T is the "
        "global optimum planned with task T's Q-distance and GO_ε the one planned with ε; "
        "mean ± 95 % t-interval over independent units (%). Avg: per-repetition mean over "
        "tasks. Units: " << s->UnitsText() << ". GO_T and GO_ε of a case are computed on the "
        "same hypothesis pairs (one candidate set per case), so every entry is ≥ 0 by "
        "construction.\n\n";
  if (!s->has_nts) {
    md << "*Not available: the experiment has no NTS trials.*\n\n";
    return;
  }
  md << "| object |";
  for (const auto& t : s->tasks) md << " " << t << " |";
  md << " Avg |\n|---|";
  for (std::size_t i = 0; i <= s->tasks.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& o : s->objects) {
    md << "| " << o << " |";
    std::vector<double> avg;
    for (int r = 0; r < s->reps; ++r) {
      std::vector<double> row;
      for (const auto& t : s->tasks) Push(&row, Increase(*s, o, t, r));
      if (row.size() == s->tasks.size() && !row.empty()) avg.push_back(Mean(row));
    }
    for (const auto& t : s->tasks) {
      std::vector<double>& v = s->increase[o][t];
      for (int r = 0; r < s->reps; ++r) Push(&v, Increase(*s, o, t, r));
      md << " " << MI(IntervalOverUnits(v, s->Independent(o)), 2) << " |";
    }
    md << " " << MI(IntervalOverUnits(avg, s->Independent(o)), 2) << " |\n";
  }
  md << "\n";
}

// Rows GO, DI, DA, DE for one object and task.
void TableDetail(const Study& s, const std::string& o, const std::string& t, std::ostream& md) {
  md << "**" << o << " / " << t << "** ("
     << (s.reps == 1 ? std::string("one run")
         : s.Independent(o) ? "mean ± 95 % interval over " + std::to_string(s.reps) +
                                " repetitions (independent scenes)"
                          : "mean of " + std::to_string(s.reps) +
                                " repetitions that copy one scene: one unit, no interval")
     << ")\n\n"
     << "| approach | ρ_" << t << " planned with " << t << " (TS) | ρ_" << t
     << " planned with ε (NTS) | ε planned with ε (no task) | ε of the TS-planned grasp |\n"
     << "|---|---|---|---|---|\n";
  std::vector<std::string> rows = {"GO"};
  for (const auto& m : s.methods) rows.push_back(m);
  for (const auto& row : rows) {
    std::vector<double> ts, nts, eps_nts, eps_ts;
    for (int r = 0; r < s.reps; ++r) {
      if (row == "GO") {
        const TrialRecord* a = s.data->AnyMethod(o, t, r, s.methods);
        const TrialRecord* b = s.data->AnyMethod(o, "NTS", r, s.methods);
        Push(&ts, Num(a, Field::kGoQuality));
        Push(&eps_ts, Num(a, Field::kGoEpsilon));
        Push(&nts, TaskQ(b, t, "go"));
        Push(&eps_nts, Num(b, Field::kGoQuality));
      } else {
        const TrialRecord* a = s.data->Get("main", "", o, t, row, r);
        const TrialRecord* b = s.data->Get("main", "", o, "NTS", row, r);
        Push(&ts, Num(a, Field::kAchievedQuality));
        Push(&eps_ts, Num(a, Field::kAchievedEpsilon));
        Push(&nts, TaskQ(b, t, "achieved"));
        Push(&eps_nts, Num(b, Field::kAchievedQuality));
      }
    }
    const bool ind = s.Independent(o);
    md << "| " << row << " | " << MI(IntervalOverUnits(ts, ind), 5) << " | "
       << MI(IntervalOverUnits(nts, ind), 5) << " | " << MI(IntervalOverUnits(eps_nts, ind), 5)
       << " | " << MI(IntervalOverUnits(eps_ts, ind), 5) << " |\n";
  }
  md << "\n";
}

std::pair<std::string, std::string> Extremes(const Study& s, const std::string& o) {
  std::string best, worst;
  double hi = -INFINITY, lo = INFINITY;
  for (const auto& t : s.tasks) {
    auto it = s.increase.find(o);
    if (it == s.increase.end() || !it->second.count(t) || it->second.at(t).empty()) continue;
    const double m = Mean(it->second.at(t));
    if (m > hi) hi = m, best = t;
    if (m < lo) lo = m, worst = t;
  }
  return {best, worst};
}

void TablesIIandIII(const Study& s, std::ostream& md) {
  md << "## Tables II and III: the tasks with the largest and smallest increase\n\n"
     << "TS: ρ of the task of the grasp each approach chose when planning with the task metric; "
        "NTS: ρ of the same task of the grasp it chose when planning with ε (the paper's "
        "columns); also ε of both.\n\n";
  if (!s.has_nts) {
    md << "*Not available: the experiment has no NTS trials.*\n\n";
    return;
  }
  md << "### Table II: largest increase\n\n";
  for (const auto& o : s.objects) {
    const auto e = Extremes(s, o);
    if (!e.first.empty()) TableDetail(s, o, e.first, md);
  }
  md << "### Table III: smallest increase\n\n";
  for (const auto& o : s.objects) {
    const auto e = Extremes(s, o);
    if (!e.second.empty()) TableDetail(s, o, e.second, md);
  }
}

// Table IV: percent from GO; returns per object/method/task the intervals (for plots).
std::map<std::string, std::map<std::string, std::vector<MeanInterval>>> TableIV(const Study& s,
                                                                                std::ostream& md) {
  std::map<std::string, std::map<std::string, std::vector<MeanInterval>>> out;
  md << "## Table IV: decrease of each decentralized method from GO\n\n"
     << "100 (ρ_method − ρ_GO) / ρ_GO with the task metric, mean ± 95 % t-interval over "
        "independent units (%). Avg: per-repetition mean over tasks, then the interval. Units: "
     << s.UnitsText() << ".\n\n";
  for (const auto& o : s.objects) {
    md << "**" << o << "**\n\n| task |";
    for (const auto& m : s.methods) md << " " << m << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < s.methods.size(); ++i) md << "---|";
    md << "\n";
    std::vector<std::string> rows = s.tasks;
    rows.push_back("Avg");
    for (const auto& t : rows) {
      md << "| " << t << " |";
      for (const auto& m : s.methods) {
        std::vector<double> v;
        for (int r = 0; r < s.reps; ++r) {
          if (t == "Avg") {
            std::vector<double> row;
            for (const auto& tt : s.tasks) Push(&row, Num(s.data->Get("main", "", o, tt, m, r), Field::kPercentFromGo));
            if (row.size() == s.tasks.size() && !row.empty()) v.push_back(Mean(row));
          } else {
            Push(&v, Num(s.data->Get("main", "", o, t, m, r), Field::kPercentFromGo));
          }
        }
        const MeanInterval mi = IntervalOverUnits(v, s.Independent(o));
        out[o][m].push_back(mi);
        md << " " << MI(mi, 2) << " |";
      }
      md << "\n";
    }
    md << "\n";
  }
  return out;
}

void SignRow(const std::string& name, const UnitSignTest& u, std::ostream& md) {
  const SignTest& st = u.test;
  char p[32];
  std::snprintf(p, sizeof(p), "%.6g", st.p_value);
  md << "| " << name << " | " << u.unit << " | " << (st.a_better + st.b_better + st.ties) << " | "
     << st.a_better << " | " << st.b_better << " | " << st.ties << " | " << p << " |\n";
}

void SignTests(const Study& s, std::ostream& md) {
  md << "## Paired sign tests\n\n"
     << "Exact two-sided binomial test at p = ½ over the pairs that differ; ties (equal within "
        "1e-9 relative) are dropped. Each test is over independent units only, named in the "
        "unit column: a repetition is a unit when repetitions are independent scenes (seeded "
        "sampling or a random placement); when they copy one scene (only the observation noise "
        "differs) the case mean is the unit. Where repetitions are units, a second row repeats "
        "the test over the per-case means (as in the paper, one run per case).\n\n"
     << "| comparison (A vs B) | unit | n | A better | B better | ties | p |\n"
     << "|---|---|---|---|---|---|---|\n";
  struct Cmp {
    std::string name;
    std::function<double(const std::string&, const std::string&, int)> a, b;
  };
  auto achieved = [&](const std::string& m) {
    return [&, m](const std::string& o, const std::string& t, int r) {
      return Num(s.data->Get("main", "", o, t, m, r), Field::kAchievedQuality);
    };
  };
  auto go = [&](const std::string& o, const std::string& t, int r) {
    return Num(s.data->AnyMethod(o, t, r, s.methods), Field::kGoQuality);
  };
  auto go_eps = [&](const std::string& o, const std::string& t, int r) {
    return TaskQ(s.data->AnyMethod(o, "NTS", r, s.methods), t, "go");
  };
  std::vector<Cmp> cmps;
  if (s.has_nts) cmps.push_back({"GO with task metric vs GO with ε (Table I)", go, go_eps});
  if (Has(s.methods, "DA") && Has(s.methods, "DI")) cmps.push_back({"DA vs DI", achieved("DA"), achieved("DI")});
  if (Has(s.methods, "DE") && Has(s.methods, "DI")) cmps.push_back({"DE vs DI", achieved("DE"), achieved("DI")});
  if (Has(s.methods, "DE") && Has(s.methods, "DA")) cmps.push_back({"DE vs DA", achieved("DE"), achieved("DA")});
  if (Has(s.methods, "DE")) cmps.push_back({"DE vs GO", achieved("DE"), go});
  for (const auto& c : cmps) {
    std::vector<CasePairs> cases, means;
    for (const auto& o : s.objects) {
      for (const auto& t : s.tasks) {
        CasePairs pairs;
        pairs.independent_repetitions = s.Independent(o);
        for (int r = 0; r < s.reps; ++r) {
          const double x = c.a(o, t, r), y = c.b(o, t, r);
          if (!std::isfinite(x) || !std::isfinite(y)) continue;
          pairs.a.push_back(x), pairs.b.push_back(y);
        }
        cases.push_back(pairs);
        pairs.independent_repetitions = false;
        means.push_back(pairs);
      }
    }
    const UnitSignTest units = SignTestOverUnits(cases);
    SignRow(c.name, units, md);
    if (units.repetition_units > 0) {
      UnitSignTest per_case = SignTestOverUnits(means);
      per_case.unit = std::to_string(per_case.case_units + per_case.single_runs) +
                      " case means (one per case, as in the paper)";
      SignRow(c.name, per_case, md);
    }
  }
  md << "\n";
}

void BarCharts(const Study& s,
               const std::map<std::string, std::map<std::string, std::vector<MeanInterval>>>& t4,
               const std::string& dir, std::vector<std::string>* files, std::ostream& md) {
  for (const auto& o : s.objects) {
    BarChartSpec spec;
    spec.title = "Table IV, " + o + ": decrease from GO (mean, 95 % interval)";
    spec.y_label = "% from GO";
    spec.groups = s.tasks;
    spec.groups.push_back("Avg");
    for (const auto& m : s.methods) {
      BarSeries series;
      series.name = m;
      for (const auto& mi : t4.at(o).at(m)) {
        series.values.push_back(mi.n ? mi.mean : 0.0);
        series.errors.push_back(mi.half_width);
      }
      spec.series.push_back(series);
    }
    const std::string name = "figures/table4_" + o + ".png";
    WriteBarChart(dir + "/" + name, spec);
    files->push_back(dir + "/" + name);
    md << "![Table IV " << o << "](" << name << ")\n\n";
  }
}

void Heatmaps(const ExperimentSpec& spec, const std::vector<PlannedTrial>& plan, const Data& data,
              const std::string& dir, const ReportOptions& options,
              std::vector<std::string>* files, std::ostream& md) {
  if (spec.heatmaps.empty()) return;
  md << "## Fig. 5: joint-quality heatmaps, and the chosen grasps as scenes\n\n"
     << "Q_T(i, j) of every pair of the two agents' hypotheses (true hands), repetition 0, "
     << "re-run in-process from the trial file; ring: GO, cross: the " << spec.heatmap_method
     << " choice. Black: the hands collide; light grey: not force closure. The .glb scene "
        "shows the object, each agent's chosen grasp (blue, green) and the GO grasps "
        "(translucent orange).\n\n";
  if (!options.heatmaps) {
    md << "*Skipped (--no-heatmaps).*\n\n";
    return;
  }
  TrialCache cache;
  WorkerPool pool(options.threads);
  for (const auto& c : spec.heatmaps) {
    const PlannedTrial* t = nullptr;
    for (const auto& p : plan) {
      if (p.tags["block"] == "main" && p.tags["object"] == c.object && p.tags["metric"] == c.metric &&
          p.tags["method"] == spec.heatmap_method && p.tags["rep"] == 0) {
        t = &p;
        break;
      }
    }
    if (!t) {
      md << "*" << c.object << " / " << c.metric << ": no such trial in the main block.*\n\n";
      continue;
    }
    if (options.log) options.log("heatmap: re-running " + t->id);
    TrialSession trial(ParseTrial(t->yaml, t->id + ".yaml"), &cache, &pool);
    const TrialRecord rec = trial.Run();
    const auto sets = trial.hypothesis_sets();
    TrueHandsOracle qt_oracle({sets[0], sets[1]}, trial.metric(), trial.pool());
    const QualityMatrix qt = EvaluateAllPairs(qt_oracle);
    HeatmapSpec h = HeatmapSpecFromMatrix(qt, trial, "GO");
    h.title = c.object + ", " + c.metric + ": joint quality Q_T";
    const std::string base = c.object + "_" + c.metric;
    WriteQualityHeatmap(dir + "/figures/heatmap_" + base + ".png", h);
    files->push_back(dir + "/figures/heatmap_" + base + ".png");
    fs::create_directories(dir + "/scenes");
    WriteTrialScene(trial, dir + "/scenes/" + base + ".glb");
    files->push_back(dir + "/scenes/" + base + ".glb");
    // Consistency with the record of the batch (DDS or in-process).
    const TrialRecord* r = data.Get("main", "", c.object, c.metric, spec.heatmap_method, 0);
    std::string agree = "no record to compare";
    if (r) {
      const bool same = std::fabs(Num(r, Field::kGoQuality) - rec.verdict.go.quality.rho) <= 1e-12 &&
                        std::fabs(Num(r, Field::kAchievedQuality) - rec.verdict.achieved.rho) <= 1e-12;
      agree = same ? "re-run agrees with the record" : "re-run DIFFERS from the record";
    }
    md << "**" << c.object << " / " << c.metric << "** (" << t->id << ": GO " << G(rec.verdict.go.quality.rho)
       << ", " << spec.heatmap_method << " " << G(rec.verdict.achieved.rho) << "; " << agree
       << "; scene: [scenes/" << base << ".glb](scenes/" << base << ".glb))\n\n"
       << "![heatmap " << base << "](figures/heatmap_" << base << ".png)\n\n";
  }
}

bool NumericParameter(const std::string& p) {
  return p != "team" && p != "observation_model";
}

double XOf(const SweepSpec& s, std::size_t i) {
  if (s.parameter == "sigma_position") return 1000.0 * s.values[i].get<double>();
  return s.values[i].get<double>();
}

std::string XLabel(const std::string& p) {
  if (p == "sigma_position") return "sigma_p (mm)";
  if (p == "sigma_rotation_deg") return "sigma_r (deg)";
  if (p == "ps") return "P_S";
  if (p == "hypotheses") return "N hypotheses per agent";
  if (p == "agents") return "number of agents";
  return p;
}

void Sweeps(const ExperimentSpec& spec, const Data& data, const std::string& dir,
            std::vector<std::string>* files, std::ostream& md) {
  if (spec.sweeps.empty()) return;
  md << "## Sweeps (beyond the paper)\n\n"
     << "Each sweep varies one parameter of the main grid; the value shown is the % from GO of "
        "the achieved task quality, pooled over the sweep's objects, metrics and repetitions "
        "(mean ± 95 % t-interval). A trial whose GO is 0 (no feasible force-closure joint grasp "
        "among the hypotheses) counts 0 %; the trials column says how many. The interval's "
        "units are trials where repetitions are independent scenes, else case means; it "
        "describes the spread of the pool (different objects and metrics), not a repeated "
        "measurement of one case.\n\n";
  for (const auto& s : spec.sweeps) {
    md << "### " << s.name << " (" << s.parameter << ")\n\n| value |";
    for (const auto& m : s.grid.methods) md << " " << m << " |";
    if (s.grid.estimate_correlation) md << " corr(best row of Q_1, of Q_T) |";
    md << " trials |\n|---|";
    for (std::size_t i = 0; i < s.grid.methods.size() + 1 + (s.grid.estimate_correlation ? 1 : 0); ++i) md << "---|";
    md << "\n";
    std::vector<LineSeries> lines(s.grid.methods.size());
    std::vector<BarSeries> bars(s.grid.methods.size());
    LineSeries corr_line;
    BarSeries corr_bar;
    corr_line.name = corr_bar.name = "corr Q_1 vs Q_T";
    for (std::size_t v = 0; v < s.values.size(); ++v) {
      md << "| " << s.labels[v] << " |";
      int count = 0, go_zero = 0;
      std::vector<double> corr;
      for (std::size_t mi = 0; mi < s.grid.methods.size(); ++mi) {
        const std::string& m = s.grid.methods[mi];
        std::vector<double> x;
        for (const auto& object_path : s.grid.objects) {
          const std::string o = ObjectNameOf(object_path);
          // Units: each trial when repetitions are independent scenes, else the case mean.
          const bool independent = s.grid.IndependentScenes(object_path);
          for (const auto& t : s.grid.metrics) {
            std::vector<double> case_values;
            for (int r = 0; r < s.grid.repetitions; ++r) {
              const TrialRecord* rec = data.Get(s.name, s.labels[v], o, t, m, r);
              if (!rec) continue;
              ++count;
              if (!(Num(rec, Field::kGoQuality) > 0.0)) ++go_zero;
              Push(independent ? &x : &case_values, Num(rec, Field::kPercentFromGo));
              if (rec && rec->extra.contains("q1_qt")) {
                Push(&corr, rec->extra["q1_qt"].value("row_best_correlation", NAN));
              }
            }
            if (!case_values.empty()) x.push_back(Mean(case_values));
          }
        }
        const MeanInterval iv = TInterval(x);
        md << " " << MI(iv, 2) << " |";
        lines[mi].name = bars[mi].name = m;
        if (iv.n > 0) {
          lines[mi].x.push_back(NumericParameter(s.parameter) ? XOf(s, v) : static_cast<double>(v));
          lines[mi].y.push_back(iv.mean);
          lines[mi].y_error.push_back(iv.half_width);
        }
        bars[mi].values.push_back(iv.n ? iv.mean : 0.0);
        bars[mi].errors.push_back(iv.half_width);
      }
      if (s.grid.estimate_correlation) {
        const MeanInterval c = TInterval(corr);
        md << " " << MI(c, 3) << " |";
        corr_bar.values.push_back(c.n ? c.mean : 0.0);
        corr_bar.errors.push_back(c.half_width);
        if (c.n) {
          corr_line.x.push_back(NumericParameter(s.parameter) ? XOf(s, v) : static_cast<double>(v));
          corr_line.y.push_back(c.mean);
          corr_line.y_error.push_back(c.half_width);
        }
      }
      md << " " << count << (go_zero ? " (GO = 0 in " + std::to_string(go_zero) + ")" : "") << " |\n";
    }
    md << "\n";
    const std::string name = "figures/sweep_" + s.name + ".png";
    if (NumericParameter(s.parameter)) {
      LinePlotSpec p;
      p.title = "Sweep " + s.name + ": achieved quality vs GO";
      p.x_label = XLabel(s.parameter);
      p.y_label = "% from GO";
      // A method without records yet (a partial run) draws no line.
      for (const LineSeries& line : lines) {
        if (!line.x.empty()) p.series.push_back(line);
      }
      if (p.series.empty()) {
        md << "*No records of this sweep yet.*\n\n";
        continue;
      }
      WriteLinePlot(dir + "/" + name, p);
    } else {
      BarChartSpec p;
      p.title = "Sweep " + s.name + ": achieved quality vs GO";
      p.y_label = "% from GO";
      p.groups = s.labels;
      p.series = bars;
      WriteBarChart(dir + "/" + name, p);
    }
    files->push_back(dir + "/" + name);
    md << "![sweep " << s.name << "](" << name << ")\n\n";
    if (s.grid.estimate_correlation) {
      const std::string cname = "figures/sweep_" + s.name + "_correlation.png";
      if (NumericParameter(s.parameter)) {
        LinePlotSpec p;
        p.title = "Sweep " + s.name + ": how well Q_1 predicts Q_T";
        p.x_label = XLabel(s.parameter);
        p.y_label = "Pearson r (row best)";
        p.series = {corr_line};
        WriteLinePlot(dir + "/" + cname, p);
      } else {
        BarChartSpec p;
        p.title = "Sweep " + s.name + ": how well Q_1 predicts Q_T";
        p.y_label = "Pearson r (row best)";
        p.groups = s.labels;
        p.series = {corr_bar};
        WriteBarChart(dir + "/" + cname, p);
      }
      files->push_back(dir + "/" + cname);
      md << "corr: Pearson correlation over agent 1's hypotheses i of max_j Q_1(i, j) (its own "
            "hand at both poses) and max_j Q_T(i, j) (true hands): how well agent 1 can rank its "
            "grasps by the best completion it imagines.\n\n![sweep " << s.name
         << " correlation](" << cname << ")\n\n";
    }
  }
}

void Comparison(const Study& s,
                const std::map<std::string, std::map<std::string, std::vector<MeanInterval>>>& t4,
                std::ostream& md) {
  const ExperimentSpec& spec = *s.spec;
  if (spec.reference_path.empty()) return;
  const YAML::Node ref = YAML::LoadFile(spec.reference_path);
  md << "## Comparison with the paper's Tables I and IV\n\n"
     << "Paper: one run per case (" << spec.reference_path << "); ours: "
     << (s.reps == 1 ? std::string("one run per case")
                     : "mean over " + std::to_string(s.reps) + " repetitions (" + s.UnitsText() + ")")
     << ".\n\n| object | task | Table I paper | Table I ours |";
  for (const auto& m : s.methods) md << " IV " << m << " paper | IV " << m << " ours |";
  md << "\n|---|---|---|---|";
  for (std::size_t i = 0; i < s.methods.size(); ++i) md << "---|---|";
  md << "\n";
  for (const auto& o : s.objects) {
    std::vector<std::string> rows = s.tasks;
    rows.push_back("avg");
    for (std::size_t ti = 0; ti < rows.size(); ++ti) {
      const std::string& t = rows[ti];
      md << "| " << o << " | " << t << " | ";
      const YAML::Node p1 = ref["table1"][o][t];
      md << (p1 ? F(p1.as<double>(), 2) : "–") << " | ";
      double ours = NAN;
      if (t == "avg") {
        std::vector<double> means;
        for (const auto& tt : s.tasks) {
          if (s.increase.count(o) && s.increase.at(o).count(tt) && !s.increase.at(o).at(tt).empty())
            means.push_back(Mean(s.increase.at(o).at(tt)));
        }
        if (!means.empty()) ours = Mean(means);
      } else if (s.increase.count(o) && s.increase.at(o).count(t) && !s.increase.at(o).at(t).empty()) {
        ours = Mean(s.increase.at(o).at(t));
      }
      md << F(ours, 2) << " |";
      for (const auto& m : s.methods) {
        const YAML::Node p4 = ref["table4"][o][m][t];
        md << " " << (p4 ? F(p4.as<double>(), 2) : "–") << " | ";
        const auto& col = t4.at(o).at(m);
        md << (ti < col.size() && col[ti].n ? F(col[ti].mean, 2) : "n/a") << " |";
      }
      md << "\n";
    }
  }
  md << "\n";
  // Automatic findings.
  md << "Findings (computed):\n\n";
  for (const auto& o : s.objects) {
    if (!ref["table1"][o]) continue;
    std::string pbest, pworst;
    double hi = -INFINITY, lo = INFINITY;
    for (const auto& t : s.tasks) {
      if (!ref["table1"][o][t]) continue;
      const double v = ref["table1"][o][t].as<double>();
      if (v > hi) hi = v, pbest = t;
      if (v < lo) lo = v, pworst = t;
    }
    const auto e = Extremes(s, o);
    md << "- " << o << ": largest Table I increase paper " << pbest << ", ours " << e.first
       << "; smallest paper " << pworst << ", ours " << e.second << ".\n";
    // Method order of the average decrease.
    std::vector<std::pair<double, std::string>> ours, paper;
    for (const auto& m : s.methods) {
      const auto& col = t4.at(o).at(m);
      if (!col.empty() && col.back().n) ours.push_back({col.back().mean, m});
      if (ref["table4"][o][m]["avg"]) paper.push_back({ref["table4"][o][m]["avg"].as<double>(), m});
    }
    auto order = [](std::vector<std::pair<double, std::string>> v) {
      std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
      std::string s;
      for (const auto& x : v) s += (s.empty() ? "" : " ≥ ") + x.second + " (" + F(x.first, 2) + " %)";
      return s;
    };
    md << "- " << o << ": methods by average % from GO, paper " << order(paper) << "; ours "
       << order(ours) << ".\n";
  }
  md << "\nWhy they differ: see docs/experiments.md (different hand, object and contact "
        "models than GraspIt!'s, our own pre-planners and N, exact arg-max with tie rules; and, "
        "where the experiment has them, noisy observations and repetitions instead of one "
        "exact run).\n\n";
}

}  // namespace

ReportSummary WriteReport(const ExperimentSpec& spec, const std::string& out_dir,
                          const ReportOptions& options) {
  ReportSummary summary;
  const std::vector<PlannedTrial> plan = ExpandExperiment(spec);
  const ResultsJournal results(out_dir + "/results.jsonl", options.log);
  const Data data(plan, results);
  summary.expected = static_cast<int>(plan.size());
  summary.records = data.found;
  summary.missing = data.missing;
  fs::create_directories(out_dir + "/figures");
  std::ostringstream md;
  md << "# Experiment report: " << spec.name << "\n\n"
     << "From `" << spec.source << "`; " << data.found << " of " << plan.size()
     << " planned trials have an ok record in results.jsonl (" << data.missing << " missing";
  if (results.bad_lines() > 0) md << ", " << results.bad_lines() << " unreadable lines ignored";
  md << ").\n\n";
  std::vector<std::string> files;
  if (spec.run_main) {
    Study s;
    s.spec = &spec;
    s.data = &data;
    s.objects = ObjectNames(spec.main);
    s.tasks = Tasks(spec.main);
    s.methods = spec.main.methods;
    s.reps = spec.main.repetitions;
    s.has_nts = Has(spec.main.metrics, "NTS");
    for (const auto& p : spec.main.objects) s.independent[ObjectNameOf(p)] = spec.main.IndependentScenes(p);
    md << "Main study: objects " << s.objects.size() << ", tasks " << s.tasks.size()
       << (s.has_nts ? " + NTS" : "") << ", methods " << s.methods.size() << ", "
       << s.reps << " repetitions (seeds from base seed " << spec.base_seed << ").\n\n";
    TableI(&s, md);
    TablesIIandIII(s, md);
    const auto t4 = TableIV(s, md);
    BarCharts(s, t4, out_dir, &files, md);
    SignTests(s, md);
    Heatmaps(spec, plan, data, out_dir, options, &files, md);
    Comparison(s, t4, md);
  }
  Sweeps(spec, data, out_dir, &files, md);
  const std::string path = out_dir + "/report.md";
  std::ofstream out(path);
  out << md.str();
  if (!out) throw std::runtime_error(path + ": cannot write");
  summary.files.push_back(path);
  summary.files.insert(summary.files.end(), files.begin(), files.end());
  return summary;
}

}  // namespace cograsp
