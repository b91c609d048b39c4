#include "cograsp/model/object.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>

#include <yaml-cpp/yaml.h>
#include <Eigen/Eigenvalues>

#include "cograsp/config/config_reader.h"
#include "cograsp/model/pose.h"
#include "fcl_util.h"

namespace cograsp {
namespace {

using Eigen::Vector3d;

std::runtime_error FieldError(const std::string& file, const std::string& field,
                              const std::string& problem) {
  return std::runtime_error(file + ": " + field + ": " + problem);
}

// The box with axes R (columns) that holds every vertex.
BoundingBox FitBox(const Eigen::Matrix3Xd& points, const Eigen::Matrix3d& R) {
  const Eigen::Matrix3Xd local = R.transpose() * points;
  const Vector3d lo = local.rowwise().minCoeff();
  const Vector3d hi = local.rowwise().maxCoeff();
  BoundingBox box;
  box.X_OB.linear() = R;
  box.X_OB.translation() = R * (0.5 * (lo + hi));
  box.half_extents = 0.5 * (hi - lo);
  return box;
}

BoundingBox TightBox(const Eigen::Matrix3Xd& points) {
  const Vector3d mean = points.rowwise().mean();
  const Eigen::Matrix3Xd centered = points.colwise() - mean;
  const Eigen::Matrix3d covariance = centered * centered.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(covariance);
  Eigen::Matrix3d R = eig.eigenvectors();
  if (R.determinant() < 0) R.col(2) = -R.col(2);
  const BoundingBox principal = FitBox(points, R);
  const BoundingBox axis_aligned = FitBox(points, Eigen::Matrix3d::Identity());
  // Prefer the object axes unless the principal box is clearly smaller (ties
  // arise for symmetric shapes whose principal axes are arbitrary).
  return principal.half_extents.prod() < 0.99 * axis_aligned.half_extents.prod() ? principal
                                                                                 : axis_aligned;
}

std::string MeshChecksum(const TriangleMesh& mesh) {
  uint64_t hash =
      internal::Fnv1a(std::string(reinterpret_cast<const char*>(mesh.vertices.data()),
                                  sizeof(double) * static_cast<size_t>(mesh.vertices.size())));
  hash = internal::Fnv1a(std::string(reinterpret_cast<const char*>(mesh.triangles.data()),
                                     sizeof(int) * static_cast<size_t>(mesh.triangles.size())),
                         hash);
  return internal::Hex64(hash);
}

Primitive ReadPrimitive(const ConfigReader& r, const YAML::Node& node, const std::string& key) {
  r.CheckKeys(node, key, {"type", "pose", "size", "radius", "length"});
  Primitive p;
  p.shape = r.Enum<Primitive::Shape>(node["type"], JoinKey(key, "type"), "primitive",
                   {{"box", Primitive::Shape::kBox},
                    {"cylinder", Primitive::Shape::kCylinder},
                    {"sphere", Primitive::Shape::kSphere}});
  p.X_OS = ReadPose(r, node["pose"], JoinKey(key, "pose"));
  const Range positive = Range::Above(0.0);
  switch (p.shape) {
    case Primitive::Shape::kBox:
      p.size = ReadVector3(r, node["size"], JoinKey(key, "size"));
      for (int i = 0; i < 3; ++i) r.CheckRange(p.size[i], JoinKey(key, "size"), positive);
      break;
    case Primitive::Shape::kCylinder:
      p.radius = r.Number(node["radius"], JoinKey(key, "radius"), positive);
      p.length = r.Number(node["length"], JoinKey(key, "length"), positive);
      break;
    case Primitive::Shape::kSphere:
      p.radius = r.Number(node["radius"], JoinKey(key, "radius"), positive);
      break;
  }
  return p;
}

Vector3d ReadScale(const ConfigReader& r, const YAML::Node& node) {
  if (!node) return Vector3d::Ones();
  const Vector3d scale =
      node.IsScalar() ? Vector3d::Constant(r.Number(node, "scale")) : ReadVector3(r, node, "scale");
  if ((scale.array() <= 1e-9).any()) r.Fail("scale", "degenerate scale (every factor must be > 0)");
  return scale;
}

TriangleMesh ReadMesh(const ConfigReader& r, const YAML::Node& root, std::string* mesh_path) {
  *mesh_path = internal::ResolveRelative(r.source(), r.Scalar<std::string>(root["mesh"], "mesh"));
  if (!std::filesystem::exists(*mesh_path)) {
    r.Fail("mesh", "no such file '" + *mesh_path + "'");
  }
  const Vector3d scale = ReadScale(r, root["scale"]);
  const Eigen::Isometry3d X_OM = ReadPose(r, root["pose"], "pose");
  try {
    return TransformMesh(LoadTriangleMesh(*mesh_path), X_OM, scale);
  } catch (const std::runtime_error& e) {
    r.Fail("mesh", e.what());
  }
}

Object LoadObjectYaml(const std::string& path) {
  const ConfigReader r(path);
  const YAML::Node root = r.Load();
  r.CheckKeys(root, "", {"name", "mesh", "scale", "pose", "friction", "primitives", "description"});
  const std::string name = root["name"] ? r.Scalar<std::string>(root["name"], "name")
                                        : std::filesystem::path(path).stem().string();
  r.CheckId(name, "name");
  std::string mesh_path;
  TriangleMesh mesh = ReadMesh(r, root, &mesh_path);
  Object object = [&] {
    try {
      return Object(name, std::move(mesh), mesh_path);
    } catch (const std::runtime_error& e) {
      r.Fail("mesh", e.what());
    }
  }();
  if (root["friction"])
    object.set_friction(r.Number(root["friction"], "friction", Range::AtLeast(0.0)));
  if (const YAML::Node prims = root["primitives"]) {
    if (!prims.IsSequence()) r.Fail("primitives", "expected a list");
    std::vector<Primitive> primitives;
    for (size_t i = 0; i < prims.size(); ++i) {
      primitives.push_back(ReadPrimitive(r, prims[i], IndexKey("primitives", i)));
    }
    if (!primitives.empty()) object.set_primitives(std::move(primitives));
  }
  return object;
}

}  // namespace

Object::Object(std::string name, TriangleMesh mesh, const std::string& source)
    : name_(std::move(name)) {
  if (!mesh.vertices.allFinite()) throw FieldError(source, "mesh", "non-finite vertex");
  mesh = WeldVertices(mesh);
  if (mesh.triangles.cols() == 0) throw FieldError(source, "mesh", "no triangles");
  const std::string defect = DescribeClosednessDefect(mesh);
  if (!defect.empty()) throw FieldError(source, "mesh", defect + "; a closed volume is needed");
  MassProperties props = ComputeMassProperties(mesh);
  if (props.volume < 0) {
    FlipTriangles(&mesh);
    props.volume = -props.volume;
  }
  const double extent =
      (mesh.vertices.rowwise().maxCoeff() - mesh.vertices.rowwise().minCoeff()).maxCoeff();
  if (!(props.volume > 1e-9 * extent * extent * extent) || extent <= 0) {
    throw FieldError(source, "mesh", "encloses no volume (flat or degenerate)");
  }
  volume_ = props.volume;
  center_ = props.centroid;
  max_radius_ = (mesh.vertices.colwise() - center_).colwise().norm().maxCoeff();
  aabb_ = FitBox(mesh.vertices, Eigen::Matrix3d::Identity());
  obb_ = TightBox(mesh.vertices);
  Primitive box;
  box.shape = Primitive::Shape::kBox;
  box.X_OS = obb_.X_OB;
  box.size = 2.0 * obb_.half_extents;
  primitives_ = {box};
  checksum_ = MeshChecksum(mesh);
  bvh_ = internal::MakeBvh(mesh);
  field_ = std::make_shared<const MeshDistanceField>(mesh);
  mesh_ = std::make_shared<const TriangleMesh>(std::move(mesh));
}

SurfacePoint Object::ClosestPoint(const Eigen::Vector3d& query_O) const {
  return field_->Closest(query_O);
}

bool Object::ClosestPointWithin(const Eigen::Vector3d& query_O, double max_distance,
                                SurfacePoint* result) const {
  return field_->ClosestWithin(query_O, max_distance, result);
}

Object LoadObject(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  if (ext == ".yaml" || ext == ".yml") return LoadObjectYaml(path);
  const ConfigReader r(path);
  if (!std::filesystem::exists(path)) r.Fail("file", "does not exist");
  const std::string name = std::filesystem::path(path).stem().string();
  r.CheckId(name, "name");
  TriangleMesh mesh = LoadTriangleMesh(path);
  return Object(name, std::move(mesh), path);
}

}  // namespace cograsp
