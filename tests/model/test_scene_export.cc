#include "cograsp/model/scene_export.h"

#include <cmath>
#include <filesystem>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include "cograsp/model/grasp.h"
#include "cograsp/test_support/support.h"

namespace cograsp {
namespace {

TEST(SceneExport, HandSurfaceIsClosedWithTheLinkVolumes) {
  const Hand hand = LoadHand(test::ConfigPath("hands/barrett_bh8_280.yaml"));
  const HandState state = hand.MakeState(Eigen::Isometry3d::Identity());
  const TriangleMesh surface = HandSurface(hand, state);
  EXPECT_EQ(DescribeClosednessDefect(WeldVertices(surface)), "");
  // Palm box + three proximal and three distal boxes (0.02 x 0.02 cross-section).
  const double expected = 0.089 * 0.109 * 0.060 + 3 * 0.02 * 0.02 * (0.070 + 0.055);
  EXPECT_NEAR(ComputeMassProperties(surface).volume, expected, 1e-12);
}

TEST(SceneExport, GlbHoldsTheObjectAndEveryLinkOfEveryHand) {
  const Object box = LoadObject(test::ConfigPath("objects/box.yaml"));
  const Hand barrett = LoadHand(test::ConfigPath("hands/barrett_bh8_280.yaml"));
  const Hand jaw = LoadHand(test::ConfigPath("hands/parallel_jaw.yaml"));
  Eigen::Isometry3d X_a = Eigen::Isometry3d::Identity();
  X_a.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X_a.translation() = Eigen::Vector3d(-0.1, 0, 0.15);
  Eigen::Isometry3d X_b = X_a;
  X_b.translation().x() = 0.1;
  const GraspResult a = AutoGrasp(barrett, box, X_a);
  const GraspResult b = AutoGrasp(jaw, box, X_b);
  test::ScratchDir dir;
  const std::string path = dir.path() + "/scene.glb";
  ExportSceneGlb(path, box, {{&barrett, a.state, {0.9, 0.2, 0.2, 1}, "agent1"},
                             {&jaw, b.state, {0.2, 0.2, 0.9, 1}, "agent2"}});
  ASSERT_TRUE(std::filesystem::exists(path));
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  // Object + 7 Barrett links with geometry + 3 parallel-jaw links.
  EXPECT_EQ(scene->mNumMeshes, 1u + 7u + 3u);
  // The object's mesh keeps its 12 triangles and its extent (metres).
  const aiNode* object_node = scene->mRootNode->FindNode("object");
  ASSERT_NE(object_node, nullptr);
  ASSERT_EQ(object_node->mNumMeshes, 1u);
  const aiMesh* mesh = scene->mMeshes[object_node->mMeshes[0]];
  EXPECT_EQ(mesh->mNumFaces, 12u);
  float max_x = -1;
  for (unsigned v = 0; v < mesh->mNumVertices; ++v) max_x = std::max(max_x, mesh->mVertices[v].x);
  EXPECT_NEAR(max_x, 0.2, 1e-6);
  EXPECT_NE(scene->mRootNode->FindNode("agent1/f3_distal"), nullptr);
  EXPECT_NE(scene->mRootNode->FindNode("agent2/jaw_left"), nullptr);
  // Writing into a missing directory fails with the path named.
  EXPECT_THROW(ExportSceneGlb(dir.path() + "/no/such/dir/x.glb", box, {}), std::runtime_error);
}

}  // namespace
}  // namespace cograsp
