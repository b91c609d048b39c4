#include "cograsp/planning/hypothesis.h"

#include <limits>

#include "cograsp/model/collision.h"
#include "cograsp/model/grasp.h"
#include "cograsp/model/pose.h"

namespace cograsp {

PoseVector ToPoseVector(const Eigen::Isometry3d& X) {
  PoseVector v;
  v.head<3>() = X.translation();
  v.tail<4>() = QuaternionWxyz(X);
  return v;
}

Eigen::Isometry3d FromPoseVector(const PoseVector& v) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(v[3], v[4], v[5], v[6]).normalized().toRotationMatrix();
  X.translation() = v.head<3>();
  return X;
}

Hypothesis RebuildHypothesis(const Hand& hand, const Object& object, const PoseVector& pose,
                             const Eigen::VectorXd& joints, const GraspMetric& metric,
                             bool with_epsilon) {
  HandState state;
  state.X_OP = FromPoseVector(pose);
  state.joints = joints;
  std::vector<Contact> contacts;
  std::vector<std::string> links;
  for (const HandContact& c : FindContacts(hand, object, state)) {
    contacts.push_back(c.contact);
    links.push_back(c.link);
  }
  Hypothesis h = MakeHypothesis(hand, object, state, std::move(contacts), std::move(links), metric,
                                with_epsilon);
  h.pose = pose;  // exactly what was given, even if it was not canonical.
  h.state.X_OP = state.X_OP;
  return h;
}

Hypothesis MakeHypothesis(const Hand& hand, const Object& object, const HandState& state,
                          std::vector<Contact> contacts, std::vector<std::string> links,
                          const GraspMetric& metric, bool with_epsilon) {
  Hypothesis h;
  h.pose = ToPoseVector(state.X_OP);
  h.state = state;
  h.state.X_OP = FromPoseVector(h.pose);
  const double mu = object.friction().value_or(hand.friction());
  for (Contact& c : contacts) c.friction = mu;
  h.contacts = std::move(contacts);
  h.contact_links = std::move(links);
  h.reach_center = h.state.X_OP.translation();
  h.wrenches = PrimitiveWrenches(h.contacts, object.frame());
  if (h.contacts.empty()) {
    h.support = SupportTable::Constant(GraspMetric::Directions().cols(),
                                       -std::numeric_limits<double>::infinity());
    h.single = {0.0, -std::numeric_limits<double>::infinity(), JointStatus::kNotClosure};
    return h;
  }
  h.support = metric.Support(h.wrenches);
  h.single = metric.Evaluate(h.wrenches);
  if (with_epsilon) FillEpsilon(&h, metric);
  return h;
}

void FillEpsilon(Hypothesis* h, const GraspMetric& metric) {
  if (h->contacts.empty()) {
    h->epsilon = 0.0;
  } else {
    h->epsilon = metric.is_epsilon() ? h->single.rho : ComputeEpsilon(h->wrenches).epsilon;
  }
}

void ComputeEnvelope(HypothesisSet* set) {
  set->envelope = SupportTable::Constant(GraspMetric::Directions().cols(),
                                         -std::numeric_limits<double>::infinity());
  for (const Hypothesis& h : set->items) set->envelope = set->envelope.cwiseMax(h.support);
}

bool HypothesesCollide(const Hand& hand_a, const Hypothesis& a, const Hand& hand_b,
                       const Hypothesis& b) {
  const double gap = (a.reach_center - b.reach_center).norm();
  if (gap > hand_a.reach() + hand_b.reach()) return false;
  return HandsCollide(hand_a, a.state, hand_b, b.state);
}

}  // namespace cograsp
