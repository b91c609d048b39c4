#include "cograsp/experiment/runner.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "cograsp/experiment/statistics.h"
#include "cograsp/planning/agent_planner.h"
#include "cograsp/planning/in_process_trial.h"
#include "cograsp/planning/matrices.h"
#include "cograsp/planning/referee.h"
#include "cograsp/planning/result.h"

namespace cograsp {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string Duration(double s) {
  char buf[32];
  const long t = std::lround(s);
  std::snprintf(buf, sizeof(buf), "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  return buf;
}

// agent k's re-creation of an earlier agent's executed grasp (AgentPlanner::AddObservation).
Hypothesis ObservedHypothesis(const TrialSpec& spec, const Object& object, const Hand& hand,
                              const GraspMetric& metric, const Hypothesis& executed, int observed,
                              int recipient) {
  const ObservedGrasp seen = ObserveExecutedGrasp(spec, object, executed, observed, recipient);
  Hypothesis h = GraspAtObservedPose(hand, object, FromPoseVector(seen.pose), metric);
  if (spec.observation.model == ObservationModel::kContacts) {
    std::vector<std::string> links(seen.contacts.size(), "observed");
    h = MakeHypothesis(hand, object, h.state, seen.contacts, links, metric);
  }
  return h;
}

std::vector<double> RowBest(const QualityMatrix& m) {
  std::vector<double> best(static_cast<std::size_t>(m.rows), 0.0);
  for (int i = 0; i < m.rows; ++i) {
    for (int j = 0; j < m.cols; ++j) best[static_cast<std::size_t>(i)] = std::max(best[static_cast<std::size_t>(i)], m.at(i, j).rho);
  }
  return best;
}

}  // namespace

ResultsFile ReadResults(const std::string& path, const ExperimentLog& warn) {
  ResultsFile r;
  std::ifstream in(path);
  if (!in) return r;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("trial")) {
      ++r.bad_lines;
      if (warn) {
        warn("warning: " + path + ": line " + std::to_string(number) +
             " is not a complete record (torn write?): ignored");
      }
      continue;
    }
    if (j.value("status", "") == "ok") r.done.insert(j["trial"].get<std::string>());
    r.records.push_back(std::move(j));
  }
  return r;
}

void TerminateLastLine(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in || in.tellg() == 0) return;
  in.seekg(-1, std::ios::end);
  char last = '\n';
  in.get(last);
  in.close();
  if (last != '\n') {
    std::ofstream out(path, std::ios::app | std::ios::binary);
    out << '\n';
  }
}

ExperimentRunner::ExperimentRunner(int threads) : pool_(threads) {}

const Object& ExperimentRunner::ObjectFor(const TrialSpec& spec) {
  auto& slot = objects_[spec.object_path];
  if (!slot) slot = std::make_unique<Object>(LoadTrialObject(spec));
  return *slot;
}

const Hand& ExperimentRunner::HandFor(const TrialSpec& spec, int k) {
  auto& slot = hands_[spec.agents[static_cast<std::size_t>(k)].hand_path];
  if (!slot) slot = std::make_unique<Hand>(LoadTrialHand(spec, k));
  return *slot;
}

const GraspMetric& ExperimentRunner::MetricFor(const std::string& name,
                                               const std::string& tasks_path) {
  auto& slot = metrics_[name + "|" + tasks_path];
  if (!slot) slot = std::make_unique<GraspMetric>(MakeMetric(name, tasks_path));
  return *slot;
}

std::vector<std::string> ExperimentRunner::TaskNames(const std::string& tasks_path) {
  std::vector<std::string> names;
  const YAML::Node root = YAML::LoadFile(tasks_path);
  for (const auto& t : root["tasks"]) names.push_back(t["name"].as<std::string>());
  return names;
}

