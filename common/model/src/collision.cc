#include "cograsp/model/collision.h"

#include <algorithm>
#include <limits>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

namespace cograsp {
namespace {

using Eigen::Isometry3d;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

fcl::CollisionObjectd Place(const LinkGeometry& g, const Isometry3d& X_OL) {
  return fcl::CollisionObjectd(g.collision, fcl::Transform3d(X_OL * g.X_LG));
}

fcl::CollisionObjectd PlaceObject(const Object& object) {
  return fcl::CollisionObjectd(object.collision_geometry(), fcl::Transform3d::Identity());
}

bool Collide(fcl::CollisionObjectd& a, fcl::CollisionObjectd& b) {
  fcl::CollisionRequestd request;
  request.num_max_contacts = 1;
  fcl::CollisionResultd result;
  fcl::collide(&a, &b, request, result);
  return result.isCollision();
}

// Cheap test: bounding spheres of two links apart by more than @p margin.
bool SpheresApart(const HandLink& a, const Isometry3d& X_a, const HandLink& b,
                  const Isometry3d& X_b, double margin) {
  return (X_a.translation() - X_b.translation()).norm() >
         a.bounding_radius + b.bounding_radius + margin;
}

// A shape that does not cross the surface is inside the solid iff its centre is.
bool Inside(const LinkGeometry& g, const Isometry3d& X_OL, const Object& object) {
  SurfacePoint p = object.ClosestPoint((X_OL * g.X_LG).translation());
  return p.signed_distance < 0.0;
}

}  // namespace

bool LinkCollidesWithObject(const HandLink& link, const Isometry3d& X_OL, const Object& object) {
  if (link.geometries.empty()) return false;
  fcl::CollisionObjectd target = PlaceObject(object);
  for (const LinkGeometry& g : link.geometries) {
    fcl::CollisionObjectd placed = Place(g, X_OL);
    if (Collide(placed, target) || Inside(g, X_OL, object)) return true;
  }
  return false;
}

LinkDistance LinkObjectDistance(const HandLink& link, const Isometry3d& X_OL,
                                const Object& object, bool nearest_points) {
  LinkDistance best;
  best.distance = kInfinity;
  if (link.geometries.empty()) return best;
  fcl::CollisionObjectd target = PlaceObject(object);
  for (const LinkGeometry& g : link.geometries) {
    fcl::CollisionObjectd placed = Place(g, X_OL);
    fcl::DistanceRequestd request;
    request.enable_nearest_points = nearest_points;
    request.gjk_solver_type = fcl::GST_INDEP;
    fcl::DistanceResultd result;
    fcl::distance(&placed, &target, request, result);
    double d = result.min_distance;
    if (d <= 0.0) {
      d = 0.0;
    } else if (Inside(g, X_OL, object)) {
      d = object.ClosestPoint((X_OL * g.X_LG).translation()).signed_distance;
    }
    if (d < best.distance) {
      best.distance = d;
      best.point_on_link = result.nearest_points[0];
      best.point_on_object = result.nearest_points[1];
    }
  }
  return best;
}

bool HandCollidesWithObject(const Hand& hand, const HandState& state, const Object& object) {
  const std::vector<Isometry3d> X_OL = hand.LinkPoses(state);
  for (size_t l = 0; l < hand.links().size(); ++l) {
    if (LinkCollidesWithObject(hand.links()[l], X_OL[l], object)) return true;
  }
  return false;
}

double HandObjectDistance(const Hand& hand, const HandState& state, const Object& object) {
  const std::vector<Isometry3d> X_OL = hand.LinkPoses(state);
  double best = kInfinity;
  for (size_t l = 0; l < hand.links().size(); ++l) {
    best = std::min(best, LinkObjectDistance(hand.links()[l], X_OL[l], object).distance);
    if (best <= 0.0) break;
  }
  return best;
}

bool HandsCollide(const Hand& a, const HandState& sa, const Hand& b, const HandState& sb) {
  if ((sa.X_OP.translation() - sb.X_OP.translation()).norm() > a.reach() + b.reach()) {
    return false;
  }
  const std::vector<Isometry3d> Xa = a.LinkPoses(sa);
  const std::vector<Isometry3d> Xb = b.LinkPoses(sb);
  for (size_t i = 0; i < a.links().size(); ++i) {
    const HandLink& la = a.links()[i];
    for (size_t j = 0; j < b.links().size(); ++j) {
      const HandLink& lb = b.links()[j];
      if (SpheresApart(la, Xa[i], lb, Xb[j], 0.0)) continue;
      for (const LinkGeometry& ga : la.geometries) {
        fcl::CollisionObjectd oa = Place(ga, Xa[i]);
        for (const LinkGeometry& gb : lb.geometries) {
          fcl::CollisionObjectd ob = Place(gb, Xb[j]);
          if (Collide(oa, ob)) return true;
        }
      }
    }
  }
  return false;
}

double HandsDistance(const Hand& a, const HandState& sa, const Hand& b, const HandState& sb) {
  const std::vector<Isometry3d> Xa = a.LinkPoses(sa);
  const std::vector<Isometry3d> Xb = b.LinkPoses(sb);
  double best = kInfinity;
  for (size_t i = 0; i < a.links().size(); ++i) {
    const HandLink& la = a.links()[i];
    for (size_t j = 0; j < b.links().size(); ++j) {
      const HandLink& lb = b.links()[j];
      if (la.geometries.empty() || lb.geometries.empty()) continue;
      const double lower = (Xa[i].translation() - Xb[j].translation()).norm() -
                           la.bounding_radius - lb.bounding_radius;
      if (lower > best) continue;
      for (const LinkGeometry& ga : la.geometries) {
        fcl::CollisionObjectd oa = Place(ga, Xa[i]);
        for (const LinkGeometry& gb : lb.geometries) {
          fcl::CollisionObjectd ob = Place(gb, Xb[j]);
          if (Collide(oa, ob)) return 0.0;
          fcl::DistanceRequestd request;
          request.gjk_solver_type = fcl::GST_INDEP;
          fcl::DistanceResultd result;
          fcl::distance(&oa, &ob, request, result);
          best = std::min(best, std::max(result.min_distance, 0.0));
        }
      }
    }
  }
  return best;
}

}  // namespace cograsp
