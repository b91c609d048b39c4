#include "cograsp/model/grasp.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "cograsp/model/collision.h"
#include "fcl_util.h"

namespace cograsp {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

// A touching link whose distance shrinks by less than this over a probe step slides
// along (or turns away from) the surface rather than pushing into it (m).
constexpr double kSlideTolerance = 1e-6;

// Approach rounds of ApproachAndGrasp before it settles for the last grasp.
constexpr int kMaxApproachRounds = 8;

// Closing one DOF: the joints it drives, which of them are frozen, and the links
// that move with it.
class DofCloser {
 public:
  DofCloser(const Hand& hand, const Object& object, const GraspOptions& options, int dof,
            HandState* state, std::vector<bool>* frozen)
      : hand_(hand), object_(object), options_(options), dof_(hand.dofs()[dof]),
        state_(*state), frozen_(*frozen) {
    for (size_t l = 0; l < hand.links().size(); ++l) {
      if (hand.links()[l].geometries.empty()) continue;
      for (int j : hand.ChainJoints(static_cast<int>(l))) {
        if (hand.joints()[j].dof == dof) {
          links_.push_back(static_cast<int>(l));
          break;
        }
      }
    }
  }

  void Close() {
    double value = state_.joints[dof_.driver];
    const double direction = dof_.closed >= value ? 1.0 : -1.0;
    for (int iteration = 0; iteration < 2000; ++iteration) {
      const std::vector<int> active = ActiveLinks();
      const double remaining = std::abs(dof_.closed - value);
      if (active.empty() || remaining < 1e-12) return;
      const std::vector<Isometry3d> X_OL = hand_.LinkPoses(state_);
      double safe_step = kUnbounded;
      bool froze = false;
      for (int l : active) {
        const double d = LinkObjectDistance(hand_.links()[l], X_OL[l], object_, false).distance;
        if (d <= options_.freeze_distance) {
          // A touching link stops only if closing pushes it into the object; one
          // that turns away (its back on the surface) moves on.
          if (MovesInto(l, d, value, direction)) {
            Freeze(l);
            froze = true;
          } else {
            safe_step = 0.0;  // it is on the surface: every step is checked.
          }
          continue;
        }
        safe_step = std::min(safe_step, (d - 0.5 * options_.freeze_distance) / Speed(l));
      }
      if (froze) continue;
      double max_speed = 0.0;
      for (int l : active) max_speed = std::max(max_speed, Speed(l));
      const double min_step = options_.min_travel / max_speed;
      const double step = std::min(std::max(safe_step, min_step), remaining);
      const double next = value + direction * step;
      // A step within the conservative bound cannot collide; only longer ones are checked.
      if (step > safe_step && ActiveCollide(JointsAt(next))) {
        value = Bisect(value, next);
      } else {
        value = next;
      }
      state_.joints = JointsAt(value);
    }
  }

 private:
  // Links still moving: some joint of this DOF in their chain is not frozen.
  std::vector<int> ActiveLinks() const {
    std::vector<int> active;
    for (int l : links_) {
      for (int j : hand_.ChainJoints(l)) {
        if (hand_.joints()[j].dof == DofIndex() && !frozen_[j]) {
          active.push_back(l);
          break;
        }
      }
    }
    return active;
  }

  int DofIndex() const { return hand_.joints()[dof_.driver].dof; }

  // Whether a step of min_travel / 5 of link @p l (at distance @p d) toward the
  // closed limit brings it closer to the object or into it.
  bool MovesInto(int l, double d, double value, double direction) const {
    const double probe = 0.2 * options_.min_travel / Speed(l);
    const double remaining = std::abs(dof_.closed - value);
    HandState trial{state_.X_OP, JointsAt(value + direction * std::min(probe, remaining))};
    const Isometry3d X_OL = hand_.LinkPoses(trial)[l];
    if (LinkCollidesWithObject(hand_.links()[l], X_OL, object_, false)) return true;
    return LinkObjectDistance(hand_.links()[l], X_OL, object_, false).distance <
           d - kSlideTolerance;
  }

  void Freeze(int link) {
    if (dof_.freeze == FreezeMode::kDof) {
      for (int j : dof_.joints) frozen_[j] = true;
      return;
    }
    for (int j : hand_.ChainJoints(link)) {
      if (hand_.joints()[j].dof == DofIndex()) frozen_[j] = true;
    }
  }

