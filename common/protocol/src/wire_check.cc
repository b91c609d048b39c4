#include "cograsp/protocol/wire_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cograsp/config/safe_id.h"
#include "referee_replay.h"

namespace cograsp {
namespace wire {
namespace {

// Each helper returns the first problem of its field, or nothing.

Problem NotFinite(double v, const std::string& field) {
  if (std::isfinite(v)) return std::nullopt;
  return field + ": " + (std::isnan(v) ? "NaN" : "infinite") + " (numbers must be finite)";
}

template <std::size_t N>
Problem NotFinite(const std::array<double, N>& values, const std::string& field) {
  for (std::size_t i = 0; i < N; ++i) {
    if (auto p = NotFinite(values[i], field + "[" + std::to_string(i) + "]")) return p;
  }
  return std::nullopt;
}

Problem NotFinite(const std::vector<double>& values, const std::string& field) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (auto p = NotFinite(values[i], field + "[" + std::to_string(i) + "]")) return p;
  }
  return std::nullopt;
}

template <std::size_t N>
Problem NotUnit(const std::array<double, N>& v, double tolerance, const std::string& field,
                const char* what) {
  if (auto p = NotFinite(v, field)) return p;
  double squares = 0.0;
  for (double x : v) squares += x * x;
  const double norm = std::sqrt(squares);
  if (std::abs(norm - 1.0) <= tolerance) return std::nullopt;
  char text[64];
  std::snprintf(text, sizeof text, "%.9g", norm);
  char tol[32];
  std::snprintf(tol, sizeof tol, "%g", tolerance);
  return field + ": " + what + " of norm " + text + " (unit length within " + tol + " required)";
}

Problem BadPose(const msg::Pose& pose, const std::string& field) {
  if (auto p = NotFinite(pose.position(), field + ".position")) return p;
  return NotUnit(pose.orientation(), kUnitQuaternionTolerance, field + ".orientation",
                 "quaternion");
}

Problem BadContacts(const std::vector<msg::Contact>& contacts, const std::string& field) {
  if (contacts.size() > kMaxContacts) {
    return field + ": " + std::to_string(contacts.size()) + " contacts (limit " +
           std::to_string(kMaxContacts) + ")";
  }
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const std::string at = field + "[" + std::to_string(c) + "]";
    if (auto p = NotFinite(contacts[c].position(), at + ".position")) return p;
    if (auto p = NotUnit(contacts[c].normal(), kUnitNormalTolerance, at + ".normal", "normal")) {
      return p;
    }
    if (contacts[c].link().size() > kMaxText) {
      return at + ".link: " + std::to_string(contacts[c].link().size()) + " bytes (limit " +
             std::to_string(kMaxText) + ")";
    }
  }
  return std::nullopt;
}

Problem TooLong(const std::string& text, const std::string& field) {
  if (text.size() <= kMaxText) return std::nullopt;
  return field + ": " + std::to_string(text.size()) + " bytes (limit " + std::to_string(kMaxText) +
         ")";
}

Problem TooMany(std::size_t count, std::size_t limit, const std::string& field) {
  if (count <= limit) return std::nullopt;
  return field + ": " + std::to_string(count) + " entries (limit " + std::to_string(limit) + ")";
}

Problem BadId(const std::string& id, const std::string& field) {
  if (IsValidId(id)) return std::nullopt;
  // The id itself may be hostile (huge, control bytes): IdProblem quotes it,
  // DroppedLine escapes the whole line.
  return field + ": " + IdProblem(id.substr(0, 80));
}

Problem BadIdOrEmpty(const std::string& id, const std::string& field) {
  return id.empty() ? std::nullopt : BadId(id, field);
}

// The first problem of a list of checks, evaluated in order.
template <class... Checks>
Problem FirstOf(Checks&&... checks) {
  Problem found;
  // Stops at the first problem: later checks do not run.
  ((found ? void() : void(found = checks())), ...);
  return found;
}

std::string Quoted(const std::string& id) { return "'" + id.substr(0, 64) + "'"; }

Problem NotThisTrial(const std::string& trial_id, std::uint32_t attempt,
                     const TrialContext& trial) {
  if (trial_id != trial.trial_id) {
    return "unknown trial " + Quoted(trial_id) + " (this node runs " + Quoted(trial.trial_id) +
           ")";
  }
  if (attempt != trial.attempt) {
    return "trial " + Quoted(trial_id) + " attempt " + std::to_string(attempt) +
           " is not the current attempt " + std::to_string(trial.attempt);
  }
  return std::nullopt;
}

