#include "cograsp/protocol/agent_node.h"

#include <algorithm>
#include <cstdlib>

#include <spdlog/spdlog.h>

#include "cograsp/planning/agent_planner.h"
#include "node_timing.h"

namespace cograsp {
namespace {

using std::chrono::milliseconds;

// How long a new agent listens for another process with its id before it
// publishes anything but STARTING (it keeps listening while it serves; the
// referee also refuses two same-id agents). A trial announced meanwhile is
// already pre-planned: that publishes nothing.
constexpr milliseconds kDuplicateWindow{300};

// At shutdown, how long the agent waits in all for readers to acknowledge what
// it published (a vanished referee never will).
constexpr milliseconds kShutdownAckBudget{1000};

// At a rejoin, how long the agent waits for the readers of its old participant
// to acknowledge its SHUTDOWN (so that none takes the old process for lost).
constexpr milliseconds kRejoinAckBudget{1000};

Clock::time_point Deadline(double seconds) { return After(Clock::now(), seconds); }

}  // namespace

/// One trial being served: the spec, this agent's planner and what it measured.
struct AgentNode::Trial {
  TrialSpec spec;
  std::uint32_t attempt = 0;
  int index = -1;
  const GraspMetric* metric = nullptr;
  std::unique_ptr<AgentPlanner> planner;
  const Object* object = nullptr;
  Clock::time_point start;
  std::vector<double> latencies;  // of the observations received.
};

AgentNode::AgentNode(AgentOptions options, dds::ShutdownSignal* shutdown)
    : options_(std::move(options)),
      shutdown_(shutdown),
      hand_(LoadHand(options_.hand_path)),
      started_ms_(WallClockMs()) {
  if (!options_.cache_dir.empty()) {
    cache_.closed_grasps()->PersistIn(options_.cache_dir,
                                      [](const std::string& w) { spdlog::warn("{}", w); });
  }
  const char* test_stall = std::getenv("COGRASP_TEST_STALL");
  test_stall_.armed = test_stall != nullptr && options_.id == test_stall;
  JoinDomain();
}

AgentNode::~AgentNode() { LeaveDomain(); }

void AgentNode::JoinDomain() {
  dds::ParticipantOptions p;
  p.domain_id = options_.domain;
  p.transport = options_.transport;
  p.name = "cograsp-agent-" + options_.id;
  participant_ = std::make_unique<dds::Participant>(p);
  interrupt_on_signal_ = shutdown_->OnRequest([this] { participant_->Interrupt(); });
  status_writer_ = std::make_unique<dds::Writer<msg::AgentStatus>>(*participant_,
                                                                   dds::StatusQos(options_.lease));
  hypotheses_writer_ =
      std::make_unique<dds::Writer<msg::Hypotheses>>(*participant_, dds::ReliableQos());
  executed_writer_ =
      std::make_unique<dds::Writer<msg::ExecutedGrasp>>(*participant_, dds::ReliableQos());
  observation_writer_ =
      std::make_unique<dds::Writer<msg::Observation>>(*participant_, dds::ReliableQos());
  spec_reader_ = std::make_unique<dds::Reader<msg::TrialSpec>>(*participant_, dds::TrialSpecQos());
  status_reader_ = std::make_unique<dds::Reader<msg::AgentStatus>>(*participant_,
                                                                   dds::StatusQos(options_.lease));
  observation_reader_ =
      std::make_unique<dds::Reader<msg::Observation>>(*participant_, dds::ReliableQos());
  result_reader_ = std::make_unique<dds::Reader<msg::TrialResult>>(*participant_, dds::ResultQos());
  // Pump takes every sample of these four readers (and the status reader's
  // losses, which wake no wait).
  news_ = std::make_unique<dds::WaitSet>(*participant_, *spec_reader_, *status_reader_,
                                         *observation_reader_, *result_reader_);
}

// The wait set, readers and writers first, then the participant.
void AgentNode::LeaveDomain() {
  news_.reset();
  result_reader_.reset();
  observation_reader_.reset();
  status_reader_.reset();
  spec_reader_.reset();
  observation_writer_.reset();
  executed_writer_.reset();
  hypotheses_writer_.reset();
  status_writer_.reset();
  interrupt_on_signal_ = {};
  participant_.reset();
}

// A rejoin is allowed with security on, fewer than dds::kMaxRejoins times,
// while the agent is idle with no spec pending and every trial it served is
// finished (its result arrived): then it holds no sample any node still needs.
// The referee announces a trial only once its agents hear each other
// (hearing.h), so a stall between two agents of a trial is found before that.
bool AgentNode::MayRejoin() const {
  if (!participant_->secure() || rejoins_ >= dds::kMaxRejoins || pending_spec_) return false;
  return std::all_of(served_.begin(), served_.end(), [&](const auto& trial) {
    const auto done = finished_.find(trial.first);
    return done != finished_.end() && done->second == trial.second;
  });
}

// Agents whose DDS Security handshake with this participant has been pending
// for dds::kHandshakeStall (Fast DDS 2.9.1 sometimes leaves one pending for
// good, docs/security.md), when a rejoin is allowed; else empty.
std::vector<std::string> AgentNode::StalledAgents() const {
  if (!MayRejoin()) return {};
  std::vector<std::string> stalled =
      participant_->StalledHandshakes(dds::kHandshakeStall, "cograsp-agent-");
  if (test_stall_.peer && Clock::now() - test_stall_.since >= dds::kHandshakeStall) {
    stalled.push_back(test_stall_.name + " (COGRASP_TEST_STALL)");
  }
  return stalled;
}

// A new participant with new readers and writers. To the other nodes it is a
// new process of this agent (a new started_ms: their ledgers bind a process to
// one participant); the old participant says SHUTDOWN first, so that no node
// takes the old process for lost. What the old readers heard is forgotten (the
// statuses, specs and results are transient-local: the new readers get them
// again); the trials served and finished are kept.
void AgentNode::Rejoin(const std::vector<std::string>& stalled) {
  ++rejoins_;
  Log(dds::RejoinLine(stalled, rejoins_));
  PublishStatus(msg::AGENT_SHUTDOWN, "", 0, "rejoining the domain");
  if (!status_writer_->WaitForAcknowledgments(kRejoinAckBudget)) {
    Log("the SHUTDOWN before the rejoin was not acknowledged by every reader within 1 s");
  }
  LeaveDomain();
  ledger_ = wire::SampleLedger();
  reached_.clear();
  heard_ = HeardAgents();
  test_stall_ = TestStall();
  started_ms_ = std::max(WallClockMs(), started_ms_ + 1);
  JoinDomain();
  // A new duplicate-id window, as at the start.
  PublishStatus(msg::AGENT_STARTING, "", 0);
  window_open_ = true;
  window_end_ = Clock::now() + kDuplicateWindow;
}

// COGRASP_TEST_STALL: true for a sample from the participant taken as stalled,
// the participant of the first status of another agent (@p status_of: the
// agent a status claims, "" for other samples).
bool AgentNode::TestStallDrops(const dds::WriterHandle& writer, const std::string& status_of) {
  if (!test_stall_.armed) return false;
  const dds::ParticipantKey from = wire::ParticipantOf(writer);
  if (!test_stall_.peer && !status_of.empty() && status_of != options_.id) {
    test_stall_.peer = from;
    test_stall_.name = "cograsp-agent-" + status_of.substr(0, 64);
    test_stall_.since = Clock::now();
  }
  return test_stall_.peer == from;
}

void AgentNode::Log(const std::string& line) const {
  spdlog::info("{}", line);
}

void AgentNode::PublishStatus(msg::AgentState state, const std::string& trial_id,
                              std::uint32_t attempt, const std::string& message,
                              const msg::DecisionReport& report) {
  msg::AgentStatus s;
  s.agent_id(options_.id);
  s.hand_id(hand_.name());
  s.hand_checksum(hand_.checksum());
  s.state(state);
  s.trial_id(trial_id);
  s.attempt(attempt);
  s.started_ms(started_ms_);
  s.participant(wire::ParticipantOf(status_writer_->handle()));
  s.heard(heard_.List());
  heard_changed_ = false;
  s.report(report);
  s.message(message);
  if (!status_writer_->Write(s)) Log("warning: status not published");
}

void AgentNode::Pump() {
  const auto log = [this](const std::string& line) { Log(line); };
  for (auto& sample : status_reader_->TakeAll()) {
    const msg::AgentStatus& s = sample.data;
    if (TestStallDrops(sample.meta.writer, s.agent_id())) continue;
    if (!wire::Accept(s, log, [&] { return wire::CheckSample(s); },
                      [&] { return ledger_.Admit(s, sample.meta.writer); })) {
      continue;
    }
    if (s.agent_id() == options_.id && sample.meta.writer != status_writer_->handle()) {
      // Another live process with this id: the one that started later leaves.
      const std::int64_t other = s.started_ms();
      if (other < started_ms_ ||
          (other == started_ms_ && sample.meta.writer < status_writer_->handle())) {
        duplicate_ = true;
      }
      continue;
    }
    if (s.agent_id() != options_.id) {
      heard_changed_ |= heard_.Status(wire::ParticipantOf(sample.meta.writer), s.state());
    }
    // The furthest state each agent reached in each trial: a status of another
    // trial, arriving late, does not hide that an agent is ready for this one.
    int& reached = reached_[{s.agent_id(), s.trial_id(), s.attempt()}];
    reached = std::max(reached, static_cast<int>(s.state()));
  }
  while (auto lost = status_reader_->TakeWriterLost()) {
    if (lost->kind == dds::WriterLossKind::kUnmatched) {
      heard_changed_ |= heard_.Left(wire::ParticipantOf(lost->writer));
    }
  }
  for (auto& sample : result_reader_->TakeAll()) {
    const msg::TrialResult& r = sample.data;
    if (!wire::Accept(r, log, [&] { return wire::CheckSample(r); },
                      [&] { return ledger_.Admit(r); })) {
      continue;
    }
    finished_[r.trial_id()] = r.attempt();
  }
  for (auto& sample : spec_reader_->TakeAll()) {
    const msg::TrialSpec& spec = sample.data;
    if (!wire::Accept(spec, log, [&] { return wire::CheckSample(spec); },
                      [&] { return ledger_.Admit(spec); })) {
      continue;
    }
    pending_spec_ = spec;
  }
  for (auto& sample : observation_reader_->TakeAll()) {
    const msg::Observation& o = sample.data;
    if (o.recipient() != options_.id) continue;  // another agent's mail.
    if (TestStallDrops(sample.meta.writer, "")) continue;
    if (!wire::Accept(o, log, [&] { return wire::CheckSample(o); },
                      [&]() -> wire::Problem {
                        if (!trial_context_) {
                          return "trial '" + o.trial_id().substr(0, 64) + "' attempt " +
                                 std::to_string(o.attempt()) + ": no trial served yet";
                        }
                        return wire::CheckForTrial(o, *trial_context_, options_.id);
                      },
                      [&] { return ledger_.FromAgent(o.observed_agent(), sample.meta.writer); },
                      [&] { return ledger_.Admit(o); })) {
      continue;
    }
    inbox_.push_back(std::move(sample));
  }
}

bool AgentNode::Stopping() const { return participant_->interrupted() || shutdown_->requested(); }

void AgentNode::CloseDuplicateWindow() {
  window_open_ = false;
  Log("ready on domain " + std::to_string(options_.domain) + " (" + hand_.name() + ", " +
      dds::ToString(options_.transport) + ")");
}

// Waits (for statuses, a signal or the window's end) until the duplicate-id
// window has closed; false if an earlier-started process has this id or the
// agent is stopping.
bool AgentNode::AwaitDuplicateWindow() {
  for (;;) {
    Pump();
    if (duplicate_ || Stopping()) return false;
    if (!window_open_) return true;
    if (Clock::now() >= window_end_) {
      CloseDuplicateWindow();
      return true;
    }
    WaitForNews(*news_, window_end_);
  }
}

void AgentNode::PublishFailure(const std::string& trial_id, std::uint32_t attempt,
                               const std::string& why) {
  Log(why);
  if (AwaitDuplicateWindow()) PublishStatus(msg::AGENT_FAILED, trial_id, attempt, why);
}

// When an idle agent must look again without news: the end of the
// duplicate-id window or of the idle time-out, whichever comes first.
Clock::time_point AgentNode::IdleWakeUp(Clock::time_point idle_since) const {
  Clock::time_point until = window_open_ ? window_end_ : Clock::time_point::max();
  if (options_.idle_timeout_s > 0) {
    until = std::min(until, After(idle_since, options_.idle_timeout_s) + milliseconds(1));
  }
  if (MayRejoin()) until = std::min(until, Clock::now() + dds::kStallCheck);
  return until;
}

// While idle: a stalled handshake with another agent makes the agent rejoin
// (true); else, under DDS Security, a change in whom it hears is published
// (the referee announces a trial once its agents hear each other).
bool AgentNode::TendTeam() {
  const std::vector<std::string> stalled = StalledAgents();
  if (!stalled.empty()) {
    Rejoin(stalled);
    return true;
  }
  if (heard_changed_ && !window_open_ && participant_->secure()) {
    PublishStatus(msg::AGENT_IDLE, "", 0);
  }
  return false;
}

bool AgentNode::Abandoned(const Trial& trial) const {
  if (Stopping()) return true;
  const auto done = finished_.find(trial.spec.id);
  if (done != finished_.end() && done->second == trial.attempt) return true;
  return pending_spec_ &&
         (pending_spec_->trial_id() != trial.spec.id || pending_spec_->attempt() != trial.attempt);
}

const Object& AgentNode::ObjectFor(const TrialSpec& spec, const std::string& checksum) {
  const Object& object = cache_.ObjectOf(spec);
  if (object.checksum() != checksum) {
    throw std::runtime_error(spec.object_path + ": mesh checksum " + object.checksum() +
                             " differs from the trial's " + checksum);
  }
  return object;
}

bool AgentNode::WaitForReadyTeam(const Trial& trial, Clock::time_point deadline) {
  for (;;) {
    Pump();
    bool all = true;
    for (const AgentSpec& a : trial.spec.agents) {
      if (a.id == options_.id) continue;
      const auto it = reached_.find({a.id, trial.spec.id, trial.attempt});
      const bool ready = it != reached_.end() && it->second >= static_cast<int>(msg::AGENT_READY) &&
                         it->second <= static_cast<int>(msg::AGENT_EXECUTED);
      all = all && ready;
    }
    if (all) return true;
    if (Abandoned(trial) || Clock::now() >= deadline) return false;
    WaitForNews(*news_, deadline);
  }
}

bool AgentNode::WaitForObservations(Trial* trial, Clock::time_point deadline) {
  for (;;) {
    Pump();
    // Pump admitted only observations of this trial and attempt, addressed to
    // this agent, of earlier agents, each once (wire_check.h).
    for (const dds::Sample<msg::Observation>& sample : inbox_) {
      try {
        trial->planner->AddObservation(FromObservationMessage(sample.data, trial->spec));
        trial->latencies.push_back(LatencySeconds(sample.meta));
      } catch (const std::exception& e) {
        Log(wire::DroppedLine(dds::kObservationTopic, sample.data.observed_agent(), e.what()));
      }
    }
    inbox_.clear();
    if (trial->planner->MissingObservations().empty()) return true;
    if (Abandoned(*trial) || Clock::now() >= deadline) return false;
    WaitForNews(*news_, deadline);
  }
}

void AgentNode::Serve(const msg::TrialSpec& message) {
  Trial t;
  t.attempt = message.attempt();
  t.start = Clock::now();
  const std::string& trial_id = message.trial_id();
  // A trial of other agents is none of this agent's business, valid or not.
  const auto& slots = message.agents();
  if (std::none_of(slots.begin(), slots.end(),
                   [&](const msg::AgentSlot& s) { return s.agent_id() == options_.id; })) {
    return;
  }
  try {
    t.spec = FromTrialSpecMessage(message, {{options_.id, options_.hand_path}});
  } catch (const std::exception& e) {
    Log(std::string("cannot serve trial: ") + e.what());
    if (AwaitDuplicateWindow()) PublishStatus(msg::AGENT_FAILED, trial_id, t.attempt, e.what());
    return;
  }
  t.index = AgentIndex(t.spec, options_.id);
  served_[trial_id] = t.attempt;
  // From now on observations are admitted for this trial (and attempt) only.
  wire::TrialContext context;
  context.trial_id = trial_id;
  context.attempt = t.attempt;
  for (const AgentSpec& a : t.spec.agents) context.agents.push_back(a.id);
  context.num_hypotheses = static_cast<std::size_t>(t.spec.hypotheses);
  context.contacts_observed = t.spec.observation.model == ObservationModel::kContacts;
  trial_context_ = std::move(context);
  inbox_.clear();
  const msg::AgentSlot& slot = message.agents().at(static_cast<std::size_t>(t.index));
  if (slot.hand_checksum() != hand_.checksum()) {
    return PublishFailure(trial_id, t.attempt,
                          "hand mismatch: trial " + trial_id + " expects " + slot.hand_id() +
                              " (" + slot.hand_checksum() + "), this agent runs " + hand_.name() +
                              " (" + hand_.checksum() + ") from " + options_.hand_path);
  }
  try {
    t.object = &ObjectFor(t.spec, message.object_checksum());
    t.metric = &cache_.Metric(t.spec.metric, t.spec.tasks_path);
  } catch (const std::exception& e) {
    return PublishFailure(trial_id, t.attempt, e.what());
  }
  t.planner = std::make_unique<AgentPlanner>(t.spec, t.index, hand_, *t.object, *t.metric, &pool_);
  // Within the duplicate-id window the agent pre-plans without telling.
  if (!window_open_) PublishStatus(msg::AGENT_PREPLANNING, trial_id, t.attempt);
  Log("trial " + trial_id + ": pre-planning as agent " + std::to_string(t.index + 1) + " of " +
      std::to_string(t.spec.agents.size()));
  const Clock::time_point tp = Clock::now();
  const int read_before = cache_.closed_grasps()->loaded();
  // Every 64 closings the pre-planner reports progress; the agent then reads
  // the readers and stops pre-planning a trial that ended or was superseded
  // (e.g. aborted because another agent vanished), so that it is free for the
  // next. The reports are serialized (one at a time, while this thread waits
  // in the pre-planner), so Pump runs on one thread at a time.
  struct Abandon {};
  const ProgressFn look = [this, &t](int, int) {
    Pump();
    if (Abandoned(t)) throw Abandon{};
  };
  try {
    t.planner->Preplan(look, &cache_);
  } catch (const Abandon&) {
    return Log("trial " + trial_id + " abandoned while pre-planning (ended or superseded)");
  } catch (const std::exception& e) {
    return PublishFailure(trial_id, t.attempt, e.what());
  }
  const double preplan_s = Seconds(Clock::now() - tp);
  if (cache_.closed_grasps()->loaded() > read_before) {
    Log("trial " + trial_id + ": closed grasps read from " + options_.cache_dir);
  }
  if (!AwaitDuplicateWindow()) return;  // a duplicate or a signal: Run decides.
  if (Abandoned(t)) return Log("trial " + trial_id + " abandoned (ended or superseded)");
  if (!hypotheses_writer_->Write(ToHypothesesMessage(trial_id, t.attempt, options_.id,
                                                     t.planner->hypotheses(), preplan_s))) {
    Log("warning: hypotheses not published");
  }
  PublishStatus(msg::AGENT_READY, trial_id, t.attempt);
  const double wait_s = t.spec.timeouts.discovery + t.spec.timeouts.preplan +
                        t.spec.timeouts.turn * static_cast<double>(t.index);
  const bool go_on = t.index == 0 ? WaitForReadyTeam(t, Deadline(wait_s))
                                  : WaitForObservations(&t, Deadline(wait_s));
  if (!go_on) {
    if (Abandoned(t)) return Log("trial " + trial_id + " abandoned (ended or superseded)");
    const std::string why = t.index == 0 ? "timed out waiting for the team to be ready"
                                         : "timed out waiting for observations of earlier agents";
    Log("trial " + trial_id + ": " + why);
    PublishStatus(msg::AGENT_FAILED, trial_id, t.attempt, why);
    return;
  }
  PublishStatus(msg::AGENT_POSTPLANNING, trial_id, t.attempt);
  const Clock::time_point td = Clock::now();
  const PostPlanningDecision d = t.planner->Decide(&cache_);
  const double decide_s = Seconds(Clock::now() - td);
  const Hypothesis& executed = t.planner->hypotheses().items.at(static_cast<std::size_t>(d.index));
  if (!executed_writer_->Write(
          ToExecutedGraspMessage(trial_id, t.attempt, options_.id, d.index, executed, decide_s))) {
    Log("warning: executed grasp not published");
  }
  for (int later = t.index + 1; later < static_cast<int>(t.spec.agents.size()); ++later) {
    const ObservedGrasp seen = ObserveExecutedGrasp(t.spec, *t.object, executed, t.index, later);
    if (!observation_writer_->Write(ToObservationMessage(trial_id, t.attempt, t.spec, seen))) {
      Log("warning: observation not published");
    }
  }
  const HypothesisSet& set = t.planner->hypotheses();
  PublishStatus(msg::AGENT_EXECUTED, trial_id, t.attempt, "",
                ToDecisionReport(d, static_cast<int>(set.items.size()), set.candidates, preplan_s,
                                 decide_s, t.latencies));
  ++trials_served_;
  Log("trial " + trial_id + ": executed hypothesis " + std::to_string(d.index) + " (" +
      ToString(t.spec.method) + ", score " + std::to_string(d.score) + ")");
}

int AgentNode::Run() {
  auto refuse = [&] {
    spdlog::error("--id: another agent process with id '{}' is running on domain {}", options_.id,
                  options_.domain);
    PublishStatus(msg::AGENT_SHUTDOWN, "", 0, "duplicate id");
    return kAgentBadInput;
  };
  // STARTING opens the duplicate-id window (it tells the referee the agent is here).
  PublishStatus(msg::AGENT_STARTING, "", 0);
  window_end_ = Clock::now() + kDuplicateWindow;
  Clock::time_point idle_since = Clock::now();
  int code = kAgentOk;
  while (!Stopping()) {
    if (options_.max_trials > 0 && trials_served_ >= options_.max_trials) break;
    Pump();
    if (duplicate_) return refuse();
    if (window_open_ && Clock::now() >= window_end_) {
      CloseDuplicateWindow();
      PublishStatus(msg::AGENT_IDLE, "", 0);
    }
    if (pending_spec_) {
      const msg::TrialSpec spec = *pending_spec_;
      pending_spec_.reset();
      const auto served = served_.find(spec.trial_id());
      const auto done = finished_.find(spec.trial_id());
      const bool served_before = (served != served_.end() && served->second == spec.attempt()) ||
                                 (done != finished_.end() && done->second == spec.attempt());
      if (!served_before) {
        Serve(spec);
        if (duplicate_) return refuse();
        if (!pending_spec_ && !window_open_) PublishStatus(msg::AGENT_IDLE, "", 0);
      }
      idle_since = Clock::now();
      continue;
    }
    if (TendTeam()) continue;
    if (options_.idle_timeout_s > 0 && Seconds(Clock::now() - idle_since) > options_.idle_timeout_s) {
      Log("no trial announced for " + std::to_string(options_.idle_timeout_s) + " s: leaving");
      code = kAgentIdleTimeout;
      break;
    }
    WaitForNews(*news_, IdleWakeUp(idle_since));
  }
  PublishStatus(msg::AGENT_SHUTDOWN, "", 0);
  // Let readers acknowledge what this agent published before its entities go,
  // within one budget for all writers.
  const Clock::time_point until = Clock::now() + kShutdownAckBudget;
  auto left = [&] {
    return std::max(milliseconds(0),
                    std::chrono::duration_cast<milliseconds>(until - Clock::now()));
  };
  const bool acknowledged = executed_writer_->WaitForAcknowledgments(left()) &&
                            observation_writer_->WaitForAcknowledgments(left()) &&
                            hypotheses_writer_->WaitForAcknowledgments(left()) &&
                            status_writer_->WaitForAcknowledgments(left());
  if (!acknowledged) Log("some samples were not acknowledged before exit");
  Log("shut down after " + std::to_string(trials_served_) + " trial(s)");
  return code;
}

}  // namespace cograsp