void ExperimentRunner::PrepareSets(const TrialSpec& spec, std::vector<const HypothesisSet*>* sets,
                                   std::vector<const Hand*>* hands, std::vector<std::string>* keys,
                                   TrialRecord* record) {
  const int m = static_cast<int>(spec.agents.size());
  const Object& object = ObjectFor(spec);
  const GraspMetric& metric = MetricFor(spec.metric, spec.tasks_path);
  const std::unique_ptr<PrePlanner> planner = MakePrePlanner(spec.preplanner);
  if (record) record->agents.resize(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k) {
    const Hand& hand = HandFor(spec, k);
    hands->push_back(&hand);
    const std::uint64_t seed = PreplanSeedOf(spec, k);
    std::ostringstream key;
    key << spec.object_path << "|" << spec.agents[static_cast<std::size_t>(k)].hand_path << "|"
        << planner->signature() << "|" << (planner->uses_seed() ? std::to_string(seed) : "-")
        << "|" << metric.name() << "|" << spec.hypotheses;
    auto& slot = sets_[key.str()];
    const Clock::time_point tp = Clock::now();
    if (!slot) {
      slot = std::make_unique<HypothesisSet>(GenerateHypotheses(
          *planner, hand, object, metric, spec.hypotheses, seed, &pool_, {}, &cache_));
    }
    if (slot->items.empty()) {
      throw std::runtime_error("agent " + spec.agents[static_cast<std::size_t>(k)].id +
                               ": no grasp hypothesis touches the object");
    }
    sets->push_back(slot.get());
    keys->push_back(key.str());
    if (!record) continue;
    AgentRecord& a = record->agents[static_cast<std::size_t>(k)];
    a.id = spec.agents[static_cast<std::size_t>(k)].id;
    a.hand = hand.name();
    a.hypotheses = static_cast<int>(slot->items.size());
    a.candidates = slot->candidates;
    a.preplan_seconds = SecondsSince(tp);
  }
}

nlohmann::json ExperimentRunner::TaskQualities(const TrialSpec& spec, const Tuple& go,
                                               const Tuple& choices) {
  std::vector<const HypothesisSet*> sets;
  std::vector<const Hand*> hands;
  std::vector<std::string> keys;
  PrepareSets(spec, &sets, &hands, &keys, nullptr);
  nlohmann::json tq = nlohmann::json::object();
  for (const auto& task : TaskNames(spec.tasks_path)) {
    TrueHandsOracle task_oracle(sets, MetricFor(task, spec.tasks_path), &pool_);
    tq[task] = {{"go", task_oracle.Evaluate(go).rho}, {"achieved", task_oracle.Evaluate(choices).rho}};
  }
  return tq;
}

