#pragma once
/// @file Rigid objects to be grasped (DESIGN §3, §5.4): a closed triangle mesh with
/// its derived quantities, a friction override and a primitive decomposition.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "cograsp/model/mesh.h"
#include "cograsp/quality/contact.h"

namespace fcl {
template <typename S>
class CollisionGeometry;
}  // namespace fcl

namespace cograsp {

/// A simple solid of an object's decomposition, for the primitive-based pre-planner.
struct Primitive {
  /// The kind of solid.
  enum class Shape { kBox, kCylinder, kSphere };
  Shape shape = Shape::kBox;  ///< Box, cylinder (axis = local z) or sphere.
  Eigen::Isometry3d X_OS = Eigen::Isometry3d::Identity();  ///< Solid frame S in object frame O.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< Box: full extents along S's x, y, z.
  double radius = 0.0;  ///< Cylinder and sphere radius.
  double length = 0.0;  ///< Cylinder length along S's z.
};

/// An axis-aligned or oriented bounding box: centre frame and half extents.
struct BoundingBox {
  Eigen::Isometry3d X_OB = Eigen::Isometry3d::Identity();  ///< Box frame B in object frame O.
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();   ///< Half sizes along B's axes.
};

/// A rigid object: a closed, outward-oriented triangle mesh in the object frame O
/// (metres) and what is derived from it. Immutable after loading; copies share
/// the geometry; every const method is safe to call from several threads at once.
class Object {
 public:
  /// Builds an object from a closed mesh already in the object frame.
  /// @param name   identifier (e.g. "box").
  /// @param source file name used in error messages.
  /// @throws std::runtime_error "SOURCE: mesh: problem" if the mesh is open,
  ///         non-manifold or has no volume.
  Object(std::string name, TriangleMesh mesh, const std::string& source = "mesh");

  /// Identifier, the YAML's `name` or the file stem.
  const std::string& name() const { return name_; }
  /// The surface, outward oriented, in the object frame.
  const TriangleMesh& mesh() const { return *mesh_; }
  /// Enclosed volume, m^3 (> 0).
  double volume() const { return volume_; }
  /// Volume centroid c.
  const Eigen::Vector3d& center() const { return center_; }
  /// R_max: largest distance from c to a mesh vertex.
  double max_radius() const { return max_radius_; }
  /// The wrench frame {c, R_max} of DESIGN §4.1.
  WrenchFrame frame() const { return WrenchFrame{center_, max_radius_}; }
  /// Axis-aligned bounding box in the object frame.
  const BoundingBox& aabb() const { return aabb_; }
  /// A tight oriented bounding box (principal axes of the vertices, or the object
  /// axes if smaller).
  const BoundingBox& obb() const { return obb_; }
  /// The primitive decomposition: from the YAML, else the oriented bounding box.
  const std::vector<Primitive>& primitives() const { return primitives_; }
  /// The object's friction coefficient if its YAML sets one (overrides the hand's).
  std::optional<double> friction() const { return friction_; }
  /// A 64-bit FNV-1a checksum of the mesh in the object frame, as 16 hex digits.
  const std::string& checksum() const { return checksum_; }

  /// The closest surface point to @p query_O and the inward normal there.
  SurfacePoint ClosestPoint(const Eigen::Vector3d& query_O) const;
  /// The same, but returns false early if the surface is farther than @p max_distance.
  bool ClosestPointWithin(const Eigen::Vector3d& query_O, double max_distance,
                          SurfacePoint* result) const;

  /// The FCL BVH (OBBRSS) of the mesh, in the object frame; shared, never mutated.
  const std::shared_ptr<fcl::CollisionGeometry<double>>& collision_geometry() const {
    return bvh_;
  }

  /// Replaces the primitive decomposition (used by the loader).
  void set_primitives(std::vector<Primitive> primitives) { primitives_ = std::move(primitives); }
  /// Sets the friction override (used by the loader).
  void set_friction(std::optional<double> friction) { friction_ = friction; }

 private:
  std::string name_;
  std::shared_ptr<const TriangleMesh> mesh_;
  std::shared_ptr<const MeshDistanceField> field_;
  std::shared_ptr<fcl::CollisionGeometry<double>> bvh_;
  double volume_ = 0.0;
  Eigen::Vector3d center_ = Eigen::Vector3d::Zero();
  double max_radius_ = 0.0;
  BoundingBox aabb_, obb_;
  std::vector<Primitive> primitives_;
  std::optional<double> friction_;
  std::string checksum_;
};

/// Loads an object from an object YAML (`mesh`, `scale`, `pose`, `friction`,
/// `primitives`; see common/model/README.md) or from a bare mesh file (any format
/// assimp reads, in metres). The kind is chosen by the extension (.yaml/.yml).
/// @throws std::runtime_error "FILE: field: problem" on any error.
Object LoadObject(const std::string& path);

}  // namespace cograsp
