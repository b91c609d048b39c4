#include "cograsp/model/scene_export.h"

#include <cmath>
#include <stdexcept>

#include <assimp/Exporter.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>

namespace cograsp {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

constexpr int kSegments = 24;

// Appends triangles to vertex/face lists.
struct MeshBuilder {
  std::vector<Vector3d> points;
  std::vector<Eigen::Vector3i> faces;

  int Add(const Vector3d& p) {
    points.push_back(p);
    return static_cast<int>(points.size()) - 1;
  }
  void Face(int a, int b, int c) { faces.emplace_back(a, b, c); }

  void AddMesh(const TriangleMesh& mesh, const Isometry3d& X) {
    const int base = static_cast<int>(points.size());
    for (int v = 0; v < mesh.vertices.cols(); ++v) Add(X * Vector3d(mesh.vertices.col(v)));
    for (int t = 0; t < mesh.triangles.cols(); ++t) {
      Face(base + mesh.triangles(0, t), base + mesh.triangles(1, t), base + mesh.triangles(2, t));
    }
  }

  void AddBox(const Vector3d& size, const Isometry3d& X) {
    TriangleMesh cube;
    cube.vertices.resize(3, 8);
    for (int i = 0; i < 8; ++i) {
      cube.vertices.col(i) = 0.5 * Vector3d((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1)
                                       .cwiseProduct(size);
    }
    cube.triangles.resize(3, 12);
    cube.triangles << 0, 0, 4, 4, 0, 0, 1, 1, 2, 2, 0, 0,
                      2, 3, 5, 7, 1, 5, 3, 7, 6, 7, 4, 6,
                      3, 1, 7, 6, 5, 4, 7, 5, 7, 3, 6, 2;
    AddMesh(cube, X);
  }

  void AddCylinder(double r, double length, const Isometry3d& X) {
    const int bottom = Add(X * Vector3d(0, 0, -length / 2));
    const int top = Add(X * Vector3d(0, 0, length / 2));
    std::vector<int> lo(kSegments), hi(kSegments);
    for (int k = 0; k < kSegments; ++k) {
      const double a = 2 * M_PI * k / kSegments;
      lo[k] = Add(X * Vector3d(r * std::cos(a), r * std::sin(a), -length / 2));
      hi[k] = Add(X * Vector3d(r * std::cos(a), r * std::sin(a), length / 2));
    }
    for (int k = 0; k < kSegments; ++k) {
      const int n = (k + 1) % kSegments;
      Face(bottom, lo[n], lo[k]);
      Face(top, hi[k], hi[n]);
      Face(lo[k], lo[n], hi[n]);
      Face(lo[k], hi[n], hi[k]);
    }
  }

  void AddSphere(double r, const Isometry3d& X) {
    const int rings = kSegments / 2;
    const int south = Add(X * Vector3d(0, 0, -r));
    const int north = Add(X * Vector3d(0, 0, r));
    std::vector<std::vector<int>> ring(rings - 1, std::vector<int>(kSegments));
    for (int i = 1; i < rings; ++i) {
      const double polar = M_PI * i / rings;
      for (int k = 0; k < kSegments; ++k) {
        const double a = 2 * M_PI * k / kSegments;
        ring[i - 1][k] = Add(X * Vector3d(r * std::sin(polar) * std::cos(a),
                                          r * std::sin(polar) * std::sin(a), -r * std::cos(polar)));
      }
    }
    for (int k = 0; k < kSegments; ++k) {
      const int n = (k + 1) % kSegments;
      Face(south, ring[0][n], ring[0][k]);
      Face(north, ring[rings - 2][k], ring[rings - 2][n]);
      for (int i = 0; i + 1 < rings - 1; ++i) {
        Face(ring[i][k], ring[i][n], ring[i + 1][n]);
        Face(ring[i][k], ring[i + 1][n], ring[i + 1][k]);
      }
    }
  }

  void AddGeometry(const LinkGeometry& g, const Isometry3d& X_OL) {
    const Isometry3d X = X_OL * g.X_LG;
    switch (g.shape) {
      case LinkGeometry::Shape::kBox: AddBox(g.size, X); break;
      case LinkGeometry::Shape::kCylinder: AddCylinder(g.radius, g.length, X); break;
      case LinkGeometry::Shape::kSphere: AddSphere(g.radius, X); break;
      case LinkGeometry::Shape::kMesh: AddMesh(*g.mesh, X); break;
    }
  }

  TriangleMesh Build() const {
    TriangleMesh mesh;
    mesh.vertices.resize(3, static_cast<int>(points.size()));
    for (size_t i = 0; i < points.size(); ++i) mesh.vertices.col(i) = points[i];
    mesh.triangles.resize(3, static_cast<int>(faces.size()));
    for (size_t i = 0; i < faces.size(); ++i) mesh.triangles.col(i) = faces[i];
    return mesh;
  }
};

// An assimp mesh with flat shading (three own vertices and a face normal per triangle).
aiMesh* ToAiMesh(const TriangleMesh& mesh, unsigned material, const std::string& name) {
  auto* out = new aiMesh;
  out->mName = aiString(name);
  out->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  out->mMaterialIndex = material;
  const unsigned n_tri = static_cast<unsigned>(mesh.triangles.cols());
  out->mNumVertices = 3 * n_tri;
  out->mVertices = new aiVector3D[out->mNumVertices];
  out->mNormals = new aiVector3D[out->mNumVertices];
  out->mNumFaces = n_tri;
  out->mFaces = new aiFace[n_tri];
  for (unsigned t = 0; t < n_tri; ++t) {
    const Vector3d p[3] = {mesh.vertices.col(mesh.triangles(0, t)),
                           mesh.vertices.col(mesh.triangles(1, t)),
                           mesh.vertices.col(mesh.triangles(2, t))};
    Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]);
    if (n.norm() > 0) n.normalize();
    aiFace& face = out->mFaces[t];
    face.mNumIndices = 3;
    face.mIndices = new unsigned[3];
    for (unsigned k = 0; k < 3; ++k) {
      const unsigned v = 3 * t + k;
      out->mVertices[v] = aiVector3D(static_cast<float>(p[k].x()), static_cast<float>(p[k].y()),
                                     static_cast<float>(p[k].z()));
      out->mNormals[v] = aiVector3D(static_cast<float>(n.x()), static_cast<float>(n.y()),
                                    static_cast<float>(n.z()));
      face.mIndices[k] = v;
    }
  }
  return out;
}

