#include "cograsp/experiment/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "cograsp/experiment/statistics.h"
#include "cograsp/figures/trial_figures.h"
#include "cograsp/planning/engine.h"
#include "cograsp/planning/trial_session.h"
#include "cograsp/planning/matrices.h"
#include "cograsp/plot/plot.h"

namespace cograsp {
namespace {

namespace fs = std::filesystem;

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

std::string G5(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.5g", v);
  return buf;
}

std::string MI(const MeanInterval& m, int digits) {
  if (m.n == 0) return "n/a";
  if (m.n < 2) return F(m.mean, digits);
  return F(m.mean, digits) + " ± " + F(m.half_width, digits);
}

// The units of the intervals of @p object ("" = every object), for the tables' captions:
// the runs of cases run once, the repetitions of an object whose repetitions are
// independent scenes, else the case mean.
std::string UnitsText(const MainStudyTables& s, const std::string& object = "") {
  if (s.repetitions == 1) return "one run per case: each case is one unit, no interval";
  const std::string reps = std::to_string(s.repetitions);
  std::string text;
  for (const auto& o : s.objects) {
    if (!object.empty() && o != object) continue;
    text += (text.empty() ? "" : "; ") + o + ": " +
            (s.Independent(o) ? "over " + reps + " repetitions (independent scenes)"
                              : "one unit per case (its " + reps +
                                    " repetitions copy one scene: mean only, no interval)");
  }
  return text;
}

// Table I, or why it is not available.
void TableI(const MainStudyTables& s, std::ostream& md) {
  md << "## Table I: increase in TS quality of GO, task metric instead of ε\n\n"
     << "Per object and task: 100 (ρ_T(GO_T) − ρ_T(GO_ε)) / ρ_T(GO_ε), where GO_T is the "
        "global optimum planned with task T's Q-distance and GO_ε the one planned with ε; "
        "mean ± 95 % t-interval over independent units (%). Avg: per-repetition mean over "
        "tasks. Units: " << UnitsText(s) << ". GO_T and GO_ε of a case are computed on the "
        "same hypothesis pairs (one candidate set per case), so every entry is ≥ 0 by "
        "construction.\n\n";
  if (!s.has_nts) {
    md << "*Not available: the experiment has no NTS trials.*\n\n";
    return;
  }
  md << "| object |";
  for (const auto& t : s.tasks) md << " " << t << " |";
  md << " Avg |\n|---|";
  for (std::size_t i = 0; i <= s.tasks.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& o : s.objects) {
    md << "| " << o << " |";
    for (const auto& t : s.tasks) md << " " << MI(s.increase.at(o).at(t).interval, 2) << " |";
    md << " " << MI(s.increase_average.at(o), 2) << " |\n";
  }
  md << "\n";
}

// Rows GO, DI, DA, DE for one object and task.
void TableDetail(const MainStudyTables& s, const std::string& o, const std::string& t,
                 std::ostream& md) {
  md << "**" << o << " / " << t << "** (units: " << UnitsText(s, o) << ")\n\n"
     << "| approach | ρ_" << t << " planned with " << t << " (TS) | ρ_" << t
     << " planned with ε (NTS) | ε planned with ε (no task) | ε of the TS-planned grasp |\n"
     << "|---|---|---|---|---|\n";
  for (const DetailRow& row : s.details.at(o).at(t)) {
    md << "| " << row.approach << " | " << MI(row.task_ts, 5) << " | " << MI(row.task_nts, 5) << " | "
       << MI(row.epsilon_nts, 5) << " | " << MI(row.epsilon_ts, 5) << " |\n";
  }
  md << "\n";
}

void TablesIIandIII(const MainStudyTables& s, std::ostream& md) {
  md << "## Tables II and III: the tasks with the largest and smallest increase\n\n"
     << "TS: ρ of the task of the grasp each approach chose when planning with the task metric; "
        "NTS: ρ of the same task of the grasp it chose when planning with ε (the paper's "
        "columns); also ε of both. Mean ± 95 % t-interval over independent units, named "
        "per table.\n\n";
  if (!s.has_nts) {
    md << "*Not available: the experiment has no NTS trials.*\n\n";
    return;
  }
  md << "### Table II: largest increase\n\n";
  for (const auto& o : s.objects) {
    const ExtremeTasks& e = s.extremes.at(o);
    if (!e.largest.empty()) TableDetail(s, o, e.largest, md);
  }
  md << "### Table III: smallest increase\n\n";
  for (const auto& o : s.objects) {
    const ExtremeTasks& e = s.extremes.at(o);
    if (!e.smallest.empty()) TableDetail(s, o, e.smallest, md);
  }
}

// Table IV: percent from GO per object, task and method.
void TableIV(const MainStudyTables& s, std::ostream& md) {
  md << "## Table IV: decrease of each decentralized method from GO\n\n"
     << "100 (ρ_method − ρ_GO) / ρ_GO with the task metric, mean ± 95 % t-interval over "
        "independent units (%). Avg: per-repetition mean over tasks, then the interval. Units: "
     << UnitsText(s) << ".\n\n";
  for (const auto& o : s.objects) {
    md << "**" << o << "**\n\n| task |";
    for (const auto& m : s.methods) md << " " << m << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < s.methods.size(); ++i) md << "---|";
    md << "\n";
    std::vector<std::string> rows = s.tasks;
    rows.push_back("Avg");
    for (std::size_t ti = 0; ti < rows.size(); ++ti) {
      md << "| " << rows[ti] << " |";
      for (const auto& m : s.methods) md << " " << MI(s.decrease.at(o).at(m)[ti], 2) << " |";
      md << "\n";
    }
    md << "\n";
  }
}

std::string TableIVChartName(const std::string& object) {
  return "figures/table4_" + object + ".png";
}

void TableIVChartLinks(const MainStudyTables& s, std::ostream& md) {
  for (const auto& o : s.objects) md << "![Table IV " << o << "](" << TableIVChartName(o) << ")\n\n";
}

// The bar chart of Table IV per object; returns the files.
std::vector<std::string> WriteTableIVCharts(const MainStudyTables& s, const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& o : s.objects) {
    BarChartSpec spec;
    spec.title = "Table IV, " + o + ": decrease from GO (mean, 95 % interval)";
    spec.y_label = "% from GO";
    spec.groups = s.tasks;
    spec.groups.push_back("Avg");
    for (const auto& m : s.methods) {
      BarSeries series;
      series.name = m;
      for (const auto& mi : s.decrease.at(o).at(m)) {
        series.values.push_back(mi.n ? mi.mean : 0.0);
        series.errors.push_back(mi.half_width);
      }
      spec.series.push_back(series);
    }
    WriteBarChart(dir + "/" + TableIVChartName(o), spec);
    files.push_back(dir + "/" + TableIVChartName(o));
  }
  return files;
}

