#include "cograsp/protocol/referee_node.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cograsp/planning/in_process_trial.h"
#include "cograsp/planning/referee.h"
#include "cograsp/planning/worker_pool.h"
#include "node_timing.h"

namespace cograsp {
namespace {

using std::chrono::milliseconds;
constexpr milliseconds kSlice = kWaitSlice;

// After the last executed grasp, how long the referee waits for the agents'
// EXECUTED statuses (which carry their decision details and latencies).
constexpr milliseconds kReportGrace{2000};

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw TrialError(path + ": cannot read the file");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A unique attempt number per referee run, so that a restarted referee's
// re-run of a trial is never confused with the interrupted one.
std::uint32_t NewAttempt() {
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  return static_cast<std::uint32_t>(
      std::chrono::duration_cast<std::chrono::milliseconds>(now).count() & 0x7fffffff);
}

}  // namespace

void PrintSummary(const std::vector<TrialRecord>& records, std::ostream& out) {
  char line[256];
  std::snprintf(line, sizeof line, "%-24s %-8s %-6s %-14s %10s %10s %9s %8s\n", "trial", "status",
                "method", "choices", "achieved", "GO", "% from GO", "seconds");
  out << line;
  for (const TrialRecord& r : records) {
    std::string choices;
    for (const AgentRecord& a : r.agents) {
      choices += (choices.empty() ? "" : ",") + std::to_string(a.choice);
    }
    if (r.status == "ok") {
      std::snprintf(line, sizeof line, "%-24s %-8s %-6s %-14s %10.5f %10.5f %9.2f %8.2f\n",
                    r.trial.c_str(), r.status.c_str(), r.method.c_str(), choices.c_str(),
                    r.verdict.achieved.rho, r.verdict.go.quality.rho, r.verdict.percent_from_go,
                    r.seconds);
    } else {
      std::snprintf(line, sizeof line, "%-24s %-8s %-6s %s\n", r.trial.c_str(), r.status.c_str(),
                    r.method.c_str(), r.reason.c_str());
    }
    out << line;
  }
}

/// What the referee knows of the trial it runs.
struct RefereeNode::Live {
  const LoadedTrial* trial = nullptr;
  std::uint32_t attempt = 0;
  std::unique_ptr<Object> object;
  std::vector<Hand> hands;
  std::unique_ptr<GraspMetric> metric;
  Clock::time_point start;
  std::map<std::string, dds::WriterHandle> status_writer;  // agent id -> its status writer.
  std::map<std::string, msg::AgentStatus> status;          // latest, this trial or idle.
  std::map<std::string, msg::Hypotheses> hypotheses;
  std::map<std::string, double> hypotheses_latency;
  std::map<std::string, msg::ExecutedGrasp> executed;
  std::map<std::string, double> executed_latency;
  std::map<std::string, nlohmann::json> reports;           // EXECUTED status payloads.
  std::string abort_reason;

