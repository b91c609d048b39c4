// The experiment report: its tables are computed from the typed records before any is
// formatted, so formatting is a pure function of them (same bytes however often and in
// whatever combination the sections are formatted), and tables checked by hand; the
// paper's reference file (its Tables I-IV) and the comparison with it.
#include "cograsp/experiment/report.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cograsp/experiment/paper_reference.h"
#include "cograsp/experiment/report_tables.h"
#include "cograsp/experiment/statistics.h"
#include "cograsp/planning/result.h"
#include "cograsp/test_support/support.h"

namespace cograsp {
// This file's own namespace: the suite compiles the experiment unit tests as one unity
// build (cmake/CograspHelpers.cmake), where file-local names must not clash.
namespace experiment_report_test {
namespace {

const std::string kRoot = COGRASP_SOURCE_DIR;

// Keys that make each repetition an independent scene (seeded pre-planner sampling).
const std::string kIndependent = "  sampling_jitter: true\n";

// One object, NTS + two tasks, DI and DE, two repetitions, and a two-value sweep. The
// repetitions are independent scenes with @p scene_keys = kIndependent; without, they copy
// one scene (the primitive pre-planner without jitter or placement).
ExperimentSpec Spec(const std::string& scene_keys = kIndependent) {
  const std::string yaml =
      "experiment:\n  name: hand\n  base_seed: 3\n  repetitions: 2\n"
      "  hands: {barrett: " + kRoot + "/config/hands/barrett_bh8_280.yaml}\n"
      "  objects: [" + kRoot + "/config/objects/box.yaml]\n"
      "  metrics: [NTS, T3, T5]\n  methods: [DI, DE]\n  hypotheses: 8\n"
      "  teams: [[barrett, barrett]]\n" + scene_keys +
      "sweeps:\n  - {name: noise, parameter: sigma_position, values: [0.0, 0.02], metrics: [T3],"
      " methods: [DI]}\n";
  return ParseExperiment(yaml, kRoot + "/tests/experiment/hand.yaml");
}

// GO rho of the (metric, repetition) trials; the same for every method (GO is shared).
double GoRho(const std::string& metric, int rep) {
  if (metric == "T3") return rep == 0 ? 0.3 : 0.4;
  if (metric == "T5") return 0.5;
  return 0.1;  // NTS: epsilon
}

// % from GO of each (metric, method, repetition) trial.
double PercentFromGo(const std::string& metric, const std::string& method, int rep) {
  if (metric == "T3" && method == "DI") return rep == 0 ? -10.0 : -30.0;
  if (metric == "T3" && method == "DE") return rep == 0 ? 0.0 : -5.0;
  if (metric == "T5" && method == "DI") return rep == 0 ? -2.0 : -4.0;
  return 0.0;
}

// A made-up ok record for every planned trial, in results.jsonl.
std::string WriteResults(const std::vector<PlannedTrial>& plan, const test::ScratchDir& dir) {
  const std::string path = dir.path() + "/results.jsonl";
  for (const PlannedTrial& t : plan) {
    TrialRecord r;
    r.trial = t.id;
    r.metric = t.tags["metric"];
    r.method = t.tags["method"];
    r.object = t.tags["object"];
    const int rep = t.tags["rep"];
    const double go = GoRho(r.metric, rep);
    const double percent = PercentFromGo(r.metric, r.method, rep);
    r.verdict.go.quality.rho = go;
    r.verdict.achieved.rho = go * (1.0 + percent / 100.0);
    r.verdict.percent_from_go = percent;
    if (r.metric == "NTS") {
      r.task_qualities["T3"] = {rep == 0 ? 0.25 : 0.2, 0.2};
      r.task_qualities["T5"] = {0.5, 0.4};
    }
    AppendJsonLine(path, ToJson(r));
  }
  return path;
}

// The tables of @p spec over the made-up records of its plan.
ReportTables ComputeFor(const ExperimentSpec& spec, const test::ScratchDir& dir) {
  const std::vector<PlannedTrial> plan = ExpandExperiment(spec);
  const ResultsJournal journal(WriteResults(plan, dir));
  return ComputeReportTables(spec, plan, journal);
}

// The fixture's repetitions are independent scenes, so its intervals are t-intervals over
// the repetitions.
class ReportTablesTest : public ::testing::Test {
 protected:
  ReportTablesTest() : spec_(Spec()), plan_(ExpandExperiment(spec_)), results_(WriteResults(plan_, dir_)) {}
  ReportTables Compute() const {
    const ResultsJournal journal(results_);
    return ComputeReportTables(spec_, plan_, journal);
  }

