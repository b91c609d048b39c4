// The hand file parser: the YAML sidecar and the URDF it names, read into a Hand.
#include "cograsp/model/hand.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include "cograsp/config/config_reader.h"
#include "cograsp/model/pose.h"
#include "fcl_util.h"

namespace cograsp {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

Isometry3d FromUrdfPose(const urdf::Pose& pose) {
  Isometry3d X = Isometry3d::Identity();
  X.translation() = Vector3d(pose.position.x, pose.position.y, pose.position.z);
  X.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  return X;
}

// Grid points on the six faces of a box of full extents @p size (edges included).
std::vector<Vector3d> BoxSamples(const Vector3d& size, int per_side) {
  std::vector<Vector3d> points;
  const Vector3d h = 0.5 * size;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int side : {-1, 1}) {
      for (int i = 0; i < per_side; ++i) {
        for (int j = 0; j < per_side; ++j) {
          Vector3d p;
          p[axis] = side * h[axis];
          p[u] = -h[u] + size[u] * i / (per_side - 1);
          p[v] = -h[v] + size[v] * j / (per_side - 1);
          points.push_back(p);
        }
      }
    }
  }
  return points;
}

std::vector<Vector3d> CylinderSamples(double r, double length) {
  std::vector<Vector3d> points;
  const int around = 24, along = 7;
  for (int k = 0; k < around; ++k) {
    const double a = 2 * M_PI * k / around;
    for (int i = 0; i < along; ++i) {
      points.emplace_back(r * std::cos(a), r * std::sin(a), -length / 2 + length * i / (along - 1));
    }
    for (double f : {0.5, 1.0}) {
      points.emplace_back(f * r * std::cos(a), f * r * std::sin(a), -length / 2);
      points.emplace_back(f * r * std::cos(a), f * r * std::sin(a), length / 2);
    }
  }
  points.emplace_back(0, 0, -length / 2);
  points.emplace_back(0, 0, length / 2);
  return points;
}

std::vector<Vector3d> SphereSamples(double r) {
  std::vector<Vector3d> points;
  const int n = 64;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n;
    const double rho = std::sqrt(1.0 - z * z);
    points.emplace_back(r * rho * std::cos(golden * i), r * rho * std::sin(golden * i), r * z);
  }
  return points;
}

// Builds one LinkGeometry from a URDF collision element.
LinkGeometry MakeGeometry(const urdf::Collision& collision, const ConfigReader& urdf,
                          const std::string& field, std::vector<Vector3d>* samples_G) {
  LinkGeometry g;
  g.X_LG = FromUrdfPose(collision.origin);
  const urdf::Geometry& geometry = *collision.geometry;
  switch (geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(geometry);
      g.shape = LinkGeometry::Shape::kBox;
      g.size = Vector3d(box.dim.x, box.dim.y, box.dim.z);
      if ((g.size.array() <= 0).any()) urdf.Fail(field, "box size must be > 0");
      g.collision = std::make_shared<fcl::Boxd>(g.size);
      *samples_G = BoxSamples(g.size, 7);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cyl = static_cast<const urdf::Cylinder&>(geometry);
      g.shape = LinkGeometry::Shape::kCylinder;
      g.radius = cyl.radius;
      g.length = cyl.length;
      if (g.radius <= 0 || g.length <= 0) {
        urdf.Fail(field, "cylinder radius and length must be > 0");
      }
      g.collision = std::make_shared<fcl::Cylinderd>(g.radius, g.length);
      *samples_G = CylinderSamples(g.radius, g.length);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const urdf::Sphere&>(geometry);
      g.shape = LinkGeometry::Shape::kSphere;
      g.radius = sphere.radius;
      if (g.radius <= 0) urdf.Fail(field, "sphere radius must be > 0");
      g.collision = std::make_shared<fcl::Sphered>(g.radius);
      *samples_G = SphereSamples(g.radius);
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(geometry);
      g.shape = LinkGeometry::Shape::kMesh;
      std::string file = mesh.filename;
      for (const std::string prefix : {"file://", "package://"}) {
        if (file.rfind(prefix, 0) == 0) file = file.substr(prefix.size());
      }
      file = internal::ResolveRelative(urdf.source(), file);
      const Vector3d scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      if ((scale.array() <= 0).any()) urdf.Fail(field, "degenerate mesh scale");
      TriangleMesh loaded;
      try {
        loaded = TransformMesh(LoadTriangleMesh(file), Isometry3d::Identity(), scale);
      } catch (const std::runtime_error& e) {
        urdf.Fail(field, e.what());
      }
      g.collision = internal::MakeBvh(loaded);
      samples_G->clear();
      for (int v = 0; v < loaded.vertices.cols(); ++v) samples_G->push_back(loaded.vertices.col(v));
      g.mesh = std::make_shared<const TriangleMesh>(std::move(loaded));
      break;
    }
  }
  return g;
}