  bool InTrial(const std::string& id) const { return AgentIndex(trial->spec, id) >= 0; }
};

std::vector<LoadedTrial> LoadTrials(const std::vector<std::string>& paths) {
  std::vector<LoadedTrial> trials;
  std::set<std::string> ids;
  for (const std::string& path : paths) {
    LoadedTrial t;
    t.text = ReadText(path);
    t.spec = ParseTrial(t.text, path);
    if (!ids.insert(t.spec.id).second) {
      throw TrialError(path + ": trial.id: '" + t.spec.id + "' is used by an earlier trial file");
    }
    LoadTrialObject(t.spec);
    for (int k = 0; k < static_cast<int>(t.spec.agents.size()); ++k) LoadTrialHand(t.spec, k);
    trials.push_back(std::move(t));
  }
  return trials;
}

std::set<std::string> RecordedTrials(const std::string& results_jsonl) {
  std::set<std::string> ids;
  std::ifstream in(results_jsonl);
  std::string line;
  while (std::getline(in, line)) {
    try {
      const nlohmann::json j = nlohmann::json::parse(line);
      if (j.contains("trial")) ids.insert(j["trial"].get<std::string>());
    } catch (const std::exception&) {
      std::cerr << "cograsp-referee: " << results_jsonl << ": ignoring a torn line" << std::endl;
    }
  }
  return ids;
}

RefereeNode::RefereeNode(RefereeOptions options, dds::ShutdownSignal* shutdown)
    : options_(std::move(options)), shutdown_(shutdown) {
  dds::ParticipantOptions p;
  p.domain_id = options_.domain;
  p.transport = options_.transport;
  p.name = "cograsp-referee";
  participant_ = std::make_unique<dds::Participant>(p);
  interrupt_on_signal_ = shutdown_->OnRequest([this] { participant_->Interrupt(); });
  spec_writer_ = std::make_unique<dds::Writer<msg::TrialSpec>>(*participant_, dds::TrialSpecQos());
  result_writer_ =
      std::make_unique<dds::Writer<msg::TrialResult>>(*participant_, dds::ResultQos());
  status_reader_ = std::make_unique<dds::Reader<msg::AgentStatus>>(*participant_,
                                                                   dds::StatusQos(options_.lease));
  hypotheses_reader_ =
      std::make_unique<dds::Reader<msg::Hypotheses>>(*participant_, dds::ReliableQos());
  executed_reader_ =
      std::make_unique<dds::Reader<msg::ExecutedGrasp>>(*participant_, dds::ReliableQos());
}

RefereeNode::~RefereeNode() {
  executed_reader_.reset();
  hypotheses_reader_.reset();
  status_reader_.reset();
  result_writer_.reset();
  spec_writer_.reset();
  interrupt_on_signal_ = {};
  participant_.reset();
}

void RefereeNode::Log(const std::string& line) const {
  std::cerr << "cograsp-referee: " << line << std::endl;
}

// Drains every reader; sets live->abort_reason on a lost, failed, duplicate or
// mismatched agent. Returns false once the trial must end aborted.
bool RefereeNode::Watch(Live* live) {
  const TrialSpec& spec = live->trial->spec;
  for (auto& sample : status_reader_->TakeAll()) {
    const msg::AgentStatus& s = sample.data;
    if (!live->InTrial(s.agent_id()) || s.state() == msg::AGENT_SHUTDOWN) continue;
    const auto known = live->status_writer.find(s.agent_id());
    if (known != live->status_writer.end() && known->second != sample.meta.writer &&
        live->status.count(s.agent_id()) &&
        live->status[s.agent_id()].state() != msg::AGENT_SHUTDOWN) {
      // A restarted agent replaces a lost one; two live ones are an error.
      if (!live->executed.count(s.agent_id()) && s.state() != msg::AGENT_STARTING) {
        live->abort_reason = "two agent processes claim id '" + s.agent_id() + "'";
      }
    }
    if (!live->status.count(s.agent_id())) {
      Log("trial " + spec.id + ": agent " + s.agent_id() + " is here (" + s.hand_id() + ")");
    }
    live->status_writer[s.agent_id()] = sample.meta.writer;
    live->status[s.agent_id()] = s;
    const int k = AgentIndex(spec, s.agent_id());
    const Hand& expected = live->hands[static_cast<std::size_t>(k)];
    if (s.hand_checksum() != expected.checksum()) {
      live->abort_reason = "agent " + s.agent_id() + " runs hand " + s.hand_id() + " (" +
                           s.hand_checksum() + ") but the trial names " + expected.name() + " (" +
                           expected.checksum() + ")";
    }
    if (s.trial_id() == spec.id && s.attempt() == live->attempt) {
      if (s.state() == msg::AGENT_FAILED) {
        live->abort_reason = "agent " + s.agent_id() + " failed: " + s.message();
      } else if (s.state() == msg::AGENT_EXECUTED) {
        try {
          live->reports[s.agent_id()] = nlohmann::json::parse(s.message());
        } catch (const std::exception&) {
          live->reports[s.agent_id()] = nlohmann::json::object();
        }
      }
    }
  }
  while (auto lost = status_reader_->TakeWriterLost(milliseconds(0))) {
    if (!lost->last_sample) continue;
    const std::string id = lost->last_sample->agent_id();
    const auto known = live->status_writer.find(id);
    const bool current = known == live->status_writer.end() || known->second == lost->writer;
    if (live->InTrial(id) && current && !live->executed.count(id) &&
        lost->last_sample->state() != msg::AGENT_SHUTDOWN) {
      live->abort_reason =
          "agent " + id + " lost (" +
          (lost->kind == dds::WriterLossKind::kLivelinessLost
               ? "liveliness lease of " + std::to_string(options_.lease.count()) + " ms expired"
               : std::string("its writer left the domain")) +
          ")";
    }
  }
  for (auto& sample : hypotheses_reader_->TakeAll()) {
    const msg::Hypotheses& h = sample.data;
    if (h.trial_id() != spec.id || h.attempt() != live->attempt || !live->InTrial(h.agent_id())) {
      continue;
    }
    live->hypotheses_latency[h.agent_id()] = LatencySeconds(sample.meta);
    live->hypotheses[h.agent_id()] = h;
  }
  for (auto& sample : executed_reader_->TakeAll()) {
    const msg::ExecutedGrasp& e = sample.data;
    if (e.trial_id() != spec.id || e.attempt() != live->attempt || !live->InTrial(e.agent_id())) {
      continue;
    }
    live->executed_latency[e.agent_id()] = LatencySeconds(sample.meta);
    live->executed[e.agent_id()] = e;
  }
  if (shutdown_->requested() && live->abort_reason.empty()) {
    live->abort_reason = "referee stopped by a signal";
  }
  return live->abort_reason.empty();
}

TrialRecord RefereeNode::RunTrial(const LoadedTrial& trial) {
  const TrialSpec& spec = trial.spec;
  Live live;
  live.trial = &trial;
  live.attempt = NewAttempt();
  live.start = Clock::now();
  live.object = std::make_unique<Object>(LoadTrialObject(spec));
  for (int k = 0; k < static_cast<int>(spec.agents.size()); ++k) {
    live.hands.push_back(LoadTrialHand(spec, k));
  }
  live.metric = std::make_unique<GraspMetric>(MakeMetric(spec.metric, spec.tasks_path));

  TrialRecord record;
  record.extra["attempt"] = live.attempt;
  record.trial = spec.id;
  record.method = ToString(spec.method);
  record.metric = spec.metric;
  record.object = live.object->name();
  record.ps = spec.ps;
  record.seed = spec.seed;
  for (std::size_t k = 0; k < spec.agents.size(); ++k) {
    AgentRecord a;
    a.id = spec.agents[k].id;
    a.hand = live.hands[k].name();
    record.agents.push_back(a);
  }
  if (!spec_writer_->Write(
          ToTrialSpecMessage(spec, trial.text, live.attempt, *live.object, live.hands))) {
    Log("warning: trial spec not published");
  }
  Log("trial " + spec.id + ": announced to " + std::to_string(spec.agents.size()) + " agents");

  // Waits until @p done holds, the deadline passes, or the trial must abort.
  auto wait = [&](const std::function<bool()>& done, Clock::time_point deadline,
                  const std::function<std::string()>& timeout_reason) {
    for (;;) {
      if (!Watch(&live)) return false;
      if (done()) return true;
      if (Clock::now() >= deadline) {
        live.abort_reason = timeout_reason();
        return false;
      }
      shutdown_->WaitFor(kSlice);
    }
  };
  auto first_missing = [&](const auto& have) {
    for (const AgentSpec& a : spec.agents) {
      if (!have.count(a.id)) return a.id;
    }
    return std::string();
  };
  const auto& to = spec.timeouts;
  bool ok =
      wait([&] { return first_missing(live.status).empty(); }, After(live.start, to.discovery),
           [&] {
             return "agent " + first_missing(live.status) + " did not appear within " +
                    std::to_string(to.discovery) + " s";
           }) &&
      wait([&] { return first_missing(live.hypotheses).empty(); },
           After(live.start, to.discovery + to.preplan), [&] {
             return "agent " + first_missing(live.hypotheses) + " sent no hypotheses within " +
                    std::to_string(to.discovery + to.preplan) + " s";
           });
  for (std::size_t k = 0; ok && k < spec.agents.size(); ++k) {
    const std::string& id = spec.agents[k].id;
    ok = wait([&] { return live.executed.count(id) > 0; }, After(Clock::now(), to.turn), [&] {
      return "agent " + id + " missed its turn (" + std::to_string(to.turn) + " s)";
    });
  }
  if (ok) {
    // The agents' EXECUTED statuses carry their decisions' details: brief grace.
    wait([&] { return live.reports.size() == spec.agents.size(); },
         Clock::now() + kReportGrace, [] { return std::string(); });
    live.abort_reason.clear();
  }
  if (!ok) {
    record.status = "aborted";
    record.reason = live.abort_reason;
    record.seconds = Seconds(Clock::now() - live.start);
    return record;
  }

  // Complete information: every hypothesis set rebuilt with its true hand.
  std::vector<HypothesisSet> sets;
  std::vector<int> choices;
  for (std::size_t k = 0; k < spec.agents.size(); ++k) {
    const std::string& id = spec.agents[k].id;
    sets.push_back(FromHypothesesMessage(live.hypotheses[id], live.hands[k], *live.object,
                                         *live.metric));
    choices.push_back(static_cast<int>(live.executed[id].hypothesis_index()));
    if (choices.back() >= static_cast<int>(sets.back().items.size())) {
      record.status = "aborted";
      record.reason = "agent " + id + " executed hypothesis " + std::to_string(choices.back()) +
                      " of " + std::to_string(sets.back().items.size());
      return record;
    }
  }
  std::vector<const HypothesisSet*> set_ptrs;
  for (const HypothesisSet& s : sets) set_ptrs.push_back(&s);
  WorkerPool pool(options_.threads);
  record.verdict = ScoreTrial(set_ptrs, choices, *live.metric, &pool, spec.prune);
  nlohmann::json latencies = nlohmann::json::object();
  for (std::size_t k = 0; k < spec.agents.size(); ++k) {
    const std::string& id = spec.agents[k].id;
    AgentRecord& a = record.agents[k];
    a.choice = choices[k];
    a.hypotheses = static_cast<int>(sets[k].items.size());
    a.preplan_seconds = live.hypotheses[id].preplan_s();
    a.decide_seconds = live.executed[id].postplan_s();
    const nlohmann::json& r = live.reports.count(id) ? live.reports[id] : nlohmann::json::object();
    a.decision.index = a.choice;
    a.decision.score = r.value("score", 0.0);
    a.decision.evaluations = r.value("evaluations", 0L);
    a.decision.exact = r.value("exact", true);
    a.decision.samples = r.value("monte_carlo_samples", 0);
    a.candidates = r.value("candidates", 0);
    latencies[id] = {{"hypotheses_s", live.hypotheses_latency[id]},
                     {"executed_s", live.executed_latency[id]},
                     {"observation_s", r.contains("observation_latency_s")
                                           ? r["observation_latency_s"]
                                           : nlohmann::json(nullptr)}};
  }
  record.extra["latencies"] = latencies;
  record.seconds = Seconds(Clock::now() - live.start);
  return record;
}

void RefereeNode::Record(const TrialRecord& record, std::uint32_t attempt) {
  TrialRecord r = record;
  r.extra["transport"] = dds::ToString(options_.transport);
  r.extra["domain"] = options_.domain;
  r.extra["runner"] = "dds";
  const nlohmann::json json = ToJson(r);
  WriteJsonFile(options_.results_dir + "/" + r.trial + "/result.json", json);
  AppendJsonLine(options_.results_dir + "/results.jsonl", json);
  if (!result_writer_->Write(ToTrialResultMessage(r, attempt, json))) {
    Log("warning: trial result not published");
  }
}

int RefereeNode::Run(const std::vector<LoadedTrial>& trials) {
  std::filesystem::create_directories(options_.results_dir);
  const std::set<std::string> done = RecordedTrials(options_.results_dir + "/results.jsonl");
  int code = kRefereeOk;
  std::vector<TrialRecord> records;
  for (const LoadedTrial& trial : trials) {
    if (shutdown_->requested()) return kRefereeSignal;
    if (done.count(trial.spec.id)) {
      Log("trial " + trial.spec.id + ": already in results.jsonl, skipped");
      continue;
    }
    const TrialRecord record = RunTrial(trial);
    if (shutdown_->requested()) {
      Log("trial " + trial.spec.id + ": interrupted by a signal, not recorded");
      return kRefereeSignal;
    }
    Record(record, record.extra["attempt"].get<std::uint32_t>());
    records.push_back(record);
    if (record.status == "ok") {
      Log("trial " + trial.spec.id + ": ok, achieved " +
          std::to_string(record.verdict.achieved.rho) + ", GO " +
          std::to_string(record.verdict.go.quality.rho) + " (" +
          std::to_string(record.verdict.percent_from_go) + " %)");
    } else {
      Log("trial " + trial.spec.id + ": aborted: " + record.reason);
      code = kRefereeAborted;
    }
  }
  if (!result_writer_->WaitForAcknowledgments(milliseconds(300))) {
    Log("the last result was not acknowledged by every agent within 0.3 s (the agents do not need it)");
  }
  PrintSummary(records, std::cout);
  return code;
}

}  // namespace cograsp
