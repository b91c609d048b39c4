#pragma once
/// @file The experiment report: OUT/report.md with Tables I-IV, sign tests,
/// sweeps and the comparison with the paper, and the PNG figures and .glb
/// scenes beside it (OUT/figures/, OUT/scenes/).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cograsp/experiment/experiment.h"
#include "cograsp/experiment/runner.h"

namespace cograsp {

/// Switches of WriteReport.
struct ReportOptions {
  bool heatmaps = true;  ///< re-run the Fig. 5 cases in-process for heatmaps and scenes.
  int threads = 0;       ///< worker threads for those re-runs.
  ExperimentLog log;     ///< progress and warnings.
};

/// What the report found (for tests and the tool's summary).
struct ReportSummary {
  int records = 0;        ///< ok records used.
  int expected = 0;       ///< trials the experiment plans.
  int missing = 0;        ///< planned trials without an ok record.
  std::vector<std::string> files;  ///< every file written (report.md first).
};

/// Writes OUT/report.md and its figures from OUT/results.jsonl and @p spec.
/// Records are matched to the plan by trial id (the last ok record of an id wins).
ReportSummary WriteReport(const ExperimentSpec& spec, const std::string& out_dir,
                          const ReportOptions& options = {});

}  // namespace cograsp
