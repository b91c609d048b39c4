#pragma once
/// @file Collision and distance between a hand and an object, and between two hands
/// (FCL). Geometry is shared and never mutated; every call builds its own FCL
/// collision objects, so all functions are safe to call from several threads at once.

#include <vector>

#include <Eigen/Geometry>

#include "cograsp/model/hand.h"
#include "cograsp/model/object.h"

namespace cograsp {

/// Distance between one link (at pose @p X_OL in the object frame) and the object.
/// (FCL 0.7's nearest points are not reported: with libccd they come back in the
/// wrong frame; FindContacts locates contacts with the object's distance field.)
struct LinkDistance {
  double distance = 0.0;  ///< > 0 if apart; <= 0 if the link touches or penetrates.
};

/// Whether a link placed at @p X_OL intersects the object. Links without geometry never
/// do. With @p check_inside, a shape wholly inside the solid (no surface crossing)
/// also counts; without it only surface intersections are found (enough for
/// continuous motion from a free configuration).
bool LinkCollidesWithObject(const HandLink& link, const Eigen::Isometry3d& X_OL,
                            const Object& object, bool check_inside = true);

/// Distance from a link at @p X_OL to the object (+infinity without geometry; 0 if it
/// crosses the surface; with @p check_inside, negative if wholly inside).
LinkDistance LinkObjectDistance(const HandLink& link, const Eigen::Isometry3d& X_OL,
                                const Object& object, bool check_inside = true);

/// Whether any link of the hand intersects the object.
bool HandCollidesWithObject(const Hand& hand, const HandState& state, const Object& object);

/// Smallest link–object distance (<= 0 if they intersect).
double HandObjectDistance(const Hand& hand, const HandState& state, const Object& object);

/// Whether any link of hand @p a at @p sa intersects any link of hand @p b at @p sb
/// (both states in the same object frame).
bool HandsCollide(const Hand& a, const HandState& sa, const Hand& b, const HandState& sb);

/// Smallest distance between a link of @p a and a link of @p b (<= 0 if they intersect).
double HandsDistance(const Hand& a, const HandState& sa, const Hand& b, const HandState& sb);

}  // namespace cograsp
