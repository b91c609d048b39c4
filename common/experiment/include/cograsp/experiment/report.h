#pragma once
/// @file The experiment report: OUT/report.md with Tables I-IV, sign tests,
/// sweeps and the comparison with the paper, and the PNG figures and .glb
/// scenes beside it (OUT/figures/, OUT/scenes/).

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cograsp/experiment/experiment.h"
#include "cograsp/experiment/paper_reference.h"
#include "cograsp/experiment/report_tables.h"
#include "cograsp/experiment/runner.h"

namespace cograsp {

/// Switches of WriteReport.
struct ReportOptions {
  bool heatmaps = true;  ///< re-run the Fig. 5 cases in-process for heatmaps and scenes.
  int threads = 0;       ///< worker threads for those re-runs.
  ExperimentLog log;     ///< progress and warnings.
  /// The paper's tables to compare with. Unset: WriteReport reads the experiment's
  /// report.reference (LoadPaperReference), if it names one.
  std::optional<PaperReference> reference;
};

/// What the report found (for tests and the tool's summary).
struct ReportSummary {
  int records = 0;        ///< ok records used.
  int expected = 0;       ///< trials the experiment plans.
  int missing = 0;        ///< planned trials without an ok record.
  std::vector<std::string> files;  ///< every file written (report.md first).
};

/// How a Fig. 5 re-run compares with the trial's record.
enum class HeatmapAgreement { kNoRecord, kAgrees, kDiffers };

/// One Fig. 5 case re-run in-process: its heatmap and scene are written.
struct HeatmapRerun {
  std::string trial;       ///< trial id.
  double go = 0.0;         ///< GO rho of the re-run.
  double achieved = 0.0;   ///< achieved rho of the re-run.
  HeatmapAgreement agreement = HeatmapAgreement::kNoRecord;  ///< GO and achieved within 1e-12.
};

/// The Fig. 5 re-runs of a report.
struct HeatmapFigures {
  bool rerun = false;  ///< false: skipped (ReportOptions::heatmaps).
  /// Per case of MainStudyTables::heatmaps, in order; std::nullopt for a case with no trial.
  std::vector<std::optional<HeatmapRerun>> cases;
  std::vector<std::string> files;  ///< heatmap and scene of each case, in order.
};

/// report.md of @p tables and @p heatmaps. Reads its arguments only and writes nothing.
/// @throws std::invalid_argument when @p heatmaps was re-run but lacks a case that has a trial.
std::string FormatReportMarkdown(const ReportTables& tables, const HeatmapFigures& heatmaps);

/// Writes OUT/report.md and its figures from OUT/results.jsonl and @p spec: computes every
/// table (ComputeReportTables), re-runs the Fig. 5 cases, draws the figures, then formats.
/// Records are matched to the plan by trial id (the last ok record of an id wins).
/// @throws ExperimentError for a bad reference file (when @p options has none).
ReportSummary WriteReport(const ExperimentSpec& spec, const std::string& out_dir,
                          const ReportOptions& options = {});

}  // namespace cograsp