void SignTests(const MainStudyTables& s, std::ostream& md) {
  md << "## Paired sign tests\n\n"
     << "Exact two-sided binomial test at p = ½ over the pairs that differ; ties (equal within "
        "1e-9 relative) are dropped. Each test is over independent units only, named in the "
        "unit column: a repetition is a unit when repetitions are independent scenes (seeded "
        "sampling or a random placement); when they copy one scene (only the observation noise "
        "differs) the case mean is the unit. Where repetitions are units, a second row repeats "
        "the test over the per-case means (as in the paper, one run per case).\n\n"
     << "| comparison (A vs B) | unit | n | A better | B better | ties | p |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (const SignTestRow& row : s.sign_tests) {
    const SignTest& test = row.units.test;
    char p[32];
    std::snprintf(p, sizeof(p), "%.6g", test.p_value);
    md << "| " << row.comparison << " | " << row.units.unit << " | " << row.pairs << " | "
       << test.a_better << " | " << test.b_better << " | " << test.ties << " | " << p << " |\n";
  }
  md << "\n";
}

std::string HeatmapBase(const HeatmapCase& c) { return c.object + "_" + c.metric; }

// Re-runs each Fig. 5 case in-process and writes its heatmap and scene.
HeatmapFigures WriteHeatmapFigures(const MainStudyTables& s, const ReportOptions& options,
                                   const std::string& dir) {
  HeatmapFigures figures;
  figures.rerun = options.heatmaps;
  if (s.heatmaps.empty() || !options.heatmaps) return figures;
  TrialCache cache;
  WorkerPool pool(options.threads);
  for (const HeatmapCase& c : s.heatmaps) {
    if (!c.trial) {
      figures.cases.push_back(std::nullopt);
      continue;
    }
    const PlannedTrial& t = *c.trial;
    if (options.log) options.log("heatmap: re-running " + t.id);
    TrialSession trial(ParseTrial(t.yaml, t.id + ".yaml"), &cache, &pool);
    const TrialRecord rec = trial.Run();
    const auto sets = trial.hypothesis_sets();
    TrueHandsOracle qt_oracle({sets[0], sets[1]}, trial.metric(), trial.pool());
    const QualityMatrix qt = EvaluateAllPairs(qt_oracle);
    HeatmapSpec h = HeatmapSpecFromMatrix(qt, trial, "GO");
    h.title = c.object + ", " + c.metric + ": joint quality Q_T";
    const std::string base = HeatmapBase(c);
    WriteQualityHeatmap(dir + "/figures/heatmap_" + base + ".png", h);
    figures.files.push_back(dir + "/figures/heatmap_" + base + ".png");
    fs::create_directories(dir + "/scenes");
    WriteTrialScene(trial, dir + "/scenes/" + base + ".glb");
    figures.files.push_back(dir + "/scenes/" + base + ".glb");
    // Consistency with the record of the batch (DDS or in-process).
    HeatmapRerun rerun{t.id, rec.verdict.go.quality.rho, rec.verdict.achieved.rho,
                       HeatmapAgreement::kNoRecord};
    if (c.recorded) {
      const bool same = std::fabs(c.recorded->first - rerun.go) <= 1e-12 &&
                        std::fabs(c.recorded->second - rerun.achieved) <= 1e-12;
      rerun.agreement = same ? HeatmapAgreement::kAgrees : HeatmapAgreement::kDiffers;
    }
    figures.cases.push_back(rerun);
  }
  return figures;
}

