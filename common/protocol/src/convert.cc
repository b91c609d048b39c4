#include "cograsp/protocol/convert.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <stdexcept>

#include "cograsp/config/config_path.h"
#include "cograsp/config/safe_id.h"
#include "cograsp/dds/pose.h"
#include "cograsp/planning/trial_cache.h"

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

msg::TrialSpec ToTrialSpecMessage(const TrialSpec& spec, std::uint32_t attempt,
                                  const Object& object, const std::vector<Hand>& hands) {
  msg::TrialSpec m;
  m.trial_id(spec.id);
  m.attempt(attempt);
  m.object_id(object.name());
  m.object_checksum(object.checksum());
  m.object_path(spec.object_path);
  // The placement travels as its ranges (the draw is PlacementOf of the seed);
  // pose_wo is the drawn pose, for a viewer.
  m.pose_wo(dds::ToMsg(PlacementPose(TrialPreplanner(spec), object.center())));
  m.placement_yaw_deg(spec.placement.yaw_deg);
  m.placement_offset_m(spec.placement.offset_m);
  m.metric(spec.metric);
  m.tasks_path(spec.tasks_path);
  // An epsilon trial needs no task library: without one its checksum is "".
  std::string tasks_checksum;
  try {
    tasks_checksum = FileChecksum(spec.tasks_path);
  } catch (const std::exception&) {
    if (!spec.metric_is_epsilon()) throw;
  }
  m.tasks_checksum(tasks_checksum);
  m.method(ToString(spec.method));
  m.p_success(spec.ps);
  for (std::size_t k = 0; k < spec.agents.size(); ++k) {
    msg::AgentSlot slot;
    slot.agent_id(spec.agents[k].id);
    slot.hand_id(hands.at(k).name());
    slot.hand_checksum(hands.at(k).checksum());
    slot.preplan_seed_agent(static_cast<std::uint32_t>(PreplanSeedAgent(spec, static_cast<int>(k))));
    m.agents().push_back(slot);
  }
  msg::ObservationModel o;
  o.kind(ToString(spec.observation.model));
  o.sigma_position_m(spec.observation.sigma_position);
  o.sigma_rotation_deg(spec.observation.sigma_rotation_deg);
  o.sigma_contact_m(spec.observation.sigma_contact);
  m.observation(o);
  m.seed(spec.seed);
  m.num_hypotheses(static_cast<std::uint32_t>(spec.hypotheses));
  msg::PreplannerParams p;
  p.kind(spec.preplanner.kind);
  p.rings(static_cast<std::uint32_t>(spec.preplanner.rings));
  p.samples_per_ring(static_cast<std::uint32_t>(spec.preplanner.samples_per_ring));
  p.rolls(static_cast<std::uint32_t>(spec.preplanner.rolls));
  p.density(spec.preplanner.density);
  p.standoffs_m(spec.preplanner.standoffs);
  p.jitter(spec.preplanner.jitter);
  m.preplanner(p);
  m.monte_carlo_samples(static_cast<std::uint32_t>(spec.monte_carlo_samples));
  m.prune(spec.prune);
  msg::TrialTimeouts t;
  t.discovery_s(spec.timeouts.discovery);
  t.preplan_s(spec.timeouts.preplan);
  t.turn_s(spec.timeouts.turn);
  m.timeouts(t);
  return m;
}

std::string LocalConfigPath(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) return path;
  const std::size_t at = path.rfind("config/");
  if (at != std::string::npos && (at == 0 || path[at - 1] == '/')) {
    const std::string found = FindConfigFile(path.substr(at));
    if (!found.empty()) return found;
  }
  return path;
}

