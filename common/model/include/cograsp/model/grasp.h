#pragma once
/// @file Grasp simulation (DESIGN §5.2): auto-grasp with freeze-on-contact and
/// breakaway, approach along the palm axis, contact extraction. All functions are
/// safe to call from several threads at once on the same const Hand and Object.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cograsp/model/hand.h"
#include "cograsp/model/object.h"
#include "cograsp/quality/contact.h"

namespace cograsp {

/// Parameters of the simulation; the defaults follow DESIGN §5.2.
struct GraspOptions {
  std::string preshape;            ///< Starting preshape for the X_OP overloads ("" = open).
  double freeze_distance = 1e-4;   ///< A link stops within this distance of the surface (m).
  double contact_distance = 2e-4;  ///< Link–object pairs closer than this are contacts (m).
  double min_travel = 5e-4;        ///< Smallest step, as travel of the fastest link point (m).
  int cone_edges = 8;              ///< Friction-cone edges of the produced contacts.
  /// Contact regions (or their width) smaller than this count as a point (or a line), m.
  /// A curved link of radius r is within contact_distance of a plane over a patch of
  /// half-width ~sqrt(2 r contact_distance): 2 mm for r = 10 mm.
  double region_min_extent = 5e-3;
  double approach_max_travel = 0.5;  ///< Approach: give up after this travel (m).
};

/// Outcome of a grasp simulation.
enum class GraspStatus {
  kOk,                ///< At least one contact.
  kStartInCollision,  ///< The starting configuration intersects the object.
  kNoContact,         ///< The hand closed (or approached) without touching.
};

/// "ok", "start_in_collision" or "no_contact".
std::string ToString(GraspStatus status);

/// One contact of a hand link with the object.
struct HandContact {
  Contact contact;     ///< Point on the object surface, inward normal, friction, cone edges.
  std::string link;    ///< Name of the touching link.
  int link_index = -1; ///< Index into Hand::links().
};

/// The result of a grasp simulation.
struct GraspResult {
  GraspStatus status = GraspStatus::kNoContact;  ///< Outcome.
  HandState state;                ///< Final palm pose and joint values.
  std::vector<HandContact> contacts;  ///< Contacts in link order.
  /// The contacts alone, for the quality library.
  std::vector<Contact> Contacts() const;
};

/// Closes every closing DOF of @p hand from @p start toward its closed limit; a link
/// that comes within freeze_distance of the object stops with the DOF's joints before
/// it (FreezeMode::kChain: breakaway lets later joints keep closing).
GraspResult AutoGrasp(const Hand& hand, const Object& object, const HandState& start,
                      const GraspOptions& options = {});

/// AutoGrasp from the palm pose @p X_OP with options.preshape.
GraspResult AutoGrasp(const Hand& hand, const Object& object, const Eigen::Isometry3d& X_OP,
                      const GraspOptions& options = {});

/// Where an approach along the palm axis ended.
struct ApproachResult {
  bool touched = false;     ///< A link came within freeze_distance of the object.
  HandState state;          ///< At contact, or where the approach gave up.
  double travel = 0.0;      ///< Distance moved along the approach axis (m).
  std::vector<int> touching;  ///< Links within contact_distance at the end.
};

/// Moves the hand from @p start (joints unchanged) along its approach axis until a
/// link is within freeze_distance (0.1 mm) of the object, so the approach ends with
/// at least one link within contact_distance (0.2 mm). Not touched within
/// approach_max_travel: touched = false. @p start must be collision free.
ApproachResult ApproachToContact(const Hand& hand, const Object& object, const HandState& start,
                                 const GraspOptions& options = {});

/// GraspIt!'s approach-then-auto-grasp: the hand (options.preshape) moves from
/// @p X_OP_start along its approach axis to contact (ApproachToContact) and closes
/// there (AutoGrasp). Closing keeps the contact that ended the approach: a touching
/// link stops if closing pushes it into the object; if instead every link that
/// ended the approach turns away, the hand approaches again with its fingers as
/// they are until the palm or a link touches, and closes again (at most 8 rounds).
/// So an ok result has a link within contact_distance that ended an approach.
/// No contact within approach_max_travel gives kNoContact at the start pose.
GraspResult ApproachAndGrasp(const Hand& hand, const Object& object,
                             const Eigen::Isometry3d& X_OP_start,
                             const GraspOptions& options = {});

/// Miller et al.'s stand-offs: one approach to contact from @p X_OP_start, then for
/// each stand-off s (m) the grasp closed after backing off s along the approach axis
/// (never behind the start). s = 0 is ApproachAndGrasp's grasp in contact; s > 0
/// closes from the backed-off pose as it is. One result per stand-off, in order
/// (all kStartInCollision or kNoContact when the approach fails).
std::vector<GraspResult> ApproachAndGraspAtStandoffs(const Hand& hand, const Object& object,
                                                     const Eigen::Isometry3d& X_OP_start,
                                                     const std::vector<double>& standoffs,
                                                     const GraspOptions& options = {});

/// Contacts of the hand at @p state: for each link closer than contact_distance, the
/// extreme points of its contact region (one point, two ends of a line, or up to four
/// corners of an area), on the object surface with inward normals.
std::vector<HandContact> FindContacts(const Hand& hand, const Object& object,
                                      const HandState& state, const GraspOptions& options = {});

}  // namespace cograsp