aiMaterial* MakeMaterial(const std::string& name, const Eigen::Vector4d& rgba) {
  auto* material = new aiMaterial;
  const aiString ai_name(name);
  material->AddProperty(&ai_name, AI_MATKEY_NAME);
  const aiColor4D colour(static_cast<float>(rgba[0]), static_cast<float>(rgba[1]),
                         static_cast<float>(rgba[2]), static_cast<float>(rgba[3]));
  material->AddProperty(&colour, 1, AI_MATKEY_COLOR_DIFFUSE);
  material->AddProperty(&colour, 1, AI_MATKEY_BASE_COLOR);
  return material;
}

}  // namespace

TriangleMesh HandSurface(const Hand& hand, const HandState& state) {
  MeshBuilder builder;
  const std::vector<Isometry3d> X_OL = hand.LinkPoses(state);
  for (size_t l = 0; l < hand.links().size(); ++l) {
    for (const LinkGeometry& g : hand.links()[l].geometries) builder.AddGeometry(g, X_OL[l]);
  }
  return builder.Build();
}

TriangleMesh LinkSurface(const Hand& hand, int link) {
  MeshBuilder builder;
  for (const LinkGeometry& g : hand.links().at(static_cast<size_t>(link)).geometries) {
    builder.AddGeometry(g, Isometry3d::Identity());
  }
  return builder.Build();
}

void ExportSceneGlb(const std::string& path, const Object& object,
                    const std::vector<SceneHand>& hands) {
  std::vector<aiMesh*> meshes;
  std::vector<aiMaterial*> materials;
  std::vector<std::string> names;
  materials.push_back(MakeMaterial("object", Eigen::Vector4d(0.7, 0.7, 0.7, 1.0)));
  meshes.push_back(ToAiMesh(object.mesh(), 0, "object"));
  names.push_back("object");
  for (const SceneHand& scene_hand : hands) {
    if (scene_hand.hand == nullptr) continue;
    const Hand& hand = *scene_hand.hand;
    const std::string prefix = scene_hand.name.empty() ? hand.name() : scene_hand.name;
    const unsigned material = static_cast<unsigned>(materials.size());
    materials.push_back(MakeMaterial(prefix, scene_hand.rgba));
    const std::vector<Isometry3d> X_OL = hand.LinkPoses(scene_hand.state);
    for (size_t l = 0; l < hand.links().size(); ++l) {
      if (hand.links()[l].geometries.empty()) continue;
      MeshBuilder builder;
      for (const LinkGeometry& g : hand.links()[l].geometries) builder.AddGeometry(g, X_OL[l]);
      const std::string name = prefix + "/" + hand.links()[l].name;
      meshes.push_back(ToAiMesh(builder.Build(), material, name));
      names.push_back(name);
    }
  }
  aiScene scene;
  scene.mRootNode = new aiNode("scene");
  scene.mNumMeshes = static_cast<unsigned>(meshes.size());
  scene.mMeshes = new aiMesh*[meshes.size()];
  scene.mNumMaterials = static_cast<unsigned>(materials.size());
  scene.mMaterials = new aiMaterial*[materials.size()];
  for (size_t i = 0; i < materials.size(); ++i) scene.mMaterials[i] = materials[i];
  scene.mRootNode->mNumChildren = static_cast<unsigned>(meshes.size());
  scene.mRootNode->mChildren = new aiNode*[meshes.size()];
  for (size_t i = 0; i < meshes.size(); ++i) {
    scene.mMeshes[i] = meshes[i];
    auto* node = new aiNode(names[i]);
    node->mParent = scene.mRootNode;
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1]{static_cast<unsigned>(i)};
    scene.mRootNode->mChildren[i] = node;
  }
  Assimp::Exporter exporter;
  if (exporter.Export(&scene, "glb2", path) != aiReturn_SUCCESS) {
    throw std::runtime_error(path + ": export: " + exporter.GetErrorString());
  }
}

}  // namespace cograsp