nlohmann::json ExperimentRunner::Run(const TrialSpec& spec, const nlohmann::json& tags) {
  const Clock::time_point t0 = Clock::now();
  const int m = static_cast<int>(spec.agents.size());
  const Object& object = ObjectFor(spec);
  GraspMetric const* metric_ptr = nullptr;
  try {
    metric_ptr = &MetricFor(spec.metric, spec.tasks_path);
  } catch (const std::exception& e) {
    throw TrialError(spec.source + ": trial.metric: " + e.what());
  }
  const GraspMetric& metric = *metric_ptr;
  TrialRecord record;
  record.trial = spec.id;
  record.method = ToString(spec.method);
  record.metric = spec.metric;
  record.object = object.name();
  record.ps = spec.ps;
  record.seed = spec.seed;

  std::vector<const HypothesisSet*> sets;
  std::vector<const Hand*> hands;
  std::vector<std::string> keys;
  PrepareSets(spec, &sets, &hands, &keys, &record);
  std::string all_keys;
  for (const auto& k : keys) all_keys += k + "#";
  const std::string& first_key = keys[0];

  // Turns.
  std::vector<int> choices;
  bool first_memo = false;
  for (int k = 0; k < m; ++k) {
    AgentRecord& a = record.agents[static_cast<std::size_t>(k)];
    const Clock::time_point td = Clock::now();
    std::vector<Hypothesis> context;
    for (int l = 0; l < k; ++l) {
      context.push_back(ObservedHypothesis(spec, object, *hands[static_cast<std::size_t>(k)], metric,
                                           sets[static_cast<std::size_t>(l)]->items[static_cast<std::size_t>(choices[static_cast<std::size_t>(l)])], l, k));
    }
    std::ostringstream dkey;
    dkey << first_key << "|" << ToString(spec.method) << "|" << spec.ps << "|"
         << spec.monte_carlo_samples << "|" << m << "|" << spec.prune << "|"
         << (m > 2 ? std::to_string(spec.seed) : "-");
    auto memo = first_decisions_.find(dkey.str());
    if (k == 0 && memo != first_decisions_.end()) {
      a.decision = memo->second;
      first_memo = true;
    } else {
      std::vector<const Hypothesis*> context_ptrs;
      for (const auto& h : context) context_ptrs.push_back(&h);
      OwnHandOracle oracle(sets[static_cast<std::size_t>(k)], context_ptrs, metric, &pool_);
      PostPlanningProblem problem;
      problem.oracle = &oracle;
      problem.later_agents = m - 1 - k;
      problem.expectation.success_probability = spec.ps;
      problem.expectation.monte_carlo_samples = spec.monte_carlo_samples;
      problem.expectation.seed = DeriveSeed(spec.seed, kSeedRollouts, static_cast<std::uint64_t>(k));
      problem.expectation.search.prune = spec.prune;
      a.decision = MakePostPlanner(spec.method)->Choose(problem);
      a.decision.evaluations = oracle.evaluated();
      if (k == 0) first_decisions_[dkey.str()] = a.decision;
    }
    a.decide_seconds = SecondsSince(td);
    a.choice = a.decision.index;
    choices.push_back(a.choice);
  }

  // Referee (ScoreTrial, with GO shared between trials of the same sets).
  TrueHandsOracle oracle(sets, metric, &pool_);
  const std::string go_key = all_keys + "|" + std::to_string(spec.prune);
  auto go_it = go_.find(go_key);
  const bool go_memo = go_it != go_.end();
  if (!go_memo) {
    SearchOptions options;
    options.prune = spec.prune;
    GoEntry e;
    e.go = ArgMaxTuple(oracle, m, options);
    e.go_epsilon = metric.is_epsilon() ? e.go.quality.rho : JointEpsilon(sets, e.go.tuple);
    go_it = go_.emplace(go_key, e).first;
  }
  RefereeVerdict& v = record.verdict;
  v.go = go_it->second.go;
  v.go_epsilon = go_it->second.go_epsilon;
  v.achieved = oracle.Evaluate(choices);
  v.pairs_evaluated = go_memo ? v.go.evaluations : oracle.evaluated();
  v.pairs_total = v.go.candidates;
  v.achieved_epsilon = metric.is_epsilon() ? v.achieved.rho : JointEpsilon(sets, choices);
  if (v.go.quality.rho > 0.0) {
    v.percent_from_go = 100.0 * (v.achieved.rho - v.go.quality.rho) / v.go.quality.rho;
  }
  record.seconds = SecondsSince(t0);
  nlohmann::json j = ToJson(record);
  j["experiment"] = tags;
  j["memoized"] = {{"go", go_memo}, {"first_decision", first_memo}};

  if (metric.is_epsilon()) j["task_qualities"] = TaskQualities(spec, v.go.tuple, choices);
  if (tags.value("estimate_correlation", false)) {
    const QualityMatrix qt = EvaluateAllPairs(TrueHandsOracle({sets[0], sets[1]}, metric, &pool_));
    const QualityMatrix q1 = EvaluateAllPairs(OwnHandOracle(sets[0], {}, metric, &pool_));
    nlohmann::json c = {{"row_best_correlation", PearsonCorrelation(RowBest(q1), RowBest(qt))}};
    if (q1.rows == qt.rows && q1.cols == qt.cols) {
      std::vector<double> a, b;
      for (std::size_t i = 0; i < qt.values.size(); ++i) {
        a.push_back(q1.values[i].rho);
        b.push_back(qt.values[i].rho);
      }
      c["entry_correlation"] = PearsonCorrelation(a, b);
    }
    j["q1_qt"] = c;
  }
  j["seconds"] = SecondsSince(t0);
  return j;
}

