/// @file cograsp-preplan: pre-plans one hand on an object and prints what the
/// pre-planner found as one JSON object: approaches, closes, distinct closed grasps,
/// the N kept and how many of them are single-hand force closure, and times.
/// With --go, two agents (the same hand, pre-planning seeds 1 and 2, or one shared
/// seed with --shared-seed) and the exact GO over their sets.
///
/// cograsp-preplan --object OBJECT --hand HAND [--preplanner primitive|trajectory]
///                 [--hypotheses N] [--seed S] [--density D] [--standoffs "0 0.01 ..."]
///                 [--metric NTS|T1..] [--tasks FILE] [--go] [--shared-seed] [--threads K]
///                 [--log-level LEVEL]

#include <chrono>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "cograsp/logging/cli.h"
#include "cograsp/planning/engine.h"
#include "cograsp/planning/preplanner.h"
#include "cograsp/planning/strategy.h"
#include "cograsp/quality/task.h"

namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

nlohmann::json SetJson(const cograsp::HypothesisSet& set, double seconds) {
  const int kept = static_cast<int>(set.items.size());
  return {{"approaches", set.candidates},
          {"closed", set.closed},
          {"kept", kept},
          {"force_closure", set.force_closure},
          {"force_closure_fraction", kept ? static_cast<double>(set.force_closure) / kept : 0.0},
          {"epsilon_best", kept ? set.items.front().epsilon : 0.0},
          {"epsilon_last", kept ? set.items.back().epsilon : 0.0},
          {"seconds", seconds}};
}

}  // namespace

int main(int argc, char** argv) {
  cograsp::ConfigureLogging("cograsp-preplan");
  CLI::App app{"Pre-plan a hand on an object and print the hypothesis set's figures as JSON.",
               "cograsp-preplan"};
  std::string object_path, hand_path, kind = "primitive", metric_name = "NTS", tasks_path,
                                      standoffs_text;
  int hypotheses = 60, threads = 0;
  std::uint64_t seed = 1;
  double density = 1.0;
  bool go = false, shared_seed = false;
  app.add_option("--object", object_path, "object YAML or bare mesh file")->required();
  app.add_option("--hand", hand_path, "hand YAML")->required();
  app.add_option("--preplanner", kind, "primitive or trajectory");
  app.add_option("--hypotheses", hypotheses, "N kept");
  app.add_option("--seed", seed, "pre-planning seed (agent 1; agent 2 gets seed + 1)");
  app.add_option("--density", density, "sampling density (1 = the default grid)");
  app.add_option("--standoffs", standoffs_text, "stand-offs in metres, e.g. \"0 0.01 0.02\"");
  app.add_option("--metric", metric_name, "NTS or a task of the library (scores the kept set)");
  app.add_option("--tasks", tasks_path, "task library (default config/tasks.yaml)");
  app.add_flag("--go", go, "two agents with this hand and the exact GO over their sets");
  app.add_flag("--shared-seed", shared_seed, "with --go: both agents pre-plan with --seed");
  app.add_option("--threads", threads, "worker threads (0 = all cores)");
  std::string log_level;
  cograsp::AddLogLevelOption(app, &log_level);
  if (const auto code = cograsp::ParseCommandLine(app, argc, argv, log_level)) return *code;
  try {
    const cograsp::Object object = cograsp::LoadObject(object_path);
    const cograsp::Hand hand = cograsp::LoadHand(hand_path);
    const cograsp::GraspMetric metric = cograsp::MakeMetric(
        metric_name, tasks_path.empty() ? cograsp::DefaultTaskLibraryPath() : tasks_path);
    cograsp::PreplannerSpec spec;
    spec.kind = kind;
    spec.density = density;
    if (!standoffs_text.empty()) {
      spec.standoffs.clear();
      std::istringstream in(standoffs_text);
      for (double d; in >> d;) spec.standoffs.push_back(d);
    }
    const auto planner = cograsp::MakePrePlanner(spec);
    cograsp::WorkerPool pool(threads);
    nlohmann::json out = {{"object", object_path}, {"hand", hand.name()},
                          {"preplanner", planner->signature()}, {"metric", metric.name()},
                          {"hypotheses", hypotheses}};
    Clock::time_point t = Clock::now();
    const cograsp::HypothesisSet a =
        cograsp::GenerateHypotheses(*planner, hand, object, metric, hypotheses, seed, &pool);
    out["agents"].push_back(SetJson(a, SecondsSince(t)));
    if (go) {
      t = Clock::now();
      const cograsp::HypothesisSet b = cograsp::GenerateHypotheses(
          *planner, hand, object, metric, hypotheses, shared_seed ? seed : seed + 1, &pool);
      out["agents"].push_back(SetJson(b, SecondsSince(t)));
      t = Clock::now();
      cograsp::TrueHandsOracle oracle({&a, &b}, metric, &pool);
      const cograsp::TupleChoice c = cograsp::ArgMaxTuple(oracle, 2, {});
      out["go"] = {{"rho", c.quality.rho},
                   {"tuple", c.tuple},
                   {"evaluated", oracle.evaluated()},
                   {"pairs", static_cast<long>(a.items.size()) * static_cast<long>(b.items.size())},
                   {"seconds", SecondsSince(t)}};
    }
    std::cout << out.dump(2) << "\n";
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  return 0;
}
