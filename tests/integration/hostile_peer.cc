// A hostile participant for tests/integration/test_hostile_input: joins the
// domain as a plain Fast DDS participant (no security), watches the trial
// named on its command line and publishes every kind of sample the agent and
// the referee must drop (common/protocol wire_check.h):
//   hostile_peer DOMAIN TRIAL_ID
//   hostile_peer DOMAIN --malformed
// Each injection prints one line "sent KIND" on stdout. It runs until
// SIGINT/SIGTERM or SIGKILL (the test ends it).
//
// --malformed: payloads that are not valid CDR of their type, on every topic,
// four times a second while it runs (so they reach the nodes in every phase of
// a trial): a boolean byte other than 0 or 1 (on the topics whose type has a
// boolean), an encapsulation kind that does not exist, and a payload cut in
// half. The nodes' readers must drop them at deserialisation
// (GuardedPubSubType) and go on. It prints "malformed TOPIC: matched by N
// readers" when that number changes, and "malformed TOPIC: acknowledged by N
// readers" when N readers, more than ever before, have acknowledged (at the
// RTPS level, before deserialisation) every sample sent on TOPIC so far.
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
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "cograsp/dds/cdr.h"
#include "cograsp/dds/endpoint.h"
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

// How a payload is spoiled after it was serialised.
enum class Spoil { kBadBoolean, kBadEncapsulation, kCutInHalf };

const char* SpoilName(Spoil spoil) {
  switch (spoil) {
    case Spoil::kBadBoolean:
      return "bad-boolean";
    case Spoil::kBadEncapsulation:
      return "bad-encapsulation";
    case Spoil::kCutInHalf:
      return "cut-in-half";
  }
  return "?";
}

// The generated PubSubType of a message, whose serialize then spoils the
// payload as set by next(). DataWriter::write serialises in the caller's
// thread, so setting next() before each write picks that sample's fault.
template <class Generated>
class SpoilingPubSubType : public Generated {
 public:
  // `boolean_offset`: the payload byte of one boolean field (none: -1).
  explicit SpoilingPubSubType(long boolean_offset) : boolean_offset_(boolean_offset) {}
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    if (!Generated::serialize(data, payload)) return false;
    switch (next_.load()) {
      case Spoil::kBadBoolean:
        if (boolean_offset_ < 0 || static_cast<std::uint32_t>(boolean_offset_) >= payload->length) {
          return false;
        }
        payload->data[boolean_offset_] = 2;  // fastcdr accepts 0 and 1 only
        break;
      case Spoil::kBadEncapsulation:
        payload->data[1] = 0x7f;  // the representation: CDR_BE 0x00, CDR_LE 0x01
        break;
      case Spoil::kCutInHalf:
        payload->length /= 2;
        break;
    }
    return true;
  }
  std::atomic<Spoil>& next() { return next_; }

 private:
  long boolean_offset_;
  std::atomic<Spoil> next_{Spoil::kCutInHalf};
};

// The offset of the one payload byte in which `with_true` and `with_false`
// (the same sample but for one boolean field) differ.
template <class T>
long BooleanOffset(const T& with_true, const T& with_false) {
  const std::vector<std::uint8_t> a = dds::ToCdr(with_true), b = dds::ToCdr(with_false);
  if (a.size() != b.size()) throw std::logic_error("boolean offset: sizes differ");
  long offset = -1;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k] == b[k]) continue;
    if (offset >= 0 || a[k] != 1 || b[k] != 0)
      throw std::logic_error("boolean offset: not one byte");
    offset = static_cast<long>(k);
  }
  if (offset < 0) throw std::logic_error("boolean offset: no difference");
  return offset;
}

// One topic's spoiling writer and the sample it sends.
class SpoilingTopic {
 public:
  template <class T>
  static std::unique_ptr<SpoilingTopic> Make(dds::Participant& participant, const T& sample,
                                             long boolean_offset, const dds::TopicQos& qos) {
    using Type = SpoilingPubSubType<typename dds::MessageTraits<T>::PubSubType>;
    auto* type = new Type(boolean_offset);  // owned by the TypeSupport
    auto topic = std::unique_ptr<SpoilingTopic>(new SpoilingTopic());
    topic->name_ = dds::MessageTraits<T>::kTopic;
    topic->sample_ = std::make_shared<T>(sample);
    topic->next_ = &type->next();
    topic->spoils_ = {Spoil::kBadEncapsulation, Spoil::kCutInHalf};
    if (boolean_offset >= 0) topic->spoils_.insert(topic->spoils_.begin(), Spoil::kBadBoolean);
    topic->writer_ = std::make_unique<dds::internal::WriterEndpoint>(
        participant.core(), topic->name_, eprosima::fastdds::dds::TypeSupport(type), qos);
    return topic;
  }

  // Sends one sample spoiled in each way; prints the first failure of a kind.
  void SendRound() {
    for (Spoil spoil : spoils_) {
      next_->store(spoil);
      if (!writer_->Write(sample_.get()) && failed_.insert(spoil).second) {
        std::cout << "could not send malformed " << name_ << " " << SpoilName(spoil) << std::endl;
      }
    }
  }