// The turn index of @p id in @p trial, or -1.
int TurnOf(const TrialContext& trial, const std::string& id) {
  for (std::size_t k = 0; k < trial.agents.size(); ++k) {
    if (trial.agents[k] == id) return static_cast<int>(k);
  }
  return -1;
}

Problem BadJointCount(std::size_t count, const TrialContext& trial, int k, const std::string& field) {
  const auto i = static_cast<std::size_t>(k);
  if (i >= trial.joints.size() || count == trial.joints[i]) return std::nullopt;
  return field + ": " + std::to_string(count) + " values for a hand of " +
         std::to_string(trial.joints[i]) + " joints";
}

}  // namespace

Problem CheckSample(const msg::TrialSpec& m) {
  return FirstOf(
      [&] { return BadId(m.trial_id(), "trial_id"); },
      [&] { return BadId(m.object_id(), "object_id"); },
      [&] { return TooLong(m.object_checksum(), "object_checksum"); },
      [&] { return TooLong(m.object_path(), "object_path"); },
      [&] { return BadPose(m.pose_wo(), "pose_wo"); },
      [&] { return NotFinite(m.placement_yaw_deg(), "placement_yaw_deg"); },
      [&] { return NotFinite(m.placement_offset_m(), "placement_offset_m"); },
      [&] { return TooLong(m.metric(), "metric"); },
      [&] { return TooLong(m.tasks_path(), "tasks_path"); },
      [&] { return TooLong(m.tasks_checksum(), "tasks_checksum"); },
      [&] { return TooLong(m.method(), "method"); },
      [&] { return NotFinite(m.p_success(), "p_success"); },
      [&] { return TooMany(m.agents().size(), kMaxAgents, "agents"); },
      [&]() -> Problem {
        for (std::size_t k = 0; k < m.agents().size(); ++k) {
          const msg::AgentSlot& a = m.agents()[k];
          const std::string at = "agents[" + std::to_string(k) + "]";
          if (auto p = BadId(a.agent_id(), at + ".agent_id")) return p;
          if (auto p = BadId(a.hand_id(), at + ".hand_id")) return p;
          if (auto p = TooLong(a.hand_checksum(), at + ".hand_checksum")) return p;
        }
        return std::nullopt;
      },
      [&] { return TooLong(m.observation().kind(), "observation.kind"); },
      [&] { return NotFinite(m.observation().sigma_position_m(), "observation.sigma_position_m"); },
      [&] {
        return NotFinite(m.observation().sigma_rotation_deg(), "observation.sigma_rotation_deg");
      },
      [&] { return NotFinite(m.observation().sigma_contact_m(), "observation.sigma_contact_m"); },
      [&] { return TooMany(m.num_hypotheses(), kMaxHypotheses, "num_hypotheses"); },
      [&] { return TooLong(m.preplanner().kind(), "preplanner.kind"); },
      [&] { return NotFinite(m.preplanner().density(), "preplanner.density"); },
      [&] {
        return TooMany(m.preplanner().standoffs_m().size(), kMaxStandoffs,
                       "preplanner.standoffs_m");
      },
      [&] { return NotFinite(m.preplanner().standoffs_m(), "preplanner.standoffs_m"); },
      [&] { return NotFinite(m.timeouts().discovery_s(), "timeouts.discovery_s"); },
      [&] { return NotFinite(m.timeouts().preplan_s(), "timeouts.preplan_s"); },
      [&] { return NotFinite(m.timeouts().turn_s(), "timeouts.turn_s"); });
}

Problem CheckSample(const msg::AgentStatus& m) {
  const msg::DecisionReport& r = m.report();
  return FirstOf(
      [&] { return BadId(m.agent_id(), "agent_id"); },
      [&] { return BadId(m.hand_id(), "hand_id"); },
      [&] { return TooLong(m.hand_checksum(), "hand_checksum"); },
      [&]() -> Problem {
        const auto state = static_cast<std::uint32_t>(m.state());
        if (state <= static_cast<std::uint32_t>(msg::AGENT_SHUTDOWN)) return std::nullopt;
        return "state: " + std::to_string(state) + " is not an AgentState";
      },
      [&] { return BadIdOrEmpty(m.trial_id(), "trial_id"); },
      [&] { return TooMany(m.heard().size(), kMaxHeard, "heard"); },
      [&] { return NotFinite(r.score(), "report.score"); },
      [&] { return NotFinite(r.preplan_s(), "report.preplan_s"); },
      [&] { return NotFinite(r.decide_s(), "report.decide_s"); },
      [&] { return NotFinite(r.observation_latency_s(), "report.observation_latency_s"); },
      [&] { return TooMany(r.hypotheses(), kMaxHypotheses, "report.hypotheses"); },
      [&] { return TooLong(m.message(), "message"); });
}

