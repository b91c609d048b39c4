#include "cograsp/model/collision.h"

#include "fcl_util.h"

#include <algorithm>
#include <limits>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

namespace cograsp {
namespace {

using Eigen::Isometry3d;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

fcl::Transform3d ShapePose(const LinkGeometry& g, const Isometry3d& X_OL) {
  return fcl::Transform3d(X_OL * g.X_LG);
}

// The geometry-and-transform overloads of fcl::collide / fcl::distance build no
// CollisionObject, so the shared geometry is only read (never computeLocalAABB'd).
bool Collide(const fcl::CollisionGeometryd* a, const fcl::Transform3d& X_a,
             const fcl::CollisionGeometryd* b, const fcl::Transform3d& X_b) {
  fcl::CollisionRequestd request;
  request.num_max_contacts = 1;
  fcl::CollisionResultd result;
  fcl::collide(a, X_a, b, X_b, request, result);
  return result.isCollision();
}

double Distance(const fcl::CollisionGeometryd* a, const fcl::Transform3d& X_a,
                const fcl::CollisionGeometryd* b, const fcl::Transform3d& X_b) {
  fcl::DistanceRequestd request;
  request.gjk_solver_type = fcl::GST_LIBCCD;  // GST_INDEP reports positive distances for some
                                              // penetrating box-triangle pairs (FCL 0.7)
  fcl::DistanceResultd result;
  fcl::distance(a, X_a, b, X_b, request, result);
  return result.min_distance;
}

// Cheap test: bounding spheres of two links apart by more than @p margin.
bool SpheresApart(const HandLink& a, const Isometry3d& X_a, const HandLink& b,
                  const Isometry3d& X_b, double margin) {
  return (X_a.translation() - X_b.translation()).norm() >
         a.bounding_radius + b.bounding_radius + margin;
}

// A point of the shape: its centre for primitives, a vertex for meshes.
Eigen::Vector3d ShapePoint(const LinkGeometry& g, const Isometry3d& X_OL) {
  if (g.shape == LinkGeometry::Shape::kMesh && g.mesh && g.mesh->vertices.cols() > 0) {
    return X_OL * g.X_LG * Eigen::Vector3d(g.mesh->vertices.col(0));
  }
  return (X_OL * g.X_LG).translation();
}

// A shape that does not cross the surface is inside the solid iff any of its points is.
bool Inside(const LinkGeometry& g, const Isometry3d& X_OL, const Object& object) {
  return object.ClosestPoint(ShapePoint(g, X_OL)).signed_distance < 0.0;
}

}  // namespace

bool LinkCollidesWithObject(const HandLink& link, const Isometry3d& X_OL, const Object& object,
                            bool check_inside) {
  const fcl::CollisionGeometryd* target = object.collision_geometry().get();
  const fcl::Transform3d identity = fcl::Transform3d::Identity();
  for (const LinkGeometry& g : link.geometries) {
    if (Collide(g.collision.get(), ShapePose(g, X_OL), target, identity)) return true;
    if (check_inside && Inside(g, X_OL, object)) return true;
  }
  return false;
}

LinkDistance LinkObjectDistance(const HandLink& link, const Isometry3d& X_OL,
                                const Object& object, bool check_inside) {
  LinkDistance best;
  best.distance = kInfinity;
  const fcl::CollisionGeometryd* target = object.collision_geometry().get();
  const fcl::Transform3d identity = fcl::Transform3d::Identity();
  for (const LinkGeometry& g : link.geometries) {
    double d = Distance(g.collision.get(), ShapePose(g, X_OL), target, identity);
    if (d <= 0.0) {
      d = 0.0;
    } else if (check_inside && Inside(g, X_OL, object)) {
      d = object.ClosestPoint(ShapePoint(g, X_OL)).signed_distance;
    }
    best.distance = std::min(best.distance, d);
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
        for (const LinkGeometry& gb : lb.geometries) {
          if (Collide(ga.collision.get(), ShapePose(ga, Xa[i]), gb.collision.get(),
                      ShapePose(gb, Xb[j]))) {
            return true;
          }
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
        for (const LinkGeometry& gb : lb.geometries) {
          const fcl::Transform3d X_a = ShapePose(ga, Xa[i]), X_b = ShapePose(gb, Xb[j]);
          if (Collide(ga.collision.get(), X_a, gb.collision.get(), X_b)) return 0.0;
          const double d = Distance(ga.collision.get(), X_a, gb.collision.get(), X_b);
          best = std::min(best, std::max(d, 0.0));
        }
      }
    }
  }
  return best;
}

namespace internal {

bool FclNearestObjectPoint(const LinkGeometry& g, const Isometry3d& X_OL, const Object& object,
                           Eigen::Vector3d* point_O) {
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::DistanceResultd result;
  fcl::distance(g.collision.get(), ShapePose(g, X_OL), object.collision_geometry().get(),
                fcl::Transform3d::Identity(), request, result);
  for (const Eigen::Vector3d& p : {result.nearest_points[1], result.nearest_points[0]}) {
    if (std::abs(object.ClosestPoint(p).signed_distance) < 1e-7) {
      *point_O = p;
      return true;
    }
  }
  return false;
}

}  // namespace internal
}  // namespace cograsp
