#include "cograsp/model/object.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <yaml-cpp/yaml.h>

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
  return principal.half_extents.prod() < 0.99 * axis_aligned.half_extents.prod()
             ? principal
             : axis_aligned;
}

std::string MeshChecksum(const TriangleMesh& mesh) {
  uint64_t hash = internal::Fnv1a(std::string(
      reinterpret_cast<const char*>(mesh.vertices.data()),
      sizeof(double) * static_cast<size_t>(mesh.vertices.size())));
  hash = internal::Fnv1a(std::string(reinterpret_cast<const char*>(mesh.triangles.data()),
                                     sizeof(int) * static_cast<size_t>(mesh.triangles.size())),
                         hash);
  return internal::Hex64(hash);
}

Primitive ReadPrimitive(const YAML::Node& node, const std::string& file,
                        const std::string& field) {
  if (!node.IsMap()) throw FieldError(file, field, "expected a map with a type");
  Primitive p;
  const std::string type = node["type"] ? node["type"].as<std::string>() : "";
  p.X_OS = ReadPose(node["pose"], file, field + ".pose");
  auto positive = [&](const YAML::Node& n, const std::string& key) {
    const double v = ReadNumber(n, file, field + "." + key);
    if (v <= 0) throw FieldError(file, field + "." + key, "must be positive");
    return v;
  };
  if (type == "box") {
    p.shape = Primitive::Shape::kBox;
    p.size = ReadVector3(node["size"], file, field + ".size");
    if ((p.size.array() <= 0).any()) throw FieldError(file, field + ".size", "must be positive");
  } else if (type == "cylinder") {
    p.shape = Primitive::Shape::kCylinder;
    p.radius = positive(node["radius"], "radius");
    p.length = positive(node["length"], "length");
  } else if (type == "sphere") {
    p.shape = Primitive::Shape::kSphere;
    p.radius = positive(node["radius"], "radius");
  } else {
    throw FieldError(file, field + ".type",
                     "'" + type + "' is not one of box, cylinder, sphere");
  }
  return p;
}

Vector3d ReadScale(const YAML::Node& node, const std::string& file) {
  if (!node) return Vector3d::Ones();
  Vector3d scale;
  if (node.IsScalar()) {
    scale.setConstant(ReadNumber(node, file, "scale"));
  } else {
    scale = ReadVector3(node, file, "scale");
  }
  if ((scale.array() <= 1e-9).any()) {
    throw FieldError(file, "scale", "degenerate scale (every factor must be > 0)");
  }
  return scale;
}

Object LoadObjectYaml(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw FieldError(path, "file", "cannot read file");
  } catch (const YAML::Exception& e) {
    throw FieldError(path, "yaml", e.msg);
  }
  if (!root.IsMap()) throw FieldError(path, "yaml", "expected a map");
  static const std::set<std::string> known = {"name", "mesh", "scale", "pose", "friction",
                                              "primitives", "description"};
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    if (!known.count(key)) throw FieldError(path, key, "unknown field");
  }
  if (!root["mesh"] || !root["mesh"].IsScalar()) {
    throw FieldError(path, "mesh", "missing (the mesh file, relative to the YAML)");
  }
  const std::string mesh_path = internal::ResolveRelative(path, root["mesh"].as<std::string>());
  if (!std::filesystem::exists(mesh_path)) {
    throw FieldError(path, "mesh", "file '" + mesh_path + "' does not exist");
  }
  const Vector3d scale = ReadScale(root["scale"], path);
  const Eigen::Isometry3d X_OM = ReadPose(root["pose"], path, "pose");
  TriangleMesh mesh;
  try {
    mesh = TransformMesh(LoadTriangleMesh(mesh_path), X_OM, scale);
  } catch (const std::runtime_error& e) {
    throw FieldError(path, "mesh", e.what());
  }
  const std::string name = root["name"] ? root["name"].as<std::string>()
                                        : std::filesystem::path(path).stem().string();
  Object object = [&] {
    try {
      return Object(name, std::move(mesh), mesh_path);
    } catch (const std::runtime_error& e) {
      throw FieldError(path, "mesh", e.what());
    }
  }();
  if (root["friction"]) {
    const double mu = ReadNumber(root["friction"], path, "friction");
    if (mu < 0) throw FieldError(path, "friction", "must be >= 0");
    object.set_friction(mu);
  }
  if (const YAML::Node prims = root["primitives"]) {
    if (!prims.IsSequence()) throw FieldError(path, "primitives", "expected a list");
    std::vector<Primitive> primitives;
    for (size_t i = 0; i < prims.size(); ++i) {
      primitives.push_back(ReadPrimitive(prims[i], path, "primitives[" + std::to_string(i) + "]"));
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
  const double extent = (mesh.vertices.rowwise().maxCoeff() -
                         mesh.vertices.rowwise().minCoeff()).maxCoeff();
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
  if (!std::filesystem::exists(path)) throw FieldError(path, "file", "does not exist");
  TriangleMesh mesh = LoadTriangleMesh(path);
  return Object(std::filesystem::path(path).stem().string(), std::move(mesh), path);
}

}  // namespace cograsp
