#include "fcl_util.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace cograsp::internal {

std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> MakeBvh(const TriangleMesh& mesh) {
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> points(mesh.vertices.cols());
  for (int v = 0; v < mesh.vertices.cols(); ++v) points[v] = mesh.vertices.col(v);
  std::vector<fcl::Triangle> triangles(mesh.triangles.cols());
  for (int t = 0; t < mesh.triangles.cols(); ++t) {
    triangles[t] = fcl::Triangle(mesh.triangles(0, t), mesh.triangles(1, t),
                                 mesh.triangles(2, t));
  }
  bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
  bvh->addSubModel(points, triangles);
  bvh->endModel();
  bvh->computeLocalAABB();
  return bvh;
}

uint64_t Fnv1a(const std::string& bytes, uint64_t hash) {
  for (unsigned char ch : bytes) {
    hash ^= ch;
    hash *= 1099511628211ull;
  }
  return hash;
}

std::string Hex64(uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(value));
  return text;
}

std::string ResolveRelative(const std::string& base_file, const std::string& relative) {
  const std::filesystem::path rel(relative);
  if (rel.is_absolute()) return rel.string();
  return (std::filesystem::path(base_file).parent_path() / rel).lexically_normal().string();
}

}  // namespace cograsp::internal