Problem CheckSample(const msg::Hypotheses& m) {
  return FirstOf(
      [&] { return BadId(m.trial_id(), "trial_id"); },
      [&] { return BadId(m.agent_id(), "agent_id"); },
      [&] { return BadIdOrEmpty(m.hand_id(), "hand_id"); },
      [&] { return TooMany(m.hypotheses().size(), kMaxHypotheses, "hypotheses"); },
      [&]() -> Problem {
        for (std::size_t k = 0; k < m.hypotheses().size(); ++k) {
          const msg::Hypothesis& h = m.hypotheses()[k];
          const std::string at = "hypotheses[" + std::to_string(k) + "]";
          if (auto p = BadPose(h.pose_op(), at + ".pose_op")) return p;
          if (auto p = TooMany(h.joints().size(), kMaxJoints, at + ".joints")) return p;
          if (auto p = NotFinite(h.joints(), at + ".joints")) return p;
          if (auto p = NotFinite(h.quality_nts(), at + ".quality_nts")) return p;
          if (auto p = NotFinite(h.quality_ts(), at + ".quality_ts")) return p;
        }
        return std::nullopt;
      },
      [&] { return NotFinite(m.preplan_s(), "preplan_s"); });
}

Problem CheckSample(const msg::ExecutedGrasp& m) {
  return FirstOf([&] { return BadId(m.trial_id(), "trial_id"); },
                 [&] { return BadId(m.agent_id(), "agent_id"); },
                 [&] { return BadPose(m.pose_op(), "pose_op"); },
                 [&] { return TooMany(m.joints().size(), kMaxJoints, "joints"); },
                 [&] { return NotFinite(m.joints(), "joints"); },
                 [&] { return BadContacts(m.contacts(), "contacts"); },
                 [&] { return NotFinite(m.postplan_s(), "postplan_s"); });
}

Problem CheckSample(const msg::Observation& m) {
  return FirstOf([&] { return BadId(m.trial_id(), "trial_id"); },
                 [&] { return BadId(m.observed_agent(), "observed_agent"); },
                 [&] { return BadId(m.recipient(), "recipient"); },
                 [&] { return BadPose(m.pose_op(), "pose_op"); },
                 [&] { return BadContacts(m.contacts(), "contacts"); });
}

Problem CheckSample(const msg::TrialResult& m) {
  const auto agents = [&](std::size_t n, const char* field) {
    return TooMany(n, kMaxAgents, field);
  };
  return FirstOf(
      [&] { return BadId(m.trial_id(), "trial_id"); },
      [&] { return TooLong(m.status(), "status"); },
      [&] { return TooLong(m.reason(), "reason"); },
      [&] { return agents(m.agent_ids().size(), "agent_ids"); },
      [&]() -> Problem {
        for (std::size_t k = 0; k < m.agent_ids().size(); ++k) {
          if (auto p = BadId(m.agent_ids()[k], "agent_ids[" + std::to_string(k) + "]")) return p;
        }
        return std::nullopt;
      },
      [&] { return agents(m.choices().size(), "choices"); },
      [&] { return agents(m.go_choices().size(), "go_choices"); },
      [&] { return agents(m.timings().size(), "timings"); },
      [&] { return NotFinite(m.quality_ts(), "quality_ts"); },
      [&] { return NotFinite(m.quality_nts(), "quality_nts"); },
      [&] { return NotFinite(m.go_quality_ts(), "go_quality_ts"); },
      [&] { return NotFinite(m.go_quality_nts(), "go_quality_nts"); },
      [&] { return NotFinite(m.percent_from_go(), "percent_from_go"); },
      [&] { return NotFinite(m.wall_time_s(), "wall_time_s"); },
      [&]() -> Problem {
        for (std::size_t k = 0; k < m.timings().size(); ++k) {
          const msg::AgentTiming& t = m.timings()[k];
          const std::string at = "timings[" + std::to_string(k) + "]";
          if (auto p = BadId(t.agent_id(), at + ".agent_id")) return p;
          if (auto p = NotFinite(t.preplan_s(), at + ".preplan_s")) return p;
          if (auto p = NotFinite(t.postplan_s(), at + ".postplan_s")) return p;
          if (auto p = NotFinite(t.observation_latency_s(), at + ".observation_latency_s")) {
            return p;
          }
        }
        return std::nullopt;
      });
}

