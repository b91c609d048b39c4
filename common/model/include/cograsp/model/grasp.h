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
  double approach_backoff = 1e-3;    ///< Approach: retreat after first contact (m).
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

/// Moves the hand (options.preshape) from @p X_OP_start along its approach axis until
/// a link is within freeze_distance of the object, backs off approach_backoff, then
/// AutoGrasp. No contact within approach_max_travel gives kNoContact at the start pose.
GraspResult ApproachAndGrasp(const Hand& hand, const Object& object,
                             const Eigen::Isometry3d& X_OP_start,
                             const GraspOptions& options = {});

/// Contacts of the hand at @p state: for each link closer than contact_distance, the
/// extreme points of its contact region (one point, two ends of a line, or up to four
/// corners of an area), on the object surface with inward normals.
std::vector<HandContact> FindContacts(const Hand& hand, const Object& object,
                                      const HandState& state, const GraspOptions& options = {});

}  // namespace cograsp