int AugmentResults(const std::vector<PlannedTrial>& trials, const std::string& results_path,
                   int threads, const ExperimentLog& log) {
  const ResultsFile results = ReadResults(results_path, log);
  std::map<std::string, const nlohmann::json*> last;
  for (const auto& r : results.records) {
    if (r.value("status", "") == "ok") last[r["trial"].get<std::string>()] = &r;
  }
  TerminateLastLine(results_path);
  ExperimentRunner runner(threads);
  int appended = 0;
  for (const auto& t : trials) {
    auto it = last.find(t.id);
    if (it == last.end() || it->second->value("metric", "") != "NTS" ||
        it->second->contains("task_qualities")) {
      continue;
    }
    nlohmann::json r = *it->second;
    const TrialSpec spec = ParseTrial(t.yaml, t.id + ".yaml");
    Tuple go, choices;
    for (const auto& a : spec.agents) {
      go.push_back(r.at("go").at(a.id).get<int>());
      choices.push_back(r.at("choices").at(a.id).get<int>());
    }
    r["task_qualities"] = runner.TaskQualities(spec, go, choices);
    if (!r.contains("experiment")) r["experiment"] = t.tags;
    AppendJsonLine(results_path, r);
    ++appended;
  }
  if (log) log("augment: " + std::to_string(appended) + " NTS records given their task qualities");
  return appended;
}

BatchSummary RunBatch(const std::vector<PlannedTrial>& trials, const std::string& results_path,
                      int threads, const ExperimentLog& log) {
  const Clock::time_point t0 = Clock::now();
  BatchSummary s;
  s.total = static_cast<int>(trials.size());
  const ResultsFile existing = ReadResults(results_path, log);
  TerminateLastLine(results_path);
  std::vector<const PlannedTrial*> todo;
  for (const auto& t : trials) {
    if (existing.done.count(t.id)) {
      ++s.skipped;
    } else {
      todo.push_back(&t);
    }
  }
  if (log) {
    log(std::to_string(s.total) + " trials: " + std::to_string(s.skipped) +
        " already in " + results_path + ", " + std::to_string(todo.size()) + " to run");
  }
  ExperimentRunner runner(threads);
  for (std::size_t i = 0; i < todo.size(); ++i) {
    const PlannedTrial& t = *todo[i];
    nlohmann::json record;
    try {
      record = runner.Run(ParseTrial(t.yaml, t.id + ".yaml"), t.tags);
    } catch (const std::exception& e) {
      ++s.failed;
      record = {{"trial", t.id}, {"status", "aborted"}, {"reason", e.what()}, {"experiment", t.tags}};
      if (log) log("trial " + t.id + " failed: " + e.what());
    }
    AppendJsonLine(results_path, record);
    ++s.run;
    if (log) {
      const double elapsed = SecondsSince(t0);
      const double left = elapsed / static_cast<double>(i + 1) * static_cast<double>(todo.size() - i - 1);
      char q[96] = "";
      if (record.value("status", "") == "ok") {
        std::snprintf(q, sizeof(q), "achieved %.5g, GO %.5g", record["achieved_quality"].get<double>(),
                      record["go_quality"].get<double>());
      }
      log("[" + std::to_string(s.skipped + static_cast<int>(i) + 1) + "/" + std::to_string(s.total) +
          "] " + t.id + ": " + q + "  elapsed " + Duration(elapsed) + ", left ~" + Duration(left));
    }
  }
  s.seconds = SecondsSince(t0);
  return s;
}

}  // namespace cograsp
