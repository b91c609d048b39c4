#pragma once
/// @file Robot hands (DESIGN §5.1): a URDF (links, joints, limits, mimic couplings)
/// plus a YAML sidecar (actuated DOFs, freezing behaviour, palm frame, approach and
/// thumb axes, preshapes, friction). Forward kinematics of every link.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "cograsp/model/mesh.h"

namespace fcl {
template <typename S>
class CollisionGeometry;
}  // namespace fcl

namespace cograsp {

/// One collision shape of a link.
struct LinkGeometry {
  /// The kind of shape (URDF collision geometry).
  enum class Shape { kBox, kCylinder, kSphere, kMesh };
  Shape shape = Shape::kBox;                               ///< Kind.
  Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();  ///< Shape frame G in link frame L.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< Box: full extents.
  double radius = 0.0;                             ///< Cylinder / sphere radius.
  double length = 0.0;                             ///< Cylinder length (along G's z).
  std::shared_ptr<const TriangleMesh> mesh;  ///< Mesh shapes: scaled vertices in G.
  std::shared_ptr<fcl::CollisionGeometry<double>> collision;  ///< Shared FCL geometry.
};

/// A movable joint (revolute, continuous or prismatic).
struct HandJoint {
  /// Joint kind.
  enum class Type { kRevolute, kContinuous, kPrismatic };
  std::string name;                         ///< URDF name.
  Type type = Type::kRevolute;              ///< Kind.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< Unit axis in the child link frame.
  double lower = 0.0;                       ///< Lower limit (rad or m).
  double upper = 0.0;                       ///< Upper limit (rad or m).
  int child_link = -1;                      ///< Link this joint moves.
  int dof = -1;      ///< The DOF driving it, -1 if none (held at its preshape value).
  double ratio = 1.0;   ///< value = offset + ratio * dof value (URDF mimic multiplier).
  double offset = 0.0;  ///< URDF mimic offset.
};

/// A rigid link of the hand, in tree order (a parent comes before its children).
struct HandLink {
  std::string name;    ///< URDF name.
  int parent = -1;     ///< Parent link index, -1 for the root.
  int joint = -1;      ///< Movable joint from the parent, -1 if fixed or root.
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  ///< Joint frame in parent link frame.
  std::vector<LinkGeometry> geometries;    ///< Collision shapes (may be empty).
  std::vector<Eigen::Vector3d> samples_L;  ///< Surface sample points for contact regions.
  double bounding_radius = 0.0;  ///< Max distance from the link origin to its geometry.
};

/// How a DOF stops when one of its links touches the object.
enum class FreezeMode {
  kChain,  ///< Freeze the touching link and the DOF's joints before it (breakaway).
  kDof,    ///< Freeze every joint of the DOF.
};

/// An actuated degree of freedom: a driver joint and the joints that mimic it.
struct HandDof {
  std::string name;      ///< Name used in preshapes and outputs.
  int driver = -1;       ///< Joint index of the driver (ratio 1, offset 0).
  std::vector<int> joints;  ///< Driver and mimicking joints.
  bool closes = false;   ///< Whether auto-grasp closes it.
  double open = 0.0;     ///< Open value (default preshape).
  double closed = 0.0;   ///< Value it closes toward (a driver limit).
  FreezeMode freeze = FreezeMode::kChain;  ///< Stopping rule.
};

/// The configuration of a hand: palm pose in the object frame and joint values.
struct HandState {
  Eigen::Isometry3d X_OP = Eigen::Isometry3d::Identity();  ///< Palm frame P in object frame O.
  Eigen::VectorXd joints;  ///< One value per Hand::joints() entry.
};

/// A hand model. Immutable after loading; copies share geometry; every const method
/// is safe to call from several threads at once.
class Hand {
 public:
  /// Identifier (the YAML's `name`).
  const std::string& name() const { return name_; }
  /// FNV-1a 64 of the URDF bytes (and, when links have meshes, of the meshes as
  /// loaded) followed by the YAML bytes, as 16 hex digits.
  const std::string& checksum() const { return checksum_; }
  /// Coulomb friction coefficient of the fingers' surfaces.
  double friction() const { return friction_; }
  /// Links in tree order.
  const std::vector<HandLink>& links() const { return links_; }
  /// Movable joints; HandState::joints follows this order.
  const std::vector<HandJoint>& joints() const { return joints_; }
  /// Actuated DOFs.
  const std::vector<HandDof>& dofs() const { return dofs_; }
  /// Index of the link carrying the palm frame.
  int palm_link() const { return palm_link_; }
  /// Palm frame P in its link's frame.
  const Eigen::Isometry3d& X_LP() const { return X_LP_; }
  /// Approach direction in the palm frame (unit; +z by convention).
  const Eigen::Vector3d& approach_axis() const { return approach_axis_; }
  /// Thumb direction in the palm frame (unit, perpendicular to the approach axis).
  const Eigen::Vector3d& thumb_axis() const { return thumb_axis_; }
  /// Preshapes: name -> DOF values (DOFs not listed take their open value).
  const std::map<std::string, std::map<std::string, double>>& preshapes() const {
    return preshapes_;
  }
  /// Largest distance from the palm origin to any link geometry over the joint ranges
  /// (a bound, used for broad-phase culling).
  double reach() const { return reach_; }

