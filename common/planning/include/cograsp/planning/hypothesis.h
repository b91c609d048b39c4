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

/// A pose as the 7 doubles messages carry: [x, y, z, qw, qx, qy, qz], qw >= 0.
using PoseVector = Eigen::Matrix<double, 7, 1>;

/// The 7 numbers of a pose.
PoseVector ToPoseVector(const Eigen::Isometry3d& X);

/// The pose of 7 numbers (quaternion normalised). Every process rebuilds poses
/// with this one function, so that a pose sent as a PoseVector is the same
/// matrix, to the last bit, on both sides.
Eigen::Isometry3d FromPoseVector(const PoseVector& v);

/// One grasp of one hand on the object.
struct Hypothesis {
  PoseVector pose;                         ///< the palm pose as sent; state.X_OP is built from it.
  HandState state;                         ///< palm pose X_OP and joint values after closing.
  std::vector<Contact> contacts;           ///< on the object surface, inward normals.
  std::vector<std::string> contact_links;  ///< the link of each contact.
  WrenchMatrix wrenches;                   ///< primitive wrenches of the contacts.
  SupportTable support;                    ///< h_W over GraspMetric::Directions().
  JointQuality single;                     ///< single-hand quality under the trial's metric.
  double epsilon = 0.0;                    ///< single-hand epsilon (NTS), reported.
  Eigen::Vector3d reach_center = Eigen::Vector3d::Zero();  ///< palm origin (object frame).
};

/// Builds a hypothesis from explicit contacts: wrenches in the object's frame
/// with the object's friction if it has one, else the hand's; epsilon too.
/// The palm pose is made canonical (FromPoseVector(ToPoseVector(X_OP))).
/// With @p with_epsilon false, epsilon is left for FillEpsilon (it costs a
/// hull: pre-planners compute it only for the hypotheses they keep).
Hypothesis MakeHypothesis(const Hand& hand, const Object& object, const HandState& state,
                          std::vector<Contact> contacts, std::vector<std::string> links,
                          const GraspMetric& metric, bool with_epsilon = true);

/// Sets h->epsilon from its wrenches (0 without contacts).
void FillEpsilon(Hypothesis* h, const GraspMetric& metric);

/// Builds the hypothesis of a closed hand at a canonical pose: contacts from
/// FindContacts at (FromPoseVector(pose), joints). The agent after closing and
/// the referee from a Hypotheses message both call this, so both hold the very
/// same contacts.
Hypothesis RebuildHypothesis(const Hand& hand, const Object& object, const PoseVector& pose,
                             const Eigen::VectorXd& joints, const GraspMetric& metric,
                             bool with_epsilon = true);

/// The hypotheses of one agent, with its hand.
struct HypothesisSet {
  const Hand* hand = nullptr;     ///< the hand they were planned with (not owned).
  std::vector<Hypothesis> items;  ///< best first.
  int candidates = 0;             ///< poses the pre-planner tried.
  int closed = 0;                 ///< distinct closed grasps with at least one contact.
  int force_closure = 0;          ///< of the items, single-hand force closure (epsilon > 0).
  SupportTable envelope;          ///< element-wise max of the items' support tables.
};

/// Fills @p set->envelope from its items.
void ComputeEnvelope(HypothesisSet* set);

/// Whether two hands at two hypotheses collide (bounding spheres first, then FCL).
bool HypothesesCollide(const Hand& hand_a, const Hypothesis& a, const Hand& hand_b,
                       const Hypothesis& b);

}  // namespace cograsp