  // Bound on how far any point of @p link moves per unit of DOF value.
  double Speed(int link) const {
    double speed = 0.0;
    for (int j : hand_.ChainJoints(link)) {
      const HandJoint& joint = hand_.joints()[j];
      if (joint.dof != DofIndex() || frozen_[j]) continue;
      const double arm = joint.type == HandJoint::Type::kPrismatic ? 1.0 : hand_.LeverArm(j, link);
      speed += std::abs(joint.ratio) * arm;
    }
    return std::max(speed, 1e-9);
  }

  // Joint values with the DOF at @p value; frozen joints keep theirs.
  Eigen::VectorXd JointsAt(double value) const {
    Eigen::VectorXd q = state_.joints;
    for (int j : dof_.joints) {
      if (frozen_[j]) continue;
      const HandJoint& joint = hand_.joints()[j];
      q[j] = std::clamp(joint.offset + joint.ratio * value, joint.lower, joint.upper);
    }
    return q;
  }

  bool ActiveCollide(const Eigen::VectorXd& q) const {
    HandState trial{state_.X_OP, q};
    const std::vector<Isometry3d> X_OL = hand_.LinkPoses(trial);
    for (int l : ActiveLinks()) {
      if (LinkCollidesWithObject(hand_.links()[l], X_OL[l], object_, false)) return true;
    }
    return false;
  }

  double MinActiveDistance(const Eigen::VectorXd& q) const {
    HandState trial{state_.X_OP, q};
    const std::vector<Isometry3d> X_OL = hand_.LinkPoses(trial);
    double best = kUnbounded;
    for (int l : ActiveLinks()) {
      best = std::min(best,
                      LinkObjectDistance(hand_.links()[l], X_OL[l], object_, false).distance);
    }
    return best;
  }

  // @p free is collision free, @p hit is not: the largest value toward @p hit that is
  // free and within freeze_distance of the object (or as close as 1e-10 allows).
  double Bisect(double free, double hit) const {
    for (int k = 0; k < 60 && std::abs(hit - free) > 1e-10; ++k) {
      const double mid = 0.5 * (free + hit);
      const Eigen::VectorXd q = JointsAt(mid);
      if (ActiveCollide(q)) {
        hit = mid;
        continue;
      }
      free = mid;
      if (MinActiveDistance(q) <= options_.freeze_distance) break;
    }
    return free;
  }