const char* AgreementText(HeatmapAgreement a) {
  switch (a) {
    case HeatmapAgreement::kNoRecord: return "no record to compare";
    case HeatmapAgreement::kAgrees: return "re-run agrees with the record";
    case HeatmapAgreement::kDiffers: return "re-run DIFFERS from the record";
  }
  return "";
}

void Heatmaps(const MainStudyTables& s, const HeatmapFigures& figures, std::ostream& md) {
  if (s.heatmaps.empty()) return;
  md << "## Fig. 5: joint-quality heatmaps, and the chosen grasps as scenes\n\n"
     << "Q_T(i, j) of every pair of the two agents' hypotheses (true hands), repetition 0, "
     << "re-run in-process from the trial file; ring: GO, cross: the " << s.heatmap_method
     << " choice. Black: the hands collide; light grey: not force closure. The .glb scene "
        "shows the object, each agent's chosen grasp (blue, green) and the GO grasps "
        "(translucent orange).\n\n";
  if (!figures.rerun) {
    md << "*Skipped (--no-heatmaps).*\n\n";
    return;
  }
  for (std::size_t i = 0; i < s.heatmaps.size(); ++i) {
    const HeatmapCase& c = s.heatmaps[i];
    if (!c.trial) {
      md << "*" << c.object << " / " << c.metric << ": no such trial in the main block.*\n\n";
      continue;
    }
    if (i >= figures.cases.size() || !figures.cases[i]) {
      throw std::invalid_argument("report: no re-run of heatmap case " + c.object + " / " + c.metric);
    }
    const HeatmapRerun& r = *figures.cases[i];
    const std::string base = HeatmapBase(c);
    md << "**" << c.object << " / " << c.metric << "** (" << r.trial << ": GO " << G(r.go)
       << ", " << s.heatmap_method << " " << G(r.achieved) << "; " << AgreementText(r.agreement)
       << "; scene: [scenes/" << base << ".glb](scenes/" << base << ".glb))\n\n"
       << "![heatmap " << base << "](figures/heatmap_" << base << ".png)\n\n";
  }
}

std::string XLabel(const std::string& p) {
  if (p == "sigma_position") return "sigma_p (mm)";
  if (p == "sigma_rotation_deg") return "sigma_r (deg)";
  if (p == "ps") return "P_S";
  if (p == "hypotheses") return "N hypotheses per agent";
  if (p == "agents") return "number of agents";
  return p;
}

