#pragma once
// Internal helpers shared by the model's sources: FCL geometry and transforms,
// checksums, paths relative to a file.

#include <cstdint>
#include <memory>
#include <string>

#include <Eigen/Geometry>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>

#include "cograsp/model/hand.h"
#include "cograsp/model/mesh.h"
#include "cograsp/model/object.h"

namespace cograsp::internal {

/// An FCL BVH (OBBRSS) of @p mesh.
std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> MakeBvh(const TriangleMesh& mesh);

/// FCL's nearest point on the object to geometry @p g of a link at @p X_OL (object
/// frame); false if FCL reports none or a point off the object's surface (FCL 0.7
/// returns some shape–mesh nearest points in a local frame).
bool FclNearestObjectPoint(const LinkGeometry& g, const Eigen::Isometry3d& X_OL,
                           const Object& object, Eigen::Vector3d* point_O);

/// 64-bit FNV-1a of @p bytes, continuing from @p hash.
uint64_t Fnv1a(const std::string& bytes, uint64_t hash = 14695981039346656037ull);

/// 16 lower-case hex digits.
std::string Hex64(uint64_t value);

/// @p relative resolved against the directory of @p base_file (absolute stays).
std::string ResolveRelative(const std::string& base_file, const std::string& relative);

}  // namespace cograsp::internal
