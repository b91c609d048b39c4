#include "cograsp/protocol/referee_node.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include "cograsp/planning/referee.h"
#include "cograsp/planning/trial_session.h"
#include "cograsp/planning/worker_pool.h"
#include "cograsp/protocol/hearing.h"
#include "node_timing.h"
#include "referee_replay.h"

namespace cograsp {
namespace {

using std::chrono::milliseconds;

// After the last executed grasp, how long at most the referee waits for the
// agents' EXECUTED statuses (which carry their decision details and latencies);
// the wait ends as soon as they are all in.
constexpr milliseconds kReportGrace{2000};

// At the end of a run, how long at most the referee waits for the agents to
// acknowledge the last result (they do not need it; it ends once acknowledged).
constexpr milliseconds kResultAckGrace{300};

// The first agent of @p spec (turn order) that @p have has no entry for, or "".
template <class Map>
std::string FirstMissing(const TrialSpec& spec, const Map& have) {
  for (const AgentSpec& a : spec.agents) {
    if (!have.count(a.id)) return a.id;
  }
  return std::string();
}

// A unique attempt number per referee run, so that a restarted referee's
// re-run of a trial is never confused with the interrupted one.
std::uint32_t NewAttempt() {
  return static_cast<std::uint32_t>(WallClockMs() & 0x7fffffff);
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
  const Object* object = nullptr;
  const std::vector<Hand>* hands = nullptr;
  const GraspMetric* metric = nullptr;
  WorkerPool* pool = nullptr;  // rebuilds and GO.
  Clock::time_point start;
  std::map<std::string, dds::WriterHandle> status_writer;  // agent id -> its status writer.
  std::map<std::string, msg::AgentStatus> status;          // latest, this trial or idle.
  std::map<std::string, msg::Hypotheses> hypotheses;
  std::map<std::string, double> hypotheses_latency;
  std::map<std::string, HypothesisSet> sets;  // rebuilt with the true hands.
  std::map<std::string, msg::ExecutedGrasp> executed;
  std::map<std::string, double> executed_latency;
  std::map<std::string, msg::DecisionReport> reports;  // of the EXECUTED statuses.
  std::string abort_reason;
  wire::TrialContext context;  // what samples of this trial must match (wire_check.h).

  bool InTrial(const std::string& id) const { return AgentIndex(trial->spec, id) >= 0; }

  // What the replay page draws; valid while this Live and the trial are.
  RefereeTrace Trace() const {
    RefereeTrace t{&trial->spec,       object,          hands, metric, pool, {}, {}, {},
                   hypotheses_latency, executed_latency};
    for (const auto& [id, set] : sets) t.sets[id] = &set;
    for (const auto& [id, e] : executed) t.executed[id] = static_cast<int>(e.hypothesis_index());
    // The last state of this trial; an agent back to IDLE after its turn has
    // its EXECUTED report kept.
    for (const auto& [id, st] : status) {
      const bool this_trial = st.trial_id() == trial->spec.id && st.attempt() == attempt;
      const int state = !this_trial && reports.count(id) ? static_cast<int>(msg::AGENT_EXECUTED)
                                                         : static_cast<int>(st.state());
      t.states[id] = {AgentStateName(state), this_trial ? st.message() : std::string()};
    }
    return t;
  }
};

std::vector<LoadedTrial> LoadTrials(const std::vector<std::string>& paths) {
  std::vector<LoadedTrial> trials;
  std::set<std::string> ids;
  std::map<std::string, std::shared_ptr<const Object>> objects;  // by path
  std::map<std::string, Hand> hands;                             // by path
  for (const std::string& path : paths) {
    LoadedTrial t;
    t.spec = LoadTrial(path);
    // What the messages of a trial may carry (wire_check.h) bounds the trial files.
    if (t.spec.agents.size() > wire::kMaxAgents) {
      throw TrialError(path + ": trial.agents: " + std::to_string(t.spec.agents.size()) +
                       " agents, more than a trial over DDS may have (" +
                       std::to_string(wire::kMaxAgents) + ")");
    }
    if (static_cast<std::size_t>(t.spec.hypotheses) > wire::kMaxHypotheses) {
      throw TrialError(path + ": trial.hypotheses: " + std::to_string(t.spec.hypotheses) +
                       ", more than a trial over DDS may have (" +
                       std::to_string(wire::kMaxHypotheses) + ")");
    }
    if (!ids.insert(t.spec.id).second) {
      throw TrialError(path + ": trial.id: '" + t.spec.id + "' is used by an earlier trial file");
    }
    auto& object = objects[t.spec.object_path];
    if (!object) object = std::make_shared<const Object>(LoadTrialObject(t.spec));
    t.object = object;
    for (int k = 0; k < static_cast<int>(t.spec.agents.size()); ++k) {
      const std::string& hand_path = t.spec.agents[static_cast<std::size_t>(k)].hand_path;
      auto hand = hands.find(hand_path);
      if (hand == hands.end()) hand = hands.emplace(hand_path, LoadTrialHand(t.spec, k)).first;
      t.hands.push_back(hand->second);
    }
    trials.push_back(std::move(t));
  }
  return trials;
}

std::set<std::string> RecordedTrials(const std::string& results_jsonl) {
  return ResultsJournal(results_jsonl, [](const std::string& w) { spdlog::warn("{}", w); })
      .done_ids();
}

RefereeNode::RefereeNode(RefereeOptions options, dds::ShutdownSignal* shutdown)
    : options_(std::move(options)),
      shutdown_(shutdown),
      pool_(options_.threads),
      test_rejoin_(std::getenv("COGRASP_TEST_REJOIN") != nullptr) {
  JoinDomain();
}

RefereeNode::~RefereeNode() { LeaveDomain(); }

void RefereeNode::JoinDomain() {
  dds::ParticipantOptions p;
  p.domain_id = options_.domain;
  p.transport = options_.transport;
  p.name = "cograsp-referee";
  participant_ = std::make_unique<dds::Participant>(p);
  interrupt_on_signal_ = shutdown_->OnRequest([this] { participant_->Interrupt(); });
  spec_writer_ = std::make_unique<dds::Writer<msg::TrialSpec>>(*participant_, dds::TrialSpecQos());
  result_writer_ = std::make_unique<dds::Writer<msg::TrialResult>>(*participant_, dds::ResultQos());
  status_reader_ = std::make_unique<dds::Reader<msg::AgentStatus>>(*participant_,
                                                                   dds::StatusQos(options_.lease));
  hypotheses_reader_ =
      std::make_unique<dds::Reader<msg::Hypotheses>>(*participant_, dds::ReliableQos());
  executed_reader_ =
      std::make_unique<dds::Reader<msg::ExecutedGrasp>>(*participant_, dds::ReliableQos());
  // Watch takes every sample of these readers and every lost status writer.
  news_ = std::make_unique<dds::WaitSet>(*participant_, *status_reader_, *hypotheses_reader_,
                                         *executed_reader_);
  news_->AttachLosses(*status_reader_);
}

// The wait set, readers and writers first, then the participant.
void RefereeNode::LeaveDomain() {
  news_.reset();
  executed_reader_.reset();
  hypotheses_reader_.reset();
  status_reader_.reset();
  result_writer_.reset();
  spec_writer_.reset();
  interrupt_on_signal_ = {};
  participant_.reset();
}

// COGRASP_TEST_REJOIN: one rejoin once an agent is present, before any
// announcement, so that the rejoin path runs on demand.
bool RefereeNode::ForcedRejoinDue() const {
  return test_rejoin_ && rejoins_ == 0 && !announced_ && !present_.empty();
}

// A rejoin is allowed with security on, before any trial is announced, fewer
// than dds::kMaxRejoins times.
bool RefereeNode::MayRejoin() const {
  return participant_->secure() && !announced_ && rejoins_ < dds::kMaxRejoins;
}

// Agents whose DDS Security handshake with this participant has been pending
// for dds::kHandshakeStall (Fast DDS 2.9.1 sometimes leaves one pending for
// good; seen on about 1 in 100 secure start-ups of a loaded machine,
// docs/security.md), when a rejoin is allowed; else empty.
std::vector<std::string> RefereeNode::StalledAgents() const {
  if (!MayRejoin()) return {};
  if (ForcedRejoinDue()) return {"(COGRASP_TEST_REJOIN)"};
  return participant_->StalledHandshakes(dds::kHandshakeStall, "cograsp-agent-");
}

// A new participant with new readers and writers; what the old ones heard is
// forgotten (the agents' statuses are transient-local: the new reader gets
// them again).
void RefereeNode::Rejoin(const std::vector<std::string>& stalled) {
  ++rejoins_;
  Log(dds::RejoinLine(stalled, rejoins_));
  LeaveDomain();
  present_.clear();
  ledger_ = wire::SampleLedger();
  JoinDomain();
}

void RefereeNode::Log(const std::string& line) const { spdlog::info("{}", line); }

bool RefereeNode::Stopping() const { return participant_->interrupted() || shutdown_->requested(); }

// One status of an agent of the trial (not SHUTDOWN): sets live->abort_reason
// on a failed, duplicate or mismatched agent; keeps EXECUTED reports.
void RefereeNode::NoteStatus(Live* live, const dds::WriterHandle& writer,
                             const msg::AgentStatus& s) {
  const TrialSpec& spec = live->trial->spec;
  const auto known = live->status_writer.find(s.agent_id());
  const auto present = present_.find(s.agent_id());
  const bool known_present = known != live->status_writer.end() && present != present_.end() &&
                             present->second.count(known->second) > 0;
  if (known_present && known->second != writer && live->status.count(s.agent_id()) &&
      live->status[s.agent_id()].state() != msg::AGENT_SHUTDOWN) {
    // A restarted (or rejoined) agent replaces a lost or shut-down one; two
    // live ones are an error.
    if (!live->executed.count(s.agent_id()) && s.state() != msg::AGENT_STARTING) {
      live->abort_reason = "two agent processes claim id '" + s.agent_id() + "'";
    }
  }
  if (!live->status.count(s.agent_id())) {
    Log("trial " + spec.id + ": agent " + s.agent_id() + " is here (" + s.hand_id() + ")");
  }
  live->status_writer[s.agent_id()] = writer;
  live->status[s.agent_id()] = s;
  const int k = AgentIndex(spec, s.agent_id());
  const Hand& expected = (*live->hands)[static_cast<std::size_t>(k)];
  if (s.hand_checksum() != expected.checksum()) {
    live->abort_reason = "agent " + s.agent_id() + " runs hand " + s.hand_id() + " (" +
                         s.hand_checksum() + ") but the trial names " + expected.name() + " (" +
                         expected.checksum() + ")";
  }
  if (s.trial_id() == spec.id && s.attempt() == live->attempt) {
    if (s.state() == msg::AGENT_FAILED) {
      live->abort_reason = "agent " + s.agent_id() + " failed: " + s.message();
    } else if (s.state() == msg::AGENT_EXECUTED) {
      live->reports[s.agent_id()] = s.report();
    }
  }
}

// Agent @p id's status writer @p writer is gone (lost or shut down); true if
// it was present until now.
bool RefereeNode::Forget(const std::string& id, const dds::WriterHandle& writer) {
  const auto present = present_.find(id);
  if (present == present_.end()) return false;
  const bool was_present = present->second.erase(writer) > 0;
  if (present->second.empty()) present_.erase(present);
  return was_present;
}

// A lost status writer: the agent is no longer present; if it is an agent of
// the trial that has not executed yet, the trial must abort.
void RefereeNode::NoteLoss(Live* live, const dds::WriterLost<msg::AgentStatus>& lost) {
  if (!lost.last_sample) return;
  const std::string id = lost.last_sample->agent_id();
  const bool was_present = Forget(id, lost.writer);
  // The agent's current writer: the one this trial heard last, else (e.g. in
  // the discovery phase) one still present until now. A writer of an earlier
  // trial, already reported lost, unmatched later, is not current.
  const auto known = live->status_writer.find(id);
  const bool current =
      known == live->status_writer.end() ? was_present : known->second == lost.writer;
  if (live->InTrial(id) && current && !live->executed.count(id) &&
      lost.last_sample->state() != msg::AGENT_SHUTDOWN) {
    live->abort_reason =
        "agent " + id + " lost (" +
        (lost.kind == dds::WriterLossKind::kLivelinessLost
             ? "liveliness lease of " + std::to_string(options_.lease.count()) + " ms expired"
             : std::string("its writer left the domain")) +
        ")";
  }
}

// Drains every reader; sets live->abort_reason on a lost, failed, duplicate or
// mismatched agent. Returns false once the trial must end aborted.
bool RefereeNode::Watch(Live* live) {
  const auto log = [this](const std::string& line) { Log(line); };
  for (auto& sample : status_reader_->TakeAll()) {
    const msg::AgentStatus& s = sample.data;
    if (!wire::Accept(
            s, log, [&] { return wire::CheckSample(s); },
            [&] { return ledger_.Admit(s, sample.meta.writer); })) {
      continue;
    }
    if (s.state() == msg::AGENT_SHUTDOWN) {
      Forget(s.agent_id(), sample.meta.writer);
      continue;
    }
    present_[s.agent_id()][sample.meta.writer] = s;
    if (live->InTrial(s.agent_id())) NoteStatus(live, sample.meta.writer, s);
  }
  while (auto lost = status_reader_->TakeWriterLost()) NoteLoss(live, *lost);
  for (auto& sample : hypotheses_reader_->TakeAll()) {
    const msg::Hypotheses& h = sample.data;
    if (!wire::Accept(
            h, log, [&] { return wire::CheckSample(h); },
            [&] { return wire::CheckForTrial(h, live->context); },
            [&] { return ledger_.FromAgent(h.agent_id(), sample.meta.writer); },
            [&] { return ledger_.Admit(h); })) {
      continue;
    }
    live->hypotheses_latency[h.agent_id()] = LatencySeconds(sample.meta);
    live->hypotheses[h.agent_id()] = h;
  }
  for (auto& sample : executed_reader_->TakeAll()) {
    const msg::ExecutedGrasp& e = sample.data;
    const auto received = [&]() -> long {
      const auto it = live->hypotheses.find(e.agent_id());
      return it == live->hypotheses.end() ? -1L : static_cast<long>(it->second.hypotheses().size());
    };
    if (!wire::Accept(
            e, log, [&] { return wire::CheckSample(e); },
            [&] { return wire::CheckForTrial(e, live->context, received()); },
            [&] { return ledger_.FromAgent(e.agent_id(), sample.meta.writer); },
            [&] { return ledger_.Admit(e); })) {
      continue;
    }
    live->executed_latency[e.agent_id()] = LatencySeconds(sample.meta);
    live->executed[e.agent_id()] = e;
  }
  if (Stopping() && live->abort_reason.empty()) {
    live->abort_reason = "referee stopped by a signal";
  }
  return live->abort_reason.empty();
}

// Complete information: each agent's hypotheses are rebuilt with its true hand
// as they arrive, while the other agents still plan.
void RefereeNode::RebuildArrived(Live* live) {
  for (const auto& [id, message] : live->hypotheses) {
    if (live->sets.count(id)) continue;
    const Hand& hand = (*live->hands)[static_cast<std::size_t>(AgentIndex(live->trial->spec, id))];
    live->sets.emplace(
        id, FromHypothesesMessage(message, hand, *live->object, *live->metric, live->pool));
  }
}

// Waits until @p done holds, @p deadline passes (abort with @p timeout_reason)
// or the trial must abort. Wakes for every sample, lost writer or signal.
bool RefereeNode::Await(Live* live, const std::function<bool()>& done, Clock::time_point deadline,
                        const std::function<std::string()>& timeout_reason) {
  for (;;) {
    if (!Watch(live)) return false;
    RebuildArrived(live);
    if (done()) return true;
    if (Clock::now() >= deadline) {
      live->abort_reason = timeout_reason();
      return false;
    }
    WaitForNews(*news_, deadline);
  }
}

// Why the trial cannot be announced yet ("" once it can): an agent of it is
// not here, or, under DDS Security, one does not hear another yet (its status
// does not list the other's participant: their handshake may have stalled, and
// the agents rejoin before any of them holds a sample of the trial; hearing.h).
std::string RefereeNode::NotYetTeam(const Live& live) const {
  const std::string missing = FirstMissing(live.trial->spec, present_);
  if (!missing.empty()) return "agent " + missing + " did not appear";
  if (!participant_->secure()) return {};
  const auto unheard = FirstUnheard(live.context.agents, live.status);
  if (!unheard) return {};
  return "agent " + unheard->first + " did not hear agent " + unheard->second;
}

// Discovery, then the announcement: the spec is published once every agent of
// the trial is here (agents heard in an earlier trial count at once) and, under
// DDS Security, hears every other, within the discovery time-out from the
// trial's start.
bool RefereeNode::Announce(Live* live, TrialRecord* record) {
  const TrialSpec& spec = live->trial->spec;
  for (const AgentSpec& a : spec.agents) {
    const auto present = present_.find(a.id);
    if (present == present_.end()) continue;
    for (const auto& [writer, status] : present->second) NoteStatus(live, writer, status);
  }
  const double discovery = spec.timeouts.discovery;
  const Clock::time_point deadline = After(live->start, discovery);
  // With a rejoin allowed, the wait ends every dds::kStallCheck to look for stalled
  // handshakes (they wake no wait); a check's end is no time-out.
  for (;;) {
    const Clock::time_point until =
        MayRejoin() ? std::min(deadline, Clock::now() + dds::kStallCheck) : deadline;
    if (Await(
            live, [&] { return NotYetTeam(*live).empty() && !ForcedRejoinDue(); }, until,
            [&]() -> std::string {
              if (Clock::now() < deadline) return {};
              return NotYetTeam(*live) + " within " + std::to_string(discovery) + " s";
            })) {
      break;
    }
    if (!live->abort_reason.empty()) return false;
    // A rejoin needs time for the new handshakes: not in the last kHandshakeStall.
    const std::vector<std::string> stalled = StalledAgents();
    if (!stalled.empty() && deadline - Clock::now() > dds::kHandshakeStall) Rejoin(stalled);
  }
  if (!spec_writer_->Write(ToTrialSpecMessage(spec, live->attempt, *live->object, *live->hands))) {
    Log("warning: trial spec not published");
  }
  announced_ = true;
  record->extra["discovery_seconds"] = Seconds(Clock::now() - live->start);
  Log("trial " + spec.id + ": announced to " + std::to_string(spec.agents.size()) + " agents");
  return true;
}

// After the announcement: every agent's hypotheses (within discovery +
// preplan of the start), each agent's executed grasp in turn (turn each), then
// briefly the EXECUTED statuses, which carry the decisions' details.
bool RefereeNode::FollowTrial(Live* live) {
  const TrialSpec& spec = live->trial->spec;
  const auto& to = spec.timeouts;
  bool ok = Await(
      live, [&] { return FirstMissing(spec, live->hypotheses).empty(); },
      After(live->start, to.discovery + to.preplan),
      [&] {
        return "agent " + FirstMissing(spec, live->hypotheses) + " sent no hypotheses within " +
               std::to_string(to.discovery + to.preplan) + " s";
      });
  for (std::size_t k = 0; ok && k < spec.agents.size(); ++k) {
    const std::string& id = spec.agents[k].id;
    ok = Await(
        live, [&] { return live->executed.count(id) > 0; }, After(Clock::now(), to.turn),
        [&] { return "agent " + id + " missed its turn (" + std::to_string(to.turn) + " s)"; });
  }
  if (ok) {
    Await(
        live, [&] { return live->reports.size() == spec.agents.size(); },
        Clock::now() + kReportGrace, [] { return std::string(); });
    live->abort_reason.clear();
  }
  return ok;
}

TrialRecord RefereeNode::RunTrial(const LoadedTrial& trial) {
  const TrialSpec& spec = trial.spec;
  last_ = std::make_unique<Live>();  // kept for the replay page (Run).
  Live& live = *last_;
  live.trial = &trial;
  live.attempt = NewAttempt();
  live.start = Clock::now();
  live.object = trial.object.get();
  live.hands = &trial.hands;
  live.metric = &cache_.Metric(spec.metric, spec.tasks_path);
  live.pool = &pool_;
  live.context.trial_id = spec.id;
  live.context.attempt = live.attempt;
  live.context.num_hypotheses = static_cast<std::size_t>(spec.hypotheses);
  live.context.contacts_observed = spec.observation.model == ObservationModel::kContacts;
  for (std::size_t k = 0; k < spec.agents.size(); ++k) {
    live.context.agents.push_back(spec.agents[k].id);
    live.context.joints.push_back(trial.hands.at(k).joints().size());
  }

  std::vector<const Hand*> hands;
  for (const Hand& h : trial.hands) hands.push_back(&h);
  TrialRecord record = StartRecord(spec, *live.object, hands);
  record.extra["dds_attempt"] = live.attempt;

  bool ok = Announce(&live, &record) && FollowTrial(&live);
  if (!ok) {
    record.status = "aborted";
    record.reason = live.abort_reason;
    record.seconds = Seconds(Clock::now() - live.start);
    return record;
  }

  // Every agent's set, rebuilt with its true hand (by the wait for hypotheses).
  std::vector<const HypothesisSet*> set_ptrs;
  std::vector<int> choices;
  for (std::size_t k = 0; k < spec.agents.size(); ++k) {
    const std::string& id = spec.agents[k].id;
    set_ptrs.push_back(&live.sets.at(id));
    choices.push_back(static_cast<int>(live.executed[id].hypothesis_index()));
    if (choices.back() >= static_cast<int>(set_ptrs.back()->items.size())) {
      record.status = "aborted";
      record.reason = "agent " + id + " executed hypothesis " + std::to_string(choices.back()) +
                      " of " + std::to_string(set_ptrs.back()->items.size());
      return record;
    }
  }
  std::vector<HypothesisKey> keys;
  for (std::size_t k = 0; k < set_ptrs.size(); ++k) {
    keys.push_back(MakeHypothesisKey(spec, static_cast<int>(k), *live.object, *hands[k], &cache_));
  }
  ScoreRecord(spec, set_ptrs, keys, choices, *live.metric, live.pool, &cache_, &record);
  nlohmann::json latencies = nlohmann::json::object();
  for (std::size_t k = 0; k < spec.agents.size(); ++k) {
    const std::string& id = spec.agents[k].id;
    AgentRecord& a = record.agents[k];
    a.hypotheses = static_cast<int>(set_ptrs[k]->items.size());
    a.force_closure = set_ptrs[k]->force_closure;
    a.preplan_seconds = live.hypotheses[id].preplan_s();
    a.decide_seconds = live.executed[id].postplan_s();
    // An agent whose EXECUTED status did not arrive in time reports nothing.
    const auto report = live.reports.find(id);
    const bool reported = report != live.reports.end();
    a.decision.index = a.choice;
    a.decision.score = reported ? report->second.score() : 0.0;
    a.decision.evaluations = reported ? static_cast<long>(report->second.evaluations()) : 0L;
    a.decision.exact = reported ? report->second.exact() : true;
    a.decision.samples = reported ? static_cast<int>(report->second.monte_carlo_samples()) : 0;
    a.candidates = reported ? static_cast<int>(report->second.candidates()) : 0;
    const bool observed = reported && report->second.has_observation_latency();
    latencies[id] = {
        {"hypotheses_s", live.hypotheses_latency[id]},
        {"executed_s", live.executed_latency[id]},
        {"observation_s", observed ? nlohmann::json(report->second.observation_latency_s())
                                   : nlohmann::json(nullptr)}};
  }
  record.extra["latencies"] = latencies;
  record.seconds = Seconds(Clock::now() - live.start);
  return record;
}

void RefereeNode::Record(TrialRecord* record, ResultsJournal* journal, std::uint32_t attempt) {
  TrialRecord& r = *record;
  r.extra["transport"] = dds::ToString(options_.transport);
  r.extra["domain"] = options_.domain;
  r.extra["runner"] = "dds";
  r.attempt = journal->NextAttempt(r.trial);
  WriteJsonFile(options_.results_dir + "/" + r.trial + "/result.json", ToJson(r));
  journal->Append(&r);
  std::map<std::string, double> observation_latencies;
  if (r.extra.contains("latencies") && r.extra["latencies"].is_object()) {
    for (const auto& [id, l] : r.extra["latencies"].items()) {
      if (l.contains("observation_s") && l["observation_s"].is_number()) {
        observation_latencies[id] = l["observation_s"].get<double>();
      }
    }
  }
  if (!result_writer_->Write(ToTrialResultMessage(r, attempt, observation_latencies))) {
    Log("warning: trial result not published");
  }
}

int RefereeNode::Run(const std::vector<LoadedTrial>& trials) {
  std::filesystem::create_directories(options_.results_dir);
  ResultsJournal journal(options_.results_dir + "/results.jsonl",
                         [this](const std::string& w) { Log("warning: " + w); });
  int code = kRefereeOk;
  std::vector<TrialRecord> records;
  for (const LoadedTrial& trial : trials) {
    if (shutdown_->requested()) return kRefereeSignal;
    if (journal.done(trial.spec.id)) {
      Log("trial " + trial.spec.id + ": already in results.jsonl, skipped");
      continue;
    }
    TrialRecord record = RunTrial(trial);
    if (shutdown_->requested()) {
      Log("trial " + trial.spec.id + ": interrupted by a signal, not recorded");
      return kRefereeSignal;
    }
    Record(&record, &journal, record.extra["dds_attempt"].get<std::uint32_t>());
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
    // After result.json and results.jsonl: a page that fails is only a warning.
    const std::string page = options_.results_dir + "/" + record.trial + "/replay.html";
    if (WriteRefereeReplay(page, last_->Trace(), record,
                           [this](const std::string& w) { Log(w); })) {
      Log("trial " + trial.spec.id + ": replay page " + page);
    }
    last_.reset();
  }
  if (!result_writer_->WaitForAcknowledgments(kResultAckGrace)) {
    Log("the last result was not acknowledged by every agent within 0.3 s (the agents do not need "
        "it)");
  }
  PrintSummary(records, std::cout);
  return code;
}

}  // namespace cograsp
