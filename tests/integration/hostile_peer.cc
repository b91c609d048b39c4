// A hostile participant for tests/integration/test_hostile_input: joins the
// domain as a plain Fast DDS participant (no security), watches the trial
// named on its command line and publishes every kind of sample the agent and
// the referee must drop (common/protocol wire_check.h):
//   hostile_peer DOMAIN TRIAL_ID
// Each injection prints one line "sent KIND" on stdout. It runs until
// SIGINT/SIGTERM or SIGKILL (the test ends it).
//
// When it sends what:
// - on the trial's spec: specs, hypotheses, executed grasps, statuses and a
//   result the referee and agents must refuse whatever their state;
// - on an agent's first PREPLANNING or READY status of the trial (so that
//   agent serves the trial): observations addressed to it;
// - on real samples of the trial (copies): a second spec, a second
//   Hypotheses and ExecutedGrasp and Observation for a key already sent, each
//   altered so that it would change the result if it were taken, and a status
//   that goes back (PREPLANNING after READY).
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <optional>
#include <cmath>
#include <iostream>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "cograsp/dds/participant.h"
#include "cograsp/dds/qos.h"
#include "cograsp/dds/reader.h"
#include "cograsp/dds/shutdown.h"
#include "cograsp/dds/waitset.h"
#include "cograsp/dds/writer.h"

namespace cograsp {
namespace {

using namespace std::chrono_literals;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

msg::Pose UnitPose() {
  msg::Pose p;
  p.position({0.0, 0.2, 0.0});
  p.orientation({1.0, 0.0, 0.0, 0.0});
  return p;
}

msg::Contact UnitContact() {
  msg::Contact c;
  c.position({0.0, 0.05, 0.0});
  c.normal({0.0, -1.0, 0.0});
  c.link("hostile");
  return c;
}

class HostilePeer {
 public:
  HostilePeer(int domain, std::string trial_id)
      : trial_id_(std::move(trial_id)),
        participant_(dds::ParticipantOptions{domain, dds::Transport::kDefault, "hostile-peer"}),
        // Keep-all, unlike the referee's keep-last 1: a reader that matches
        // this writer late still receives every hostile spec, not the last.
        spec_writer_(participant_, dds::ResultQos()),
        status_writer_(participant_, dds::StatusQos()),
        hypotheses_writer_(participant_, dds::ReliableQos()),
        executed_writer_(participant_, dds::ReliableQos()),
        observation_writer_(participant_, dds::ReliableQos()),
        result_writer_(participant_, dds::ResultQos()),
        specs_(participant_, dds::TrialSpecQos()),
        statuses_(participant_, dds::StatusQos()),
        hypotheses_(participant_, dds::ReliableQos()),
        executed_(participant_, dds::ReliableQos()),
        observations_(participant_, dds::ReliableQos()),
        news_(participant_, specs_, statuses_, hypotheses_, executed_, observations_) {
    for (const dds::WriterHandle& w :
         {spec_writer_.handle(), status_writer_.handle(), hypotheses_writer_.handle(),
          executed_writer_.handle(), observation_writer_.handle(), result_writer_.handle()}) {
      own_.insert(w);
    }
  }

  void Run(const dds::ShutdownSignal& shutdown) {
    std::cout << "ready" << std::endl;
    while (!shutdown.requested()) {
      for (auto& s : specs_.TakeAll()) {
        if (!own_.count(s.meta.writer)) OnSpec(s.data);
      }
      for (auto& s : statuses_.TakeAll()) {
        if (!own_.count(s.meta.writer)) OnStatus(s.data);
      }
      for (auto& s : hypotheses_.TakeAll()) {
        if (!own_.count(s.meta.writer)) OnHypotheses(s.data);
      }
      for (auto& s : executed_.TakeAll()) {
        if (!own_.count(s.meta.writer)) OnExecuted(s.data);
      }
      for (auto& s : observations_.TakeAll()) {
        if (!own_.count(s.meta.writer)) OnObservation(s.data);
      }
      news_.Wait(200ms);
    }
  }

 private:
  bool Ours(const std::string& trial_id, std::uint32_t attempt) const {
    return spec_ && trial_id == trial_id_ && attempt == spec_->attempt();
  }

  template <class T>
  void Send(dds::Writer<T>& writer, const T& sample, const std::string& kind) {
    if (!writer.Write(sample)) {
      std::cout << "could not send " << kind << std::endl;
      return;
    }
    std::cout << "sent " << kind << std::endl;
  }

  msg::AgentStatus StatusOf(const std::string& agent) const {
    msg::AgentStatus s;
    s.agent_id(agent);
    s.hand_id("barrett_bh8_280");
    s.hand_checksum("hostile");
    s.state(msg::AGENT_READY);
    s.trial_id(trial_id_);
    s.attempt(spec_->attempt());
    return s;
  }