namespace {

// @p spec with the message's time-outs. @throws TrialError on a bad one.
TrialSpec WithTimeouts(const msg::TrialSpec& message, TrialSpec spec) {
  const auto positive = [&](double v, const std::string& field) {
    if (!std::isfinite(v) || v <= 0.0) {
      throw TrialError(spec.source + ": timeouts." + field + ": expected a finite number above 0");
    }
    return v;
  };
  spec.timeouts.discovery = positive(message.timeouts().discovery_s(), "discovery_s");
  spec.timeouts.preplan = positive(message.timeouts().preplan_s(), "preplan_s");
  spec.timeouts.turn = positive(message.timeouts().turn_s(), "turn_s");
  return spec;
}

}  // namespace

TrialSpec FromTrialSpecMessage(const msg::TrialSpec& message,
                               const std::map<std::string, std::string>& hand_paths) {
  const std::string where = "trial spec '" + message.trial_id() + "'";
  const auto fail = [&](const std::string& field, const std::string& problem) {
    throw TrialError(where + ": " + field + ": " + problem);
  };
  const auto non_negative = [&](double v, const std::string& field) {
    if (!std::isfinite(v) || v < 0.0) fail(field, "expected a finite number of at least 0");
  };
  const auto count = [&](std::uint32_t v, const std::string& field) {
    if (v < 1 || v > static_cast<std::uint32_t>(std::numeric_limits<int>::max())) {
      fail(field, "expected an integer of at least 1");
    }
    return static_cast<int>(v);
  };
  TrialSpec t;
  t.source = where;
  if (!IsValidId(message.trial_id())) fail("trial_id", IdProblem(message.trial_id()));
  t.id = message.trial_id();
  t.object_path = LocalConfigPath(message.object_path());
  t.metric = message.metric();
  if (t.metric.empty()) fail("metric", "empty (a task name or NTS)");
  if (message.method() == "DI") {
    t.method = Method::kDI;
  } else if (message.method() == "DA") {
    t.method = Method::kDA;
  } else if (message.method() == "DE") {
    t.method = Method::kDE;
  } else {
    fail("method", "unknown method '" + message.method() + "' (DI, DA or DE)");
  }
  t.ps = message.p_success();
  if (!std::isfinite(t.ps) || t.ps <= 0.0 || t.ps > 1.0) fail("p_success", "expected (0, 1]");
  t.seed = message.seed();
  t.hypotheses = count(message.num_hypotheses(), "num_hypotheses");
  const msg::PreplannerParams& p = message.preplanner();
  if (p.kind() != "primitive" && p.kind() != "trajectory") {
    fail("preplanner.kind", "unknown pre-planner '" + p.kind() + "' (primitive or trajectory)");
  }
  t.preplanner.kind = p.kind();
  t.preplanner.rings = count(p.rings(), "preplanner.rings");
  t.preplanner.samples_per_ring = count(p.samples_per_ring(), "preplanner.samples_per_ring");
  t.preplanner.rolls = count(p.rolls(), "preplanner.rolls");
  if (!std::isfinite(p.density()) || p.density() <= 0.0) fail("preplanner.density", "expected > 0");
  t.preplanner.density = p.density();
  if (p.standoffs_m().empty() || p.standoffs_m().size() > 16) {
    fail("preplanner.standoffs_m", "expected 1 to 16 values");
  }
  for (double d : p.standoffs_m()) non_negative(d, "preplanner.standoffs_m");
  t.preplanner.standoffs = p.standoffs_m();
  t.preplanner.jitter = p.jitter();
  if (!std::isfinite(message.placement_yaw_deg()) || message.placement_yaw_deg() < 0.0 ||
      message.placement_yaw_deg() > 180.0) {
    fail("placement_yaw_deg", "expected [0, 180]");
  }
  if (!std::isfinite(message.placement_offset_m()) || message.placement_offset_m() < 0.0 ||
      message.placement_offset_m() > 1.0) {
    fail("placement_offset_m", "expected [0, 1]");
  }
  t.placement.yaw_deg = message.placement_yaw_deg();
  t.placement.offset_m = message.placement_offset_m();
  const msg::ObservationModel& o = message.observation();
  if (o.kind() == "pose") {
    t.observation.model = ObservationModel::kPose;
  } else if (o.kind() == "contacts") {
    t.observation.model = ObservationModel::kContacts;
  } else {
    fail("observation.kind", "unknown model '" + o.kind() + "' (pose or contacts)");
  }
  non_negative(o.sigma_position_m(), "observation.sigma_position_m");
  non_negative(o.sigma_rotation_deg(), "observation.sigma_rotation_deg");
  non_negative(o.sigma_contact_m(), "observation.sigma_contact_m");
  t.observation.sigma_position = o.sigma_position_m();
  t.observation.sigma_rotation_deg = o.sigma_rotation_deg();
  t.observation.sigma_contact = o.sigma_contact_m();
  std::set<std::string> ids;
  for (std::size_t k = 0; k < message.agents().size(); ++k) {
    const std::string& id = message.agents()[k].agent_id();
    const std::string field = "agents[" + std::to_string(k) + "].agent_id";
    if (!IsValidId(id)) fail(field, IdProblem(id));
    if (!ids.insert(id).second) fail(field, "duplicate agent id '" + id + "'");
    AgentSpec a;
    a.id = id;
    const std::uint32_t seed_agent = message.agents()[k].preplan_seed_agent();
    if (seed_agent > k) fail(field.substr(0, field.rfind('.')) + ".preplan_seed_agent", "must be <= its own index");
    a.preplan_seed_agent = static_cast<int>(seed_agent);
    const auto local = hand_paths.find(id);
    if (local != hand_paths.end()) a.hand_path = local->second;
    t.agents.push_back(a);
  }
  if (t.agents.size() < 2) fail("agents", "at least two agents are needed");
  t.monte_carlo_samples = count(message.monte_carlo_samples(), "monte_carlo_samples");
  t.prune = message.prune();
  t.tasks_path = LocalConfigPath(message.tasks_path());
  if (t.metric_is_epsilon() && message.tasks_checksum().empty()) return WithTimeouts(message, t);
  std::string checksum;
  try {
    checksum = FileChecksum(t.tasks_path);
  } catch (const std::exception& e) {
    fail("tasks_path", e.what());
  }
  if (checksum != message.tasks_checksum()) {
    fail("tasks_checksum", t.tasks_path + " has checksum " + checksum + ", the trial's is " +
                               message.tasks_checksum());
  }
  return WithTimeouts(message, t);
}