  /// Index of a link / joint / DOF by name, or -1.
  int FindLink(const std::string& name) const;
  /// Index of a movable joint by name, or -1.
  int FindJoint(const std::string& name) const;
  /// Index of a DOF by name, or -1.
  int FindDof(const std::string& name) const;

  /// Joint values for DOF values (one per dofs() entry), clamped to joint limits;
  /// joints without a DOF take the middle of their range clamped to include 0.
  Eigen::VectorXd JointsFromDofs(const Eigen::VectorXd& dof_values) const;
  /// DOF values of a preshape ("" or "open": every DOF at its open value).
  /// @throws std::out_of_range naming an unknown preshape.
  Eigen::VectorXd PreshapeDofs(const std::string& preshape) const;
  /// DOF values read from joint values (the driver's value).
  Eigen::VectorXd DofsFromJoints(const Eigen::VectorXd& joints) const;
  /// A state with the palm at @p X_OP and the joints of @p preshape.
  HandState MakeState(const Eigen::Isometry3d& X_OP, const std::string& preshape = "") const;

  /// Link frames in the hand root frame H for joint values @p joints.
  std::vector<Eigen::Isometry3d> LinkPosesInRoot(const Eigen::VectorXd& joints) const;
  /// Link frames X_OL in the object frame for @p state.
  std::vector<Eigen::Isometry3d> LinkPoses(const HandState& state) const;

  /// Movable joints on the path from the root to @p link (root first).
  const std::vector<int>& ChainJoints(int link) const { return chains_[link]; }
  /// A bound on the distance of any geometry point of @p link from the axis of
  /// joint @p joint (an ancestor), over all joint values.
  double LeverArm(int joint, int link) const;

 private:
  friend Hand LoadHand(const std::string& yaml_path);
  friend class HandBuilder;
  std::string name_, checksum_;
  double friction_ = 0.5;
  std::vector<HandLink> links_;
  std::vector<HandJoint> joints_;
  std::vector<HandDof> dofs_;
  int palm_link_ = 0;
  Eigen::Isometry3d X_LP_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d approach_axis_ = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d thumb_axis_ = -Eigen::Vector3d::UnitY();
  std::map<std::string, std::map<std::string, double>> preshapes_;
  std::vector<std::vector<int>> chains_;
  Eigen::MatrixXd lever_;  // joints x links
  double reach_ = 0.0;
};

/// Loads a hand from its YAML sidecar (which names the URDF; see common/model/README.md).
/// @throws std::runtime_error "FILE: field: problem" on any error.
Hand LoadHand(const std::string& yaml_path);

}  // namespace cograsp