std::string SweepPlotName(const SweepTable& s) { return "figures/sweep_" + s.name + ".png"; }

std::string SweepCorrelationPlotName(const SweepTable& s) {
  return "figures/sweep_" + s.name + "_correlation.png";
}

void SweepTableRows(const SweepTable& s, std::ostream& md) {
  md << "### " << s.name << " (" << s.parameter << ")\n\n| value |";
  for (const auto& m : s.methods) md << " " << m << " |";
  if (s.estimate_correlation) md << " corr(best row of Q_1, of Q_T) |";
  md << " trials |\n|---|";
  for (std::size_t i = 0; i < s.methods.size() + 1 + (s.estimate_correlation ? 1 : 0); ++i) md << "---|";
  md << "\n";
  for (const SweepRow& row : s.rows) {
    md << "| " << row.label << " |";
    for (const MeanInterval& iv : row.percent_from_go) md << " " << MI(iv, 2) << " |";
    if (s.estimate_correlation) md << " " << MI(row.correlation, 3) << " |";
    md << " " << row.trials << (row.go_zero ? " (GO = 0 in " + std::to_string(row.go_zero) + ")" : "")
       << " |\n";
  }
  md << "\n";
}

void Sweeps(const std::vector<SweepTable>& sweeps, std::ostream& md) {
  if (sweeps.empty()) return;
  md << "## Sweeps (beyond the paper)\n\n"
     << "Each sweep varies one parameter of the main grid; the value shown is the % from GO of "
        "the achieved task quality, pooled over the sweep's objects, metrics and repetitions "
        "(mean ± 95 % t-interval). A trial whose GO is 0 (no feasible force-closure joint grasp "
        "among the hypotheses) counts 0 %; the trials column says how many. The interval's "
        "units are trials where repetitions are independent scenes, else case means; it "
        "describes the spread of the pool (different objects and metrics), not a repeated "
        "measurement of one case.\n\n";
  for (const SweepTable& s : sweeps) {
    SweepTableRows(s, md);
    if (!s.plotted) {
      md << "*No records of this sweep yet.*\n\n";
      continue;
    }
    md << "![sweep " << s.name << "](" << SweepPlotName(s) << ")\n\n";
    if (s.estimate_correlation) {
      md << "corr: Pearson correlation over agent 1's hypotheses i of max_j Q_1(i, j) (its own "
            "hand at both poses) and max_j Q_T(i, j) (true hands): how well agent 1 can rank its "
            "grasps by the best completion it imagines.\n\n![sweep " << s.name
         << " correlation](" << SweepCorrelationPlotName(s) << ")\n\n";
    }
  }
}

// A sweep's plot of @p value per row: lines over the value, or bars over the labels.
void WriteSweepPlot(const SweepTable& s, const std::string& path, const std::string& title,
                    const std::string& y_label, const std::vector<std::string>& names,
                    const std::function<MeanInterval(const SweepRow&, std::size_t)>& value) {
  if (s.numeric) {
    LinePlotSpec p;
    p.title = title;
    p.x_label = XLabel(s.parameter);
    p.y_label = y_label;
    for (std::size_t k = 0; k < names.size(); ++k) {
      LineSeries line;
      line.name = names[k];
      for (const SweepRow& row : s.rows) {
        const MeanInterval iv = value(row, k);
        if (iv.n == 0) continue;
        line.x.push_back(row.x);
        line.y.push_back(iv.mean);
        line.y_error.push_back(iv.half_width);
      }
      // A method without values yet (a partial run) draws no line.
      if (!line.x.empty()) p.series.push_back(line);
    }
    WriteLinePlot(path, p);
  } else {
    BarChartSpec p;
    p.title = title;
    p.y_label = y_label;
    for (const SweepRow& row : s.rows) p.groups.push_back(row.label);
    for (std::size_t k = 0; k < names.size(); ++k) {
      BarSeries bars;
      bars.name = names[k];
      for (const SweepRow& row : s.rows) {
        const MeanInterval iv = value(row, k);
        bars.values.push_back(iv.n ? iv.mean : 0.0);
        bars.errors.push_back(iv.half_width);
      }
      p.series.push_back(bars);
    }
    WriteBarChart(path, p);
  }
}

