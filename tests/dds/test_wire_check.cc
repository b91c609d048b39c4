// What the agent and referee accept from the wire (common/protocol
// wire_check.h), table-driven: one valid sample of each type, then one case
// per kind of hostile change, each with the reason it must be refused for
// (or none: the change is acceptable, e.g. within the tolerance).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "cograsp/protocol/wire_check.h"

namespace cograsp {
namespace {

using wire::Problem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// One hostile change of a valid sample and the words its reason must contain
// ("" when the changed sample is still acceptable).
template <class T>
struct Case {
  const char* name;
  std::function<void(T&)> change;
  const char* reason;
};

template <class T, class Check>
void ExpectTable(const T& valid, const std::vector<Case<T>>& cases, const Check& check) {
  ASSERT_EQ(check(valid), std::nullopt) << "the valid sample must pass: " << *check(valid);
  for (const Case<T>& c : cases) {
    T sample = valid;
    c.change(sample);
    const Problem problem = check(sample);
    if (std::string(c.reason).empty()) {
      EXPECT_EQ(problem, std::nullopt) << c.name << ": " << problem.value_or("");
    } else {
      ASSERT_TRUE(problem.has_value()) << c.name << ": accepted";
      EXPECT_NE(problem->find(c.reason), std::string::npos)
          << c.name << ": reason '" << *problem << "' lacks '" << c.reason << "'";
    }
  }
}

// A quaternion of norm @p norm (about the z axis by 0.3 rad).
std::array<double, 4> QuaternionOfNorm(double norm) {
  return {norm * std::cos(0.15), 0.0, 0.0, norm * std::sin(0.15)};
}

msg::Pose UnitPose() {
  msg::Pose p;
  p.position({0.1, -0.2, 0.3});
  p.orientation(QuaternionOfNorm(1.0));
  return p;
}

msg::Contact UnitContact() {
  msg::Contact c;
  c.position({0.01, 0.02, 0.03});
  c.normal({0.0, 0.6, -0.8});
  c.link("f1_distal");
  return c;
}

msg::TrialSpec ValidSpec() {
  msg::TrialSpec m;
  m.trial_id("box-T3");
  m.attempt(7);
  m.object_id("box");
  m.object_checksum("0123456789abcdef");
  m.object_path("config/objects/box.yaml");
  m.pose_wo(UnitPose());
  m.metric("T3");
  m.tasks_path("config/tasks.yaml");
  m.tasks_checksum("fedcba9876543210");
  m.method("DE");
  m.p_success(0.5);
  for (const char* id : {"a1", "a2"}) {
    msg::AgentSlot s;
    s.agent_id(id);
    s.hand_id("barrett_bh8_280");
    s.hand_checksum("abc");
    m.agents().push_back(s);
  }
  msg::ObservationModel o;
  o.kind("pose");
  o.sigma_position_m(0.005);
  o.sigma_rotation_deg(2.0);
  m.observation(o);
  m.num_hypotheses(12);
  msg::PreplannerParams p;
  p.kind("trajectory");
  p.rings(2);
  p.samples_per_ring(6);
  p.rolls(2);
  p.density(1.0);
  p.standoffs_m({0.0, 0.01});
  m.preplanner(p);
  m.monte_carlo_samples(8);
  msg::TrialTimeouts t;
  t.discovery_s(15);
  t.preplan_s(60);
  t.turn_s(30);
  m.timeouts(t);
  return m;
}

msg::AgentStatus ValidStatus() {
  msg::AgentStatus m;
  m.agent_id("a2");
  m.hand_id("barrett_bh8_280");
  m.hand_checksum("abc");
  m.state(msg::AGENT_READY);
  m.trial_id("box-T3");
  m.attempt(7);
  m.started_ms(1000);
  m.report().score(0.25);
  m.report().preplan_s(0.5);
  m.message("");
  return m;
}

msg::Hypotheses ValidHypotheses() {
  msg::Hypotheses m;
  m.trial_id("box-T3");
  m.attempt(7);
  m.agent_id("a2");
  m.hand_id("barrett_bh8_280");
  for (int k = 0; k < 3; ++k) {
    msg::Hypothesis h;
    h.pose_op(UnitPose());
    h.joints({0.1, 0.2, 0.3, 0.4});
    h.quality_nts(0.01);
    h.quality_ts(0.02);
    m.hypotheses().push_back(h);
  }
  m.preplan_s(0.3);
  return m;
}

msg::ExecutedGrasp ValidExecuted() {
  msg::ExecutedGrasp m;
  m.trial_id("box-T3");
  m.attempt(7);
  m.agent_id("a1");
  m.hypothesis_index(2);
  m.pose_op(UnitPose());
  m.joints({0.1, 0.2, 0.3, 0.4});
  m.contacts({UnitContact(), UnitContact()});
  m.postplan_s(0.01);
  return m;
}

msg::Observation ValidObservation() {
  msg::Observation m;
  m.trial_id("box-T3");
  m.attempt(7);
  m.observed_agent("a1");
  m.recipient("a2");
  m.pose_op(UnitPose());
  m.has_contacts(false);
  return m;
}

msg::TrialResult ValidResult() {
  msg::TrialResult m;
  m.trial_id("box-T3");
  m.attempt(7);
  m.status("ok");
  m.agent_ids({"a1", "a2"});
  m.choices({1, 2});
  m.go_choices({1, 2});
  m.quality_ts(0.2);
  m.go_quality_ts(0.3);
  m.percent_from_go(33.3);
  msg::AgentTiming t;
  t.agent_id("a1");
  m.timings({t});
  return m;
}

wire::TrialContext Context() {
  wire::TrialContext c;
  c.trial_id = "box-T3";
  c.attempt = 7;
  c.agents = {"a1", "a2", "a3"};
  c.joints = {4, 4, 4};
  c.num_hypotheses = 12;
  return c;
}

const auto kCheckSpec = [](const msg::TrialSpec& m) { return wire::CheckSample(m); };
const auto kCheckStatus = [](const msg::AgentStatus& m) { return wire::CheckSample(m); };
const auto kCheckHypotheses = [](const msg::Hypotheses& m) { return wire::CheckSample(m); };
const auto kCheckExecuted = [](const msg::ExecutedGrasp& m) { return wire::CheckSample(m); };
const auto kCheckObservation = [](const msg::Observation& m) { return wire::CheckSample(m); };
const auto kCheckResult = [](const msg::TrialResult& m) { return wire::CheckSample(m); };

// Non-finite numbers, by field and kind.
TEST(WireCheck, NonFiniteNumbersAreRefusedNamingTheField) {
  ExpectTable<msg::TrialSpec>(
      ValidSpec(),
      {
          {"NaN p_success", [](auto& m) { m.p_success(kNaN); }, "p_success: NaN"},
          {"inf density", [](auto& m) { m.preplanner().density(kInf); }, "preplanner.density: infinite"},
          {"-inf stand-off", [](auto& m) { m.preplanner().standoffs_m()[1] = -kInf; },
           "preplanner.standoffs_m[1]: infinite"},
          {"NaN sigma", [](auto& m) { m.observation().sigma_position_m(kNaN); },
           "observation.sigma_position_m: NaN"},
          {"NaN time-out", [](auto& m) { m.timeouts().turn_s(kNaN); }, "timeouts.turn_s: NaN"},
          {"NaN object position", [](auto& m) { m.pose_wo().position()[2] = kNaN; },
           "pose_wo.position[2]: NaN"},
          {"NaN placement range", [](auto& m) { m.placement_offset_m(kNaN); },
           "placement_offset_m: NaN"},
      },
      kCheckSpec);
  ExpectTable<msg::AgentStatus>(
      ValidStatus(),
      {
          {"NaN score", [](auto& m) { m.report().score(kNaN); }, "report.score: NaN"},
          {"inf decide time", [](auto& m) { m.report().decide_s(kInf); }, "report.decide_s: infinite"},
          {"NaN latency", [](auto& m) { m.report().observation_latency_s(kNaN); },
           "report.observation_latency_s: NaN"},
      },
      kCheckStatus);
  ExpectTable<msg::Hypotheses>(
      ValidHypotheses(),
      {
          {"NaN position", [](auto& m) { m.hypotheses()[1].pose_op().position()[0] = kNaN; },
           "hypotheses[1].pose_op.position[0]: NaN"},
          {"NaN quaternion", [](auto& m) { m.hypotheses()[0].pose_op().orientation()[0] = kNaN; },
           "hypotheses[0].pose_op.orientation[0]: NaN"},
          {"inf joint", [](auto& m) { m.hypotheses()[2].joints()[3] = kInf; },
           "hypotheses[2].joints[3]: infinite"},
          {"NaN quality", [](auto& m) { m.hypotheses()[0].quality_ts(kNaN); },
           "hypotheses[0].quality_ts: NaN"},
          {"NaN pre-planning time", [](auto& m) { m.preplan_s(kNaN); }, "preplan_s: NaN"},
      },
      kCheckHypotheses);
  ExpectTable<msg::ExecutedGrasp>(
      ValidExecuted(),
      {
          {"NaN pose", [](auto& m) { m.pose_op().position()[1] = kNaN; }, "pose_op.position[1]: NaN"},
          {"inf joint", [](auto& m) { m.joints()[0] = -kInf; }, "joints[0]: infinite"},
          {"NaN contact", [](auto& m) { m.contacts()[1].position()[2] = kNaN; },
           "contacts[1].position[2]: NaN"},
          {"NaN normal", [](auto& m) { m.contacts()[0].normal()[0] = kNaN; },
           "contacts[0].normal[0]: NaN"},
          {"inf time", [](auto& m) { m.postplan_s(kInf); }, "postplan_s: infinite"},
      },
      kCheckExecuted);
  ExpectTable<msg::Observation>(
      ValidObservation(),
      {
          {"NaN position", [](auto& m) { m.pose_op().position()[0] = kNaN; }, "pose_op.position[0]: NaN"},
          {"inf quaternion", [](auto& m) { m.pose_op().orientation()[3] = kInf; },
           "pose_op.orientation[3]: infinite"},
          {"NaN contact", [](auto& m) {
             m.has_contacts(true);
             m.contacts({UnitContact()});
             m.contacts()[0].position()[0] = kNaN;
           },
           "contacts[0].position[0]: NaN"},
      },
      kCheckObservation);
  ExpectTable<msg::TrialResult>(
      ValidResult(),
      {
          {"NaN quality", [](auto& m) { m.quality_ts(kNaN); }, "quality_ts: NaN"},
          {"inf GO", [](auto& m) { m.go_quality_nts(kInf); }, "go_quality_nts: infinite"},
          {"NaN percent", [](auto& m) { m.percent_from_go(kNaN); }, "percent_from_go: NaN"},
          {"NaN timing", [](auto& m) { m.timings()[0].preplan_s(kNaN); }, "timings[0].preplan_s: NaN"},
      },
      kCheckResult);
}

// Quaternions: unit within kUnitQuaternionTolerance (1e-6 on the norm).
TEST(WireCheck, QuaternionsMustBeOfUnitLengthWithinTheTolerance) {
  const double tol = wire::kUnitQuaternionTolerance;
  ASSERT_EQ(tol, 1e-6);
  const auto orientation = [](double norm) {
    return [norm](msg::Observation& m) { m.pose_op().orientation(QuaternionOfNorm(norm)); };
  };
  ExpectTable<msg::Observation>(ValidObservation(),
                                {
                                    {"norm 1 + tol/2", orientation(1.0 + tol / 2), ""},
                                    {"norm 1 - tol/2", orientation(1.0 - tol / 2), ""},
                                    {"norm 1 + 2 tol", orientation(1.0 + 2 * tol), "quaternion of norm"},
                                    {"norm 1 - 2 tol", orientation(1.0 - 2 * tol), "quaternion of norm"},
                                    {"norm 2", orientation(2.0), "pose_op.orientation: quaternion of norm 2"},
                                    {"zero", orientation(0.0), "quaternion of norm 0"},
                                },
                                kCheckObservation);
  // The same rule for every pose of every type.
  ExpectTable<msg::TrialSpec>(
      ValidSpec(), {{"object pose", [](auto& m) { m.pose_wo().orientation({0, 0, 0, 0}); }, "pose_wo.orientation"}},
      kCheckSpec);
  ExpectTable<msg::Hypotheses>(
      ValidHypotheses(),
      {{"hypothesis pose", [](auto& m) { m.hypotheses()[2].pose_op().orientation(QuaternionOfNorm(1.1)); },
        "hypotheses[2].pose_op.orientation: quaternion of norm 1.1"}},
      kCheckHypotheses);
  ExpectTable<msg::ExecutedGrasp>(
      ValidExecuted(),
      {{"executed pose", [](auto& m) { m.pose_op().orientation(QuaternionOfNorm(0.5)); },
        "pose_op.orientation: quaternion of norm 0.5"},
       {"contact normal", [](auto& m) { m.contacts()[1].normal({0.0, 0.0, 2.0}); },
        "contacts[1].normal: normal of norm 2"},
       {"zero normal", [](auto& m) { m.contacts()[0].normal({0.0, 0.0, 0.0}); },
        "contacts[0].normal: normal of norm 0"}},
      kCheckExecuted);
}

// Sequences and texts over the documented limits (wire_check.h).
TEST(WireCheck, SequencesOverTheLimitsAreRefused) {
  ExpectTable<msg::TrialSpec>(
      ValidSpec(),
      {
          {"agents at the limit", [](auto& m) {
             m.agents().resize(wire::kMaxAgents, m.agents()[0]);
             for (std::size_t k = 0; k < m.agents().size(); ++k) m.agents()[k].agent_id("a" + std::to_string(k));
           },
           ""},
          {"agents over", [](auto& m) { m.agents().resize(wire::kMaxAgents + 1, m.agents()[0]); },
           "agents: 33 entries (limit 32)"},
          {"stand-offs over", [](auto& m) { m.preplanner().standoffs_m(std::vector<double>(17, 0.01)); },
           "preplanner.standoffs_m: 17 entries (limit 16)"},
          {"N over", [](auto& m) { m.num_hypotheses(wire::kMaxHypotheses + 1); },
           "num_hypotheses: 10001 entries (limit 10000)"},
          {"long path", [](auto& m) { m.object_path(std::string(wire::kMaxText + 1, 'x')); },
           "object_path: 4097 bytes (limit 4096)"},
      },
      kCheckSpec);
  ExpectTable<msg::Hypotheses>(
      ValidHypotheses(),
      {
          {"hypotheses over", [](auto& m) { m.hypotheses().resize(wire::kMaxHypotheses + 1, m.hypotheses()[0]); },
           "hypotheses: 10001 entries (limit 10000)"},
          {"joints over", [](auto& m) { m.hypotheses()[0].joints(std::vector<double>(wire::kMaxJoints + 1, 0.0)); },
           "hypotheses[0].joints: 65 entries (limit 64)"},
      },
      kCheckHypotheses);
  ExpectTable<msg::ExecutedGrasp>(
      ValidExecuted(),
      {
          {"contacts at the limit", [](auto& m) { m.contacts().resize(wire::kMaxContacts, UnitContact()); }, ""},
          {"contacts over", [](auto& m) { m.contacts().resize(wire::kMaxContacts + 1, UnitContact()); },
           "contacts: 1025 contacts (limit 1024)"},
          {"joints over", [](auto& m) { m.joints(std::vector<double>(wire::kMaxJoints + 1, 0.0)); },
           "joints: 65 entries (limit 64)"},
      },
      kCheckExecuted);
  ExpectTable<msg::Observation>(
      ValidObservation(),
      {{"contacts over", [](auto& m) { m.contacts().resize(wire::kMaxContacts + 1, UnitContact()); },
        "contacts: 1025 contacts (limit 1024)"}},
      kCheckObservation);
  ExpectTable<msg::AgentStatus>(
      ValidStatus(),
      {{"long message", [](auto& m) { m.message(std::string(wire::kMaxText + 1, 'm')); },
        "message: 4097 bytes (limit 4096)"},
       {"heard at the limit", [](auto& m) { m.heard().resize(wire::kMaxHeard); }, ""},
       {"heard over", [](auto& m) { m.heard().resize(wire::kMaxHeard + 1); },
        "heard: 257 entries (limit 256)"}},
      kCheckStatus);
  ExpectTable<msg::TrialResult>(
      ValidResult(),
      {{"agents over", [](auto& m) { m.choices(std::vector<std::uint32_t>(wire::kMaxAgents + 1, 0)); },
        "choices: 33 entries (limit 32)"},
       {"long reason", [](auto& m) { m.reason(std::string(wire::kMaxText + 1, 'r')); },
        "reason: 4097 bytes (limit 4096)"}},
      kCheckResult);
}

// Ids must match the safe-id pattern; enums must be in range.
TEST(WireCheck, BadIdsAndEnumsAreRefused) {
  ExpectTable<msg::AgentStatus>(
      ValidStatus(),
      {
          {"path id", [](auto& m) { m.agent_id("../../x"); }, "agent_id: '../../x' is not a valid id"},
          {"empty id", [](auto& m) { m.agent_id(""); }, "agent_id:"},
          {"idle status", [](auto& m) { m.trial_id(""); }, ""},
          {"state out of range", [](auto& m) { m.state(static_cast<msg::AgentState>(99)); },
           "state: 99 is not an AgentState"},
          {"shutdown", [](auto& m) { m.state(msg::AGENT_SHUTDOWN); }, ""},
      },
      kCheckStatus);
  ExpectTable<msg::TrialSpec>(
      ValidSpec(), {{"agent id with a slash", [](auto& m) { m.agents()[1].agent_id("a/2"); }, "agents[1].agent_id"}},
      kCheckSpec);
  ExpectTable<msg::Observation>(
      ValidObservation(), {{"control bytes", [](auto& m) { m.observed_agent("a\n1"); }, "observed_agent"}},
      kCheckObservation);
}

// Check 2: against the trial the node runs or serves.
TEST(WireCheck, SamplesOfOtherTrialsAgentsOrTurnsAreRefused) {
  const wire::TrialContext trial = Context();
  ExpectTable<msg::Hypotheses>(
      ValidHypotheses(),
      {
          {"unknown trial", [](auto& m) { m.trial_id("ghost"); }, "unknown trial 'ghost'"},
          {"other attempt", [](auto& m) { m.attempt(8); }, "attempt 8 is not the current attempt 7"},
          {"unknown agent", [](auto& m) { m.agent_id("a9"); }, "unknown agent 'a9'"},
          {"N of them", [](auto& m) { m.hypotheses().resize(12, m.hypotheses()[0]); }, ""},
          {"more than N", [](auto& m) { m.hypotheses().resize(13, m.hypotheses()[0]); },
           "13 entries (the trial's N is 12)"},
          {"wrong joint count", [](auto& m) { m.hypotheses()[1].joints({0.1}); },
           "hypotheses[1].joints: 1 values for a hand of 4 joints"},
      },
      [&](const msg::Hypotheses& m) { return wire::CheckForTrial(m, trial); });
  ExpectTable<msg::ExecutedGrasp>(
      ValidExecuted(),
      {
          {"unknown trial", [](auto& m) { m.trial_id("ghost"); }, "unknown trial 'ghost'"},
          {"unknown agent", [](auto& m) { m.agent_id("zz"); }, "unknown agent 'zz'"},
          {"index past the received", [](auto& m) { m.hypothesis_index(3); }, "hypothesis_index: 3 of 3"},
          {"wrong joint count", [](auto& m) { m.joints({0.1, 0.2}); }, "joints: 2 values for a hand of 4"},
      },
      [&](const msg::ExecutedGrasp& m) { return wire::CheckForTrial(m, trial, 3); });
  // Before the agent's hypotheses arrive, the index is bounded by N.
  ExpectTable<msg::ExecutedGrasp>(
      ValidExecuted(),
      {{"index below N", [](auto& m) { m.hypothesis_index(11); }, ""},
       {"index N", [](auto& m) { m.hypothesis_index(12); }, "hypothesis_index: 12 of 12 (the trial's N)"}},
      [&](const msg::ExecutedGrasp& m) { return wire::CheckForTrial(m, trial, -1); });
  ExpectTable<msg::Observation>(
      ValidObservation(),
      {
          {"unknown trial", [](auto& m) { m.trial_id("ghost"); }, "unknown trial 'ghost'"},
          {"stale attempt", [](auto& m) { m.attempt(6); }, "attempt 6 is not the current attempt 7"},
          {"unknown observed agent", [](auto& m) { m.observed_agent("a9"); }, "unknown agent 'a9'"},
          {"of itself", [](auto& m) { m.observed_agent("a2"); }, "out of order: agent 'a2' (turn 2)"},
          {"of a later agent", [](auto& m) { m.observed_agent("a3"); }, "out of order: agent 'a3' (turn 3)"},
          {"for another", [](auto& m) { m.recipient("a3"); }, "recipient 'a3' is not 'a2'"},
          {"contacts in a pose trial", [](auto& m) { m.has_contacts(true); },
           "has_contacts: true but the trial observes poses"},
          {"stray contacts", [](auto& m) { m.contacts({UnitContact()}); }, "1 contacts in a pose observation"},
      },
      [&](const msg::Observation& m) { return wire::CheckForTrial(m, trial, "a2"); });
  wire::TrialContext contacts = trial;
  contacts.contacts_observed = true;
  msg::Observation observed_contacts = ValidObservation();
  observed_contacts.has_contacts(true);
  observed_contacts.contacts({UnitContact()});
  ExpectTable<msg::Observation>(
      observed_contacts,
      {{"pose in a contacts trial", [](auto& m) { m.has_contacts(false); m.contacts({}); },
        "has_contacts: false but the trial observes contacts"},
       {"no contacts", [](auto& m) { m.contacts({}); }, ""}},
      [&](const msg::Observation& m) { return wire::CheckForTrial(m, contacts, "a2"); });
}

// Check 3: the first sample of a key wins; a status never goes back.
TEST(WireCheck, LedgerRefusesDuplicatesAndStatusesOutOfOrder) {
  wire::SampleLedger ledger;
  {
    msg::Hypotheses h = ValidHypotheses();
    EXPECT_EQ(ledger.Admit(h), std::nullopt);
    h.hypotheses().pop_back();  // different content, same key
    ASSERT_TRUE(ledger.Admit(h).has_value());
    EXPECT_NE(ledger.Admit(h)->find("duplicate: the hypotheses of 'a2'"), std::string::npos);
    h.attempt(8);  // a re-run of the trial is another key
    EXPECT_EQ(ledger.Admit(h), std::nullopt);
    h.agent_id("a1");
    EXPECT_EQ(ledger.Admit(h), std::nullopt);
  }
  {
    msg::ExecutedGrasp e = ValidExecuted();
    EXPECT_EQ(ledger.Admit(e), std::nullopt);
    e.hypothesis_index(0);
    EXPECT_NE(ledger.Admit(e).value_or("").find("duplicate: the executed grasp of 'a1'"), std::string::npos);
  }
  {
    msg::Observation o = ValidObservation();
    EXPECT_EQ(ledger.Admit(o), std::nullopt);
    o.pose_op().position()[0] += 0.01;
    EXPECT_NE(ledger.Admit(o).value_or("").find("duplicate: the observation of 'a1' for 'a2'"),
              std::string::npos);
    o.recipient("a3");
    EXPECT_EQ(ledger.Admit(o), std::nullopt);
  }
  {
    msg::TrialSpec s = ValidSpec();
    EXPECT_EQ(ledger.Admit(s), std::nullopt);
    EXPECT_NE(ledger.Admit(s).value_or("").find("duplicate: the spec of trial 'box-T3' attempt 7"),
              std::string::npos);
    msg::TrialResult r = ValidResult();
    EXPECT_EQ(ledger.Admit(r), std::nullopt);
    EXPECT_TRUE(ledger.Admit(r).has_value());
  }
  // Status order, per agent process and trial.
  const auto status = [](msg::AgentState state, const char* trial, std::int64_t started) {
    msg::AgentStatus s = ValidStatus();
    s.state(state);
    s.trial_id(trial);
    s.attempt(trial[0] ? 7 : 0);
    s.started_ms(started);
    return s;
  };
  struct Step {
    msg::AgentStatus status;
    const char* reason;
  };
  const std::vector<Step> steps = {
      {status(msg::AGENT_STARTING, "", 1000), ""},
      {status(msg::AGENT_IDLE, "", 1000), ""},
      {status(msg::AGENT_IDLE, "", 1000), ""},  // the same state again
      {status(msg::AGENT_PREPLANNING, "box-T3", 1000), ""},
      {status(msg::AGENT_READY, "box-T3", 1000), ""},
      {status(msg::AGENT_PREPLANNING, "box-T3", 1000), "out of order: PREPLANNING after READY of agent 'a2' in trial 'box-T3'"},
      {status(msg::AGENT_STARTING, "", 1000), "out of order: STARTING after IDLE"},
      {status(msg::AGENT_STARTING, "", 2000), ""},  // a restarted process
      {status(msg::AGENT_EXECUTED, "box-T3", 1000), ""},
      {status(msg::AGENT_READY, "box-T3", 1000), "out of order: READY after EXECUTED"},
      {status(msg::AGENT_SHUTDOWN, "", 1000), ""},
  };
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const Problem p = ledger.Admit(steps[k].status);
    if (std::string(steps[k].reason).empty()) {
      EXPECT_EQ(p, std::nullopt) << "step " << k << ": " << p.value_or("");
    } else {
      EXPECT_NE(p.value_or("").find(steps[k].reason), std::string::npos)
          << "step " << k << ": " << p.value_or("(accepted)");
    }
  }
}

// Senders: a status names the participant that publishes it, a process's
// statuses come from one participant, and an agent's data from a participant
// its statuses came from.
TEST(WireCheck, LedgerRefusesSamplesFromAnotherParticipantThanTheAgents) {
  wire::SampleLedger ledger;
  const auto writer = [](std::uint8_t participant, std::uint8_t entity) {
    dds::WriterHandle w{};
    w.fill(participant);
    w[15] = entity;
    return w;
  };
  const auto naming = [](msg::AgentStatus s, std::uint8_t participant) {
    s.participant().fill(participant);
    return s;
  };
  // Before any status of a1, nothing to compare with.
  EXPECT_EQ(ledger.FromAgent("a1", writer(9, 1)), std::nullopt);
  msg::AgentStatus s = ValidStatus();
  s.agent_id("a1");
  s.state(msg::AGENT_STARTING);
  s.trial_id("");
  s.attempt(0);
  // A copy of a1's status republished by participant 9 reaches this node
  // before a1's own: refused by its content, whatever the order, and it
  // binds nothing.
  EXPECT_NE(ledger.Admit(naming(s, 1), writer(9, 1))
                .value_or("")
                .find("sender: a status naming participant 010101010101010101010101 came from "
                      "participant 0909"),
            std::string::npos);
  EXPECT_EQ(ledger.FromAgent("a1", writer(9, 2)), std::nullopt);
  // A status that names no participant (zeros) from participant 1: refused.
  EXPECT_TRUE(ledger.Admit(s, writer(1, 1)).has_value());
  EXPECT_EQ(ledger.Admit(naming(s, 1), writer(1, 1)), std::nullopt);
  // Its data from another entity of its participant: accepted.
  EXPECT_EQ(ledger.FromAgent("a1", writer(1, 2)), std::nullopt);
  // From another participant: refused.
  EXPECT_NE(ledger.FromAgent("a1", writer(9, 2)).value_or("").find("sender: participant 0909"),
            std::string::npos);
  // Participant 9 naming itself in a status of that process: refused by the
  // binding to the process's first accepted status.
  s.state(msg::AGENT_IDLE);
  EXPECT_NE(ledger.Admit(naming(s, 9), writer(9, 1))
                .value_or("")
                .find("sender: the process of agent 'a1' started at 1000 ms"),
            std::string::npos);
  // A second process with the agent's id (another started_ms): its own binding.
  s.started_ms(2000);
  EXPECT_EQ(ledger.Admit(naming(s, 7), writer(7, 1)), std::nullopt);
  EXPECT_EQ(ledger.FromAgent("a1", writer(7, 3)), std::nullopt);
  EXPECT_EQ(ledger.FromAgent("a1", writer(1, 3)), std::nullopt);
}

// Accept runs the checks in order, logs one line for the first problem, and
// never reaches the ledger for a sample an earlier check refused.
TEST(WireCheck, AcceptLogsOneLineAndRecordsOnlyAcceptedSamples) {
  wire::SampleLedger ledger;
  std::vector<std::string> lines;
  const auto log = [&](const std::string& line) { lines.push_back(line); };
  const wire::TrialContext trial = Context();
  const auto accept = [&](const msg::Hypotheses& h) {
    return wire::Accept(h, log, [&] { return wire::CheckSample(h); },
                        [&] { return wire::CheckForTrial(h, trial); },
                        [&] { return ledger.Admit(h); });
  };
  msg::Hypotheses bad = ValidHypotheses();
  bad.hypotheses()[0].pose_op().orientation(QuaternionOfNorm(3.0));
  EXPECT_FALSE(accept(bad));
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0],
            "dropped a sample on rt/cograsp/hypotheses claiming sender 'a2': "
            "hypotheses[0].pose_op.orientation: quaternion of norm 3 (unit length within 1e-06 "
            "required)");
  EXPECT_TRUE(accept(ValidHypotheses()));  // the refused one was not recorded
  EXPECT_EQ(lines.size(), 1u);
  EXPECT_FALSE(accept(ValidHypotheses()));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[1].find("duplicate"), std::string::npos);
}

TEST(WireCheck, DroppedLineEscapesWhatTheSenderSent) {
  EXPECT_EQ(wire::DroppedLine("rt/cograsp/observation", "a\n1\x7f", "why"),
            "dropped a sample on rt/cograsp/observation claiming sender 'a\\x0a1\\x7f': why");
  EXPECT_EQ(wire::DroppedLine("t", std::string(100, 'x'), "r"),
            "dropped a sample on t claiming sender '" + std::string(64, 'x') + "': r");
}

}  // namespace
}  // namespace cograsp