  msg::Hypotheses HypothesesOf(const std::string& trial, const std::string& agent,
                               std::size_t count) const {
    msg::Hypotheses h;
    h.trial_id(trial);
    h.attempt(spec_->attempt());
    h.agent_id(agent);
    h.hand_id("barrett_bh8_280");
    for (std::size_t k = 0; k < count; ++k) {
      msg::Hypothesis one;
      one.pose_op(UnitPose());
      one.joints({0.1, 0.1, 0.1, 0.1});
      h.hypotheses().push_back(one);
    }
    return h;
  }

  msg::ExecutedGrasp ExecutedOf(const std::string& trial, const std::string& agent) const {
    msg::ExecutedGrasp e;
    e.trial_id(trial);
    e.attempt(spec_->attempt());
    e.agent_id(agent);
    e.hypothesis_index(0);
    e.pose_op(UnitPose());
    e.joints({0.1, 0.1, 0.1, 0.1});
    e.contacts({UnitContact()});
    return e;
  }

  msg::Observation ObservationOf(const std::string& trial, const std::string& observed,
                                 const std::string& recipient) const {
    msg::Observation o;
    o.trial_id(trial);
    o.attempt(spec_->attempt());
    o.observed_agent(observed);
    o.recipient(recipient);
    o.pose_op(UnitPose());
    o.has_contacts(false);
    return o;
  }

  // Samples no node may take, whatever its state (the trial's first agent
  // is a1, the last a2; the trial's N is the spec's).
  void OnSpec(const msg::TrialSpec& spec) {
    if (spec.trial_id() != trial_id_ || spec_) return;
    spec_ = spec;
    const std::size_t n = spec.num_hypotheses();
    const std::string first = spec.agents().at(0).agent_id();
    const std::string last = spec.agents().back().agent_id();

    msg::TrialSpec s = spec;
    s.attempt(spec.attempt() + 1);
    s.p_success(kNaN);
    Send(spec_writer_, s, "spec-nan");
    s = spec;
    s.attempt(spec.attempt() + 2);
    s.agents().resize(33, spec.agents()[0]);
    Send(spec_writer_, s, "spec-too-many-agents");
    s = spec;
    s.attempt(spec.attempt() + 3);
    s.pose_wo().orientation({2.0, 0.0, 0.0, 0.0});
    Send(spec_writer_, s, "spec-non-unit-quaternion");

    msg::Hypotheses h = HypothesesOf(trial_id_, last, 2);
    h.hypotheses()[0].pose_op().position()[0] = kNaN;
    Send(hypotheses_writer_, h, "hypotheses-nan");
    h = HypothesesOf(trial_id_, last, 2);
    h.hypotheses()[0].pose_op().orientation({2.0, 0.0, 0.0, 0.0});
    Send(hypotheses_writer_, h, "hypotheses-non-unit-quaternion");
    Send(hypotheses_writer_, HypothesesOf(trial_id_, last, n + 1), "hypotheses-over-n");
    Send(hypotheses_writer_, HypothesesOf("ghost", last, 2), "hypotheses-unknown-trial");
    Send(hypotheses_writer_, HypothesesOf(trial_id_, "a9", 2), "hypotheses-unknown-agent");

    msg::ExecutedGrasp e = ExecutedOf(trial_id_, first);
    e.joints()[0] = kInf;
    Send(executed_writer_, e, "executed-infinite");
    e = ExecutedOf(trial_id_, first);
    e.pose_op().orientation({0.5, 0.0, 0.0, 0.0});
    Send(executed_writer_, e, "executed-non-unit-quaternion");
    e = ExecutedOf(trial_id_, first);
    e.contacts().resize(1025, UnitContact());
    Send(executed_writer_, e, "executed-too-many-contacts");
    Send(executed_writer_, ExecutedOf("ghost", first), "executed-unknown-trial");
    Send(executed_writer_, ExecutedOf(trial_id_, "a9"), "executed-unknown-agent");

    msg::AgentStatus st = StatusOf(last);
    st.report().score(kNaN);
    Send(status_writer_, st, "status-nan");
    st = StatusOf(last);
    st.state(static_cast<msg::AgentState>(99));
    Send(status_writer_, st, "status-bad-state");
    Send(status_writer_, StatusOf("../../x"), "status-bad-id");

    msg::TrialResult r;
    r.trial_id(trial_id_);
    r.attempt(spec.attempt());
    r.status("ok");
    r.quality_ts(kNaN);
    Send(result_writer_, r, "result-nan");
  }