// Each sweep's plot (and its correlation plot); returns the files.
std::vector<std::string> WriteSweepPlots(const std::vector<SweepTable>& sweeps,
                                         const std::string& dir) {
  std::vector<std::string> files;
  for (const SweepTable& s : sweeps) {
    if (!s.plotted) continue;
    WriteSweepPlot(s, dir + "/" + SweepPlotName(s), "Sweep " + s.name + ": achieved quality vs GO",
                   "% from GO", s.methods,
                   [](const SweepRow& row, std::size_t k) { return row.percent_from_go[k]; });
    files.push_back(dir + "/" + SweepPlotName(s));
    if (s.estimate_correlation) {
      WriteSweepPlot(s, dir + "/" + SweepCorrelationPlotName(s),
                     "Sweep " + s.name + ": how well Q_1 predicts Q_T", "Pearson r (row best)",
                     {"corr Q_1 vs Q_T"},
                     [](const SweepRow& row, std::size_t) { return row.correlation; });
      files.push_back(dir + "/" + SweepCorrelationPlotName(s));
    }
  }
  return files;
}

// "DE (−0.19 %) ≥ DA (−6.90 %) ..."
std::string MethodOrder(const std::vector<std::pair<double, std::string>>& order) {
  std::string s;
  for (const auto& x : order) s += (s.empty() ? "" : " ≥ ") + x.second + " (" + F(x.first, 2) + " %)";
  return s;
}

// "paper | ours | Δ" cells of one value; the paper's as printed (up to 5 significant digits).
std::string BesideCells(const PaperValue& v, int digits) {
  return (v.paper ? G5(*v.paper) : "–") + " | " + MI(v.ours, digits) + " | " +
         (std::isfinite(v.difference) ? (v.difference > 0 ? "+" : "") + F(v.difference, digits)
                                      : "–");
}

// The paper's Tables II and III beside ours, one table per case.
void ComparisonDetails(const MainStudyTables& s, const ComparisonTable& c, std::ostream& md) {
  if (c.details.empty()) return;
  md << "### Tables II and III\n\n"
     << "The paper's cases (its largest, II, and smallest, III, Table I increase per object), "
        "with ours for the same object and task. ε: the ε of the grasp the approach planned "
        "with ε (the paper's \"No task\" row); ρ/TS: ρ_T of the grasp it planned with the "
        "task metric; ρ/NTS: ρ_T of the grasp it planned with ε. Paper: one run per case; "
        "ours: mean ± 95 % t-interval over independent units, units named per case; "
        "Δ = ours (mean) − paper. Absolute ρ and ε depend on the hand, object and contact "
        "models and the torque scale, so compare ratios within a column (Tables I and IV) "
        "rather than Δ across implementations.\n\n";
  for (const DetailComparison& d : c.details) {
    md << "**Table " << d.table << ": " << d.object << " / " << d.task << "** (our "
       << (d.table == "II" ? "largest" : "smallest") << " increase: "
       << (d.ours_task.empty() ? std::string("n/a") : d.ours_task) << "; units: "
       << UnitsText(s, d.object) << ")\n\n"
       << "| approach | ε paper | ε ours | Δ | ρ/TS paper | ρ/TS ours | Δ | ρ/NTS paper | "
          "ρ/NTS ours | Δ |\n"
       << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const DetailComparisonRow& row : d.rows) {
      md << "| " << row.approach << " | " << BesideCells(row.epsilon, 5) << " | "
         << BesideCells(row.task_ts, 5) << " | " << BesideCells(row.task_nts, 5) << " |\n";
    }
    md << "\n";
  }
}

