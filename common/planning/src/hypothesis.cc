#include "cograsp/planning/hypothesis.h"

#include <limits>

#include "cograsp/model/collision.h"

namespace cograsp {

Hypothesis MakeHypothesis(const Hand& hand, const Object& object, const HandState& state,
                          std::vector<Contact> contacts, std::vector<std::string> links,
                          const GraspMetric& metric) {
  Hypothesis h;
  h.state = state;
  const double mu = object.friction().value_or(hand.friction());
  for (Contact& c : contacts) c.friction = mu;
  h.contacts = std::move(contacts);
  h.contact_links = std::move(links);
  h.reach_center = state.X_OP.translation();
  h.wrenches = PrimitiveWrenches(h.contacts, object.frame());
  if (h.contacts.empty()) {
    h.support = SupportTable::Constant(GraspMetric::Directions().cols(),
                                       -std::numeric_limits<double>::infinity());
    h.single = {0.0, -std::numeric_limits<double>::infinity(), JointStatus::kNotClosure};
    return h;
  }
  h.support = metric.Support(h.wrenches);
  h.single = metric.Evaluate(h.wrenches);
  h.epsilon = metric.is_epsilon() ? h.single.rho : ComputeEpsilon(h.wrenches).epsilon;
  return h;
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
