#include "cograsp/protocol/convert.h"

#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "cograsp/dds/pose.h"

namespace cograsp {
namespace {

msg::Contact ToContactMessage(const Contact& c, const std::string& link) {
  msg::Contact m;
  for (int i = 0; i < 3; ++i) {
    m.position()[static_cast<std::size_t>(i)] = c.position[i];
    m.normal()[static_cast<std::size_t>(i)] = c.normal[i];
  }
  m.link(link);
  return m;
}

void CheckFinite(double v, const std::string& field) {
  if (!std::isfinite(v)) throw std::invalid_argument(field + ": not a finite number");
}

PoseVector PoseOf(const msg::Pose& pose, const std::string& field) {
  const PoseVector v = dds::ToPoseVector7(pose);
  for (int i = 0; i < 7; ++i) CheckFinite(v[i], field);
  if (std::abs(v.tail<4>().norm() - 1.0) > 1e-6) {
    throw std::invalid_argument(field + ": quaternion is not of unit length");
  }
  return v;
}

}  // namespace

int AgentIndex(const TrialSpec& spec, const std::string& agent_id) {
  for (std::size_t k = 0; k < spec.agents.size(); ++k) {
    if (spec.agents[k].id == agent_id) return static_cast<int>(k);
  }
  return -1;
}

msg::TrialSpec ToTrialSpecMessage(const TrialSpec& spec, const std::string& yaml_text,
                                  std::uint32_t attempt, const Object& object,
                                  const std::vector<Hand>& hands) {
  msg::TrialSpec m;
  m.trial_id(spec.id);
  m.attempt(attempt);
  m.object_id(object.name());
  m.object_checksum(object.checksum());
  m.object_path(spec.object_path);
  m.pose_wo(dds::ToMsg(Eigen::Isometry3d::Identity()));
  m.task(spec.metric_is_epsilon() ? "" : spec.metric);
  m.metric(spec.metric_is_epsilon() ? "epsilon" : "q_distance");
  m.method(ToString(spec.method));
  m.p_success(spec.ps);
  for (std::size_t k = 0; k < spec.agents.size(); ++k) {
    msg::AgentSlot slot;
    slot.agent_id(spec.agents[k].id);
    slot.hand_id(hands.at(k).name());
    slot.hand_checksum(hands.at(k).checksum());
    m.agents().push_back(slot);
  }
  msg::ObservationModel o;
  o.kind(ToString(spec.observation.model));
  o.sigma_position_m(spec.observation.sigma_position);
  o.sigma_rotation_rad(spec.observation.sigma_rotation_deg * M_PI / 180.0);
  o.sigma_contact_m(spec.observation.sigma_contact);
  m.observation(o);
  m.seed(spec.seed);
  m.num_hypotheses(static_cast<std::uint32_t>(spec.hypotheses));
  m.preplanner(spec.preplanner.kind);
  m.rollout_samples(static_cast<std::uint32_t>(spec.monte_carlo_samples));
  msg::TrialTimeouts t;
  t.ready_s(spec.timeouts.discovery + spec.timeouts.preplan);
  t.turn_s(spec.timeouts.turn);
  t.trial_s(spec.timeouts.discovery + spec.timeouts.preplan +
            spec.timeouts.turn * static_cast<double>(spec.agents.size()));
  m.timeouts(t);
  m.options_json(nlohmann::json{{"trial_yaml", yaml_text}, {"trial_source", spec.source}}.dump());
  return m;
}

TrialSpec FromTrialSpecMessage(const msg::TrialSpec& message) {
  nlohmann::json options;
  try {
    options = nlohmann::json::parse(message.options_json());
  } catch (const std::exception& e) {
    throw TrialError("trial spec '" + message.trial_id() + "': options_json: " + e.what());
  }
  if (!options.contains("trial_yaml") || !options["trial_yaml"].is_string()) {
    throw TrialError("trial spec '" + message.trial_id() + "': options_json.trial_yaml: missing");
  }
  const std::string source = options.value("trial_source", message.trial_id() + ".yaml");
  return ParseTrial(options["trial_yaml"].get<std::string>(), source);
}

msg::Hypotheses ToHypothesesMessage(const std::string& trial_id, std::uint32_t attempt,
                                    const std::string& agent_id, const HypothesisSet& set,
                                    double preplan_seconds) {
  msg::Hypotheses m;
  m.trial_id(trial_id);
  m.attempt(attempt);
  m.agent_id(agent_id);
  m.hand_id(set.hand ? set.hand->name() : "");
  for (const Hypothesis& h : set.items) {
    msg::Hypothesis mh;
    mh.pose_op(dds::ToMsg(h.pose));
    mh.joints(std::vector<double>(h.state.joints.data(),
                                  h.state.joints.data() + h.state.joints.size()));
    mh.quality_nts(h.epsilon);
    mh.quality_ts(h.single.rho);
    m.hypotheses().push_back(mh);
  }
  m.preplan_s(preplan_seconds);
  return m;
}

HypothesisSet FromHypothesesMessage(const msg::Hypotheses& message, const Hand& hand,
                                    const Object& object, const GraspMetric& metric,
                                    WorkerPool* pool) {
  HypothesisSet set;
  set.hand = &hand;
  const auto& items = message.hypotheses();
  // Every field is checked first (in order, so the first bad one is named);
  // then the hypotheses are rebuilt, independently of each other.
  std::vector<PoseVector> poses;
  std::vector<Eigen::VectorXd> joints;
  for (std::size_t k = 0; k < items.size(); ++k) {
    const std::string field = "hypotheses[" + std::to_string(k) + "]";
    poses.push_back(PoseOf(items[k].pose_op(), field + ".pose_op"));
    const std::vector<double>& q = items[k].joints();
    if (q.size() != hand.joints().size()) {
      throw std::invalid_argument(field + ".joints: " + std::to_string(q.size()) +
                                  " values for a hand of " +
                                  std::to_string(hand.joints().size()) + " joints");
    }
    for (double v : q) CheckFinite(v, field + ".joints");
    CheckFinite(items[k].quality_nts(), field + ".quality_nts");
    joints.push_back(Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<int>(q.size())));
  }
  set.items.resize(items.size());
  const auto rebuild = [&](int k) {
    const auto i = static_cast<std::size_t>(k);
    Hypothesis& h = set.items[i];
    // Without the single-hand epsilon of a task metric (a hull each, most of
    // the rebuild's time, and only reported): the agent's value is kept.
    h = RebuildHypothesis(hand, object, poses[i], joints[i], metric, /*with_epsilon=*/false);
    if (metric.is_epsilon()) {
      FillEpsilon(&h, metric);
    } else {
      h.epsilon = h.contacts.empty() ? 0.0 : items[i].quality_nts();
    }
  };
  if (pool != nullptr) {
    pool->ParallelFor(static_cast<int>(items.size()), rebuild);
  } else {
    for (int k = 0; k < static_cast<int>(items.size()); ++k) rebuild(k);
  }
  set.candidates = static_cast<int>(items.size());
  set.closed = static_cast<int>(items.size());
  ComputeEnvelope(&set);
  return set;
}

