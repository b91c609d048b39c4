// cograsp-experiment: expand an experiment YAML into trial files, run them in
// one process (resumable), list the pending ones, merge independent shards, and
// write the report.
#include <filesystem>
#include <iostream>
#include <optional>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "cograsp/experiment/experiment.h"
#include "cograsp/experiment/paper_reference.h"
#include "cograsp/experiment/report.h"
#include "cograsp/experiment/runner.h"
#include "cograsp/experiment/shard.h"
#include "cograsp/logging/cli.h"

namespace {

using namespace cograsp;

void Log(const std::string& line) { spdlog::info("{}", line); }

void MergeAndLog(const std::string& out) {
  const MergeSummary m = MergeShards(out, Log);
  if (m.shards == 0) return;
  Log("merged " + std::to_string(m.shards) + " shard(s) into " + out + ": " +
      std::to_string(m.records_added) + " record(s) added, " + std::to_string(m.folders_moved) +
      " trial folder(s) moved");
}

}  // namespace

int main(int argc, char** argv) {
  ConfigureLogging("cograsp-experiment");
  CLI::App app{"cograsp-experiment: experiments of many trials (see docs/experiments.md)"};
  app.require_subcommand(1);
  std::string config, out;
  int threads = 0;
  bool no_heatmaps = false;
  std::string log_level;
  AddLogLevelOption(app, &log_level);
  auto* expand = app.add_subcommand("expand", "write OUT/trials/<id>.yaml and OUT/trials/index.jsonl");
  auto* run = app.add_subcommand("run", "run the pending trials in one process, appending OUT/results.jsonl");
  auto* pending = app.add_subcommand("pending", "print the trial files not yet in OUT/results.jsonl");
  auto* report = app.add_subcommand(
      "report", "merge OUT/shards/*/results.jsonl into OUT/results.jsonl, write OUT/report.md and its figures");
  auto* merge = app.add_subcommand("merge", "merge OUT/shards/*/ into OUT/ (records and trial folders)");
  std::string shard_text;
  for (auto* sub : {expand, run, pending, report, merge}) {
    sub->add_option("config", config, "experiment YAML")->required();
    sub->add_option("out", out, "output directory")->required();
  }
  for (auto* sub : {expand, run, pending}) {
    sub->add_option("--shard", shard_text,
                    "K/N: only shard K of N (1-based), in OUT/shards/K-of-N/ (docs/experiments.md)");
  }
  run->add_option("--threads,--jobs", threads, "worker threads (0 = all cores)");
  report->add_option("--threads,--jobs", threads, "worker threads (0 = all cores)");
  report->add_flag("--no-heatmaps", no_heatmaps, "skip the in-process re-runs for heatmaps and scenes");
  if (const auto code = ParseCommandLine(app, argc, argv, log_level)) return *code;
  ExperimentSpec spec;
  std::vector<PlannedTrial> trials;
  std::optional<PaperReference> reference;
  std::string work = out;  // where this call writes: OUT, or the shard's folder
  try {
    spec = LoadExperiment(config);
    trials = ExpandExperiment(spec);
    if (!shard_text.empty()) {
      const Shard shard = ParseShard(shard_text, "--shard");
      trials = SelectShard(trials, shard);
      work = ShardDirectory(out, shard);
    }
    // The report's bad input is found before any figure is drawn: exit code 2.
    if (report->parsed() && !spec.reference_path.empty()) {
      reference = LoadPaperReference(spec.reference_path);
    }
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  try {
    const std::string results = work + "/results.jsonl";
    // A shard also skips what the experiment's own journal has done.
    std::vector<std::string> earlier;
    if (work != out) earlier.push_back(out + "/results.jsonl");
    if (expand->parsed()) {
      WriteTrialFiles(trials, work + "/trials");
      Log(std::to_string(trials.size()) + " trials written to " + work + "/trials/");
    } else if (pending->parsed()) {
      const ResultsJournal journal(results, earlier, Log);
      for (const auto& t : trials) {
        if (!journal.done(t.id)) std::cout << work << "/trials/" << t.id << ".yaml\n";
      }
    } else if (merge->parsed()) {
      MergeAndLog(out);
    } else if (run->parsed()) {
      std::filesystem::create_directories(work);
      const BatchSummary s = RunBatch(trials, results, threads, Log, earlier);
      Log("done: " + std::to_string(s.run) + " trials run, " + std::to_string(s.skipped) +
          " skipped, " + std::to_string(s.failed) + " failed, " + std::to_string(s.seconds) + " s");
      std::cout << "{\"total\": " << s.total << ", \"run\": " << s.run << ", \"skipped\": " << s.skipped
                << ", \"failed\": " << s.failed << ", \"seconds\": " << s.seconds << "}" << std::endl;
      if (s.failed > 0) return 1;
    } else {
      MergeAndLog(out);
      ReportOptions options;
      options.heatmaps = !no_heatmaps;
      options.threads = threads;
      options.log = Log;
      options.reference = reference;
      const ReportSummary s = WriteReport(spec, out, options);
      Log("report: " + out + "/report.md (" + std::to_string(s.records) + " records, " +
          std::to_string(s.missing) + " of " + std::to_string(s.expected) + " planned trials missing)");
    }
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