  test::ScratchDir dir_;
  ExperimentSpec spec_;
  std::vector<PlannedTrial> plan_;
  std::string results_;
};

TEST_F(ReportTablesTest, TableIVAndTableIMatchAHandComputation) {
  const ReportTables tables = Compute();
  EXPECT_EQ(tables.planned, 16);  // 3 metrics x 2 methods x 2 reps + 2 values x 2 reps
  EXPECT_EQ(tables.found, 16);
  ASSERT_TRUE(tables.main.has_value());
  const MainStudyTables& s = *tables.main;
  ASSERT_EQ(s.tasks, (std::vector<std::string>{"T3", "T5"}));
  // Table IV, DI: T3 {-10, -30}, T5 {-2, -4}; Avg per repetition {-6, -17}.
  // Half width: t(0.975, 1) s / sqrt(2) with t(0.975, 1) = 12.7062047362.
  const double t975 = 12.7062047362;
  const std::vector<MeanInterval>& di = s.decrease.at("box").at("DI");
  ASSERT_EQ(di.size(), 3u);  // T3, T5, Avg
  EXPECT_EQ(di[0].n, 2);
  EXPECT_NEAR(di[0].mean, -20.0, 1e-12);
  EXPECT_NEAR(di[0].half_width, t975 * 10.0, 1e-8);  // s = 14.142.., s / sqrt(2) = 10
  EXPECT_NEAR(di[1].mean, -3.0, 1e-12);
  EXPECT_NEAR(di[1].half_width, t975 * 1.0, 1e-8);
  EXPECT_NEAR(di[2].mean, -11.5, 1e-12);
  EXPECT_NEAR(di[2].half_width, t975 * 5.5, 1e-8);
  const std::vector<MeanInterval>& de = s.decrease.at("box").at("DE");
  EXPECT_NEAR(de[0].mean, -2.5, 1e-12);
  EXPECT_NEAR(de[1].mean, 0.0, 1e-12);
  EXPECT_EQ(de[1].half_width, 0.0);
  // Table I, T3: 100 (0.3 - 0.25) / 0.25 = 20 and 100 (0.4 - 0.2) / 0.2 = 100; T5: 0 twice.
  const IncreaseCell& t3 = s.increase.at("box").at("T3");
  ASSERT_EQ(t3.samples.size(), 2u);
  EXPECT_NEAR(t3.samples[0], 20.0, 1e-9);
  EXPECT_NEAR(t3.samples[1], 100.0, 1e-9);
  EXPECT_NEAR(t3.interval.mean, 60.0, 1e-9);
  EXPECT_NEAR(s.increase_average.at("box").mean, 30.0, 1e-9);  // {10, 50}
  EXPECT_EQ(s.extremes.at("box").largest, "T3");
  EXPECT_EQ(s.extremes.at("box").smallest, "T5");
  EXPECT_EQ(s.details.at("box").count("T3"), 1u);
  // Sign tests: Table I's GO comparison, DE vs DI, DE vs GO; each over the independent units
  // (here the repetitions) and again over the per-case means.
  ASSERT_EQ(s.sign_tests.size(), 6u);
  EXPECT_EQ(s.sign_tests[2].comparison, "DE vs DI");
  EXPECT_FALSE(s.sign_tests[2].per_case_means);
  EXPECT_EQ(s.sign_tests[2].pairs, 4);
  EXPECT_EQ(s.sign_tests[2].units.unit, "4 repetitions (independent scenes)");
  // Achieved rho DE against DI: 0.3 > 0.27, 0.38 > 0.28, 0.5 > 0.49, 0.5 > 0.48.
  EXPECT_EQ(s.sign_tests[2].units.test.a_better, 4);
  EXPECT_EQ(s.sign_tests[2].units.test.ties, 0);
  EXPECT_NEAR(s.sign_tests[2].units.test.p_value, 0.125, 1e-12);  // 2 (1/2)^4
  EXPECT_TRUE(s.sign_tests[3].per_case_means);
  EXPECT_EQ(s.sign_tests[3].pairs, 2);
  EXPECT_EQ(s.sign_tests[3].units.unit, "2 case means (one per case, as in the paper)");
  // The sweep pools its one object, metric and method: {-10, -30} % at each value.
  ASSERT_EQ(tables.sweeps.size(), 1u);
  ASSERT_EQ(tables.sweeps[0].rows.size(), 2u);
  EXPECT_EQ(tables.sweeps[0].rows[1].trials, 2);
  EXPECT_NEAR(tables.sweeps[0].rows[1].x, 20.0, 1e-12);  // sigma_position in mm
  EXPECT_EQ(tables.sweeps[0].rows[1].percent_from_go[0].n, 2);
  EXPECT_NEAR(tables.sweeps[0].rows[1].percent_from_go[0].mean, -20.0, 1e-12);
  EXPECT_NEAR(tables.sweeps[0].rows[1].percent_from_go[0].half_width, t975 * 10.0, 1e-8);
}

// Issue 11 item 3: when the repetitions copy one scene (only the observation noise differs)
// a case is one unit, its mean; when they are independent scenes each repetition is one.
TEST(ReportUnits, CopiedScenesHaveCaseMeansAsUnitsIndependentScenesRepetitions) {
  test::ScratchDir copy_dir, independent_dir;
  const ExperimentSpec copy_spec = Spec("");
  ASSERT_FALSE(copy_spec.main.IndependentScenes(copy_spec.main.objects[0]));
  ASSERT_TRUE(Spec().main.IndependentScenes(Spec().main.objects[0]));
  const ReportTables copies = ComputeFor(copy_spec, copy_dir);
  const ReportTables independent = ComputeFor(Spec(), independent_dir);
  ASSERT_TRUE(copies.main && independent.main);
  const MainStudyTables& c = *copies.main;
  const MainStudyTables& i = *independent.main;
  EXPECT_FALSE(c.Independent("box"));
  EXPECT_TRUE(i.Independent("box"));

  // Sign tests over 2 cases (box T3, T5) x 2 repetitions. Copies: the units are the 2 case
  // means and there is no second row; independent: the 4 repetitions, then the 2 case means.
  ASSERT_EQ(c.sign_tests.size(), 3u);  // Table I's GO, DE vs DI, DE vs GO
  ASSERT_EQ(i.sign_tests.size(), 6u);
  const SignTestRow& c_de_di = c.sign_tests[1];
  EXPECT_EQ(c_de_di.comparison, "DE vs DI");
  EXPECT_FALSE(c_de_di.per_case_means);
  EXPECT_EQ(c_de_di.pairs, 2);
  EXPECT_EQ(c_de_di.units.case_units, 2);
  EXPECT_EQ(c_de_di.units.repetition_units, 0);
  EXPECT_EQ(c_de_di.units.unit, "2 case means (repetitions copy one scene)");
  // Case means of achieved rho, DE vs DI: T3 0.34 > 0.275, T5 0.5 > 0.485.
  EXPECT_EQ(c_de_di.units.test.a_better, 2);
  EXPECT_NEAR(c_de_di.units.test.p_value, 0.5, 1e-12);  // 2 (1/2)^2
  const SignTestRow& i_de_di = i.sign_tests[2];
  EXPECT_EQ(i_de_di.comparison, "DE vs DI");
  EXPECT_EQ(i_de_di.pairs, 4);
  EXPECT_EQ(i_de_di.units.repetition_units, 4);
  EXPECT_EQ(i_de_di.units.case_units, 0);
  EXPECT_NEAR(i_de_di.units.test.p_value, 0.125, 1e-12);
  EXPECT_TRUE(i.sign_tests[3].per_case_means);
  EXPECT_EQ(i.sign_tests[3].pairs, 2);
  EXPECT_EQ(i.sign_tests[3].units.test.p_value, c_de_di.units.test.p_value);

  // Table IV, DI on T3 (-10 %, -30 %): copies give the case mean as one unit, no interval;
  // independent scenes the t-interval over both repetitions.
  const double t975 = 12.7062047362;
  const MeanInterval& c_di = c.decrease.at("box").at("DI")[0];
  const MeanInterval& i_di = i.decrease.at("box").at("DI")[0];
  EXPECT_EQ(c_di.n, 1);
  EXPECT_NEAR(c_di.mean, -20.0, 1e-12);
  EXPECT_EQ(c_di.half_width, 0.0);
  EXPECT_EQ(i_di.n, 2);
  EXPECT_NEAR(i_di.mean, -20.0, 1e-12);
  EXPECT_NEAR(i_di.half_width, t975 * 10.0, 1e-8);
  // Table I (T3: 20 %, 100 %) and its Avg ({10, 50}) likewise.
  EXPECT_EQ(c.increase.at("box").at("T3").interval.n, 1);
  EXPECT_NEAR(c.increase.at("box").at("T3").interval.mean, 60.0, 1e-9);
  EXPECT_EQ(c.increase.at("box").at("T3").samples.size(), 2u);  // the samples stay per repetition
  EXPECT_EQ(c.increase_average.at("box").n, 1);
  EXPECT_NEAR(c.increase_average.at("box").mean, 30.0, 1e-9);
  EXPECT_EQ(i.increase.at("box").at("T3").interval.n, 2);
  // Tables II and III: one unit per row.
  for (const DetailRow& row : c.details.at("box").at("T3")) EXPECT_LE(row.task_ts.n, 1) << row.approach;
  for (const DetailRow& row : i.details.at("box").at("T3")) EXPECT_EQ(row.task_ts.n, 2) << row.approach;

  // The sweep pools its one case (box, T3, DI) per value: copies give one unit, the case mean
  // of {-10, -30}; independent scenes two, the trials. Both count 2 trials.
  ASSERT_EQ(copies.sweeps.size(), 1u);
  EXPECT_FALSE(copies.sweeps[0].independent.at("box"));
  EXPECT_TRUE(independent.sweeps[0].independent.at("box"));
  for (std::size_t v = 0; v < 2; ++v) {
    const SweepRow& cr = copies.sweeps[0].rows[v];
    const SweepRow& ir = independent.sweeps[0].rows[v];
    EXPECT_EQ(cr.trials, 2);
    EXPECT_EQ(ir.trials, 2);
    EXPECT_EQ(cr.percent_from_go[0].n, 1);
    EXPECT_NEAR(cr.percent_from_go[0].mean, -20.0, 1e-12);
    EXPECT_EQ(ir.percent_from_go[0].n, 2);
    EXPECT_NEAR(ir.percent_from_go[0].mean, -20.0, 1e-12);
  }

  // The report names the units.
  const HeatmapFigures none;
  const std::string c_md = FormatReportMarkdown(copies, none);
  const std::string i_md = FormatReportMarkdown(independent, none);
  EXPECT_NE(c_md.find("| DE vs DI | 2 case means (repetitions copy one scene) | 2 | 2 | 0 | 0 | 0.5 |"),
            std::string::npos) << c_md;
  EXPECT_NE(c_md.find("Units: box: one unit per case (its 2 repetitions copy one scene: mean only, "
                      "no interval)."), std::string::npos) << c_md;
  EXPECT_NE(c_md.find("| T3 | -20.00 | -2.50 |"), std::string::npos) << c_md;
  EXPECT_NE(i_md.find("| DE vs DI | 4 repetitions (independent scenes) | 4 | 4 | 0 | 0 | 0.125 |"),
            std::string::npos) << i_md;
  EXPECT_NE(i_md.find("| DE vs DI | 2 case means (one per case, as in the paper) | 2 |"),
            std::string::npos) << i_md;
  EXPECT_NE(i_md.find("Units: box: over 2 repetitions (independent scenes)."), std::string::npos) << i_md;
}

// A partial run: a numeric sweep without records yet draws no figure and says so.
TEST(ReportUnits, SweepWithoutRecordsDrawsNothing) {
  test::ScratchDir dir;
  const ExperimentSpec spec = Spec();
  std::vector<PlannedTrial> main_only;
  for (const PlannedTrial& t : ExpandExperiment(spec)) {
    if (t.tags["block"] == "main") main_only.push_back(t);
  }
  const ResultsJournal journal(WriteResults(main_only, dir));
  const ReportTables tables = ComputeReportTables(spec, ExpandExperiment(spec), journal);
  ASSERT_EQ(tables.sweeps.size(), 1u);
  EXPECT_FALSE(tables.sweeps[0].plotted);
  EXPECT_EQ(tables.sweeps[0].rows[0].trials, 0);
  const std::string md = FormatReportMarkdown(tables, HeatmapFigures{});
  EXPECT_NE(md.find("*No records of this sweep yet.*"), std::string::npos) << md;
  EXPECT_EQ(md.find("![sweep noise]"), std::string::npos) << md;
}

TEST_F(ReportTablesTest, FormattingIsAPureFunctionOfTheTables) {
  const ReportTables tables = Compute();
  const HeatmapFigures none;
  const std::string first = FormatReportMarkdown(tables, none);
  EXPECT_EQ(FormatReportMarkdown(tables, none), first);        // formatted twice
  EXPECT_EQ(FormatReportMarkdown(Compute(), none), first);     // computed twice
  // Each part formats alone to the same bytes as within the whole: the main study does not
  // prepare anything the sweeps read, nor the other way round.
  ReportTables main_only = tables;
  main_only.sweeps.clear();
  ReportTables sweeps_only = tables;
  sweeps_only.main.reset();
  ReportTables header_only = sweeps_only;
  header_only.sweeps.clear();
  const std::string header = FormatReportMarkdown(header_only, none);
  const std::string main = FormatReportMarkdown(main_only, none);
  const std::string sweeps = FormatReportMarkdown(sweeps_only, none);
  ASSERT_EQ(main.rfind(header, 0), 0u);
  ASSERT_EQ(sweeps.rfind(header, 0), 0u);
  EXPECT_EQ(first, main + sweeps.substr(header.size()));
  EXPECT_NE(first.find("## Table IV"), std::string::npos);
  EXPECT_NE(first.find("## Sweeps"), std::string::npos);
  // WriteReport draws the figures, then writes exactly these bytes.
  const ReportSummary summary = WriteReport(spec_, dir_.path());
  ASSERT_FALSE(summary.files.empty());
  std::ifstream written(summary.files.front());
  std::stringstream text;
  text << written.rdbuf();
  EXPECT_EQ(text.str(), first);
  EXPECT_EQ(summary.files.size(), 3u);  // report.md, figures/table4_box.png, figures/sweep_noise.png
  // The formatted tables are the computed ones.
  EXPECT_NE(first.find("| T3 | -20.00 ± 127.06 | -2.50 ± 31.77 |"), std::string::npos) << first;
}

// The shipped reference file parses, and its Tables II and III agree with its Tables I and
// IV: the transcription's layout (which column is which approach, which row TS or NTS).
TEST(PaperReference, ShippedTablesIIAndIIIAgreeWithTablesIAndIV) {
  const PaperReference ref = LoadPaperReference(kRoot + "/config/experiments/paper_reference.yaml");
  ASSERT_EQ(ref.table2.size(), 2u);
  ASSERT_EQ(ref.table3.size(), 2u);
  EXPECT_EQ(ref.table2.at("box").task, "T3");
  EXPECT_EQ(ref.table2.at("aeroplane").task, "T1");
  EXPECT_EQ(ref.table3.at("box").task, "T5");
  EXPECT_EQ(ref.table3.at("aeroplane").task, "T6");
  EXPECT_EQ(ref.table1.at("box").at("avg"), 25.0);
  EXPECT_EQ(*ref.TableIV("aeroplane", "DE", "T6"), -23.61);
  for (const auto* table : {&ref.table2, &ref.table3}) {
    for (const auto& [object, c] : *table) {
      ASSERT_EQ(c.approaches.size(), 4u) << object;
      const PaperDetailRow& go = c.approaches.at("GO");
      // Table I: 100 (rho_TS - rho_NTS) / rho_NTS of GO; within the printed rounding.
      EXPECT_NEAR(100.0 * (go.rho_ts - go.rho_nts) / go.rho_nts, *ref.TableI(object, c.task), 0.01)
          << object << " " << c.task;
      for (const char* m : {"DI", "DA", "DE"}) {
        const double decrease = 100.0 * (c.approaches.at(m).rho_ts - go.rho_ts) / go.rho_ts;
        EXPECT_NEAR(decrease, *ref.TableIV(object, m, c.task), 0.01) << object << " " << c.task << " " << m;
      }
      // The "No task" row does not depend on the task: Tables II and III print the same.
      for (const auto& [approach, row] : c.approaches) {
        EXPECT_EQ(row.epsilon, ref.table2.at(object).approaches.at(approach).epsilon) << object << approach;
      }
    }
  }
  // The text: "The null hypothesis of no difference between GO and DE could not be rejected
  // (p = 0.125)": DE differs from GO in 4 of the 12 Table IV cases, always below.
  std::vector<double> de, go;
  for (const char* o : {"box", "aeroplane"}) {
    for (const char* t : {"T1", "T2", "T3", "T4", "T5", "T6"}) {
      de.push_back(*ref.TableIV(o, "DE", t));
      go.push_back(0.0);
    }
  }
  const SignTest test = PairedSignTest(de, go);
  EXPECT_EQ(test.ties, 8);
  EXPECT_EQ(test.b_better, 4);
  EXPECT_NEAR(test.p_value, 0.125, 1e-12);
}

const std::string kReference =
    "table1:\n  box: {T3: 50.0, T5: 1.0, avg: 25.5}\n"
    "table4:\n  box:\n    DI: {T3: -30.0, avg: -15.0}\n    DE: {T3: 0.0}\n"
    "table2:\n"
    "  box:\n    task: T3\n"
    "    GO: {epsilon: 0.2, rho_ts: 0.3, rho_nts: 0.25}\n"
    "    DI: {epsilon: 0.15, rho_ts: 0.2, rho_nts: 0.1}\n"
    "    DA: {epsilon: 0.18, rho_ts: 0.25, rho_nts: 0.2}\n"
    "  aeroplane:\n    task: T1\n    GO: {epsilon: 0.1, rho_ts: 0.03, rho_nts: 0.02}\n"
    "table3:\n  box:\n    task: T1\n    GO: {epsilon: 0.2, rho_ts: 0.4, rho_nts: 0.45}\n";

// Bad reference files: one line "FILE: key: problem".
TEST(PaperReference, BadFileIsOneLineNamingFileAndField) {
  const auto message = [](const std::string& text) {
    try {
      ParsePaperReference(text, "ref.yaml");
    } catch (const ExperimentError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  auto replaced = [](std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  };
  EXPECT_EQ(message(kReference), "no error");
  EXPECT_EQ(message(replaced(kReference, "rho_ts: 0.2,", "rho_ts: high,")),
            "ref.yaml: table2.box.DI.rho_ts: cannot read 'high': not a number");
  EXPECT_EQ(message(replaced(kReference, "rho_nts: 0.1}", "rho: 0.1}")), "ref.yaml: table2.box.DI.rho: unknown key");
  EXPECT_EQ(message(replaced(kReference, "{epsilon: 0.15, ", "{")), "ref.yaml: table2.box.DI.epsilon: missing");
  EXPECT_EQ(message(replaced(kReference, "task: T3", "task: T9")),
            "ref.yaml: table2.box.task: unknown task 'T9' (expected T1, T2, T3, T4, T5 or T6)");
  EXPECT_EQ(message(replaced(kReference, "T5: 1.0", "T5: [1]")), "ref.yaml: table1.box.T5: expected a number");
  EXPECT_EQ(message(replaced(kReference, "    DE: {T3: 0.0}", "    GO: {T3: 0.0}")),
            "ref.yaml: table4.box.GO: unknown key");
  EXPECT_EQ(message(kReference.substr(0, kReference.find("table3:"))), "ref.yaml: table3: missing");
  EXPECT_EQ(message("table5: {}\n" + kReference), "ref.yaml: table5: unknown key");
  EXPECT_EQ(message("[1, 2]"), "ref.yaml: expected a map");
  try {
    LoadPaperReference("/nonexistent/ref.yaml");
    ADD_FAILURE() << "no error";
  } catch (const ExperimentError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/ref.yaml: file: cannot be read");
  }
}

// The report reads the experiment's reference file: a bad one stops it with the one-line
// error (the tool's exit code 2: tests/experiment/end_to_end.sh).
TEST(PaperReference, WriteReportStopsAtABadReferenceFile) {
  test::ScratchDir dir;
  const std::string bad = dir.Write("ref.yaml", "table1: {box: {T3: many}}\n");
  const ExperimentSpec spec = ParseExperiment(
      "experiment:\n  name: hand\n  hands: {barrett: " + kRoot + "/config/hands/barrett_bh8_280.yaml}\n"
      "  objects: [" + kRoot + "/config/objects/box.yaml]\n  metrics: [T3]\n  methods: [DI]\n"
      "  hypotheses: 8\n  teams: [[barrett, barrett]]\nreport:\n  reference: " + bad + "\n",
      dir.path() + "/hand.yaml");
  try {
    WriteReport(spec, dir.path());
    ADD_FAILURE() << "no error";
  } catch (const ExperimentError& e) {
    EXPECT_EQ(std::string(e.what()), bad + ": table1.box.T3: cannot read 'many': not a number");
  }
}

// Tables II and III beside the paper's, on the made-up records (by hand):
//   GO:  eps (NTS GO rho) {0.1, 0.1}; rho_T3 TS {0.3, 0.4}; rho_T3 NTS (task_qualities go)
//        {0.25, 0.2}.
//   DI:  eps {0.1, 0.1}; rho_T3 TS 0.3 (1 - 0.1), 0.4 (1 - 0.3) = {0.27, 0.28}; NTS {0.2, 0.2}.
//   DE:  rho_T3 TS 0.3, 0.4 (1 - 0.05) = {0.3, 0.38}.
// Units: the 2 repetitions (independent scenes): t-intervals, t(0.975, 1) s / sqrt(2).
TEST_F(ReportTablesTest, TablesIIAndIIIBesideThePaperMatchAHandComputation) {
  const ResultsJournal journal(results_);
  const ReportTables tables =
      ComputeReportTables(spec_, plan_, journal, ParsePaperReference(kReference, "ref.yaml"));
  ASSERT_TRUE(tables.main && tables.main->comparison);
  const ComparisonTable& c = *tables.main->comparison;
  EXPECT_EQ(c.reference_path, "ref.yaml");
  // The experiment has the box only: the paper's aeroplane case is left out.
  ASSERT_EQ(c.details.size(), 2u);
  const DetailComparison& ii = c.details[0];
  EXPECT_EQ(ii.table, "II");
  EXPECT_EQ(ii.object, "box");
  EXPECT_EQ(ii.task, "T3");
  EXPECT_EQ(ii.ours_task, "T3");  // our Table I: T3 60 %, T5 0 %
  ASSERT_EQ(ii.rows.size(), 3u);  // GO and the experiment's methods DI, DE (not the paper's DA)
  const double t975 = 12.7062047362;
  const DetailComparisonRow& go = ii.rows[0];
  EXPECT_EQ(go.approach, "GO");
  EXPECT_EQ(*go.epsilon.paper, 0.2);
  EXPECT_EQ(go.epsilon.ours.n, 2);
  EXPECT_NEAR(go.epsilon.ours.mean, 0.1, 1e-12);
  EXPECT_NEAR(go.epsilon.difference, -0.1, 1e-12);
  EXPECT_NEAR(go.task_ts.ours.mean, 0.35, 1e-12);
  EXPECT_NEAR(go.task_ts.ours.half_width, t975 * 0.05, 1e-9);
  EXPECT_NEAR(go.task_ts.difference, 0.05, 1e-12);
  EXPECT_NEAR(go.task_nts.ours.mean, 0.225, 1e-12);
  EXPECT_NEAR(go.task_nts.ours.half_width, t975 * 0.025, 1e-9);
  EXPECT_NEAR(go.task_nts.difference, -0.025, 1e-12);
  const DetailComparisonRow& di = ii.rows[1];
  EXPECT_EQ(di.approach, "DI");
  EXPECT_NEAR(di.task_ts.ours.mean, 0.275, 1e-12);
  EXPECT_NEAR(di.task_ts.ours.half_width, t975 * 0.005, 1e-9);
  EXPECT_NEAR(di.task_ts.difference, 0.075, 1e-12);
  EXPECT_NEAR(di.task_nts.difference, 0.1, 1e-12);  // 0.2 - 0.1
  EXPECT_NEAR(di.epsilon.difference, -0.05, 1e-12);
  const DetailComparisonRow& de = ii.rows[2];
  EXPECT_EQ(de.approach, "DE");
  EXPECT_FALSE(de.task_ts.paper.has_value());  // the paper's rows here lack DE
  EXPECT_NEAR(de.task_ts.ours.mean, 0.34, 1e-12);
  EXPECT_TRUE(std::isnan(de.task_ts.difference));
  // Table III's case is a task the experiment does not plan: ours are missing.
  const DetailComparison& iii = c.details[1];
  EXPECT_EQ(iii.table, "III");
  EXPECT_EQ(iii.task, "T1");
  EXPECT_EQ(iii.ours_task, "T5");
  EXPECT_EQ(iii.rows[0].task_ts.ours.n, 0);
  EXPECT_EQ(*iii.rows[0].task_ts.paper, 0.4);
  EXPECT_TRUE(std::isnan(iii.rows[0].task_ts.difference));
  // Tables I and IV beside the paper's, from the same file.
  ASSERT_FALSE(c.rows.empty());
  EXPECT_EQ(c.rows[0].task, "T3");
  EXPECT_EQ(*c.rows[0].paper_increase, 50.0);
  EXPECT_NEAR(c.rows[0].ours_increase, 60.0, 1e-9);
  EXPECT_EQ(*c.rows[0].paper_decrease[0], -30.0);

  // Formatted: the paper's value, ours with its interval, the difference; units named.
  const std::string md = FormatReportMarkdown(tables, HeatmapFigures{});
  EXPECT_NE(md.find("### Tables II and III"), std::string::npos) << md;
  EXPECT_NE(md.find("**Table II: box / T3** (our largest increase: T3; units: box: over 2 "
                    "repetitions (independent scenes))"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| GO | 0.2 | 0.10000 ± 0.00000 | -0.10000 | 0.3 | 0.35000 ± 0.63531 | +0.05000 | "
                    "0.25 | 0.22500 ± 0.31766 | -0.02500 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| DE | – | 0.10000 ± 0.00000 | – | – | 0.34000 ± 0.50825 | – |"), std::string::npos)
      << md;
  // ε planned with ε does not depend on the task: ours is there for the unplanned T1.
  EXPECT_NE(md.find("| GO | 0.2 | 0.10000 ± 0.00000 | -0.10000 | 0.4 | n/a | – | 0.45 | n/a | – |"),
            std::string::npos)
      << md;
}

}  // namespace
}  // namespace experiment_report_test
}  // namespace cograsp