  // Prints the number of matched readers when it changes, and the largest
  // number of readers that acknowledged everything sent so far when it grows.
  void Report() {
    const std::size_t readers = writer_->matched_readers();
    if (readers != matched_) {
      matched_ = readers;
      std::cout << "malformed " << name_ << ": matched by " << readers << " readers" << std::endl;
    }
    if (readers <= acknowledged_ ||
        !writer_->WaitForAcknowledgments(std::chrono::milliseconds(50))) {
      return;
    }
    acknowledged_ = readers;
    std::cout << "malformed " << name_ << ": acknowledged by " << readers << " readers"
              << std::endl;
  }

  const std::vector<Spoil>& spoils() const { return spoils_; }
  const std::string& name() const { return name_; }

 private:
  SpoilingTopic() = default;
  std::string name_;
  std::shared_ptr<void> sample_;
  std::atomic<Spoil>* next_ = nullptr;
  std::vector<Spoil> spoils_;
  std::set<Spoil> failed_;
  std::size_t matched_ = 0, acknowledged_ = 0;
  std::unique_ptr<dds::internal::WriterEndpoint> writer_;
};

// Publishes malformed payloads on every topic until shut down (--malformed).
class MalformedPeer {
 public:
  explicit MalformedPeer(int domain)
      : participant_(dds::ParticipantOptions{domain, dds::Transport::kDefault, "malformed-peer"}) {
    // Keep-last 1: a reader that joins late gets the last malformed sample of
    // each instance, not every one sent so far.
    const auto keep_last = [](dds::TopicQos qos) {
      qos.history_depth = 1;
      qos.reader_history_depth = -1;
      return qos;
    };
    msg::TrialSpec spec;
    spec.trial_id("malformed");
    msg::TrialSpec spec_true = spec;
    spec_true.prune(true);
    topics_.push_back(SpoilingTopic::Make(participant_, spec, BooleanOffset(spec_true, spec),
                                          keep_last(dds::TrialSpecQos())));
    msg::AgentStatus status;
    status.agent_id("a1");
    status.trial_id("malformed");
    msg::AgentStatus status_true = status;
    status_true.report().exact(true);
    topics_.push_back(SpoilingTopic::Make(participant_, status, BooleanOffset(status_true, status),
                                          keep_last(dds::StatusQos())));
    msg::Observation observation;
    observation.trial_id("malformed");
    observation.observed_agent("a1");
    observation.recipient("a2");
    observation.pose_op(UnitPose());
    msg::Observation observation_true = observation;
    observation_true.has_contacts(true);
    topics_.push_back(SpoilingTopic::Make(participant_, observation,
                                          BooleanOffset(observation_true, observation),
                                          keep_last(dds::ReliableQos())));
    msg::TrialResult result;
    result.trial_id("malformed");
    msg::TrialResult result_true = result;
    result_true.go_is_bound(true);
    topics_.push_back(SpoilingTopic::Make(participant_, result, BooleanOffset(result_true, result),
                                          keep_last(dds::ResultQos())));
    msg::Hypotheses hypotheses;
    hypotheses.trial_id("malformed");
    hypotheses.agent_id("a1");
    msg::Hypothesis one;
    one.pose_op(UnitPose());
    one.joints(std::vector<double>(4, 0.5));
    hypotheses.hypotheses().push_back(one);
    topics_.push_back(
        SpoilingTopic::Make(participant_, hypotheses, -1, keep_last(dds::ReliableQos())));
    msg::ExecutedGrasp executed;
    executed.trial_id("malformed");
    executed.agent_id("a1");
    executed.pose_op(UnitPose());
    executed.contacts().push_back(UnitContact());
    topics_.push_back(
        SpoilingTopic::Make(participant_, executed, -1, keep_last(dds::ReliableQos())));
  }

  void Run(const dds::ShutdownSignal& shutdown) {
    for (const auto& topic : topics_) {
      std::cout << "malformed " << topic->name() << ":";
      for (Spoil spoil : topic->spoils()) std::cout << " " << SpoilName(spoil);
      std::cout << std::endl;
    }
    std::cout << "ready" << std::endl;
    // At most 4 rounds a second for at most 20 minutes.
    for (int round = 0; round < 4 * 60 * 20 && !shutdown.requested(); ++round) {
      for (const auto& topic : topics_) topic->SendRound();
      for (const auto& topic : topics_) topic->Report();
      std::this_thread::sleep_for(250ms);
    }
  }

 private:
  dds::Participant participant_;
  std::vector<std::unique_ptr<SpoilingTopic>> topics_;
};

}  // namespace
}  // namespace cograsp

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: hostile_peer DOMAIN TRIAL_ID | hostile_peer DOMAIN --malformed\n";
    return 2;
  }
  cograsp::dds::ShutdownSignal shutdown;
  if (std::string(argv[2]) == "--malformed") {
    cograsp::MalformedPeer peer(std::atoi(argv[1]));
    peer.Run(shutdown);
  } else {
    cograsp::HostilePeer peer(std::atoi(argv[1]), argv[2]);
    peer.Run(shutdown);
  }
  cograsp::dds::ExitProcess(0);
}
