// cograsp-plan: a whole multi-agent trial in one process (see README.md).
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "cograsp/figures/trial_figures.h"
#include "cograsp/logging/cli.h"
#include "cograsp/planning/engine.h"
#include "cograsp/planning/trial_session.h"
#include "cograsp/planning/matrices.h"
#include "cograsp/planning/result.h"
#include "cograsp/replay/replay.h"
#include "plan_exports.h"

namespace {

namespace fs = std::filesystem;
using namespace cograsp;

void Log(const std::string& line) { spdlog::info("{}", line); }

// Hypothesis CSVs, matrices and pictures beside result.json.
void WriteArtifacts(TrialSession& trial, const std::string& out, bool matrices) {
  const auto sets = trial.hypothesis_sets();
  for (std::size_t k = 0; k < sets.size(); ++k) {
    WriteHypothesesCsv(out + "/hypotheses/" + trial.spec().agents[k].id + ".csv", *sets[k]);
  }
  if (matrices) {
    Log("exporting joint-quality matrices");
    TrueHandsOracle qt({sets[0], sets[1]}, trial.metric(), trial.pool());
    const QualityMatrix m = EvaluateAllPairs(qt);
    WriteRhoCsv(out + "/matrices/QT.csv", m);
    WriteStatusCsv(out + "/matrices/status_QT.csv", m);
    for (std::size_t k = 0; k < sets.size(); ++k) {
      OwnHandOracle own(sets[k], {}, trial.metric(), trial.pool());
      WriteRhoCsv(out + "/matrices/Q_" + trial.spec().agents[k].id + ".csv",
                  EvaluateAllPairs(own));
    }
    WriteHeatmap(trial, m, out + "/heatmap_QT.png");
  }
  WriteTrialScene(trial, out + "/scene.glb");
}

// DIR/replay.html (common/replay), its absolute path printed for the user.
void WriteReplay(TrialSession& trial, const TrialRecord& record, const std::string& out) {
  if (!ReplayViewerAvailable()) {
    Log("replay.html not written: this build has no viewer (npm was missing at build time)");
    return;
  }
  const fs::path path = fs::absolute(fs::path(out) / "replay.html");
  WriteTrialReplay(trial, record, path.string());
  Log("replay page: " + path.string());
}

}  // namespace

int main(int argc, char** argv) {
  ConfigureLogging("cograsp-plan");
  CLI::App app{"cograsp-plan: run a multi-agent grasp-planning trial in one process"};
  std::string trial_path, out;
  bool matrices = false;
  int threads = 0;
  std::string append;
  std::string log_level;
  app.add_option("--trial", trial_path, "trial YAML")->required();
  app.add_option("--out", out, "output directory")->required();
  app.add_flag("--export-matrices", matrices, "write QT/Q_<agent>/status CSVs and heatmap_QT.png");
  app.add_option("--threads", threads, "worker threads (0 = all cores)");
  app.add_option("--append", append, "also append the result as one line to this JSONL file");
  AddLogLevelOption(app, &log_level);
  if (const auto code = ParseCommandLine(app, argc, argv, log_level)) return *code;
  std::unique_ptr<TrialSession> trial;
  try {
    trial = std::make_unique<TrialSession>(LoadTrial(trial_path), threads);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  try {
    TrialRecord record = trial->Run(Log);
    const nlohmann::json json = ToJson(record);
    WriteJsonFile(out + "/result.json", json);
    if (!append.empty()) AppendJsonLine(append, json);
    Log("GO " + std::to_string(record.verdict.go.quality.rho) + ", achieved " +
        std::to_string(record.verdict.achieved.rho) + " (" +
        std::to_string(record.verdict.percent_from_go) + " % from GO), " +
        std::to_string(record.verdict.pairs_evaluated) + " of " +
        std::to_string(record.verdict.pairs_total) + " joint grasps evaluated for GO");
    WriteArtifacts(*trial, out, matrices);
    WriteReplay(*trial, record, out);
    std::cout << json.dump() << std::endl;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