msg::DecisionReport ToDecisionReport(const PostPlanningDecision& decision, int hypotheses,
                                     int candidates, double preplan_seconds,
                                     double decide_seconds,
                                     const std::vector<double>& observation_latencies) {
  msg::DecisionReport r;
  r.choice(decision.index);
  r.score(decision.score);
  r.evaluations(decision.evaluations);
  r.exact(decision.exact);
  r.monte_carlo_samples(static_cast<std::uint32_t>(std::max(0, decision.samples)));
  r.hypotheses(static_cast<std::uint32_t>(std::max(0, hypotheses)));
  r.candidates(static_cast<std::uint32_t>(std::max(0, candidates)));
  r.preplan_s(preplan_seconds);
  r.decide_s(decide_seconds);
  std::vector<double> lat = observation_latencies;
  std::sort(lat.begin(), lat.end());
  r.has_observation_latency(!lat.empty());
  r.observation_latency_s(lat.empty() ? 0.0 : lat[lat.size() / 2]);
  return r;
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
  for (const Hypothesis& h : set.items) set.force_closure += h.epsilon > 0.0 ? 1 : 0;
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
                                      const std::map<std::string, double>& observation_latencies) {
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
    const auto latency = observation_latencies.find(a.id);
    t.observation_latency_s(latency == observation_latencies.end() ? 0.0 : latency->second);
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
  // GO is ArgMaxTuple's exact optimum (pruning only skips tuples that cannot win).
  m.go_is_bound(false);
  m.wall_time_s(record.seconds);
  return m;
}

}  // namespace cograsp