void Comparison(const MainStudyTables& s, std::ostream& md) {
  if (!s.comparison) return;
  const ComparisonTable& c = *s.comparison;
  md << "## Comparison with the paper's Tables I–IV\n\n### Tables I and IV\n\n"
     << "Paper: one run per case (" << c.reference_path << "); ours: the mean over each "
        "case's units (units: "
     << UnitsText(s) << ").\n\n| object | task | Table I paper | Table I ours |";
  for (const auto& m : s.methods) md << " IV " << m << " paper | IV " << m << " ours |";
  md << "\n|---|---|---|---|";
  for (std::size_t i = 0; i < s.methods.size(); ++i) md << "---|---|";
  md << "\n";
  for (const ComparisonRow& row : c.rows) {
    md << "| " << row.object << " | " << row.task << " | ";
    md << (row.paper_increase ? F(*row.paper_increase, 2) : "–") << " | ";
    md << F(row.ours_increase, 2) << " |";
    for (std::size_t k = 0; k < s.methods.size(); ++k) {
      md << " " << (row.paper_decrease[k] ? F(*row.paper_decrease[k], 2) : "–") << " | ";
      md << F(row.ours_decrease[k], 2) << " |";
    }
    md << "\n";
  }
  md << "\n";
  md << "Findings (computed):\n\n";
  for (const ComparisonFinding& f : c.findings) {
    md << "- " << f.object << ": largest Table I increase paper " << f.paper.largest << ", ours "
       << f.ours.largest << "; smallest paper " << f.paper.smallest << ", ours " << f.ours.smallest
       << ".\n";
    md << "- " << f.object << ": methods by average % from GO, paper " << MethodOrder(f.paper_order)
       << "; ours " << MethodOrder(f.ours_order) << ".\n";
  }
  md << "\n";
  ComparisonDetails(s, c, md);
  md << "Why they differ: see docs/experiments.md (different hand, object and contact "
        "models than GraspIt!'s, our own pre-planners and N, exact arg-max with tie rules; and, "
        "where the experiment has them, noisy observations and repetitions instead of one "
        "exact run).\n\n";
}

void MainStudy(const MainStudyTables& s, const HeatmapFigures& heatmaps, std::ostream& md) {
  md << "Main study: objects " << s.objects.size() << ", tasks " << s.tasks.size()
     << (s.has_nts ? " + NTS" : "") << ", methods " << s.methods.size() << ", "
     << s.repetitions << " repetitions (seeds from base seed " << s.base_seed << ").\n\n";
  TableI(s, md);
  TablesIIandIII(s, md);
  TableIV(s, md);
  TableIVChartLinks(s, md);
  SignTests(s, md);
  Heatmaps(s, heatmaps, md);
  Comparison(s, md);
}

}  // namespace

std::string FormatReportMarkdown(const ReportTables& tables, const HeatmapFigures& heatmaps) {
  std::ostringstream md;
  md << "# Experiment report: " << tables.name << "\n\n"
     << "From `" << tables.source << "`; " << tables.found << " of " << tables.planned
     << " planned trials have an ok record in results.jsonl (" << tables.missing << " missing";
  if (tables.bad_lines > 0) md << ", " << tables.bad_lines << " unreadable lines ignored";
  md << ").\n\n";
  if (tables.main) MainStudy(*tables.main, heatmaps, md);
  Sweeps(tables.sweeps, md);
  return md.str();
}

ReportSummary WriteReport(const ExperimentSpec& spec, const std::string& out_dir,
                          const ReportOptions& options) {
  const std::vector<PlannedTrial> plan = ExpandExperiment(spec);
  const ResultsJournal results(out_dir + "/results.jsonl", options.log);
  std::optional<PaperReference> reference = options.reference;
  if (!reference && !spec.reference_path.empty()) reference = LoadPaperReference(spec.reference_path);
  const ReportTables tables = ComputeReportTables(spec, plan, results, reference);
  fs::create_directories(out_dir + "/figures");
  std::vector<std::string> files;
  HeatmapFigures heatmaps;
  if (tables.main) {
    files = WriteTableIVCharts(*tables.main, out_dir);
    heatmaps = WriteHeatmapFigures(*tables.main, options, out_dir);
    files.insert(files.end(), heatmaps.files.begin(), heatmaps.files.end());
  }
  const std::vector<std::string> sweep_files = WriteSweepPlots(tables.sweeps, out_dir);
  files.insert(files.end(), sweep_files.begin(), sweep_files.end());
  const std::string path = out_dir + "/report.md";
  std::ofstream out(path);
  out << FormatReportMarkdown(tables, heatmaps);
  if (!out) throw std::runtime_error(path + ": cannot write");
  ReportSummary summary;
  summary.expected = tables.planned;
  summary.records = tables.found;
  summary.missing = tables.missing;
  summary.files.push_back(path);
  summary.files.insert(summary.files.end(), files.begin(), files.end());
  return summary;
}

}  // namespace cograsp