  const Hand& hand_;
  const Object& object_;
  const GraspOptions& options_;
  const HandDof& dof_;
  HandState& state_;
  std::vector<bool>& frozen_;
  std::vector<int> links_;
};

// The extreme points of a contact region (DESIGN §5.2).
std::vector<SurfacePoint> ExtremePoints(const std::vector<SurfacePoint>& region,
                                        const SurfacePoint& nearest, double min_extent) {
  if (region.size() < 2) return {nearest};
  Vector3d mean = Vector3d::Zero();
  for (const SurfacePoint& p : region) mean += p.position;
  mean /= static_cast<double>(region.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const SurfacePoint& p : region) {
    covariance += (p.position - mean) * (p.position - mean).transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(covariance);
  const Vector3d e1 = eig.eigenvectors().col(2), e2 = eig.eigenvectors().col(1);
  double lo1 = kUnbounded, hi1 = -kUnbounded, lo2 = kUnbounded, hi2 = -kUnbounded;
  for (const SurfacePoint& p : region) {
    const double u = (p.position - mean).dot(e1), v = (p.position - mean).dot(e2);
    lo1 = std::min(lo1, u);
    hi1 = std::max(hi1, u);
    lo2 = std::min(lo2, v);
    hi2 = std::max(hi2, v);
  }
  if (hi1 - lo1 < min_extent) return {nearest};
  std::vector<Vector3d> directions;
  if (hi2 - lo2 < min_extent) {
    directions = {e1, -e1};
  } else {
    directions = {e1 + e2, e1 - e2, -e1 + e2, -e1 - e2};
  }
  std::vector<size_t> chosen;
  for (const Vector3d& dir : directions) {
    size_t best = 0;
    for (size_t i = 1; i < region.size(); ++i) {
      if (region[i].position.dot(dir) > region[best].position.dot(dir)) best = i;
    }
    bool duplicate = false;
    for (size_t c : chosen) {
      duplicate |= (region[c].position - region[best].position).norm() < 0.25 * min_extent;
    }
    if (!duplicate) chosen.push_back(best);
  }
  std::vector<SurfacePoint> out;
  for (size_t c : chosen) out.push_back(region[c]);
  return out;
}

}  // namespace

std::string ToString(GraspStatus status) {
  switch (status) {
    case GraspStatus::kOk: return "ok";
    case GraspStatus::kStartInCollision: return "start_in_collision";
    case GraspStatus::kNoContact: return "no_contact";
  }
  return "unknown";
}

std::vector<Contact> GraspResult::Contacts() const {
  std::vector<Contact> out;
  out.reserve(contacts.size());
  for (const HandContact& c : contacts) out.push_back(c.contact);
  return out;
}

std::vector<HandContact> FindContacts(const Hand& hand, const Object& object,
                                      const HandState& state, const GraspOptions& options) {
  const std::vector<Isometry3d> X_OL = hand.LinkPoses(state);
  const double mu = object.friction().value_or(hand.friction());
  std::vector<HandContact> contacts;
  for (size_t l = 0; l < hand.links().size(); ++l) {
    const HandLink& link = hand.links()[l];
    if (link.geometries.empty()) continue;
    const LinkDistance d = LinkObjectDistance(link, X_OL[l], object);
    if (d.distance >= options.contact_distance) continue;
    std::vector<SurfacePoint> region;
    SurfacePoint nearest;
    nearest.signed_distance = std::numeric_limits<double>::infinity();
    for (const Vector3d& s_L : link.samples_L) {
      SurfacePoint p;
      if (object.ClosestPointWithin(X_OL[l] * s_L, options.contact_distance, &p)) {
        region.push_back(p);
        if (std::abs(p.signed_distance) < std::abs(nearest.signed_distance)) nearest = p;
      }
    }
    // Spheres touch at the point of the surface nearest their centre, which the
    // samples only approximate.
    for (const LinkGeometry& g : link.geometries) {
      if (g.shape != LinkGeometry::Shape::kSphere) continue;
      const SurfacePoint p = object.ClosestPoint((X_OL[l] * g.X_LG).translation());
      if (std::abs(p.signed_distance - g.radius) < options.contact_distance) {
        nearest = p;
        nearest.signed_distance -= g.radius;
        region.push_back(nearest);
      }
    }
    if (region.empty()) {
      // Touching between samples (e.g. crossed edges): FCL's nearest point, if valid.
      for (const LinkGeometry& g : link.geometries) {
        Vector3d p;
        if (internal::FclNearestObjectPoint(g, X_OL[l], object, &p)) {
          nearest = object.ClosestPoint(p);
          region.push_back(nearest);
          break;
        }
      }
    }
    if (region.empty()) continue;
    for (const SurfacePoint& p : ExtremePoints(region, nearest, options.region_min_extent)) {
      HandContact c;
      c.contact.position = p.position;
      c.contact.normal = p.normal;
      c.contact.friction = mu;
      c.contact.cone_edges = options.cone_edges;
      c.link = link.name;
      c.link_index = static_cast<int>(l);
      contacts.push_back(c);
    }
  }
  return contacts;
}

GraspResult AutoGrasp(const Hand& hand, const Object& object, const HandState& start,
                      const GraspOptions& options) {
  GraspResult result;
  result.state = start;
  if (HandCollidesWithObject(hand, start, object)) {
    result.status = GraspStatus::kStartInCollision;
    return result;
  }
  std::vector<bool> frozen(hand.joints().size(), false);
  for (size_t d = 0; d < hand.dofs().size(); ++d) {
    if (!hand.dofs()[d].closes) continue;
    DofCloser(hand, object, options, static_cast<int>(d), &result.state, &frozen).Close();
  }
  result.contacts = FindContacts(hand, object, result.state, options);
  result.status = result.contacts.empty() ? GraspStatus::kNoContact : GraspStatus::kOk;
  return result;
}

GraspResult AutoGrasp(const Hand& hand, const Object& object, const Isometry3d& X_OP,
                      const GraspOptions& options) {
  return AutoGrasp(hand, object, hand.MakeState(X_OP, options.preshape), options);
}

ApproachResult ApproachToContact(const Hand& hand, const Object& object, const HandState& start,
                                 const GraspOptions& options) {
  const Vector3d direction = start.X_OP.rotation() * hand.approach_axis();
  auto at = [&](double travel) {
    HandState s = start;
    s.X_OP.pretranslate(travel * direction);
    return s;
  };
  double travel = 0.0;
  bool touched = false;
  for (int iteration = 0; iteration < 1000 && travel < options.approach_max_travel; ++iteration) {
    const double d = HandObjectDistance(hand, at(travel), object);
    if (d <= options.freeze_distance) {
      touched = true;
      break;
    }
    const double step = std::min(std::max(d - 0.5 * options.freeze_distance, options.min_travel),
                                 options.approach_max_travel - travel);
    double next = travel + step;
    if (HandCollidesWithObject(hand, at(next), object)) {
      double free = travel, hit = next;
      for (int k = 0; k < 60 && hit - free > 1e-10; ++k) {
        const double mid = 0.5 * (free + hit);
        if (HandCollidesWithObject(hand, at(mid), object)) {
          hit = mid;
        } else {
          free = mid;
          if (HandObjectDistance(hand, at(mid), object) <= options.freeze_distance) break;
        }
      }
      next = free;
    }
    travel = next;
  }
  ApproachResult result;
  result.state = at(travel);
  result.travel = travel;
  result.touched = touched || HandObjectDistance(hand, result.state, object) <= options.freeze_distance;
  if (!result.touched) return result;
  const std::vector<Isometry3d> X_OL = hand.LinkPoses(result.state);
  for (size_t l = 0; l < hand.links().size(); ++l) {
    if (hand.links()[l].geometries.empty()) continue;
    if (LinkObjectDistance(hand.links()[l], X_OL[l], object).distance < options.contact_distance) {
      result.touching.push_back(static_cast<int>(l));
    }
  }
  return result;
}

namespace {

// Whether any of @p links is within contact_distance of the object at @p state.
bool AnyTouches(const Hand& hand, const Object& object, const HandState& state,
                const std::vector<int>& links, const GraspOptions& options) {
  const std::vector<Isometry3d> X_OL = hand.LinkPoses(state);
  for (int l : links) {
    if (LinkObjectDistance(hand.links()[l], X_OL[l], object).distance < options.contact_distance) {
      return true;
    }
  }
  return false;
}

// AutoGrasp from the approach's contact; while the links that ended the approach
// have turned away, approach again (fingers as they are) and close again.
GraspResult CloseInContact(const Hand& hand, const Object& object, ApproachResult contact,
                           const GraspOptions& options) {
  GraspResult grasp;
  for (int round = 0; round < kMaxApproachRounds; ++round) {
    grasp = AutoGrasp(hand, object, contact.state, options);
    if (grasp.status != GraspStatus::kOk ||
        AnyTouches(hand, object, grasp.state, contact.touching, options)) {
      return grasp;
    }
    ApproachResult again = ApproachToContact(hand, object, grasp.state, options);
    if (!again.touched) return grasp;  // nothing ahead: the fingers hold what they hold.
    contact = std::move(again);
  }
  return grasp;
}

}  // namespace

std::vector<GraspResult> ApproachAndGraspAtStandoffs(const Hand& hand, const Object& object,
                                                     const Isometry3d& X_OP_start,
                                                     const std::vector<double>& standoffs,
                                                     const GraspOptions& options) {
  const HandState start = hand.MakeState(X_OP_start, options.preshape);
  GraspResult failed;
  failed.state = start;
  if (HandCollidesWithObject(hand, start, object)) {
    failed.status = GraspStatus::kStartInCollision;
    return std::vector<GraspResult>(standoffs.size(), failed);
  }
  const ApproachResult contact = ApproachToContact(hand, object, start, options);
  if (!contact.touched) return std::vector<GraspResult>(standoffs.size(), failed);
  const Vector3d direction = X_OP_start.rotation() * hand.approach_axis();
  std::vector<GraspResult> grasps;
  grasps.reserve(standoffs.size());
  for (const double standoff : standoffs) {
    if (standoff <= 0.0) {
      grasps.push_back(CloseInContact(hand, object, contact, options));
      continue;
    }
    HandState back = contact.state;
    back.X_OP.pretranslate(-std::min(standoff, contact.travel) * direction);
    grasps.push_back(AutoGrasp(hand, object, back, options));
  }
  return grasps;
}

GraspResult ApproachAndGrasp(const Hand& hand, const Object& object, const Isometry3d& X_OP_start,
                             const GraspOptions& options) {
  return ApproachAndGraspAtStandoffs(hand, object, X_OP_start, {0.0}, options).front();
}

}  // namespace cograsp