double GeometryRadius(const LinkGeometry& g) {
  const double t = g.X_LG.translation().norm();
  switch (g.shape) {
    case LinkGeometry::Shape::kBox:
      return t + 0.5 * g.size.norm();
    case LinkGeometry::Shape::kCylinder:
      return t + std::hypot(g.radius, 0.5 * g.length);
    case LinkGeometry::Shape::kSphere:
      return t + g.radius;
    case LinkGeometry::Shape::kMesh: {
      double r = 0.0;
      for (int v = 0; v < g.mesh->vertices.cols(); ++v) {
        r = std::max(r, (g.X_LG * Vector3d(g.mesh->vertices.col(v))).norm());
      }
      return r;
    }
  }
  return t;
}

Vector3d UnitVector(const ConfigReader& r, const YAML::Node& node, const std::string& key,
                    const Vector3d& fallback) {
  if (!node) return fallback;
  const Vector3d v = ReadVector3(r, node, key);
  if (v.norm() < 1e-9) r.Fail(key, "must not be zero");
  return v.normalized();
}

}  // namespace

// Loads the URDF tree and the YAML sidecar into a Hand.
class HandBuilder {
 public:
  explicit HandBuilder(const std::string& yaml_path) : yaml_(yaml_path), urdf_("") {}

  Hand Build() {
    const std::string yaml_bytes = yaml_.ReadText();
    root_ = yaml_.Parse(yaml_bytes);
    yaml_.CheckKeys(root_, "", kHandKeys);
    urdf_ = ConfigReader(internal::ResolveRelative(
        yaml_.source(), yaml_.Scalar<std::string>(root_["urdf"], "urdf")));
    const std::string urdf_bytes = urdf_.ReadText("urdf");
    ReadName();
    const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_bytes);
    if (!model || !model->getRoot()) {
      urdf_.Fail("urdf", "cannot parse URDF (see the parser message above)");
    }
    ReadTree(*model);
    // The sidecar and the URDF; with link meshes, also the meshes as loaded (so
    // two hands whose files differ only in a mesh's contents are two hands).
    const std::uint64_t urdf_hash =
        meshes_.empty() ? internal::Fnv1a(urdf_bytes) : internal::Fnv1a(urdf_bytes, MeshHash());
    hand_.checksum_ = internal::Hex64(internal::Fnv1a(yaml_bytes, urdf_hash));
    ReadDofs();
    ReadPalm();
    ReadFriction();
    ReadPreshapes();
    ComputeBounds();
    return hand_;
  }

 private:
  // FNV-1a of every link mesh's vertices and triangles, in link order.
  std::uint64_t MeshHash() const {
    std::string bytes;
    for (const auto& mesh : meshes_) {
      bytes.append(reinterpret_cast<const char*>(mesh->vertices.data()),
                   sizeof(double) * static_cast<std::size_t>(mesh->vertices.size()));
      bytes.append(reinterpret_cast<const char*>(mesh->triangles.data()),
                   sizeof(int) * static_cast<std::size_t>(mesh->triangles.size()));
    }
    return internal::Fnv1a(bytes);
  }

  static inline const std::set<std::string> kHandKeys = {"name", "urdf",          "friction",
                                                         "palm", "approach_axis", "thumb_axis",
                                                         "dofs", "preshapes",     "description"};

  // The hand's id: the file's `name`, else the file's stem; a safe id either way.
  void ReadName() {
    hand_.name_ = root_["name"] ? yaml_.Scalar<std::string>(root_["name"], "name")
                                : std::filesystem::path(yaml_.source()).stem().string();
    yaml_.CheckId(hand_.name_, "name");
  }

  void AddLink(const urdf::Link& link, int parent) {
    HandLink out;
    out.name = link.name;
    out.parent = parent;
    if (link.parent_joint) {
      const urdf::Joint& joint = *link.parent_joint;
      out.X_PJ = FromUrdfPose(joint.parent_to_joint_origin_transform);
      if (joint.type != urdf::Joint::FIXED) AddJoint(joint, static_cast<int>(hand_.links_.size()));
      if (joint.type != urdf::Joint::FIXED) out.joint = static_cast<int>(hand_.joints_.size()) - 1;
    }
    for (size_t c = 0; c < link.collision_array.size(); ++c) {
      const auto& collision = link.collision_array[c];
      if (!collision || !collision->geometry) continue;
      std::vector<Vector3d> samples_G;
      const std::string field = "link " + link.name + ": collision " + std::to_string(c);
      LinkGeometry g = MakeGeometry(*collision, urdf_, field, &samples_G);
      if (g.mesh) meshes_.push_back(g.mesh);
      for (const Vector3d& p : samples_G) out.samples_L.push_back(g.X_LG * p);
      out.bounding_radius = std::max(out.bounding_radius, GeometryRadius(g));
      out.geometries.push_back(std::move(g));
    }
    const int index = static_cast<int>(hand_.links_.size());
    hand_.links_.push_back(std::move(out));
    for (const auto& child : link.child_links) AddLink(*child, index);
  }

  void AddJoint(const urdf::Joint& joint, int child_link) {
    HandJoint out;
    out.name = joint.name;
    out.child_link = child_link;
    out.axis = Vector3d(joint.axis.x, joint.axis.y, joint.axis.z);
    const std::string field = "joint " + joint.name;
    if (out.axis.norm() < 1e-9) urdf_.Fail(field, "zero axis");
    out.axis.normalize();
    switch (joint.type) {
      case urdf::Joint::REVOLUTE:
        out.type = HandJoint::Type::kRevolute;
        break;
      case urdf::Joint::CONTINUOUS:
        out.type = HandJoint::Type::kContinuous;
        break;
      case urdf::Joint::PRISMATIC:
        out.type = HandJoint::Type::kPrismatic;
        break;
      default:
        urdf_.Fail(field, "unsupported joint type (floating or planar)");
    }
    if (out.type == HandJoint::Type::kContinuous) {
      out.lower = -M_PI;
      out.upper = M_PI;
    } else {
      if (!joint.limits) urdf_.Fail(field, "missing <limit>");
      out.lower = joint.limits->lower;
      out.upper = joint.limits->upper;
      if (!(out.lower <= out.upper)) urdf_.Fail(field, "lower limit > upper");
    }
    if (joint.mimic) {
      mimic_[joint.name] = {joint.mimic->joint_name, joint.mimic->multiplier, joint.mimic->offset};
    }
    hand_.joints_.push_back(out);
  }

  void ReadTree(const urdf::ModelInterface& model) {
    AddLink(*model.getRoot(), -1);
    hand_.chains_.resize(hand_.links_.size());
    for (size_t l = 0; l < hand_.links_.size(); ++l) {
      const HandLink& link = hand_.links_[l];
      if (link.parent >= 0) hand_.chains_[l] = hand_.chains_[link.parent];
      if (link.joint >= 0) hand_.chains_[l].push_back(link.joint);
    }
  }

  // Resolves a joint's mimic chain to its driver: value = offset + ratio * driver.
  void ResolveMimic(const std::string& name, std::string* driver, double* ratio, double* offset,
                    int depth = 0) {
    const auto it = mimic_.find(name);
    if (it == mimic_.end()) {
      *driver = name;
      return;
    }
    if (depth > 16) urdf_.Fail("joint " + name, "mimic cycle");
    if (hand_.FindJoint(it->second.joint) < 0) {
      urdf_.Fail("joint " + name, "mimics unknown joint '" + it->second.joint + "'");
    }
    ResolveMimic(it->second.joint, driver, ratio, offset, depth + 1);
    *offset = it->second.multiplier * *offset + it->second.offset;
    *ratio *= it->second.multiplier;
  }

  HandDof ReadDof(const YAML::Node& d, const std::string& key) {
    yaml_.CheckKeys(d, key, {"name", "joint", "closes", "close_to", "open", "freeze"});
    HandDof dof;
    const std::string joint_key = JoinKey(key, "joint");
    const std::string joint_name = yaml_.Scalar<std::string>(d["joint"], joint_key);
    dof.name = yaml_.Scalar<std::string>(d["name"], JoinKey(key, "name"), joint_name);
    dof.driver = hand_.FindJoint(joint_name);
    if (dof.driver < 0) yaml_.Fail(joint_key, "no movable joint '" + joint_name + "' in URDF");
    if (mimic_.count(joint_name))
      yaml_.Fail(joint_key, "'" + joint_name + "' mimics another joint");
    const HandJoint& driver = hand_.joints_[dof.driver];
    dof.closes = yaml_.Scalar<bool>(d["closes"], JoinKey(key, "closes"), false);
    const bool to_upper = yaml_.Enum<bool>(d["close_to"], JoinKey(key, "close_to"), "limit",
                                     {{"upper", true}, {"lower", false}}, true);
    dof.closed = to_upper ? driver.upper : driver.lower;
    dof.open = to_upper ? driver.lower : driver.upper;
    if (!dof.closes) dof.open = std::clamp(0.0, driver.lower, driver.upper);
    dof.open = yaml_.Number(d["open"], JoinKey(key, "open"), dof.open,
                            Range::Closed(driver.lower, driver.upper));
    dof.freeze =
        yaml_.Enum<FreezeMode>(d["freeze"], JoinKey(key, "freeze"), "freeze mode",
                   {{"chain", FreezeMode::kChain}, {"dof", FreezeMode::kDof}}, FreezeMode::kChain);
    return dof;
  }

  void ReadDofs() {
    const YAML::Node dofs = root_["dofs"];
    if (!dofs || !dofs.IsSequence() || dofs.size() == 0) {
      yaml_.Fail("dofs", "missing (a list of {name, joint, closes, ...})");
    }
    for (size_t i = 0; i < dofs.size(); ++i)
      hand_.dofs_.push_back(ReadDof(dofs[i], IndexKey("dofs", i)));
    for (size_t d = 0; d < hand_.dofs_.size(); ++d) {
      for (size_t e = 0; e < d; ++e) {
        if (hand_.dofs_[d].driver == hand_.dofs_[e].driver ||
            hand_.dofs_[d].name == hand_.dofs_[e].name) {
          yaml_.Fail("dofs[" + std::to_string(d) + "]", "duplicate DOF");
        }
      }
    }
    for (size_t j = 0; j < hand_.joints_.size(); ++j) {
      std::string driver;
      double ratio = 1.0, offset = 0.0;
      ResolveMimic(hand_.joints_[j].name, &driver, &ratio, &offset);
      const int driver_index = hand_.FindJoint(driver);
      for (size_t d = 0; d < hand_.dofs_.size(); ++d) {
        if (hand_.dofs_[d].driver == driver_index) {
          hand_.joints_[j].dof = static_cast<int>(d);
          hand_.joints_[j].ratio = ratio;
          hand_.joints_[j].offset = offset;
          hand_.dofs_[d].joints.push_back(static_cast<int>(j));
        }
      }
    }
  }

  void ReadPalm() {
    const YAML::Node palm = root_["palm"];
    hand_.palm_link_ = 0;
    if (palm) {
      yaml_.CheckKeys(palm, "palm", {"link", "pose"});
      if (palm["link"]) {
        const std::string link = yaml_.Scalar<std::string>(palm["link"], "palm.link");
        hand_.palm_link_ = hand_.FindLink(link);
        if (hand_.palm_link_ < 0) yaml_.Fail("palm.link", "no link '" + link + "'");
        if (!hand_.chains_[hand_.palm_link_].empty()) {
          yaml_.Fail("palm.link", "must be fixed to the root link");
        }
      }
      hand_.X_LP_ = ReadPose(yaml_, palm["pose"], "palm.pose");
    }
    hand_.approach_axis_ =
        UnitVector(yaml_, root_["approach_axis"], "approach_axis", Vector3d::UnitZ());
    Vector3d thumb = UnitVector(yaml_, root_["thumb_axis"], "thumb_axis", -Vector3d::UnitY());
    thumb -= thumb.dot(hand_.approach_axis_) * hand_.approach_axis_;
    if (thumb.norm() < 1e-6) yaml_.Fail("thumb_axis", "must not be parallel to the approach axis");
    hand_.thumb_axis_ = thumb.normalized();
  }

  void ReadFriction() {
    hand_.friction_ = yaml_.Number(root_["friction"], "friction", Range::AtLeast(0.0));
  }

  std::map<std::string, double> ReadPreshape(const YAML::Node& node, const std::string& key) {
    yaml_.RequireMap(node, key);
    std::map<std::string, double> values;
    for (const auto& entry : node) {
      const std::string dof_name = entry.first.Scalar();
      const std::string dof_key = JoinKey(key, dof_name);
      const int d = hand_.FindDof(dof_name);
      if (d < 0) yaml_.Fail(dof_key, "no such DOF");
      const HandJoint& driver = hand_.joints_[hand_.dofs_[d].driver];
      const double value = yaml_.Number(entry.second, dof_key);
      if (value < driver.lower - 1e-12 || value > driver.upper + 1e-12) {
        yaml_.Fail(dof_key, "outside the joint limits");
      }
      values[dof_name] = value;
    }
    return values;
  }

  void ReadPreshapes() {
    const YAML::Node presets = root_["preshapes"];
    if (!presets) return;
    yaml_.RequireMap(presets, "preshapes");
    for (const auto& entry : presets) {
      const std::string name = entry.first.Scalar();
      hand_.preshapes_[name] = ReadPreshape(entry.second, JoinKey("preshapes", name));
    }
  }

  void ComputeBounds() {
    const int n_links = static_cast<int>(hand_.links_.size());
    const int n_joints = static_cast<int>(hand_.joints_.size());
    // offset_sum[l]: bound on |origin of link l - origin of root| over joint values.
    std::vector<double> offset_sum(n_links, 0.0);
    for (int l = 0; l < n_links; ++l) {
      const HandLink& link = hand_.links_[l];
      double step = link.X_PJ.translation().norm();
      if (link.joint >= 0 && hand_.joints_[link.joint].type == HandJoint::Type::kPrismatic) {
        const HandJoint& j = hand_.joints_[link.joint];
        step += std::max(std::abs(j.lower), std::abs(j.upper));
      }
      offset_sum[l] = (link.parent >= 0 ? offset_sum[link.parent] : 0.0) + step;
      hand_.reach_ = std::max(hand_.reach_, offset_sum[l] + link.bounding_radius);
    }
    hand_.reach_ += hand_.X_LP_.translation().norm();
    hand_.lever_ = Eigen::MatrixXd::Zero(n_joints, n_links);
    for (int l = 0; l < n_links; ++l) {
      for (int j : hand_.chains_[l]) {
        // Distance from joint j's origin to link l's origin, bounded by the offsets
        // (and prismatic travel) of the joints below j, plus link l's radius.
        const int child = hand_.joints_[j].child_link;
        hand_.lever_(j, l) = offset_sum[l] - offset_sum[child] + hand_.links_[l].bounding_radius;
      }
    }
  }

  struct Mimic {
    std::string joint;
    double multiplier = 1.0;
    double offset = 0.0;
  };
  ConfigReader yaml_, urdf_;
  YAML::Node root_;
  Hand hand_;
  std::map<std::string, Mimic> mimic_;
  std::vector<std::shared_ptr<const TriangleMesh>> meshes_;  // link meshes, in link order
};

Hand LoadHand(const std::string& yaml_path) { return HandBuilder(yaml_path).Build(); }

}  // namespace cograsp
