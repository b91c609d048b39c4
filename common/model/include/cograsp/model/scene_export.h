#pragma once
/// @file Export of an object and hands at their grasps as a glTF 2.0 binary (.glb)
/// through assimp's exporter, for viewing a grasp in any standard 3-D viewer.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "cograsp/model/hand.h"
#include "cograsp/model/object.h"

namespace cograsp {

/// One hand of a scene.
struct SceneHand {
  const Hand* hand = nullptr;  ///< The hand model (must outlive the call).
  HandState state;             ///< Its palm pose and joints, in the object frame.
  Eigen::Vector4d rgba = Eigen::Vector4d(0.2, 0.4, 0.9, 1.0);  ///< Colour, 0..1.
  std::string name;            ///< Node name prefix (default: the hand's name).
};

/// Writes the object (grey, node "object") and every hand (one node per link with
/// geometry, "NAME/LINK") in the object frame, metres, to @p path as glTF 2.0 binary.
/// Cylinders and spheres are tessellated (24 segments).
/// @throws std::runtime_error "PATH: export: problem" if assimp cannot write the file.
void ExportSceneGlb(const std::string& path, const Object& object,
                    const std::vector<SceneHand>& hands);

/// The link geometry of @p hand at @p state as one triangle mesh in the object frame
/// (the same tessellation as the export).
TriangleMesh HandSurface(const Hand& hand, const HandState& state);

/// The geometry of link @p link of @p hand as one triangle mesh in the link's own
/// frame L (the same tessellation as the export; empty for a link without geometry).
TriangleMesh LinkSurface(const Hand& hand, int link);

}  // namespace cograsp