Problem CheckForTrial(const msg::Hypotheses& m, const TrialContext& trial) {
  if (auto p = NotThisTrial(m.trial_id(), m.attempt(), trial)) return p;
  const int k = TurnOf(trial, m.agent_id());
  if (k < 0) return "unknown agent " + Quoted(m.agent_id()) + " for trial " + Quoted(trial.trial_id);
  if (m.hypotheses().size() > trial.num_hypotheses) {
    return "hypotheses: " + std::to_string(m.hypotheses().size()) + " entries (the trial's N is " +
           std::to_string(trial.num_hypotheses) + ")";
  }
  for (std::size_t i = 0; i < m.hypotheses().size(); ++i) {
    if (auto p = BadJointCount(m.hypotheses()[i].joints().size(), trial, k,
                               "hypotheses[" + std::to_string(i) + "].joints")) {
      return p;
    }
  }
  return std::nullopt;
}

Problem CheckForTrial(const msg::ExecutedGrasp& m, const TrialContext& trial,
                      long hypotheses_received) {
  if (auto p = NotThisTrial(m.trial_id(), m.attempt(), trial)) return p;
  const int k = TurnOf(trial, m.agent_id());
  if (k < 0) return "unknown agent " + Quoted(m.agent_id()) + " for trial " + Quoted(trial.trial_id);
  const long index = static_cast<long>(m.hypothesis_index());
  const long limit = hypotheses_received >= 0 ? hypotheses_received
                                              : static_cast<long>(trial.num_hypotheses);
  if (index >= limit) {
    return "hypothesis_index: " + std::to_string(index) + " of " + std::to_string(limit) +
           (hypotheses_received >= 0 ? " hypotheses received" : " (the trial's N)");
  }
  return BadJointCount(m.joints().size(), trial, k, "joints");
}

Problem CheckForTrial(const msg::Observation& m, const TrialContext& trial,
                      const std::string& recipient) {
  if (auto p = NotThisTrial(m.trial_id(), m.attempt(), trial)) return p;
  const int observed = TurnOf(trial, m.observed_agent());
  if (observed < 0) {
    return "unknown agent " + Quoted(m.observed_agent()) + " for trial " + Quoted(trial.trial_id);
  }
  const int me = TurnOf(trial, recipient);
  if (m.recipient() != recipient || me < 0) {
    return "recipient " + Quoted(m.recipient()) + " is not " + Quoted(recipient) +
           " of this trial";
  }
  if (observed >= me) {
    return "out of order: agent " + Quoted(m.observed_agent()) + " (turn " +
           std::to_string(observed + 1) + ") does not act before " + Quoted(recipient) +
           " (turn " + std::to_string(me + 1) + ")";
  }
  if (m.has_contacts() != trial.contacts_observed) {
    return std::string("has_contacts: ") + (m.has_contacts() ? "true" : "false") +
           " but the trial observes " + (trial.contacts_observed ? "contacts" : "poses");
  }
  if (!m.has_contacts() && !m.contacts().empty()) {
    return "contacts: " + std::to_string(m.contacts().size()) +
           " contacts in a pose observation";
  }
  return std::nullopt;
}

Problem SampleLedger::First(const Key& key, const std::string& what) {
  if (seen_.insert(key).second) return std::nullopt;
  return "duplicate: " + what + " was already received";
}

Problem SampleLedger::Admit(const msg::Hypotheses& m) {
  return First({"hypotheses", m.trial_id(), std::to_string(m.attempt()), m.agent_id()},
               "the hypotheses of " + Quoted(m.agent_id()) + " for trial " +
                   Quoted(m.trial_id()) + " attempt " + std::to_string(m.attempt()));
}