msg::ExecutedGrasp ToExecutedGraspMessage(const std::string& trial_id, std::uint32_t attempt,
                                          const std::string& agent_id, int index,
                                          const Hypothesis& executed, double postplan_seconds) {
  msg::ExecutedGrasp m;
  m.trial_id(trial_id);
  m.attempt(attempt);
  m.agent_id(agent_id);
  m.hypothesis_index(static_cast<std::uint32_t>(index));
  m.pose_op(dds::ToMsg(executed.pose));
  m.joints(std::vector<double>(executed.state.joints.data(),
                               executed.state.joints.data() + executed.state.joints.size()));
  for (std::size_t c = 0; c < executed.contacts.size(); ++c) {
    m.contacts().push_back(ToContactMessage(executed.contacts[c], executed.contact_links.at(c)));
  }
  m.postplan_s(postplan_seconds);
  return m;
}

msg::Observation ToObservationMessage(const std::string& trial_id, std::uint32_t attempt,
                                      const TrialSpec& spec, const ObservedGrasp& seen) {
  msg::Observation m;
  m.trial_id(trial_id);
  m.attempt(attempt);
  m.observed_agent(spec.agents.at(static_cast<std::size_t>(seen.observed_agent)).id);
  m.recipient(spec.agents.at(static_cast<std::size_t>(seen.recipient_agent)).id);
  m.pose_op(dds::ToMsg(seen.pose));
  m.has_contacts(spec.observation.model == ObservationModel::kContacts);
  for (const Contact& c : seen.contacts) m.contacts().push_back(ToContactMessage(c, "observed"));
  return m;
}

ObservedGrasp FromObservationMessage(const msg::Observation& message, const TrialSpec& spec) {
  ObservedGrasp seen;
  seen.observed_agent = AgentIndex(spec, message.observed_agent());
  seen.recipient_agent = AgentIndex(spec, message.recipient());
  if (seen.observed_agent < 0 || seen.recipient_agent < 0) {
    throw std::invalid_argument("observation: unknown agent '" + message.observed_agent() +
                                "' or '" + message.recipient() + "'");
  }
  seen.pose = PoseOf(message.pose_op(), "observation.pose_op");
  if (message.has_contacts()) {
    for (const msg::Contact& mc : message.contacts()) {
      Contact c;
      for (int i = 0; i < 3; ++i) {
        c.position[i] = mc.position()[static_cast<std::size_t>(i)];
        c.normal[i] = mc.normal()[static_cast<std::size_t>(i)];
        CheckFinite(c.position[i], "observation.contacts.position");
        CheckFinite(c.normal[i], "observation.contacts.normal");
      }
      seen.contacts.push_back(c);
    }
  }
  return seen;
}

msg::TrialResult ToTrialResultMessage(const TrialRecord& record, std::uint32_t attempt,
                                      const nlohmann::json& record_json) {
  msg::TrialResult m;
  m.trial_id(record.trial);
  m.attempt(attempt);
  m.status(record.status);
  m.reason(record.reason);
  for (const AgentRecord& a : record.agents) {
    m.agent_ids().push_back(a.id);
    m.choices().push_back(static_cast<std::uint32_t>(std::max(0, a.choice)));
    msg::AgentTiming t;
    t.agent_id(a.id);
    t.preplan_s(a.preplan_seconds);
    t.postplan_s(a.decide_seconds);
    m.timings().push_back(t);
  }
  if (record.status == "ok") {
    for (int g : record.verdict.go.tuple) m.go_choices().push_back(static_cast<std::uint32_t>(g));
    m.quality_ts(record.verdict.achieved.rho);
    m.quality_nts(record.verdict.achieved_epsilon);
    m.go_quality_ts(record.verdict.go.quality.rho);
    m.go_quality_nts(record.verdict.go_epsilon);
    m.percent_from_go(record.verdict.percent_from_go);
  }
  m.go_is_bound(false);
  m.wall_time_s(record.seconds);
  m.result_json(record_json.dump());
  return m;
}

}  // namespace cograsp
