#include "cograsp/model/hand.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <set>
#include <stdexcept>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include "cograsp/model/pose.h"
#include "fcl_util.h"

namespace cograsp {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

std::runtime_error FieldError(const std::string& file, const std::string& field,
                              const std::string& problem) {
  return std::runtime_error(file + ": " + field + ": " + problem);
}

Isometry3d FromUrdfPose(const urdf::Pose& pose) {
  Isometry3d X = Isometry3d::Identity();
  X.translation() = Vector3d(pose.position.x, pose.position.y, pose.position.z);
  X.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y,
                                  pose.rotation.z)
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
LinkGeometry MakeGeometry(const urdf::Collision& collision, const std::string& urdf_path,
                          const std::string& field, std::vector<Vector3d>* samples_G) {
  LinkGeometry g;
  g.X_LG = FromUrdfPose(collision.origin);
  const urdf::Geometry& geometry = *collision.geometry;
  switch (geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(geometry);
      g.shape = LinkGeometry::Shape::kBox;
      g.size = Vector3d(box.dim.x, box.dim.y, box.dim.z);
      if ((g.size.array() <= 0).any()) throw FieldError(urdf_path, field, "box size must be > 0");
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
        throw FieldError(urdf_path, field, "cylinder radius and length must be > 0");
      }
      g.collision = std::make_shared<fcl::Cylinderd>(g.radius, g.length);
      *samples_G = CylinderSamples(g.radius, g.length);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const urdf::Sphere&>(geometry);
      g.shape = LinkGeometry::Shape::kSphere;
      g.radius = sphere.radius;
      if (g.radius <= 0) throw FieldError(urdf_path, field, "sphere radius must be > 0");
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
      file = internal::ResolveRelative(urdf_path, file);
      const Vector3d scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      if ((scale.array() <= 0).any()) throw FieldError(urdf_path, field, "degenerate mesh scale");
      TriangleMesh loaded;
      try {
        loaded = TransformMesh(LoadTriangleMesh(file), Isometry3d::Identity(), scale);
      } catch (const std::runtime_error& e) {
        throw FieldError(urdf_path, field, e.what());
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
    case LinkGeometry::Shape::kBox: return t + 0.5 * g.size.norm();
    case LinkGeometry::Shape::kCylinder: return t + std::hypot(g.radius, 0.5 * g.length);
    case LinkGeometry::Shape::kSphere: return t + g.radius;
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

Vector3d UnitVector(const YAML::Node& node, const std::string& file, const std::string& field,
                    const Vector3d& fallback) {
  if (!node) return fallback;
  const Vector3d v = ReadVector3(node, file, field);
  if (v.norm() < 1e-9) throw FieldError(file, field, "must not be zero");
  return v.normalized();
}

}  // namespace

// Loads the URDF tree and the YAML sidecar into a Hand.
class HandBuilder {
 public:
  HandBuilder(const std::string& yaml_path) : yaml_path_(yaml_path) {}

  Hand Build() {
    const std::string yaml_bytes = internal::ReadFileBytes(yaml_path_, "file");
    try {
      root_ = YAML::Load(yaml_bytes);
    } catch (const YAML::Exception& e) {
      throw FieldError(yaml_path_, "yaml", e.msg);
    }
    if (!root_.IsMap()) throw FieldError(yaml_path_, "yaml", "expected a map");
    CheckKeys();
    if (!root_["urdf"] || !root_["urdf"].IsScalar()) {
      throw FieldError(yaml_path_, "urdf", "missing (the URDF file, relative to the YAML)");
    }
    urdf_path_ = internal::ResolveRelative(yaml_path_, root_["urdf"].as<std::string>());
    const std::string urdf_bytes = internal::ReadFileBytes(urdf_path_, "urdf");
    hand_.name_ = root_["name"] ? root_["name"].as<std::string>()
                                : std::filesystem::path(yaml_path_).stem().string();
    hand_.checksum_ = internal::Hex64(internal::Fnv1a(yaml_bytes, internal::Fnv1a(urdf_bytes)));
    const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_bytes);
    if (!model || !model->getRoot()) {
      throw FieldError(urdf_path_, "urdf", "cannot parse URDF (see the parser message above)");
    }
    ReadTree(*model);
    ReadDofs();
    ReadPalm();
    ReadFriction();
    ReadPreshapes();
    ComputeBounds();
    return hand_;
  }

 private:
  void CheckKeys() {
    static const std::set<std::string> known = {
        "name", "urdf", "friction", "palm", "approach_axis", "thumb_axis", "dofs",
        "preshapes", "description"};
    for (const auto& entry : root_) {
      const std::string key = entry.first.as<std::string>();
      if (!known.count(key)) throw FieldError(yaml_path_, key, "unknown field");
    }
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
      LinkGeometry g = MakeGeometry(*collision, urdf_path_, field, &samples_G);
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
    if (out.axis.norm() < 1e-9) throw FieldError(urdf_path_, field, "zero axis");
    out.axis.normalize();
    switch (joint.type) {
      case urdf::Joint::REVOLUTE: out.type = HandJoint::Type::kRevolute; break;
      case urdf::Joint::CONTINUOUS: out.type = HandJoint::Type::kContinuous; break;
      case urdf::Joint::PRISMATIC: out.type = HandJoint::Type::kPrismatic; break;
      default: throw FieldError(urdf_path_, field, "unsupported joint type (floating or planar)");
    }
    if (out.type == HandJoint::Type::kContinuous) {
      out.lower = -M_PI;
      out.upper = M_PI;
    } else {
      if (!joint.limits) throw FieldError(urdf_path_, field, "missing <limit>");
      out.lower = joint.limits->lower;
      out.upper = joint.limits->upper;
      if (!(out.lower <= out.upper)) throw FieldError(urdf_path_, field, "lower limit > upper");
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
    if (depth > 16) throw FieldError(urdf_path_, "joint " + name, "mimic cycle");
    if (hand_.FindJoint(it->second.joint) < 0) {
      throw FieldError(urdf_path_, "joint " + name,
                       "mimics unknown joint '" + it->second.joint + "'");
    }
    ResolveMimic(it->second.joint, driver, ratio, offset, depth + 1);
    *offset = it->second.multiplier * *offset + it->second.offset;
    *ratio *= it->second.multiplier;
  }

  void ReadDofs() {
    const YAML::Node dofs = root_["dofs"];
    if (!dofs || !dofs.IsSequence() || dofs.size() == 0) {
      throw FieldError(yaml_path_, "dofs", "missing (a list of {name, joint, closes, ...})");
    }
    for (size_t i = 0; i < dofs.size(); ++i) {
      const std::string field = "dofs[" + std::to_string(i) + "]";
      const YAML::Node d = dofs[i];
      if (!d.IsMap() || !d["joint"]) throw FieldError(yaml_path_, field, "expected {name, joint}");
      HandDof dof;
      const std::string joint_name = d["joint"].as<std::string>();
      dof.name = d["name"] ? d["name"].as<std::string>() : joint_name;
      dof.driver = hand_.FindJoint(joint_name);
      if (dof.driver < 0) {
        throw FieldError(yaml_path_, field + ".joint", "no movable joint '" + joint_name + "' in URDF");
      }
      if (mimic_.count(joint_name)) {
        throw FieldError(yaml_path_, field + ".joint", "'" + joint_name + "' mimics another joint");
      }
      const HandJoint& driver = hand_.joints_[dof.driver];
      dof.closes = d["closes"] ? d["closes"].as<bool>() : false;
      const std::string close_to = d["close_to"] ? d["close_to"].as<std::string>() : "upper";
      if (close_to != "upper" && close_to != "lower") {
        throw FieldError(yaml_path_, field + ".close_to", "must be 'upper' or 'lower'");
      }
      dof.closed = close_to == "upper" ? driver.upper : driver.lower;
      dof.open = close_to == "upper" ? driver.lower : driver.upper;
      if (!dof.closes) dof.open = std::clamp(0.0, driver.lower, driver.upper);
      if (d["open"]) dof.open = ReadNumber(d["open"], yaml_path_, field + ".open");
      if (dof.open < driver.lower || dof.open > driver.upper) {
        throw FieldError(yaml_path_, field + ".open", "outside the joint limits");
      }
      const std::string freeze = d["freeze"] ? d["freeze"].as<std::string>() : "chain";
      if (freeze != "chain" && freeze != "dof") {
        throw FieldError(yaml_path_, field + ".freeze", "must be 'chain' or 'dof'");
      }
      dof.freeze = freeze == "chain" ? FreezeMode::kChain : FreezeMode::kDof;
      hand_.dofs_.push_back(dof);
    }
    for (size_t d = 0; d < hand_.dofs_.size(); ++d) {
      for (size_t e = 0; e < d; ++e) {
        if (hand_.dofs_[d].driver == hand_.dofs_[e].driver || hand_.dofs_[d].name == hand_.dofs_[e].name) {
          throw FieldError(yaml_path_, "dofs[" + std::to_string(d) + "]", "duplicate DOF");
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
      if (!palm.IsMap()) throw FieldError(yaml_path_, "palm", "expected {link, pose}");
      if (palm["link"]) {
        hand_.palm_link_ = hand_.FindLink(palm["link"].as<std::string>());
        if (hand_.palm_link_ < 0) {
          throw FieldError(yaml_path_, "palm.link", "no link '" + palm["link"].as<std::string>() + "'");
        }
        if (!hand_.chains_[hand_.palm_link_].empty()) {
          throw FieldError(yaml_path_, "palm.link", "must be fixed to the root link");
        }
      }
      hand_.X_LP_ = ReadPose(palm["pose"], yaml_path_, "palm.pose");
    }
    hand_.approach_axis_ = UnitVector(root_["approach_axis"], yaml_path_, "approach_axis",
                                      Vector3d::UnitZ());
    Vector3d thumb = UnitVector(root_["thumb_axis"], yaml_path_, "thumb_axis", -Vector3d::UnitY());
    thumb -= thumb.dot(hand_.approach_axis_) * hand_.approach_axis_;
    if (thumb.norm() < 1e-6) {
      throw FieldError(yaml_path_, "thumb_axis", "must not be parallel to the approach axis");
    }
    hand_.thumb_axis_ = thumb.normalized();
  }

  void ReadFriction() {
    if (!root_["friction"]) throw FieldError(yaml_path_, "friction", "missing");
    hand_.friction_ = ReadNumber(root_["friction"], yaml_path_, "friction");
    if (hand_.friction_ < 0) throw FieldError(yaml_path_, "friction", "must be >= 0");
  }

  void ReadPreshapes() {
    const YAML::Node presets = root_["preshapes"];
    if (!presets) return;
    if (!presets.IsMap()) throw FieldError(yaml_path_, "preshapes", "expected a map name -> {dof: value}");
    for (const auto& entry : presets) {
      const std::string name = entry.first.as<std::string>();
      const std::string field = "preshapes." + name;
      if (!entry.second.IsMap()) throw FieldError(yaml_path_, field, "expected {dof: value}");
      std::map<std::string, double> values;
      for (const auto& v : entry.second) {
        const std::string dof_name = v.first.as<std::string>();
        const int d = hand_.FindDof(dof_name);
        if (d < 0) throw FieldError(yaml_path_, field + "." + dof_name, "no such DOF");
        const double value = ReadNumber(v.second, yaml_path_, field + "." + dof_name);
        const HandJoint& driver = hand_.joints_[hand_.dofs_[d].driver];
        if (value < driver.lower - 1e-12 || value > driver.upper + 1e-12) {
          throw FieldError(yaml_path_, field + "." + dof_name, "outside the joint limits");
        }
        values[dof_name] = value;
      }
      hand_.preshapes_[name] = values;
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
  std::string yaml_path_, urdf_path_;
  YAML::Node root_;
  Hand hand_;
  std::map<std::string, Mimic> mimic_;
};

int Hand::FindLink(const std::string& name) const {
  for (size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int Hand::FindJoint(const std::string& name) const {
  for (size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int Hand::FindDof(const std::string& name) const {
  for (size_t i = 0; i < dofs_.size(); ++i) {
    if (dofs_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

Eigen::VectorXd Hand::JointsFromDofs(const Eigen::VectorXd& dof_values) const {
  Eigen::VectorXd q(joints_.size());
  for (size_t j = 0; j < joints_.size(); ++j) {
    const HandJoint& joint = joints_[j];
    const double value = joint.dof >= 0 ? joint.offset + joint.ratio * dof_values[joint.dof] : 0.0;
    q[j] = std::clamp(value, joint.lower, joint.upper);
  }
  return q;
}

Eigen::VectorXd Hand::PreshapeDofs(const std::string& preshape) const {
  Eigen::VectorXd values(dofs_.size());
  for (size_t d = 0; d < dofs_.size(); ++d) values[d] = dofs_[d].open;
  if (preshape.empty() || (preshape == "open" && !preshapes_.count("open"))) return values;
  const auto it = preshapes_.find(preshape);
  if (it == preshapes_.end()) {
    throw std::out_of_range("hand " + name_ + ": preshape: no preshape '" + preshape + "'");
  }
  for (const auto& [dof, value] : it->second) values[FindDof(dof)] = value;
  return values;
}

Eigen::VectorXd Hand::DofsFromJoints(const Eigen::VectorXd& joints) const {
  Eigen::VectorXd values(dofs_.size());
  for (size_t d = 0; d < dofs_.size(); ++d) values[d] = joints[dofs_[d].driver];
  return values;
}

HandState Hand::MakeState(const Eigen::Isometry3d& X_OP, const std::string& preshape) const {
  HandState state;
  state.X_OP = X_OP;
  state.joints = JointsFromDofs(PreshapeDofs(preshape));
  return state;
}

std::vector<Eigen::Isometry3d> Hand::LinkPosesInRoot(const Eigen::VectorXd& joints) const {
  std::vector<Isometry3d> X_HL(links_.size());
  for (size_t l = 0; l < links_.size(); ++l) {
    const HandLink& link = links_[l];
    Isometry3d X = link.parent >= 0 ? X_HL[link.parent] * link.X_PJ : link.X_PJ;
    if (link.joint >= 0) {
      const HandJoint& joint = joints_[link.joint];
      const double q = joints[link.joint];
      if (joint.type == HandJoint::Type::kPrismatic) {
        X.translate(q * joint.axis);
      } else {
        X.rotate(Eigen::AngleAxisd(q, joint.axis));
      }
    }
    X_HL[l] = X;
  }
  return X_HL;
}

std::vector<Eigen::Isometry3d> Hand::LinkPoses(const HandState& state) const {
  std::vector<Isometry3d> X = LinkPosesInRoot(state.joints);
  const Isometry3d X_HP = X[palm_link_] * X_LP_;
  const Isometry3d X_OH = state.X_OP * X_HP.inverse();
  for (Isometry3d& X_L : X) X_L = X_OH * X_L;
  return X;
}

double Hand::LeverArm(int joint, int link) const { return lever_(joint, link); }

Hand LoadHand(const std::string& yaml_path) {
  return HandBuilder(yaml_path).Build();
}

}  // namespace cograsp