Problem SampleLedger::Admit(const msg::ExecutedGrasp& m) {
  return First({"executed", m.trial_id(), std::to_string(m.attempt()), m.agent_id()},
               "the executed grasp of " + Quoted(m.agent_id()) + " for trial " +
                   Quoted(m.trial_id()) + " attempt " + std::to_string(m.attempt()));
}

Problem SampleLedger::Admit(const msg::Observation& m) {
  return First({"observation", m.trial_id(), std::to_string(m.attempt()), m.observed_agent(),
                m.recipient()},
               "the observation of " + Quoted(m.observed_agent()) + " for " +
                   Quoted(m.recipient()) + " in trial " + Quoted(m.trial_id()) + " attempt " +
                   std::to_string(m.attempt()));
}

Problem SampleLedger::Admit(const msg::TrialSpec& m) {
  return First({"spec", m.trial_id(), std::to_string(m.attempt())},
               "the spec of trial " + Quoted(m.trial_id()) + " attempt " +
                   std::to_string(m.attempt()));
}

Problem SampleLedger::Admit(const msg::TrialResult& m) {
  return First({"result", m.trial_id(), std::to_string(m.attempt())},
               "the result of trial " + Quoted(m.trial_id()) + " attempt " +
                   std::to_string(m.attempt()));
}

std::array<std::uint8_t, 12> ParticipantOf(const dds::WriterHandle& writer) {
  std::array<std::uint8_t, 12> prefix{};
  std::copy(writer.begin(), writer.begin() + 12, prefix.begin());
  return prefix;
}

namespace {

std::string Hex(const std::array<std::uint8_t, 12>& prefix) {
  std::string text;
  char byte[3];
  for (std::uint8_t b : prefix) {
    std::snprintf(byte, sizeof byte, "%02x", b);
    text += byte;
  }
  return text;
}

}  // namespace

Problem SampleLedger::FromAgent(const std::string& agent_id,
                                const dds::WriterHandle& writer) const {
  const ParticipantId sender = ParticipantOf(writer);
  const auto agent = processes_.find(agent_id);
  // Nothing to compare with before the agent's first status (under loss its
  // status may come later than its data): the sample is judged by the rest.
  if (agent == processes_.end()) return std::nullopt;
  for (const auto& [started, participant] : agent->second) {
    if (participant == sender) return std::nullopt;
  }
  return "sender: participant " + Hex(sender) + " is not one agent " + Quoted(agent_id) +
         " publishes its status from";
}

Problem SampleLedger::Admit(const msg::AgentStatus& m, const dds::WriterHandle& writer) {
  const ParticipantId sender = ParticipantOf(writer);
  if (m.participant() != sender) {
    return "sender: a status naming participant " + Hex(m.participant()) +
           " came from participant " + Hex(sender);
  }
  const auto [process, fresh] =
      processes_[m.agent_id()].emplace(static_cast<std::int64_t>(m.started_ms()), sender);
  if (!fresh && process->second != sender) {
    return "sender: the process of agent " + Quoted(m.agent_id()) + " started at " +
           std::to_string(m.started_ms()) + " ms publishes from participant " +
           Hex(process->second) + ", not " + Hex(sender);
  }
  return Admit(m);
}

Problem SampleLedger::Admit(const msg::AgentStatus& m) {
  const auto key = std::make_tuple(m.agent_id(), static_cast<std::int64_t>(m.started_ms()),
                                   m.trial_id(), m.attempt());
  const int state = static_cast<int>(m.state());
  const auto it = furthest_.find(key);
  if (it == furthest_.end()) {
    furthest_.emplace(key, state);
    return std::nullopt;
  }
  if (state < it->second) {
    return "out of order: " + AgentStateName(state) + " after " + AgentStateName(it->second) +
           " of agent " + Quoted(m.agent_id()) +
           (m.trial_id().empty() ? std::string()
                                 : " in trial " + Quoted(m.trial_id()) + " attempt " +
                                       std::to_string(m.attempt()));
  }
  it->second = state;
  return std::nullopt;
}

std::string DroppedLine(const std::string& topic, const std::string& sender,
                        const std::string& reason) {
  std::string line = "dropped a sample on " + topic + " claiming sender '" + sender.substr(0, 64) +
                     "': " + reason;
  std::string printable;
  for (unsigned char c : line) {
    if (c >= 0x20 && c < 0x7f) {
      printable += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      printable += hex;
    }
  }
  return printable;
}

}  // namespace wire
}  // namespace cograsp