  // Observations addressed to @p agent, once it serves the trial.
  void InjectObservations(const std::string& agent) {
    const auto& agents = spec_->agents();
    const std::string first = agents.at(0).agent_id();
    if (agent == first) {
      // Of a later agent: out of turn order.
      Send(observation_writer_, ObservationOf(trial_id_, agents.at(1).agent_id(), agent),
           "observation-out-of-order");
      return;
    }
    msg::Observation o = ObservationOf(trial_id_, first, agent);
    o.pose_op().position()[1] = kNaN;
    Send(observation_writer_, o, "observation-nan");
    o = ObservationOf(trial_id_, first, agent);
    o.pose_op().orientation({1.0, 1.0, 0.0, 0.0});
    Send(observation_writer_, o, "observation-non-unit-quaternion");
    o = ObservationOf(trial_id_, first, agent);
    o.has_contacts(true);
    o.contacts().resize(1025, UnitContact());
    Send(observation_writer_, o, "observation-too-many-contacts");
    o = ObservationOf(trial_id_, first, agent);
    o.has_contacts(true);
    o.contacts({UnitContact()});
    Send(observation_writer_, o, "observation-contacts-in-a-pose-trial");
    Send(observation_writer_, ObservationOf("ghost", first, agent), "observation-unknown-trial");
    Send(observation_writer_, ObservationOf(trial_id_, "a9", agent), "observation-unknown-agent");
  }

  void OnStatus(const msg::AgentStatus& s) {
    if (!Ours(s.trial_id(), s.attempt())) return;
    if ((s.state() == msg::AGENT_PREPLANNING || s.state() == msg::AGENT_READY) &&
        observed_.insert(s.agent_id()).second) {
      InjectObservations(s.agent_id());
    }
    if (s.state() == msg::AGENT_READY && regressed_.insert(s.agent_id()).second) {
      msg::AgentStatus back = s;
      back.state(msg::AGENT_PREPLANNING);
      Send(status_writer_, back, "status-out-of-order-" + s.agent_id());
    }
  }

  void OnHypotheses(const msg::Hypotheses& h) {
    if (!Ours(h.trial_id(), h.attempt()) || !copied_.insert("h" + h.agent_id()).second) return;
    // The same key, other content: the set reversed.
    msg::Hypotheses copy = h;
    std::reverse(copy.hypotheses().begin(), copy.hypotheses().end());
    Send(hypotheses_writer_, copy, "hypotheses-duplicate-" + h.agent_id());
    if (!copied_.insert("spec").second) return;
    Send(spec_writer_, *spec_, "spec-duplicate");
  }

  void OnExecuted(const msg::ExecutedGrasp& e) {
    if (!Ours(e.trial_id(), e.attempt()) || !copied_.insert("e" + e.agent_id()).second) return;
    msg::ExecutedGrasp copy = e;
    copy.hypothesis_index(e.hypothesis_index() == 0 ? 1 : 0);
    Send(executed_writer_, copy, "executed-duplicate-" + e.agent_id());
  }

  void OnObservation(const msg::Observation& o) {
    if (!Ours(o.trial_id(), o.attempt())) return;
    if (!copied_.insert("o" + o.observed_agent() + ">" + o.recipient()).second) return;
    msg::Observation copy = o;
    copy.pose_op().position()[0] += 0.02;
    Send(observation_writer_, copy, "observation-duplicate-" + o.recipient());
  }

  std::string trial_id_;
  dds::Participant participant_;
  dds::Writer<msg::TrialSpec> spec_writer_;
  dds::Writer<msg::AgentStatus> status_writer_;
  dds::Writer<msg::Hypotheses> hypotheses_writer_;
  dds::Writer<msg::ExecutedGrasp> executed_writer_;
  dds::Writer<msg::Observation> observation_writer_;
  dds::Writer<msg::TrialResult> result_writer_;
  dds::Reader<msg::TrialSpec> specs_;
  dds::Reader<msg::AgentStatus> statuses_;
  dds::Reader<msg::Hypotheses> hypotheses_;
  dds::Reader<msg::ExecutedGrasp> executed_;
  dds::Reader<msg::Observation> observations_;
  dds::WaitSet news_;  // after the readers: destroyed before them
  std::set<dds::WriterHandle> own_;
  std::optional<msg::TrialSpec> spec_;
  std::set<std::string> observed_, regressed_, copied_;
};

}  // namespace
}  // namespace cograsp

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: hostile_peer DOMAIN TRIAL_ID\n";
    return 2;
  }
  cograsp::dds::ShutdownSignal shutdown;
  {
    cograsp::HostilePeer peer(std::atoi(argv[1]), argv[2]);
    peer.Run(shutdown);
  }
  cograsp::dds::ExitProcess(0);
}
