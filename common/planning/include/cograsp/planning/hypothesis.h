#pragma once
/// @file Grasp hypotheses: a hand closed on the object at one palm pose, with
/// everything the pair engine needs cached (contacts, wrenches, support table).

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cograsp/model/hand.h"
#include "cograsp/model/object.h"
#include "cograsp/planning/joint_quality.h"
#include "cograsp/planning/metric.h"
#include "cograsp/quality/contact.h"

namespace cograsp {

/// One grasp of one hand on the object.
struct Hypothesis {
  HandState state;                         ///< palm pose X_OP and joint values after closing.
  std::vector<Contact> contacts;           ///< on the object surface, inward normals.
  std::vector<std::string> contact_links;  ///< the link of each contact.
  WrenchMatrix wrenches;                   ///< primitive wrenches of the contacts.
  SupportTable support;                    ///< h_W over GraspMetric::Directions().
  JointQuality single;                     ///< single-hand quality under the trial's metric.
  double epsilon = 0.0;                    ///< single-hand epsilon (NTS), reported.
  Eigen::Vector3d reach_center = Eigen::Vector3d::Zero();  ///< palm origin (object frame).
};

/// Builds a hypothesis from a closed hand: wrenches in the object's frame with
/// the object's friction if it has one, else the hand's. Computes epsilon too.
Hypothesis MakeHypothesis(const Hand& hand, const Object& object, const HandState& state,
                          std::vector<Contact> contacts, std::vector<std::string> links,
                          const GraspMetric& metric);

/// The hypotheses of one agent, with its hand.
struct HypothesisSet {
  const Hand* hand = nullptr;     ///< the hand they were planned with (not owned).
  std::vector<Hypothesis> items;  ///< best first.
  int candidates = 0;             ///< poses the pre-planner tried.
  int closed = 0;                 ///< of those, grasps with at least one contact.
  SupportTable envelope;          ///< element-wise max of the items' support tables.
};

/// Fills @p set->envelope from its items.
void ComputeEnvelope(HypothesisSet* set);

/// Whether two hands at two hypotheses collide (bounding spheres first, then FCL).
bool HypothesesCollide(const Hand& hand_a, const Hypothesis& a, const Hand& hand_b,
                       const Hypothesis& b);

}  // namespace cograsp
